//! Every bus fault ends in the safe hold: the watchdog trips in the cycle that detects it,
//! no goal is written after that, the session reports a failure, and the exit still runs.

use std::time::Duration;

use saen_dynamixel::Trip;
use saen_dynamixel::emulator::Faults;

use crate::bus::{Outcome, hardware, session};

/// The trip came from a read, and no goal was written in or after the cycle that tripped:
/// the start pose plus one write per completed cycle.
fn assert_safe_hold(o: &Outcome) {
    let failure = o.end.failure.as_deref().unwrap_or("");
    assert!(
        failure.contains("watchdog") && failure.contains("safe hold"),
        "{failure}"
    );
    assert_eq!(
        o.goal_writes, o.end.cycles,
        "writes {} cycles {}",
        o.goal_writes, o.end.cycles
    );
    assert!(
        o.end.plant_time < 2.0,
        "stopped late: {} s",
        o.end.plant_time
    );
}

#[test]
fn issue_11_a_servo_that_stops_answering_trips_the_watchdog() {
    let id = hardware().servos[3].id;
    let o = session(
        Faults {
            drop: vec![(id, Some(0.2))],
            ..Faults::default()
        },
        4.0,
    );
    assert_safe_hold(&o);
    assert!(
        matches!(&o.trip, Some(Trip::Silent { id: i, missed: 3, cycles: 20, .. }) if *i == id),
        "{:?}",
        o.trip
    );
}

#[test]
fn issue_11_a_crc_burst_trips_the_watchdog() {
    let o = session(
        Faults {
            crc_error_rate: 0.5,
            from: 0.2,
            seed: 7,
            ..Faults::default()
        },
        4.0,
    );
    assert_safe_hold(&o);
    assert!(
        matches!(o.trip, Some(Trip::CrcBurst { .. })),
        "{:?}",
        o.trip
    );
    assert!(o.stats.corrupted >= 3);
}

#[test]
fn issue_11_a_hardware_error_bit_trips_the_watchdog_with_its_status() {
    let id = hardware().servos[0].id;
    let o = session(
        Faults {
            alert: vec![(id, 0.2)],
            ..Faults::default()
        },
        4.0,
    );
    assert_safe_hold(&o);
    assert!(
        matches!(&o.trip, Some(Trip::HardwareError { id: i, status: 0x20, .. }) if *i == id),
        "{:?}",
        o.trip
    );
    let text = o.trip.unwrap().to_string();
    assert!(text.contains("overload"), "{text}");
}

#[test]
fn issue_11_late_answers_trip_the_watchdog() {
    let o = session(
        Faults {
            late: Duration::from_millis(120),
            from: 0.2,
            ..Faults::default()
        },
        4.0,
    );
    assert_safe_hold(&o);
    assert!(
        matches!(o.trip, Some(Trip::Silent { .. } | Trip::BusSilent { .. })),
        "{:?}",
        o.trip
    );
}

#[test]
fn issue_11_a_vanished_bus_trips_the_watchdog_and_the_exit_sends_nothing() {
    let o = session(
        Faults {
            vanish_after: Some(0.2),
            ..Faults::default()
        },
        4.0,
    );
    assert_safe_hold(&o);
    assert!(o.stats.vanished);
    assert!(matches!(o.trip, Some(Trip::BusLost { .. })), "{:?}", o.trip);
}
