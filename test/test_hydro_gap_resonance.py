# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""
Sharp gap resonances of twin sections with the default ``'auto'`` and with ``'lid_dipoles'``.

Regression for docs/validation.md check 6b: with the interior lid written as extra
least-squares rows (``'lid_rows'``), the damping peaks of sharp gap resonances collapse
(TW2 sway at K T 1.119 to 20 % of its height, heave at K T 2.114 to 3e-5) and break the
energy identity by 30-80 %. The square extended system with lid dipoles keeps them: a
converged peak satisfies the energy identity and hardly moves when the panels are doubled.
``'auto'`` (the default) finds those frequencies by the conservation identities and solves
them with lid dipoles. Also: the option reaches the solver through ``section_coefficients``
and the CLI.
"""

import csv
import dataclasses
import io

import numpy as np
import pytest

from twinhull_ros.cli import main
from twinhull_ros.cli.section_command import COLUMNS
from twinhull_ros.hull import sections
from twinhull_ros.hydro import section_solver
from twinhull_ros.hydro.coefficients import HEAVE, SWAY
from twinhull_ros.hydro.interaction import (
    clear_cache, isolated_hulls_coefficients, section_coefficients, wave_interaction_coefficients)
from twinhull_ros.hydro.section_solver import (
    conservation_errors, IRREGULAR_FREQUENCY_METHODS, solve_section)

RHO = 1000.0
GRAVITY = 9.81

ENERGY_LIMIT = 2e-2
"""Largest |B - ρ g² (|a+|² + |a-|²) / (2 ω³)| / B at the damping peak."""

WINDOW_HALF_WIDTH_KT = 0.01
"""Half width of the K T window scanned round each resonance (as validation check 6b)."""

WINDOW_POINTS = 41
"""Frequencies per zoom step."""

ZOOMS = 3
"""Zoom steps, each onto four grid steps round the damping peak."""

TW_DEMIHULL = sections.superellipse(0.18, 0.18)
"""The TW demihull midship section (ohkusu_models.md), draft T = 0.18 m."""

TW2_HALF_SEPARATION_M = 0.45
"""TW2: 2P/T = 5."""

GAP_RESONANCES = {
    # label: (demihull, P [m], draft [m], mode, K T of the peak, peak tolerance)
    'TW2 sway': (TW_DEMIHULL, TW2_HALF_SEPARATION_M, 0.18, SWAY, 1.119, 0.05),
    'TW2 heave': (TW_DEMIHULL, TW2_HALF_SEPARATION_M, 0.18, HEAVE, 2.114, 0.1),
    'semicircles 2P/T=5 heave': (sections.semicircle(1.0), 2.5, 1.0, HEAVE, 2.163, 0.05),
}
"""Sharp gap resonances; the tolerance is on the peak relative to twice the panels."""

GAP_METHODS = ('auto', 'lid_dipoles')
"""The irregular-frequency methods that must get the gap resonances right."""

TW2_SWAY_WINDOW_KT = (1.11, 1.13)
"""K T band through the TW2 sway gap resonance where the two methods differ."""

CSV_RELATIVE_TOLERANCE = 1e-7
"""The CLI prints 8 significant digits."""

ROUND_OFF = 1e-9
"""Relative difference between solves of the same frequency in different batches."""


def _damping_peak(demihull, half_separation, draft, mode, centre_kt, method, panels=None):
    """Return (peak B_jj, energy-identity error there) by zooming onto the peak."""
    low, high = centre_kt - WINDOW_HALF_WIDTH_KT, centre_kt + WINDOW_HALF_WIDTH_KT
    for _ in range(ZOOMS):
        kt = np.linspace(low, high, WINDOW_POINTS)
        result = solve_section(demihull, np.sqrt(kt / draft * GRAVITY), rho=RHO,
                               gravity=GRAVITY, half_separation_m=half_separation,
                               panels_per_demihull=panels, irregular_frequency_method=method)
        damping = result.damping[:, mode, mode]
        peak = int(np.argmax(damping))
        step = kt[1] - kt[0]
        low, high = kt[peak] - 2.0 * step, kt[peak] + 2.0 * step
    far = result.far_field_amplitude[peak, mode]
    radiated = RHO * GRAVITY ** 2 * np.sum(np.abs(far) ** 2) / (2.0 * result.omega[peak] ** 3)
    return damping[peak], abs(damping[peak] - radiated) / damping[peak]


@pytest.mark.parametrize('method', GAP_METHODS)
@pytest.mark.parametrize('label', sorted(GAP_RESONANCES))
def test_gap_resonance_energy_identity_and_convergence(label, method):
    """At the default resolution: energy identity within 2 %, peak near the 2x-panel one."""
    demihull, half_separation, draft, mode, centre, tolerance = GAP_RESONANCES[label]
    peak, energy_error = _damping_peak(demihull, half_separation, draft, mode, centre, method)
    fine_peak, fine_energy_error = _damping_peak(
        demihull, half_separation, draft, mode, centre, method,
        panels=2 * sections.DEFAULT_PANELS_PER_DEMIHULL)
    assert energy_error < ENERGY_LIMIT
    assert fine_energy_error < ENERGY_LIMIT
    assert abs(peak - fine_peak) < tolerance * fine_peak


def test_lid_rows_spoil_the_tw2_sway_gap_resonance():
    """The same check sees the default method's problem (docs/validation.md 6b)."""
    demihull, half_separation, draft, mode, centre, _ = GAP_RESONANCES['TW2 sway']
    _, energy_error = _damping_peak(demihull, half_separation, draft, mode, centre,
                                    'lid_rows')
    assert energy_error > ENERGY_LIMIT


def _tw2_sway_window(count=4):
    """Return (K T, ω) of a few frequencies through the TW2 sway gap resonance."""
    kt = np.linspace(*TW2_SWAY_WINDOW_KT, count)
    return kt, np.sqrt(kt / TW_DEMIHULL.draft_m * GRAVITY)


def test_section_coefficients_pass_the_method_to_the_exact_solver():
    """'exact' with any method equals solve_section with it; the lid methods differ."""
    _, omega = _tw2_sway_window()
    results = {}
    for method in IRREGULAR_FREQUENCY_METHODS:
        via_model = section_coefficients(TW_DEMIHULL, TW2_HALF_SEPARATION_M, omega, 'exact',
                                         rho=RHO, gravity=GRAVITY,
                                         irregular_frequency_method=method)
        direct = solve_section(TW_DEMIHULL, omega, half_separation_m=TW2_HALF_SEPARATION_M,
                               rho=RHO, gravity=GRAVITY, irregular_frequency_method=method)
        np.testing.assert_array_equal(via_model.damping, direct.damping)
        np.testing.assert_array_equal(via_model.exciting_force, direct.exciting_force)
        results[method] = via_model.damping[:, SWAY, SWAY]
    default = section_coefficients(TW_DEMIHULL, TW2_HALF_SEPARATION_M, omega, 'exact',
                                   rho=RHO, gravity=GRAVITY)
    np.testing.assert_array_equal(default.damping[:, SWAY, SWAY], results['auto'])
    assert np.max(np.abs(results['lid_dipoles'] - results['lid_rows'])) > (
        0.1 * np.max(results['lid_dipoles']))


def test_cli_irregular_method_reaches_the_solver(capsys):
    """``--irregular-method lid_dipoles`` prints the lid-dipole damping, not the default's."""
    kt, omega = _tw2_sway_window()
    arguments = ['section', '--shape', 'superellipse', '--spacing-ratio', '5',
                 '--kt-min', str(TW2_SWAY_WINDOW_KT[0]), '--kt-max', str(TW2_SWAY_WINDOW_KT[1]),
                 '--count', str(kt.size)]
    column = [name for name, _ in COLUMNS].index('B_sway')
    area = 2.0 * TW_DEMIHULL.area_m2
    for method in IRREGULAR_FREQUENCY_METHODS:
        assert main(arguments + ['--irregular-method', method]) == 0
        captured = capsys.readouterr()
        assert f'irregular-frequency method {method}' in captured.err
        rows = list(csv.reader(io.StringIO(captured.out)))[1:]
        printed = np.array([float(row[column]) for row in rows])
        solved = solve_section(TW_DEMIHULL, omega, half_separation_m=TW2_HALF_SEPARATION_M,
                               rho=RHO, gravity=GRAVITY, irregular_frequency_method=method)
        expected = solved.damping[:, SWAY, SWAY] / (RHO * area * omega)
        np.testing.assert_allclose(printed, expected, rtol=CSV_RELATIVE_TOLERANCE)


def test_cli_rejects_an_unknown_method(capsys):
    """The parser refuses a method that does not exist (exit status 2)."""
    with pytest.raises(SystemExit) as exit_info:
        main(['section', '--spacing-ratio', '5', '--irregular-method', 'lid_magic'])
    assert exit_info.value.code == 2
    assert 'lid_magic' in capsys.readouterr().err


def test_unknown_method_name_is_a_clear_value_error():
    """solve_section and section_coefficients name the valid methods."""
    _, omega = _tw2_sway_window(count=1)
    with pytest.raises(ValueError, match="'lid_rows', 'lid_dipoles'"):
        solve_section(TW_DEMIHULL, omega, irregular_frequency_method='lid')
    with pytest.raises(ValueError, match='irregular_frequency_method'):
        section_coefficients(TW_DEMIHULL, TW2_HALF_SEPARATION_M, omega, 'exact',
                             irregular_frequency_method=None)


@pytest.mark.parametrize('model', ['ohkusu', 'none'])
def test_non_exact_models_apply_the_method_to_their_single_demihull(model):
    """'ohkusu' and 'none' build on the single-demihull solve with the method asked for."""
    _, omega = _tw2_sway_window(count=2)
    clear_cache()
    built = {method: section_coefficients(TW_DEMIHULL, TW2_HALF_SEPARATION_M, omega, model,
                                          rho=RHO, gravity=GRAVITY,
                                          irregular_frequency_method=method)
             for method in ('lid_rows', 'lid_dipoles')}
    combine = {'ohkusu': wave_interaction_coefficients, 'none': isolated_hulls_coefficients}
    for method, coefficients in built.items():
        single = solve_section(TW_DEMIHULL, omega, rho=RHO, gravity=GRAVITY,
                               irregular_frequency_method=method)
        expected = combine[model](single, TW2_HALF_SEPARATION_M, np.zeros(2))
        np.testing.assert_allclose(coefficients.damping, expected.damping, rtol=1e-12,
                                   atol=1e-12 * np.abs(expected.damping).max())
    assert not np.array_equal(built['lid_rows'].added_mass, built['lid_dipoles'].added_mass)


def test_no_removal_ignores_the_method():
    """remove_irregular=False means no lid at all, whatever the method."""
    _, omega = _tw2_sway_window()
    without = [solve_section(TW_DEMIHULL, omega, half_separation_m=TW2_HALF_SEPARATION_M,
                             remove_irregular=False, irregular_frequency_method=method)
               for method in ('lid_rows', 'lid_dipoles')]
    np.testing.assert_array_equal(without[0].damping, without[1].damping)
    np.testing.assert_array_equal(without[0].added_mass, without[1].added_mass)


def test_auto_solves_the_gap_resonance_with_lid_dipoles():
    """Through the TW2 sway resonance 'auto' gives the lid-dipole result, not the lid rows'."""
    _, omega = _tw2_sway_window(count=9)
    solved = {method: solve_section(TW_DEMIHULL, omega, half_separation_m=TW2_HALF_SEPARATION_M,
                                    rho=RHO, gravity=GRAVITY, irregular_frequency_method=method)
              for method in IRREGULAR_FREQUENCY_METHODS}
    rows_error = conservation_errors(solved['lid_rows'])
    suspect = rows_error > section_solver.CONSERVATION_LIMIT
    assert np.count_nonzero(suspect) >= 3
    auto, dipoles = solved['auto'], solved['lid_dipoles']
    # The second solve takes only the suspect frequencies: equal to round-off.
    for name in ('damping', 'exciting_force'):
        scale = np.abs(getattr(dipoles, name)).max()
        np.testing.assert_allclose(getattr(auto, name)[suspect],
                                   getattr(dipoles, name)[suspect],
                                   rtol=ROUND_OFF, atol=ROUND_OFF * scale)
    np.testing.assert_array_equal(auto.damping[~suspect], solved['lid_rows'].damping[~suspect])
    assert np.all(conservation_errors(auto) < section_solver.CONSERVATION_LIMIT)


def test_auto_keeps_lid_rows_where_they_conserve_energy():
    """On TW1 over K T 0.2-2.2 nothing is suspect: 'auto' is 'lid_rows' bit for bit."""
    omega = np.sqrt(np.linspace(0.2, 2.2, 21) / TW_DEMIHULL.draft_m * GRAVITY)
    auto, rows = (solve_section(TW_DEMIHULL, omega, half_separation_m=0.27, rho=RHO,
                                gravity=GRAVITY, irregular_frequency_method=method)
                  for method in ('auto', 'lid_rows'))
    assert np.all(conservation_errors(rows) < section_solver.CONSERVATION_LIMIT)
    np.testing.assert_array_equal(auto.added_mass, rows.added_mass)
    np.testing.assert_array_equal(auto.hull_exciting_force, rows.hull_exciting_force)


def test_auto_decides_each_frequency_on_its_own():
    """One frequency solved alone gives what it gives among many (no cross-frequency scale)."""
    _, omega = _tw2_sway_window(count=9)
    together = solve_section(TW_DEMIHULL, omega, half_separation_m=TW2_HALF_SEPARATION_M,
                             rho=RHO, gravity=GRAVITY)
    for index in (0, 4, 8):
        alone = solve_section(TW_DEMIHULL, omega[index:index + 1],
                              half_separation_m=TW2_HALF_SEPARATION_M, rho=RHO, gravity=GRAVITY)
        np.testing.assert_allclose(alone.damping[0], together.damping[index],
                                   rtol=ROUND_OFF, atol=ROUND_OFF * np.abs(together.damping).max())


def test_conservation_errors_see_a_broken_identity():
    """The check itself: a solution with its damping halved fails by 50 %."""
    _, omega = _tw2_sway_window(count=1)
    solved = solve_section(TW_DEMIHULL, omega, half_separation_m=0.27, rho=RHO, gravity=GRAVITY)
    assert conservation_errors(solved)[0] < 0.01
    broken = dataclasses.replace(solved, damping=0.5 * solved.damping)
    assert conservation_errors(broken)[0] == pytest.approx(0.5, rel=0.05)
