//! [`DynamixelPlant`]: a servo hand on one Protocol 2.0 bus as a saen [`Plant`].
//!
//! Each cycle is one sync read of present current, velocity and position for every servo
//! ([`Plant::read`]), one sync write of goal positions ([`Plant::command`]: the runner has
//! already integrated the joint velocity into a position, the seed's servo loop), and a wait
//! for the next period ([`Plant::advance`]). The watchdog judges every read; once it trips,
//! no goal is written again (every servo keeps its last goal: the safe hold) and every call
//! returns [`PlantError::Stopped`] with the reason.

use std::path::Path;
use std::time::{Duration, Instant};

use dynamixel2::{Bus, ReadError};
use saen_model::Limits;
use saen_task::plant::{Actuation, Plant, PlantError};
use saen_touch::{Scan, SkinStats, TouchSource};

use crate::config::HardwareConfig;
use crate::stuffing;
use crate::table;
use crate::watchdog::{Reply, Trip, Verdict, Watchdog};
use crate::{HardwareError, Skin};

/// Instruction codes used directly (dynamixel2 names them too, privately).
const SYNC_READ: u8 = 0x82;
const SYNC_WRITE: u8 = 0x83;
const BROADCAST: u8 = 0xFE;
/// Joints may start this far outside their limits (rad or m) before saen refuses.
const START_SLACK: f64 = 0.05;

type DxlBus = Bus<Vec<u8>, Vec<u8>>;

/// Wall-clock time spent in the parts of the last cycle.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct CycleTiming {
    /// The sync read (s).
    pub read_s: f64,
    /// The sync write (s).
    pub write_s: f64,
    /// Sleeping until the period's end, as slept (s); 0 when the cycle overran.
    pub wait_s: f64,
    /// Cycles that overran their period so far.
    pub overruns: u64,
}

/// A hand of Dynamixel servos on one bus.
pub struct DynamixelPlant {
    bus: DxlBus,
    config: HardwareConfig,
    ids: Vec<u8>,
    limits: Vec<Limits>,
    actuation: Vec<Actuation>,
    q: Vec<f64>,
    qdot: Vec<f64>,
    current: Vec<i16>,
    replies: Vec<Reply>,
    goal: Vec<i32>,
    watchdog: Watchdog,
    skin: Option<Skin>,
    trip: Option<Trip>,
    time: f64,
    deadline: Instant,
    timing: CycleTiming,
    cycle_start: Instant,
    goal_writes: u64,
    /// The present pose has been read and made the goal (until then, exit sends nothing).
    started: bool,
    closed: bool,
}

impl std::fmt::Debug for DynamixelPlant {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("DynamixelPlant")
            .field("ids", &self.ids)
            .field("time", &self.time)
            .field("trip", &self.trip)
            .finish_non_exhaustive()
    }
}

fn boxed(
    e: impl std::error::Error + Send + Sync + 'static,
) -> Box<dyn std::error::Error + Send + Sync> {
    Box::new(e)
}

fn stopped(trip: &Trip) -> PlantError {
    PlantError::Stopped {
        reason: format!("watchdog: {trip}; safe hold (servos keep their last goal)"),
    }
}

impl DynamixelPlant {
    /// Opens the bus (`port`, else the file's `[bus] port`), pings and configures every
    /// servo (torque off, operating mode, current limit, gains), reads the present pose, sets
    /// it as the goal and only then switches torque on, so the hand does not jump.
    pub fn open(config: HardwareConfig, port: Option<&Path>) -> Result<Self, HardwareError> {
        let port = port
            .map(Path::to_path_buf)
            .or_else(|| config.bus.port.clone())
            .ok_or(HardwareError::NoPort)?;
        let bus = Bus::open_with_buffers(&port, config.bus.baud, vec![0; 1024], vec![0; 1024])
            .map_err(|source| HardwareError::Open {
                port: port.clone(),
                source,
            })?;
        let skin = match &config.skin {
            Some(c) => Some(Skin::open(c, config.robot.hand.taxels.len())?),
            None => None,
        };
        let n = config.servos.len();
        let model = &config.robot.model;
        let now = Instant::now();
        let mut plant = Self {
            bus,
            ids: config.servos.iter().map(|s| s.id).collect(),
            limits: model.dof_limits().to_vec(),
            actuation: vec![Actuation::Position; n],
            q: vec![0.0; n],
            qdot: vec![0.0; n],
            current: vec![0; n],
            replies: vec![Reply::Missing; n],
            goal: vec![0; n],
            watchdog: Watchdog::new(&config.watchdog, n),
            skin,
            trip: None,
            time: 0.0,
            deadline: now,
            timing: CycleTiming::default(),
            cycle_start: now,
            goal_writes: 0,
            started: false,
            closed: false,
            config,
        };
        plant.prepare()?;
        Ok(plant)
    }

    fn servo_err(
        &self,
        k: usize,
        during: &'static str,
        e: impl std::error::Error + Send + Sync + 'static,
    ) -> HardwareError {
        let s = &self.config.servos[k];
        HardwareError::Servo {
            id: s.id,
            dof: s.dof_name.clone(),
            during,
            source: boxed(e),
        }
    }

    /// Ping, configure, read the pose, hold it, torque on.
    fn prepare(&mut self) -> Result<(), HardwareError> {
        for k in 0..self.ids.len() {
            let s = self.config.servos[k].clone();
            self.bus
                .ping(s.id)
                .map_err(|e| self.servo_err(k, "does not answer ping", e))?;
            let status = self
                .bus
                .read_u8(s.id, table::HARDWARE_ERROR_STATUS)
                .map_err(|e| self.servo_err(k, "cannot read its hardware error status", e))?;
            if status.data != 0 {
                return Err(HardwareError::ServoFault {
                    id: s.id,
                    dof: s.dof_name,
                    status: status.data,
                });
            }
            let steps: [(&'static str, u16, &[u8]); 6] = [
                ("refused torque off", table::TORQUE_ENABLE, &[0]),
                (
                    "refused its operating mode",
                    table::OPERATING_MODE,
                    &[s.mode.value()],
                ),
                (
                    "refused its current limit",
                    table::CURRENT_LIMIT,
                    &s.current_limit.to_le_bytes(),
                ),
                (
                    "refused its P gain",
                    table::POSITION_P_GAIN,
                    &s.p_gain.to_le_bytes(),
                ),
                (
                    "refused its I gain",
                    table::POSITION_I_GAIN,
                    &s.i_gain.to_le_bytes(),
                ),
                (
                    "refused its D gain",
                    table::POSITION_D_GAIN,
                    &s.d_gain.to_le_bytes(),
                ),
            ];
            for (during, address, data) in steps {
                self.bus
                    .write(s.id, address, data)
                    .map_err(|e| self.servo_err(k, during, e))?;
            }
        }
        let raw = self.read_present_blocking()?;
        for (k, s) in self.config.servos.iter().enumerate() {
            let q = s.joint_position(raw[k]);
            let l = self.limits[k];
            if !(l.lower - START_SLACK..=l.upper + START_SLACK).contains(&q) {
                return Err(HardwareError::OutOfLimits {
                    dof: s.dof_name.clone(),
                    id: s.id,
                    q,
                    lower: l.lower,
                    upper: l.upper,
                });
            }
            self.q[k] = q.clamp(l.lower, l.upper);
            self.goal[k] = raw[k];
        }
        self.started = true;
        self.write_goals().map_err(|e| HardwareError::Bus {
            during: "writing the start pose as goal",
            source: boxed(e),
        })?;
        for (k, id) in self.ids.clone().into_iter().enumerate() {
            self.bus
                .write_u8(id, table::TORQUE_ENABLE, 1)
                .map_err(|e| self.servo_err(k, "refused torque on", e))?;
        }
        let now = Instant::now();
        self.deadline = now;
        self.cycle_start = now;
        Ok(())
    }

    /// The start pose, read servo by servo with the protocol's own timeouts.
    fn read_present_blocking(&mut self) -> Result<Vec<i32>, HardwareError> {
        let mut raw = Vec::with_capacity(self.ids.len());
        for k in 0..self.ids.len() {
            let r = self
                .bus
                .read_u32(self.ids[k], table::PRESENT_POSITION)
                .map_err(|e| self.servo_err(k, "cannot read its present position", e))?;
            raw.push(r.data as i32);
        }
        Ok(raw)
    }

    /// One sync write of every goal position (no allocation).
    fn write_goals(&mut self) -> Result<(), dynamixel2::WriteError> {
        let (ids, goal) = (&self.ids, &self.goal);
        let stride = 5;
        self.bus
            .write_instruction(BROADCAST, SYNC_WRITE, 4 + ids.len() * stride, |buf| {
                buf[0..2].copy_from_slice(&table::GOAL_POSITION.to_le_bytes());
                buf[2..4].copy_from_slice(&4u16.to_le_bytes());
                for (k, (id, g)) in ids.iter().zip(goal).enumerate() {
                    let b = &mut buf[4 + k * stride..][..stride];
                    b[0] = *id;
                    b[1..].copy_from_slice(&g.to_le_bytes());
                }
            })?;
        self.goal_writes += 1;
        Ok(())
    }

    /// One sync read of current, velocity and position; fills `replies` and the raw state.
    /// Errors: the bus itself failed.
    fn sync_read(&mut self) -> Result<u32, Trip> {
        let ids = &self.ids;
        self.bus
            .write_instruction(BROADCAST, SYNC_READ, 4 + ids.len(), |buf| {
                buf[0..2].copy_from_slice(&table::PRESENT_CURRENT.to_le_bytes());
                buf[2..4].copy_from_slice(&table::PRESENT_LEN.to_le_bytes());
                buf[4..].copy_from_slice(ids);
            })
            .map_err(|e| Trip::BusLost {
                reason: e.to_string(),
            })?;
        self.replies.fill(Reply::Missing);
        let deadline = Instant::now() + self.config.watchdog.reply_timeout;
        let mut corrupted = 0;
        for _ in 0..self.ids.len() {
            match self.bus.read_status_response_deadline(deadline) {
                Ok(status) => {
                    let Some(k) = self.ids.iter().position(|&id| id == status.packet_id()) else {
                        corrupted += 1;
                        continue;
                    };
                    let mut fixed = [0u8; table::PRESENT_LEN as usize];
                    let p = match status.parameters() {
                        p if p.len() == fixed.len() => p,
                        // dynamixel2 0.9's de-stuffing misses `FF FF FF FD FD` (stuffing.rs).
                        p if stuffing::repair(p, &mut fixed) => &fixed[..],
                        _ => {
                            corrupted += 1;
                            continue;
                        }
                    };
                    let s = &self.config.servos[k];
                    let cur = i16::from_le_bytes([p[0], p[1]]);
                    let vel = i32::from_le_bytes([p[2], p[3], p[4], p[5]]);
                    let pos = i32::from_le_bytes([p[6], p[7], p[8], p[9]]);
                    self.current[k] = cur;
                    self.qdot[k] = s.joint_velocity(vel);
                    self.q[k] = s.joint_position(pos);
                    self.replies[k] = if status.alert() {
                        Reply::Alert
                    } else {
                        Reply::Ok
                    };
                }
                Err(ReadError::Io(e)) if e.kind() == std::io::ErrorKind::TimedOut => break,
                Err(ReadError::Io(e)) => {
                    return Err(Trip::BusLost {
                        reason: e.to_string(),
                    });
                }
                Err(ReadError::InvalidMessage(_)) => corrupted += 1,
                // A servo's instruction error (not the alert bit): its reply is unusable.
                Err(ReadError::MotorError(_)) => corrupted += 1,
                Err(ReadError::BufferFull(_)) => corrupted += 1,
            }
        }
        Ok(corrupted)
    }

    /// Reads a servo's hardware error status after an alert (best effort: 0 if unreadable).
    fn hardware_status(&mut self, id: u8) -> u8 {
        self.bus
            .read_u8(id, table::HARDWARE_ERROR_STATUS)
            .map(|r| r.data)
            .unwrap_or(0)
    }

    fn trip(&mut self, trip: Trip) -> PlantError {
        let e = stopped(&trip);
        self.trip = Some(trip);
        e
    }

    /// Why the watchdog stopped the run, if it did.
    pub fn tripped(&self) -> Option<&Trip> {
        self.trip.as_ref()
    }

    /// Timing of the last cycle.
    pub fn timing(&self) -> CycleTiming {
        self.timing
    }

    /// Present current of each servo (DOF order, control-table units: 1 mA on the XC330).
    pub fn present_current(&self) -> &[i16] {
        &self.current
    }

    /// Sync writes of goal positions so far (the start pose counts as one).
    pub fn goal_writes(&self) -> u64 {
        self.goal_writes
    }

    /// What the touch skin delivered so far (`None` without a `[skin]`).
    pub fn skin_stats(&self) -> Option<SkinStats> {
        self.skin.as_ref().map(Skin::stats)
    }

    /// The hardware configuration.
    pub fn config(&self) -> &HardwareConfig {
        &self.config
    }

    /// Ends the run: holds the last measured pose for the file's `[exit] hold_s`, then
    /// switches torque off if `[exit] torque_off`. After a lost bus nothing can be sent
    /// (the servos keep their last goal). Also run by `Drop`; returns what it did.
    pub fn close(&mut self) -> String {
        if self.closed {
            return "already closed".into();
        }
        self.closed = true;
        if !self.started {
            // Set-up failed before the pose was known: a goal from unknown positions could
            // move a servo that still has torque on from an earlier session.
            return "not started: nothing sent".into();
        }
        if matches!(self.trip, Some(Trip::BusLost { .. })) {
            return "bus lost: nothing sent; the servos keep their last goal".into();
        }
        for (k, s) in self.config.servos.iter().enumerate() {
            self.goal[k] = s.goal_for(self.q[k]);
        }
        if self.write_goals().is_err() {
            return "the bus failed at exit; the servos keep their last goal".into();
        }
        std::thread::sleep(self.config.exit.hold);
        if !self.config.exit.torque_off {
            return "holding the last pose (torque stays on)".into();
        }
        let off =
            self.bus
                .write_instruction(BROADCAST, SYNC_WRITE, 4 + self.ids.len() * 2, |buf| {
                    buf[0..2].copy_from_slice(&table::TORQUE_ENABLE.to_le_bytes());
                    buf[2..4].copy_from_slice(&1u16.to_le_bytes());
                    for (k, id) in self.ids.iter().enumerate() {
                        buf[4 + 2 * k] = *id;
                        buf[5 + 2 * k] = 0;
                    }
                });
        match off {
            Ok(()) => format!(
                "held {:.2} s, then torque off",
                self.config.exit.hold.as_secs_f64()
            ),
            Err(_) => "the bus failed before torque off; the servos keep their last goal".into(),
        }
    }
}

impl Drop for DynamixelPlant {
    fn drop(&mut self) {
        let _ = self.close();
    }
}

impl Plant for DynamixelPlant {
    fn actuation(&self) -> &[Actuation] {
        &self.actuation
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn read(&mut self, q: &mut [f64], qdot: &mut [f64]) -> Result<(), PlantError> {
        if let Some(t) = &self.trip {
            return Err(stopped(t));
        }
        if q.len() != self.q.len() || qdot.len() != self.q.len() {
            return Err(PlantError::Command {
                reason: format!("read buffers must have {} entries", self.q.len()),
            });
        }
        self.cycle_start = Instant::now();
        let corrupted = match self.sync_read() {
            Ok(c) => c,
            Err(trip) => return Err(self.trip(trip)),
        };
        self.timing.read_s = self.cycle_start.elapsed().as_secs_f64();
        match self.watchdog.judge_read(&self.replies, corrupted) {
            None => {}
            Some(Verdict::Silent(k))
                if self.ids.len() > 1 && self.watchdog.all_missed(self.watchdog.missed(k)) =>
            {
                let trip = Trip::BusSilent {
                    missed: self.watchdog.missed(k),
                    cycles: self.watchdog.window(),
                };
                return Err(self.trip(trip));
            }
            Some(Verdict::Silent(k)) => {
                let s = &self.config.servos[k];
                let trip = Trip::Silent {
                    id: s.id,
                    dof: s.dof_name.clone(),
                    missed: self.watchdog.missed(k),
                    cycles: self.watchdog.window(),
                };
                return Err(self.trip(trip));
            }
            Some(Verdict::Alert(k)) => {
                let (id, dof) = (self.ids[k], self.config.servos[k].dof_name.clone());
                let status = self.hardware_status(id);
                return Err(self.trip(Trip::HardwareError { id, dof, status }));
            }
            Some(Verdict::CrcBurst) => {
                let trip = Trip::CrcBurst {
                    errors: self.watchdog.crc_errors(),
                    cycles: self.watchdog.window(),
                };
                return Err(self.trip(trip));
            }
        }
        q.copy_from_slice(&self.q);
        qdot.copy_from_slice(&self.qdot);
        Ok(())
    }

    fn touch(&mut self) -> Option<Scan<'_>> {
        let now = self.time;
        self.skin.as_mut()?.latest(now)
    }

    fn command(&mut self, command: &[f64]) -> Result<(), PlantError> {
        if let Some(t) = &self.trip {
            return Err(stopped(t));
        }
        if command.len() != self.goal.len() {
            return Err(PlantError::Command {
                reason: format!("{} commands for {} DOFs", command.len(), self.goal.len()),
            });
        }
        if let Some(i) = command.iter().position(|v| !v.is_finite()) {
            return Err(PlantError::Command {
                reason: format!("command {i} is not finite"),
            });
        }
        for (k, (c, s)) in command.iter().zip(&self.config.servos).enumerate() {
            self.goal[k] = s.goal_for(self.limits[k].clamp(*c));
        }
        let started = Instant::now();
        if let Err(e) = self.write_goals() {
            return Err(self.trip(Trip::BusLost {
                reason: e.to_string(),
            }));
        }
        self.timing.write_s = started.elapsed().as_secs_f64();
        Ok(())
    }

    fn advance(&mut self, dt: f64) -> Result<(), PlantError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(PlantError::Command {
                reason: format!("advance by {dt} s"),
            });
        }
        let period = Duration::from_secs_f64(dt);
        self.deadline += period;
        let now = Instant::now();
        let overran = now > self.deadline;
        if overran {
            // Late: start the next period now rather than rushing to catch up.
            self.timing.overruns += 1;
            self.timing.wait_s = 0.0;
            self.deadline = now;
        } else {
            // The time actually slept (a busy machine oversleeps), so that the rest of the
            // step, reported as control time, is the controller's.
            std::thread::sleep(self.deadline - now);
            self.timing.wait_s = now.elapsed().as_secs_f64();
        }
        self.time += dt;
        if let Some(count) = self.watchdog.judge_timing(overran) {
            return Err(self.trip(Trip::Overruns {
                count,
                period_ms: dt * 1e3,
            }));
        }
        Ok(())
    }
}
