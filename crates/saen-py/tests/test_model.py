"""saen.Model against `saen model --json` and `saen jacobian --json`."""

from __future__ import annotations

import numpy as np
import pytest

import saen

Q22 = [0.1, 0.4, -0.3, 0.2, 0.6, -0.1, 0.8, 0.3, 0.4, 0.3, 0.1,
       0.5, 0.6, 0.0, 0.5, 0.6, 0.2, 0.5, 0.6, 0.0, 0.5, 0.6]


def test_dofs_limits_locations_match_the_cli(cli_json):
    m = saen.Model("right-hand")
    ref = cli_json("model", "right-hand")
    assert m.name == ref["name"]
    assert m.dof == ref["dof"] == len(m.dof_names)
    assert m.dof_names == ref["dof_names"]
    assert m.locations == ref["locations"]
    assert m.links == ref["links"]
    assert m.limits.shape == (m.dof, 4)
    for row, lim in zip(m.limits, ref["dof_limits"]):
        assert row[0] == pytest.approx(lim["lower"], abs=1e-12)
        assert row[1] == pytest.approx(lim["upper"], abs=1e-12)


@pytest.mark.parametrize(
    "args, kwargs",
    [
        (["--at", "index.tip"], {"at": "index.tip"}),
        (["--at", "thumb.distal.front"], {"at": "thumb.distal.front"}),
        (["--link", "middle_distal", "--point", "0.02,0,0.001"],
         {"link": "middle_distal", "point": (0.02, 0.0, 0.001)}),
    ],
)
def test_fk_and_jacobian_equal_the_cli_to_1e12(cli_json, args, kwargs):
    m = saen.Model("left-hand-arm")
    q = ",".join(str(v) for v in Q22)
    ref = cli_json("jacobian", "left-hand-arm", "--q", q, *args)
    p, r = m.fk(Q22, **kwargs)
    j = m.jacobian(np.array(Q22), **kwargs)
    assert m.frame == ref["frame"]
    assert p.shape == (3,) and r.shape == (3, 3) and j.shape == (6, 22)
    np.testing.assert_allclose(p, ref["position"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(r, ref["rotation"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(j, ref["jacobian"], rtol=0, atol=1e-12)


def test_default_q_is_zero_and_rotation_is_orthonormal():
    m = saen.Model("right-hand")
    p0, r0 = m.fk(at="index.tip")
    p1, _ = m.fk(np.zeros(m.dof), at="index.tip")
    np.testing.assert_array_equal(p0, p1)
    np.testing.assert_allclose(r0 @ r0.T, np.eye(3), atol=1e-12)


def test_bad_inputs_raise_with_saens_message():
    m = saen.Model("right-hand")
    with pytest.raises(saen.SaenError, match="index.tip"):
        m.jacobian(at="index.tpi")
    with pytest.raises(saen.SaenError, match="did you mean `index_distal`"):
        m.jacobian(link="index_distl")
    with pytest.raises(ValueError, match="17 DOF"):
        m.fk([0.0, 1.0], at="index.tip")
    with pytest.raises(ValueError, match="not finite"):
        m.fk([float("nan")] * m.dof, at="index.tip")
    with pytest.raises(saen.SaenError):
        saen.Model("no-such-hand")
