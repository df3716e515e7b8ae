"""Type stubs of the extension module saen._saen (re-exported by saen)."""

from os import PathLike
from pathlib import Path
from typing import Any, Callable, Sequence

import numpy as np
import numpy.typing as npt

__version__: str

_Path = str | PathLike[str]
_F = npt.NDArray[np.float64]
_I = npt.NDArray[np.int64]

class SaenError(Exception):
    """An error reported by saen; the message is saen's own text."""

class TaskFileError(SaenError):
    """A task or scenario file with problems (``file:line:col: error: ...``)."""
    diagnostics: list[Diagnostic]

class Model:
    """A robot: a shipped name or a path to a ``.urdf`` / ``.hand.toml``."""
    def __init__(self, name_or_path: str) -> None: ...
    @property
    def name(self) -> str: ...
    @property
    def frame(self) -> str:
        """The base frame (root link) every pose and Jacobian is in."""
    @property
    def dof(self) -> int: ...
    @property
    def dof_names(self) -> list[str]: ...
    @property
    def limits(self) -> _F:
        """(dof, 4): lower, upper, velocity, effort; +-inf where unbounded."""
    @property
    def locations(self) -> list[str]: ...
    @property
    def links(self) -> list[str]: ...
    def fk(
        self,
        q: Sequence[float] | _F | None = None,
        at: str | None = None,
        link: str | None = None,
        point: Sequence[float] | None = None,
    ) -> tuple[_F, _F]:
        """(position (3,) m, rotation (3, 3)) of a point in the base frame."""
    def jacobian(
        self,
        q: Sequence[float] | _F | None = None,
        at: str | None = None,
        link: str | None = None,
        point: Sequence[float] | None = None,
    ) -> _F:
        """(6, dof) point Jacobian, rows vx vy vz wx wy wz, base frame."""

def solve_request(model: Model, request: str) -> dict[str, Any]:
    """Solves a ``saen solve`` request given as JSON text."""

class Diagnostic:
    severity: str
    message: str
    file: str
    line: int | None
    column: int | None
    help: str | None

def check(path: _Path) -> list[Diagnostic]:
    """Every problem of a task file (errors and warnings)."""

class EventSpec:
    """An event for ``TaskBuilder.on``."""

class Cycle:
    """What a ``Custom`` event's callable receives each control cycle."""
    time: float
    time_in_state: float
    E: float
    forces: list[float | None]
    positions: list[tuple[float, float, float] | None]

def TimeUp(after: float) -> EventSpec: ...
def ReachedToForce(at: str, force: float) -> EventSpec: ...
def ForceBelow(at: str, force: float) -> EventSpec: ...
def ReachedToPosition(
    at: str,
    *,
    to: Sequence[float] | None = None,
    by: Sequence[float] | None = None,
    tolerance: float = 0.002,
) -> EventSpec: ...
def DistanceWatch(a: str, b: str, distance: float) -> EventSpec: ...
def WatchIntegratedError(above: float) -> EventSpec: ...
def Signal(name: str) -> EventSpec: ...
def All(of: Sequence[EventSpec]) -> EventSpec: ...
def Held(event: EventSpec, duration: float) -> EventSpec: ...
def Custom(
    func: Callable[[Cycle], float | bool | None],
    reads: Sequence[str] = ...,
    label: str | None = None,
) -> EventSpec: ...

class Task:
    @property
    def name(self) -> str: ...
    @property
    def robot(self) -> str: ...
    @property
    def states(self) -> list[str]: ...
    @property
    def scenario(self) -> Path | None: ...
    @property
    def locations(self) -> list[str]: ...

def load(path: _Path) -> Task:
    """Loads and checks a task file; raises TaskFileError with positions."""

_Gain = float | Sequence[float] | Sequence[Sequence[float]]
_Weight = float | Sequence[float]

class TaskBuilder:
    def __init__(self, name: str, model: Model | str) -> None: ...
    def state(self, name: str, description: str = "") -> int: ...
    def terminal(self, name: str, description: str = "") -> int: ...
    def settings(
        self,
        *,
        period: float | None = None,
        kp: _Gain | None = None,
        kf: _Gain | None = None,
        conflict_threshold: float | None = None,
        damping: float | None = None,
        skin_stiffness: float | None = None,
    ) -> None: ...
    def scenario(self, path: _Path) -> None: ...
    def position(
        self,
        state: int,
        at: str,
        *,
        to: Sequence[float] | None = None,
        by: Sequence[float] | None = None,
        duration: float = 1.0,
        orientation: str | Sequence[Sequence[float]] | None = None,
        end_velocity: Sequence[float] | None = None,
        kp: _Gain | None = None,
        weight: _Weight | None = None,
        point: Sequence[float] | None = None,
    ) -> None: ...
    def velocity(
        self,
        state: int,
        at: str,
        linear: Sequence[float] | None = None,
        *,
        angular: Sequence[float] | None = None,
        ramp: float = 0.0,
        weight: _Weight | None = None,
        point: Sequence[float] | None = None,
    ) -> None: ...
    def force(
        self,
        state: int,
        at: str,
        force: float,
        *,
        duration: float = 0.0,
        kf: _Gain | None = None,
        weight: _Weight | None = None,
        point: Sequence[float] | None = None,
    ) -> None: ...
    def on(self, state: int, event: EventSpec, to: int) -> None: ...
    def build(self, start: int) -> Task: ...

class Transition:
    t: float
    from_state: str | None
    to_state: str
    event: str
    kind: str
    value: float

class Run:
    time: _F
    q: _F
    qdot: _F
    E: _F
    rank: _I
    state: _I
    forces: _F
    watched: list[str]
    dof_names: list[str]
    states: list[str]
    transitions: list[Transition]
    summary: dict[str, Any]
    metrics: dict[str, float]
    metric_history: list[tuple[float, str, float]]
    record: Path | None

def run(
    task: Task | _Path,
    scenario: _Path | None = None,
    until: float = 40.0,
    record: _Path | None = None,
) -> Run:
    """Runs a task in the embedded simulator (GIL released while it runs)."""

class Record:
    path: Path
    task: str
    cut: bool
    joint_time: _F
    q: _F
    qdot: _F
    joint_names: list[str]
    control_time: _F
    E: _F
    rank: _I
    state: list[str]
    touch_time: _F
    forces: dict[str, _F]
    transitions: list[Transition]
    metrics: list[tuple[float, str, float]]
    def __init__(self, path: _Path) -> None: ...

class VariantRun:
    """One variant of a sweep, judged (picklable: Ray returns it from a worker)."""
    index: int
    seed: int
    success: bool
    end: str
    wall_s: float
    sim_s: float
    def json(self) -> str:
        """One entry of ``saen sweep --out``'s ``runs``, as JSON text."""

class SweepReport:
    successes: int
    rate: float
    wilson95: tuple[float, float]
    def text(self) -> str:
        """What ``saen sweep`` prints."""
    def json(self) -> str:
        """What ``saen sweep --out`` writes (without the final newline)."""

def sweep_check(task: _Path, scenario: _Path | None = None) -> str | None:
    """Raises unless the task's scenario can be swept; ``saen sweep``'s warning or None."""

def sweep_variant(
    task: _Path,
    index: int,
    seed: int = 0,
    until: float = 40.0,
    scenario: _Path | None = None,
) -> VariantRun:
    """Variant ``index`` of seed ``seed``, run and judged as ``saen sweep`` does (GIL released)."""

def sweep_report(
    task: _Path,
    runs: Sequence[VariantRun],
    seed: int,
    until: float,
    jobs: int,
    wall_s: float,
) -> SweepReport:
    """The report of variants 0..len(runs) (each once, any order)."""
