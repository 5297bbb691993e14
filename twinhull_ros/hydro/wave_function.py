# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""
The complex exponential integral f(w) = e^{w} E1(w) of the 2D wave Green function.

Arguments lie on the closed upper-left quadrant Re w <= 0, Im w >= 0 (w = K (Y + i|X|)
with Y <= 0). On the negative real axis the value is the limit from above,
E1(-x + i0) = -Ei(x) - iπ. ``regular_wave_part`` gives R(w) = f(w) + ln w, which is
continuous at w = 0 with R(0) = -γ (Euler's constant).

Evaluation (instead of element-wise ``scipy.special.exp1``, about 1-2 µs a value here):

- |w| <= ``SERIES_RADIUS``: E1(w) = -γ - ln w + Σ_{n>=1} (-1)^{n+1} w^n / (n n!). The
  terms grow at most to about e^{|w|}/|w| ~ 2e7, so rounding costs ~ 1e-9 absolutely.
- |w| > ``SERIES_RADIUS``: the asymptotic series f ~ Σ_{n<N} (-1)^n n! / w^{n+1}, truncated
  at its smallest term (error about N! / |w|^{N+1} ~ 1e-9 at |w| = 20).
  Near arg w = π the exponentially small Stokes term -iπ e^{w} (π e^{-20} = 6e-9 at the
  disc's edge) is added with Berry's smooth multiplier. The radius is wide so that the
  sections' pairs (K|Z| < 20 up to K T = 3 for TW2) stay in the matrix product, which is
  cheaper here than the element-wise asymptotic branch.

``WaveSeries`` evaluates many frequencies for fixed geometry: with w = K Z, the series is
Σ_n ((-1)^{n+1} K^n) (Z^n / (n n!)), one real matrix product over the terms for all pairs
and frequencies, and ln w = ln K + ln Z needs no logarithm per frequency.
"""

import math

import numpy as np
from scipy import special

SERIES_RADIUS = 20.0
"""|w| up to which the power series is used."""

SERIES_TERMS = 78
"""Terms of the power series: 20^78 / (78 · 78!) < 1e-15."""

SERIES_TOLERANCE = 1e-15
"""Size of the last series term kept."""

ASYMPTOTIC_TERMS = 20
"""Terms of the asymptotic series, its optimal truncation at |w| = 20."""

ACCURACY = 1e-8
"""Bound on |error| of f and R (rounding in the series near |w| = 20, truncation beyond)."""

_SERIES_COEFFICIENTS = np.array(
    [(-1.0) ** (n + 1) / (n * math.factorial(n)) for n in range(1, SERIES_TERMS + 1)])
"""c_n of Σ c_n w^n, n = 1..SERIES_TERMS."""

_ASYMPTOTIC_COEFFICIENTS = np.array(
    [(-1.0) ** n * math.factorial(n) for n in range(ASYMPTOTIC_TERMS)])
"""d_n of f ~ Σ d_n / w^{n+1}."""


def wave_function_reference(w):
    """Return f(w) = e^{w} E1(w) [-] by scipy.special.exp1 (slow; for tests)."""
    w = _upper_left(w)
    return np.exp(w) * special.exp1(w)


def wave_function(w):
    """Return f(w) = e^{w} E1(w) [-] for w (...) complex on the upper-left quadrant, w != 0."""
    w = _upper_left(w)
    return _evaluate(w, np.log(np.where(w == 0.0, 1.0, w)))[0]


def regular_wave_part(w):
    """Return R(w) = e^{w} E1(w) + ln w [-], continuous at w = 0 where R = -γ."""
    w = _upper_left(w)
    at_origin = w == 0.0
    log_w = np.log(np.where(at_origin, 1.0, w))
    f, regular = _evaluate(w, log_w)
    return np.where(at_origin, -np.euler_gamma, regular)


def _upper_left(w):
    """Return w as complex with +0.0 imaginary parts kept on the upper side of the cut."""
    w = np.asarray(w, dtype=complex)
    return w.real + 1j * np.abs(w.imag)


def _evaluate(w, log_w):
    """Return (f, R) for w, with ln w given (any value where w = 0)."""
    near = np.abs(w) <= SERIES_RADIUS
    f = np.empty_like(w)
    regular = np.empty_like(w)
    if np.any(near):
        wn = w[near]
        series = np.polynomial.polynomial.polyval(wn, np.concatenate([[0.0],
                                                                      _SERIES_COEFFICIENTS]))
        exp_w = np.exp(wn)
        e1_plus_log = -np.euler_gamma + series
        f[near] = exp_w * (e1_plus_log - log_w[near])
        # R = e^w (E1 + ln w) - (e^w - 1) ln w keeps R finite as w -> 0.
        regular[near] = exp_w * e1_plus_log - np.expm1(wn) * log_w[near]
    far = ~near
    if np.any(far):
        f_far = asymptotic_wave_function(w[far])
        f[far] = f_far
        regular[far] = f_far + log_w[far]
    return f, regular


def _terms_needed(largest_modulus):
    """Return the series terms that reach ``SERIES_TOLERANCE`` up to |w| = largest_modulus."""
    radius = min(max(largest_modulus, 1e-3), SERIES_RADIUS)
    n = np.arange(1, SERIES_TERMS + 1)
    log_terms = n * np.log(radius) - np.log(n) - np.cumsum(np.log(n))
    small = np.flatnonzero(log_terms < np.log(SERIES_TOLERANCE))
    small = small[small >= radius - 1]
    return int(small[0] + 1) if small.size else SERIES_TERMS


def asymptotic_wave_function(w):
    """
    Return f(w) for |w| > SERIES_RADIUS from its asymptotic series, w (...) complex.

    Near the negative real axis (a Stokes line of E1) the exponentially small term
    -iπ e^{w} is switched on smoothly with Berry's error-function multiplier
    erfc((π - arg w) sqrt(|w|/2)): it is whole on the axis (from above) and vanishes away.
    """
    inverse = 1.0 / w
    series = inverse * np.polynomial.polynomial.polyval(inverse, _ASYMPTOTIC_COEFFICIENTS)
    distance = (np.pi - np.angle(w)) * np.sqrt(0.5 * np.abs(w))
    return series - 1j * np.pi * np.exp(w) * special.erfc(distance)


class WaveSeries:
    """
    f(K Z) and R(K Z) for fixed points Z (P,) and many wave numbers K, vectorised.

    Parameters
    ----------
    pairs : (P,) complex
        Z = Y + i|X| [m] of the pairs, Y <= 0; Z = 0 allowed (R = -γ there, f not).
    imaginary_signs : (P,) float, optional
        s = ±1 per pair: ``exponential_integral_parts`` then gives s (Im E1 + shift) (the
        form the panel integrals need), with no extra pass over the pairs.
    imaginary_shift : float
        The shift of the former [-].

    """

    def __init__(self, pairs, imaginary_signs=None, imaginary_shift=0.0):
        """Precompute the powers Z^n / (n n!) and ln Z."""
        self.pairs = _upper_left(pairs).ravel()
        self.at_origin = self.pairs == 0.0
        safe = np.where(self.at_origin, 1.0, self.pairs)
        self.log_pairs = np.log(safe)
        self.log_modulus = self.log_pairs.real
        self._real_offset = -np.euler_gamma - self.log_modulus
        self._safe = safe
        self.max_modulus = float(np.abs(self.pairs).max(initial=0.0))
        self.imaginary_signs = None if imaginary_signs is None else np.broadcast_to(
            np.asarray(imaginary_signs, float), self.pairs.shape)
        self.imaginary_shift = float(imaginary_shift)
        n_pairs = safe.size
        # Added after the series product (as constants inside the product they would change
        # its rounding): E1 = -γ - ln Z - ln K + Σ c_n K^n Z^n.
        self._imaginary_offset = self.imaginary_shift - self.log_pairs.imag
        if self.imaginary_signs is not None:
            self._imaginary_offset = self._imaginary_offset * self.imaginary_signs
        # Rows Z^n / (n n!), real and imaginary parts (times the signs) side by side, so
        # that one real matrix product evaluates the series; filled lazily up to the terms
        # a frequency needs (the buffer is allocated once: untouched rows cost no memory).
        self._rows = np.empty((SERIES_TERMS, 2 * n_pairs))
        self._filled = 0

    @property
    def powers(self):
        """Return the (filled, 2P) rows Z^n / (n n!) (real | imaginary) computed so far."""
        return self._powers(self._filled)

    def _powers(self, terms):
        """Return the first ``terms`` rows of Z^n / (n n!) (real | imaginary), filled lazily."""
        rows = self._series_rows(terms)
        if self.imaginary_signs is not None:
            rows = rows.copy()
            rows[:, self._safe.size:] *= self.imaginary_signs
        return rows

    def _series_rows(self, terms):
        """Return the first ``terms`` power rows (imaginary parts times the signs)."""
        n_pairs = self._safe.size
        have = self._filled
        if terms <= have:
            return self._rows[:terms]
        previous = np.ones(n_pairs, dtype=complex)
        if have:
            last = self._rows[have - 1]
            imag = last[n_pairs:] if self.imaginary_signs is None else (
                last[n_pairs:] * self.imaginary_signs)
            previous = (last[:n_pairs] + 1j * imag) * (have * math.factorial(have))
        for n in range(have + 1, terms + 1):
            # Z^n from Z^{n-1}; coefficients applied separately keep the recursion exact.
            previous = previous * self._safe
            value = previous / (n * math.factorial(n))
            value[self.at_origin] = 0.0
            row = self._rows[n - 1]
            row[:n_pairs] = value.real
            row[n_pairs:] = value.imag
            if self.imaginary_signs is not None:
                row[n_pairs:] *= self.imaginary_signs
        self._filled = terms
        return self._rows[:terms]

    def _series_factors(self, k):
        """Return the terms needed for K (F,) and the (F, terms) factors (-1)^(n+1) K^n."""
        terms = _terms_needed(k.max() * self.max_modulus)
        exponents = np.arange(1, terms + 1)
        return terms, (-1.0) ** (exponents[None, :] + 1) * k[:, None] ** exponents[None, :]

    def exponential_integral_parts(self, wave_numbers):
        """
        Return Re E1(K Z) and s (Im E1(K Z) + shift), each (F, P) float, by the series.

        Valid inside the series disc |K Z| <= ``SERIES_RADIUS`` (``asymptotic_pairs`` gives
        the pairs beyond it); meaningless at Z = 0. Without ``imaginary_signs`` s = 1 and
        the shift is ``imaginary_shift``. The arrays are new and may be modified.
        """
        k = np.asarray(wave_numbers, float)
        n_pairs = self.pairs.size
        terms, scaled = self._series_factors(k)
        product = scaled @ self._series_rows(terms)
        # In place: this is hot.
        real = product[:, :n_pairs]
        real += self._real_offset
        real -= np.log(k)[:, None]
        imag = product[:, n_pairs:]
        imag += self._imaginary_offset
        return real, imag

    def _unsigned_imaginary(self, signed):
        """Return Im E1 from the output of ``exponential_integral_parts`` (in place)."""
        if self.imaginary_signs is not None:
            signed *= self.imaginary_signs
        if self.imaginary_shift != 0.0:
            signed -= self.imaginary_shift
        return signed

    def asymptotic_pairs(self, wave_numbers):
        """
        Return the pairs beyond the series disc and f(K Z) there, or None if there are none.

        Returns
        -------
        mask : (F, P) bool
            |K Z| > ``SERIES_RADIUS``.
        values : (count,) complex
            f(K Z) at the masked pairs (``asymptotic_wave_function``).

        """
        k = np.asarray(wave_numbers, float)
        if k.max() * self.max_modulus <= SERIES_RADIUS:
            return None
        w = k[:, None] * self.pairs[None, :]
        mask = np.abs(w) > SERIES_RADIUS
        return mask, asymptotic_wave_function(w[mask])

    def evaluate_parts(self, wave_numbers):
        """
        Return Re f, Im f, Re e^{w}, Im e^{w} at w = K Z, each (F, P) float.

        Real arithmetic throughout. At Z = 0 the values are meaningless (f is infinite
        there); R = f + ln w is not.
        """
        k = np.asarray(wave_numbers, float)
        # f = e^w E1(w).
        a, b = self.exponential_integral_parts(k)
        b = self._unsigned_imaginary(b)
        phase = k[:, None] * self.pairs.imag
        exp_real = k[:, None] * self.pairs.real
        np.exp(exp_real, out=exp_real)
        exp_imag = np.sin(phase)
        exp_imag *= exp_real
        np.cos(phase, out=phase)
        exp_real *= phase
        f_real = exp_real * a
        f_real -= exp_imag * b
        f_imag = exp_real * b
        f_imag += exp_imag * a
        far = self.asymptotic_pairs(k)
        if far is not None:
            mask, f_far = far
            f_real[mask] = f_far.real
            f_imag[mask] = f_far.imag
        return f_real, f_imag, exp_real, exp_imag

    def evaluate(self, wave_numbers):
        """
        Return f(K Z), R(K Z) and e^{K Z}, each (F, P) complex.

        Parameters
        ----------
        wave_numbers : (F,) float
            K [1/m], > 0.

        """
        k = np.asarray(wave_numbers, float)
        n_pairs = self.pairs.size
        terms, scaled = self._series_factors(k)
        product = scaled @ self._powers(terms)
        series = product[:, :n_pairs] + 1j * product[:, n_pairs:]
        w = k[:, None] * self.pairs[None, :]
        log_w = np.log(k)[:, None] + self.log_pairs[None, :]
        # e^w from real functions: numpy's complex exp is several times slower here.
        phase = k[:, None] * self.pairs.imag[None, :]
        exp_w = np.exp(k[:, None] * self.pairs.real[None, :]) * (np.cos(phase)
                                                                 + 1j * np.sin(phase))
        e1_plus_log = -np.euler_gamma + series
        regular = exp_w * e1_plus_log - (exp_w - 1.0) * log_w
        regular[:, self.at_origin] = -np.euler_gamma
        f = exp_w * (e1_plus_log - log_w)
        far = np.abs(w) > SERIES_RADIUS
        if np.any(far):
            f_far = asymptotic_wave_function(w[far])
            regular[far] = f_far + log_w[far]
            f[far] = f_far
        return f, regular, exp_w
