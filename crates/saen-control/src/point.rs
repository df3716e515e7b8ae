//! Control points (§3.2): a site on the hand, one reference, per-axis weights.
//!
//! All references are in the robot's base frame. A point's *orientation* is
//! that of the link it sits on.

use nalgebra::{Matrix6, Point3, Rotation3, Unit, Vector3, Vector6};
use saen_model::{BodyPoint, Location, Robot};

use crate::ControlError;

/// Where a control point sits: a named location of the hand description, or
/// any point on a link.
#[derive(Debug, Clone, PartialEq)]
pub enum Site {
    /// A named location (`index.tip`, `palm.center`, …) with its normal.
    Location {
        /// The location's name.
        name: String,
        /// Link and point (link frame).
        point: BodyPoint,
        /// Outward unit normal in the link frame (`z_n` of eq. 7).
        normal: Unit<Vector3<f64>>,
    },
    /// A point on a link, optionally with an outward normal (link frame),
    /// which force control needs.
    Body {
        /// Link and point (link frame).
        point: BodyPoint,
        /// Outward unit normal in the link frame.
        normal: Option<Unit<Vector3<f64>>>,
    },
}

impl Site {
    /// The named location `name` of `robot` (error with "did you mean").
    pub fn location(robot: &Robot, name: &str) -> Result<Site, ControlError> {
        Ok(Site::from(robot.location(name)?))
    }

    /// The body point.
    pub fn body_point(&self) -> BodyPoint {
        match self {
            Site::Location { point, .. } | Site::Body { point, .. } => *point,
        }
    }

    /// The outward normal in the link frame, if known.
    pub fn normal(&self) -> Option<&Unit<Vector3<f64>>> {
        match self {
            Site::Location { normal, .. } => Some(normal),
            Site::Body { normal, .. } => normal.as_ref(),
        }
    }

    /// The location name, if the site is a named location.
    pub fn name(&self) -> Option<&str> {
        match self {
            Site::Location { name, .. } => Some(name),
            Site::Body { .. } => None,
        }
    }
}

impl From<&Location> for Site {
    fn from(l: &Location) -> Self {
        Site::Location {
            name: l.name.clone(),
            point: l.body_point(),
            normal: l.normal,
        }
    }
}

/// A 6×6 gain (`K_p` of eq. 6, `K_f` of eq. 8), diagonal shorthand allowed.
/// Rows and columns: linear x, y, z, then angular x, y, z.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gain6(Matrix6<f64>);

impl Gain6 {
    /// The same gain on all six axes.
    pub fn uniform(k: f64) -> Self {
        Self::diagonal([k; 6])
    }

    /// `diag(k)`.
    pub fn diagonal(k: [f64; 6]) -> Self {
        Self(Matrix6::from_diagonal(&Vector6::from_column_slice(&k)))
    }

    /// A full matrix.
    pub fn full(m: Matrix6<f64>) -> Self {
        Self(m)
    }

    /// `K v`.
    #[inline]
    pub fn apply(&self, v: &Vector6<f64>) -> Vector6<f64> {
        self.0 * v
    }

    /// The gain as a matrix.
    pub fn matrix(&self) -> Matrix6<f64> {
        self.0
    }

    fn is_finite(&self) -> bool {
        self.0.iter().all(|v| v.is_finite())
    }
}

/// The reference of one control point; each is turned into a velocity
/// reference `v_r` (6-D twist, base frame) every cycle.
#[derive(Debug, Clone, PartialEq)]
pub enum Reference {
    /// `v_r` given directly (eq. 2): linear m/s then angular rad/s.
    Velocity {
        /// The twist.
        twist: Vector6<f64>,
    },
    /// Reach a position and, if given, an orientation (eq. 3–6):
    /// `v_r = v_ff + K_p Δx`. Without a rotation the angular error is zero
    /// ("keep turning rate zero"); free the orientation with zero weights.
    /// `v_ff` is the reference trajectory's own velocity (zero for a fixed
    /// target, which is the seed's eq. 6 exactly); with it a moving reference
    /// is tracked without the lag `ṗ_r / K_p` of a pure P loop.
    Position {
        /// Target position of the point, base frame (m).
        position: Point3<f64>,
        /// Target orientation of the point's link frame, base frame.
        rotation: Option<Rotation3<f64>>,
        /// `K_p` (1/s).
        gain: Gain6,
        /// Feed-forward twist `v_ff` (m/s, rad/s; base frame).
        feedforward: Vector6<f64>,
    },
    /// Press with a normal force (eq. 7–8): `v_r = K_f (f_r − f) [z_n; 0]`.
    Force {
        /// Reference normal force (N, pressing is positive).
        force: f64,
        /// `K_f` (m/s per N).
        gain: Gain6,
    },
}

impl Reference {
    /// Default `K_p`: 10 1/s (an error decays by 5 % per 5 ms cycle).
    pub const DEFAULT_KP: f64 = 10.0;
    /// Default `K_f`: 0.01 m/s per N.
    pub const DEFAULT_KF: f64 = 0.01;

    /// A velocity reference.
    pub fn velocity(twist: [f64; 6]) -> Self {
        Reference::Velocity {
            twist: Vector6::from_column_slice(&twist),
        }
    }

    /// A position reference with the default gain.
    pub fn position(position: Point3<f64>, rotation: Option<Rotation3<f64>>) -> Self {
        Reference::Position {
            position,
            rotation,
            gain: Gain6::uniform(Self::DEFAULT_KP),
            feedforward: Vector6::zeros(),
        }
    }

    /// A force reference with the default gain.
    pub fn force(force: f64) -> Self {
        Reference::Force {
            force,
            gain: Gain6::uniform(Self::DEFAULT_KF),
        }
    }

    /// Checks that every number is finite.
    pub(crate) fn check(&self, point: usize) -> Result<(), ControlError> {
        let ok = match self {
            Reference::Velocity { twist } => twist.iter().all(|v| v.is_finite()),
            Reference::Position {
                position,
                rotation,
                gain,
                feedforward,
            } => {
                feedforward.iter().all(|v| v.is_finite())
                    && position.iter().all(|v| v.is_finite())
                    && rotation.is_none_or(|r| r.matrix().iter().all(|v| v.is_finite()))
                    && gain.is_finite()
            }
            Reference::Force { force, gain } => force.is_finite() && gain.is_finite(),
        };
        if ok {
            Ok(())
        } else {
            Err(ControlError::InvalidPoint {
                point,
                reason: "reference or gain is not finite",
            })
        }
    }
}

/// One control point: where, what, and how much each axis matters.
#[derive(Debug, Clone, PartialEq)]
pub struct ControlPoint {
    /// The site on the hand.
    pub site: Site,
    /// Its reference.
    pub reference: Reference,
    /// Per-axis weights (the point's block of `C`, eq. 11): linear x, y, z,
    /// angular x, y, z, each ≥ 0; a zero frees that axis.
    pub weight: [f64; 6],
}

impl ControlPoint {
    /// All six axes weighted 1.
    pub const ALL_AXES: [f64; 6] = [1.0; 6];
    /// Position only, orientation free.
    pub const POSITION_ONLY: [f64; 6] = [1.0, 1.0, 1.0, 0.0, 0.0, 0.0];

    /// A point with unit weights.
    pub fn new(site: Site, reference: Reference) -> Self {
        Self {
            site,
            reference,
            weight: Self::ALL_AXES,
        }
    }

    /// The same point with other weights.
    pub fn with_weight(mut self, weight: [f64; 6]) -> Self {
        self.weight = weight;
        self
    }

    /// Checks references, gains, weights and that force points have a normal.
    pub(crate) fn check(&self, point: usize) -> Result<(), ControlError> {
        self.reference.check(point)?;
        check_weight(&self.weight, point)?;
        if matches!(self.reference, Reference::Force { .. }) && self.site.normal().is_none() {
            return Err(ControlError::NoNormal { point });
        }
        Ok(())
    }
}

/// The largest weight of a control point's axis. Weights are relative (a
/// point's E share is its weight times its squared residual); past this a
/// square overflowed: 1e308 gave `E = inf` and an all-zero answer at rank 0
/// (issue 15). docs/limits.md.
pub const MAX_WEIGHT: f64 = 1e6;

pub(crate) fn check_weight(w: &[f64; 6], point: usize) -> Result<(), ControlError> {
    if w.iter()
        .all(|v| v.is_finite() && (0.0..=MAX_WEIGHT).contains(v))
    {
        Ok(())
    } else {
        Err(ControlError::InvalidPoint {
            point,
            reason: "weights must be finite, ≥ 0 and ≤ 1e6 (MAX_WEIGHT)",
        })
    }
}
