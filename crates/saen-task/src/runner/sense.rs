//! Sensing for one cycle: positions of the task's locations (FK) and forces
//! from the latest touch scan.

use saen_touch::Reading;

use super::Runner;
use crate::ForceReading;
use crate::plant::Plant;

impl Runner {
    /// Updates `positions` and `forces` from `q` and the plant's touch scan.
    pub(super) fn sense(&mut self, plant: &mut dyn Plant) -> Result<(), String> {
        self.kin.update(&self.q).map_err(|e| e.to_string())?;
        for (pos, loc) in self.positions.iter_mut().zip(self.task.locations.items()) {
            *pos = self.kin.point_position(&loc.point);
        }
        let Some(readouts) = self.readouts.as_mut() else {
            return Ok(());
        };
        // No scan (none yet, or the source's latest is stale: a real skin that stopped
        // sending) reads as no data everywhere, so no force event fires on old pressure.
        let Some(scan) = plant.touch() else {
            self.forces.fill(ForceReading::NoData);
            return Ok(());
        };
        if self.last_scan != Some(scan.frame.seq) {
            self.last_scan = Some(scan.frame.seq);
            readouts.update(scan.frame).map_err(|e| e.to_string())?;
        }
        for (f, id) in self.forces.iter_mut().zip(&self.touch_ids) {
            *f = match id.map(|id| readouts.force(id)) {
                Some(Reading::Measured { force, .. }) => ForceReading::Force(force),
                _ => ForceReading::NoData,
            };
        }
        Ok(())
    }
}
