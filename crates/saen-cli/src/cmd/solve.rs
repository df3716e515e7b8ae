//! `saen solve`: one control cycle of a request, as text or JSON.

use std::fmt::Write as _;

use miette::{IntoDiagnostic, Result, miette};
use saen_task::request::{Request, Solved, solve};

use crate::args::SolveArgs;
use crate::parse;

pub fn run(args: &SolveArgs) -> Result<()> {
    let robot = parse::robot(&args.robot)?;
    let path = args.request.display();
    let text = saen_config::read_text(&args.request)
        .into_diagnostic()
        .map_err(|e| miette!("{path}: cannot read: {e}"))?;
    let req: Request = serde_json::from_str(&text).map_err(|e| {
        let nan = ["NaN", "nan", "Infinity", "inf"]
            .iter()
            .any(|t| text.contains(t));
        let note = if e.is_syntax() && nan {
            " (JSON numbers cannot be NaN or Infinity)"
        } else {
            ""
        };
        miette!("{path}: {e}{note}")
    })?;
    let s = solve(&robot, &req).map_err(|e| miette!("{path}: {e}"))?;
    let names: Vec<&str> = robot.model.dof_names().collect();
    if args.json {
        parse::print_json(&s.to_json(&names))
    } else {
        out!("{}", to_text(&s, &names));
        Ok(())
    }
}

fn to_text(s: &Solved, names: &[&str]) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "E = {:.6e}   rank {} of {} active DOF ({:?})",
        s.error, s.rank, s.active, s.method
    );
    if let Some(p) = s.conflict {
        let _ = writeln!(out, "conflict: E passed the threshold; worst point {p}");
    }
    let _ = writeln!(out, "\njoint velocities [rad/s or m/s]:");
    for (n, v) in names.iter().zip(&s.qdot) {
        let mark = if s.saturated.iter().any(|x| x == n) {
            "  (limited)"
        } else {
            ""
        };
        let _ = writeln!(out, "  {n:<16} {v:>12.6}{mark}");
    }
    let _ = writeln!(
        out,
        "\npoints (share of E, unweighted residual vx vy vz wx wy wz):"
    );
    for (i, (at, e)) in s.points.iter().enumerate() {
        let r: Vec<String> = e.residual.iter().map(|v| format!("{v:>9.2e}")).collect();
        let _ = writeln!(
            out,
            "  {i:>2} {:<24} {:>6.1} %  {}",
            at.to_string(),
            100.0 * e.share,
            r.join(" ")
        );
    }
    for w in &s.warnings {
        let _ = writeln!(out, "warning: {w}");
    }
    out
}
