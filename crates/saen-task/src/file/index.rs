//! The States of a task file by name: one map built once, so that resolving
//! every event's `to` (and every other name) is linear in the States, not
//! quadratic as with a search per event (issue 15). Its keys count their comparisons in unit tests, so a test can
//! tell a map from a search without timing anything.

use std::collections::HashMap;
use std::hash::{Hash, Hasher};

use super::load::StateIr;

/// A State name as a map key.
#[derive(Debug, Clone, Copy, Eq)]
struct Key<'a>(&'a str);

impl Hash for Key<'_> {
    fn hash<H: Hasher>(&self, state: &mut H) {
        self.0.hash(state);
    }
}

impl PartialEq for Key<'_> {
    fn eq(&self, other: &Self) -> bool {
        #[cfg(test)]
        tests::COMPARISONS.with(|c| c.set(c.get() + 1));
        self.0 == other.0
    }
}

/// The States of a file by name.
pub(crate) struct StateIndex<'a> {
    pub(crate) states: &'a [StateIr],
    by_name: HashMap<Key<'a>, usize>,
}

impl<'a> StateIndex<'a> {
    pub(crate) fn new(states: &'a [StateIr]) -> Self {
        // Reversed, so that the first of two equal names wins.
        let by_name = states
            .iter()
            .enumerate()
            .rev()
            .map(|(i, s)| (Key(s.name.as_str()), i))
            .collect();
        Self { states, by_name }
    }

    /// The index of the State called `name`.
    pub(crate) fn get(&self, name: &str) -> Option<usize> {
        self.by_name.get(&Key(name)).copied()
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use std::cell::Cell;
    use std::fmt::Write as _;
    use std::path::Path;

    thread_local! {
        /// Name comparisons made by [`super::Key`] on this thread.
        pub(crate) static COMPARISONS: Cell<usize> = const { Cell::new(0) };
    }

    /// A ring of `n` States, each with one TimeUp to the next.
    fn ring(n: usize) -> String {
        let mut t = String::from("robot = \"right-hand\"\nstart = \"s0\"\n");
        for i in 0..n {
            let _ = writeln!(
                t,
                "[states.s{i}]\nevents = [{{ event = \"TimeUp\", after = 0.5, to = \"s{}\" }}]",
                (i + 1) % n
            );
        }
        t
    }

    #[test]
    fn issue_15_state_lookups_go_through_a_map() {
        let n = 2_000;
        let text = ring(n);
        COMPARISONS.with(|c| c.set(0));
        let loaded = crate::file::load_task_str("ring.toml", "ring", &text, Path::new("."));
        let made = COMPARISONS.with(Cell::get);
        let task = loaded.unwrap().task;
        assert_eq!(task.states.len(), n);
        // Every `to` and the start are looked up here (at least one
        // comparison each), and a map makes about one per lookup: a search
        // per event would make about n²/2 = 2,000,000.
        assert!(made > n, "{made} comparisons: the lookups bypass the index");
        assert!(made <= 4 * (n + 1), "{made} comparisons for {n} States");
    }
}
