"""benchmarks/bench_scale.py's verdicts (issue 27), on made-up figures: memory is judged beyond
the label states a command must hold (sized by ``info``), the app on its actions' CPU p90, and
``--join`` combines saved runs."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "benchmarks"))
import bench_scale as bs  # noqa: E402

SIZES = [1000, 4000]


def fig(cpu: float, peak: float, before: float = 55.0, **extra: float) -> dict:
    return {"seconds": 2 * cpu, "cpu_seconds": cpu, "peak_rss_mib": peak, "main_peak_rss_mib": peak,
            "rss_before_mib": before, "worker_peak_rss_mib": None, "n_workers_seen": 0, **extra}


def info() -> dict:
    # the label state: 20 MiB on 1,000 frames, 80 on 4,000
    return {1000: fig(0.1, 75.0), 4000: fig(0.4, 135.0)}


def row(report: dict, name: str) -> dict:
    return next(r for r in report["rows"] if r["command"] == name)


def test_memory_is_judged_beyond_the_label_states_it_must_hold():
    results = {
        "info": info(),
        "export": {1000: fig(60, 95.0), 4000: fig(240, 155.0)},  # one state: 75 MiB beyond it at both
        "export-labels": {1000: fig(3, 80.0), 4000: fig(12, 200.0)},  # 60 MiB more than one state
        "merge": {1000: fig(17, 100.0), 4000: fig(68, 220.0)},  # two states: 60 MiB beyond them at both
    }
    report = bs.summarize(results, SIZES, workers=2)
    assert row(report, "info")["label_state_mib"] == [20.0, 80.0]
    assert row(report, "export")["beyond_states_mib"] == [75.0, 75.0]
    assert row(report, "export")["ok"] and row(report, "merge")["ok"]
    assert row(report, "export")["raw_rss_exponent"][0] > bs.RAW_RSS_EXPONENT_MAX  # the raw peak grows
    assert row(report, "merge")["states_held"] == [2, 2]
    assert not row(report, "export-labels")["ok"] and not report["ok"]
    # 10,000 frames: what is beyond the states stays, the state grows in proportion
    assert row(report, "export")["extrapolated_10000"]["peak_rss_mib"] == pytest.approx(75.0 + 200.0)


def test_workers_hold_a_state_each():
    results = {"info": info(), "export-w": {1000: fig(60, 215.0), 4000: fig(240, 395.0)}}  # 3 states + 155
    r = row(bs.summarize(results, SIZES, workers=2), "export-w")
    assert r["states_held"] == [3, 3] and r["beyond_states_mib"] == [155.0, 155.0] and r["ok"]


def test_without_info_the_raw_peak_is_judged():
    r = row(bs.summarize({"export": {1000: fig(60, 95.0), 4000: fig(240, 155.0)}}, SIZES, workers=1), "export")
    assert r["beyond_states_mib"] is None and r["rss_exponent_max"] == bs.RAW_RSS_EXPONENT_MAX and not r["ok"]


def test_the_app_is_judged_on_its_actions_cpu_p90_not_wall():
    def app(cpu_p90: float) -> dict:
        acts = {f"{a}_{w}_ms": v for a in ("switch", "jump") for w, v in (("p90", 140.0), ("cpu_p90", cpu_p90))}
        return {n: fig(5, 90.0 + st, startup_s=0.3, **acts) for n, st in ((1000, 20.0), (4000, 80.0))}

    assert row(bs.summarize({"info": info(), "app": app(42.0)}, SIZES, workers=1), "app")["ok"]
    over = row(bs.summarize({"info": info(), "app": app(51.0)}, SIZES, workers=1), "app")
    assert not over["ok"] and over["app_over"][0] == "switch 51.0 ms on 1000 frames"


def test_join_takes_the_later_run_of_a_command_and_size(tmp_path):
    a, b = tmp_path / "a.partial.json", tmp_path / "b.json"
    a.write_text(json.dumps({"info": {"1000": fig(0.1, 75.0)}, "export": {"1000": fig(60, 95.0)}}))
    b.write_text(json.dumps({"rows": [], "results": {"export": {"1000": fig(50, 90.0), "4000": fig(240, 155.0)}}}))
    joined = bs.joined([a, b], None, ["info"])
    assert list(joined) == ["export"] and joined["export"][1000]["cpu_seconds"] == 50
    old = tmp_path / "old.json"
    old.write_text(json.dumps({"rows": []}))
    with pytest.raises(SystemExit, match="old.json"):
        bs.joined([old], None, [])
