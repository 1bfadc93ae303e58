"""Incident and reflected waves from two gauges: Goda & Suzuki (1976) two-gauge method.

Goda, Y. & Suzuki, Y. 1976, "Estimation of incident and reflected waves in random
wave experiments", Proc. 15th Int. Conf. Coastal Eng., 828-845.
Gauge 1 at x1, gauge 2 at x1 + spacing (spacing > 0, further from the piston);
the incident wave travels towards +x. With complex amplitudes Z = A exp(i phi)
of a harmonic cos(omega t + phi) (the convention of `wavemaker.analysis`),
    Z1 = A_I + A_R,   Z2 = A_I exp(-i k s) + A_R exp(+i k s),
so  A_I = (Z1 exp(i k s) - Z2) / (2 i sin k s),  A_R = (Z2 - Z1 exp(-i k s)) / (2 i sin k s),
with A_I, A_R referred to gauge 1 and k from linear dispersion. The method is
singular where sin(k s) = 0, i.e. s a multiple of L/2; Goda & Suzuki keep
0.05 <= s/L <= 0.45 (here: s/L modulo 1/2 in that band).
"""
from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .analysis import harmonic_fit, select_window
from .dispersion import GRAVITY, wavenumber
from .errors import WaveTheoryWarning, positive

GODA_SUZUKI_SPACING = (0.05, 0.45)
"""Range of spacing / wavelength (modulo 1/2) where the two-gauge method is well conditioned."""


def separate_waves(z1: ArrayLike, z2: ArrayLike, k: ArrayLike, spacing: float
                   ) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
    """Complex incident and reflected amplitudes at gauge 1 from complex amplitudes Z1, Z2 (vectorised over k)."""
    z1, z2 = np.asarray(z1, dtype=complex), np.asarray(z2, dtype=complex)
    ks = np.asarray(k, dtype=float) * spacing
    denominator = 2j * np.sin(ks)
    incident = (z1 * np.exp(1j * ks) - z2) / denominator
    reflected = (z2 - z1 * np.exp(-1j * ks)) / denominator
    return incident, reflected


def resolvable(k: ArrayLike, spacing: float) -> NDArray[np.bool_]:
    """Whether spacing / L (modulo 1/2) lies in `GODA_SUZUKI_SPACING` for wavenumbers k [rad/m]."""
    ratio = np.mod(np.asarray(k, dtype=float) * spacing / (2.0 * np.pi), 0.5)
    low, high = GODA_SUZUKI_SPACING
    return (ratio >= low) & (ratio <= high)


@dataclass(frozen=True, eq=False)
class Reflection:
    """Incident and reflected waves at gauge 1, per frequency, and the reflection coefficient."""

    frequency: NDArray[np.float64]
    """Frequencies [Hz] used."""
    incident: NDArray[np.complex128]
    """Complex incident amplitudes a_I exp(i phi_I) at gauge 1 [signal units]."""
    reflected: NDArray[np.complex128]
    """Complex reflected amplitudes a_R exp(i phi_R) at gauge 1."""
    reflection_coefficient: float
    """Kr = a_R / a_I (one frequency) or sqrt(sum a_R^2 / sum a_I^2) (a band)."""

    @property
    def incident_amplitude(self) -> NDArray[np.float64]:
        """a_I per frequency."""
        return np.abs(self.incident)

    @property
    def reflected_amplitude(self) -> NDArray[np.float64]:
        """a_R per frequency."""
        return np.abs(self.reflected)


def reflection_from_harmonics(t: ArrayLike, eta1: ArrayLike, eta2: ArrayLike, spacing: float, period: float,
                              depth: float, window: tuple[float, float] | None = None,
                              g: float = GRAVITY) -> Reflection:
    """Reflection of regular waves of period T [s] in depth d [m] from the fitted first harmonics.

    Gauges ``spacing`` [m] apart; warns (WaveTheoryWarning) when spacing/L is
    outside the Goda & Suzuki range, where the result is ill-conditioned.
    """
    spacing = positive("spacing", spacing, "gauge spacing")
    k = float(wavenumber(period, depth, g))
    if not resolvable(k, spacing):
        warnings.warn(
            f"gauge spacing {spacing:g} m is {k * spacing / (2.0 * np.pi):.3f} L, close to a multiple of "
            f"L/2 = {np.pi / k:.4g} m where the two-gauge method is singular (Goda & Suzuki 1976 keep "
            f"{GODA_SUZUKI_SPACING[0]} <= s/L <= {GODA_SUZUKI_SPACING[1]})",
            WaveTheoryWarning, stacklevel=2)
    z1 = harmonic_fit(t, eta1, period, n_harmonics=2, window=window).complex_amplitudes[0]
    z2 = harmonic_fit(t, eta2, period, n_harmonics=2, window=window).complex_amplitudes[0]
    incident, reflected = separate_waves([z1], [z2], k, spacing)
    return Reflection(frequency=np.array([1.0 / period]), incident=incident, reflected=reflected,
                      reflection_coefficient=float(np.abs(reflected[0]) / np.abs(incident[0])))


def reflection_from_spectrum(t: ArrayLike, eta1: ArrayLike, eta2: ArrayLike, spacing: float, depth: float,
                             band: tuple[float, float], window: tuple[float, float] | None = None,
                             g: float = GRAVITY) -> Reflection:
    """Reflection per FFT frequency in ``band`` (f_low, f_high) [Hz] of uniformly sampled records.

    Bins where spacing/L is outside the Goda & Suzuki range are left out, with a
    WaveTheoryWarning; Kr = sqrt(sum |A_R|^2 / sum |A_I|^2) over the bins kept.
    The FFT is untapered: choose a window of whole periods of the waves.
    """
    spacing = positive("spacing", spacing, "gauge spacing")
    low, high = float(band[0]), float(band[1])
    if not 0.0 < low < high:
        raise ValueError(f"band: need 0 < f_low < f_high, got ({low!r}, {high!r})")
    times, s1 = select_window(t, eta1, window)
    _, s2 = select_window(t, eta2, window)
    step = np.diff(times)
    if times.size < 4 or not np.allclose(step, step[0], rtol=1e-6, atol=0.0):
        raise ValueError("t: records must be uniformly sampled with at least 4 samples in the window")
    frequency = np.fft.rfftfreq(times.size, step[0])
    phase_origin = np.exp(-2j * np.pi * frequency * times[0])  # refer phases to t = 0
    z1 = 2.0 / times.size * np.fft.rfft(s1 - s1.mean()) * phase_origin
    z2 = 2.0 / times.size * np.fft.rfft(s2 - s2.mean()) * phase_origin
    in_band = (frequency >= low) & (frequency <= high) & (frequency > 0.0)
    if not np.any(in_band):
        raise ValueError(f"band: no FFT frequency in ({low:g}, {high:g}) Hz at resolution {frequency[1]:.4g} Hz")
    k = np.asarray(wavenumber(1.0 / frequency[in_band], depth, g))
    keep = resolvable(k, spacing)
    if not np.all(keep):
        warnings.warn(
            f"{np.count_nonzero(~keep)} of {keep.size} frequencies in the band left out: there the gauge "
            f"spacing {spacing:g} m is within {GODA_SUZUKI_SPACING[0]} L of a multiple of L/2 "
            "(Goda & Suzuki 1976)",
            WaveTheoryWarning, stacklevel=2)
    if not np.any(keep):
        raise ValueError("band: no frequency in the band is resolvable with this gauge spacing")
    incident, reflected = separate_waves(z1[in_band][keep], z2[in_band][keep], k[keep], spacing)
    kr = float(np.sqrt(np.sum(np.abs(reflected) ** 2) / np.sum(np.abs(incident) ** 2)))
    return Reflection(frequency=frequency[in_band][keep], incident=incident, reflected=reflected,
                      reflection_coefficient=kr)


MANSARD_FUNKE_MAX_CONDITION = float(1.0 / np.tan(np.pi * GODA_SUZUKI_SPACING[0]))
"""Largest condition number of the array's least-squares matrix accepted without a warning:
that of two gauges at Goda & Suzuki's limit s/L = 0.05 (cot(pi s / L) = 6.31)."""


def separate_waves_array(z: ArrayLike, offsets: ArrayLike, k: float
                         ) -> tuple[complex, complex, float]:
    """Incident and reflected complex amplitudes at the first gauge from the complex
    amplitudes Z_p of N >= 2 gauges at ``offsets`` x_p - x_1 [m], by least squares
    (Mansard & Funke 1980): Z_p = A_I exp(-i k x_p) + A_R exp(+i k x_p) + e_p, sum |e_p|^2
    least.  Returns (A_I, A_R, condition number of the system); two gauges give
    Goda & Suzuki's exact solution."""
    z = np.asarray(z, dtype=complex).ravel()
    x = np.asarray(offsets, dtype=float).ravel()
    if z.size != x.size or z.size < 2:
        raise ValueError(f"offsets: need one offset per gauge and at least 2 gauges, got {x.size} and {z.size}")
    matrix = np.column_stack([np.exp(-1j * k * x), np.exp(1j * k * x)])
    (a_i, a_r), *_ = np.linalg.lstsq(matrix, z, rcond=None)
    return complex(a_i), complex(a_r), float(np.linalg.cond(matrix))


def reflection_from_array(t: ArrayLike, etas: list[ArrayLike], positions: ArrayLike, period: float,
                          depth: float | None = None, k: float | None = None,
                          window: tuple[float, float] | None = None, g: float = GRAVITY) -> Reflection:
    """Reflection of regular waves of period T [s] from the fitted first harmonics of
    N >= 2 gauges at ``positions`` [m] (increasing away from the paddle), by the least
    squares of Mansard & Funke (1980), "The measurement of incident and reflected spectra
    using a least squares method", Proc. 17th ICCE, 154-172.  k [rad/m]: the waves'
    wavenumber (for nonlinear waves the stream function's, whose celerity they travel
    with); None: linear dispersion in ``depth``.  Warns (WaveTheoryWarning) when the
    array is ill-conditioned for this k (Mansard & Funke: x12 = L/10, L/6 < x13 < L/3,
    away from L/5 and 3L/10).  Amplitudes are referred to the first gauge."""
    x = np.asarray(positions, dtype=float).ravel()
    if len(etas) != x.size or x.size < 2:
        raise ValueError(f"positions: need one position per record and at least 2 gauges, got {x.size} "
                         f"and {len(etas)}")
    if np.any(np.diff(x) <= 0):
        raise ValueError(f"positions: must increase away from the paddle, got {x.tolist()}")
    if k is None:
        if depth is None:
            raise ValueError("depth: needed for the linear wavenumber when k is not given")
        k = float(wavenumber(period, depth, g))
    k = positive("k", k, "wavenumber")
    z = [harmonic_fit(t, eta, period, n_harmonics=2, window=window).complex_amplitudes[0] for eta in etas]
    a_i, a_r, cond = separate_waves_array(z, x - x[0], k)
    if cond > MANSARD_FUNKE_MAX_CONDITION:
        warnings.warn(
            f"gauge array {x.tolist()} m is ill-conditioned for L = {2 * np.pi / k:.4g} m (condition number "
            f"{cond:.3g} > {MANSARD_FUNKE_MAX_CONDITION}): spacings near multiples of L/2 cannot tell the "
            "incident from the reflected wave", WaveTheoryWarning, stacklevel=2)
    return Reflection(frequency=np.array([1.0 / period]), incident=np.array([a_i]), reflected=np.array([a_r]),
                      reflection_coefficient=float(abs(a_r) / abs(a_i)))
