//! `saen model`.

use crate::common::{json, saen};

#[test]
fn right_hand_text() {
    let out = saen(&["model", "right-hand"]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    insta::assert_snapshot!(out.stdout);
}

#[test]
fn seed_robots_report_17_and_22_dof() {
    let r = json(&["model", "right-hand", "--json"]);
    assert_eq!(r["dof"], 17);
    assert_eq!(r["dof_names"].as_array().unwrap().len(), 17);
    assert_eq!(r["coupled"].as_array().unwrap().len(), 4);
    assert_eq!(r["coupled"][0]["leader"], "index_pip");
    assert_eq!(r["coupled"][0]["ratio"], 0.8);
    let l = json(&["model", "left-hand-arm", "--json"]);
    assert_eq!(l["dof"], 22);
    for key in ["dof", "dof_names", "coupled", "locations", "taxels"] {
        assert!(l.get(key).is_some(), "missing {key}");
    }
}

#[test]
fn left_hand_arm_json_summary() {
    let l = json(&["model", "left-hand-arm", "--json"]);
    let summary = serde_json::json!({
        "dof": l["dof"],
        "dof_names": l["dof_names"],
        "coupled": l["coupled"],
        "n_locations": l["locations"].as_array().unwrap().len(),
        "first_locations": l["locations"].as_array().unwrap()[..8],
    });
    insta::assert_json_snapshot!(summary);
}

#[test]
fn bare_urdf_path_loads_without_locations() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("two.urdf");
    std::fs::write(
        &path,
        r#"<robot name="two"><link name="a"/><link name="b"/>
<joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint></robot>"#,
    )
    .unwrap();
    let r = json(&["model", path.to_str().unwrap(), "--json"]);
    assert_eq!(r["dof"], 1);
    assert_eq!(r["locations"].as_array().unwrap().len(), 0);
}

#[test]
fn bad_urdf_is_refused_with_lines() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bad.urdf");
    std::fs::write(
        &path,
        "<robot name=\"bad\">\n<link name=\"a\"/>\n<joint name=\"j\" type=\"revolute\">\n<parent link=\"a\"/><child link=\"b\"/>\n<axis xyz=\"0 0 0\"/><limit lower=\"1\" upper=\"0\" effort=\"1\" velocity=\"1\"/>\n</joint>\n</robot>\n",
    )
    .unwrap();
    let out = saen(&["model", path.to_str().unwrap()]);
    assert_ne!(out.code, 0);
    assert!(
        out.stderr
            .contains("bad.urdf:3: <joint name=\"j\">: child link `b` does not exist"),
        "{}",
        out.stderr
    );
    assert!(
        out.stderr.contains("axis has zero length"),
        "{}",
        out.stderr
    );
    assert!(
        out.stderr.contains("limit lower (1) > upper (0)"),
        "{}",
        out.stderr
    );
}

#[test]
fn unknown_robot_suggests() {
    let out = saen(&["model", "left-hand-amr"]);
    assert_ne!(out.code, 0);
    assert!(
        out.stderr.contains("did you mean `left-hand-arm`"),
        "{}",
        out.stderr
    );
}
