"""Where the CPU batch loses against single runs: C-only timings of the frontal sled's physics.

Why: docs/sweep.md explains why ``mujoco.batch.Batch`` stays below single-run speed x cores on
this machine. These are the measurements behind that text, with no sampling, no channels and no
Python engine around the step:

- ``single``: one ``mj_step`` loop from the settled state, with the task's gravity table and belt
  controls set from Python (what the batch's vectorised path does);
- ``batch N``: the same for N simulations in one ``Batch`` on all cores, one ``step`` call a physics
  step (as the engine does), and ``substeps S``: S physics steps a call (constant gravity and
  controls; only for the cost, the engine cannot do that: the belt controls and the pulse change
  every step);
- ``affine``: the belt springs as native affine-bias actuators (force range <= 0 for the
  tension-only belts) instead of Python-set controls, the way multi-step calls would need them:
  under the discrete integrator their stiffness enters the effective metric.

    python benchmarks/batch_probe.py                   # 150 ms, batches of 2, 4, 8, 16
    python benchmarks/batch_probe.py --steps 300 --n 8
"""

from __future__ import annotations

import argparse
import copy
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def main() -> None:
    import mujoco
    from mujoco import batch as mjbatch

    from hbm_mujoco.sweep.runner import build_scene
    from hbm_mujoco.tasks.belts import restraint_controls, restraint_index

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=1500, help="physics steps of 0.1 ms (default 1500: 150 ms)")
    ap.add_argument("--n", type=int, nargs="*", default=[2, 4, 8, 16], help="batch sizes")
    ap.add_argument("--substeps", type=int, nargs="*", default=[10],
                    help="steps a call, for the substep rows (default 10; at 100 the held belt controls diverge)")
    args = ap.parse_args()

    scene = build_scene("frontal_sled", {"duration_ms": args.steps * 0.1}, None)
    m, dt = scene.model, scene.model.opt.timestep
    table = scene.gravity_table(np.arange(args.steps) * dt, dt)
    tendons, actuators, one_sided, ends = restraint_index(tuple(scene.restraints))
    rest, gain = m.tendon_lengthspring[tendons, 1], m.actuator_gainprm[actuators, 0]
    print(f"frontal_sled: nv {m.nv}, {args.steps} steps of {dt * 1e3:g} ms, {os.cpu_count()} cores")

    def single(model, feedback=True) -> float:
        d = mujoco.MjData(model)
        d.qpos[:], d.qvel[:] = scene.settled_qpos, scene.settled_qvel
        mujoco.mj_forward(model, d)
        t0 = time.perf_counter()
        for k in range(args.steps):
            model.opt.gravity[:] = table[k]
            if feedback:
                d.ctrl[actuators] = restraint_controls(d.ten_length[tendons], rest, one_sided, gain, ends)
            mujoco.mj_step(model, d)
        return (time.perf_counter() - t0) / args.steps * 1e3

    def batch(n: int, substeps: int = 1) -> tuple[float, bool]:
        b = mjbatch.Batch(m, nsim=n, nthread=0, persistent=True)
        b.bind("qpos")[:], b.bind("qvel")[:] = scene.settled_qpos, scene.settled_qvel
        gravity, ctrl, length = b.expand("opt.gravity"), b.bind("ctrl"), b.bind("ten_length")
        b.forward()
        t0 = time.perf_counter()
        for k in range(0, args.steps, substeps):
            gravity[:] = table[k]
            ctrl[:, actuators] = restraint_controls(length[:, tendons], rest, one_sided, gain, ends)
            b.step(nstep=substeps, stage=mujoco.mjtStage.mjSTAGE_VEL)
        wall = (time.perf_counter() - t0) / args.steps / n * 1e3
        return wall, bool(b.warning[:, int(mujoco.mjtWarning.mjWARN_BADQACC), 1].any())

    alone = single(m)
    print(f"single mj_step loop: {alone:.3f} ms a step (/ {os.cpu_count()} cores: {alone / os.cpu_count():.3f})")
    for n in args.n:
        print(f"batch {n:3d}, 1 step a call: {batch(n)[0]:.3f} ms a variant-step", flush=True)
    for s in args.substeps:
        n = args.n[-1]
        wall, diverged = batch(n, s)
        print(f"batch {n:3d}, {s} steps a call: {wall:.3f} ms a variant-step"
              + (" (diverged with the controls held: not a cost)" if diverged else ""), flush=True)

    native = copy.deepcopy(m)  # the belts and knee springs as affine-bias actuators
    for t, a, tension_only in zip(tendons, actuators, one_sided):
        k, L0 = m.actuator_gainprm[a, 0], m.tendon_lengthspring[t, 1]
        native.actuator_gainprm[a, 0] = 0.0
        native.actuator_biastype[a] = mujoco.mjtBias.mjBIAS_AFFINE
        native.actuator_biasprm[a, :3] = [k * L0, -k, 0.0]
        if tension_only:
            native.actuator_forcelimited[a], native.actuator_forcerange[a] = 1, [-1e12, 0.0]
    note = " (the end compliance is left out there)" if ends is not None else ""
    print(f"single, belts as Python-set controls: {single(m):.3f} ms a step; as affine-bias actuators: "
          f"{single(native, feedback=False):.3f} ms a step{note}")


if __name__ == "__main__":
    main()
