"""Benchmark: wall time per simulated millisecond of each load case.

Why: the point of a MuJoCo occupant is speed (the paper's LS-DYNA model needs 54 s of CPU per
simulated ms on 10 cores; the issue's target for the frontal sled is at most 20 ms of wall time
per simulated ms on one core). What: each task is built and settled once (the settled state is
cached and not timed), then its default test phase is run through the dm_control environment,
recording every channel at every step, as `hbm-mujoco run` does; MuJoCo itself is
single-threaded here, so this is one core.

    python benchmarks/tasks.py                      # all tasks, default durations
    python benchmarks/tasks.py --tasks frontal_sled --duration-ms 50
    python benchmarks/tasks.py --tasks frontal_sled --soft-tissue flex   # deformable soft tissue
    python benchmarks/tasks.py --tasks frontal_sled --soft-tissue flex --repeat 5   # median of 5 runs
    python benchmarks/tasks.py --tasks frontal_sled --compare OLD.xml NEW.xml --repeat 3   # interleaved
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from hbm_mujoco import tasks  # noqa: E402
from hbm_mujoco.tasks.common import frozen_heap  # noqa: E402


def timed_run(env) -> tuple[float, float]:
    """One timed test phase of a built environment, stepped as ``hbm-mujoco run`` steps it (the
    reset is not timed): (wall s, simulated ms)."""
    steps = 0
    with frozen_heap():
        ts = env.reset()
        t1 = time.perf_counter()
        while not ts.last():
            ts = env.step(np.zeros(0))
            steps += 1
        wall = time.perf_counter() - t1
    return wall, steps * env.physics.model.opt.timestep * 1e3


def compare(name: str, models: list[Path], rounds: int, duration_ms: float | None, cache: Path) -> None:
    """The same task on several models, their timed runs interleaved round by round (on a shared
    machine whose speed drifts by tens of percent, only runs made in the same minutes compare):
    each model's median and its ratio to the first model's, round by round."""
    options = {"cache_dir": cache, **({"duration_ms": duration_ms} if duration_ms is not None else {})}
    envs = [tasks.load(name, model=mdl, **options) for mdl in models]
    per = np.array([[w * 1e3 / ms for w, ms in map(timed_run, envs)] for _ in range(rounds)])
    for j, mdl in enumerate(models):
        ratio = per[:, j] / per[:, 0]
        print(f"{name} {mdl}: median {np.median(per[:, j]):.2f} ms wall per simulated ms (runs "
              f"{per[:, j].min():.2f}-{per[:, j].max():.2f}); against the first model, round by round "
              f"{ratio.min():.2f}-{ratio.max():.2f}")


def measure(name: str, duration_ms: float | None, cache: Path, model: Path | None = None, repeat: int = 1) -> dict:
    """Build and settle once, then run the test phase ``repeat`` times (reset in between): the
    figure is the median of the runs, with the fastest and slowest (on a shared machine the same
    run's time varies by up to ~60 %)."""
    options = {"cache_dir": cache}
    if model is not None:
        options["model"] = model
    if duration_ms is not None:
        options["duration_ms"] = duration_ms
    t0 = time.perf_counter()
    env = tasks.load(name, **options)
    build = time.perf_counter() - t0
    walls = [timed_run(env) for _ in range(repeat)]
    sim_ms = walls[0][1]
    walls = [w for w, _ in walls]
    per = [w * 1e3 / sim_ms for w in walls]
    return {"task": name, "simulated_ms": round(sim_ms, 3), "wall_s": round(float(np.median(walls)), 3),
            "wall_ms_per_sim_ms": round(float(np.median(per)), 2), "runs_ms_per_sim_ms": [round(x, 2) for x in per],
            "build_and_settle_s": round(build, 2), "timestep_ms": env.physics.model.opt.timestep * 1e3,
            "nv": int(env.physics.model.nv), "nflex": int(env.physics.model.nflex)}


def reference_workload_ms() -> float:
    """Wall ms per step of a fixed model (a 120-link chain with one tendon spring a joint, discrete
    integrator): the same C work on every run, so figures of different runs (or machines, or a
    shared machine at different times) can be put side by side. Best of 3."""
    import mujoco

    bodies = "".join(f'<body pos="0 0 0.1"><joint name="j{i}" axis="0 1 0"/><geom size="0.02 0.05" type="capsule" '
                     f'contype="0" conaffinity="0"/>' for i in range(120)) + "</body>" * 120
    springs = "".join(f'<fixed stiffness="10" springlength="0 0"><joint joint="j{i}" coef="1"/></fixed>' for i in range(120))
    m = mujoco.MjModel.from_xml_string(f'<mujoco><option timestep="1e-4" integrator="discrete"/><worldbody>{bodies}'
                                       f'</worldbody><tendon>{springs}</tendon></mujoco>')
    d = mujoco.MjData(m)
    d.qpos[:] = 0.1
    best = float("inf")
    for _ in range(3):
        t = time.perf_counter()
        for _ in range(1000):
            mujoco.mj_step(m, d)
        best = min(best, (time.perf_counter() - t))
    return best  # s per 1000 steps = ms per step


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tasks", nargs="*", default=list(tasks.TASKS))
    ap.add_argument("--duration-ms", type=float)
    ap.add_argument("--json", type=Path)
    ap.add_argument("--repeat", type=int, default=1, help="timed runs of each test phase (median reported; default 1)")
    ap.add_argument("--compare", nargs="+", type=Path, metavar="MJCF",
                    help="time the tasks on these models, runs interleaved (--repeat rounds), and stop")
    ap.add_argument("--soft-tissue", choices=("lumped", "flex"), default="lumped",
                    help="lumped: the embedded mjcf/; flex: the embedded deck converted with assets.FLEX_CONVERSION")
    args = ap.parse_args()
    if args.compare:
        with tempfile.TemporaryDirectory() as cache:
            for name in args.tasks:
                compare(name, args.compare, max(1, args.repeat), args.duration_ms, Path(cache))
        print(f"reference workload (fixed 120-link chain, discrete): {reference_workload_ms():.3f} ms/step")
        return
    rows = []
    ref_before = reference_workload_ms()
    with tempfile.TemporaryDirectory() as cache:
        model = None
        if args.soft_tissue == "flex":
            from hbm_mujoco.assets import DECK_DIR, FLEX_CONVERSION
            from hbm_mujoco.convert import convert

            model = convert(DECK_DIR / "run_HBMMJ_F50.key", Path(cache) / "flex", name="hbm_f50_flex",
                            **FLEX_CONVERSION).xml
        for name in args.tasks:
            rows.append(measure(name, args.duration_ms, Path(cache), model, max(1, args.repeat)))
            r = rows[-1]
            runs = f"; runs {min(r['runs_ms_per_sim_ms'])}-{max(r['runs_ms_per_sim_ms'])}" if args.repeat > 1 else ""
            print(f"{r['task']:14s} {r['simulated_ms']:8.1f} ms simulated in {r['wall_s']:7.2f} s: "
                  f"{r['wall_ms_per_sim_ms']:6.2f} ms wall per simulated ms (nv {r['nv']}, {r['nflex']} flex, "
                  f"dt {r['timestep_ms']} ms; build + settle {r['build_and_settle_s']} s{runs})")
    cpu = next((ln.split(":", 1)[1].strip() for ln in open("/proc/cpuinfo") if ln.startswith("model name")), "?") \
        if Path("/proc/cpuinfo").exists() else platform.processor()
    machine = f"{platform.platform()}, Python {platform.python_version()}, {os.cpu_count()} CPUs ({cpu})"
    frontal = next((r for r in rows if r["task"] == "frontal_sled"), None)
    if frontal:
        print(f"frontal_sled target <= 20 ms wall per simulated ms ({args.soft_tissue} soft tissue): "
              f"{'met' if frontal['wall_ms_per_sim_ms'] <= 20 else 'MISSED'}")
    ref_after = reference_workload_ms()
    print(f"machine: {machine}")
    print(f"reference workload (fixed 120-link chain, discrete): {ref_before:.3f} ms/step before, {ref_after:.3f} after "
          "(compare runs by this: the same code on a shared machine varies with it)")
    if args.json:
        args.json.write_text(json.dumps({"machine": machine, "rows": rows, "reference_ms_per_step":
                                         [round(ref_before, 4), round(ref_after, 4)]}, indent=1))


if __name__ == "__main__":
    main()
