//! From contact forces to taxel pressures: the piece the simulator feeds.
//!
//! The simulator knows, per physics step, which points of which links touch
//! something and with what force. [`ContactMapper::press`] turns one such
//! contact into taxel pressures:
//!
//! 1. the contact is **sensed** only if it lies on covered skin: within
//!    `1.1·reach + 0.5 mm` of some taxel of the same link, where `reach` is
//!    the distance from that taxel's centre to its grid cell's farthest
//!    corner (the slack allows for a contact point slightly inside the skin,
//!    as physics engines report them). A contact on bare skin, or on a link
//!    without taxels, reads nothing;
//! 2. its **normal force** is the part of the force pushing into the skin,
//!    `f_n = max(0, −F·n)`, with `n` the outward skin normal at the contact
//!    (given by the simulator, or else the nearest taxel's normal); the
//!    sensor measures normal pressure only (§3.2), so the tangential part is
//!    lost;
//! 3. with the skin's spread off, `f_n` lands on the nearest taxel; with a
//!    Gaussian spread of width σ, it is shared among the link's taxels within
//!    3σ that face the same way (`n_i·n > 0`), in proportion to
//!    `area_i · exp(−d_i²/2σ²)`. Shares add up to one, so the force a
//!    footprint reads back is the force pressed, wherever it lands.
//!
//! Pressure is force share over taxel area (Pa).

use nalgebra::{Point3, Unit, Vector3};
use saen_model::LinkId;
use saen_model::hand::TaxelLayout;

use crate::TouchError;
use crate::by_link::ByLink;

/// A contact force on the hand, as the simulator reports it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactLoad {
    /// The link touched.
    pub link: LinkId,
    /// Contact point in the link frame (m), on or near the skin surface.
    pub point: Point3<f64>,
    /// Force exerted **on the hand** by whatever it touches, in the link
    /// frame (N). Pressing into the skin means pointing against the outward
    /// normal.
    pub force: Vector3<f64>,
    /// Outward skin normal at the point (link frame), if known (physics
    /// contact manifolds give it; mind its sign). `None`: the nearest
    /// taxel's normal is used, which under-reads a push on a strongly curved
    /// spot such as a fingertip's pole.
    pub normal: Option<Unit<Vector3<f64>>>,
}

impl ContactLoad {
    /// A push of `newtons` straight into the skin at a point with outward
    /// normal `normal` (link frame).
    pub fn push(
        link: LinkId,
        point: Point3<f64>,
        normal: Unit<Vector3<f64>>,
        newtons: f64,
    ) -> Self {
        Self {
            link,
            point,
            force: -newtons * normal.into_inner(),
            normal: Some(normal),
        }
    }
}

/// A contact sensed by [`ContactMapper::press`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pressed {
    /// Normal force put onto taxels (N); 0 when not sensed.
    pub force: f64,
    /// The nearest taxel, when the contact was on covered skin.
    pub nearest: Option<usize>,
}

/// Taxel geometry laid out for the per-contact search, plus a scratch buffer
/// so that pressing allocates nothing.
#[derive(Debug, Clone)]
pub struct ContactMapper {
    position: Vec<Point3<f64>>,
    normal: Vec<Vector3<f64>>,
    area: Vec<f64>,
    reach2: Vec<f64>,
    by_link: ByLink,
    sigma: f64,
    weights: Vec<f64>,
}

/// How far, in units of a taxel's cell reach, a contact may be from it.
const CAPTURE: f64 = 1.1;
/// Plus this much (m).
const CAPTURE_SLACK: f64 = 0.0005;

impl ContactMapper {
    /// A mapper for `layout` with Gaussian spread of width `sigma` (m;
    /// 0 = no spread, all force on the nearest taxel).
    pub fn new(layout: &TaxelLayout, sigma: f64) -> Result<Self, TouchError> {
        if !sigma.is_finite() || sigma < 0.0 {
            return Err(TouchError::BadSetting {
                name: "spread",
                value: sigma,
                reason: "must be a finite width ≥ 0 (m)",
            });
        }
        let by_link = ByLink::new(layout);
        let weights = vec![0.0; by_link.max_per_link()];
        let t = layout.taxels();
        Ok(Self {
            position: t.iter().map(|t| t.position).collect(),
            normal: t.iter().map(|t| t.normal.into_inner()).collect(),
            area: t.iter().map(|t| t.area).collect(),
            reach2: t
                .iter()
                .map(|t| (CAPTURE * t.reach + CAPTURE_SLACK).powi(2))
                .collect(),
            by_link,
            sigma,
            weights,
        })
    }

    /// Number of taxels.
    pub fn len(&self) -> usize {
        self.area.len()
    }

    /// Whether there are no taxels.
    pub fn is_empty(&self) -> bool {
        self.area.is_empty()
    }

    /// The spread width σ (m).
    pub fn sigma(&self) -> f64 {
        self.sigma
    }

    /// The taxel nearest to a contact point when the point lies on covered
    /// skin of `link` (the rule of step 1 above: within `1.1·reach + 0.5 mm`
    /// of some taxel of that link); `None` on bare skin, on a link without
    /// taxels, or for a non-finite point. [`press`](Self::press) senses
    /// exactly the contacts this accepts.
    pub fn covering(&self, link: LinkId, point: &Point3<f64>) -> Option<usize> {
        if !point.coords.iter().all(|v| v.is_finite()) {
            return None;
        }
        let mut nearest = None;
        let mut best = f64::INFINITY;
        let mut covered = false;
        for &i in self.by_link.of(link) {
            let i = i as usize;
            let d2 = (self.position[i] - point).norm_squared();
            covered |= d2 <= self.reach2[i];
            if d2 < best {
                best = d2;
                nearest = Some(i);
            }
        }
        nearest.filter(|_| covered)
    }

    /// Adds the pressure of one contact to `pressure` (Pa, one per taxel;
    /// must have [`len`](Self::len) entries, or nothing is added). Non-finite
    /// contacts are ignored.
    pub fn press(&mut self, c: &ContactLoad, pressure: &mut [f64]) -> Pressed {
        let none = Pressed {
            force: 0.0,
            nearest: None,
        };
        if pressure.len() != self.len()
            || !c
                .point
                .coords
                .iter()
                .chain(c.force.iter())
                .all(|v| v.is_finite())
        {
            return none;
        }
        let on_link = self.by_link.of(c.link);
        let mut nearest = None;
        let mut best = f64::INFINITY;
        let mut covered = false;
        for &i in on_link {
            let i = i as usize;
            let d2 = (self.position[i] - c.point).norm_squared();
            covered |= d2 <= self.reach2[i];
            if d2 < best {
                best = d2;
                nearest = Some(i);
            }
        }
        let Some(j) = nearest.filter(|_| covered) else {
            return none;
        };
        let n_c = c.normal.map_or(self.normal[j], Unit::into_inner);
        if !n_c.iter().all(|v| v.is_finite()) {
            return none;
        }
        let f_n = (-c.force.dot(&n_c)).max(0.0);
        let sensed = Pressed {
            force: f_n,
            nearest: Some(j),
        };
        if f_n == 0.0 {
            return sensed;
        }
        if self.sigma == 0.0 {
            pressure[j] += f_n / self.area[j];
            return sensed;
        }
        let reach2 = 9.0 * self.sigma * self.sigma;
        let inv = 1.0 / (2.0 * self.sigma * self.sigma);
        // Exponents relative to the nearest taxel's, so its weight is its
        // area and nothing underflows into denormals for a tiny σ.
        let d2_near = best;
        let mut total = 0.0;
        for (k, &i) in on_link.iter().enumerate() {
            let i = i as usize;
            let d2 = (self.position[i] - c.point).norm_squared();
            let w = if (d2 <= reach2 && self.normal[i].dot(&n_c) > 0.0) || i == j {
                self.area[i] * (-(d2 - d2_near).max(0.0) * inv).exp()
            } else {
                0.0
            };
            self.weights[k] = w;
            total += w;
        }
        for (k, &i) in on_link.iter().enumerate() {
            let w = self.weights[k];
            if w > 0.0 {
                let i = i as usize;
                pressure[i] += f_n * w / (total * self.area[i]);
            }
        }
        sensed
    }

    /// Sets `pressure` to the pressure of all `contacts` (zero elsewhere);
    /// returns the total normal force sensed (N).
    pub fn map(&mut self, contacts: &[ContactLoad], pressure: &mut [f64]) -> f64 {
        pressure.iter_mut().for_each(|p| *p = 0.0);
        contacts.iter().map(|c| self.press(c, pressure).force).sum()
    }
}
