//! The X-series control table (Protocol 2.0): the addresses saen reads and writes, and the
//! raw units of position, velocity and current. Shared by the plant and the emulator.

/// Operating mode (EEPROM, 1 byte).
pub const OPERATING_MODE: u16 = 11;
/// Current limit (EEPROM, 2 bytes, current units).
pub const CURRENT_LIMIT: u16 = 38;
/// Torque enable (RAM, 1 byte).
pub const TORQUE_ENABLE: u16 = 64;
/// Hardware error status (RAM, 1 byte; bit 0 input voltage, 2 overheating, 3 encoder,
/// 4 electrical shock, 5 overload).
pub const HARDWARE_ERROR_STATUS: u16 = 70;
/// Position D gain (RAM, 2 bytes).
pub const POSITION_D_GAIN: u16 = 80;
/// Position I gain (RAM, 2 bytes).
pub const POSITION_I_GAIN: u16 = 82;
/// Position P gain (RAM, 2 bytes).
pub const POSITION_P_GAIN: u16 = 84;
/// Goal current (RAM, 2 bytes, signed).
pub const GOAL_CURRENT: u16 = 102;
/// Goal position (RAM, 4 bytes, signed).
pub const GOAL_POSITION: u16 = 116;
/// Present current (RAM, 2 bytes, signed). Present velocity (4, signed) and present
/// position (4, signed) follow it directly, so one read of [`PRESENT_LEN`] bytes gets all
/// three.
pub const PRESENT_CURRENT: u16 = 126;
/// Present velocity (RAM, 4 bytes, signed).
pub const PRESENT_VELOCITY: u16 = 128;
/// Present position (RAM, 4 bytes, signed).
pub const PRESENT_POSITION: u16 = 132;
/// Bytes from [`PRESENT_CURRENT`] to the end of present position.
pub const PRESENT_LEN: u16 = 10;
/// Size of the emulated table (the RAM area ends below this).
pub const TABLE_LEN: usize = 256;

/// Raw position units per servo turn.
pub const POSITION_PER_TURN: f64 = 4096.0;
/// Velocity unit: 0.229 rev/min, in rad/s.
pub const VELOCITY_UNIT: f64 = 0.229 * std::f64::consts::TAU / 60.0;

/// Raw position → servo angle (rad).
pub fn position_to_rad(raw: i32) -> f64 {
    f64::from(raw) * std::f64::consts::TAU / POSITION_PER_TURN
}

/// Servo angle (rad) → raw position (rounded, saturated to `i32`).
pub fn rad_to_position(rad: f64) -> i32 {
    // `as` saturates; the caller has checked finiteness.
    (rad * POSITION_PER_TURN / std::f64::consts::TAU).round() as i32
}

/// Operating modes saen supports (the values of [`OPERATING_MODE`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// Position control (3): one turn, the servo's PID.
    Position,
    /// Extended position control (4): multi-turn.
    ExtendedPosition,
    /// Current-based position control (5): position goal, current capped (the LEAP hand's).
    CurrentPosition,
}

impl Mode {
    /// Every mode with its hardware-file name.
    pub const NAMES: [(&'static str, Mode); 3] = [
        ("position", Mode::Position),
        ("extended-position", Mode::ExtendedPosition),
        ("current-position", Mode::CurrentPosition),
    ];

    /// The control-table value.
    pub fn value(self) -> u8 {
        match self {
            Mode::Position => 3,
            Mode::ExtendedPosition => 4,
            Mode::CurrentPosition => 5,
        }
    }

    /// The mode of a control-table value.
    pub fn from_value(v: u8) -> Option<Mode> {
        Self::NAMES.iter().map(|(_, m)| *m).find(|m| m.value() == v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn half_a_turn_is_2048() {
        assert_eq!(rad_to_position(std::f64::consts::PI), 2048);
        assert!((position_to_rad(2048) - std::f64::consts::PI).abs() < 1e-12);
        assert_eq!(rad_to_position(f64::MAX), i32::MAX);
    }

    #[test]
    fn present_fields_are_contiguous() {
        assert_eq!(PRESENT_VELOCITY, PRESENT_CURRENT + 2);
        assert_eq!(PRESENT_POSITION, PRESENT_VELOCITY + 4);
        assert_eq!(PRESENT_POSITION + 4 - PRESENT_CURRENT, PRESENT_LEN);
    }

    #[test]
    fn modes_round_trip() {
        for (_, m) in Mode::NAMES {
            assert_eq!(Mode::from_value(m.value()), Some(m));
        }
        assert_eq!(Mode::from_value(0), None);
    }
}
