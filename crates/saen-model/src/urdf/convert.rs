//! Converting `urdf-rs` types into [`LinkSpec`]/[`JointSpec`] and a [`Model`].

use nalgebra::{IsometryMatrix3, Matrix3, Rotation3, Translation3, Vector3};

use super::elements::{ElementPos, scan};
use crate::error::{Element, Problem};
use crate::tree::{Geometry, Inertial, JointKind, JointSpec, Limits, LinkSpec, MimicSpec, Shape};
use crate::{Model, ModelError};

fn pose(p: &urdf_rs::Pose) -> IsometryMatrix3<f64> {
    let [x, y, z] = p.xyz.0;
    let [r, pi, ya] = p.rpy.0;
    IsometryMatrix3::from_parts(
        Translation3::new(x, y, z),
        Rotation3::from_euler_angles(r, pi, ya),
    )
}

fn finite(values: &[f64]) -> bool {
    values.iter().all(|v| v.is_finite())
}

fn pose_finite(p: &urdf_rs::Pose) -> bool {
    finite(&p.xyz.0) && finite(&p.rpy.0)
}

fn shape(g: &urdf_rs::Geometry) -> (Shape, bool) {
    match g {
        urdf_rs::Geometry::Box { size } => (
            Shape::Box {
                size: Vector3::from(size.0),
            },
            finite(&size.0) && size.0.iter().all(|v| *v >= 0.0),
        ),
        urdf_rs::Geometry::Cylinder { radius, length } => (
            Shape::Cylinder {
                radius: *radius,
                length: *length,
            },
            finite(&[*radius, *length]) && *radius >= 0.0 && *length >= 0.0,
        ),
        urdf_rs::Geometry::Capsule { radius, length } => (
            Shape::Capsule {
                radius: *radius,
                length: *length,
            },
            finite(&[*radius, *length]) && *radius >= 0.0 && *length >= 0.0,
        ),
        urdf_rs::Geometry::Sphere { radius } => (
            Shape::Sphere { radius: *radius },
            radius.is_finite() && *radius >= 0.0,
        ),
        urdf_rs::Geometry::Mesh { filename, scale } => {
            let s = scale.as_ref().map_or([1.0; 3], |s| s.0);
            (
                Shape::Mesh {
                    filename: filename.clone(),
                    scale: Vector3::from(s),
                },
                finite(&s),
            )
        }
    }
}

fn link_spec(l: &urdf_rs::Link, problems: &mut Vec<Problem>) -> LinkSpec {
    let el = || Element::Link {
        name: l.name.clone(),
    };
    let i = &l.inertial;
    let m = [
        i.inertia.ixx,
        i.inertia.ixy,
        i.inertia.ixz,
        i.inertia.iyy,
        i.inertia.iyz,
        i.inertia.izz,
    ];
    if !(finite(&m) && i.mass.value.is_finite() && pose_finite(&i.origin)) {
        problems.push(Problem::new(el(), "inertial has a non-finite number"));
    } else if i.mass.value < 0.0 {
        problems.push(Problem::new(el(), "mass is negative"));
    }
    let inertial = (i.mass.value > 0.0).then(|| Inertial {
        origin: pose(&i.origin),
        mass: i.mass.value,
        inertia: Matrix3::new(m[0], m[1], m[2], m[1], m[3], m[4], m[2], m[4], m[5]),
    });
    let mut geoms = |origin: &urdf_rs::Pose, g: &urdf_rs::Geometry, what: &str| {
        let (shape, ok) = shape(g);
        if !ok || !pose_finite(origin) {
            problems.push(Problem::new(
                el(),
                format!("{what} geometry has a non-finite or negative number"),
            ));
        }
        Geometry {
            origin: pose(origin),
            shape,
        }
    };
    let collisions = l
        .collision
        .iter()
        .map(|c| geoms(&c.origin, &c.geometry, "collision"))
        .collect();
    let visuals = l
        .visual
        .iter()
        .map(|v| geoms(&v.origin, &v.geometry, "visual"))
        .collect();
    LinkSpec {
        name: l.name.clone(),
        inertial,
        collisions,
        visuals,
    }
}

fn joint_spec(
    j: &urdf_rs::Joint,
    elements: &[ElementPos],
    text: &str,
    problems: &mut Vec<Problem>,
) -> Option<JointSpec> {
    let el = || Element::Joint {
        name: j.name.clone(),
    };
    let kind = match j.joint_type {
        urdf_rs::JointType::Revolute => JointKind::Revolute,
        urdf_rs::JointType::Continuous => JointKind::Continuous,
        urdf_rs::JointType::Prismatic => JointKind::Prismatic,
        urdf_rs::JointType::Fixed => JointKind::Fixed,
        ref other => {
            problems.push(Problem::new(el(), format!("joint type {other:?} is not supported (revolute, continuous, prismatic, fixed are)")));
            return None;
        }
    };
    let has_limit = elements
        .iter()
        .find(|e| e.tag == "joint" && e.name == j.name)
        .is_some_and(|e| text[e.range.clone()].contains("<limit"));
    if matches!(kind, JointKind::Revolute | JointKind::Prismatic) && !has_limit {
        problems.push(Problem::new(
            el(),
            format!("a {} joint needs a <limit> element", kind.as_str()),
        ));
    }
    let l = &j.limit;
    let unlimited_if_zero = |v: f64| {
        if v > 0.0 {
            v
        } else if v == 0.0 {
            f64::INFINITY
        } else {
            v
        }
    };
    let limits = Limits {
        lower: if kind == JointKind::Continuous {
            f64::NEG_INFINITY
        } else {
            l.lower
        },
        upper: if kind == JointKind::Continuous {
            f64::INFINITY
        } else {
            l.upper
        },
        velocity: unlimited_if_zero(l.velocity),
        effort: unlimited_if_zero(l.effort),
    };
    let (damping, friction) = j
        .dynamics
        .as_ref()
        .map_or((0.0, 0.0), |d| (d.damping, d.friction));
    Some(JointSpec {
        name: j.name.clone(),
        kind,
        parent: j.parent.link.clone(),
        child: j.child.link.clone(),
        origin: pose(&j.origin),
        axis: Vector3::from(j.axis.xyz.0),
        limits,
        mimic: j.mimic.as_ref().map(|m| MimicSpec {
            leader: m.joint.clone(),
            ratio: m.multiplier.unwrap_or(1.0),
            offset: m.offset.unwrap_or(0.0),
        }),
        damping,
        friction,
    })
}

fn attach_lines(problems: &mut [Problem], elements: &[ElementPos], text: &str) {
    for p in problems {
        let (tag, name) = match &p.element {
            Element::Link { name } => ("link", name),
            Element::Joint { name } => ("joint", name),
            Element::Robot => continue,
        };
        let Some(e) = elements.iter().find(|e| e.tag == tag && &e.name == name) else {
            continue;
        };
        p.line = Some(e.line);
        let Some((tags, attr)) = p.attribute else {
            continue;
        };
        if let Some(off) = super::magnitude::locate(&text[e.range.clone()], tags, attr) {
            let at = e.range.start + off;
            let line_start = text[..at].rfind('\n').map_or(0, |i| i + 1);
            p.line = Some(1 + text[..at].matches('\n').count());
            p.col = Some(1 + text[line_start..at].chars().count());
        }
    }
}

/// Parses URDF text into a validated [`Model`]. `file` names the source in
/// errors. Every structural problem is reported at once, with lines.
pub fn model_from_urdf_str(text: &str, file: &str) -> Result<Model, ModelError> {
    // The XML reader recurses per element level (a stack overflow at
    // 20,000); a URDF needs 5.
    if let Some(at) = saen_config::xml_depth(text, saen_config::MAX_XML_DEPTH) {
        return Err(ModelError::UrdfParse {
            file: file.to_string(),
            message: format!(
                "elements nested deeper than {} levels at byte {at} (docs/limits.md)",
                saen_config::MAX_XML_DEPTH
            ),
        });
    }
    let robot = urdf_rs::read_from_string(text).map_err(|e| ModelError::UrdfParse {
        file: file.to_string(),
        message: e.to_string(),
    })?;
    let elements = scan(text);
    let mut problems = Vec::new();
    let links: Vec<LinkSpec> = robot
        .links
        .iter()
        .map(|l| {
            super::magnitude::link(l, &mut problems);
            link_spec(l, &mut problems)
        })
        .collect();
    let joints: Vec<JointSpec> = robot
        .joints
        .iter()
        .filter_map(|j| {
            super::magnitude::joint(j, &mut problems);
            joint_spec(j, &elements, text, &mut problems)
        })
        .collect();
    let mut all = problems;
    match Model::from_specs(robot.name.clone(), links, joints) {
        Ok(m) if all.is_empty() => return Ok(m),
        Ok(_) => {}
        Err(p) => all.extend(p),
    }
    attach_lines(&mut all, &elements, text);
    all.sort_by_key(|p| p.line.unwrap_or(0));
    Err(ModelError::InvalidModel {
        file: file.to_string(),
        problems: all,
    })
}
