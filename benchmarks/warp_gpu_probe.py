"""MuJoCo Warp on the GPU machine: does a task model run there, does it agree with C MuJoCo, how fast.

Why: issue 7's GPU engine is MJX with the MuJoCo Warp implementation (the only one with the
discrete integrator the occupant needs: under implicitfast the neck diverges at 83 ms in C). The
device machine has none of the scene-building dependencies, so the scene travels as an MJB with its
settled state, the task's own per-step gravity (the buck pulse as inertial load) and a C MuJoCo
reference trajectory of the same steps, written here by

    python benchmarks/warp_gpu_probe.py --save frontal_sled 300      # -> .devw/ (git-ignored)
    python benchmarks/warp_gpu_probe.py --save frontal_sled 300 FLEX.xml frontal_sled_flex   # a converted model

and run there (warp-lang, mujoco-warp and the MuJoCo wheels on PYTHONPATH) as

    python benchmarks/warp_gpu_probe.py frontal_sled 300 1,256,1024,4096
    python benchmarks/warp_gpu_probe.py frontal_sled 300 1024 --trace    # + where a step's GPU time goes

It prints one JSON line per stage: put_model/put_data, kernel compile, the K-step replay in one
world against the C reference (head CG and sacrum position, float32 vs float64), and the step
rate of nworld copies (CUDA graph of one step, gravity updated between launches). With --trace, a
second graph of the same step is captured under MuJoCo Warp's event tracer and its per-function GPU
time (microseconds a batch step, nested as MuJoCo Warp's pipeline is) printed for each world count:
the profile that says which part of the physics to make cheaper.
"""

from __future__ import annotations

import json
import os
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parents[1]
OUT_DIR = HERE / ".devw"


def save(task: str, steps: int, model: str | None = None, name: str | None = None) -> None:
    """Write the task's scene (on the embedded model, or on ``model``) as .devw/NAME.mjb/.npz."""
    import mujoco

    sys.path.insert(0, str(HERE))
    from hbm_mujoco.sweep.runner import build_scene

    scene = build_scene(task, {"model": model} if model else {})
    m = scene.model
    m.opt.enableflags &= ~int(mujoco.mjtEnableBit.mjENBL_ENERGY)
    if m.nflex and m.opt.solver == mujoco.mjtSolver.mjSOL_NEWTON:  # as the sweep's Warp engine does on upload
        m.opt.solver, m.opt.tolerance = mujoco.mjtSolver.mjSOL_CG, max(float(m.opt.tolerance), 1e-6)
    d = mujoco.MjData(m)
    scene.start_settled(m, d)
    sites = [m.site(scene.sites[c]).id for c in ("head_cg", "sacrum")]
    gravity, track, ctrl = [], [], []
    for _ in range(steps):
        scene.before_step(m, d)  # the loading and the belts' motors
        gravity.append(m.opt.gravity.copy())
        ctrl.append(d.ctrl.copy())
        mujoco.mj_step(m, d)
        track.append(d.site_xpos[sites].copy())
    OUT_DIR.mkdir(exist_ok=True)
    scene.start(m, d)
    name = name or task
    mujoco.mj_saveModel(m, str(OUT_DIR / f"{name}.mjb"))
    np.savez(OUT_DIR / f"{name}.npz", qpos=scene.settled_qpos, qvel=scene.settled_qvel, gravity=np.array(gravity),
             track=np.array(track), sites=np.array(sites), gravity0=m.opt.gravity.copy(), ctrl=np.array(ctrl))
    print(f"saved {OUT_DIR / name}.mjb/.npz: nflex {m.nflex}, solver {m.opt.solver}, nv {m.nv}, ngeom {m.ngeom}, ntendon {m.ntendon}, {steps} steps")


def emit(record: dict) -> None:
    print(json.dumps(record), flush=True)
    out = os.environ.get("OUT")
    if out:
        with open(Path(out) / "warp_probe.jsonl", "a") as f:
            f.write(json.dumps(record) + "\n")


def flatten_trace(trace: dict, reps: int, prefix: str = "") -> dict[str, float]:
    """MuJoCo Warp's event trace ({name: (times in ms, sub-trace)}) as {"a.b.c": us per launch}."""
    out = {}
    for name, (times, sub) in trace.items():
        out[prefix + name] = round(1e3 * sum(times) / reps, 2)
        out.update(flatten_trace(sub, reps, prefix + name + "."))
    return out


def sum_trace(a: dict, b: dict) -> dict:
    out = dict(a)
    for name, (times, sub) in b.items():
        if name in out:
            t0, s0 = out[name]
            out[name] = ([x + y for x, y in zip(t0, times)], sum_trace(s0, sub))
        else:
            out[name] = (list(times), sub)
    return out


def load_saved(task: str, solver=None):
    """The scene ``--save`` wrote as .devw/TASK.mjb/.npz: (the saved arrays, the model, its data in
    the settled state after a forward pass); ``solver`` (an mjtSolver) replaces the model's."""
    import mujoco

    saved = np.load(OUT_DIR / f"{task}.npz")
    m = mujoco.MjModel.from_binary_path(str(OUT_DIR / f"{task}.mjb"))
    if solver is not None:
        m.opt.solver = solver
    d = mujoco.MjData(m)
    d.qpos[:], d.qvel[:] = saved["qpos"], saved["qvel"]
    m.opt.gravity[:] = saved["gravity0"]
    mujoco.mj_forward(m, d)
    return saved, m, d


def probe(task: str, steps: int, worlds: list[int], trace: bool = False) -> None:
    """Replay ``steps`` (at most the saved number) in one world, then time ``worlds``."""
    import mujoco
    import warp as wp

    import mujoco_warp as mjw

    saved, m, d = load_saved(task)
    rec = {"task": task, "nv": m.nv, "ngeom": m.ngeom, "ntendon": m.ntendon, "integrator": int(m.opt.integrator),
           "solver": int(m.opt.solver), "warp": wp.config.version, "mujoco": mujoco.__version__,
           "device": str(wp.get_device())}
    try:
        from mujoco import mjx

        mjx.put_model(m, impl="warp")
        rec["mjx_put_model_warp"] = "ok"
    except Exception as e:  # the MJX front end is what the sweep engine should use: say why not
        rec["mjx_put_model_warp"] = f"{type(e).__name__}: {e}"[:300]
    t = time.perf_counter()
    mw = mjw.put_model(m)
    dw = mjw.put_data(m, d, nworld=1, nconmax=64, njmax=600)
    rec["put_s"] = round(time.perf_counter() - t, 2)
    emit(rec)

    def set_gravity(g):
        mw.opt.gravity.assign(np.asarray(g, np.float32).reshape(mw.opt.gravity.shape[0] if mw.opt.gravity.ndim else 1, 3))

    t = time.perf_counter()
    set_gravity(saved["gravity"][0])
    mjw.step(mw, dw)
    wp.synchronize()
    rec["first_step_compile_s"] = round(time.perf_counter() - t, 1)
    emit(rec)

    # replay the task's K steps in one world against the C reference
    dw = mjw.put_data(m, d, nworld=1, nconmax=64, njmax=600)
    sites = saved["sites"]
    t = time.perf_counter()
    for k in range(steps):
        set_gravity(saved["gravity"][k])
        dw.ctrl.assign(saved["ctrl"][k][None].astype(np.float32))  # the C run's belt motors, step by step
        mjw.step(mw, dw)
    wp.synchronize()
    rec["replay_single_steps_per_s"] = round(steps / (time.perf_counter() - t), 1)
    host = mujoco.MjData(m)
    mjw.get_data_into(host, m, dw)
    ref = saved["track"][steps - 1]  # C MuJoCo after the same number of steps
    diff = np.abs(host.site_xpos[sites] - ref)
    rec["replay_nan"] = bool(not np.isfinite(host.qpos).all())
    rec["replay_head_sacrum_max_diff_mm"] = round(float(diff.max()) * 1e3, 3)
    start = d.site_xpos[sites[0], 0]
    rec["replay_head_x_c_mm"] = round(float(ref[0, 0] - start) * 1e3, 3)
    rec["replay_head_x_warp_mm"] = round(float(host.site_xpos[sites[0], 0] - start) * 1e3, 3)
    emit(rec)

    for n in worlds:
        try:
            dw = mjw.put_data(m, d, nworld=n, nconmax=64, njmax=600)
            set_gravity(saved["gravity"][steps // 2])
            mjw.step(mw, dw)
            with wp.ScopedCapture() as cap:
                mjw.step(mw, dw)
            reps = 50
            wp.synchronize()
            t = time.perf_counter()
            for _ in range(reps):
                set_gravity(saved["gravity"][steps // 2])
                wp.capture_launch(cap.graph)
            wp.synchronize()
            wall = time.perf_counter() - t
            q = dw.qpos.numpy()
            emit({"task": task, "nworld": n, "env_steps_per_s": round(reps * n / wall, 1),
                  "ms_per_batch_step": round(wall / reps * 1e3, 3), "nan_worlds": int((~np.isfinite(q).all(axis=1)).sum())})
            if trace:
                from mujoco_warp._src import warp_util

                total, reps = {}, 20
                with warp_util.EventTracer(enabled=True) as tracer:
                    with wp.ScopedCapture() as cap_traced:
                        mjw.step(mw, dw)
                    for _ in range(reps):
                        set_gravity(saved["gravity"][steps // 2])
                        wp.capture_launch(cap_traced.graph)
                        wp.synchronize()
                        total = sum_trace(total, tracer.trace())
                emit({"task": task, "nworld": n, "trace_us_per_batch_step": flatten_trace(total, reps)})
        except Exception as e:
            emit({"task": task, "nworld": n, "error": f"{type(e).__name__}: {e}"[:400]})


if __name__ == "__main__":
    if sys.argv[1] == "--save":  # --save TASK STEPS [MODEL_XML NAME]: e.g. a flex conversion as frontal_sled_flex
        save(sys.argv[2], int(sys.argv[3]), *sys.argv[4:6])
    else:
        probe(sys.argv[1], int(sys.argv[2]), [int(x) for x in sys.argv[3].split(",")], trace="--trace" in sys.argv)
