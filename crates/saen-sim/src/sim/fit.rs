//! The operator threading scissors onto the hand (`action = "fit"`).
//!
//! Ring centres in each half's frame are at `(−L, ∓o, ±t/2)` (handle length
//! `L`, ring offset `o`); in the pivot frame at opening angle θ, ring `b`
//! minus ring `a` is `(0, 2 (L sin(θ/2) + o cos(θ/2)), ∓t)`. The rings' axis
//! (the pivot frame's z) goes along ring `a`'s finger segment, so that the
//! finger passes through the ring; the rings' distance across that axis
//! fixes θ and the pivot frame's y axis, and the blades take the direction
//! closest to the requested one that is perpendicular to both. The
//! operator then holds the scissors still for a while and lets go: no joint
//! is made, contact and friction alone keep them on the fingers.

use nalgebra::{IsometryMatrix3, Point3, Rotation3, Translation3, Unit, Vector3};

use super::Sim;
use crate::SimError;
use crate::objects::Hold;
use crate::objects::scissors::{half_offset, ring_centre};
use crate::scenario::{ObjectKind, Placement, ScissorsSpec};

impl Sim {
    pub(crate) fn fit_scissors(
        &mut self,
        object: &str,
        [ring_a, ring_b]: [&str; 2],
        toward: &Vector3<f64>,
        hold: f64,
        [inset_a, inset_b]: [f64; 2],
    ) -> Result<(), SimError> {
        let i = self.object_index(object)?;
        let fail = |what: String| SimError::CannotFit {
            object: object.to_string(),
            what,
        };
        let ObjectKind::Scissors(spec) = self.objects[i].spec.kind.clone() else {
            return Err(fail("it is not a pair of scissors".into()));
        };
        let pa = self.ring_point(ring_a, inset_a)?;
        let pb = self.ring_point(ring_b, inset_b)?;
        let axis = self.finger_axis(ring_a).map_err(fail)?;
        let (pivot, theta) =
            fit_pose(&spec, &pa.into(), &pb.into(), &axis, toward).map_err(fail)?;
        self.set_present(i, true);
        let sides = [1.0, -1.0];
        for k in 0..self.objects[i].bodies.len() {
            self.objects[i].bodies[k].2 = half_offset(theta, sides[k.min(1)]);
        }
        self.objects[i].hold = Some(Hold {
            at: Placement::World(pivot),
            until: self.time() + hold,
            stiffness: None,
            springs: Vec::new(),
        });
        self.place(i, true)
    }

    /// World point `inset` below location `name`'s surface point.
    fn ring_point(&self, name: &str, inset: f64) -> Result<Vector3<f64>, SimError> {
        let pose = self.location_pose(name)?;
        let normal = self.location(name)?.normal;
        Ok(pose.translation.vector - pose.rotation * normal.as_ref() * inset)
    }

    /// World direction of the finger segment under location `name`.
    fn finger_axis(&self, name: &str) -> Result<Unit<Vector3<f64>>, String> {
        let link = self.location(name).map_err(|e| e.to_string())?.link;
        let along = self
            .robot
            .hand
            .segment_of(link)
            .map(|(_, _, seg)| seg.along)
            .ok_or_else(|| format!("`{name}` is not on a finger segment"))?;
        let pose = self
            .link_world(link)
            .ok_or_else(|| format!("`{name}`'s link has no pose"))?;
        Ok(Unit::new_normalize(pose.rotation * along.as_ref()))
    }
}

/// Pivot pose (world) and opening angle that put the ring centres of `spec`
/// at `pa` (half `a`) and, across the rings' axis `axis`, `pb` (half `b`),
/// blades toward `toward`.
pub(crate) fn fit_pose(
    spec: &ScissorsSpec,
    pa: &Point3<f64>,
    pb: &Point3<f64>,
    axis: &Unit<Vector3<f64>>,
    toward: &Vector3<f64>,
) -> Result<(IsometryMatrix3<f64>, f64), String> {
    let z = axis.into_inner();
    let chord = (pb - pa) - z * z.dot(&(pb - pa));
    let d = chord.norm();
    let (l, o) = (spec.handle_length, spec.ring_offset);
    let (lo, hi) = (
        spec.angle_limits[0].min(spec.angle_limits[1]),
        spec.angle_limits[0].max(spec.angle_limits[1]),
    );
    // Ring distance at opening θ; increasing while tan(θ/2) < L/o.
    let gap = |theta: f64| 2.0 * (l * (0.5 * theta).sin() + o * (0.5 * theta).cos());
    let (min, max) = (gap(lo), gap(hi));
    if !(d.is_finite() && d <= max) {
        return Err(format!(
            "the two ring locations are {d:.4} m apart across the rings' axis; \
             the rings open to at most {max:.4} m"
        ));
    }
    let theta = if d <= min {
        lo
    } else {
        let (mut a, mut b) = (lo, hi);
        for _ in 0..60 {
            let m = 0.5 * (a + b);
            if gap(m) < d { a = m } else { b = m }
        }
        0.5 * (a + b)
    };
    let y = Unit::try_new(chord, 1e-9)
        .ok_or_else(|| "the two ring locations lie on one finger axis".to_string())?
        .into_inner();
    let x = y.cross(&z);
    // Of the two blade directions perpendicular to the rings' axis and the
    // chord, the one closer to `toward`; z follows so the frame stays right-handed.
    let (x, z) = if x.dot(toward) >= 0.0 {
        (x, z)
    } else {
        (-x, -z)
    };
    let rot = Rotation3::from_basis_unchecked(&[x, y, z]);
    let mut ring_a_in_pivot = (half_offset(theta, 1.0) * ring_centre(spec, 1.0)).coords;
    ring_a_in_pivot.z = 0.0;
    let origin = pa.coords - rot * ring_a_in_pivot;
    Ok((
        IsometryMatrix3::from_parts(Translation3::from(origin), rot),
        theta,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rings_land_on_the_two_points() {
        for o in [0.0, 0.015] {
            rings_land(&ScissorsSpec {
                ring_offset: o,
                ..ScissorsSpec::default()
            });
        }
    }

    fn rings_land(spec: &ScissorsSpec) {
        let spec = spec.clone();
        let pa = Point3::new(0.5, 0.1, 0.3);
        let pb = Point3::new(0.5, 0.1, 0.34);
        let (pivot, theta) = fit_pose(&spec, &pa, &pb, &Vector3::y_axis(), &Vector3::x()).unwrap();
        for (side, p) in [(1.0, pa), (-1.0, pb)] {
            let mut c = ring_centre(&spec, side);
            c.z = 0.0;
            let ring = pivot * half_offset(theta, side) * c;
            assert!((ring - p).norm() < 1e-9, "{ring} vs {p}");
        }
        // Blades point forward (+x), the pivot is ahead of the rings.
        assert!((pivot.rotation * Vector3::x() - Vector3::x()).norm() < 1e-12);
        assert!(pivot.translation.vector.x > pa.x);
    }

    #[test]
    fn rings_too_far_apart_are_refused() {
        let spec = ScissorsSpec::default();
        let r = fit_pose(
            &spec,
            &Point3::origin(),
            &Point3::new(0.0, 0.5, 0.0),
            &Vector3::z_axis(),
            &Vector3::x(),
        );
        assert!(r.is_err());
    }
}
