"""Deformable soft tissue as MuJoCo flex elements (``flexcomp``), pinned to the bones it is tied to.

The default representation of soft tissue is *lumped* (its mass on the bones, its hull as the
bone's contact shape; see :mod:`.bodies`). With ``soft_tissue="flex"`` every deformable solid
part becomes 3D flex soft tissue instead. Everything here is SI (m, kg, s, Pa).

Design decisions (each is written into the conversion report where it applies):

* **One flexcomp per (bone, material, connected piece).** ``build_bodies`` assigns every
  deformable element to one bone (the bone owning most of its nodes, else the nearest). A
  tissue region tied to several bones (buttock flesh on pelvis and femur) is split along that
  assignment: each piece is a ``flexcomp`` child of its bone, its nodes on the cut duplicated.
  Why: a flexcomp's moving bodies are children of one body, and interpolated flexes
  (trilinear/quadratic, the only affordable ones for a 300 000-element deck) need one parent
  frame for their grid. The pieces are not connected to each other; what the joint transmits
  is carried by the joint laws, as in the lumped model. The lumped model splits the tissue the
  same way, so the mass per bone is the same in both.
* **Elements.** Hexahedra (and LS-DYNA's degenerate pentahedra/tetrahedra) are split in the six
  tetrahedra of :data:`.massprops.HEX_TETS` (about the 1-7 diagonal); zero-volume ones dropped.
  Neighbouring hexahedra of a consistently ordered mesh get matching face diagonals.
* **Material.** Small-strain constants: ``*MAT_OGDEN_RUBBER`` shear modulus
  ``mu = 1/2 sum(mu_i alpha_i)`` (long-term; the Prony terms G_i, BETA_i are not represented),
  ``E = 2 mu (1 + nu)``; ``*MAT_ELASTIC`` E and PR. MuJoCo's flex is ill-conditioned near
  incompressibility (``Flex stiffness is too ill-conditioned`` from nu ~ 0.49 with full dofs),
  so nu is capped at :data:`POISSON_CAP` and E recomputed from the deck's shear modulus
  (shear, the mode that carries seat and belt loads, is kept; bulk stiffness is lost).
  Rayleigh (stiffness-proportional) damping :data:`DEFAULT_DAMPING` s: the MuJoCo guide's
  range is 0.002-0.05 s; 0.01 s damps the tissue's first modes (tens of Hz for a 2.6 MPa
  extremity block of decimetre size) within a few periods without making it viscous at
  crash-pulse rates (100 ms). Materials of other kinds stay lumped (reported).
* **Mass.** The flexcomp ``mass`` is the deck mass of its elements. MuJoCo spreads it
  uniformly: over the points for full dofs (a pinned point's share is not created, so it is
  lumped onto the bone here, at the pinned nodes), over all the interpolation grid's nodes for
  trilinear/quadratic (they all move: the pinned ones are held to the bone by connects, see
  :mod:`.mjcf`). Total mass is exact;
  the distribution inside a piece is approximate.
* **Pinning.** Full dofs: the vertices the deck ties to the bone (owner >= 0 in
  ``build_bodies``: nodes shared with the bone or extra nodes of it) are pinned. Interpolated:
  a grid node is pinned when at least half of its interpolation weight over the flex vertices
  comes from tied vertices (the node mostly carries tied material); a vertex that coincides
  with a node (as at grid corners) then moves exactly with the bone. If fewer than
  :data:`MIN_PINNED_NODES` nodes pass (grid too coarse to resolve the attachment), the nodes
  with the largest tied share are pinned and the piece is reported approximated. A piece
  with no tied vertex (attached to its nearest bone only) pins the vertices nearest the bone.
* **Slivers.** Connected pieces lighter than ``min_mass`` (:data:`DEFAULT_MIN_MASS`) and
  pieces whose every node is tied are lumped onto the bone: a few stiff tetrahedra with
  tiny node masses only ill-condition the solve (measured on the F50 deck).
* **Known weakness.** A 2-cell trilinear grid has its nodes on the piece's bounding box, so
  for tissue wrapped around a bone (thigh on femur) no node passes the pin rule and the
  fallback pins 3 nodes (reported per piece); raise ``cells`` to resolve the attachment.
* **Contact.** The flex outer surface collides (``activelayers`` = 2: the notes measured a
  3 cm sphere going through a full-dof pad with 1), contype=1 conaffinity=0 like every
  occupant geom, so it touches the environment (conaffinity=1) and not the occupant itself.
  The bone then keeps its own hull (bone nodes only, plus the nodes of the slivers lumped onto it)
  as collision shape, not the lumped hull: where a light piece is lumped the flesh surface stays
  (seats are fitted and belts placed against it).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from .massprops import HEX_TETS, MassProperties, Moments, _signed_tet_volumes, point_moments
from .report import APPROXIMATED, MAPPED, Report
from .spec import BodySpec, FlexSpec

SOFT_TISSUE_MODES = ("lumped", "flex")
FLEX_DOFS = ("trilinear", "quadratic", "full")
POISSON_CAP = 0.47  # MuJoCo 4.0.1 flex gets ill-conditioned above (mujoco-4-notes section 1)
DEFAULT_DAMPING = 0.01  # s, Rayleigh stiffness-proportional damping of the flex elasticity
DEFAULT_RADIUS = 0.001  # m, collision radius of flex vertices
DEFAULT_CELLS = {"trilinear": 2, "quadratic": 1}  # interpolation cells along the longest side of a piece
DEFAULT_MIN_MASS = 0.05  # kg: on the F50 deck, 239 pieces (8925 dofs) ill-conditioned CG at step 0; lumping the
# pieces under 50 g keeps 113 pieces and 97 % of the flex mass (53.7 of 55.3 kg) and runs without warnings
MIN_PINNED_NODES = 3  # fewer than 3 non-collinear pins leave a rigid rotation free
FULL_DOF_WARN = 3000  # full-dof vertices of one piece beyond which the report warns about speed
FLEXABLE_MATERIALS = ("MAT_OGDEN_RUBBER", "MAT_ELASTIC")


@dataclass
class FlexOptions:
    """How deformable solids become flex (see the module docstring for why these defaults).

    ``cells`` is the interpolation grid of trilinear/quadratic pieces: an int N puts N cells
    along the longest side of each piece and proportionally fewer (at least 1) on the others;
    three ints give the cell count per axis of every piece; None is :data:`DEFAULT_CELLS`
    (trilinear 2: 12-18 nodes a piece; quadratic 1: 27 nodes, and a 2-cell quadratic grid
    on a coarse mesh left nodes without vertices and ill-conditioned CG in a measured case).
    Ignored for ``dof="full"``.
    """

    dof: str = "trilinear"
    cells: int | tuple[int, int, int] | None = None
    poisson_cap: float = POISSON_CAP
    damping: float = DEFAULT_DAMPING
    radius: float = DEFAULT_RADIUS
    min_mass: float = DEFAULT_MIN_MASS  # kg; lighter pieces are lumped onto their bone

    def __post_init__(self):
        if self.dof not in FLEX_DOFS:
            raise ValueError(f"flex dof must be one of {', '.join(FLEX_DOFS)}, not {self.dof!r}")
        if self.cells is None:
            self.cells = DEFAULT_CELLS.get(self.dof, 1)
        cells = np.atleast_1d(np.asarray(self.cells, int))
        if cells.shape not in ((1,), (3,)) or (cells < 1).any():
            raise ValueError(f"flex cells must be a positive int or three positive ints, not {self.cells!r}")
        if not 0.0 <= self.poisson_cap < 0.5:
            raise ValueError(f"poisson cap must be in [0, 0.5), not {self.poisson_cap}")

    @property
    def order(self) -> int:
        return {"trilinear": 1, "quadratic": 2}.get(self.dof, 0)

    def cellcount(self, extent: np.ndarray) -> np.ndarray:
        cells = np.atleast_1d(np.asarray(self.cells, int))
        if cells.shape == (3,):
            return cells
        n = int(cells[0])
        longest = float(extent.max()) if extent.max() > 0 else 1.0
        return np.maximum(1, np.round(n * extent / longest)).astype(int)


@dataclass
class Material:
    """Small-strain elastic constants of a deck material for MuJoCo's flex (SI)."""

    young: float  # Pa, with the capped Poisson ratio
    poisson: float  # as used (capped)
    poisson_deck: float
    shear: float  # Pa, small-strain shear modulus of the deck material
    density: float  # kg/m^3
    how: str  # where the numbers come from, for the report


def material_constants(mat, units, poisson_cap: float = POISSON_CAP) -> Material | None:
    """E and nu of a ``*MAT_OGDEN_RUBBER`` or ``*MAT_ELASTIC`` record, None for other kinds.

    Ogden: W = sum mu_i/alpha_i (l1^a_i + l2^a_i + l3^a_i - 3); its small-strain shear modulus
    is mu = 1/2 sum mu_i alpha_i. The shear modulus is kept when nu is capped:
    E = 2 mu (1 + nu_capped), so only the bulk modulus is softened.
    """
    if mat is None or mat.kind not in FLEXABLE_MATERIALS:
        return None
    v = mat.values
    rho = float(v.get("ro", 0.0)) * units.density
    if mat.kind == "MAT_OGDEN_RUBBER":
        if int(v.get("n", 0) or 0) > 0:
            return None  # fitted to test data (N > 0): no constants on the card
        terms = [(float(v.get(f"mu{i}", 0.0) or 0.0), float(v.get(f"alpha{i}", 0.0) or 0.0)) for i in range(1, 9)]
        mu = 0.5 * sum(m * a for m, a in terms) * units.stress
        nu_deck = float(v.get("pr", 0.0) or 0.0)
        if nu_deck < 0:  # LS-DYNA: PR < 0 gives the bulk modulus directly; not handled
            return None
        how = ("Ogden small-strain shear modulus mu = 1/2 sum(mu_i alpha_i) = %.4g Pa, E = 2 mu (1 + nu)" % mu)
    else:
        e = float(v.get("e", 0.0) or 0.0) * units.stress
        nu_deck = float(v.get("pr", 0.0) or 0.0)
        mu = e / (2 * (1 + nu_deck))
        how = "elastic E = %.4g Pa, PR = %.4g" % (e, nu_deck)
    if mu <= 0:
        return None
    nu = min(nu_deck, poisson_cap)
    return Material(young=2 * mu * (1 + nu), poisson=nu, poisson_deck=nu_deck, shear=mu, density=rho, how=how)


def hex_tets(xyz: np.ndarray, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Tetrahedra (m, 4) of solids given as (n, 8) LS-DYNA node rows, and the solid each
    comes from: six per hexahedron, zero-volume ones (repeated nodes) dropped, each oriented
    to positive volume."""
    tets = rows[:, HEX_TETS].reshape(-1, 4)
    source = np.repeat(np.arange(len(rows)), len(HEX_TETS))
    vol = _signed_tet_volumes(xyz[tets])
    scale = np.abs(vol).max() if len(vol) else 0.0
    srt = np.sort(tets, axis=1)
    distinct = (np.diff(srt, axis=1) != 0).all(axis=1)
    keep = (np.abs(vol) > 1e-9 * scale) & distinct
    tets, vol, source = tets[keep], vol[keep], source[keep]
    neg = vol < 0
    tets[neg] = tets[neg][:, [0, 2, 1, 3]]
    return tets, source


def _basis_1d(t: np.ndarray, n: int, order: int) -> np.ndarray:
    """Values (len(t), order*n+1) of the 1D Lagrange interpolation basis of the flex grid
    (equally spaced nodes per cell) at t in [0, 1]."""
    out = np.zeros((len(t), order * n + 1))
    c = np.clip(np.floor(t * n).astype(int), 0, n - 1)
    u = t * n - c
    nodes = np.linspace(0.0, 1.0, order + 1)
    for k in range(order + 1):
        val = np.ones_like(u)
        for j in range(order + 1):
            if j != k:
                val *= (u - nodes[j]) / (nodes[k] - nodes[j])
        out[np.arange(len(t)), c * order + k] = val
    return out


def interpolation_weights(points: np.ndarray, cellcount: np.ndarray, order: int) -> np.ndarray:
    """Weight (nvert, nnode) of every grid node for every vertex, MuJoCo's node order
    (z fastest, then y, then x) on the bounding box of ``points``."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    span = np.where(hi - lo > 0, hi - lo, 1.0)
    t = np.clip((points - lo) / span, 0.0, 1.0)
    bx, by, bz = (_basis_1d(t[:, a], int(cellcount[a]), order) for a in range(3))
    return np.einsum("vi,vj,vk->vijk", bx, by, bz).reshape(len(points), -1)


def pinned_nodes(points: np.ndarray, tied: np.ndarray, cellcount: np.ndarray, order: int) -> tuple[np.ndarray, bool]:
    """Grid nodes to pin for an interpolated piece, and whether the rule was met (see module doc)."""
    w = np.abs(interpolation_weights(points, cellcount, order))
    total = w.sum(axis=0)
    share = np.divide(w[tied].sum(axis=0), total, out=np.zeros_like(total), where=total > 1e-12)
    pins = np.nonzero(share >= 0.5 - 1e-9)[0]
    if len(pins) >= MIN_PINNED_NODES:
        return pins, True
    return np.sort(np.argsort(-share, kind="stable")[:MIN_PINNED_NODES]), False


def _components(tets: np.ndarray, nvert: int) -> np.ndarray:
    """Connected-component label of every tetrahedron (through shared vertices)."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    if not len(tets):
        return np.zeros(0, int)
    e = np.arange(len(tets)).repeat(4)
    a = coo_matrix((np.ones(len(e)), (e, tets.ravel())), shape=(len(tets), nvert)).tocsr()
    _, lab = connected_components(a @ a.T, directed=False)
    return lab


def add_mass(body: BodySpec, props: MassProperties, *, lumped: bool = True) -> None:
    """Add mass properties (world moments) to a body's mass, com and inertia."""
    if props.mass <= 0:
        return
    m, c, I = body.mass, body.com, body.inertia
    C = 0.5 * np.trace(I) * np.eye(3) - I  # second moment about the com from the inertia
    mine = MassProperties(m, m * c, C + m * np.outer(c, c))
    tot = mine + props
    body.mass, body.com, body.inertia = tot.mass, tot.com, tot.inertia
    if lumped:
        body.lumped_mass += props.mass


def _safe(name: str) -> str:
    import re
    return re.sub(r"[^A-Za-z0-9_]+", "_", name).strip("_") or "tissue"


def build_flexes(deck, mesh, units, bodies: list[BodySpec], owner: np.ndarray, deformable, report: Report,
                 options: FlexOptions) -> list[FlexSpec]:
    """Flex pieces of the deformable solids; what cannot be a flex is lumped onto its bone.

    ``bodies`` must come from ``build_bodies(..., lump_soft_tissue=False)``: the masses this
    adds back (lumped leftovers, full-dof pinned shares) keep the model's total equal to the deck's.
    """
    flexes: list[FlexSpec] = []
    names: set[str] = set()
    part_status: dict[int, list[str]] = {}
    mat_done: set[int] = set()
    for es, body in deformable:
        mids = np.array([deck.parts[int(p)].mid if int(p) in deck.parts else -1 for p in es.pid])
        for b in np.unique(body):
            for mid in np.unique(mids[body == b]):
                sel = (body == b) & (mids == mid)
                mat = deck.materials.get(int(mid))
                consts = material_constants(mat, units, options.poisson_cap) if es.kind == "solid" else None
                pids = sorted(set(int(p) for p in es.pid[sel]))
                if consts is None:
                    add_mass(bodies[b], _sub(es.moments, sel).total())
                    why = (f"{mat.kind if mat is not None else 'missing material'} is not mapped to flex"
                           if es.kind == "solid" else f"deformable {es.kind} elements are not mapped to flex")
                    for p in pids:
                        part_status.setdefault(p, []).append(f"lumped onto {bodies[b].name} ({why})")
                    continue
                if mat is not None and int(mid) not in mat_done:
                    mat_done.add(int(mid))
                    where = f"{mat.file}:{mat.line}"
                    text = f"flex elasticity: {consts.how}; young={consts.young:.6g} Pa, poisson={consts.poisson:.4g}"
                    if consts.poisson < consts.poisson_deck:
                        report.add(mat.keyword, where, APPROXIMATED,
                                   f"{text} (deck PR {consts.poisson_deck:.4g} capped at {options.poisson_cap:.3g}: "
                                   "MuJoCo flex is ill-conditioned near incompressibility; shear modulus kept, "
                                   "bulk modulus softened)")
                    else:
                        report.add(mat.keyword, where, MAPPED, text)
                    if mat.kind == "MAT_OGDEN_RUBBER" and len(mat.data.get("gi", [])):
                        report.notes.append(f"{mat.keyword} {int(mid)}: viscoelastic Prony terms (G_i, BETA_i) "
                                            f"not represented; Rayleigh damping {options.damping:g} s instead")
                flexes += _pieces(es, sel, b, int(mid), pids, consts, deck, mesh, bodies, owner, report,
                                  options, names, part_status)
    bones_of: dict[int, set[str]] = {}
    for f in flexes:
        for p in f.part_ids:
            bones_of.setdefault(p, set()).add(f.body)
    for pid, what in part_status.items():
        part = deck.parts.get(pid)
        if part is None:
            continue
        status = MAPPED if all(w.startswith("flex") and "approx" not in w for w in what) else APPROXIMATED
        if len(bones_of.get(pid, ())) > 1:
            status = APPROXIMATED
            what = what + [f"split per bone ({', '.join(sorted(bones_of[pid]))}): the pieces are not connected"]
        report.add("PART", f"{part.file}:{part.line}", status, "deformable part: " + "; ".join(dict.fromkeys(what)))
    if flexes:
        report.notes.append(
            f"flex soft tissue ({options.dof}): each piece carries its elements' deck mass, spread uniformly by MuJoCo "
            + ("over its points (pinned points' share lumped onto the bone)" if options.dof == "full"
               else "over its interpolation grid") + f"; Rayleigh damping {options.damping:g} s; Poisson ratio capped "
            f"at {options.poisson_cap:g}; hexahedra split in 6 tetrahedra")
    return flexes


def _mask(n: int, index: np.ndarray) -> np.ndarray:
    out = np.zeros(n, bool)
    out[index] = True
    return out


def _sub(m: Moments, mask: np.ndarray) -> Moments:
    return Moments(m.mass[mask], m.first[mask], m.second[mask])


def _pieces(es, sel, b, mid, pids, consts, deck, mesh, bodies, owner, report, options, names, part_status):
    bone = bodies[b]
    rows8 = es.rows[sel]
    elem_mass = es.moments.mass[sel]
    tets_all, t_of = hex_tets(mesh.xyz, rows8)
    used, inv = np.unique(tets_all.ravel(), return_inverse=True)
    local = inv.reshape(-1, 4)
    lab = _components(local, len(used))
    heading = "_".join(_safe(deck.parts[p].heading or f"part_{p}") for p in pids[:2])
    out = []
    ncomp = lab.max() + 1 if len(lab) else 0
    for k in range(ncomp):
        tk = local[lab == k]
        vrows_local, vinv = np.unique(tk.ravel(), return_inverse=True)
        rows = used[vrows_local]
        elements = vinv.reshape(-1, 4)
        points = mesh.xyz[rows]
        elems = np.unique(t_of[lab == k])
        mass = float(elem_mass[elems].sum())
        tied = owner[rows] == b
        how = []
        if not tied.any():
            # attached to the nearest bone only: pin the vertices nearest to it
            bone_pts = mesh.xyz[owner == b]
            d = cKDTree(bone_pts).query(points)[0] if len(bone_pts) else np.zeros(len(points))
            tied = np.zeros(len(points), bool)
            tied[np.argsort(d, kind="stable")[:min(4, len(points))]] = True
            how.append("approximated: no node tied to the bone, the 4 vertices nearest to it pinned")
        if tied.all() or mass < options.min_mass:
            # every node tied to the bone: the piece cannot deform, it is part of the bone; or a
            # sliver too light to matter whose stiff, tiny-mass nodes would ill-condition the solve
            add_mass(bone, _sub(_sub(es.moments, sel), _mask(len(elem_mass), elems)).total())
            bone.lumped_tissue_rows.append(rows)  # its surface is the bone's again (collision hull)
            for p in pids:
                why = "all its nodes are tied to the bone" if tied.all() else \
                    f"piece of {mass:.3g} kg, under the flex minimum of {options.min_mass:g} kg"
                part_status.setdefault(p, []).append(f"lumped onto {bone.name} ({why})")
            continue
        name = f"{bone.name}_{heading}" + (f"_{k}" if ncomp > 1 else "")
        while name in names:
            name += "_"
        names.add(name)
        extent = points.max(axis=0) - points.min(axis=0)
        if options.dof == "full":
            pins = np.nonzero(tied)[0]
            cellcount = None
            nfree = len(points) - len(pins)
            # flexcomp gives each *moving* point mass/npoint; the pinned points' share goes to the bone
            share = mass / len(points)
            add_mass(bone, point_moments(points[pins], np.full(len(pins), share)).total())
            if len(points) > FULL_DOF_WARN:
                how.append(f"{len(points)} vertices with full dofs: slow, consider dof=trilinear")
        else:
            cellcount = options.cellcount(extent)
            pins, ok = pinned_nodes(points, tied, cellcount, options.order)
            # every grid node moves (world sliders; the pinned ones are held by connects: see mjcf)
            nfree = int(np.prod(options.order * cellcount + 1))
            if not ok:
                how.append(f"approximated: interpolation grid {cellcount.tolist()} too coarse to resolve the "
                           f"attachment, the {len(pins)} nodes with the largest tied share pinned")
        flex = FlexSpec(
            name=name, body=bone.name, part_ids=pids, points=points, elements=elements, node_rows=rows,
            pinned=pins, tied=np.nonzero(tied)[0], dof=options.dof, cellcount=cellcount, mass=mass,
            young=consts.young, poisson=consts.poisson, poisson_deck=consts.poisson_deck,
            damping=options.damping, radius=options.radius, dofs=3 * nfree,
            moving_mass=mass * nfree / len(points) if options.dof == "full" else mass,
            source=f"{deck.parts[pids[0]].file}:{deck.parts[pids[0]].line}",
        )
        out.append(flex)
        grid = f" cellcount {' '.join(map(str, cellcount))}" if cellcount is not None else ""
        text = (f"flex {name} on {bone.name}: {len(elements)} tets, {len(points)} vertices, dof={options.dof}{grid}, "
                f"{flex.dofs} dofs, {len(pins)} pinned, E={consts.young:.4g} Pa, nu={consts.poisson:.4g}, "
                f"{mass:.4g} kg" + ("; " + "; ".join(how) if how else ""))
        for p in pids:
            part_status.setdefault(p, []).append(text)
        if how:
            report.notes.append(text)
    return out
