//! [`StopFlag`]: asks a running session to stop at the next cycle (Ctrl-C, another thread).

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// A shared "please stop" flag, checked once per cycle.
#[derive(Debug, Clone, Default)]
pub struct StopFlag(Arc<AtomicBool>);

impl StopFlag {
    /// A flag nobody has raised.
    pub fn new() -> Self {
        Self::default()
    }

    /// A flag that Ctrl-C (SIGINT, SIGTERM) raises. Only one handler can be installed per
    /// process: when one already is (a second session in the same process), Ctrl-C keeps
    /// its first meaning and this flag is only raised by [`raise`](Self::raise).
    pub fn ctrl_c() -> Self {
        let flag = Self::new();
        let inner = Arc::clone(&flag.0);
        let _ = ctrlc::set_handler(move || inner.store(true, Ordering::SeqCst));
        flag
    }

    /// Raises the flag.
    pub fn raise(&self) {
        self.0.store(true, Ordering::SeqCst);
    }

    /// Whether the flag is raised.
    pub fn is_raised(&self) -> bool {
        self.0.load(Ordering::SeqCst)
    }
}
