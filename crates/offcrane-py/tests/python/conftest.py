"""Shared fixtures: the CLI built beside the module, the repository's
examples, a scratch folder under target/."""

import json
import os
import subprocess
import uuid
from pathlib import Path

import pytest


@pytest.fixture(scope="session")
def examples() -> Path:
    return Path(os.environ.get("OFFCRANE_EXAMPLES", Path(__file__).parents[4] / "examples"))


@pytest.fixture
def scratch() -> Path:
    base = Path(os.environ.get("OFFCRANE_TEST_TMP", "/tmp/offcrane-python-tests"))
    folder = base / uuid.uuid4().hex[:12]
    folder.mkdir(parents=True)
    return folder


def cli_run(case: Path, out: Path, *flags: str) -> dict:
    """`offcrane run CASE --out OUT`: its summary.json."""
    cli = os.environ.get("OFFCRANE_CLI", "offcrane")
    done = subprocess.run([cli, "run", str(case), "--out", str(out), "--quiet", *flags], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return json.loads((out / "summary.json").read_text())


def cli_error(*args: str) -> str:
    """The CLI's message for a command that fails (its stderr, `error: ` off)."""
    cli = os.environ.get("OFFCRANE_CLI", "offcrane")
    done = subprocess.run([cli, *args], capture_output=True, text=True)
    assert done.returncode != 0
    return done.stderr.strip().removeprefix("error: ")
