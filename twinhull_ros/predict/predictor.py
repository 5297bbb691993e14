# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""
The online predictor: RAO database + sea state + speed and heading → statistics, checks.

Everything that does not depend on the inputs is computed once in ``Predictor.__init__``:
the complex transfer functions of every response (motions at G, loads, accelerations and
relative motions at the monitoring points) at every database speed and their squared
moduli. What depends on the sea state only is computed once per sea state: the frequency
sums Σ_ω S Δω ω^p |H|² for the powers p of ω in ω_e^n = ω^n (1 − ω U cos β / g)^n,
expanded in the powers of cos β (``Predictor.moments``). A ``predict`` call for a new
speed and heading then needs the direction weights of the sea on the database headings,
one matrix-vector product over the heading window, one product with the speed
interpolation weights times the powers of −U/g, and a few scalars for the criteria; the
per-response and per-check objects of the result are built when first read.
``docs/predictor.md`` gives the physics, the approximations and the sources of the
default limits.

Responses at a monitoring point P (r = r_P − r_G, body axes, motions at G, surge
neglected as in the database):

* displacement ξ_P = ξ_G + θ × r, θ = (roll, pitch, yaw);
* acceleration components are what a deck-fixed accelerometer reads (specific force,
  linearised): x: −ω_e² ξ_x − g·pitch, y: −ω_e² ξ_y + g·roll (the gravity component of
  roll that seakeeping criteria include in the lateral acceleration), z: −ω_e² ξ_z;
* relative vertical motion between the incident wave surface at (x_P, y_P) and the
  cross-deck underside above it: e^{−ik(x_P cos β + y_P sin β)} − ξ_z, positive when the
  water rises towards the deck; radiated and diffracted waves and the hulls' swell-up are
  neglected. Wet-deck slamming: the relative motion exceeds the air gap (Ochi 1964), with
  an optional threshold relative velocity.
"""

import bisect
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
import functools
import math
import numbers

import numpy as np

from twinhull_ros.config_files import read_yaml_file
from twinhull_ros.constants import GRAVITY_M_S2
from twinhull_ros.predict import criteria
from twinhull_ros.responses import LOAD_NAMES, MOTION_NAMES, RESPONSE_UNITS
from twinhull_ros.seastate import spectra, statistics
from twinhull_ros.seastate.statistics import MOMENT_ORDERS

ACCELERATION_AXES = ('x', 'y', 'z')
"""Components of the point accelerations, body axes."""

ROTATION_MOTIONS = ('roll', 'pitch', 'yaw')
"""Motions measured in radians (limits given in degrees in profiles)."""

TRANSLATION_MOTIONS = ('sway', 'heave')
"""Motions measured in metres."""

DEFAULT_EXPOSURE_TIME_S = 3.0 * 3600.0
"""Exposure time of the most probable maximum [s]: a 3-hour sea state."""

DEFAULT_SPREADING_DIRECTIONS = 31
"""Quadrature directions of a spread sea."""

DEFAULT_MINIMUM_ENERGY_FRACTION = 0.8
"""Least share of the sea's m0 that must fall inside the database frequency range."""

SPEED_TOLERANCE_M_S = 1e-9
"""Speeds this close outside the database range are taken at its end (float rounding)."""

HEADING_UNIFORMITY_TOLERANCE = 1e-6
"""Relative tolerance on the spacing of the database headings."""

PER_METRE_OF_WAVE = '/m'
"""Suffix of the database's RAO units (per metre of wave amplitude)."""

SPREADING_CACHE_SIZE = 64
"""Spreading exponents whose direction quadrature the predictor keeps."""

FREQUENCY_POWERS = (0, 2, 3, 4, 5, 6, 7, 8)
"""Powers p of ω in the expansion of ω_e^n = ω^n (1 − aω)^n for n = 0, 2, 4."""

_SPEED_FACTOR_ORDERS = np.arange(5.0)
"""Powers d = 0..4 of (−a) in that expansion."""


def _encounter_expansion():
    """(5, 3·P) binomial coefficients: ω_e^n = Σ_d C(n, d) (−a)^d ω^{n+d}, n = 0, 2, 4."""
    expansion = np.zeros((_SPEED_FACTOR_ORDERS.size, len(MOMENT_ORDERS), len(FREQUENCY_POWERS)))
    for moment, order in enumerate(MOMENT_ORDERS):
        for power in range(order + 1):
            expansion[power, moment, FREQUENCY_POWERS.index(order + power)] = math.comb(
                order, power)
    return expansion.reshape(_SPEED_FACTOR_ORDERS.size, -1)


_NOTHING_VALIDATED = object()
"""Marks a predictor that has not validated a sea state yet (None is a bad input)."""

FULL_CIRCLE_RAD = 2.0 * math.pi
"""One turn [rad]."""

_ENCOUNTER_EXPANSION = _encounter_expansion()

_MOMENT_EXPANSION = _ENCOUNTER_EXPANSION.reshape(
    _SPEED_FACTOR_ORDERS.size, len(MOMENT_ORDERS), len(FREQUENCY_POWERS))
"""(5, 3, P): the same table, E[d, n, p] = C(n, d) where p = n + d."""

EXTRA_WINDOW_HEADINGS = 4
"""
A spread sea's heading window spans at most B + 4 database headings (its directions lie
within ±π: at most B + 1 steps between the lowest and highest neighbouring heading, plus
the upper neighbours of a shifted window); the repeated heading axis is that much longer
than 2B, so no window wraps."""

NEGLIGIBLE_ENERGY_LOSS_FRACTION = 0.99
"""Above this share of the sea inside the database frequencies the message is plain 'ok'."""


@dataclass(frozen=True)
class ResponseStatistics:
    """
    Short-term statistics of one response (``seastate.statistics``).

    Attributes
    ----------
    m0, m2, m4 : float
        Spectral moments in encounter frequency [unit², unit²/s², unit²/s⁴].
    rms : float
        √m0 [unit].
    significant_amplitude : float
        2√m0 [unit].
    zero_crossing_period_s : float
        2π√(m0/m2) [s] (inf if m2 = 0).
    most_probable_maximum : float
        √(2 m0 ln N) in the profile's exposure time [unit].
    unit : str
        Unit of the response ('m', 'rad', 'm/s^2', 'N', 'N*m').

    """

    m0: float
    m2: float
    m4: float
    rms: float
    significant_amplitude: float
    zero_crossing_period_s: float
    most_probable_maximum: float
    unit: str


RMS, MOST_PROBABLE_MAXIMUM, SLAMMING_PROBABILITY = 'rms', 'most_probable_maximum', 'slamming'
"""What a criterion checks: a response's RMS or most probable maximum, or a point's
slamming probability."""


def _fast_instance(cls, values):
    """
    Return a frozen dataclass instance of ``cls`` filled from the dict ``values`` at once.

    The generated ``__init__`` costs about 2 µs per object in per-field ``__setattr__``
    calls; the result is an ordinary instance (fields, equality, hash, repr).
    """
    item = object.__new__(cls)
    object.__setattr__(item, '__dict__', values)
    return item


class _ResponseTable:
    """
    The statistics of every response of one prediction: m0, m2, m4, RMS as lists.

    ``ResponseStatistics`` objects (with the period and the most probable maximum) are
    built on first access only: an update computes what its criteria and outputs need,
    while most callers read a few objects (the node reads the significant amplitudes and
    the criterion levels).
    """

    __slots__ = ('_m0', '_m2', '_m4', '_rms', '_exposure_time_s', '_units', '_items',
                 '_significant')

    def __init__(self, m0, m2, m4, rms, exposure_time_s, units):
        self._m0 = m0
        self._m2 = m2
        self._m4 = m4
        self._rms = rms
        self._exposure_time_s = exposure_time_s
        self._units = units
        self._items = None
        self._significant = None

    def item(self, row):
        """Return the ResponseStatistics of response ``row`` (built once)."""
        items = self._items
        if items is None:
            items = self._items = [None] * len(self._units)
        item = items[row]
        if item is None:
            m0, m2, root = self._m0[row], self._m2[row], self._rms[row]
            item = items[row] = _fast_instance(ResponseStatistics, {
                'm0': m0, 'm2': m2, 'm4': self._m4[row], 'rms': root,
                'significant_amplitude': statistics.SIGNIFICANT_AMPLITUDE_FACTOR * root,
                'zero_crossing_period_s': statistics.zero_crossing_period_s(m0, m2),
                'most_probable_maximum': statistics.most_probable_maximum_value(
                    m0, m2, self._exposure_time_s),
                'unit': self._units[row]})
        return item

    def significant(self):
        """Return the significant amplitudes of every response as a list of floats."""
        if self._significant is None:
            factor = statistics.SIGNIFICANT_AMPLITUDE_FACTOR
            self._significant = [factor * root for root in self._rms]
        return self._significant


class _TableView(Mapping):
    """Read-only mapping over the rows of a response table: keys without building values."""

    __slots__ = ('_table', '_rows')

    def __init__(self, table, rows):
        self._table = table
        self._rows = rows

    def __contains__(self, key):
        """Tell whether the view holds ``key`` (without building its value)."""
        return key in self._rows

    def __iter__(self):
        """Iterate over the keys, in output order."""
        return iter(self._rows)

    def __len__(self):
        """Return the number of keys."""
        return len(self._rows)


class ResponseView(_TableView):
    """
    Read-only mapping name → ResponseStatistics over one prediction's response table.

    Equal to a dict with the same items; each value is built on first access.
    """

    __slots__ = ()

    def __getitem__(self, name):
        """Return the statistics of response ``name``."""
        return self._table.item(self._rows[name])

    def __repr__(self):
        """Represent as the equal dict."""
        return repr(dict(self.items()))

    def significant_amplitudes(self, names):
        """Significant amplitudes of ``names`` (0 for a name not held), without objects."""
        significant, rows = self._table.significant(), self._rows
        return [significant[rows[name]] if name in rows else 0.0 for name in names]


class PointView(_TableView):
    """Read-only mapping point name → ResponseView of its acceleration components."""

    __slots__ = ()

    def __getitem__(self, point):
        """Return the ResponseView {'x', 'y', 'z'} of ``point``."""
        return ResponseView(self._table, self._rows[point])

    def __repr__(self):
        """Represent as the equal dict of dicts."""
        return repr({point: dict(view.items()) for point, view in self.items()})


def significant_amplitudes(responses, names):
    """
    Significant amplitudes of ``names`` in a mapping name → ResponseStatistics.

    0 for a name the mapping does not hold. A ``ResponseView`` answers without building
    its statistics objects; any other mapping (e.g. a dict) is read item by item.
    """
    fast = getattr(responses, 'significant_amplitudes', None)
    if fast is not None:
        return fast(names)
    return [0.0 if responses.get(name) is None else float(
        responses[name].significant_amplitude) for name in names]


class CheckSequence(Sequence):
    """
    The criterion checks of one prediction, profile order; equal to the tuple of them.

    Nothing is evaluated until first read: ``levels`` (the levels only) or any check (the
    CriterionCheck objects). The node publishes the outputs first and reads the levels
    after, so its output latency does not include the criteria.
    """

    __slots__ = ('_specs', '_evaluate', '_evaluated', '_checks')

    def __init__(self, specs, evaluate):
        """
        Keep the criterion ``specs`` and ``evaluate``.

        ``evaluate()`` returns the (values, ratios, levels) lists of every criterion.
        """
        self._specs = specs
        self._evaluate = evaluate
        self._evaluated = None
        self._checks = None

    def _values_ratios_levels(self):
        """Return (values, ratios, levels), evaluated once."""
        if self._evaluated is None:
            values, ratios, levels = self._evaluate()
            self._evaluated = values, ratios, tuple(levels)
        return self._evaluated

    @property
    def levels(self):
        """Level ('OK', 'WARN', 'ERROR') of every check, in order, without the objects."""
        return self._values_ratios_levels()[2]

    def _built(self):
        """Return the tuple of CriterionCheck (built once)."""
        if self._checks is None:
            values, ratios, levels = self._values_ratios_levels()
            self._checks = tuple(
                _fast_instance(criteria.CriterionCheck, {
                    'name': name, 'value': value, 'limit': limit, 'ratio': ratio,
                    'level': level, 'unit': unit, 'description': text})
                for (name, _, _, limit, unit, text), value, ratio, level in zip(
                    self._specs, values, ratios, levels))
        return self._checks

    def __getitem__(self, index):
        """Return check ``index`` (or a tuple for a slice)."""
        return self._built()[index]

    def __iter__(self):
        """Iterate over the checks."""
        return iter(self._built())

    def __len__(self):
        """Return the number of checks."""
        return len(self._specs)

    def __eq__(self, other):
        """Equal to any sequence of the same checks (a tuple in particular)."""
        if not isinstance(other, Sequence) or isinstance(other, str):
            return NotImplemented
        return self._built() == tuple(other)

    __hash__ = None

    def __repr__(self):
        """Represent as the equal tuple."""
        return repr(self._built())


@dataclass(frozen=True)
class Prediction:
    """
    The result of one ``Predictor.predict`` call.

    Attributes
    ----------
    ok : bool
        False when the inputs could not be used; then every dict is empty and ``checks``
        is empty, and ``message`` says why.
    message : str
        'ok', a note (e.g. the share of the sea outside the database), or the reason.
    motions : mapping str → ResponseStatistics
        'sway', 'heave' [m], 'roll', 'pitch', 'yaw' [rad] at G. From ``predict`` a
        ``ResponseView`` (read-only, equal to the dict of the same items, objects built on
        first access), as are the other mappings of statistics.
    accelerations : mapping str → mapping str → ResponseStatistics
        Point name → {'x', 'y', 'z'} [m/s²] (accelerometer reading, see module docstring).
    relative_motions : mapping str → ResponseStatistics
        Point name → wave elevation relative to the cross-deck underside [m] (points with
        an air gap only).
    slamming_probability : dict str → float
        Point name → probability of wet-deck slamming per encounter cycle.
    loads : mapping str → ResponseStatistics
        ``rao.database.LOAD_NAMES`` present in the database [N, N·m].
    checks : sequence of CriterionCheck
        One per configured criterion, in profile order (from ``predict`` a
        ``CheckSequence``, equal to the tuple of the same checks).
    inputs : dict
        'speed_m_s', 'beta_rad' (wrapped to [0, 2π)), 'sea_state', 'energy_fraction'
        (share of the sea's m0 inside the database frequencies; NaN if not evaluated).

    """

    ok: bool
    message: str
    motions: dict = field(default_factory=dict)
    accelerations: dict = field(default_factory=dict)
    relative_motions: dict = field(default_factory=dict)
    slamming_probability: dict = field(default_factory=dict)
    loads: dict = field(default_factory=dict)
    checks: tuple = ()
    inputs: dict = field(default_factory=dict)

    @property
    def check_levels(self):
        """Level ('OK', 'WARN', 'ERROR') of every check, in order, without building them."""
        levels = getattr(self.checks, 'levels', None)
        return levels if levels is not None else tuple(check.level for check in self.checks)


# ----------------------------------------------------------------------------- profile


@dataclass(frozen=True)
class MonitoringPoint:
    """
    A named point of the vessel where accelerations (and slamming) are predicted.

    Attributes
    ----------
    name : str
        Point name ('bridge', 'laboratory', 'working_deck', ...).
    position_m : tuple of 3 float
        (x, y, z) in body axes from O (midship, centre plane, calm waterline) [m].
    air_gap_m : float or None
        Height of the cross-deck underside above the calm waterline at (x, y) [m]; None
        for a point with no wet deck below it (no relative motion, no slamming).
    vertical_acceleration_rms_limit_m_s2, lateral_acceleration_rms_limit_m_s2 : float or None
        Limits of the RMS accelerations [m/s²]; None: not checked.
    slamming_probability_limit : float or None
        Limit of the slamming probability per cycle; None: not checked.

    """

    name: str
    position_m: tuple
    air_gap_m: float | None = None
    vertical_acceleration_rms_limit_m_s2: float | None = None
    lateral_acceleration_rms_limit_m_s2: float | None = None
    slamming_probability_limit: float | None = None


@dataclass(frozen=True)
class PredictorProfile:
    """
    Vessel-specific predictor settings (``load_profile`` reads them from YAML).

    Attributes
    ----------
    name : str
        Profile (vessel) name.
    points : tuple of MonitoringPoint
        Monitoring points, names unique.
    motion_rms_limits : dict str → float
        Motion name → limit of its RMS [m or rad].
    design_loads : dict str → float
        Load name → design load [N or N·m], checked against the most probable maximum in
        ``exposure_time_s``.
    warning_ratio : float
        Ratio value/limit from which a check is WARN (0 < r ≤ 1).
    exposure_time_s : float
        Exposure time of the most probable maxima [s].
    spreading_direction_count : int
        Directions of the quadrature of a spread sea.
    slamming_threshold_velocity_m_s : float
        Threshold relative velocity of wet-deck slamming [m/s] (0: exceedance only).
    minimum_energy_fraction : float
        Predictions need at least this share of the sea's m0 inside the database's
        frequency range.
    source : str
        Where the profile came from (file path), for messages.

    """

    name: str
    points: tuple
    motion_rms_limits: dict = field(default_factory=lambda: {
        'roll': math.radians(criteria.NORDFORSK_ROLL_RMS_DEG)})
    design_loads: dict = field(default_factory=dict)
    warning_ratio: float = criteria.DEFAULT_WARNING_RATIO
    exposure_time_s: float = DEFAULT_EXPOSURE_TIME_S
    spreading_direction_count: int = DEFAULT_SPREADING_DIRECTIONS
    slamming_threshold_velocity_m_s: float = 0.0
    minimum_energy_fraction: float = DEFAULT_MINIMUM_ENERGY_FRACTION
    source: str = ''


_PROFILE_KEYS = ('name', 'warning_ratio', 'exposure_time_s', 'spreading_directions',
                 'slamming_threshold_velocity_m_s', 'minimum_energy_fraction',
                 'motion_limits', 'design_loads', 'points')
_POINT_KEYS = ('position_m', 'air_gap_m', 'limits')
_POINT_LIMIT_KEYS = ('vertical_acceleration_rms_g', 'lateral_acceleration_rms_g',
                     'slamming_probability')
_POINT_LIMIT_DEFAULTS = {
    'vertical_acceleration_rms_g': criteria.NORDFORSK_VERTICAL_ACCELERATION_RMS_G,
    'lateral_acceleration_rms_g': criteria.NORDFORSK_LATERAL_ACCELERATION_RMS_G,
    'slamming_probability': criteria.NORDFORSK_SLAMMING_PROBABILITY,
}
_MOTION_LIMIT_KEYS = {f'{name}_rms_deg': name for name in ROTATION_MOTIONS}
_MOTION_LIMIT_KEYS.update({f'{name}_rms_m': name for name in TRANSLATION_MOTIONS})
_MOTION_LIMIT_DEFAULTS = {'roll_rms_deg': criteria.NORDFORSK_ROLL_RMS_DEG}


def _number(where, value, low=None, high=None, low_open=False):
    """Return ``value`` as a finite float within bounds, or raise ValueError at ``where``."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        hint = ''
        if isinstance(value, str) and _looks_numeric(value):
            hint = ' (YAML 1.1 reads 1e6 as text: write 1.0e+6)'
        raise ValueError(f'{where} must be a number, got {value!r}{hint}')
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f'{where} must be finite, got {value!r}')
    if low is not None and (value <= low if low_open else value < low):
        relation = '>' if low_open else '>='
        raise ValueError(f'{where} must be {relation} {low:g}, got {value:g}')
    if high is not None and value > high:
        raise ValueError(f'{where} must be <= {high:g}, got {value:g}')
    return value


def _is_real(value):
    """Tell whether ``value`` is a real number (numpy scalars included, bool excluded)."""
    # a float (what the node passes) first: the abstract-class check is the slow one
    return type(value) is float or (isinstance(value, numbers.Real)
                                    and not isinstance(value, (bool, np.bool_)))


def _looks_numeric(text):
    """Tell whether ``text`` parses as a float (a number YAML left as a string)."""
    try:
        float(text)
    except ValueError:
        return False
    return True


def _mapping(where, value):
    """Return ``value`` if it is a mapping with string keys (None → {}), else raise."""
    if value is None:
        return {}
    if not isinstance(value, dict) or not all(isinstance(key, str) for key in value):
        raise ValueError(f'{where} must be a mapping of names, got {value!r}')
    return value


def _unknown_keys(where, mapping, allowed):
    """Raise ValueError naming keys of ``mapping`` that are not in ``allowed``."""
    unknown = sorted(set(mapping) - set(allowed))
    if unknown:
        raise ValueError(f'{where}: unknown key(s) {unknown}; allowed: {sorted(allowed)}')


def _optional_limit(where, value, high=None):
    """Return a positive limit, or None for a disabled check (YAML null)."""
    return None if value is None else _number(where, value, 0.0, high, low_open=True)


def _point_from_mapping(where, name, entry):
    """Build one MonitoringPoint from its YAML mapping."""
    entry = _mapping(where, entry)
    _unknown_keys(where, entry, _POINT_KEYS)
    position = entry.get('position_m')
    if not isinstance(position, (list, tuple)) or len(position) != 3:
        raise ValueError(f'{where}.position_m must be [x, y, z] in metres, got {position!r}')
    position = tuple(_number(f'{where}.position_m[{index}]', value)
                     for index, value in enumerate(position))
    air_gap = entry.get('air_gap_m')
    if air_gap is not None:
        air_gap = _number(f'{where}.air_gap_m', air_gap, 0.0, low_open=True)
    limits = _mapping(f'{where}.limits', entry.get('limits'))
    _unknown_keys(f'{where}.limits', limits, _POINT_LIMIT_KEYS)
    values = {key: limits.get(key, default) for key, default in _POINT_LIMIT_DEFAULTS.items()}
    vertical = _optional_limit(f'{where}.limits.vertical_acceleration_rms_g',
                               values['vertical_acceleration_rms_g'])
    lateral = _optional_limit(f'{where}.limits.lateral_acceleration_rms_g',
                              values['lateral_acceleration_rms_g'])
    slamming = _optional_limit(f'{where}.limits.slamming_probability',
                               values['slamming_probability'], high=1.0)
    if air_gap is None:
        # no wet deck above the water at this point: nothing can slam
        slamming = None
    g = criteria.STANDARD_GRAVITY_M_S2
    return MonitoringPoint(
        name=name, position_m=position, air_gap_m=air_gap,
        vertical_acceleration_rms_limit_m_s2=None if vertical is None else vertical * g,
        lateral_acceleration_rms_limit_m_s2=None if lateral is None else lateral * g,
        slamming_probability_limit=slamming)


def profile_from_mapping(mapping, source=''):
    """
    Validate a profile mapping (as read from YAML) and build the PredictorProfile.

    Missing limits take the NORDFORSK 1987 defaults of ``criteria``; a limit set to null
    disables that check. Raises ValueError naming the offending key and value.
    """
    where = f'profile {source}' if source else 'profile'
    mapping = _mapping(where, mapping)
    _unknown_keys(where, mapping, _PROFILE_KEYS)
    name = mapping.get('name', source or 'unnamed')
    if not isinstance(name, str) or not name:
        raise ValueError(f'{where}: name must be a non-empty string, got {name!r}')
    points_entry = _mapping(f'{where}: points', mapping.get('points'))
    if not points_entry:
        raise ValueError(f'{where}: points must name at least one monitoring point')
    points = tuple(_point_from_mapping(f'{where}: points.{point}', point, entry)
                   for point, entry in points_entry.items())

    motion_entry = _mapping(f'{where}: motion_limits', mapping.get('motion_limits'))
    _unknown_keys(f'{where}: motion_limits', motion_entry, _MOTION_LIMIT_KEYS)
    motion_values = dict(_MOTION_LIMIT_DEFAULTS)
    motion_values.update(motion_entry)
    motion_limits = {}
    for key, value in motion_values.items():
        limit = _optional_limit(f'{where}: motion_limits.{key}', value)
        if limit is not None:
            motion = _MOTION_LIMIT_KEYS[key]
            motion_limits[motion] = math.radians(limit) if key.endswith('_deg') else limit

    loads_entry = _mapping(f'{where}: design_loads', mapping.get('design_loads'))
    _unknown_keys(f'{where}: design_loads', loads_entry, LOAD_NAMES)
    design_loads = {}
    for load, value in loads_entry.items():
        limit = _optional_limit(f'{where}: design_loads.{load}', value)
        if limit is not None:
            design_loads[load] = limit

    warning_ratio = mapping.get('warning_ratio', criteria.DEFAULT_WARNING_RATIO)
    try:
        criteria.validate_warning_ratio(warning_ratio)
    except ValueError as error:
        raise ValueError(f'{where}: {error}') from None
    direction_count = mapping.get('spreading_directions', DEFAULT_SPREADING_DIRECTIONS)
    if isinstance(direction_count, bool) or not isinstance(direction_count, int) or not (
            1 <= direction_count <= 1000):
        raise ValueError(f'{where}: spreading_directions must be an integer in [1, 1000], '
                         f'got {direction_count!r}')
    return PredictorProfile(
        name=name, points=points, motion_rms_limits=motion_limits, design_loads=design_loads,
        warning_ratio=float(warning_ratio),
        exposure_time_s=_number(f'{where}: exposure_time_s',
                                mapping.get('exposure_time_s', DEFAULT_EXPOSURE_TIME_S),
                                0.0, low_open=True),
        spreading_direction_count=direction_count,
        slamming_threshold_velocity_m_s=_number(
            f'{where}: slamming_threshold_velocity_m_s',
            mapping.get('slamming_threshold_velocity_m_s', 0.0), 0.0),
        minimum_energy_fraction=_number(
            f'{where}: minimum_energy_fraction',
            mapping.get('minimum_energy_fraction', DEFAULT_MINIMUM_ENERGY_FRACTION), 0.0, 1.0),
        source=str(source))


def load_profile(path):
    """
    Read and validate a predictor profile YAML file (``config/profiles/*.yaml``).

    Raises ValueError with the file and the reason (unreadable file, bad YAML, bad value).
    """
    mapping = read_yaml_file(path, 'predictor profile')
    return profile_from_mapping(mapping, source=str(path))


# --------------------------------------------------------------------------- predictor


def _load_unit(database, name):
    """Return the unit of load ``name`` (the database's unit per metre of wave, less '/m')."""
    if hasattr(database, 'unit'):
        unit = database.unit(name)
    else:
        unit = RESPONSE_UNITS.get(name, '')
    return unit[:-len(PER_METRE_OF_WAVE)] if unit.endswith(PER_METRE_OF_WAVE) else unit


def _validate_database(database):
    """Raise ValueError unless ``database`` has the grids and responses the predictor needs."""
    omega = np.asarray(database.wave_frequency, dtype=float)
    heading = np.asarray(database.heading, dtype=float)
    speed = np.asarray(database.speed, dtype=float)
    rao = np.asarray(database.rao)
    if omega.ndim != 1 or omega.size < 2 or not np.all(np.isfinite(omega)) or np.any(
            omega <= 0.0) or np.any(np.diff(omega) <= 0.0):
        raise ValueError('database wave_frequency must be >= 2 positive ascending values')
    count = heading.size
    if heading.ndim != 1 or count < 2 or not np.all(np.isfinite(heading)):
        raise ValueError('database heading must be >= 2 finite values over [0, 2pi)')
    step = 2.0 * math.pi / count
    if not np.allclose(np.diff(heading), step, rtol=HEADING_UNIFORMITY_TOLERANCE,
                       atol=0.0) or not 0.0 <= heading[0] < step:
        raise ValueError(f'database headings must be uniform over [0, 2pi): {count} values '
                         f'{step:.6g} rad apart starting in [0, {step:.6g})')
    if speed.ndim != 1 or speed.size < 1 or not np.all(np.isfinite(speed)) or np.any(
            np.diff(speed) <= 0.0):
        raise ValueError('database speed must be finite and ascending')
    names = tuple(database.response_names)
    missing = [name for name in MOTION_NAMES if name not in names]
    if missing:
        raise ValueError(f'database lacks the motions {missing}; it has {names}')
    expected = (speed.size, count, len(names), omega.size)
    if rao.shape != expected:
        raise ValueError(f'database rao has shape {rao.shape}, expected {expected} '
                         '(speed, heading, response, wave frequency)')
    if not np.all(np.isfinite(rao)):
        raise ValueError('database rao holds NaN or inf')


@dataclass(frozen=True)
class _ResponseLayout:
    """Where each output sits in the response axis of the precomputed tables."""

    motions: tuple
    loads: tuple
    accelerations: tuple
    relative_motions: tuple
    units: tuple


class Predictor:
    """
    Short-term response predictions of one vessel from its RAO database.

    Parameters
    ----------
    database : rao.database.RaoDatabase
        RAOs over (speed, heading, wave frequency); headings uniform over the full circle.
    profile : PredictorProfile
        Monitoring points, limits and statistics settings.

    Raises ValueError if the database or the profile cannot be used (a start-up error).

    """

    def __init__(self, database, profile):
        _validate_database(database)
        if not isinstance(profile, PredictorProfile):
            raise ValueError(f'expected a PredictorProfile, got {type(profile).__name__}')
        self._profile = profile
        self._gravity = float(database.metadata.get('gravity', GRAVITY_M_S2))
        self._omega = np.asarray(database.wave_frequency, dtype=float)
        self._frequency_weights = statistics.trapezoid_weights(self._omega)
        self._speed = np.asarray(database.speed, dtype=float)
        self._speed_range = (float(self._speed[0]), float(self._speed[-1]))
        self._speed_list = self._speed.tolist()
        self._last_sea_state = None
        self._last_terms = None
        self._spreading = {}
        heading = np.asarray(database.heading, dtype=float)
        self._heading_count = heading.size
        self._heading_origin = float(heading[0])
        self._heading_step = 2.0 * math.pi / heading.size
        self._point_names = tuple(point.name for point in profile.points)
        if len(set(self._point_names)) != len(self._point_names):
            raise ValueError(f'monitoring point names are not unique: {self._point_names}')

        transfer, self._layout = self._transfer_functions(database, profile)
        squared = np.abs(transfer) ** 2                                # (U, B, R, W)
        self._response_count = squared.shape[2]
        self._speed_count = squared.shape[0]
        # (B, W, U·R): contracted with the sea's energy times powers of ω once per sea state
        self._tables = np.ascontiguousarray(squared.transpose(1, 3, 0, 2)).reshape(
            heading.size, self._omega.size, -1)
        # heading windows up to B + EXTRA_WINDOW_HEADINGS long never wrap in this axis
        self._extended_headings = np.arange(
            2 * heading.size + EXTRA_WINDOW_HEADINGS) % heading.size
        # cos^d β of each heading, d = 0..4: with (−U/g)^d the powers of −a = −U cos β / g
        self._cos_powers = np.cos(heading)[:, None] ** _SPEED_FACTOR_ORDERS[None, :]
        self._validated_sea_state = _NOTHING_VALIDATED
        self._omega_powers = self._omega[None, :] ** np.array(FREQUENCY_POWERS,
                                                              dtype=float)[:, None]
        self._spectrum = spectra.GridSpectrum(self._omega)
        self._prepare_checks(database)

    # -- set-up ------------------------------------------------------------------------

    def _transfer_functions(self, database, profile):
        """Complex transfer functions of every output, (U, B, R, W), and their layout."""
        names = tuple(database.response_names)
        rao = np.asarray(database.rao, dtype=complex)
        motion = {name: rao[:, :, names.index(name), :] for name in MOTION_NAMES}
        loads = tuple(name for name in LOAD_NAMES if name in names)
        heading = np.asarray(database.heading, dtype=float)[None, :, None]
        omega = self._omega[None, None, :]
        speed = self._speed[:, None, None]
        wave_number = omega ** 2 / self._gravity
        omega_e = omega - wave_number * speed * np.cos(heading)
        centrifugal = -omega_e ** 2                                  # d²/dt² of e^{iω_e t}
        g = self._gravity
        centre = np.asarray(database.centre_of_gravity, dtype=float)

        rows = [motion[name] for name in MOTION_NAMES]
        units = ['m' if name in TRANSLATION_MOTIONS else 'rad' for name in MOTION_NAMES]
        for name in loads:
            rows.append(rao[:, :, names.index(name), :])
            units.append(_load_unit(database, name))
        accelerations, relative = [], []
        for point in profile.points:
            x, y, z = point.position_m
            dx, dy, dz = np.asarray(point.position_m) - centre
            roll, pitch, yaw = motion['roll'], motion['pitch'], motion['yaw']
            # surge is not in the database (strip theory): x has rotations only
            displacement_x = pitch * dz - yaw * dy
            displacement_y = motion['sway'] + yaw * dx - roll * dz
            displacement_z = motion['heave'] + roll * dy - pitch * dx
            accelerations.append(tuple(range(len(rows), len(rows) + 3)))
            rows.append(centrifugal * displacement_x - g * pitch)
            rows.append(centrifugal * displacement_y + g * roll)
            rows.append(centrifugal * displacement_z)
            units.extend(['m/s^2'] * 3)
            if point.air_gap_m is not None:
                wave = np.exp(-1j * wave_number * (x * np.cos(heading) + y * np.sin(heading)))
                relative.append((point.name, len(rows)))
                rows.append(np.broadcast_to(wave, displacement_z.shape) - displacement_z)
                units.append('m')
        layout = _ResponseLayout(
            motions=tuple((name, index) for index, name in enumerate(MOTION_NAMES)),
            loads=tuple((name, len(MOTION_NAMES) + index) for index, name in enumerate(loads)),
            accelerations=tuple(zip(self._point_names, accelerations)),
            relative_motions=tuple(relative),
            units=tuple(units))
        return np.stack(rows, axis=2), layout

    def _prepare_checks(self, database):
        """Precompute (name, statistic, row or point index, limit, unit, description)."""
        profile = self._profile
        g = criteria.STANDARD_GRAVITY_M_S2
        motion_rows = dict(self._layout.motions)
        load_rows = dict(self._layout.loads)
        slamming_index = {name: index for index, (name, _) in enumerate(
            self._layout.relative_motions)}
        gaps = {point.name: point.air_gap_m for point in profile.points}
        self._relative_points = tuple(name for name, _ in self._layout.relative_motions)
        self._relative_rows = tuple(row for _, row in self._layout.relative_motions)
        self._air_gaps = tuple(gaps[name] for name in self._relative_points)
        specs = []
        for motion, limit in profile.motion_rms_limits.items():
            if motion in ROTATION_MOTIONS:
                text = f'RMS {motion} at G (limit {math.degrees(limit):.3g} deg)'
                unit = 'rad'
            else:
                text = f'RMS {motion} at G (limit {limit:.3g} m)'
                unit = 'm'
            specs.append((f'{motion}_rms', RMS, motion_rows[motion], limit, unit, text))
        for point, (row_x, row_y, row_z) in zip(profile.points, dict(
                self._layout.accelerations).values()):
            if point.vertical_acceleration_rms_limit_m_s2 is not None:
                limit = point.vertical_acceleration_rms_limit_m_s2
                specs.append((f'{point.name}.vertical_acceleration_rms', RMS, row_z, limit,
                              'm/s^2', f'RMS vertical acceleration at {point.name} '
                              f'(limit {limit / g:.3g} g)'))
            if point.lateral_acceleration_rms_limit_m_s2 is not None:
                limit = point.lateral_acceleration_rms_limit_m_s2
                specs.append((f'{point.name}.lateral_acceleration_rms', RMS, row_y, limit,
                              'm/s^2', f'RMS lateral acceleration incl. g*roll at '
                              f'{point.name} (limit {limit / g:.3g} g)'))
            if point.slamming_probability_limit is not None:
                specs.append((f'{point.name}.slamming_probability', SLAMMING_PROBABILITY,
                              slamming_index[point.name], point.slamming_probability_limit, '1',
                              f'wet-deck slamming probability per cycle at {point.name} '
                              f'(air gap {point.air_gap_m:.3g} m)'))
        for load, limit in profile.design_loads.items():
            if load not in load_rows:
                raise ValueError(f'profile {profile.name!r} has a design load for {load!r}, '
                                 f'which the database does not hold ({database.response_names})')
            unit = self._layout.units[load_rows[load]]
            specs.append((f'{load}_mpm', MOST_PROBABLE_MAXIMUM, load_rows[load], limit, unit,
                          f'most probable maximum {load} in {profile.exposure_time_s:g} s '
                          f'against the design load'))
        self._check_specs = tuple(specs)
        self._check_sources = tuple((statistic, index, limit)
                                    for _, statistic, index, limit, _, _ in specs)
        self._level_bounds = criteria.level_bounds(profile.warning_ratio)
        # the rows of each output mapping, shared by every prediction's views
        layout = self._layout
        self._motion_rows = dict(layout.motions)
        self._load_rows = dict(layout.loads)
        self._relative_motion_rows = dict(layout.relative_motions)
        self._acceleration_rows = {point: dict(zip(ACCELERATION_AXES, rows))
                                   for point, rows in layout.accelerations}

    # -- API -----------------------------------------------------------------------------

    @property
    def profile(self):
        """Return the PredictorProfile in use."""
        return self._profile

    @property
    def point_names(self):
        """Names of the monitoring points, profile order."""
        return self._point_names

    @property
    def speed_range_m_s(self):
        """(lowest, highest) speed of the database [m/s]; predictions need one inside."""
        return self._speed_range

    def _failure(self, message, sea_state, speed_m_s, beta_rad, energy_fraction=math.nan):
        """Return an ok=False Prediction carrying the reason and the inputs as received."""
        return Prediction(ok=False, message=message, inputs={
            'speed_m_s': speed_m_s, 'beta_rad': beta_rad, 'sea_state': sea_state,
            'energy_fraction': energy_fraction})

    def _check_inputs(self, sea_state, speed_m_s, beta_rad):
        """Reason why the inputs cannot be used, or None."""
        # a SeaState is immutable: the object validated last time needs no second look
        # (the node passes the same one with every navigation update)
        if sea_state is not self._validated_sea_state:
            try:
                spectra.validate_sea_state(sea_state)
            except ValueError as error:
                return f'invalid sea state: {error}'
            self._validated_sea_state = sea_state
        low, high = self._speed_range
        if not _is_real(speed_m_s) or not math.isfinite(speed_m_s):
            return f'invalid speed {speed_m_s!r} m/s: not a finite number'
        if not low - SPEED_TOLERANCE_M_S <= speed_m_s <= high + SPEED_TOLERANCE_M_S:
            return (f'speed {speed_m_s:.4g} m/s is outside the database range '
                    f'[{low:.4g}, {high:.4g}] m/s')
        if not _is_real(beta_rad) or not math.isfinite(beta_rad):
            return f'invalid wave heading beta {beta_rad!r} rad: not a finite number'
        return None

    def _speed_coefficients(self, speed_m_s):
        """
        (first table index, table count, coefficients) of the speed in the moments.

        The coefficients are w_k (−U/g)^d for the k = 1 or 2 database speeds of the linear
        interpolation (weights w_k) and d = 0..4, index 5k + d: the powers of
        −a = −U cos β / g without the cos^d β, which the sea-state terms hold.
        """
        first = -speed_m_s / self._gravity
        second = first * first
        third, fourth = second * first, second * second
        speeds = self._speed_list
        if len(speeds) == 1:
            return 0, 1, np.array((1.0, first, second, third, fourth))
        index = bisect.bisect_right(speeds, speed_m_s) - 1
        index = min(max(index, 0), len(speeds) - 2)
        upper = (speed_m_s - speeds[index]) / (speeds[index + 1] - speeds[index])
        upper = min(max(upper, 0.0), 1.0)
        lower = 1.0 - upper
        return index, 2, np.array((lower, lower * first, lower * second, lower * third,
                                   lower * fourth, upper, upper * first, upper * second,
                                   upper * third, upper * fourth))

    def _direction_weights(self, beta_rad, spreading_s):
        """
        (first extended heading index, weight per heading of the window, shape (L,)).

        Each quadrature direction's weight goes to its two neighbouring database headings
        by linear interpolation, which is the integral of D times the linear interpolant
        of the tables in heading. With the mean direction at heading position n + f
        (n integer, 0 ≤ f < 1) the window weights are linear in f between the values of
        f at which a direction crosses a database heading: ``_spreading_quadrature``
        tabulates that piecewise-linear function exactly, so a call costs one search and
        one multiply-add.
        """
        position = (beta_rad - self._heading_origin) / self._heading_step
        lower = math.floor(position)
        fraction = position - lower
        if spreading_s is None:
            return lower % self._heading_count, np.array((1.0 - fraction, fraction))
        quadrature = self._spreading.get(spreading_s)
        if quadrature is None:
            quadrature = self._spreading_quadrature(spreading_s)
        first, breaks, constant, slope = quadrature
        piece = bisect.bisect_right(breaks, fraction) - 1
        window = slope[piece] * fraction
        window += constant[piece]
        return (lower + first) % self._heading_count, window

    def _spreading_quadrature(self, spreading_s):
        """
        Cache and return a spreading's window: first index, breaks, constant, slope.

        Direction q sits at o_q + f heading steps from heading n (o_q its offset in steps):
        weight w_q (1 − t) on heading n + k_q and w_q t on n + k_q + 1, t = o_q + f − k_q,
        k_q = ⌊o_q + f⌋. Between consecutive breaks (the f where some o_q + f is an
        integer) every k_q is fixed, so the window is constant + slope · f there, both
        (pieces, L); the window's headings are n + first ... n + first + L − 1.
        """
        offsets, weights = spectra.spreading_directions(spreading_s,
                                                        self._profile.spreading_direction_count)
        offsets_in_steps = offsets / self._heading_step
        first = math.floor(offsets_in_steps[0])
        length = math.floor(offsets_in_steps[-1]) + 3 - first
        if length > self._heading_count + EXTRA_WINDOW_HEADINGS:
            raise ValueError(f'spreading s = {spreading_s:g} spans more than the circle')
        crossings = np.ceil(offsets_in_steps) - offsets_in_steps              # in [0, 1)
        breaks = np.unique(np.concatenate(([0.0], crossings[crossings < 1.0])))
        ends = np.append(breaks[1:], 1.0)
        constant = np.zeros((breaks.size, length))
        slope = np.zeros((breaks.size, length))
        for piece, middle in enumerate(0.5 * (breaks + ends)):
            below = np.floor(offsets_in_steps + middle)                       # k_q
            index = (below - first).astype(np.intp)
            # w (1 − (o + f − k)) on k and w (o + f − k) on k + 1, split into c + s·f
            np.add.at(constant[piece], index, weights * (1.0 + below - offsets_in_steps))
            np.add.at(slope[piece], index, -weights)
            np.add.at(constant[piece], index + 1, weights * (offsets_in_steps - below))
            np.add.at(slope[piece], index + 1, weights)
        if len(self._spreading) >= SPREADING_CACHE_SIZE:
            self._spreading.clear()
        self._spreading[spreading_s] = (first, breaks.tolist(), constant, slope)
        return self._spreading[spreading_s]

    def moments(self, sea_state, speed_m_s, beta_rad):
        """
        Compute m0, m2, m4 of every output row, shape (3, R), and the energy fraction.

        m_n = Σ_β Σ_ω D Δβ S Δω |H|² ω_e^n, integrated over wave frequency (trapezoid on
        the database grid) and direction, with the encounter frequency at ``speed_m_s``;
        the |H|² tables are linear in speed between the database speeds. Because
        ω_e = ω (1 − a ω) with a = U cos β / g, ω_e^n = Σ_d C(n, d) (−a)^d ω^{n+d}, so

            m_n = Σ_k w_k Σ_d (−U/g)^d Σ_β D Δβ T[k, β, d, n],
            T[k, β, d, n] = cos^d β Σ_p C(n, d) [p = n + d] Σ_ω S Δω ω^p |H(ω, β, U_k)|²,

        where T depends on the sea state only and is kept from one call to the next
        (``_sea_state_terms``). Per call: the direction weights of the window, one
        product over the window's headings for both speed tables, and one over (k, d).
        No input validation (``predict`` does it). Rows follow the internal layout.
        """
        terms, energy_fraction = self._sea_state_terms(sea_state)
        start, window = self._direction_weights(beta_rad, sea_state.spreading_s)
        first, count, coefficients = self._speed_coefficients(speed_m_s)
        # (b,) @ (b, k·5·3R): the heading window over the k speed tables from ``first``,
        # a strided view (no copy) that reads only those tables
        window_terms = window @ terms[start:start + window.size,
                                      first:first + count].reshape(window.size, -1)
        # (k·5,) @ (k·5, 3R): speed interpolation and the powers of −U/g together
        moments = coefficients @ window_terms.reshape(coefficients.size, -1)
        return moments.reshape(len(MOMENT_ORDERS), -1), energy_fraction

    def _sea_state_terms(self, sea_state):
        """
        Return the terms T (2B+4, U, 5·3R) of the sea state and its energy fraction.

        T[k, β, d, n, r] = cos^d β Σ_p C(n, d) [p = n + d] Σ_ω S(ω) Δω ω^p |H_r(ω, β, U_k)|²
        (``moments``), on the repeated heading axis, and the share of the sea's m0 inside
        the database frequencies. The last sea state's values are kept: the sea state
        changes once per wave record while speed and heading update at the navigation
        rate. They are kept for an equal sea state only (a SeaState is immutable: the same
        object is equal).
        """
        if sea_state is self._last_sea_state or sea_state == self._last_sea_state:
            return self._last_terms
        energy = self._spectrum.evaluate_sea_state(sea_state)
        energy *= self._frequency_weights
        wave_m0 = sea_state.significant_wave_height_m ** 2 / 16.0
        sums = (self._omega_powers * energy) @ self._tables                   # (B, P, U·R)
        # (d·n, P) @ (B, P, U·R) → (B, d, n, U, R): the binomial expansion, then cos^d β
        terms = (_MOMENT_EXPANSION.reshape(-1, len(FREQUENCY_POWERS)) @ sums).reshape(
            self._heading_count, _SPEED_FACTOR_ORDERS.size, len(MOMENT_ORDERS),
            self._speed_count, self._response_count)
        terms *= self._cos_powers[:, :, None, None, None]
        # (2B+4, U, d·n·R): a heading window is one block of rows, each speed table
        # one contiguous run of a row
        terms = terms.transpose(0, 3, 1, 2, 4)[self._extended_headings].reshape(
            self._extended_headings.size, self._speed_count, -1)
        self._last_terms = terms, float(energy.sum()) / wave_m0
        self._last_sea_state = sea_state
        return self._last_terms

    def predict(self, sea_state, speed_m_s, beta_rad):
        """
        Predict statistics and criterion checks; never raises for bad inputs.

        Parameters
        ----------
        sea_state : seastate.spectra.SeaState
            The measured sea (validated here).
        speed_m_s : float
            Ship speed through the water [m/s], inside ``speed_range_m_s``.
        beta_rad : float
            Wave heading β [rad] (docs/conventions.md), any finite value (wrapped).

        Returns
        -------
        Prediction
            ok=False with the reason for unusable inputs.

        """
        reason = self._check_inputs(sea_state, speed_m_s, beta_rad)
        if reason is not None:
            return self._failure(reason, sea_state, speed_m_s, beta_rad)
        beta_rad = float(beta_rad) % FULL_CIRCLE_RAD
        low, high = self._speed_range
        speed_m_s = min(max(float(speed_m_s), low), high)
        try:
            moments, energy_fraction = self.moments(sea_state, speed_m_s, beta_rad)
        except (ValueError, FloatingPointError, ArithmeticError) as error:
            return self._failure(f'numerical failure: {error}', sea_state, speed_m_s, beta_rad)
        # one conversion to lists; the rest of an update is a few scalars per row, where
        # each numpy call would cost more than its arithmetic
        m0, m2, m4 = moments.tolist()
        if not math.isfinite(sum(m0) + sum(m2) + sum(m4)):
            return self._failure('numerical failure: non-finite spectral moments', sea_state,
                                 speed_m_s, beta_rad)
        if energy_fraction < self._profile.minimum_energy_fraction:
            return self._failure(
                f'only {100.0 * energy_fraction:.1f} % of the sea (Tp '
                f'{sea_state.peak_period_s:g} s) lies inside the database wave frequencies '
                f'[{self._omega[0]:.3g}, {self._omega[-1]:.3g}] rad/s; at least '
                f'{100.0 * self._profile.minimum_energy_fraction:.0f} % is needed',
                sea_state, speed_m_s, beta_rad, energy_fraction)
        return self._assemble((m0, m2, m4), sea_state, speed_m_s, beta_rad, energy_fraction)

    # -- output ----------------------------------------------------------------------

    def _assemble(self, moments, sea_state, speed_m_s, beta_rad, energy_fraction):
        """
        Turn the finite moments (m0, m2, m4), lists over the rows, into the Prediction.

        Here: m0 clipped at 0, the RMS and the slamming probabilities, as lists. The
        per-response objects and the criteria are computed when a caller first reads them
        (``ResponseView``, ``CheckSequence``), so an update builds a handful of Python
        objects, not fifty, and a caller that publishes first reads the criteria after.
        """
        exposure_time_s = self._profile.exposure_time_s
        raw_m0, m2, m4 = moments
        # round-off can leave a vanishing m0 slightly negative
        m0 = [value if value > 0.0 else 0.0 for value in raw_m0]
        rms = [math.sqrt(value) for value in m0]
        threshold = self._profile.slamming_threshold_velocity_m_s
        slamming = [statistics.slamming_probability(gap, m0[row], threshold, m2[row])
                    for gap, row in zip(self._air_gaps, self._relative_rows)]
        table = _ResponseTable(m0, m2, m4, rms, exposure_time_s, self._layout.units)
        return _fast_instance(Prediction, {
            'ok': True,
            'message': self._note(energy_fraction),
            'motions': ResponseView(table, self._motion_rows),
            'accelerations': PointView(table, self._acceleration_rows),
            'relative_motions': ResponseView(table, self._relative_motion_rows),
            'slamming_probability': dict(zip(self._relative_points, slamming)),
            'loads': ResponseView(table, self._load_rows),
            'checks': CheckSequence(self._check_specs, functools.partial(
                self._evaluate_checks, m0, m2, rms, slamming)),
            'inputs': {'speed_m_s': speed_m_s, 'beta_rad': beta_rad, 'sea_state': sea_state,
                       'energy_fraction': energy_fraction}})

    def _evaluate_checks(self, m0, m2, rms, slamming):
        """
        Return the (values, ratios, levels) lists of every criterion, profile order.

        ``m0``, ``m2``, ``rms``: lists over the internal rows; ``slamming``: the slamming
        probability of each point with an air gap.
        """
        exposure_time_s = self._profile.exposure_time_s
        values, ratios, levels = [], [], []
        warn_from, error_from = self._level_bounds
        for statistic, index, limit in self._check_sources:
            if statistic is RMS:
                value = rms[index]
            elif statistic is SLAMMING_PROBABILITY:
                value = slamming[index]
            else:
                value = statistics.most_probable_maximum_value(m0[index], m2[index],
                                                               exposure_time_s)
            ratio = value / limit
            values.append(value)
            ratios.append(ratio)
            # criteria.level_for_ratio inline (NaN compares False: ERROR)
            levels.append(criteria.LEVEL_OK if ratio < warn_from else criteria.LEVEL_WARN
                          if ratio < error_from else criteria.LEVEL_ERROR)
        return values, ratios, levels

    def _note(self, energy_fraction):
        """Say 'ok', or note the share of the sea outside the database frequencies."""
        if energy_fraction >= NEGLIGIBLE_ENERGY_LOSS_FRACTION:
            return 'ok'
        return (f'ok; {100.0 * (1.0 - energy_fraction):.1f} % of the wave energy lies outside '
                'the database frequencies and is not counted')
