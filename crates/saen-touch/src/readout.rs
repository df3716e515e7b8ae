//! [`TouchReadouts`]: from a frame to what control and events read — force
//! at a named location (the `f_i` of eq. 7, along the location's normal
//! `z_n`), contact yes/no, and total force and centre of pressure per link.
//!
//! A location's force is Σ pressure × area over the *working* taxels of its
//! footprint (see [`footprint`](crate::footprint)). A taxel is not working in
//! a frame when the frame flags it faulty, its value is not finite or above
//! [`MAX_PRESSURE`], or it was excluded with [`TouchReadouts::exclude`]; negative values count as 0.
//! A footprint with no working taxel reads [`Reading::NoData`], never 0, and
//! no readout is ever NaN. [`TouchReadouts::update`] allocates nothing.

use nalgebra::{Point3, Unit, Vector3};
use saen_model::hand::TaxelLayout;
use saen_model::{HandDescription, LinkId, Location};

use crate::by_link::ByLink;
use crate::footprint::{Footprints, ReadoutConfig};
use crate::{TaxelStatus, TouchError, TouchFrame};

/// Pressures above this (Pa) are no skin reading (a corrupt value); the
/// taxel counts as not working, which also keeps every sum finite.
pub const MAX_PRESSURE: f64 = 1e9;

/// Index of a location in the hand description, resolved once by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct LocationId(usize);

impl LocationId {
    /// Position in [`HandDescription::locations`].
    pub fn index(self) -> usize {
        self.0
    }
}

/// A force readout.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Reading {
    /// Normal force (N, ≥ 0, finite) over `taxels` working taxels.
    Measured {
        /// The force.
        force: f64,
        /// How many working taxels it was summed over.
        taxels: u32,
    },
    /// No working taxel under the footprint: the sensor cannot tell.
    NoData,
}

impl Reading {
    /// The force, if measured.
    pub fn force(self) -> Option<f64> {
        match self {
            Reading::Measured { force, .. } => Some(force),
            Reading::NoData => None,
        }
    }
}

/// Contact at a location or on a link.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Contact {
    /// Force at or above the threshold.
    Touching,
    /// Force below the threshold.
    Free,
    /// No working taxel to tell.
    NoData,
}

/// Total load on one link.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinkLoad {
    /// Sum of taxel forces on the link (N).
    pub force: Reading,
    /// Centre of pressure (link frame, m): the force-weighted mean of taxel
    /// positions; `None` without data or without force.
    pub center: Option<Point3<f64>>,
}

/// Preallocated readouts of one robot's touch sensor.
#[derive(Debug, Clone)]
pub struct TouchReadouts {
    config: ReadoutConfig,
    names: Vec<String>,
    normals: Vec<Unit<Vector3<f64>>>,
    area: Vec<f64>,
    position: Vec<[f64; 3]>,
    excluded: Vec<bool>,
    footprints: Footprints,
    by_link: ByLink,
    // Results of the last update.
    force: Vec<f64>,
    working: Vec<u32>,
    loc_force: Vec<f64>,
    loc_working: Vec<u32>,
    link_force: Vec<f64>,
    link_moment: Vec<[f64; 3]>,
    link_working: Vec<u32>,
    seq: u64,
    stamp: f64,
    not_working: usize,
    updated: bool,
}

impl TouchReadouts {
    /// Readouts of every location of `hand` over its taxel layout.
    pub fn new(hand: &HandDescription, config: ReadoutConfig) -> Result<Self, TouchError> {
        config.validate()?;
        let layout = &hand.taxels;
        let n = layout.len();
        let footprints = Footprints::new(hand, &config);
        let by_link = ByLink::new(layout);
        let links = by_link.links();
        let locs = footprints.len();
        Ok(Self {
            config,
            names: hand.locations().iter().map(|l| l.name.clone()).collect(),
            normals: hand.locations().iter().map(|l| l.normal).collect(),
            area: layout.taxels().iter().map(|t| t.area).collect(),
            position: layout
                .taxels()
                .iter()
                .map(|t| [t.position.x, t.position.y, t.position.z])
                .collect(),
            excluded: vec![false; n],
            footprints,
            by_link,
            force: vec![0.0; n],
            working: vec![0; n],
            loc_force: vec![0.0; locs],
            loc_working: vec![0; locs],
            link_force: vec![0.0; links],
            link_moment: vec![[0.0; 3]; links],
            link_working: vec![0; links],
            seq: 0,
            stamp: f64::NAN,
            not_working: n,
            updated: false,
        })
    }

    /// The settings.
    pub fn config(&self) -> &ReadoutConfig {
        &self.config
    }

    /// Number of taxels.
    pub fn taxel_count(&self) -> usize {
        self.area.len()
    }

    /// A location by name, with "did you mean" on a miss.
    pub fn location(&self, name: &str) -> Result<LocationId, TouchError> {
        match self.names.iter().position(|n| n == name) {
            Some(i) => Ok(LocationId(i)),
            None => Err(TouchError::UnknownLocation {
                name: name.to_string(),
                suggestion: saen_config::did_you_mean(name, self.names.iter().map(String::as_str))
                    .map(str::to_string),
            }),
        }
    }

    /// Adds a location that the hand description does not name (e.g. a
    /// task's own contact point), at setup. `layout` must be the one these
    /// readouts were made for. A name already known is refused.
    pub fn add_location(
        &mut self,
        layout: &TaxelLayout,
        location: &Location,
    ) -> Result<LocationId, TouchError> {
        if layout.len() != self.area.len() {
            return Err(TouchError::FrameSize {
                expected: self.area.len(),
                found: layout.len(),
            });
        }
        if self.names.contains(&location.name) {
            return Err(TouchError::DuplicateLocation {
                name: location.name.clone(),
            });
        }
        self.footprints.push(layout, location, &self.config);
        self.names.push(location.name.clone());
        self.normals.push(location.normal);
        self.loc_force.push(0.0);
        self.loc_working.push(0);
        Ok(LocationId(self.names.len() - 1))
    }

    /// Every location's id, in hand-description order (added ones last).
    pub fn locations(&self) -> impl Iterator<Item = (LocationId, &str)> {
        self.names
            .iter()
            .enumerate()
            .map(|(i, n)| (LocationId(i), n.as_str()))
    }

    /// The taxels a location reads (indices into the layout).
    pub fn footprint(&self, loc: LocationId) -> &[u32] {
        self.footprints.of(loc.0)
    }

    /// The location's outward normal in its link frame: `z_n` of eq. 7.
    pub fn normal(&self, loc: LocationId) -> Option<Unit<Vector3<f64>>> {
        self.normals.get(loc.0).copied()
    }

    /// Excludes (or re-admits) a taxel from all readouts from the next update
    /// on, e.g. one known bad from calibration.
    pub fn exclude(&mut self, taxel: usize, excluded: bool) -> Result<(), TouchError> {
        let count = self.excluded.len();
        match self.excluded.get_mut(taxel) {
            Some(e) => {
                *e = excluded;
                Ok(())
            }
            None => Err(TouchError::UnknownTaxel {
                index: taxel,
                count,
            }),
        }
    }

    /// Processes one frame into every readout. Fails only on a frame of the
    /// wrong size, leaving the previous results in place.
    pub fn update(&mut self, frame: &TouchFrame) -> Result<(), TouchError> {
        let n = self.area.len();
        if frame.pressure.len() != n || frame.status.len() != n {
            return Err(TouchError::FrameSize {
                expected: n,
                found: frame.pressure.len(),
            });
        }
        let mut not_working = 0;
        let taxels = frame
            .pressure
            .iter()
            .zip(&frame.status)
            .zip(&self.excluded)
            .zip(&self.area)
            .zip(self.force.iter_mut().zip(self.working.iter_mut()));
        for ((((&p, &status), &excluded), &area), (force, working)) in taxels {
            // `abs() <= MAX` is false for NaN and ±∞ too: one compare.
            let ok = status == TaxelStatus::Ok && p.abs() <= MAX_PRESSURE && !excluded;
            *working = u32::from(ok);
            *force = if ok { p.max(0.0) * area } else { 0.0 };
            not_working += usize::from(!ok);
        }
        self.not_working = not_working;
        let (force, working) = (&self.force, &self.working);
        let spans = self.footprints.offsets.windows(2);
        for ((f_out, w_out), span) in self
            .loc_force
            .iter_mut()
            .zip(&mut self.loc_working)
            .zip(spans)
        {
            let (mut f, mut w) = (0.0, 0u32);
            for &i in &self.footprints.taxels[span[0]..span[1]] {
                let i = i as usize;
                f += force[i];
                w += working[i];
            }
            *f_out = f;
            *w_out = w;
        }
        for link in 0..self.link_force.len() {
            let (mut f, mut m, mut w) = (0.0, [0.0; 3], 0u32);
            for &i in self.by_link.of_index(link) {
                let i = i as usize;
                let fi = force[i];
                let p = self.position[i];
                f += fi;
                m[0] += fi * p[0];
                m[1] += fi * p[1];
                m[2] += fi * p[2];
                w += working[i];
            }
            self.link_force[link] = f;
            self.link_moment[link] = m;
            self.link_working[link] = w;
        }
        self.seq = frame.seq;
        self.stamp = frame.stamp;
        self.updated = true;
        Ok(())
    }

    /// Scan number and stamp of the last frame processed (`None` before the
    /// first).
    pub fn frame(&self) -> Option<(u64, f64)> {
        self.updated.then_some((self.seq, self.stamp))
    }

    /// Taxels that were not working in the last frame.
    pub fn not_working(&self) -> usize {
        self.not_working
    }

    /// Per-taxel force of the last frame (N; 0 for taxels not working).
    pub fn taxel_forces(&self) -> &[f64] {
        &self.force
    }

    fn reading(&self, force: f64, working: u32) -> Reading {
        if !self.updated || working == 0 {
            Reading::NoData
        } else {
            Reading::Measured {
                force,
                taxels: working,
            }
        }
    }

    /// Normal force at a location (N), over its footprint.
    pub fn force(&self, loc: LocationId) -> Reading {
        match (self.loc_force.get(loc.0), self.loc_working.get(loc.0)) {
            (Some(&f), Some(&w)) => self.reading(f, w),
            _ => Reading::NoData,
        }
    }

    /// Contact at a location: force against the configured threshold.
    pub fn contact(&self, loc: LocationId) -> Contact {
        self.classify(self.force(loc))
    }

    fn classify(&self, r: Reading) -> Contact {
        match r {
            Reading::Measured { force, .. } if force >= self.config.contact_threshold => {
                Contact::Touching
            }
            Reading::Measured { .. } => Contact::Free,
            Reading::NoData => Contact::NoData,
        }
    }

    /// Total force and centre of pressure on a link.
    pub fn link_load(&self, link: LinkId) -> LinkLoad {
        let i = link.index();
        let (Some(&f), Some(&w), Some(m)) = (
            self.link_force.get(i),
            self.link_working.get(i),
            self.link_moment.get(i),
        ) else {
            return LinkLoad {
                force: Reading::NoData,
                center: None,
            };
        };
        let force = self.reading(f, w);
        let center = match force {
            Reading::Measured { force, .. } if force > 1e-12 => {
                Some(Point3::new(m[0] / force, m[1] / force, m[2] / force))
            }
            _ => None,
        };
        LinkLoad { force, center }
    }

    /// Contact on a link: total force against the configured threshold.
    pub fn link_contact(&self, link: LinkId) -> Contact {
        self.classify(self.link_load(link).force)
    }
}
