"""Writing an :class:`OccupantSpec` as MJCF with its meshes (SI units throughout).

The XML is written directly (ElementTree, fixed number formatting), so the committed model
is readable and reproducible byte for byte; MuJoCo compiles it before anything is kept.
Conventions of the written model:

* body frames are world-aligned in the deck posture; a body's origin is the centre of the
  joint that connects it to its parent (the root's origin is its centre of mass);
* inertia is explicit (``<inertial>`` from the deck's elements), geoms carry no mass;
* occupant geoms have ``contype=1 conaffinity=0``: they collide with an environment whose
  geoms have ``conaffinity=1`` and never with each other; bone meshes are visual only
  (group 1), convex collision pieces are group 3, landmarks are sites in group 4;
* joint laws are fixed-tendon springs (see :mod:`.joint_laws`), stops are joint limits;
* flex soft tissue (``soft_tissue="flex"``, see :mod:`.flex`) is a ``flexcomp``, contype=1
  conaffinity=0 like the flesh geoms, visible in group 2. A full-dof flex is in its bone's body,
  its tied points pinned. An interpolated flex (trilinear, quadratic) is in the worldbody, every
  grid node a body on world x/y/z slides, and the nodes a pin would hold are held to the bone by
  rigid ``connect`` constraints (``pin_<node body>``) instead. Why: the flexcomp's own layout (free
  nodes sliding in the bone's frame) is wrong in MuJoCo 4.0.1: a stiff flex on a pendulum swings
  3.5 % short of the rigid pendulum of the same mass layout (0.3 s, converged in the timestep);
  on world sliders it matches it (tests/convert/test_flex.py). And MuJoCo assembles the stiffness
  of a flex on a moving bone through the bone's whole chain of ancestor dofs: the F50 frontal sled
  took 20 ms of wall time per simulated ms with the flexcomp (pelvis root; 68-72 rooted at
  mid-thorax), 0.63-0.70 of that on world sliders (benchmarks/tasks.py --compare, mid-thorax
  root; 2-core AMD EPYC, 2026-12-13). Its elasticity is
  integrated only by ``integrator="discrete"`` (MuJoCo 4.0 rejects implicit/implicitfast for
  flex elasticity). Solver: CG for many flex dofs (2-20x faster than Newton on soft 3D flex, and
  the one MJX-Warp needs for flexes pinned to articulated bodies), Newton for a few (see
  :data:`NEWTON_MAX_FLEX_DOFS`).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import trimesh

from .joint_laws import _DEFAULT_IMPEDANCE, _solimp, joint_attributes, stop_solref, tendons_for
from .spec import FlexSpec, OccupantSpec, Surface

BONE_RGBA = "0.89 0.85 0.76 1"
FLESH_RGBA = "0.85 0.65 0.55 0.25"
FLEX_RGBA = "0.85 0.65 0.55 0.6"

# Newton up to this many flex dofs, CG above. Measured on the F50 frontal sled: with 60 flex dofs
# (assets.FLEX_CONVERSION) Newton took 21 ms wall per simulated ms in 1.9 iterations a step, CG 42-49 ms
# in 38 (often hitting its 100-iteration cap). For flexes of many dofs (full-dof grids of 582 to 14 541
# dofs) CG beat Newton 2-20x (MuJoCo 4.0's tuning guide; the design notes' measurements). The
# crossover between the two was not measured.
NEWTON_MAX_FLEX_DOFS = 500

# Time constant of the rigid equality constraints (loop-closing deck joints, flex pins), in
# timesteps: MuJoCo's refsafe floor (2 x timestep), the stiffest a step resolves. MuJoCo's default
# (20 ms) let the loop-closing right sternoclavicular joint of the F50 open by 40 mm under the belt.
RIGID_TIMESTEPS = 2.0


def fmt(values, digits: int = 9) -> str:
    """Numbers as MJCF text, fixed significant digits, no ``-0``; booleans as true/false."""
    if isinstance(values, (bool, np.bool_)):
        return "true" if values else "false"
    arr = np.atleast_1d(np.asarray(values, float))
    return " ".join(("%.*g" % (digits, 0.0 if abs(v) < 1e-15 else v)) for v in arr)


def _write_stl(surface: Surface, path: Path, origin: np.ndarray) -> None:
    mesh = trimesh.Trimesh(surface.vertices - origin, surface.faces, process=False)
    path.write_bytes(trimesh.exchange.stl.export_stl(mesh))


def build_mjcf(spec: OccupantSpec, mesh_dir: Path, meshdir_attr: str, *, timestep: float = 5e-4,
               invweight0: dict[str, float] | None = None,
               body_invweight0: dict[str, float] | None = None) -> ET.Element:
    """The MJCF element tree; meshes are written into ``mesh_dir`` as it goes.

    ``invweight0`` (per joint name, from a first compile) sets the limit solref of joints
    with an elastic stop so that the static stop stiffness is the deck's (see joint_laws);
    ``body_invweight0`` (translational, per body name) does the same for elastic connects.
    """
    invweight0 = invweight0 or {}
    body_invweight0 = body_invweight0 or {}
    root = ET.Element("mujoco", model=spec.name)
    ET.SubElement(root, "compiler", angle="radian", inertiafromgeom="false", meshdir=meshdir_attr, autolimits="true")
    # discrete: the only integrator implicit in position, so the stiff joint-law tendons of light
    # bones (cervical vertebrae) stay stable at any timestep; flex elasticity requires it too.
    # (MJX's JAX implementation lacks it: switch m.opt.integrator there.)
    if sum(f.dofs for f in spec.flexes) > NEWTON_MAX_FLEX_DOFS:
        ET.SubElement(root, "option", timestep=fmt(timestep), integrator="discrete", solver="CG", tolerance="1e-6")
    else:
        ET.SubElement(root, "option", timestep=fmt(timestep), integrator="discrete", solver="Newton")
    default = ET.SubElement(root, "default")
    occ = ET.SubElement(default, "default", attrib={"class": "occupant"})
    bone = ET.SubElement(occ, "default", attrib={"class": "bone"})
    ET.SubElement(bone, "geom", type="mesh", contype="0", conaffinity="0", group="1", rgba=BONE_RGBA, mass="0")
    coll = ET.SubElement(occ, "default", attrib={"class": "flesh"})
    ET.SubElement(coll, "geom", type="mesh", contype="1", conaffinity="0", group="3", rgba=FLESH_RGBA, mass="0",
                  condim="3", friction="0.5 0.005 0.0001", solref="0.004 1")
    lm = ET.SubElement(occ, "default", attrib={"class": "landmark"})
    ET.SubElement(lm, "site", size="0.005", group="4", rgba="0.1 0.4 0.9 1")
    asset = ET.SubElement(root, "asset")
    world = ET.SubElement(root, "worldbody")
    tendon = ET.SubElement(root, "tendon")
    equality = ET.SubElement(root, "equality")

    by_child = {j.child: j for j in spec.joints}
    children: dict[str | None, list[str]] = {}
    for j in spec.joints:
        children.setdefault(j.parent, []).append(j.child)
    landmarks: dict[str, list] = {}
    for lmk in spec.landmarks:
        landmarks.setdefault(lmk.body, []).append(lmk)
    origin_of: dict[str, np.ndarray] = {}
    element_of: dict[str, ET.Element] = {}
    flexes: dict[str, list[FlexSpec]] = {}
    for f in spec.flexes:
        if f.dof == "full":
            flexes.setdefault(f.body, []).append(f)
    rigid_solref = fmt([RIGID_TIMESTEPS * timestep, 1.0])

    def add_body(parent_el: ET.Element, name: str, parent_origin: np.ndarray) -> None:
        b = spec.bodies[name]
        j = by_child.get(name)
        origin = b.com.copy() if (j is None or j.kind == "free") else j.anchor
        origin_of[name] = origin
        el = ET.SubElement(parent_el, "body", name=name, pos=fmt(origin - parent_origin), childclass="occupant")
        element_of[name] = el
        I = b.inertia
        ET.SubElement(el, "inertial", pos=fmt(b.com - origin), mass=fmt(max(b.mass, 1e-6)),
                      fullinertia=fmt([I[0, 0], I[1, 1], I[2, 2], I[0, 1], I[0, 2], I[1, 2]]))
        if j is None or j.kind == "free":
            ET.SubElement(el, "freejoint", name="root" if name == spec.root else f"{name}_free")
        elif j.kind == "ball":
            ET.SubElement(el, "joint", name=j.name, type="ball")
        for dof in (j.dofs if j is not None else []):
            attrs = {"name": dof.name, "type": dof.kind, "axis": fmt(dof.axis)}
            if dof.law is not None:
                extra = joint_attributes(dof.law, invweight0=invweight0.get(dof.name))
                attrs.update({k: fmt(v) for k, v in extra.items() if not (k in ("damping", "frictionloss") and v == 0)})
                for t in tendons_for(dof.name, dof.law):
                    ten = ET.SubElement(tendon, "fixed", name=t["name"], stiffness=fmt(t["stiffness"]),
                                        springlength=fmt(t["springlength"]))
                    ET.SubElement(ten, "joint", joint=dof.name, coef=fmt(t.get("coef", 1.0)))
            ET.SubElement(el, "joint", attrs)
        if b.visual is not None:
            mesh_name = f"{name}_bone"
            _write_stl(b.visual, mesh_dir / f"{mesh_name}.stl", origin)
            ET.SubElement(asset, "mesh", name=mesh_name, file=f"{mesh_name}.stl")
            ET.SubElement(el, "geom", name=mesh_name, mesh=mesh_name, attrib={"class": "bone"})
        for k, piece in enumerate(b.collision):
            mesh_name = f"{name}_flesh{k}" if len(b.collision) > 1 else f"{name}_flesh"
            _write_stl(piece, mesh_dir / f"{mesh_name}.stl", origin)
            ET.SubElement(asset, "mesh", name=mesh_name, file=f"{mesh_name}.stl")
            ET.SubElement(el, "geom", name=mesh_name, mesh=mesh_name, attrib={"class": "flesh"})
        for f in flexes.get(name, []):
            _flexcomp(el, f, origin)
        for lmk in landmarks.get(name, []):
            ET.SubElement(el, "site", name=lmk.name, pos=fmt(lmk.position - origin), attrib={"class": "landmark"})
        for child in sorted(children.get(name, [])):
            add_body(el, child, origin)

    for top in [spec.root] + sorted(c for c in children.get(None, []) if c != spec.root):
        add_body(world, top, np.zeros(3))
    for f in spec.flexes:  # interpolated: on world sliders, pinned by connects (module docstring)
        if f.dof != "full":
            _flexcomp(world, f, np.zeros(3), pinned=False)
            for node in np.asarray(f.pinned).tolist():
                body = flex_node_body(f, node)
                ET.SubElement(equality, "connect", name=f"pin_{body}", body1=body, body2=f.body, anchor="0 0 0",
                              solref=rigid_solref)
    for c in spec.closures:
        anchor = c.anchor - origin_of[c.body1]
        if c.kind == "weld":
            ET.SubElement(equality, "weld", name=c.name, body1=c.body1, body2=c.body2, solref=rigid_solref)
        else:
            el = ET.SubElement(equality, "connect", name=c.name, body1=c.body1, body2=c.body2, anchor=fmt(anchor))
            if c.stiffness is None:
                el.set("solref", rigid_solref)
            elif c.body1 in body_invweight0:
                # static stiffness c.stiffness per direction: the diagonal MuJoCo uses for a connect row
                # is the sum of the two bodies' translational invweight0
                w = body_invweight0[c.body1] + body_invweight0[c.body2]
                el.set("solref", fmt(stop_solref(c.stiffness, w, impedance=_DEFAULT_IMPEDANCE)))
                el.set("solimp", fmt(_solimp(_DEFAULT_IMPEDANCE)))
            if c.ends is not None and c.axial_stiffness is not None:
                _axial_spring(tendon, element_of, origin_of, c)
    for el in (tendon, equality, asset):
        if len(el) == 0:
            root.remove(el)
    ET.indent(root, space="  ")
    return root


def _axial_spring(tendon: ET.Element, element_of: dict, origin_of: dict, c) -> None:
    """The part of an elastic bar's axial stiffness that its connect (as stiff across as along)
    does not give: a two-way spring on a spatial tendon between the bar's ends, at rest at their
    distance. Undamped, as the deck's linear-elastic cartilage: the connect's critical damping
    across the bar damps it along too (damping ratio sqrt(k_across / k_along), 0.08-0.33 for the
    embedded deck); a damped tendon beside a soft connect shifts the connect's static stiffness
    under the discrete integrator (measured: +25 % of k_across along the bar)."""
    k = float(c.axial_stiffness) - float(c.stiffness or 0.0)
    if not k > 0:
        return
    names = []
    for body, end, tag in ((c.body1, c.ends[0], "a"), (c.body2, c.ends[1], "b")):
        names.append(f"{c.name}_{tag}")
        ET.SubElement(element_of[body], "site", name=names[-1], pos=fmt(np.asarray(end) - origin_of[body]),
                      size="0.002", group="5")
    length = float(np.linalg.norm(np.asarray(c.ends[0]) - np.asarray(c.ends[1])))
    ten = ET.SubElement(tendon, "spatial", name=f"{c.name}_axial", stiffness=fmt(k), springlength=fmt(length),
                        width="0.001", group="5")
    for n in names:
        ET.SubElement(ten, "site", site=n)


def flex_node_body(f: FlexSpec, node: int) -> str:
    """Name of the body MuJoCo's flexcomp makes for interpolation node ``node`` of ``f``
    (``<name>_<i>_<j>_<k>``, z fastest: the order of :attr:`FlexSpec.pinned`)."""
    order = 1 if f.dof == "trilinear" else 2
    dims = np.asarray(f.cellcount) * order + 1
    return f.name + "".join(f"_{i}" for i in np.unravel_index(int(node), tuple(dims)))


def _flexcomp(parent: ET.Element, f: FlexSpec, origin: np.ndarray, pinned: bool = True) -> None:
    """A ``type="direct"`` flexcomp: points in the parent's (world-aligned) frame, tetrahedra,
    deck mass, elasticity, outer-surface contact and, with ``pinned``, the pins to the bone."""
    attrs = {"name": f.name, "type": "direct", "dim": "3", "dof": f.dof,
             "point": fmt((f.points - origin).ravel()), "element": " ".join(map(str, f.elements.ravel().tolist())),
             "mass": fmt(f.mass), "radius": fmt(f.radius), "rgba": FLEX_RGBA, "group": "2"}
    if f.cellcount is not None:
        attrs["cellcount"] = " ".join(map(str, np.asarray(f.cellcount).tolist()))
    fc = ET.SubElement(parent, "flexcomp", attrs)
    ET.SubElement(fc, "elasticity", young=fmt(f.young), poisson=fmt(f.poisson), damping=fmt(f.damping))
    ET.SubElement(fc, "contact", contype="1", conaffinity="0", condim="3", friction="0.5 0.005 0.0001",
                  solref="0.004 1", selfcollide="none", activelayers="2")
    ET.SubElement(fc, "edge", equality="false")
    if pinned:
        ET.SubElement(fc, "pin", id=" ".join(map(str, np.asarray(f.pinned).tolist())))


def xml_text(root: ET.Element) -> str:
    return ET.tostring(root, encoding="unicode") + "\n"
