//! Declared variation of a scenario (`[sweep]`): ranges of friction, object
//! masses, operator placement (mm, degrees) and operator timing (s), and the
//! variants drawn from them.
//!
//! Variant `k` of seed `S` is a pure function of `(S, k)` and the file:
//! every sampled quantity has its own counter-based stream, keyed by its
//! name (`friction/skin`, `placement/sponge/x` …), so a draw does not
//! depend on the machine, the thread that runs it, the order of the
//! declarations, or which other ranges exist.
//!
//! ```toml
//! [sweep]
//! friction = { skin = [0.9, 1.1] }              # material = [lo, hi] (coefficient)
//! mass = { sponge = [0.0025, 0.0035] }          # object = [lo, hi] (kg; scissors: each half)
//! timing_s = { sponge = [-0.1, 0.1], "little.tip" = [0.0, 0.2] }  # subject = shift (s)
//! [sweep.placement.sponge]                      # its initial pose and every `place` of it
//! position_mm = [-2.0, 2.0]                     # each axis; or [[x0, x1], [y0, y1], [z0, z1]]
//! rotation_deg = [-3.0, 3.0]                    # roll, pitch, yaw about its own axes; likewise
//! ```

use nalgebra::{IsometryMatrix3, Rotation3, Translation3, Vector3};
use saen_config::{Diagnostic, TableReader, Value, did_you_mean};

use super::{Action, ObjectKind, Placement, Scenario, Trigger};

/// A closed interval `[lo, hi]` a quantity is drawn from, uniformly.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interval {
    /// Lower end.
    pub lo: f64,
    /// Upper end (≥ `lo`).
    pub hi: f64,
}

impl Interval {
    /// The fixed value `v`.
    pub const fn point(v: f64) -> Self {
        Self { lo: v, hi: v }
    }

    /// The point a fraction `u ∈ [0, 1)` of the way from `lo` to `hi`.
    pub fn at(&self, u: f64) -> f64 {
        self.lo + u * (self.hi - self.lo)
    }
}

/// Placement ranges of one object.
#[derive(Debug, Clone, PartialEq)]
pub struct PlacementRange {
    /// The object.
    pub object: String,
    /// Shift along x, y, z of the frame its pose is given in (world, or the
    /// hand location's frame), in mm.
    pub position_mm: [Interval; 3],
    /// Roll, pitch, yaw about the object's own axes (degrees).
    pub rotation_deg: [Interval; 3],
}

/// The `[sweep]` table: what varies between variants. Empty: every variant
/// is the scenario as written.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SweepSpec {
    /// Friction coefficient per material name.
    pub friction: Vec<(String, Interval)>,
    /// Mass per object name (kg; scissors: each half).
    pub mass: Vec<(String, Interval)>,
    /// Shift of the operator's steps on a subject (an object, or a pressed
    /// location), in s, added to `at` or `delay` (clamped at 0). All steps on
    /// one subject shift together, so their order is kept.
    pub timing_s: Vec<(String, Interval)>,
    /// Placement ranges per object.
    pub placement: Vec<PlacementRange>,
}

impl SweepSpec {
    /// Whether nothing varies.
    pub fn is_empty(&self) -> bool {
        self.friction.is_empty()
            && self.mass.is_empty()
            && self.timing_s.is_empty()
            && self.placement.is_empty()
    }
}

/// One sampled quantity of a variant: its stream name and value (in the
/// unit of its range: coefficient, kg, s, mm, degrees).
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    /// `friction/<material>`, `mass/<object>`, `timing/<subject>`,
    /// `placement/<object>/{x,y,z}` (mm) or `…/{roll,pitch,yaw}` (deg).
    pub name: String,
    /// The value drawn.
    pub value: f64,
}

/// A variant: the scenario with its sampled values applied.
#[derive(Debug, Clone)]
pub struct Variant {
    /// Variant index.
    pub index: u64,
    /// The sweep's seed.
    pub seed: u64,
    /// The scenario to run.
    pub scenario: Scenario,
    /// What was drawn, in declaration order.
    pub samples: Vec<Sample>,
}

/// The SplitMix64 finaliser: a bijective 64-bit mix.
fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// FNV-1a of a stream name: its counter.
fn stream_id(name: &str) -> u64 {
    name.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// A uniform draw in `[0, 1)`, a pure function of seed, variant and stream.
pub fn uniform(seed: u64, variant: u64, stream: &str) -> f64 {
    let h = mix(mix(mix(seed ^ 0x9e37_79b9_7f4a_7c15).wrapping_add(variant))
        ^ stream_id(stream).wrapping_mul(0xd1b5_4a32_d192_ed03));
    (h >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

const AXES: [&str; 3] = ["x", "y", "z"];
const ANGLES: [&str; 3] = ["roll", "pitch", "yaw"];

fn shift_trigger(t: &mut Trigger, d: f64) {
    match t {
        Trigger::At(at) => *at = (*at + d).max(0.0),
        Trigger::OnEnterState { delay, .. } => *delay = (*delay + d).max(0.0),
    }
}

/// The subject of an operator step: the object it handles or the location it presses.
pub(crate) fn subject(a: &Action) -> &str {
    match a {
        Action::Place { object, .. }
        | Action::Fit { object, .. }
        | Action::Attach { object, .. }
        | Action::Remove { object } => object,
        Action::Press { location, .. } => location,
    }
}

fn perturb(p: &mut Placement, delta: &IsometryMatrix3<f64>) {
    let shift = |iso: &mut IsometryMatrix3<f64>| {
        let t = Translation3::from(delta.translation.vector + iso.translation.vector);
        *iso = IsometryMatrix3::from_parts(t, iso.rotation * delta.rotation);
    };
    match p {
        Placement::World(iso) => shift(iso),
        Placement::AtLocation { offset, .. } => shift(offset),
    }
}

impl Scenario {
    /// Variant `index` of `seed`: every range of `[sweep]` drawn and applied.
    pub fn variant(&self, seed: u64, index: u64) -> Variant {
        let mut s = self.clone();
        let mut samples = Vec::new();
        let mut draw = |name: String, r: &Interval| {
            let value = r.at(uniform(seed, index, &name));
            samples.push(Sample { name, value });
            value
        };
        for (name, r) in &self.sweep.friction {
            let v = draw(format!("friction/{name}"), r);
            for m in s.materials.iter_mut().filter(|m| &m.name == name) {
                m.friction = v;
            }
        }
        for (name, r) in &self.sweep.mass {
            let v = draw(format!("mass/{name}"), r);
            for o in s.objects.iter_mut().filter(|o| &o.name == name) {
                match &mut o.kind {
                    ObjectKind::Rigid { mass, .. } => *mass = v,
                    ObjectKind::Scissors(sc) => sc.half_mass = v,
                    ObjectKind::Sponge(sp) => sp.mass = v,
                    ObjectKind::Paper(_) => {}
                }
            }
        }
        for (name, r) in &self.sweep.timing_s {
            let d = draw(format!("timing/{name}"), r);
            for step in s
                .operator
                .iter_mut()
                .filter(|st| subject(&st.action) == name)
            {
                shift_trigger(&mut step.trigger, d);
            }
        }
        for p in &self.sweep.placement {
            let mut dp = Vector3::zeros();
            let mut rpy = [0.0; 3];
            for i in 0..3 {
                dp[i] = draw(
                    format!("placement/{}/{}", p.object, AXES[i]),
                    &p.position_mm[i],
                );
            }
            for i in 0..3 {
                rpy[i] = draw(
                    format!("placement/{}/{}", p.object, ANGLES[i]),
                    &p.rotation_deg[i],
                );
            }
            let [r, pi, y] = rpy.map(f64::to_radians);
            let delta = IsometryMatrix3::from_parts(
                Translation3::from(dp * 1e-3),
                Rotation3::from_euler_angles(r, pi, y),
            );
            for o in s.objects.iter_mut().filter(|o| o.name == p.object) {
                perturb(&mut o.placement, &delta);
            }
            for step in &mut s.operator {
                if let Action::Place { object, at, .. } = &mut step.action
                    && *object == p.object
                {
                    perturb(at, &delta);
                }
            }
        }
        Variant {
            index,
            seed,
            scenario: s,
            samples,
        }
    }
}

/// A `[lo, hi]` pair; `min` is the smallest allowed `lo`.
fn interval(v: &Value<'_>, min: Option<f64>) -> Option<Interval> {
    let [lo, hi] = v.numbers::<2>()?;
    if lo > hi {
        v.error(format!("`{}`: the range [{lo}, {hi}] is empty", v.path()));
        return None;
    }
    if let Some(m) = min
        && lo < m
    {
        v.error(format!("`{}` must stay ≥ {m}, found {lo}", v.path()));
        return None;
    }
    Some(Interval { lo, hi })
}

/// `[lo, hi]` for all three axes, or `[[x0, x1], [y0, y1], [z0, z1]]`.
fn axes(v: Option<Value<'_>>) -> Option<[Interval; 3]> {
    let Some(v) = v else {
        return Some([Interval::point(0.0); 3]);
    };
    let items = v.array()?;
    if items.len() == 3 && items.iter().all(|i| i.raw().type_str() == "array") {
        let r: Vec<Option<Interval>> = items.iter().map(|i| interval(i, None)).collect();
        let r: Vec<Interval> = r.into_iter().collect::<Option<_>>()?;
        return Some([r[0], r[1], r[2]]);
    }
    interval(&v, None).map(|i| [i; 3])
}

/// Reads a `name = [lo, hi]` table, checking each name against `known`.
fn named(
    t: &TableReader<'_>,
    key: &'static str,
    what: &str,
    known: &[&str],
    min: Option<f64>,
) -> Option<Vec<(String, Interval)>> {
    let Some(v) = t.get(key) else {
        return Some(Vec::new());
    };
    let table = v.table()?;
    let mut out = Vec::new();
    let mut ok = true;
    for (name, span, value) in table.entries() {
        if !known.contains(&name) {
            let mut d = Diagnostic::error(format!("`{key}`: unknown {what} `{name}`"), Some(span));
            d = match did_you_mean(name, known.iter().copied()) {
                Some(s) => d.with_help(format!("did you mean `{s}`?")),
                None => d.with_help(format!("{what}s: {}", known.join(", "))),
            };
            t.diags().push(d);
            ok = false;
            continue;
        }
        match interval(&value, min) {
            Some(r) => out.push((name.to_string(), r)),
            None => ok = false,
        }
    }
    ok.then_some(out)
}

/// Reads `[sweep]`, checking its names against the rest of the scenario.
pub(crate) fn sweep(t: &TableReader<'_>, s: &Scenario) -> Option<SweepSpec> {
    let materials: Vec<&str> = s.materials.iter().map(|m| m.name.as_str()).collect();
    let massive: Vec<&str> = s
        .objects
        .iter()
        .filter(|o| !matches!(o.kind, ObjectKind::Paper(_)))
        .map(|o| o.name.as_str())
        .collect();
    let subjects: Vec<&str> = s.operator.iter().map(|st| subject(&st.action)).collect();
    let placeable: Vec<&str> = s
        .objects
        .iter()
        .filter(|o| {
            !s.operator
                .iter()
                .any(|st| matches!(&st.action, Action::Fit { object, .. } if *object == o.name))
        })
        .map(|o| o.name.as_str())
        .collect();
    let friction = named(t, "friction", "material", &materials, Some(0.0));
    let mass = named(t, "mass", "object with a mass", &massive, Some(1e-6));
    let timing_s = named(t, "timing_s", "operator subject", &subjects, None);
    let mut placement = Some(Vec::new());
    if let Some(table) = t.get("placement").and_then(|v| v.table()) {
        for (name, span, value) in table.entries() {
            if !placeable.contains(&name) {
                let mut d = Diagnostic::error(
                    format!("`sweep.placement`: `{name}` is not an object placed by pose"),
                    Some(span),
                );
                if let Some(sug) = did_you_mean(name, placeable.iter().copied()) {
                    d = d.with_help(format!("did you mean `{sug}`?"));
                } else {
                    d = d.with_help("objects fitted by `fit` take their pose from the hand");
                }
                t.diags().push(d);
                placement = None;
                continue;
            }
            let Some(pt) = value.table() else {
                placement = None;
                continue;
            };
            let pos = axes(pt.get("position_mm"));
            let rot = axes(pt.get("rotation_deg"));
            match (pos, rot, placement.as_mut()) {
                (Some(position_mm), Some(rotation_deg), Some(list)) => list.push(PlacementRange {
                    object: name.to_string(),
                    position_mm,
                    rotation_deg,
                }),
                _ => placement = None,
            }
        }
    }
    Some(SweepSpec {
        friction: friction?,
        mass: mass?,
        timing_s: timing_s?,
        placement: placement?,
    })
}
