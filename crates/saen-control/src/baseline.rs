//! [`Textbook`]: eq. 12 the way a textbook writes it, as the side-by-side
//! baseline of `saen bench control --baseline` and as an independent check
//! of the [`Controller`].
//!
//! Every cycle it does what the [`Controller`] does, on the same points and
//! inputs, with none of its structure: forward kinematics, the *dense*
//! stacked `6N × n` Jacobian `J` (eq. 10), `v_r` of every point (eq. 2–8),
//! then literally eq. 12, `θ̇ = (JᵀCᵀCJ)⁺ JᵀCᵀC V_r`, with the
//! pseudo-inverse from nalgebra's SVD of the `n × n` normal matrix (singular
//! values below `n·ε·σ_max` dropped, the usual `pinv` default), each joint
//! clamped to its allowed interval ([`velocity_interval`]) and `E` of eq. 11,
//! `‖C (J θ̇ − V_r)‖²`.
//!
//! What it is not: a controller. It allocates every cycle (nalgebra's SVD
//! takes its matrix by value), squares the condition number (so it agrees
//! with the [`Controller`] only on well-conditioned systems) and clamps
//! instead of saturating and re-solving (so it agrees only while no joint
//! saturates). The benchmark workload
//! ([`control_workload`](crate::workload::control_workload)) meets all three.

use nalgebra::{DMatrix, DVector, Vector3};
use saen_model::{BodyPoint, Kinematics};

use crate::limits::velocity_interval;
use crate::reference::velocity_reference;
use crate::{ControlConfig, ControlError, ControlPoint, Controller, ForceReadout, Reference};

/// The textbook cycle of a [`Controller`]'s points (see the module doc).
#[derive(Debug, Clone)]
pub struct Textbook {
    kin: Kinematics,
    config: ControlConfig,
    points: Vec<ControlPoint>,
    sites: Vec<BodyPoint>,
    /// Stacked Jacobian, `6N × n`, base frame, linear rows first per point.
    j: DMatrix<f64>,
    /// Stacked `V_r`.
    vr: DVector<f64>,
    qdot: Vec<f64>,
    error: f64,
}

impl Textbook {
    /// The baseline for the points, model and settings of `controller`.
    pub fn new(controller: &Controller) -> Self {
        let model = controller.model();
        let points: Vec<ControlPoint> = controller.points().cloned().collect();
        let sites = points.iter().map(|p| p.site.body_point()).collect();
        let rows = 6 * points.len();
        Self {
            kin: Kinematics::new(std::sync::Arc::clone(model)),
            config: *controller.config(),
            j: DMatrix::zeros(rows, model.dof()),
            vr: DVector::zeros(rows),
            qdot: vec![0.0; model.dof()],
            error: 0.0,
            points,
            sites,
        }
    }

    /// One cycle at `q` with measured forces from `forces` (numbered like
    /// the [`Controller`]'s force points). Returns `θ̇` (DOF order).
    pub fn cycle<F: ForceReadout + ?Sized>(
        &mut self,
        q: &[f64],
        forces: &F,
    ) -> Result<&[f64], ControlError> {
        self.kin.update(q)?;
        self.kin.stacked_jacobian_into(&self.sites, &mut self.j)?;
        self.references(forces)?;
        // C J and C V_r: each row scaled by its weight.
        let mut cj = self.j.clone();
        let mut cv = self.vr.clone();
        for (i, p) in self.points.iter().enumerate() {
            for a in 0..6 {
                cj.row_mut(6 * i + a).scale_mut(p.weight[a]);
                cv[6 * i + a] *= p.weight[a];
            }
        }
        // Eq. 12: (JᵀCᵀCJ)⁺ JᵀCᵀC V_r.
        let normal = cj.tr_mul(&cj);
        let rhs = cj.tr_mul(&cv);
        let n = normal.ncols();
        let svd = normal.svd(true, true);
        let eps = n as f64 * f64::EPSILON * svd.singular_values.max();
        let x = svd
            .solve(&rhs, eps)
            .map_err(|_| ControlError::NonFiniteCommand)?;
        let limits = self.kin.model().dof_limits();
        for (d, v) in self.qdot.iter_mut().enumerate() {
            *v = x[d];
            if self.config.enforce_limits {
                let (lo, hi) = velocity_interval(&limits[d], q[d], self.config.period);
                *v = v.max(lo).min(hi);
            }
        }
        if self.qdot.iter().any(|v| !v.is_finite()) {
            return Err(ControlError::NonFiniteCommand);
        }
        // Eq. 11: E = ‖C (J θ̇ − V_r)‖².
        let residual = &cj * DVector::from_column_slice(&self.qdot) - cv;
        self.error = residual.norm_squared();
        Ok(&self.qdot)
    }

    /// `v_r` of every point into the stacked `V_r`.
    fn references<F: ForceReadout + ?Sized>(&mut self, forces: &F) -> Result<(), ControlError> {
        let mut force_point = 0;
        for (i, p) in self.points.iter().enumerate() {
            let bp = p.site.body_point();
            let pose = self.kin.link_pose(bp.link);
            let rot = pose.rotation.matrix();
            let x = (pose * bp.point).coords;
            let (mut normal, mut measured): (Option<Vector3<f64>>, f64) = (None, 0.0);
            if let Reference::Force { .. } = p.reference {
                measured = forces.normal_force(force_point, &p.site);
                force_point += 1;
                normal = p.site.normal().map(|nl| rot * nl.as_ref());
            }
            let v = velocity_reference(&p.reference, &x, rot, normal.as_ref(), measured);
            if !v.iter().all(|c| c.is_finite()) {
                return Err(ControlError::NonFiniteReference { point: i });
            }
            self.vr.fixed_rows_mut::<6>(6 * i).copy_from(&v);
        }
        Ok(())
    }

    /// `θ̇` of the last cycle (DOF order).
    pub fn qdot(&self) -> &[f64] {
        &self.qdot
    }

    /// `E` (eq. 11) of the last cycle.
    pub fn error(&self) -> f64 {
        self.error
    }
}
