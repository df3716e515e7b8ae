//! Scenario files (TOML), read through `saen_config`: every problem
//! is reported at once with its `file:line:col`, unknown keys are errors
//! with "did you mean". Names of DOFs and hand locations are checked when
//! the simulator is built (they need the robot).
//!
//! ```toml
//! name = "pinch"
//! [robot]
//! name = "left-hand-arm"                       # shipped name or path
//! base = { position = [0, 0, 0], rpy = [0, 0, 0] }   # world pose (m, rad)
//! initial = { arm_u = 0.5, arm_b = -0.5 }      # DOF name = rad (or m)
//!
//! [[materials]]
//! name = "plastic"                             # `skin` is the robot's surface
//! friction = 0.8
//! restitution = 0.0
//!
//! [[environment]]                              # fixed bodies
//! name = "table"
//! pose = { position = [0.6, 0, 0.4] }
//! parts = [{ name = "top", box = [0.8, 0.6, 0.04] }]
//!
//! [[objects]]
//! name = "cube"
//! kind = "rigid"                 # rigid | scissors | paper | sponge
//! mass = 0.1
//! parts = [{ name = "body", box = [0.04, 0.04, 0.04] }]
//! pose = { position = [0.6, 0, 0.44] }         # world; or `at = "<location>"`
//! material = "plastic"
//! present = true                               # false: placed later
//!
//! [[operator]]
//! at = 1.0                       # seconds; or on_enter = "<state>", delay = 0.2
//! action = "press"               # place | press | fit | attach | remove
//! location = "little.tip"
//! force = 2.0
//! duration = 0.3
//! ```
//!
//! Part shapes: `box = [x, y, z]`, `sphere = r`, `capsule = { radius,
//! length }`, `cylinder = { radius, length }` (capsules and cylinders along
//! the part's z; a capsule's length is its cylindrical part), each with an
//! optional `pose`. `action = "place"`: `object`, `location` (optional: the
//! pose is then in its frame) and `pose`, `hold` (s, default 0), and
//! `hold_stiffness = [N/m, N·m/rad]` (optional: the operator holds the object
//! by a critically damped spring instead of perfectly still). Scissors keys (all optional): `blade_length`,
//! `blade_width`, `thickness`, `handle_length`, `ring_radius`, `ring_b_radius`, `ring_b_width`, `ring_offset`, `ring_rod`,
//! `half_mass`, `angle_limits`, `initial_angle`, `edge_offset`,
//! `pivot_damping`. `action = "fit"` (scissors onto the hand): `object`,
//! `ring_a`, `ring_b` (locations), `blades_toward` (world, default
//! `[1, 0, 0]`), `hold` (s the operator holds them still before letting go,
//! default 0.5), `ring_inset` (m below the surface, default 0), `ring_b_inset`
//! (ring `b`'s, default `ring_inset`; negative: outside the surface, e.g. between
//! two fingers in one ring). `action = "attach"` (a ball joint): `object`,
//! `point` (object frame, default origin), `link` (robot link), `damping`
//! (N·m·s/rad, default 0), `hinge = [x, y, z]` (world axis: a hinge
//! instead of a ball joint), `weld = true` (no free axis). Paper: `width`, `height`, `plane_tolerance`,
//! `resolution`, `scissors`. Sponge: `size`, `mass`, `stiffness_scale`.
//! `[physics]` (optional; `docs/sim.md`): `substeps`, `pgs_iterations`,
//! `friction_iterations` (1–64 each) and `friction_in_bias_pass` (bool)
//! override the simulator's defaults for this scene.
//! `[sweep]` (ranges for `saen sweep`) is described in `sweep.rs`,
//! `[[outcomes]]` (success thresholds) in `outcomes.rs`.

use std::path::Path;

use nalgebra::{IsometryMatrix3, Rotation3, Translation3, Vector3};
use saen_config::{Collector, Source, TableReader, Value, parse_document};
use saen_model::Shape;

use super::{
    Action, Material, ObjectKind, ObjectSpec, OperatorStep, PaperSpec, Part, Placement, RobotSetup,
    Scenario, ScissorsSpec, Seat, SpongeSpec, StaticBody, Trigger,
};
use crate::ScenarioError;

/// Top-level keys of a scenario file.
pub const SCENARIO_KEYS: &[&str] = &[
    "name",
    "robot",
    "materials",
    "environment",
    "objects",
    "operator",
    "metrics",
    "sweep",
    "outcomes",
    "physics",
];

/// `[physics]`: each key optional, counts ≥ 1.
fn physics(t: &TableReader<'_>) -> Option<super::PhysicsSpec> {
    let count = |key: &'static str| -> Option<Option<usize>> {
        match t.get(key) {
            None => Some(None),
            Some(v) => match v.usize() {
                Some(n) if (1..=64).contains(&n) => Some(Some(n)),
                Some(_) => {
                    v.error(format!("`{}` must be from 1 to 64", t.path()));
                    None
                }
                None => None,
            },
        }
    };
    let substeps = count("substeps");
    let pgs = count("pgs_iterations");
    let friction = count("friction_iterations");
    let bias = match t.get("friction_in_bias_pass") {
        None => Some(None),
        Some(v) => v.bool().map(Some),
    };
    Some(super::PhysicsSpec {
        substeps: substeps?,
        pgs_iterations: pgs?,
        friction_iterations: friction?,
        friction_in_bias_pass: bias?,
    })
}

fn pose(v: Option<Value<'_>>) -> Option<IsometryMatrix3<f64>> {
    let Some(v) = v else {
        return Some(IsometryMatrix3::identity());
    };
    let t = v.table()?;
    let p = t
        .get("position")
        .map_or(Some(Vector3::zeros()), |v| v.vec3());
    let r = t.get("rpy").map_or(Some(Vector3::zeros()), |v| v.vec3());
    Some(IsometryMatrix3::from_parts(
        Translation3::from(p?),
        Rotation3::from_euler_angles(r?.x, r?.y, r?.z),
    ))
}

fn radius_length(v: &Value<'_>) -> Option<(f64, f64)> {
    let t = v.table()?;
    let r = t.require("radius").and_then(|v| v.positive());
    let l = t.require("length").and_then(|v| v.non_negative());
    Some((r?, l?))
}

fn part(t: &TableReader<'_>) -> Option<Part> {
    let name = t.str("name").unwrap_or("part").to_string();
    let shapes: Vec<(&str, Value<'_>)> = ["box", "sphere", "capsule", "cylinder"]
        .iter()
        .filter_map(|k| t.get(k).map(|v| (*k, v)))
        .collect();
    let pose = pose(t.get("pose"));
    let shape = match shapes.as_slice() {
        [(kind, v)] => match *kind {
            "box" => v.vec3().map(|size| Shape::Box { size }),
            "sphere" => v.positive().map(|radius| Shape::Sphere { radius }),
            "capsule" => radius_length(v).map(|(radius, length)| Shape::Capsule { radius, length }),
            _ => radius_length(v).map(|(radius, length)| Shape::Cylinder { radius, length }),
        },
        [] => {
            t.diags().error(
                format!(
                    "`{}` needs one shape: box, sphere, capsule or cylinder",
                    t.path()
                ),
                Some(t.span()),
            );
            None
        }
        _ => {
            t.diags().error(
                format!("`{}` has more than one shape", t.path()),
                Some(t.span()),
            );
            None
        }
    };
    if let Some(Shape::Box { size }) = &shape
        && size.iter().any(|s| *s <= 0.0)
    {
        t.diags().error(
            format!("`{}`: box sides must be > 0", t.path()),
            Some(t.span()),
        );
        return None;
    }
    Some(Part {
        name,
        shape: shape?,
        pose: pose?,
    })
}

fn parts(t: &TableReader<'_>) -> Option<Vec<Part>> {
    let tables = t.tables("parts");
    if tables.is_empty() {
        t.diags()
            .error(format!("`{}` needs `parts`", t.path()), Some(t.span()));
        return None;
    }
    let parts: Vec<Option<Part>> = tables.iter().map(part).collect();
    parts.into_iter().collect()
}

fn placement(t: &TableReader<'_>) -> Option<Placement> {
    let p = pose(t.get("pose"))?;
    Some(match t.str("at") {
        Some(loc) => Placement::AtLocation {
            location: loc.to_string(),
            offset: p,
        },
        None => Placement::World(p),
    })
}

fn opt(t: &TableReader<'_>, key: &'static str, default: f64) -> f64 {
    t.get(key).and_then(|v| v.f64()).unwrap_or(default)
}

fn scissors(t: &TableReader<'_>) -> ScissorsSpec {
    let d = ScissorsSpec::default();
    let limits = t.get("angle_limits").and_then(|v| v.numbers::<2>());
    let ring_radius = opt(t, "ring_radius", d.ring_radius);
    ScissorsSpec {
        blade_length: opt(t, "blade_length", d.blade_length),
        blade_width: opt(t, "blade_width", d.blade_width),
        thickness: opt(t, "thickness", d.thickness),
        handle_length: opt(t, "handle_length", d.handle_length),
        ring_radius,
        ring_b_radius: opt(t, "ring_b_radius", ring_radius),
        ring_b_width: opt(t, "ring_b_width", opt(t, "ring_b_radius", ring_radius)),
        ring_offset: opt(t, "ring_offset", d.ring_offset),
        ring_rod: opt(t, "ring_rod", d.ring_rod),
        half_mass: opt(t, "half_mass", d.half_mass),
        angle_limits: limits.unwrap_or(d.angle_limits),
        initial_angle: opt(t, "initial_angle", d.initial_angle),
        edge_offset: opt(t, "edge_offset", d.edge_offset),
        pivot_damping: opt(t, "pivot_damping", d.pivot_damping),
    }
}

fn object(t: &TableReader<'_>) -> Option<ObjectSpec> {
    let name = t.require("name").and_then(|v| v.str());
    let kind_v = t.require("kind");
    let kind = match kind_v.as_ref().and_then(|v| v.str()) {
        Some("rigid") => {
            let mass = t.require("mass").and_then(|v| v.positive());
            let parts = parts(t);
            Some(ObjectKind::Rigid {
                parts: parts?,
                mass: mass?,
            })
        }
        Some("scissors") => Some(ObjectKind::Scissors(scissors(t))),
        Some("paper") => {
            let d = PaperSpec::default();
            Some(ObjectKind::Paper(PaperSpec {
                width: opt(t, "width", d.width),
                height: opt(t, "height", d.height),
                plane_tolerance: opt(t, "plane_tolerance", d.plane_tolerance),
                resolution: opt(t, "resolution", d.resolution),
                scissors: t.str("scissors").unwrap_or("scissors").to_string(),
            }))
        }
        Some("sponge") => {
            let size = t.require("size").and_then(|v| v.vec3());
            let mass = t.require("mass").and_then(|v| v.positive());
            let scale = t
                .get("stiffness_scale")
                .and_then(|v| v.positive())
                .unwrap_or(0.05);
            if scale > 1.0 {
                t.diags()
                    .error("`stiffness_scale` must be in (0, 1]", Some(t.span()));
            }
            Some(ObjectKind::Sponge(SpongeSpec {
                size: size?,
                mass: mass?,
                stiffness_scale: scale.min(1.0),
            }))
        }
        Some(other) => {
            if let Some(v) = &kind_v {
                v.error_with_help(
                    format!("unknown object kind `{other}`"),
                    "kinds: rigid, scissors, paper, sponge",
                );
            }
            None
        }
        None => None,
    };
    let placement = placement(t);
    let material = t.str("material").map(str::to_string);
    let present = t.get("present").and_then(|v| v.bool()).unwrap_or(true);
    Some(ObjectSpec {
        name: name?.to_string(),
        kind: kind?,
        placement: placement?,
        material,
        present,
    })
}

fn operator_step(t: &TableReader<'_>) -> Option<OperatorStep> {
    let trigger = match (t.get("at"), t.get("on_enter")) {
        (Some(v), None) => v.non_negative().map(Trigger::At),
        (None, Some(v)) => v.str().map(|s| Trigger::OnEnterState {
            state: s.to_string(),
            delay: t.get("delay").and_then(|v| v.non_negative()).unwrap_or(0.0),
        }),
        _ => {
            t.diags().error(
                format!(
                    "`{}` needs exactly one of `at` (s) or `on_enter` (a state)",
                    t.path()
                ),
                Some(t.span()),
            );
            None
        }
    };
    let action_v = t.require("action");
    let action = match action_v.as_ref().and_then(|v| v.str()) {
        Some("place") => {
            let object = t.require("object").and_then(|v| v.str());
            let at = match t.str("location") {
                Some(loc) => pose(t.get("pose")).map(|offset| Placement::AtLocation {
                    location: loc.to_string(),
                    offset,
                }),
                None => pose(t.get("pose")).map(Placement::World),
            };
            let hold = t.get("hold").and_then(|v| v.non_negative()).unwrap_or(0.0);
            let stiffness = match t.get("hold_stiffness") {
                None => Some(None),
                Some(v) => match v.numbers::<2>() {
                    Some(k) if k.iter().all(|k| *k > 0.0) => Some(Some(k)),
                    Some(_) => {
                        v.error(format!(
                            "`{}.hold_stiffness` must be two positive numbers",
                            t.path()
                        ));
                        None
                    }
                    None => None,
                },
            };
            Some(Action::Place {
                object: object?.to_string(),
                at: at?,
                hold,
                stiffness: stiffness?,
            })
        }
        Some("press") => {
            let location = t.require("location").and_then(|v| v.str());
            let force = t.require("force").and_then(|v| v.positive());
            let duration = t.require("duration").and_then(|v| v.positive());
            let radius = t.get("radius").and_then(|v| v.positive()).unwrap_or(0.008);
            Some(Action::Press {
                location: location?.to_string(),
                force: force?,
                duration: duration?,
                radius,
            })
        }
        Some("fit") => {
            let object = t.require("object").and_then(|v| v.str());
            let ring_a = t.require("ring_a").and_then(|v| v.str());
            let ring_b = t.require("ring_b").and_then(|v| v.str());
            let toward = t
                .get("blades_toward")
                .map_or(Some(Vector3::x()), |v| v.vec3());
            let hold = t.get("hold").and_then(|v| v.non_negative()).unwrap_or(0.5);
            let ring_inset = t
                .get("ring_inset")
                .and_then(|v| v.non_negative())
                .unwrap_or(0.0);
            let ring_b_inset = t
                .get("ring_b_inset")
                .and_then(|v| v.f64())
                .unwrap_or(ring_inset);
            Some(Action::Fit {
                object: object?.to_string(),
                ring_a: ring_a?.to_string(),
                ring_b: ring_b?.to_string(),
                blades_toward: toward?,
                hold,
                ring_inset: [ring_inset, ring_b_inset],
            })
        }
        Some("attach") => {
            let object = t.require("object").and_then(|v| v.str());
            let link = t.require("link").and_then(|v| v.str());
            let point = t.get("point").map_or(Some(Vector3::zeros()), |v| v.vec3());
            let damping = t
                .get("damping")
                .and_then(|v| v.non_negative())
                .unwrap_or(0.0);
            let hinge = match t.get("hinge") {
                Some(v) => Some(Some(v.vec3()?)),
                None => Some(None),
            };
            let weld = t.get("weld").and_then(|v| v.bool()).unwrap_or(false);
            let joint = match (weld, hinge?) {
                (true, _) => Seat::Weld,
                (false, Some(axis)) => Seat::Hinge(axis),
                (false, None) => Seat::Ball,
            };
            Some(Action::Attach {
                object: object?.to_string(),
                point: point?.into(),
                link: link?.to_string(),
                damping,
                joint,
            })
        }
        Some("remove") => t
            .require("object")
            .and_then(|v| v.str())
            .map(|o| Action::Remove {
                object: o.to_string(),
            }),
        Some(other) => {
            if let Some(v) = &action_v {
                v.error_with_help(
                    format!("unknown action `{other}`"),
                    "actions: place, press, fit, attach, remove",
                );
            }
            None
        }
        None => None,
    };
    Some(OperatorStep {
        trigger: trigger?,
        action: action?,
    })
}

fn robot(t: Option<TableReader<'_>>) -> Option<RobotSetup> {
    let Some(t) = t else {
        return Some(RobotSetup::default());
    };
    let name = t.str("name").unwrap_or("right-hand").to_string();
    let base = pose(t.get("base"));
    let mut initial = Vec::new();
    if let Some(table) = t.get("initial").and_then(|v| v.table()) {
        for (k, _, v) in table.entries() {
            if let Some(x) = v.f64() {
                initial.push((k.to_string(), x));
            }
        }
    }
    Some(RobotSetup {
        name,
        base: base?,
        initial,
    })
}

fn read(root: &TableReader<'_>) -> Option<Scenario> {
    let name = root.str("name").unwrap_or("scenario").to_string();
    let robot = robot(root.get("robot").and_then(|v| v.table()));
    let materials: Vec<Option<Material>> = root
        .tables("materials")
        .iter()
        .map(|t| {
            let name = t.require("name").and_then(|v| v.str());
            let friction = t.require("friction").and_then(|v| v.non_negative());
            let restitution = t
                .get("restitution")
                .and_then(|v| v.non_negative())
                .unwrap_or(0.0);
            Some(Material {
                name: name?.to_string(),
                friction: friction?,
                restitution: restitution.min(1.0),
            })
        })
        .collect();
    let environment: Vec<Option<StaticBody>> = root
        .tables("environment")
        .iter()
        .map(|t| {
            let name = t.require("name").and_then(|v| v.str());
            let parts = parts(t);
            let pose = pose(t.get("pose"));
            Some(StaticBody {
                name: name?.to_string(),
                parts: parts?,
                pose: pose?,
                material: t.str("material").map(str::to_string),
            })
        })
        .collect();
    let objects: Vec<Option<ObjectSpec>> = root.tables("objects").iter().map(object).collect();
    let operator: Vec<Option<OperatorStep>> =
        root.tables("operator").iter().map(operator_step).collect();
    let metrics: Vec<Option<super::MetricSpec>> = root
        .tables("metrics")
        .iter()
        .map(super::metrics::metric)
        .collect();
    // `[sweep]` and `[[outcomes]]` name materials, objects, operator
    // subjects and metrics: read them against what did parse, so that their
    // problems are reported together with the others.
    let known = Scenario {
        materials: materials.iter().flatten().cloned().collect(),
        objects: objects.iter().flatten().cloned().collect(),
        operator: operator.iter().flatten().cloned().collect(),
        metrics: metrics.iter().flatten().cloned().collect(),
        ..Scenario::default()
    };
    let sweep = match root.get("sweep").and_then(|v| v.table()) {
        Some(t) => super::sweep::sweep(&t, &known),
        None => Some(super::SweepSpec::default()),
    };
    let outcomes: Vec<Option<super::OutcomeSpec>> = root
        .tables("outcomes")
        .iter()
        .map(|t| super::outcomes::outcome(t, &known.metrics))
        .collect();
    let solver = match root.get("physics").and_then(|v| v.table()) {
        Some(t) => physics(&t),
        None => Some(super::PhysicsSpec::default()),
    };
    Some(Scenario {
        name,
        physics: solver?,
        robot: robot?,
        materials: materials.into_iter().collect::<Option<_>>()?,
        environment: environment.into_iter().collect::<Option<_>>()?,
        objects: objects.into_iter().collect::<Option<_>>()?,
        operator: operator.into_iter().collect::<Option<_>>()?,
        metrics: metrics.into_iter().collect::<Option<_>>()?,
        sweep: sweep?,
        outcomes: outcomes.into_iter().collect::<Option<_>>()?,
    })
}

fn check_names(s: &Scenario, diags: &Collector) {
    let mut seen: Vec<&str> = Vec::new();
    for o in &s.objects {
        if seen.contains(&o.name.as_str()) || o.name.contains('/') {
            diags.error(
                format!("object name `{}` is repeated or contains `/`", o.name),
                None,
            );
        }
        seen.push(&o.name);
        if let Some(m) = &o.material
            && s.material(m).is_none()
        {
            diags.error(format!("object `{}`: unknown material `{m}`", o.name), None);
        }
    }
}

impl Scenario {
    /// Reads a scenario from TOML text; `source` names the file in messages.
    pub fn from_toml(source: &Source) -> Result<Scenario, ScenarioError> {
        let diags = Collector::new();
        let doc = parse_document(source, &diags);
        let scenario = {
            let root = TableReader::root(&doc, &diags);
            read(&root)
        };
        if let Some(s) = &scenario {
            check_names(s, &diags);
        }
        match scenario {
            Some(s) if !diags.has_errors() => Ok(s),
            _ => Err(ScenarioError::Config {
                diagnostics: Box::new(diags.finish(source)),
            }),
        }
    }

    /// Reads a scenario file.
    pub fn load(path: &Path) -> Result<Scenario, ScenarioError> {
        let text = saen_config::read_text(path).map_err(|source| ScenarioError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Self::from_toml(&Source::new(path.display().to_string(), text))
    }
}
