//! `saen solve`: JSON output snapshot and request errors.

use std::process::Command;

use serde_json::Value;

fn saen(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_saen"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.success(),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

fn data(name: &str) -> String {
    format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"))
}

/// Rounds every number to 9 significant digits (the snapshot should not
/// depend on the last bits of floating point).
fn round(v: &mut Value) {
    match v {
        Value::Number(n) => {
            if let Some(x) = n.as_f64()
                && n.is_f64()
            {
                let r: f64 = format!("{x:.8e}").parse().unwrap();
                *v = if r == 0.0 {
                    Value::from(0.0)
                } else {
                    Value::from(r)
                };
            }
        }
        Value::Array(a) => a.iter_mut().for_each(round),
        Value::Object(o) => o.values_mut().for_each(round),
        _ => {}
    }
}

#[test]
fn pinch_request_json() {
    let (ok, out, err) = saen(&[
        "solve",
        "left-hand-arm",
        "--request",
        &data("solve-pinch.json"),
        "--json",
    ]);
    assert!(ok, "{err}");
    let mut v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["rank"], 15);
    assert_eq!(v["points"].as_array().unwrap().len(), 4);
    for k in 16..22 {
        assert_eq!(v["qdot"][k], 0.0, "ring and little fingers move no point");
    }
    round(&mut v);
    insta::assert_json_snapshot!(v);
}

#[test]
fn request_errors_are_clear() {
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        (
            r#"{"q": [0, 0], "points": []}"#,
            "`q` has 2 values but the robot has 22 DOF",
        ),
        (
            r#"{"q": [0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0], "points": [{"at": "thumb.tp", "velocity": [0,0,0,0,0,0]}]}"#,
            "did you mean `thumb.tip`?",
        ),
        (r#"{"q": [NaN], "points": []}"#, "cannot be NaN or Infinity"),
        (r#"{"q": [], "pionts": []}"#, "unknown field `pionts`"),
    ];
    for (i, (text, msg)) in cases.iter().enumerate() {
        let path = dir.path().join(format!("bad{i}.json"));
        std::fs::write(&path, text).unwrap();
        let (ok, _, err) = saen(&[
            "solve",
            "left-hand-arm",
            "--request",
            path.to_str().unwrap(),
        ]);
        let flat = err.split_whitespace().collect::<Vec<_>>().join(" ");
        assert!(!ok && flat.contains(msg), "case {i}: {flat}");
    }
}

#[test]
fn text_output_lists_joints_and_points() {
    let (ok, out, err) = saen(&[
        "solve",
        "left-hand-arm",
        "--request",
        &data("solve-pinch.json"),
    ]);
    assert!(ok, "{err}");
    assert!(
        out.starts_with("E = ") && out.contains("thumb_opp") && out.contains("index.distal.front")
    );
}
