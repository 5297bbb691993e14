# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""
Short-term response statistics of a linear response to an irregular sea.

A response with transfer function H(ω, β) [unit per m of wave amplitude] in a sea of
directional spectrum S(ω) D(β) oscillates at the encounter frequency
ω_e = ω − k U cos β (deep water k = ω²/g). Its spectral moments are integrated over the
WAVE frequency and direction,

    m_n = ∫∫ |H(ω, β)|² S(ω) D(β) |ω_e(ω, β)|^n dω dβ,

which is the same integral as ∫ S_R(ω_e) ω_e^n dω_e without ever dividing by dω_e/dω:
in following seas several wave frequencies share one encounter frequency (and
dω_e/dω = 1 − 2ωU cos β / g vanishes at ω = g/(2U cos β)), and this form sums them all.

From the moments, for a narrow-band Gaussian response (Rayleigh amplitudes):
RMS √m0, significant amplitude 2√m0, zero-crossing period T_z = 2π √(m0/m2), most
probable maximum in an exposure time T: √(2 m0 ln N), N = T/T_z, and the probability that
an amplitude exceeds a: exp(−a²/(2 m0)).

Functions are vectorised: moments broadcast over leading axes of the transfer tables.
"""

import math

import numpy as np

from twinhull_ros.constants import GRAVITY_M_S2

MOMENT_ORDERS = (0, 2, 4)
"""Orders n of the spectral moments m_n that ``spectral_moments`` returns."""

SIGNIFICANT_AMPLITUDE_FACTOR = 2.0
"""Significant (mean of the highest third) amplitude = 2√m0 for Rayleigh amplitudes."""

MAX_CROSSING_FREQUENCY_SQUARED = 1e300
"""Cap of m2/m0 [1/s²] so that a response with m0 = 0 < m2 gives a finite crossing count."""


def encounter_frequency(omega, beta_rad, speed_m_s, gravity=GRAVITY_M_S2):
    """
    Encounter frequency ω_e = ω − (ω²/g) U cos β [rad/s]; negative in fast following seas.

    ``omega`` and ``beta_rad`` broadcast against each other (e.g. (W,) and (B, 1)).
    """
    omega = np.asarray(omega, dtype=float)
    return omega - omega ** 2 / gravity * speed_m_s * np.cos(beta_rad)


def trapezoid_weights(grid):
    """
    Weights w (shape of ``grid``) such that Σ w f = trapezoidal ∫ f over an ascending grid.

    One point gives weight 0 (a single frequency carries no energy band).
    """
    grid = np.asarray(grid, dtype=float)
    weights = np.zeros_like(grid)
    if grid.size > 1:
        steps = np.diff(grid)
        weights[:-1] += 0.5 * steps
        weights[1:] += 0.5 * steps
    return weights


def moment_weights(energy, encounter_frequency_rad_s):
    """
    Stack the weights of m0, m2, m4: energy · |ω_e|^n, shape (3,) + energy.shape.

    Parameters
    ----------
    energy : array_like
        Wave energy per quadrature point, S(ω) Δω D(β) Δβ [m²] (sums to m0 of the waves).
    encounter_frequency_rad_s : array_like, same shape
        ω_e at the same points [rad/s].

    """
    energy = np.asarray(energy, dtype=float)
    weights = np.empty((len(MOMENT_ORDERS),) + energy.shape)
    weights[0] = energy
    omega_e_squared = np.square(encounter_frequency_rad_s)
    np.multiply(energy, omega_e_squared, out=weights[1])
    np.multiply(weights[1], omega_e_squared, out=weights[2])
    return weights


def spectral_moments(transfer_squared, energy, encounter_frequency_rad_s):
    """
    Spectral moments (m0, m2, m4) of responses over a quadrature in wave ω and β.

    Parameters
    ----------
    transfer_squared : array_like, shape (..., N)
        |H|² of each response at the N quadrature points (wave frequency × direction,
        flattened in any order shared with the next two arguments) [unit²/m²].
    energy : array_like, shape (N,)
        S(ω) Δω D(β) Δβ at those points [m²].
    encounter_frequency_rad_s : array_like, shape (N,)
        ω_e at those points [rad/s].

    Returns
    -------
    ndarray, shape (..., 3)
        m0 [unit²], m2 [unit²/s²], m4 [unit²/s⁴] per response.

    """
    weights = moment_weights(energy, encounter_frequency_rad_s)
    return np.asarray(transfer_squared, dtype=float) @ weights.T


def rms(m0):
    """Root mean square √m0 of a zero-mean response [unit]."""
    return np.sqrt(m0)


def significant_amplitude(m0):
    """Significant amplitude 2√m0 [unit] (significant height, double amplitude: 4√m0)."""
    return SIGNIFICANT_AMPLITUDE_FACTOR * np.sqrt(m0)


def _safe_ratio(numerator, denominator, fill):
    """Divide where the denominator is > 0, else give ``fill`` (no warnings)."""
    numerator, denominator = np.broadcast_arrays(np.asarray(numerator, dtype=float),
                                                 np.asarray(denominator, dtype=float))
    return np.divide(numerator, denominator, out=np.full(numerator.shape, fill),
                     where=denominator > 0.0)


def zero_crossing_period(m0, m2):
    """Mean zero-up-crossing period T_z = 2π √(m0/m2) [s]; inf where m2 = 0."""
    return 2.0 * math.pi * np.sqrt(_safe_ratio(m0, m2, np.inf))


def crossing_count(exposure_time_s, m0, m2):
    """
    Count the expected zero up-crossings N = T/T_z (response cycles) in time T [-].

    0 where m2 = 0 (no oscillation); large but finite where m0 = 0 < m2.
    """
    frequency_squared = _safe_ratio(m2, m0, MAX_CROSSING_FREQUENCY_SQUARED)
    return exposure_time_s * np.sqrt(np.minimum(frequency_squared,
                                                MAX_CROSSING_FREQUENCY_SQUARED)) / (2.0 * math.pi)


def most_probable_maximum(m0, m2, exposure_time_s):
    """
    Most probable largest amplitude √(2 m0 ln N) in ``exposure_time_s`` [unit].

    N = T/T_z cycles (Rayleigh amplitudes, Ochi 1973). For N < √e (fewer than about two
    cycles) the formula falls below the most probable single amplitude √m0; that value is
    returned instead.
    """
    m0 = np.asarray(m0, dtype=float)
    log_count = np.log(np.maximum(crossing_count(exposure_time_s, m0, m2), 1.0))
    return np.sqrt(m0 * np.maximum(2.0 * log_count, 1.0))


def response_statistics(moments, exposure_time_s):
    """
    All statistics of responses from their moments, as the rows of one array.

    Parameters
    ----------
    moments : array_like, shape (3, R)
        m0, m2, m4 of R responses (negative round-off in m0 is clipped to 0).
    exposure_time_s : float
        Exposure time of the most probable maximum [s].

    Returns
    -------
    ndarray, shape (7, R)
        m0, m2, m4, RMS, significant amplitude, zero-crossing period [s], most probable
        maximum, the order of ``predict.predictor.ResponseStatistics``.

    """
    moments = np.asarray(moments, dtype=float)
    table = np.empty((7, moments.shape[1]))
    table[:3] = moments
    m0 = np.maximum(table[0], 0.0, out=table[0])
    np.sqrt(m0, out=table[3])
    np.multiply(table[3], SIGNIFICANT_AMPLITUDE_FACTOR, out=table[4])
    # the same as zero_crossing_period and most_probable_maximum, in fewer array passes
    # (this runs once per prediction update): rate = √(m2/m0) = 2π/T_z
    rate = np.divide(table[1], m0, out=np.zeros(m0.shape), where=m0 > 0.0)
    np.sqrt(rate, out=rate)
    table[5].fill(np.inf)
    np.divide(2.0 * math.pi, rate, out=table[5], where=rate > 0.0)
    # max(2 ln N, 1) = ln max(N², e), which also covers N < 1
    cycles = np.multiply(rate, exposure_time_s / (2.0 * math.pi))
    np.square(cycles, out=cycles)
    np.maximum(cycles, math.e, out=cycles)
    np.log(cycles, out=cycles)
    cycles *= m0
    np.sqrt(cycles, out=table[6])
    return table


def zero_crossing_period_s(m0, m2):
    """
    T_z = 2π √(m0/m2) [s] of one response (Python floats), as ``response_statistics``.

    inf where m0 ≤ 0 or m2 ≤ 0 (no oscillation to count).
    """
    if m0 <= 0.0:
        return math.inf
    rate = math.sqrt(m2 / m0) if m2 > 0.0 else 0.0
    return 2.0 * math.pi / rate if rate > 0.0 else math.inf


def most_probable_maximum_value(m0, m2, exposure_time_s):
    """
    Most probable maximum √(2 m0 ln N) of one response (Python floats) [unit].

    The scalar form of ``most_probable_maximum`` (N = T/T_z; √m0 when N < √e; 0 for
    m0 ≤ 0), for the few values one prediction update checks, where numpy calls cost
    more than the arithmetic.
    """
    if m0 <= 0.0:
        return 0.0
    # max(2 ln N, 1) = ln max(N², e), which also covers N < 1 (and m2 ≤ 0: no cycles)
    squared_cycles = m2 / m0 * (exposure_time_s / (2.0 * math.pi)) ** 2
    return math.sqrt(m0 * math.log(max(squared_cycles, math.e)))


def exceedance_probability(level, m0):
    """
    Probability that one response amplitude (peak) exceeds ``level``: exp(−a²/(2 m0)).

    1 for level ≤ 0; 0 for level > 0 and m0 = 0.
    """
    level = np.asarray(level, dtype=float)
    exponent = _safe_ratio(np.square(level), 2.0 * np.asarray(m0, dtype=float), np.inf)
    return np.where(level <= 0.0, 1.0, np.exp(-exponent))


def threshold_exceedance_probability(level, m0, threshold_velocity, m2):
    """
    Ochi's slamming probability per cycle: exp(−a²/(2 m0) − v²/(2 m2)).

    The probability that the relative motion exceeds ``level`` (the air gap) while its
    rate exceeds ``threshold_velocity`` (Ochi 1964), for a Gaussian response whose
    displacement and velocity are independent; m2 is the velocity variance. A threshold
    velocity of 0 gives ``exceedance_probability``.
    """
    threshold_velocity = np.asarray(threshold_velocity, dtype=float)
    velocity_exponent = _safe_ratio(np.square(threshold_velocity),
                                    2.0 * np.asarray(m2, dtype=float), np.inf)
    velocity_factor = np.where(threshold_velocity <= 0.0, 1.0, np.exp(-velocity_exponent))
    return exceedance_probability(level, m0) * velocity_factor


def slamming_probability(air_gap_m, m0, threshold_velocity_m_s, m2):
    """
    Ochi's probability of wet-deck slamming per cycle, for one point (Python floats).

    The scalar form of ``threshold_exceedance_probability`` (m0 of the relative motion
    [m²], m2 of it, i.e. the relative velocity variance [m²/s²]), for the once-per-update
    loop over a few points, where a numpy call costs more than the arithmetic.
    """
    if air_gap_m <= 0.0:
        probability = 1.0
    elif m0 > 0.0:
        probability = math.exp(-air_gap_m * air_gap_m / (2.0 * m0))
    else:
        return 0.0
    if threshold_velocity_m_s <= 0.0:
        return probability
    if m2 <= 0.0:
        return 0.0
    return probability * math.exp(-threshold_velocity_m_s * threshold_velocity_m_s
                                  / (2.0 * m2))
