//! `saen touch`: the taxel layout as text, JSON or a picture, and the
//! readouts of a frame (from a file or pressed through the simulated skin).

use std::fmt::Write as _;
use std::path::Path;

use miette::{IntoDiagnostic, Result, miette};
use saen_config::Source;
use saen_model::Robot;
use saen_touch::frame_file::{frame_from_json, frame_to_json};
use saen_touch::picture::{PictureOptions, layout_svg};
use saen_touch::{
    ContactLoad, Reading, SimulatedSensor, TouchConfig, TouchFrame, TouchReadouts, TouchSource,
};
use serde_json::json;

use crate::args::TouchArgs;
use crate::parse;

fn settings(args: &TouchArgs) -> Result<TouchConfig> {
    match &args.config {
        Some(path) => {
            let text = saen_config::read_text(path)
                .map_err(|e| miette!("{}: cannot read: {e}", path.display()))?;
            TouchConfig::from_toml(&Source::new(path.display().to_string(), text))
                .map_err(|e| miette!("{e}"))
        }
        None => Ok(default_settings()),
    }
}

/// The touch settings without `--config`: the defaults with a 2.5 mm spread.
pub(crate) fn default_settings() -> TouchConfig {
    let mut c = TouchConfig::default();
    c.sensor.spread = 0.0025;
    c
}

fn pressed_frame(robot: &Robot, args: &TouchArgs, config: &TouchConfig) -> Result<TouchFrame> {
    press_frame(robot, &args.press, config)
}

/// The frame the simulated skin (with `config`) makes of `press` (each `LOCATION=NEWTONS`).
pub(crate) fn press_frame(
    robot: &Robot,
    press: &[String],
    config: &TouchConfig,
) -> Result<TouchFrame> {
    let mut contacts = Vec::new();
    for p in press {
        let (name, force) = p
            .split_once('=')
            .ok_or_else(|| miette!("--press {p}: expected LOCATION=NEWTONS"))?;
        let n = parse::numbers(force, "--press force")?;
        let [n] = n[..] else {
            return Err(miette!("--press {p}: expected one force in N"));
        };
        let loc = robot
            .location(name.trim())
            .map_err(|e| miette!("--press: {e}"))?;
        contacts.push(ContactLoad::push(loc.link, loc.point, loc.normal, n));
    }
    let mut sensor =
        SimulatedSensor::new(&robot.hand.taxels, &config.sensor).map_err(|e| miette!("{e}"))?;
    let t0 = config.sensor.phase;
    sensor.set_contacts(t0, &contacts);
    // Scan 0, taken at t0, sees the contacts; it arrives after the delay.
    let until = t0 + config.sensor.delay + 1e-9;
    let frame = sensor
        .latest(until)
        .map(|s| s.frame.clone())
        .ok_or_else(|| miette!("the simulated sensor delivered no scan"))?;
    // Readouts treat a taxel above MAX_PRESSURE as broken: a press that
    // strong would read as 0 N, so it is refused (issue 15).
    let peak = frame.pressure.iter().fold(0.0f64, |m, p| m.max(p.abs()));
    if peak > saen_touch::MAX_PRESSURE {
        return Err(miette!(
            "--press: the press makes {peak:.3e} Pa on a taxel, above the sensor's limit of {:.0e} Pa (readouts would take that taxel for broken and read 0 N; docs/limits.md)",
            saen_touch::MAX_PRESSURE
        ));
    }
    Ok(frame)
}

/// A frame file (JSON, docs/touch.md) for `robot`'s taxels.
pub(crate) fn read_frame_file(robot: &Robot, path: &Path) -> Result<TouchFrame> {
    let text = saen_config::read_text(path)
        .map_err(|e| miette!("{}: cannot read: {e}", path.display()))?;
    let (frame, _) = frame_from_json(
        &text,
        &path.display().to_string(),
        Some(robot.hand.taxels.len()),
    )
    .map_err(|e| miette!("{e}"))?;
    Ok(frame)
}

fn frame_of(robot: &Robot, args: &TouchArgs, config: &TouchConfig) -> Result<Option<TouchFrame>> {
    if let Some(path) = &args.frame {
        return read_frame_file(robot, path).map(Some);
    }
    if args.press.is_empty() {
        return Ok(None);
    }
    pressed_frame(robot, args, config).map(Some)
}

fn write_picture(robot: &Robot, frame: Option<&TouchFrame>, out: &Path) -> Result<()> {
    let svg = layout_svg(
        robot,
        &PictureOptions {
            frame,
            ..PictureOptions::default()
        },
    )
    .map_err(|e| miette!("{e}"))?;
    let ext = out.extension().and_then(|e| e.to_str()).unwrap_or("");
    match ext {
        "svg" => std::fs::write(out, svg).into_diagnostic(),
        "png" => {
            use resvg::{tiny_skia, usvg};
            let mut opt = usvg::Options::default();
            opt.fontdb_mut().load_system_fonts();
            let tree = usvg::Tree::from_str(&svg, &opt).into_diagnostic()?;
            let size = tree.size().to_int_size();
            let mut pixmap = tiny_skia::Pixmap::new(size.width(), size.height())
                .ok_or_else(|| miette!("picture too large"))?;
            resvg::render(&tree, tiny_skia::Transform::default(), &mut pixmap.as_mut());
            pixmap.save_png(out).into_diagnostic()
        }
        _ => Err(miette!(
            "--out {}: use a .svg or .png file name",
            out.display()
        )),
    }
}

pub fn run(args: &TouchArgs) -> Result<()> {
    let robot = parse::robot(&args.robot)?;
    let config = settings(args)?;
    let frame = frame_of(&robot, args, &config)?;
    if let (Some(path), Some(f)) = (&args.write_frame, &frame) {
        std::fs::write(path, frame_to_json(f, Some(robot.name()))).into_diagnostic()?;
    }
    if let Some(out) = &args.out {
        write_picture(&robot, frame.as_ref(), out)?;
    }
    let readouts = match &frame {
        Some(f) => {
            let mut r =
                TouchReadouts::new(&robot.hand, config.readout).map_err(|e| miette!("{e}"))?;
            r.update(f).map_err(|e| miette!("{e}"))?;
            Some(r)
        }
        None => None,
    };
    if args.json {
        parse::print_json(&to_json(&robot, readouts.as_ref()))
    } else {
        out!("{}", to_text(&robot, readouts.as_ref()));
        Ok(())
    }
}

/// Per hand and part: `[{hand, part, taxels}]`.
pub fn coverage_json(robot: &Robot) -> serde_json::Value {
    let cov: Vec<_> = robot
        .hand
        .taxels
        .coverage()
        .iter()
        .map(|(h, part, n)| {
            let prefix = robot.hand.hands.get(*h).map_or("", |x| x.prefix.as_str());
            json!({ "hand": prefix, "part": part, "taxels": n })
        })
        .collect();
    json!(cov)
}

fn readouts_json(r: &TouchReadouts) -> serde_json::Value {
    let mut measured = serde_json::Map::new();
    let mut no_data = Vec::new();
    for (id, name) in r.locations() {
        match r.force(id) {
            Reading::Measured { force, taxels } => {
                measured.insert(
                    name.to_string(),
                    json!({ "force_n": force, "taxels": taxels }),
                );
            }
            Reading::NoData => no_data.push(name.to_string()),
        }
    }
    json!({ "locations": measured, "no_data": no_data, "not_working_taxels": r.not_working() })
}

fn to_json(robot: &Robot, readouts: Option<&TouchReadouts>) -> serde_json::Value {
    let layout = &robot.hand.taxels;
    let patches: Vec<_> = layout
        .patches()
        .iter()
        .map(|p| json!({ "name": p.name, "rows": p.rows, "cols": p.cols, "first": p.first, "taxels": p.len() }))
        .collect();
    let mut v = json!({
        "robot": robot.name(),
        "taxels": layout.len(),
        "coverage": coverage_json(robot),
        "patches": patches,
    });
    if let Some(r) = readouts {
        v["readouts"] = readouts_json(r);
    }
    v
}

fn to_text(robot: &Robot, readouts: Option<&TouchReadouts>) -> String {
    let layout = &robot.hand.taxels;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{}: {} taxels in {} patches",
        robot.name(),
        layout.len(),
        layout.patches().len()
    );
    super::model::coverage_lines(robot, &mut out);
    if let Some(r) = readouts {
        let _ = writeln!(out, "\nreadouts (force over each location's footprint, N):");
        let mut silent = 0;
        let mut no_data = 0;
        for (id, name) in r.locations() {
            match r.force(id) {
                Reading::Measured { force, taxels } if force > 0.0 => {
                    let _ = writeln!(out, "  {name:<28} {force:>8.3} N  ({taxels} taxels)");
                }
                Reading::Measured { .. } => silent += 1,
                Reading::NoData => no_data += 1,
            }
        }
        let _ = writeln!(
            out,
            "  {silent} more locations read 0 N; {no_data} have no working taxel (no data); {} taxels not working",
            r.not_working()
        );
    }
    out
}
