//! [`Observer`]: what watches a session's cycles (a record, a progress line, a live stream).

use std::time::Duration;

use saen_task::runner::Runner;

use crate::SessionEnd;

/// One cycle as an observer sees it, right after [`Runner::step`] returned.
pub struct CycleView<'a, P: ?Sized> {
    /// The runner after the cycle (State, E, q, forces, transitions so far).
    pub runner: &'a Runner,
    /// The plant after the cycle (a simulator's bodies, a bus's timings).
    pub plant: &'a P,
    /// Cycle number, from 1.
    pub k: u64,
    /// Wall-clock time the whole step took (read, control, command, advance).
    pub step: Duration,
}

/// An observer failed (a record could not be written …); the session stops.
#[derive(Debug, thiserror::Error)]
#[error("{observer}: {source}")]
pub struct ObserverError {
    /// Which observer (e.g. `run record`).
    pub observer: &'static str,
    /// What went wrong.
    #[source]
    pub source: Box<dyn std::error::Error + Send + Sync>,
}

impl ObserverError {
    /// Wraps an error of observer `observer`.
    pub fn new(
        observer: &'static str,
        source: impl Into<Box<dyn std::error::Error + Send + Sync>>,
    ) -> Self {
        Self {
            observer,
            source: source.into(),
        }
    }
}

/// Watches a session on plant type `P`. Called once per cycle, then once at the end (also
/// after a plant failure, so a record is always finalized).
pub trait Observer<P: ?Sized> {
    /// The cycle just run. An error stops the session.
    fn cycle(&mut self, cycle: &CycleView<'_, P>) -> Result<(), ObserverError>;

    /// The session ended (any way). Default: nothing.
    fn finish(&mut self, _end: &SessionEnd) -> Result<(), ObserverError> {
        Ok(())
    }
}
