# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""
Wave spectra and directional spreading of a short-term sea state.

Spectra are one-sided, in circular wave frequency ω [rad/s]: S(ω) [m²·s/rad], with
m0 = ∫ S dω = Hs²/16 (so that 4√m0 = Hs).

* Pierson–Moskowitz / ITTC (two-parameter Bretschneider form in Hs and Tp):
  S(ω) = 5/16 Hs² ωp⁴ ω⁻⁵ exp(−5/4 (ωp/ω)⁴); its m0 is Hs²/16 analytically.
* JONSWAP: the same shape times γ^r, r = exp(−(ω − ωp)²/(2 σ² ωp²)), σ = 0.07 below ωp and
  0.09 above, divided by the exact normalising factor ∫ S_PM γ^r dω / ∫ S_PM dω. That
  factor depends on γ only; it is integrated once per γ by adaptive quadrature over
  (0, ∞) in the dimensionless frequency ω/ωp (relative error < 1e−10) and cached, so the
  spectrum has 4√m0 = Hs exactly over (0, ∞). A finite frequency grid holds the fraction
  ``energy_fraction`` of it (the predictor reports it); nothing is renormalised on the grid.
* Directional spreading "cos-2s" (Longuet-Higgins et al. 1963, Mitsuyasu 1975) about the
  mean direction θ0: D(θ) = C(s) cos^{2s}((θ − θ0)/2) on (−π, π],
  C(s) = Γ(s + 1) / (2 √π Γ(s + 1/2)), so ∫ D dθ = 1. ``spreading_s=None`` is a
  long-crested sea (all energy in the mean direction).
"""

from dataclasses import dataclass
import functools
import math

import numpy as np

MAX_SIGNIFICANT_WAVE_HEIGHT_M = 25.0
"""Largest accepted Hs [m]: above the highest significant wave heights ever measured
(about 19 m, North Atlantic); a larger value is a sensor or unit error."""

MIN_PEAK_PERIOD_S = 0.3
"""Smallest accepted Tp [s]: tank waves of the 4 m models start near 0.5 s."""

MAX_PEAK_PERIOD_S = 30.0
"""Largest accepted Tp [s]: long ocean swell stays below about 25 s."""

MIN_GAMMA = 1.0
"""Smallest JONSWAP peak enhancement γ (1 = Pierson–Moskowitz)."""

MAX_GAMMA = 10.0
"""Largest accepted γ (DNV-RP-C205 gives 1 to 7 for wind seas; 10 leaves room for swell)."""

MIN_SPREADING_S = 1.0
"""Smallest accepted cos-2s exponent s (s = 1: D ∝ cos²(θ/2), the broadest wind sea)."""

MAX_SPREADING_S = 100.0
"""Largest accepted s (Mitsuyasu: about 75 for long swell); beyond it use long-crested."""

JONSWAP_SIGMA_BELOW_PEAK = 0.07
"""JONSWAP peak width σ for ω ≤ ωp (Hasselmann et al. 1973)."""

JONSWAP_SIGMA_ABOVE_PEAK = 0.09
"""JONSWAP peak width σ for ω > ωp."""

PM_SHAPE_EXPONENT = 1.25
"""The 5/4 in exp(−5/4 (ωp/ω)⁴) that puts the Pierson–Moskowitz peak at ωp."""

SPREADING_DENSITY_CUTOFF = 1e-8
"""Directions are integrated where D(θ)/D(0) = cos^{2s}(θ/2) exceeds this: the energy left
outside is below 1e−7 of the total for every accepted s."""


@dataclass(frozen=True)
class SeaState:
    """
    A short-term sea state: one JONSWAP spectrum, long-crested or spread.

    Attributes
    ----------
    significant_wave_height_m : float
        Hs = 4√m0 [m].
    peak_period_s : float
        Tp [s], period of the spectral peak.
    gamma : float
        JONSWAP peak enhancement γ [-]; 1.0 is Pierson–Moskowitz (ITTC).
    spreading_s : float or None
        cos-2s spreading exponent s [-]; None for a long-crested sea.

    """

    significant_wave_height_m: float
    peak_period_s: float
    gamma: float = 3.3
    spreading_s: float | None = None


def _check_finite_range(name, value, low, high, low_inclusive=True):
    """Raise ValueError unless ``value`` is a finite real in [low, high] (or (low, high])."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
        raise ValueError(f'{name} must be a real number, got {value!r}')
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f'{name} must be finite, got {value}')
    too_low = value < low if low_inclusive else value <= low
    if too_low or value > high:
        bracket = '[' if low_inclusive else '('
        raise ValueError(f'{name} = {value:g} is outside {bracket}{low:g}, {high:g}]')


def validate_sea_state(sea_state):
    """
    Raise ValueError with the reason if ``sea_state`` is not a usable SeaState.

    Accepted: 0 < Hs ≤ ``MAX_SIGNIFICANT_WAVE_HEIGHT_M``, ``MIN_PEAK_PERIOD_S`` ≤ Tp ≤
    ``MAX_PEAK_PERIOD_S``, ``MIN_GAMMA`` ≤ γ ≤ ``MAX_GAMMA``, spreading_s None or in
    [``MIN_SPREADING_S``, ``MAX_SPREADING_S``]; all finite.
    """
    if not isinstance(sea_state, SeaState):
        raise ValueError(f'expected a SeaState, got {type(sea_state).__name__}')
    _check_finite_range('significant wave height Hs [m]', sea_state.significant_wave_height_m,
                        0.0, MAX_SIGNIFICANT_WAVE_HEIGHT_M, low_inclusive=False)
    _check_finite_range('peak period Tp [s]', sea_state.peak_period_s,
                        MIN_PEAK_PERIOD_S, MAX_PEAK_PERIOD_S)
    _check_finite_range('JONSWAP gamma', sea_state.gamma, MIN_GAMMA, MAX_GAMMA)
    if sea_state.spreading_s is not None:
        _check_finite_range('spreading exponent s', sea_state.spreading_s,
                            MIN_SPREADING_S, MAX_SPREADING_S)


def peak_frequency(peak_period_s):
    """Peak circular frequency ωp = 2π/Tp [rad/s]."""
    return 2.0 * math.pi / peak_period_s


def _pierson_moskowitz_shape(frequency_ratio):
    """Dimensionless PM shape x⁻⁵ exp(−5/4 x⁻⁴) of x = ω/ωp, 0 at x = 0 (integral 1/5)."""
    x = np.asarray(frequency_ratio, dtype=float)
    positive = x > 0.0
    safe = np.where(positive, x, 1.0)
    # in logarithms, so that x → 0 gives exp(−inf) = 0 rather than inf · 0
    with np.errstate(over='ignore'):
        exponent = -5.0 * np.log(safe) - PM_SHAPE_EXPONENT * safe ** -4.0
    return np.where(positive, np.exp(exponent), 0.0)


def _peak_enhancement_exponent(frequency_ratio):
    """JONSWAP exponent r(x) = exp(−(x − 1)²/(2σ²)) of x = ω/ωp."""
    x = np.asarray(frequency_ratio, dtype=float)
    sigma = np.where(x <= 1.0, JONSWAP_SIGMA_BELOW_PEAK, JONSWAP_SIGMA_ABOVE_PEAK)
    return np.exp(-((x - 1.0) ** 2) / (2.0 * sigma ** 2))


NORMALISATION_PIECES = (0.0, 0.5, 0.8, 1.0, 1.25, 1.6, 2.5, 4.0)
"""Ends of the quadrature pieces in x = ω/ωp (the peak, where σ changes at x = 1, split out);
above the last one the quadrature runs in t = 1/x."""

NORMALISATION_NODES = 64
"""Gauss–Legendre nodes per piece: the integrand is analytic on each piece, so this is
exact to round-off (checked against adaptive quadrature in the tests)."""


@functools.lru_cache(maxsize=1)
def _normalisation_rule():
    """Nodes x and weights w of the composite rule for ∫_0^∞ f(x) dx ≈ Σ w f(x)."""
    nodes, weights = np.polynomial.legendre.leggauss(NORMALISATION_NODES)
    points, factors = [], []
    ends = NORMALISATION_PIECES
    for low, high in zip(ends[:-1], ends[1:]):
        points.append(low + 0.5 * (high - low) * (nodes + 1.0))
        factors.append(0.5 * (high - low) * weights)
    # (ends[-1], ∞): x = 1/t, dx = dt/t², t in (0, 1/ends[-1])
    top = 1.0 / ends[-1]
    t = 0.5 * top * (nodes + 1.0)
    points.append(1.0 / t)
    factors.append(0.5 * top * weights / t ** 2)
    return np.concatenate(points), np.concatenate(factors)


@functools.lru_cache(maxsize=256)
def jonswap_normalisation(gamma):
    """
    Factor ∫ S_PM γ^r dω / ∫ S_PM dω of the JONSWAP spectrum (1 for γ = 1), cached.

    Integrated over (0, ∞) in x = ω/ωp by a composite Gauss–Legendre rule, the peak
    region split out (numpy only: the node need not load scipy, about 50 MB).
    """
    gamma = float(gamma)
    if gamma == 1.0:
        return 1.0
    x, weights = _normalisation_rule()
    integrand = _pierson_moskowitz_shape(x) * np.exp(math.log(gamma)
                                                     * _peak_enhancement_exponent(x))
    # the PM shape integrates to 1/(4 · 5/4) = 1/5 exactly
    return float(weights @ integrand) * 4.0 * PM_SHAPE_EXPONENT


def pierson_moskowitz_spectrum(omega, significant_wave_height_m, peak_period_s):
    """
    Pierson–Moskowitz / ITTC spectrum S(ω) [m²·s/rad] with 4√m0 = Hs analytically.

    Parameters
    ----------
    omega : array_like, shape (W,)
        Wave circular frequencies [rad/s], ≥ 0 (S(0) = 0).
    significant_wave_height_m, peak_period_s : float
        Hs [m] and Tp [s].

    """
    peak = peak_frequency(peak_period_s)
    ratio = np.asarray(omega, dtype=float) / peak
    scale = 4.0 * PM_SHAPE_EXPONENT * significant_wave_height_m ** 2 / (16.0 * peak)
    return scale * _pierson_moskowitz_shape(ratio)


def jonswap_spectrum(omega, significant_wave_height_m, peak_period_s, gamma=3.3):
    """
    JONSWAP spectrum S(ω) [m²·s/rad] normalised exactly so that 4√m0 = Hs over (0, ∞).

    Parameters
    ----------
    omega : array_like, shape (W,)
        Wave circular frequencies [rad/s], ≥ 0.
    significant_wave_height_m, peak_period_s : float
        Hs [m] and Tp [s].
    gamma : float
        Peak enhancement γ ≥ 1 (1 gives ``pierson_moskowitz_spectrum``).

    """
    pm = pierson_moskowitz_spectrum(omega, significant_wave_height_m, peak_period_s)
    if gamma == 1.0:
        return pm
    ratio = np.asarray(omega, dtype=float) / peak_frequency(peak_period_s)
    enhancement = np.exp(math.log(gamma) * _peak_enhancement_exponent(ratio))
    return pm * enhancement / jonswap_normalisation(gamma)


def wave_spectrum(omega, sea_state):
    """S(ω) [m²·s/rad] of ``sea_state`` (JONSWAP with its γ; γ = 1 is PM), shape of omega."""
    return jonswap_spectrum(omega, sea_state.significant_wave_height_m,
                            sea_state.peak_period_s, sea_state.gamma)


class GridSpectrum:
    """
    JONSWAP / PM spectra on one fixed frequency grid, grid-only terms precomputed.

    The same values as ``jonswap_spectrum`` (to round-off) at a fraction of its cost, for
    the predictor's once-per-update evaluation on the database frequencies.

    Parameters
    ----------
    omega : array_like, shape (W,)
        Wave circular frequencies [rad/s], > 0, ascending.

    """

    def __init__(self, omega):
        self.omega = np.array(omega, dtype=float)
        if self.omega.ndim != 1 or np.any(self.omega <= 0.0) or np.any(
                np.diff(self.omega) <= 0.0):
            raise ValueError('GridSpectrum needs positive ascending frequencies')
        self.omega.setflags(write=False)
        self._log_omega = np.log(self.omega)
        self._omega_inverse_fourth = self.omega ** -4.0

    def evaluate(self, significant_wave_height_m, peak_period_s, gamma=3.3):
        """S(ω) [m²·s/rad] on the grid, shape (W,); arguments as ``jonswap_spectrum``."""
        peak = peak_frequency(peak_period_s)
        # PM shape x⁻⁵ exp(−5/4 x⁻⁴), x = ω/ωp, in logarithms
        exponent = (self._log_omega - math.log(peak)) * -5.0
        exponent -= (PM_SHAPE_EXPONENT * peak ** 4) * self._omega_inverse_fourth
        scale = 4.0 * PM_SHAPE_EXPONENT * significant_wave_height_m ** 2 / (16.0 * peak)
        if gamma != 1.0:
            deviation = self.omega - peak
            deviation *= deviation
            split = int(np.searchsorted(self.omega, peak, side='right'))
            deviation[:split] *= 1.0 / (2.0 * (JONSWAP_SIGMA_BELOW_PEAK * peak) ** 2)
            deviation[split:] *= 1.0 / (2.0 * (JONSWAP_SIGMA_ABOVE_PEAK * peak) ** 2)
            exponent += math.log(gamma) * np.exp(-deviation)
            scale /= jonswap_normalisation(gamma)
        return scale * np.exp(exponent)

    def evaluate_sea_state(self, sea_state):
        """S(ω) on the grid of a SeaState."""
        return self.evaluate(sea_state.significant_wave_height_m, sea_state.peak_period_s,
                             sea_state.gamma)


def cos2s_normalisation(spreading_s):
    """C(s) = Γ(s + 1) / (2 √π Γ(s + 1/2)) so that ∫_{−π}^{π} C cos^{2s}(θ/2) dθ = 1."""
    s = float(spreading_s)
    return math.exp(math.lgamma(s + 1.0) - math.lgamma(s + 0.5)) / (2.0 * math.sqrt(math.pi))


def cos2s_spreading(angle_from_mean_rad, spreading_s):
    """
    Spreading function D(θ) [1/rad] = C(s) cos^{2s}(θ/2), θ from the mean direction.

    Parameters
    ----------
    angle_from_mean_rad : array_like
        θ − θ0 [rad]; any real (the function is 2π-periodic in θ).
    spreading_s : float
        Exponent s > 0.

    """
    half = np.cos(0.5 * np.asarray(angle_from_mean_rad, dtype=float))
    return cos2s_normalisation(spreading_s) * np.abs(half) ** (2.0 * float(spreading_s))


def spreading_half_width_rad(spreading_s):
    """
    Half-width w [rad] of the direction interval that holds a cos-2s spreading, ≤ π.

    cos^{2s}(w/2) = ``SPREADING_DENSITY_CUTOFF``: w = 2 arccos(cutoff^{1/(2s)}).
    """
    return 2.0 * math.acos(SPREADING_DENSITY_CUTOFF ** (0.5 / float(spreading_s)))


def spreading_directions(spreading_s, direction_count):
    """
    Quadrature of a cos-2s spreading: offsets from the mean direction and weights.

    Midpoint rule on [−w, w], w = ``spreading_half_width_rad(s)``; the weights are
    D(θ_j) Δθ rescaled so that they sum to 1 exactly (the rescaling changes them by less
    than 1e−6 for ``direction_count`` ≥ 9). ``spreading_s=None`` (long-crested) gives
    the single direction 0 with weight 1.

    Returns
    -------
    offsets_rad : (n,) float
        θ_j − θ0 [rad], ascending, symmetric about 0.
    weights : (n,) float
        Σ weights = 1.

    """
    if spreading_s is None:
        return np.zeros(1), np.ones(1)
    count = int(direction_count)
    if count < 1:
        raise ValueError(f'direction_count must be >= 1, got {direction_count!r}')
    half_width = spreading_half_width_rad(spreading_s)
    step = 2.0 * half_width / count
    offsets = -half_width + step * (np.arange(count) + 0.5)
    weights = cos2s_spreading(offsets, spreading_s) * step
    return offsets, weights / weights.sum()
