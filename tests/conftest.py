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
