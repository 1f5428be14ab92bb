"""Fixtures: real runs of the built sedrans.

SEDRANS_TEST_RUNS names a folder holding the runs that run_ctest.sh makes
(transport, transport_resumed, smooth_wall, static_bed, settling); without
it, the tests that need a run are skipped.
"""

import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


def _runs_dir() -> Path | None:
    d = os.environ.get("SEDRANS_TEST_RUNS")
    return Path(d) if d else None


@pytest.fixture(scope="session")
def runs_dir() -> Path:
    d = _runs_dir()
    if d is None or not d.is_dir():
        pytest.skip("SEDRANS_TEST_RUNS not set: run through ctest (python.pytest), which makes the runs")
    return d


@pytest.fixture(scope="session")
def transport_dir(runs_dir) -> Path:
    return runs_dir / "transport"


@pytest.fixture(scope="session")
def repo() -> Path:
    return REPO
