//! Events for tasks built in Python: the built-in kinds as `EventSpec`
//! values (location names, resolved when the task is built) and `Custom`,
//! an event whose condition is a Python callable evaluated each cycle.

use std::fmt;
use std::sync::{Arc, Mutex};

use nalgebra::{Point3, Vector3};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use saen_task::{
    All, DistanceWatch, Event, EventContext, ForceBelow, Held, LocationIx, PositionTarget,
    ReachedToForce, ReachedToPosition, Signal, TaskBuilder, TaskError, TimeUp,
    WatchIntegratedError,
};

/// The first exception a Python event raised during a run; the run stops
/// at the end of that cycle and re-raises it.
pub type ErrorSlot = Arc<Mutex<Option<PyErr>>>;

/// What an event is, with locations by name.
#[derive(Debug)]
pub enum Spec {
    TimeUp(f64),
    ReachedToForce(String, f64),
    ForceBelow(String, f64),
    ReachedToPosition {
        at: String,
        target: PositionTarget,
        tolerance: f64,
    },
    DistanceWatch(String, String, f64),
    WatchIntegratedError(f64),
    Signal(String),
    All(Vec<Spec>),
    Held(Box<Spec>, f64),
    Custom {
        func: Py<PyAny>,
        reads: Vec<String>,
        label: String,
    },
}

/// An event to put in an EventList with `TaskBuilder.on` (made by
/// `saen.TimeUp`, `saen.ReachedToForce`, …, `saen.Custom`).
#[pyclass(frozen, module = "saen")]
pub struct EventSpec {
    pub(crate) spec: Arc<Spec>,
}

impl EventSpec {
    fn of(spec: Spec) -> Self {
        Self {
            spec: Arc::new(spec),
        }
    }
}

#[pymethods]
impl EventSpec {
    fn __repr__(&self) -> String {
        match &*self.spec {
            Spec::Custom { label, .. } => format!("Custom({label})"),
            s => format!("{s:?}"),
        }
    }
}

fn finite(name: &str, v: f64) -> PyResult<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(PyValueError::new_err(format!("{name} must be finite")))
    }
}

fn non_negative(name: &str, v: f64) -> PyResult<f64> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(PyValueError::new_err(format!("{name} must be ≥ 0")))
    }
}

/// Fires after `after` seconds in the State (value: the time in the State).
#[pyfunction(name = "TimeUp")]
pub fn time_up(after: f64) -> PyResult<EventSpec> {
    Ok(EventSpec::of(Spec::TimeUp(non_negative("after", after)?)))
}

/// Fires when the normal force at `at` reaches `force` N (value: the force).
#[pyfunction(name = "ReachedToForce")]
pub fn reached_to_force(at: String, force: f64) -> PyResult<EventSpec> {
    Ok(EventSpec::of(Spec::ReachedToForce(
        at,
        finite("force", force)?,
    )))
}

/// Fires when the normal force at `at` drops below `force` N (contact lost).
#[pyfunction(name = "ForceBelow")]
pub fn force_below(at: String, force: f64) -> PyResult<EventSpec> {
    Ok(EventSpec::of(Spec::ForceBelow(at, finite("force", force)?)))
}

/// Fires when `at` is within `tolerance` m of `to` (base frame, m) or of
/// its position at the State's entry plus `by` (value: the distance).
#[pyfunction(name = "ReachedToPosition")]
#[pyo3(signature = (at, *, to=None, by=None, tolerance=0.002))]
pub fn reached_to_position(
    at: String,
    to: Option<[f64; 3]>,
    by: Option<[f64; 3]>,
    tolerance: f64,
) -> PyResult<EventSpec> {
    let target = match (to, by) {
        (Some(p), None) => PositionTarget::Absolute(Point3::from(vec3("to", p)?)),
        (None, Some(d)) => PositionTarget::FromEntry(vec3("by", d)?),
        _ => return Err(PyValueError::new_err("give `to` or `by`, not both")),
    };
    Ok(EventSpec::of(Spec::ReachedToPosition {
        at,
        target,
        tolerance: non_negative("tolerance", tolerance)?,
    }))
}

/// Fires when locations `a` and `b` come closer than `distance` m.
#[pyfunction(name = "DistanceWatch")]
pub fn distance_watch(a: String, b: String, distance: f64) -> PyResult<EventSpec> {
    Ok(EventSpec::of(Spec::DistanceWatch(
        a,
        b,
        non_negative("distance", distance)?,
    )))
}

/// Fires when the integrated error E (eq. 11) exceeds `above`.
#[pyfunction(name = "WatchIntegratedError")]
pub fn watch_integrated_error(above: f64) -> PyResult<EventSpec> {
    Ok(EventSpec::of(Spec::WatchIntegratedError(non_negative(
        "above", above,
    )?)))
}

/// Fires when the named signal was sent to the runner.
#[pyfunction(name = "Signal")]
pub fn signal(name: String) -> EventSpec {
    EventSpec::of(Spec::Signal(name))
}

/// Fires when every event of `of` holds in the same cycle.
#[pyfunction(name = "All")]
pub fn all(of: Vec<PyRef<'_, EventSpec>>) -> PyResult<EventSpec> {
    let specs = of
        .iter()
        .map(|e| clone_spec(&e.spec))
        .collect::<PyResult<_>>()?;
    Ok(EventSpec::of(Spec::All(specs)))
}

/// Fires when `event` has held in every cycle for `duration` s.
#[pyfunction(name = "Held")]
pub fn held(event: PyRef<'_, EventSpec>, duration: f64) -> PyResult<EventSpec> {
    Ok(EventSpec::of(Spec::Held(
        Box::new(clone_spec(&event.spec)?),
        non_negative("duration", duration)?,
    )))
}

/// An event written in Python: `func(cycle)` is called every control cycle
/// while its State runs, with a `saen.Cycle` (times, E, and the force and
/// position of each location in `reads`). It fires when it returns a number
/// (the value recorded in the trace) or `True` (value 1); `None` or `False`
/// keep waiting. An exception stops the run and is re-raised by `saen.run`.
#[pyfunction(name = "Custom")]
#[pyo3(signature = (func, reads=Vec::new(), label=None))]
pub fn custom(
    py: Python<'_>,
    func: Py<PyAny>,
    reads: Vec<String>,
    label: Option<String>,
) -> PyResult<EventSpec> {
    if !func.bind(py).is_callable() {
        return Err(PyValueError::new_err("Custom: `func` must be callable"));
    }
    let label = match label {
        Some(l) => l,
        None => func
            .bind(py)
            .getattr("__name__")
            .and_then(|n| n.extract::<String>())
            .unwrap_or_else(|_| "python".to_string()),
    };
    Ok(EventSpec::of(Spec::Custom { func, reads, label }))
}

fn vec3(name: &str, v: [f64; 3]) -> PyResult<Vector3<f64>> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(Vector3::from(v))
    } else {
        Err(PyValueError::new_err(format!("{name} must be finite")))
    }
}

/// A deep copy (the callable is shared, not copied).
fn clone_spec(s: &Spec) -> PyResult<Spec> {
    Ok(match s {
        Spec::TimeUp(a) => Spec::TimeUp(*a),
        Spec::ReachedToForce(a, f) => Spec::ReachedToForce(a.clone(), *f),
        Spec::ForceBelow(a, f) => Spec::ForceBelow(a.clone(), *f),
        Spec::ReachedToPosition {
            at,
            target,
            tolerance,
        } => Spec::ReachedToPosition {
            at: at.clone(),
            target: *target,
            tolerance: *tolerance,
        },
        Spec::DistanceWatch(a, b, d) => Spec::DistanceWatch(a.clone(), b.clone(), *d),
        Spec::WatchIntegratedError(t) => Spec::WatchIntegratedError(*t),
        Spec::Signal(n) => Spec::Signal(n.clone()),
        Spec::All(v) => Spec::All(v.iter().map(clone_spec).collect::<PyResult<_>>()?),
        Spec::Held(e, d) => Spec::Held(Box::new(clone_spec(e)?), *d),
        Spec::Custom { func, reads, label } => Spec::Custom {
            func: Python::attach(|py| func.clone_ref(py)),
            reads: reads.clone(),
            label: label.clone(),
        },
    })
}

/// Builds the saen event, resolving location names through the builder.
pub fn build(b: &mut TaskBuilder, s: &Spec, slot: &ErrorSlot) -> Result<Box<dyn Event>, TaskError> {
    Ok(match s {
        Spec::TimeUp(after) => Box::new(TimeUp { duration: *after }),
        Spec::ReachedToForce(at, f) => Box::new(ReachedToForce {
            at: b.location(at)?,
            threshold: *f,
        }),
        Spec::ForceBelow(at, f) => Box::new(ForceBelow {
            at: b.location(at)?,
            threshold: *f,
        }),
        Spec::ReachedToPosition {
            at,
            target,
            tolerance,
        } => Box::new(ReachedToPosition::new(b.location(at)?, *target, *tolerance)),
        Spec::DistanceWatch(a, bb, d) => Box::new(DistanceWatch {
            a: b.location(a)?,
            b: b.location(bb)?,
            distance: *d,
        }),
        Spec::WatchIntegratedError(t) => Box::new(WatchIntegratedError { threshold: *t }),
        Spec::Signal(n) => Box::new(Signal { name: n.clone() }),
        Spec::All(v) => Box::new(All {
            events: v
                .iter()
                .map(|e| build(b, e, slot))
                .collect::<Result<_, _>>()?,
        }),
        Spec::Held(e, d) => Box::new(Held::new(build(b, e, slot)?, *d)),
        Spec::Custom { func, reads, label } => Box::new(PyEvent {
            func: Python::attach(|py| func.clone_ref(py)),
            reads: reads
                .iter()
                .map(|r| b.location(r))
                .collect::<Result<_, _>>()?,
            label: label.clone(),
            slot: Arc::clone(slot),
        }),
    })
}

/// What a `Custom` event's callable receives each cycle.
#[pyclass(frozen, get_all, module = "saen")]
pub struct Cycle {
    /// Time since the task started (s).
    pub time: f64,
    /// Time since the State was entered (s).
    pub time_in_state: f64,
    /// Integrated error E of the last solve (eq. 11).
    #[pyo3(name = "E")]
    pub e: f64,
    /// Normal force (N) at each location of `reads`, `None` without data.
    pub forces: Vec<Option<f64>>,
    /// Position (base frame, m) of each location of `reads`.
    pub positions: Vec<Option<(f64, f64, f64)>>,
}

/// A Python callable as a saen [`Event`].
struct PyEvent {
    func: Py<PyAny>,
    reads: Vec<LocationIx>,
    label: String,
    slot: ErrorSlot,
}

impl fmt::Debug for PyEvent {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Custom({})", self.label)
    }
}

impl PyEvent {
    fn fail(&self, e: PyErr) {
        if let Ok(mut s) = self.slot.lock()
            && s.is_none()
        {
            *s = Some(e);
        }
    }

    fn call(&self, py: Python<'_>, ctx: &EventContext<'_>) -> PyResult<Option<f64>> {
        let cycle = Cycle {
            time: ctx.time,
            time_in_state: ctx.time_in_state,
            e: ctx.integrated_error,
            forces: self.reads.iter().map(|ix| ctx.force(*ix).value()).collect(),
            positions: self
                .reads
                .iter()
                .map(|ix| ctx.position(*ix).map(|p| (p.x, p.y, p.z)))
                .collect(),
        };
        let out = self.func.bind(py).call1((cycle,))?;
        if out.is_none() {
            return Ok(None);
        }
        if let Ok(b) = out.cast::<pyo3::types::PyBool>() {
            return Ok(b.is_true().then_some(1.0));
        }
        let v: f64 = out.extract().map_err(|_| {
            PyValueError::new_err(format!(
                "Custom event `{}` returned {}; expected None, a bool or a number",
                self.label,
                out.repr()
                    .map_or_else(|_| "?".to_string(), |r| r.to_string())
            ))
        })?;
        if v.is_finite() {
            Ok(Some(v))
        } else {
            Err(PyValueError::new_err(format!(
                "Custom event `{}` returned a non-finite value",
                self.label
            )))
        }
    }
}

impl Event for PyEvent {
    fn check(&mut self, ctx: &EventContext<'_>) -> Option<f64> {
        if self.slot.lock().map(|s| s.is_some()).unwrap_or(true) {
            return None;
        }
        Python::attach(|py| match self.call(py, ctx) {
            Ok(v) => v,
            Err(e) => {
                self.fail(e);
                None
            }
        })
    }

    fn kind(&self) -> &'static str {
        "Custom"
    }

    fn label(&self, names: &dyn Fn(LocationIx) -> String) -> String {
        if self.reads.is_empty() {
            return format!("Custom({})", self.label);
        }
        let reads: Vec<String> = self.reads.iter().map(|ix| names(*ix)).collect();
        format!("Custom({}: {})", self.label, reads.join(", "))
    }

    fn force_locations(&self) -> Vec<LocationIx> {
        self.reads.clone()
    }
}
