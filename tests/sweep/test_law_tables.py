"""The joint-law tendons as per-joint tables (sweep/law_tables.py), checked against C MuJoCo
running the tendons themselves: force and energy at many joint angles, and a stepped frontal
sled (10 ms after a 100 ms settle) with the tables applied as the GPU engine applies them."""

from __future__ import annotations

import copy
import dataclasses

import mujoco
import numpy as np
import pytest

from hbm_mujoco.sweep.law_tables import LawTableError, LawTables, law_tendons, reduced_model
from hbm_mujoco.sweep.runner import build_scene

OPTIONS = {"duration_ms": 10.0, "settle_ms": 100.0}


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    return build_scene("frontal_sled", OPTIONS, tmp_path_factory.mktemp("settle_cache"))


def _law_only(m: mujoco.MjModel, q: np.ndarray, tables: LawTables):
    """C MuJoCo's passive force and spring energy of the law tendons alone at qpos = q."""
    m = copy.copy(m)
    keep = np.zeros(m.ntendon, bool)
    keep[tables.tendons] = True
    m.tendon_stiffness[~keep] = 0.0
    m.jnt_stiffness[:] = 0.0
    m.dof_damping[:] = 0.0
    m.opt.enableflags |= mujoco.mjtEnableBit.mjENBL_ENERGY
    m.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_GRAVITY
    d = mujoco.MjData(m)
    d.qpos[:] = q
    mujoco.mj_forward(m, d)
    return d.qfrc_passive[tables.dof_adr].copy(), float(d.energy[0])


def test_tables_give_the_tendons_force_and_energy(scene):
    m = scene.model
    tables = LawTables.from_model(m)
    assert len(tables.tendons) == len(law_tendons(m)) > 100
    rng = np.random.default_rng(0)
    finite = np.where(np.isfinite(tables.breaks[0]), tables.breaks[0], np.nan)
    lo, hi = np.nanmin(finite, 1), np.nanmax(finite, 1)
    span = np.where(np.isfinite(hi - lo), hi - lo, 0.1) + 0.05
    for trial in range(20):  # across every law's table and beyond both ends
        q = m.qpos0.copy()
        u = rng.uniform(-0.3, 1.3, len(tables.joints))
        q[tables.qpos_adr] = np.nan_to_num(lo, nan=-0.05) + u * span
        force, energy = _law_only(m, q, tables)
        f_tab, metric, e_tab = tables.evaluate(q[tables.qpos_adr][None])
        np.testing.assert_allclose(f_tab[0], force, rtol=1e-9, atol=1e-9 * np.abs(force).max())
        assert e_tab.sum() == pytest.approx(energy, rel=1e-9, abs=1e-9)
        assert (metric >= 0).all()


def test_per_world_stiffness_scales_the_law(scene):
    m = scene.model
    base = LawTables.from_model(m)
    k = np.repeat(m.tendon_stiffness[None], 2, axis=0)
    k[1, base.tendons] *= 1.7
    two = LawTables.from_model(m, tendon_stiffness=k)
    q = np.repeat(m.qpos0[None, base.qpos_adr] + 0.2, 2, axis=0)
    f, metric, e = two.evaluate(q)
    np.testing.assert_allclose(f[1], 1.7 * f[0], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(metric[1], 1.7 * metric[0], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(f[0], base.evaluate(q[:1])[0][0], rtol=1e-12, atol=1e-12)


def test_stepping_with_tables_equals_stepping_the_tendons(scene):
    """C MuJoCo, discrete integrator: the scene's model (tendons) against the model without
    them, the tables applied before each step as qfrc_applied plus a joint spring of the law's
    metric stiffness resting at the joint's coordinate."""
    mA = copy.copy(scene.model)
    dA = mujoco.MjData(mA)
    scene.start_settled(mA, dA)
    tables = LawTables.from_model(mA)
    mB, kept = reduced_model(scene.model, scene.spec, tables.tendons)
    assert mB.ntendon == len(kept) == scene.model.ntendon - len(tables.tendons)
    assert [mB.tendon(i).name for i in range(mB.ntendon)] == [scene.model.tendon(int(t)).name for t in kept]
    new_id = {int(t): i for i, t in enumerate(kept)}
    sB = copy.copy(scene)
    sB.restraints = [dataclasses.replace(r, tendon=new_id[r.tendon]) for r in scene.restraints]
    np.testing.assert_array_equal(mB.tendon_lengthspring, scene.model.tendon_lengthspring[kept])  # belts tightened
    dB = mujoco.MjData(mB)
    dB.qpos[:], dB.qvel[:] = dA.qpos, dA.qvel
    mujoco.mj_forward(mB, dB)
    for _ in range(100):
        scene.before_step(mA, dA)
        mujoco.mj_step(mA, dA)
        sB.before_step(mB, dB)
        f, metric, _ = tables.evaluate(dB.qpos[tables.qpos_adr][None])
        dB.qfrc_applied[tables.dof_adr] = f[0]
        mB.jnt_stiffness[tables.joints] = metric[0]
        mB.qpos_spring[tables.qpos_adr] = dB.qpos[tables.qpos_adr]
        mujoco.mj_step(mB, dB)
    assert np.abs(dA.qvel).max() > 1.0  # the pulse is acting
    np.testing.assert_allclose(dB.qpos, dA.qpos, atol=1e-9)
    np.testing.assert_allclose(dB.qvel, dA.qvel, atol=1e-6)


def test_a_tendon_the_tables_cannot_represent_is_named():
    xml = """<mujoco><worldbody><body><joint name="j" type="hinge"/><geom size="0.1"/></body></worldbody>
    <tendon><fixed name="j_law0" stiffness="5" damping="1" springlength="0 0"><joint joint="j" coef="1"/></fixed>
    </tendon></mujoco>"""
    with pytest.raises(LawTableError, match="j_law0: tendon_damping not zero"):
        LawTables.from_model(mujoco.MjModel.from_xml_string(xml))


def test_per_world_dead_bands_give_each_world_its_own_table(scene):
    """A sweep that moves the laws' dead bands (tendon_lengthspring per world) gets one table
    structure a world, each equal to the tables of a model with that world's dead bands."""
    m = scene.model
    base = LawTables.from_model(m)
    ls = np.repeat(m.tendon_lengthspring[None], 2, axis=0)
    shift = np.where(np.abs(ls[1, base.tendons]) < 1e5, 0.01, 0.0)  # the finite ends move by 0.01
    ls[1, base.tendons] += shift
    two = LawTables.from_model(m, tendon_lengthspring=ls)
    shifted = copy.copy(m)
    shifted.tendon_lengthspring[:] = ls[1]
    alone = LawTables.from_model(shifted)
    q = np.repeat(m.qpos0[None, base.qpos_adr] + np.linspace(-0.3, 0.3, len(base.joints)), 2, axis=0)
    f, metric, e = two.evaluate(q)
    np.testing.assert_allclose(f[0], base.evaluate(q[:1])[0][0], rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(f[1], alone.evaluate(q[1:])[0][0], rtol=1e-12, atol=1e-9)
    assert not np.allclose(f[0], f[1])
