//! Pinch postures by inverse kinematics: damped least squares on the two
//! pads' points and normals with saen-model's Jacobians, from many starting
//! postures.
//!
//! With `thumb.distal.front` against `index.distal.front` no posture within
//! the joint limits puts the pads 35 mm apart across each other (the best
//! compromises sit at the index MCP/PIP and thumb IP upper limits with the
//! pads 10–20 mm apart and offset 5–20 mm); the thumb tip against the
//! forefinger's distal pad reaches it exactly (alignment −1.000).

use std::sync::Arc;

use nalgebra::{DMatrix, DVector, Matrix3, Point3, Vector3};
use saen_model::{Kinematics, Location, Robot};

/// The forefinger pad of the pinch.
pub const FINGER_PAD: &str = "index.distal.front";
/// The thumb pad of the pinch.
pub const THUMB_PAD: &str = "thumb.distal.front";

/// The DOFs the pinch search moves.
pub const PINCH_DOFS: [&str; 7] = [
    "thumb_opp",
    "thumb_cmc",
    "thumb_mcp",
    "thumb_ip",
    "index_abd",
    "index_mcp",
    "index_pip",
];

/// The pads in a posture (base frame).
#[derive(Debug, Clone, Copy)]
pub struct Pads {
    pub finger: Point3<f64>,
    pub finger_normal: Vector3<f64>,
    pub thumb: Point3<f64>,
    pub thumb_normal: Vector3<f64>,
}

impl Pads {
    /// `n_finger · n_thumb`: −1 when the pads face each other squarely.
    pub fn alignment(&self) -> f64 {
        self.finger_normal.dot(&self.thumb_normal)
    }

    /// Unit vector from the thumb pad to the forefinger pad.
    pub fn axis(&self) -> Vector3<f64> {
        (self.finger - self.thumb).normalize()
    }

    /// Midpoint between the pads.
    pub fn center(&self) -> Point3<f64> {
        nalgebra::center(&self.finger, &self.thumb)
    }
}

/// Pinch inverse kinematics on one robot.
pub struct PinchIk {
    kin: Kinematics,
    finger: Location,
    thumb: Location,
    vars: Vec<usize>,
}

/// Weight of the pad-distance residual (per gap) against the normals'.
const W_POS: f64 = 1.0;

fn cross(v: &Vector3<f64>) -> Matrix3<f64> {
    v.cross_matrix()
}

impl PinchIk {
    pub fn new(robot: &Robot) -> Self {
        Self::with_pads(robot, FINGER_PAD, THUMB_PAD)
    }

    /// Pinch IK between any forefinger and thumb locations.
    pub fn with_pads(robot: &Robot, finger: &str, thumb: &str) -> Self {
        let model = Arc::clone(&robot.model);
        let names: Vec<&str> = model.dof_names().collect();
        let vars = PINCH_DOFS
            .iter()
            .map(|n| names.iter().position(|m| m == n).unwrap())
            .collect();
        Self {
            kin: Kinematics::new(Arc::clone(&model)),
            finger: robot.location(finger).unwrap().clone(),
            thumb: robot.location(thumb).unwrap().clone(),
            vars,
        }
    }

    /// Moves the forefinger pad point `d` (m) along its segment, toward the
    /// fingertip for `d > 0`.
    pub fn shift_finger_pad(&mut self, robot: &Robot, d: f64) {
        if let Some((_, _, seg)) = robot.hand.segment_of(self.finger.link) {
            self.finger.point += seg.along.as_ref() * d;
        }
    }

    pub fn pads(&mut self, q: &[f64]) -> Pads {
        self.kin.update(q).unwrap();
        Pads {
            finger: self.kin.point_position(&self.finger.body_point()),
            finger_normal: self
                .kin
                .vector_in_base(self.finger.link, self.finger.normal.as_ref()),
            thumb: self.kin.point_position(&self.thumb.body_point()),
            thumb_normal: self
                .kin
                .vector_in_base(self.thumb.link, self.thumb.normal.as_ref()),
        }
    }

    /// Residual and Jacobian (over the pinch DOFs) of "pads `gap` apart
    /// along their normals, facing each other": `n_f + n_t = 0` and
    /// `p_f − p_t = gap (n_t − n_f)/2`, the distance scaled by `W_POS / gap`.
    fn linearize(&mut self, q: &[f64], gap: f64) -> (DVector<f64>, DMatrix<f64>) {
        let p = self.pads(q);
        let ja = self.kin.point_jacobian(&self.finger.body_point()).unwrap();
        let jb = self.kin.point_jacobian(&self.thumb.body_point()).unwrap();
        let (na, nb) = (p.finger_normal, p.thumb_normal);
        // dn/dq = ω × n = −[n]× J_ω.
        let mut r = DVector::zeros(6);
        let mut j = DMatrix::zeros(6, self.vars.len());
        let rn = na + nb;
        let rp = (p.finger - p.thumb) - (nb - na) * (0.5 * gap);
        r.fixed_rows_mut::<3>(0).copy_from(&rn);
        r.fixed_rows_mut::<3>(3).copy_from(&(rp * (W_POS / gap)));
        for (c, &i) in self.vars.iter().enumerate() {
            let (va, wa) = (ja.fixed_view::<3, 1>(0, i), ja.fixed_view::<3, 1>(3, i));
            let (vb, wb) = (jb.fixed_view::<3, 1>(0, i), jb.fixed_view::<3, 1>(3, i));
            let dna = -cross(&na) * wa;
            let dnb = -cross(&nb) * wb;
            let drn = dna + dnb;
            let drp = va - vb - (dnb - dna) * (0.5 * gap);
            j.fixed_view_mut::<3, 1>(0, c).copy_from(&drn);
            j.fixed_view_mut::<3, 1>(3, c)
                .copy_from(&(drp * (W_POS / gap)));
        }
        (r, j)
    }

    /// Damped least squares from `q0`; returns the posture and the final
    /// residual norm.
    pub fn solve(&mut self, robot: &Robot, q0: &[f64], gap: f64) -> (Vec<f64>, f64) {
        let limits = robot.model.dof_limits().to_vec();
        let mut q = q0.to_vec();
        let lambda2 = 1e-3;
        for _ in 0..300 {
            let (r, j) = self.linearize(&q, gap);
            let jjt = &j * j.transpose() + DMatrix::identity(r.len(), r.len()) * lambda2;
            let y = jjt.lu().solve(&(-&r)).unwrap();
            let dq = j.transpose() * y;
            for (c, &i) in self.vars.iter().enumerate() {
                q[i] = limits[i].clamp(q[i] + dq[c].clamp(-0.1, 0.1));
            }
        }
        let (r, _) = self.linearize(&q, gap);
        (q, r.norm())
    }
}

/// A pinch: the postures to open around, touch and squeeze the object.
#[derive(Debug, Clone)]
pub struct Pinch {
    /// Pads `side + clearance` apart.
    pub open: Vec<f64>,
    /// Pads `side` apart: touching the object.
    pub touch: Vec<f64>,
    /// The pads in the touch posture.
    pub pads: Pads,
}

/// Small deterministic generator for the search's starting postures.
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

impl PinchIk {
    /// Multi-start search from `q0` (the other DOFs stay): among the
    /// postures that reach the pinch (residual < `1e-3`), the one whose pinch
    /// DOFs stay farthest from their limits. Then the open posture, by
    /// continuation from the touch posture.
    pub fn search(
        &mut self,
        robot: &Robot,
        q0: &[f64],
        side: f64,
        clearance: f64,
        starts: usize,
    ) -> Option<Pinch> {
        let limits = robot.model.dof_limits().to_vec();
        let mut rng = Lcg(12345);
        let mut best: Option<(f64, Vec<f64>)> = None;
        for _ in 0..starts {
            let mut q = q0.to_vec();
            for &i in &self.vars {
                q[i] = limits[i].lower + (limits[i].upper - limits[i].lower) * rng.next();
            }
            let (q, res) = self.solve(robot, &q, side);
            if res > 1e-3 {
                continue;
            }
            let margin = self
                .vars
                .iter()
                .map(|&i| {
                    let l = limits[i];
                    (q[i] - l.lower).min(l.upper - q[i]) / (l.upper - l.lower)
                })
                .fold(1.0, f64::min);
            if best.as_ref().is_none_or(|(m, _)| margin > *m) {
                best = Some((margin, q));
            }
        }
        let (_, touch) = best?;
        let (open, _) = self.solve(robot, &touch, side + clearance);
        let pads = self.pads(&touch);
        Some(Pinch { open, touch, pads })
    }

    /// The forefinger's servo-target change (DOF order, zero elsewhere) that
    /// presses its pad along `−axis` with `force` (N) against a stop:
    /// `Δq = K⁻¹ Jᵀ F`, `K` the default servo stiffness (effort / 0.05 rad).
    pub fn finger_press(
        &mut self,
        robot: &Robot,
        q: &[f64],
        axis: &Vector3<f64>,
        force: f64,
    ) -> Vec<f64> {
        let model = &robot.model;
        self.kin.update(q).unwrap();
        let jac = self.kin.point_jacobian(&self.finger.body_point()).unwrap();
        let f = -axis * force;
        let mut dq = vec![0.0; q.len()];
        for (i, n) in model.dof_names().enumerate() {
            if n.starts_with("index_") {
                let tau = jac[(0, i)] * f.x + jac[(1, i)] * f.y + jac[(2, i)] * f.z;
                dq[i] = tau / (model.dof_limits()[i].effort / 0.05);
            }
        }
        dq
    }
}
