//! Issue 15: the fuzzing campaign over every input kind. Each kind's shipped
//! files are mutated structure-aware ([`mutate`]) and fed to the real parser
//! in process ([`kinds`]); what is accepted is then run briefly. An input
//! passes when it is rejected with a message or accepted and run without a
//! panic or a non-finite output; each test prints its counts (tried,
//! rejected, accepted) — `cargo test --release -p saen-cli fuzz -- --nocapture`.
//!
//! Seeded (a failure reproduces, and proptest shrinks it to the fewest
//! edits). `SAEN_FUZZ_CASES` sets the inputs per kind (CI default 150;
//! nightly e.g. 20000), `SAEN_FUZZ_SEED` another seed. The record fuzzer is
//! `saen-record`'s `issue_15_mutated_records_never_panic…`.

mod kinds;
mod mutate;
mod regressions;
mod tree;

use std::cell::RefCell;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use proptest::strategy::{BoxedStrategy, Strategy};
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};

use kinds::Outcome;
use tree::Tree;

pub fn root() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

fn read(rel: &str) -> String {
    std::fs::read_to_string(root().join(rel)).unwrap()
}

/// A shipped file to mutate.
enum Base {
    Toml(Tree),
    Json(Tree),
    Urdf(String),
}

impl Base {
    fn input(&self, plan: &mutate::Plan) -> String {
        match self {
            Base::Toml(t) => mutate::toml_input(t, plan),
            Base::Json(t) => mutate::json_input(t, plan),
            Base::Urdf(s) => mutate::urdf_input(s, plan),
        }
    }
}

#[derive(Default)]
struct Counts {
    tried: usize,
    rejected: usize,
    ran: usize,
    run_error: usize,
    run_errors: Vec<String>,
    rejections: Vec<String>,
    slowest: Duration,
}

fn cases(default: u32) -> u32 {
    std::env::var("SAEN_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

fn rng() -> TestRng {
    let seed: u64 = std::env::var("SAEN_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0x5eed_0015);
    let mut bytes = [0u8; 32];
    bytes[..8].copy_from_slice(&seed.to_le_bytes());
    TestRng::from_seed(RngAlgorithm::ChaCha, &bytes)
}

/// A message is clear when it says something and, for a file, names it.
fn clear(kind: &str, message: &str) -> bool {
    let names_file = kind == "request" || message.contains("fuzz/");
    !message.trim().is_empty() && names_file && !message.contains("panicked")
}

/// Runs `n` mutated inputs of `bases` through `check`; fails on a panic, a
/// non-finite output or an unclear rejection, and prints the counts.
fn campaign(
    kind: &str,
    bases: Vec<Base>,
    n: u32,
    check: impl Fn(usize, &str) -> Result<Outcome, String>,
) {
    campaign_with(kind, bases, n, mutate::plan().boxed(), check);
}

/// [`campaign`] with mutation plans drawn from `plans`.
fn campaign_with(
    kind: &str,
    bases: Vec<Base>,
    n: u32,
    plans: BoxedStrategy<mutate::Plan>,
    check: impl Fn(usize, &str) -> Result<Outcome, String>,
) {
    let counts = RefCell::new(Counts::default());
    let config = Config {
        cases: cases(n),
        failure_persistence: None,
        max_shrink_iters: 500,
        ..Config::default()
    };
    let mut runner = TestRunner::new_with_rng(config, rng());
    let strategy = (0..bases.len(), plans);
    let started = Instant::now();
    let result = runner.run(&strategy, |(b, plan)| {
        let text = bases[b].input(&plan);
        let t = Instant::now();
        let outcome = check(b, &text);
        let mut c = counts.borrow_mut();
        c.slowest = c.slowest.max(t.elapsed());
        c.tried += 1;
        let shown = || text.chars().take(3000).collect::<String>();
        match outcome {
            Err(e) => {
                return Err(TestCaseError::fail(format!(
                    "{kind}: {e}\n--- input:\n{}",
                    shown()
                )));
            }
            Ok(Outcome::Rejected(m)) if !clear(kind, &m) => {
                return Err(TestCaseError::fail(format!(
                    "{kind}: unclear rejection {m:?}\n--- input:\n{}",
                    shown()
                )));
            }
            Ok(Outcome::Rejected(m)) => {
                c.rejected += 1;
                if c.rejections.len() < 3 {
                    let first = m
                        .lines()
                        .find(|l| l.contains("error"))
                        .or_else(|| m.lines().next())
                        .unwrap_or("");
                    c.rejections.push(first.trim().to_string());
                }
            }
            Ok(Outcome::Ran) => c.ran += 1,
            Ok(Outcome::RunError(m)) => {
                c.run_error += 1;
                if c.run_errors.len() < 5 {
                    c.run_errors
                        .push(m.lines().next().unwrap_or("").to_string());
                }
            }
        }
        Ok(())
    });
    let c = counts.into_inner();
    if let Err(e) = result {
        panic!("fuzz {kind}: {e}");
    }
    println!(
        "fuzz {kind}: {} tried, {} rejected with a message, {} accepted ({} ran clean, {} stopped with a run error), 0 panics; slowest case {:.0} ms, {:.1} s in all",
        c.tried,
        c.rejected,
        c.ran + c.run_error,
        c.ran,
        c.run_error,
        c.slowest.as_secs_f64() * 1e3,
        started.elapsed().as_secs_f64()
    );
    for m in &c.rejections {
        println!("  rejected, e.g.: {m}");
    }
    for m in &c.run_errors {
        println!("  run error: {m}");
    }
    assert_eq!(c.tried, c.rejected + c.ran + c.run_error);
}

fn toml(files: &[&str]) -> Vec<Base> {
    files
        .iter()
        .map(|f| Base::Toml(Tree::from_toml(&read(f))))
        .collect()
}

#[test]
fn issue_15_fuzz_task_files() {
    let bases = toml(&[
        "tasks/scissors.toml",
        "tasks/chopsticks.toml",
        "tasks/hardware/right-hand-first-move.toml",
    ]);
    campaign("task", bases, 150, |_, t| kinds::task(t));
}

#[test]
fn issue_15_fuzz_scenarios() {
    let bases = toml(&[
        "tasks/scissors.scenario.toml",
        "tasks/chopsticks.scenario.toml",
    ]);
    campaign("scenario", bases, 150, |_, t| kinds::scenario(t));
}

#[test]
fn issue_15_fuzz_solve_requests() {
    let bases = vec![Base::Json(Tree::from_json(&read(
        "crates/saen-cli/tests/data/solve-pinch.json",
    )))];
    campaign("request", bases, 150, |_, t| kinds::request(t));
}

#[test]
fn issue_15_fuzz_urdfs() {
    let bases = vec![
        Base::Urdf(read("models/right-hand.urdf")),
        Base::Urdf(read("models/left-hand-arm.urdf")),
    ];
    campaign("urdf", bases, 150, |_, t| kinds::urdf(t));
}

#[test]
fn issue_15_fuzz_hand_descriptions() {
    let bases = toml(&[
        "models/right-hand.hand.toml",
        "models/left-hand-arm.hand.toml",
    ]);
    // Mostly in-range edits: one wild edit nearly always breaks a hand.
    campaign_with(
        "hand",
        bases,
        150,
        mutate::gentle_plan().boxed(),
        kinds::hand,
    );
}

#[test]
fn issue_15_fuzz_hardware_files() {
    // Mostly in-range edits (every key of the file is checked against the
    // robot: wild ones were all refused), so that the plant runs.
    campaign_with(
        "hardware",
        toml(&["hardware/right-hand.toml"]),
        150,
        mutate::gentle_plan().boxed(),
        |_, t| kinds::hardware(t),
    );
}

#[test]
fn issue_15_fuzz_touch_settings() {
    let bases = toml(&["crates/saen-cli/tests/data/touch-settings.toml"]);
    campaign("touch", bases, 150, |_, t| kinds::touch(t));
}

/// The campaign means something only if its bases, written back unmutated,
/// are accepted and run.
#[test]
fn issue_15_fuzz_bases_are_accepted_as_written() {
    let none = mutate::Plan {
        ops: Vec::new(),
        text: mutate::TextOp::Keep,
    };
    let ran = |what: &str, base: Base, check: &dyn Fn(&str) -> Result<Outcome, String>| {
        let text = base.input(&none);
        assert_eq!(check(&text), Ok(Outcome::Ran), "{what}:\n{text}");
    };
    for f in [
        "tasks/scissors.toml",
        "tasks/chopsticks.toml",
        "tasks/hardware/right-hand-first-move.toml",
    ] {
        ran(f, toml(&[f]).remove(0), &kinds::task);
    }
    for f in [
        "tasks/scissors.scenario.toml",
        "tasks/chopsticks.scenario.toml",
    ] {
        ran(f, toml(&[f]).remove(0), &kinds::scenario);
    }
    let req = "crates/saen-cli/tests/data/solve-pinch.json";
    ran(
        req,
        Base::Json(Tree::from_json(&read(req))),
        &kinds::request,
    );
    for f in ["models/right-hand.urdf", "models/left-hand-arm.urdf"] {
        ran(f, Base::Urdf(read(f)), &kinds::urdf);
    }
    for (i, f) in [
        "models/right-hand.hand.toml",
        "models/left-hand-arm.hand.toml",
    ]
    .iter()
    .enumerate()
    {
        ran(f, toml(&[f]).remove(0), &|t| kinds::hand(i, t));
    }
    ran(
        "hardware",
        toml(&["hardware/right-hand.toml"]).remove(0),
        &kinds::hardware,
    );
    let touch = "crates/saen-cli/tests/data/touch-settings.toml";
    ran(touch, toml(&[touch]).remove(0), &kinds::touch);
}
