//! The hardware file: which servo drives which DOF, how, on which bus, and how the watchdog
//! judges the bus. TOML, read through `saen_config` so that every problem is reported
//! at once as `file:line:col`, unknown keys with a "did you mean" (reference:
//! docs/hardware.md).

use std::net::SocketAddr;
use std::ops::Range;
use std::path::{Path, PathBuf};
use std::time::Duration;

use saen_config::{Collector, Source, TableReader, Value, did_you_mean, parse_document};
use saen_model::Robot;

use crate::HardwareError;
use crate::table::{Mode, VELOCITY_UNIT, position_to_rad, rad_to_position};

/// The serial bus.
#[derive(Debug, Clone, PartialEq)]
pub struct BusConfig {
    /// Serial device (e.g. `/dev/ttyUSB0`, or an emulator's link); `--port` overrides it.
    pub port: Option<PathBuf>,
    /// Baud rate (the LEAP hand's bus runs at 4 000 000).
    pub baud: u32,
}

/// When the watchdog stops the run with a safe hold.
#[derive(Debug, Clone, PartialEq)]
pub struct WatchdogConfig {
    /// How long one sync read may take for all servos to answer.
    pub reply_timeout: Duration,
    /// A servo that misses this many replies within the window trips the watchdog.
    pub missed_replies: u32,
    /// This many CRC (or malformed-packet) errors within the window trip it.
    pub crc_errors: u32,
    /// The window (cycles, 1–64).
    pub window: u32,
    /// This many overrun cycles in a row (the cycle took longer than the period) trip it.
    pub overruns: u32,
}

/// What happens when the run ends.
#[derive(Debug, Clone, PartialEq)]
pub struct ExitConfig {
    /// Hold the last measured pose this long before letting go.
    pub hold: Duration,
    /// Switch torque off after the hold (else the servos keep holding).
    pub torque_off: bool,
}

/// A touch skin sending taxel frames over UDP or a serial line (docs/hardware.md, "Touch
/// from a skin").
#[derive(Debug, Clone, PartialEq)]
pub struct SkinConfig {
    /// Where the frames come in.
    pub link: SkinLink,
    /// The skin's scan period (s); a frame older than two periods reads as no data.
    pub scan_period_s: f64,
}

/// How a skin's frames reach saen.
#[derive(Debug, Clone, PartialEq)]
pub enum SkinLink {
    /// UDP datagrams to this address (saen listens, e.g. `0.0.0.0:7400`).
    Udp(SocketAddr),
    /// A byte stream on a serial device (e.g. `/dev/ttyACM0`, or an emulator's link).
    Serial {
        /// The device.
        path: PathBuf,
        /// Its speed (bit/s, one of [`crate::BAUD_RATES`]).
        baud: u32,
    },
}

/// One servo and the DOF it drives. The servo angle is
/// `θ = zero_offset + direction · gear_ratio · q` (rad), with `θ = π` at raw position 2048.
#[derive(Debug, Clone, PartialEq)]
pub struct ServoConfig {
    /// DOF index in the robot model.
    pub dof: usize,
    /// DOF (actuated joint) name.
    pub dof_name: String,
    /// Bus ID (0–252).
    pub id: u8,
    /// +1 or −1: whether the servo turns with the joint's positive direction.
    pub direction: f64,
    /// Servo angle at joint position 0 (rad).
    pub zero_offset: f64,
    /// Servo radians per joint unit (rad, or m for a prismatic DOF).
    pub gear_ratio: f64,
    /// Operating mode.
    pub mode: Mode,
    /// Position P gain (control-table units).
    pub p_gain: u16,
    /// Position I gain.
    pub i_gain: u16,
    /// Position D gain.
    pub d_gain: u16,
    /// Current limit (control-table units, 1 mA on the XC330).
    pub current_limit: u16,
}

impl ServoConfig {
    /// Raw goal position for joint position `q`.
    pub fn goal_for(&self, q: f64) -> i32 {
        rad_to_position(self.zero_offset + self.direction * self.gear_ratio * q)
    }

    /// Joint position of a raw present position.
    pub fn joint_position(&self, raw: i32) -> f64 {
        (position_to_rad(raw) - self.zero_offset) * self.direction / self.gear_ratio
    }

    /// Joint velocity of a raw present velocity.
    pub fn joint_velocity(&self, raw: i32) -> f64 {
        f64::from(raw) * VELOCITY_UNIT * self.direction / self.gear_ratio
    }
}

/// A checked hardware file.
#[derive(Debug, Clone)]
pub struct HardwareConfig {
    /// The file it came from.
    pub path: PathBuf,
    /// The robot the file is for (its model orders the DOFs).
    pub robot: Robot,
    /// The bus.
    pub bus: BusConfig,
    /// Watchdog thresholds.
    pub watchdog: WatchdogConfig,
    /// Exit behaviour.
    pub exit: ExitConfig,
    /// One servo per DOF, in DOF order.
    pub servos: Vec<ServoConfig>,
    /// The touch skin, if the hand has one.
    pub skin: Option<SkinConfig>,
}

/// Servo settings that `[defaults]` provides and each `[[servo]]` may override.
#[derive(Debug, Clone)]
struct ServoDefaults {
    direction: f64,
    zero_offset: f64,
    gear_ratio: f64,
    mode: Mode,
    p_gain: u16,
    i_gain: u16,
    d_gain: u16,
    current_limit: u16,
}

impl Default for ServoDefaults {
    fn default() -> Self {
        Self {
            direction: 1.0,
            zero_offset: std::f64::consts::PI,
            gear_ratio: 1.0,
            mode: Mode::CurrentPosition,
            p_gain: 600,
            i_gain: 0,
            d_gain: 200,
            current_limit: 350,
        }
    }
}

fn int_in(v: &Value<'_>, range: Range<u64>) -> Option<u64> {
    let x = v.usize()? as u64;
    if range.contains(&x) {
        Some(x)
    } else {
        v.error(format!(
            "`{}` must be in {}..={}, found {x}",
            v.path(),
            range.start,
            range.end - 1
        ));
        None
    }
}

fn u16_key(t: &TableReader<'_>, key: &'static str, slot: &mut u16) {
    if let Some(x) = t.get(key).and_then(|v| int_in(&v, 0..32768)) {
        *slot = x as u16;
    }
}

fn read_servo_fields(t: &TableReader<'_>, d: &mut ServoDefaults) {
    if let Some(v) = t.get("direction")
        && let Some(x) = v.f64()
    {
        if x == 1.0 || x == -1.0 {
            d.direction = x;
        } else {
            v.error(format!("`{}` must be 1 or -1, found {x}", v.path()));
        }
    }
    if let Some(x) = t.f64("zero_offset") {
        d.zero_offset = x;
    }
    if let Some(v) = t.get("gear_ratio")
        && let Some(x) = v.f64()
    {
        if x.abs() > 1e-9 {
            d.gear_ratio = x;
        } else {
            v.error(format!("`{}` must not be 0", v.path()));
        }
    }
    if let Some(v) = t.get("mode")
        && let Some(name) = v.str()
    {
        match Mode::NAMES.iter().find(|(n, _)| *n == name) {
            Some((_, m)) => d.mode = *m,
            None => {
                let names = Mode::NAMES.iter().map(|(n, _)| *n);
                let help = did_you_mean(name, names)
                    .map(|s| format!("did you mean `{s}`?"))
                    .unwrap_or_else(|| {
                        "modes: position, extended-position, current-position".into()
                    });
                v.error_with_help(format!("unknown operating mode `{name}`"), help);
            }
        }
    }
    u16_key(t, "p_gain", &mut d.p_gain);
    u16_key(t, "i_gain", &mut d.i_gain);
    u16_key(t, "d_gain", &mut d.d_gain);
    u16_key(t, "current_limit", &mut d.current_limit);
}

fn read_bus(root: &TableReader<'_>) -> BusConfig {
    let mut bus = BusConfig {
        port: None,
        baud: 4_000_000,
    };
    if let Some(t) = root.get("bus").and_then(|v| v.table()) {
        bus.port = t.str("port").map(PathBuf::from);
        if let Some(x) = t.get("baud").and_then(|v| int_in(&v, 9600..10_500_001)) {
            bus.baud = x as u32;
        }
    }
    bus
}

fn count(t: &TableReader<'_>, key: &'static str, slot: &mut u32) {
    if let Some(x) = t.get(key).and_then(|v| int_in(&v, 1..1_000_001)) {
        *slot = x as u32;
    }
}

fn seconds(t: &TableReader<'_>, key: &'static str, max: f64, slot: &mut Duration) {
    if let Some(v) = t.get(key)
        && let Some(x) = v.f64()
    {
        if (0.0..=max).contains(&x) {
            *slot = Duration::from_secs_f64(x);
        } else {
            v.error(format!("`{}` must be in 0..={max} s, found {x}", v.path()));
        }
    }
}

fn read_watchdog(root: &TableReader<'_>) -> WatchdogConfig {
    let mut w = WatchdogConfig {
        reply_timeout: Duration::from_millis(4),
        missed_replies: 2,
        crc_errors: 3,
        window: 20,
        overruns: 50,
    };
    if let Some(t) = root.get("watchdog").and_then(|v| v.table()) {
        seconds(&t, "reply_timeout_s", 1.0, &mut w.reply_timeout);
        count(&t, "missed_replies", &mut w.missed_replies);
        count(&t, "crc_errors", &mut w.crc_errors);
        if let Some(x) = t.get("window").and_then(|v| int_in(&v, 1..65)) {
            w.window = x as u32;
        }
        count(&t, "overruns", &mut w.overruns);
    }
    w
}

fn read_exit(root: &TableReader<'_>) -> ExitConfig {
    let mut e = ExitConfig {
        hold: Duration::from_millis(500),
        torque_off: true,
    };
    if let Some(t) = root.get("exit").and_then(|v| v.table()) {
        seconds(&t, "hold_s", 10.0, &mut e.hold);
        if let Some(b) = t.get("torque_off").and_then(|v| v.bool()) {
            e.torque_off = b;
        }
    }
    e
}

fn read_udp(v: &Value<'_>) -> Option<SkinLink> {
    let text = v.str()?;
    match text.parse::<SocketAddr>() {
        Ok(a) => Some(SkinLink::Udp(a)),
        Err(_) => {
            v.error_with_help(
                format!("`{}` = \"{text}\" is not an address", v.path()),
                "give IP:PORT, e.g. \"0.0.0.0:7400\"",
            );
            None
        }
    }
}

fn read_serial(t: &TableReader<'_>, v: &Value<'_>) -> Option<SkinLink> {
    let path = v.str().map(PathBuf::from);
    let mut baud = Some(1_000_000);
    if let Some(b) = t.get("baud") {
        baud = b.usize().and_then(|x| {
            let ok = u32::try_from(x)
                .ok()
                .filter(|x| crate::BAUD_RATES.contains(x));
            if ok.is_none() {
                b.error_with_help(
                    format!("`{}` = {x} is not a serial speed saen can set", b.path()),
                    format!("one of {:?}", crate::BAUD_RATES),
                );
            }
            ok
        });
    }
    Some(SkinLink::Serial {
        path: path?,
        baud: baud?,
    })
}

fn read_skin(root: &TableReader<'_>, robot: Option<&Robot>) -> Option<SkinConfig> {
    let t = root.get("skin").and_then(|v| v.table())?;
    let link = match (t.get("udp"), t.get("serial")) {
        (Some(u), None) => {
            if let Some(b) = t.get("baud") {
                b.error("`skin.baud` goes with `serial`, not with `udp`".to_string());
            }
            read_udp(&u)
        }
        (None, Some(s)) => read_serial(&t, &s),
        (Some(u), Some(_)) => {
            u.error("`[skin]`: give either `udp` or `serial`, not both".to_string());
            None
        }
        (None, None) => {
            t.diags().error(
                "`[skin]` needs `udp = \"IP:PORT\"` or `serial = \"/dev/…\"`".to_string(),
                Some(t.span()),
            );
            None
        }
    };
    let mut period = Duration::from_millis(20);
    seconds(&t, "scan_period_s", 1.0, &mut period);
    if period < Duration::from_micros(100) {
        t.diags().error(
            "`skin.scan_period_s` must be at least 0.0001 s".to_string(),
            Some(t.span()),
        );
    }
    if let Some(r) = robot
        && r.hand.taxels.is_empty()
    {
        t.diags().error(
            format!(
                "`[skin]`: robot `{}` has no taxel layout (its hand description lists no taxels)",
                r.name()
            ),
            Some(t.span()),
        );
    }
    Some(SkinConfig {
        link: link?,
        scan_period_s: period.as_secs_f64(),
    })
}

/// Reads every `[[servo]]`, checks DOF names and IDs, and reports DOFs with no servo.
fn read_servos(
    root: &TableReader<'_>,
    robot: Option<&Robot>,
    defaults: &ServoDefaults,
) -> Vec<ServoConfig> {
    let dof_names: Vec<String> = robot
        .map(|r| r.model.dof_names().map(str::to_string).collect())
        .unwrap_or_default();
    let mut by_dof: Vec<Option<ServoConfig>> = vec![None; dof_names.len()];
    let mut ids: Vec<(u8, String)> = Vec::new();
    for t in root.tables("servo") {
        let mut d = defaults.clone();
        read_servo_fields(&t, &mut d);
        let dof_value = t.require("dof");
        let dof_text = dof_value.as_ref().and_then(|v| v.str());
        let id = t.require("id").and_then(|v| {
            let id = int_in(&v, 0..253)? as u8;
            if let Some((_, other)) = ids.iter().find(|(i, _)| *i == id) {
                v.error(format!("servo id {id} is already used by DOF `{other}`"));
                return None;
            }
            ids.push((id, dof_text.unwrap_or("?").to_string()));
            Some(id)
        });
        let dof = dof_value.zip(dof_text).and_then(|(v, name)| {
            let ix = dof_names.iter().position(|n| n == name);
            match ix {
                None if robot.is_some() => {
                    let help = did_you_mean(name, dof_names.iter().map(String::as_str))
                        .map(|s| format!("did you mean `{s}`?"))
                        .unwrap_or_else(|| "see `saen model <robot>` for the DOFs".into());
                    v.error_with_help(format!("the robot has no DOF `{name}`"), help);
                    None
                }
                None => None,
                Some(i) if by_dof[i].is_some() => {
                    v.error(format!("DOF `{name}` already has a servo"));
                    None
                }
                Some(i) => Some((i, name.to_string())),
            }
        });
        if let (Some(id), Some((dof, dof_name))) = (id, dof) {
            by_dof[dof] = Some(ServoConfig {
                dof,
                dof_name,
                id,
                direction: d.direction,
                zero_offset: d.zero_offset,
                gear_ratio: d.gear_ratio,
                mode: d.mode,
                p_gain: d.p_gain,
                i_gain: d.i_gain,
                d_gain: d.d_gain,
                current_limit: d.current_limit,
            });
        }
    }
    let missing: Vec<&str> = by_dof
        .iter()
        .zip(&dof_names)
        .filter(|(s, _)| s.is_none())
        .map(|(_, n)| n.as_str())
        .collect();
    if !missing.is_empty() && !root.diags().has_errors() {
        root.diags().error(
            format!("no `[[servo]]` for DOF {}", missing.join(", ")),
            Some(root.span().start..root.span().start),
        );
    }
    by_dof.into_iter().flatten().collect()
}

fn read_root(root: &TableReader<'_>) -> Option<HardwareConfigParts> {
    let robot = root.require("robot").and_then(|v| {
        let name = v.str()?;
        match Robot::load(name) {
            Ok(r) => Some(r),
            Err(e) => {
                v.error(format!("robot `{name}`: {e}"));
                None
            }
        }
    });
    let mut defaults = ServoDefaults::default();
    if let Some(t) = root.get("defaults").and_then(|v| v.table()) {
        read_servo_fields(&t, &mut defaults);
    }
    let servos = read_servos(root, robot.as_ref(), &defaults);
    let skin = read_skin(root, robot.as_ref());
    Some(HardwareConfigParts {
        robot: robot?,
        bus: read_bus(root),
        watchdog: read_watchdog(root),
        exit: read_exit(root),
        servos,
        skin,
    })
}

struct HardwareConfigParts {
    robot: Robot,
    bus: BusConfig,
    watchdog: WatchdogConfig,
    exit: ExitConfig,
    servos: Vec<ServoConfig>,
    skin: Option<SkinConfig>,
}

impl HardwareConfig {
    /// Reads and checks a hardware file.
    pub fn load(path: &Path) -> Result<Self, HardwareError> {
        let text = saen_config::read_text(path).map_err(|source| HardwareError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Self::from_source(&Source::new(path.display().to_string(), text), path)
    }

    /// Reads and checks hardware-file text (`path` is remembered, not read).
    pub fn from_source(source: &Source, path: &Path) -> Result<Self, HardwareError> {
        let diags = Collector::new();
        let doc = parse_document(source, &diags);
        let parts = {
            let root = TableReader::root(&doc, &diags);
            read_root(&root)
        };
        match parts {
            Some(p) if !diags.has_errors() => Ok(Self {
                path: path.to_path_buf(),
                robot: p.robot,
                bus: p.bus,
                watchdog: p.watchdog,
                exit: p.exit,
                servos: p.servos,
                skin: p.skin,
            }),
            _ => Err(HardwareError::File {
                diagnostics: Box::new(diags.finish(source)),
            }),
        }
    }

    /// The servo of a bus ID.
    pub fn servo_by_id(&self, id: u8) -> Option<&ServoConfig> {
        self.servos.iter().find(|s| s.id == id)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<HardwareConfig, String> {
        HardwareConfig::from_source(&Source::new("hw.toml", text), Path::new("hw.toml"))
            .map_err(|e| e.to_string())
    }

    fn right_hand_servos() -> String {
        let robot = Robot::load("right-hand").unwrap();
        let mut s = String::new();
        for (i, n) in robot.model.dof_names().enumerate() {
            s.push_str(&format!("[[servo]]\ndof = \"{n}\"\nid = {i}\n"));
        }
        s
    }

    #[test]
    fn a_complete_file_maps_every_dof_in_dof_order() {
        let text = format!(
            "robot = \"right-hand\"\n[bus]\nport = \"/dev/ttyUSB0\"\nbaud = 1000000\n\
             [defaults]\nmode = \"position\"\np_gain = 500\n{}",
            right_hand_servos()
        );
        let hw = parse(&text).unwrap();
        assert_eq!(hw.servos.len(), 17);
        assert!(hw.servos.iter().enumerate().all(|(i, s)| s.dof == i));
        assert_eq!(hw.bus.baud, 1_000_000);
        assert!(
            hw.servos
                .iter()
                .all(|s| s.mode == Mode::Position && s.p_gain == 500)
        );
    }

    #[test]
    fn issue_11_a_skin_is_on_udp_or_on_a_serial_port() {
        let servos = right_hand_servos();
        let hw = parse(&format!(
            "robot = \"right-hand\"\n[skin]\nserial = \"/dev/ttyACM0\"\nbaud = 921600\n{servos}"
        ))
        .unwrap();
        let skin = hw.skin.unwrap();
        assert_eq!(
            skin.link,
            SkinLink::Serial {
                path: PathBuf::from("/dev/ttyACM0"),
                baud: 921_600
            }
        );
        assert_eq!(skin.scan_period_s, 0.02);
        let hw = parse(&format!(
            "robot = \"right-hand\"\n[skin]\nudp = \"0.0.0.0:7400\"\n{servos}"
        ))
        .unwrap();
        assert!(matches!(hw.skin.unwrap().link, SkinLink::Udp(_)));
        for (skin, message) in [
            ("udp = \"0.0.0.0:7400\"\nserial = \"/dev/x\"", "not both"),
            ("scan_period_s = 0.02", "needs `udp"),
            ("serial = \"/dev/x\"\nbaud = 12345", "not a serial speed"),
            (
                "udp = \"0.0.0.0:7400\"\nbaud = 115200",
                "goes with `serial`",
            ),
            ("serail = \"/dev/x\"", "did you mean `serial`?"),
        ] {
            let e =
                parse(&format!("robot = \"right-hand\"\n[skin]\n{skin}\n{servos}")).unwrap_err();
            assert!(e.contains(message), "{skin}: {e}");
            assert!(e.contains("hw.toml:"), "{e}");
        }
    }

    #[test]
    fn every_problem_is_reported_at_once_with_positions() {
        let text = "robot = \"right-hand\"\nbuss = 1\n[defaults]\nmode = \"curent-position\"\n\
                    [[servo]]\ndof = \"index_mpc\"\nid = 3\ndirection = 2\n\
                    [[servo]]\ndof = \"index_mcp\"\nid = 3\n";
        let e = parse(text).unwrap_err();
        assert!(
            e.contains("hw.toml:2:1") && e.contains("did you mean `bus`"),
            "{e}"
        );
        assert!(e.contains("did you mean `current-position`"), "{e}");
        assert!(e.contains("did you mean `index_mcp`"), "{e}");
        assert!(e.contains("must be 1 or -1"), "{e}");
        assert!(e.contains("servo id 3 is already used"), "{e}");
    }

    #[test]
    fn a_missing_dof_is_named() {
        let text = "robot = \"right-hand\"\n[[servo]]\ndof = \"index_mcp\"\nid = 3\n";
        let e = parse(text).unwrap_err();
        assert!(
            e.contains("no `[[servo]]` for DOF") && e.contains("thumb_opp"),
            "{e}"
        );
    }

    #[test]
    fn joint_and_raw_positions_round_trip() {
        let s = ServoConfig {
            dof: 0,
            dof_name: "j".into(),
            id: 1,
            direction: -1.0,
            zero_offset: std::f64::consts::PI,
            gear_ratio: 2.0,
            mode: Mode::CurrentPosition,
            p_gain: 1,
            i_gain: 0,
            d_gain: 0,
            current_limit: 1,
        };
        assert_eq!(s.goal_for(0.0), 2048);
        let q = 0.3;
        assert!((s.joint_position(s.goal_for(q)) - q).abs() < 2e-3);
    }
}
