"""The dam break's pressure figures on synthetic records whose answers are known."""
import numpy as np
import pytest

from studies.pressure_analysis import dominant_period, first_peak, front_arrival, front_rms_rel, noise_rms, rms_against

T = np.arange(0.0, 8.0, 0.002)  # t*, the study's probe spacing


def _impact(spike: float) -> np.ndarray:
    """Dry until 2.4, a one-sample contact spike there, a broad peak 0.7 at 2.8, a plateau 0.4."""
    p = np.where(T > 2.4, 0.4 + 0.3 * np.exp(-(((T - 2.8) / 0.1) ** 2)), 0.0)
    p[np.searchsorted(T, 2.401)] += spike
    return p


@pytest.mark.parametrize("spike", [0.0, 3.0, 10.0])
def test_first_peak_skips_the_contact_spike(spike):
    value, t = first_peak(T, _impact(spike), 2.4, 0.05)
    assert t == pytest.approx(2.8, abs=0.01)
    assert value == pytest.approx(0.7, abs=0.01)


def test_first_peak_is_the_first_of_two():
    p = 0.5 * np.exp(-(((T - 3.0) / 0.2) ** 2)) + 0.9 * np.exp(-(((T - 4.0) / 0.2) ** 2))
    value, t = first_peak(T, p, 2.0, 0.05)
    assert t == pytest.approx(3.0, abs=0.01) and value == pytest.approx(0.5, abs=0.01)


def test_front_rms_rel_is_the_relative_error_over_the_dry_bed_run():
    """A front 2 % ahead of the reference everywhere: 0.02, whatever the sampling; a run that
    ends before the window's start has no figure; samples after t* = 2.2 (the wall) do not count."""
    ref = np.column_stack([np.linspace(0.0, 2.5, 251), 2.0 + 1.3 * np.linspace(0.0, 2.5, 251) ** 2])
    t = np.linspace(0.0, 3.0, 777)
    front = 1.02 * np.interp(t, ref[:, 0], ref[:, 1])
    front[t > 2.21] = 100.0  # after the window (and its last sample)
    assert front_rms_rel(t, front, ref) == pytest.approx(0.02, rel=1e-3)
    assert np.isnan(front_rms_rel(t[t < 0.2], front[t < 0.2], ref))


def test_front_arrival_interpolates_between_samples():
    t = np.linspace(0.0, 4.0, 41)
    front = 0.6 + 0.4 * t  # m: reaches 1.6 - 0.01 at t = 2.475
    assert front_arrival(t, front, 1.6, 0.01) == pytest.approx(2.475, abs=1e-12)
    assert np.isnan(front_arrival(t, 0.5 * np.ones_like(t), 1.6, 0.01))


def test_rms_reads_the_reference_and_is_zero_before_it():
    ref = np.column_stack([[2.5, 3.0, 7.0], [0.0, 0.4, 0.4]])
    p = np.interp(T, ref[:, 0], ref[:, 1], left=0.0)
    assert rms_against(T, p, ref) == pytest.approx(0.0, abs=1e-12)
    assert rms_against(T, p + 0.1, ref) == pytest.approx(0.1, rel=1e-9)


def test_noise_rms_and_period_of_a_ringing_record():
    flow = np.where(T > 2.4, 0.5 * (1 - np.exp(-(T - 2.4))), 0.0)
    ring = 0.15 * np.sin(2 * np.pi * T / 0.1)
    assert noise_rms(T, flow) < 0.01  # the flow itself is below the cut-off
    assert noise_rms(T, flow + ring) == pytest.approx(0.15 / np.sqrt(2), rel=0.03)
    assert dominant_period(T, flow + ring) == pytest.approx(0.1, rel=0.02)
