//! Types of the hand description.

use std::collections::HashMap;

use nalgebra::{Point3, Unit, Vector3};

use super::TaxelLayout;
use crate::{BodyPoint, LinkId, ModelError};
use saen_config::did_you_mean;

/// Which hand.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// A left hand.
    Left,
    /// A right hand.
    Right,
}

/// A named point on the hand surface with its outward normal, both in the
/// frame of `link`.
#[derive(Debug, Clone, PartialEq)]
pub struct Location {
    /// Full name, e.g. `index.distal.front`.
    pub name: String,
    /// The link the location is on.
    pub link: LinkId,
    /// Position in the link frame (m).
    pub point: Point3<f64>,
    /// Outward unit normal in the link frame (the `z_n` of eq. 7).
    pub normal: Unit<Vector3<f64>>,
    /// Whether the name was generated from the finger/palm geometry (false:
    /// listed under `[[locations]]`).
    pub generated: bool,
}

impl Location {
    /// The location as a point fixed on its link.
    pub fn body_point(&self) -> BodyPoint {
        BodyPoint::new(self.link, self.point)
    }
}

/// One finger segment, modelled as a capsule along `along` from the link
/// origin to `length` with radius `radius`. Directions are in the link frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    /// Segment name (`proximal`, `middle`, `distal`, `metacarpal`).
    pub name: String,
    /// Its link.
    pub link: LinkId,
    /// Joint-to-joint (distal: joint-to-tip) length (m).
    pub length: f64,
    /// Surface radius (m).
    pub radius: f64,
    /// Unit direction along the segment.
    pub along: Unit<Vector3<f64>>,
    /// Unit palmar direction.
    pub front: Unit<Vector3<f64>>,
    /// Unit direction toward the thumb side.
    pub radial: Unit<Vector3<f64>>,
}

/// A finger: its name and segments from the palm outward.
#[derive(Debug, Clone, PartialEq)]
pub struct Finger {
    /// `thumb`, `index`, `middle`, `ring` or `little` (other names allowed).
    pub name: String,
    /// Segments, proximal first.
    pub segments: Vec<Segment>,
}

/// The palm as a box on one link.
#[derive(Debug, Clone, PartialEq)]
pub struct Palm {
    /// The palm link.
    pub link: LinkId,
    /// Box centre in the link frame (m).
    pub center: Point3<f64>,
    /// Box side lengths along the link's x, y, z (m).
    pub size: Vector3<f64>,
    /// Unit palmar direction.
    pub front: Unit<Vector3<f64>>,
    /// Unit direction toward the thumb.
    pub radial: Unit<Vector3<f64>>,
}

impl Palm {
    /// Half the box's extent along a unit direction.
    pub fn half_extent(&self, d: &Vector3<f64>) -> f64 {
        0.5 * (d.x.abs() * self.size.x + d.y.abs() * self.size.y + d.z.abs() * self.size.z)
    }
}

/// One hand of a robot.
#[derive(Debug, Clone, PartialEq)]
pub struct Hand {
    /// Prefix of its location names (empty on single-hand robots).
    pub prefix: String,
    /// Left or right.
    pub side: Side,
    /// The palm.
    pub palm: Palm,
    /// The fingers, in file order.
    pub fingers: Vec<Finger>,
}

/// All hands of a robot and every named location on them.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct HandDescription {
    /// The hands.
    pub hands: Vec<Hand>,
    /// The touch sensor's measuring points (empty when the file lists no
    /// taxel patches).
    pub taxels: TaxelLayout,
    locations: Vec<Location>,
    by_name: HashMap<String, usize>,
}

impl HandDescription {
    /// A description from hands and locations (names must be unique; later
    /// duplicates are dropped — the file reader reports them first).
    pub fn new(hands: Vec<Hand>, locations: Vec<Location>) -> Self {
        let mut by_name = HashMap::new();
        let mut kept = Vec::with_capacity(locations.len());
        for l in locations {
            if !by_name.contains_key(&l.name) {
                by_name.insert(l.name.clone(), kept.len());
                kept.push(l);
            }
        }
        Self {
            hands,
            taxels: TaxelLayout::default(),
            locations: kept,
            by_name,
        }
    }

    /// The same description with a taxel layout (whose patches refer to
    /// these hands).
    pub fn with_taxels(mut self, taxels: TaxelLayout) -> Self {
        self.taxels = taxels;
        self
    }

    /// Index of a location in [`locations`](Self::locations), by name.
    pub fn location_index(&self, name: &str) -> Option<usize> {
        self.by_name.get(name).copied()
    }

    /// All locations: generated ones first (per hand: wrist, palm, fingers),
    /// then user-added ones, in file order.
    pub fn locations(&self) -> &[Location] {
        &self.locations
    }

    /// A location by name.
    pub fn location(&self, name: &str) -> Option<&Location> {
        self.by_name.get(name).map(|&i| &self.locations[i])
    }

    /// A location by name, or an error with the closest name.
    pub fn find(&self, name: &str) -> Result<&Location, ModelError> {
        self.location(name)
            .ok_or_else(|| ModelError::UnknownLocation {
                name: name.to_string(),
                suggestion: self.suggest(name).map(str::to_string),
            })
    }

    /// The closest location name to `name`, for "did you mean".
    pub fn suggest(&self, name: &str) -> Option<&str> {
        did_you_mean(name, self.locations.iter().map(|l| l.name.as_str()))
    }

    /// The segment a link belongs to, if it is a finger segment.
    pub fn segment_of(&self, link: LinkId) -> Option<(&Hand, &Finger, &Segment)> {
        self.hands.iter().find_map(|h| {
            h.fingers.iter().find_map(|f| {
                f.segments
                    .iter()
                    .find(|s| s.link == link)
                    .map(|s| (h, f, s))
            })
        })
    }
}
