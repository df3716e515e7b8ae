//! [`SimPlant`]: the simulator behind saen-task's `Plant` interface, with the
//! simulated touch skin fed from contact forces.

use saen_task::plant::{Actuation as PlantActuation, Plant, PlantError};
use saen_touch::{ContactLoad, Scan, SensorConfig, SimulatedSensor, TouchError, TouchSource};

use crate::{Actuation, ContactTally, HandContact, MAX_HAND_CONTACTS, Sim};

/// A [`Sim`] as a task runner's plant: joints and commands in DOF order,
/// contact forces on every link turned into taxel pressures by a
/// [`SimulatedSensor`] at its own scan period after each control period.
pub struct SimPlant {
    sim: Sim,
    sensor: Option<SimulatedSensor>,
    loads: Vec<ContactLoad>,
    actuation: Vec<PlantActuation>,
    hand: Vec<HandContact>,
    dropped: usize,
    tally: ContactTally,
}

impl std::fmt::Debug for SimPlant {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SimPlant")
            .field("time", &self.sim.time())
            .finish_non_exhaustive()
    }
}

impl SimPlant {
    /// Wraps `sim`; `sensor` sets the touch sensor's period, delay and effects
    /// (no sensor when the robot's hand has no taxels).
    pub fn new(sim: Sim, sensor: &SensorConfig) -> Result<Self, TouchError> {
        let taxels = &sim.robot().hand.taxels;
        let sensor = if taxels.is_empty() {
            None
        } else {
            Some(SimulatedSensor::new(taxels, sensor)?)
        };
        let actuation = sim
            .actuation()
            .iter()
            .map(|a| match a {
                Actuation::Servo => PlantActuation::Position,
                Actuation::Effort => PlantActuation::Effort,
            })
            .collect();
        let links = sim.robot().model.links().len();
        let mut plant = Self {
            sim,
            sensor,
            loads: Vec::new(),
            actuation,
            hand: Vec::with_capacity(MAX_HAND_CONTACTS),
            dropped: 0,
            tally: ContactTally::new(links),
        };
        plant.sense_contacts();
        // The tally counts control periods run, not the set-up.
        plant.tally = ContactTally::new(links);
        Ok(plant)
    }

    /// The simulator (object poses, metrics, contacts).
    pub fn sim(&self) -> &Sim {
        &self.sim
    }

    /// The simulator, mutably (scenario set-up, operator actions).
    pub fn sim_mut(&mut self) -> &mut Sim {
        &mut self.sim
    }

    /// Every contact on the hand after the last control period (base frame),
    /// at most [`MAX_HAND_CONTACTS`], with whether covered skin sensed it.
    pub fn hand_contacts(&self) -> &[HandContact] {
        &self.hand
    }

    /// Contacts after the last control period beyond [`MAX_HAND_CONTACTS`]
    /// (not in [`hand_contacts`](Self::hand_contacts)).
    pub fn hand_contacts_dropped(&self) -> usize {
        self.dropped
    }

    /// What each link felt over the run (cycles touched, on bare skin, peak forces).
    pub fn contact_tally(&self) -> &ContactTally {
        &self.tally
    }

    /// Lists the contacts on the hand in the base frame and counts them.
    fn list_contacts(&mut self) {
        self.hand.clear();
        self.dropped = 0;
        let base_inv = self.sim.base_pose().inverse();
        let mapper = self.sensor.as_ref().map(SimulatedSensor::mapper);
        let links = self.sim.robot().model.link_ids();
        for (link, lc) in links.zip(self.sim.link_contacts()) {
            if lc.points.is_empty() {
                continue;
            }
            let Some(world) = self.sim.link_pose(link) else {
                continue;
            };
            let in_base = base_inv * world;
            for p in &lc.points {
                if self.hand.len() == MAX_HAND_CONTACTS {
                    self.dropped += 1;
                    continue;
                }
                let taxel = mapper.and_then(|m| m.covering(link, &p.point));
                self.hand
                    .push(HandContact::in_base(link, &in_base, p, taxel));
            }
        }
        self.tally.add_cycle(&self.hand);
    }

    /// Hands the latest contacts to the touch sensor.
    fn sense_contacts(&mut self) {
        self.list_contacts();
        let Some(sensor) = self.sensor.as_mut() else {
            return;
        };
        self.loads.clear();
        let links = self.sim.robot().model.link_ids();
        for (link, lc) in links.zip(self.sim.link_contacts()) {
            for p in &lc.points {
                // The skin is pressed along −normal by the other body.
                self.loads.push(ContactLoad {
                    link,
                    point: p.point,
                    force: -p.force * p.normal.into_inner(),
                    normal: Some(p.normal),
                });
            }
        }
        sensor.set_contacts(self.sim.time(), &self.loads);
    }
}

impl Plant for SimPlant {
    fn actuation(&self) -> &[PlantActuation] {
        &self.actuation
    }

    fn time(&self) -> f64 {
        self.sim.time()
    }

    fn read(&mut self, q: &mut [f64], qdot: &mut [f64]) -> Result<(), PlantError> {
        let (p, v) = (self.sim.joint_positions(), self.sim.joint_velocities());
        if q.len() != p.len() || qdot.len() != v.len() {
            return Err(PlantError::Command {
                reason: format!("read buffers must have {} entries", p.len()),
            });
        }
        q.copy_from_slice(p);
        qdot.copy_from_slice(v);
        Ok(())
    }

    fn touch(&mut self) -> Option<Scan<'_>> {
        let now = self.sim.time();
        self.sensor.as_mut().and_then(|s| s.latest(now))
    }

    fn command(&mut self, command: &[f64]) -> Result<(), PlantError> {
        self.sim
            .set_commands(command)
            .map_err(|e| PlantError::Command {
                reason: e.to_string(),
            })
    }

    fn advance(&mut self, dt: f64) -> Result<(), PlantError> {
        self.sim.step(dt).map_err(|e| PlantError::Stopped {
            reason: e.to_string(),
        })?;
        self.sense_contacts();
        Ok(())
    }

    fn state_entered(&mut self, state: &str) {
        self.sim.state_entered(state);
    }
}
