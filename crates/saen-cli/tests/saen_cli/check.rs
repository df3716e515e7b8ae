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
