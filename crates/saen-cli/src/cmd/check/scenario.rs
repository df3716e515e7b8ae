//! `saen check` on a scenario: the file itself (every problem at once), then
//! what only the robot can tell (DOF names, locations, shapes: the simulator
//! is built once and dropped), then — when a task names it — that the
//! operator's `on_enter` States exist in the task.

use std::path::Path;

use saen_model::Robot;
use saen_sim::{Scenario, ScenarioError, Sim, SimConfig};
use saen_task::Task;

use super::Verdict;

/// A scenario file on its own, with the robot it names.
pub fn check(path: &Path) -> Verdict {
    let Some(s) = load(path) else {
        return Verdict::Errors;
    };
    let robot = match robot_of(&s, path) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {}: robot `{}`: {e}", path.display(), s.robot.name);
            return Verdict::Errors;
        }
    };
    verdict(path, &s, &robot, &[])
}

/// The scenario a task names (or `--scenario`), checked against the task.
pub fn check_for_task(path: &Path, task: &Task) -> Verdict {
    let Some(s) = load(path) else {
        return Verdict::Errors;
    };
    let names: Vec<&str> = task.states.iter().map(|st| st.name.as_str()).collect();
    verdict(path, &s, &task.robot, &names)
}

fn load(path: &Path) -> Option<Scenario> {
    match Scenario::load(path) {
        Ok(s) => Some(s),
        Err(ScenarioError::Config { diagnostics }) => {
            eprintln!("{diagnostics}");
            eprintln!("{}: {} error(s)", path.display(), diagnostics.error_count());
            None
        }
        Err(e) => {
            eprintln!("error: {}: {e}", path.display());
            None
        }
    }
}

/// The scenario's robot: a file beside the scenario, else as `Robot::load`.
fn robot_of(s: &Scenario, path: &Path) -> Result<Robot, saen_model::ModelError> {
    let beside = path.parent().unwrap_or(Path::new(".")).join(&s.robot.name);
    if beside.is_file() {
        return Robot::from_path(&beside);
    }
    Robot::load(&s.robot.name)
}

/// Builds the simulator (what only the robot can check) and, when `states`
/// is not empty, checks the operator's `on_enter` States against it.
fn verdict(path: &Path, s: &Scenario, robot: &Robot, states: &[&str]) -> Verdict {
    let mut errors = 0;
    if let Err(e) = Sim::new(robot, s, SimConfig::default()) {
        eprintln!("error: {}: {e}", path.display());
        errors += 1;
    }
    if !states.is_empty() {
        for u in s.unknown_states(states) {
            eprintln!("error: {}: {u}", path.display());
            errors += 1;
        }
    }
    if errors > 0 {
        eprintln!("{}: {errors} error(s)", path.display());
        return Verdict::Errors;
    }
    outln!(
        "{}: ok — scenario `{}`: robot {}, {} environment bodies, {} objects, {} operator steps, {} metrics",
        path.display(),
        s.name,
        robot.name(),
        s.environment.len(),
        s.objects.len(),
        s.operator.len(),
        s.metrics.len()
    );
    Verdict::Ok
}
