"""Benchmark: variants per second of a frontal-sled sweep on this machine's CPU.

Why: issue 7 sweeps hundreds of variants of the 150 ms frontal sled; on CPU the engine is
``mujoco.batch.Batch`` (C, float64, threaded over the variants). The figure to beat is the
trivial parallelisation: one single C run's speed times the number of cores.

What: N variants (Latin hypercube over neck and lumbar joint-law stiffness, belt stiffness,
seat friction and pulse scale) of ``frontal_sled`` at ``--duration-ms`` (150), settled state
from the cache (built once, not timed), through ``hbm_mujoco.sweep.run_sweep`` (rows written as
in a real sweep). Then one of the variants alone through the task's own dm_control
environment (the single C run, engine ``serial``), timed, and compared with its batch row
(peak head X displacement: the issue's 1% criterion).

The same single run is also timed with every core busy (one copy per core, forked processes at
once): ``single_run_speed_x_cores`` assumes a core runs as fast when its neighbours work, and
on shared-cache or SMT machines it does not. ``batch_over_concurrent_singles`` compares the batch
with what the machine's cores give when all of them run single runs.

    python benchmarks/sweep.py --n 8
    python benchmarks/sweep.py --n 16 --threads 2 --chunk 16
    python benchmarks/sweep.py --engine warp --n 1024 --chunk 1024 [--timestep 5e-4]   # GPU machine
    python benchmarks/sweep.py --engine warp --n 1024 --chunk 1024 --no-single --repeat 2 [--law-tendons]

``--repeat 2`` runs the sweep twice in one process: the second run has every GPU kernel
compiled, the steady state of a user's later sweeps (Warp also caches kernels on disk). Each
chunk's ``chunks`` entry gives the Warp engine's phases (setup, compile and capture, stepping,
sampling, s) and how it ran the joint laws (``tables``: sweep/law_tables.py; ``--law-tendons``
keeps the converter's tendons, for comparison).
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import os
import platform
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

STUDY = """
[study]
task = "frontal_sled"
duration_ms = {duration}
design = "lhs"
n = {n}
seed = 7
[parameters.neck_k]
kind = "joint_stiffness"
region = "neck"
low = 0.5
high = 1.5
[parameters.lumbar_k]
kind = "joint_stiffness"
region = "lumbar"
low = 0.5
high = 1.5
[parameters.belt_k]
kind = "belt_stiffness"
low = 0.8
high = 1.2
[parameters.seat_mu]
kind = "friction"
match = ["seat_pan"]
low = 0.4
high = 0.9
[parameters.pulse]
kind = "pulse_scale"
low = 0.9
high = 1.1
{options}"""


def cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


_FORKED_RUN = None  # the single run the forked processes of concurrent_single_runs call


def _timed(_):
    t0 = time.perf_counter()
    _FORKED_RUN()
    return time.perf_counter() - t0


def concurrent_single_runs(run, copies: int) -> list[float]:
    """Wall (s) of each of ``copies`` single runs started at once in forked processes."""
    global _FORKED_RUN
    _FORKED_RUN = run
    with multiprocessing.get_context("fork").Pool(copies) as pool:
        return pool.map(_timed, range(copies), chunksize=1)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=8, help="variants (default 8)")
    ap.add_argument("--duration-ms", type=float, default=150.0)
    ap.add_argument("--threads", type=int, default=0, help="batch threads (0: all cores)")
    ap.add_argument("--chunk", type=int, default=16)
    ap.add_argument("--cache-dir", type=Path, default=None, help="settle cache (default ~/.cache/hbm-mujoco)")
    ap.add_argument("--no-single", action="store_true", help="skip the single-run comparison")
    ap.add_argument("--engine", default="auto", help="auto, batch, warp, serial (default auto: warp on a GPU)")
    ap.add_argument("--timestep", type=float, default=None,
                    help="physics step (s) as a [study.options] entry (default: the task's 1e-4; docs/sweep.md)")
    ap.add_argument("--soft-tissue", choices=("lumped", "flex"), default="lumped",
                    help="lumped: the embedded mjcf/; flex: the embedded deck converted with assets.FLEX_CONVERSION")
    ap.add_argument("--repeat", type=int, default=1,
                    help="run the sweep N times in one process (the first compiles the GPU kernels)")
    ap.add_argument("--law-tendons", action="store_true",
                    help="warp engine: keep the joint laws as tendons (default: per-joint tables, law_tables)")
    ap.add_argument("--warp-solver", choices=("CG", "Newton"), default="CG", help="warp engine's solver (default CG)")
    ap.add_argument("--warp-tolerance", type=float, default=None, help="warp engine's solver tolerance")
    ap.add_argument("--warp-iterations", type=int, default=None, help="warp engine's solver iteration cap")
    ap.add_argument("--no-progress", action="store_true",
                    help="no progress bar (keeps a remote run's log short)")
    args = ap.parse_args()
    from hbm_mujoco.sweep import engines
    from hbm_mujoco.sweep.warp_engine import WarpEngine

    engines._warp = lambda allow_cpu=False: WarpEngine(
        allow_cpu=allow_cpu, law_tables=not args.law_tendons, solver=args.warp_solver,
        tolerance=args.warp_tolerance, iterations=args.warp_iterations)

    from hbm_mujoco import sweep
    from hbm_mujoco.sweep.runner import _run_group, build_scene
    import tomllib

    options = {}
    if args.timestep:
        options["timestep"] = args.timestep
    if args.soft_tissue == "flex":
        from hbm_mujoco.assets import DECK_DIR, FLEX_CONVERSION
        from hbm_mujoco.convert import convert

        flex_dir = Path(tempfile.mkdtemp(prefix="hbm-flex-"))
        options["model"] = str(convert(DECK_DIR / "run_HBMMJ_F50.key", flex_dir, name="hbm_f50_flex",
                                       **FLEX_CONVERSION).xml)
    table = "[study.options]\n" + "".join(f"{k} = {v!r}\n" for k, v in options.items()) if options else ""
    study = sweep.parse_study(tomllib.loads(STUDY.format(duration=args.duration_ms, n=args.n, options=table)),
                              "<benchmark>")
    cores = os.cpu_count() or 1
    load0 = os.getloadavg()[0]
    t0 = time.perf_counter()
    scene = build_scene("frontal_sled", study.task_options(), args.cache_dir)
    build_s = time.perf_counter() - t0
    vs = sweep.make_variants(study, sweep.sample(study))[:1]

    def single_run():
        return [r for part in _run_group(study, study.task_options(), vs, "serial", 1, args.cache_dir, 1, scene=scene)
                for r in part]

    if not args.no_single:
        t0 = time.perf_counter()
        single_run()
        single_before = time.perf_counter() - t0
    walls, chunks = [], []
    for _ in range(max(1, args.repeat)):
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            summary = sweep.run_sweep(study, Path(tmp) / "sweep", cache_dir=args.cache_dir, chunk=args.chunk,
                                      nthread=args.threads, progress=not args.no_progress, engine=args.engine)
            walls.append(time.perf_counter() - t0)
            chunks.append(summary.get("chunks", []))
            df = sweep.read_results(Path(tmp) / "sweep")
    wall = walls[-1]  # the last run: kernels compiled and cached
    out = {"machine": f"{cpu_model()}, {cores} cores",
           "load_average_at_start": load0, "variants": args.n, "duration_ms": args.duration_ms,
           "timestep_s": study.task_options().get("timestep", "task default"),
           "engine": summary["engines"], "ok": summary["ok"], "failed": summary["failed"],
           "scene_build_s": round(build_s, 2), "sweep_wall_s": round(wall, 2),
           "variants_per_s": round(args.n / wall, 4), "variants_per_min": round(60 * args.n / wall, 1),
           "sweep_walls_s": [round(w, 2) for w in walls],
           # the engines' own time (from the cached settled state, as the single run below): the
           # sweep's wall also holds its fixed costs (building the scene once, writing the rows)
           "engine_s": round(sum(c.get("run_s", 0.0) for c in chunks[-1]), 2),
           "chunks": [[{k: (float(f"{v:.4g}") if isinstance(v, float) else v) for k, v in c.items()} for c in run]
                      for run in chunks]}
    if not args.no_single:
        # the single run of variant 0 before and after the sweep (the machine may be shared: the mean of both)
        single_s = [single_before]
        t0 = time.perf_counter()
        rows = single_run()
        single_s.append(time.perf_counter() - t0)
        single = sum(single_s) / 2
        out["single_run_walls_s"] = [round(x, 2) for x in single_s]
        busy = concurrent_single_runs(single_run, cores)
        out["single_run_walls_all_cores_busy_s"] = [round(x, 2) for x in busy]
        out["load_average_at_end"] = os.getloadavg()[0]
        batch_head = float(df.loc[df["variant"] == 0, "head_cg_x_m_peak"].iloc[0])
        single_head = float(rows[0]["head_cg_x_m_peak"])
        engine_rate = args.n / out["engine_s"] if out["engine_s"] > 0 else float("nan")
        out.update({"single_run_wall_s": round(single, 2), "single_runs_per_s": round(1 / single, 4),
                    "single_run_speed_x_cores": round(cores / single, 4),
                    "batch_over_single_x_cores": round((args.n / wall) / (cores / single), 3),
                    "engine_over_single_x_cores": round(engine_rate / (cores / single), 3),
                    "single_speed_all_cores_busy_over_alone": round(single / (sum(busy) / len(busy)), 3),
                    "batch_over_concurrent_singles": round((args.n / wall) / (cores / (sum(busy) / len(busy))), 3),
                    "head_x_peak_batch_m": batch_head, "head_x_peak_single_m": single_head,
                    "head_x_rel_diff": abs(batch_head / single_head - 1)})
    print(json.dumps(out, indent=1))
    print(f"{args.n} variants of {args.duration_ms:g} ms frontal_sled: {wall:.1f} s, {args.n / wall:.3f} variants/s "
          f"on {out['machine']}")
    if not args.no_single:
        print(f"single C run {out['single_run_wall_s']} s -> x {cores} cores = {out['single_run_speed_x_cores']:.3f} "
              f"variants/s; batch / that = {out['batch_over_single_x_cores']} (sweep wall), "
              f"{out['engine_over_single_x_cores']} (engine time {out['engine_s']} s); head X batch vs single "
              f"{out['head_x_rel_diff']:.2e}")
        print(f"the same single run with all {cores} cores busy (one copy each): {out['single_run_walls_all_cores_busy_s']} s, "
              f"{out['single_speed_all_cores_busy_over_alone']} of its speed alone; batch / {cores} such runs = "
              f"{out['batch_over_concurrent_singles']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
