"""Shared fixtures of the package's pytest suite. Run by crates/toposafe/tests/python_package.rs
(part of `cargo test --workspace --locked`), which builds the wheel into the cached venv
target/pyenv/python and passes the paths below as environment variables:

  TOPOSAFE_CLI          the toposafe binary built by cargo (the CLI side of the parity tests)
  TOPOSAFE_XAI_PYTHON   the xai venv's Python (skope-rules 1.0.1, the SkopeRules peer)
  TOPOSAFE_ROOT         the repository root
"""

import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(os.environ.get("TOPOSAFE_ROOT", Path(__file__).resolve().parents[4]))


def _required(var):
    value = os.environ.get(var)
    if not value:
        pytest.fail(f"{var} is not set (run the suite through `cargo test -p toposafe --test python_package`)")
    return value


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def cli():
    path = _required("TOPOSAFE_CLI")

    def run(*args, check=True):
        return subprocess.run([path, *map(str, args)], capture_output=True, text=True, check=check)

    return run


@pytest.fixture(scope="session")
def xai_python():
    return _required("TOPOSAFE_XAI_PYTHON")


@pytest.fixture(scope="session")
def sim_runs(tmp_path_factory, cli):
    """A CLI-simulated runs table with both classes: 400 runs of the collision preset, 400 steps."""
    out = tmp_path_factory.mktemp("sim") / "runs"
    cli("simulate", "--preset", "collision", "--runs", 400, "--steps", 400, "--out", out, "--quiet")
    return out / "runs.csv"
