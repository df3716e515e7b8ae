//! Touch settings files: every problem at once, with positions.

use saen_config::Source;
use saen_touch::{TouchConfig, TouchError};

#[test]
fn a_settings_file_sets_every_field() {
    let text = r#"
[sensor]
period = 0.01
delay = 0.02
spread = 0.003
noise = 100.0
quantization = 50.0
saturation = 200000.0
dead = [1, 2]
stuck = [{ taxel = 3, pressure = 500.0 }]
dead_fraction = 0.01
flag_faults = false
seed = 7

[readout]
footprint_radius = 0.012
max_angle = 45
contact_threshold = 0.1
"#;
    let c = TouchConfig::from_toml(&Source::new("t.toml", text)).unwrap();
    assert_eq!(c.sensor.period, 0.01);
    assert_eq!(c.sensor.dead, vec![1, 2]);
    assert_eq!(c.sensor.stuck, vec![(3, 500.0)]);
    assert!(!c.sensor.flag_faults);
    assert_eq!(c.sensor.seed, 7);
    assert!((c.readout.max_angle - 45f64.to_radians()).abs() < 1e-12);
    assert_eq!(c.readout.contact_threshold, 0.1);
}

#[test]
fn problems_are_all_reported_with_positions() {
    let text =
        "[sensor]\nperiod = -1\nnoize = 3\ndead_fraction = 2\n\n[readout]\nmax_angle = 270\n";
    let Err(TouchError::Config { diagnostics }) =
        TouchConfig::from_toml(&Source::new("t.toml", text))
    else {
        panic!("expected diagnostics");
    };
    let shown = diagnostics.to_string();
    for expected in [
        "t.toml:2:10: error: `sensor.period` must be > 0",
        "t.toml:3:1: error: unknown key `noize`",
        "did you mean `noise`?",
        "`sensor.dead_fraction` must be in [0, 1]",
        "`readout.max_angle` must be at most 180",
    ] {
        assert!(
            shown.contains(expected),
            "missing {expected:?} in:\n{shown}"
        );
    }
}
