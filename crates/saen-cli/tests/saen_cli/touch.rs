//! `saen model … --json` taxel counts and `saen touch`.

use crate::common::{json, saen};

#[test]
fn issue_4_model_right_hand_reports_at_least_500_taxels_with_fig_2_coverage() {
    let v = json(&["model", "right-hand", "--json"]);
    assert!(v["taxels"].as_u64().unwrap() >= 500, "{}", v["taxels"]);
    let parts: Vec<&str> = v["taxel_coverage"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["part"].as_str().unwrap())
        .collect();
    assert_eq!(parts, ["thumb", "index", "middle", "ring", "palm"]);
}

#[test]
fn touch_press_reads_back_and_round_trips_through_a_frame_file() {
    let dir = tempfile::tempdir().unwrap();
    let frame = dir.path().join("frame.json");
    let svg = dir.path().join("heat.svg");
    let v = json(&[
        "touch",
        "left-hand-arm",
        "--press",
        "index.distal.front=2",
        "--write-frame",
        frame.to_str().unwrap(),
        "--out",
        svg.to_str().unwrap(),
        "--json",
    ]);
    let f = v["readouts"]["locations"]["index.distal.front"]["force_n"]
        .as_f64()
        .unwrap();
    assert!((f - 2.0).abs() < 0.1, "{f}");
    assert!(std::fs::read_to_string(&svg).unwrap().starts_with("<svg"));
    let again = json(&[
        "touch",
        "left-hand-arm",
        "--frame",
        frame.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(again["readouts"], v["readouts"]);
    let out = saen(&["touch", "right-hand", "--frame", frame.to_str().unwrap()]);
    let (ok, err) = (out.code == 0, out.stderr);
    assert!(!ok);
    assert!(err.contains("taxels"), "{err}");
}

#[test]
fn touch_png_is_written() {
    let path = crate::common::TempPath::new("touch.png");
    let out = saen(&["touch", "right-hand", "--out", path.to_str().unwrap()]);
    let (ok, err) = (out.code == 0, out.stderr);
    assert!(ok, "{err}");
    let bytes = std::fs::read(&path).unwrap();
    assert_eq!(&bytes[1..4], b"PNG");
}

#[test]
fn touch_press_at_an_unknown_location_suggests_one() {
    let out = saen(&["touch", "right-hand", "--press", "index.tipp=1"]);
    let (ok, err) = (out.code == 0, out.stderr);
    assert!(!ok);
    assert!(err.contains("index.tip"), "{err}");
}
