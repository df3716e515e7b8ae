//! Postures in which two surface locations face each other across a gap.
//!
//! A pinch, a chopstick grip or a thumb pressing on a finger's side all ask
//! the same geometric question: is there a joint posture, within the limits,
//! in which location `a` (its point and outward normal) and location `b`
//! face each other squarely, `gap` apart along their normals? [`Facing`]
//! answers it with damped least squares on six residuals, using this crate's
//! own Jacobians:
//!
//! * `n_a + n_b = 0` (the outward normals anti-parallel), with
//!   `dn/dq = ω × n = −[n]× J_ω`;
//! * `p_b − p_a − gap · n_a = 0` (b on a's normal, `gap` away), scaled by
//!   [`LENGTH_SCALE`] so that metres and radians weigh alike.
//!
//! All points and normals are in the base frame. This is a set-up tool
//! (it allocates, and a search takes milliseconds), not part of the control
//! cycle. Joint limits are respected by clamping every step.

use std::sync::Arc;

use nalgebra::{DMatrix, DVector, Point3, Vector3};

use crate::{BodyPoint, Kinematics, KinematicsError, Limits, ModelError, Robot};

/// Length (m) that one radian of normal misalignment weighs as much as.
pub const LENGTH_SCALE: f64 = 0.02;

/// How well two locations face each other in a posture.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FacingMeasure {
    /// Angle (rad) between `n_a` and `−n_b`: 0 when squarely opposed.
    pub angle: f64,
    /// The larger of the two distances (m) of each point from the other's
    /// normal line.
    pub offset: f64,
    /// Distance (m) from `a` to `b` measured along `n_a` (negative when `b`
    /// lies behind `a`'s surface).
    pub gap: f64,
}

impl FacingMeasure {
    /// Whether the posture meets `angle ≤ max_angle`, `offset ≤ max_offset`
    /// and `|gap − target| ≤ gap_tolerance`.
    pub fn within(&self, target: f64, max_angle: f64, max_offset: f64, gap_tolerance: f64) -> bool {
        self.angle <= max_angle
            && self.offset <= max_offset
            && (self.gap - target).abs() <= gap_tolerance
    }
}

/// A posture found by [`Facing`].
#[derive(Debug, Clone, PartialEq)]
pub struct FacingPosture {
    /// The full DOF vector (DOFs not searched keep their starting values).
    pub q: Vec<f64>,
    /// How well the locations face each other there.
    pub measure: FacingMeasure,
    /// Smallest distance of a searched DOF from its limits, as a fraction of
    /// its range (0 at a limit, 0.5 in the middle).
    pub margin: f64,
}

/// Where a location is in one posture (base frame).
#[derive(Debug, Clone, Copy)]
struct Placed {
    point: Point3<f64>,
    normal: Vector3<f64>,
}

/// The facing problem between two locations of one robot.
#[derive(Debug, Clone)]
pub struct Facing {
    kin: Kinematics,
    a: (BodyPoint, Vector3<f64>),
    b: (BodyPoint, Vector3<f64>),
    vars: Vec<usize>,
    limits: Vec<Limits>,
}

impl Facing {
    /// The problem "`a` faces `b`", moving only the DOFs named in `dofs`.
    pub fn new(robot: &Robot, a: &str, b: &str, dofs: &[&str]) -> Result<Self, ModelError> {
        let model = Arc::clone(&robot.model);
        let names: Vec<&str> = model.dof_names().collect();
        let mut vars = Vec::with_capacity(dofs.len());
        for d in dofs {
            match names.iter().position(|n| n == d) {
                Some(i) => vars.push(i),
                None => {
                    return Err(ModelError::UnknownDof {
                        name: (*d).to_string(),
                        suggestion: saen_config::did_you_mean(d, names.iter().copied())
                            .map(str::to_string),
                    });
                }
            }
        }
        let (la, lb) = (robot.location(a)?, robot.location(b)?);
        Ok(Self {
            kin: Kinematics::new(Arc::clone(&model)),
            a: (la.body_point(), *la.normal.as_ref()),
            b: (lb.body_point(), *lb.normal.as_ref()),
            vars,
            limits: model.dof_limits().to_vec(),
        })
    }

    fn place(&self, at: &(BodyPoint, Vector3<f64>)) -> Placed {
        Placed {
            point: self.kin.point_position(&at.0),
            normal: self.kin.vector_in_base(at.0.link, &at.1),
        }
    }

    /// How well the locations face each other in posture `q`.
    pub fn measure(&mut self, q: &[f64]) -> Result<FacingMeasure, KinematicsError> {
        self.kin.update(q)?;
        let (a, b) = (self.place(&self.a), self.place(&self.b));
        Ok(measure(&a, &b))
    }

    /// Residual and Jacobian over the searched DOFs at `q`.
    fn linearize(
        &mut self,
        q: &[f64],
        gap: f64,
    ) -> Result<(DVector<f64>, DMatrix<f64>), KinematicsError> {
        self.kin.update(q)?;
        let (a, b) = (self.place(&self.a), self.place(&self.b));
        let ja = self.kin.point_jacobian(&self.a.0)?;
        let jb = self.kin.point_jacobian(&self.b.0)?;
        let mut r = DVector::zeros(6);
        let mut j = DMatrix::zeros(6, self.vars.len());
        let rp = (b.point - a.point) - a.normal * gap;
        r.fixed_rows_mut::<3>(0).copy_from(&(a.normal + b.normal));
        r.fixed_rows_mut::<3>(3).copy_from(&(rp / LENGTH_SCALE));
        let (ca, cb) = (a.normal.cross_matrix(), b.normal.cross_matrix());
        for (c, &i) in self.vars.iter().enumerate() {
            let (va, wa) = (ja.fixed_view::<3, 1>(0, i), ja.fixed_view::<3, 1>(3, i));
            let (vb, wb) = (jb.fixed_view::<3, 1>(0, i), jb.fixed_view::<3, 1>(3, i));
            let dna = -ca * wa;
            let dnb = -cb * wb;
            j.fixed_view_mut::<3, 1>(0, c).copy_from(&(dna + dnb));
            let drp = vb - va - dna * gap;
            j.fixed_view_mut::<3, 1>(3, c)
                .copy_from(&(drp / LENGTH_SCALE));
        }
        Ok((r, j))
    }

    /// Damped least squares from `q0` toward "facing, `gap` apart"; every
    /// step is clamped to 0.1 rad and to the joint limits.
    pub fn solve(
        &mut self,
        q0: &[f64],
        gap: f64,
        iterations: usize,
    ) -> Result<FacingPosture, KinematicsError> {
        let mut q = q0.to_vec();
        let lambda2 = 1e-4;
        for _ in 0..iterations {
            let (r, j) = self.linearize(&q, gap)?;
            if r.norm() < 1e-10 {
                break;
            }
            let jjt = &j * j.transpose() + DMatrix::identity(6, 6) * lambda2;
            let Some(y) = jjt.lu().solve(&(-&r)) else {
                break;
            };
            let dq = j.transpose() * y;
            for (c, &i) in self.vars.iter().enumerate() {
                let l = self.limits[i];
                q[i] = (q[i] + dq[c].clamp(-0.1, 0.1)).clamp(l.lower, l.upper);
            }
        }
        let measure = self.measure(&q)?;
        let margin = self.margin(&q);
        Ok(FacingPosture { q, measure, margin })
    }

    fn margin(&self, q: &[f64]) -> f64 {
        self.vars
            .iter()
            .map(|&i| {
                let l = self.limits[i];
                (q[i] - l.lower).min(l.upper - q[i]) / (l.upper - l.lower)
            })
            .fold(0.5, f64::min)
    }

    /// Multi-start search: `starts` postures drawn uniformly inside the
    /// limits of the searched DOFs (deterministic for a `seed`), each solved;
    /// of those that `accept`, the one farthest from its limits.
    pub fn search(
        &mut self,
        q0: &[f64],
        gap: f64,
        starts: usize,
        seed: u64,
        accept: impl Fn(&FacingMeasure) -> bool,
    ) -> Result<Option<FacingPosture>, KinematicsError> {
        let mut rng = Lcg(seed);
        let mut best: Option<FacingPosture> = None;
        for _ in 0..starts {
            let mut q = q0.to_vec();
            for &i in &self.vars {
                let l = self.limits[i];
                q[i] = l.lower + (l.upper - l.lower) * rng.next();
            }
            let found = self.solve(&q, gap, 200)?;
            if accept(&found.measure) && best.as_ref().is_none_or(|b| found.margin > b.margin) {
                best = Some(found);
            }
        }
        Ok(best)
    }
}

fn measure(a: &Placed, b: &Placed) -> FacingMeasure {
    let angle = (-a.normal.dot(&b.normal)).clamp(-1.0, 1.0).acos();
    let d = b.point - a.point;
    let off_b = (d - a.normal * d.dot(&a.normal)).norm();
    let off_a = (d - b.normal * d.dot(&b.normal)).norm();
    FacingMeasure {
        angle,
        offset: off_a.max(off_b),
        gap: d.dot(&a.normal),
    }
}

/// A small deterministic generator for starting postures.
#[derive(Debug, Clone)]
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
