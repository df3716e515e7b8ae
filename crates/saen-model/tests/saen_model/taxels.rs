//! Taxel layouts: coverage of the shipped hands, geometry, file errors.

use saen_config::Source;
use saen_model::hand::PatchSurface;
use saen_model::{HandDescription, Robot};

fn covered(r: &Robot, part: &str) -> usize {
    r.hand
        .taxels
        .coverage()
        .iter()
        .filter(|(_, p, _)| *p == part)
        .map(|(_, _, n)| n)
        .sum()
}

#[test]
fn right_hand_has_more_than_500_taxels_as_fig_2() {
    let r = Robot::load("right-hand").unwrap();
    assert!(r.hand.taxels.len() >= 500, "{}", r.hand.taxels.len());
    for part in ["thumb", "index", "middle", "ring", "palm"] {
        assert!(covered(&r, part) > 0, "{part} not covered");
    }
    assert_eq!(
        covered(&r, "little"),
        0,
        "Fig. 2 leaves the little finger bare"
    );
}

#[test]
fn left_hand_covers_all_fingers_and_the_palm() {
    let r = Robot::load("left-hand-arm").unwrap();
    for part in ["thumb", "index", "middle", "ring", "little", "palm"] {
        assert!(covered(&r, part) > 0, "{part} not covered");
    }
}

#[test]
fn dual_arm_hands_match_their_single_versions() {
    let d = Robot::load("dual-arm").unwrap();
    let l = Robot::load("left-hand-arm").unwrap();
    let r = Robot::load("right-hand").unwrap();
    assert_eq!(
        d.hand.taxels.len(),
        l.hand.taxels.len() + r.hand.taxels.len()
    );
    assert!(
        d.hand
            .taxels
            .patches()
            .iter()
            .any(|p| p.name == "left.index.distal.front")
    );
}

#[test]
fn taxels_lie_on_the_capsule_with_outward_normals_and_exact_area() {
    let r = Robot::load("left-hand-arm").unwrap();
    let layout = &r.hand.taxels;
    for patch in layout.patches() {
        let PatchSurface::Capsule {
            finger,
            segment,
            span,
            along,
            ..
        } = patch.surface
        else {
            continue;
        };
        let seg = &r.hand.hands[patch.hand].fingers[finger].segments[segment];
        let mut area = 0.0;
        for t in &layout.taxels()[patch.taxels()] {
            assert_eq!(t.link, seg.link);
            // Distance from the segment's axis (clamped to the cap centres) is the radius.
            let x = t.position.coords.dot(&seg.along);
            let c = x.clamp(seg.radius, seg.length - seg.radius);
            let axis_point = seg.along.as_ref() * c;
            let d = t.position.coords - axis_point;
            assert!(
                (d.norm() - seg.radius).abs() < 1e-9,
                "{}: off surface",
                patch.name
            );
            assert!(
                (d.normalize() - t.normal.as_ref()).norm() < 1e-9,
                "{}: normal",
                patch.name
            );
            area += t.area;
            assert!(
                t.reach > 0.0 && t.reach < 0.02,
                "{}: reach {}",
                patch.name,
                t.reach
            );
        }
        assert_eq!(along, [0.0, 1.0], "shipped patches cover whole segments");
        let expected = seg.radius * span * seg.length;
        assert!(
            (area - expected).abs() < 1e-12,
            "{}: {area} vs {expected}",
            patch.name
        );
    }
}

#[test]
fn patch_errors_are_all_reported_with_positions() {
    let r = Robot::load("right-hand").unwrap();
    let good = include_str!("../../../../models/right-hand.hand.toml");
    let bad = good.replacen(
        "taxels = [",
        "taxels = [\n  { on = \"index.distl\", side = \"front\", rows = 2, cols = 2 },\n  \
         { on = \"palm\", side = \"top\", rows = 0, cols = 2, span = 10 },\n  \
         { on = \"index.distal\", angle = 10, side = \"front\", along = [0.8, 0.2], rows = 2, colls = 2 },",
        1,
    );
    let err = HandDescription::from_toml(&Source::new("bad.hand.toml", bad), &r.model).unwrap_err();
    let shown = err.to_string();
    for expected in [
        "bad.hand.toml:14:10: error: `hands[0].taxels[0].on`: `index.distl` is neither `palm`",
        "did you mean `index.distal`?",
        "`hands[0].taxels[1].side` must be \"front\", \"back\", \"radial\" or \"ulnar\"",
        "`hands[0].taxels[1].rows` must be at least 1",
        "`span` is for segment patches",
        "give `side` or `angle`, not both",
        "`hands[0].taxels[2].along` must be [from, to]",
        "unknown key `colls`",
        "missing key `cols`",
    ] {
        assert!(
            shown.contains(expected),
            "missing {expected:?} in:\n{shown}"
        );
    }
}
