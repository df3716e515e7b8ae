//! [`SeenScan`]: the touch scan the runner read, copied for the record and the live stream.
//!
//! Asking the simulated sensor for a scan advances its clock, so the recorder must not ask
//! on its own (it would take scans before the plant has handed the sensor the cycle's
//! contacts, and change what the runner feels). Instead the session runs on the plant wrapped
//! in a [`SeenScan`], and the scan the runner reads is copied here (into a reused buffer);
//! observers find it in [`SeenScan::seen`] after the cycle.

use saen_task::plant::{Actuation, Plant, PlantError};
use saen_touch::Scan;

/// The last scan the runner read.
#[derive(Debug, Default)]
pub struct Seen {
    /// Its scan number; `None` before the first.
    pub seq: Option<u64>,
    /// When it sampled the skin (s).
    pub stamp: f64,
    /// Pressure per taxel (Pa).
    pub pressure: Vec<f64>,
}

/// A plant that copies every new scan the runner reads into a [`Seen`].
pub struct SeenScan<P> {
    pub plant: P,
    pub seen: Seen,
}

impl<P> SeenScan<P> {
    pub fn new(plant: P) -> Self {
        Self {
            plant,
            seen: Seen::default(),
        }
    }
}

impl<P: Plant> Plant for SeenScan<P> {
    fn actuation(&self) -> &[Actuation] {
        self.plant.actuation()
    }

    fn time(&self) -> f64 {
        self.plant.time()
    }

    fn read(&mut self, q: &mut [f64], qdot: &mut [f64]) -> Result<(), PlantError> {
        self.plant.read(q, qdot)
    }

    fn touch(&mut self) -> Option<Scan<'_>> {
        let scan = self.plant.touch()?;
        if self.seen.seq != Some(scan.frame.seq) {
            self.seen.seq = Some(scan.frame.seq);
            self.seen.stamp = scan.frame.stamp;
            self.seen.pressure.clear();
            self.seen.pressure.extend_from_slice(&scan.frame.pressure);
        }
        Some(scan)
    }

    fn command(&mut self, command: &[f64]) -> Result<(), PlantError> {
        self.plant.command(command)
    }

    fn advance(&mut self, dt: f64) -> Result<(), PlantError> {
        self.plant.advance(dt)
    }

    fn state_entered(&mut self, state: &str) {
        self.plant.state_entered(state);
    }
}
