//! One emulated servo: a control table and a simulated motor behind it.
//!
//! The motor is a rate-limited first-order position loop: with torque on it moves toward
//! the goal with time constant [`TAU`], at most [`MAX_SPEED`]; in current-based position mode
//! the current is proportional to the position error and capped at the current limit, and a
//! capped current slows the motion in proportion. With torque off it stays where it is.

use crate::table::{self, Mode};

/// Position-loop time constant (s).
pub const TAU: f64 = 0.02;
/// Largest speed (rad/s, the XC330's no-load speed).
pub const MAX_SPEED: f64 = 8.48;
/// Current per raw position unit of error at P gain 600 (mA).
const CURRENT_PER_ERROR: f64 = 2.0;
/// Model number answered to ping (the emulator's; real XC330s report their own).
pub const MODEL_NUMBER: u16 = 1200;
/// Firmware version answered to ping.
pub const FIRMWARE: u8 = 52;

/// Protocol error numbers (status error byte, bits 0–6).
pub mod error {
    /// Data range error (bad address or length).
    pub const DATA_RANGE: u8 = 4;
    /// Access error (EEPROM written with torque on, read-only field written).
    pub const ACCESS: u8 = 7;
    /// CRC error of the instruction.
    pub const CRC: u8 = 3;
    /// Instruction not supported.
    pub const INSTRUCTION: u8 = 2;
}

/// An emulated servo.
#[derive(Debug, Clone)]
pub struct SimServo {
    /// Bus ID.
    pub id: u8,
    table: [u8; table::TABLE_LEN],
    /// Present position (raw units, fractional).
    position: f64,
    /// Present velocity (raw units per second).
    velocity: f64,
    current: f64,
}

fn put(table: &mut [u8], address: u16, bytes: &[u8]) {
    let a = usize::from(address);
    table[a..a + bytes.len()].copy_from_slice(bytes);
}

fn get_u16(table: &[u8], address: u16) -> u16 {
    let a = usize::from(address);
    u16::from_le_bytes([table[a], table[a + 1]])
}

fn get_i32(table: &[u8], address: u16) -> i32 {
    let a = usize::from(address);
    i32::from_le_bytes([table[a], table[a + 1], table[a + 2], table[a + 3]])
}

impl SimServo {
    /// A servo at raw position `position`, torque off, in current-based position mode.
    pub fn new(id: u8, position: i32) -> Self {
        let mut table = [0u8; table::TABLE_LEN];
        put(&mut table, 0, &MODEL_NUMBER.to_le_bytes());
        table[6] = FIRMWARE;
        table[7] = id;
        table[usize::from(table::OPERATING_MODE)] = Mode::CurrentPosition.value();
        put(&mut table, table::CURRENT_LIMIT, &1750u16.to_le_bytes());
        put(&mut table, table::POSITION_P_GAIN, &600u16.to_le_bytes());
        put(&mut table, table::GOAL_POSITION, &position.to_le_bytes());
        let mut s = Self {
            id,
            table,
            position: f64::from(position),
            velocity: 0.0,
            current: 0.0,
        };
        s.publish();
        s
    }

    /// Whether torque is on.
    pub fn torque_on(&self) -> bool {
        self.table[usize::from(table::TORQUE_ENABLE)] != 0
    }

    /// The goal position (raw).
    pub fn goal(&self) -> i32 {
        get_i32(&self.table, table::GOAL_POSITION)
    }

    /// The present position (raw).
    pub fn position(&self) -> i32 {
        self.position.round() as i32
    }

    /// Sets hardware error bits (address 70); the status alert bit follows, and torque goes
    /// off as on a real servo.
    pub fn raise_hardware_error(&mut self, bits: u8) {
        self.table[usize::from(table::HARDWARE_ERROR_STATUS)] |= bits;
        self.table[usize::from(table::TORQUE_ENABLE)] = 0;
    }

    /// The status error byte's alert bit.
    pub fn alert(&self) -> u8 {
        if self.table[usize::from(table::HARDWARE_ERROR_STATUS)] != 0 {
            0x80
        } else {
            0
        }
    }

    /// Lets `dt` seconds of motor time pass.
    pub fn advance(&mut self, dt: f64) {
        let dt = dt.clamp(0.0, 0.1);
        if !self.torque_on() {
            self.velocity = 0.0;
            self.current = 0.0;
            self.publish();
            return;
        }
        let per_rad = table::POSITION_PER_TURN / std::f64::consts::TAU;
        let error = f64::from(self.goal()) - self.position;
        let p = f64::from(get_u16(&self.table, table::POSITION_P_GAIN)).max(1.0);
        let wanted = error * CURRENT_PER_ERROR * p / 600.0;
        let limit = f64::from(get_u16(&self.table, table::CURRENT_LIMIT));
        let capped = self.table[usize::from(table::OPERATING_MODE)]
            == Mode::CurrentPosition.value()
            && wanted.abs() > limit;
        self.current = wanted.clamp(-limit, limit);
        let scale = if capped { limit / wanted.abs() } else { 1.0 };
        let max = MAX_SPEED * per_rad;
        let v = (error / TAU * scale).clamp(-max, max);
        // Never overshoot the goal within one step.
        let step = v * dt;
        let moved = if step.abs() > error.abs() {
            error
        } else {
            step
        };
        self.position += moved;
        self.velocity = if dt > 0.0 { moved / dt } else { 0.0 };
        self.publish();
    }

    /// Copies the motor's state into the present fields of the table.
    fn publish(&mut self) {
        let cur = self.current.round().clamp(-32768.0, 32767.0) as i16;
        let vel = (self.velocity
            / (table::VELOCITY_UNIT * table::POSITION_PER_TURN / std::f64::consts::TAU))
            .round() as i32;
        put(&mut self.table, table::PRESENT_CURRENT, &cur.to_le_bytes());
        put(&mut self.table, table::PRESENT_VELOCITY, &vel.to_le_bytes());
        let pos = self.position();
        put(&mut self.table, table::PRESENT_POSITION, &pos.to_le_bytes());
    }

    /// Reads `len` bytes at `address`.
    pub fn read(&self, address: u16, len: u16) -> Result<&[u8], u8> {
        let (a, n) = (usize::from(address), usize::from(len));
        self.table.get(a..a + n).ok_or(error::DATA_RANGE)
    }

    /// Writes `data` at `address`, with the X series' access rules.
    pub fn write(&mut self, address: u16, data: &[u8]) -> Result<(), u8> {
        let a = usize::from(address);
        let end = a + data.len();
        if end > table::TABLE_LEN {
            return Err(error::DATA_RANGE);
        }
        // EEPROM (below 64) only with torque off; present fields (from 126) read-only.
        if a < usize::from(table::TORQUE_ENABLE) && self.torque_on() {
            return Err(error::ACCESS);
        }
        if end > usize::from(table::PRESENT_CURRENT)
            || (a..end).contains(&usize::from(table::HARDWARE_ERROR_STATUS))
        {
            return Err(error::ACCESS);
        }
        let mode_at = usize::from(table::OPERATING_MODE);
        if (a..end).contains(&mode_at) && Mode::from_value(data[mode_at - a]).is_none() {
            return Err(error::DATA_RANGE);
        }
        let torque_at = usize::from(table::TORQUE_ENABLE);
        if (a..end).contains(&torque_at) && data[torque_at - a] != 0 && self.alert() != 0 {
            // A servo in hardware error refuses torque on until rebooted.
            return Err(error::ACCESS);
        }
        self.table[a..end].copy_from_slice(data);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn with_torque_on_the_motor_reaches_its_goal_and_reports_it() {
        let mut s = SimServo::new(1, 2048);
        s.write(table::TORQUE_ENABLE, &[1]).unwrap();
        s.write(table::GOAL_POSITION, &2148i32.to_le_bytes())
            .unwrap();
        for _ in 0..100 {
            s.advance(0.005);
        }
        assert_eq!(s.position(), 2148);
        let p = s.read(table::PRESENT_POSITION, 4).unwrap();
        assert_eq!(i32::from_le_bytes([p[0], p[1], p[2], p[3]]), 2148);
    }

    #[test]
    fn with_torque_off_it_stays_and_eeprom_is_writable() {
        let mut s = SimServo::new(1, 1000);
        s.write(table::GOAL_POSITION, &3000i32.to_le_bytes())
            .unwrap();
        s.write(table::OPERATING_MODE, &[3]).unwrap();
        s.advance(0.05);
        assert_eq!(s.position(), 1000);
        s.write(table::TORQUE_ENABLE, &[1]).unwrap();
        assert_eq!(s.write(table::OPERATING_MODE, &[5]), Err(error::ACCESS));
        assert_eq!(
            s.write(table::PRESENT_POSITION, &[0; 4]),
            Err(error::ACCESS)
        );
        assert_eq!(s.read(250, 10), Err(error::DATA_RANGE));
    }

    #[test]
    fn a_hardware_error_sets_the_alert_and_drops_torque() {
        let mut s = SimServo::new(1, 1000);
        s.write(table::TORQUE_ENABLE, &[1]).unwrap();
        s.raise_hardware_error(0x20);
        assert_eq!(s.alert(), 0x80);
        assert!(!s.torque_on());
        assert_eq!(s.write(table::TORQUE_ENABLE, &[1]), Err(error::ACCESS));
    }
}
