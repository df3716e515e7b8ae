//! Tasks in Python: `saen.load(path)` reads a task file; `saen.TaskBuilder`
//! writes one State by State with the structure of `saen_task::TaskBuilder`.
//! Either way a `saen.Task` is a recipe: each run builds a fresh
//! `saen_task::Task` from it (Events keep per-run memory).

use std::path::PathBuf;
use std::sync::Arc;

use nalgebra::Point3;
use pyo3::exceptions::{PyIndexError, PyValueError};
use pyo3::prelude::*;
use saen_task::file::load_task;
use saen_task::{PointReference, PositionGoal, StateId, TaskError, TaskSettings};

use crate::args::{self, gain, vec3};
use crate::error::{file_err, saen_err};
use crate::event::{self, ErrorSlot, EventSpec, Spec};
use crate::model::Model;

/// Where a point is: a named location or a point on a link (link frame, m).
#[derive(Debug, Clone)]
enum At {
    Location(String),
    Link(String, [f64; 3]),
}

#[derive(Debug)]
struct PointRecipe {
    at: At,
    reference: PointReference,
    weight: Option<[f64; 6]>,
}

#[derive(Debug)]
struct StateRecipe {
    name: String,
    description: String,
    terminal: bool,
    points: Vec<PointRecipe>,
    events: Vec<(Arc<Spec>, usize)>,
}

/// A task built in Python.
#[derive(Debug)]
struct Recipe {
    name: String,
    robot: saen_model::Robot,
    settings: TaskSettings,
    scenario: Option<PathBuf>,
    states: Vec<StateRecipe>,
    start: usize,
}

impl Recipe {
    fn build(&self, slot: &ErrorSlot) -> Result<saen_task::Task, TaskError> {
        let mut b = saen_task::TaskBuilder::new(&self.name, self.robot.clone());
        b.settings(self.settings.clone());
        if let Some(s) = &self.scenario {
            b.scenario(s);
        }
        let mut ids: Vec<StateId> = Vec::with_capacity(self.states.len());
        for s in &self.states {
            let id = if s.terminal {
                b.terminal(&s.name)
            } else {
                b.state(&s.name)
            };
            b.describe(id, &s.description);
            ids.push(id);
        }
        for (s, &id) in self.states.iter().zip(&ids) {
            for p in &s.points {
                let ix = match &p.at {
                    At::Location(n) => b.location(n)?,
                    At::Link(l, xyz) => b.link_point(l, Point3::from(*xyz))?,
                };
                b.point(id, ix, p.reference.clone()).weight = p.weight;
            }
            for (spec, to) in &s.events {
                let ev = event::build(&mut b, spec, slot)?;
                b.on_boxed(id, ev, ids[*to]);
            }
        }
        b.build(ids[self.start])
    }
}

enum Source {
    File(PathBuf),
    Built(Box<Recipe>),
}

/// A task: a network of States (SAEN), from a file (`saen.load`) or a
/// `TaskBuilder`. Run it with `saen.run(task)`.
#[pyclass(frozen, module = "saen")]
pub struct Task {
    source: Source,
    name: String,
    robot: String,
    states: Vec<String>,
    scenario: Option<PathBuf>,
    locations: Vec<String>,
}

impl Task {
    fn describe(source: Source, task: &saen_task::Task) -> Self {
        Self {
            source,
            name: task.name.clone(),
            robot: task.robot.name().to_string(),
            states: task.states.iter().map(|s| s.name.clone()).collect(),
            scenario: task.scenario.clone(),
            locations: task
                .locations
                .items()
                .iter()
                .map(|l| l.name.clone())
                .collect(),
        }
    }

    /// A fresh saen task (Events with clean memory) for one run.
    pub fn instantiate(&self, py: Python<'_>, slot: &ErrorSlot) -> PyResult<saen_task::Task> {
        match &self.source {
            Source::File(path) => match load_task(path) {
                Ok(l) => Ok(l.task),
                Err(TaskError::File { diagnostics }) => Err(file_err(py, &diagnostics)),
                Err(e) => Err(saen_err(e)),
            },
            Source::Built(r) => r.build(slot).map_err(saen_err),
        }
    }
}

#[pymethods]
impl Task {
    /// The task's name (the file stem or the builder's name).
    #[getter]
    fn name(&self) -> &str {
        &self.name
    }

    /// The robot model's name.
    #[getter]
    fn robot(&self) -> &str {
        &self.robot
    }

    /// State names, in task order.
    #[getter]
    fn states(&self) -> Vec<String> {
        self.states.clone()
    }

    /// The scenario file the simulator loads by default, if any.
    #[getter]
    fn scenario(&self) -> Option<PathBuf> {
        self.scenario.clone()
    }

    /// Every location the task uses (points and events), in first-use order.
    #[getter]
    fn locations(&self) -> Vec<String> {
        self.locations.clone()
    }

    fn __repr__(&self) -> String {
        format!(
            "Task({:?} on {}: {} states)",
            self.name,
            self.robot,
            self.states.len()
        )
    }
}

/// Loads and checks a task file. Raises `TaskFileError` listing every
/// problem as `file:line:col: error: …` (also as `.diagnostics`).
#[pyfunction]
pub fn load(py: Python<'_>, path: PathBuf) -> PyResult<Task> {
    match load_task(&path) {
        Ok(l) => Ok(Task::describe(Source::File(path), &l.task)),
        Err(TaskError::File { diagnostics }) => Err(file_err(py, &diagnostics)),
        Err(e) => Err(saen_err(e)),
    }
}

/// Writes a task State by State, like `saen_task::TaskBuilder` (and the
/// task file format): States first, then points and events on them;
/// `build(start)` checks every location and returns a `Task`.
#[pyclass(module = "saen")]
pub struct TaskBuilder {
    recipe: Recipe,
}

impl TaskBuilder {
    fn state_mut(&mut self, state: usize) -> PyResult<&mut StateRecipe> {
        let n = self.recipe.states.len();
        self.recipe
            .states
            .get_mut(state)
            .ok_or_else(|| PyIndexError::new_err(format!("no state {state} (the task has {n})")))
    }

    fn add(&mut self, name: String, description: String, terminal: bool) -> PyResult<usize> {
        if self.recipe.states.iter().any(|s| s.name == name) {
            return Err(PyValueError::new_err(format!(
                "state `{name}` exists already"
            )));
        }
        self.recipe.states.push(StateRecipe {
            name,
            description,
            terminal,
            points: Vec::new(),
            events: Vec::new(),
        });
        Ok(self.recipe.states.len() - 1)
    }

    fn at(&self, at: String, point: Option<[f64; 3]>) -> At {
        match point {
            Some(p) => At::Link(at, p),
            None => At::Location(at),
        }
    }

    fn push(
        &mut self,
        state: usize,
        at: At,
        reference: PointReference,
        weight: Option<[f64; 6]>,
    ) -> PyResult<()> {
        self.state_mut(state)?.points.push(PointRecipe {
            at,
            reference,
            weight,
        });
        Ok(())
    }
}

#[pymethods]
impl TaskBuilder {
    /// A builder for a task named `name` on `model` (a `Model` or a name/path).
    #[new]
    fn new(name: String, model: &Bound<'_, PyAny>) -> PyResult<Self> {
        let robot = match model.cast::<Model>() {
            Ok(m) => m.get().robot.clone(),
            Err(_) => saen_model::Robot::load(&model.extract::<String>()?).map_err(saen_err)?,
        };
        Ok(Self {
            recipe: Recipe {
                name,
                robot,
                settings: TaskSettings::default(),
                scenario: None,
                states: Vec::new(),
                start: 0,
            },
        })
    }

    /// Adds a State (an empty Action holds the posture); returns its id.
    #[pyo3(signature = (name, description=String::new()))]
    fn state(&mut self, name: String, description: String) -> PyResult<usize> {
        self.add(name, description, false)
    }

    /// Adds a terminal State: entering it ends the task.
    #[pyo3(signature = (name, description=String::new()))]
    fn terminal(&mut self, name: String, description: String) -> PyResult<usize> {
        self.add(name, description, true)
    }

    /// Task settings, as `period` and `[gains]` / `[solver]` in a task file:
    /// `period` (s), `kp` (1/s), `kf` (m/(N·s)): a number, 6 numbers or 6×6;
    /// `conflict_threshold`, `damping`, `skin_stiffness` (N/m).
    #[pyo3(signature = (*, period=None, kp=None, kf=None, conflict_threshold=None, damping=None, skin_stiffness=None))]
    fn settings(
        &mut self,
        period: Option<f64>,
        kp: Option<&Bound<'_, PyAny>>,
        kf: Option<&Bound<'_, PyAny>>,
        conflict_threshold: Option<f64>,
        damping: Option<f64>,
        skin_stiffness: Option<f64>,
    ) -> PyResult<()> {
        let s = &mut self.recipe.settings;
        let positive = |n: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(v)
            } else {
                Err(PyValueError::new_err(format!("{n} must be > 0")))
            }
        };
        if let Some(p) = period {
            s.period = positive("period", p)?;
        }
        if let Some(k) = kp {
            s.kp = gain("kp", k)?;
        }
        if let Some(k) = kf {
            s.kf = gain("kf", k)?;
        }
        if let Some(c) = conflict_threshold {
            s.conflict_threshold = Some(positive("conflict_threshold", c)?);
        }
        if let Some(d) = damping {
            s.damping = Some(positive("damping", d)?);
        }
        if let Some(k) = skin_stiffness {
            s.skin_stiffness = positive("skin_stiffness", k)?;
        }
        Ok(())
    }

    /// The scenario file the simulator loads (objects, operator, metrics).
    fn scenario(&mut self, path: PathBuf) {
        self.recipe.scenario = Some(path);
    }

    /// A position point: go to `to` (base frame, m) or by `by` from where
    /// the point is, in `duration` s, then stop (or move on at
    /// `end_velocity`). `orientation`: "free", "hold" or a 3×3 rotation.
    /// `at` is a location, or a link with `point` (link frame, m).
    #[pyo3(signature = (state, at, *, to=None, by=None, duration=1.0, orientation=None, end_velocity=None, kp=None, weight=None, point=None))]
    #[allow(clippy::too_many_arguments)]
    fn position(
        &mut self,
        state: usize,
        at: String,
        to: Option<[f64; 3]>,
        by: Option<[f64; 3]>,
        duration: f64,
        orientation: Option<&Bound<'_, PyAny>>,
        end_velocity: Option<[f64; 3]>,
        kp: Option<&Bound<'_, PyAny>>,
        weight: Option<&Bound<'_, PyAny>>,
        point: Option<[f64; 3]>,
    ) -> PyResult<()> {
        let goal = match (to, by) {
            (Some(p), None) => PositionGoal::To(Point3::from(vec3("to", p)?)),
            (None, Some(d)) => PositionGoal::By(vec3("by", d)?),
            _ => return Err(PyValueError::new_err("give `to` or `by`, not both")),
        };
        if !(duration.is_finite() && duration >= 0.0) {
            return Err(PyValueError::new_err("duration must be ≥ 0"));
        }
        let reference = PointReference::Position {
            goal,
            orientation: args::orientation(orientation)?,
            end_velocity: vec3("end_velocity", end_velocity.unwrap_or([0.0; 3]))?,
            duration,
            kp: kp.map(|k| gain("kp", k)).transpose()?,
        };
        let w = args::weight(weight)?;
        let at = self.at(at, point);
        self.push(state, at, reference, w)
    }

    /// A velocity point: linear (m/s) and/or angular (rad/s) velocity in
    /// the base frame, reached over `ramp` s; an axis group not given is free.
    #[pyo3(signature = (state, at, linear=None, *, angular=None, ramp=0.0, weight=None, point=None))]
    #[allow(clippy::too_many_arguments)]
    fn velocity(
        &mut self,
        state: usize,
        at: String,
        linear: Option<[f64; 3]>,
        angular: Option<[f64; 3]>,
        ramp: f64,
        weight: Option<&Bound<'_, PyAny>>,
        point: Option<[f64; 3]>,
    ) -> PyResult<()> {
        if linear.is_none() && angular.is_none() {
            return Err(PyValueError::new_err("give `linear` and/or `angular`"));
        }
        if !(ramp.is_finite() && ramp >= 0.0) {
            return Err(PyValueError::new_err("ramp must be ≥ 0"));
        }
        let reference = PointReference::Velocity {
            linear: linear.map(|v| vec3("linear", v)).transpose()?,
            angular: angular.map(|v| vec3("angular", v)).transpose()?,
            ramp,
        };
        let w = args::weight(weight)?;
        let at = self.at(at, point);
        self.push(state, at, reference, w)
    }

    /// A force point: the normal force at `at` ramps to `force` N (pressing
    /// > 0) over `duration` s.
    #[pyo3(signature = (state, at, force, *, duration=0.0, kf=None, weight=None, point=None))]
    #[allow(clippy::too_many_arguments)]
    fn force(
        &mut self,
        state: usize,
        at: String,
        force: f64,
        duration: f64,
        kf: Option<&Bound<'_, PyAny>>,
        weight: Option<&Bound<'_, PyAny>>,
        point: Option<[f64; 3]>,
    ) -> PyResult<()> {
        if !(force.is_finite() && duration.is_finite() && duration >= 0.0) {
            return Err(PyValueError::new_err(
                "force must be finite and duration ≥ 0",
            ));
        }
        let reference = PointReference::Force {
            force,
            duration,
            kf: kf.map(|k| gain("kf", k)).transpose()?,
        };
        let w = args::weight(weight)?;
        let at = self.at(at, point);
        self.push(state, at, reference, w)
    }

    /// Adds `event` to `state`'s EventList (after the ones already there):
    /// when it fires, the task switches to `to`.
    fn on(&mut self, state: usize, event: PyRef<'_, EventSpec>, to: usize) -> PyResult<()> {
        let n = self.recipe.states.len();
        if to >= n {
            return Err(PyIndexError::new_err(format!(
                "no state {to} (the task has {n})"
            )));
        }
        let spec = Arc::clone(&event.spec);
        self.state_mut(state)?.events.push((spec, to));
        Ok(())
    }

    /// Finishes the task starting at `start`: resolves every location
    /// (`SaenError` naming an unknown one, with a suggestion).
    fn build(&mut self, start: usize) -> PyResult<Task> {
        if start >= self.recipe.states.len() {
            return Err(PyIndexError::new_err(format!("no state {start}")));
        }
        self.recipe.start = start;
        let slot = ErrorSlot::default();
        let task = self.recipe.build(&slot).map_err(saen_err)?;
        let recipe = Recipe {
            name: self.recipe.name.clone(),
            robot: self.recipe.robot.clone(),
            settings: self.recipe.settings.clone(),
            scenario: self.recipe.scenario.clone(),
            states: self
                .recipe
                .states
                .iter()
                .map(|s| StateRecipe {
                    name: s.name.clone(),
                    description: s.description.clone(),
                    terminal: s.terminal,
                    points: s
                        .points
                        .iter()
                        .map(|p| PointRecipe {
                            at: p.at.clone(),
                            reference: p.reference.clone(),
                            weight: p.weight,
                        })
                        .collect(),
                    events: s.events.clone(),
                })
                .collect(),
            start,
        };
        Ok(Task::describe(Source::Built(Box::new(recipe)), &task))
    }
}
