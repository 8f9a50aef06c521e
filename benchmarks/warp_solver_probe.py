"""MuJoCo Warp's Newton and CG solvers on the frontal scene (GPU machine): speed and NaN worlds.

Why: on the mid-thorax-rooted F50 (2026-12-13), float32 Newton steps gave NaN in 4 of 4 096
identical worlds of warp_gpu_probe.py's timing loop, in sweep variants, and here in 879 of 1 024
(H100); CG, which needs no factorisation, in none (docs/sweep.md). Runs the saved
scene (``warp_gpu_probe.py --save``) for ``steps`` steps in ``nworld`` worlds with each solver, the
task's per-step gravity and belt controls replayed, and prints the step rate and how many worlds
are not finite at the end.

    python benchmarks/warp_solver_probe.py frontal_sled 300 1024
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from warp_gpu_probe import load_saved  # noqa: E402  (the same saved scene)


def main(task: str, steps: int, nworld: int) -> None:
    import mujoco
    import warp as wp

    import mujoco_warp as mjw

    for solver in (mujoco.mjtSolver.mjSOL_NEWTON, mujoco.mjtSolver.mjSOL_CG):
        saved, m, d = load_saved(task, solver)
        steps = min(steps, len(saved["gravity"]))
        if solver == mujoco.mjtSolver.mjSOL_CG:
            m.opt.tolerance = max(float(m.opt.tolerance), 1e-6)
        mw = mjw.put_model(m)
        dw = mjw.put_data(m, d, nworld=nworld, nconmax=64, njmax=600)

        def load(k):  # the same gravity and belt controls in every world, as the C run had them at step k
            mw.opt.gravity.assign(np.asarray(saved["gravity"][k], np.float32).reshape(mw.opt.gravity.shape[0], 3))
            dw.ctrl.assign(np.repeat(saved["ctrl"][k][None], nworld, axis=0).astype(np.float32))

        load(0)
        t = time.perf_counter()
        mjw.step(mw, dw)  # compiles the kernels (step 0)
        wp.synchronize()
        compile_s = time.perf_counter() - t
        load(1)
        with wp.ScopedCapture() as cap:
            mjw.step(mw, dw)  # step 1
        wp.synchronize()
        t = time.perf_counter()
        for k in range(2, steps):
            load(k)
            wp.capture_launch(cap.graph)
        wp.synchronize()
        wall = time.perf_counter() - t
        steps_timed = steps - 2
        q = dw.qpos.numpy()
        print(json.dumps({"task": task, "solver": "Newton" if solver == mujoco.mjtSolver.mjSOL_NEWTON else "CG",
                          "nworld": nworld, "steps": steps, "compile_s": round(compile_s, 1),
                          "ms_per_batch_step": round(wall / steps_timed * 1e3, 3),
                          "world_steps_per_s": round(steps_timed * nworld / wall, 1),
                          "nan_worlds": int((~np.isfinite(q).all(axis=1)).sum()),
                          "solver_niter_mean": float(np.mean(dw.solver_niter.numpy()))}), flush=True)


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]), int(sys.argv[3]))
