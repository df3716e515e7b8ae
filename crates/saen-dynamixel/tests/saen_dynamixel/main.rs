//! saen-dynamixel against its emulator over a real pseudo-terminal.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

mod bus;
mod faults;
mod run;
mod serial_skin;
