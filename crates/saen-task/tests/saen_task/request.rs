//! `saen solve` requests: parsing, clear errors, and agreement of random
//! requests with an independent SVD pseudo-inverse.

use nalgebra::DVector;
use proptest::prelude::*;
use saen_task::request::{Request, RequestError, solve};
use serde_json::json;

use saen_control::test_support::{
    Rng, VelocityProblem, condition, dense_system, random_velocity_problem, rel_err, robot,
    svd_solve,
};

fn parse(v: serde_json::Value) -> Request {
    serde_json::from_value(v).unwrap()
}

#[test]
fn unknown_location_suggests_a_name() {
    let r = robot("left-hand-arm");
    let req = parse(
        json!({"q": vec![0.0; 22], "points": [{"at": "index.tp", "velocity": [0,0,0,0,0,0]}]}),
    );
    let e = solve(&r, &req).unwrap_err();
    assert_eq!(
        e.to_string(),
        "points[0]: unknown location `index.tp` (did you mean `index.tip`?)"
    );
    let req = parse(
        json!({"q": vec![0.0; 22], "points": [{"at": {"link": "plam", "point": [0,0,0]}, "velocity": [0,0,0,0,0,0]}]}),
    );
    assert!(
        solve(&r, &req)
            .unwrap_err()
            .to_string()
            .contains("did you mean `palm`")
    );
}

#[test]
fn wrong_q_length_names_the_dofs() {
    let r = robot("right-hand");
    let req = parse(json!({"q": [0.0, 1.0], "points": []}));
    let e = solve(&r, &req).unwrap_err();
    assert!(matches!(
        e,
        RequestError::WrongQLength {
            expected: 17,
            got: 2,
            ..
        }
    ));
    assert!(e.to_string().contains("thumb_opp"), "{e}");
}

#[test]
fn bad_points_are_explained() {
    let r = robot("left-hand-arm");
    let q = vec![0.1; 22];
    let cases = [
        (json!({"at": "index.tip"}), "give exactly one of"),
        (
            json!({"at": "index.tip", "velocity": [0,0,0,0,0,0], "force": {"to": 1}}),
            "mixes position, velocity and force keys",
        ),
        (
            json!({"at": "index.tip", "force": {"to": 1}}),
            "measured_force.\"index.tip\"",
        ),
        (
            json!({"at": {"link": "palm", "point": [0,0,0]}, "force": {"to": 1, "measured": 0}}),
            "needs `at.normal`",
        ),
        (
            json!({"at": "index.tip", "position": {"to": [0,0,0], "rotation": [[1,0,0],[0,1,0],[0,0,2]]}}),
            "not a rotation",
        ),
    ];
    for (point, msg) in cases {
        let req = parse(json!({"q": q, "points": [point]}));
        let e = solve(&r, &req).unwrap_err().to_string();
        assert!(e.contains(msg), "{e} lacks {msg}");
    }
    let req = parse(json!({"q": q, "measured_force": {"index.tpi": 1.0},
        "points": [{"at": "index.tip", "force": {"to": 1}}]}));
    let e = solve(&r, &req).unwrap_err().to_string();
    assert!(e.contains("missing") || e.contains("measured_force"), "{e}");
    // Unknown keys are refused by the parser, with the expected ones listed.
    let bad: Result<Request, _> =
        serde_json::from_value(json!({"q": [], "points": [{"at": "x", "velocty": [0]}]}));
    assert!(
        bad.unwrap_err()
            .to_string()
            .contains("unknown field `velocty`")
    );
    // Numbers JSON cannot hold (1e999) are a parse error, never an infinity.
    assert!(serde_json::from_str::<Request>(r#"{"q": [1e999], "points": []}"#).is_err());
}

#[test]
fn force_and_position_requests_solve() {
    let r = robot("left-hand-arm");
    let req = parse(json!({
        "q": vec![0.2; 22],
        "measured_force": {"index.distal.front": 0.5},
        "points": [
            {"at": "index.distal.front", "force": {"to": 1.0, "kf": [0.01, 0.01, 0.01, 0, 0, 0]}},
            {"at": "thumb.tip", "position": {"to": [0.6, 0.1, 0.8]}, "weight": [1,1,1,0,0,0]},
        ],
        "options": {"conflict_threshold": 1e9}
    }));
    let s = solve(&r, &req).unwrap();
    assert!(s.qdot.iter().all(|v| v.is_finite()));
    assert_eq!(s.points.len(), 2);
    assert!(s.conflict.is_none());
}

fn to_json(p: &VelocityProblem, r: &saen_model::Robot) -> serde_json::Value {
    let points: Vec<_> = p
        .points
        .iter()
        .map(|cp| {
            let saen_control::Reference::Velocity { twist } = &cp.reference else {
                unreachable!()
            };
            let at = match &cp.site {
                saen_control::Site::Location { name, .. } => json!(name),
                saen_control::Site::Body { point, .. } => json!({
                    "link": r.model.link(point.link).name,
                    "point": [point.point.x, point.point.y, point.point.z],
                }),
            };
            json!({"at": at, "velocity": twist.as_slice(), "weight": cp.weight})
        })
        .collect();
    json!({"q": p.q, "points": points, "options": {"limits": false}})
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// Done-when: random requests agree with an independent pseudo-inverse.
    #[test]
    fn random_requests_match_svd(seed in any::<u64>()) {
        let r = robot("left-hand-arm");
        let mut rng = Rng::new(seed);
        let p = random_velocity_problem(&r, &mut rng);
        let text = serde_json::to_string(&to_json(&p, &r)).unwrap();
        let req: Request = serde_json::from_str(&text).unwrap();
        let s = solve(&r, &req).unwrap();
        let (a, b) = dense_system(&r, &p.q, &p.points);
        let (x_ref, rank) = svd_solve(&a, &b, saen_control::Solver::DEFAULT_RANK_TOLERANCE);
        prop_assert_eq!(s.rank, rank);
        let kappa = condition(&a, saen_control::Solver::DEFAULT_RANK_TOLERANCE);
        let err = rel_err(&DVector::from_column_slice(&s.qdot), &x_ref, 1e-12);
        prop_assert!(err < 1e-9 + 1e-14 * kappa, "err {:e} kappa {:e}", err, kappa);
    }
}

/// The same bad point in a task file and in a request: the one control-point reader
/// gives the same message, at file:line:col in the file and at the JSON path in the request.
#[test]
fn issue_11_task_files_and_requests_share_one_point_reader() {
    let cases = [
        (
            "rotation = [[1, 0, 0], [0, 1, 0], [0, 0, -1]]",
            json!({"at": "index.tip", "position": {"to": [0.3, 0.1, 0.9],
                "rotation": [[1, 0, 0], [0, 1, 0], [0, 0, -1]]}}),
            "position.rotation",
            " is not a rotation matrix (orthonormal rows within 1e-6, determinant +1)",
        ),
        (
            "weight = [1, 1, 1, -1, 0, 0]",
            json!({"at": "index.tip", "position": {"to": [0.3, 0.1, 0.9]},
                "weight": [1, 1, 1, -1, 0, 0]}),
            "weight",
            ": weights must be ≥ 0",
        ),
        (
            "kp = [1, 1, -1, 1, 1, 1]",
            json!({"at": "index.tip", "position": {"to": [0.3, 0.1, 0.9],
                "kp": [1, 1, -1, 1, 1, 1]}}),
            "position.kp",
            " is negative: a negative gain makes the loop diverge",
        ),
    ];
    let r = robot("right-hand");
    for (toml_key, point, json_path, message) in cases {
        let text = format!(
            "robot = \"right-hand\"\n[states.a]\nterminal = true\npoints = [\n  {{ at = \"index.tip\", position = [0.3, 0.1, 0.9], {toml_key} }},\n]\n"
        );
        let err = saen_task::file::load_task_str("p.toml", "p", &text, std::path::Path::new("."))
            .unwrap_err()
            .to_string();
        let file_key = json_path.rsplit('.').next().unwrap();
        assert!(err.contains("p.toml:5:"), "{err}");
        assert!(
            err.contains(&format!("`states.a.points[0].{file_key}`{message}")),
            "{err} lacks {message}"
        );
        let req = parse(json!({"q": vec![0.0; 17], "points": [point]}));
        let e = solve(&r, &req).unwrap_err().to_string();
        assert_eq!(e, format!("`points[0].{json_path}`{message}"));
    }
}
