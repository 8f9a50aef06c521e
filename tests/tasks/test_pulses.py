"""Pulse interpolation: piecewise linear between samples, zero outside them."""

from __future__ import annotations

import numpy as np
import pytest

from hbm_mujoco.tasks.pulses import Pulse


def test_pulse_is_piecewise_linear_and_zero_outside():
    p = Pulse(time=[0.0, 0.01, 0.03], accel=[[0.0, 1.0, 0.0], [100.0, -1.0, 2.0], [-50.0, 0.0, 4.0]])
    np.testing.assert_allclose(p.at(0.0), [0.0, 1.0, 0.0])
    np.testing.assert_allclose(p.at(0.01), [100.0, -1.0, 2.0])
    np.testing.assert_allclose(p.at(0.03), [-50.0, 0.0, 4.0])
    np.testing.assert_allclose(p.at(0.005), [50.0, 0.0, 1.0])  # half way: the mean
    np.testing.assert_allclose(p.at(0.025), [-12.5, -0.25, 3.5])  # three quarters of the second segment
    np.testing.assert_array_equal(p.at(-1e-6), np.zeros(3))
    np.testing.assert_array_equal(p.at(0.0300001), np.zeros(3))
    t = np.linspace(-0.005, 0.035, 81)
    np.testing.assert_allclose(p.at_times(t), np.array([p.at(s) for s in t]), atol=1e-12)


def test_pulse_rejects_non_increasing_time():
    with pytest.raises(ValueError, match="increasing"):
        Pulse(time=[0.0, 0.0], accel=[1.0, 2.0])
