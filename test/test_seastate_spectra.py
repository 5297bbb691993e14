# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""Wave spectra and spreading: normalisation identities, peak, validation."""

import math
from pathlib import Path
import subprocess
import sys

import numpy as np
import pytest
from scipy import integrate, special

from twinhull_ros.seastate import spectra
from twinhull_ros.seastate.spectra import SeaState

PROJECT_ROOT = Path(__file__).resolve().parents[1]

GAMMAS = (1.0, 1.5, 2.0, 3.3, 5.0, 7.0, 10.0)
"""Peak enhancements covering the accepted range."""

SPREADINGS = (1.0, 2.0, 5.0, 15.0, 75.0, 100.0)
"""cos-2s exponents covering the accepted range."""


def quad_m0(spectrum):
    """∫_0^∞ S(ω) dω by adaptive quadrature, independent of the code's own grids."""
    pieces = (0.0, 0.3, 0.6, 0.9, 1.0, 1.1, 1.5, 3.0, np.inf)

    def integrand(omega):
        return float(spectrum(np.array([omega]))[0])

    return sum(integrate.quad(integrand, low, high, epsabs=0.0, epsrel=1e-11, limit=200)[0]
               for low, high in zip(pieces[:-1], pieces[1:]))


@pytest.mark.parametrize('gamma', GAMMAS)
def test_jonswap_four_root_m0_is_hs(gamma):
    """4√m0 = Hs over (0, ∞) for every γ (the spectrum is exactly normalised)."""
    hs, tp = 2.5, 2.0 * math.pi   # ωp = 1 rad/s: the quadrature breakpoints sit at the peak
    m0 = quad_m0(lambda omega: spectra.jonswap_spectrum(omega, hs, tp, gamma))
    assert 4.0 * math.sqrt(m0) == pytest.approx(hs, rel=1e-9)


def test_pierson_moskowitz_four_root_m0_is_hs():
    """The PM/ITTC spectrum holds Hs²/16 analytically; quadrature confirms it."""
    hs, tp = 4.0, 2.0 * math.pi
    m0 = quad_m0(lambda omega: spectra.pierson_moskowitz_spectrum(omega, hs, tp))
    assert 4.0 * math.sqrt(m0) == pytest.approx(hs, rel=1e-9)


@pytest.mark.parametrize('tp', (0.8, 1.6, 9.0, 16.0))
def test_spectrum_scales_with_period(tp):
    """The normalisation holds at tank and ocean periods (ωp away from 1 rad/s)."""
    hs = 0.1 if tp < 2.0 else 5.0
    peak = 2.0 * math.pi / tp
    m0 = quad_m0(lambda x: spectra.jonswap_spectrum(x * peak, hs, tp, 3.3) * peak)
    assert 4.0 * math.sqrt(m0) == pytest.approx(hs, rel=1e-9)


@pytest.mark.parametrize('gamma', (1.0, 3.3, 7.0))
def test_spectrum_peaks_at_peak_frequency(gamma):
    """S(ω) is largest at ωp = 2π/Tp."""
    tp = 8.0
    omega = np.linspace(0.3, 2.0, 200001)
    values = spectra.jonswap_spectrum(omega, 3.0, tp, gamma)
    assert omega[np.argmax(values)] == pytest.approx(2.0 * math.pi / tp, abs=2e-5)


@pytest.mark.parametrize('gamma', (2.0, 3.3, 7.0))
def test_jonswap_peak_over_pm_peak_is_gamma_over_normalisation(gamma):
    """At ωp, γ^r = γ: S_J(ωp)/S_PM(ωp) = γ / normalisation(γ) (and normalisation > 1)."""
    tp = 10.0
    peak = np.array([2.0 * math.pi / tp])
    ratio = (spectra.jonswap_spectrum(peak, 2.0, tp, gamma)
             / spectra.pierson_moskowitz_spectrum(peak, 2.0, tp))[0]
    assert spectra.jonswap_normalisation(gamma) > 1.0
    assert ratio == pytest.approx(gamma / spectra.jonswap_normalisation(gamma), rel=1e-12)


def test_gamma_one_is_pierson_moskowitz():
    """JONSWAP with γ = 1 is the PM spectrum."""
    omega = np.linspace(0.05, 5.0, 500)
    np.testing.assert_allclose(spectra.jonswap_spectrum(omega, 3.0, 9.0, 1.0),
                               spectra.pierson_moskowitz_spectrum(omega, 3.0, 9.0), rtol=1e-14)


def test_spectrum_is_zero_at_zero_frequency():
    """S(0) = 0 without warnings or NaN (the PM shape vanishes faster than any power)."""
    values = spectra.jonswap_spectrum(np.array([0.0, 1e-300, 1e-3]), 3.0, 9.0, 3.3)
    np.testing.assert_array_equal(values, np.zeros(3))


@pytest.mark.parametrize('gamma', (1.0, 3.3, 6.0))
def test_grid_spectrum_equals_reference(gamma):
    """The GridSpectrum (the predictor's fast path) gives the reference spectrum's values."""
    omega = np.linspace(0.2, 14.0, 77)
    grid = spectra.GridSpectrum(omega)
    for hs, tp in ((0.08, 1.3), (3.0, 9.0)):
        np.testing.assert_allclose(grid.evaluate(hs, tp, gamma),
                                   spectra.jonswap_spectrum(omega, hs, tp, gamma),
                                   rtol=1e-12, atol=0.0)


def test_grid_spectrum_rejects_bad_grid():
    """A grid with a zero or a descending frequency is refused."""
    with pytest.raises(ValueError, match='positive ascending'):
        spectra.GridSpectrum([0.0, 1.0])
    with pytest.raises(ValueError, match='positive ascending'):
        spectra.GridSpectrum([2.0, 1.0])


@pytest.mark.parametrize('spreading_s', SPREADINGS)
def test_cos2s_spreading_integrates_to_one(spreading_s):
    """∫_{−π}^{π} D(θ) dθ = 1 (analytic normalisation C(s))."""
    total = integrate.quad(lambda theta: float(spectra.cos2s_spreading(theta, spreading_s)),
                           -math.pi, math.pi, epsabs=0.0, epsrel=1e-12, points=[0.0])[0]
    assert total == pytest.approx(1.0, rel=1e-10)


@pytest.mark.parametrize('spreading_s', SPREADINGS)
def test_spreading_quadrature_weights_and_moments(spreading_s):
    """Direction weights sum to 1 and reproduce E[cos nθ] = Γ(s+1)²/(Γ(s+1−n)Γ(s+1+n))."""
    offsets, weights = spectra.spreading_directions(spreading_s, 31)
    assert weights.sum() == pytest.approx(1.0, abs=1e-14)
    assert np.all(weights > 0.0)
    np.testing.assert_allclose(offsets, -offsets[::-1], atol=1e-14)
    for order in (1, 2):
        expected = math.exp(2.0 * special.gammaln(spreading_s + 1.0)
                            - special.gammaln(spreading_s + 1.0 + order)) / special.gamma(
                                spreading_s + 1.0 - order)
        assert float(np.sum(weights * np.cos(order * offsets))) == pytest.approx(
            expected, abs=1e-4)


def test_long_crested_has_one_direction():
    """spreading_s None: one direction, the mean, with all the energy."""
    offsets, weights = spectra.spreading_directions(None, 31)
    np.testing.assert_array_equal(offsets, [0.0])
    np.testing.assert_array_equal(weights, [1.0])


def test_spreading_direction_count_must_be_positive():
    """Zero directions is an error, not an empty quadrature."""
    with pytest.raises(ValueError, match='direction_count'):
        spectra.spreading_directions(5.0, 0)


@pytest.mark.parametrize('spreading_s', SPREADINGS)
def test_spreading_interval_holds_the_energy(spreading_s):
    """The quadrature interval ±w holds all but 1e−7 of D; narrow seas get w < π/2."""
    half_width = spectra.spreading_half_width_rad(spreading_s)
    inside = integrate.quad(lambda theta: float(spectra.cos2s_spreading(theta, spreading_s)),
                            -half_width, half_width, epsabs=0.0, epsrel=1e-12, points=[0.0])[0]
    assert inside == pytest.approx(1.0, abs=1e-7)
    assert half_width <= math.pi
    if spreading_s >= 75.0:
        assert half_width < 0.5 * math.pi


def test_valid_sea_states_pass():
    """Typical tank and ocean sea states validate."""
    spectra.validate_sea_state(SeaState(0.05, 1.2))
    spectra.validate_sea_state(SeaState(4.0, 10.0, gamma=1.0, spreading_s=10.0))
    spectra.validate_sea_state(SeaState(spectra.MAX_SIGNIFICANT_WAVE_HEIGHT_M,
                                        spectra.MAX_PEAK_PERIOD_S, spectra.MAX_GAMMA,
                                        spectra.MAX_SPREADING_S))


@pytest.mark.parametrize('sea_state, reason', [
    (SeaState(math.nan, 8.0), 'Hs'),
    (SeaState(math.inf, 8.0), 'Hs'),
    (SeaState(0.0, 8.0), 'Hs'),
    (SeaState(-1.0, 8.0), 'Hs'),
    (SeaState(spectra.MAX_SIGNIFICANT_WAVE_HEIGHT_M * 1.01, 8.0), 'Hs'),
    (SeaState(2.0, math.nan), 'Tp'),
    (SeaState(2.0, -math.inf), 'Tp'),
    (SeaState(2.0, spectra.MIN_PEAK_PERIOD_S * 0.99), 'Tp'),
    (SeaState(2.0, spectra.MAX_PEAK_PERIOD_S * 1.01), 'Tp'),
    (SeaState(2.0, 8.0, gamma=0.5), 'gamma'),
    (SeaState(2.0, 8.0, gamma=math.nan), 'gamma'),
    (SeaState(2.0, 8.0, gamma=spectra.MAX_GAMMA + 1.0), 'gamma'),
    (SeaState(2.0, 8.0, spreading_s=0.5), 'spreading'),
    (SeaState(2.0, 8.0, spreading_s=math.inf), 'spreading'),
    (SeaState(2.0, 8.0, spreading_s=spectra.MAX_SPREADING_S + 1.0), 'spreading'),
    (SeaState('2.0', 8.0), 'Hs'),
    (SeaState(True, 8.0), 'Hs'),
])
def test_invalid_sea_states_raise_with_reason(sea_state, reason):
    """Each bad field gives a ValueError that names it."""
    with pytest.raises(ValueError, match=reason):
        spectra.validate_sea_state(sea_state)


def test_validate_rejects_other_types():
    """Anything but a SeaState is refused."""
    with pytest.raises(ValueError, match='SeaState'):
        spectra.validate_sea_state((2.0, 8.0))


@pytest.mark.parametrize('gamma', (1.5, 2.0, 3.3, 5.0))
def test_jonswap_normalisation_agrees_with_the_dnv_approximation(gamma):
    """
    1/normalisation ≈ A_γ = 1 − 0.287 ln γ (DNV-RP-C205), within its 0.5 % for γ ≤ 5.

    An independent check of the peak shape (σ = 0.07 / 0.09): σ = 0.07 on both sides, for
    example, moves the factor by 2 % to 4 %.
    """
    approximation = 1.0 - 0.287 * math.log(gamma)
    assert 1.0 / spectra.jonswap_normalisation(gamma) == pytest.approx(approximation,
                                                                       rel=5e-3)


@pytest.mark.parametrize('gamma', (1.0001, 1.5, 2.0, 3.3, 5.0, 7.0, 10.0))
def test_jonswap_normalisation_equals_adaptive_quadrature(gamma):
    """The numpy Gauss–Legendre rule equals scipy's adaptive quadrature to 1e−12."""
    def integrand(x):
        shape = float(spectra._pierson_moskowitz_shape(x))
        return shape * gamma ** float(spectra._peak_enhancement_exponent(x))

    pieces = ((0.0, 0.5), (0.5, 1.0), (1.0, 1.6), (1.6, 4.0), (4.0, np.inf))
    total = sum(integrate.quad(integrand, low, high, epsabs=0.0, epsrel=1e-13, limit=400)[0]
                for low, high in pieces)
    assert spectra.jonswap_normalisation(gamma) == pytest.approx(5.0 * total, rel=1e-12)


def test_cos2s_normalisation_equals_the_gamma_function_form():
    """C(s) = Γ(s + 1)/(2√π Γ(s + 1/2)): C(1/2) = 1/4, C(1) = 1/π, and C(40) by scipy."""
    assert spectra.cos2s_normalisation(0.5) == pytest.approx(0.25, rel=1e-14)
    assert spectra.cos2s_normalisation(1.0) == pytest.approx(1.0 / math.pi, rel=1e-14)
    expected = math.exp(special.gammaln(41.0) - special.gammaln(40.5)) / (2.0 * math.sqrt(
        math.pi))
    assert spectra.cos2s_normalisation(40.0) == pytest.approx(expected, rel=1e-13)


def test_predictor_layers_load_without_scipy():
    """The sea state, statistics and predictor modules import no scipy (node memory)."""
    code = ('import sys; import twinhull_ros.predict.predictor, twinhull_ros.node.messages; '
            'print(any(name.split(".")[0] == "scipy" for name in sys.modules))')
    result = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                            check=True, cwd=str(PROJECT_ROOT))
    assert result.stdout.strip() == 'False'
