"""Deck in, MJCF out: the conversion pipeline and its atomic output.

    deck --bodies--> rigid bodies (+ lumped soft tissue) --joints--> connections
         --tree--> OccupantSpec (SI) --mjcf--> <name>.xml + meshes/ + conversion report

The output directory is written in full or not at all: everything is staged in a temporary
sibling directory, compiled by MuJoCo, and only then moved into place.
"""

from __future__ import annotations

import os
import re
import shutil
import tempfile
import warnings
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from ..keyword import Deck, KeywordWarning, read_deck
from .bodies import ConversionError, Mesh, build_bodies
from .flex import DEFAULT_MIN_MASS, SOFT_TISSUE_MODES, FlexOptions, build_flexes
from .joints import apply_joint_stiffness, deck_joints, discrete_beam_joints
from . import model_card
from .library import deck_laws, library_mjcf, report_unconvertible_geometry
from .mjcf import build_mjcf, xml_text
from .joint_laws import DEFAULT_LAW_TOLERANCE, simplify_law
from .report import APPROXIMATED, IGNORED, MAPPED, Report
from .spec import Landmark, OccupantSpec
from .surfaces import convex_hull, shell_triangles, solid_boundary, surface
from .bridges import BRIDGE_MODELS, bridge_closures
from .tree import build_tree, factorisation_cost, pick_root
from .units import unit_system

# Keyword families that the MuJoCo model does not need, and why.
_IGNORED_FAMILIES = {
    "CONTROL_": "solver control card of LS-DYNA (MuJoCo options are set by the tasks)",
    "DATABASE_": "LS-DYNA output request",
    "CONTACT_": "LS-DYNA contact definition (occupant contact is the collision shapes; tied contacts are the tissue attachment)",
    "HOURGLASS": "hourglass control of under-integrated elements",
    "SECTION_": "section properties (used for element thickness)",
    "PART_": "part definition",
    "DEFINE_CURVE": "curve not referenced by a mapped joint law",
    "DEFINE_TABLE": "table not referenced by a mapped card",
    "DEFINE_COORDINATE": "coordinate system not referenced by a mapped joint",
    "DEFINE_TRANSFORMATION": "include transformation (the include is not followed)",
    "SET_": "set not referenced by a mapped card",
    "MAT_": "material of a deformable part (soft tissue lumped onto the bones)",
    "INITIAL_": "initial condition (tasks set initial states)",
    "BOUNDARY_": "boundary condition (tasks define loading)",
    "ELEMENT_SEATBELT": "LS-DYNA seat-belt element (tasks build their own belts)",
    "INCLUDE_TRANSFORM": "include with transformation (not followed)",
}


@dataclass
class ConversionResult:
    """``xml`` is the occupant model, or for a partial deck (no nodes) the joint-law library;
    ``missing`` says what a partial deck lacks for a full conversion."""

    xml: Path
    mesh_dir: Path | None
    report: Report
    spec: OccupantSpec | None
    missing: list[str]


def _safe(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_]+", "_", name).strip("_") or "landmark"


def occupant_spec(deck: Deck, *, name: str, units_name: str = "mm-ms-kg-kN", root: str | None = None,
                  report: Report | None = None, soft_tissue: str = "lumped",
                  flex: FlexOptions | None = None,
                  law_tolerance: float = DEFAULT_LAW_TOLERANCE,
                  bridges: str = "isotropic") -> tuple[OccupantSpec, Report]:
    """Map a read deck to an occupant spec in SI units (no files written).

    ``soft_tissue="lumped"`` puts deformable parts onto their bones (mass and contact hull);
    ``"flex"`` makes deformable solids flex pieces pinned to their bones (see :mod:`.flex`),
    with ``flex`` options (default :class:`FlexOptions`). Joint laws are simplified to within
    ``law_tolerance`` of their peak (:func:`.joint_laws.simplify_law`; 0 keeps every curve point).
    """
    if soft_tissue not in SOFT_TISSUE_MODES:
        raise ValueError(f"soft_tissue must be one of {', '.join(SOFT_TISSUE_MODES)}, not {soft_tissue!r}")
    report = report or Report()
    units = unit_system(units_name)
    if not len(deck.nodes):
        raise ConversionError(f"{deck.main}: the deck has no *NODE data (a partial deck cannot make bodies)")
    mesh = Mesh.from_deck(deck, units)
    use_flex = soft_tissue == "flex"
    bodies, owner, deformable, sets, part_body = build_bodies(deck, mesh, units, report,
                                                              lump_soft_tissue=not use_flex)
    flexes = build_flexes(deck, mesh, units, bodies, owner, deformable, report, flex or FlexOptions()) \
        if use_flex else []

    # surfaces: bone shells (or solid boundary) to see; hull of bone + attached tissue to collide
    # (with flex tissue the flex is the outer contact surface and the bone collides as itself)
    tissue_points: dict[int, list[np.ndarray]] = {i: [] for i in range(len(bodies))}
    if not use_flex:
        for es, body in deformable:
            for b in np.unique(body):
                tissue_points[int(b)].append(es.rows[body == b].ravel())
    else:  # the tissue slivers lumped onto a bone keep their surface in its hull
        for i, b in enumerate(bodies):
            tissue_points[i] += [np.asarray(r, int) for r in b.lumped_tissue_rows]
    for i, b in enumerate(bodies):
        tris = []
        element_rows = []
        for es in sets:
            mine = np.isin(es.pid, b.part_ids)
            if not mine.any():
                continue
            if es.kind == "shell":
                tris.append(shell_triangles(es.rows[mine]))
            elif es.kind == "solid":
                tris.append(solid_boundary(es.rows[mine]))
            element_rows.append(es.rows[mine].ravel())
        tris = [t for t in tris if len(t)]
        b.visual = surface(mesh.xyz, np.concatenate(tris)) if tris else None
        bone_rows = np.nonzero(owner == i)[0]
        if use_flex and element_rows:
            # the bone's own elements only: its extra nodes include tissue attachment nodes
            bone_rows = np.unique(np.concatenate(element_rows))
        rows = np.unique(np.concatenate([bone_rows] + tissue_points[i])) if tissue_points[i] else bone_rows
        hull = convex_hull(mesh.xyz[rows])
        if hull is not None:
            b.collision = [hull]

    conns = deck_joints(deck, mesh, owner, units, report) + discrete_beam_joints(deck, mesh, owner, units, report)
    apply_joint_stiffness(deck, mesh, conns, part_body, units, report)
    root_index = pick_root(bodies, root, conns)
    nonzeros, cost = factorisation_cost(len(bodies), conns, root_index)
    why = "as asked" if root else "the pelvis, or a body whose tree factorises at least 2x cheaper"
    report.notes.append(f"kinematic tree rooted at {bodies[root_index].name} ({why}): {nonzeros} mass-matrix "
                        f"nonzeros, factorisation cost {cost} (sum of squared dof depths)")
    joints, closures, parent, order = build_tree(bodies, conns, root_index, report)
    simplify_joint_laws(joints, law_tolerance, report)
    # stiff parts between bones (costal cartilage) become elastic bars, in either soft-tissue mode
    # (with flex tissue: those not made flex pieces; the flesh is far softer than the threshold)
    tree_pairs = {frozenset((i, int(p))) for i, p in enumerate(parent) if p >= 0}
    closures += bridge_closures(deck, units, mesh.xyz, owner, deformable, [b.name for b in bodies],
                                tree_pairs, report, exclude_parts=frozenset(p for f in flexes for p in f.part_ids),
                                model=bridges)

    # landmarks: small titled node sets that no constraint uses (those tie nodes to bones)
    constraint_sets = {r.nsid for r in deck.extra_nodes if r.kind.endswith("_SET")}
    constraint_sets |= {r.nsid for r in deck.nodal_rigid_bodies}
    landmarks = []
    for sid, rec in deck.sets.get("NODE", {}).items():
        if not rec.title or len(rec.ids) == 0 or len(rec.ids) > 8 or sid in constraint_sets:
            continue
        rows = mesh.rows_or_missing(rec.ids)
        rows = rows[rows >= 0]
        if not len(rows):
            continue
        owned = owner[rows][owner[rows] >= 0]
        if len(owned):
            body = int(np.bincount(owned).argmax())
        else:
            d = [np.min(np.linalg.norm(mesh.xyz[owner == k] - mesh.xyz[rows].mean(axis=0), axis=1))
                 for k in range(len(bodies))]
            body = int(np.argmin(d))
        landmarks.append(Landmark(_safe(rec.title), bodies[body].name, mesh.xyz[rows].mean(axis=0),
                                  f"{rec.file}:{rec.line}"))
        report.add(rec.keyword, f"{rec.file}:{rec.line}", MAPPED, f"landmark site {_safe(rec.title)} on {bodies[body].name}")
    names = [lm.name for lm in landmarks]
    dup = {n for n in names if names.count(n) > 1}
    for lm in landmarks:
        if lm.name in dup:
            lm.name = f"{lm.name}_{lm.source.rsplit(':', 1)[-1]}"

    spec = OccupantSpec(
        name=name, bodies={b.name: b for b in bodies}, joints=joints, closures=closures, landmarks=landmarks,
        root=bodies[root_index].name, deck_mass=float(sum(es.moments.mass.sum() for es in sets)),
        unit_system=units.name, flexes=flexes,
    )
    _report_remaining(deck, report)
    model_mass = sum(b.mass for b in bodies) + sum(f.moving_mass for f in flexes)
    report.figures.update({
        "unit_system": units.name, "deck_mass_kg": round(spec.deck_mass, 6), "model_mass_kg": round(model_mass, 6),
        "bodies": len(bodies), "joints": len(joints), "loop_closures": len(closures),
        "degrees_of_freedom": 6 * sum(j.kind == "free" for j in joints) + 3 * sum(j.kind == "ball" for j in joints)
        + sum(len(j.dofs) for j in joints) + 6,
        "landmarks": len(landmarks), "root_body": spec.root,
        "lumped_soft_tissue_kg": round(sum(b.lumped_mass for b in bodies), 6),
        "soft_tissue": soft_tissue,
    })
    if use_flex:
        report.figures.update({
            "flex_pieces": len(flexes), "flex_dof": (flex or FlexOptions()).dof,
            "flex_mass_kg": round(sum(f.moving_mass for f in flexes), 6), "flex_dofs": sum(f.dofs for f in flexes),
            "flex_vertices": sum(len(f.points) for f in flexes),
        })
        report.figures["degrees_of_freedom"] += sum(f.dofs for f in flexes)
    return spec, report


def _simplified(law, tolerance: float, where: str, dof_name: str, report: Report):
    """``law`` simplified within ``tolerance`` of its peak, with a report line when it changed."""
    out, deviation = simplify_law(law, tolerance)
    if out is not law:
        report.add("DEFINE_CURVE", where, APPROXIMATED,
                   f"{dof_name}: law simplified from {law.q.size} to {out.q.size} points "
                   f"(largest deviation {deviation:.3g}, within {tolerance:g} of its peak)")
    return out


def _law_point_figures(report: Report, tolerance: float, before: int, after: int) -> None:
    report.figures.update({"law_tolerance": tolerance, "law_points_deck": before, "law_points_model": after})


def simplify_joint_laws(joints, tolerance: float, report: Report) -> None:
    """Replace every joint law by its simplification within ``tolerance`` (of its peak), one
    report line per simplified law; the report's figures count the curve points before and after."""
    before = after = 0
    for j in joints:
        for dof in j.dofs:
            if dof.law is None:
                continue
            before += dof.law.q.size
            dof.law = _simplified(dof.law, tolerance, j.source or j.name, dof.name, report)
            after += dof.law.q.size
    _law_point_figures(report, tolerance, before, after)


def simplify_library_laws(laws, tolerance: float, report: Report) -> list:
    """The same for a joint-law library's (card, dof, kind, law) rows (a partial deck)."""
    out, before, after = [], 0, 0
    for card_name, dof, kind, law in laws:
        before += law.q.size
        law = _simplified(law, tolerance, card_name, dof, report)
        after += law.q.size
        out.append((card_name, dof, kind, law))
    _law_point_figures(report, tolerance, before, after)
    return out


def _report_remaining(deck: Deck, report: Report) -> None:
    """Give every keyword block a line in the report (those not yet accounted for)."""
    seen = {e.location for e in report.entries}
    for block, status in zip(deck.blocks, deck.block_status):
        where = f"{block.file}:{block.line}"
        if where in seen or status == "structural":
            continue
        kw = block.keyword
        if kw == "NODE":
            report.add(kw, where, MAPPED, "node coordinates (bodies, joint frames, meshes)")
        elif kw.startswith("ELEMENT_SHELL") or kw.startswith("ELEMENT_SOLID") or kw == "ELEMENT_MASS":
            report.add(kw, where, MAPPED, "elements: body mass properties, visual and collision surfaces")
        elif kw.startswith("ELEMENT_BEAM") or kw.startswith("ELEMENT_DISCRETE"):
            report.add(kw, where, IGNORED, "beam/discrete elements that are not 6-DOF joints between bodies")
        elif kw.startswith("MAT_RIGID") or kw.startswith("MAT_020"):
            report.add(kw, where, MAPPED, "rigid material: density of the bone's elements")
        else:
            reason = next((r for prefix, r in _IGNORED_FAMILIES.items() if kw.startswith(prefix)), None)
            report.add(kw, where, IGNORED, reason or "keyword not used by the converter")


def _compile(xml_path: Path) -> mujoco.MjModel:
    try:
        return mujoco.MjModel.from_xml_path(str(xml_path))
    except Exception as exc:  # MuJoCo raises ValueError with its compiler message
        raise ConversionError(f"MuJoCo could not compile the converted model: {exc}") from None


def _replace_dir(staged: Path, target: Path) -> None:
    """Move ``staged`` to ``target``, replacing it; the old copy is removed only afterwards."""
    backup = None
    if target.exists():
        backup = target.with_name(f".{target.name}.old-{os.getpid()}")
        os.replace(target, backup)
    os.replace(staged, target)
    if backup is not None:
        shutil.rmtree(backup, ignore_errors=True)


def convert(deck_path: str | os.PathLike, outdir: str | os.PathLike, *, name: str | None = None,
            units: str = "mm-ms-kg-kN", mesh_dir: str | os.PathLike | None = None, root: str | None = None,
            missing_includes: str = "error", soft_tissue: str = "lumped", flex_dof: str = "trilinear",
            flex_cells: int | tuple[int, int, int] | None = None,
            flex_min_mass: float = DEFAULT_MIN_MASS,
            law_tolerance: float = DEFAULT_LAW_TOLERANCE, bridges: str = "isotropic") -> ConversionResult:
    """Convert an LS-DYNA deck to ``outdir/<name>.xml``, meshes (``outdir/meshes`` or ``mesh_dir``)
    and ``outdir/conversion_report.{json,txt}``. Nothing is left behind on failure.

    ``soft_tissue``: ``"lumped"`` (default: tissue mass on the bones, rigid) or ``"flex"``
    (deformable solids as MuJoCo flex pinned to their bones; the model then needs the discrete
    integrator, which it sets). ``flex_dof`` is the DOF budget of each flex piece: ``"trilinear"``
    or ``"quadratic"`` interpolation on a grid of ``flex_cells`` cells (an int: cells along the
    longest side, or three ints; default 2 for trilinear, 1 for quadratic), cost independent of
    the mesh size; or ``"full"`` (3 dofs per
    vertex, only for small meshes). Flex pieces lighter than ``flex_min_mass`` (kg) are lumped
    onto their bone: slivers of a few tetrahedra only ill-condition the solve. ``law_tolerance``:
    joint-law curves are simplified to within this fraction of their peak (default 1 %; 0 keeps
    every point: each curve point is one tendon spring, and the step time grows with their number).
    ``bridges``: how stiff elastic parts between bones (costal cartilage) are represented,
    ``"isotropic"`` (default) or ``"bending"`` (:mod:`.bridges`).
    """
    if bridges not in BRIDGE_MODELS:
        raise ValueError(f"bridges must be one of {', '.join(BRIDGE_MODELS)}, not {bridges!r}")
    if soft_tissue not in SOFT_TISSUE_MODES:  # fail before reading a large deck
        raise ValueError(f"soft_tissue must be one of {', '.join(SOFT_TISSUE_MODES)}, not {soft_tissue!r}")
    flex = FlexOptions(dof=flex_dof, cells=flex_cells, min_mass=flex_min_mass) if soft_tissue == "flex" else None
    deck_path = Path(deck_path)
    outdir = Path(outdir).resolve()
    mesh_target = Path(mesh_dir).resolve() if mesh_dir is not None else outdir / "meshes"
    name = name or _safe(deck_path.stem)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", KeywordWarning)
        deck = read_deck(deck_path, missing_includes=missing_includes)
    notes = [str(w.message) for w in caught if issubclass(w.category, KeywordWarning)][:50]
    if not (np.isfinite(law_tolerance) and law_tolerance >= 0):
        raise ValueError(f"law_tolerance must be a finite fraction >= 0, got {law_tolerance}")
    if not (len(deck.nodes) and (len(deck.shells) or len(deck.solids))):
        return _convert_partial(deck, outdir, name, unit_system(units), notes, law_tolerance)
    spec, report = occupant_spec(deck, name=name, units_name=units, root=root, soft_tissue=soft_tissue, flex=flex,
                                 law_tolerance=law_tolerance, bridges=bridges)
    report.notes += notes

    outdir.parent.mkdir(parents=True, exist_ok=True)
    mesh_target.parent.mkdir(parents=True, exist_ok=True)
    stage = Path(tempfile.mkdtemp(prefix=f".{outdir.name}.tmp-", dir=outdir.parent))
    mesh_stage = stage / "meshes" if mesh_dir is None else Path(tempfile.mkdtemp(prefix=f".{mesh_target.name}.tmp-",
                                                                                  dir=mesh_target.parent))
    try:
        mesh_stage.mkdir(exist_ok=True)
        meshdir_attr = "meshes" if mesh_dir is None else os.path.relpath(mesh_target, outdir)
        # the staged XML must find the staged meshes: compile from a copy pointing at them
        root_el = build_mjcf(spec, mesh_stage, meshdir_attr)
        xml_path = stage / f"{name}.xml"
        xml_path.write_text(xml_text(root_el))
        check = stage / f".{name}.check.xml"
        check.write_text(xml_text(root_el).replace(f'meshdir="{meshdir_attr}"', f'meshdir="{mesh_stage}"', 1))
        model = _compile(check)
        stops = {d.name for j in spec.joints for d in j.dofs if d.law is not None and d.law.stop_stiffness and d.law.range}
        elastic = {b for c in spec.closures if c.stiffness is not None for b in (c.body1, c.body2)}
        if stops or elastic:  # second pass: elastic stops and connects need invweight0 from the compiled model
            inv = {n: float(model.dof_invweight0[model.jnt_dofadr[model.joint(n).id]]) for n in stops}
            body_inv = {b: float(model.body_invweight0[model.body(b).id, 0]) for b in elastic}
            root_el = build_mjcf(spec, mesh_stage, meshdir_attr, invweight0=inv, body_invweight0=body_inv)
            xml_path.write_text(xml_text(root_el))
            check.write_text(xml_text(root_el).replace(f'meshdir="{meshdir_attr}"', f'meshdir="{mesh_stage}"', 1))
            model = _compile(check)
        check.unlink()
        report.figures.update({"mujoco_nbody": model.nbody, "mujoco_nq": model.nq, "mujoco_nv": model.nv,
                               "mujoco_ntendon": model.ntendon, "mujoco_mass_kg": round(float(model.body_mass.sum()), 6)})
        report.relative_to(deck_path.resolve().parent)
        (stage / "conversion_report.json").write_text(report.to_json())
        (stage / "conversion_report.txt").write_text(report.to_text())
        data = mujoco.MjData(model)
        mujoco.mj_forward(model, data)
        floor_z = float(data.xipos[1:, 2].min() - 0.1)  # below the lowest body centre
        (stage / "scene.xml").write_text(model_card.scene_xml(name, round(floor_z, 2)))
        # written relative to the folder that holds the deck folder and the outputs (location-free)
        deck_rel = f"{deck_path.resolve().parent.name}/{deck_path.name}"
        command = f"hbm-mujoco convert {deck_rel} -o {outdir.name}" + (
            f" --mesh-dir {mesh_target.name}" if mesh_dir is not None else "") + f" --name {name}"
        if flex is not None:  # the options that shaped the flex pieces (the defaults of the CLI otherwise)
            command += f" --soft-tissue flex --flex-dof {flex.dof} --flex-min-mass {flex.min_mass:g}" + (
                f" --flex-cells {flex.cells if isinstance(flex.cells, int) else ','.join(map(str, flex.cells))}"
                if flex.cells is not None else "")
        if law_tolerance != DEFAULT_LAW_TOLERANCE:
            command += f" --law-tolerance {law_tolerance:g}"
        if bridges != "isotropic":
            command += f" --bridges {bridges}"
        (stage / "README.md").write_text(model_card.readme(name, deck_path.name, report, command))
        if mesh_dir is not None:
            _replace_dir(mesh_stage, mesh_target)
        _replace_dir(stage, outdir)
    except BaseException:
        shutil.rmtree(stage, ignore_errors=True)
        if mesh_dir is not None:
            shutil.rmtree(mesh_stage, ignore_errors=True)
        raise
    return ConversionResult(outdir / f"{name}.xml", mesh_target, report, spec, [])


def _convert_partial(deck: Deck, outdir: Path, name: str, units, notes: list[str],
                     law_tolerance: float = DEFAULT_LAW_TOLERANCE) -> ConversionResult:
    """A deck without geometry (no nodes or no elements): its joint laws as a library model
    (simplified as in a full conversion), and what is missing."""
    report = Report(notes=list(notes))
    laws = deck_laws(deck, units, report)
    if not laws:
        raise ConversionError(f"{deck.main}: the deck has no *NODE data and no joint laws: nothing to convert")
    laws = simplify_library_laws(laws, law_tolerance, report)
    missing = report_unconvertible_geometry(deck, report)
    _report_remaining(deck, report)
    report.figures.update({"unit_system": units.name, "partial_deck": True, "joint_laws": len(laws),
                           "cards_with_laws": len({c for c, *_ in laws}), "missing": missing})
    outdir.parent.mkdir(parents=True, exist_ok=True)
    stage = Path(tempfile.mkdtemp(prefix=f".{outdir.name}.tmp-", dir=outdir.parent))
    try:
        xml_path = stage / f"{name}_joint_laws.xml"
        xml_path.write_text(xml_text(library_mjcf(name, laws)))
        model = _compile(xml_path)
        report.figures.update({"mujoco_nv": model.nv, "mujoco_ntendon": model.ntendon})
        report.relative_to(deck.main.resolve().parent)
        (stage / "conversion_report.json").write_text(report.to_json())
        (stage / "conversion_report.txt").write_text(report.to_text())
        _replace_dir(stage, outdir)
    except BaseException:
        shutil.rmtree(stage, ignore_errors=True)
        raise
    return ConversionResult(outdir / f"{name}_joint_laws.xml", None, report, None, missing)
