//! [`Controller`]: control points, their preallocated workspaces, and the
//! set-up side of the cycle (adding points, changing references).

use std::sync::Arc;

use nalgebra::{Vector3, Vector6};
use saen_model::{Kinematics, Model};

use crate::lsq::{CompactSystem, Symbolic, TreeLeastSquares};
use crate::point::{ControlPoint, Reference, check_weight};
use crate::reduce::LinkRows;
use crate::report::{PointError, Report};
use crate::stability::{Severity, StabilityWarning, classify, worst_loop_gain};
use crate::{ControlConfig, ControlError};

/// A control point with its place in the workspaces.
#[derive(Debug, Clone)]
pub(crate) struct Slot {
    pub(crate) cp: ControlPoint,
    /// Index of its link's group.
    pub(crate) group: usize,
    /// Its ordinal among force points.
    pub(crate) force_index: Option<usize>,
}

/// The control points on one link. They share the link's Jacobian `J_ℓ`
/// (at the link origin): a point's rows are `W_p T_p J_ℓ` with the twist
/// transform `T_p = [[I, −[r_p]×], [0, I]]`, `r_p` from the link origin to
/// the point. The stacked `W_p T_p` of all points of the link are reduced to
/// at most six rows by an orthogonal transform before the tree QR, which is
/// exact and folds ≤ 6 rows per link instead of 6 per point
/// ([`crate::reduce`], which uses the rows' sparsity).
#[derive(Debug, Clone)]
pub(crate) struct Group {
    pub(crate) link: saen_model::LinkId,
    /// Elimination positions (`n − 1 − dof`) of its closed pattern, ascending.
    pub(crate) pattern: Vec<usize>,
    /// Offset of its 6×L Jacobian block in `Workspace::jac`.
    pub(crate) off: usize,
    /// Its points, in order.
    pub(crate) points: Vec<usize>,
}

/// Everything the cycle writes, sized at set-up.
#[derive(Debug, Clone)]
pub(crate) struct Workspace {
    pub(crate) jac: Vec<f64>,
    pub(crate) vr: Vec<Vector6<f64>>,
    /// Per point: link origin to point, base frame.
    pub(crate) rel: Vec<Vector3<f64>>,
    /// Per group: the link twist `J_ℓ θ̇` (for `E`).
    pub(crate) twist: Vec<Vector6<f64>>,
    /// The reduced rows of one group.
    pub(crate) link: LinkRows,
    pub(crate) block: Vec<f64>,
    pub(crate) slot_of: Vec<usize>,
    pub(crate) ls: TreeLeastSquares,
    pub(crate) cs: CompactSystem,
    pub(crate) xa: Vec<f64>,
    pub(crate) act_dof: Vec<usize>,
    pub(crate) lo: Vec<f64>,
    pub(crate) hi: Vec<f64>,
    pub(crate) fixed: Vec<Option<f64>>,
}

impl Workspace {
    fn new(n: usize) -> Self {
        Self {
            jac: Vec::new(),
            vr: Vec::new(),
            rel: Vec::new(),
            twist: Vec::new(),
            link: LinkRows::default(),
            block: Vec::new(),
            slot_of: vec![0; n],
            ls: TreeLeastSquares::new(n),
            cs: CompactSystem::new(n),
            xa: vec![0.0; n],
            act_dof: vec![0; n],
            lo: vec![0.0; n],
            hi: vec![0.0; n],
            fixed: vec![None; n],
        }
    }
}

/// The multi-point controller of §3.2–3.3: every cycle it turns each control
/// point's reference into a velocity reference, stacks them with their
/// Jacobians, solves eq. 12 exactly, applies the joint limits and reports
/// the integrated error `E`.
///
/// Set-up (`new`, `add_point`, `clear`) allocates; [`cycle`](Self::cycle),
/// [`set_reference`](Self::set_reference) and [`set_weight`](Self::set_weight)
/// do not.
///
/// ```
/// use std::sync::Arc;
/// use saen_control::{ControlConfig, ControlPoint, Controller, NoForces, Reference, Site};
/// use saen_model::Robot;
///
/// let robot = Robot::load("right-hand").unwrap();
/// let mut ctl = Controller::new(Arc::clone(&robot.model), ControlConfig::default()).unwrap();
/// let tip = Site::location(&robot, "index.tip").unwrap();
/// // Move the index tip 1 cm/s along +z, orientation free.
/// let p = ControlPoint::new(tip, Reference::velocity([0.0, 0.0, 0.01, 0.0, 0.0, 0.0]))
///     .with_weight(ControlPoint::POSITION_ONLY);
/// ctl.add_point(p).unwrap();
/// let q = robot.model.neutral_dofs();
/// let report = ctl.cycle(&q, &NoForces).unwrap();
/// assert!(report.error.total < 1e-12); // reachable: E ≈ 0
/// ```
#[derive(Debug, Clone)]
pub struct Controller {
    pub(crate) model: Arc<Model>,
    pub(crate) kin: Kinematics,
    pub(crate) config: ControlConfig,
    pub(crate) slots: Vec<Slot>,
    pub(crate) groups: Vec<Group>,
    pub(crate) ws: Workspace,
    pub(crate) report: Report,
}

impl Controller {
    /// A controller for `model` with no control points.
    pub fn new(model: Arc<Model>, config: ControlConfig) -> Result<Self, ControlError> {
        config.check()?;
        let n = model.dof();
        Ok(Self {
            kin: Kinematics::new(Arc::clone(&model)),
            ws: Workspace::new(n),
            report: Report::new(n),
            slots: Vec::new(),
            groups: Vec::new(),
            config,
            model,
        })
    }

    /// The model.
    pub fn model(&self) -> &Arc<Model> {
        &self.model
    }

    /// Forward kinematics of the last cycle.
    pub fn kinematics(&self) -> &Kinematics {
        &self.kin
    }

    /// The settings.
    pub fn config(&self) -> &ControlConfig {
        &self.config
    }

    /// Replaces the settings (checked first).
    pub fn set_config(&mut self, config: ControlConfig) -> Result<(), ControlError> {
        config.check()?;
        self.config = config;
        Ok(())
    }

    /// The control points, in the order added (their index is their id).
    pub fn points(&self) -> impl ExactSizeIterator<Item = &ControlPoint> {
        self.slots.iter().map(|s| &s.cp)
    }

    /// Adds a control point; returns its id. Allocates (set-up).
    pub fn add_point(&mut self, point: ControlPoint) -> Result<usize, ControlError> {
        let id = self.slots.len();
        point.check(id)?;
        self.model.check_link(point.site.body_point().link)?;
        self.slots.push(Slot {
            cp: point,
            group: 0,
            force_index: None,
        });
        self.plan();
        Ok(id)
    }

    /// Adds control points in one go (ids in order from the current count)
    /// and plans once: `n` points cost O(n), where `n` calls of
    /// [`add_point`](Self::add_point) re-plan `n` times, O(n²) (issue 15:
    /// `saen solve` with 16,000 points took 14 s). Nothing is added on an
    /// error. Allocates (set-up).
    pub fn add_points(
        &mut self,
        points: impl IntoIterator<Item = ControlPoint>,
    ) -> Result<std::ops::Range<usize>, ControlError> {
        let first = self.slots.len();
        for point in points {
            let id = self.slots.len();
            let checked = point
                .check(id)
                .and_then(|()| Ok(self.model.check_link(point.site.body_point().link)?));
            if let Err(e) = checked {
                self.slots.truncate(first);
                return Err(e);
            }
            self.slots.push(Slot {
                cp: point,
                group: 0,
                force_index: None,
            });
        }
        self.plan();
        Ok(first..self.slots.len())
    }

    /// Removes every control point.
    pub fn clear(&mut self) {
        self.slots.clear();
        self.plan();
    }

    /// Changes a point's reference (no allocation).
    pub fn set_reference(
        &mut self,
        point: usize,
        reference: Reference,
    ) -> Result<(), ControlError> {
        let slot = self
            .slots
            .get_mut(point)
            .ok_or(ControlError::UnknownPoint { point })?;
        reference.check(point)?;
        if matches!(reference, Reference::Force { .. }) && slot.cp.site.normal().is_none() {
            return Err(ControlError::NoNormal { point });
        }
        slot.cp.reference = reference;
        self.number_force_points();
        Ok(())
    }

    /// Changes a point's weights (no allocation).
    pub fn set_weight(&mut self, point: usize, weight: [f64; 6]) -> Result<(), ControlError> {
        check_weight(&weight, point)?;
        let slot = self
            .slots
            .get_mut(point)
            .ok_or(ControlError::UnknownPoint { point })?;
        slot.cp.weight = weight;
        Ok(())
    }

    /// The report of the last cycle.
    pub fn report(&self) -> &Report {
        &self.report
    }

    /// Loop gains that do not suit the period (see [`crate::stability`]).
    pub fn stability_warnings(&self) -> Vec<StabilityWarning> {
        let dt = self.config.period;
        let mut out = Vec::new();
        for (i, s) in self.slots.iter().enumerate() {
            let (what, g) = match &s.cp.reference {
                Reference::Velocity { .. } => continue,
                Reference::Position { gain, .. } => ("position", worst_loop_gain(gain, dt, 0..6)),
                Reference::Force { gain, .. } => (
                    "force",
                    worst_loop_gain(gain, dt * self.config.contact_stiffness, 0..3),
                ),
            };
            if let Some(severity) = classify(g) {
                out.push(StabilityWarning {
                    subject: format!("point {i} {what}"),
                    loop_gain: g,
                    severity,
                });
            }
        }
        out
    }

    /// Recomputes groups, patterns, offsets and buffer sizes after a set-up
    /// change.
    fn plan(&mut self) {
        let n = self.model.dof();
        self.groups.clear();
        for (i, s) in self.slots.iter_mut().enumerate() {
            let link = s.cp.site.body_point().link;
            s.group = match self.groups.iter().position(|g| g.link == link) {
                Some(g) => g,
                None => {
                    self.groups.push(Group {
                        link,
                        pattern: Vec::new(),
                        off: 0,
                        points: Vec::new(),
                    });
                    self.groups.len() - 1
                }
            };
            self.groups[s.group].points.push(i);
        }
        let mut sym = Symbolic::new(n);
        let (mut off, mut lmax, mut kmax) = (0, 0, 0);
        for g in &mut self.groups {
            let chain: Vec<usize> = self
                .model
                .chain(g.link)
                .iter()
                .map(|e| n - 1 - e.dof)
                .collect();
            g.pattern = sym.add(&chain);
            g.off = off;
            off += 6 * g.pattern.len();
            lmax = lmax.max(g.pattern.len());
            kmax = kmax.max(g.points.len());
        }
        let np = self.slots.len();
        self.ws.jac = vec![0.0; off];
        self.ws.vr = vec![Vector6::zeros(); np];
        self.ws.rel = vec![Vector3::zeros(); np];
        self.ws.twist = vec![Vector6::zeros(); self.groups.len()];
        self.ws.link = LinkRows::new(kmax);
        self.ws.block = vec![0.0; 6 * (lmax + 1)];
        self.report.error.points = vec![PointError::default(); np];
        self.number_force_points();
    }

    fn number_force_points(&mut self) {
        let mut k = 0;
        for s in &mut self.slots {
            s.force_index = match s.cp.reference {
                Reference::Force { .. } => {
                    k += 1;
                    Some(k - 1)
                }
                _ => None,
            };
        }
    }
}

impl Severity {
    /// Lower-case name (`oscillatory`, `unstable`).
    pub fn as_str(self) -> &'static str {
        match self {
            Severity::Oscillatory => "oscillatory",
            Severity::Unstable => "unstable",
        }
    }
}
