"""Shared fixtures. Reference data lives beside the checkout in ../shared/data (override with
ANNOTATOR_SHARED_DATA); tests that need it skip with the reason when it is absent."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent


def shared_data_dir() -> Path:
    return Path(os.environ.get("ANNOTATOR_SHARED_DATA", REPO.parent / "shared" / "data")).resolve()


@pytest.fixture(scope="session")
def shared_data() -> Path:
    root = shared_data_dir()
    if not root.is_dir():
        pytest.skip(f"reference data not found at {root} (set ANNOTATOR_SHARED_DATA to its path)")
    return root


@pytest.fixture(scope="session")
def artifacts_dir() -> Path:
    """Where tests leave files worth looking at (screenshots, plots): test-artifacts/ in the repo."""
    out = REPO / "test-artifacts"
    out.mkdir(exist_ok=True)
    return out


# ------------------------------------------------------------------ numerics-sensitive tests
# Tests whose outcome hangs on floating-point kernels (trainings, float sums) are marked
# `numerics`. `make test` runs them a second time with every library at its portable baseline
# (tests/numerics_margins.py BASELINE), and tests/numerics_margins.py reruns them on other seeds
# and kernel levels and tabulates the figures they record with `margin`.


@pytest.fixture(scope="session")
def numerics_seed() -> int:
    """The seed of the numerics tests' data and trainings: ANNOTATOR_TEST_SEED, 0 by default."""
    return int(os.environ.get("ANNOTATOR_TEST_SEED", "0"))


@pytest.fixture
def margin(record_property):
    """``margin(name, value, limit)``: assert ``value < limit`` and record both, for
    tests/numerics_margins.py to report how close each seed and kernel level came."""

    def check(name: str, value: float, limit: float) -> None:
        value = float(value)
        record_property(f"margin:{name}", f"{value!r}/{float(limit)!r}")
        assert value < limit, f"{name} = {value:.6g}, limit {limit:g}"

    return check


# ------------------------------------------------------------------ one browser at a time
# A headless chromium draws with SwiftShader on the CPU, every animation frame, as long as a page
# is open. Two at once on a 2-core machine (make test runs pytest-xdist workers) starve each
# other and everything else, and the browsers' waits time out. Tests marked `browser` therefore
# take turns: under `--dist loadgroup` (make test) they form one group that one worker runs
# first, while the other workers take the remaining files whole (a module's fixtures are built
# once); with any other distribution, an exclusive lock on a file all workers share.


def pytest_collection_modifyitems(config, items):
    if not getattr(config.option, "loadgroup", False):  # pytest-xdist sets it in its workers
        return
    browser = [item for item in items if item.get_closest_marker("browser")]
    rest = [item for item in items if not item.get_closest_marker("browser")]
    for item in browser:
        item.add_marker(pytest.mark.xdist_group("browser"))
    for item in rest:
        item.add_marker(pytest.mark.xdist_group(item.path.name))
    items[:] = browser + rest  # with --no-loadscope-reorder: the longest group is handed out first


@pytest.fixture(autouse=True)
def _one_browser_at_a_time(request, tmp_path_factory):
    if request.node.get_closest_marker("browser") is None:
        yield
        return
    import fcntl

    # workers' base temps are popen-gwN/ under the run's own directory; without xdist, its own
    root = tmp_path_factory.getbasetemp()
    if os.environ.get("PYTEST_XDIST_WORKER"):
        root = root.parent
    with open(root / "browser.lock", "a") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)
