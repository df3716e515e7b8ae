//! Can the right hand hold the lower chopstick of `chopsticks-contact` the
//! seed's way (issue 10, Deliver 4)? Solved with saen's own Jacobians.
//!
//! `cargo run --release -p saen-model --example lower_stick_grip`
//!
//! The stick (10 mm square) lies on the line of the scenario's lower stick
//! (`REAR` → `TIP`, palm frame; the tip must meet the upper stick's, whose
//! rear end sits at the forefinger's knuckle, so with equal 0.44 m sticks no
//! part of it lies behind x = 0.232 m). Gravity is −y in the palm frame (the
//! hand lies on its side), and the stick's centre of mass, 0.22 m from its
//! rear end, lies beyond every fingertip, so a contact grip needs a support
//! from below near the front and one pressing from above farther back.
//!
//! 1. The ring finger under the stick: `ring.distal.radial` at `RING_AT`
//!    along the stick, its normal +y, 0.5 mm clear (damped least squares on
//!    point and normal residuals), with the clearance of the stick from every
//!    finger segment in that posture.
//! 2. The thumb above it: 200 000 random thumb postures within the limits;
//!    of those whose `thumb.distal.front` lies in the palmar band in front of
//!    the knuckles, the farthest along x, with its pad normal. The thumb
//!    presses from above only if its pad normal points −y there.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use nalgebra::{DMatrix, DVector, Point3, Vector3};
use saen_model::{BodyPoint, Kinematics, Location, Robot};

/// Rear end and tip of the stick's centre line, palm frame (m).
const REAR: [f64; 3] = [0.232, -0.005, -0.035];
const TIP: [f64; 3] = [0.672, 0.005, -0.017];
/// Half the stick's thickness (m).
const HALF: f64 = 0.005;
/// Where the ring finger supports it, from the rear end along the stick (m).
const RING_AT: f64 = 0.12;
/// The ring finger's location that supports it.
const RING_PAD: &str = "ring.distal.radial";
/// Normal residuals weigh as much as this many metres per unit.
const NORMAL_SCALE: f64 = 0.02;

/// Moves `dofs` of `q` so that location `loc` is at `target` with its
/// outward normal along `normal` (damped least squares, clamped to the
/// limits); returns the final residual norm.
fn solve(
    robot: &Robot,
    q: &mut [f64],
    dofs: &[usize],
    loc: &Location,
    target: Point3<f64>,
    normal: Vector3<f64>,
) -> f64 {
    let mut kin = Kinematics::new(robot.model.clone());
    let limits = robot.model.dof_limits().to_vec();
    let bp = loc.body_point();
    let mut err = f64::INFINITY;
    for _ in 0..400 {
        kin.update(q).unwrap();
        let p = kin.point_position(&bp);
        let n = kin.vector_in_base(bp.link, loc.normal.as_ref());
        let jac = kin.point_jacobian(&bp).unwrap();
        let mut r = DVector::zeros(6);
        r.fixed_rows_mut::<3>(0).copy_from(&(p - target));
        r.fixed_rows_mut::<3>(3)
            .copy_from(&((n - normal) * NORMAL_SCALE));
        let mut j = DMatrix::zeros(6, dofs.len());
        let cn = n.cross_matrix();
        for (c, &i) in dofs.iter().enumerate() {
            j.fixed_view_mut::<3, 1>(0, c)
                .copy_from(&jac.fixed_view::<3, 1>(0, i));
            let w = jac.fixed_view::<3, 1>(3, i).into_owned();
            j.fixed_view_mut::<3, 1>(3, c)
                .copy_from(&(-cn * w * NORMAL_SCALE));
        }
        err = r.norm();
        let jjt = &j * j.transpose() + DMatrix::identity(6, 6) * 1e-6;
        let Some(y) = jjt.lu().solve(&(-&r)) else {
            break;
        };
        let dq = j.transpose() * y;
        for (c, &i) in dofs.iter().enumerate() {
            let l = limits[i];
            q[i] = (q[i] + dq[c].clamp(-0.05, 0.05)).clamp(l.lower, l.upper);
        }
    }
    err
}

/// Closest distance between segments [a0, a1] and [b0, b1] (sampled).
fn segment_distance(a0: Point3<f64>, a1: Point3<f64>, b0: Point3<f64>, b1: Point3<f64>) -> f64 {
    let d = b1 - b0;
    (0..=200)
        .map(|i| {
            let pa = a0 + (a1 - a0) * (f64::from(i) / 200.0);
            let s = ((pa - b0).dot(&d) / d.norm_squared()).clamp(0.0, 1.0);
            (pa - (b0 + d * s)).norm()
        })
        .fold(f64::INFINITY, f64::min)
}

fn ring_under_the_stick(robot: &Robot, idx: &dyn Fn(&str) -> usize) {
    let (rear, tip) = (Point3::from(REAR), Point3::from(TIP));
    let along = (tip - rear).normalize();
    let mut q = vec![0.0; robot.model.dof()];
    for (n, v) in [
        ("index_abd", -0.02),
        ("middle_abd", -0.03),
        ("little_abd", 0.03),
    ] {
        q[idx(n)] = v;
    }
    q[idx("ring_mcp")] = 0.3;
    q[idx("ring_pip")] = 0.3;
    let ring: Vec<usize> = ["ring_abd", "ring_mcp", "ring_pip"].map(idx).to_vec();
    let target = rear + along * RING_AT - Vector3::y() * (HALF + 5e-4);
    let loc = robot.location(RING_PAD).unwrap();
    let err = solve(robot, &mut q, &ring, loc, target, Vector3::y());
    println!(
        "{RING_PAD} under the stick {RING_AT} m from its rear end: residual {err:.1e}, \
         ring_abd {:.3}, ring_mcp {:.3}, ring_pip {:.3}",
        q[ring[0]], q[ring[1]], q[ring[2]]
    );
    let mut kin = Kinematics::new(robot.model.clone());
    kin.update(&q).unwrap();
    let bp = loc.body_point();
    let n = kin.vector_in_base(bp.link, loc.normal.as_ref());
    println!(
        "  pad {:.1} mm from its target, normal {:.1}° from +y",
        (kin.point_position(&bp) - target).norm() * 1e3,
        n.angle(&Vector3::y()).to_degrees()
    );
    println!("  clearance of the stick (its corners) from each segment:");
    for f in &robot.hand.hands[0].fingers {
        for s in &f.segments {
            let a = kin.point_position(&BodyPoint::origin(s.link));
            let b = kin.point_position(&BodyPoint::new(
                s.link,
                Point3::from(s.along.as_ref() * s.length),
            ));
            let d = segment_distance(rear, tip, a, b) - s.radius - HALF * 2f64.sqrt();
            println!("    {}.{}: {:6.1} mm", f.name, s.name, d * 1e3);
        }
    }
}

fn thumb_reach(robot: &Robot, idx: &dyn Fn(&str) -> usize) {
    let limits = robot.model.dof_limits().to_vec();
    let thumb = ["thumb_opp", "thumb_cmc", "thumb_mcp", "thumb_ip"].map(idx);
    let loc = robot.location("thumb.distal.front").unwrap();
    let bp = loc.body_point();
    let mut kin = Kinematics::new(robot.model.clone());
    let mut state = 7u64;
    let mut best: Option<(Point3<f64>, Vector3<f64>, Vec<f64>)> = None;
    for _ in 0..200_000 {
        let mut q = vec![0.0; robot.model.dof()];
        for &i in &thumb {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            let u = (state >> 11) as f64 / (1u64 << 53) as f64;
            q[i] = limits[i].lower + (limits[i].upper - limits[i].lower) * u;
        }
        kin.update(&q).unwrap();
        let p = kin.point_position(&bp);
        // The palmar band the stick runs in, in front of the knuckles.
        if p.x > 0.19 && (-0.07..-0.02).contains(&p.z) && best.as_ref().is_none_or(|b| p.x > b.0.x)
        {
            let n = kin.vector_in_base(bp.link, loc.normal.as_ref());
            best = Some((p, n, thumb.iter().map(|&i| q[i]).collect()));
        }
    }
    match best {
        Some((p, n, q)) => println!(
            "thumb.distal.front reaches at most x = {:.3} m in the palmar band (stick from x = {}): \
             pad at {:.3?}, normal {:.2?}, thumb q {:.2?}",
            p.x,
            REAR[0],
            p.coords.as_slice(),
            n.as_slice(),
            q
        ),
        None => {
            println!("thumb.distal.front never enters the palmar band in front of the knuckles")
        }
    }
}

fn main() {
    let robot = Robot::load("right-hand").unwrap();
    let names: Vec<String> = robot.model.dof_names().map(str::to_string).collect();
    let idx = |n: &str| names.iter().position(|x| x == n).unwrap();
    ring_under_the_stick(&robot, &idx);
    thumb_reach(&robot, &idx);
}
