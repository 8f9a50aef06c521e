"""The occupant spec: what the converter hands from the deck to the MJCF writer, in SI units.

It holds no deck cards: bodies with mass properties and surfaces, joints with frames and
laws, loop closures, landmarks and flex regions, each with the deck location it came from.
The MJCF writer only reads this, so a model could also be built from other sources.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # pragma: no cover
    from .joint_laws import JointLaw


@dataclass
class Surface:
    """A triangulated surface in world coordinates (m)."""

    vertices: np.ndarray  # (n, 3)
    faces: np.ndarray  # (m, 3) int


@dataclass
class BodySpec:
    """One rigid body: merged rigid parts plus (optionally) soft tissue lumped onto it."""

    name: str
    part_ids: list[int]
    mass: float  # kg
    com: np.ndarray  # (3,) m, world
    inertia: np.ndarray  # (3, 3) kg m^2 about com, world axes
    bone_mass: float = 0.0  # kg of the rigid parts themselves
    lumped_mass: float = 0.0  # kg of deformable tissue lumped onto this body
    visual: Surface | None = None  # bone surface
    collision: list[Surface] = field(default_factory=list)  # convex pieces (outer flesh or bone)
    section: int | None = None  # VIVA body section (1-9) of its lead part
    source: str = ""  # file:line of the lead *PART
    bone_com: np.ndarray | None = None  # (3,) m: centre of mass of the rigid parts' elements alone
    bone_inertia: np.ndarray | None = None  # (3, 3) kg m^2 about bone_com: the rigid parts' elements alone
    # flex mode: node rows of soft-tissue solids lumped onto this body (slivers); part of its collision hull
    lumped_tissue_rows: list = field(default_factory=list)


@dataclass
class DofSpec:
    """One scalar degree of freedom of a joint: a hinge (rad) or a slide (m) along ``axis``."""

    name: str
    kind: str  # "hinge" | "slide"
    axis: np.ndarray  # (3,) unit, world
    law: "JointLaw | None" = None
    range: tuple[float, float] | None = None


@dataclass
class JointSpec:
    """The joint that connects ``child`` to its ``parent`` in the kinematic tree.

    ``dofs`` empty with kind "ball" is a free spherical joint (no resistance); kind "weld"
    means the child is rigidly fixed to the parent.
    """

    name: str
    kind: str  # "ball" | "hinge" | "cardan" | "universal" | "slide" | "6dof" | "weld" | "free"
    parent: str | None
    child: str
    anchor: np.ndarray  # (3,) m, world
    dofs: list[DofSpec] = field(default_factory=list)
    source: str = ""


@dataclass
class LoopClosure:
    """A joint that closes a kinematic loop, kept as an equality constraint."""

    name: str
    kind: str  # "connect" | "weld"
    body1: str
    body2: str
    anchor: np.ndarray  # (3,) m, world
    source: str = ""
    stiffness: float | None = None  # N/m of an elastic connect (None: MuJoCo's default soft constraint)
    # an elastic bar's ends (world, m; on body1 and body2) and its axial stiffness (N/m): the connect then
    # carries ``stiffness`` across the bar and a spatial tendon spring between the ends the rest along it
    ends: tuple[np.ndarray, np.ndarray] | None = None
    axial_stiffness: float | None = None


@dataclass
class Landmark:
    """A named point (node set of the deck) fixed to a body, e.g. ``head_cg``."""

    name: str
    body: str
    position: np.ndarray  # (3,) m, world
    source: str = ""


@dataclass
class FlexSpec:
    """One piece of deformable soft tissue as a 3D flex (``flexcomp``) child of ``body``.

    ``points`` are world coordinates (m) of the deck nodes ``node_rows``; ``elements`` are
    tetrahedra over them (zero-based). ``pinned`` indexes ``points`` for ``dof="full"`` and
    the interpolation nodes (MuJoCo order: z fastest, then y, x) for trilinear/quadratic;
    ``tied`` are the points the deck ties to the bone. ``mass`` (kg) is the deck mass of the
    piece's elements; ``young`` (Pa) and ``poisson`` as written to the MJCF (``poisson`` capped,
    ``poisson_deck`` as in the deck); ``damping`` (s) is Rayleigh damping; ``dofs`` counts the
    piece's moving degrees of freedom.
    """

    name: str
    body: str
    part_ids: list[int]
    points: np.ndarray  # (n, 3) m, world
    elements: np.ndarray  # (m, 4) int
    node_rows: np.ndarray  # (n,) rows of the deck nodes
    pinned: np.ndarray
    tied: np.ndarray
    dof: str  # "full" | "trilinear" | "quadratic"
    cellcount: np.ndarray | None
    mass: float
    young: float
    poisson: float
    poisson_deck: float
    damping: float
    radius: float
    dofs: int
    moving_mass: float = 0.0  # kg carried by the flex's own bodies (full dofs: pinned shares are on the bone)
    source: str = ""


@dataclass
class OccupantSpec:
    name: str
    bodies: dict[str, BodySpec]
    joints: list[JointSpec]
    closures: list[LoopClosure]
    landmarks: list[Landmark]
    root: str
    deck_mass: float  # kg, all mass of the deck (elements and point masses)
    unit_system: str
    flexes: list[FlexSpec] = field(default_factory=list)  # deformable soft tissue (soft_tissue="flex")
