"""Sweeps from Python (issue 12): variants run one by one, or as Ray tasks
on a local cluster, give exactly the report of `saen sweep` for the same
seed. Short runs (4 s of the chopsticks task, by when both chopsticks are
in the hand, and 4 variants) keep CI quick."""

from __future__ import annotations

import json
import os
import pickle
import subprocess
import sys
from pathlib import Path

import pytest

import saen
from conftest import ROOT

TASK = "tasks/chopsticks.toml"  # as the user names it: the report's replay line shows it
UNTIL = 4.0
SEED = 7
ray = pytest.importorskip("ray")


def _cli_sweep(saen_bin: Path, out: Path, variants: int) -> str:
    args = [str(saen_bin), "sweep", TASK, "--variants", str(variants), "--seed", str(SEED),
            "--until", str(UNTIL), "--jobs", "2", "--quiet", "--out", str(out)]
    return subprocess.run(args, cwd=ROOT, check=True, capture_output=True, text=True).stdout


def _without_wall(report: dict) -> dict:
    """The report less what depends on the machine: wall times and the worker count."""
    r = {k: v for k, v in report.items() if k not in ("wall_s", "jobs")}
    r["runs"] = [{k: v for k, v in run.items() if k != "wall_s"} for run in report["runs"]]
    return r


def _text_without_wall(text: str) -> list[str]:
    return [line for line in text.splitlines() if not line.startswith(("wall:", "results:"))]


@pytest.fixture(scope="module")
def cli(saen_bin, tmp_path_factory):
    out = tmp_path_factory.mktemp("cli") / "sweep.json"
    text = _cli_sweep(saen_bin, out, 4)
    return text, json.loads(out.read_text())


@pytest.fixture(scope="module")
def local_ray():
    ray.init(num_cpus=2, include_dashboard=False)
    yield ray
    ray.shutdown()


def test_issue_12_ray_sweep_equals_saen_sweep(cli, local_ray, monkeypatch):
    from saen.sweep import run_sweep

    monkeypatch.chdir(ROOT)
    text, report = cli
    runs, wall_s = run_sweep(local_ray, str(ROOT / TASK), 4, SEED, UNTIL)
    assert sorted(r.index for r in runs) == [0, 1, 2, 3]
    ours = saen.sweep_report(TASK, runs, SEED, UNTIL, 2, wall_s)
    assert _without_wall(json.loads(ours.json())) == _without_wall(report)
    assert _text_without_wall(ours.text()) == _text_without_wall(text)
    assert ours.successes == report["successes"] and ours.rate == report["rate"]
    assert list(ours.wilson95) == report["wilson95"]
    # Each variant drew something from the scenario's [sweep] ranges, and the draws differ.
    samples = [r["samples"] for r in report["runs"]]
    assert all(samples) and len({json.dumps(s) for s in samples}) == 4
    # … and the compared outcomes are numbers that differ between variants.
    offsets = [r["outcomes"][1]["value"] for r in report["runs"]]
    assert all(isinstance(v, float) for v in offsets) and len(set(offsets)) == 4


def test_issue_12_python_m_saen_sweep_writes_the_cli_json(cli, saen_bin, tmp_path):
    text, report = cli
    out = tmp_path / "ray.json"
    env = {**os.environ, "RAY_USAGE_STATS_ENABLED": "0"}
    proc = subprocess.run(
        [sys.executable, "-m", "saen.sweep", TASK, "--variants", "4", "--seed", str(SEED),
         "--until", str(UNTIL), "--num-cpus", "2", "--quiet", "--out", str(out)],
        cwd=ROOT, env=env, check=True, capture_output=True, text=True)
    ours = json.loads(out.read_text())
    assert ours["jobs"] == 2
    assert _without_wall(ours) == _without_wall(report)
    assert _text_without_wall(proc.stdout) == _text_without_wall(text)
    assert f"results: {out}" in proc.stdout


def test_a_variant_survives_pickling_exactly_and_the_report_takes_any_order():
    a = saen.sweep_variant(ROOT / TASK, 1, seed=SEED, until=0.2)
    b = saen.sweep_variant(ROOT / TASK, 0, seed=SEED, until=0.2)
    back = pickle.loads(pickle.dumps(a))
    assert isinstance(back, saen.VariantRun)
    assert back.json() == a.json() and (back.index, back.seed, back.end) == (1, SEED, a.end)
    r1 = saen.sweep_report(TASK, [a, b], SEED, 0.2, 1, 1.0)
    r2 = saen.sweep_report(TASK, [b, back], SEED, 0.2, 1, 1.0)
    assert r1.json() == r2.json() and r1.text() == r2.text()
    # The report checks it was given variants 0..n of its seed, each once.
    with pytest.raises(ValueError, match="variants 0..2"):
        saen.sweep_report(TASK, [a, a], SEED, 0.2, 1, 1.0)
    with pytest.raises(ValueError, match="of seed 8"):
        saen.sweep_report(TASK, [a, b], SEED + 1, 0.2, 1, 1.0)


def test_sweep_errors_are_saen_errors(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('name = "x"\nrobot = "right-hand"\nstart = "a"\n[[state]]\nname = "a"\nbogus = 1\n')
    with pytest.raises(saen.TaskFileError, match=r"bad\.toml:\d+:\d+"):
        saen.sweep_variant(bad, 0)
    # A task without a scenario cannot be swept (the text of `saen sweep`).
    no_scenario = ROOT / "tasks" / "hardware" / "right-hand-first-move.toml"
    with pytest.raises(saen.SaenError, match="names no scenario"):
        saen.sweep_check(no_scenario)
    with pytest.raises(ValueError, match="until"):
        saen.sweep_variant(ROOT / TASK, 0, until=0.0)
