//! Where the thumb's pad can face the fingers: for each grip of the
//! reachability test, the best posture found at gaps from 0 to 60 mm.
//! `cargo run --release -p saen-model --example thumb_reach -- [robot] [starts]`
//! (a shipped name or a URDF path; default `right-hand`, 200 starts).
#![allow(clippy::unwrap_used, clippy::expect_used)]

use saen_model::{Facing, Robot};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let robot = Robot::load(&args.next().unwrap_or_else(|| "right-hand".into()))?;
    let starts: usize = args.next().map(|s| s.parse()).transpose()?.unwrap_or(200);
    let thumb = ["thumb_opp", "thumb_cmc", "thumb_mcp", "thumb_ip"];
    let grips: [(&str, &str, &[&str], &[f64]); 4] = [
        (
            "thumb.distal.front",
            "index.distal.front",
            &["index_abd", "index_mcp", "index_pip"],
            &[0.0, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06],
        ),
        (
            "thumb.distal.front",
            "middle.distal.front",
            &["middle_abd", "middle_mcp", "middle_pip"],
            &[0.0, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06],
        ),
        (
            "thumb.distal.front",
            "index.middle.radial",
            &["index_abd", "index_mcp", "index_pip"],
            &[0.0],
        ),
        (
            "thumb.distal.front",
            "ring.distal.front",
            &["ring_abd", "ring_mcp", "ring_pip"],
            &[0.0],
        ),
    ];
    let names: Vec<&str> = robot.model.dof_names().collect();
    let (mut ok, mut total, mut penalty) = (0, 0, 0.0);
    for (a, b, finger, gaps) in grips {
        let mut dofs: Vec<&str> = thumb.to_vec();
        dofs.extend_from_slice(finger);
        if names.contains(&"palm_joint") && b.starts_with("ring") {
            dofs.push("palm_joint");
        }
        let mut facing = Facing::new(&robot, a, b, &dofs)?;
        let q0 = vec![0.0; robot.model.dof()];
        for &gap in gaps {
            let best = facing.search(&q0, gap, starts, 7, |m| {
                m.within(gap, 10f64.to_radians(), 0.002, 0.001)
            })?;
            total += 1;
            match best {
                Some(p) => {
                    ok += 1;
                    println!(
                        "{a} ↔ {b} gap {:4.0} mm: ok   angle {:4.1}° offset {:4.2} mm margin {:.2}  q = {}",
                        gap * 1e3,
                        p.measure.angle.to_degrees(),
                        p.measure.offset * 1e3,
                        p.margin,
                        dofs.iter()
                            .map(|d| format!(
                                "{d} {:.2}",
                                p.q[names.iter().position(|n| n == d).unwrap()]
                            ))
                            .collect::<Vec<_>>()
                            .join(", ")
                    );
                }
                None => {
                    // The closest compromise, for the design loop.
                    let mut close = None::<saen_model::FacingPosture>;
                    let mut f2 = facing.clone();
                    let mut rng = 1u64;
                    for _ in 0..starts.min(100) {
                        let mut q = q0.clone();
                        for d in &dofs {
                            let i = names.iter().position(|n| n == d).unwrap();
                            let l = robot.model.dof_limits()[i];
                            rng = rng
                                .wrapping_mul(6364136223846793005)
                                .wrapping_add(1442695040888963407);
                            q[i] = l.lower
                                + (l.upper - l.lower) * ((rng >> 11) as f64 / (1u64 << 53) as f64);
                        }
                        let p = f2.solve(&q, gap, 200)?;
                        let score = p.measure.angle.to_degrees() / 10.0
                            + p.measure.offset / 0.002
                            + (p.measure.gap - gap).abs() / 0.001;
                        if close.as_ref().is_none_or(|c| {
                            score
                                < c.measure.angle.to_degrees() / 10.0
                                    + c.measure.offset / 0.002
                                    + (c.measure.gap - gap).abs() / 0.001
                        }) {
                            close = Some(p);
                        }
                    }
                    let c = close.unwrap();
                    penalty += (c.measure.angle.to_degrees() / 10.0
                        + c.measure.offset / 0.002
                        + (c.measure.gap - gap).abs() / 0.001)
                        .min(50.0);
                    println!(
                        "{a} ↔ {b} gap {:4.0} mm: FAIL best angle {:4.1}° offset {:4.2} mm gap {:5.1} mm",
                        gap * 1e3,
                        c.measure.angle.to_degrees(),
                        c.measure.offset * 1e3,
                        c.measure.gap * 1e3
                    );
                }
            }
        }
    }
    println!("score {ok}/{total} penalty {penalty:.1}");
    Ok(())
}
