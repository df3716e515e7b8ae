//! The pieces of `saen sweep` that `python -m saen.sweep` distributes on
//! Ray: one variant run by seed and index ([`sweep_variant`], the same
//! `saen_sim::sweep::run_indexed` each `saen sweep` worker thread calls),
//! its result as a picklable [`PyVariantRun`] (Ray ships it from worker to
//! driver exactly: floats travel as floats, NaN and ±∞ included), and the
//! report of all results ([`sweep_report`], the text and JSON of `saen
//! sweep`). Nothing is judged or drawn in Python.

use std::path::{Path, PathBuf};

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use saen_sim::scenario::{OutcomeSpec, Sample, Statistic};
use saen_sim::sweep::{
    OutcomeResult, Outcomes, SweepError, SweepOptions, SweepReport, VariantEnd, VariantRun,
    check_sweepable, end_text, run_indexed,
};
use saen_sim::{Scenario, ScenarioError};
use saen_task::TaskError;
use saen_task::file::load_task;

use crate::error::{file_err, saen_err};

/// The scenario a sweep of `task` runs (`scenario` replaces the task's),
/// checked as `saen sweep` checks it; with the warning it prints, if any.
fn sweep_scenario(
    py: Python<'_>,
    task: &Path,
    scenario: Option<PathBuf>,
) -> PyResult<(Scenario, Option<String>)> {
    let loaded = match load_task(task) {
        Ok(l) => l,
        Err(TaskError::File { diagnostics }) => return Err(file_err(py, &diagnostics)),
        Err(e) => return Err(saen_err(e)),
    };
    let Some(path) = scenario.or(loaded.task.scenario) else {
        return Err(saen_err(SweepError::NoScenario {
            task: task.to_path_buf(),
        }));
    };
    let scenario = match Scenario::load(&path) {
        Ok(s) => s,
        Err(ScenarioError::Config { diagnostics }) => return Err(file_err(py, &diagnostics)),
        Err(e) => return Err(saen_err(e)),
    };
    let warning = check_sweepable(&scenario, &path).map_err(saen_err)?;
    Ok((scenario, warning))
}

fn positive(until: f64) -> PyResult<()> {
    if until.is_finite() && until > 0.0 {
        Ok(())
    } else {
        Err(PyValueError::new_err(
            "until must be a positive number of seconds",
        ))
    }
}

/// Checks that `task` can be swept (its scenario has `[[outcomes]]`);
/// returns `saen sweep`'s warning when the scenario has no `[sweep]`
/// ranges, else `None`. Raises `TaskFileError` / `SaenError` otherwise.
#[pyfunction]
#[pyo3(signature = (task, scenario=None))]
pub fn sweep_check(
    py: Python<'_>,
    task: PathBuf,
    scenario: Option<PathBuf>,
) -> PyResult<Option<String>> {
    Ok(sweep_scenario(py, &task, scenario)?.1)
}

/// Runs variant `index` of seed `seed` of the task's scenario for `until`
/// s (or to a terminal State) and judges its outcomes, exactly as `saen
/// sweep` runs that variant. The GIL is released while it simulates.
#[pyfunction]
#[pyo3(signature = (task, index, seed=0, until=40.0, scenario=None))]
pub fn sweep_variant(
    py: Python<'_>,
    task: PathBuf,
    index: u64,
    seed: u64,
    until: f64,
    scenario: Option<PathBuf>,
) -> PyResult<PyVariantRun> {
    positive(until)?;
    let (scenario, _) = sweep_scenario(py, &task, scenario)?;
    let make_task = || load_task(&task).map(|l| l.task).map_err(|e| e.to_string());
    let run = py.detach(|| run_indexed(&make_task, &scenario, seed, index, until));
    Ok(PyVariantRun { run })
}

/// One outcome verdict as plain values: metric, statistic, its parameters,
/// at_least, at_most, after, value, passed, margin.
type OutcomeState = (
    String,
    String,
    Vec<f64>,
    Option<f64>,
    Option<f64>,
    f64,
    f64,
    bool,
    f64,
);
/// A variant as plain values: index, seed, samples, outcomes, (end kind,
/// end text), sim_s, wall_s.
type RunState = (
    u64,
    u64,
    Vec<(String, f64)>,
    Vec<OutcomeState>,
    (String, String),
    f64,
    f64,
);

fn statistic_state(s: &Statistic) -> PyResult<(String, Vec<f64>)> {
    let params = match *s {
        Statistic::Final | Statistic::Min | Statistic::Max => Vec::new(),
        Statistic::Cycles { low, high } => vec![low, high],
        Statistic::LongestS { level } => vec![level],
        _ => {
            return Err(PyValueError::new_err(format!(
                "statistic `{}` cannot be sent",
                s.name()
            )));
        }
    };
    Ok((s.name().to_string(), params))
}

fn statistic_from(name: &str, p: &[f64]) -> PyResult<Statistic> {
    Ok(match (name, p) {
        ("final", []) => Statistic::Final,
        ("min", []) => Statistic::Min,
        ("max", []) => Statistic::Max,
        ("cycles", [low, high]) => Statistic::Cycles {
            low: *low,
            high: *high,
        },
        ("longest_s", [level]) => Statistic::LongestS { level: *level },
        _ => {
            return Err(PyValueError::new_err(format!(
                "not a statistic: `{name}` with {} parameters",
                p.len()
            )));
        }
    })
}

fn state_of(r: &VariantRun) -> PyResult<RunState> {
    let samples = r
        .samples
        .iter()
        .map(|s| (s.name.clone(), s.value))
        .collect();
    let mut outcomes = Vec::with_capacity(r.outcomes.items.len());
    for o in &r.outcomes.items {
        let (stat, params) = statistic_state(&o.spec.of)?;
        outcomes.push((
            o.spec.metric.clone(),
            stat,
            params,
            o.spec.at_least,
            o.spec.at_most,
            o.spec.after,
            o.value,
            o.passed,
            o.margin,
        ));
    }
    let end = match &r.end {
        VariantEnd::TimeLimit => ("time limit", String::new()),
        VariantEnd::Terminal(s) => ("terminal", s.clone()),
        VariantEnd::Error(e) => ("error", e.clone()),
        _ => return Err(PyValueError::new_err("a variant end that cannot be sent")),
    };
    Ok((
        r.index,
        r.seed,
        samples,
        outcomes,
        (end.0.to_string(), end.1),
        r.sim_s,
        r.wall_s,
    ))
}

fn run_from(s: RunState) -> PyResult<VariantRun> {
    let (index, seed, samples, outcomes, (kind, text), sim_s, wall_s) = s;
    let mut items = Vec::with_capacity(outcomes.len());
    for (metric, stat, params, at_least, at_most, after, value, passed, margin) in outcomes {
        items.push(OutcomeResult {
            spec: OutcomeSpec {
                metric,
                of: statistic_from(&stat, &params)?,
                at_least,
                at_most,
                after,
            },
            value,
            passed,
            margin,
        });
    }
    let end = match kind.as_str() {
        "time limit" => VariantEnd::TimeLimit,
        "terminal" => VariantEnd::Terminal(text),
        "error" => VariantEnd::Error(text),
        other => {
            return Err(PyValueError::new_err(format!(
                "not a variant end: `{other}`"
            )));
        }
    };
    Ok(VariantRun {
        index,
        seed,
        samples: samples
            .into_iter()
            .map(|(name, value)| Sample { name, value })
            .collect(),
        outcomes: Outcomes { items },
        end,
        sim_s,
        wall_s,
    })
}

/// The result of one variant of a sweep (`saen.sweep_variant`): picklable,
/// so Ray can return it from a worker.
#[pyclass(frozen, module = "saen._saen", name = "VariantRun")]
pub struct PyVariantRun {
    run: VariantRun,
}

#[pymethods]
impl PyVariantRun {
    /// Variant index.
    #[getter]
    fn index(&self) -> u64 {
        self.run.index
    }

    /// The seed it was drawn from.
    #[getter]
    fn seed(&self) -> u64 {
        self.run.seed
    }

    /// Every outcome passed and no error stopped it.
    #[getter]
    fn success(&self) -> bool {
        self.run.success()
    }

    /// How it ended: `time limit`, `terminal state `…``, `error: …`.
    #[getter]
    fn end(&self) -> String {
        end_text(&self.run.end)
    }

    /// Wall time of its run (s).
    #[getter]
    fn wall_s(&self) -> f64 {
        self.run.wall_s
    }

    /// Simulated time reached (s).
    #[getter]
    fn sim_s(&self) -> f64 {
        self.run.sim_s
    }

    /// The variant as JSON text: one entry of `saen sweep --out`'s `runs`.
    fn json(&self) -> String {
        self.run.to_json().to_string()
    }

    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let from = py.get_type::<Self>().getattr("_from_state")?;
        let state = state_of(&self.run)?.into_pyobject(py)?;
        Ok((from, PyTuple::new(py, [state])?))
    }

    /// Rebuilds a variant from `__reduce__`'s state (unpickling).
    #[staticmethod]
    fn _from_state(state: RunState) -> PyResult<Self> {
        Ok(Self {
            run: run_from(state)?,
        })
    }

    fn __repr__(&self) -> String {
        format!(
            "VariantRun({} of seed {}: {}, {})",
            self.run.index,
            self.run.seed,
            if self.run.success() { "pass" } else { "FAIL" },
            end_text(&self.run.end)
        )
    }
}

/// A sweep's report (`saen.sweep_report`): `saen sweep`'s text and JSON.
#[pyclass(frozen, module = "saen._saen", name = "SweepReport")]
pub struct PySweepReport {
    report: SweepReport,
    task: PathBuf,
}

#[pymethods]
impl PySweepReport {
    /// What `saen sweep` prints: the table, success rate and Wilson
    /// interval, per-outcome counts, worst variant and replay, wall time.
    fn text(&self) -> String {
        self.report.text(&self.task)
    }

    /// What `saen sweep --out` writes (pretty JSON, no final newline).
    fn json(&self) -> PyResult<String> {
        serde_json::to_string_pretty(&self.report.to_json(&self.task)).map_err(saen_err)
    }

    /// Variants that succeeded.
    #[getter]
    fn successes(&self) -> u64 {
        self.report.successes()
    }

    /// The success rate.
    #[getter]
    fn rate(&self) -> f64 {
        self.report.rate()
    }

    /// The Wilson 95 % interval of the rate, `(low, high)`.
    #[getter]
    fn wilson95(&self) -> (f64, f64) {
        self.report.interval()
    }
}

/// The report of variants `0..len(runs)` of seed `seed` (any order in
/// `runs`; each index exactly once), `until` s each, run on `jobs` workers
/// in `wall_s` s; `task` is the task file as the user named it.
#[pyfunction]
#[pyo3(signature = (task, runs, seed, until, jobs, wall_s))]
pub fn sweep_report(
    task: PathBuf,
    runs: Vec<PyRef<'_, PyVariantRun>>,
    seed: u64,
    until: f64,
    jobs: usize,
    wall_s: f64,
) -> PyResult<PySweepReport> {
    let mut runs: Vec<VariantRun> = runs.iter().map(|r| r.run.clone()).collect();
    runs.sort_by_key(|r| r.index);
    for (k, r) in runs.iter().enumerate() {
        if r.index != k as u64 || r.seed != seed {
            return Err(PyValueError::new_err(format!(
                "runs must be variants 0..{} of seed {seed}, each once; found variant {} of seed {} at position {k}",
                runs.len(),
                r.index,
                r.seed
            )));
        }
    }
    let options = SweepOptions {
        variants: runs.len() as u64,
        seed,
        jobs,
        until,
    };
    Ok(PySweepReport {
        report: SweepReport {
            options,
            runs,
            wall_s,
        },
        task,
    })
}
