# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""Tests of the RAO database build: grids, mirror rule, progress and metadata."""

import math
from pathlib import Path
import types

import numpy as np
import pytest

from twinhull_ros.rao.build import build_database
from twinhull_ros.rao.build import full_circle_headings_deg
from twinhull_ros.rao.build import mirror_half_circle
from twinhull_ros.rao.build import MIRROR_SIGNS
from twinhull_ros.rao.database import load_database
from twinhull_ros.rao.database import LOAD_NAMES
from twinhull_ros.rao.database import MOTION_NAMES
from twinhull_ros.rao.database import save_database

NAMES = MOTION_NAMES + LOAD_NAMES
GRAVITY = 9.81
VESSEL = types.SimpleNamespace(name='synthetic', length_m=4.0, gravity=GRAVITY, rho=1000.0,
                               centre_of_gravity=np.array([0.0, 0.0, 0.0595]))
FREQUENCIES = np.linspace(2.0, 8.0, 7)


def analytic_compute(antisymmetric_heave=False):
    """
    Return a compute_responses replacement with port/starboard symmetric analytic RAOs.

    Every response is a wave-phase factor even in β times ``sin β`` when the mirror rule
    says it is antisymmetric; ``antisymmetric_heave`` breaks the rule for heave.
    """
    calls = []

    def compute(vessel, wave_frequency, heading, speed, *, model='exact', progress=None):
        calls.append({'heading': np.array(heading), 'speed': np.array(speed), 'model': model})
        report = progress if progress is not None else (lambda fraction, message: None)
        report(0.5, 'half way')
        wave_number = wave_frequency ** 2 / GRAVITY
        beta = np.asarray(heading)[None, :, None]
        phase = np.exp(-1j * wave_number[None, None, :] * vessel.length_m / 4 * np.cos(beta))
        amplitude = (1.0 + np.asarray(speed))[:, None, None] / (1.0 + wave_frequency)
        rao = np.empty((len(speed), len(heading), len(NAMES), len(wave_frequency)), complex)
        for index, name in enumerate(NAMES):
            odd = MIRROR_SIGNS[name] < 0 or (antisymmetric_heave and name == 'heave')
            rao[:, :, index] = phase * amplitude * (np.sin(beta) if odd else 1.0) * (index + 1)
        report(1.0, 'done')
        return rao, NAMES

    compute.calls = calls
    return compute


def test_heading_grids_half_and_full_circle():
    full, half = full_circle_headings_deg(np.arange(0, 181, 15))
    assert half and full.size == 24 and full[-1] == pytest.approx(345.0)
    full, half = full_circle_headings_deg(np.arange(0, 360, 30))
    assert not half and full.size == 12
    for bad in ([0, 15, 40], [10, 20, 30], [0, 90, 180, 200], [0, 180], [0, 7, 14]):
        with pytest.raises(ValueError):
            full_circle_headings_deg(bad)


def test_mirror_rule_signs():
    assert [name for name, sign in MIRROR_SIGNS.items() if sign < 0] == [
        'sway', 'roll', 'yaw', 'pitch_connecting_moment']
    assert set(MIRROR_SIGNS) == set(NAMES)


def test_mirror_maps_heading_to_its_image():
    half = np.arange(1, 6)[None, :, None, None] * np.ones((1, 5, 2, 1))
    full = mirror_half_circle(half.astype(complex), ('heave', 'roll'), 8)
    assert full.shape == (1, 8, 2, 1)
    np.testing.assert_array_equal(full[0, :, 0, 0].real, [1, 2, 3, 4, 5, 4, 3, 2])
    np.testing.assert_array_equal(full[0, :, 1, 0].real, [1, 2, 3, 4, 5, -4, -3, -2])
    with pytest.raises(ValueError, match='no mirror rule'):
        mirror_half_circle(half.astype(complex), ('heave', 'surge'), 8)


def test_mirrored_build_equals_direct_computation_of_every_heading():
    compute = analytic_compute()
    options = {'wave_frequency': FREQUENCIES, 'heading_deg': np.arange(0, 181, 30),
               'froude_numbers': [0.0, 0.2], 'compute': compute}
    mirrored = build_database(VESSEL, mirror=True, **options)
    direct = build_database(VESSEL, mirror=False, **options)
    assert compute.calls[0]['heading'].size == 7 and compute.calls[1]['heading'].size == 12
    assert np.max(compute.calls[0]['heading']) == pytest.approx(math.pi)
    np.testing.assert_allclose(mirrored.rao, direct.rao, rtol=1e-13, atol=1e-15)


def test_mirror_disagrees_when_a_response_breaks_the_rule():
    compute = analytic_compute(antisymmetric_heave=True)
    options = {'wave_frequency': FREQUENCIES, 'heading_deg': np.arange(0, 181, 30),
               'speed': [0.0], 'compute': compute}
    mirrored = build_database(VESSEL, mirror=True, **options)
    direct = build_database(VESSEL, mirror=False, **options)
    heave = NAMES.index('heave')
    assert not np.allclose(mirrored.rao[:, :, heave], direct.rao[:, :, heave])
    others = [index for index in range(len(NAMES)) if index != heave]
    np.testing.assert_allclose(mirrored.rao[:, :, others], direct.rao[:, :, others],
                               rtol=1e-13, atol=1e-15)


def test_build_reports_progress_and_writes_complete_metadata(tmp_path):
    messages = []
    database = build_database(VESSEL, wave_frequency=FREQUENCIES,
                              heading_deg=np.arange(0, 181, 45), froude_numbers=[0.0, 0.1],
                              model='ohkusu', progress=messages.append,
                              compute=analytic_compute())
    assert any('50.0 % half way' in message for message in messages)
    assert messages[0].startswith('building RAO database of synthetic (ohkusu)')
    assert messages[-1].startswith('built in')
    np.testing.assert_allclose(database.speed, [0.0, 0.1 * math.sqrt(GRAVITY * 4.0)])
    np.testing.assert_allclose(np.rad2deg(database.heading), np.arange(0, 360, 45))
    metadata = database.metadata
    assert metadata['interaction_model'] == 'ohkusu'
    assert metadata['vessel']['name'] == 'synthetic'
    assert metadata['vessel']['centre_of_gravity_m'] == [0.0, 0.0, 0.0595]
    assert metadata['build_options']['froude_numbers'] == pytest.approx([0.0, 0.1])
    assert metadata['build_options']['mirror'] is True
    path = tmp_path / 'built.npz'
    save_database(database, path)
    assert np.array_equal(load_database(path).rao, database.rao)


def test_speed_options_are_validated():
    with pytest.raises(ValueError, match='exactly one'):
        build_database(VESSEL, speed=[0.0], froude_numbers=[0.0],
                       compute=analytic_compute())
    with pytest.raises(ValueError, match='start at 0'):
        build_database(VESSEL, speed=[0.5, 1.0], compute=analytic_compute())


def test_wrong_shape_from_compute_is_reported():
    def compute(vessel, wave_frequency, heading, speed, *, model, progress):
        return np.zeros((1, 1, len(NAMES), 1), complex), NAMES
    with pytest.raises(ValueError, match='returned shape'):
        build_database(VESSEL, wave_frequency=FREQUENCIES, speed=[0.0], compute=compute)


TW1_FILE = Path(__file__).resolve().parents[1] / 'config' / 'vessels' / 'tw1.yaml'


def test_mirror_rule_holds_for_the_strip_theory():
    """The mirrored half circle equals H3's strip theory computed at every heading."""
    pytest.importorskip('twinhull_ros.strip.loads')
    motions = pytest.importorskip('twinhull_ros.strip.motions')
    from twinhull_ros.hull.vessel import load_vessel
    vessel = load_vessel(TW1_FILE).with_stations(7)
    omega = np.linspace(3.0, 9.0, 4)
    options = {'wave_frequency': omega, 'heading_deg': np.arange(0, 181, 60),
               'froude_numbers': [0.0, 0.2], 'compute': motions.compute_responses}
    mirrored = build_database(vessel, mirror=True, **options)
    direct = build_database(vessel, mirror=False, **options)
    for index, name in enumerate(mirrored.response_names):
        scale = np.max(np.abs(direct.rao[:, :, index]))
        assert scale > 0.0, name
        np.testing.assert_allclose(mirrored.rao[:, :, index], direct.rao[:, :, index],
                                   rtol=0.0, atol=1e-9 * scale, err_msg=name)


def test_metadata_records_the_section_solver_options():
    """The build records the panels and irregular-frequency method the tables used."""
    from dataclasses import replace

    from twinhull_ros.hull.vessel import load_vessel
    vessel = load_vessel(Path(__file__).resolve().parents[1] / 'config' / 'vessels' / 'tw1.yaml')
    default = build_database(vessel, wave_frequency=FREQUENCIES, speed=[0.0],
                             compute=analytic_compute())
    assert default.metadata['build_options']['section_solver'] == {
        'panels_per_demihull': 48, 'irregular_frequency_method': 'lid_rows'}
    chosen = build_database(replace(vessel, panels_per_demihull=64,
                                    irregular_frequency_method='auto'),
                            wave_frequency=FREQUENCIES, speed=[0.0], compute=analytic_compute())
    assert chosen.metadata['build_options']['section_solver'] == {
        'panels_per_demihull': 64, 'irregular_frequency_method': 'auto'}
    assert chosen.metadata['vessel']['irregular_frequency_method'] == 'auto'
    # A stand-in vessel without section solves records none.
    assert build_database(VESSEL, wave_frequency=FREQUENCIES, speed=[0.0],
                          compute=analytic_compute()).metadata['build_options'][
        'section_solver'] is None
