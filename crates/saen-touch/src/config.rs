//! Touch settings from TOML, read through `saen_config` (every
//! problem at once, `file:line:col`, unknown keys with "did you mean").
//!
//! ```toml
//! [sensor]               # all optional; defaults: an ideal sensor, 20 ms scans
//! period = 0.02          # s
//! phase = 0.0            # s, time of scan 0
//! delay = 0.02           # s, scan to delivery
//! spread = 0.0025        # m, σ of the skin's Gaussian spread (0 = off)
//! noise = 100.0          # Pa, standard deviation (0 = off)
//! quantization = 48.8    # Pa (0 = off)
//! saturation = 200000.0  # Pa (0 = off)
//! dead = [12, 40]        # taxel indices
//! stuck = [{ taxel = 7, pressure = 5000.0 }]
//! dead_fraction = 0.01   # of the other taxels, drawn from `seed`
//! stuck_fraction = 0.0
//! stuck_pressure = 10000.0
//! flag_faults = true     # frames mark dead/stuck taxels faulty
//! seed = 1
//!
//! [readout]
//! footprint_radius = 0.01  # m
//! max_angle = 60           # degrees
//! contact_threshold = 0.05 # N
//! ```
//!
//! Other files embed the same two tables (e.g. a scenario's `[touch]`) and
//! read them with [`TouchConfig::from_table`].

use saen_config::{Collector, Source, TableReader, parse_document};

use crate::{ReadoutConfig, SensorConfig, TouchError};

/// Sensor and readout settings.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TouchConfig {
    /// How the (simulated) sensor scans and what it does to the pressure.
    pub sensor: SensorConfig,
    /// How readouts are computed.
    pub readout: ReadoutConfig,
}

fn number(t: &TableReader<'_>, key: &'static str, slot: &mut f64, min: f64) {
    if let Some(v) = t.get(key).and_then(|v| v.f64()) {
        if v < min {
            if let Some(val) = t.get(key) {
                val.error(format!("`{}` must be ≥ {min}, found {v}", val.path()));
            }
        } else {
            *slot = v;
        }
    }
}

fn read_sensor(t: &TableReader<'_>) -> SensorConfig {
    let mut c = SensorConfig::default();
    if let Some(v) = t.get("period").and_then(|v| v.positive()) {
        c.period = v;
    }
    if let Some(v) = t.get("phase").and_then(|v| v.f64()) {
        c.phase = v;
    }
    number(t, "delay", &mut c.delay, 0.0);
    number(t, "spread", &mut c.spread, 0.0);
    number(t, "noise", &mut c.noise, 0.0);
    number(t, "quantization", &mut c.quantization, 0.0);
    number(t, "saturation", &mut c.saturation, 0.0);
    number(t, "stuck_pressure", &mut c.stuck_pressure, 0.0);
    for (key, slot) in [
        ("dead_fraction", &mut c.dead_fraction),
        ("stuck_fraction", &mut c.stuck_fraction),
    ] {
        if let Some(v) = t.get(key)
            && let Some(x) = v.f64()
        {
            if (0.0..=1.0).contains(&x) {
                *slot = x;
            } else {
                v.error(format!("`{}` must be in [0, 1], found {x}", v.path()));
            }
        }
    }
    if let Some(list) = t.get("dead").and_then(|v| v.array()) {
        c.dead = list.iter().filter_map(|v| v.usize()).collect();
    }
    for s in t.tables("stuck") {
        let taxel = s.require("taxel").and_then(|v| v.usize());
        let pressure = s.require("pressure").and_then(|v| v.non_negative());
        if let (Some(i), Some(p)) = (taxel, pressure) {
            c.stuck.push((i, p));
        }
    }
    if let Some(v) = t.get("flag_faults").and_then(|v| v.bool()) {
        c.flag_faults = v;
    }
    if let Some(v) = t.get("seed").and_then(|v| v.usize()) {
        c.seed = v as u64;
    }
    c
}

fn read_readout(t: &TableReader<'_>) -> ReadoutConfig {
    let mut c = ReadoutConfig::default();
    if let Some(v) = t.get("footprint_radius").and_then(|v| v.positive()) {
        c.footprint_radius = v;
    }
    if let Some(v) = t.get("max_angle")
        && let Some(deg) = v.positive()
    {
        if deg <= 180.0 {
            c.max_angle = deg.to_radians();
        } else {
            v.error(format!("`{}` must be at most 180 (degrees)", v.path()));
        }
    }
    if let Some(v) = t.get("contact_threshold").and_then(|v| v.non_negative()) {
        c.contact_threshold = v;
    }
    c
}

impl TouchConfig {
    /// Reads `sensor` and `readout` sub-tables of `t` (both optional).
    pub fn from_table(t: &TableReader<'_>) -> TouchConfig {
        let sensor = t
            .get("sensor")
            .and_then(|v| v.table())
            .map(|s| read_sensor(&s))
            .unwrap_or_default();
        let readout = t
            .get("readout")
            .and_then(|v| v.table())
            .map(|r| read_readout(&r))
            .unwrap_or_default();
        TouchConfig { sensor, readout }
    }

    /// Reads a touch settings file (`[sensor]`, `[readout]`).
    pub fn from_toml(source: &Source) -> Result<TouchConfig, TouchError> {
        let diags = Collector::new();
        let doc = parse_document(source, &diags);
        let config = {
            let root = TableReader::root(&doc, &diags);
            Self::from_table(&root)
        };
        if diags.has_errors() {
            return Err(TouchError::Config {
                diagnostics: Box::new(diags.finish(source)),
            });
        }
        Ok(config)
    }
}
