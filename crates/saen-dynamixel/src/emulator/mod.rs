//! The servo-bus emulator: answers on a pseudo-terminal as the servos of a hardware file,
//! with real Protocol 2.0 framing, CRC and byte stuffing (ping, read, write, sync read, sync
//! write, reboot, status error bits), each servo a simulated motor ([`SimServo`]), and fault
//! injection ([`Faults`]) for tests of the plant's watchdog.
//!
//! Fault times count from the *run start*: the first time any servo's torque is switched on
//! (the plant does that once the start pose is read), so a fault lands mid-run whatever the
//! set-up took.

mod motor;
mod pty;
mod skin;
pub mod wire;

use std::path::{Path, PathBuf};
use std::sync::{Arc, OnceLock};
use std::time::{Duration, Instant};

pub use motor::SimServo;
pub use pty::LinkedPty;
pub use skin::{SkinSender, SkinSent};

use crate::config::HardwareConfig;
use crate::table;
use motor::error;
use wire::{Decoder, Incoming, status_packet};

const PING: u8 = 0x01;
const READ: u8 = 0x02;
const WRITE: u8 = 0x03;
const REBOOT: u8 = 0x08;
const SYNC_READ: u8 = 0x82;
const SYNC_WRITE: u8 = 0x83;
const BROADCAST: u8 = 0xFE;

/// Emulator failures.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum EmulatorError {
    /// A pseudo-terminal call failed.
    #[error("pseudo-terminal: {what} failed: {source}")]
    Pty {
        /// The call.
        what: &'static str,
        /// The error.
        #[source]
        source: std::io::Error,
    },
    /// The link could not be made.
    #[error("cannot link {}: {source}", link.display())]
    Link {
        /// The link path.
        link: PathBuf,
        /// The error.
        #[source]
        source: std::io::Error,
    },
    /// The emulated skin cannot send.
    #[error("emulated skin: {reason}")]
    Skin {
        /// Why.
        reason: String,
    },
    /// A fault names a servo ID the file does not have.
    #[error("fault for servo {id}: the hardware file has no such servo")]
    UnknownServo {
        /// The ID.
        id: u8,
    },
}

/// Faults to inject. Times are seconds after the run start (see the module docs).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Faults {
    /// Servos that stop answering: `(id, after)`; `after = None` never answer at all.
    pub drop: Vec<(u8, Option<f64>)>,
    /// Servos that raise a hardware error (overload) at a time: `(id, at)`.
    pub alert: Vec<(u8, f64)>,
    /// Fraction of status packets sent with a corrupted CRC (from `from` on).
    pub crc_error_rate: f64,
    /// Every status packet is sent this late (from `from` on).
    pub late: Duration,
    /// When CRC corruption and lateness begin (s after the run start).
    pub from: f64,
    /// Close the pseudo-terminal (and remove the link) this long after the run start.
    pub vanish_after: Option<f64>,
    /// Seed of the corruption's random numbers (runs are repeatable).
    pub seed: u64,
}

/// What the emulator saw, for tests and the closing line.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct EmulatorStats {
    /// Instruction packets decoded.
    pub packets: u64,
    /// Sync reads answered.
    pub sync_reads: u64,
    /// Sync writes of goal positions.
    pub goal_writes: u64,
    /// Instruction packets with a bad CRC.
    pub bad_crc: u64,
    /// Status packets corrupted on purpose.
    pub corrupted: u64,
    /// Whether the run started (torque went on).
    pub started: bool,
    /// Whether the emulator vanished on purpose.
    pub vanished: bool,
}

/// Emulated servos on one bus.
pub struct Emulator {
    servos: Vec<SimServo>,
    faults: Faults,
    rng: u64,
    last: Instant,
    run_start: Arc<OnceLock<Instant>>,
    stats: EmulatorStats,
}

impl Emulator {
    /// The servos of `config`, each at the raw position of its DOF's neutral posture
    /// (clamped to the limits), torque off.
    pub fn new(config: &HardwareConfig, faults: Faults) -> Result<Self, EmulatorError> {
        let q0 = config.robot.model.neutral_dofs();
        let limits = config.robot.model.dof_limits();
        let servos: Vec<SimServo> = config
            .servos
            .iter()
            .map(|s| SimServo::new(s.id, s.goal_for(limits[s.dof].clamp(q0[s.dof]))))
            .collect();
        for id in faults
            .drop
            .iter()
            .map(|d| d.0)
            .chain(faults.alert.iter().map(|a| a.0))
        {
            if !servos.iter().any(|s| s.id == id) {
                return Err(EmulatorError::UnknownServo { id });
            }
        }
        Ok(Self {
            servos,
            rng: faults.seed.max(1),
            faults,
            last: Instant::now(),
            run_start: Arc::new(OnceLock::new()),
            stats: EmulatorStats::default(),
        })
    }

    /// What happened so far.
    pub fn stats(&self) -> &EmulatorStats {
        &self.stats
    }

    /// The servos.
    pub fn servos(&self) -> &[SimServo] {
        &self.servos
    }

    fn run_time(&self) -> Option<f64> {
        self.run_start.get().map(|s| s.elapsed().as_secs_f64())
    }

    /// The run start (first torque on), shared with a [`SkinSender`] on another thread.
    pub fn run_start(&self) -> Arc<OnceLock<Instant>> {
        Arc::clone(&self.run_start)
    }

    fn silent(&self, id: u8) -> bool {
        let t = self.run_time();
        self.faults.drop.iter().any(|(d, after)| {
            *d == id
                && match after {
                    None => true,
                    Some(a) => t.is_some_and(|t| t >= *a),
                }
        })
    }

    /// Whether the vanish fault is due.
    pub fn should_vanish(&self) -> bool {
        match (self.faults.vanish_after, self.run_time()) {
            (Some(a), Some(t)) => t >= a,
            _ => false,
        }
    }

    /// Advances every motor to now and applies due hardware-error faults.
    fn tick(&mut self) {
        let now = Instant::now();
        let dt = (now - self.last).as_secs_f64();
        self.last = now;
        for s in &mut self.servos {
            s.advance(dt);
        }
        if let Some(t) = self.run_time() {
            for (id, at) in &self.faults.alert {
                if t >= *at
                    && let Some(s) = self.servos.iter_mut().find(|s| s.id == *id)
                    && s.alert() == 0
                {
                    s.raise_hardware_error(0x20);
                }
            }
        }
    }

    fn random(&mut self) -> f64 {
        // xorshift64: repeatable, no dependency.
        let mut x = self.rng;
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        self.rng = x;
        (x >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Whether CRC corruption and lateness are on.
    fn faulty(&self) -> bool {
        self.run_time().is_some_and(|t| t >= self.faults.from)
    }

    fn reply(&mut self, out: &mut Vec<Vec<u8>>, id: u8, err: u8, params: &[u8]) {
        let mut p = status_packet(id, err, params);
        if self.faulty()
            && self.faults.crc_error_rate > 0.0
            && self.random() < self.faults.crc_error_rate
        {
            let last = p.len() - 1;
            p[last] ^= 0xA5;
            self.stats.corrupted += 1;
        }
        out.push(p);
    }

    fn servo_ix(&self, id: u8) -> Option<usize> {
        self.servos
            .iter()
            .position(|s| s.id == id && !self.silent(id))
    }

    /// Answers one decoded packet; returns the status packets to send, in order.
    pub fn handle(&mut self, packet: Incoming) -> Vec<Vec<u8>> {
        self.tick();
        let mut out = Vec::new();
        let (id, instruction, params) = match packet {
            Incoming::BadCrc { id } => {
                self.stats.bad_crc += 1;
                if let Some(k) = self.servo_ix(id) {
                    let alert = self.servos[k].alert();
                    self.reply(&mut out, id, error::CRC | alert, &[]);
                }
                return out;
            }
            Incoming::Instruction {
                id,
                instruction,
                params,
            } => (id, instruction, params),
        };
        self.stats.packets += 1;
        match instruction {
            PING => {
                let targets: Vec<usize> = (0..self.servos.len())
                    .filter(|&k| {
                        (id == BROADCAST || self.servos[k].id == id)
                            && !self.silent(self.servos[k].id)
                    })
                    .collect();
                for k in targets {
                    let (sid, alert) = (self.servos[k].id, self.servos[k].alert());
                    let mut p = motor::MODEL_NUMBER.to_le_bytes().to_vec();
                    p.push(motor::FIRMWARE);
                    self.reply(&mut out, sid, alert, &p);
                }
            }
            READ | WRITE | REBOOT if id != BROADCAST => {
                let Some(k) = self.servo_ix(id) else {
                    return out;
                };
                let result = self.unicast(k, instruction, &params);
                let alert = self.servos[k].alert();
                match result {
                    Ok(data) => self.reply(&mut out, id, alert, &data),
                    Err(e) => self.reply(&mut out, id, e | alert, &[]),
                }
            }
            SYNC_READ if params.len() >= 4 => {
                self.stats.sync_reads += 1;
                let address = u16::from_le_bytes([params[0], params[1]]);
                let len = u16::from_le_bytes([params[2], params[3]]);
                for &sid in &params[4..] {
                    let Some(k) = self.servo_ix(sid) else {
                        continue;
                    };
                    let alert = self.servos[k].alert();
                    match self.servos[k].read(address, len).map(<[u8]>::to_vec) {
                        Ok(data) => self.reply(&mut out, sid, alert, &data),
                        Err(e) => self.reply(&mut out, sid, e | alert, &[]),
                    }
                }
            }
            SYNC_WRITE if params.len() >= 4 => self.sync_write(&params),
            _ if id != BROADCAST => {
                if let Some(k) = self.servo_ix(id) {
                    let alert = self.servos[k].alert();
                    self.reply(&mut out, id, error::INSTRUCTION | alert, &[]);
                }
            }
            _ => {}
        }
        out
    }

    fn unicast(&mut self, k: usize, instruction: u8, params: &[u8]) -> Result<Vec<u8>, u8> {
        let s = &mut self.servos[k];
        let result = match instruction {
            READ if params.len() == 4 => {
                let address = u16::from_le_bytes([params[0], params[1]]);
                let len = u16::from_le_bytes([params[2], params[3]]);
                s.read(address, len).map(<[u8]>::to_vec)
            }
            WRITE if params.len() > 2 => {
                let address = u16::from_le_bytes([params[0], params[1]]);
                s.write(address, &params[2..]).map(|()| Vec::new())
            }
            REBOOT => {
                let pos = s.position();
                *s = SimServo::new(s.id, pos);
                Ok(Vec::new())
            }
            _ => Err(error::DATA_RANGE),
        };
        if self.servos[k].torque_on() && self.run_start.get().is_none() {
            let _ = self.run_start.set(Instant::now());
            self.stats.started = true;
        }
        result
    }

    fn sync_write(&mut self, params: &[u8]) {
        let address = u16::from_le_bytes([params[0], params[1]]);
        let len = usize::from(u16::from_le_bytes([params[2], params[3]]));
        if address == table::GOAL_POSITION {
            self.stats.goal_writes += 1;
        }
        for group in params[4..].chunks_exact(len + 1) {
            if let Some(k) = self.servo_ix(group[0]) {
                // Sync write has no status packet: a refused field is simply not written.
                let _ = self.servos[k].write(address, &group[1..]);
            }
        }
        if self.run_start.get().is_none() && self.servos.iter().any(SimServo::torque_on) {
            let _ = self.run_start.set(Instant::now());
            self.stats.started = true;
        }
    }

    /// Answers on a pty linked at `link` until `stop` is raised or the vanish fault closes
    /// it. Returns what it saw.
    pub fn serve(
        mut self,
        link: &Path,
        stop: &dyn Fn() -> bool,
    ) -> Result<EmulatorStats, EmulatorError> {
        let mut pty = LinkedPty::open(link)?;
        self.serve_on(&mut pty, stop)
    }

    /// Like [`serve`](Self::serve) on an already open pty (so a caller knows the link
    /// exists before the loop starts); the pty is dropped (link removed) on return.
    pub fn serve_on(
        &mut self,
        pty: &mut LinkedPty,
        stop: &dyn Fn() -> bool,
    ) -> Result<EmulatorStats, EmulatorError> {
        let mut decoder = Decoder::default();
        let mut buf = [0u8; 512];
        while !stop() {
            if self.should_vanish() {
                self.stats.vanished = true;
                break;
            }
            let n = pty.read_some(&mut buf, Duration::from_millis(20))?;
            if n == 0 {
                self.tick();
                continue;
            }
            decoder.push(&buf[..n]);
            while let Some(packet) = decoder.next_packet() {
                let replies = self.handle(packet);
                if !replies.is_empty() && !self.faults.late.is_zero() && self.faulty() {
                    std::thread::sleep(self.faults.late);
                }
                for r in replies {
                    pty.send(&r)?;
                }
            }
        }
        Ok(self.stats.clone())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn config() -> HardwareConfig {
        let text = std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../hardware/right-hand.toml"
        ))
        .unwrap();
        HardwareConfig::from_source(&saen_config::Source::new("rh", text), Path::new("rh")).unwrap()
    }

    fn instruction(id: u8, instruction: u8, params: &[u8]) -> Incoming {
        Incoming::Instruction {
            id,
            instruction,
            params: params.to_vec(),
        }
    }

    fn decode(bytes: &[u8]) -> Incoming {
        let mut d = Decoder::default();
        d.push(bytes);
        d.next_packet().unwrap()
    }

    #[test]
    fn ping_read_write_and_sync_read_answer_like_servos() {
        let hw = config();
        let id = hw.servos[0].id;
        let mut e = Emulator::new(&hw, Faults::default()).unwrap();
        let r = e.handle(instruction(id, PING, &[]));
        assert_eq!(r.len(), 1);
        assert!(
            matches!(decode(&r[0]), Incoming::Instruction { id: i, instruction: 0x55, .. } if i == id)
        );
        assert_eq!(
            e.handle(instruction(BROADCAST, PING, &[])).len(),
            hw.servos.len()
        );
        let mut w = table::TORQUE_ENABLE.to_le_bytes().to_vec();
        w.push(1);
        let r = e.handle(instruction(id, WRITE, &w));
        assert!(matches!(decode(&r[0]), Incoming::Instruction { params, .. } if params == [0]));
        assert!(e.stats().started);
        let mut sr = table::PRESENT_CURRENT.to_le_bytes().to_vec();
        sr.extend_from_slice(&table::PRESENT_LEN.to_le_bytes());
        sr.extend(hw.servos.iter().map(|s| s.id));
        let r = e.handle(instruction(BROADCAST, SYNC_READ, &sr));
        assert_eq!(r.len(), hw.servos.len());
        for p in &r {
            match decode(p) {
                Incoming::Instruction { params, .. } => assert_eq!(params.len(), 1 + 10),
                Incoming::BadCrc { .. } => panic!("bad CRC"),
            }
        }
    }

    #[test]
    fn a_dropped_servo_is_silent_and_corruption_follows_its_rate() {
        let hw = config();
        let id = hw.servos[1].id;
        let faults = Faults {
            drop: vec![(id, None)],
            crc_error_rate: 1.0,
            ..Faults::default()
        };
        let mut e = Emulator::new(&hw, faults).unwrap();
        assert!(e.handle(instruction(id, PING, &[])).is_empty());
        // Before the run starts nothing is corrupted; after, everything is.
        let other = hw.servos[0].id;
        assert!(matches!(
            decode(&e.handle(instruction(other, PING, &[]))[0]),
            Incoming::Instruction { .. }
        ));
        let mut w = table::TORQUE_ENABLE.to_le_bytes().to_vec();
        w.push(1);
        let _ = e.handle(instruction(other, WRITE, &w));
        assert!(matches!(
            decode(&e.handle(instruction(other, PING, &[]))[0]),
            Incoming::BadCrc { .. }
        ));
        assert!(
            Emulator::new(
                &hw,
                Faults {
                    drop: vec![(250, None)],
                    ..Faults::default()
                }
            )
            .is_err()
        );
    }
}
