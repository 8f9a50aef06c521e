"""The belt's series law: webbing (k) in series with an end compliance, against hand-computed points."""

from __future__ import annotations

import numpy as np
import pytest

from hbm_mujoco.tasks.belts import SAFER_ANCHOR_END, EndCompliance, restraint_controls, series_force


def test_series_force_at_known_points():
    k = 1e5  # N/m
    # at each curve point F the elongation is F / k + the end's deflection there
    for f, x in zip(SAFER_ANCHOR_END.force, SAFER_ANCHOR_END.deflection):
        assert float(series_force(f / k + x, k, SAFER_ANCHOR_END)) == pytest.approx(f, abs=1e-6)
    # half way along the first segment (0 -> 1 kN, 0 -> 9.6 mm): 500 N
    assert float(series_force(0.5 * (1e3 / k + 9.6e-3), k, SAFER_ANCHOR_END)) == pytest.approx(500.0)
    # beyond 20 kN the end is rigid: the webbing alone
    assert float(series_force(0.3, k, SAFER_ANCHOR_END)) == pytest.approx(20e3 + k * (0.3 - 0.2 - 17.6e-3))
    assert float(series_force(-1e-3, k, SAFER_ANCHOR_END)) == 0.0  # slack


def test_series_force_per_simulation_stiffness():
    e = np.array([0.015, 0.015, 0.03])
    k = np.array([1e5, 2e5, 1e5])
    f = series_force(e, k, SAFER_ANCHOR_END)
    np.testing.assert_allclose(f, [float(series_force(a, b, SAFER_ANCHOR_END)) for a, b in zip(e, k)])
    assert f[1] > f[0]  # stiffer webbing, same elongation: more force


def test_ends_in_series_add_deflections():
    two = SAFER_ANCHOR_END + SAFER_ANCHOR_END
    assert two.deflection[1] == pytest.approx(2 * 9.6e-3)
    with pytest.raises(ValueError, match="same force points"):
        SAFER_ANCHOR_END + EndCompliance((0.0, 1.0), (0.0, 1e-3))
    with pytest.raises(ValueError, match="start at 0"):
        EndCompliance((1.0, 2.0), (0.0, 1e-3))


def test_restraint_controls_mix_linear_and_series():
    lengths = np.array([[1.02, 0.51], [1.03, 0.49]])  # two simulations, two restraints
    rest = np.array([1.0, 0.5])
    gain = np.array([[1e5, 2e5], [1e5, 2e5]])
    c = restraint_controls(lengths, rest, np.array([True, True]), gain, [SAFER_ANCHOR_END, None])
    np.testing.assert_allclose(c[:, 1], [-0.01, 0.0], atol=1e-12)  # linear, tension-only
    np.testing.assert_allclose(-c[:, 0] * 1e5, series_force(np.array([0.02, 0.03]), 1e5, SAFER_ANCHOR_END))


def test_one_simulation_path_equals_the_array_path():
    for e in (-0.01, 0.0, 0.001, 0.01, 0.02, 0.05, 0.3):
        for k in (1e5, 3e5):
            one = float(series_force(e, k, SAFER_ANCHOR_END))
            many = float(series_force(np.array([e]), np.array([k]), SAFER_ANCHOR_END)[0])
            assert one == pytest.approx(many, rel=1e-12, abs=1e-9)
