//! # saen-dynamixel: a servo hand on a Dynamixel Protocol 2.0 bus
//!
//! The seed's hands are servo hands: every joint is a position servo that closes its own
//! loop, and saen sends it the joint velocity integrated into a position (§3). The hand most
//! groups can buy or build today with that structure is the LEAP hand — 16 Dynamixel XC330
//! servos on one bus. This crate drives such a hand as a saen [`Plant`](saen_task::plant::Plant):
//!
//! - [`HardwareConfig`]: the hardware file (TOML, checked like task files: every problem at
//!   once as `file:line:col`, unknown keys with a "did you mean") mapping each DOF of a robot
//!   model to a servo — bus ID, direction, zero offset, gear ratio, operating mode, gains,
//!   current limit — plus port, baud, watchdog thresholds, exit behaviour and an optional
//!   touch skin;
//! - [`DynamixelPlant`]: per cycle one sync read (present current, velocity, position of every
//!   servo in one 10-byte read) and one sync write of goal positions, torque switched on only
//!   after the present pose has been made the goal (no jump), a hold then torque off at exit;
//! - the [`watchdog`]: a lost bus, a silent servo, a CRC burst, a hardware-error bit or too
//!   many overruns in a row stop the run with a safe hold (no goal is written again; the
//!   servos keep their last goal) in the cycle that detects it, with a clear reason;
//! - the [`emulator`]: servos simulated behind a pseudo-terminal with real framing, CRC and
//!   byte stuffing, and fault injection, so all of the above is tested without a hand.
//!
//! The host side of the protocol is the `dynamixel2` crate (BSD-2, one dependency: `serial2`;
//! caller-supplied buffers and a raw instruction/status API, so a cycle allocates nothing).
//! `rustypot` was the alternative: Apache-2.0 and used on Reachy, but it pulls `clap`,
//! `env_logger`, `serialport`, `signal-hook`, `num_enum` and `paste` into a library, builds
//! a `cdylib` and a binary, and its sync reads return fresh `Vec`s. docs/hardware.md has the
//! comparison and the file reference.
//!
//! ## What it is not
//!
//! No kinematics and no control (the task runner does those), no skin driver (a `[skin]` in
//! the hardware file makes the plant read taxel frames from UDP through
//! [`saen_touch::UdpSkin`]; the emulator can send them). The plant paces itself with
//! `sleep` to the task's period and counts overruns; SCHED_FIFO and locked memory are
//! [`RealtimeOptions`] the caller applies to the thread that runs the cycle.

#![warn(missing_docs)]

pub mod config;
pub mod emulator;
mod error;
mod plant;
pub mod realtime;
mod serial_skin;
mod skin;
mod stuffing;
pub mod table;
pub mod watchdog;

pub use config::{HardwareConfig, ServoConfig};
pub use error::HardwareError;
pub use plant::{CycleTiming, DynamixelPlant};
pub use realtime::{RealtimeError, RealtimeOptions};
pub use serial_skin::{BAUD_RATES, MAX_READS, SerialSkin};
pub use skin::Skin;
pub use watchdog::Trip;
