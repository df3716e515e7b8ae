//! Magnitude limits on a URDF's numbers (docs/limits.md): a finite but
//! absurd value (a 1e308 kg link, a 1e308 N·m effort, a mimic multiplier of
//! 1e308) would load and then overflow in the simulator or the controller
//! far from the file; it is refused at load, at its attribute's
//! `file:line:col`. Non-finite values are refused elsewhere
//! ([`super::convert`], the tree's construction).

use crate::error::{Element, Problem};

/// Heaviest link (kg).
pub const MAX_MASS: f64 = 1e4;
/// Largest inertia tensor entry (kg·m²).
pub const MAX_INERTIA: f64 = 1e4;
/// Largest coordinate of an origin, and largest geometry size (m).
pub const MAX_LENGTH: f64 = 1e3;
/// Largest joint effort limit (N·m or N).
pub const MAX_EFFORT: f64 = 1e6;
/// Largest joint velocity limit (rad/s or m/s).
pub const MAX_SPEED: f64 = 1e4;
/// Largest joint position limit, either sign (rad or m).
pub const MAX_JOINT_POSITION: f64 = 1e4;
/// Largest mimic multiplier, either sign.
pub const MAX_MIMIC_MULTIPLIER: f64 = 1e3;
/// Largest joint damping or friction.
pub const MAX_DYNAMICS: f64 = 1e6;

struct Check<'a> {
    element: &'a dyn Fn() -> Element,
    problems: &'a mut Vec<Problem>,
}

impl Check<'_> {
    /// `values` (finite ones only) must have `|v| ≤ max`.
    fn max(
        &mut self,
        values: &[f64],
        max: f64,
        what: &str,
        at: (&'static [&'static str], &'static str),
    ) {
        if let Some(v) = values.iter().find(|v| v.is_finite() && v.abs() > max) {
            self.problems.push(
                Problem::new(
                    (self.element)(),
                    format!("{what} {v:e} is beyond the limit of {max:e} (docs/limits.md)"),
                )
                .at(at.0, at.1),
            );
        }
    }
}

/// A link's mass, inertia and origins.
pub(crate) fn link(l: &urdf_rs::Link, problems: &mut Vec<Problem>) {
    let element = || Element::Link {
        name: l.name.clone(),
    };
    let mut c = Check {
        element: &element,
        problems,
    };
    let i = &l.inertial;
    c.max(
        &[i.mass.value],
        MAX_MASS,
        "mass (kg)",
        (&["inertial", "mass"], "value"),
    );
    let m = &i.inertia;
    c.max(
        &[m.ixx, m.ixy, m.ixz, m.iyy, m.iyz, m.izz],
        MAX_INERTIA,
        "inertia (kg·m²)",
        (&["inertial", "inertia"], "ixx"),
    );
    c.max(
        &i.origin.xyz.0,
        MAX_LENGTH,
        "inertial origin (m)",
        (&["inertial", "origin"], "xyz"),
    );
    let geometries = l
        .visual
        .iter()
        .map(|v| (&v.origin, &v.geometry))
        .chain(l.collision.iter().map(|c| (&c.origin, &c.geometry)));
    for (origin, g) in geometries {
        let size: Vec<f64> = match g {
            urdf_rs::Geometry::Box { size } => size.0.to_vec(),
            urdf_rs::Geometry::Cylinder { radius, length }
            | urdf_rs::Geometry::Capsule { radius, length } => vec![*radius, *length],
            urdf_rs::Geometry::Sphere { radius } => vec![*radius],
            urdf_rs::Geometry::Mesh { scale, .. } => {
                scale.as_ref().map_or(vec![], |s| s.0.to_vec())
            }
        };
        c.max(&size, MAX_LENGTH, "geometry size (m)", (&["geometry"], ""));
        c.max(
            &origin.xyz.0,
            MAX_LENGTH,
            "geometry origin (m)",
            (&["origin"], "xyz"),
        );
    }
}

/// A joint's origin, limits, mimic and dynamics.
pub(crate) fn joint(j: &urdf_rs::Joint, problems: &mut Vec<Problem>) {
    let element = || Element::Joint {
        name: j.name.clone(),
    };
    let mut c = Check {
        element: &element,
        problems,
    };
    c.max(
        &j.origin.xyz.0,
        MAX_LENGTH,
        "origin (m)",
        (&["origin"], "xyz"),
    );
    let l = &j.limit;
    c.max(
        &[l.effort],
        MAX_EFFORT,
        "effort limit",
        (&["limit"], "effort"),
    );
    c.max(
        &[l.velocity],
        MAX_SPEED,
        "velocity limit",
        (&["limit"], "velocity"),
    );
    c.max(
        &[l.lower],
        MAX_JOINT_POSITION,
        "lower limit",
        (&["limit"], "lower"),
    );
    c.max(
        &[l.upper],
        MAX_JOINT_POSITION,
        "upper limit",
        (&["limit"], "upper"),
    );
    if let Some(m) = &j.mimic {
        c.max(
            &[m.multiplier.unwrap_or(1.0)],
            MAX_MIMIC_MULTIPLIER,
            "mimic multiplier",
            (&["mimic"], "multiplier"),
        );
        c.max(
            &[m.offset.unwrap_or(0.0)],
            MAX_JOINT_POSITION,
            "mimic offset",
            (&["mimic"], "offset"),
        );
    }
    if let Some(d) = &j.dynamics {
        c.max(
            &[d.damping],
            MAX_DYNAMICS,
            "damping",
            (&["dynamics"], "damping"),
        );
        c.max(
            &[d.friction],
            MAX_DYNAMICS,
            "friction",
            (&["dynamics"], "friction"),
        );
    }
}

/// Byte offset of the attribute `attr` of the tag reached through `tags`
/// inside `element` (text of one element); the last tag's start when
/// `attr` is empty or absent.
pub(crate) fn locate(element: &str, tags: &[&str], attr: &str) -> Option<usize> {
    let mut at = 0;
    for tag in tags {
        let open = format!("<{tag}");
        let mut from = at;
        loop {
            let i = from + element[from..].find(&open)?;
            let next = element[i + open.len()..].chars().next();
            from = i + open.len();
            if next.is_some_and(|c| c.is_whitespace() || c == '/' || c == '>') {
                at = i;
                break;
            }
        }
    }
    if attr.is_empty() {
        return Some(at);
    }
    let end = at + element[at..].find('>')?;
    let tag_text = &element[at..end];
    let mut from = 0;
    while let Some(i) = tag_text[from..].find(attr) {
        let i = from + i;
        let before = tag_text[..i].chars().next_back();
        let after = tag_text[i + attr.len()..].trim_start();
        if before.is_some_and(char::is_whitespace) && after.starts_with('=') {
            return Some(at + i);
        }
        from = i + attr.len();
    }
    Some(at)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn locate_finds_nested_attributes() {
        let e = "<link name=\"a\">\n  <inertial>\n    <origin xyz=\"0 0 0\"/>\n    <mass  value=\"1e308\"/>\n  </inertial>\n</link>";
        let i = locate(e, &["inertial", "mass"], "value").unwrap();
        assert!(e[i..].starts_with("value=\"1e308\""));
        let o = locate(e, &["inertial", "origin"], "xyz").unwrap();
        assert!(e[o..].starts_with("xyz="));
        assert_eq!(locate(e, &["visual"], "xyz"), None);
        // `<mass` must not match `<massive`.
        assert_eq!(locate("<massive value=\"1\"/>", &["mass"], "value"), None);
    }
}
