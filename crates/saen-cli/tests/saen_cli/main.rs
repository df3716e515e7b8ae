//! Integration tests of the `saen` binary (one test binary; modules per subcommand).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

mod bench;
mod check;
mod chopsticks;
mod common;
mod docs;
mod fuzz;
mod hardening;
mod hardware;
mod jacobian;
mod leap_hand;
mod live;
mod model;
mod plot;
mod run;
mod scaling;
mod scissors;
mod skin;
mod solve;
mod sweep;
mod touch;
