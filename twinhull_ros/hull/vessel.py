# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""
Vessel files (YAML): hull form, stations, demihull spacing, water and mass properties.

The format is documented in ``docs/vessel_files.md``. Two hull forms are understood:

- ``superellipse``: the shared analytic Ohkusu–Takaki demihull
  (``../shared/reference/ohkusu_models.md``): waterline half breadth constant over the
  parallel middle body and parabolic to pointed ends, sections
  (y / y_w(x))^n + (|z| / T)^n = 1 at constant draft T;
- ``offsets``: a user's stations × waterlines table (CSV like
  ``ohkusu_demihull_offsets.csv``: first column ``x_m``, then one column per waterline
  named ``z=<height in m>``, half breadths of ONE demihull in m).

Body axes as ``docs/conventions.md``: x forward from midship, z up from the calm waterline;
the centre of gravity is stored as (x_G, 0, z_G) with z_G = KG − T.
"""

import csv
from dataclasses import dataclass
import math
import os

import numpy as np

from twinhull_ros.config_files import read_yaml_file
from twinhull_ros.constants import GRAVITY_M_S2
from twinhull_ros.constants import RHO_FRESH_WATER_KG_M3
from twinhull_ros.hull.sections import MIN_PANELS_PER_DEMIHULL

DEFAULT_STATIONS = 41
"""Strip-theory stations of an analytic hull form when the file gives none."""

MASS_DISPLACEMENT_TOLERANCE = 0.02
"""Largest relative difference accepted between a given mass and ρ·(displaced volume)."""

SUPERELLIPSE_FORM, OFFSETS_FORM = 'superellipse', 'offsets'
"""Names of the hull forms a vessel file may use."""

DISPLACEMENT_MASS = 'displacement'
"""Value of ``mass.mass_kg`` that means ρ·(displaced volume of the hull form)."""

_GEOMETRY_DECIMALS = 12
"""Decimals used to recognise identical stations (same section shape)."""

_TOP_KEYS = {'name', 'description', 'length_m', 'hull', 'demihulls', 'half_separation_m',
             'spacing_ratio', 'water', 'mass', 'roll_damping', 'reporting', 'hydrodynamics'}
_HULL_KEYS = {'form', 'demihull_half_breadth_m', 'draft_m', 'exponent',
              'parallel_middle_body_fraction', 'stations', 'offsets_file'}
_WATER_KEYS = {'rho_kg_m3', 'gravity_m_s2'}
_MASS_KEYS = {'mass_kg', 'kg_m', 'lcg_m', 'roll_radius_of_gyration_m',
              'pitch_radius_of_gyration_m', 'yaw_radius_of_gyration_m'}
_ROLL_DAMPING_KEYS = {'viscous_fraction_of_critical'}
_REPORTING_KEYS = {'sway_point_above_g_m'}
_HYDRODYNAMICS_KEYS = {'panels_per_demihull', 'irregular_frequency_method'}


@dataclass(frozen=True)
class SuperellipseHullForm:
    """
    The shared analytic demihull: superellipse sections, parabolic-ended waterline.

    Attributes
    ----------
    length_m, half_breadth_m, draft_m : float
        L, maximum waterline half breadth B/2 and draft T of one demihull [m].
    exponent : float
        Superellipse exponent n (4 for the TW demihull).
    parallel_middle_body_fraction : float
        Fraction of L with constant section (0.6: |x| <= 0.3 L).

    """

    length_m: float
    half_breadth_m: float
    draft_m: float
    exponent: float = 4.0
    parallel_middle_body_fraction: float = 0.6

    def waterline_half_breadth(self, x_m):
        """Waterline half breadth y_w(x) [m] at stations x (any shape) [m]."""
        x = np.abs(np.asarray(x_m, dtype=float))
        parallel = 0.5 * self.parallel_middle_body_fraction * self.length_m
        run = 0.5 * self.length_m - parallel
        fraction = np.clip((x - parallel) / run, 0.0, None) if run > 0 else np.zeros_like(x)
        y_w = self.half_breadth_m * (1.0 - fraction ** 2)
        return np.where(x <= 0.5 * self.length_m, np.clip(y_w, 0.0, None), 0.0)

    def section_properties(self, x_m):
        """
        Area S [m²], first moment ∫z dA [m³] and waterline half breadth [m] of one demihull.

        Closed forms of the superellipse: ∫0^1 t^a (1 − t^n)^(1/n) dt = B((a+1)/n, 1+1/n)/n.
        """
        from scipy.special import beta
        n = self.exponent
        area_factor = beta(1.0 / n, 1.0 + 1.0 / n) / n
        moment_factor = beta(2.0 / n, 1.0 + 1.0 / n) / n
        y_w = self.waterline_half_breadth(x_m)
        area = 2.0 * y_w * self.draft_m * area_factor
        first_moment = -2.0 * y_w * self.draft_m ** 2 * moment_factor
        return area, first_moment, y_w

    def quadrature(self):
        """Nodes x [m] and weights [m] integrating this form's properties exactly along x."""
        parallel = 0.5 * self.parallel_middle_body_fraction * self.length_m
        edges = np.unique([-0.5 * self.length_m, -parallel, parallel, 0.5 * self.length_m])
        nodes, weights = np.polynomial.legendre.leggauss(8)
        xs, ws = [], []
        for left, right in zip(edges[:-1], edges[1:]):
            xs.append(0.5 * (left + right) + 0.5 * (right - left) * nodes)
            ws.append(0.5 * (right - left) * weights)
        return np.concatenate(xs), np.concatenate(ws)

    def contour(self, x_m):
        """Return the DemihullContour of the station at x [m], or None where it vanishes."""
        from twinhull_ros.hull.sections import superellipse
        y_w = float(self.waterline_half_breadth(x_m))
        if y_w <= 0.0:
            return None
        return superellipse(y_w, self.draft_m, self.exponent, name=f'station x={x_m:.4g} m')

    def station_key(self, x_m):
        """Hashable key equal for stations with the same section shape."""
        return (round(float(self.waterline_half_breadth(x_m)), _GEOMETRY_DECIMALS),)


@dataclass(frozen=True)
class OffsetsHullForm:
    """
    A demihull from a stations × waterlines table of half breadths.

    Attributes
    ----------
    length_m : float
        Length between the first and last station [m].
    stations_m : (S,) float
        x of the stations [m], ascending.
    waterlines_m : (Z,) float
        z of the waterlines [m], ascending, last 0 (the calm waterline).
    half_breadths_m : (S, Z) float
        Half breadth of one demihull at each station and waterline [m].

    """

    length_m: float
    stations_m: np.ndarray
    waterlines_m: np.ndarray
    half_breadths_m: np.ndarray

    @property
    def draft_m(self):
        """Depth of the deepest waterline [m]."""
        return float(-self.waterlines_m[0])

    @property
    def half_breadth_m(self):
        """Largest half breadth [m]."""
        return float(self.half_breadths_m.max())

    def _row(self, x_m):
        index = np.flatnonzero(np.isclose(self.stations_m, x_m, rtol=0.0, atol=1e-9))
        if index.size:
            return self.half_breadths_m[index[0]]
        columns = [np.interp(x_m, self.stations_m, column) for column in self.half_breadths_m.T]
        return np.array(columns)

    def waterline_half_breadth(self, x_m):
        """Waterline half breadth [m], linear between stations."""
        return np.interp(np.asarray(x_m, dtype=float), self.stations_m,
                         self.half_breadths_m[:, -1], left=0.0, right=0.0)

    def section_properties(self, x_m):
        """Area [m²], first moment ∫z dA [m³] and waterline half breadth [m] (trapezoid in z)."""
        x = np.atleast_1d(np.asarray(x_m, dtype=float))
        rows = np.array([self._row(value) for value in x])
        z = self.waterlines_m
        area = 2.0 * np.trapezoid(rows, z, axis=-1)
        first_moment = 2.0 * np.trapezoid(rows * z, z, axis=-1)
        return area, first_moment, rows[:, -1]

    def quadrature(self):
        """Trapezoid nodes and weights over the stations [m]."""
        x = self.stations_m
        weights = np.zeros_like(x)
        steps = np.diff(x)
        weights[:-1] += 0.5 * steps
        weights[1:] += 0.5 * steps
        return x.copy(), weights

    def contour(self, x_m):
        """Return the DemihullContour of the station at x [m], or None where it vanishes."""
        from twinhull_ros.hull.sections import from_offsets
        row = self._row(x_m)
        if row.max() <= 0.0 or row[-1] <= 0.0:
            return None
        return from_offsets(row, self.waterlines_m, name=f'station x={x_m:.4g} m')

    def station_key(self, x_m):
        """Hashable key equal for stations with the same offsets."""
        return tuple(np.round(self._row(x_m), _GEOMETRY_DECIMALS))


@dataclass(frozen=True)
class Vessel:
    """
    A vessel: hull form, stations, spacing, water and rigid-body mass properties.

    Attributes
    ----------
    name : str
    description : str
    hull_form : SuperellipseHullForm or OffsetsHullForm
        One demihull.
    number_of_demihulls : int
        1 (single hull) or 2 (catamaran).
    half_separation_m : float or None
        P [m]: demihull centre planes at y = ∓P; None for a single hull.
    stations_m : (N,) float
        Strip-theory stations x [m], ascending, covering the length.
    rho, gravity : float
        Water density [kg/m³], gravity [m/s²].
    mass_kg : float
        Ship mass [kg] (= ρ ∇).
    centre_of_gravity : (3,) float
        G = (x_G, 0, z_G) in body axes [m], z_G above the calm waterline.
    radii_of_gyration_m : (3,) float
        Roll, pitch, yaw radii of gyration about G [m].
    viscous_roll_damping_fraction : float
        Extra linear roll damping as a fraction of critical (0: potential damping only).
    sway_point_above_g_m : float
        Height above G of the point whose sway the paper reports [m] (0.353 for TW1/TW2).
    panels_per_demihull : int or None
        Wetted panels per demihull of every station (None: the section solver's default,
        ``sections.DEFAULT_PANELS_PER_DEMIHULL``).
    irregular_frequency_method : str or None
        How the exact section solver removes irregular frequencies (a name of
        ``hydro.section_solver.IRREGULAR_FREQUENCY_METHODS``, checked by the strip theory);
        None: the strip theory's default (``strip.motions``).

    """

    name: str
    description: str
    hull_form: object
    number_of_demihulls: int
    half_separation_m: object
    stations_m: np.ndarray
    rho: float
    gravity: float
    mass_kg: float
    centre_of_gravity: np.ndarray
    radii_of_gyration_m: np.ndarray
    viscous_roll_damping_fraction: float = 0.0
    sway_point_above_g_m: float = 0.0
    panels_per_demihull: object = None
    irregular_frequency_method: object = None

    @property
    def length_m(self):
        """Length between perpendiculars L [m]."""
        return float(self.hull_form.length_m)

    @property
    def draft_m(self):
        """Draft T [m]."""
        return float(self.hull_form.draft_m)

    @property
    def number_of_stations(self):
        """Return the number of strip-theory stations."""
        return int(self.stations_m.size)

    @property
    def hull_centres_y(self):
        """Centre-plane y [m] of each demihull: (0,) or (−P, +P)."""
        if self.number_of_demihulls == 1:
            return np.zeros(1)
        return np.array([-self.half_separation_m, self.half_separation_m])

    def with_stations(self, number_of_stations):
        """Return a copy with ``number_of_stations`` equally spaced stations over L."""
        if int(number_of_stations) < 3:
            raise ValueError(f'need at least 3 stations, got {number_of_stations}')
        half = 0.5 * self.length_m
        stations = np.linspace(-half, half, int(number_of_stations))
        return _replace(self, stations_m=stations)

    def describe(self):
        """Return the vessel's facts as a JSON-serialisable dict (database metadata)."""
        return {
            'name': self.name, 'description': self.description, 'length_m': self.length_m,
            'draft_m': self.draft_m, 'number_of_demihulls': self.number_of_demihulls,
            'half_separation_m': self.half_separation_m, 'rho': self.rho,
            'gravity': self.gravity, 'mass_kg': self.mass_kg,
            'number_of_stations': self.number_of_stations,
            'radii_of_gyration_m': [float(v) for v in self.radii_of_gyration_m],
            'viscous_roll_damping_fraction': self.viscous_roll_damping_fraction,
            'hull_form': type(self.hull_form).__name__,
            'panels_per_demihull': self.panels_per_demihull,
            'irregular_frequency_method': self.irregular_frequency_method,
        }


def _replace(vessel, **changes):
    from dataclasses import replace
    return replace(vessel, **changes)


def load_vessel(path):
    """Read and validate a vessel file (YAML); return a ``Vessel`` (ValueError if invalid)."""
    path = os.fspath(path)
    document = read_yaml_file(path, 'vessel file')
    try:
        return vessel_from_dict(document, base_directory=os.path.dirname(os.path.abspath(path)))
    except ValueError as error:
        raise ValueError(f'vessel file {path}: {error}') from None


def vessel_from_dict(document, base_directory='.'):
    """Build and validate a ``Vessel`` from the parsed YAML mapping (ValueError if invalid)."""
    document = _mapping(document, 'the vessel file', _TOP_KEYS)
    name = str(_required(document, 'name', 'the vessel file'))
    length = _positive(document, 'length_m', 'the vessel file')
    hull = _mapping(_required(document, 'hull', 'the vessel file'), 'hull', _HULL_KEYS)
    hull_form, stations = _hull_form(hull, length, base_directory)
    demihulls = document.get('demihulls', 1)
    if demihulls not in (1, 2):
        raise ValueError(f'demihulls must be 1 or 2, got {demihulls!r}')
    half_separation = _half_separation(document, demihulls, hull_form)
    water = _mapping(document.get('water', {}), 'water', _WATER_KEYS)
    rho = _positive(water, 'rho_kg_m3', 'water', RHO_FRESH_WATER_KG_M3)
    gravity = _positive(water, 'gravity_m_s2', 'water', GRAVITY_M_S2)
    from twinhull_ros.hull.hydrostatics import displaced_volume
    volume = displaced_volume(hull_form) * demihulls
    mass_section = _mapping(_required(document, 'mass', 'the vessel file'), 'mass', _MASS_KEYS)
    mass = _mass(mass_section, rho * volume)
    kg = _positive(mass_section, 'kg_m', 'mass')
    lcg = _number(mass_section, 'lcg_m', 'mass', 0.0)
    roll_radius = _positive(mass_section, 'roll_radius_of_gyration_m', 'mass')
    pitch_radius = _positive(mass_section, 'pitch_radius_of_gyration_m', 'mass')
    yaw_radius = _positive(mass_section, 'yaw_radius_of_gyration_m', 'mass',
                           math.hypot(pitch_radius, half_separation or 0.0))
    if demihulls == 2 and roll_radius <= half_separation:
        raise ValueError(
            f'mass.roll_radius_of_gyration_m {roll_radius} m must exceed the half separation '
            f'{half_separation} m (each demihull needs a positive own roll inertia)')
    roll_damping = _mapping(document.get('roll_damping', {}), 'roll_damping', _ROLL_DAMPING_KEYS)
    fraction = _number(roll_damping, 'viscous_fraction_of_critical', 'roll_damping', 0.0)
    if not 0.0 <= fraction < 1.0:
        raise ValueError(f'roll_damping.viscous_fraction_of_critical must be in [0, 1), '
                         f'got {fraction}')
    reporting = _mapping(document.get('reporting', {}), 'reporting', _REPORTING_KEYS)
    sway_point = _number(reporting, 'sway_point_above_g_m', 'reporting', 0.0)
    panels, method = _hydrodynamics(document.get('hydrodynamics', {}))
    return Vessel(
        name=name, description=str(document.get('description', '')), hull_form=hull_form,
        number_of_demihulls=demihulls, half_separation_m=half_separation,
        stations_m=stations, rho=rho, gravity=gravity, mass_kg=mass,
        centre_of_gravity=np.array([lcg, 0.0, kg - hull_form.draft_m]),
        radii_of_gyration_m=np.array([roll_radius, pitch_radius, yaw_radius]),
        viscous_roll_damping_fraction=fraction, sway_point_above_g_m=sway_point,
        panels_per_demihull=panels, irregular_frequency_method=method)


def _hydrodynamics(section):
    """Return (panels per demihull or None, method name or None) of ``hydrodynamics``."""
    section = _mapping(section, 'hydrodynamics', _HYDRODYNAMICS_KEYS)
    panels = section.get('panels_per_demihull')
    if panels is not None and (isinstance(panels, bool) or not isinstance(panels, int)
                               or panels < MIN_PANELS_PER_DEMIHULL):
        raise ValueError(f'hydrodynamics.panels_per_demihull must be an integer >= '
                         f'{MIN_PANELS_PER_DEMIHULL}, got {panels!r}')
    method = section.get('irregular_frequency_method')
    if method is not None and not isinstance(method, str):
        raise ValueError(f'hydrodynamics.irregular_frequency_method must be a name, '
                         f'got {method!r}')
    return panels, method


def _hull_form(hull, length, base_directory):
    form = _required(hull, 'form', 'hull')
    if form == SUPERELLIPSE_FORM:
        hull_form = SuperellipseHullForm(
            length_m=length,
            half_breadth_m=_positive(hull, 'demihull_half_breadth_m', 'hull'),
            draft_m=_positive(hull, 'draft_m', 'hull'),
            exponent=_positive(hull, 'exponent', 'hull', 4.0),
            parallel_middle_body_fraction=_number(hull, 'parallel_middle_body_fraction',
                                                  'hull', 0.6))
        if not 0.0 <= hull_form.parallel_middle_body_fraction < 1.0:
            raise ValueError('hull.parallel_middle_body_fraction must be in [0, 1)')
        count = hull.get('stations', DEFAULT_STATIONS)
        if not isinstance(count, int) or count < 3:
            raise ValueError(f'hull.stations must be an integer >= 3, got {count!r}')
        return hull_form, np.linspace(-0.5 * length, 0.5 * length, count)
    if form == OFFSETS_FORM:
        file_name = str(_required(hull, 'offsets_file', 'hull'))
        if not os.path.isabs(file_name):
            file_name = os.path.join(base_directory, file_name)
        hull_form = read_offsets(file_name)
        if abs(hull_form.length_m - length) > 1e-6 * length:
            raise ValueError(f'length_m {length} m differs from the offsets stations span '
                             f'{hull_form.length_m} m')
        return hull_form, hull_form.stations_m.copy()
    raise ValueError(f'hull.form must be {SUPERELLIPSE_FORM!r} or {OFFSETS_FORM!r}, '
                     f'got {form!r}')


def read_offsets(path):
    """Read a stations × waterlines CSV of demihull half breadths (see the module docstring)."""
    try:
        with open(path, encoding='utf-8') as stream:
            rows = [row for row in csv.reader(stream)
                    if row and not row[0].lstrip().startswith('#')]
    except OSError as error:
        raise ValueError(f'cannot read offsets file {path}: {error}') from None
    if len(rows) < 3:
        raise ValueError(f'offsets file {path} needs a header and at least two stations')
    header = [cell.strip() for cell in rows[0]]
    if header[0] != 'x_m' or not all(cell.startswith('z=') for cell in header[1:]):
        raise ValueError(f'offsets file {path}: header must be x_m,z=<m>,z=<m>,..., '
                         f'got {header}')
    try:
        waterlines = np.array([float(cell[2:]) for cell in header[1:]])
        table = np.array([[float(cell) for cell in row] for row in rows[1:]])
    except ValueError as error:
        raise ValueError(f'offsets file {path}: not a number: {error}') from None
    if table.ndim != 2 or table.shape[1] != waterlines.size + 1:
        raise ValueError(f'offsets file {path}: every row needs {waterlines.size + 1} values')
    order = np.argsort(waterlines)
    waterlines, breadths = waterlines[order], table[:, 1:][:, order]
    stations = table[:, 0]
    if not np.all(np.isfinite(table)) or np.any(breadths < 0.0):
        raise ValueError(f'offsets file {path}: half breadths must be finite and >= 0')
    if np.any(np.diff(stations) <= 0.0) or np.any(np.diff(waterlines) <= 0.0):
        raise ValueError(f'offsets file {path}: stations and waterlines must be distinct '
                         'and stations ascending')
    if abs(waterlines[-1]) > 1e-9 or waterlines[0] >= 0.0:
        raise ValueError(f'offsets file {path}: the waterlines must run from the keel (z < 0) '
                         'to the calm waterline z=0')
    return OffsetsHullForm(length_m=float(stations[-1] - stations[0]), stations_m=stations,
                           waterlines_m=waterlines, half_breadths_m=breadths)


def _half_separation(document, demihulls, hull_form):
    given = [key for key in ('half_separation_m', 'spacing_ratio') if key in document]
    if demihulls == 1:
        if given:
            raise ValueError(f'a single hull (demihulls: 1) takes no {given[0]}')
        return None
    if len(given) != 1:
        raise ValueError('a catamaran needs exactly one of half_separation_m [m] and '
                         'spacing_ratio (2P/T)')
    if given[0] == 'half_separation_m':
        value = _positive(document, 'half_separation_m', 'the vessel file')
    else:
        value = 0.5 * _positive(document, 'spacing_ratio', 'the vessel file') * hull_form.draft_m
    if value <= hull_form.half_breadth_m:
        raise ValueError(f'half separation {value} m must exceed the demihull half breadth '
                         f'{hull_form.half_breadth_m} m (the demihulls would overlap)')
    return float(value)


def _mass(mass_section, displacement_mass):
    value = _required(mass_section, 'mass_kg', 'mass')
    if value == DISPLACEMENT_MASS:
        return float(displacement_mass)
    mass = _positive(mass_section, 'mass_kg', 'mass')
    if abs(mass - displacement_mass) > MASS_DISPLACEMENT_TOLERANCE * displacement_mass:
        raise ValueError(
            f'mass.mass_kg {mass} kg differs from rho * displaced volume {displacement_mass:.6g}'
            f' kg by more than {MASS_DISPLACEMENT_TOLERANCE:.0%}: the hull would not float '
            'at the given draft')
    return mass


def _mapping(value, where, allowed):
    if not isinstance(value, dict):
        raise ValueError(f'{where} must be a mapping, got {type(value).__name__}')
    unknown = sorted(set(value) - allowed)
    if unknown:
        raise ValueError(f'unknown key(s) {unknown} in {where}; allowed: {sorted(allowed)}')
    return value


def _required(mapping, key, where):
    if key not in mapping:
        raise ValueError(f'missing key {key!r} in {where}')
    return mapping[key]


def _number(mapping, key, where, default=None):
    if key not in mapping:
        if default is None:
            raise ValueError(f'missing key {key!r} in {where}')
        return float(default)
    value = mapping[key]
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ValueError(f'{where}.{key} must be a finite number, got {value!r}')
    return float(value)


def _positive(mapping, key, where, default=None):
    value = _number(mapping, key, where, default)
    if value <= 0.0:
        raise ValueError(f'{where}.{key} must be > 0, got {value}')
    return value
