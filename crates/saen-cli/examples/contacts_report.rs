//! Why does a force event not fire? Reads a run record's `/saen/contacts`
//! and `/saen/touch` and prints, every `--every` seconds, the State, the
//! watched forces and the contacts per link (total force, sensed/all), and,
//! at each time in `--at`, every contact point in its link's frame with the
//! nearest named location and its distance: a contact farther than the
//! readout's footprint radius (10 mm by default, docs/touch.md) from every
//! location is felt by the skin but read by no location.
//!
//! ```text
//! saen run tasks/scissors.toml --until 20 --record /tmp/s.mcap
//! cargo run --release -p saen-cli --example contacts_report -- /tmp/s.mcap --every 0.5 --at 5.25,9.0
//! ```
//!
//! The robot is loaded as the record names it (`saen_record::RobotSource`).

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::process::ExitCode;
use std::sync::Arc;

use nalgebra::{Point3, Vector3};
use saen_model::{Kinematics, Robot};
use saen_record::{Record, RobotSource};

struct Args {
    path: String,
    every: f64,
    at: Vec<f64>,
}

fn args() -> Result<Args, String> {
    let mut it = std::env::args().skip(1);
    let mut a = Args {
        path: String::new(),
        every: 0.25,
        at: Vec::new(),
    };
    while let Some(s) = it.next() {
        let mut value = |k: &str| it.next().ok_or(format!("{k} needs a value"));
        match s.as_str() {
            "--every" => {
                a.every = value("--every")?
                    .parse()
                    .map_err(|e| format!("--every: {e}"))?
            }
            "--at" => {
                a.at = value("--at")?
                    .split(',')
                    .map(|t| t.parse().map_err(|e| format!("--at `{t}`: {e}")))
                    .collect::<Result<_, _>>()?;
            }
            _ if a.path.is_empty() => a.path = s,
            _ => return Err(format!("unexpected argument `{s}`")),
        }
    }
    if a.path.is_empty() || !a.every.is_finite() || a.every <= 0.0 {
        return Err("usage: contacts_report <run.mcap> [--every S] [--at T1,T2,…]".into());
    }
    Ok(a)
}

/// One line per `every` seconds: State, watched forces, contacts per link.
fn timeline(rec: &Record, every: f64) {
    let mut next = f64::NEG_INFINITY;
    let mut ti = 0;
    for c in &rec.contacts {
        if c.t < next {
            continue;
        }
        next = c.t + every - 1e-9;
        while ti + 1 < rec.touch.len() && rec.touch[ti + 1].t <= c.t {
            ti += 1;
        }
        let state = rec
            .control
            .iter()
            .find(|s| s.t >= c.t)
            .map_or("", |s| s.state.as_str());
        let mut line = format!("{:7.3} {state:10}", c.t);
        if let Some(t) = rec.touch.get(ti) {
            for (k, v) in &t.forces {
                match v {
                    Some(v) => write!(line, " {k}={v:.2}").ok(),
                    None => write!(line, " {k}=–").ok(),
                };
            }
        }
        let mut per: BTreeMap<(&str, &str), (f64, usize, usize)> = BTreeMap::new();
        for p in &c.contacts {
            let e = per.entry((p.link.as_str(), p.other.as_str())).or_default();
            e.0 += p.force;
            e.1 += 1;
            e.2 += usize::from(p.sensed);
        }
        for ((link, other), (f, n, s)) in per {
            write!(line, " | {link}~{other} {f:.1} N {s}/{n} sensed").ok();
        }
        println!("{line}");
    }
}

/// Every contact at time `t` in its link's frame, with the nearest location.
fn detail(rec: &Record, robot: &Robot, kin: &mut Kinematics, t: f64) -> Result<(), String> {
    let model = Arc::clone(&robot.model);
    let j = rec
        .joints
        .iter()
        .find(|j| j.t >= t)
        .ok_or(format!("no joint sample at {t} s"))?;
    let q: Vec<f64> = model
        .dof_names()
        .map(|n| {
            j.names
                .iter()
                .position(|x| x == n)
                .map(|i| j.position[i])
                .ok_or(format!("no DOF `{n}` in the record"))
        })
        .collect::<Result<_, _>>()?;
    kin.update(&q).map_err(|e| e.to_string())?;
    let c = rec
        .contacts
        .iter()
        .find(|c| c.t >= t)
        .ok_or(format!("no contacts sample at {t} s"))?;
    println!(
        "contacts at {:.3} s (link frame; nearest named location):",
        c.t
    );
    for p in &c.contacts {
        let Some(link) = model.link_id(&p.link) else {
            continue;
        };
        let local = kin
            .link_pose(link)
            .inverse_transform_point(&Point3::from(Vector3::from(p.point)));
        let nearest = robot
            .hand
            .locations()
            .iter()
            .filter(|l| l.link == link)
            .map(|l| ((l.point - local).norm(), l.name.as_str()))
            .min_by(|a, b| a.0.total_cmp(&b.0));
        let (d, name) = nearest.unwrap_or((f64::NAN, "none"));
        println!(
            "  {:16} {:6.2} N from {:20} sensed {:5} at ({:7.4}, {:7.4}, {:7.4}) m: {name} {:.1} mm",
            p.link,
            p.force,
            p.other,
            p.sensed,
            local.x,
            local.y,
            local.z,
            d * 1e3
        );
    }
    Ok(())
}

fn run() -> Result<(), String> {
    let a = args()?;
    let rec = Record::read(&a.path).map_err(|e| e.to_string())?;
    timeline(&rec, a.every);
    if a.at.is_empty() {
        return Ok(());
    }
    let robot = match &rec.header.robot_source {
        RobotSource::Shipped { name } => Robot::load(name),
        RobotSource::Files { urdf, .. } => Robot::load(urdf),
    }
    .map_err(|e| e.to_string())?;
    let mut kin = Kinematics::new(Arc::clone(&robot.model));
    for t in a.at {
        detail(&rec, &robot, &mut kin, t)?;
    }
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("contacts_report: {e}");
            ExitCode::FAILURE
        }
    }
}
