"""Shared fixtures of the Python module's tests: paths to the shipped scenarios and seeker-cli."""

import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "scenarios"


@pytest.fixture(scope="session")
def scenarios() -> pathlib.Path:
    return SCENARIOS


@pytest.fixture(scope="session")
def cli() -> str:
    path = os.environ.get("SEEKER_CLI", str(ROOT / "build" / "app" / "seeker-cli"))
    if not os.path.exists(path):
        pytest.fail(f"seeker-cli not found at {path} (set SEEKER_CLI)")
    return path
