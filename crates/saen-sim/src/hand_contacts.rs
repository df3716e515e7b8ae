//! Every contact on the hand, in the robot's base frame, with whether the
//! touch sensor's covered skin sensed it — what a run record shows and what
//! the run summary counts, so that a touch the readouts never see is
//! explained (issue 10: a finger that lands on skin no location watches, or
//! on skin without taxels).
//!
//! [`SimPlant`](crate::SimPlant) fills a buffer of at most
//! [`MAX_HAND_CONTACTS`] contacts after every control period (set up once,
//! nothing allocates per cycle) and keeps a [`ContactTally`] per link over
//! the run.

use nalgebra::{IsometryMatrix3, Point3, Unit, Vector3};
use saen_model::LinkId;

use crate::BodyId;

/// How many contacts per cycle [`SimPlant::hand_contacts`](crate::SimPlant::hand_contacts)
/// lists; more are counted in
/// [`SimPlant::hand_contacts_dropped`](crate::SimPlant::hand_contacts_dropped). The
/// scissors scene has about 35 contact points, so 256 leaves room for hands
/// in clutter.
pub const MAX_HAND_CONTACTS: usize = 256;

/// One contact point on the hand.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HandContact {
    /// The link touched.
    pub link: LinkId,
    /// Contact point on the link's surface (m), robot base frame.
    pub point: Point3<f64>,
    /// Outward unit normal of the link's surface there, robot base frame.
    pub normal: Unit<Vector3<f64>>,
    /// Normal force pressing on the link (N, > 0).
    pub force: f64,
    /// The nearest taxel when the point lies on covered skin (the touch
    /// sensor took its force); `None` on bare skin.
    pub taxel: Option<usize>,
    /// What touches the link.
    pub other: BodyId,
}

impl HandContact {
    /// Whether covered skin sensed it.
    pub fn sensed(&self) -> bool {
        self.taxel.is_some()
    }

    /// The contact from a link-frame point and normal, given the link's pose
    /// in the base frame.
    pub(crate) fn in_base(
        link: LinkId,
        link_in_base: &IsometryMatrix3<f64>,
        p: &crate::ContactPoint,
        taxel: Option<usize>,
    ) -> Self {
        Self {
            link,
            point: link_in_base * p.point,
            normal: Unit::new_unchecked(link_in_base.rotation * p.normal.into_inner()),
            force: p.force,
            taxel,
            other: p.other,
        }
    }
}

/// What one link felt over a run, counted once per control cycle.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct LinkTally {
    /// Cycles with at least one contact on the link.
    pub cycles: u64,
    /// Cycles with at least one contact on its bare skin (no taxel there).
    pub bare_cycles: u64,
    /// Contact points on bare skin, summed over cycles.
    pub bare_points: u64,
    /// Largest normal force of one contact point (N).
    pub peak_force: f64,
    /// Largest normal force of one contact point on bare skin (N).
    pub peak_bare_force: f64,
}

/// [`LinkTally`] of every link (indexed by `LinkId::index`).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ContactTally {
    links: Vec<LinkTally>,
    /// Per link, this cycle: (touched, touched on bare skin).
    seen: Vec<(bool, bool)>,
}

impl ContactTally {
    /// A tally over `links` links.
    pub fn new(links: usize) -> Self {
        Self {
            links: vec![LinkTally::default(); links],
            seen: vec![(false, false); links],
        }
    }

    /// Per link, by `LinkId::index`.
    pub fn links(&self) -> &[LinkTally] {
        &self.links
    }

    /// Counts one cycle's contacts. Allocates nothing.
    pub fn add_cycle(&mut self, contacts: &[HandContact]) {
        self.seen.iter_mut().for_each(|s| *s = (false, false));
        for c in contacts {
            let i = c.link.index();
            let (Some(t), Some(seen)) = (self.links.get_mut(i), self.seen.get_mut(i)) else {
                continue;
            };
            seen.0 = true;
            t.peak_force = t.peak_force.max(c.force);
            if !c.sensed() {
                seen.1 = true;
                t.bare_points += 1;
                t.peak_bare_force = t.peak_bare_force.max(c.force);
            }
        }
        for (t, &(touched, bare)) in self.links.iter_mut().zip(&self.seen) {
            t.cycles += u64::from(touched);
            t.bare_cycles += u64::from(bare);
        }
    }
}

/// The run summary's contact lines: per link touched, the cycles with a
/// contact, the cycles with a contact on bare skin (which no taxel sensed),
/// and the peak forces. Empty when nothing touched the hand.
pub fn contact_summary(plant: &crate::SimPlant) -> String {
    use std::fmt::Write as _;
    let links = plant.sim().robot().model.links();
    let tally = plant.contact_tally().links();
    let mut out = String::new();
    if tally.iter().all(|t| t.cycles == 0) {
        return out;
    }
    let bare: u64 = tally.iter().map(|t| t.bare_cycles).sum();
    let _ = writeln!(
        out,
        "contacts per link (cycles touched; cycles on bare skin, not sensed; peak N):{}",
        if bare == 0 {
            " every contact was on covered skin"
        } else {
            ""
        }
    );
    for (link, t) in links.iter().zip(tally) {
        if t.cycles == 0 {
            continue;
        }
        let _ = write!(
            out,
            "  {:<18} {:6} touched, peak {:6.2} N",
            link.name, t.cycles, t.peak_force
        );
        if t.bare_cycles > 0 {
            let _ = write!(
                out,
                "; {:6} on bare skin ({} points, peak {:.2} N)",
                t.bare_cycles, t.bare_points, t.peak_bare_force
            );
        }
        out.push('\n');
    }
    out
}
