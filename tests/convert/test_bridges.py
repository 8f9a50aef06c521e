"""Stiff elastic parts between bones (costal cartilage) become elastic pinned bars whose static
stiffness is the part's own E A / L (analytic), in C MuJoCo under the model's discrete integrator;
with ``bridges="bending"``, bars of E A / L along and 12 E I / L^3 across."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from hbm_mujoco.convert import convert

from .decks import bridge_deck


def _converted(tmp_path_factory, name: str, **options):
    """The two-bone cartilage deck, converted with ``options``, and what it should give."""
    tmp = tmp_path_factory.mktemp(name)
    text, expected = bridge_deck()
    deck = tmp / "bridge.k"
    deck.write_text(text)
    return convert(deck, tmp / "out", root="T_BoneA", **options), expected


@pytest.fixture(scope="module")
def bridged(tmp_path_factory):
    return _converted(tmp_path_factory, "bridge")


def test_cartilage_becomes_one_connect_with_the_parts_axial_stiffness(bridged):
    result, e = bridged
    (closure,) = [c for c in result.spec.closures if c.name.startswith("bridge_")]
    assert closure.kind == "connect"
    assert closure.stiffness == pytest.approx(e.stiffness_n_per_m, rel=1e-9)
    # the pin is at the middle of the bar (between the centroids of its tied faces)
    assert closure.anchor == pytest.approx(e.cartilage.corners.mean(axis=0) * 1e-3, abs=1e-12)
    assert any("elastic pinned bar" in entry.detail for entry in result.report.entries)


def test_static_stretch_under_a_pulling_force_is_force_over_stiffness(bridged):
    """Equal and opposite 100 N pulls on the two free bones: at rest the pin stretches F / k."""
    result, e = bridged
    model = mujoco.MjModel.from_xml_path(str(result.xml))
    model.opt.gravity[:] = 0
    model.opt.timestep = 1e-4
    data = mujoco.MjData(model)
    a, b = model.body("T_BoneA").id, model.body("T_BoneB").id
    mujoco.mj_forward(model, data)
    gap0 = data.xipos[b, 0] - data.xipos[a, 0]
    force = 100.0
    data.xfrc_applied[a, 0], data.xfrc_applied[b, 0] = -force, force
    for _ in range(20000):
        mujoco.mj_step(model, data)
        data.qvel[:] *= 0.999  # settle to the static state
    stretch = data.xipos[b, 0] - data.xipos[a, 0] - gap0
    assert stretch == pytest.approx(force / e.stiffness_n_per_m, rel=0.02)
    assert np.abs(data.qvel).max() < 1e-4


@pytest.fixture(scope="module")
def bending(tmp_path_factory):
    return _converted(tmp_path_factory, "bridge_bending", bridges="bending")


def _bar(e):
    """E (Pa), cross-section area (m^2) and length (m) of the deck's cartilage bar."""
    size = e.cartilage.size * 1e-3
    return e.e_gpa * 1e9, size[1] * size[2], size[0]


def test_bending_bar_is_stiff_along_and_bends_across(bending):
    """Across: 12 E I / L^3 of a round bar of the same area built in at both ends (I = A^2 / 4 pi)."""
    result, e = bending
    (closure,) = [c for c in result.spec.closures if c.name.startswith("bridge_")]
    youngs, area, length = _bar(e)
    assert closure.axial_stiffness == pytest.approx(youngs * area / length, rel=1e-9)
    assert closure.stiffness == pytest.approx(12 * youngs * area ** 2 / (4 * np.pi) / length ** 3, rel=1e-9)
    assert closure.ends[0] == pytest.approx([0.0, 0.0, 0.0], abs=1e-12)  # the centroids of the tied faces
    assert closure.ends[1] == pytest.approx([0.03, 0.0, 0.0], abs=1e-12)
    assert any("bending, not twisting" in entry.detail for entry in result.report.entries)
    with pytest.raises(ValueError, match="bridges must be one of"):
        convert(result.xml, result.xml.parent / "x", bridges="soft")


def _static_gap(model, force, direction):
    """Equal and opposite forces at the connect's anchor on each bone: the settled relative
    displacement of the two anchor points (m) along ``direction``."""
    model.opt.gravity[:] = 0
    model.opt.timestep = 1e-4
    data = mujoco.MjData(model)
    eq = [i for i in range(model.neq) if model.eq(i).name.startswith("bridge_")][0]
    bodies = (model.eq_obj1id[eq], model.eq_obj2id[eq])
    local = (model.eq_data[eq, 0:3], model.eq_data[eq, 3:6])

    def anchors():
        return [data.xpos[b] + data.xmat[b].reshape(3, 3) @ p for b, p in zip(bodies, local)]

    mujoco.mj_forward(model, data)
    gap0 = anchors()[1] - anchors()[0]
    for _ in range(20000):
        data.qfrc_applied[:] = 0
        for sign, body, point in zip((-1.0, 1.0), bodies, anchors()):
            mujoco.mj_applyFT(model, data, sign * force * np.asarray(direction, float), np.zeros(3), point, body,
                              data.qfrc_applied)
        mujoco.mj_step(model, data)
        data.qvel[:] *= 0.999
    assert np.abs(data.qvel).max() < 1e-4
    return float((anchors()[1] - anchors()[0] - gap0) @ direction)


def test_bending_bar_static_stiffness_along_and_across(bending):
    """The connect and the axial tendon spring together: F / (E A / L) along, F / (12 E I / L^3) across."""
    result, e = bending
    youngs, area, length = _bar(e)
    along = _static_gap(mujoco.MjModel.from_xml_path(str(result.xml)), 100.0, [1, 0, 0])
    assert along == pytest.approx(100.0 / (youngs * area / length), rel=0.02)
    across = _static_gap(mujoco.MjModel.from_xml_path(str(result.xml)), 10.0, [0, 1, 0])
    assert across == pytest.approx(10.0 / (12 * youngs * area ** 2 / (4 * np.pi) / length ** 3), rel=0.03)
