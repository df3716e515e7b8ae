//! Hand descriptions: generated names, user locations, file errors.

use std::sync::Arc;

use saen_config::Source;
use saen_model::{HandDescription, Kinematics, Robot};

#[test]
fn generated_names_cover_every_segment() {
    let r = Robot::load("right-hand").unwrap();
    for finger in ["index", "middle", "ring", "little"] {
        for seg in ["proximal", "middle", "distal"] {
            for side in ["front", "back", "radial", "ulnar"] {
                r.location(&format!("{finger}.{seg}.{side}")).unwrap();
            }
        }
        r.location(&format!("{finger}.tip")).unwrap();
    }
    for seg in ["metacarpal", "proximal", "distal"] {
        r.location(&format!("thumb.{seg}.front")).unwrap();
    }
    for name in ["wrist", "palm.center", "palm.back", "thumb.tip"] {
        r.location(name).unwrap();
    }
}

#[test]
fn front_faces_the_palm_side_and_radial_the_thumb() {
    // Open right hand, palm down: fronts point down (-z), radial toward +y.
    let r = Robot::load("right-hand").unwrap();
    let kin = Kinematics::new(Arc::clone(&r.model));
    let front = r.location("index.proximal.front").unwrap();
    let n = kin.vector_in_base(front.link, &front.normal);
    assert!(n.z < -0.99, "{n:?}");
    let radial = r.location("index.proximal.radial").unwrap();
    assert!(kin.vector_in_base(radial.link, &radial.normal).y > 0.99);
    let left = Robot::load("left-hand-arm").unwrap();
    let kin = Kinematics::new(Arc::clone(&left.model));
    let radial = left.location("index.proximal.radial").unwrap();
    assert!(kin.vector_in_base(radial.link, &radial.normal).y < -0.99);
}

#[test]
fn hand_file_errors_are_all_reported_with_positions() {
    let r = Robot::load("right-hand").unwrap();
    let text = r#"urdf = "right-hand.urdf"
colour = "red"

[[hands]]
side = "middle"
wrist = { link = "plam", point = [0, 0, 0], normal = [0, 0, 0] }
palm = { link = "palm", center = [0.1, 0, 0], size = [0.2, 0.17, 0.06], front = [0, 0, -1], radail = [0, 1, 0] }

[[locations]]
name = "index.tip"
link = "index_distal"
point = [0, 0, 0]
normal = [1, 0, 0]
"#;
    let err =
        HandDescription::from_toml(&Source::new("bad.hand.toml", text), &r.model).unwrap_err();
    let shown = err.to_string();
    for expected in [
        "bad.hand.toml:2:1: error: unknown key `colour`",
        "bad.hand.toml:5:8: error: `hands[0].side` must be \"left\" or \"right\"",
        "bad.hand.toml:6:18: error: `hands[0].wrist.link`: link `plam` is not in robot `right-hand`",
        "did you mean `palm`?",
        "must not be a zero vector",
        "unknown key `radail`",
        "did you mean `radial`?",
        "missing key `radial`",
    ] {
        assert!(
            shown.contains(expected),
            "missing {expected:?} in:\n{shown}"
        );
    }
}
