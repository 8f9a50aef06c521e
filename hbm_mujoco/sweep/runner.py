"""Run a study: variants grouped by task options, chunked through an engine, rows written as
they finish; interrupted or failed sweeps keep their rows and continue with ``resume``."""

from __future__ import annotations

import csv
import importlib.util
import json
import math
import os
import shutil
import sys
import time
from pathlib import Path

import numpy as np

from .engines import Outcome, choose_engine, nsteps
from .study import Study, StudyError, load_study, sample
from .rating import load_references, rate, rating_columns
from .variants import Variant, loading_params, make_variants, model_params, resolve_edits

FIXED = ["variant", "settle", "engine", "status", "failure_reason", "failure_time_ms", "failure_at", "wall_s"]


_SCENES: dict = {}  # the last scenes built in this process (engines never modify a scene)
_SCENES_KEPT = 2


def build_scene(task: str, options: dict, cache_dir=None):
    """The task's scene for these options (built and settled, or from the settle cache)."""
    from hbm_mujoco import tasks

    opts = dict(options)
    if cache_dir is not None:
        opts["cache_dir"] = str(cache_dir)
    key = (task, repr(sorted(opts.items())))
    if key not in _SCENES:
        while len(_SCENES) >= _SCENES_KEPT:
            _SCENES.pop(next(iter(_SCENES)))
        _SCENES[key] = tasks.load(task, **opts).task.scene
    return _SCENES[key]


def _jsonable(x):
    if isinstance(x, float) and not math.isfinite(x):
        return None
    if isinstance(x, dict):
        return {k: _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    return x


def settle_digest(scene) -> str:
    from hbm_mujoco.tasks.common import settle_cache_path

    return settle_cache_path(Path("."), scene.settle_key()).stem.removeprefix("settled-")


def channel_names(scene) -> list[str]:
    """The channels of a scene, in the order of its channel_values."""
    import copy

    import mujoco

    m = copy.copy(scene.model)
    d = mujoco.MjData(m)
    sv = copy.copy(scene)
    sv.start_settled(m, d)
    sv.reference(m, d)
    return list(sv.channel_values(m, d))


def columns(study: Study, channels: list[str], refs: dict | None = None) -> list[str]:
    cols = FIXED[:2] + study.names + FIXED[2:]
    if refs:
        cols += rating_columns(refs, channels, bool(study.corridors.get("iso", False)))
    for c in channels:
        cols += [f"{c}_peak", f"{c}_t_peak_ms"]
    return cols


def outcome_row(o: Outcome, v: Variant, settle: str, engine: str) -> dict:
    row = {"variant": v.id, "settle": settle, **v.values, "engine": engine,
           "status": "ok" if o.failure is None else "failed", "failure_reason": o.failure or "",
           "failure_time_ms": "" if o.failure_time is None else round(o.failure_time * 1e3, 4),
           "failure_at": o.failure_at or "", "wall_s": round(o.wall_s, 4)}
    for c, val in o.peaks.items():
        row[f"{c}_peak"] = val
        row[f"{c}_t_peak_ms"] = o.t_peaks[c] * 1e3
    return row


class ResultWriter:
    """``results.csv`` appended row by row (flushed); ``results.parquet`` and ``failures.json``
    rewritten from it after every chunk (last row per variant wins)."""

    def __init__(self, out: Path, cols: list[str]):
        self.out = out
        self.csv_path = out / "results.csv"
        if self.csv_path.is_file() and self.csv_path.stat().st_size:
            with open(self.csv_path, newline="") as f:
                cols = next(csv.reader(f))
            self.f = open(self.csv_path, "a", newline="")
        else:
            self.f = open(self.csv_path, "w", newline="")
            csv.writer(self.f).writerow(cols)
        self.cols = cols
        self.w = csv.DictWriter(self.f, fieldnames=cols, extrasaction="ignore")

    def add(self, rows: list[dict]) -> None:
        for r in rows:
            self.w.writerow(r)
        self.f.flush()
        os.fsync(self.f.fileno())
        self.refresh()

    def refresh(self) -> None:
        df = read_results(self.out, latest=True)
        tmp = self.out / "results.parquet.tmp"
        df.to_parquet(tmp, index=False)
        os.replace(tmp, self.out / "results.parquet")
        failed = df[df["status"] != "ok"]
        fails = [{"variant": int(r.variant), "reason": r.failure_reason, "time_ms": r.failure_time_ms,
                  "at": r.failure_at} for r in failed.itertuples()]
        (self.out / "failures.json").write_text(json.dumps(_jsonable(fails), indent=1, default=str) + "\n")

    def close(self) -> None:
        self.f.close()


def read_results(out: Path, latest: bool = True):
    import pandas as pd

    path = Path(out) / "results.csv"
    if not path.is_file():
        return pd.DataFrame(columns=FIXED)
    df = pd.read_csv(path, dtype={"failure_reason": str, "failure_at": str, "settle": str, "engine": str,
                                  "status": str})
    df["failure_reason"] = df["failure_reason"].fillna("")
    df["failure_at"] = df["failure_at"].fillna("")
    if latest and len(df):
        df = df.drop_duplicates("variant", keep="last").sort_values("variant").reset_index(drop=True)
    return df


def _save_design(out: Path, study: Study, variants: list[Variant]) -> None:
    with open(out / "design.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["variant"] + study.names)
        for v in variants:
            w.writerow([v.id] + [repr(v.values[n]) for n in study.names])


def _load_design(out: Path, study: Study) -> list[Variant]:
    with open(out / "design.csv", newline="") as f:
        rows = list(csv.reader(f))
    names = rows[0][1:]
    if names != study.names:
        raise StudyError(f"{out}/design.csv has parameters {names}, the study {study.names}")
    X = np.array([[float(x) for x in r[1:]] for r in rows[1:]], float).reshape(-1, len(names))
    vs = make_variants(study, X)
    for v, r in zip(vs, rows[1:]):
        v.id = int(r[0])
    return vs


def prepare(study: Study, out: Path, resume: bool) -> list[Variant]:
    """Create (or, resuming, check and reopen) the sweep folder; all variants of the design."""
    out.mkdir(parents=True, exist_ok=True)
    meta_path = out / "sweep.json"
    if meta_path.is_file():
        meta = json.loads(meta_path.read_text())
        if not resume:
            raise StudyError(f"{out} holds a sweep already: pass --resume to continue it, or choose another --out")
        if meta.get("digest") != study.digest():
            raise StudyError(f"{out} holds a sweep of another study (digest {meta.get('digest')} != {study.digest()})")
        return _load_design(out, study)
    variants = make_variants(study, sample(study))
    _save_design(out, study, variants)
    if study.source and Path(study.source).is_file():
        shutil.copyfile(study.source, out / "study.toml")
    rating = "none: no [corridors]" if not study.corridors else (
        "skipped: hbm_mujoco.rating does not exist" if importlib.util.find_spec("hbm_mujoco.rating") is None
        else f"CORA{' and ISO/TS 18571' if study.corridors.get('iso') else ''} against {study.corridors}")
    meta = {"digest": study.digest(), "task": study.task, "design": study.design, "n": study.n,
            "variants": len(variants), "parameters": study.names, "outputs": study.outputs, "rating": rating,
            "study": _study_dict(study)}
    meta_path.write_text(json.dumps(_jsonable(meta), indent=1, default=str) + "\n")
    return variants


def _study_dict(study: Study) -> dict:
    from dataclasses import asdict
    return asdict(study)


def _study_from_dict(d: dict) -> Study:
    from .study import Parameter
    d = dict(d)
    d["parameters"] = [Parameter(**p) for p in d["parameters"]]
    return Study(**d)


def _run_group(study: Study, opts: dict, variants: list[Variant], engine_name: str, nthread: int, cache_dir,
               chunk: int, progress=None, scene=None, chunk_log: list | None = None):
    """Run the variants of one task-option group; yields (rows) per chunk. ``chunk_log`` gets
    what the engine reports of each chunk (its ``last_run``: representation, phase timings)."""
    if scene is None:
        scene = build_scene(study.task, opts, cache_dir)
    edits = {p.name: resolve_edits(p, scene.model) for p in model_params(study)}
    engine = choose_engine(engine_name, scene, nthread, edits)
    loading = loading_params(study)
    settle = settle_digest(scene)
    n = nsteps(scene.cfg.duration_ms * 1e-3, float(scene.model.opt.timestep))
    refs = load_references(study)
    iso = bool(study.corridors.get("iso", False))
    names = channel_names(scene)
    record = tuple(ch for ch in refs if ch in names)
    for k in range(0, len(variants), chunk):
        part = variants[k:k + chunk]
        good = [v for v in part if all(math.isfinite(x) for x in v.values.values())]
        bad = [v for v in part if v not in good]
        outs = engine.run(scene, good, edits, loading, n, progress, record=record) if good else []
        if chunk_log is not None and good:
            chunk_log.append({"engine": engine.name, "variants": len(good), **getattr(engine, "last_run", {})})
        rows = [{**outcome_row(o, v, settle, engine.name), **rate(o, refs, iso)} for o, v in zip(outs, good)]
        for v in bad:
            rows.append(outcome_row(Outcome(v.id, failure="t = 0.00 ms: non-finite parameter value", failure_time=0.0),
                                    v, settle, engine.name))
            if progress is not None:
                progress(1.0)
        yield rows


def _remote_group(study_d: dict, opts: dict, variants: list[dict], engine_name: str, nthread: int, cache_dir,
                  chunk: int) -> list[dict]:
    study = _study_from_dict(study_d)
    vs = [Variant(**v) for v in variants]
    rows = []
    for r in _run_group(study, opts, vs, engine_name, nthread, cache_dir, chunk):
        rows += r
    return rows


def run_sweep(study: Study | str | Path, out: str | Path, *, engine: str | None = None, resume: bool = False,
              retry_failed: bool = False, ray_address: str | None = None, cache_dir=None, chunk: int | None = None,
              nthread: int | None = None, progress: bool = True, max_variants: int | None = None) -> dict:
    """Run every pending variant of ``study`` into ``out``; returns a summary dict.

    ``max_variants`` stops after that many variants (for tests of ``resume``)."""
    if not isinstance(study, Study):
        study = load_study(study)
    out = Path(out)
    engine = engine or study.engine
    chunk = int(chunk or study.chunk)
    nthread = study.nthread if nthread is None else nthread
    variants = prepare(study, out, resume)
    done = read_results(out)
    skip = set(done["variant"][done["status"] == "ok"]) if retry_failed else set(done["variant"])
    pending = [v for v in variants if v.id not in skip]
    if max_variants is not None:
        pending = pending[:max_variants]
    groups: dict[tuple, list[Variant]] = {}
    for v in pending:
        groups.setdefault(v.group_key(), []).append(v)
    t0 = time.perf_counter()
    writer = None
    from tqdm import tqdm

    bar = tqdm(total=len(pending), unit="variant", disable=not progress, smoothing=0.1, file=sys.stderr,
               bar_format="{l_bar}{bar}| {n:.1f}/{total} [{elapsed}<{remaining}, {rate_noinv_fmt}]")
    ndone = 0
    interrupted = False
    chunk_log: list[dict] = []

    def partial(x: float) -> None:  # fractions of a chunk, as the engine steps
        bar.update(min(x, max(0.0, bar.total - bar.n - 1e-6)))

    try:
        for key, vs in groups.items():
            if writer is None:
                scene = build_scene(study.task, dict(key), cache_dir)
                writer = ResultWriter(out, columns(study, channel_names(scene), load_references(study)))
                first = scene
            else:
                first = None
            if ray_address is not None:
                break
            for rows in _run_group(study, dict(key), vs, engine, nthread, cache_dir, chunk, partial, scene=first,
                                   chunk_log=chunk_log):
                writer.add(rows)
                ndone += len(rows)
                bar.n = ndone
                bar.refresh()
        if ray_address is not None and groups:
            ndone = _run_ray(study, groups, engine, nthread, cache_dir, chunk, writer, bar, ray_address)
    except KeyboardInterrupt:
        interrupted = True
    finally:
        bar.close()
        if writer is not None:
            writer.close()
    wall = time.perf_counter() - t0
    df = read_results(out)
    summary = {"out": str(out), "variants": len(variants), "ran": ndone, "pending": len(variants) - len(df),
               "ok": int((df["status"] == "ok").sum()) if len(df) else 0,
               "failed": int((df["status"] != "ok").sum()) if len(df) else 0,
               "groups": len(groups), "wall_s": round(wall, 3),
               "variants_per_s": round(ndone / wall, 4) if wall > 0 and ndone else 0.0,
               "engines": sorted(set(df["engine"])) if len(df) else [], "interrupted": interrupted,
               "chunks": chunk_log}
    meta = json.loads((out / "sweep.json").read_text())
    meta.setdefault("runs", []).append(summary)
    (out / "sweep.json").write_text(json.dumps(_jsonable(meta), indent=1, default=str) + "\n")
    if interrupted:
        raise KeyboardInterrupt(f"sweep interrupted: {summary['ok'] + summary['failed']} rows kept in {out}; "
                                "continue with --resume")
    return summary


def _run_ray(study, groups, engine, nthread, cache_dir, chunk, writer, bar, address) -> int:
    """Spread chunks over a Ray cluster (``address`` = "local" starts a local instance)."""
    try:
        import ray
    except ImportError:
        raise RuntimeError("--ray needs the ray package: pip install 'ray==2.61.0'") from None
    from dataclasses import asdict

    started = not ray.is_initialized()
    if started:
        ray.init(address=None if address == "local" else address, include_dashboard=False,
                 log_to_driver=False, ignore_reinit_error=True)
    remote = ray.remote(_remote_group)
    study_d = _study_dict(study)
    futures = {}
    for key, vs in groups.items():
        for k in range(0, len(vs), chunk):
            part = vs[k:k + chunk]
            f = remote.options(num_cpus=max(1, nthread or 1)).remote(
                study_d, dict(key), [asdict(v) for v in part], engine, nthread, cache_dir, chunk)
            futures[f] = len(part)
    n = 0
    try:
        pending = list(futures)
        while pending:
            ready, pending = ray.wait(pending, num_returns=1)
            for f in ready:
                rows = ray.get(f)
                writer.add(rows)
                bar.update(futures[f])
                n += len(rows)
    finally:
        if started:
            ray.shutdown()
    return n
