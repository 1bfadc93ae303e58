"""Goda & Suzuki two-gauge separation of incident and reflected waves."""
import warnings

import numpy as np
import pytest

from wavemaker import (
    WaveTheoryWarning,
    reflection_from_array,
    reflection_from_harmonics,
    reflection_from_spectrum,
    resolvable,
    separate_waves,
    separate_waves_array,
    wavenumber,
)

D, T = 0.27, 1.3
OMEGA = 2 * np.pi / T
K = wavenumber(T, D)


def gauges(spacing, components, noise=0.0, duration=20 * T, dt=0.01, seed=0):
    """Records at x1 = 2 m and x1 + spacing of incident + reflected free waves, plus noise."""
    t = np.arange(0.0, duration - 1e-9, dt)
    records = []
    for offset in (0.0, spacing):
        eta = np.zeros_like(t)
        for omega, a_i, phi_i, a_r, phi_r in components:
            k = wavenumber(2 * np.pi / omega, D)
            eta += a_i * np.cos(omega * t - k * offset + phi_i) + a_r * np.cos(omega * t + k * offset + phi_r)
        records.append(eta + noise * np.random.default_rng(seed + len(records)).standard_normal(t.size))
    return t, records[0], records[1]


def test_separation_is_exact_algebra():
    rng = np.random.default_rng(5)
    a_i = rng.standard_normal(4) + 1j * rng.standard_normal(4)
    a_r = rng.standard_normal(4) + 1j * rng.standard_normal(4)
    k, s = np.array([1.0, 2.0, 3.0, 4.0]), 0.37
    z1, z2 = a_i + a_r, a_i * np.exp(-1j * k * s) + a_r * np.exp(1j * k * s)
    incident, reflected = separate_waves(z1, z2, k, s)
    np.testing.assert_allclose(incident, a_i, atol=1e-12)
    np.testing.assert_allclose(reflected, a_r, atol=1e-12)


def test_regular_waves_with_a_bound_harmonic_and_noise():
    spacing = 0.3
    t, eta1, eta2 = gauges(spacing, [(OMEGA, 0.05, 0.4, 0.012, -2.0)], noise=0.002)
    bound = 0.01 * np.cos(2 * (OMEGA * t + 0.4))  # travels with 2k, not a free wave: must not bias the first harmonic
    eta2 = eta2 + 0.01 * np.cos(2 * (OMEGA * t - K * spacing + 0.4))
    result = reflection_from_harmonics(t, eta1 + bound, eta2, spacing, T, D, window=(T, 20 * T))
    assert result.reflection_coefficient == pytest.approx(0.24, abs=0.01)
    assert result.incident_amplitude[0] == pytest.approx(0.05, abs=5e-4)
    assert result.reflected_amplitude[0] == pytest.approx(0.012, abs=5e-4)
    assert np.angle(result.incident[0]) == pytest.approx(0.4, abs=0.02)
    assert np.angle(result.reflected[0]) == pytest.approx(-2.0, abs=0.05)
    assert result.frequency[0] == pytest.approx(1 / T)


def test_warns_near_half_a_wavelength():
    wavelength = 2 * np.pi / K
    t, eta1, eta2 = gauges(0.5 * wavelength, [(OMEGA, 0.05, 0.0, 0.01, 0.0)], noise=1e-4)
    with pytest.warns(WaveTheoryWarning, match="singular"):
        reflection_from_harmonics(t, eta1, eta2, 0.5 * wavelength, T, D)
    t, eta1, eta2 = gauges(0.25 * wavelength, [(OMEGA, 0.05, 0.0, 0.01, 0.0)])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        result = reflection_from_harmonics(t, eta1, eta2, 0.25 * wavelength, T, D)
    assert result.reflection_coefficient == pytest.approx(0.2, rel=1e-9)
    assert resolvable(K, 0.3) and not resolvable(K, 0.98 * wavelength)


def test_spectrum_per_frequency_and_over_a_band():
    spacing = 0.2
    components = [(OMEGA, 0.05, 0.3, 0.01, 1.0), (2 * OMEGA, 0.02, -0.5, 0.01, 2.5)]
    t, eta1, eta2 = gauges(spacing, components, noise=1e-3, duration=20 * T, dt=T / 130)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        result = reflection_from_spectrum(t, eta1, eta2, spacing, D, band=(0.5, 1.8))
    for omega, a_i, phi_i, a_r, _ in components:
        i = np.argmin(np.abs(result.frequency - omega / (2 * np.pi)))
        assert result.incident_amplitude[i] == pytest.approx(a_i, abs=1e-3)
        assert result.reflected_amplitude[i] == pytest.approx(a_r, abs=1e-3)
        assert np.angle(result.incident[i]) == pytest.approx(phi_i, abs=0.05)
    expected = np.sqrt((0.01**2 + 0.01**2) / (0.05**2 + 0.02**2))
    assert result.reflection_coefficient == pytest.approx(expected, abs=0.01)


def test_spectrum_leaves_out_unresolvable_frequencies():
    t, eta1, eta2 = gauges(0.2, [(OMEGA, 0.05, 0.0, 0.01, 0.0)], noise=1e-4)
    with pytest.warns(WaveTheoryWarning, match="left out"):
        result = reflection_from_spectrum(t, eta1, eta2, 0.2, D, band=(0.5, 3.0))
    frequency = np.fft.rfftfreq(t.size, t[1] - t[0])
    in_band = np.count_nonzero((frequency >= 0.5) & (frequency <= 3.0))
    assert 0 < result.frequency.size < in_band
    assert np.all(resolvable(wavenumber(1 / result.frequency, D), 0.2))
    assert result.reflection_coefficient == pytest.approx(0.2, abs=0.005)


def test_errors():
    t, eta1, eta2 = gauges(0.2, [(OMEGA, 0.05, 0.0, 0.01, 0.0)])
    with pytest.raises(ValueError, match="spacing: gauge spacing must be positive"):
        reflection_from_harmonics(t, eta1, eta2, -0.2, T, D)
    with pytest.raises(ValueError, match="band: need 0 < f_low < f_high"):
        reflection_from_spectrum(t, eta1, eta2, 0.2, D, band=(1.0, 0.5))
    with pytest.raises(ValueError, match="uniformly sampled"):
        reflection_from_spectrum(t ** 1.01, eta1, eta2, 0.2, D, band=(0.5, 1.0))


def array_records(offsets, a_i, phi_i, a_r, phi_r, noise=0.0, duration=20 * T, dt=0.01, seed=0, k=K):
    t = np.arange(0.0, duration - 1e-9, dt)
    rng = np.random.default_rng(seed)
    return t, [a_i * np.cos(OMEGA * t - k * x + phi_i) + a_r * np.cos(OMEGA * t + k * x + phi_r)
               + noise * rng.standard_normal(t.size) for x in offsets]


def test_array_least_squares_two_gauges_is_goda_suzuki():
    rng = np.random.default_rng(2)
    z = rng.standard_normal(2) + 1j * rng.standard_normal(2)
    a_i, a_r, _ = separate_waves_array(z, [0.0, 0.37], 2.0)
    incident, reflected = separate_waves(z[:1], z[1:], 2.0, 0.37)
    assert a_i == pytest.approx(complex(incident[0]), abs=1e-12)
    assert a_r == pytest.approx(complex(reflected[0]), abs=1e-12)


def test_mansard_funke_three_gauges_recover_the_waves():
    wavelength = 2 * np.pi / K
    x = 4.0 + np.array([0.0, wavelength / 10, wavelength / 4])
    t, etas = array_records(x - x[0], 0.045, 0.3, 0.006, 1.1, noise=0.002)
    with warnings.catch_warnings():
        warnings.simplefilter("error", WaveTheoryWarning)
        r = reflection_from_array(t, etas, x, T, D, window=(T, 20 * T))
    assert r.incident_amplitude[0] == pytest.approx(0.045, abs=3e-4)
    assert r.reflected_amplitude[0] == pytest.approx(0.006, abs=3e-4)
    assert r.reflection_coefficient == pytest.approx(0.006 / 0.045, abs=0.01)
    assert np.angle(r.incident[0]) == pytest.approx(0.3, abs=0.02)


def test_array_with_the_waves_own_wavenumber():
    """Nonlinear waves travel with their own (longer) wavelength: separating them with
    the linear k at gauges a wavelength apart invents reflection; with their k, none."""
    k_wave = 0.975 * K  # a wave 2.5 % longer than linear theory's, as the paper's case
    x = np.array([2.0, 2.0 + 0.2 * 2 * np.pi / K, 4.0])
    t, etas = array_records(x - x[0], 0.045, 0.0, 0.0, 0.0, k=k_wave)
    linear = reflection_from_harmonics(t, etas[0], etas[2], 2.0, T, D)
    own = reflection_from_array(t, etas, x, T, k=k_wave)
    assert own.reflection_coefficient < 1e-9
    assert linear.reflection_coefficient > 0.1


def test_array_warns_when_ill_conditioned_and_checks_input():
    wavelength = 2 * np.pi / K
    x = np.array([2.0, 2.0 + wavelength])  # a whole wavelength apart: singular
    t, etas = array_records(x - x[0], 0.045, 0.0, 0.005, 0.0)
    with pytest.warns(WaveTheoryWarning, match="ill-conditioned"):
        reflection_from_array(t, etas, x + [0.0, 0.01], T, D)
    with pytest.raises(ValueError, match="positions"):
        reflection_from_array(t, etas, [2.0], T, D)
    with pytest.raises(ValueError, match="positions"):
        reflection_from_array(t, etas, [2.0, 1.0], T, D)
    with pytest.raises(ValueError, match="depth"):
        reflection_from_array(t, etas, x, T)
