"""Scale: the time and peak memory of every command that walks a store, on stores of growing
size, and how they grow (targets: time exponent <= 1.1, memory exponent ~0; the labeling app's
actions p90 <= 50 ms server-side at every size, judged on CPU time).

    python benchmarks/bench_scale.py                          # make bench: 30 and 120 frames (a few minutes)
    python benchmarks/bench_scale.py --sizes 250 1000 4000 --cache DIR --skip predict   # by hand: ~40 min
                                                   # on a shared 2-core machine, the 1 GB of stores made first
    python benchmarks/bench_scale.py --join A.json B.json     # runs saved with --save, reported together
    python benchmarks/bench_scale.py --sizes 60 600 --only export export-w   # the export target

Stores (generated once into ``--cache``, default ``runs/bench_scale``, git-ignored, and reused):
``base.h5`` is ``--base-animals`` synthetic pig heads (``annotator synth``'s generator: two
512x424 Kinect frames per animal, two ears each, references, and a simulated annotator's rounds
1 and 2); a store of N frames repeats those frames under new ids and groups (animal ``s00042``
is base animal 42 mod B), with their ROIs, references and both rounds' labels, because
generating thousands of distinct frames takes hours and the commands' work does not depend on
what the frames show. A tiny default-shape network (``export`` + ``train --epochs 1`` on the
base store) serves predict, suggest, report and review.

Each command runs in a fresh child process that first imports what the command needs, then
times the call of the CLI function (the parse-free part of ``annotator CMD``) or API, so
interpreter start and imports stay out of the growth; peak RSS is the child's (``ru_maxrss``),
and for ``--workers`` runs the largest worker's too. Commands that write get a working copy
(label files copied, frame files hard-linked: they are immutable). ``recover`` rebuilds a
copy whose label file was damaged (one byte flipped). The growth exponent between two sizes
is log(t2/t1) / log(n2/n1) (1 = linear); ``app`` starts the labeling app (prefetch on, as
``serve``) with a websocket client in its own process and records server-side times.

Every figure is judged on CPU time (user + system), the wall time is reported beside it: on a
machine whose two cores are shared with other jobs, wall time measures the wait for a core as
much as the command (a 600-frame export got 60 % of a core). For the app that is the CPU time
of the thread that runs each action (``time.thread_time`` of the app's worker, p90 of each
action); its wall p90 adds the wait for a core and, for a jump, for a neighbour frame the
prefetch thread is reading. A time exponent is judged only where the smaller size ran
>= 0.5 s CPU (fixed costs dominate below). ``--join`` reports on saved runs (``--save``, or
the ``.partial.json`` it writes after each command) together, e.g. the sizes run at
different times; every result keeps its UTC time and the load averages before and after it.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import math
import os
import resource
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from _common import machine, rss_mib  # benchmarks/ is the script's folder, first on sys.path

REPO = Path(__file__).resolve().parent.parent
TIME_EXPONENT_MAX = 1.1
# "~0": the peak beyond the label states a command must hold (see label_state_mib) may grow by
# at most n^0.1 (15 % over a 4x larger store); without `info` to size the state, the raw peak
# by at most n^0.25 (the state itself grows)
RSS_EXPONENT_MAX = 0.1
RAW_RSS_EXPONENT_MAX = 0.25
APP_P90_MS = 50.0
MIN_JUDGED_CPU_S = 0.5  # a time exponent is judged only where the smaller size took this long
ANNOTATOR, MODEL = "sim-expert", "bench"

# name -> (kind, imports to warm first); kinds are run by child()
COMMANDS: dict[str, tuple[str, tuple[str, ...]]] = {
    "info": ("cli", ("annotator.cli.store_cmds", "annotator.store")),
    "export": ("cli", ("annotator.cli.model_cmds", "annotator.model.export", "h5py", "multiprocessing.pool")),
    "export-w": ("cli", ("annotator.cli.model_cmds", "annotator.model.export", "h5py", "multiprocessing.pool")),
    "export-labels": ("cli", ("annotator.cli.store_cmds", "annotator.store.row_export")),
    "predict": ("cli", ("annotator.cli.detect_cmds", "annotator.model.predict", "annotator.model.train", "torch", "tqdm")),
    "predict-w": ("cli", ("annotator.cli.detect_cmds", "annotator.model.predict", "annotator.model.train", "torch", "tqdm")),
    "suggest": ("api", ("annotator.model.suggest", "annotator.model.train", "torch")),
    "agreement": ("cli", ("annotator.cli.report_cmds", "annotator.compare", "annotator.figures")),
    "report": ("cli", ("annotator.cli.report_cmds", "annotator.report", "annotator.figures", "matplotlib.pyplot")),
    "review": ("api", ("annotator.app.review_data", "annotator.figures", "matplotlib.pyplot")),
    "merge": ("cli", ("annotator.cli.store_cmds", "annotator.store.merge")),
    "recover": ("cli", ("annotator.cli.store_cmds", "annotator.store.recover")),
    "app": ("app", ("annotator.app.labeling", "annotator._viser_client", "viser")),
}


# ---------------------------------------------------------------- the stores


def store_files(path: Path) -> list[Path]:
    from annotator.store.layout import StorePaths

    p = StorePaths(path)
    return [q for q in (p.label, p.journal, p.prev, p.journal_prev) if q.exists()]


def work_copy(src: Path, dst_dir: Path) -> Path:
    """A copy of store ``src`` in ``dst_dir`` (same name): label files copied, frames hard-linked."""
    from annotator.store.layout import StorePaths

    if dst_dir.exists():
        shutil.rmtree(dst_dir)
    dst_dir.mkdir(parents=True)
    dst = dst_dir / src.name
    for f in store_files(src):
        shutil.copy2(f, dst_dir / f.name)
    frames_src, frames_dst = StorePaths(src).frames, StorePaths(dst).frames
    frames_dst.mkdir()
    for f in frames_src.iterdir():
        os.link(f, frames_dst / f.name)
    return dst


def build_base(cache: Path, animals: int) -> Path:
    from annotator.synth.annotators import SimAnnotator
    from annotator.synth.dataset import write_dataset

    path = cache / f"base-{animals}.h5"
    if not path.exists():
        print(f"generating {animals} synthetic animals into {path}", file=sys.stderr, flush=True)
        tmp = cache / f"base-{animals}.tmp" / path.name
        tmp.parent.mkdir(parents=True, exist_ok=True)
        write_dataset(tmp, animals, seed=27, annotators=[SimAnnotator(ANNOTATOR, 1), SimAnnotator(ANNOTATOR, 2)],
                      progress=False, overwrite=True)
        for f in tmp.parent.iterdir():
            os.replace(f, cache / f.name)
        tmp.parent.rmdir()
    return path


def build_store(cache: Path, base: Path, n_frames: int) -> Path:
    """A store of ``n_frames`` frames repeating the base store's animals (see the module docstring)."""
    from annotator.store import LabelStore

    path = cache / f"scale-{base.stem}-{n_frames}.h5"
    if path.exists():
        return path
    print(f"building {path} ({n_frames} frames)", file=sys.stderr, flush=True)
    tmp = cache / (path.stem + ".tmp") / path.name
    if tmp.parent.exists():
        shutil.rmtree(tmp.parent)
    tmp.parent.mkdir(parents=True)
    t0 = time.perf_counter()
    with LabelStore(base, readonly=True) as b, LabelStore(tmp) as s:
        animals: dict[str, list[str]] = {}
        for info in b.frame_infos():
            animals.setdefault(info.group, []).append(info.frame_id)
        groups = sorted(animals)
        clouds: dict[str, object] = {}
        for i in range(n_frames // 2):
            g = groups[i % len(groups)]
            new_g = f"s{i:05d}"
            with s.batch():
                for fid in animals[g]:
                    if fid not in clouds:
                        clouds[fid] = b.load_frame(fid)
                    nid = new_g + fid[len(g):]
                    s.add_frame(clouds[fid], frame_id=nid, group=new_g)
                    for r in b.rois(fid):
                        s.add_roi(nid, r.roi_id, center=r.center)
                    for r in b.references(fid):
                        from annotator.geometry import CuttingPlane

                        s.add_reference(nid, r.roi_id, CuttingPlane(r.p0, r.nz))
                    for d in b.demonstrations(frame_id=fid):
                        s.add_demonstration(nid, d.roi_id, d.p0, d.nz, annotator=d.annotator, round=d.round,
                                            status=d.status, provenance=d.provenance)
            if (i + 1) % 100 == 0:
                print(f"  {2 * (i + 1)} frames, {time.perf_counter() - t0:.0f} s", file=sys.stderr, flush=True)
    for f in tmp.parent.iterdir():
        os.replace(f, cache / f.name)
    tmp.parent.rmdir()
    return path


def build_run(cache: Path, base: Path) -> Path:
    run = cache / f"run-{base.stem}"
    if not (run / "best.pt").exists():
        from annotator.model.export import export_store
        from annotator.model.train import TrainConfig, train

        print(f"training the tiny benchmark network {run}", file=sys.stderr, flush=True)
        ts = cache / f"train-{base.stem}.h5"
        export_store(base, ts, round=1, fractions=(0.8, 0.2, 0.0))
        train(ts, run, TrainConfig(epochs=1, batch_size=8, threads=1), progress=False, overwrite=True)
    return run


# ---------------------------------------------------------------- one command (in a child)


def damage(path: Path) -> None:
    """Flip one byte in the middle of a label file (recover then rebuilds from .prev + journals)."""
    with open(path, "r+b") as fh:
        fh.seek(os.path.getsize(path) // 2)
        b = fh.read(1)
        fh.seek(-1, 1)
        fh.write(bytes([b[0] ^ 0xFF]))


def prepare(name: str, store: Path, work: Path, run: Path, base: Path, workers: int) -> dict:
    """Working copies and the call for command ``name`` on ``store`` (run in the parent)."""
    out = work / "out"
    out.mkdir(parents=True, exist_ok=True)
    if name == "info":
        return {"fn": "annotator.cli.store_cmds:info", "kw": {"store": store}}
    if name in ("export", "export-w"):
        return {"fn": "annotator.cli.model_cmds:export", "kw": {"store": store, "out": out / "train.h5", "round": 1,
                                                              "workers": workers if name == "export-w" else 1}}
    if name == "export-labels":
        return {"fn": "annotator.cli.store_cmds:export_labels", "kw": {"store": store, "out": out / "labels.json"}}
    if name in ("predict", "predict-w"):
        copy = work_copy(store, work / "copy")
        return {"fn": "annotator.cli.detect_cmds:predict", "kw": {"run": run, "store": copy, "model_id": MODEL,
                                                               "workers": workers if name == "predict-w" else 1}}
    if name == "suggest":
        return {"fn": "annotator.model.suggest:suggest", "kw": {"run_dir": run, "store": store}}
    if name == "agreement":
        return {"fn": "annotator.cli.report_cmds:agreement", "kw": {"store": store, "rounds": (1, 2)}}
    if name in ("report", "review"):
        copy = predicted(store, work.parent / "predicted", run)
        if name == "report":
            return {"fn": "annotator.cli.report_cmds:report", "kw": {"store": copy, "model": MODEL, "out": out / "report"}}
        return {"fn": "review", "kw": {"store": copy}}
    if name == "merge":
        return {"fn": "annotator.cli.store_cmds:merge", "kw": {"inputs": [store, base], "out": out / "merged.h5"}}
    if name == "recover":
        copy = work_copy(store, work / "copy")
        damage(copy)
        return {"fn": "annotator.cli.store_cmds:recover", "kw": {"store": copy}}
    if name == "app":
        return {"fn": "app", "kw": {"store": work_copy(store, work / "copy")}}
    raise SystemExit(f"unknown command {name!r}")


def predicted(store: Path, where: Path, run: Path) -> Path:
    """A working copy of ``store`` with the benchmark model's predictions (kept in the cache)."""
    copy = where / store.stem / store.name
    if not copy.exists():
        copy = work_copy(store, copy.parent)
        from annotator.model.predict import predict_store

        with contextlib.redirect_stdout(sys.stderr):
            predict_store(run, copy, MODEL, progress=False, workers=min(2, os.cpu_count() or 1))
    return copy


def review(store: Path) -> None:
    """What the review app computes before its first page: the comparisons, samples, Table 2,
    the histograms, the table page and best/median/worst."""
    from annotator.app.review_data import ReviewData, ReviewView
    from annotator.store import LabelStore

    with LabelStore(store) as s:
        data = ReviewData(s, MODEL, [f"annotator={ANNOTATOR},round=1", f"annotator={ANNOTATOR},round=2"])
        view = ReviewView(data)
        data.summary_markdown()
        data.histogram_image()
        view.table_html()
        view.best_median_worst()


def _status_kib(pid: int | str, field: str) -> int:
    try:
        with open(f"/proc/{pid}/status") as fh:
            for line in fh:
                if line.startswith(field + ":"):
                    return int(line.split()[1])
    except OSError:
        pass
    return 0


class WorkerPeaks:
    """Samples, every 0.1 s, the peak RSS (VmHWM) of this process's child processes (the
    ``--workers`` processes); VmHWM is a high-water mark, so samples miss only a worker's last
    tenth of a second."""

    def __init__(self) -> None:
        import threading

        self.peaks: dict[int, int] = {}
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def _children(self) -> list[int]:
        me, out = os.getpid(), []
        for d in os.listdir("/proc"):
            if d.isdigit():
                try:
                    with open(f"/proc/{d}/stat") as fh:
                        if int(fh.read().rsplit(")", 1)[1].split()[1]) == me:
                            out.append(int(d))
                except (OSError, IndexError, ValueError):
                    pass
        return out

    def _run(self) -> None:
        while not self._stop.wait(0.1):
            for pid in self._children():
                self.peaks[pid] = max(self.peaks.get(pid, 0), _status_kib(pid, "VmHWM"))

    def stop(self) -> list[float]:
        self._stop.set()
        self._thread.join()
        return sorted((v / 1024.0 for v in self.peaks.values() if v > 0), reverse=True)


def child(spec: dict) -> dict:
    import importlib

    for m in spec["imports"]:
        importlib.import_module(m)
    kw = {k: (Path(v) if isinstance(v, str) and k in ("store", "out", "run", "run_dir") else v) for k, v in spec["kw"].items()}
    if "inputs" in kw:
        kw["inputs"] = [Path(p) for p in kw["inputs"]]
    if "rounds" in kw:
        kw["rounds"] = tuple(kw["rounds"])
    rss0 = rss_mib()
    ru0, rc0 = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    sampler = WorkerPeaks()
    t0 = time.perf_counter()
    extra: dict = {}
    with contextlib.redirect_stdout(open(os.devnull, "w")):
        if spec["fn"] == "review":
            review(kw["store"])
        elif spec["fn"] == "app":
            from _scale_app import measure_app

            extra = measure_app(kw["store"], ANNOTATOR)
        else:
            mod, fn = spec["fn"].split(":")
            rc = getattr(importlib.import_module(mod), fn)(**kw)
            if isinstance(rc, int) and rc not in (0, 1):
                raise SystemExit(f"{spec['fn']} returned {rc}")
    seconds = time.perf_counter() - t0
    ru1, rc1 = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = sum(getattr(b, f) - getattr(a, f) for a, b in ((ru0, ru1), (rc0, rc1)) for f in ("ru_utime", "ru_stime"))
    workers = sampler.stop()
    if spec["fn"] == "app":
        workers = []  # the app's child is the benchmark's browser, not part of the app
    main_peak = _status_kib("self", "VmHWM") / 1024.0
    return {"seconds": seconds, "cpu_seconds": cpu, "rss_before_mib": rss0, "main_peak_rss_mib": main_peak,
            "worker_peak_rss_mib": workers[0] if workers else None, "n_workers_seen": len(workers),
            "peak_rss_mib": main_peak + sum(workers), **extra}


def run_child(name: str, call: dict) -> dict:
    spec = {**call, "imports": list(COMMANDS[name][1]),
            "kw": {k: ([str(x) for x in v] if isinstance(v, list) else str(v) if isinstance(v, Path) else v)
                   for k, v in call["kw"].items()}}
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).parent) + os.pathsep + os.environ.get("PYTHONPATH", "")}
    load = os.getloadavg()
    r = subprocess.run([sys.executable, __file__, "--child", json.dumps(spec)], capture_output=True, text=True, env=env)
    if r.returncode != 0:
        raise SystemExit(f"{name} failed:\n{r.stderr[-3000:]}")
    return {**json.loads(r.stdout.strip().splitlines()[-1]), "load_before": load, "load_after": os.getloadavg(),
            "at_utc": time.strftime("%Y-%m-%d %H:%M:%S", time.gmtime())}


# ---------------------------------------------------------------- the parent


def exponent(a: float, b: float, na: int, nb: int) -> float:
    return math.log(b / a) / math.log(nb / na) if a > 0 and b > 0 else float("nan")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[30, 120], help="store sizes in frames (even numbers)")
    ap.add_argument("--only", nargs="+", choices=list(COMMANDS), help="only these commands")
    ap.add_argument("--skip", nargs="+", choices=list(COMMANDS), default=[], help="leave these out")
    ap.add_argument("--workers", type=int, default=min(2, os.cpu_count() or 1), help="--workers of export-w and predict-w")
    ap.add_argument("--cache", type=Path, default=REPO / "runs" / "bench_scale", help="where the stores are kept")
    ap.add_argument("--base-animals", type=int, default=10, help="distinct synthetic animals the stores repeat")
    ap.add_argument("--json", action="store_true", help="print the results as JSON")
    ap.add_argument("--save", type=Path, help="also write the JSON results to this file")
    ap.add_argument("--join", type=Path, nargs="+", metavar="JSON",
                    help="run nothing: join these runs' --save files (or their .partial.json) and report on them")
    args = ap.parse_args()
    if args.join:
        return report_on(joined(args.join, args.only, args.skip), args)
    names = [n for n in (args.only or list(COMMANDS)) if n not in args.skip]
    sizes = sorted(set(args.sizes))
    args.cache.mkdir(parents=True, exist_ok=True)
    base = build_base(args.cache, args.base_animals)
    run = build_run(args.cache, base) if {"predict", "predict-w", "suggest", "report", "review"} & set(names) else None
    stores = {n: build_store(args.cache, base, n) for n in sizes}
    results: dict[str, dict[int, dict]] = {n: {} for n in names}
    for n in sizes:
        work = args.cache / "work"
        for name in names:
            if work.exists():
                shutil.rmtree(work)
            call = prepare(name, stores[n], work, run, base, args.workers)
            print(f"{name} on {n} frames ...", file=sys.stderr, flush=True)
            results[name][n] = run_child(name, call)
            r = results[name][n]
            print(f"  {r['seconds']:.2f} s, peak RSS {r['peak_rss_mib']:.0f} MiB", file=sys.stderr, flush=True)
            if args.save:  # what has run so far, should a long run be stopped
                args.save.with_suffix(".partial.json").write_text(json.dumps(results, indent=1))
        shutil.rmtree(work, ignore_errors=True)
    return report_on(results, args)


def joined(files: list[Path], only: list[str] | None, skip: list[str]) -> dict[str, dict[int, dict]]:
    """The per-command results of several runs (a later file's figure for a command and size
    replaces an earlier one's)."""
    results: dict[str, dict[int, dict]] = {}
    for f in files:
        data = json.loads(f.read_text())
        if "rows" in data:
            if "results" not in data:
                raise SystemExit(f"{f}: a report without its results (join its .partial.json)")
            data = data["results"]
        for name, by_size in data.items():
            if name in COMMANDS and (not only or name in only) and name not in skip:
                results.setdefault(name, {}).update({int(n): r for n, r in by_size.items()})
    return results


def report_on(results: dict[str, dict[int, dict]], args: argparse.Namespace) -> int:
    sizes = sorted({n for by_size in results.values() for n in by_size})
    missing = [f"{name} on {n}" for name, by_size in results.items() for n in sizes if n not in by_size]
    if missing:
        raise SystemExit("no figures for " + ", ".join(missing) + " (leave those commands out with --skip)")
    report = summarize(results, sizes, args.workers)
    report["results"] = results
    report["machine"] = machine()
    report["load_average"] = os.getloadavg()
    if args.save:
        args.save.write_text(json.dumps(report, indent=1))
    if args.json:
        print(json.dumps(report, indent=1))
    else:
        print_report(report)
    return 0 if report["ok"] else 1


def label_state_mib(results: dict, n: int) -> float | None:
    """What holding an open store of ``n`` frames costs: ``info``'s peak above its RSS before
    the call (``info`` opens the store and counts; ~16 KiB a frame of two ROIs, two references,
    four labels). None where info did not run."""
    r = results.get("info", {}).get(n)
    return None if r is None else max(0.0, r["main_peak_rss_mib"] - r["rss_before_mib"])


def states_held(name: str, workers: int) -> int:
    """The label states a command must hold: every process that opens the store holds its
    own (the ``--workers`` processes too); merge holds the merged store's beside its input's."""
    return 1 + (name == "merge") + (workers if workers > 1 else 0)


def summarize(results: dict, sizes: list[int], workers: int) -> dict:
    """Per command: wall and CPU seconds, peak RSS, their growth exponents between consecutive
    sizes. The time target is checked on CPU time (user + system, the command's processes):
    on a machine shared with other jobs wall time mostly measures the others."""
    rows = []
    ok = True
    for name, by_size in results.items():
        row = {"command": name, "sizes": sizes, "workers": workers if name.endswith("-w") else 1}
        for key in ("seconds", "cpu_seconds", "peak_rss_mib", "main_peak_rss_mib", "worker_peak_rss_mib"):
            row[key] = [by_size[n].get(key) for n in sizes]
        pairs = range(len(sizes) - 1)
        row["time_exponent"] = [exponent(row["cpu_seconds"][i], row["cpu_seconds"][i + 1], sizes[i], sizes[i + 1]) for i in pairs]
        row["wall_exponent"] = [exponent(row["seconds"][i], row["seconds"][i + 1], sizes[i], sizes[i + 1]) for i in pairs]
        row["raw_rss_exponent"] = [exponent(row["peak_rss_mib"][i], row["peak_rss_mib"][i + 1], sizes[i], sizes[i + 1])
                                   for i in pairs]
        states = [label_state_mib(results, n) for n in sizes]
        row["states_held"] = [states_held(name, row["workers"])] * len(sizes)
        row["label_state_mib"] = states
        if all(st is not None for st in states):
            row["beyond_states_mib"] = [p - k * st for p, k, st in zip(row["peak_rss_mib"], row["states_held"], states)]
            row["rss_exponent"] = [exponent(row["beyond_states_mib"][i], row["beyond_states_mib"][i + 1], sizes[i],
                                            sizes[i + 1]) for i in pairs]
            rss_max = RSS_EXPONENT_MAX
        else:
            row["beyond_states_mib"] = None
            row["rss_exponent"] = row["raw_rss_exponent"]
            rss_max = RAW_RSS_EXPONENT_MAX
        row["rss_exponent_max"] = rss_max
        row["cpu_ms_per_frame"] = [1000 * t / n for t, n in zip(row["cpu_seconds"], sizes)]
        row["judged"] = [row["cpu_seconds"][i] >= MIN_JUDGED_CPU_S for i in pairs]
        row["ok"] = all(e <= TIME_EXPONENT_MAX for e, j in zip(row["time_exponent"], row["judged"]) if j) and all(
            e <= rss_max for e in row["rss_exponent"])
        if name == "app":
            row["app"] = {n: {k: v for k, v in by_size[n].items() if k.endswith(("_ms", "_s")) and k != "seconds"}
                          for n in sizes}
            p90s = [v for n in sizes for k, v in by_size[n].items() if k.endswith("_cpu_p90_ms")]
            row["app_over"] = [f"{k[:-len('_cpu_p90_ms')]} {v:.1f} ms on {n} frames" for n in sizes
                               for k, v in by_size[n].items() if k.endswith("_cpu_p90_ms") and v > APP_P90_MS]
            row["ok"] = bool(p90s) and all(p <= APP_P90_MS for p in p90s) and all(
                e <= rss_max for e in row["rss_exponent"])  # the app's time is its actions', not a walk
        if len(sizes) > 1:
            big = sizes[-1]
            row["extrapolated_10000"] = {
                "cpu_seconds": row["cpu_seconds"][-1] * (10000 / big) ** max(1.0, row["time_exponent"][-1]),
                "seconds": row["seconds"][-1] * (10000 / big) ** max(1.0, row["wall_exponent"][-1]),
                "peak_rss_mib": extrapolated_peak(row, big),
                "how": f"from {sizes[-2]} and {big} frames with their exponent (at least 1 in time, 0 in memory "
                       "beyond the label states, which grow in proportion)",
            }
            row["cpu_per_frame_ratio"] = row["cpu_ms_per_frame"][-1] / row["cpu_ms_per_frame"][0]
            row["wall_per_frame_ratio"] = (row["seconds"][-1] / big) / (row["seconds"][0] / sizes[0])
        ok = ok and row["ok"]
        rows.append(row)
    return {"rows": rows, "ok": ok, "targets": {"time_exponent_max": TIME_EXPONENT_MAX, "rss_exponent_max": RSS_EXPONENT_MAX,
                                                "raw_rss_exponent_max": RAW_RSS_EXPONENT_MAX, "app_p90_ms": APP_P90_MS}}


def extrapolated_peak(row: dict, big: int) -> float:
    grow = (10000 / big) ** max(0.0, row["rss_exponent"][-1])
    if row["beyond_states_mib"] is None:
        return row["peak_rss_mib"][-1] * grow
    held = row["states_held"][-1] * row["label_state_mib"][-1]
    return row["beyond_states_mib"][-1] * grow + held * 10000 / big


def print_report(report: dict) -> None:
    print(f"bench_scale on {report['machine']} (load average {', '.join(f'{x:.1f}' for x in report['load_average'])})")
    sizes = report["rows"][0]["sizes"]
    head = " | ".join(f"{n} frames: wall s / CPU s / peak MiB" for n in sizes)
    print(f"| command | {head} | exponent: CPU time (wall) | label states held: peak beyond them, MiB | "
          "exponent: peak beyond the states (raw peak) | 10,000 frames (extrapolated) | ok |")
    print("|---" * (len(sizes) + 6) + "|")
    for r in report["rows"]:
        cells = " | ".join(f"{t:.2f} / {c:.2f} / {m:.0f}" + (f" ({w:.0f} the largest worker)" if w else "")
                           for t, c, m, w in zip(r["seconds"], r["cpu_seconds"], r["peak_rss_mib"], r["worker_peak_rss_mib"]))
        te = ", ".join(f"{e:.2f} ({w:.2f})" + ("" if j else "*")
                       for e, w, j in zip(r["time_exponent"], r["wall_exponent"], r["judged"]))
        beyond = r["beyond_states_mib"]
        held = f"{r['states_held'][-1]}: " + " / ".join(f"{b:.0f}" for b in beyond) if beyond else "-"
        me = ", ".join(f"{e:.2f} ({w:.2f})" if beyond else f"- ({w:.2f})"
                       for e, w in zip(r["rss_exponent"], r["raw_rss_exponent"]))
        ex = r.get("extrapolated_10000")
        ext = f"{ex['seconds']:.0f} s wall, {ex['cpu_seconds']:.0f} s CPU, {ex['peak_rss_mib']:.0f} MiB" if ex else "-"
        name = r["command"] + (f" ({r['workers']} workers)" if r["workers"] > 1 else "")
        print(f"| {name} | {cells} | {te} | {held} | {me} | {ext} | {'yes' if r['ok'] else 'NO'} |")
    print(f"\n* too short to judge (under {MIN_JUDGED_CPU_S} s CPU at the smaller size). The label state: "
          + ", ".join(f"{st:.1f} MiB on {n} frames" for st, n in zip(report["rows"][0]["label_state_mib"], sizes)
                      if st is not None) + " (info's peak above its RSS before the call)")
    for r in report["rows"]:
        if "app" in r:
            acts = ("switch", "jump", "page", "filter", "seek")
            print("| app, server-side ms: median / p90 (CPU median / p90) | " + " | ".join(acts) + " | start-up s | first frame ms |")
            print("|---" * (len(acts) + 3) + "|")
            for n, v in r["app"].items():
                cells = " | ".join(f"{v.get(a + '_median_ms', math.nan):.1f} / {v.get(a + '_p90_ms', math.nan):.1f} "
                                   f"({v.get(a + '_cpu_median_ms', math.nan):.1f} / {v.get(a + '_cpu_p90_ms', math.nan):.1f})"
                                   for a in acts)
                print(f"| {n} frames | {cells} | {v.get('startup_s', math.nan):.2f} | {v.get('first_frame_ms', math.nan):.0f} |")
            if r["app_over"]:
                print(f"\nCPU p90 over {APP_P90_MS:.0f} ms: " + ", ".join(r["app_over"]))


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--child":
        print(json.dumps(child(json.loads(sys.argv[2]))))
        sys.exit(0)
    sys.exit(main())
