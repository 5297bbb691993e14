# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""
``twinhull-rao section``: a 2D section's hydrodynamic coefficients over K T as CSV.

One row per frequency, the columns of ``COLUMNS`` (name, meaning). Normalisations use the
immersed area S of the whole section (both demihulls of a twin) [m²], its overall
waterline breadth B [m] (2P + 2b for a twin), the draft T [m], ρ and g; exciting forces and
far-field waves are for the beam wave travelling towards +y (direction 0, β = 90°,
coming from starboard), phases in radians with the conventions of ``docs/conventions.md``
(e^{+iωt}, crest at O at t = 0). Roll is about O = (0, 0).
"""

import csv
import sys

import numpy as np

from twinhull_ros.constants import GRAVITY_M_S2, RHO_FRESH_WATER_KG_M3
from twinhull_ros.hull import sections
from twinhull_ros.hydro.coefficients import HEAVE, ROLL, STARBOARD_HULL, SWAY, TOWARDS_PORT
from twinhull_ros.hydro.interaction import INTERACTION_MODELS, section_coefficients
from twinhull_ros.hydro.section_solver import (DEFAULT_IRREGULAR_FREQUENCY_METHOD,
                                               IRREGULAR_FREQUENCY_METHODS)

SHAPES = ('semicircle', 'rectangle', 'superellipse', 'offsets')
"""Section shapes the command builds."""

DEFAULT_DRAFT_M = 0.18
"""Default draft T [m]: the TW demihull of Ohkusu & Takaki."""

DEFAULT_HALF_BREADTH_M = 0.18
"""Default demihull half breadth b [m]: the TW demihull midship section."""

DEFAULT_EXPONENT = 4.0
"""Default superellipse exponent (the TW demihull)."""

DEFAULT_KT_MIN, DEFAULT_KT_MAX, DEFAULT_COUNT = 0.05, 2.5, 50
"""Default K T range and number of frequencies."""

COLUMNS = (
    ('KT', 'K T, K = omega^2/g [-]'),
    ('omega_rad_s', 'circular frequency omega [rad/s]'),
    ('A_sway', 'sway added mass A_00 / (rho S)'),
    ('B_sway', 'sway damping B_00 / (rho S omega)'),
    ('A_heave', 'heave added mass A_11 / (rho S)'),
    ('B_heave', 'heave damping B_11 / (rho S omega)'),
    ('A_roll', 'roll added moment A_22 / (rho S T^2), about O'),
    ('B_roll', 'roll damping B_22 / (rho S T^2 omega)'),
    ('A_sway_roll', 'sway-roll coupling A_02 / (rho S T)'),
    ('B_sway_roll', 'sway-roll coupling B_02 / (rho S T omega)'),
    ('amp_sway', '|a_sway^+| radiated wave at y=+inf per unit sway [m/m]'),
    ('phase_sway', 'arg a_sway^+ [rad]'),
    ('amp_heave', '|a_heave^+| per unit heave [m/m]'),
    ('phase_heave', 'arg a_heave^+ [rad]'),
    ('amp_roll', '|a_roll^+| / T per unit roll [m/(m rad)]'),
    ('phase_roll', 'arg a_roll^+ [rad]'),
    ('F_sway', '|F_sway| / (rho g B), pressure integration'),
    ('F_heave', '|F_heave| / (rho g B)'),
    ('F_roll', '|M_roll| / (rho g B T), about O'),
    ('phase_F_heave', 'arg F_heave [rad]'),
    ('F_heave_haskind', '|F_heave| / (rho g B) by the Haskind relation'),
    ('reflection', '|R| of the fixed section'),
    ('transmission', '|T| of the fixed section'),
    ('hull0_F_sway', '|F_y| on the starboard demihull alone / (rho g B) (0 if single)'),
    ('hull0_sway_from_heave', '|F_y on the starboard demihull per unit heave| / (rho S omega^2)'),
)
"""CSV columns: (header name, meaning and normalisation)."""


def _positive_float(text):
    """Parse a finite number > 0 (argparse type)."""
    import argparse

    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f'not a number: {text!r}') from None
    if not np.isfinite(value) or value <= 0.0:
        raise argparse.ArgumentTypeError(f'must be finite and > 0, got {text}')
    return value


def _positive_int(text):
    """Parse an integer >= 1 (argparse type)."""
    import argparse

    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f'not an integer: {text!r}') from None
    if value < 1:
        raise argparse.ArgumentTypeError(f'must be >= 1, got {text}')
    return value


def register(subparsers):
    """Add the ``section`` subcommand to ``twinhull-rao``."""
    import argparse

    epilog = 'CSV columns:\n' + '\n'.join(f'  {name:24s} {meaning}' for name, meaning in COLUMNS)
    epilog += ('\n\nS immersed area of the whole section, B overall waterline breadth, '
               'T draft; forces per unit\nincident wave amplitude for the wave travelling '
               'towards +y (from starboard).')
    parser = subparsers.add_parser(
        'section', help="print a section's 2D coefficients over K T as CSV",
        description="Print a 2D section's hydrodynamic coefficients over K T as CSV "
                    '(single demihull or twin, any interaction model).',
        epilog=epilog, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--shape', choices=SHAPES, default='superellipse',
                        help='demihull section shape (default superellipse, the TW demihull)')
    parser.add_argument('--draft', type=_positive_float, default=DEFAULT_DRAFT_M,
                        help='draft T [m] (semicircle: its radius); default %(default)s')
    parser.add_argument('--half-breadth', type=_positive_float, default=None,
                        help='demihull half breadth b [m] (rectangle, superellipse); '
                             f'default {DEFAULT_HALF_BREADTH_M}')
    parser.add_argument('--exponent', type=_positive_float, default=DEFAULT_EXPONENT,
                        help='superellipse exponent n; default %(default)s')
    parser.add_argument('--offsets', default=None,
                        help='offsets file (shape offsets): two columns half_breadth_m,z_m, or '
                             'the table of ohkusu_demihull_offsets.csv with --station-x')
    parser.add_argument('--station-x', type=float, default=0.0,
                        help='station x [m] to take from an offsets table; default 0')
    parser.add_argument('--spacing-ratio', type=_positive_float, default=None,
                        help='twin section with centre spacing 2P/T (omit: single demihull)')
    parser.add_argument('--model', choices=INTERACTION_MODELS, default='exact',
                        help='interaction model; default %(default)s')
    parser.add_argument('--irregular-method', choices=IRREGULAR_FREQUENCY_METHODS,
                        default=DEFAULT_IRREGULAR_FREQUENCY_METHOD,
                        help='irregular-frequency removal of the section solver: auto '
                             '(lid_rows, and lid_dipoles where the lid rows break energy '
                             'conservation), lid_rows (accurate at the default panels, '
                             'flattens sharp twin gap resonances) or lid_dipoles (keeps '
                             'them, e.g. TW2); docs/theory_hydro.md; default %(default)s')
    parser.add_argument('--kt-min', type=_positive_float, default=DEFAULT_KT_MIN,
                        help='lowest K T (K = omega^2/g, T the draft); default %(default)s')
    parser.add_argument('--kt-max', type=_positive_float, default=DEFAULT_KT_MAX,
                        help='highest K T; default %(default)s')
    parser.add_argument('--count', type=_positive_int, default=DEFAULT_COUNT,
                        help='number of K T values (uniform); default %(default)s')
    parser.add_argument('--panels', type=_positive_int, default=None,
                        help='panels per demihull (default: the solver default)')
    parser.add_argument('--rho', type=_positive_float, default=RHO_FRESH_WATER_KG_M3,
                        help='density [kg/m^3]; default %(default)s')
    parser.add_argument('--gravity', type=_positive_float, default=GRAVITY_M_S2,
                        help='gravity [m/s^2]; default %(default)s')
    parser.set_defaults(func=run)


def read_offsets(path, station_x_m=0.0):
    """
    Read demihull offsets (half breadths y(z)) from a CSV file.

    Two layouts: rows ``half_breadth_m,z_m`` (optional header, '#' comments), or the
    station table of ``ohkusu_demihull_offsets.csv`` (first column x_m, then columns named
    ``z=<value>``), of which the station nearest ``station_x_m`` is taken.

    Returns
    -------
    half_breadths_m, z_m : (M,) float

    """
    with open(path, encoding='utf-8') as stream:
        rows = list(csv.reader(line for line in stream
                               if line.strip() and not line.startswith('#')))
    if not rows:
        raise ValueError(f'offsets file {path} is empty')
    header = [cell.strip() for cell in rows[0]]
    if header[0] == 'x_m' and all(cell.startswith('z=') for cell in header[1:]):
        z_m = np.array([float(cell[2:]) for cell in header[1:]])
        table = np.array([[float(cell) for cell in row] for row in rows[1:]])
        station = table[np.argmin(np.abs(table[:, 0] - station_x_m))]
        return station[1:], z_m
    try:
        values = np.array([[float(cell) for cell in row[:2]] for row in rows])
    except ValueError:
        values = np.array([[float(cell) for cell in row[:2]] for row in rows[1:]])
    if values.ndim != 2 or values.shape[1] != 2:
        raise ValueError(f'offsets file {path} needs two columns half_breadth_m,z_m')
    return values[:, 0], values[:, 1]


def build_demihull(arguments):
    """Return the DemihullContour the arguments describe (ValueError if inconsistent)."""
    half_breadth = arguments.half_breadth
    if arguments.shape == 'semicircle':
        if half_breadth is not None and half_breadth != arguments.draft:
            raise ValueError('a semicircle has half breadth = draft = radius; '
                             'give --draft only')
        return sections.semicircle(arguments.draft)
    if arguments.shape == 'offsets':
        if arguments.offsets is None:
            raise ValueError('--shape offsets needs --offsets FILE')
        half_breadths, z_m = read_offsets(arguments.offsets, arguments.station_x)
        return sections.from_offsets(half_breadths, z_m, name=str(arguments.offsets))
    if arguments.offsets is not None:
        raise ValueError('--offsets is only used with --shape offsets')
    half_breadth = DEFAULT_HALF_BREADTH_M if half_breadth is None else half_breadth
    if arguments.shape == 'rectangle':
        return sections.rectangle(half_breadth, arguments.draft)
    return sections.superellipse(half_breadth, arguments.draft, arguments.exponent)


def coefficient_table(coefficients, demihull):
    """
    Return the normalised table of ``COLUMNS`` for a SectionCoefficients.

    Parameters
    ----------
    coefficients : SectionCoefficients
        Single or twin section, roll about O.
    demihull : DemihullContour
        Its demihull (area, draft, half breadth).

    Returns
    -------
    (F, len(COLUMNS)) float

    """
    rho, gravity, omega = coefficients.rho, coefficients.gravity, coefficients.omega
    hulls = coefficients.hull_centres_y.size
    area = hulls * demihull.area_m2
    draft = demihull.draft_m
    breadth = 2.0 * (np.max(np.abs(coefficients.hull_centres_y)) + demihull.half_breadth_m)
    added, damping = coefficients.added_mass, coefficients.damping
    far = coefficients.far_field_amplitude[:, :, 0]
    force = coefficients.exciting_force[:, :, TOWARDS_PORT]
    haskind = coefficients.exciting_force_haskind[:, :, TOWARDS_PORT]
    mass_scale, force_scale = rho * area, rho * gravity * breadth
    if hulls > 1:
        hull_force = np.abs(coefficients.hull_exciting_force[:, STARBOARD_HULL, SWAY,
                                                             TOWARDS_PORT]) / force_scale
        hull_radiation = (omega ** 2 * coefficients.hull_added_mass[:, STARBOARD_HULL, SWAY, HEAVE]
                          - 1j * omega * coefficients.hull_damping[:, STARBOARD_HULL, SWAY, HEAVE])
        hull_sway_from_heave = np.abs(hull_radiation) / (mass_scale * omega ** 2)
    else:
        hull_force = hull_sway_from_heave = np.zeros_like(omega)
    columns = (
        coefficients.wave_number * draft, omega,
        added[:, SWAY, SWAY] / mass_scale, damping[:, SWAY, SWAY] / (mass_scale * omega),
        added[:, HEAVE, HEAVE] / mass_scale, damping[:, HEAVE, HEAVE] / (mass_scale * omega),
        added[:, ROLL, ROLL] / (mass_scale * draft ** 2),
        damping[:, ROLL, ROLL] / (mass_scale * draft ** 2 * omega),
        added[:, SWAY, ROLL] / (mass_scale * draft),
        damping[:, SWAY, ROLL] / (mass_scale * draft * omega),
        np.abs(far[:, SWAY]), np.angle(far[:, SWAY]),
        np.abs(far[:, HEAVE]), np.angle(far[:, HEAVE]),
        np.abs(far[:, ROLL]) / draft, np.angle(far[:, ROLL]),
        np.abs(force[:, SWAY]) / force_scale, np.abs(force[:, HEAVE]) / force_scale,
        np.abs(force[:, ROLL]) / (force_scale * draft), np.angle(force[:, HEAVE]),
        np.abs(haskind[:, HEAVE]) / force_scale,
        np.abs(coefficients.reflection[:, TOWARDS_PORT]),
        np.abs(coefficients.transmission[:, TOWARDS_PORT]),
        hull_force, hull_sway_from_heave,
    )
    return np.column_stack(columns)


def run(arguments, stream=None):
    """Compute and print the CSV table; return the exit status (0)."""
    stream = sys.stdout if stream is None else stream
    if arguments.kt_max < arguments.kt_min:
        raise ValueError(f'--kt-max {arguments.kt_max} is below --kt-min {arguments.kt_min}')
    if arguments.count > 1 and arguments.kt_max == arguments.kt_min:
        raise ValueError('--kt-min equals --kt-max: use --count 1 for one frequency')
    demihull = build_demihull(arguments)
    draft = demihull.draft_m
    half_separation = None
    if arguments.spacing_ratio is not None:
        half_separation = 0.5 * arguments.spacing_ratio * draft
        if half_separation <= demihull.half_breadth_m:
            raise ValueError(
                f'--spacing-ratio {arguments.spacing_ratio} puts the demihulls at '
                f'2P = {2 * half_separation:g} m, which does not exceed the demihull '
                f'beam {demihull.beam_m:g} m')
    kt = np.linspace(arguments.kt_min, arguments.kt_max, arguments.count)
    omega = np.sqrt(kt / draft * arguments.gravity)
    coefficients = section_coefficients(
        demihull, half_separation, omega, arguments.model, rho=arguments.rho,
        gravity=arguments.gravity, panels_per_demihull=arguments.panels,
        irregular_frequency_method=arguments.irregular_method)
    table = coefficient_table(coefficients, demihull)
    # Standard output stays pure CSV; what was computed goes to standard error.
    print(f'twinhull-rao section: {demihull.name}; model {coefficients.model}; '
          f'2P/T {arguments.spacing_ratio}; irregular-frequency method '
          f'{arguments.irregular_method}; rho {arguments.rho:g}; g {arguments.gravity:g}',
          file=sys.stderr)
    writer = csv.writer(stream, lineterminator='\n')
    writer.writerow([name for name, _ in COLUMNS])
    for row in table:
        writer.writerow([f'{value:.8g}' for value in row])
    return 0
