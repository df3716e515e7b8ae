//! Reading a hand description TOML file (`<robot>.hand.toml`).
//!
//! ```toml
//! urdf = "right-hand.urdf"          # the robot file, relative to this file
//!
//! [[hands]]
//! prefix = ""                       # location name prefix ("left", "right", …)
//! side = "right"
//! wrist = { link = "palm", point = [0, 0, 0], normal = [-1, 0, 0] }
//! palm = { link = "palm", center = [0.1, 0, 0], size = [0.2, 0.17, 0.06],
//!          front = [0, 0, -1], radial = [0, 1, 0] }
//!
//! [[hands.fingers]]
//! name = "index"
//! front = [0, 0, -1]                # palmar direction in the segment frames
//! radial = [0, 1, 0]                # thumb-side direction
//! along = [1, 0, 0]                 # optional, default +x
//! segments = [ { name = "proximal", link = "index_proximal", length = 0.09, radius = 0.015 } ]
//!
//! [[hands.taxels]]                  # touch sensor patches (see `taxel_file`)
//! on = "index.distal"
//! side = "front"
//! span = 200                        # degrees around the segment
//! rows = 8
//! cols = 6
//!
//! [[locations]]                     # user-added locations
//! name = "index.nail"
//! link = "index_distal"
//! point = [0.03, 0, 0.013]
//! normal = [0, 0, 1]
//! ```

use nalgebra::{Point3, Unit, Vector3};

use super::generate::hand_locations;
use super::taxel_file::{PatchSpec, expand, read_patches, skip_patches};
use super::{Finger, Hand, HandDescription, Location, Palm, Segment, Side, TaxelLayout};
use crate::{LinkId, Model};
use saen_config::{
    Collector, Diagnostics, Source, TableReader, Value, did_you_mean, parse_document,
};

/// The `urdf = "…"` key of a hand description, read without a model.
pub(crate) fn urdf_key(source: &Source) -> Option<String> {
    let diags = Collector::new();
    let doc = parse_document(source, &diags);
    let root = TableReader::root(&doc, &diags);
    let out = root.get("urdf").and_then(|v| v.str().map(str::to_string));
    root.entries(); // suppress unknown-key reports in this first pass
    out
}

fn link(v: Option<Value<'_>>, model: &Model) -> Option<LinkId> {
    let v = v?;
    let name = v.str()?;
    let id = model.link_id(name);
    if id.is_none() {
        let msg = format!(
            "`{}`: link `{name}` is not in robot `{}`",
            v.path(),
            model.name()
        );
        match did_you_mean(name, model.links().iter().map(|l| l.name.as_str())) {
            Some(s) => v.error_with_help(msg, format!("did you mean `{s}`?")),
            None => v.error(msg),
        }
    }
    id
}

fn unit(t: &TableReader<'_>, key: &'static str) -> Option<Unit<Vector3<f64>>> {
    t.require(key)?.unit_vec3().map(Unit::new_unchecked)
}

fn point_normal(
    t: &TableReader<'_>,
    model: &Model,
) -> Option<(LinkId, Point3<f64>, Unit<Vector3<f64>>)> {
    let l = link(t.require("link"), model);
    let p = t.require("point").and_then(|v| v.vec3());
    let n = unit(t, "normal");
    Some((l?, Point3::from(p?), n?))
}

fn read_palm(t: &TableReader<'_>, model: &Model) -> Option<Palm> {
    let link = link(t.require("link"), model);
    let center = t.require("center").and_then(|v| v.vec3());
    let size = t.require("size").and_then(|v| v.vec3());
    let front = unit(t, "front");
    let radial = unit(t, "radial");
    if let Some(s) = size.filter(|s| s.iter().any(|x| *x <= 0.0)) {
        t.diags().error(
            format!("`{}.size` must be positive, found {s:?}", t.path()),
            t.get("size").map(|v| v.span()),
        );
        return None;
    }
    Some(Palm {
        link: link?,
        center: Point3::from(center?),
        size: size?,
        front: front?,
        radial: radial?,
    })
}

fn read_finger(t: &TableReader<'_>, model: &Model) -> Option<Finger> {
    let name = t.require("name").and_then(|v| v.str());
    let front = unit(t, "front");
    let radial = unit(t, "radial");
    let along = match t.get("along") {
        Some(v) => v.unit_vec3().map(Unit::new_unchecked),
        None => Some(Vector3::x_axis()),
    };
    let mut segments = Vec::new();
    let mut ok = true;
    for s in t
        .require("segments")
        .map(|v| v.tables())
        .unwrap_or_default()
    {
        let seg_name = s.require("name").and_then(|v| v.str());
        let link = link(s.require("link"), model);
        let length = s.require("length").and_then(|v| v.positive());
        let radius = s.require("radius").and_then(|v| v.positive());
        match (seg_name, link, length, radius, front, radial, along) {
            (
                Some(n),
                Some(link),
                Some(length),
                Some(radius),
                Some(front),
                Some(radial),
                Some(along),
            ) => segments.push(Segment {
                name: n.to_string(),
                link,
                length,
                radius,
                along,
                front,
                radial,
            }),
            _ => ok = false,
        }
    }
    if segments.is_empty() && ok {
        t.diags()
            .error(format!("`{}` has no segments", t.path()), Some(t.span()));
    }
    if !ok || segments.is_empty() {
        return None;
    }
    Some(Finger {
        name: name?.to_string(),
        segments,
    })
}

fn read_hand(t: &TableReader<'_>, model: &Model) -> Option<(Hand, Vec<Location>, Vec<PatchSpec>)> {
    let prefix = t.get("prefix").and_then(|v| v.str()).unwrap_or("");
    let side = t.require("side").and_then(|v| match v.str()? {
        "left" => Some(Side::Left),
        "right" => Some(Side::Right),
        other => {
            v.error(format!(
                "`{}` must be \"left\" or \"right\", found \"{other}\"",
                v.path()
            ));
            None
        }
    });
    let wrist = t
        .require("wrist")
        .and_then(|v| v.table())
        .and_then(|w| point_normal(&w, model));
    let palm = t
        .require("palm")
        .and_then(|v| v.table())
        .and_then(|p| read_palm(&p, model));
    let fingers: Vec<Option<Finger>> = t
        .tables("fingers")
        .iter()
        .map(|f| read_finger(f, model))
        .collect();
    let fingers: Option<Vec<Finger>> = fingers.into_iter().collect();
    let patch_tables = t.tables("taxels");
    let hand = match (side, palm, fingers) {
        (Some(side), Some(palm), Some(fingers)) => Hand {
            prefix: prefix.to_string(),
            side,
            palm,
            fingers,
        },
        _ => {
            skip_patches(&patch_tables);
            return None;
        }
    };
    let patches = read_patches(&patch_tables, &hand);
    let locations = hand_locations(&hand, wrist?);
    Some((hand, locations, patches?))
}

impl HandDescription {
    /// Reads a hand description for `model` from TOML. Every problem is
    /// reported at once, with positions: unknown keys (with "did you mean"),
    /// unknown links, missing keys, bad vectors, duplicate location names.
    pub fn from_toml(source: &Source, model: &Model) -> Result<HandDescription, Box<Diagnostics>> {
        let diags = Collector::new();
        let doc = parse_document(source, &diags);
        let description = {
            let root = TableReader::root(&doc, &diags);
            let _ = root.get("urdf").map(|v| v.str());
            let mut hands = Vec::new();
            let mut locations = Vec::new();
            let mut taxels = TaxelLayout::default();
            for h in root.tables("hands") {
                if let Some((hand, locs, patches)) = read_hand(&h, model) {
                    expand(&mut taxels, &hand, hands.len(), patches);
                    hands.push(hand);
                    locations.extend(locs);
                }
            }
            for l in root.tables("locations") {
                let name = l.require("name");
                let pn = point_normal(&l, model);
                let Some(name) = name else { continue };
                let Some(n) = name.str() else { continue };
                if locations.iter().any(|x: &Location| x.name == n) {
                    name.error(format!("duplicate location name `{n}`"));
                    continue;
                }
                if let Some((link, point, normal)) = pn {
                    locations.push(Location {
                        name: n.to_string(),
                        link,
                        point,
                        normal,
                        generated: false,
                    });
                }
            }
            HandDescription::new(hands, locations).with_taxels(taxels)
        };
        if diags.has_errors() {
            return Err(Box::new(diags.finish(source)));
        }
        Ok(description)
    }
}
