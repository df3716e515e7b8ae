//! `saen jacobian`: pose and Jacobian of one point.

use std::fmt::Write as _;
use std::sync::Arc;

use miette::{Result, miette};
use nalgebra::Point3;
use saen_model::{BodyPoint, Kinematics};
use serde_json::json;

use crate::args::JacobianArgs;
use crate::parse;

pub fn run(args: &JacobianArgs) -> Result<()> {
    let robot = parse::robot(&args.robot)?;
    let m = &robot.model;
    let q = match &args.q {
        Some(text) => parse::numbers(text, "--q")?,
        None => vec![0.0; m.dof()],
    };
    if q.len() != m.dof() {
        return Err(miette!(
            "--q has {} values but {} has {} DOF ({})",
            q.len(),
            m.name(),
            m.dof(),
            m.dof_names().collect::<Vec<_>>().join(",")
        ));
    }
    let point = match (&args.at, &args.link, &args.point) {
        (Some(at), _, _) => robot.location(at).map_err(|e| miette!("{e}"))?.body_point(),
        (None, Some(link), Some(p)) => {
            let id = m.link_id(link).ok_or_else(|| {
                let hint =
                    saen_config::did_you_mean(link, m.links().iter().map(|l| l.name.as_str()))
                        .map(|s| format!(" (did you mean `{s}`?)"))
                        .unwrap_or_default();
                miette!("unknown link `{link}`{hint}")
            })?;
            let xyz = parse::numbers(p, "--point")?;
            let [x, y, z] = xyz[..] else {
                return Err(miette!("--point needs 3 numbers x,y,z, got {}", xyz.len()));
            };
            BodyPoint::new(id, Point3::new(x, y, z))
        }
        _ => {
            return Err(miette!(
                "give --at <location> or --link <link> --point x,y,z"
            ));
        }
    };
    let mut kin = Kinematics::new(Arc::clone(m));
    kin.update(&q).map_err(|e| miette!("{e}"))?;
    let pose = kin.point_pose(&point);
    let jac = kin.point_jacobian(&point).map_err(|e| miette!("{e}"))?;
    let rot = pose.rotation.matrix();
    let rows: Vec<Vec<f64>> = (0..6)
        .map(|r| jac.row(r).iter().copied().collect())
        .collect();
    let rotation: Vec<Vec<f64>> = (0..3)
        .map(|r| rot.row(r).iter().copied().collect())
        .collect();
    let t = pose.translation.vector;
    if args.json {
        return parse::print_json(&json!({
            "frame": m.link(m.root()).name,
            "dof_names": m.dof_names().collect::<Vec<_>>(),
            "position": [t.x, t.y, t.z],
            "rotation": rotation,
            "jacobian": rows,
        }));
    }
    let mut out = String::new();
    let _ = writeln!(out, "frame: {} (base)", m.link(m.root()).name);
    let _ = writeln!(out, "position [m]: {:.6} {:.6} {:.6}", t.x, t.y, t.z);
    let _ = writeln!(out, "rotation:");
    for r in &rotation {
        let _ = writeln!(out, "  {:>9.6} {:>9.6} {:>9.6}", r[0], r[1], r[2]);
    }
    let _ = writeln!(
        out,
        "jacobian (rows vx vy vz wx wy wz; columns in DOF order):"
    );
    for (name, c) in m.dof_names().zip(0..) {
        let col: Vec<String> = (0..6).map(|r| format!("{:>9.5}", rows[r][c])).collect();
        let _ = writeln!(out, "  {name:<16} {}", col.join(" "));
    }
    out!("{out}");
    Ok(())
}
