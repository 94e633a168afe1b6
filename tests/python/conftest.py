"""Shared fixtures: where the build and the source are, and octamp's own command line to compare with."""

import json
import os
import subprocess
from pathlib import Path

import pytest

BUILD = Path(os.environ["OCTAMP_BUILD_DIR"])
SOURCE = Path(os.environ["OCTAMP_SOURCE_DIR"])
SCENARIOS = SOURCE / "scenarios"


def octamp_cli(*args, cwd=None):
    """Runs the built `octamp` executable; returns (exit code, stdout, stderr)."""
    p = subprocess.run([str(BUILD / "app" / "octamp"), *map(str, args)], capture_output=True, text=True, cwd=cwd)
    return p.returncode, p.stdout, p.stderr


def octamp_json(*args, cwd=None):
    code, out, err = octamp_cli(*args, cwd=cwd)
    assert code in (0, 5), err
    return json.loads(out)


@pytest.fixture(autouse=True)
def _in_tmp(tmp_path, monkeypatch):
    # batches write results/ beside the caller: never into the checkout
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("OCTAMP_DATA_DIR", raising=False)
