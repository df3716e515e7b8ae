//! The progress line ([`Progress`]) and the forces it and the record show ([`Watched`]).

use std::fmt::Write as _;
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};
use saen_task::plant::Plant;
use saen_task::runner::Runner;
use saen_task::{ForceReading, LocationIx};

use crate::{CycleView, Observer, ObserverError, SessionEnd};

/// The task locations whose force some event reads, in first-use order.
#[derive(Debug, Clone)]
pub struct Watched {
    /// Their names.
    pub names: Vec<String>,
    /// Their task locations.
    pub ixs: Vec<LocationIx>,
}

impl Watched {
    /// The watched locations of the runner's task.
    pub fn new(runner: &Runner) -> Self {
        let task = runner.task();
        let mut ixs: Vec<LocationIx> = Vec::new();
        for s in &task.states {
            for e in &s.events.entries {
                for ix in e.event.force_locations() {
                    if !ixs.contains(&ix) {
                        ixs.push(ix);
                    }
                }
            }
        }
        let names = ixs.iter().map(|ix| task.location_name(*ix)).collect();
        Self { names, ixs }
    }

    /// Force at the `k`-th watched location this cycle (N, along the inward normal; NaN: no
    /// data).
    pub fn force(&self, runner: &Runner, k: usize) -> f64 {
        match runner.forces()[self.ixs[k].index()] {
            ForceReading::Force(f) => f,
            ForceReading::NoData => f64::NAN,
        }
    }

    /// `t …  State  E …  rtf …x  loc f N …` (at most four forces).
    pub fn progress_line(&self, runner: &Runner, rtf: f64) -> String {
        let task = runner.task();
        let mut line = format!(
            "t {:6.2} s  {:<10} E {:8.2e}  rtf {:5.1}x",
            runner.time(),
            task.state(runner.current()).name,
            runner.report().error.total,
            rtf
        );
        for (k, name) in self.names.iter().enumerate().take(4) {
            let f = self.force(runner, k);
            if f.is_finite() {
                let _ = write!(line, "  {name} {f:.2} N");
            } else {
                let _ = write!(line, "  {name} -");
            }
        }
        line
    }
}

/// The progress line: a bar over plant time to the limit, with plant time, State, E, the
/// real-time factor and watched forces, refreshed every 20 cycles. Hidden when quiet.
pub struct Progress {
    bar: ProgressBar,
    watched: Watched,
    wall: Instant,
}

impl Progress {
    /// A progress line for a session that stops at `until` (s).
    pub fn new(runner: &Runner, until: f64, quiet: bool) -> Self {
        let bar = if quiet {
            ProgressBar::hidden()
        } else {
            let bar = ProgressBar::new((until * 1000.0) as u64);
            let style = ProgressStyle::with_template("{bar:24} {msg}")
                .unwrap_or_else(|_| ProgressStyle::default_bar());
            bar.set_style(style);
            bar
        };
        Self {
            bar,
            watched: Watched::new(runner),
            wall: Instant::now(),
        }
    }
}

impl<P: Plant + ?Sized> Observer<P> for Progress {
    fn cycle(&mut self, c: &CycleView<'_, P>) -> Result<(), ObserverError> {
        if c.k.is_multiple_of(20) {
            let t = c.plant.time();
            let rtf = t / self.wall.elapsed().as_secs_f64().max(1e-9);
            self.bar.set_position((t * 1000.0) as u64);
            self.bar
                .set_message(self.watched.progress_line(c.runner, rtf));
        }
        Ok(())
    }

    fn finish(&mut self, _end: &SessionEnd) -> Result<(), ObserverError> {
        self.bar.finish_and_clear();
        Ok(())
    }
}
