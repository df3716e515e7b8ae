"""Tasks: loading, `check` diagnostics with positions, the builder."""

from __future__ import annotations

import subprocess

import pytest

import saen
from conftest import ROOT, TASKS

BAD = """\
robot = "right-hand"
start = "a"

[states.a]
points = [{ at = "index.tpi", by = [0.0, 0.0, 0.0], duration = 1.0 }]
events = [{ event = "TimeUp", after = 1.0, to = "b" }]
"""


def test_load_scissors():
    t = saen.load(TASKS / "scissors.toml")
    assert t.name == "scissors" and t.robot == "left-hand-arm"
    assert t.states == ["initial", "setup", "wait", "hold", "close", "open", "move"]
    assert "little.tip" in t.locations
    assert str(t.scenario).endswith("scissors.scenario.toml")


def test_bad_task_file_raises_with_positions(tmp_path, saen_bin):
    path = tmp_path / "bad.toml"
    path.write_text(BAD)
    with pytest.raises(saen.TaskFileError) as info:
        saen.load(path)
    msg = str(info.value)
    assert f"{path}:5:" in msg and "unknown location `index.tpi`" in msg
    assert f"{path}:6:" in msg and "unknown state `b`" in msg
    lines = {(d.line, d.severity) for d in info.value.diagnostics}
    assert (5, "error") in lines and (6, "error") in lines
    # The same text `saen check` prints.
    cli = subprocess.run([str(saen_bin), "check", str(path)], capture_output=True, text=True)
    assert cli.returncode != 0
    assert msg in cli.stderr
    # saen.run of the file raises the same.
    with pytest.raises(saen.TaskFileError, match="index.tpi"):
        saen.run(path, until=0.1)


def test_check_returns_diagnostic_objects(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text(BAD)
    ds = saen.check(path)
    errors = [d for d in ds if d.severity == "error"]
    assert len(errors) >= 2
    loc = next(d for d in errors if "index.tpi" in d.message)
    assert (loc.file, loc.line) == (str(path), 5)
    assert loc.column is not None and loc.column > 1
    assert str(loc).startswith(f"{path}:5:{loc.column}: error: ")
    assert [d for d in saen.check(TASKS / "scissors.toml") if d.severity == "error"] == []
    with pytest.raises(saen.SaenError):
        saen.check(tmp_path / "missing.toml")


def test_builder_checks_states_and_locations():
    b = saen.TaskBuilder("t", "right-hand")
    a = b.state("a")
    done = b.terminal("done")
    with pytest.raises(ValueError, match="exists"):
        b.state("a")
    with pytest.raises(IndexError):
        b.on(a, saen.TimeUp(1.0), 7)
    with pytest.raises(ValueError, match="not both"):
        b.position(a, "index.tip", to=(0, 0, 0), by=(0, 0, 0))
    with pytest.raises(ValueError):
        saen.TimeUp(float("nan"))
    b.position(a, "index.tpi", by=(0, 0, -0.01))
    b.on(a, saen.TimeUp(0.5), done)
    with pytest.raises(saen.SaenError, match="index.tpi"):
        b.build(a)


def test_builder_task_describes_itself():
    b = saen.TaskBuilder("reach", saen.Model("right-hand"))
    reach = b.state("reach")
    done = b.terminal("done")
    b.position(reach, "index.tip", by=(0.0, 0.0, -0.01), duration=0.5)
    b.force(reach, "thumb.distal.front", 0.5, duration=0.2)
    b.velocity(reach, "palm.center", (0, 0, 0), angular=(0, 0, 0))
    b.on(reach, saen.All([saen.TimeUp(0.2), saen.ReachedToPosition("index.tip", by=(0, 0, -0.01))]), done)
    b.on(reach, saen.Held(saen.ReachedToForce("thumb.distal.front", 0.5), 0.1), done)
    b.on(reach, saen.TimeUp(2.0), done)
    t = b.build(reach)
    assert t.states == ["reach", "done"] and t.robot == "right-hand"
    assert t.locations[:3] == ["index.tip", "thumb.distal.front", "palm.center"]
    assert t.scenario is None


def test_bad_scenario_file_raises_with_positions(tmp_path):
    bad = tmp_path / "bad.scenario.toml"
    bad.write_text('robot = "left-hand-arm"\nobjectz = 1\n')
    with pytest.raises(saen.TaskFileError) as info:
        saen.run(TASKS / "scissors.toml", scenario=bad, until=0.1)
    assert f"{bad}:2:1" in str(info.value)
    assert 2 in [d.line for d in info.value.diagnostics]
