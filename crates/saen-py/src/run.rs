//! `saen.run`: a task in the embedded simulator (rapier3d plant, simulated
//! touch skin), as `saen run` does it, with the channels kept as numpy
//! arrays. The GIL is released while the simulation runs; Python events
//! re-take it for their call, and Ctrl-C is checked every 200 cycles. The
//! loop is `saen_session::run_session`, the one `saen run` runs.

use std::path::PathBuf;

use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use saen_record::{RecordConfig, RecordError, RunInfo};
use saen_session::{
    CycleView, Observer, ObserverError, Recording, SessionEnd, SessionOptions, StopFlag, Watched,
    run_session,
};
use saen_sim::{MetricChanges, Scenario, ScenarioError, Sim, SimConfig, SimPlant};
use saen_task::plant::Plant;
use saen_task::runner::{RunEnd, Runner, RunnerOptions};
use saen_touch::SensorConfig;

use crate::error::{file_err, saen_err};
use crate::event::ErrorSlot;
use crate::task::Task;

const WHO: &str = "run record";

/// Per-cycle channels, preallocated for the whole run.
struct Channels {
    t: Vec<f64>,
    q: Vec<f64>,
    qd: Vec<f64>,
    e: Vec<f64>,
    rank: Vec<i64>,
    state: Vec<i64>,
    forces: Vec<f64>,
}

impl Channels {
    fn with_capacity(cycles: usize, dof: usize, watched: usize) -> Self {
        Self {
            t: Vec::with_capacity(cycles),
            q: Vec::with_capacity(cycles * dof),
            qd: Vec::with_capacity(cycles * dof),
            e: Vec::with_capacity(cycles),
            rank: Vec::with_capacity(cycles),
            state: Vec::with_capacity(cycles),
            forces: Vec::with_capacity(cycles * watched),
        }
    }

    fn push(&mut self, runner: &Runner, watched: &Watched) {
        self.t.push(runner.time());
        self.q.extend_from_slice(runner.q());
        self.qd.extend_from_slice(runner.qdot());
        self.e.push(runner.report().error.total);
        self.rank.push(runner.report().rank as i64);
        self.state.push(runner.current().index() as i64);
        for k in 0..watched.names.len() {
            self.forces.push(watched.force(runner, k));
        }
    }
}

/// What `saen.run` watches on the session (`saen_session::run_session`, the
/// loop `saen run` uses): the channels, the scenario's metrics, the record
/// (the session's [`Recording`] plus the scenario's bodies), and the two
/// reasons to stop early that only Python has — an exception in a Python
/// event and Ctrl-C (checked every 200 cycles) — which raise the session's
/// stop flag.
struct PyObserver {
    ch: Channels,
    watched: Watched,
    recording: Option<Recording>,
    objects_every: u64,
    metrics: MetricChanges,
    metric_history: Vec<(f64, String, f64)>,
    slot: ErrorSlot,
    stop: StopFlag,
    interrupt: Option<PyErr>,
}

impl PyObserver {
    /// The scenario's bodies and object joints, on `/saen/objects`.
    fn objects(&mut self, t: f64, sim: &Sim) -> Result<(), RecordError> {
        let Some(rec) = self.recording.as_mut().and_then(Recording::recorder_mut) else {
            return Ok(());
        };
        let joints = sim.object_joints();
        rec.objects_at(
            t,
            &sim.object_poses(),
            joints.iter().map(|j| (j.name.as_str(), j.angle)),
        )
    }

    /// Keeps each metric's last value; a change goes to the history and the record.
    fn metrics(&mut self, t: f64, sim: &Sim) -> Result<(), RecordError> {
        let (history, recording) = (&mut self.metric_history, &mut self.recording);
        self.metrics.update(t, sim, |t, name, value| {
            history.push((t, name.to_string(), value));
            match recording.as_mut().and_then(Recording::recorder_mut) {
                Some(rec) => rec.metric(t, name, value),
                None => Ok(()),
            }
        })
    }
}

impl Observer<SimPlant> for PyObserver {
    fn cycle(&mut self, c: &CycleView<'_, SimPlant>) -> Result<(), ObserverError> {
        let err = |e| ObserverError::new(WHO, e);
        let sim = c.plant.sim();
        if self.objects_every == 1 || c.k % self.objects_every == 1 {
            self.objects(c.runner.time(), sim).map_err(err)?;
        }
        self.ch.push(c.runner, &self.watched);
        if let Some(rec) = self.recording.as_mut() {
            rec.record_cycle(c.runner).map_err(err)?;
        }
        self.metrics(c.plant.time(), sim).map_err(err)?;
        if self.slot.lock().map(|s| s.is_some()).unwrap_or(true) {
            self.stop.raise();
        }
        if c.k.is_multiple_of(200)
            && let Err(e) = Python::attach(|py| py.check_signals())
        {
            self.interrupt = Some(e);
            self.stop.raise();
        }
        Ok(())
    }

    fn finish(&mut self, _end: &SessionEnd) -> Result<(), ObserverError> {
        match self.recording.as_mut() {
            Some(r) => r.finalize().map_err(|e| ObserverError::new(WHO, e)),
            None => Ok(()),
        }
    }
}

/// One State switch of a run (the start has `from_state = None`).
#[pyclass(frozen, get_all, module = "saen")]
#[derive(Clone)]
pub struct Transition {
    /// Simulated time of the switch (s).
    pub t: f64,
    /// The State left, `None` at the start.
    pub from_state: Option<String>,
    /// The State entered.
    pub to_state: String,
    /// The event's label, e.g. `ReachedToForce(little.tip ≥ 0.5 N)`.
    pub event: String,
    /// The event's type, e.g. `ReachedToForce`.
    pub kind: String,
    /// The value that fired it (N, s, m, E …).
    pub value: f64,
}

#[pymethods]
impl Transition {
    fn __repr__(&self) -> String {
        format!(
            "Transition({:.3} s: {} → {} by {} ({:.4}))",
            self.t,
            self.from_state.as_deref().unwrap_or(""),
            self.to_state,
            self.event,
            self.value
        )
    }
}

/// The outcome of `saen.run`: transitions, summary, metrics, and the
/// per-cycle channels as numpy arrays (one row per control cycle).
#[pyclass(frozen, get_all, module = "saen")]
pub struct Run {
    /// Simulated time at the end of each cycle, shape (N,), s.
    pub time: Py<PyArray1<f64>>,
    /// Joint positions, shape (N, dof), rad (revolute) or m (prismatic).
    pub q: Py<PyArray2<f64>>,
    /// Joint velocities, shape (N, dof), rad/s or m/s.
    pub qdot: Py<PyArray2<f64>>,
    /// Integrated error E of each cycle's solve (eq. 11), shape (N,).
    #[pyo3(name = "E")]
    pub e: Py<PyArray1<f64>>,
    /// Rank of each cycle's solve, shape (N,).
    pub rank: Py<PyArray1<i64>>,
    /// Index into `states` of the State each cycle ran in, shape (N,).
    pub state: Py<PyArray1<i64>>,
    /// Normal force at each watched location, shape (N, len(watched)), N; NaN: no data.
    pub forces: Py<PyArray2<f64>>,
    /// The watched locations (those whose force an event reads), the columns of `forces`.
    pub watched: Vec<String>,
    /// DOF names, the columns of `q` and `qdot`.
    pub dof_names: Vec<String>,
    /// State names.
    pub states: Vec<String>,
    /// Every State switch, the start first.
    pub transitions: Vec<Transition>,
    /// Totals: `end`, `terminal`, `error`, `sim_time`, `wall_time`, `cycles`,
    /// `time_in_state`, `entries`, `loops`, `peak_E`, `peak_E_time`,
    /// `held_cycles`, `saturated_cycles`, `conflicts`.
    pub summary: Py<PyDict>,
    /// The scenario's task metrics (e.g. `cut_length_m`), last values.
    pub metrics: Py<PyDict>,
    /// Every change of a metric: `(t, name, value)`.
    pub metric_history: Vec<(f64, String, f64)>,
    /// The run record written, if `record` was given.
    pub record: Option<PathBuf>,
}

#[pymethods]
impl Run {
    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "Run({} cycles, {} transitions, end: {})",
            numpy::PyUntypedArrayMethods::len(self.time.bind(py)),
            self.transitions.len(),
            self.summary
                .bind(py)
                .get_item("end")
                .ok()
                .flatten()
                .map_or_else(|| "?".to_string(), |v| v.to_string())
        )
    }
}

/// A row-major (rows, cols) array from a flat vector.
fn array2(py: Python<'_>, flat: Vec<f64>, rows: usize, cols: usize) -> PyResult<Py<PyArray2<f64>>> {
    Ok(PyArray1::from_vec(py, flat).reshape([rows, cols])?.unbind())
}

/// Runs `task` in the simulator for `until` s of simulated time.
///
/// `task` is a `Task` or a task file path; `scenario` replaces the task's
/// scenario file; `record` writes an MCAP run record there. Raises
/// `TaskFileError` for a bad file, `SaenError` for a run that cannot start,
/// and re-raises an exception from a Python event (after finishing the record).
#[pyfunction]
#[pyo3(signature = (task, scenario=None, until=40.0, record=None))]
pub fn run(
    py: Python<'_>,
    task: &Bound<'_, PyAny>,
    scenario: Option<PathBuf>,
    until: f64,
    record: Option<PathBuf>,
) -> PyResult<Run> {
    if !(until.is_finite() && until > 0.0) {
        return Err(PyValueError::new_err(
            "until must be a positive number of seconds",
        ));
    }
    let task: Py<Task> = match task.cast::<Task>() {
        Ok(t) => t.clone().unbind(),
        Err(_) => Py::new(py, crate::task::load(py, task.extract::<PathBuf>()?)?)?,
    };
    let slot = ErrorSlot::default();
    let task = task.get().instantiate(py, &slot)?;
    let scenario_path = scenario.or_else(|| task.scenario.clone());
    let scenario = match &scenario_path {
        Some(p) => match Scenario::load(p) {
            Ok(s) => s,
            Err(ScenarioError::Config { diagnostics }) => return Err(file_err(py, &diagnostics)),
            Err(e) => return Err(saen_err(e)),
        },
        None => Scenario::robot_only(task.robot.name()),
    };
    let sim = Sim::new(&task.robot, &scenario, SimConfig::default()).map_err(saen_err)?;
    let mut plant = SimPlant::new(sim, &SensorConfig::default()).map_err(saen_err)?;
    let mut info = RunInfo::from_task(&task);
    info.base_in_world = plant.sim().base_pose();
    info.scenario = Some(scenario.name.clone());
    let config = RecordConfig::default();
    let objects_every = u64::from(config.transforms_every.max(1));
    let period = task.settings.period;
    let mut runner = Runner::new(task, &mut plant, &RunnerOptions::default()).map_err(saen_err)?;
    let recording = match &record {
        Some(p) => Some(Recording::create(p, &info, config, &runner).map_err(saen_err)?),
        None => None,
    };
    let watched = Watched::new(&runner);
    let dof = runner.q().len();
    let cycles = (until / period).ceil() as usize + 2;
    let options = SessionOptions {
        until,
        ..SessionOptions::default()
    };
    let mut observer = PyObserver {
        ch: Channels::with_capacity(cycles, dof, watched.names.len()),
        watched,
        recording,
        objects_every,
        metrics: MetricChanges::default(),
        metric_history: Vec::new(),
        slot: slot.clone(),
        stop: options.stop.clone(),
        interrupt: None,
    };
    let end = py
        .detach(|| run_session(&mut runner, &mut plant, &options, &mut [&mut observer]))
        .map_err(saen_err)?;
    if let Some(e) = slot.lock().ok().and_then(|mut s| s.take()) {
        return Err(e);
    }
    if let Some(e) = observer.interrupt.take() {
        return Err(e);
    }
    finish(py, &runner, &end, observer, record)
}

/// Collects the Run: arrays, transitions, summary.
fn finish(
    py: Python<'_>,
    runner: &Runner,
    ending: &SessionEnd,
    observer: PyObserver,
    record: Option<PathBuf>,
) -> PyResult<Run> {
    let PyObserver {
        ch,
        watched,
        recording,
        metrics: last_metrics,
        metric_history,
        ..
    } = observer;
    let task = runner.task();
    let name = |s: saen_task::StateId| task.state(s).name.clone();
    let transitions = runner
        .trace()
        .iter()
        .map(|t| Transition {
            t: t.t,
            from_state: t.from.map(name),
            to_state: name(t.to),
            event: t.event.clone(),
            kind: t.kind.clone(),
            value: t.value,
        })
        .collect();
    let st = runner.stats();
    let summary = PyDict::new(py);
    let (end, terminal) = match (&ending.end, &ending.failure) {
        (_, Some(_)) => ("error", None),
        (RunEnd::Terminal(s), _) => ("terminal", Some(name(*s))),
        (RunEnd::TimeLimit, _) => ("time limit", None),
        (RunEnd::Interrupted, _) => ("interrupted", None),
    };
    summary.set_item("end", end)?;
    summary.set_item("terminal", terminal)?;
    summary.set_item("error", ending.failure.clone())?;
    summary.set_item("sim_time", ending.plant_time)?;
    summary.set_item("wall_time", ending.wall_s)?;
    summary.set_item("cycles", st.cycles)?;
    let time_in = PyDict::new(py);
    let entries = PyDict::new(py);
    for id in task.state_ids() {
        time_in.set_item(name(id), st.time_in_state[id.index()])?;
        entries.set_item(name(id), st.entries[id.index()])?;
    }
    summary.set_item("time_in_state", time_in)?;
    summary.set_item("entries", entries)?;
    let loops = st.loops_completed();
    summary.set_item("loops", loops)?;
    summary.set_item("peak_E", st.peak_e.0)?;
    summary.set_item("peak_E_time", st.peak_e.1)?;
    summary.set_item("held_cycles", st.held_cycles)?;
    summary.set_item("saturated_cycles", st.saturated_cycles)?;
    summary.set_item("conflicts", st.conflicts)?;
    let metrics = PyDict::new(py);
    for (n, v) in last_metrics.last() {
        metrics.set_item(n, v)?;
    }
    let (n, dof, nw) = (ch.t.len(), runner.q().len(), watched.names.len());
    Ok(Run {
        time: PyArray1::from_vec(py, ch.t).unbind(),
        q: array2(py, ch.q, n, dof)?,
        qdot: array2(py, ch.qd, n, dof)?,
        e: PyArray1::from_vec(py, ch.e).unbind(),
        rank: PyArray1::from_vec(py, ch.rank).unbind(),
        state: PyArray1::from_vec(py, ch.state).unbind(),
        forces: array2(py, ch.forces, n, nw)?,
        watched: watched.names,
        dof_names: task.robot.model.dof_names().map(str::to_string).collect(),
        states: task.states.iter().map(|s| s.name.clone()).collect(),
        transitions,
        summary: summary.unbind(),
        metrics: metrics.unbind(),
        metric_history,
        record: recording
            .as_ref()
            .and_then(Recording::summary)
            .map(|r| r.path.clone())
            .or(record),
    })
}
