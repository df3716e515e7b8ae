//! The shared helpers of the tests, from the `test-support` feature.

pub use saen_control::test_support::*;
