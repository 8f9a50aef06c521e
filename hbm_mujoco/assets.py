"""Where the project's shipped artefacts live (the embedded deck, ``mjcf/``, ``meshes/``).

One place for these paths so that code never guesses them: in a source checkout (the
supported, editable install of the README) they sit at the repository root, next to the
``hbm_mujoco`` package.
"""

from __future__ import annotations

from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parent.parent
DECK_DIR = REPO_ROOT / "deck"
MJCF_DIR = REPO_ROOT / "mjcf"
MESH_DIR = REPO_ROOT / "meshes"
# Third-party reference material kept beside the checkout (never copied into it).
SHARED_DIR = REPO_ROOT.parent / "shared"

# The embedded deck with deformable soft tissue: the converter's options for a flex model that the
# load cases can afford (benchmarks/tasks.py --soft-tissue flex: the frontal sled at about twice the
# lumped model's cost, Newton solver; README "Benchmarks").
# Why these: the converter's flex defaults make 117 pieces of 2-cell grids (4 656 dofs, ~300 times too
# slow); pieces under 3 kg lumped and one trilinear cell each leave the four heaviest (both thighs, the
# abdominal cavity, the lower torso: 16.9 kg, 4 x 8 grid nodes, 96 dofs) deformable, with the flesh
# surface of the lumped pieces kept in their bones' hulls for the seat and belts.
FLEX_CONVERSION = {"soft_tissue": "flex", "flex_dof": "trilinear", "flex_min_mass": 3.0, "flex_cells": 1}
