"""saen.solve against `saen solve --json` on the CLI's own test request."""

from __future__ import annotations

import json

import numpy as np
import pytest

import saen
from conftest import ROOT

PINCH = ROOT / "crates" / "saen-cli" / "tests" / "data" / "solve-pinch.json"


def test_solve_equals_the_cli_to_1e12(cli_json):
    ref = cli_json("solve", "left-hand-arm", "--request", str(PINCH))
    req = json.loads(PINCH.read_text())
    m = saen.Model("left-hand-arm")
    out = saen.solve(
        m,
        np.array(req["q"]),
        req["points"],
        measured_force=req["measured_force"],
        **req["options"],
    )
    assert isinstance(out["qdot"], np.ndarray) and out["qdot"].shape == (22,)
    np.testing.assert_allclose(out["qdot"], ref["qdot"], rtol=0, atol=1e-12)
    assert out["E"] == pytest.approx(ref["E"], abs=1e-12)
    assert (out["rank"], out["active"], out["method"]) == (
        ref["rank"], ref["active"], ref["method"])
    assert len(out["points"]) == len(ref["points"]) == 4
    for a, b in zip(out["points"], ref["points"]):
        assert a["at"] == b["at"]
        assert a["share"] == pytest.approx(b["share"], abs=1e-12)
        np.testing.assert_allclose(a["residual"], b["residual"], rtol=0, atol=1e-12)
    assert out["saturated"] == ref["saturated"]
    assert out["conflict"] == ref["conflict"]
    assert sum(p["share"] for p in out["points"]) == pytest.approx(1.0, abs=1e-9)


def test_bad_requests_raise():
    m = saen.Model("left-hand-arm")
    q = np.zeros(22)
    with pytest.raises(saen.SaenError, match="unknown field"):
        saen.solve(m, q, [{"at": "index.tip", "velocty": [0] * 6}])
    with pytest.raises(saen.SaenError, match="index.tpi"):
        saen.solve(m, q, [{"at": "index.tpi", "velocity": [0] * 6}])
    with pytest.raises(ValueError):
        saen.solve(m, q, [{"at": "index.tip", "velocity": [float("nan")] * 6}])
