# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""Tests of strip-theory motions and loads: limits, identities, symmetry, speed terms."""

import os

import numpy as np
import pytest

from twinhull_ros.hull.vessel import load_vessel
from twinhull_ros.responses import LOAD_NAMES
from twinhull_ros.responses import MOTION_NAMES
from twinhull_ros.strip import loads
from twinhull_ros.strip import motions

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GRAVITY = 9.81
DRAFT = 0.18
NAMES = MOTION_NAMES + LOAD_NAMES
ANTISYMMETRIC = ('sway', 'roll', 'yaw', 'pitch_connecting_moment')
"""Responses that change sign from β to 2π − β (mirror image in the centre plane)."""


@pytest.fixture(scope='module')
def tw1():
    """TW1 with 21 stations (4 distinct shapes): fast."""
    return load_vessel(os.path.join(ROOT, 'config', 'vessels', 'tw1.yaml')).with_stations(21)


def _omega(kt):
    return np.sqrt(np.asarray(kt) * GRAVITY / DRAFT)


def test_head_sea_long_wave_limits(tw1):
    wave_length_over_l = np.array([10.0, 40.0, 160.0])
    k = 2.0 * np.pi / (wave_length_over_l * tw1.length_m)
    rao, _ = motions.compute_responses(tw1, np.sqrt(k * GRAVITY), [np.pi], [0.0], model='none')
    heave_error = np.abs(np.abs(rao[0, 0, 1]) - 1.0)
    pitch_error = np.abs(np.abs(rao[0, 0, 3]) / k - 1.0)
    assert np.all(np.diff(heave_error) < 0) and heave_error[-1] < 1e-3
    assert np.all(np.diff(pitch_error) < 0) and pitch_error[-1] < 5e-3
    # Phases: heave follows the crest, pitch bow down where the wave slope rises ahead.
    assert abs(np.angle(rao[0, 0, 1, -1])) < 0.01
    assert np.angle(rao[0, 0, 3, -1]) == pytest.approx(-np.pi / 2, abs=0.02)


def test_beam_sea_long_wave_limits(tw1):
    kt = np.array([0.04, 0.02, 0.01])
    omega = _omega(kt)
    rao, _ = motions.compute_responses(tw1, omega, [0.5 * np.pi], [0.0], model='none')
    k = omega ** 2 / GRAVITY
    heave_error = np.abs(np.abs(rao[0, 0, 1]) - 1.0)
    roll_error = np.abs(np.abs(rao[0, 0, 2]) / k - 1.0)
    assert np.all(np.diff(heave_error) < 0) and heave_error[-1] < 2e-3
    assert np.all(np.diff(roll_error) < 0) and roll_error[-1] < 0.01
    # Sway of G follows the orbital motion.
    assert abs(rao[0, 0, 0, -1]) == pytest.approx(1.0, abs=0.03)


def test_port_starboard_symmetry(tw1):
    omega = _omega([0.3, 0.8, 1.4])
    beta = np.radians([30.0, 120.0])
    rao, names = motions.compute_responses(tw1, omega, np.concatenate([beta, 2 * np.pi - beta]),
                                           [0.6], model='none')
    assert names == NAMES
    for index, name in enumerate(names):
        sign = -1.0 if name in ANTISYMMETRIC else 1.0
        scale = np.abs(rao[:, :, index]).max() + 1e-30
        assert np.allclose(rao[:, 2:, index], sign * rao[:, :2, index], atol=1e-9 * scale), name


def test_zero_speed_same_through_every_path(tw1):
    omega = _omega([0.2, 0.6, 1.0, 1.4])
    beam = motions.beam_sea_motions(tw1, omega, 'none')
    rao, _ = motions.compute_responses(tw1, omega, [0.5 * np.pi], [0.0], model='none')
    # Haskind (paper eq. 10) against STF pressure + Green-identity diffraction.
    for name, index in (('sway', 0), ('heave', 1), ('roll', 2)):
        assert np.allclose(beam[name], rao[0, 0, index], rtol=0.01, atol=1e-3), name
    head = motions.head_sea_motions(tw1, omega, 0.0, 'none', formulation='stf')
    direct, _ = motions.compute_responses(tw1, omega, [np.pi], [0.0], model='none')
    assert np.array_equal(head['heave'], direct[0, 0, 1])
    assert np.array_equal(head['pitch'], direct[0, 0, 3])
    height = tw1.sway_point_above_g_m
    assert np.allclose(beam['sway_at_point'], beam['sway'] - height * beam['roll'])


def test_assembly_reproduces_stf_speed_terms(tw1):
    omega = _omega([0.3, 0.9])
    strip, cases, forces, _ = motions.solve_cases(tw1, omega, [np.pi], [1.2], 'none')
    system, _ = motions.assemble(strip, forces, cases)
    omega_e = cases.omega_e[:, None, None]
    total = -(system - strip.restoring) / omega_e ** 2 - strip.mass_matrix
    added, damping = total.real, -omega_e * total.imag
    stf = motions.stf_heave_pitch_coefficients(strip, forces.complex_added_mass,
                                               cases.omega_e, cases.speed)
    pairs = {'33': (1, 1), '35': (1, 3), '53': (3, 1), '55': (3, 3)}
    for label, (i, j) in pairs.items():
        assert np.allclose(added[:, i, j], stf['A' + label], rtol=1e-10), label
        assert np.allclose(damping[:, i, j], stf['B' + label], rtol=1e-10), label
    # The speed terms are really there: A53 − A35 = 2 U B33 / ω_e².
    assert np.allclose(stf['A53'] - stf['A35'], 2 * 1.2 * stf['B33'] / cases.omega_e ** 2)


@pytest.mark.parametrize('speed, beta_deg', [(0.0, 90.0), (0.6, 150.0), (0.6, 60.0)])
def test_loads_close_at_the_ends(tw1, speed, beta_deg):
    """The vertical loads integrated over the whole ship vanish: motions and loads agree."""
    omega = _omega([0.4, 0.9, 1.5])
    strip, cases, forces, eta = motions.solve_cases(tw1, omega, [np.radians(beta_deg)],
                                                    [speed], 'none')
    shear_mid, moment_mid = loads.vertical_loads(strip, forces, cases, eta)
    shear_aft, moment_aft = loads.vertical_loads(strip, forces, cases, eta, strip.stations_m[0])
    scale_shear = np.abs(shear_mid).max() + 1.0
    scale_moment = np.abs(moment_mid).max() + 1.0
    assert np.all(np.abs(shear_aft) < 1e-8 * scale_shear + 1e-9)
    assert np.all(np.abs(moment_aft) < 1e-8 * scale_moment + 1e-9)


def test_demihull_loads_balance_in_beam_seas(tw1):
    """Starboard + port demihull loads = 0 (exact scattering reconstruction in beam seas)."""
    omega = _omega([0.3, 0.7, 1.2])
    strip, cases, forces, eta = motions.solve_cases(tw1, omega, [0.5 * np.pi], [0.0], 'none')
    hull = loads.hull_loads(strip, forces, cases, eta)
    scales = {'force_y': np.abs(hull['force_y']).max(),
              'moment_y': np.abs(hull['force_y']).max() * tw1.length_m}
    for name, scale in scales.items():
        assert np.all(np.abs(hull[name].sum(axis=1)) < 0.01 * scale), name


def test_pitch_connecting_moment_vanishes_in_head_seas(tw1):
    omega = _omega([0.3, 0.8])
    rao, names = motions.compute_responses(tw1, omega, np.radians([180.0, 135.0]), [0.6],
                                           model='none')
    index = names.index('pitch_connecting_moment')
    assert np.all(np.abs(rao[0, 0, index]) < 1e-9 * np.abs(rao[0, 1, index]).max())
    assert np.abs(rao[0, 1, index]).max() > 0.0


def test_following_seas_stay_bounded(tw1):
    """Waves crossing ω_e = 0 give finite motions of physical size (low-frequency hold)."""
    speed = 0.4 * np.sqrt(GRAVITY * tw1.length_m)
    omega = np.linspace(2.0, 7.0, 26)
    encounter = motions.encounter_frequency(omega, 0.0, speed, GRAVITY)
    assert encounter.min() < 0.0 < encounter.max()
    rao, _ = motions.compute_responses(tw1, omega, np.radians([0.0, 30.0]), [speed],
                                       model='none')
    assert np.all(np.isfinite(rao))
    assert np.abs(rao[0, :, 1]).max() < 3.0
    assert np.abs(rao[0, :, 0]).max() < 10.0


def test_station_convergence(tw1):
    omega = _omega([0.5, 1.0])
    beta = np.radians([150.0])
    results = []
    for count in (21, 41, 81):
        rao, _ = motions.compute_responses(tw1.with_stations(count), omega, beta, [0.6],
                                           model='none')
        results.append(rao[0, 0, :4])
    coarse = np.abs(results[0] - results[2]).max()
    fine = np.abs(results[1] - results[2]).max()
    assert fine < 0.5 * coarse
    assert fine < 0.02 * np.abs(results[2]).max()


def test_viscous_roll_damping_reduces_roll(tw1):
    from dataclasses import replace
    omega = _omega(np.linspace(0.2, 0.6, 9))
    plain = motions.beam_sea_motions(tw1, omega, 'none')
    damped = motions.beam_sea_motions(replace(tw1, viscous_roll_damping_fraction=0.1), omega,
                                      'none')
    assert np.abs(damped['roll']).max() < np.abs(plain['roll']).max()


def test_invalid_inputs_raise(tw1):
    with pytest.raises(ValueError, match='wave_frequency'):
        motions.compute_responses(tw1, [-1.0], [0.0], [0.0], model='none')
    with pytest.raises(ValueError, match='speed'):
        motions.compute_responses(tw1, [1.0], [0.0], [-1.0], model='none')
    with pytest.raises(ValueError, match='formulation'):
        motions.head_sea_motions(tw1, [1.0], 0.0, 'none', formulation='magic')


def test_frequency_table_resolves_the_sharp_resonance(tw1, monkeypatch):
    """Interpolating the K T table against solving at every ω_e, at TW1's Fn 0.1 peak."""
    from twinhull_ros.strip import section_table
    wave_length_over_l = np.linspace(0.45, 0.9, 46)
    omega = np.sqrt(2.0 * np.pi * GRAVITY / (wave_length_over_l * tw1.length_m))
    beta, speed = np.radians([180.0, 150.0]), [0.1 * np.sqrt(GRAVITY * tw1.length_m)]
    direct, _ = motions.compute_responses(tw1, omega, beta, speed, model='ohkusu')
    monkeypatch.setattr(section_table, 'EXACT_FREQUENCY_LIMIT', 0)
    errors = []
    for step in (section_table.TABLE_KT_STEP, 0.5 * section_table.TABLE_KT_STEP):
        monkeypatch.setattr(section_table, 'TABLE_KT_STEP', step)
        tabled, _ = motions.compute_responses(tw1, omega, beta, speed, model='ohkusu')
        scale = np.abs(direct).max(axis=(0, 1, 3))
        errors.append((np.abs(tabled - direct).max(axis=(0, 1, 3)) / scale).max())
    assert errors[0] < 0.03
    assert errors[1] < 0.5 * errors[0]


def test_full_scale_vessel_obeys_froude_scaling(tw1):
    """1:10 scale: motions equal at scaled frequency and speed; loads scale as ρ λ² / ρ λ³."""
    full = load_vessel(os.path.join(ROOT, 'config', 'vessels',
                                    'research_catamaran_40m.yaml')).with_stations(21)
    scale = 10.0
    omega = _omega([0.4, 0.9])
    beta = np.radians([150.0])
    model_rao, names = motions.compute_responses(tw1, omega, beta, [0.5], model='none')
    full_rao, _ = motions.compute_responses(full, omega / np.sqrt(scale), beta,
                                            [0.5 * np.sqrt(scale)], model='none')
    density = full.rho / tw1.rho
    factors = {'sway': 1.0, 'heave': 1.0, 'roll': 1 / scale, 'pitch': 1 / scale,
               'yaw': 1 / scale, 'vertical_shear_force': density * scale ** 2,
               'split_force': density * scale ** 2,
               'vertical_bending_moment': density * scale ** 3,
               'split_moment': density * scale ** 3,
               'pitch_connecting_moment': density * scale ** 3}
    for index, name in enumerate(names):
        assert np.allclose(full_rao[0, 0, index], factors[name] * model_rao[0, 0, index],
                           rtol=1e-6, atol=1e-9 * np.abs(full_rao[0, 0, index]).max()), name


def test_every_interaction_model_through_the_general_path(tw1):
    """Exact, ohkusu and none all run at speed and heading; the twin models differ from none."""
    coarse = tw1.with_stations(11)
    omega = _omega([0.5, 0.9])
    results = {}
    for model in ('exact', 'ohkusu', 'none'):
        rao, _ = motions.compute_responses(coarse, omega, np.radians([120.0]), [0.5],
                                           model=model)
        assert np.all(np.isfinite(rao)), model
        results[model] = rao
    heave = NAMES.index('heave')
    assert np.allclose(results['exact'][..., heave, :], results['ohkusu'][..., heave, :],
                       rtol=0.3)
    assert not np.allclose(results['exact'][..., heave, :], results['none'][..., heave, :],
                           rtol=0.1)


def test_paper_head_sea_formulation_long_wave_limits(tw1):
    wave_length_over_l = np.array([40.0, 160.0, 640.0])
    k = 2.0 * np.pi / (wave_length_over_l * tw1.length_m)
    for speed in (0.0, 0.626):
        paper = motions.head_sea_motions(tw1, np.sqrt(k * GRAVITY), speed, 'none')
        heave_error = np.abs(np.abs(paper['heave']) - 1.0)
        pitch_error = np.abs(np.abs(paper['pitch']) / k - 1.0)
        assert np.all(np.diff(heave_error) < 0) and heave_error[-1] < 2e-3, speed
        assert np.all(np.diff(pitch_error) < 0) and pitch_error[-1] < 5e-3, speed
        assert np.angle(paper['pitch'][-1]) == pytest.approx(-np.pi / 2, abs=0.02)


def test_vessel_file_section_options_reach_the_section_tables(tw1):
    """hydrodynamics.panels_per_demihull and .irregular_frequency_method set every table."""
    from dataclasses import replace

    from twinhull_ros.hydro.interaction import section_coefficients
    omega = _omega([0.6, 1.1])
    chosen = replace(tw1.with_stations(11), panels_per_demihull=32,
                     irregular_frequency_method='lid_dipoles')
    model = motions.strip_model(chosen)
    tables = motions.section_tables(model, omega, 'exact')
    direct = section_coefficients(model.contours[0], chosen.half_separation_m, omega, 'exact',
                                  rho=chosen.rho, gravity=chosen.gravity,
                                  panels_per_demihull=32,
                                  irregular_frequency_method='lid_dipoles')
    assert tables[0].panel_midpoints.shape[0] == 2 * 32
    expected = direct.added_mass + direct.damping / (1j * omega[:, None, None])
    np.testing.assert_allclose(tables[0].complex_added_mass, expected, rtol=1e-12)


def test_strip_default_method_and_unknown_method(tw1):
    """No method in the vessel file: the strip default; an unknown one: a clear error."""
    from dataclasses import replace
    assert motions.section_options(tw1) == (None, motions.STRIP_IRREGULAR_FREQUENCY_METHOD)
    wrong = replace(tw1, irregular_frequency_method='lid_magic')
    with pytest.raises(ValueError, match="hydrodynamics.irregular_frequency_method.*'auto'"):
        motions.compute_responses(wrong, _omega([0.5]), [0.0], [0.0])
