//! What a run leaves behind: the transition trace and a summary.

use crate::StateId;

/// One State switch (or the start, with `from = None`).
#[derive(Debug, Clone, PartialEq)]
pub struct TransitionRecord {
    /// Plant time of the switch (s).
    pub t: f64,
    /// The State left (`None` at the start).
    pub from: Option<StateId>,
    /// The State entered.
    pub to: StateId,
    /// The event's label, e.g. `ReachedToForce(little.tip ≥ 1 N)` (`start`
    /// at the start).
    pub event: String,
    /// The event's type, e.g. `ReachedToForce`.
    pub kind: String,
    /// The value that fired it (N, s, m, E …; 0 at the start).
    pub value: f64,
}

/// Why a run ended.
#[derive(Debug, Clone, PartialEq)]
pub enum RunEnd {
    /// A terminal State was entered.
    Terminal(StateId),
    /// The time limit was reached.
    TimeLimit,
    /// The caller stopped the run (Ctrl-C …).
    Interrupted,
}

/// Totals over a run.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RunStats {
    /// Cycles run.
    pub cycles: u64,
    /// Seconds spent in each State (index = State id).
    pub time_in_state: Vec<f64>,
    /// Times each State was entered.
    pub entries: Vec<u32>,
    /// Largest E seen, and when.
    pub peak_e: (f64, f64),
    /// Cycles whose command was a hold after a controller error.
    pub held_cycles: u64,
    /// Cycles in which the limit policy saturated a joint.
    pub saturated_cycles: u64,
    /// Conflict notices (E above the task's threshold).
    pub conflicts: u64,
}

impl RunStats {
    /// Loops completed: entries of the most entered State, less the first.
    pub fn loops_completed(&self) -> u32 {
        self.entries
            .iter()
            .copied()
            .max()
            .unwrap_or(0)
            .saturating_sub(1)
    }
}
