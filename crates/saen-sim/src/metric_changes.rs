//! [`MetricChanges`]: which of the scenario's metrics changed since the last cycle — what a
//! run record and a metric history keep (`saen run` and `saen.run` both use it).

use crate::Sim;

/// The last value of each scenario metric (`[[metrics]]`, file order once seen); a metric is
/// reported again only when its value changes (NaN, "no value", equals NaN here).
#[derive(Debug, Default, Clone)]
pub struct MetricChanges {
    last: Vec<(String, f64)>,
}

impl MetricChanges {
    /// The last value of every metric seen so far, `(name, value)`.
    pub fn last(&self) -> &[(String, f64)] {
        &self.last
    }

    /// Reads the metrics of `sim` at time `t` (s) and passes those that changed to `emit`
    /// (`t`, name, value); the first error `emit` returns ends the update.
    pub fn update<E>(
        &mut self,
        t: f64,
        sim: &Sim,
        mut emit: impl FnMut(f64, &str, f64) -> Result<(), E>,
    ) -> Result<(), E> {
        for (name, value) in sim.metrics() {
            let changed = match self.last.iter_mut().find(|(n, _)| n == name) {
                Some((_, v)) if *v == value || (v.is_nan() && value.is_nan()) => false,
                Some((_, v)) => {
                    *v = value;
                    true
                }
                None => {
                    self.last.push((name.to_string(), value));
                    true
                }
            };
            if changed {
                emit(t, name, value)?;
            }
        }
        Ok(())
    }
}
