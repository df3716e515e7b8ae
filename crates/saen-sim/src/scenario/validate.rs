//! Checks of a scenario against the task it runs with (issue 15): what the
//! file alone cannot tell, and the runner would otherwise trip on.

use super::{Scenario, Trigger};

/// An operator step waiting for a State the task does not have.
#[derive(Debug, Clone, PartialEq)]
pub struct UnknownState {
    /// 1-based position of the step in the file's `[[operator]]` list.
    pub step: usize,
    /// The State named.
    pub state: String,
    /// The closest State of the task, if one is close.
    pub suggestion: Option<String>,
}

impl std::fmt::Display for UnknownState {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "operator step {}: `on_enter = \"{}\"` is not a State of the task",
            self.step, self.state
        )?;
        if let Some(s) = &self.suggestion {
            write!(f, " (did you mean `{s}`?)")?;
        }
        Ok(())
    }
}

impl Scenario {
    /// Operator steps whose `on_enter` names none of `states` (such a step
    /// would never fire).
    pub fn unknown_states(&self, states: &[&str]) -> Vec<UnknownState> {
        self.operator
            .iter()
            .enumerate()
            .filter_map(|(i, step)| match &step.trigger {
                Trigger::OnEnterState { state, .. } if !states.contains(&state.as_str()) => {
                    Some(UnknownState {
                        step: i + 1,
                        state: state.clone(),
                        suggestion: saen_config::did_you_mean(state, states.iter().copied())
                            .map(str::to_string),
                    })
                }
                _ => None,
            })
            .collect()
    }
}
