//! Issue 15: inputs that crashed, hung or silently lied now give a clear
//! error (what, where) and a non-zero exit. Each test is one reproduction.

use std::path::{Path, PathBuf};

use crate::common::{Output, saen};

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// A right-hand task: `settings` at the top, State `a` with `points` and
/// `events`, terminal State `b`.
fn task(settings: &str, points: &str, events: &str) -> String {
    format!(
        "robot = \"right-hand\"\n{settings}\n[states.a]\npoints = [{points}]\nevents = [{events}]\n\n[states.b]\nterminal = true\n"
    )
}

const HOLD: &str = "{ at = \"index.tip\", by = [0.0, 0.0, 0.0] }";
const LATER: &str = "{ event = \"TimeUp\", after = 1.0, to = \"b\" }";

fn check(dir: &Path, name: &str, text: &str) -> Output {
    let p = write(dir, name, text);
    saen(&["check", p.to_str().unwrap()])
}

fn fails_with(out: &Output, what: &str) {
    assert_eq!(out.code, 1, "{}{}", out.stdout, out.stderr);
    assert!(out.stderr.contains(what), "{}", out.stderr);
}

#[test]
fn issue_15_a_task_file_nested_20000_deep_is_an_error_not_a_stack_overflow() {
    let dir = tempfile::tempdir().unwrap();
    let deep = format!(
        "robot = \"right-hand\"\nx = {}{}\n",
        "[".repeat(20_000),
        "]".repeat(20_000)
    );
    let out = check(dir.path(), "deep.toml", &deep);
    fails_with(&out, "deep.toml:2:");
    fails_with(&out, "nested deeper than 64 arrays and tables");
}

#[test]
fn issue_15_a_urdf_nested_20000_deep_is_an_error_not_a_stack_overflow() {
    let dir = tempfile::tempdir().unwrap();
    let deep = format!(
        "<robot name=\"r\">{}{}</robot>",
        "<link name=\"a\">".repeat(20_000),
        "</link>".repeat(20_000)
    );
    let out = check(dir.path(), "deep.urdf", &deep);
    fails_with(&out, "elements nested deeper than 64 levels");
}

#[cfg(unix)]
#[test]
fn issue_15_reading_dev_zero_stops_at_the_size_limit() {
    fails_with(
        &saen(&["check", "/dev/zero"]),
        "larger than the limit of 16777216 bytes",
    );
    fails_with(&saen(&["run", "/dev/zero"]), "larger than the limit");
    fails_with(
        &saen(&["solve", "left-hand-arm", "--request", "/dev/zero"]),
        "larger than the limit",
    );
    fails_with(
        &saen(&["touch", "right-hand", "--frame", "/dev/zero"]),
        "larger than the limit",
    );
    // A record is refused by its first bytes, not after reading 4 GiB of it.
    fails_with(
        &saen(&["plot", "/dev/zero", "--out", "/dev/null"]),
        "no MCAP magic at the start",
    );
}

#[test]
fn issue_15_a_period_of_1e_300_s_is_an_error_not_a_run_that_never_ends() {
    let dir = tempfile::tempdir().unwrap();
    for (p, shown) in [
        ("1e-300", "1.000e-300"),
        ("1e-6", "1.000e-6"),
        ("5.0", "5.000e0"),
    ] {
        let out = check(
            dir.path(),
            "period.toml",
            &task(&format!("period = {p}"), HOLD, LATER),
        );
        fails_with(
            &out,
            "period.toml:2:10: error: `period` must be between 0.0001 s and 0.1 s",
        );
        fails_with(&out, shown);
    }
}

#[test]
fn issue_15_negative_gains_are_errors() {
    let dir = tempfile::tempdir().unwrap();
    let out = check(
        dir.path(),
        "gains.toml",
        &task("[gains]\nkp = -8\nkf = -0.01", HOLD, LATER),
    );
    fails_with(&out, "gains.toml:3:6: error: `gains.kp` is negative");
    fails_with(&out, "gains.toml:4:6: error: `gains.kf` is negative");
    let out = check(
        dir.path(),
        "point.toml",
        &task(
            "",
            "{ at = \"index.tip\", by = [0.0, 0.0, 0.0], kp = [1, 1, -1, 1, 1, 1] }",
            LATER,
        ),
    );
    fails_with(&out, "is negative: a negative gain makes the loop diverge");
}

#[test]
fn issue_15_absurd_velocities_and_targets_are_errors() {
    let dir = tempfile::tempdir().unwrap();
    let points = "{ at = \"index.tip\", velocity = [9e18, 0, 0] }, \
        { at = \"thumb.tip\", position = [2147483648.0, 0, 0] }, \
        { at = \"ring.tip\", angular = [1e308, 0, 0] }";
    let out = check(dir.path(), "mag.toml", &task("", points, LATER));
    fails_with(
        &out,
        "velocity (m/s) 9.000e18 is more than this robot can do",
    );
    fails_with(
        &out,
        "position target (largest coordinate, m from the base) 2.147e9",
    );
    fails_with(&out, "angular velocity (rad/s) 1.000e308");
    // The run refuses it as well (it loads through the same checks).
    let run = saen(&[
        "run",
        dir.path().join("mag.toml").to_str().unwrap(),
        "--until",
        "1",
    ]);
    assert_eq!(run.code, 1, "{}{}", run.stdout, run.stderr);
}

#[test]
fn issue_15_zero_time_loops_are_errors() {
    let dir = tempfile::tempdir().unwrap();
    let self_loop = "{ event = \"ReachedToPosition\", at = \"index.tip\", by = [0.0, 0.0, 0.0], tolerance = 0.01, to = \"a\" }, ".to_string() + LATER;
    let out = check(dir.path(), "self.toml", &task("", HOLD, &self_loop));
    fails_with(
        &out,
        "state `a`: this event can send it back to itself in its first cycle",
    );
    let ring = "robot = \"right-hand\"\n[states.a]\nevents = [{ event = \"TimeUp\", after = 0.0, to = \"c\" }]\n\
        [states.c]\nevents = [{ event = \"TimeUp\", after = 0.001, to = \"a\" }]\n";
    let out = check(dir.path(), "ring.toml", ring);
    fails_with(&out, "states a → c → a switch every cycle forever");
    // A self-loop that waits a period or more is fine.
    let waits = format!("{{ event = \"TimeUp\", after = 0.5, to = \"a\" }}, {LATER}");
    let out = check(dir.path(), "waits.toml", &task("", HOLD, &waits));
    assert_eq!(out.code, 0, "{}", out.stderr);
}

/// The press example with `extra` appended to its scenario, in a temp dir.
fn press_with(dir: &Path, extra: &str) -> PathBuf {
    let t = std::fs::read_to_string(format!("{ROOT}/examples/tasks/press.toml")).unwrap();
    let s = std::fs::read_to_string(format!("{ROOT}/examples/tasks/press.scenario.toml")).unwrap();
    write(dir, "press.scenario.toml", &format!("{s}\n{extra}"));
    write(dir, "press.toml", &t)
}

#[test]
fn issue_15_attaching_an_object_that_is_not_present_is_an_error_not_a_panic() {
    let dir = tempfile::tempdir().unwrap();
    let task = press_with(
        dir.path(),
        "[[objects]]\nname = \"stick\"\nkind = \"rigid\"\nmass = 0.01\npresent = false\n\
         parts = [{ name = \"s\", box = [0.01, 0.01, 0.1] }]\n\n\
         [[operator]]\nat = 0.05\naction = \"attach\"\nobject = \"stick\"\nlink = \"palm\"\n",
    );
    let run = saen(&["run", task.to_str().unwrap(), "--until", "1", "--quiet"]);
    assert_eq!(run.code, 1, "{}{}", run.stdout, run.stderr);
    assert!(
        run.stderr.contains("error: the run stopped:") && run.stderr.contains("it is not present"),
        "{}",
        run.stderr
    );
    assert!(!run.stderr.contains("panicked"), "{}", run.stderr);
}

#[test]
fn issue_15_an_operator_step_on_an_unknown_state_is_refused_by_run() {
    let dir = tempfile::tempdir().unwrap();
    let task = press_with(
        dir.path(),
        "[[operator]]\non_enter = \"pres\"\naction = \"press\"\nlocation = \"index.tip\"\nforce = 1.0\nduration = 0.1\n",
    );
    let run = saen(&["run", task.to_str().unwrap(), "--until", "1", "--quiet"]);
    assert_eq!(run.code, 1, "{}{}", run.stdout, run.stderr);
    assert!(
        run.stderr.contains("operator step 1: `on_enter = \"pres\"` is not a State of the task (did you mean `press`?)"),
        "{}",
        run.stderr
    );
}

#[test]
fn issue_15_a_press_above_the_sensor_limit_is_an_error_not_a_0_n_reading() {
    // 1e6 N makes 7.2e9 Pa on a taxel: the readout would drop it and read 0 N.
    let press = |n: &str| {
        saen(&[
            "touch",
            "left-hand-arm",
            "--press",
            &format!("index.distal.front={n}"),
        ])
    };
    fails_with(
        &press("1e6"),
        "the press makes 7.161e9 Pa on a taxel, above the sensor's limit of 1e9 Pa",
    );
    let ok = press("1e5");
    assert_eq!(ok.code, 0, "{}", ok.stderr);
    assert!(ok.stdout.contains("100000.000 N"), "{}", ok.stdout);
}

#[test]
fn issue_15_plot_of_a_record_with_a_corrupt_chunk_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let rec = dir.path().join("run.mcap");
    let task = format!("{ROOT}/examples/tasks/press.toml");
    let run = saen(&["run", &task, "--quiet", "--record", rec.to_str().unwrap()]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    // Flip a byte in the middle of the first chunk's compressed records.
    let mut bytes = std::fs::read(&rec).unwrap();
    let mut at = 8;
    loop {
        let len = u64::from_le_bytes(bytes[at + 1..at + 9].try_into().unwrap()) as usize;
        if bytes[at] == 0x06 {
            bytes[at + 9 + 44 + (len - 44) / 2] ^= 0x10;
            break;
        }
        at += 9 + len;
    }
    std::fs::write(&rec, &bytes).unwrap();
    let out = saen(&[
        "plot",
        rec.to_str().unwrap(),
        "--out",
        dir.path().join("p").to_str().unwrap(),
    ]);
    assert!(
        out.stderr.contains("skipped a corrupt part: chunk at byte"),
        "{}{}",
        out.stdout,
        out.stderr
    );
}

/// `(offset, opcode)` of each top-level record of an MCAP file, in order.
fn records(bytes: &[u8]) -> Vec<(usize, u8)> {
    let mut out = Vec::new();
    let mut at = 8;
    while at + 9 <= bytes.len() {
        let len = u64::from_le_bytes(bytes[at + 1..at + 9].try_into().unwrap()) as usize;
        out.push((at, bytes[at]));
        at = at.saturating_add(9).saturating_add(len);
    }
    out
}

/// Records `until` seconds of the shipped press example at `path`.
fn record_press(path: &std::path::Path, until: &str) {
    let task = format!("{ROOT}/examples/tasks/press.toml");
    let run = saen(&[
        "run",
        &task,
        "--quiet",
        "--until",
        until,
        "--record",
        path.to_str().unwrap(),
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
}

#[test]
fn issue_15_plot_of_a_record_with_a_corrupt_length_is_an_error_not_a_panic_or_an_abort() {
    let dir = tempfile::tempdir().unwrap();
    let rec = dir.path().join("run.mcap");
    record_press(&rec, "0.5");
    let good = std::fs::read(&rec).unwrap();
    let recs = records(&good);
    let (header, _) = recs[0];
    let (chunk, _) = *recs.iter().find(|r| r.1 == 0x06).unwrap();
    // The header's length (it panicked inside the mcap reader), a chunk's
    // length and its uncompressed size (it reserved exabytes and aborted).
    let cases = [
        (header + 1, 0u64),
        (header + 1, 3),
        (header + 1, u64::MAX),
        (chunk + 1, 1 << 62),
        (chunk + 9 + 16, 8_000_000_000_000_000_000),
    ];
    for (i, (at, value)) in cases.into_iter().enumerate() {
        let mut bytes = good.clone();
        bytes[at..at + 8].copy_from_slice(&value.to_le_bytes());
        let bad = dir.path().join(format!("bad{i}.mcap"));
        std::fs::write(&bad, &bytes).unwrap();
        let out = saen(&[
            "plot",
            bad.to_str().unwrap(),
            "--out",
            dir.path().join(format!("p{i}")).to_str().unwrap(),
        ]);
        assert!(
            (out.code == 0 || out.code == 1)
                && !out.stderr.contains("panicked")
                && out.stderr.contains(&format!("bad{i}.mcap")),
            "case {i} ({value} at byte {at}): exit {}\n{}",
            out.code,
            out.stderr
        );
    }
}

#[test]
fn issue_15_solve_with_weights_of_1e308_is_an_error_not_e_inf_rank_0() {
    let dir = tempfile::tempdir().unwrap();
    let req = std::fs::read_to_string(format!(
        "{ROOT}/crates/saen-cli/tests/data/solve-pinch.json"
    ))
    .unwrap()
    .replace(
        "\"weight\": [1, 1, 1, 0, 0, 0]",
        "\"weight\": [1e308, 1e308, 1e308, 0, 0, 0]",
    );
    let p = write(dir.path(), "req.json", &req);
    let out = saen(&["solve", "left-hand-arm", "--request", p.to_str().unwrap()]);
    assert_eq!(out.code, 1, "{}{}", out.stdout, out.stderr);
    assert!(!out.stdout.contains("inf"), "{}", out.stdout);
    assert!(out.stderr.contains("weight"), "{}", out.stderr);
}

#[test]
fn issue_15_a_metric_whose_bodies_are_not_present_has_no_value_not_nan() {
    // At 0.1 s the operator has not put the chopsticks in the hand yet.
    let (out, rec) = crate::common::run_recorded("tasks/chopsticks.toml", "0.1", "early.mcap");
    assert!(
        out.stdout
            .contains("tip_gap_m: no value (its bodies are not present)"),
        "{}",
        out.stdout
    );
    assert!(!out.stdout.contains("NaN"), "{}", out.stdout);
    // The record agrees: `null` there, read back as no number.
    let last = rec.metrics.iter().rfind(|m| m.name == "tip_gap_m").unwrap();
    assert!(last.value.is_nan(), "{}", last.value);
}

#[test]
fn issue_15_plot_of_a_record_whose_messages_do_not_decode_says_so() {
    // A record whose metric messages are an E-like value given as a string
    // and an empty payload: the plots would be empty, without a word.
    let dir = tempfile::tempdir().unwrap();
    let real = dir.path().join("real.mcap");
    record_press(&real, "0.1");
    let rec = dir.path().join("strings.mcap");
    let mut w = mcap::Writer::new(std::fs::File::create(&rec).unwrap()).unwrap();
    // The real run's metadata (its header, robot, end), none of its messages.
    let bytes = std::fs::read(&real).unwrap();
    for r in mcap::read::LinearReader::new(&bytes).unwrap() {
        if let mcap::records::Record::Metadata(m) = r.unwrap() {
            w.write_metadata(&m).unwrap();
        }
    }
    let schema = w.add_schema("saen.Metric", "jsonschema", b"{}").unwrap();
    let channel = w
        .add_channel(
            schema,
            saen_record::schema::METRICS,
            "json",
            &Default::default(),
        )
        .unwrap();
    for (i, payload) in [&br#"{"t": 0.0, "name": "E", "value": "1e-3"}"#[..], b""]
        .into_iter()
        .enumerate()
    {
        let header = mcap::records::MessageHeader {
            channel_id: channel,
            sequence: i as u32,
            log_time: i as u64,
            publish_time: i as u64,
        };
        w.write_to_known_channel(&header, payload).unwrap();
    }
    w.finish().unwrap();
    drop(w);
    let out = saen(&[
        "plot",
        rec.to_str().unwrap(),
        "--out",
        dir.path().join("p").to_str().unwrap(),
    ]);
    assert_eq!(out.code, 1, "{}{}", out.stdout, out.stderr);
    assert!(
        out.stderr
            .contains("2 message(s) did not decode (wrong types or empty payloads)"),
        "{}",
        out.stderr
    );
}
