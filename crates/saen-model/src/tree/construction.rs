//! Building a [`Model`] from name-based specs: every structural problem is
//! found and reported, then links and joints are put in depth-first order.

use std::collections::HashMap;

use nalgebra::{Unit, Vector3};

use super::joint::AxisKind;
use super::{
    ChainEntry, Coupling, Joint, JointId, JointKind, JointSpec, Limits, Link, LinkId, LinkSpec,
    Model,
};
use crate::error::{Element, Problem};

fn joint_el(name: &str) -> Element {
    Element::Joint {
        name: name.to_string(),
    }
}

fn link_el(name: &str) -> Element {
    Element::Link {
        name: name.to_string(),
    }
}

/// Per-joint checks that need no other element.
fn check_joint(j: &JointSpec, problems: &mut Vec<Problem>) {
    let el = || joint_el(&j.name);
    let t = j.origin.translation.vector;
    let r = j.origin.rotation.matrix();
    if !t.iter().chain(r.iter()).all(|v| v.is_finite()) {
        problems.push(Problem::new(el(), "origin has a non-finite number"));
    }
    if j.kind.is_movable() {
        if !j.axis.iter().all(|v| v.is_finite()) {
            problems.push(Problem::new(el(), "axis has a non-finite number"));
        } else if j.axis.norm() < 1e-9 {
            problems.push(Problem::new(el(), "axis has zero length"));
        }
    }
    let l = &j.limits;
    if l.lower.is_nan() || l.upper.is_nan() || l.velocity.is_nan() || l.effort.is_nan() {
        problems.push(Problem::new(el(), "limit has a NaN"));
    } else if l.lower > l.upper {
        problems.push(Problem::new(
            el(),
            format!("limit lower ({}) > upper ({})", l.lower, l.upper),
        ));
    }
    if l.velocity < 0.0 || l.effort < 0.0 {
        problems.push(Problem::new(el(), "velocity and effort limits must be ≥ 0"));
    }
    if !(j.damping.is_finite() && j.friction.is_finite()) {
        problems.push(Problem::new(el(), "dynamics has a non-finite number"));
    }
    if let Some(m) = &j.mimic {
        if !(m.ratio.is_finite() && m.offset.is_finite()) {
            problems.push(Problem::new(el(), "mimic multiplier/offset is not finite"));
        }
        if m.leader == j.name {
            problems.push(Problem::new(el(), "mimic names the joint itself"));
        }
        if !j.kind.is_movable() {
            problems.push(Problem::new(el(), "a fixed joint cannot mimic"));
        }
    }
}

fn axis_kind(axis: &Unit<Vector3<f64>>) -> (AxisKind, f64) {
    let a = axis.into_inner();
    for (i, kind) in [AxisKind::X, AxisKind::Y, AxisKind::Z]
        .into_iter()
        .enumerate()
    {
        let others = (0..3).filter(|&k| k != i).all(|k| a[k] == 0.0);
        if others && a[i].abs() == 1.0 {
            return (kind, a[i]);
        }
    }
    (AxisKind::General, 1.0)
}

/// Resolves mimic chains to an actuated leader: `(leader spec index, ratio,
/// offset)`, or a problem (unknown leader, cycle, fixed leader).
fn resolve_mimic(
    start: usize,
    specs: &[JointSpec],
    by_name: &HashMap<&str, usize>,
) -> Result<(usize, f64, f64), String> {
    let (mut ratio, mut offset) = (1.0, 0.0);
    let mut cur = start;
    let mut seen = vec![start];
    while let Some(m) = &specs[cur].mimic {
        let Some(&leader) = by_name.get(m.leader.as_str()) else {
            let hint = saen_config::did_you_mean(&m.leader, by_name.keys().copied())
                .map(|s| format!(" (did you mean `{s}`?)"))
                .unwrap_or_default();
            return Err(format!("mimic names unknown joint `{}`{hint}", m.leader));
        };
        // q_cur = r * q_leader + o, composed onto what we have so far.
        offset += ratio * m.offset;
        ratio *= m.ratio;
        if seen.contains(&leader) {
            return Err(format!("mimic chain through `{}` is a cycle", m.leader));
        }
        if !specs[leader].kind.is_movable() {
            return Err(format!("mimic leader `{}` is a fixed joint", m.leader));
        }
        seen.push(leader);
        cur = leader;
    }
    Ok((cur, ratio, offset))
}

impl Model {
    /// Builds and validates a model. Every problem found is returned at once:
    /// duplicate names, joints naming missing links, a link with two parents,
    /// zero or several roots, cycles, bad mimics, zero axes, non-finite
    /// numbers, `lower > upper`.
    pub fn from_specs(
        name: impl Into<String>,
        links: Vec<LinkSpec>,
        joints: Vec<JointSpec>,
    ) -> Result<Model, Vec<Problem>> {
        let mut problems = Vec::new();
        let mut link_idx: HashMap<&str, usize> = HashMap::new();
        for (i, l) in links.iter().enumerate() {
            if link_idx.insert(l.name.as_str(), i).is_some() {
                problems.push(Problem::new(link_el(&l.name), "duplicate link name"));
            }
        }
        let mut joint_idx: HashMap<&str, usize> = HashMap::new();
        for (i, j) in joints.iter().enumerate() {
            if joint_idx.insert(j.name.as_str(), i).is_some() {
                problems.push(Problem::new(joint_el(&j.name), "duplicate joint name"));
            }
            check_joint(j, &mut problems);
        }
        // Parent/child resolution; each link may be the child of one joint.
        let mut parent_of: Vec<Option<usize>> = vec![None; links.len()];
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); links.len()];
        let mut ends: Vec<Option<(usize, usize)>> = Vec::with_capacity(joints.len());
        for (ji, j) in joints.iter().enumerate() {
            let find = |n: &str, role: &str, problems: &mut Vec<Problem>| {
                let found = link_idx.get(n).copied();
                if found.is_none() {
                    let hint = saen_config::did_you_mean(n, link_idx.keys().copied())
                        .map(|s| format!(" (did you mean `{s}`?)"))
                        .unwrap_or_default();
                    problems.push(Problem::new(
                        joint_el(&j.name),
                        format!("{role} link `{n}` does not exist{hint}"),
                    ));
                }
                found
            };
            let p = find(&j.parent, "parent", &mut problems);
            let c = find(&j.child, "child", &mut problems);
            ends.push(None);
            let (Some(p), Some(c)) = (p, c) else { continue };
            if p == c {
                problems.push(Problem::new(
                    joint_el(&j.name),
                    "parent and child are the same link",
                ));
                continue;
            }
            if let Some(other) = parent_of[c] {
                problems.push(Problem::new(
                    link_el(&j.child),
                    format!(
                        "is the child of two joints (`{}` and `{}`)",
                        joints[other].name, j.name
                    ),
                ));
                continue;
            }
            parent_of[c] = Some(ji);
            children[p].push(ji);
            ends[ji] = Some((p, c));
        }
        let roots: Vec<usize> = (0..links.len())
            .filter(|&i| parent_of[i].is_none())
            .collect();
        match roots.len() {
            0 if !links.is_empty() => problems.push(Problem::new(
                Element::Robot,
                "no root link: the joints form a cycle",
            )),
            0 => problems.push(Problem::new(Element::Robot, "the robot has no links")),
            1 => {}
            _ => problems.push(Problem::new(
                Element::Robot,
                format!(
                    "{} root links ({}); a tree has exactly one",
                    roots.len(),
                    roots
                        .iter()
                        .map(|&i| format!("`{}`", links[i].name))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            )),
        }
        // Depth-first order from the root; links never reached lie on cycles.
        let mut link_order = Vec::with_capacity(links.len());
        let mut joint_order = Vec::with_capacity(joints.len());
        let mut stack: Vec<usize> = roots.iter().rev().copied().collect();
        while let Some(l) = stack.pop() {
            link_order.push(l);
            if let Some(j) = parent_of[l] {
                joint_order.push(j);
            }
            for &j in children[l].iter().rev() {
                if let Some((_, c)) = ends[j] {
                    stack.push(c);
                }
            }
        }
        let mut reached = vec![false; links.len()];
        for &l in &link_order {
            reached[l] = true;
        }
        for (i, l) in links.iter().enumerate() {
            if !reached[i] {
                problems.push(Problem::new(
                    link_el(&l.name),
                    "is on a cycle of joints (not reachable from a root)",
                ));
            }
        }
        // Mimic resolution.
        let mut mimic: Vec<Option<(usize, f64, f64)>> = vec![None; joints.len()];
        for (i, j) in joints.iter().enumerate() {
            if j.mimic.is_some() && j.kind.is_movable() {
                match resolve_mimic(i, &joints, &joint_idx) {
                    Ok(r) => mimic[i] = Some(r),
                    Err(msg) => problems.push(Problem::new(joint_el(&j.name), msg)),
                }
            }
        }
        if !problems.is_empty() {
            return Err(problems);
        }
        assemble(
            name.into(),
            links,
            joints,
            &link_order,
            &joint_order,
            &mimic,
        )
    }
}

/// Puts validated specs into depth-first order and derives DOFs and chains.
fn assemble(
    name: String,
    links: Vec<LinkSpec>,
    joints: Vec<JointSpec>,
    link_order: &[usize],
    joint_order: &[usize],
    mimic: &[Option<(usize, f64, f64)>],
) -> Result<Model, Vec<Problem>> {
    let mut new_link = vec![0usize; links.len()];
    for (new, &old) in link_order.iter().enumerate() {
        new_link[old] = new;
    }
    let mut new_joint = vec![0usize; joints.len()];
    for (new, &old) in joint_order.iter().enumerate() {
        new_joint[old] = new;
    }
    let mut link_specs: Vec<Option<LinkSpec>> = links.into_iter().map(Some).collect();
    let mut joint_specs: Vec<Option<JointSpec>> = joints.into_iter().map(Some).collect();
    let link_index: HashMap<String, usize> = link_specs
        .iter()
        .enumerate()
        .filter_map(|(i, l)| l.as_ref().map(|l| (l.name.clone(), new_link[i])))
        .collect();

    // DOF numbering: actuated joints in depth-first order.
    let mut dof_joints = Vec::new();
    let mut dof_of = vec![None; joint_order.len()];
    for (new, &old) in joint_order.iter().enumerate() {
        let j = joint_specs[old].as_ref();
        if j.is_some_and(|j| j.kind.is_movable() && mimic[old].is_none()) {
            dof_of[new] = Some(dof_joints.len());
            dof_joints.push(JointId(new));
        }
    }

    let mut out_joints = Vec::with_capacity(joint_order.len());
    for (new, &old) in joint_order.iter().enumerate() {
        let Some(s) = joint_specs[old].take() else {
            continue;
        };
        let axis = Unit::new_normalize(if s.kind.is_movable() {
            s.axis
        } else {
            Vector3::z()
        });
        let (axis_kind, axis_sign) = axis_kind(&axis);
        let coupling = mimic[old].map(|(leader, ratio, offset)| Coupling {
            leader: JointId(new_joint[leader]),
            ratio,
            offset,
        });
        let limits = match s.kind {
            JointKind::Continuous => Limits {
                lower: f64::NEG_INFINITY,
                upper: f64::INFINITY,
                ..s.limits
            },
            _ => s.limits,
        };
        let origin_is_translation = s.origin.rotation.matrix() == &nalgebra::Matrix3::identity();
        out_joints.push(Joint {
            parent: LinkId(link_index.get(&s.parent).copied().unwrap_or(0)),
            child: LinkId(new + 1),
            kind: s.kind,
            origin: s.origin,
            axis,
            limits,
            coupling,
            damping: s.damping,
            friction: s.friction,
            dof: dof_of[new],
            axis_kind,
            axis_sign,
            origin_is_translation,
            name: s.name,
        });
    }

    let mut out_links: Vec<Link> = link_order
        .iter()
        .enumerate()
        .filter_map(|(new, &old)| {
            link_specs[old].take().map(|s| Link {
                name: s.name,
                parent_joint: new.checked_sub(1).map(JointId),
                child_joints: Vec::new(),
                inertial: s.inertial,
                collisions: s.collisions,
                visuals: s.visuals,
            })
        })
        .collect();
    for (j, joint) in out_joints.iter().enumerate() {
        out_links[joint.parent.0].child_joints.push(JointId(j));
    }

    let dof_limits = dof_limits(&out_joints, &dof_joints)?;
    let chains = chains(&out_links, &out_joints);
    let link_names = out_links
        .iter()
        .enumerate()
        .map(|(i, l)| (l.name.clone(), LinkId(i)))
        .collect();
    let joint_names = out_joints
        .iter()
        .enumerate()
        .map(|(i, j)| (j.name.clone(), JointId(i)))
        .collect();
    Ok(Model {
        name,
        links: out_links,
        joints: out_joints,
        dof_joints,
        dof_limits,
        chains,
        link_names,
        joint_names,
    })
}

fn dof_limits(joints: &[Joint], dof_joints: &[JointId]) -> Result<Vec<Limits>, Vec<Problem>> {
    let mut out: Vec<Limits> = dof_joints.iter().map(|j| joints[j.0].limits).collect();
    let mut problems = Vec::new();
    for j in joints {
        let Some(c) = j.coupling else { continue };
        let Some(d) = joints[c.leader.0].dof else {
            continue;
        };
        if c.ratio == 0.0 {
            continue;
        }
        let a = (j.limits.lower - c.offset) / c.ratio;
        let b = (j.limits.upper - c.offset) / c.ratio;
        let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
        let l = &mut out[d];
        if lo.max(l.lower) > hi.min(l.upper) {
            problems.push(Problem::new(
                joint_el(&j.name),
                format!(
                    "limits [{}, {}] cannot be met for any position of its leader `{}` in [{}, {}]",
                    j.limits.lower, j.limits.upper, joints[c.leader.0].name, l.lower, l.upper
                ),
            ));
            continue;
        }
        l.lower = l.lower.max(lo);
        l.upper = l.upper.min(hi);
        l.velocity = l.velocity.min(j.limits.velocity / c.ratio.abs());
    }
    if problems.is_empty() {
        Ok(out)
    } else {
        Err(problems)
    }
}

fn chains(links: &[Link], joints: &[Joint]) -> Vec<Vec<ChainEntry>> {
    let mut chains: Vec<Vec<ChainEntry>> = Vec::with_capacity(links.len());
    chains.push(Vec::new());
    for (k, joint) in joints.iter().enumerate() {
        // Link k + 1 is the child of joint k; its parent's chain is complete.
        let mut chain = chains[joint.parent.0].clone();
        let entry = match (joint.dof, joint.coupling) {
            (Some(dof), _) => Some(ChainEntry {
                joint: JointId(k),
                dof,
                ratio: 1.0,
            }),
            (None, Some(c)) => joints[c.leader.0].dof.map(|dof| ChainEntry {
                joint: JointId(k),
                dof,
                ratio: c.ratio,
            }),
            (None, None) => None,
        };
        chain.extend(entry);
        chains.push(chain);
    }
    chains
}
