//! Sweeps: N variants of a scenario (drawn from its `[sweep]` ranges), run
//! in parallel on local cores and judged by its `[[outcomes]]`, so that a
//! task's success is a rate with a confidence interval, not one lucky run.
//!
//! Determinism: variant `k` of seed `S` is drawn from `(S, k)` alone
//! ([`Scenario::variant`]), each variant is a separate single-threaded
//! simulation, and results are stored by index, so the report is the same
//! whatever the number of worker threads. The same holds when the variants
//! run elsewhere (`python -m saen.sweep` on Ray calls [`run_indexed`] once
//! per variant and builds the [`SweepReport`] from the results).

mod judge;
mod report;
mod run;

pub use judge::{OutcomeJudge, OutcomeResult, Outcomes};
pub use report::{SweepError, check_sweepable, end_text, replay};
pub use run::{VariantEnd, VariantRun, run_indexed, run_variant};

use std::sync::Mutex;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

use saen_task::Task;

use crate::scenario::Scenario;

/// What to sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepOptions {
    /// Number of variants (indices `0..variants`).
    pub variants: u64,
    /// The seed the variants are drawn from.
    pub seed: u64,
    /// Worker threads (at least 1).
    pub jobs: usize,
    /// Simulated time per variant (s).
    pub until: f64,
}

/// A sweep's results.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepReport {
    /// The options it ran with.
    pub options: SweepOptions,
    /// Every variant, by index.
    pub runs: Vec<VariantRun>,
    /// Wall time of the whole sweep (s).
    pub wall_s: f64,
}

/// The Wilson score interval of `successes` out of `n` at normal quantile
/// `z` (1.96: 95 %), as `(low, high)` fractions; `(0, 1)` for `n = 0`.
pub fn wilson_interval(successes: u64, n: u64, z: f64) -> (f64, f64) {
    if n == 0 {
        return (0.0, 1.0);
    }
    let n = n as f64;
    let p = successes as f64 / n;
    let z2 = z * z;
    let denom = 1.0 + z2 / n;
    let centre = (p + z2 / (2.0 * n)) / denom;
    let half = z * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt() / denom;
    ((centre - half).max(0.0), (centre + half).min(1.0))
}

/// The 97.5 % quantile of the standard normal: a two-sided 95 % interval.
pub const Z_95: f64 = 1.959_963_984_540_054;

impl SweepReport {
    /// Variants that succeeded.
    pub fn successes(&self) -> u64 {
        self.runs.iter().filter(|r| r.success()).count() as u64
    }

    /// The success rate (0 for an empty sweep).
    pub fn rate(&self) -> f64 {
        if self.runs.is_empty() {
            0.0
        } else {
            self.successes() as f64 / self.runs.len() as f64
        }
    }

    /// The Wilson 95 % confidence interval of the success rate.
    pub fn interval(&self) -> (f64, f64) {
        wilson_interval(self.successes(), self.runs.len() as u64, Z_95)
    }

    /// The worst variant: the smallest margin (an error before any failed
    /// outcome, a failed outcome before a narrow pass); ties go to the
    /// lowest index.
    pub fn worst(&self) -> Option<&VariantRun> {
        self.runs
            .iter()
            .reduce(|w, r| if r.margin() < w.margin() { r } else { w })
    }
}

/// Runs variants `0..options.variants` of `scenario` on `options.jobs`
/// threads. `make_task` builds a fresh task for each variant (a `Task` is
/// consumed by its run); `on_done` is called as each variant finishes (in
/// completion order, from the worker threads, one at a time).
pub fn sweep(
    make_task: &(dyn Fn() -> Result<Task, String> + Sync),
    scenario: &Scenario,
    options: SweepOptions,
    on_done: &(dyn Fn(&VariantRun) + Sync),
) -> SweepReport {
    let wall = Instant::now();
    let next = AtomicU64::new(0);
    let slots: Mutex<Vec<Option<VariantRun>>> = Mutex::new(vec![
        None;
        usize::try_from(options.variants)
            .unwrap_or(usize::MAX)
    ]);
    let jobs = options.jobs.max(1).min(options.variants.max(1) as usize);
    std::thread::scope(|s| {
        for _ in 0..jobs {
            s.spawn(|| {
                loop {
                    let k = next.fetch_add(1, Ordering::Relaxed);
                    if k >= options.variants {
                        break;
                    }
                    let r = run_indexed(make_task, scenario, options.seed, k, options.until);
                    // A poisoned lock means another worker panicked; keep
                    // its slot empty and go on with ours.
                    let mut slots = slots.lock().unwrap_or_else(|p| p.into_inner());
                    on_done(&r);
                    slots[k as usize] = Some(r);
                }
            });
        }
    });
    let runs = slots
        .into_inner()
        .unwrap_or_else(|p| p.into_inner())
        .into_iter()
        .flatten()
        .collect();
    SweepReport {
        options,
        runs,
        wall_s: wall.elapsed().as_secs_f64(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wilson_matches_published_values() {
        // Newcombe (1998), table I: 81/263 → 0.2553–0.3662.
        let (lo, hi) = wilson_interval(81, 263, Z_95);
        assert!(
            (lo - 0.2553).abs() < 5e-4 && (hi - 0.3662).abs() < 5e-4,
            "{lo} {hi}"
        );
        // 20/20 → 0.8389–1 (the rule-of-three region).
        let (lo, hi) = wilson_interval(20, 20, Z_95);
        assert!((lo - 0.8389).abs() < 5e-4 && hi == 1.0, "{lo} {hi}");
        assert_eq!(wilson_interval(0, 0, Z_95), (0.0, 1.0));
    }
}
