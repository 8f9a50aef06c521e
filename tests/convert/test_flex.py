"""Soft tissue as MuJoCo flex (``convert(..., soft_tissue="flex")``) on the synthetic deck.

Expected values come from the deck's cards (Ogden constants, densities, box sizes), not
from the converter: the flex must carry the deck's tissue mass, the Ogden small-strain
moduli (nu capped), be pinned where the deck ties the tissue to the bone, and settle.
"""

from __future__ import annotations

import json

import mujoco
import numpy as np
import pytest

from hbm_mujoco.cli import main
from hbm_mujoco.convert import convert
from hbm_mujoco.convert.flex import POISSON_CAP, FlexOptions, interpolation_weights, pinned_nodes
from hbm_mujoco.convert.mjcf import NEWTON_MAX_FLEX_DOFS

from .decks import FLESH_RHO, synthetic_deck

GPA = 1e9  # Pa per deck stress unit (mm-ms-kg-kN)
# the thigh's *MAT_OGDEN_RUBBER card in decks.py: mu_i in GPa, alpha_i
OGDEN_MU, OGDEN_ALPHA = (0.000318, -0.000401), (1.492, -3.316)
SHEAR = 0.5 * sum(m * a for m, a in zip(OGDEN_MU, OGDEN_ALPHA)) * GPA  # 0.902 MPa
YOUNG = 2 * SHEAR * (1 + POISSON_CAP)

# a knee-pad block of two hexahedra sharing a face: one tied to the femur, one to the tibia
KNEE_PAD = """*NODE
{nodes}
*ELEMENT_SOLID
 8600001 8005002
{hex_a}
 8600002 8005002
{hex_b}
*PART
RLX_F_KneePad
   8005002   4001001   8005002
*MAT_ELASTIC
   8005002 2.000e-06     0.001      0.49
*SET_NODE_LIST
        11
{tied_a}
*CONSTRAINED_EXTRA_NODES_SET
   8002001        11
*SET_NODE_LIST
        12
{tied_b}
*CONSTRAINED_EXTRA_NODES_SET
   8002002        12
*END
"""


def knee_pad_deck() -> str:
    """The synthetic deck plus a tissue region tied to two bones (femur and tibia)."""
    text, _ = synthetic_deck()
    xs, ys, zs = (340.0, 400.0, 440.0), (60.0, 90.0), (20.0, 50.0)
    nid = {}
    lines = []
    for i, x in enumerate(xs):
        for j, y in enumerate(ys):
            for k, z in enumerate(zs):
                nid[i, j, k] = 8700001 + len(nid)
                lines.append(f"{nid[i, j, k]:8d}{x:16.6f}{y:16.6f}{z:16.6f}")

    def hexa(i):
        c = [nid[i, 0, 0], nid[i + 1, 0, 0], nid[i + 1, 1, 0], nid[i, 1, 0],
             nid[i, 0, 1], nid[i + 1, 0, 1], nid[i + 1, 1, 1], nid[i, 1, 1]]
        return "".join(f"{n:8d}" for n in c)

    face = lambda i: "".join(f"{nid[i, j, k]:10d}" for j in range(2) for k in range(2))  # noqa: E731
    pad = KNEE_PAD.format(nodes="\n".join(lines), hex_a=hexa(0), hex_b=hexa(1), tied_a=face(0), tied_b=face(2))
    return text.replace("*END\n", pad)


@pytest.fixture(scope="module")
def flexed(tmp_path_factory):
    text, expected = synthetic_deck()
    d = tmp_path_factory.mktemp("flex")
    (d / "deck.k").write_text(text)
    out = {}
    for dof in ("trilinear", "full"):
        result = convert(d / "deck.k", d / dof, name="synthetic", soft_tissue="flex", flex_dof=dof)
        out[dof] = (result, mujoco.MjModel.from_xml_path(str(result.xml)))
    return out, expected, d


@pytest.mark.parametrize("dof", ["trilinear", "full"])
def test_flex_model_compiles_with_the_deck_mass(flexed, dof):
    out, e, _ = flexed
    result, model = out[dof]
    assert model.nflex == 1 and model.opt.integrator == mujoco.mjtIntegrator.mjINT_DISCRETE
    # Newton for a few flex dofs, CG for many (mjcf.NEWTON_MAX_FLEX_DOFS)
    many = result.report.figures["flex_dofs"] > NEWTON_MAX_FLEX_DOFS
    assert model.opt.solver == (mujoco.mjtSolver.mjSOL_CG if many else mujoco.mjtSolver.mjSOL_NEWTON)
    deck_mass = result.spec.deck_mass
    assert model.body_mass.sum() == pytest.approx(deck_mass, rel=5e-3)
    # and the flex carries the tissue (in full dofs all but the pinned points' share)
    thigh = np.prod(e.thigh.size * 1e-3) * FLESH_RHO * 1e9
    flex_bodies = np.unique(np.concatenate([model.flex_vertbodyid, model.flex_nodebodyid]))
    flex_bodies = [b for b in flex_bodies if b >= 0 and model.body(b).name.startswith("RLX_Femur_")]
    moving = model.body_mass[flex_bodies].sum()
    pinned_share = 0.5 if dof == "full" else 0.0  # 4 of 8 points pinned
    assert moving == pytest.approx(thigh * (1 - pinned_share), rel=1e-9)
    # the femur no longer carries the lumped tissue hull: its collision shape is the bone box
    coll = model.geom("RLX_Femur_flesh")
    half = model.geom_rbound[coll.id]
    assert half == pytest.approx(0.5 * np.linalg.norm(e.femur.size * 1e-3), rel=1e-6)


def _reference_stiffness(result, model, young, poisson):
    """flex_stiffness of a flexcomp with the converted piece's geometry and pins, and given E, nu."""
    f = result.spec.flexes[0]
    cc = f' cellcount="{" ".join(map(str, f.cellcount))}"' if f.cellcount is not None else ""
    xml = f"""<mujoco><option integrator="discrete"/><worldbody><body name="b"><joint type="hinge"/>
      <geom type="sphere" size="0.01" mass="1"/>
      <flexcomp name="ref" type="direct" dim="3" dof="{f.dof}"{cc} mass="{f.mass}" radius="{f.radius}"
        point="{' '.join(map(repr, f.points.ravel().tolist()))}" element="{' '.join(map(str, f.elements.ravel()))}">
        <elasticity young="{young!r}" poisson="{poisson!r}" damping="0.01"/><edge equality="false"/>
        <pin id="{' '.join(map(str, f.pinned))}"/></flexcomp></body></worldbody></mujoco>"""
    return mujoco.MjModel.from_xml_string(xml).flex_stiffness


@pytest.mark.parametrize("dof", ["trilinear", "full"])
def test_flex_elasticity_is_the_ogden_small_strain_modulus(flexed, dof):
    out, _, _ = flexed
    result, model = out[dof]
    f = result.spec.flexes[0]
    assert f.young == pytest.approx(YOUNG, rel=1e-12) and f.poisson == POISSON_CAP and f.poisson_deck == 0.4999
    got = model.flex_stiffness
    np.testing.assert_allclose(got, _reference_stiffness(result, model, YOUNG, POISSON_CAP), rtol=1e-7, atol=1e-6)
    # the comparison discriminates: E enters linearly, and the uncapped nu would differ
    np.testing.assert_allclose(_reference_stiffness(result, model, 2 * YOUNG, POISSON_CAP), 2 * got, rtol=1e-7, atol=1e-6)
    assert not np.allclose(_reference_stiffness(result, model, 2 * SHEAR * 1.4999, 0.4999), got, rtol=1e-3)
    assert model.flex_damping[0] == pytest.approx(0.01)


def test_pinned_vertices_move_with_the_femur(flexed):
    """Full dofs: deform the flex, swing the hip: the tied vertices follow the femur exactly (they
    are pinned to it), the others do not."""
    out, e, _ = flexed
    result, model = out["full"]
    data = mujoco.MjData(model)
    rng = np.random.default_rng(0)
    slides = [j for j in range(model.njnt) if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_SLIDE]
    data.qpos[model.jnt_qposadr[slides]] = rng.uniform(-0.01, 0.01, len(slides))
    for axis, angle in zip("xyz", (0.3, 0.6, -0.4)):
        data.qpos[model.jnt_qposadr[model.joint(f"hip_right_101_{axis}").id]] = angle
    mujoco.mj_forward(model, data)
    femur = model.body("RLX_Femur").id
    f = result.spec.flexes[0]
    tied = np.asarray(f.tied)
    assert np.allclose(f.points[tied, 2], e.thigh.lo[2] * 1e-3)  # the deck ties the thigh's bottom face
    rest = f.points  # world, deck posture; the femur frame is world-aligned at the hip
    R = data.xmat[femur].reshape(3, 3)
    rigid = data.xpos[femur] + (rest - e.hip * 1e-3) @ R.T
    xv = data.flexvert_xpos[model.flex_vertadr[0]: model.flex_vertadr[0] + model.flex_vertnum[0]]
    np.testing.assert_allclose(xv[tied], rigid[tied], atol=1e-12)
    free = np.setdiff1d(np.arange(len(rest)), tied)
    assert np.linalg.norm(xv[free] - rigid[free], axis=1).min() > 1e-4


def test_interpolated_flex_nodes_slide_on_world_axes_and_are_pinned_by_connects(flexed):
    """Trilinear: every grid node a body on world x/y/z slides; each pinned node held to the femur
    by a rigid connect (2 x timestep), at its node with no violation in the deck posture; swung
    about the hip for 0.1 s, the tied vertices stay on the femur (within 0.1 mm)."""
    out, e, _ = flexed
    result, model = out["trilinear"]
    f = result.spec.flexes[0]
    fid = 0
    nodes = model.flex_nodebodyid[model.flex_nodeadr[fid]: model.flex_nodeadr[fid] + model.flex_nodenum[fid]]
    assert len(nodes) == 12 and f.dofs == 36
    for b in nodes:
        j = model.body_jntadr[b]
        assert model.body_parentid[b] == 0 and model.body_jntnum[b] == 3
        np.testing.assert_allclose(model.jnt_axis[j:j + 3], np.eye(3))
    femur = model.body("RLX_Femur").id
    pins = [k for k in range(model.neq) if model.equality(k).name.startswith("pin_")]
    assert len(pins) == len(f.pinned) >= 3
    assert all(model.eq_obj2id[k] == femur and model.eq_obj1id[k] in nodes for k in pins)
    np.testing.assert_allclose(model.eq_solref[pins], [[2 * model.opt.timestep, 1.0]] * len(pins))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    rows = [i for i in range(data.nefc) if data.efc_type[i] == mujoco.mjtConstraint.mjCNSTR_EQUALITY]
    assert np.abs(data.efc_pos[rows]).max() < 1e-12
    model.opt.gravity[:] = 0
    data.qvel[model.jnt_dofadr[model.joint("hip_right_101_y").id]] = 3.0  # rad/s
    for _ in range(int(0.1 / model.opt.timestep)):
        mujoco.mj_step(model, data)
    R = data.xmat[femur].reshape(3, 3)
    rigid = data.xpos[femur] + (f.points - e.hip * 1e-3) @ R.T
    xv = data.flexvert_xpos[model.flex_vertadr[0]: model.flex_vertadr[0] + model.flex_vertnum[0]]
    tied = np.asarray(f.tied)
    assert np.linalg.norm(R - np.eye(3)) > 0.1  # the femur did swing
    assert np.linalg.norm(xv[tied] - rigid[tied], axis=1).max() < 1e-4
    free = np.setdiff1d(np.arange(len(f.points)), tied)
    assert np.linalg.norm(xv[free] - rigid[free], axis=1).max() < 1e-3  # a 2.7 MPa block barely deforms


def test_flex_model_settles_on_a_floor(flexed):
    """The same drop as the lumped settling test: 1 s on a floor plane, no NaN, no MuJoCo
    warning, the thigh flex ends up resting on the floor. The leg lands on the pelvis and tibia
    and then turns about the hip (the deck's 1 N m of resistance) until the thigh lies on its tied
    face, whose pinned nodes (light bodies held to the femur by connects) carry the leg: MuJoCo's
    contact softness scales with the mass of the body it acts on, so it rests 10-12 mm deep there
    (5 mm with the nodes pinned inside the femur, the layout mjcf's docstring says is wrong).
    Bound: within 15 mm at rest, none deeper than 20 mm over the last 0.1 s."""
    out, _, _ = flexed
    result, _ = out["trilinear"]
    scene = result.xml.parent / "scene.xml"
    scene.write_text(f"""<mujoco><include file="{result.xml.name}"/>
      <worldbody><geom name="seat" type="plane" size="2 2 0.1" pos="0 0 -0.42" conaffinity="1" contype="0"/></worldbody>
    </mujoco>""")
    model = mujoco.MjModel.from_xml_path(str(scene))
    data = mujoco.MjData(model)
    steps = int(1.0 / model.opt.timestep)
    depths = []
    for i in range(steps):
        mujoco.mj_step(model, data)
        if i > steps * 9 // 10 and data.ncon:  # the last 0.1 s
            on_flex = (data.contact.flex[: data.ncon].max(axis=1) >= 0)
            depths.extend(data.contact.dist[: data.ncon][on_flex].tolist())
    assert np.isfinite(data.qpos).all() and not any(w.number for w in data.warning)
    assert np.isfinite(data.flexvert_xpos).all()
    final = data.contact.dist[: data.ncon][data.contact.flex[: data.ncon].max(axis=1) >= 0]
    assert len(final)  # the flesh, not the bone, is on the floor
    assert -0.015 < final.min() and final.max() < 0.001
    assert min(depths) > -0.02


def test_tissue_tied_to_two_bones_is_split_per_bone(tmp_path):
    """A knee pad tied to femur and tibia: one flexcomp per bone, each pinned to its bone,
    together the pad's mass; its *MAT_ELASTIC gives E and the capped PR."""
    (tmp_path / "deck.k").write_text(knee_pad_deck())
    result = convert(tmp_path / "deck.k", tmp_path / "out", name="pad", soft_tissue="flex")
    model = mujoco.MjModel.from_xml_path(str(result.xml))
    pads = [f for f in result.spec.flexes if "KneePad" in f.name]
    assert sorted(f.body for f in pads) == ["RLX_Femur", "RLX_Tibia"]
    pad_mass = (60 + 40) * 30 * 30 * 1e-9 * 2000.0  # 60 and 40 mm long, 30 x 30 mm, 2000 kg/m^3
    assert sum(f.mass for f in pads) == pytest.approx(pad_mass, rel=1e-9)
    assert model.body_mass.sum() == pytest.approx(result.spec.deck_mass, rel=5e-3)
    shear = 0.001 * GPA / (2 * 1.49)
    for f in pads:
        assert f.poisson == POISSON_CAP and f.young == pytest.approx(2 * shear * (1 + POISSON_CAP), rel=1e-12)
        # each piece's pinned nodes are held to its own bone
        fid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_FLEX, f.name)
        nodes = model.flex_nodebodyid[model.flex_nodeadr[fid]: model.flex_nodeadr[fid] + model.flex_nodenum[fid]]
        pins = [k for k in range(model.neq) if model.eq_obj1id[k] in nodes and model.equality(k).name.startswith("pin_")]
        assert len(pins) == len(f.pinned) >= 3 and all(model.eq_obj2id[k] == model.body(f.body).id for k in pins)
    # bend the knee (0.5 rad in 0.1 s, gravity off): the tibia piece's tied vertices follow the
    # tibia, the femur piece's stay with the femur (the connects hold them within 0.1 mm)
    model.opt.gravity[:] = 0
    data = mujoco.MjData(model)
    knee = model.jnt_dofadr[model.joint("knee_right_102").id]
    for _ in range(int(0.1 / model.opt.timestep)):
        data.qvel[knee] = 5.0
        mujoco.mj_step(model, data)
    assert data.qpos[model.jnt_qposadr[model.joint("knee_right_102").id]] > 0.3
    for f in pads:
        fid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_FLEX, f.name)
        xv = data.flexvert_xpos[model.flex_vertadr[fid]: model.flex_vertadr[fid] + model.flex_vertnum[fid]]
        b = model.body(f.body).id
        R = data.xmat[b].reshape(3, 3)
        anchor = np.array([0.415, 0.075, 0.0]) if f.body == "RLX_Tibia" else np.array([0.0, 0.075, 0.0])
        rigid = data.xpos[b] + (f.points - anchor) @ R.T
        np.testing.assert_allclose(xv[f.tied], rigid[f.tied], atol=1e-4)
    # the report names each piece and the approximation of nu
    report = json.loads((tmp_path / "out" / "conversion_report.json").read_text())
    mat = [e for e in report["entries"] if e["keyword"] == "MAT_ELASTIC"]
    assert mat and mat[0]["status"] == "approximated" and "capped" in mat[0]["detail"]
    part = [e for e in report["entries"] if e["keyword"] == "PART" and "KneePad" in e["detail"]]
    assert part and "RLX_Femur" in part[0]["detail"] and "RLX_Tibia" in part[0]["detail"]
    assert part[0]["status"] == "approximated" and "split per bone" in part[0]["detail"]
    # a piece under the minimum flex mass (the 72 g tibia piece) is lumped onto its bone instead
    light = convert(tmp_path / "deck.k", tmp_path / "light", soft_tissue="flex", flex_min_mass=0.08)
    assert [f.body for f in light.spec.flexes if "KneePad" in f.name] == ["RLX_Femur"]
    assert light.spec.bodies["RLX_Tibia"].lumped_mass == pytest.approx(40 * 30 * 30 * 1e-9 * 2000.0, rel=1e-9)
    assert light.report.figures["model_mass_kg"] == pytest.approx(light.spec.deck_mass, rel=1e-9)


def test_report_lists_flex_pieces_and_lumped_default_is_unchanged(flexed, tmp_path):
    out, _, d = flexed
    result, model = out["trilinear"]
    report = json.loads((d / "trilinear" / "conversion_report.json").read_text())
    part = [e for e in report["entries"] if e["keyword"] == "PART" and "Thigh" in e["detail"]]
    assert part and "flex RLX_Femur_RLX_F_Thigh" in part[0]["detail"] and "dof=trilinear" in part[0]["detail"]
    ogden = [e for e in report["entries"] if e["keyword"] == "MAT_OGDEN_RUBBER"]
    assert ogden[0]["status"] == "approximated" and "0.4999 capped at 0.47" in ogden[0]["detail"]
    fig = report["figures"]
    assert fig["soft_tissue"] == "flex" and fig["flex_pieces"] == 1 and fig["flex_dofs"] == 3 * 12
    assert fig["model_mass_kg"] == pytest.approx(fig["deck_mass_kg"], rel=1e-6)
    # lumped stays the default: no flex; discrete-Newton (joint laws implicit in position)
    lumped = convert(d / "deck.k", tmp_path / "lumped", name="synthetic")
    m = mujoco.MjModel.from_xml_path(str(lumped.xml))
    assert m.nflex == 0 and m.opt.integrator == mujoco.mjtIntegrator.mjINT_DISCRETE
    assert lumped.report.figures["soft_tissue"] == "lumped"


def test_options_are_checked_and_the_cli_converts_with_flex(tmp_path, capsys):
    text, _ = synthetic_deck()
    (tmp_path / "deck.k").write_text(text)
    with pytest.raises(ValueError, match="soft_tissue"):
        convert(tmp_path / "deck.k", tmp_path / "x", soft_tissue="jelly")
    with pytest.raises(ValueError, match="flex dof"):
        convert(tmp_path / "deck.k", tmp_path / "x", soft_tissue="flex", flex_dof="cubic")
    assert not (tmp_path / "x").exists()
    assert main(["convert", str(tmp_path / "deck.k"), "-o", str(tmp_path / "out"), "--soft-tissue", "flex",
                 "--flex-dof", "quadratic", "--flex-cells", "1,1,1"]) == 0
    assert "1 flex pieces (quadratic" in capsys.readouterr().out
    model = mujoco.MjModel.from_xml_path(str(tmp_path / "out" / "deck.xml"))
    assert model.nflex == 1 and model.flex_nodenum[0] == 27


def test_interpolated_pin_rule():
    """A node is pinned when tied vertices carry at least half of its interpolation weight."""
    pts = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
    w = interpolation_weights(pts, np.array([1, 1, 1]), 1)
    np.testing.assert_allclose(w, np.eye(8), atol=1e-12)  # vertices at the grid corners
    tied = pts[:, 2] == 0
    pins, ok = pinned_nodes(pts, tied, np.array([1, 1, 1]), 1)
    assert ok and pins.tolist() == [0, 2, 4, 6]  # z fastest: the z=0 layer
    # too coarse to resolve: the rule falls back to the largest tied shares, flagged
    pins, ok = pinned_nodes(pts, np.arange(8) == 0, np.array([1, 1, 1]), 1)
    assert not ok and len(pins) == 3
    assert FlexOptions(dof="quadratic").cells == 1 and FlexOptions().cells == 2


def _pendulum_with_flex(young: float) -> tuple[mujoco.MjModel, list[tuple[int, float, np.ndarray]]]:
    """A 1 kg bone on a hinge (y) at the world origin, and a 0.1 m cube of tissue 0.3-0.4 m out
    along x, one trilinear cell pinned to the bone at three corners, written as the converter
    writes an interpolated flex (world sliders, pins as connects: :mod:`hbm_mujoco.convert.mjcf`)."""
    import xml.etree.ElementTree as ET

    from hbm_mujoco.convert.flex import hex_tets
    from hbm_mujoco.convert.mjcf import _flexcomp, flex_node_body
    from hbm_mujoco.convert.spec import FlexSpec

    corners = np.array([[x, y, z] for x in (0.3, 0.4) for y in (-0.05, 0.05) for z in (-0.05, 0.05)])
    hexa = np.array([[0, 4, 6, 2, 1, 5, 7, 3]])  # LS-DYNA order: bottom face then top face
    tets, _ = hex_tets(corners, hexa)
    f = FlexSpec(name="cube", body="bone", part_ids=[1], points=corners, elements=tets, node_rows=np.arange(8),
                 pinned=np.array([0, 1, 2]), tied=np.array([0, 1, 2]), dof="trilinear", cellcount=np.array([1, 1, 1]),
                 mass=2.0, young=young, poisson=0.3, poisson_deck=0.3, damping=0.01, radius=0.001, dofs=24)
    root = ET.fromstring('<mujoco><option integrator="discrete" timestep="1e-4"/><worldbody><body name="bone">'
                         '<joint name="h" type="hinge" axis="0 1 0"/><geom type="box" size=".02 .02 .02" pos="0.3 0 0" '
                         'mass="1" contype="0" conaffinity="0"/></body></worldbody><equality/></mujoco>')
    _flexcomp(root.find("worldbody"), f, np.zeros(3), pinned=False)
    for node in f.pinned:
        ET.SubElement(root.find("equality"), "connect", body1=flex_node_body(f, node), body2="bone", anchor="0 0 0",
                      solref="0.0002 1")
    model = mujoco.MjModel.from_xml_string(ET.tostring(root, encoding="unicode"))
    nodes = [(b, float(model.body_mass[b]), model.body_pos[b].copy()) for b in range(model.nbody)
             if model.body_parentid[b] == 0 and model.body(b).name.startswith("cube_")]
    return model, nodes


def test_interpolated_flex_swings_as_the_rigid_body_in_the_stiff_limit():
    """The written layout (grid nodes on world sliders, the pinned ones held by connects): with a
    stiff tissue (E = 30 MPa), 0.3 s of swinging under gravity from horizontal ends where the
    rigid pendulum of the same masses ends (a compound pendulum built from point masses at the
    nodes, no flex); a soft tissue (30 kPa) lags behind it. MuJoCo's own flexcomp, free nodes
    sliding in the bone's frame, ended 3.5 % short in the stiff limit (MuJoCo 4.0.1)."""
    model, free = _pendulum_with_flex(3e7)
    assert len(free) == 8 and sum(m for _, m, _ in free) == pytest.approx(2.0, rel=1e-9)
    for b, _, _ in free:  # world sliders along x, y, z
        j = model.body_jntadr[b]
        assert model.body_jntnum[b] == 3 and all(model.jnt_type[j + k] == mujoco.mjtJoint.mjJNT_SLIDE for k in range(3))
        np.testing.assert_allclose(model.jnt_axis[j:j + 3], np.eye(3))
    points = "".join(f'<body pos="{p[0]} {p[1]} {p[2]}"><inertial pos="0 0 0" mass="{m!r}" diaginertia="1e-12 1e-12 1e-12"/>'
                     f'</body>' for _, m, p in free)
    rigid = mujoco.MjModel.from_xml_string(
        '<mujoco><option integrator="discrete" timestep="1e-4"/><worldbody><body name="bone"><joint name="h" type="hinge" '
        f'axis="0 1 0"/><geom type="box" size=".02 .02 .02" pos="0.3 0 0" mass="1"/>{points}</body></worldbody></mujoco>')

    def swing(m):
        d = mujoco.MjData(m)
        for _ in range(3000):
            mujoco.mj_step(m, d)
        return float(d.qpos[m.joint("h").id])

    reference = swing(rigid)
    assert reference > 1.0  # it swung down past 57 degrees
    assert swing(model) == pytest.approx(reference, abs=1e-3)
    soft, _ = _pendulum_with_flex(3e4)
    assert abs(swing(soft) - reference) > 0.01
