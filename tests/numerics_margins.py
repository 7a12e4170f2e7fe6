"""How close the numerics-sensitive tests come to their limits, over seeds and CPU kernel levels.

    .venv/bin/python tests/numerics_margins.py [--seeds 5] [--levels native default avx2 baseline] [-k EXPR]
    .venv/bin/python tests/numerics_margins.py --baseline-pass     # what `make test` runs second

Runs ``pytest -m numerics`` once per (seed, kernel level) with ANNOTATOR_TEST_SEED set, and
prints, for every figure a test records with the ``margin`` fixture, the worst value over all
runs against its limit (value / limit: below 1 passes). Write the worst ratio into the test
beside its limit. Kernel levels:

- ``native``: whatever the libraries pick on this CPU (AVX-512 here, AVX2 on others);
- ``default`` / ``avx2``: torch's ATen kernels at that level (ATEN_CPU_CAPABILITY), the rest native;
- ``baseline``: every library at its portable baseline (BASELINE below), as `make test`'s
  second pass runs the numerics tests, so a CPU difference shows on any machine.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent

# torch's ATen kernels without SIMD, MKL (torch's BLAS) and oneDNN at SSE4, numpy without its
# AVX2 / AVX-512 loops, OpenBLAS (numpy's BLAS) with its generic SSE3 kernels.
BASELINE = {
    "ATEN_CPU_CAPABILITY": "default",
    "MKL_ENABLE_INSTRUCTIONS": "SSE4_2",
    "ONEDNN_MAX_CPU_ISA": "SSE41",
    "NPY_DISABLE_CPU_FEATURES": "X86_V3,X86_V4,AVX512_ICL,AVX512_SPR",
    "OPENBLAS_CORETYPE": "Prescott",
}
LEVELS = {"native": {}, "default": {"ATEN_CPU_CAPABILITY": "default"}, "avx2": {"ATEN_CPU_CAPABILITY": "avx2"},
          "baseline": BASELINE}
PYTEST_NUMERICS = [sys.executable, "-m", "pytest", "-q", "-m", "numerics", "-p", "no:cacheprovider"]


def run(seed: int, level: str, k: str, out: Path) -> tuple[int, str, Path]:
    xml = out / f"s{seed}-{level}.xml"
    env = {**os.environ, **LEVELS[level], "ANNOTATOR_TEST_SEED": str(seed)}
    cmd = [*PYTEST_NUMERICS, f"--junitxml={xml}"]
    if k:
        cmd += ["-k", k]
    r = subprocess.run(cmd, cwd=REPO, env=env, capture_output=True, text=True)
    return r.returncode, (r.stdout + r.stderr).strip().splitlines()[-1:][0] if (r.stdout + r.stderr).strip() else "", xml


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=5, help="seeds 0 .. N-1 (default 5)")
    ap.add_argument("--levels", nargs="+", default=list(LEVELS), choices=list(LEVELS))
    ap.add_argument("-k", default="", help="pytest -k expression")
    ap.add_argument("--jobs", type=int, default=2,
                    help="pytest runs at a time; with --baseline-pass, pytest-xdist workers (default 2)")
    ap.add_argument("--baseline-pass", action="store_true",
                    help="run the numerics tests once at the portable baseline, output shown (make test's second pass)")
    a = ap.parse_args()
    if a.baseline_pass:
        cmd = [*PYTEST_NUMERICS, "--durations=5"]
        cmd += (["-n", str(a.jobs), "--dist", "loadfile"] if a.jobs > 1 else []) + (["-k", a.k] if a.k else [])
        rc = subprocess.run(cmd, cwd=REPO, env={**os.environ, **BASELINE}).returncode
        return 1 if rc == 5 else rc  # 5: nothing collected, a failure here too
    worst: dict[tuple[str, str], tuple[float, float, str]] = {}
    failed = []
    with tempfile.TemporaryDirectory() as tmp, ThreadPoolExecutor(a.jobs) as pool:
        jobs = [(s, lv) for s in range(a.seeds) for lv in a.levels]
        for (s, lv), (rc, last, xml) in zip(jobs, pool.map(lambda j: run(*j, a.k, Path(tmp)), jobs)):
            print(f"seed {s} {lv:8s}: {last}", flush=True)
            if rc != 0:
                failed.append((s, lv))
            if not xml.exists():
                continue
            for case in ET.parse(xml).iter("testcase"):
                test = f"{case.get('classname')}::{case.get('name')}"
                for bad in (*case.iter("failure"), *case.iter("error")):
                    print(f"    FAILED {test}: {(bad.get('message') or '').splitlines()[0][:150]}")
                for p in case.iter("property"):
                    name = p.get("name", "")
                    if not name.startswith("margin:"):
                        continue
                    value, limit = (float(x) for x in p.get("value", "").split("/"))
                    key = (test, name[len("margin:"):])
                    if key not in worst or value / limit > worst[key][0] / worst[key][1]:
                        worst[key] = (value, limit, f"seed {s} {lv}")
    print(f"\n{'test':70s} {'figure':28s} {'worst':>10s} {'limit':>8s} {'ratio':>6s}  where")
    for (test, name), (value, limit, where) in sorted(worst.items()):
        print(f"{test[-70:]:70s} {name:28s} {value:10.4g} {limit:8.4g} {value / limit:6.2f}  {where}")
    if failed:
        print(f"\nfailed runs: {failed}")
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
