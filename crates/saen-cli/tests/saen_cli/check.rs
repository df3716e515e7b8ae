//! `saen check` and `saen graph`.

use crate::common::saen;

const BROKEN: &str = "crates/saen-task/tests/data/broken.toml";
const ALL: &str = "crates/saen-task/tests/data/all_events.toml";

#[test]
fn check_lists_every_problem_of_a_broken_file() {
    let out = saen(&["check", BROKEN]);
    assert_eq!(out.code, 1);
    insta::assert_snapshot!(out.stderr);
}

#[test]
fn check_passes_a_good_file() {
    let out = saen(&["check", ALL]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    insta::assert_snapshot!(out.stdout);
}

#[test]
fn graph_draws_states_and_events() {
    let dot = saen(&["graph", ALL, "--format", "dot"]);
    assert_eq!(dot.code, 0, "{}", dot.stderr);
    insta::assert_snapshot!(dot.stdout);
    let mermaid = saen(&["graph", ALL, "--format", "mermaid"]).stdout;
    assert!(mermaid.starts_with("flowchart TD"));
    assert!(
        mermaid.contains("s2 -- \"ForceBelow(index.distal.front #lt; 0.2 N)\" --> s3"),
        "{mermaid}"
    );
    let svg = saen(&["graph", ALL, "--format", "svg"]).stdout;
    assert!(
        svg.starts_with("<svg") && svg.contains("WatchIntegratedError(E &gt; 0.00001)"),
        "{svg}"
    );
}

#[test]
fn issue_16_check_recognises_a_scenario_file() {
    let out = saen(&["check", "tasks/scissors.scenario.toml"]);
    assert_eq!(out.code, 0, "{}{}", out.stdout, out.stderr);
    assert!(
        out.stdout
            .contains("ok — scenario `scissors`: robot left-hand-arm"),
        "{}",
        out.stdout
    );
}

#[test]
fn issue_16_check_of_a_folder_checks_every_file_in_it() {
    let out = saen(&["check", "tasks/"]);
    assert_eq!(out.code, 0, "{}{}", out.stdout, out.stderr);
    // Three tasks (each also checks its scenario) and the three scenarios.
    assert_eq!(
        out.stdout.matches("ok — scenario").count(),
        6,
        "{}",
        out.stdout
    );
    assert!(
        out.stdout
            .contains("tasks/: 6 file(s) checked: 6 ok, 0 with errors; 0 skipped"),
        "{}",
        out.stdout
    );
}

#[test]
fn issue_16_check_says_what_kind_of_file_it_expected() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("what.toml");
    std::fs::write(&p, "answer = 42\n").unwrap();
    std::fs::write(dir.path().join("notes.txt"), "hello").unwrap();
    let out = saen(&["check", p.to_str().unwrap()]);
    assert_eq!(out.code, 1);
    assert!(
        out.stderr
            .contains("not a file saen knows; expected a task file"),
        "{}",
        out.stderr
    );
    let out = saen(&["check", dir.path().to_str().unwrap()]);
    assert_eq!(out.code, 1);
    assert!(out.stderr.contains("notes.txt: skipped"), "{}", out.stderr);
    assert!(
        out.stdout.contains("0 ok, 1 with errors; 1 skipped"),
        "{}",
        out.stdout
    );
}

#[test]
fn issue_15_check_opens_the_scenario_and_finds_an_unknown_on_enter_state() {
    let dir = tempfile::tempdir().unwrap();
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
    let task = std::fs::read_to_string(format!("{root}/examples/tasks/press.toml")).unwrap();
    std::fs::write(dir.path().join("press.toml"), task).unwrap();
    let scenario =
        std::fs::read_to_string(format!("{root}/examples/tasks/press.scenario.toml")).unwrap();
    std::fs::write(
        dir.path().join("press.scenario.toml"),
        format!(
            "{scenario}\n[[operator]]\non_enter = \"pres\"\naction = \"press\"\nlocation = \"index.tip\"\nforce = 1.0\nduration = 0.1\n"
        ),
    )
    .unwrap();
    let out = saen(&["check", dir.path().join("press.toml").to_str().unwrap()]);
    assert_eq!(out.code, 1, "{}{}", out.stdout, out.stderr);
    assert!(
        out.stderr.contains(
            "operator step 1: `on_enter = \"pres\"` is not a State of the task (did you mean `press`?)"
        ),
        "{}",
        out.stderr
    );
}

/// A task with errors and its scenario with errors, in a temp dir: `saen
/// check` output with the dir's path replaced by `<dir>`.
fn check_pair(task: &str, scenario: Option<&[u8]>) -> (i32, String) {
    let dir = tempfile::tempdir().unwrap();
    let t = dir.path().join("pair.toml");
    std::fs::write(&t, task).unwrap();
    if let Some(s) = scenario {
        std::fs::write(dir.path().join("pair.scenario.toml"), s).unwrap();
    }
    let out = saen(&["check", t.to_str().unwrap()]);
    let shown = format!("{}{}", out.stdout, out.stderr);
    (
        out.code,
        shown.replace(dir.path().to_str().unwrap(), "<dir>"),
    )
}

const PAIR_TASK: &str = r#"robot = "right-hand"
scenario = "pair.scenario.toml"
start = "press"

[gains]
kp = -8.0

[states.press]
points = [{ at = "index.tipp", velocity = [0.0, 0.0, -0.02] }]
events = [{ event = "TimeUp", after = 1.0, to = "dne" }]

[states.done]
terminal = true
"#;

const PAIR_SCENARIO: &str = r#"name = "pair"

[robot]
name = "right-hand"
initial = { index_mpc = 0.3 }

[[materials]]
name = "wood"
friction = -0.6

[[environment]]
name = "table"
material = "wood"
pose = { position = [0.35, 0.0, -0.04] }
parts = [{ name = "top", box = [0.2, 0.4, 0.04] }]
colour = "brown"

[[operator]]
on_enter = "press"
action = "press"
location = "index.distal.frnt"
force = 1.0
duration = 0.1
"#;

#[test]
fn issue_15_check_reports_every_problem_of_a_task_and_its_scenario_at_once() {
    let (code, shown) = check_pair(PAIR_TASK, Some(PAIR_SCENARIO.as_bytes()));
    assert_eq!(code, 1, "{shown}");
    insta::assert_snapshot!(shown);
}

#[test]
fn issue_15_check_of_a_good_task_finds_an_unknown_location_in_its_scenario() {
    let task = PAIR_TASK
        .replace("kp = -8.0", "kp = 8.0")
        .replace("index.tipp", "index.tip")
        .replace("\"dne\"", "\"done\"");
    let scenario = PAIR_SCENARIO
        .replace("index_mpc", "index_mcp")
        .replace("-0.6", "0.6")
        .replace("colour = \"brown\"\n", "");
    let (code, shown) = check_pair(&task, Some(scenario.as_bytes()));
    assert_eq!(code, 1, "{shown}");
    insta::assert_snapshot!(shown);
}

#[test]
fn issue_15_check_says_when_a_tasks_scenario_is_missing_or_unreadable() {
    let good = PAIR_TASK
        .replace("kp = -8.0", "kp = 8.0")
        .replace("index.tipp", "index.tip")
        .replace("\"dne\"", "\"done\"");
    for task in [good.as_str(), PAIR_TASK] {
        let (code, shown) = check_pair(task, None);
        assert_eq!(code, 1, "{shown}");
        assert!(
            shown.contains(
                "<dir>/pair.toml:2:12: error: scenario `pair.scenario.toml` cannot be read (<dir>/pair.scenario.toml): "
            ),
            "{shown}"
        );
        let (code, shown) = check_pair(task, Some(b"name = \"\xff\xfe\"\n"));
        assert_eq!(code, 1, "{shown}");
        assert!(
            shown.contains(
                "<dir>/pair.toml:2:12: error: scenario `pair.scenario.toml` cannot be read"
            ) && shown.contains("UTF-8"),
            "{shown}"
        );
    }
}
