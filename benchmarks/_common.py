"""Small measuring helpers shared by the benchmark scripts (run from the repository root)."""

from __future__ import annotations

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
