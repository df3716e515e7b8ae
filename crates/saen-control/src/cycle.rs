//! The control cycle: FK, references, Jacobians, the exact solve, limits and
//! `E`. Allocation-free: every buffer was sized by the set-up calls.

use nalgebra::{Vector3, Vector6};
use saen_model::BodyPoint;

use crate::ControlError;
use crate::controller::{Controller, Slot, Workspace};
use crate::force::ForceReadout;
use crate::limits::{saturate, velocity_interval};
use crate::point::Reference;
use crate::reference::velocity_reference;
use crate::report::{Conflict, Report};

impl Controller {
    /// One control cycle at joint positions `q` (DOF order) with measured
    /// forces from `forces`. Returns the report with the command `θ̇_r`.
    ///
    /// On any error (wrong or non-finite `q`, a non-finite force or
    /// reference, an overflowing solve) the report becomes a *hold* — all
    /// joint velocities zero, `held` set — and the error is returned: the
    /// command is never non-finite.
    pub fn cycle<F: ForceReadout + ?Sized>(
        &mut self,
        q: &[f64],
        forces: &F,
    ) -> Result<&Report, ControlError> {
        match self.run(q, forces) {
            Ok(()) => {
                self.report.held = false;
                Ok(&self.report)
            }
            Err(e) => {
                self.report.hold();
                Err(e)
            }
        }
    }

    fn run<F: ForceReadout + ?Sized>(&mut self, q: &[f64], forces: &F) -> Result<(), ControlError> {
        self.kin.update(q)?;
        self.references(forces)?;
        self.jacobians()?;
        self.fold_groups::<true>();
        self.solve_free();
        self.apply_limits(q);
        if self.report.qdot.iter().any(|v| !v.is_finite()) {
            return Err(ControlError::NonFiniteCommand);
        }
        self.integrated_error();
        Ok(())
    }

    /// `v_r` (eq. 2–8) of every point and its offset from its link origin.
    pub(crate) fn references<F: ForceReadout + ?Sized>(
        &mut self,
        forces: &F,
    ) -> Result<(), ControlError> {
        for (i, s) in self.slots.iter().enumerate() {
            let bp = s.cp.site.body_point();
            let pose = self.kin.link_pose(bp.link);
            let rot = pose.rotation.matrix();
            let p = (pose * bp.point).coords;
            let mut normal: Option<Vector3<f64>> = None;
            let mut measured = 0.0;
            if let (Reference::Force { .. }, Some(k)) = (&s.cp.reference, s.force_index) {
                measured = forces.normal_force(k, &s.cp.site);
                if !measured.is_finite() {
                    return Err(ControlError::NonFiniteForce {
                        point: i,
                        value: measured,
                    });
                }
                normal = s.cp.site.normal().map(|nl| rot * nl.as_ref());
            }
            let v = velocity_reference(&s.cp.reference, &p, rot, normal.as_ref(), measured);
            if !v.iter().all(|x| x.is_finite()) {
                return Err(ControlError::NonFiniteReference { point: i });
            }
            self.ws.vr[i] = v;
            self.ws.rel[i] = p - pose.translation.vector;
        }
        Ok(())
    }

    /// `J_ℓ` (6×L, at the link origin) of every group.
    pub(crate) fn jacobians(&mut self) -> Result<(), ControlError> {
        let n = self.model.dof();
        let Workspace { jac, slot_of, .. } = &mut self.ws;
        for g in &self.groups {
            let block = &mut jac[g.off..g.off + 6 * g.pattern.len()];
            block.fill(0.0);
            for (k, &pc) in g.pattern.iter().enumerate() {
                slot_of[n - 1 - pc] = k;
            }
            self.kin
                .for_each_jacobian_column(&BodyPoint::origin(g.link), |dof, col| {
                    let b = &mut block[6 * slot_of[dof]..6 * slot_of[dof] + 6];
                    for (x, c) in b.iter_mut().zip(col) {
                        *x += c;
                    }
                })?;
        }
        Ok(())
    }

    /// Every group's weighted rows, reduced to ≤ 6, folded into the tree QR
    /// (with `FOLD = false` only reduced: the stage timing separates the two).
    pub(crate) fn fold_groups<const FOLD: bool>(&mut self) {
        let ws = &mut self.ws;
        if FOLD {
            ws.ls.clear();
        }
        for g in &self.groups {
            let l = g.pattern.len();
            let jac = &ws.jac[g.off..g.off + 6 * l];
            let m = if let [p] = g.points[..] {
                single_point_rows(&self.slots[p], &ws.rel[p], &ws.vr[p], jac, &mut ws.block)
            } else {
                let points = g
                    .points
                    .iter()
                    .map(|&p| (&self.slots[p].cp.weight, &ws.rel[p], &ws.vr[p]));
                let m = ws.link.reduce(points);
                if m == 0 {
                    continue;
                }
                ws.link.times_jacobian(jac, &mut ws.block[..m * (l + 1)]);
                m
            };
            if FOLD && m > 0 {
                ws.ls.add_block(&g.pattern, m, &mut ws.block[..m * (l + 1)]);
            }
        }
    }

    /// The exact solve of the active columns into `xa`.
    pub(crate) fn solve_free(&mut self) {
        let n = self.model.dof();
        let ws = &mut self.ws;
        let na = ws.cs.load(&ws.ls);
        for (d, &pc) in ws.act_dof[..na].iter_mut().zip(ws.cs.active()) {
            *d = n - 1 - pc;
        }
        let info = ws.cs.solve(&self.config.solver, &mut ws.xa[..na]);
        self.report.rank = info.rank;
        self.report.method = info.method;
        self.report.active = na;
    }

    /// The limit policy on `xa`, then `qdot`.
    pub(crate) fn apply_limits(&mut self, q: &[f64]) {
        let ws = &mut self.ws;
        let na = self.report.active;
        self.report.saturated = 0;
        if self.config.enforce_limits && na > 0 {
            let limits = self.model.dof_limits();
            for (i, &d) in ws.act_dof[..na].iter().enumerate() {
                (ws.lo[i], ws.hi[i]) = velocity_interval(&limits[d], q[d], self.config.period);
            }
            let (count, _) = saturate(
                &mut ws.cs,
                &self.config.solver,
                &ws.lo[..na],
                &ws.hi[..na],
                &mut ws.fixed[..na],
                &mut ws.xa[..na],
            );
            self.report.saturated = count;
        }
        self.report.qdot.fill(0.0);
        self.report.saturated_dofs.fill(false);
        for (i, &d) in ws.act_dof[..na].iter().enumerate() {
            self.report.qdot[d] = ws.xa[i];
            self.report.saturated_dofs[d] = self.report.saturated > 0 && ws.fixed[i].is_some();
        }
    }

    /// `E` (eq. 11) for the command, split over the points.
    pub(crate) fn integrated_error(&mut self) {
        let n = self.model.dof();
        let qdot = &self.report.qdot;
        for (g, t) in self.groups.iter().zip(self.ws.twist.iter_mut()) {
            let jac = &self.ws.jac[g.off..g.off + 6 * g.pattern.len()];
            *t = Vector6::zeros();
            for (k, &pc) in g.pattern.iter().enumerate() {
                let v = qdot[n - 1 - pc];
                for a in 0..6 {
                    t[a] += jac[6 * k + a] * v;
                }
            }
        }
        let mut total = 0.0;
        let (mut worst, mut worst_e) = (0, -1.0);
        for (i, s) in self.slots.iter().enumerate() {
            let t = &self.ws.twist[s.group];
            let w = t.fixed_rows::<3>(3);
            let v = t.fixed_rows::<3>(0) + w.cross(&self.ws.rel[i]);
            let pe = &mut self.report.error.points[i];
            let mut e = 0.0;
            for a in 0..6 {
                let va = if a < 3 { v[a] } else { w[a - 3] };
                let r = self.ws.vr[i][a] - va;
                pe.residual[a] = r;
                let wr = s.cp.weight[a] * r;
                e += wr * wr;
            }
            pe.contribution = e;
            total += e;
            if e > worst_e {
                (worst, worst_e) = (i, e);
            }
        }
        for pe in &mut self.report.error.points {
            pe.share = if total > 0.0 {
                pe.contribution / total
            } else {
                0.0
            };
        }
        self.report.error.total = total;
        let threshold = self.config.conflict_threshold;
        self.report.conflict = (total > threshold).then_some(Conflict {
            error: total,
            threshold,
            worst_point: worst,
        });
    }
}

/// A link with one point needs no reduction: its rows are `W_p J_p` with
/// `J_p = T_p J_ℓ` (columns `[J_v + J_ω × d; J_ω]`), zero-weight axes
/// skipped. Writes them and the targets to `block`; returns the row count.
fn single_point_rows(
    s: &Slot,
    d: &Vector3<f64>,
    vr: &Vector6<f64>,
    jac: &[f64],
    block: &mut [f64],
) -> usize {
    let w = &s.cp.weight;
    let m = w.iter().filter(|x| **x > 0.0).count();
    let l = jac.len() / 6;
    for k in 0..l {
        let c = &jac[6 * k..6 * k + 6];
        let col = [
            c[0] + c[4] * d[2] - c[5] * d[1],
            c[1] + c[5] * d[0] - c[3] * d[2],
            c[2] + c[3] * d[1] - c[4] * d[0],
            c[3],
            c[4],
            c[5],
        ];
        let mut i = 0;
        for a in 0..6 {
            if w[a] > 0.0 {
                block[k * m + i] = w[a] * col[a];
                i += 1;
            }
        }
    }
    let mut i = 0;
    for a in 0..6 {
        if w[a] > 0.0 {
            block[l * m + i] = w[a] * vr[a];
            i += 1;
        }
    }
    m
}
