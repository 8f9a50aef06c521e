"""Why MuJoCo Warp's float32 Newton solver gives NaN on the F50 frontal scene: the conditioning.

Why: the Warp engine runs CG (29-60 iterations a step) although Newton needs 1.5 and steps 3.2x
faster on the H100, because Newton's state went NaN in most worlds (docs/sweep.md). This prints
the evidence, so that the next engineer can re-measure it after a model or MuJoCo Warp change:

1. (C MuJoCo, float64, any machine) the settled scene's mass matrix: its smallest and largest
   eigenvalues, its condition number and the dofs of its softest modes; with ``--armature A``
   also for A kg m^2 (kg on slides) of armature on every occupant dof.
2. (MuJoCo Warp installed; its CPU device unless ``--device cuda``) the sweep's Warp engine
   with Newton for ``--worlds`` variants of the frontal study over ``--ms`` ms. At the first
   solver call that returns a non-finite search direction: the Hessian as Warp assembled it
   (float32, read back; its upper triangle), its eigenvalues in float64, the dofs of its
   lowest mode, and whether LAPACK's float32 Cholesky accepts it. Per variant: the failure time.

   python benchmarks/warp_newton_conditioning.py                      # 1. and 2., 4 worlds, 40 ms (~1 min)
   python benchmarks/warp_newton_conditioning.py --armature 1e-5 --worlds 16 --ms 150

Part 2 wraps ``mujoco_warp._src.solver._cholesky_factorize_solve`` (a private function of the
pinned mujoco-warp 4.0.0) to read the Hessian: a diagnostic only, never used by the engine.
"""

from __future__ import annotations

import argparse
import sys
import tomllib
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))


def dof_names(m) -> list[str]:
    import mujoco

    return [f"{mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, m.dof_jntid[i])}[{i - m.jnt_dofadr[m.dof_jntid[i]]}]"
            for i in range(m.nv)]


def modes(matrix: np.ndarray, names: list[str], label: str, lowest: int = 3) -> None:
    """Eigenvalues of a symmetric matrix, with the dofs that carry its softest modes."""
    w, v = np.linalg.eigh(matrix)
    print(f"{label}: eigenvalues {w[0]:.3g} .. {w[-1]:.4g}, condition {w[-1] / w[0]:.3g}"
          if w[0] > 0 else f"{label}: eigenvalues {w[0]:.3g} (NOT positive definite) .. {w[-1]:.4g}")
    for k in range(lowest):
        top = np.argsort(-np.abs(v[:, k]))[:4]
        print(f"    mode {k} ({w[k]:.3g}): " + ", ".join(f"{names[i]} {v[i, k]:+.2f}" for i in top))


def add_armature(m, value: float) -> None:
    """``value`` of armature on every dof below the free root joint (a probe of the model)."""
    import mujoco

    m.dof_armature[m.jnt_type[m.dof_jntid] != mujoco.mjtJoint.mjJNT_FREE] += value


def mass_matrix_report(scene, armature: float) -> None:
    import mujoco

    m = scene.model
    names = dof_names(m)
    for a in (0.0, armature) if armature else (0.0,):
        saved = m.dof_armature.copy()
        add_armature(m, a)
        d = mujoco.MjData(m)
        scene.start_settled(m, d)
        mujoco.mj_forward(m, d)
        full = np.zeros((m.nv, m.nv))
        mujoco.mj_fullM(m, d, full)
        modes(full, names, f"mass matrix, settled state, armature {a:g}")
        m.dof_armature[:] = saved


def newton_report(scene, study, armature: float, duration_s: float, device: str | None) -> None:
    import warp as wp

    import mujoco_warp._src.solver as solver
    from hbm_mujoco import sweep
    from hbm_mujoco.sweep.engines import nsteps
    from hbm_mujoco.sweep.variants import loading_params, model_params, resolve_edits
    from hbm_mujoco.sweep.warp_engine import WarpEngine

    if device:
        wp.set_device(device)
    names = dof_names(scene.model)
    factorize = solver._cholesky_factorize_solve
    seen = {"calls": 0, "reported": False}

    def checked(m, d, ctx, *args, **kwargs):
        factorize(m, d, ctx, *args, **kwargs)
        if seen["reported"] or d.nworld < 2:  # the engine's throw-away compile step has all worlds
            return
        seen["calls"] += 1
        search = ctx.search.numpy()
        bad = np.nonzero(~np.isfinite(search).all(1))[0]
        if not len(bad):
            return
        seen["reported"] = True
        w, nv = int(bad[0]), m.nv
        h = ctx.h.numpy()[w][:nv, :nv].astype(np.float64)
        hessian = np.triu(h) + np.triu(h, 1).T  # Warp fills and factorises one triangle
        if not np.isfinite(hessian).all():
            hessian = np.tril(h) + np.tril(h, -1).T
        print(f"first non-finite Newton direction: solver call {seen['calls']}, world {w} "
              f"(worlds {', '.join(map(str, bad))})")
        modes(hessian, names, "    Hessian as Warp assembled it (float32)")
        try:
            np.linalg.cholesky(hessian.astype(np.float32))
            print("    LAPACK float32 Cholesky: accepted")
        except np.linalg.LinAlgError:
            print("    LAPACK float32 Cholesky: refused (not positive definite)")

    solver._cholesky_factorize_solve = checked
    try:
        add_armature(scene.model, armature)
        variants = sweep.make_variants(study, sweep.sample(study))
        edits = {p.name: resolve_edits(p, scene.model) for p in model_params(study)}
        engine = WarpEngine(allow_cpu=True, solver="Newton", tolerance=1e-5)
        out = engine.run(scene, variants, edits, loading_params(study), nsteps(duration_s, float(scene.model.opt.timestep)))
    finally:
        solver._cholesky_factorize_solve = factorize
    failed = [o for o in out if o.failure]
    print(f"Newton, armature {armature:g}: {len(failed)} of {len(out)} variants failed; "
          f"solver iterations mean {engine.last_run.get('solver_iterations_mean', float('nan')):.2f}")
    for o in out:
        print(f"    variant {o.variant}: {o.failure or 'ok'}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--armature", type=float, default=0.0, help="kg m^2 on every occupant dof (a probe; default 0)")
    ap.add_argument("--worlds", type=int, default=4)
    ap.add_argument("--ms", type=float, default=40.0, help="simulated ms of the pulse (default 40)")
    ap.add_argument("--device", default=None, help="Warp device (default: Warp's CPU device unless CUDA is default)")
    ap.add_argument("--no-warp", action="store_true", help="only the C MuJoCo mass-matrix figures")
    args = ap.parse_args()

    import sweep as sweep_benchmark  # benchmarks/sweep.py: the same study as the GPU benchmark
    from hbm_mujoco import sweep
    from hbm_mujoco.sweep.runner import build_scene

    study = sweep.parse_study(tomllib.loads(sweep_benchmark.STUDY.format(duration=args.ms, n=args.worlds, options="")),
                              "<benchmark>")
    scene = build_scene("frontal_sled", study.task_options())
    mass_matrix_report(scene, args.armature)
    if args.no_warp:
        return
    try:
        import mujoco_warp  # noqa: F401
    except ImportError:
        print("MuJoCo Warp is not installed (pip install 'hbm-mujoco[gpu]'): part 2 skipped")
        return
    newton_report(scene, study, args.armature, args.ms * 1e-3, args.device)


if __name__ == "__main__":
    main()
