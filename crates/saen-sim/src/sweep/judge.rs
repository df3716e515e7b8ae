//! Judging a run by the scenario's `[[outcomes]]`: each outcome's statistic
//! accumulated cycle by cycle (no allocation after setup), then compared
//! with its thresholds.

use std::fmt;

use crate::SimError;
use crate::scenario::{OutcomeSpec, Scenario, Statistic};

/// Running state of one outcome's statistic.
#[derive(Debug, Clone)]
struct Acc {
    spec: OutcomeSpec,
    /// Index of the metric in the scenario's `[[metrics]]` (= `Sim::metrics` order).
    metric: usize,
    last: f64,
    min: f64,
    max: f64,
    count: u64,
    armed: bool,
    run_start: Option<f64>,
    longest: f64,
}

/// Accumulates the outcomes of a run from the metrics after every cycle.
#[derive(Debug, Clone)]
pub struct OutcomeJudge {
    items: Vec<Acc>,
}

/// One outcome's verdict.
#[derive(Debug, Clone, PartialEq)]
pub struct OutcomeResult {
    /// What was asked.
    pub spec: OutcomeSpec,
    /// The statistic's value (NaN: the metric never had a value).
    pub value: f64,
    /// Whether it meets the thresholds.
    pub passed: bool,
    /// How far it is inside its thresholds, relative to each threshold's
    /// size (negative: failed; −∞: no value). Orders variants by how close
    /// they came to failing.
    pub margin: f64,
}

/// The verdicts of a run, in file order.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Outcomes {
    /// One per `[[outcomes]]`.
    pub items: Vec<OutcomeResult>,
}

impl Outcomes {
    /// Whether every outcome passed (vacuously true without outcomes).
    pub fn passed(&self) -> bool {
        self.items.iter().all(|o| o.passed)
    }

    /// The number that passed.
    pub fn passed_count(&self) -> usize {
        self.items.iter().filter(|o| o.passed).count()
    }

    /// The smallest margin (+∞ without outcomes).
    pub fn margin(&self) -> f64 {
        self.items
            .iter()
            .map(|o| o.margin)
            .fold(f64::INFINITY, f64::min)
    }
}

impl OutcomeResult {
    /// The value as text: a count without decimals, else 4 decimals.
    pub fn value_text(&self) -> String {
        if self.value.is_nan() {
            // The metric never had a value (its bodies never present, or
            // the operator never let go): say so rather than print NaN.
            return "no value".to_string();
        }
        match self.spec.of {
            Statistic::Cycles { .. } => format!("{:.0}", self.value),
            _ => format!("{:.4}", self.value),
        }
    }
}

impl fmt::Display for OutcomeResult {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} {:<28} {:>10}  (asks {})",
            if self.passed { "pass" } else { "FAIL" },
            self.spec.label(),
            self.value_text(),
            self.spec.threshold_text()
        )
    }
}

impl fmt::Display for Outcomes {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "outcomes: {}/{} passed",
            self.passed_count(),
            self.items.len()
        )?;
        for o in &self.items {
            writeln!(f, "  {o}")?;
        }
        Ok(())
    }
}

fn margin(value: f64, spec: &OutcomeSpec) -> f64 {
    if !value.is_finite() {
        return f64::NEG_INFINITY;
    }
    let rel = |d: f64, thr: f64| d / if thr != 0.0 { thr.abs() } else { 1.0 };
    let lo = spec.at_least.map_or(f64::INFINITY, |t| rel(value - t, t));
    let hi = spec.at_most.map_or(f64::INFINITY, |t| rel(t - value, t));
    lo.min(hi)
}

impl OutcomeJudge {
    /// A judge for the scenario's outcomes (their metrics resolved by name).
    pub fn new(scenario: &Scenario) -> Result<Self, SimError> {
        let items = scenario
            .outcomes
            .iter()
            .map(|spec| {
                let metric = scenario
                    .metrics
                    .iter()
                    .position(|m| m.name == spec.metric)
                    .ok_or_else(|| SimError::Unknown {
                        kind: "metric",
                        name: spec.metric.clone(),
                        suggestion: None,
                    })?;
                Ok(Acc {
                    spec: spec.clone(),
                    metric,
                    last: f64::NAN,
                    min: f64::INFINITY,
                    max: f64::NEG_INFINITY,
                    count: 0,
                    armed: false,
                    run_start: None,
                    longest: 0.0,
                })
            })
            .collect::<Result<_, SimError>>()?;
        Ok(Self { items })
    }

    /// Whether there is anything to judge.
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    /// Takes one sample of every metric, `metrics` in the scenario's order
    /// (as [`Sim::metrics`](crate::Sim::metrics) returns them), at time `t` (s).
    pub fn observe(&mut self, t: f64, metrics: &[(&str, f64)]) {
        for a in &mut self.items {
            if t < a.spec.after {
                continue;
            }
            let v = metrics.get(a.metric).map_or(f64::NAN, |m| m.1);
            a.last = v;
            if !v.is_finite() {
                a.run_start = None;
                continue;
            }
            a.min = a.min.min(v);
            a.max = a.max.max(v);
            match a.spec.of {
                Statistic::Cycles { low, high } => {
                    if v <= low {
                        a.armed = true;
                    } else if a.armed && v >= high {
                        a.armed = false;
                        a.count += 1;
                    }
                }
                Statistic::LongestS { level } => {
                    if v >= level {
                        let start = *a.run_start.get_or_insert(t);
                        a.longest = a.longest.max(t - start);
                    } else {
                        a.run_start = None;
                    }
                }
                _ => {}
            }
        }
    }

    /// The verdicts so far.
    pub fn finish(&self) -> Outcomes {
        let items = self
            .items
            .iter()
            .map(|a| {
                let value = match a.spec.of {
                    Statistic::Final => a.last,
                    Statistic::Min if a.min.is_finite() => a.min,
                    Statistic::Max if a.max.is_finite() => a.max,
                    Statistic::Min | Statistic::Max => f64::NAN,
                    Statistic::Cycles { .. } => a.count as f64,
                    Statistic::LongestS { .. } => a.longest,
                };
                let margin = margin(value, &a.spec);
                OutcomeResult {
                    spec: a.spec.clone(),
                    value,
                    passed: margin >= 0.0,
                    margin,
                }
            })
            .collect();
        Outcomes { items }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::{MetricKind, MetricSpec};

    fn scenario(outcomes: Vec<OutcomeSpec>) -> Scenario {
        Scenario {
            metrics: vec![MetricSpec {
                name: "gap".into(),
                kind: MetricKind::CutLength {
                    paper: "paper".into(),
                },
            }],
            outcomes,
            ..Scenario::default()
        }
    }

    fn spec(of: Statistic, at_least: Option<f64>, at_most: Option<f64>) -> OutcomeSpec {
        OutcomeSpec {
            metric: "gap".into(),
            of,
            at_least,
            at_most,
            after: 0.0,
        }
    }

    fn judge(specs: Vec<OutcomeSpec>, samples: &[f64]) -> Outcomes {
        let mut j = OutcomeJudge::new(&scenario(specs)).unwrap();
        for (k, v) in samples.iter().enumerate() {
            j.observe(k as f64 * 0.5, &[("gap", *v)]);
        }
        j.finish()
    }

    #[test]
    fn statistics_follow_their_definitions() {
        let samples = [
            f64::NAN,
            0.04,
            0.002,
            0.031,
            0.029,
            0.004,
            0.03,
            0.01,
            f64::NAN,
        ];
        let o = judge(
            vec![
                spec(Statistic::Final, Some(0.0), None),
                spec(Statistic::Min, None, Some(0.002)),
                spec(Statistic::Max, Some(0.05), None),
                spec(
                    Statistic::Cycles {
                        low: 0.005,
                        high: 0.03,
                    },
                    Some(2.0),
                    None,
                ),
                spec(Statistic::LongestS { level: 0.02 }, Some(0.5), Some(0.5)),
            ],
            &samples,
        );
        let values: Vec<f64> = o.items.iter().map(|r| r.value).collect();
        assert!(values[0].is_nan(), "final NaN: the body is gone at the end");
        assert_eq!(&values[1..], &[0.002, 0.04, 2.0, 0.5]);
        let passed: Vec<bool> = o.items.iter().map(|r| r.passed).collect();
        assert_eq!(passed, [false, true, false, true, true]);
        assert_eq!(o.items[0].margin, f64::NEG_INFINITY);
        assert!((o.items[2].margin - (0.04 - 0.05) / 0.05).abs() < 1e-12);
        assert!(!o.passed());
        assert_eq!(o.passed_count(), 3);
    }

    #[test]
    fn samples_before_after_are_ignored() {
        let mut s = spec(Statistic::Max, None, Some(0.01));
        s.after = 1.0;
        // t = 0, 0.5 are ignored: the 5.0 there does not count.
        let o = judge(vec![s], &[5.0, 5.0, 0.005, 0.008]);
        assert_eq!(o.items[0].value, 0.008);
        assert!(o.passed());
    }

    #[test]
    fn an_unknown_metric_is_an_error() {
        let mut s = scenario(vec![spec(Statistic::Final, Some(1.0), None)]);
        s.outcomes[0].metric = "gapp".into();
        assert!(OutcomeJudge::new(&s).is_err());
    }
}
