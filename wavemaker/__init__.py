"""Wave theory for a numerical wave tank: dispersion, piston wavemaker, reference waves, analysis.

Pure functions and frozen dataclasses on numpy arrays (numpy, scipy, stdlib only).
Conventions throughout: SI units; x horizontal from the piston's rest position,
positive towards the wave field; z vertical up with z = 0 at the bed, so the
still-water level is z = d; elevation eta measured from still water; phase
psi = omega t - k x + delta with the crest at psi = 0 (paper eq. 20) and the
piston motion (S0/2) sin(omega t + delta) + ... (eqs. 22-23); g = 9.81 m/s^2
by default, a ``g`` argument everywhere.
"""
from .analysis import (HarmonicFit, ZeroCrossingWaves, harmonic_fit, harmonic_fits_by_window, select_window,
                       zero_upcrossing)
from .biesel import height_from_stroke, piston_transfer, stroke_from_height
from .checks import (
    FREE_HARMONIC_TOLERANCE,
    MADSEN_MAX_URSELL,
    MICHE_COEFFICIENT,
    STOKES2_MAX_HARMONIC_RATIO,
    STOKES2_MAX_URSELL,
    WaveRegime,
    check_breaking,
    check_free_second_harmonic,
    check_madsen,
    check_stokes2,
    wave_regime,
)
from .damping import bed_layer_decay_rate, standing_wave, standing_wave_decay_rate
from .dispersion import GRAVITY, group_velocity, period_from_wavenumber, wavelength, wavenumber
from .errors import WaveTheoryWarning
from .gauge import GaugeRecord, arrival_time, theoretical_gauge, wave_for_piston
from .paddle import PistonMotion
from .ramp import quintic_ramp
from .reflection import (
    GODA_SUZUKI_SPACING,
    MANSARD_FUNKE_MAX_CONDITION,
    Reflection,
    reflection_from_array,
    reflection_from_harmonics,
    reflection_from_spectrum,
    resolvable,
    separate_waves,
    separate_waves_array,
)
from .second_order import free_second_harmonic_amplitude, madsen_amplitude, stokes2_amplitude
from .stokes import StokesWave
from .stream_function import TRUNCATION_TOLERANCE, StreamFunctionWave

__all__ = [
    "FREE_HARMONIC_TOLERANCE", "GODA_SUZUKI_SPACING", "GRAVITY", "MADSEN_MAX_URSELL",
    "MANSARD_FUNKE_MAX_CONDITION", "MICHE_COEFFICIENT", "STOKES2_MAX_HARMONIC_RATIO", "STOKES2_MAX_URSELL", "TRUNCATION_TOLERANCE",
    "GaugeRecord", "HarmonicFit", "PistonMotion", "Reflection", "StokesWave", "StreamFunctionWave",
    "WaveRegime", "WaveTheoryWarning", "ZeroCrossingWaves",
    "arrival_time", "bed_layer_decay_rate", "check_breaking", "check_free_second_harmonic", "check_madsen", "check_stokes2",
    "free_second_harmonic_amplitude", "group_velocity", "harmonic_fit", "harmonic_fits_by_window", "height_from_stroke",
    "madsen_amplitude", "period_from_wavenumber", "piston_transfer", "quintic_ramp",
    "reflection_from_array", "reflection_from_harmonics", "reflection_from_spectrum", "resolvable",
    "select_window", "separate_waves", "separate_waves_array", "standing_wave", "standing_wave_decay_rate",
    "stokes2_amplitude", "stroke_from_height",
    "theoretical_gauge", "wave_for_piston",
    "wave_regime", "wavelength", "wavenumber",
]
