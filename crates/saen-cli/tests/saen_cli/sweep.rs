//! Issue 10 (Deliver 6): `saen sweep`, `saen run --variant`, and the
//! outcomes in the run record.

use saen_record::Record;

use crate::common::saen;

const TASK: &str = "tasks/chopsticks.toml";

fn temp(name: &str) -> crate::common::TempPath {
    crate::common::TempPath::new(name)
}

/// The recorded value of outcome `label` (`outcome/<label>`) and its verdict.
pub fn recorded_outcome(rec: &Record, label: &str) -> (f64, bool) {
    let name = format!("outcome/{label}");
    let find = |n: &str| {
        rec.metrics
            .iter()
            .rfind(|m| m.name == n)
            .map(|m| m.value)
            .unwrap_or_else(|| panic!("the record has no metric `{n}`"))
    };
    (find(&name), find(&format!("{name}/passed")) == 1.0)
}

/// 3 short variants (1.5 s: the lower stick is in the hand from 1.2 s),
/// then the worst one replayed with `saen run --variant`: the replay's
/// recorded outcome equals the sweep's, to the bit.
#[test]
fn issue_10_sweep_reports_rate_interval_and_a_worst_variant_that_replays() {
    let out_path = temp("sweep.json");
    let out = saen(&[
        "sweep",
        TASK,
        "--variants",
        "3",
        "--seed",
        "4",
        "--until",
        "1.5",
        "--jobs",
        "2",
        "--quiet",
        "--out",
        out_path.to_str().unwrap(),
    ]);
    assert_eq!(out.code, 0, "{}{}", out.stdout, out.stderr);
    assert!(
        out.stdout.contains("Wilson 95 % interval"),
        "{}",
        out.stdout
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out_path).unwrap()).unwrap();
    let runs = json["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 3);
    // Short runs cannot complete 10 cycles: every variant fails, and the
    // interval of 0/3 is [0, 0.561].
    assert_eq!(json["successes"], 0);
    let hi = json["wilson95"][1].as_f64().unwrap();
    assert!((hi - 0.5615).abs() < 1e-3, "{hi}");
    let worst = json["worst"]["index"].as_u64().unwrap() as usize;
    let replay = json["worst"]["replay"].as_str().unwrap();
    assert!(
        replay.starts_with(&format!("saen run {TASK} --variant {worst} --seed 4")),
        "{replay}"
    );
    assert!(
        out.stdout.contains(&format!("replay: {replay}")),
        "{}",
        out.stdout
    );
    let swept = runs[worst]["outcomes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|o| o["outcome"] == "lower_offset_m.max")
        .unwrap()["value"]
        .as_f64()
        .unwrap();

    let rec_path = temp("replay.mcap");
    let run = saen(&[
        "run",
        TASK,
        "--until",
        "1.5",
        "--quiet",
        "--variant",
        &worst.to_string(),
        "--seed",
        "4",
        "--record",
        rec_path.to_str().unwrap(),
    ]);
    assert_eq!(run.code, 0, "{}{}", run.stdout, run.stderr);
    assert!(
        run.stdout
            .contains(&format!("variant {worst} of seed 4: friction/skin")),
        "{}",
        run.stdout
    );
    assert!(
        run.stdout.contains("outcomes: 1/4 passed"),
        "{}",
        run.stdout
    );
    let rec = Record::read(&rec_path).unwrap();
    let (replayed, passed) = recorded_outcome(&rec, "lower_offset_m.max");
    assert!(passed);
    assert_eq!(replayed.to_bits(), swept.to_bits(), "{replayed} vs {swept}");
    assert!(!recorded_outcome(&rec, "tip_gap_m.cycles").1);
}

#[test]
fn issue_10_sweep_refuses_a_scenario_without_outcomes() {
    let out = saen(&[
        "sweep",
        "tasks/scissors.toml",
        "--scenario",
        "crates/saen-sim/scenarios/scissors.toml",
        "--variants",
        "2",
    ]);
    assert_ne!(out.code, 0);
    assert!(out.stderr.contains("no [[outcomes]]"), "{}", out.stderr);
    let out = saen(&["sweep", TASK, "--variants", "0"]);
    assert_ne!(out.code, 0);
    assert!(
        out.stderr.contains("--variants must be at least 1"),
        "{}",
        out.stderr
    );
}
