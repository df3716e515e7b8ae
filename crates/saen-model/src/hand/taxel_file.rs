//! Reading taxel patches (`taxels = [ … ]` under `[[hands]]`) from a hand
//! description file.
//!
//! ```toml
//! [[hands]]
//! # … side, wrist, palm, fingers …
//! taxels = [
//!   # a grid on a finger segment's capsule: 8 rows along, 6 columns around
//!   { on = "index.distal", side = "front", span = 200, along = [0.05, 1.0], rows = 8, cols = 6 },
//!   # `angle` (degrees from front toward radial) instead of `side`
//!   { on = "index.proximal", angle = 45, span = 90, rows = 10, cols = 3 },
//!   # a grid on a palm face: `across` runs ulnar → radial on front/back
//!   { on = "palm", side = "front", along = [0.1, 0.95], across = [0.5, 1.0], rows = 10, cols = 6 },
//! ]
//! ```

use super::naming::qualified;
use super::taxels::{PalmFace, PatchSurface};
use super::{Hand, TaxelLayout};
use saen_config::{TableReader, Value, did_you_mean};

/// Largest taxel count of one patch (a typo guard, not a sensor limit).
const MAX_PATCH_TAXELS: usize = 100_000;

/// A patch read from the file, before the hand it refers to is complete.
pub(crate) struct PatchSpec {
    name: String,
    surface: PatchSurface,
    rows: usize,
    cols: usize,
}

fn fraction_range(t: &TableReader<'_>, key: &'static str) -> Option<[f64; 2]> {
    let Some(v) = t.get(key) else {
        return Some([0.0, 1.0]);
    };
    let [a, b] = v.numbers::<2>()?;
    if !(0.0..=1.0).contains(&a) || !(0.0..=1.0).contains(&b) || a >= b {
        v.error(format!(
            "`{}` must be [from, to] with 0 ≤ from < to ≤ 1, found [{a}, {b}]",
            v.path()
        ));
        return None;
    }
    Some([a, b])
}

fn count<'a>(t: &TableReader<'a>, key: &'static str) -> Option<(usize, Value<'a>)> {
    let v = t.require(key)?;
    let n = v.usize()?;
    if n == 0 {
        v.error(format!("`{}` must be at least 1", v.path()));
        return None;
    }
    Some((n, v))
}

fn face_of(v: &Value<'_>) -> Option<PalmFace> {
    let s = v.str()?;
    let face = match s {
        "front" => PalmFace::Front,
        "back" => PalmFace::Back,
        "radial" => PalmFace::Radial,
        "ulnar" => PalmFace::Ulnar,
        other => {
            v.error(format!(
                "`{}` must be \"front\", \"back\", \"radial\" or \"ulnar\", found \"{other}\"",
                v.path()
            ));
            return None;
        }
    };
    Some(face)
}

/// The centre angle of a capsule patch: `side` (a face name) or `angle` (°).
fn center_angle(t: &TableReader<'_>) -> Option<(f64, String)> {
    match (t.get("side"), t.get("angle")) {
        (Some(s), None) => {
            let face = face_of(&s)?;
            let angle = match face {
                PalmFace::Front => 0.0,
                PalmFace::Radial => 90.0,
                PalmFace::Back => 180.0,
                PalmFace::Ulnar => -90.0,
            };
            Some((angle, face.as_str().to_string()))
        }
        (None, Some(a)) => {
            let deg = a.f64()?;
            Some((deg, format!("{deg}deg")))
        }
        (Some(s), Some(_)) => {
            s.error(format!("`{}`: give `side` or `angle`, not both", t.path()));
            None
        }
        (None, None) => {
            t.diags().error(
                format!(
                    "`{}` needs `side` (front/back/radial/ulnar) or `angle`",
                    t.path()
                ),
                Some(t.span()),
            );
            None
        }
    }
}

fn segment_on(t: &TableReader<'_>, on: &Value<'_>, hand: &Hand, name: &str) -> Option<PatchSpec> {
    let mut found = None;
    for (fi, f) in hand.fingers.iter().enumerate() {
        for (si, s) in f.segments.iter().enumerate() {
            if format!("{}.{}", f.name, s.name) == name {
                found = Some((fi, si));
            }
        }
    }
    let centre = center_angle(t);
    let span_v = t.get("span");
    let span = match &span_v {
        Some(v) => v.positive(),
        None => Some(180.0),
    };
    if let (Some(s), Some(v)) = (span, &span_v)
        && s > 360.0
    {
        v.error(format!("`{}` must be at most 360 (degrees)", v.path()));
    }
    let along = fraction_range(t, "along");
    let rows = count(t, "rows");
    let cols = count(t, "cols");
    if let Some(v) = t.get("across") {
        v.error(format!(
            "`{}`: `across` is for palm patches; segment patches use `angle`/`side` and `span`",
            v.path()
        ));
    }
    let Some((finger, segment)) = found else {
        let mut names = vec!["palm".to_string()];
        for f in &hand.fingers {
            names.extend(f.segments.iter().map(|s| format!("{}.{}", f.name, s.name)));
        }
        let msg = format!(
            "`{}`: `{name}` is neither `palm` nor a `<finger>.<segment>` of this hand",
            on.path()
        );
        match did_you_mean(name, names.iter().map(String::as_str)) {
            Some(s) => on.error_with_help(msg, format!("did you mean `{s}`?")),
            None => on.error(msg),
        }
        return None;
    };
    let (angle, side) = centre?;
    let span = span.filter(|s| *s <= 360.0)?;
    let ((rows, rv), (cols, _)) = (rows?, cols?);
    if rows * cols > MAX_PATCH_TAXELS {
        rv.error(format!(
            "`{}`: more than {MAX_PATCH_TAXELS} taxels in one patch",
            t.path()
        ));
        return None;
    }
    Some(PatchSpec {
        name: qualified(&hand.prefix, &format!("{name}.{side}")),
        surface: PatchSurface::Capsule {
            finger,
            segment,
            angle: angle.to_radians(),
            span: span.to_radians(),
            along: along?,
        },
        rows,
        cols,
    })
}

fn palm_on(t: &TableReader<'_>, hand: &Hand) -> Option<PatchSpec> {
    let face = t.require("side").and_then(|v| face_of(&v));
    let along = fraction_range(t, "along");
    let across = fraction_range(t, "across");
    let rows = count(t, "rows");
    let cols = count(t, "cols");
    for key in ["angle", "span"] {
        if let Some(v) = t.get(key) {
            v.error(format!(
                "`{}`: `{key}` is for segment patches; palm patches use `side` and `across`",
                v.path()
            ));
        }
    }
    let face = face?;
    let ((rows, rv), (cols, _)) = (rows?, cols?);
    if rows * cols > MAX_PATCH_TAXELS {
        rv.error(format!(
            "`{}`: more than {MAX_PATCH_TAXELS} taxels in one patch",
            t.path()
        ));
        return None;
    }
    Some(PatchSpec {
        name: qualified(&hand.prefix, &format!("palm.{}", face.as_str())),
        surface: PatchSurface::Palm {
            face,
            along: along?,
            across: across?,
        },
        rows,
        cols,
    })
}

/// Reads one hand's patch tables. `hand` is the hand they refer to (its
/// fingers and palm must be read already).
pub(crate) fn read_patches(tables: &[TableReader<'_>], hand: &Hand) -> Option<Vec<PatchSpec>> {
    let mut out = Vec::with_capacity(tables.len());
    let mut ok = true;
    for t in tables {
        let on = t.require("on");
        let name = on.as_ref().and_then(|v| v.str());
        let spec = match (on.as_ref(), name) {
            (Some(_), Some("palm")) => palm_on(t, hand),
            (Some(v), Some(n)) => segment_on(t, v, hand, n),
            _ => None,
        };
        match spec {
            Some(s) => out.push(s),
            None => ok = false,
        }
    }
    ok.then_some(out)
}

/// Marks every key of the patch tables as read, for a hand that failed to
/// load (its other problems are reported; these tables are not judged).
pub(crate) fn skip_patches(tables: &[TableReader<'_>]) {
    for t in tables {
        t.entries();
    }
}

/// Expands a hand's patches into `layout`.
pub(crate) fn expand(
    layout: &mut TaxelLayout,
    hand: &Hand,
    hand_index: usize,
    specs: Vec<PatchSpec>,
) {
    for s in specs {
        layout.push_patch(hand, hand_index, s.name, s.surface, s.rows, s.cols);
    }
}
