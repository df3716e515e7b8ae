"""Shared fixtures: paths of the repository and the `saen` CLI the bindings
are compared with (SAEN_BIN, or target/release/saen, built if missing)."""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]
TASKS = ROOT / "tasks"


@pytest.fixture(scope="session")
def saen_bin() -> Path:
    env = os.environ.get("SAEN_BIN")
    if env:
        return Path(env)
    path = ROOT / "target" / "release" / "saen"
    if not path.exists():
        subprocess.run(
            ["cargo", "build", "--release", "--locked", "-p", "saen-cli"],
            cwd=ROOT,
            check=True,
        )
    return path


@pytest.fixture(scope="session")
def cli_json(saen_bin: Path):
    """Runs `saen <args> --json` and returns the parsed answer."""

    def call(*args: str) -> dict:
        out = subprocess.run(
            [str(saen_bin), *args, "--json"],
            cwd=ROOT,
            check=True,
            capture_output=True,
            text=True,
        )
        return json.loads(out.stdout)

    return call
