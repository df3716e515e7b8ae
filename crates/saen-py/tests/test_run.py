"""saen.run: channels with the right shapes and units, the builder's
scissors equal to the file's, Python events, and the record read back."""

from __future__ import annotations

import importlib.util

import numpy as np
import pytest

import saen
from conftest import ROOT, TASKS

UNTIL = 3.0  # through initial (0.3 s) and setup (2 s) into wait


def scissors_example():
    path = ROOT / "examples" / "python" / "scissors.py"
    spec = importlib.util.spec_from_file_location("scissors_example", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def file_run(tmp_path_factory):
    rec = tmp_path_factory.mktemp("rec") / "run.mcap"
    return saen.run(TASKS / "scissors.toml", until=UNTIL, record=rec)


def test_run_arrays_have_shapes_and_units(file_run):
    r = file_run
    n = len(r.time)
    # One row per 5 ms cycle (its sensor time), from 0 until the clock reaches UNTIL.
    np.testing.assert_allclose(np.diff(r.time), 0.005, atol=1e-9)
    assert r.time[0] == 0.0
    assert r.time[-1] == pytest.approx(UNTIL, abs=1e-9) and n == round(UNTIL / 0.005) + 1
    assert r.q.shape == r.qdot.shape == (n, 22) and r.dof_names == saen.Model("left-hand-arm").dof_names
    assert r.E.shape == r.rank.shape == r.state.shape == (n,)
    assert np.isfinite(r.q).all() and np.isfinite(r.E).all() and (r.E >= 0).all()
    # Joint positions are radians within the model's limits (small tolerance for the servos).
    lim = saen.Model("left-hand-arm").limits
    assert (r.q >= lim[:, 0] - 0.05).all() and (r.q <= lim[:, 1] + 0.05).all()
    assert r.watched == ["little.tip", "index.proximal.radial", "thumb.distal.front", "index.distal.front", "index.proximal.back"]
    assert r.forces.shape == (n, 5)
    assert [t.to_state for t in r.transitions] == ["initial", "setup", "wait"]
    assert r.transitions[1].t == pytest.approx(0.3, abs=0.006) and r.transitions[1].kind == "TimeUp"
    assert [r.states[i] for i in (r.state[0], r.state[-1])] == ["initial", "wait"]
    s = r.summary
    assert s["end"] == "time limit" and s["cycles"] == n
    assert s["time_in_state"]["setup"] == pytest.approx(2.0, abs=0.006)
    assert set(r.metrics) >= {"cut_length_m"}


def test_record_reads_back_what_the_run_saw(file_run):
    rec = saen.Record(file_run.record)
    assert not rec.cut and rec.task == "scissors"
    assert rec.joint_names == file_run.dof_names
    assert rec.q.shape[1] == 22
    assert len(rec.q) == len(file_run.q) and len(rec.E) == len(file_run.E)
    # The record's JSON text round-trips to within an ulp.
    np.testing.assert_allclose(rec.q, file_run.q, rtol=0, atol=1e-12)
    np.testing.assert_allclose(rec.E, file_run.E, rtol=0, atol=1e-12)
    np.testing.assert_allclose(rec.control_time, file_run.time, rtol=0, atol=1e-12)
    assert [t.to_state for t in rec.transitions] == [t.to_state for t in file_run.transitions]
    assert set(rec.forces) == set(file_run.watched)
    with pytest.raises(saen.SaenError):
        saen.Record(ROOT / "no-such.mcap")


def test_builder_scissors_equals_the_task_file(file_run):
    r = saen.run(scissors_example().scissors_task(), until=UNTIL)
    assert [(t.t, t.to_state, t.event) for t in r.transitions] == [
        (t.t, t.to_state, t.event) for t in file_run.transitions]
    np.testing.assert_array_equal(r.q, file_run.q)
    np.testing.assert_array_equal(r.E, file_run.E)
    assert r.watched == file_run.watched


def _timer_task(event):
    b = saen.TaskBuilder("timer", "right-hand")
    a = b.state("a")
    done = b.terminal("done")
    b.position(a, "index.tip", by=(0.0, 0.0, -0.005), duration=0.3)
    b.on(a, event, done)
    return b.build(a)


def test_custom_python_event_fires_like_the_builtin():
    seen = []

    def after_quarter(c: saen.Cycle):
        seen.append((c.time_in_state, c.forces[0], c.positions[0]))
        return c.time_in_state if c.time_in_state >= 0.25 - 1e-9 else None

    custom = saen.run(_timer_task(saen.Custom(after_quarter, reads=["index.tip"])), until=1.0)
    builtin = saen.run(_timer_task(saen.TimeUp(0.25)), until=1.0)
    assert custom.summary["end"] == builtin.summary["end"] == "terminal"
    assert custom.transitions[-1].t == builtin.transitions[-1].t
    assert custom.transitions[-1].event.startswith("Custom(after_quarter")
    # Checked every cycle after the one that entered the State.
    assert len(seen) == len(custom.time) - 1
    assert all(len(p) == 3 for _, _, p in seen)


def test_exception_in_a_python_event_is_reraised():
    def broken(c):
        if c.time_in_state > 0.05:
            raise RuntimeError("boom from the event")
        return None

    with pytest.raises(RuntimeError, match="boom from the event"):
        saen.run(_timer_task(saen.Custom(broken)), until=1.0)

    with pytest.raises(ValueError, match="expected None, a bool or a number"):
        saen.run(_timer_task(saen.Custom(lambda c: "yes")), until=0.1)


def test_bad_until_raises():
    with pytest.raises(ValueError):
        saen.run(TASKS / "scissors.toml", until=float("inf"))
