//! [`SimulatedSensor`]: a [`TouchSource`] driven by contact forces from a
//! physics simulation.
//!
//! The skin holds whatever the simulator last reported (zero-order hold):
//! contacts set at time `t` are what every scan taken at or after `t` sees,
//! until the next report.
//! The sensor takes scan `k` at `phase + k·period` on the simulation clock,
//! turns the held ideal pressure into a frame through the [`Effects`], and
//! delivers it `delay` seconds later. [`TouchSource::latest`] returns the
//! newest delivered scan. Scans that would be superseded before anyone could
//! see them (after a long gap between calls) are skipped, so catching up
//! costs at most `delay/period + 1` scans. Nothing allocates after
//! [`SimulatedSensor::new`].

use saen_model::hand::TaxelLayout;

use crate::effects::{Effects, Fault};
use crate::source::Scan;
use crate::{ContactLoad, ContactMapper, SensorConfig, TouchError, TouchFrame, TouchSource};

/// Slack for comparing scan times (s).
const EPS: f64 = 1e-9;

/// A simulated distributed touch sensor.
#[derive(Debug, Clone)]
pub struct SimulatedSensor {
    mapper: ContactMapper,
    effects: Effects,
    ideal: Vec<f64>,
    sensed: f64,
    ring: Vec<TouchFrame>,
    head: usize,
    pending: usize,
    delivered: TouchFrame,
    has_delivered: bool,
    next_scan: u64,
    last_now: f64,
}

impl SimulatedSensor {
    /// A sensor over `layout` with the given settings.
    pub fn new(layout: &TaxelLayout, config: &SensorConfig) -> Result<Self, TouchError> {
        let effects = Effects::new(config, layout.len())?;
        let mapper = ContactMapper::new(layout, config.spread)?;
        let slots = (config.delay / config.period).ceil() as usize + 2;
        let n = layout.len();
        Ok(Self {
            mapper,
            effects,
            ideal: vec![0.0; n],
            sensed: 0.0,
            ring: vec![TouchFrame::zeros(n); slots],
            head: 0,
            pending: 0,
            delivered: TouchFrame::zeros(n),
            has_delivered: false,
            next_scan: 0,
            last_now: f64::NEG_INFINITY,
        })
    }

    /// The contact-to-taxel mapping (to ask whether a contact lies on
    /// covered skin: [`ContactMapper::covering`]).
    pub fn mapper(&self) -> &ContactMapper {
        &self.mapper
    }

    /// The settings.
    pub fn config(&self) -> &SensorConfig {
        self.effects.config()
    }

    /// Each taxel's fault (from the settings and the seed).
    pub fn faults(&self) -> &[Fault] {
        self.effects.faults()
    }

    /// Time of scan `k` (s).
    pub fn scan_time(&self, k: u64) -> f64 {
        let c = self.effects.config();
        c.phase + k as f64 * c.period
    }

    /// Reports the contacts acting on the hand from time `now` on (replacing
    /// the previous ones). Scans due before `now` are taken first, with the
    /// contacts held until then; a scan at `now` sees the new ones. Returns
    /// the total normal force sensed (N).
    pub fn set_contacts(&mut self, now: f64, contacts: &[ContactLoad]) -> f64 {
        self.advance_to(now, false);
        self.sensed = self.mapper.map(contacts, &mut self.ideal);
        self.sensed
    }

    /// Sets the ideal skin pressure directly (Pa per taxel; the spread is not
    /// applied), from time `now` on.
    pub fn set_pressure(&mut self, now: f64, pressure: &[f64]) -> Result<(), TouchError> {
        if pressure.len() != self.ideal.len() {
            return Err(TouchError::FrameSize {
                expected: self.ideal.len(),
                found: pressure.len(),
            });
        }
        self.advance_to(now, false);
        self.ideal.copy_from_slice(pressure);
        self.sensed = f64::NAN;
        Ok(())
    }

    /// Normal force of the contacts last set (N; NaN after
    /// [`set_pressure`](Self::set_pressure)).
    pub fn sensed_force(&self) -> f64 {
        self.sensed
    }

    /// The ideal skin pressure currently held (Pa).
    pub fn ideal_pressure(&self) -> &[f64] {
        &self.ideal
    }

    /// Takes the scans due up to `now` (inclusive) and delivers those whose
    /// delay has passed. A `now` earlier than one seen before is ignored.
    pub fn advance(&mut self, now: f64) {
        self.advance_to(now, true);
    }

    fn advance_to(&mut self, now: f64, inclusive: bool) {
        let c = self.effects.config();
        let (period, phase, delay) = (c.period, c.phase, c.delay);
        if !now.is_finite() || now < self.last_now {
            return;
        }
        self.last_now = now;
        // Index of the last scan due: stamp ≤ now (inclusive) or < now.
        let due = if inclusive {
            ((now - phase) / period + EPS).floor()
        } else {
            ((now - phase) / period - EPS).ceil() - 1.0
        };
        if due >= 0.0 && self.next_scan <= due as u64 {
            let last_due = due as u64;
            // Scans at or before `deliverable` are visible at once: only the
            // newest of them matters.
            if now - delay + EPS >= phase {
                let deliverable = ((now - delay - phase) / period + EPS).floor() as u64;
                self.next_scan = self.next_scan.max(deliverable);
            }
            for k in self.next_scan..=last_due {
                self.take_scan(k);
            }
            self.next_scan = last_due + 1;
        }
        while self.pending > 0 && self.ring[self.head].stamp + delay <= now + EPS {
            self.deliver_oldest();
        }
    }

    fn deliver_oldest(&mut self) {
        std::mem::swap(&mut self.delivered, &mut self.ring[self.head]);
        self.has_delivered = true;
        self.head = (self.head + 1) % self.ring.len();
        self.pending -= 1;
    }

    fn take_scan(&mut self, k: u64) {
        if self.pending == self.ring.len() {
            self.deliver_oldest();
        }
        let stamp = self.scan_time(k);
        let slot = (self.head + self.pending) % self.ring.len();
        let frame = &mut self.ring[slot];
        // Sizes match by construction; an error here would leave the slot as
        // it was, which is still a well-formed frame.
        let _ = self.effects.apply(&self.ideal, k, frame);
        frame.stamp = stamp;
        self.pending += 1;
    }
}

impl TouchSource for SimulatedSensor {
    fn taxel_count(&self) -> usize {
        self.ideal.len()
    }

    fn latest(&mut self, now: f64) -> Option<Scan<'_>> {
        self.advance(now);
        if !self.has_delivered {
            return None;
        }
        Some(Scan {
            frame: &self.delivered,
            age: self.delivered.age(now.max(self.last_now)),
        })
    }
}
