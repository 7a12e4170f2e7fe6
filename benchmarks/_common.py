"""Small measuring helpers shared by the benchmark scripts (run from the repository root)."""

from __future__ import annotations

import os
import platform
import subprocess
import sys
from pathlib import Path
from typing import Callable


def machine() -> str:
    """This machine in one line: CPU model, cores, memory, the SIMD level torch's kernels use.
    Absolute times differ between CPUs (an AMD EPYC ran the frame switch 1.6x and inference 1.9x
    slower than the Intel Xeon of the earlier figures), so every benchmark prints it."""
    model = platform.processor() or platform.machine()
    cpuinfo = Path("/proc/cpuinfo")
    if cpuinfo.exists():
        first = cpuinfo.read_text().split("\n\n", 1)[0]
        info = dict(line.split(":", 1) for line in first.splitlines() if ":" in line)
        info = {k.strip(): v.strip() for k, v in info.items()}
        flags = set(info.get("flags", "").split())
        isa = "AVX-512" if "avx512f" in flags else "AVX2" if "avx2" in flags else "no AVX2"
        model = f"{info.get('model name', model)} (family {info.get('cpu family', '?')} model {info.get('model', '?')}, {isa})"
    mem = ""
    meminfo = Path("/proc/meminfo")
    if meminfo.exists():
        kib = int(meminfo.read_text().split("MemTotal:", 1)[1].split()[0])
        mem = f", {kib / 2**20:.0f} GiB"
    simd = ""
    if "torch" in sys.modules:
        simd = f", torch kernels {sys.modules['torch'].backends.cpu.get_cpu_capability()}"
    return f"{model}, {os.cpu_count()} cores{mem}{simd}"


def with_machine(main: Callable[[], int]) -> int:
    """Run a benchmark's ``main`` and name the machine it ran on, on stderr (the JSON on stdout
    stays clean)."""
    rc = main()
    print(f"machine: {machine()}", file=sys.stderr, flush=True)
    return rc


def rss_mib() -> float:
    """Resident set size of this process (MiB), from /proc; NaN where /proc is absent."""
    status = Path("/proc/self/status")
    if not status.exists():
        return float("nan")
    for line in status.read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024.0
    return float("nan")


def annotator_cli(args: list[str], capture: bool = False) -> str:
    """Run ``annotator ARGS`` (this venv's, under ``nice -n 10``), echoing the command on stderr;
    the child's stdout goes to stderr unless ``capture`` (then it is returned). Exits on failure."""
    exe = Path(sys.executable).parent / "annotator"
    print("$ annotator " + " ".join(args), file=sys.stderr, flush=True)
    r = subprocess.run(["nice", "-n", "10", str(exe), *args], check=False, text=True,
                       stdout=subprocess.PIPE if capture else sys.stderr)
    if r.returncode != 0:
        raise SystemExit(f"command failed ({r.returncode}): annotator {' '.join(args)}")
    return r.stdout if capture else ""
