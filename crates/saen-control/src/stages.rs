//! The control cycle stage by stage, for `saen bench control --stages`
//! (feature `stages`; the shipped [`Controller::cycle`] does not use it).
//!
//! [`Controller::run_stage`] runs one stage of the cycle on the state the
//! stages before it left, so a benchmark can repeat one stage alone and time
//! it without a clock call inside the cycle. [`Controller::stage_flops`]
//! counts the floating-point operations each stage does on the current
//! points, from the structure (chain lengths, rows per link): an add, a
//! multiply, a divide or a square root counts 1 (a fused multiply-add 2), a
//! `sin_cos` or `atan2` call counts 2. Comparisons, `abs`, copies and memsets
//! count 0. The count is what the arithmetic needs, not what a particular
//! build executes (zero columns it skips are counted).

use saen_model::{JointKind, Model};

use crate::point::Reference;
use crate::reduce::reduce_flops;
use crate::{ControlError, Controller, ForceReadout};

/// One stage of the control cycle, in cycle order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    /// Forward kinematics of every link.
    Kinematics,
    /// `v_r` of every point (eq. 2–8) and its offset from its link origin.
    References,
    /// `J_ℓ` (6 × L, link origin) of every link with points.
    Jacobians,
    /// The per-link reduction of the points' weighted rows to ≤ 6 rows.
    Reduction,
    /// Reduction plus the tree QR folding the rows into `R` (its own time is
    /// this stage's minus [`Stage::Reduction`]'s).
    ReductionAndTreeQr,
    /// Packing the active columns, the full-rank certificate and the back
    /// substitution (or the COD when not certified).
    Solve,
    /// The joint-limit policy and writing `θ̇`.
    Limits,
    /// `E` of eq. 11 and its split over the points.
    Error,
}

impl Stage {
    /// Every stage, in cycle order.
    pub const ALL: [Stage; 8] = [
        Stage::Kinematics,
        Stage::References,
        Stage::Jacobians,
        Stage::Reduction,
        Stage::ReductionAndTreeQr,
        Stage::Solve,
        Stage::Limits,
        Stage::Error,
    ];

    /// Lower-case name (`kinematics`, `tree_qr`, …).
    pub fn as_str(self) -> &'static str {
        match self {
            Stage::Kinematics => "kinematics",
            Stage::References => "references",
            Stage::Jacobians => "jacobians",
            Stage::Reduction => "reduction",
            Stage::ReductionAndTreeQr => "reduction+tree_qr",
            Stage::Solve => "solve",
            Stage::Limits => "limits",
            Stage::Error => "error",
        }
    }
}

impl Controller {
    /// Runs one stage on the state the earlier stages left (run a whole
    /// [`cycle`](Self::cycle) first). Stages are idempotent: repeating one
    /// gives the same state, so it can be timed alone.
    pub fn run_stage<F: ForceReadout + ?Sized>(
        &mut self,
        stage: Stage,
        q: &[f64],
        forces: &F,
    ) -> Result<(), ControlError> {
        match stage {
            Stage::Kinematics => self.kin.update(q)?,
            Stage::References => self.references(forces)?,
            Stage::Jacobians => self.jacobians()?,
            Stage::Reduction => self.fold_groups::<false>(),
            Stage::ReductionAndTreeQr => self.fold_groups::<true>(),
            Stage::Solve => self.solve_free(),
            Stage::Limits => self.apply_limits(q),
            Stage::Error => self.integrated_error(),
        }
        Ok(())
    }

    /// Floating-point operations of each stage on the current points (see
    /// the module doc for what counts), in [`Stage::ALL`] order; the
    /// `ReductionAndTreeQr` entry counts the tree QR alone.
    pub fn stage_flops(&self) -> [(Stage, f64); 8] {
        let (mut refs, mut jac, mut red, mut qr, mut err) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for s in &self.slots {
            refs += 21.0 + reference_flops(&s.cp.reference);
            err += 36.0 + 1.0;
        }
        for g in &self.groups {
            let l = g.pattern.len() as f64;
            jac += 18.0 + chain_flops(&self.model, g.link);
            err += 12.0 * l;
            let m = if let [p] = g.points[..] {
                let m = weighted(&self.slots[p]) as f64;
                red += l * (12.0 + m) + m;
                m
            } else {
                let weights = g.points.iter().map(|&p| &self.slots[p].cp.weight);
                let (f, m) = reduce_flops(weights, g.pattern.len());
                red += f;
                m as f64
            };
            if m > 0.0 {
                qr += 2.0 * m * l;
                // Column j: its reflector, then the L − j − 1 later columns and the rhs.
                qr += (0..g.pattern.len())
                    .map(|j| (2.0 * m + 6.0) + (l - j as f64) * (4.0 * m + 4.0))
                    .sum::<f64>();
            }
        }
        let na = self.report.active as f64;
        // Load (‖R‖_F), certificate (1/r_ii, |r_ij| y_j sums), back substitution.
        let mut solve = na + (3.0 * na + 1.5 * na * (na - 1.0)).max(0.0) + na * na;
        if self.report.method == crate::Method::Cod {
            // Column norms recomputed at each pivot (⅔ n³), the reflections
            // (⁴⁄₃ n³), the RZ step for the lost columns and the solve.
            let k = self.report.rank as f64;
            solve += 2.0 * na * na * na + 4.0 * k * k * (na - k) + na * na;
        }
        [
            (Stage::Kinematics, fk_flops(&self.model)),
            (Stage::References, refs),
            (Stage::Jacobians, jac),
            (Stage::Reduction, red),
            (Stage::ReductionAndTreeQr, qr),
            (Stage::Solve, solve),
            (Stage::Limits, 4.0 * na),
            (Stage::Error, err),
        ]
    }
}

/// Weighted axes of a point (its rows).
fn weighted(s: &crate::controller::Slot) -> usize {
    s.cp.weight.iter().filter(|w| **w > 0.0).count()
}

/// Forward kinematics: per joint the origin (18), the origin rotation when
/// it is not the identity (45), the axis (15) and the joint's motion.
fn fk_flops(model: &Model) -> f64 {
    let mut f = 0.0;
    for j in model.joints() {
        f += 18.0 + 15.0;
        if j.origin.rotation != nalgebra::Rotation3::identity() {
            f += 45.0;
        }
        if j.coupling.is_some() {
            f += 2.0;
        }
        let a = j.axis.as_ref();
        let unit = a.iter().filter(|v| v.abs() == 1.0).count() == 1;
        f += match j.kind {
            // sin_cos, the sign, and two columns mixed (or Rodrigues and a 3×3 product).
            JointKind::Revolute | JointKind::Continuous if unit => 2.0 + 1.0 + 18.0,
            JointKind::Revolute | JointKind::Continuous => 2.0 + 1.0 + 54.0 + 45.0,
            JointKind::Prismatic => 6.0,
            JointKind::Fixed => 0.0,
        };
    }
    f
}

/// One Jacobian column per chain joint: axis × ratio, lever, cross, add.
fn chain_flops(model: &Model, link: saen_model::LinkId) -> f64 {
    model
        .chain(link)
        .iter()
        .map(|e| match model.joint(e.joint).kind {
            JointKind::Revolute | JointKind::Continuous => 21.0,
            JointKind::Prismatic => 9.0,
            JointKind::Fixed => 0.0,
        })
        .sum()
}

/// `v_r` of one reference (the point's position, 21, is counted by the caller).
fn reference_flops(r: &Reference) -> f64 {
    match r {
        Reference::Velocity { .. } => 0.0,
        // Δp, R_r Rᵀ and its log, K_p Δx, + v_ff.
        Reference::Position { rotation, .. } => {
            3.0 + if rotation.is_some() { 45.0 + 21.0 } else { 0.0 } + 66.0 + 6.0
        }
        // The normal in the base frame, Δf, K_f Δf.
        Reference::Force { .. } => 15.0 + 4.0 + 66.0,
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::workload::control_workload;

    #[test]
    fn the_stages_in_order_are_the_cycle() {
        let robot = saen_model::Robot::load("left-hand-arm").unwrap();
        for n in [1, 10, 50] {
            let mut w = control_workload(&robot, n).unwrap();
            let want = w
                .controller
                .cycle(&w.q, w.forces.as_slice())
                .unwrap()
                .clone();
            // Disturb the state, then rebuild it stage by stage (each twice).
            let q0 = vec![0.0; robot.model.dof()];
            w.controller.cycle(&q0, w.forces.as_slice()).unwrap();
            for stage in Stage::ALL {
                for _ in 0..2 {
                    w.controller
                        .run_stage(stage, &w.q, w.forces.as_slice())
                        .unwrap();
                }
            }
            assert_eq!(w.controller.report(), &want, "N = {n}");
            let flops = w.controller.stage_flops();
            assert!(flops.iter().all(|(_, f)| *f > 0.0), "N = {n}: {flops:?}");
        }
    }
}
