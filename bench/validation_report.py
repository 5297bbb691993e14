# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""
Print the validation figures of twinhull_ros as plain-text tables (docs/validation.md).

Every number comes from the public APIs (``hull``, ``hydro.section_solver``,
``hydro.interaction``, ``strip.motions``); the half-immersed circle is compared with the
multipole reference the tests use (``test/reference/ursell_multipole.py``, imported).

Checks, in order:

1. semicircle R = T: heave and sway added mass, damping and far field vs Ursell (1949);
2. energy identity B_jj = ρ g² (|a+|² + |a-|²) / (2 ω³);
3. exciting force by pressure integration vs the Haskind relation (amplitude, phase);
4. energy of the fixed section's scattering, |R|² + |T|² - 1;
5. panel convergence of the TW demihull section, single and twin (2P = 0.54, 0.90 m);
6. irregular frequencies through K T 1.4-2.2 with and without the interior lid;
7. twin semicircles 2P/T = 3, 5: heave damping zeros, negative added-mass bands, exact vs
   ohkusu; ohkusu -> exact as 2P/T = 10, 20;
8. hydrostatics of TW1/TW2 vs Table 1 (shared/reference/ohkusu_models.md);
9. the paper's findings (beam and head seas) with this code's numbers;
10. long-wave limits.

BLAS runs single-threaded unless OPENBLAS_NUM_THREADS is set. Run from the repository
root::

    python bench/validation_report.py [--quick]
"""

import argparse
import os
import sys
import time

os.environ.setdefault('OPENBLAS_NUM_THREADS', '1')

import numpy as np  # noqa: E402

REPOSITORY = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, REPOSITORY)
# The multipole reference lives with the tests (``test/reference``), imported as the tests do.
sys.path.insert(1, os.path.join(REPOSITORY, 'test'))

from reference.ursell_multipole import ursell_coefficients  # noqa: E402

from twinhull_ros.hull import sections  # noqa: E402
from twinhull_ros.hull.hydrostatics import vessel_hydrostatics  # noqa: E402
from twinhull_ros.hull.vessel import load_vessel  # noqa: E402
from twinhull_ros.hydro.coefficients import HEAVE, ROLL, SWAY, TOWARDS_PORT  # noqa: E402
from twinhull_ros.hydro.interaction import section_coefficients  # noqa: E402
from twinhull_ros.hydro.section_solver import solve_section  # noqa: E402
from twinhull_ros.strip import motions  # noqa: E402

RHO = 1000.0
"""Fresh-water density of the models [kg/m³]."""

GRAVITY = 9.81
"""[m/s²]."""

RADIUS_M = 1.0
"""Radius of the half-immersed circle (R = T) [m]."""

TW_DRAFT_M = 0.18
"""Draft T of the TW demihull [m]."""

TW_HALF_SEPARATIONS_M = {'TW1': 0.27, 'TW2': 0.45}
"""P [m] of TW1 (2P = 0.54 m, 2P/T = 3) and TW2 (2P = 0.90 m, 2P/T = 5)."""

MODE_NAMES = {SWAY: 'sway', HEAVE: 'heave', ROLL: 'roll'}

URSELL_TOLERANCE = 5e-3
"""Relative agreement with Ursell that test_hydro_single_section.py asserts."""

SIGNIFICANT_FRACTION = 1e-2
"""Force entries below this fraction of their mode's largest are left out of phase errors."""

IRREGULAR_BAND_KT = (1.4, 2.2)
"""K T band of the TW demihull's first irregular frequency (DESIGN.md: near 1.7)."""

TABLE_1 = {
    'single hull': {'volume_m3': 0.207, 'gm_over_t': None},
    'TW1': {'volume_m3': 0.414, 'gm_over_t': 1.950},
    'TW2': {'volume_m3': 0.414, 'gm_over_t': 6.272},
}
"""Ohkusu & Takaki's Table 1 (displacement volume, GM/T)."""

SHARED_FORM = {'cb': 0.8034, 'cw': 0.8667, 'kb_over_t': 0.5285,
               'gm_over_t': {'TW1': 1.944, 'TW2': 6.259}}
"""What ohkusu_models.md says the shared form gives by direct integration."""

RESONANCE_WINDOW_LAMBDA_OVER_L = 1.5
"""Head-sea heave peaks are looked for at λ/L up to this (the resonance region)."""

LARGE_RATIO = 1.5
"""A catamaran/single-hull heave peak ratio above this (or below its inverse) is 'large'."""

VESSEL_FILES = {'single hull': 'single_hull', 'TW1': 'tw1', 'TW2': 'tw2'}


def _omega(kt, length_m):
    """Circular frequency [rad/s] of the deep-water wave number K = kt / length."""
    return np.sqrt(np.asarray(kt, dtype=float) / length_m * GRAVITY)


def _vessel(label):
    path = os.path.join(REPOSITORY, 'config', 'vessels', f'{VESSEL_FILES[label]}.yaml')
    return load_vessel(path)


def _tw_demihull():
    """Midship section of the shared TW demihull, from the TW1 vessel file's hull form."""
    return _vessel('TW1').hull_form.contour(0.0)


def _print_table(title, header, rows, note=None):
    """Print a plain-text table: title, header, one line per row (strings or numbers)."""
    cells = [[_format(value) for value in row] for row in rows]
    widths = [max([len(h)] + [len(r[i]) for r in cells]) for i, h in enumerate(header)]
    print()
    print(title)
    print('  '.join(h.rjust(w) for h, w in zip(header, widths)))
    print('  '.join('-' * w for w in widths))
    for row in cells:
        print('  '.join(c.rjust(w) for c, w in zip(row, widths)))
    if note:
        print(note)


def _format(value):
    if isinstance(value, str):
        return value
    if value is None:
        return '-'
    if isinstance(value, (int, np.integer)):
        return str(value)
    magnitude = abs(value)
    if magnitude != 0.0 and (magnitude < 1e-3 or magnitude >= 1e5):
        return f'{value:.2e}'
    return f'{value:.4f}'


def _radiated_damping(coefficients):
    """B_jj from the far field, ρ g² (|a+|² + |a-|²) / (2 ω³), shape (F, 3)."""
    a = coefficients.far_field_amplitude
    energy = np.abs(a[..., 0]) ** 2 + np.abs(a[..., 1]) ** 2
    return coefficients.rho * coefficients.gravity ** 2 * energy / (
        2.0 * coefficients.omega[:, None] ** 3)


# 1. Ursell ---------------------------------------------------------------------------------

def ursell_check(quick):
    """Semicircle R = T vs Ursell's multipoles over K R 0.05-2.5, heave and sway."""
    kr = np.array([0.05, 0.1, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 2.0, 2.5])
    if quick:
        kr = kr[::2]
    half_area = 0.5 * np.pi * RADIUS_M ** 2
    omega = _omega(kr, RADIUS_M)
    panel_counts = (48,) if quick else (48, 96)
    summary = []
    for panels in panel_counts:
        result = solve_section(sections.semicircle(RADIUS_M), omega, rho=RHO, gravity=GRAVITY,
                               panels_per_demihull=panels)
        for mode, index in (('heave', HEAVE), ('sway', SWAY)):
            rows = []
            worst = np.zeros(3)
            for f, value in enumerate(kr):
                added, damping, far = ursell_coefficients(RADIUS_M, value, mode, RHO, GRAVITY)
                a = result.added_mass[f, index, index]
                b = result.damping[f, index, index]
                wave = abs(result.far_field_amplitude[f, index, 0])
                errors = np.array([a / added - 1.0, b / damping - 1.0, wave / abs(far[0]) - 1.0])
                worst = np.maximum(worst, np.abs(errors))
                rows.append([value, added / (RHO * half_area), a / (RHO * half_area),
                             errors[0], damping / (RHO * omega[f] * half_area),
                             b / (RHO * omega[f] * half_area), errors[1], errors[2]])
            if panels == panel_counts[0]:
                _print_table(
                    f'1. Semicircle R = T, {mode}, {panels} panels, vs Ursell (multipoles)',
                    ['KR', 'A/(ρS) Ursell', 'A/(ρS) code', 'rel err', 'B/(ρωS) Ursell',
                     'B/(ρωS) code', 'rel err', '|a| rel err'], rows,
                    'S = πR²/2 (immersed area).')
            summary.append([mode, panels, worst[0], worst[1], worst[2], URSELL_TOLERANCE])
    _print_table('1. Largest |relative error| against Ursell over the K R grid',
                 ['mode', 'panels', 'added mass', 'damping', 'far field', 'test claim'], summary)


# 2-4. Identities ------------------------------------------------------------------------

def _identity_sections(quick):
    """(label, contour, P or None, panel counts) of the identity checks."""
    counts = (48,) if quick else (48, 96, 192)
    tw = _tw_demihull()
    return [('semicircle R=T', sections.semicircle(RADIUS_M), None, RADIUS_M, counts),
            ('TW demihull', tw, None, TW_DRAFT_M, counts),
            ('TW1 twin 2P=0.54', tw, TW_HALF_SEPARATIONS_M['TW1'], TW_DRAFT_M, counts),
            ('TW2 twin 2P=0.90', tw, TW_HALF_SEPARATIONS_M['TW2'], TW_DRAFT_M, counts)]


def _phase_error_deg(haskind, pressure):
    """Largest |arg(H/P)| [deg] over entries larger than ``SIGNIFICANT_FRACTION`` of the max."""
    big = np.abs(pressure) > SIGNIFICANT_FRACTION * np.abs(pressure).max()
    if not np.any(big):
        return None
    return float(np.degrees(np.abs(np.angle(haskind[big] / pressure[big]))).max())


def identity_checks(quick):
    """Energy identity, Haskind vs pressure, |R|² + |T|² - 1 for single and twin sections."""
    kt = np.linspace(0.1, 3.0, 12 if quick else 30)
    energy_rows, haskind_rows, scattering_rows = [], [], []
    for label, contour, half_separation, length, counts in _identity_sections(quick):
        omega = _omega(kt, length)
        for panels in counts:
            # A reference point off the waterline makes the roll moments non-trivial.
            result = solve_section(contour, omega, half_separation_m=half_separation, rho=RHO,
                                   gravity=GRAVITY, reference_point=(0.0, -0.1 * length),
                                   panels_per_demihull=panels)
            diagonal = np.diagonal(result.damping, axis1=1, axis2=2)
            radiated = _radiated_damping(result)
            row = [label, panels]
            for mode in (SWAY, HEAVE, ROLL):
                scale = np.abs(diagonal[:, mode]).max()
                row.append(float(np.abs(diagonal[:, mode] - radiated[:, mode]).max() / scale))
            energy_rows.append(row)
            row = [label, panels]
            for mode in (SWAY, HEAVE, ROLL):
                pressure = result.exciting_force[:, mode, :]
                haskind = result.exciting_force_haskind[:, mode, :]
                scale = np.abs(pressure).max()
                row.append(float(np.abs(haskind - pressure).max() / scale))
                row.append(_phase_error_deg(haskind, pressure))
            haskind_rows.append(row)
            balance = np.abs(result.reflection) ** 2 + np.abs(result.transmission) ** 2 - 1.0
            scattering_rows.append([label, panels, float(np.abs(balance).max())])
    fine_step = 0.01 if quick else 0.002
    fine_kt = np.arange(0.1, 3.0, fine_step)
    tw = _tw_demihull()
    for label, half_separation in TW_HALF_SEPARATIONS_M.items():
        for remove in (True, False):
            result = solve_section(tw, _omega(fine_kt, TW_DRAFT_M),
                                   half_separation_m=half_separation, rho=RHO, gravity=GRAVITY,
                                   remove_irregular=remove)
            balance = np.abs(np.abs(result.reflection) ** 2
                             + np.abs(result.transmission) ** 2 - 1.0).max(axis=1)
            worst = int(np.argmax(balance))
            scattering_rows.append([f'{label} twin, KT step {fine_step}, lid {_yes(remove)}',
                                    sections.DEFAULT_PANELS_PER_DEMIHULL,
                                    f'{balance[worst]:.4f} at KT {fine_kt[worst]:.3f}'])
    span = f'K T {kt[0]:.1f}-{kt[-1]:.1f} ({kt.size} frequencies, T = draft)'
    _print_table(f'2. Energy identity: max |B_jj - ρg²(|a+|²+|a-|²)/(2ω³)| / max B_jj, {span}',
                 ['section', 'panels', 'sway', 'heave', 'roll'], energy_rows,
                 'Roll about (0, -0.1 T). Test claim: 1e-3 (semicircle 160 panels, TW 160).')
    _print_table(f'3. Haskind vs pressure exciting force, {span}',
                 ['section', 'panels', 'sway |ΔF|/max', 'phase deg', 'heave |ΔF|/max',
                  'phase deg', 'roll |ΔF|/max', 'phase deg'], haskind_rows,
                 'Phase: largest |arg(F_Haskind/F_pressure)| where |F| > 1 % of the mode max.'
                 ' Test claim: |ΔF|/max < 5e-3.')
    _print_table(f'4. Scattering energy: max ||R|² + |T|² - 1|, {span}',
                 ['section', 'panels', 'max error'], scattering_rows)


# 5. Panel convergence -------------------------------------------------------------------

CONVERGENCE_QUANTITIES = (('A22', 'added_mass', SWAY), ('B22', 'damping', SWAY),
                          ('A33', 'added_mass', HEAVE), ('B33', 'damping', HEAVE),
                          ('A44', 'added_mass', ROLL), ('B44', 'damping', ROLL))


def panel_convergence(quick):
    """Difference to the finest panelling, per coefficient, TW demihull single and twin."""
    counts = (24, 48, 96) if quick else (24, 48, 96, 192, 384)
    kt = np.linspace(0.1, 3.0, 12 if quick else 30)
    omega = _omega(kt, TW_DRAFT_M)
    tw = _tw_demihull()
    for label, half_separation in (('TW demihull single', None),
                                   ('TW1 twin 2P = 0.54 m', TW_HALF_SEPARATIONS_M['TW1']),
                                   ('TW2 twin 2P = 0.90 m', TW_HALF_SEPARATIONS_M['TW2'])):
        results = {n: solve_section(tw, omega, half_separation_m=half_separation, rho=RHO,
                                    gravity=GRAVITY, panels_per_demihull=n) for n in counts}
        finest = results[counts[-1]]
        rows = []
        for n in counts[:-1]:
            row = [n]
            for _, field, mode in CONVERGENCE_QUANTITIES:
                reference = getattr(finest, field)[:, mode, mode]
                value = getattr(results[n], field)[:, mode, mode]
                row.append(float(np.abs(value - reference).max() / np.abs(reference).max()))
            rows.append(row)
        _print_table(
            f'5. Panel convergence, {label}: max |q(N) - q({counts[-1]})| / max |q({counts[-1]})|'
            f' over K T 0.1-3.0',
            ['panels/demihull'] + [name for name, _, _ in CONVERGENCE_QUANTITIES], rows,
            'Roll about O (0, 0). Each doubling should cut the difference ~4x (2nd order).')


# 6. Irregular frequencies ---------------------------------------------------------------

def _roughness(values):
    """Largest |second difference| / max |value|, and its index (a spike shows up here)."""
    second = np.abs(np.diff(values, 2))
    index = int(np.argmax(second))
    return float(second[index] / np.abs(values).max()), index + 1


def irregular_frequencies(quick):
    """Smoothness of the coefficients through K T 1.4-2.2, with and without removal."""
    step = 0.02 if quick else 0.004
    kt = np.arange(IRREGULAR_BAND_KT[0], IRREGULAR_BAND_KT[1] + 0.5 * step, step)
    omega = _omega(kt, TW_DRAFT_M)
    tw = _tw_demihull()
    rows = []
    for label, half_separation in (('TW demihull single', None),
                                   ('TW1 twin', TW_HALF_SEPARATIONS_M['TW1'])):
        for remove in (True, False):
            result = solve_section(tw, omega, half_separation_m=half_separation, rho=RHO,
                                   gravity=GRAVITY, remove_irregular=remove)
            row = [label, 'yes' if remove else 'no']
            for field, mode in (('added_mass', HEAVE), ('damping', HEAVE),
                                ('added_mass', SWAY), ('damping', SWAY)):
                roughness, index = _roughness(getattr(result, field)[:, mode, mode])
                row += [roughness, kt[index]]
            pressure = result.exciting_force[:, HEAVE, TOWARDS_PORT]
            haskind = result.exciting_force_haskind[:, HEAVE, TOWARDS_PORT]
            row.append(float(np.abs(haskind - pressure).max() / np.abs(pressure).max()))
            rows.append(row)
    _print_table(
        f'6. Irregular frequencies, K T {kt[0]:.2f}-{kt[-1]:.2f} step {step}: roughness '
        '= max |Δ²q| / max |q| (and the K T where it is largest)',
        ['section', 'removal', 'A33', 'at KT', 'B33', 'at KT', 'A22', 'at KT', 'B22', 'at KT',
         'heave Haskind-pressure'], rows,
        f'A smooth curve sampled at step {step} gives Δ²q/q ~ (step·scale)², i.e. < ~1e-3.')


GAP_RESONANCES = (
    ('TW2 twin sway', 'tw', TW_HALF_SEPARATIONS_M['TW2'], TW_DRAFT_M, SWAY, 1.119),
    ('TW2 twin heave', 'tw', TW_HALF_SEPARATIONS_M['TW2'], TW_DRAFT_M, HEAVE, 2.114),
    ('semicircles 2P/T=5 heave', 'circle', 2.5 * RADIUS_M, RADIUS_M, HEAVE, 2.163),
    ('semicircles 2P/T=10 heave', 'circle', 5.0 * RADIUS_M, RADIUS_M, HEAVE, 1.605),
)
"""Sharp gap resonances (K T of the damping peak, found by a K T step 0.002 scan)."""

GAP_RESONANCE_HALF_WIDTH_KT = 0.01
"""Half width of the K T window scanned round each gap resonance."""


GAP_RESONANCE_POINTS = 81
"""Frequencies per zoom step round a gap resonance."""

GAP_RESONANCE_ZOOMS = 3
"""Zoom steps: each narrows the window to four grid steps round the damping peak."""

GAP_RESONANCE_METHODS = ('auto', 'lid_rows', 'lid_dipoles', None)
"""Irregular-frequency methods compared at the gap resonances (None: no lid)."""


def _peak_by_zoom(solve, centre, mode):
    """Zoom onto the damping peak of ``solve(kt)``; return (peak B, K T, energy error there)."""
    low = centre - GAP_RESONANCE_HALF_WIDTH_KT
    high = centre + GAP_RESONANCE_HALF_WIDTH_KT
    for _ in range(GAP_RESONANCE_ZOOMS):
        kt = np.linspace(low, high, GAP_RESONANCE_POINTS)
        result = solve(kt)
        damping = result.damping[:, mode, mode]
        peak = int(np.argmax(damping))
        step = kt[1] - kt[0]
        low, high = kt[peak] - 2.0 * step, kt[peak] + 2.0 * step
    radiated = _radiated_damping(result)[peak, mode]
    energy_error = abs(damping[peak] - radiated) / damping[peak]
    return float(damping[peak]), float(kt[peak]), float(energy_error)


def gap_resonances(quick):
    """Peak damping and energy identity at sharp gap resonances, lid on and off, vs ohkusu."""
    counts = (48,) if quick else (48, 96, 192)
    rows = []
    for label, shape, half_separation, length, mode, centre in GAP_RESONANCES:
        contour = _tw_demihull() if shape == 'tw' else sections.semicircle(RADIUS_M)

        def ohkusu(kt):
            return section_coefficients(contour, half_separation, _omega(kt, length), 'ohkusu',
                                        rho=RHO, gravity=GRAVITY)
        ohkusu_peak, ohkusu_kt, _ = _peak_by_zoom(ohkusu, centre, mode)
        rows.append([label, '-', 'ohkusu', ohkusu_peak, f'{ohkusu_kt:.5f}', None, 1.0])
        for panels in counts:
            for method in GAP_RESONANCE_METHODS:
                def exact(kt):
                    return solve_section(contour, _omega(kt, length),
                                         half_separation_m=half_separation, rho=RHO,
                                         gravity=GRAVITY, panels_per_demihull=panels,
                                         remove_irregular=method is not None,
                                         irregular_frequency_method=method or 'lid_rows')
                peak, at_kt, energy = _peak_by_zoom(exact, centre, mode)
                rows.append([label, panels, f'exact, {method or "no lid"}', peak,
                             f'{at_kt:.5f}', energy, peak / ohkusu_peak])
    _print_table(
        f'6b. Sharp gap resonances (window K T ± {GAP_RESONANCE_HALF_WIDTH_KT}, zoomed '
        f'{GAP_RESONANCE_ZOOMS}x onto the peak): exact with each irregular-frequency method '
        'and without the lid, and ohkusu',
        ['resonance', 'panels', 'model', 'peak B_jj', 'at KT', '|B - B_energy| / B at peak',
         'peak / ohkusu peak'], rows,
        'B_jj in kg/(m·s) per m. A converged exact peak is stable in the panel count and '
        'satisfies the energy identity.')


# 7. Twin semicircles --------------------------------------------------------------------

def _minima(kt, values, threshold):
    """K T of the interior local minima of ``values`` below ``threshold`` (refined)."""
    found = []
    for i in range(1, values.size - 1):
        if values[i] <= values[i - 1] and values[i] < values[i + 1] and values[i] < threshold:
            found.append((kt[i], values[i]))
    return found


def _negative_bands(kt, values):
    """K T intervals where ``values`` < 0, as 'a-b' strings."""
    negative = values < 0.0
    bands = []
    start = None
    for i, flag in enumerate(negative):
        if flag and start is None:
            start = kt[i]
        if not flag and start is not None:
            bands.append(f'{start:.3f}-{kt[i - 1]:.3f}')
            start = None
    if start is not None:
        bands.append(f'{start:.3f}-{kt[-1]:.3f}')
    return bands


def twin_semicircles(quick):
    """Gap resonances of twin semicircles: B33 zeros, A33 < 0 bands, exact vs ohkusu."""
    step = 0.02 if quick else 0.005
    kt = np.arange(0.05, 2.5 + 0.5 * step, step)
    omega = _omega(kt, RADIUS_M)
    circle = sections.semicircle(RADIUS_M)
    area = np.pi * RADIUS_M ** 2
    results = {}
    for ratio in (3.0, 5.0, 10.0, 20.0):
        half_separation = 0.5 * ratio * RADIUS_M
        for model in ('exact', 'ohkusu'):
            results[ratio, model] = section_coefficients(circle, half_separation, omega, model,
                                                         rho=RHO, gravity=GRAVITY)
    rows = []
    for ratio in (3.0, 5.0):
        for model in ('exact', 'ohkusu'):
            result = results[ratio, model]
            damping = result.damping[:, HEAVE, HEAVE] / (RHO * omega * area)
            added = result.added_mass[:, HEAVE, HEAVE] / (RHO * area)
            zeros = _minima(kt, damping, 0.05)
            rows.append([f'{ratio:g}', model,
                         ' '.join(f'{k:.3f}({v:.1e})' for k, v in zeros) or 'none',
                         ' '.join(_negative_bands(kt, added)) or 'none',
                         float(added.min()), kt[int(np.argmin(added))]])
    _print_table(
        f'7. Twin semicircles R = T: heave, K T 0.05-2.5 step {step}',
        ['2P/T', 'model', 'B33/(ρωS) minima < 0.05: KT(value)', 'A33 < 0 bands (KT)',
         'min A33/(ρS)', 'at KT'], rows, 'S = πR² (both halves).')
    rows = []
    for ratio in (3.0, 5.0, 10.0, 20.0):
        exact, ohkusu = results[ratio, 'exact'], results[ratio, 'ohkusu']
        for name, field, mode in (('A33', 'added_mass', HEAVE), ('B33', 'damping', HEAVE),
                                  ('A22', 'added_mass', SWAY), ('B22', 'damping', SWAY)):
            reference = getattr(exact, field)[:, mode, mode]
            difference = np.abs(getattr(ohkusu, field)[:, mode, mode] - reference) / np.abs(
                reference).max()
            worst = int(np.argmax(difference))
            rows.append([f'{ratio:g}', name, float(np.median(difference)),
                         float(np.percentile(difference, 90)), float(difference[worst]),
                         kt[worst]])
    _print_table(
        f'7. ohkusu vs exact (lid on), twin semicircles, K T 0.05-2.5 step {step}: '
        '|ohkusu - exact| / max |exact|',
        ['2P/T', 'coef', 'median', '90th pct', 'max', 'at KT'], rows,
        'The wave-interaction method neglects the local (non-wave) field between the hulls: '
        'the bulk difference should fall as 2P/T grows. The max sits on sharp gap resonances '
        '(see 6b).')


# 8. Hydrostatics -----------------------------------------------------------------------

def hydrostatics_check():
    """Displacement, C_B, C_W, KB, GM of the shared form vs Table 1."""
    rows = []
    for label in ('single hull', 'TW1', 'TW2'):
        vessel = _vessel(label)
        statics = vessel_hydrostatics(vessel)
        draft = vessel.draft_m
        count = vessel.number_of_demihulls
        demihull_volume = statics.displaced_volume_m3 / count
        breadth = vessel.hull_form.half_breadth_m * 2.0
        cb = demihull_volume / (vessel.length_m * breadth * draft)
        cw = statics.waterplane_area_m2 / count / (vessel.length_m * breadth)
        kg = vessel.centre_of_gravity[2] + draft
        gm_t = statics.metacentric_heights(kg)[0] / draft
        table = TABLE_1[label]
        claimed = SHARED_FORM['gm_over_t'].get(label)
        rows.append([label, statics.displaced_volume_m3, table['volume_m3'],
                     statics.displaced_volume_m3 / table['volume_m3'] - 1.0, cb, cw,
                     statics.kb_m / draft, kg / draft, gm_t, claimed, table['gm_over_t'],
                     None if table['gm_over_t'] is None else gm_t / table['gm_over_t'] - 1.0,
                     vessel.mass_kg])
    _print_table(
        '8. Hydrostatics of the shared form vs Table 1 (ohkusu_models.md)',
        ['vessel', '∇ m³', 'Table 1', 'rel', 'C_B', 'C_W', 'KB/T', 'KG/T', 'GM/T',
         'form (md)', 'Table 1', 'rel', 'mass kg'], rows,
        f'ohkusu_models.md: C_B {SHARED_FORM["cb"]}, C_W {SHARED_FORM["cw"]}, KB/T '
        f'{SHARED_FORM["kb_over_t"]}. Test claim: Table 1 within 1 %.')


# 9. The paper's findings ---------------------------------------------------------------

def _sign_changes(kt, values):
    """K T of the zero crossings of ``values`` (linear interpolation)."""
    index = np.flatnonzero(np.sign(values[:-1]) != np.sign(values[1:]))
    return [float(kt[i] - values[i] * (kt[i + 1] - kt[i]) / (values[i + 1] - values[i]))
            for i in index]


def _yes(flag):
    return 'yes' if flag else 'no'


def _verdict(flag):
    return 'yes' if flag else 'NO'


def beam_sea_findings(quick):
    """TW1 beam seas: heave peak, resonance points, near-zero heave, none, roll."""
    step = 0.02 if quick else 0.01
    kt = np.round(np.arange(0.2, 1.6 + 0.5 * step, step), 4)
    omega = _omega(kt, TW_DRAFT_M)
    wave_number = kt / TW_DRAFT_M
    tw1 = _vessel('TW1')
    rows = []
    motion = {}
    for model in ('exact', 'ohkusu', 'none'):
        motion[model] = motions.beam_sea_motions(tw1, omega, model)
        heave = np.abs(motion[model]['heave'])
        roll = np.abs(motion[model]['roll']) / wave_number
        balance = motions.heave_inertia_restoring_balance(tw1, omega, model)
        band = (kt > 0.55) & (kt < 0.8)
        zero = int(np.argmin(np.where(band, heave, np.inf)))
        rows.append([model, float(heave.max()), kt[int(np.argmax(heave))],
                     ' '.join(f'{k:.3f}' for k in _sign_changes(kt, balance)),
                     float(heave[zero]), kt[zero], float(roll.max()), kt[int(np.argmax(roll))]])
    _print_table(
        f'9a. TW1 beam seas, zero speed, K T 0.2-1.6 step {step} (41 stations)',
        ['model', 'max heave Z/ζa', 'at KT', 'resonance points (m+A33)ω² = C33, KT',
         'min heave 0.55<KT<0.8', 'at KT', 'max roll/(Kζa)', 'at KT'], rows)
    exact, ohkusu, none = rows
    exact_points = [float(v) for v in exact[3].split()]
    none_points = [float(v) for v in none[3].split()]
    findings = [
        ['heave largest peak near K T 0.9', 'exact', f'{exact[2]:.2f}',
         _verdict(0.8 <= exact[2] <= 1.0)],
        ['heave largest peak near K T 0.9', 'ohkusu', f'{ohkusu[2]:.2f}',
         _verdict(0.8 <= ohkusu[2] <= 1.0)],
        ['resonance points near 0.4 and 0.55, no peak', 'exact', exact[3],
         _verdict(len(exact_points) >= 2 and abs(exact_points[0] - 0.4) <= 0.05
                  and abs(exact_points[1] - 0.55) <= 0.05)],
        ['near-zero heave between 0.55 and 0.8', 'exact',
         f'{exact[4]:.3f} at {exact[5]:.2f}', _verdict(exact[4] < 0.05)],
        ['none: resonance near 0.7, one point', 'none', none[3],
         _verdict(len(none_points) == 1 and abs(none_points[0] - 0.7) <= 0.07)],
        ['none: no zero where exact has it', 'none',
         f'{float(np.abs(motion["none"]["heave"])[kt == exact[5]][0]):.3f} at {exact[5]:.2f}',
         _verdict(float(np.abs(motion['none']['heave'])[kt == exact[5]][0]) > 10 * exact[4])],
        ['roll without interaction smaller', 'none/exact', f'{none[6] / exact[6]:.3f}',
         _verdict(none[6] < exact[6])],
    ]
    _print_table('9b. Paper findings in beam seas (TW1), reproduced?',
                 ['finding (paper section 3)', 'model', 'here', 'reproduces'], findings)


def head_sea_findings(quick):
    """Head seas Fn 0 and 0.1: heave peak of single hull, TW1, TW2 (paper eq. 1-3)."""
    wave_length_over_l = np.linspace(0.4, 3.0, 27 if quick else 105)
    rows = []
    heaves = {}
    for froude in (0.0, 0.1):
        for label in ('single hull', 'TW1', 'TW2'):
            vessel = _vessel(label)
            length = vessel.length_m
            k = 2.0 * np.pi / (wave_length_over_l * length)
            omega = np.sqrt(k * GRAVITY)
            speed = froude * np.sqrt(GRAVITY * length)
            model_names = ('exact',) if label == 'single hull' else ('exact', 'ohkusu', 'none')
            for model in model_names:
                result = motions.head_sea_motions(vessel, omega, speed, model)
                heave = np.abs(result['heave'])
                pitch = np.abs(result['pitch']) / k
                window = wave_length_over_l <= RESONANCE_WINDOW_LAMBDA_OVER_L
                heaves[froude, label, model] = heave[window]
                peak = _interior_peak(heave[window])
                rows.append([f'{froude:.1f}', label, model,
                             None if peak is None else float(heave[peak]),
                             None if peak is None else wave_length_over_l[peak],
                             float(heave[-1]), float(pitch.max()),
                             wave_length_over_l[int(np.argmax(pitch))]])
    _print_table(
        f'9c. Head seas (paper eq. 1-3), λ/L {wave_length_over_l[0]:.1f}-'
        f'{wave_length_over_l[-1]:.1f} ({wave_length_over_l.size} points)',
        ['Fn', 'vessel', 'model', f'heave peak Z/ζa λ/L<={RESONANCE_WINDOW_LAMBDA_OVER_L}',
         'at λ/L', f'Z/ζa λ/L={wave_length_over_l[-1]:.1f}', 'max θ/(Kζa)', 'at λ/L'], rows,
        "Heave peak: the largest interior local maximum ('-': none, the curve rises "
        'monotonically towards 1 in long waves).')
    findings = []
    for froude in (0.0, 0.1):
        single = heaves[froude, 'single hull', 'exact']
        single_peak = _interior_peak(single)
        for label in ('TW1', 'TW2'):
            twin = heaves[froude, label, 'exact']
            twin_peak = _interior_peak(twin)
            if single_peak is None or twin_peak is None:
                findings.append([f'{froude:.1f}', label, 'no peak', '-', '-'])
                continue
            ratio = twin[twin_peak] / single[single_peak]
            if froude > 0.0:
                expected, flag = f'large (> {LARGE_RATIO})', ratio > LARGE_RATIO
            else:
                expected = f'small ({1.0 / LARGE_RATIO:.2f}-{LARGE_RATIO})'
                flag = 1.0 / LARGE_RATIO < ratio < LARGE_RATIO
            findings.append([f'{froude:.1f}', label, f'{ratio:.2f}', expected, _verdict(flag)])
    _print_table(
        '9d. Head seas: catamaran (exact) heave peak / single-hull heave peak; the paper: the '
        'difference is comparatively large if Fn is not zero',
        ['Fn', 'vessel', 'peak ratio', 'paper', 'reproduces'], findings)


def _interior_peak(values):
    """Index of the largest interior local maximum of ``values``, or None."""
    inner = np.flatnonzero((values[1:-1] > values[:-2]) & (values[1:-1] >= values[2:])) + 1
    if inner.size == 0:
        return None
    return int(inner[np.argmax(values[inner])])


# 10. Long-wave limits ------------------------------------------------------------------

def long_wave_limits():
    """K -> 0: semicircle damping and wave, heave force -> ρgB; ship motions follow the wave."""
    rows = []
    kr = np.array([1e-4, 1e-3, 1e-2])
    circle = solve_section(sections.semicircle(RADIUS_M), _omega(kr, RADIUS_M), rho=RHO,
                           gravity=GRAVITY)
    omega = circle.omega
    damping = circle.damping[:, HEAVE, HEAVE] / (
        8.0 / np.pi * RHO * omega * 0.5 * np.pi * RADIUS_M ** 2)
    wave = np.abs(circle.far_field_amplitude[:, HEAVE, 0]) / (2.0 * kr)
    force = np.abs(circle.exciting_force[:, HEAVE, TOWARDS_PORT]) / (RHO * GRAVITY * 2.0)
    for i, value in enumerate(kr):
        rows.append([f'semicircle KR={value:g}', 'B33 / ((8/π) ρ ω πR²/2)', float(damping[i])])
        rows.append([f'semicircle KR={value:g}', '|a_heave| / (2 K R)', float(wave[i])])
        rows.append([f'semicircle KR={value:g}', '|F_heave| / (ρ g B)', float(force[i])])
    tw = _tw_demihull()
    kt = np.array([1e-3])
    twin = solve_section(tw, _omega(kt, TW_DRAFT_M), half_separation_m=0.27, rho=RHO,
                         gravity=GRAVITY)
    rows.append(['TW1 twin KT=0.001', '|F_heave| / (ρ g 2B)',
                 float(np.abs(twin.exciting_force[0, HEAVE, TOWARDS_PORT])
                       / (RHO * GRAVITY * 2.0 * tw.beam_m))])
    tw1 = _vessel('TW1')
    kt = np.array([0.01])
    beam = motions.beam_sea_motions(tw1, _omega(kt, TW_DRAFT_M), 'exact')
    k = kt[0] / TW_DRAFT_M
    rows.append(['TW1 beam seas KT=0.01', '|heave| / ζa', float(np.abs(beam['heave'][0]))])
    rows.append(['TW1 beam seas KT=0.01', '|roll| / (Kζa)', float(np.abs(beam['roll'][0]) / k)])
    rows.append(['TW1 beam seas KT=0.01', '|sway at G| / ζa', float(np.abs(beam['sway'][0]))])
    wave_length_over_l = 20.0
    k = 2.0 * np.pi / (wave_length_over_l * tw1.length_m)
    for froude in (0.0, 0.1):
        head = motions.head_sea_motions(tw1, np.array([np.sqrt(k * GRAVITY)]),
                                        froude * np.sqrt(GRAVITY * tw1.length_m), 'exact')
        rows.append([f'TW1 head seas λ/L=20 Fn={froude:g}', '|heave| / ζa',
                     float(np.abs(head['heave'][0]))])
        rows.append([f'TW1 head seas λ/L=20 Fn={froude:g}', '|pitch| / (Kζa)',
                     float(np.abs(head['pitch'][0]) / k)])
    _print_table('10. Long-wave limits (each ratio -> 1)', ['case', 'ratio', 'value'], rows)


def main(argv=None):
    """Run every check and print its table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--quick', action='store_true',
                        help='coarser grids and fewer panel counts (about a tenth of the time)')
    arguments = parser.parse_args(argv)
    quick = arguments.quick
    started = time.monotonic()
    print(f'twinhull_ros validation report ({"quick" if quick else "full"}), '
          f'{time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())}')
    checks = [
        ('ursell', lambda: ursell_check(quick)),
        ('identities', lambda: identity_checks(quick)),
        ('panel convergence', lambda: panel_convergence(quick)),
        ('irregular frequencies', lambda: irregular_frequencies(quick)),
        ('gap resonances', lambda: gap_resonances(quick)),
        ('twin semicircles', lambda: twin_semicircles(quick)),
        ('hydrostatics', hydrostatics_check),
        ('beam-sea findings', lambda: beam_sea_findings(quick)),
        ('head-sea findings', lambda: head_sea_findings(quick)),
        ('long-wave limits', long_wave_limits),
    ]
    timings = []
    for name, check in checks:
        start = time.monotonic()
        check()
        timings.append([name, time.monotonic() - start])
    _print_table('Run time', ['check', 'seconds'], timings)
    print(f'total {time.monotonic() - started:.1f} s')
    return 0


if __name__ == '__main__':
    sys.exit(main())
