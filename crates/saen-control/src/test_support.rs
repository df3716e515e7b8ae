//! Test helpers (feature `test-support`, for the tests of this crate and of readers that
//! build controllers, such as saen-task's `saen solve` requests): an independent SVD
//! pseudo-inverse (faer's SVD; nalgebra 0.35's SVD returns wrong vectors on some
//! rank-deficient inputs, upstream issue dimforge/nalgebra#1172), random problems from a
//! seed, and the dense weighted system they should satisfy. Never used by the solve.
//! Helpers panic on failure: they are for tests only.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::sync::Arc;

use nalgebra::{DMatrix, DVector, Point3};
use saen_model::{BodyPoint, Kinematics, LinkId, Robot};

use crate::{ControlConfig, ControlPoint, Controller, Reference, Site};

/// `A⁺ b` by faer's SVD, keeping singular values above `tol · σ_max`.
/// Returns the solution and the rank.
pub fn svd_solve(a: &DMatrix<f64>, b: &DVector<f64>, tol: f64) -> (DVector<f64>, usize) {
    let (m, n) = a.shape();
    let mut x = DVector::zeros(n);
    if m == 0 || n == 0 {
        return (x, 0);
    }
    let fa = faer::Mat::<f64>::from_fn(m, n, |i, j| a[(i, j)]);
    let svd = fa.thin_svd().expect("svd converges");
    let (u, s, v) = (svd.U(), svd.S().column_vector(), svd.V());
    let smax = (0..s.nrows()).map(|k| s[k]).fold(0.0, f64::max);
    let mut rank = 0;
    for k in 0..s.nrows() {
        if s[k] > tol * smax && s[k] > 0.0 {
            rank += 1;
            let coef: f64 = (0..m).map(|i| u[(i, k)] * b[i]).sum::<f64>() / s[k];
            for j in 0..n {
                x[j] += v[(j, k)] * coef;
            }
        }
    }
    (x, rank)
}

/// κ of the kept part: `σ_max / σ_r` over singular values above `tol·σ_max`.
pub fn condition(a: &DMatrix<f64>, tol: f64) -> f64 {
    let (m, n) = a.shape();
    if m == 0 || n == 0 {
        return 1.0;
    }
    let fa = faer::Mat::<f64>::from_fn(m, n, |i, j| a[(i, j)]);
    let s = fa.singular_values().expect("svd converges");
    let smax = s.iter().copied().fold(0.0, f64::max);
    let smin = s
        .iter()
        .copied()
        .filter(|v| *v > tol * smax)
        .fold(f64::INFINITY, f64::min);
    if smin.is_finite() { smax / smin } else { 1.0 }
}

/// `‖x − y‖ / max(‖y‖, floor)`.
pub fn rel_err(x: &DVector<f64>, y: &DVector<f64>, floor: f64) -> f64 {
    (x - y).norm() / y.norm().max(floor)
}

/// A small deterministic generator (xorshift64*), so that a proptest seed
/// expands into a whole random problem.
pub struct Rng(u64);

impl Rng {
    /// A generator from a seed (0 is taken as 1).
    pub fn new(seed: u64) -> Self {
        Self(seed.max(1))
    }
    /// The next 64 random bits.
    pub fn u64(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    /// Uniform in 0..n.
    pub fn below(&mut self, n: usize) -> usize {
        (self.u64() % n as u64) as usize
    }
    /// True with probability `p`.
    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
}

/// A shipped robot by name.
pub fn robot(name: &str) -> Robot {
    Robot::load(name).unwrap()
}

/// Random joint positions within limits (unbounded joints in ±π); with
/// probability `straight` every hand DOF is put at 0 (straight fingers: a
/// singular configuration).
pub fn random_q(robot: &Robot, rng: &mut Rng, straight: f64) -> Vec<f64> {
    let straight = rng.chance(straight);
    robot
        .model
        .dof_limits()
        .iter()
        .zip(robot.model.dof_names())
        .map(|(l, name)| {
            if straight && !name.starts_with("arm") && l.contains(0.0) {
                return 0.0;
            }
            let lo = if l.lower.is_finite() { l.lower } else { -3.0 };
            let hi = if l.upper.is_finite() { l.upper } else { 3.0 };
            rng.range(lo, hi)
        })
        .collect()
}

/// A random site: a named location, or a point near a random link.
pub fn random_site(robot: &Robot, rng: &mut Rng) -> Site {
    let locs = robot.hand.locations();
    if !locs.is_empty() && rng.chance(0.7) {
        return Site::from(&locs[rng.below(locs.len())]);
    }
    let links = robot.model.links();
    let name = &links[rng.below(links.len())].name;
    let id: LinkId = robot.model.link_id(name).unwrap();
    let p = Point3::new(
        rng.range(-0.05, 0.05),
        rng.range(-0.05, 0.05),
        rng.range(-0.05, 0.05),
    );
    Site::Body {
        point: BodyPoint::new(id, p),
        normal: None,
    }
}

/// Random weights: each axis 0 with probability `p_zero`, else in [0.1, 3].
pub fn random_weight(rng: &mut Rng, p_zero: f64) -> [f64; 6] {
    std::array::from_fn(|_| {
        if rng.chance(p_zero) {
            0.0
        } else {
            rng.range(0.1, 3.0)
        }
    })
}

/// A random velocity-reference problem: points, their weights and twists.
pub struct VelocityProblem {
    /// Joint positions.
    pub q: Vec<f64>,
    /// Velocity points with random sites, weights and twists.
    pub points: Vec<ControlPoint>,
}

/// A random velocity problem: 1–12 points (some on one site: a conflict), some weighted
/// zero, at random joint positions (sometimes straight fingers: singular).
pub fn random_velocity_problem(robot: &Robot, rng: &mut Rng) -> VelocityProblem {
    let q = random_q(robot, rng, 0.3);
    let n = 1 + rng.below(12);
    let mut points: Vec<ControlPoint> = Vec::new();
    for _ in 0..n {
        let site = if !points.is_empty() && rng.chance(0.15) {
            points[rng.below(points.len())].site.clone() // a duplicate site: conflict
        } else {
            random_site(robot, rng)
        };
        let twist: [f64; 6] = std::array::from_fn(|_| rng.range(-0.1, 0.1));
        let mut w = random_weight(rng, 0.2);
        if rng.chance(0.05) {
            w = [0.0; 6]; // a point that constrains nothing
        }
        points.push(ControlPoint::new(site, Reference::velocity(twist)).with_weight(w));
    }
    VelocityProblem { q, points }
}

/// A controller with `points`, limits off unless asked.
pub fn controller(robot: &Robot, points: &[ControlPoint], config: ControlConfig) -> Controller {
    let mut c = Controller::new(Arc::clone(&robot.model), config).unwrap();
    for p in points {
        c.add_point(p.clone()).unwrap();
    }
    c
}

/// The dense weighted system `C J`, `C V_r` of velocity points at `q`, from
/// saen-model's dense stacked Jacobian (independent of the controller's
/// sparse assembly).
pub fn dense_system(
    robot: &Robot,
    q: &[f64],
    points: &[ControlPoint],
) -> (DMatrix<f64>, DVector<f64>) {
    let mut kin = Kinematics::new(Arc::clone(&robot.model));
    kin.update(q).unwrap();
    let bps: Vec<BodyPoint> = points.iter().map(|p| p.site.body_point()).collect();
    let mut j = DMatrix::zeros(6 * bps.len(), robot.model.dof());
    kin.stacked_jacobian_into(&bps, &mut j).unwrap();
    let mut b = DVector::zeros(6 * bps.len());
    for (i, p) in points.iter().enumerate() {
        let Reference::Velocity { twist } = &p.reference else {
            panic!("velocity references only")
        };
        for a in 0..6 {
            let w = p.weight[a];
            j.row_mut(6 * i + a).scale_mut(w);
            b[6 * i + a] = w * twist[a];
        }
    }
    (j, b)
}
