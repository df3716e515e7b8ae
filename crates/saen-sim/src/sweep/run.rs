//! One variant, run to its end without a record: the per-variant function
//! that `saen sweep` runs on every core (and a Python front-end can call).

use std::time::Instant;

use saen_task::Task;
use saen_task::runner::{CycleOutcome, Runner, RunnerOptions};
use saen_touch::SensorConfig;

use super::OutcomeJudge;
use super::judge::Outcomes;
use crate::scenario::{Sample, Scenario};
use crate::{Sim, SimConfig, SimPlant};

/// How a variant's run ended.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum VariantEnd {
    /// It ran to the time limit.
    TimeLimit,
    /// The task reached this terminal State.
    Terminal(String),
    /// The simulator or the runner stopped it (a blow-up, a non-finite
    /// value); or the variant's world could not be built. Counts as failed.
    Error(String),
}

/// The result of one variant.
#[derive(Debug, Clone, PartialEq)]
pub struct VariantRun {
    /// Variant index.
    pub index: u64,
    /// The sweep's seed (replay: `saen run --variant <index> --seed <seed>`).
    pub seed: u64,
    /// What was drawn.
    pub samples: Vec<Sample>,
    /// The outcomes' verdicts.
    pub outcomes: Outcomes,
    /// How it ended.
    pub end: VariantEnd,
    /// Simulated time reached (s).
    pub sim_s: f64,
    /// Wall time of the run (s).
    pub wall_s: f64,
}

impl VariantRun {
    /// Success: every outcome passed and no error stopped the run.
    pub fn success(&self) -> bool {
        !matches!(self.end, VariantEnd::Error(_)) && self.outcomes.passed()
    }

    /// How close it came to failing: the smallest outcome margin (−∞ if an
    /// error stopped it).
    pub fn margin(&self) -> f64 {
        match self.end {
            VariantEnd::Error(_) => f64::NEG_INFINITY,
            _ => self.outcomes.margin(),
        }
    }
}

/// Runs `task` on `scenario` for `until` simulated seconds (or to a terminal
/// State) and judges the scenario's outcomes: the same loop and judge as
/// `saen run`, without progress, pacing or record.
pub fn run_variant(task: Task, scenario: &Scenario, until: f64) -> (Outcomes, VariantEnd, f64) {
    let judge = match OutcomeJudge::new(scenario) {
        Ok(j) => j,
        Err(e) => return (Outcomes::default(), VariantEnd::Error(e.to_string()), 0.0),
    };
    let sim = match Sim::new(&task.robot, scenario, SimConfig::default()) {
        Ok(s) => s,
        Err(e) => return (judge.finish(), VariantEnd::Error(e.to_string()), 0.0),
    };
    let mut plant = match SimPlant::new(sim, &SensorConfig::default()) {
        Ok(p) => p,
        Err(e) => return (judge.finish(), VariantEnd::Error(e.to_string()), 0.0),
    };
    let mut runner = match Runner::new(task, &mut plant, &RunnerOptions::default()) {
        Ok(r) => r,
        Err(e) => return (judge.finish(), VariantEnd::Error(e.to_string()), 0.0),
    };
    let mut judge = judge;
    let mut end = VariantEnd::TimeLimit;
    while runner.time() < until - 1e-9 {
        let outcome = runner.step(&mut plant);
        judge.observe(plant.sim().time(), &plant.sim().metrics());
        match outcome {
            Ok(CycleOutcome::Running) => {}
            Ok(CycleOutcome::Finished) => {
                end = VariantEnd::Terminal(runner.task().state(runner.current()).name.clone());
                break;
            }
            Err(e) => {
                end = VariantEnd::Error(e.to_string());
                break;
            }
        }
    }
    (judge.finish(), end, plant.sim().time())
}

/// Variant `index` of `seed`: draws it from the scenario's `[sweep]`, builds
/// the task with `make_task`, runs and judges it.
pub fn run_indexed(
    make_task: &dyn Fn() -> Result<Task, String>,
    scenario: &Scenario,
    seed: u64,
    index: u64,
    until: f64,
) -> VariantRun {
    let wall = Instant::now();
    let variant = scenario.variant(seed, index);
    let (outcomes, end, sim_s) = match make_task() {
        Ok(task) => run_variant(task, &variant.scenario, until),
        Err(e) => (Outcomes::default(), VariantEnd::Error(e), 0.0),
    };
    VariantRun {
        index,
        seed,
        samples: variant.samples,
        outcomes,
        end,
        sim_s,
        wall_s: wall.elapsed().as_secs_f64(),
    }
}
