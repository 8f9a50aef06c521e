"""The joint-law tendons of a compiled model as one piecewise-linear table per joint.

Why: the converter writes every tabulated moment-angle law as dead-band fixed-tendon springs
(``convert.joint_laws``: one tendon per curve breakpoint, 964 on the F50 for 150 joints). That
is exact and runs in every MuJoCo implementation, but MuJoCo Warp treats each tendon as a row
of a Jacobian over all dofs: on an H100 the tendon kernels (tendon kinematics, passive force,
the discrete integrator's tendon metric and bias) took more than half of a frontal-sled step.
The same forces on the joints themselves cost one table lookup per joint.

What is exact: on a joint whose tendons are all fixed, single-joint, linear springs (no
damping, friction, limits or polynomial terms), the tendons' generalised force is a
continuous piecewise-linear function of the joint coordinate ``q``, with breakpoints at the
dead-band ends ``lo/coef`` and ``hi/coef``. Within a segment the set of stretched springs is
fixed, so per segment:

* force on the dof ``f(q) = slope * q + offset`` (N·m or N),
* the discrete integrator's position stiffness ``metric``: the sum over stretched springs of
  ``max(0, k) * coef**2`` (MuJoCo clamps each tendon's spring derivative at zero, C and Warp
  alike: ``_eff_tendon_shift``),
* the springs' potential energy ``0.5 * k * (coef*q - bound)**2`` summed, a quadratic in ``q``.

An engine then applies ``f(q)`` as ``qfrc_applied`` and gives the joint a spring of stiffness
``metric`` whose rest point is ``q`` itself (no force of its own): the discrete integrator
folds joint and tendon springs into its metric the same way (``h^2 K`` on the diagonal and
``-h K qdot`` in the right-hand side), so the step is the tendons' step
(tests/sweep/test_law_tables.py: C MuJoCo, tendons against tables, frontal sled).

Units: SI, as the model (rad or m, N·m or N, J).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import mujoco
import numpy as np

LAW_TENDON = re.compile(r"(.+)_law\d+")  # convert.joint_laws names a joint's tendons <joint>_law<i>
FAR = 1e5  # dead-band ends beyond this (rad or m) are the converter's "no bound" (1e6)


class LawTableError(ValueError):
    """A tendon named as a joint law that the table form cannot represent exactly."""


def law_tendons(m: mujoco.MjModel) -> np.ndarray:
    """Ids of the joint-law tendons (``<joint>_law<i>``) of a compiled model."""
    return np.array([t for t in range(m.ntendon) if LAW_TENDON.fullmatch(m.tendon(t).name or "")], int)


@dataclass
class LawTables:
    """Per-joint piecewise-linear laws, for ``nw`` worlds (1: shared by all).

    ``breaks`` (nw, njoint, nbreak) are padded with +inf; segment ``j`` is
    ``breaks[j-1] <= q < breaks[j]``, and ``slope``/``offset``/``metric``/``energy0`` have one
    entry per segment (nbreak + 1)."""

    tendons: np.ndarray  # (ntendon_law,) the tendons the tables replace
    joints: np.ndarray  # (njoint,) joint ids
    qpos_adr: np.ndarray  # (njoint,)
    dof_adr: np.ndarray  # (njoint,)
    breaks: np.ndarray  # (nw, njoint, nbreak) rad or m
    slope: np.ndarray  # (nw, njoint, nbreak + 1) N·m/rad or N/m
    offset: np.ndarray  # (nw, njoint, nbreak + 1) N·m or N
    metric: np.ndarray  # (nw, njoint, nbreak + 1) N·m/rad or N/m, >= 0
    energy0: np.ndarray  # (nw, njoint, nbreak + 1) J: energy = -0.5*slope*q^2 - offset*q + energy0

    @classmethod
    def from_model(cls, m: mujoco.MjModel, tendon_stiffness: np.ndarray | None = None,
                   tendon_lengthspring: np.ndarray | None = None) -> "LawTables":
        """Tables of ``m``'s joint-law tendons; ``tendon_stiffness`` (nw, ntendon) and
        ``tendon_lengthspring`` (nw, ntendon, 2) give per-world values (a sweep's edits),
        default the model's."""
        tendons = law_tendons(m)
        if not len(tendons):
            raise LawTableError("the model has no joint-law tendons (<joint>_law<i>)")
        _check_representable(m, tendons)
        k_all = np.atleast_2d(m.tendon_stiffness if tendon_stiffness is None else tendon_stiffness)
        ls_all = m.tendon_lengthspring if tendon_lengthspring is None else tendon_lengthspring
        ls_all = ls_all[None] if np.ndim(ls_all) == 2 else np.asarray(ls_all)
        nw = max(len(k_all), len(ls_all))
        adr = m.tendon_adr[tendons]
        joint_of = m.wrap_objid[adr]
        coef = m.wrap_prm[adr]
        joints = np.unique(joint_of)
        members = [np.nonzero(joint_of == j)[0] for j in joints]  # indices into ``tendons``

        # the breakpoints and the springs stretched in each segment depend on the dead bands only:
        # one structure for all worlds unless the dead bands themselves vary (then one a world)
        ls_laws = ls_all[:, tendons]
        shared = bool(np.all(ls_laws == ls_laws[:1]))
        structures = [_structure(ls_laws[0, :, 0], ls_laws[0, :, 1], coef, members)] if shared else \
            [_structure(ls_laws[w % len(ls_laws), :, 0], ls_laws[w % len(ls_laws), :, 1], coef, members)
             for w in range(nw)]
        nbreak = max(st[0].shape[1] for st in structures)
        shape = (nw, len(joints))
        breaks = np.full(shape + (nbreak,), np.inf)
        seg = {name: np.zeros(shape + (nbreak + 1,)) for name in ("slope", "offset", "metric", "energy0")}
        k_laws = np.broadcast_to(k_all[:, tendons], (nw, len(tendons)))
        for i, st in enumerate(structures):
            worlds = slice(None) if shared else slice(i, i + 1)
            bk, columns = st[0], _columns(k_laws[worlds], *st[1:])
            breaks[worlds, :, :bk.shape[1]] = bk
            for name, values in columns.items():
                seg[name][worlds, :, :values.shape[2]] = values
                seg[name][worlds, :, values.shape[2]:] = values[:, :, -1:]  # padding: the last segment goes on
        return cls(tendons, joints, m.jnt_qposadr[joints].copy(), m.jnt_dofadr[joints].copy(), breaks, **seg)

    def segment(self, q: np.ndarray) -> np.ndarray:
        """Segment index of each joint coordinate, ``q`` (nw or 1, njoint)."""
        return (self.breaks <= np.asarray(q)[..., None]).sum(-1)

    def evaluate(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Force on the dof, metric stiffness and potential energy of every law at joint
        coordinates ``q`` (n, njoint), each (n, njoint)."""
        q = np.atleast_2d(np.asarray(q, float))
        j = self.segment(q)[..., None]
        n = len(q)

        def pick(a):
            return np.take_along_axis(np.broadcast_to(a, (n,) + a.shape[1:]), j, -1)[..., 0]

        slope, offset = pick(self.slope), pick(self.offset)
        force = slope * q + offset
        energy = -0.5 * slope * q * q - offset * q + pick(self.energy0)
        return force, pick(self.metric), energy

    @staticmethod
    def spring_energy(q: np.ndarray, stiffness: np.ndarray, rest: np.ndarray) -> np.ndarray:
        """Energy (J) of the joint springs an engine gives the law joints (metric stiffness,
        resting at the coordinate of the step before), per world: MuJoCo counts it in
        ``energy[0]``, the tendons it replaces did not."""
        return 0.5 * (np.asarray(stiffness) * (np.asarray(q) - np.asarray(rest)) ** 2).sum(-1)


def _check_representable(m: mujoco.MjModel, tendons: np.ndarray) -> None:
    problems = []
    for t in tendons.tolist():
        name = m.tendon(t).name
        adr = m.tendon_adr[t]
        if m.tendon_num[t] != 1 or int(m.wrap_type[adr]) != int(mujoco.mjtWrap.mjWRAP_JOINT):
            problems.append(f"{name}: not a fixed tendon on one joint")
            continue
        j = m.wrap_objid[adr]
        if int(m.jnt_type[j]) not in (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE)):
            problems.append(f"{name}: on joint {m.joint(j).name}, neither hinge nor slide")
        if m.wrap_prm[adr] == 0.0:
            problems.append(f"{name}: coefficient 0")
        for field in ("tendon_damping", "tendon_frictionloss", "tendon_armature", "tendon_stiffnesspoly",
                      "tendon_dampingpoly"):
            if np.any(getattr(m, field)[t]):
                problems.append(f"{name}: {field} not zero")
        if m.tendon_limited[t]:
            problems.append(f"{name}: has a length limit")
    if problems:
        raise LawTableError("joint-law tendons the tables cannot replace exactly: " + "; ".join(problems[:5])
                            + (f" (+{len(problems) - 5} more)" if len(problems) > 5 else ""))


def _structure(lo, hi, coef, members):
    """Breakpoints and stretched springs of every joint, from the law tendons' dead bands
    (``lo``, ``hi``: tendon lengths) and coefficients; ``members``: each joint's tendons
    (indices into those arrays). Returns breaks (njoint, nbreak; +inf padded), active and
    bound (njoint, nseg, ntend: whether each of the joint's springs is stretched in a segment,
    and at which dead-band end), index (njoint, ntend: -1 padded) and coefficients."""
    nj, nt = len(members), max(len(i) for i in members)
    per_joint = []
    for i in members:
        c, lo_i, hi_i = coef[i], lo[i], hi[i]
        lo_q, hi_q = lo_i / c, hi_i / c  # in q; a negative coefficient swaps the sides
        ends = np.concatenate([np.minimum(lo_q, hi_q), np.maximum(lo_q, hi_q)])
        bk = np.unique(ends[np.abs(ends) < FAR])
        # a point inside every segment: between breakpoints, and one unit beyond the outer ones
        probe = np.concatenate([[bk[0] - 1.0] if len(bk) else [0.0], 0.5 * (bk[:-1] + bk[1:]),
                                [bk[-1] + 1.0] if len(bk) else []])
        L = c[None] * probe[:, None]  # tendon lengths at the probes (nseg, ntendon)
        below, above = L < lo_i[None], L > hi_i[None]
        per_joint.append((bk, below | above, np.where(below, lo_i[None], np.where(above, hi_i[None], 0.0))))
    nb = max(len(p[0]) for p in per_joint)
    breaks = np.full((nj, nb), np.inf)
    active = np.zeros((nj, nb + 1, nt), bool)
    bound = np.zeros((nj, nb + 1, nt))
    index = np.full((nj, nt), -1)
    coefs = np.zeros((nj, nt))
    for j, ((bk, act, bnd), i) in enumerate(zip(per_joint, members)):
        breaks[j, :len(bk)] = bk
        active[j, :len(act), :len(i)], bound[j, :len(act), :len(i)] = act, bnd
        active[j, len(act):, :len(i)], bound[j, len(act):, :len(i)] = act[-1], bnd[-1]  # never reached: +inf breaks
        index[j, :len(i)], coefs[j, :len(i)] = i, coef[i]
    return breaks, active, bound, index, coefs


def _columns(k, active, bound, index, coefs):
    """Per-segment force, metric and energy coefficients for stiffnesses ``k`` (nw, ntendon
    of the laws), each (nw, njoint, nseg): sums over the stretched springs, linear in their
    stiffness, so one batched matrix product per coefficient."""
    kj = np.where(index >= 0, k[:, np.maximum(index, 0)], 0.0).transpose(1, 0, 2)  # (nj, nw, nt)
    a = active.transpose(0, 2, 1).astype(float)  # (nj, nt, nseg)
    c = coefs[:, :, None]
    b = bound.transpose(0, 2, 1)
    # force on the dof from each stretched spring: coef * k * (bound - coef*q)
    out = {"slope": -kj @ (a * c ** 2), "offset": kj @ (a * c * b),
           "metric": np.maximum(kj, 0.0) @ (a * c ** 2), "energy0": kj @ (0.5 * a * b ** 2)}
    return {name: v.transpose(1, 0, 2) for name, v in out.items()}


def reduced_model(scene_model: mujoco.MjModel, spec: mujoco.MjSpec, tendons: np.ndarray) -> tuple[mujoco.MjModel, np.ndarray]:
    """``scene_model`` without the tendons ``tendons``. Returns the model and, for each kept
    tendon, its id in ``scene_model``.

    The spec that compiled the scene goes through MJCF (``MjSpec.delete`` costs ~8 ms a tendon,
    the round trip 0.1 s) with those tendons left out, and is compiled; then every field is
    taken from ``scene_model`` (kept tendons' rows for tendon fields), which carries the scene's
    post-compile changes (belt tightening, stop solrefs) and undoes the MJCF text's rounding.
    Fields that hold tendon ids or name offsets keep the new compile's values. A forward pass
    of both models at the same state must then agree (bodies, sites, mass matrix), else
    LawTableError."""
    import os
    import xml.etree.ElementTree as ET

    names = {scene_model.tendon(int(t)).name for t in tendons}
    root = ET.fromstring(spec.to_xml())
    compiler = root.find("compiler")
    for key in ("meshdir", "texturedir"):  # the text has no file of its own: directories made absolute
        val = getattr(spec, key)
        if compiler is not None and val and not os.path.isabs(val):
            compiler.set(key, os.path.normpath(os.path.join(spec.modelfiledir, val)))
    for group in root.iter("tendon"):
        for child in list(group):
            if child.get("name") in names:
                group.remove(child)
    try:
        reduced = mujoco.MjSpec.from_string(ET.tostring(root, encoding="unicode")).compile()
    except ValueError as exc:
        raise LawTableError(f"the scene's spec without its joint-law tendons does not compile: {exc}") from None
    kept = np.array([t for t in range(scene_model.ntendon) if scene_model.tendon(t).name not in names], int)
    if reduced.ntendon != len(kept) or [reduced.tendon(i).name for i in range(reduced.ntendon)] != \
            [scene_model.tendon(int(t)).name for t in kept]:
        raise LawTableError("the kept tendons do not compile in the scene's order")
    for name in _array_fields(scene_model):
        a, target = getattr(scene_model, name), getattr(reduced, name)
        if name in _KEEP_COMPILED or name.startswith(("name", "wrap_", "ten_")) or name.endswith("pathadr"):
            continue
        if name.startswith("tendon_") and a.shape[:1] == (scene_model.ntendon,):
            if a.dtype.kind == "f":  # integer tendon fields are addresses, ids and flags: the compile's
                target[...] = a[kept]
        elif target.shape == a.shape:
            target[...] = a
        else:
            raise LawTableError(f"field {name}: shape {a.shape} in the scene's model, {target.shape} without the laws")
    for attr in ("timestep", "gravity", "tolerance", "solver", "integrator", "iterations", "ls_iterations",
                 "enableflags", "disableflags", "cone", "jacobian", "impratio"):
        setattr(reduced.opt, attr, getattr(scene_model.opt, attr))
    _check_same_kinematics(scene_model, reduced)
    return reduced, kept


# fields whose values depend on tendon ids or on the names buffer: the new compile's are right
_KEEP_COMPILED = {"actuator_trnid", "sensor_objid", "sensor_refid", "eq_obj1id", "eq_obj2id", "names", "paths"}


def _check_same_kinematics(a: mujoco.MjModel, b: mujoco.MjModel) -> None:
    da, db = mujoco.MjData(a), mujoco.MjData(b)
    for d, m in ((da, a), (db, b)):
        mujoco.mj_forward(m, d)
    for field in ("xpos", "xquat", "site_xpos", "M", "qfrc_bias"):
        x, y = getattr(da, field), getattr(db, field)
        if x.shape != y.shape or not np.allclose(x, y, rtol=1e-9, atol=1e-12):
            raise LawTableError(f"the model without its joint-law tendons differs in {field} "
                                f"(max {np.max(np.abs(x - y)) if x.shape == y.shape else 'shape'})")


def _array_fields(m: mujoco.MjModel) -> list[str]:
    out = []
    for name in dir(m):
        if name.startswith("_"):
            continue
        try:
            v = getattr(m, name)
        except Exception:  # pragma: no cover - properties that need arguments
            continue
        if isinstance(v, np.ndarray) and v.dtype.kind in "fiub" and name not in ("names", "paths", "text_data"):
            out.append(name)
    return out


def tables_for(scene, m: mujoco.MjModel, rows: dict | None = None):
    """What an engine needs to run ``scene`` (its model ``m``, per-variant fields ``rows``:
    field -> (nvariant, ...)) with the joint laws as tables: ``(tables, model without the law
    tendons, kept tendon ids, None)``, or ``(None, m, None, why)`` where they stay tendons (no
    such tendons, no spec to rebuild from, or laws the tables cannot represent exactly)."""
    rows = rows or {}
    if not len(law_tendons(m)):
        return None, m, None, "the model has no joint-law tendons"
    spec = getattr(scene, "spec", None)
    if spec is None:
        return None, m, None, "the scene keeps no MjSpec to rebuild the model from"
    try:
        laws = LawTables.from_model(m, rows.get("tendon_stiffness"), rows.get("tendon_lengthspring"))
        reduced, kept = reduced_model(m, spec, laws.tendons)
    except LawTableError as exc:
        return None, m, None, str(exc)
    return laws, reduced, kept, None


def kept_tendons(name: str, arr: np.ndarray, kept: np.ndarray | None, ntendon: int) -> np.ndarray:
    """A per-variant model field (nvariant, ...) for the model without the law tendons: tendon
    fields keep the ``kept`` tendons' columns (``kept`` None: unchanged)."""
    if kept is not None and name.startswith("tendon_") and arr.ndim >= 2 and arr.shape[1] == ntendon:
        return arr[:, kept]
    return arr


def consumed_by_tables(edit, tables: LawTables | None) -> bool:
    """Whether a model edit only changes law-tendon stiffness, which the tables carry."""
    return (tables is not None and edit.field in ("tendon_stiffness", "tendon_stiffnesspoly")
            and edit.rows is not None and bool(np.isin(np.atleast_1d(edit.rows), tables.tendons).all()))
