//! Where a hand has no taxels: the skin on which a contact is not sensed.
//!
//! [`bare_skin`] samples every finger segment's capsule and the palm box's
//! four side faces on a fine grid and asks [`ContactMapper::covering`] —
//! the very rule the simulated skin senses by — whether each sample is on
//! covered skin; links with collision shapes that are neither a described
//! segment nor the palm, and carry no taxels, are bare as a whole. What
//! `saen check` and docs/touch.md list, and why a contact there reads
//! nothing (issue 10).

use std::f64::consts::PI;

use saen_model::hand::taxels::{capsule_at, capsule_profile, palm_along, palm_face_axes};
use saen_model::hand::{PalmFace, Segment};
use saen_model::{LinkId, Robot};

use crate::ContactMapper;

/// Samples along a segment's profile and across a palm face.
const ALONG: usize = 48;
/// Samples around a segment, per quarter, and across a palm face.
const AROUND: usize = 12;

/// The bare skin of one link.
#[derive(Debug, Clone, PartialEq)]
pub struct BareSkin {
    /// The link.
    pub link: LinkId,
    /// The link's name.
    pub link_name: String,
    /// What the hand description calls it (`index.middle`, `palm`), or the
    /// link name for links it does not describe.
    pub part: String,
    /// Bare fraction (0–1) per side: `front`, `radial`, `back`, `ulnar` (a
    /// segment's quarters around its axis, ±45° about each; the palm's four
    /// side faces). Empty for a link bare as a whole.
    pub sides: Vec<(&'static str, f64)>,
}

impl BareSkin {
    /// Whether the whole link is bare (no taxels on it).
    pub fn whole(&self) -> bool {
        self.sides.is_empty() || self.sides.iter().all(|(_, f)| *f >= 1.0)
    }

    /// One line: `index.middle (index_middle): back 100%, radial 50%, ulnar 50%`.
    pub fn describe(&self) -> String {
        let head = if self.part == self.link_name {
            self.part.clone()
        } else {
            format!("{} ({})", self.part, self.link_name)
        };
        if self.whole() {
            return format!("{head}: all of it (no taxels)");
        }
        let sides: Vec<String> = self
            .sides
            .iter()
            .filter(|(_, f)| *f > 0.0)
            .map(|(s, f)| format!("{s} {:.0}%", 100.0 * f))
            .collect();
        format!("{head}: {}", sides.join(", "))
    }
}

const SIDES: [&str; 4] = ["front", "radial", "back", "ulnar"];

fn segment_bare(m: &ContactMapper, seg: &Segment) -> Vec<(&'static str, f64)> {
    let profile = capsule_profile(seg);
    SIDES
        .iter()
        .enumerate()
        .map(|(q, side)| {
            let mut bare = 0usize;
            for i in 0..ALONG {
                let s = (i as f64 + 0.5) / ALONG as f64 * profile;
                for j in 0..AROUND {
                    let phi = q as f64 * PI / 2.0 - PI / 4.0
                        + (j as f64 + 0.5) / AROUND as f64 * PI / 2.0;
                    let p = capsule_at(seg, s, phi);
                    bare += usize::from(m.covering(seg.link, &p.position).is_none());
                }
            }
            (*side, bare as f64 / (ALONG * AROUND) as f64)
        })
        .collect()
}

fn palm_bare(m: &ContactMapper, robot: &Robot, hand: usize) -> Vec<(&'static str, f64)> {
    let h = &robot.hand.hands[hand];
    let palm = &h.palm;
    let a = palm_along(palm, h.side);
    [
        PalmFace::Front,
        PalmFace::Radial,
        PalmFace::Back,
        PalmFace::Ulnar,
    ]
    .iter()
    .map(|&face| {
        let (n, v) = palm_face_axes(palm, face);
        let (ha, hv, hn) = (
            palm.half_extent(&a),
            palm.half_extent(&v),
            palm.half_extent(&n),
        );
        let mut bare = 0usize;
        for i in 0..ALONG {
            for j in 0..ALONG {
                let u = (i as f64 + 0.5) / ALONG as f64 * 2.0 - 1.0;
                let w = (j as f64 + 0.5) / ALONG as f64 * 2.0 - 1.0;
                let p = palm.center + n * hn + a * (ha * u) + v * (hv * w);
                bare += usize::from(m.covering(palm.link, &p).is_none());
            }
        }
        (face.as_str(), bare as f64 / (ALONG * ALONG) as f64)
    })
    .collect()
}

/// Every link of `robot` with bare skin, in link order: described finger
/// segments and palms with the bare fraction of each side, and links with
/// collision shapes but no taxels and no description as wholes. Links
/// fully covered are left out.
pub fn bare_skin(robot: &Robot) -> Vec<BareSkin> {
    let Ok(mapper) = ContactMapper::new(&robot.hand.taxels, 0.0) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for (link, l) in robot.model.link_ids().zip(robot.model.links()) {
        let mut part = None;
        let mut sides = Vec::new();
        for (k, h) in robot.hand.hands.iter().enumerate() {
            for f in &h.fingers {
                for seg in f.segments.iter().filter(|s| s.link == link) {
                    part = Some(format!("{}{}.{}", h.prefix, f.name, seg.name));
                    sides = segment_bare(&mapper, seg);
                }
            }
            if h.palm.link == link && part.is_none() {
                part = Some(format!("{}palm", h.prefix));
                sides = palm_bare(&mapper, robot, k);
            }
        }
        let has_taxels = robot.hand.taxels.taxels().iter().any(|t| t.link == link);
        let bare = match &part {
            Some(_) => sides.iter().any(|(_, f)| *f > 0.0),
            None => !l.collisions.is_empty() && !has_taxels,
        };
        if bare {
            out.push(BareSkin {
                link,
                link_name: l.name.clone(),
                part: part.unwrap_or_else(|| l.name.clone()),
                sides,
            });
        }
    }
    out
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn the_right_hands_little_finger_and_every_segments_back_are_bare() {
        let robot = Robot::load("right-hand").unwrap();
        let bare = bare_skin(&robot);
        let find = |part: &str| bare.iter().find(|b| b.part == part).unwrap();
        assert!(find("little.distal").whole());
        let index = find("index.distal");
        assert!(!index.whole());
        let side = |b: &BareSkin, s: &str| b.sides.iter().find(|(n, _)| *n == s).unwrap().1;
        assert!(side(index, "front") < 0.01, "{}", index.describe());
        // The front half is covered; the capture margin (1.1 cell reach +
        // 0.5 mm) reaches a little past the patch's edges and, on the caps,
        // over the poles: most of the back and a quarter of each side stay bare.
        assert!(side(index, "back") > 0.7, "{}", index.describe());
        assert!(
            (0.1..0.5).contains(&side(index, "radial")),
            "{}",
            index.describe()
        );
    }

    #[test]
    fn covering_accepts_exactly_the_contacts_press_senses() {
        let robot = Robot::load("right-hand").unwrap();
        let mut m = ContactMapper::new(&robot.hand.taxels, 0.0).unwrap();
        let mut pressure = vec![0.0; m.len()];
        let link = robot.model.link_id("index_distal").unwrap();
        let n = nalgebra::Unit::new_normalize(nalgebra::Vector3::new(0.0, 0.0, -1.0));
        let (mut on, mut off) = (0, 0);
        for i in 0..30 {
            for k in 0..30 {
                let p = nalgebra::Point3::new(
                    -0.005 + 0.055 * i as f64 / 29.0,
                    0.0,
                    -0.016 + 0.032 * k as f64 / 29.0,
                );
                let c = crate::ContactLoad::push(link, p, n, 1.0);
                let sensed = m.press(&c, &mut pressure).nearest;
                assert_eq!(m.covering(link, &p), sensed, "{p:?}");
                if sensed.is_some() { on += 1 } else { off += 1 }
            }
        }
        assert!(on > 50 && off > 50, "{on} covered, {off} bare");
    }
}
