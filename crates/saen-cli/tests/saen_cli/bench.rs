//! `saen bench control --baseline --stages --json`: the side-by-side ratio
//! and the stage breakdown are printed (issue 14). Structure only: no
//! timing is asserted.

use crate::common::json;

#[test]
fn issue_14_bench_control_prints_baseline_ratio_and_stages() {
    let v = json(&[
        "bench",
        "control",
        "--points",
        "1,10",
        "--samples",
        "3",
        "--baseline",
        "--stages",
        "--json",
    ]);
    assert_eq!(v["bench"], "control");
    let results = v["results"].as_array().unwrap();
    assert_eq!(results.len(), 2);
    for (r, n) in results.iter().zip([1, 10]) {
        assert_eq!(r["points"], n);
        let (saen, base) = (
            r["median_ns"].as_f64().unwrap(),
            r["baseline"]["median_ns"].as_f64().unwrap(),
        );
        assert!(saen > 0.0 && base > 0.0);
        assert!(r["ratio"].as_f64().unwrap() > 0.0);
        let stages: Vec<&str> = r["stages"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s["stage"].as_str().unwrap())
            .collect();
        assert_eq!(
            stages,
            [
                "kinematics",
                "references",
                "jacobians",
                "reduction",
                "tree_qr",
                "solve",
                "limits",
                "error"
            ]
        );
        for s in r["stages"].as_array().unwrap() {
            assert!(s["flops"].as_f64().unwrap() > 0.0, "{s}");
        }
    }
}

#[test]
fn issue_14_baseline_and_stages_are_for_control_only() {
    let out = crate::common::saen(&[
        "bench",
        "kinematics",
        "--points",
        "1",
        "--samples",
        "1",
        "--baseline",
    ]);
    assert_ne!(out.code, 0);
    assert!(out.stderr.contains("control"), "{}", out.stderr);
}
