"""saen: program a multi-fingered robot hand with a distributed touch sensor.

Python bindings of saen (the Rust workspace): robot models with forward
kinematics and point Jacobians, the weighted Moore-Penrose solve (eq. 12)
with the integrated error E (eq. 11), tasks as State Action Event Networks
(loaded from TOML task files or built with ``TaskBuilder``), events written in
Python, runs in the embedded simulator, run records as numpy arrays, and
the variants of ``saen sweep`` on Ray (``python -m saen.sweep``).

SI units throughout (m, rad, s, N); every pose, velocity and Jacobian is in
the robot's base frame (ROS REP 103). See docs/python.md.
"""

from __future__ import annotations

import json
from typing import Any, Mapping, Sequence

import numpy as np

from saen._saen import (
    All,
    Custom,
    Cycle,
    Diagnostic,
    DistanceWatch,
    EventSpec,
    ForceBelow,
    Held,
    Model,
    ReachedToForce,
    ReachedToPosition,
    Record,
    Run,
    SaenError,
    Signal,
    SweepReport,
    Task,
    TaskBuilder,
    TaskFileError,
    TimeUp,
    Transition,
    VariantRun,
    WatchIntegratedError,
    __version__,
    check,
    load,
    run,
    solve_request,
    sweep_check,
    sweep_report,
    sweep_variant,
)

__all__ = [
    "All",
    "Custom",
    "Cycle",
    "Diagnostic",
    "DistanceWatch",
    "EventSpec",
    "ForceBelow",
    "Held",
    "Model",
    "ReachedToForce",
    "ReachedToPosition",
    "Record",
    "Run",
    "SaenError",
    "Signal",
    "SweepReport",
    "Task",
    "TaskBuilder",
    "TaskFileError",
    "TimeUp",
    "Transition",
    "VariantRun",
    "WatchIntegratedError",
    "__version__",
    "check",
    "load",
    "run",
    "solve",
    "solve_request",
    "sweep_check",
    "sweep_report",
    "sweep_variant",
]


def _floats(values: Any) -> list[float]:
    return [float(v) for v in np.asarray(values, dtype=float).ravel()]


def solve(
    model: Model,
    q: Sequence[float] | np.ndarray,
    points: Sequence[Mapping[str, Any]],
    *,
    measured_force: Mapping[str, float] | None = None,
    period: float | None = None,
    damping: float | None = None,
    rank_tolerance: float | None = None,
    conflict_threshold: float | None = None,
    limits: bool | None = None,
) -> dict[str, Any]:
    """One control cycle of the eq. 12 solve, as ``saen solve`` does it.

    ``points`` are dicts in the ``saen solve`` request format: ``at`` (a
    location name or ``{"link": ..., "point": [x, y, z]}``) and exactly one of
    ``velocity`` (6 numbers, base frame), ``position`` (``{"to": [x, y, z]}``,
    optional ``rotation``, ``kp``) or ``force`` (``{"to": N}``, optional
    ``kf``); optional ``weight`` (6). Returns the answer of
    ``saen solve --json`` as a dict, with ``qdot`` as a numpy array:
    ``qdot`` (rad/s or m/s), ``E``, ``rank``, ``active``, ``method``,
    ``points`` (``share``, ``contribution``, ``residual``), ``saturated``,
    ``conflict``, ``warnings``.
    """
    request: dict[str, Any] = {"q": _floats(q), "points": [_plain(p) for p in points]}
    if measured_force:
        request["measured_force"] = {str(k): float(v) for k, v in measured_force.items()}
    options = {
        "period": period,
        "damping": damping,
        "rank_tolerance": rank_tolerance,
        "conflict_threshold": conflict_threshold,
        "limits": limits,
    }
    request["options"] = {k: v for k, v in options.items() if v is not None}
    answer = solve_request(model, json.dumps(request, allow_nan=False))
    answer["qdot"] = np.asarray(answer["qdot"], dtype=float)
    return answer


def _plain(value: Any) -> Any:
    """numpy arrays and scalars inside a point spec, as JSON-ready lists."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value
