//! `saen model`: the tree, DOFs, couplings, limits and locations of a robot.

use std::fmt::Write as _;

use miette::Result;
use saen_model::{Joint, JointKind, Limits, LinkId, Model, Robot, RobotOrigin};
use serde_json::json;

use crate::args::ModelArgs;
use crate::parse;

pub fn run(args: &ModelArgs) -> Result<()> {
    let robot = parse::robot(&args.robot)?;
    if args.json {
        parse::print_json(&to_json(&robot))
    } else {
        out!("{}", to_text(&robot));
        Ok(())
    }
}

fn finite_or_null(v: f64) -> serde_json::Value {
    if v.is_finite() {
        json!(v)
    } else {
        serde_json::Value::Null
    }
}

fn limits_json(l: &Limits) -> serde_json::Value {
    json!({
        "lower": finite_or_null(l.lower),
        "upper": finite_or_null(l.upper),
        "velocity": finite_or_null(l.velocity),
        "effort": finite_or_null(l.effort),
    })
}

fn origin_text(robot: &Robot) -> String {
    match &robot.origin {
        RobotOrigin::Shipped(name) => format!("shipped ({name})"),
        RobotOrigin::Files { urdf, hand } => match hand {
            Some(h) => format!("{} + {}", urdf.display(), h.display()),
            None => format!("{} (no hand description)", urdf.display()),
        },
    }
}

/// JSON: `dof`, `dof_names`, `coupled`, `locations`, `taxels` and more.
pub fn to_json(robot: &Robot) -> serde_json::Value {
    let m = &robot.model;
    let coupled: Vec<_> = m
        .coupled_joints()
        .filter_map(|j| {
            j.coupling.map(|c| {
                json!({"joint": j.name, "leader": m.joint(c.leader).name, "ratio": c.ratio, "offset": c.offset})
            })
        })
        .collect();
    let joints: Vec<_> = m
        .joints()
        .iter()
        .map(|j| {
            json!({
                "name": j.name,
                "kind": j.kind.as_str(),
                "parent": m.link(j.parent).name,
                "child": m.link(j.child).name,
                "dof": j.dof(),
                "limits": limits_json(&j.limits),
            })
        })
        .collect();
    let dof_limits: Vec<_> = m
        .dof_names()
        .zip(m.dof_limits())
        .map(|(n, l)| {
            let mut v = limits_json(l);
            v["joint"] = json!(n);
            v
        })
        .collect();
    json!({
        "name": m.name(),
        "source": origin_text(robot),
        "dof": m.dof(),
        "dof_names": m.dof_names().collect::<Vec<_>>(),
        "dof_limits": dof_limits,
        "coupled": coupled,
        "links": m.links().iter().map(|l| l.name.as_str()).collect::<Vec<_>>(),
        "joints": joints,
        "mass_kg": m.total_mass(),
        "locations": robot.hand.locations().iter().map(|l| l.name.as_str()).collect::<Vec<_>>(),
        "taxels": robot.hand.taxels.len(),
        "taxel_coverage": super::touch::coverage_json(robot),
    })
}

fn range(l: &Limits, unit: &str) -> String {
    if l.is_bounded() {
        format!("[{:.3}, {:.3}] {unit}", l.lower, l.upper)
    } else {
        "unbounded".to_string()
    }
}

fn joint_line(m: &Model, j: &Joint) -> String {
    let unit = if j.kind == JointKind::Prismatic {
        "m"
    } else {
        "rad"
    };
    let role = match (j.dof(), j.coupling) {
        (Some(d), _) => format!("dof {d:>2}"),
        (None, Some(c)) => format!("= {} * {} {:+}", c.ratio, m.joint(c.leader).name, c.offset),
        (None, None) => String::new(),
    };
    let lim = if j.kind == JointKind::Fixed {
        String::new()
    } else {
        let v = if j.limits.velocity.is_finite() {
            format!(", {} {unit}/s", j.limits.velocity)
        } else {
            String::new()
        };
        format!("  {}{v}", range(&j.limits, unit))
    };
    format!("{} ({}) {role}{lim}", j.name, j.kind.as_str())
}

fn tree(m: &Model, link: LinkId, depth: usize, out: &mut String) {
    for &j in &m.link(link).child_joints {
        let joint = m.joint(j);
        let pad = "  ".repeat(depth);
        let _ = writeln!(
            out,
            "{pad}└ {} → {}",
            joint_line(m, joint),
            m.link(joint.child).name
        );
        tree(m, joint.child, depth + 1, out);
    }
}

/// The human-readable report.
pub fn to_text(robot: &Robot) -> String {
    let m = &robot.model;
    let mut out = String::new();
    let n_coupled = m.coupled_joints().count();
    let _ = writeln!(
        out,
        "{}: {} DOF, {} joints ({} coupled), {} links, {:.2} kg",
        m.name(),
        m.dof(),
        m.joints().len(),
        n_coupled,
        m.links().len(),
        m.total_mass()
    );
    let _ = writeln!(out, "source: {}", origin_text(robot));
    let _ = writeln!(
        out,
        "\ntree (base frame = link `{}`):",
        m.link(m.root()).name
    );
    let _ = writeln!(out, "{}", m.link(m.root()).name);
    tree(m, m.root(), 0, &mut out);
    let _ = writeln!(out, "\nDOFs ({}):", m.dof());
    for (i, (name, l)) in m.dof_names().zip(m.dof_limits()).enumerate() {
        let _ = writeln!(out, "  {i:>2} {name:<16} {}", range(l, "rad/m"));
    }
    if n_coupled > 0 {
        let _ = writeln!(out, "\ncoupled joints ({n_coupled}):");
        for j in m.coupled_joints() {
            if let Some(c) = j.coupling {
                let _ = writeln!(
                    out,
                    "  {} = {} * {} {:+}",
                    j.name,
                    c.ratio,
                    m.joint(c.leader).name,
                    c.offset
                );
            }
        }
    }
    let locs = robot.hand.locations();
    let _ = writeln!(out, "\nlocations ({}):", locs.len());
    for chunk in locs.chunks(4) {
        let names: Vec<String> = chunk.iter().map(|l| format!("{:<24}", l.name)).collect();
        let _ = writeln!(out, "  {}", names.join(" ").trim_end());
    }
    let taxels = &robot.hand.taxels;
    let _ = writeln!(out, "\ntaxels: {}", taxels.len());
    coverage_lines(robot, &mut out);
    out
}

/// One line per covered finger or palm: `  <hand.part>  <taxels>`.
pub fn coverage_lines(robot: &Robot, out: &mut String) {
    for (h, part, n) in robot.hand.taxels.coverage() {
        let prefix = robot.hand.hands.get(h).map_or("", |x| x.prefix.as_str());
        let label = saen_model::hand::naming::qualified(prefix, part);
        let _ = writeln!(out, "  {label:<14} {n:>5}");
    }
}
