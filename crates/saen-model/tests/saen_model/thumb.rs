//! Issue 10: the thumb opposes. Within the joint limits, the thumb's distal
//! pad faces the forefinger's and the middle finger's distal pads squarely
//! (outward normals within 10° of anti-parallel, each pad within 2 mm of
//! the other's normal) at every gap from 0 to 60 mm, and presses on the
//! radial side of the forefinger's middle segment and on the ring finger's
//! distal pad (the seed's chopstick grip: the lower stick rests on the ring
//! finger, the palm joint cupping it toward the thumb). Postures are solved with
//! saen's own Jacobians ([`saen_model::Facing`]).

use saen_model::{Facing, FacingMeasure, FacingPosture, Robot};

const THUMB_PAD: &str = "thumb.distal.front";
const THUMB: [&str; 4] = ["thumb_opp", "thumb_cmc", "thumb_mcp", "thumb_ip"];

fn accept(gap: f64) -> impl Fn(&FacingMeasure) -> bool {
    move |m| m.within(gap, 10f64.to_radians(), 0.002, 0.001)
}

fn problem(robot: &Robot, target: &str, finger: &str) -> Facing {
    let mut dofs = THUMB.to_vec();
    let own: Vec<String> = ["abd", "mcp", "pip"]
        .iter()
        .map(|j| format!("{finger}_{j}"))
        .collect();
    dofs.extend(own.iter().map(String::as_str));
    if robot.model.joint_id("palm_joint").is_some() && finger == "ring" {
        dofs.push("palm_joint");
    }
    Facing::new(robot, THUMB_PAD, target, &dofs).unwrap()
}

/// A posture at `gap`: by continuation from `from` when that works, else
/// by a multi-start search.
fn reach(facing: &mut Facing, q0: &[f64], from: Option<&[f64]>, gap: f64) -> FacingPosture {
    if let Some(q) = from {
        let p = facing.solve(q, gap, 200).unwrap();
        if accept(gap)(&p.measure) {
            return p;
        }
    }
    facing
        .search(q0, gap, 300, 10, accept(gap))
        .unwrap()
        .unwrap_or_else(|| panic!("no posture within the limits at gap {gap} m"))
}

fn pads_face_each_other_from_0_to_60_mm(robot: &str) {
    let robot = Robot::load(robot).unwrap();
    let q0 = vec![0.0; robot.model.dof()];
    for finger in ["index", "middle"] {
        let target = format!("{finger}.distal.front");
        let mut facing = problem(&robot, &target, finger);
        let mut prev: Option<Vec<f64>> = None;
        for mm in (0..=60).step_by(5) {
            let gap = f64::from(mm) * 1e-3;
            let p = reach(&mut facing, &q0, prev.as_deref(), gap);
            let m = p.measure;
            assert!(accept(gap)(&m), "{THUMB_PAD} ↔ {target} at {mm} mm: {m:?}");
            prev = Some(p.q);
        }
    }
}

fn thumb_presses(robot: &str, supports: &[(&str, &str)]) {
    let robot = Robot::load(robot).unwrap();
    let q0 = vec![0.0; robot.model.dof()];
    for &(target, finger) in supports {
        let mut facing = problem(&robot, target, finger);
        let p = reach(&mut facing, &q0, None, 0.0);
        assert!(
            accept(0.0)(&p.measure),
            "{THUMB_PAD} on {target}: {:?}",
            p.measure
        );
    }
}

#[test]
fn issue_10_right_hand_thumb_pad_faces_index_and_middle_pads_at_0_to_60_mm() {
    pads_face_each_other_from_0_to_60_mm("right-hand");
}

#[test]
fn issue_10_left_hand_arm_thumb_pad_faces_index_and_middle_pads_at_0_to_60_mm() {
    pads_face_each_other_from_0_to_60_mm("left-hand-arm");
}

#[test]
fn issue_10_right_hand_thumb_presses_index_side_and_ring_tip() {
    thumb_presses(
        "right-hand",
        &[
            ("index.middle.radial", "index"),
            ("ring.distal.front", "ring"),
        ],
    );
}

/// The left hand has no palm joint, and without it (the seed, §2) "the ring
/// finger cannot reach to the lower chopstick": only the forefinger's side.
#[test]
fn issue_10_left_hand_arm_thumb_presses_index_side() {
    thumb_presses("left-hand-arm", &[("index.middle.radial", "index")]);
}
