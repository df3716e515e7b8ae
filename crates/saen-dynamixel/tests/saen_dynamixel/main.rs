//! saen-dynamixel against its emulator over a real pseudo-terminal.

mod bus;
mod faults;
mod run;
