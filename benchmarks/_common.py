"""Small measuring helpers shared by the benchmark scripts (run from the repository root)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path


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
