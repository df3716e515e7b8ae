//! What counts as success (`[[outcomes]]`): thresholds on a statistic of a
//! metric over the run. `saen run` and `saen sweep` judge a run by these
//! (the judging is [`crate::sweep::OutcomeJudge`]).
//!
//! ```toml
//! [[outcomes]]
//! metric = "cut_length_m"        # a `[[metrics]]` name of this file
//! of = "final"                   # final | min | max | cycles | longest_s (default final)
//! at_least = 0.05                # and/or at_most
//!
//! [[outcomes]]
//! metric = "tip_gap_m"
//! of = "cycles"                  # times the metric went ≤ low, then ≥ high
//! low = 0.005
//! high = 0.03
//! at_least = 10
//! ```
//!
//! Samples are the metric's value after every control cycle; NaN samples
//! (the body is absent) are skipped, except by `final`. `after = t` (s)
//! ignores samples before simulated time `t`.

use saen_config::{Diagnostic, TableReader, did_you_mean};

use super::MetricSpec;

/// Which statistic of a metric's samples an outcome compares.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum Statistic {
    /// The last sample (NaN: the body was absent at the end: fails).
    Final,
    /// The smallest finite sample.
    Min,
    /// The largest finite sample.
    Max,
    /// How many times the metric went ≤ `low` and afterwards ≥ `high` (one
    /// close–open stroke, one cycle).
    Cycles {
        /// The level to reach first.
        low: f64,
        /// The level to reach then.
        high: f64,
    },
    /// The longest stretch of consecutive samples ≥ `level` (s, from its
    /// first sample to its last).
    LongestS {
        /// The level.
        level: f64,
    },
}

impl Statistic {
    /// The name used in files and output.
    pub fn name(&self) -> &'static str {
        match self {
            Statistic::Final => "final",
            Statistic::Min => "min",
            Statistic::Max => "max",
            Statistic::Cycles { .. } => "cycles",
            Statistic::LongestS { .. } => "longest_s",
        }
    }
}

/// One `[[outcomes]]` table.
#[derive(Debug, Clone, PartialEq)]
pub struct OutcomeSpec {
    /// The metric's name.
    pub metric: String,
    /// Which statistic of it.
    pub of: Statistic,
    /// Passes only if the statistic is ≥ this.
    pub at_least: Option<f64>,
    /// Passes only if the statistic is ≤ this.
    pub at_most: Option<f64>,
    /// Samples before this simulated time (s) are ignored.
    pub after: f64,
}

impl OutcomeSpec {
    /// `metric.of`, e.g. `tip_gap_m.cycles`: the outcome's name in output
    /// and records.
    pub fn label(&self) -> String {
        format!("{}.{}", self.metric, self.of.name())
    }

    /// The thresholds as text: `≥ 0.05`, `≤ 0.04`, `≥ 1 and ≤ 2`.
    pub fn threshold_text(&self) -> String {
        match (self.at_least, self.at_most) {
            (Some(lo), Some(hi)) => format!("≥ {lo} and ≤ {hi}"),
            (Some(lo), None) => format!("≥ {lo}"),
            (None, Some(hi)) => format!("≤ {hi}"),
            (None, None) => String::new(),
        }
    }
}

const STATISTICS: &[&str] = &["final", "min", "max", "cycles", "longest_s"];

fn statistic(t: &TableReader<'_>) -> Option<Statistic> {
    let Some(v) = t.get("of") else {
        return Some(Statistic::Final);
    };
    let name = v.str()?;
    Some(match name {
        "final" => Statistic::Final,
        "min" => Statistic::Min,
        "max" => Statistic::Max,
        "cycles" => {
            let low = t.require("low").and_then(|v| v.f64());
            let high = t.require("high").and_then(|v| v.f64());
            let (low, high) = (low?, high?);
            if low >= high {
                t.diags().error(
                    format!(
                        "`{}`: `low` ({low}) must be below `high` ({high})",
                        t.path()
                    ),
                    Some(t.span()),
                );
                return None;
            }
            Statistic::Cycles { low, high }
        }
        "longest_s" => Statistic::LongestS {
            level: t.require("level")?.f64()?,
        },
        other => {
            let help = match did_you_mean(other, STATISTICS.iter().copied()) {
                Some(s) => format!("did you mean `{s}`?"),
                None => format!("statistics: {}", STATISTICS.join(", ")),
            };
            v.error_with_help(format!("unknown statistic `{other}`"), help);
            return None;
        }
    })
}

/// Reads one `[[outcomes]]` table; `metrics` are the file's metrics.
pub(crate) fn outcome(t: &TableReader<'_>, metrics: &[MetricSpec]) -> Option<OutcomeSpec> {
    let metric_v = t.require("metric");
    let metric = metric_v.as_ref().and_then(|v| v.str());
    if let (Some(name), Some(v)) = (metric, &metric_v)
        && !metrics.iter().any(|m| m.name == name)
    {
        let names = metrics.iter().map(|m| m.name.as_str());
        let mut d = Diagnostic::error(format!("unknown metric `{name}`"), Some(v.span()));
        d = match did_you_mean(name, names.clone()) {
            Some(s) => d.with_help(format!("did you mean `{s}`?")),
            None => d.with_help(format!(
                "metrics of this file: {}",
                names.collect::<Vec<_>>().join(", ")
            )),
        };
        t.diags().push(d);
    }
    let of = statistic(t);
    let at_least = t.get("at_least").and_then(|v| v.f64());
    let at_most = t.get("at_most").and_then(|v| v.f64());
    let after = t.get("after").and_then(|v| v.non_negative()).unwrap_or(0.0);
    if !t.has("at_least") && !t.has("at_most") {
        t.diags().error(
            format!("`{}` needs `at_least` and/or `at_most`", t.path()),
            Some(t.span()),
        );
        return None;
    }
    if let (Some(lo), Some(hi)) = (at_least, at_most)
        && lo > hi
    {
        t.diags().error(
            format!(
                "`{}`: `at_least` ({lo}) is above `at_most` ({hi})",
                t.path()
            ),
            Some(t.span()),
        );
        return None;
    }
    let metric = metric?;
    if !metrics.iter().any(|m| m.name == metric) {
        return None;
    }
    Some(OutcomeSpec {
        metric: metric.to_string(),
        of: of?,
        at_least,
        at_most,
        after,
    })
}
