//! How the scissors task's cutting posture was found (tasks/scissors.toml,
//! `setup`): left-hand-arm on its side (`arm_t`), forefinger and middle
//! finger at the given MCP/PIP flexion, and the thumb's four joints solved
//! (damped least squares, numerical Jacobian of the residual) so that its
//! distal segment is parallel to the forefinger's and `d_up` above its axis.
//! Prints the posture, the ring centres for the operator's `fit`, and the
//! setup State's points (their forward kinematics).
//! `cargo run --release -p saen-model --example scissors_grip -- -1.5708 0.07 1.2 0.0`
//! (arm_t, d_up in m, MCP, PIP).
#![allow(clippy::unwrap_used, clippy::expect_used, missing_docs)]
use nalgebra::{DMatrix, DVector, Vector3};
use saen_model::{Kinematics, Robot};
use std::sync::Arc;

fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().unwrap())
        .collect();
    let robot = Robot::load("left-hand-arm").unwrap();
    let m = Arc::clone(&robot.model);
    let names: Vec<String> = m.dof_names().map(str::to_string).collect();
    let idx = |n: &str| names.iter().position(|x| x == n).unwrap();
    let mut q = vec![0.0; m.dof()];
    let arm_t = args
        .first()
        .copied()
        .unwrap_or(-std::f64::consts::FRAC_PI_2);
    let d_up = args.get(1).copied().unwrap_or(0.06);
    let mcp = args.get(2).copied().unwrap_or(1.2);
    let pip = args.get(3).copied().unwrap_or(0.3);
    q[idx("arm_u")] = 0.5;
    q[idx("arm_b")] = -0.5;
    q[idx("arm_t")] = arm_t;
    for f in ["index", "middle"] {
        q[idx(&format!("{f}_mcp"))] = mcp;
        q[idx(&format!("{f}_pip"))] = pip;
    }
    for f in ["ring", "little"] {
        q[idx(&format!("{f}_mcp"))] = 1.4;
        q[idx(&format!("{f}_pip"))] = 1.2;
    }
    let mut kin = Kinematics::new(Arc::clone(&m));
    kin.update(&q).unwrap();
    let loc = |n: &str| robot.location(n).unwrap().clone();
    let (tpad, iside, iu, mside) = (
        loc(&format!(
            "thumb.{}.front",
            std::env::var("THUMB_SEG").unwrap_or("distal".into())
        )),
        loc(&format!(
            "index.{}.radial",
            std::env::var("INDEX_SEG").unwrap_or("middle".into())
        )),
        loc("index.middle.ulnar"),
        loc("middle.middle.radial"),
    );
    let palm = robot.location("palm.radial").unwrap();
    println!(
        "palm.radial normal (world): {:.3?}",
        kin.vector_in_base(palm.link, palm.normal.as_ref())
    );
    let seg = |k: &Kinematics, l: &saen_model::Location| {
        k.vector_in_base(
            l.link,
            robot.hand.segment_of(l.link).unwrap().2.along.as_ref(),
        )
    };
    let vars: Vec<usize> = ["thumb_opp", "thumb_cmc", "thumb_mcp", "thumb_ip"]
        .iter()
        .map(|n| idx(n))
        .collect();
    let lim = m.dof_limits().to_vec();
    let resid = |k: &mut Kinematics, q: &[f64]| -> DVector<f64> {
        k.update(q).unwrap();
        let xt = seg(k, &tpad);
        let xi = seg(k, &iside);
        // thumb ring centre (axis) vs index axis point
        let ct = k.point_position(&tpad.body_point())
            - k.vector_in_base(tpad.link, tpad.normal.as_ref())
                * robot.hand.segment_of(tpad.link).unwrap().2.radius;
        let ci = k.point_position(&iside.body_point())
            - k.vector_in_base(iside.link, iside.normal.as_ref()) * 0.015;
        let up = k.vector_in_base(iside.link, iside.normal.as_ref());
        let d = ct - ci;
        let dp = d - xi * xi.dot(&d);
        let r2 = dp - up * d_up;
        let mut r = DVector::zeros(6);
        r.fixed_rows_mut::<3>(0).copy_from(&((xt - xi) * 0.3));
        r.fixed_rows_mut::<3>(3).copy_from(&(r2 / 0.02));
        r
    };
    let mut best = (f64::INFINITY, q.clone());
    let mut seed = 1u64;
    for _ in 0..300 {
        let mut qq = q.clone();
        for &i in &vars {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            qq[i] = lim[i].lower
                + (lim[i].upper - lim[i].lower) * ((seed >> 11) as f64 / (1u64 << 53) as f64);
        }
        for _ in 0..150 {
            let r = resid(&mut kin, &qq);
            let mut j = DMatrix::zeros(6, vars.len());
            for (c, &i) in vars.iter().enumerate() {
                let mut q2 = qq.clone();
                q2[i] += 1e-6;
                let r2 = resid(&mut kin, &q2);
                j.set_column(c, &((r2 - &r) / 1e-6));
            }
            let dq = j.transpose()
                * (&j * j.transpose() + DMatrix::identity(6, 6) * 1e-4)
                    .lu()
                    .solve(&(-&r))
                    .unwrap();
            for (c, &i) in vars.iter().enumerate() {
                qq[i] = (qq[i] + dq[c].clamp(-0.1, 0.1)).clamp(lim[i].lower, lim[i].upper);
            }
        }
        let n = resid(&mut kin, &qq).norm();
        if n < best.0 {
            best = (n, qq);
        }
    }
    let q = best.1;
    kin.update(&q).unwrap();
    println!("residual {:.4}", best.0);
    for n in ["thumb_opp", "thumb_cmc", "thumb_mcp", "thumb_ip"] {
        print!("{n} = {:.3}, ", q[idx(n)]);
    }
    println!();
    let ang = seg(&kin, &tpad).angle(&seg(&kin, &iside)).to_degrees();
    println!(
        "axis angle thumb-index {ang:.1}°, index-middle {:.1}°",
        seg(&kin, &iside).angle(&seg(&kin, &mside)).to_degrees()
    );
    for l in [&tpad, &iside, &iu, &mside] {
        println!(
            "{:24} p {:.4?} n {:.3?} along {:.3?}",
            l.name,
            kin.point_position(&l.body_point()).coords.as_slice(),
            kin.vector_in_base(l.link, l.normal.as_ref()).as_slice(),
            seg(&kin, l).as_slice()
        );
    }
    for n in [
        "wrist",
        "palm.center",
        "thumb.tip",
        "thumb.distal.front",
        "index.tip",
        "index.middle.radial",
        "middle.tip",
        "middle.middle.radial",
        "ring.tip",
        "little.tip",
    ] {
        let l = loc(n);
        let p = kin.point_position(&l.body_point());
        println!(
            "  {{ at = \"{n}\", position = [{:.4}, {:.4}, {:.4}], duration = 1.5 }},",
            p.x, p.y, p.z
        );
    }
    {
        let a = tpad.clone();
        let b = loc("index.proximal.ulnar");
        let ca = kin.point_position(&a.body_point())
            - kin.vector_in_base(a.link, a.normal.as_ref())
                * robot.hand.segment_of(a.link).unwrap().2.radius;
        let cb = kin.point_position(&b.body_point())
            + kin.vector_in_base(b.link, b.normal.as_ref()) * 0.005;
        let z = seg(&kin, &a);
        let d = cb - ca;
        let dp = d - z * z.dot(&d);
        println!(
            "ring a {:.4?} ring b {:.4?} chord {:.4} along-axis {:.4} chord dir {:.3?}",
            ca.coords.as_slice(),
            cb.coords.as_slice(),
            dp.norm(),
            z.dot(&d),
            (dp / dp.norm()).as_slice()
        );
    }
    {
        let w = loc("wrist");
        let r = kin.point_pose(&w.body_point()).rotation;
        let (ro, pi, ya) = r.euler_angles();
        println!("wrist rpy = [{ro:.4}, {pi:.4}, {ya:.4}]");
    }
    print!("initial = {{ ");
    for (i, n) in names.iter().enumerate() {
        if q[i] != 0.0 {
            print!("{n} = {:.4}, ", q[i]);
        }
    }
    println!("}}");
    let _ = Vector3::<f64>::x();
}
