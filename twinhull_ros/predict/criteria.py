# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""
Seakeeping criteria: a predicted value against its limit, graded OK / WARN / ERROR.

The ratio value/limit is OK below the warning ratio (default 0.8), WARN from there to
below 1, ERROR at or above 1 (and for a ratio that is not a number).

Default limits (``docs/predictor.md`` gives the sources): the NORDFORSK (1987) general
operability limiting criteria, "light manual work" column — RMS roll 6.0°, RMS vertical
acceleration 0.20 g, RMS lateral acceleration 0.10 g — and the probability of slamming
0.03 per encounter cycle of the NORDFORSK ship-type table (L ≤ 100 m). The bridge-structure
load limits are the vessel's design loads and have no default: they come from its profile.
"""

from dataclasses import dataclass
import math

from twinhull_ros.constants import GRAVITY_M_S2

LEVEL_OK = 'OK'
LEVEL_WARN = 'WARN'
LEVEL_ERROR = 'ERROR'
LEVELS = (LEVEL_OK, LEVEL_WARN, LEVEL_ERROR)
"""Criterion levels, least to most severe."""

DEFAULT_WARNING_RATIO = 0.8
"""Ratio value/limit at and above which a check is WARN."""

NORDFORSK_ROLL_RMS_DEG = 6.0
"""NORDFORSK 1987, light manual work: RMS roll [deg]."""

NORDFORSK_VERTICAL_ACCELERATION_RMS_G = 0.20
"""NORDFORSK 1987, light manual work: RMS vertical acceleration [g]."""

NORDFORSK_LATERAL_ACCELERATION_RMS_G = 0.10
"""NORDFORSK 1987, light manual work: RMS lateral acceleration [g]."""

NORDFORSK_SLAMMING_PROBABILITY = 0.03
"""NORDFORSK 1987, ships L ≤ 100 m: probability of slamming per encounter cycle."""

RATIO_TOLERANCE = 1e-12
"""Relative tolerance at the band edges, so that a value of exactly 0.8 × limit in decimal
(0.08/0.1 = 0.7999999999999999 in binary) is WARN, as a reader expects."""

STANDARD_GRAVITY_M_S2 = GRAVITY_M_S2
"""The g in which acceleration limits are given [m/s²]."""


@dataclass(frozen=True)
class CriterionCheck:
    """
    One criterion evaluated for one prediction.

    Attributes
    ----------
    name : str
        Criterion name, e.g. 'roll_rms', 'bridge.vertical_acceleration_rms'.
    value : float
        Predicted value, in ``unit`` (SI).
    limit : float
        Limit, same unit, > 0.
    ratio : float
        value / limit [-].
    level : str
        'OK', 'WARN' or 'ERROR'.
    unit : str
        Unit of value and limit ('rad', 'm/s^2', '1', 'N', 'N*m').
    description : str
        Human-readable statement with display units (degrees, g) and the source of the limit.

    """

    name: str
    value: float
    limit: float
    ratio: float
    level: str
    unit: str
    description: str


def level_bounds(warning_ratio=DEFAULT_WARNING_RATIO):
    """(WARN from, ERROR from): the ratios at which the levels start, tolerance included."""
    return warning_ratio * (1.0 - RATIO_TOLERANCE), 1.0 - RATIO_TOLERANCE


def level_for_ratio(ratio, warning_ratio=DEFAULT_WARNING_RATIO):
    """Level of a ratio value/limit: OK below ``warning_ratio``, WARN below 1, else ERROR."""
    warn_from, error_from = level_bounds(warning_ratio)
    if ratio < warn_from:
        return LEVEL_OK
    if ratio < error_from:
        return LEVEL_WARN
    # also NaN: an unknown value is treated as over the limit
    return LEVEL_ERROR


def evaluate(name, value, limit, unit, description, warning_ratio=DEFAULT_WARNING_RATIO):
    """Build the CriterionCheck of ``value`` against ``limit`` (> 0, same unit)."""
    ratio = value / limit
    return CriterionCheck(name=name, value=value, limit=limit, ratio=ratio,
                          level=level_for_ratio(ratio, warning_ratio), unit=unit,
                          description=description)


def worst_level(checks):
    """Most severe level among ``checks`` ('OK' when there are none)."""
    rank = {level: index for index, level in enumerate(LEVELS)}
    return max((check.level for check in checks), key=rank.__getitem__, default=LEVEL_OK)


def validate_warning_ratio(warning_ratio):
    """Raise ValueError unless 0 < warning_ratio ≤ 1."""
    if not isinstance(warning_ratio, (int, float)) or isinstance(warning_ratio, bool):
        raise ValueError(f'warning_ratio must be a number, got {warning_ratio!r}')
    if not (math.isfinite(warning_ratio) and 0.0 < warning_ratio <= 1.0):
        raise ValueError(f'warning_ratio must be in (0, 1], got {warning_ratio!r}')
