//! Issue 16: every example in README.md and docs/*.md runs as written and
//! does what the text says.
//!
//! Every ```toml block must follow a marker line (an HTML comment, not shown
//! when the Markdown is rendered) saying what it is:
//!
//! `<!-- saen-example kind=<task|scenario|touch-settings|hand|hardware> [file=<path>] [ends=<State>] [until=<s>] [into=<path>] [why="…"] -->`
//!
//! * `file=`: the block is that file, byte for byte (repository-relative);
//!   it is checked and run from there, so its relative paths resolve.
//! * `kind=task`: `saen check` passes, then `saen run --until <until, 10>`
//!   must reach the terminal State `ends`. A task that cannot run says so
//!   with `why="…"`, and that sentence must appear in the document's text.
//! * `kind=hand into=<hand.toml>`: the block is a fragment; it replaces the
//!   same key's array in that hand description, which must then check.
//! * `kind=hardware into=<hardware file>`: the block is a fragment; its text
//!   before the first `[[servo]]` replaces that file's, each of its servos
//!   replaces the file's servo of the same `dof`, and the result must load.
//! * `kind=output of=<task file>` on a ```text block: the transitions the
//!   run prints (States and events exactly, times within 0.05 s).
//! * `kind=shell` on a ```sh block: every line runs and exits 0, in a
//!   temporary folder that links to the repository's folders (so outputs
//!   land there). The first line must be the `saen()` function the README
//!   defines; `> file` and `| head` are honoured.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use crate::common::saen;

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

/// One fenced block with the marker before it.
struct Block {
    doc: PathBuf,
    line: usize,
    lang: String,
    text: String,
    marker: Option<HashMap<String, String>>,
}

fn attributes(marker: &str) -> HashMap<String, String> {
    let mut out = HashMap::new();
    let mut rest = marker.trim();
    while let Some(eq) = rest.find('=') {
        let key = rest[..eq].trim().to_string();
        let after = &rest[eq + 1..];
        let (value, next) = if let Some(q) = after.strip_prefix('"') {
            let end = q.find('"').expect("closing quote in marker");
            (q[..end].to_string(), &q[end + 1..])
        } else {
            let end = after.find(' ').unwrap_or(after.len());
            (after[..end].to_string(), &after[end..])
        };
        out.insert(key, value);
        rest = next.trim_start();
    }
    out
}

fn blocks(doc: &Path) -> Vec<Block> {
    let text = std::fs::read_to_string(doc).unwrap();
    let mut out = Vec::new();
    let mut last_line = "";
    let mut open: Option<Block> = None;
    for (i, line) in text.lines().enumerate() {
        if let Some(b) = open.as_mut() {
            if line.trim_start().starts_with("```") {
                out.push(open.take().unwrap());
            } else {
                b.text.push_str(line);
                b.text.push('\n');
            }
            continue;
        }
        if let Some(lang) = line.trim_start().strip_prefix("```") {
            let marker = last_line
                .trim()
                .strip_prefix("<!-- saen-example ")
                .and_then(|m| m.strip_suffix("-->"))
                .map(attributes);
            open = Some(Block {
                doc: doc.to_path_buf(),
                line: i + 1,
                lang: lang.trim().to_string(),
                text: String::new(),
                marker,
            });
        }
        if !line.trim().is_empty() {
            last_line = line;
        }
    }
    out
}

fn all_blocks() -> Vec<Block> {
    let root = Path::new(ROOT);
    let mut docs = vec![root.join("README.md")];
    let mut more: Vec<PathBuf> = std::fs::read_dir(root.join("docs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    more.sort();
    docs.extend(more);
    docs.iter().flat_map(|d| blocks(d)).collect()
}

fn rel(path: &str) -> PathBuf {
    Path::new(ROOT).join(path)
}

fn temp_file(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// A transition line of `saen run`: (time, everything after it but the value).
fn transition(line: &str) -> Option<(f64, String)> {
    let line = line.trim();
    let (t, rest) = line.split_once(" s ")?;
    let t: f64 = t.trim().parse().ok()?;
    let rest = rest.rsplit_once("  (")?.0;
    Some((t, rest.split_whitespace().collect::<Vec<_>>().join(" ")))
}

fn transitions(out: &str) -> Vec<(f64, String)> {
    out.lines()
        .skip_while(|l| !l.starts_with("transitions:"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(transition)
        .collect()
}

fn check_task(b: &Block, m: &HashMap<String, String>, dir: &Path, where_: &str) {
    let path = match m.get("file") {
        Some(f) => rel(f),
        None => temp_file(dir, &format!("task-{}.toml", b.line), &b.text),
    };
    let p = path.to_str().unwrap();
    let out = saen(&["check", p]);
    assert_eq!(
        out.code, 0,
        "{where_}: saen check: {}{}",
        out.stdout, out.stderr
    );
    match (m.get("ends"), m.get("why")) {
        (Some(state), _) => {
            let until = m.get("until").map_or("10", String::as_str);
            let run = saen(&["run", p, "--until", until, "--quiet"]);
            assert_eq!(run.code, 0, "{where_}: {}{}", run.stdout, run.stderr);
            let want = format!("end: reached terminal state `{state}`");
            assert!(run.stdout.contains(&want), "{where_}: {}", run.stdout);
        }
        (None, Some(why)) => {
            let doc = std::fs::read_to_string(&b.doc).unwrap();
            let shown = doc.replace(&format!("why=\"{why}\""), "");
            assert!(
                shown.contains(why.as_str()),
                "{where_}: the reason it cannot run is not in the text: {why}"
            );
        }
        (None, None) => panic!("{where_}: a task example needs `ends=` or `why=`"),
    }
}

fn check_output(b: &Block, m: &HashMap<String, String>, where_: &str) {
    let task = m.get("of").expect("kind=output needs of=");
    let run = saen(&["run", task, "--until", "10", "--quiet"]);
    assert_eq!(run.code, 0, "{where_}: {}{}", run.stdout, run.stderr);
    let got = transitions(&run.stdout);
    let want = transitions(&b.text);
    assert!(!want.is_empty(), "{where_}: no transitions in the block");
    assert_eq!(
        got.iter().map(|g| &g.1).collect::<Vec<_>>(),
        want.iter().map(|w| &w.1).collect::<Vec<_>>(),
        "{where_}: {}",
        run.stdout
    );
    for (g, w) in got.iter().zip(&want) {
        assert!((g.0 - w.0).abs() <= 0.05, "{where_}: {g:?} vs {w:?}");
    }
}

/// The hand fragment replaces the array of the same key (`key = [` up to
/// the line `]`) in the hand description `into`.
fn check_hand_fragment(b: &Block, m: &HashMap<String, String>, dir: &Path, where_: &str) {
    let into = rel(m.get("into").expect("kind=hand needs into="));
    let base = std::fs::read_to_string(&into).unwrap();
    let key = b.text.split('=').next().unwrap().trim();
    let start = base
        .find(&format!("\n{key} = ["))
        .expect("key in the hand file")
        + 1;
    let end = start + base[start..].find("\n]\n").expect("end of the array") + 3;
    let urdf = into.with_extension("").with_extension("urdf");
    let spliced = format!("{}{}{}", &base[..start], b.text, &base[end..]).replace(
        &format!("urdf = \"{}\"", urdf.file_name().unwrap().to_str().unwrap()),
        &format!("urdf = \"{}\"", urdf.display()),
    );
    let p = temp_file(dir, &format!("fragment-{}.hand.toml", b.line), &spliced);
    let out = saen(&["check", p.to_str().unwrap()]);
    assert_eq!(out.code, 0, "{where_}: {}{}", out.stdout, out.stderr);
}

/// The `dof = "…"` of one `[[servo]]` entry.
fn servo_dof(entry: &str) -> Option<&str> {
    let line = entry.lines().find(|l| l.trim_start().starts_with("dof"))?;
    line.split('"').nth(1)
}

/// The hardware fragment's head replaces the file's (up to its first
/// `[[servo]]` line), and each fragment servo the file's servo of the same DOF.
fn check_hardware_fragment(b: &Block, m: &HashMap<String, String>, dir: &Path, where_: &str) {
    let into = rel(m.get("into").expect("kind=hardware needs into="));
    let base = std::fs::read_to_string(&into).unwrap();
    let (_, base_servos) = base.split_once("\n[[servo]]").expect("servos in the file");
    let (head, servos) = b.text.split_once("\n[[servo]]").unwrap_or((&b.text, ""));
    let mut entries: Vec<String> = base_servos
        .split("\n[[servo]]")
        .map(str::to_string)
        .collect();
    for servo in servos.split("\n[[servo]]").filter(|s| !s.trim().is_empty()) {
        let dof = servo_dof(servo).expect("a servo with dof");
        let at = entries
            .iter()
            .position(|e| servo_dof(e) == Some(dof))
            .unwrap_or_else(|| panic!("{where_}: no servo for `{dof}` in {}", into.display()));
        entries[at] = format!("{}\n", servo.trim_end());
    }
    let spliced = format!("{head}\n[[servo]]{}", entries.join("\n[[servo]]"));
    let p = temp_file(dir, &format!("fragment-{}.toml", b.line), &spliced);
    if let Err(e) = saen_dynamixel::HardwareConfig::load(&p) {
        panic!("{where_}: {e}");
    }
}

fn check_file_kind(b: &Block, m: &HashMap<String, String>, dir: &Path, where_: &str) {
    let name = match m["kind"].as_str() {
        "scenario" => format!("block-{}.scenario.toml", b.line),
        _ => format!("block-{}.toml", b.line),
    };
    let path = match m.get("file") {
        Some(f) => rel(f),
        None => temp_file(dir, &name, &b.text),
    };
    let out = saen(&["check", path.to_str().unwrap()]);
    assert_eq!(out.code, 0, "{where_}: {}{}", out.stdout, out.stderr);
    assert!(
        out.stdout.contains("ok —"),
        "{where_}: {}{}",
        out.stdout,
        out.stderr
    );
}

#[test]
fn issue_16_every_toml_example_in_the_docs_checks_and_runs_as_the_text_says() {
    let dir = tempfile::tempdir().unwrap();
    let mut seen = HashMap::<String, usize>::new();
    for b in all_blocks() {
        let where_ = format!("{}:{}", b.doc.display(), b.line);
        let Some(m) = &b.marker else {
            assert_ne!(
                b.lang, "toml",
                "{where_}: a TOML example without a saen-example marker"
            );
            continue;
        };
        if let Some(f) = m.get("file") {
            let file = std::fs::read_to_string(rel(f)).unwrap();
            assert_eq!(file, b.text, "{where_}: the block is not {f} as it is");
        }
        let kind = m.get("kind").expect("kind=").clone();
        match kind.as_str() {
            "task" => check_task(&b, m, dir.path(), &where_),
            "output" => check_output(&b, m, &where_),
            "hand" => check_hand_fragment(&b, m, dir.path(), &where_),
            "hardware" => check_hardware_fragment(&b, m, dir.path(), &where_),
            "scenario" | "touch-settings" => check_file_kind(&b, m, dir.path(), &where_),
            "shell" => continue, // the tour test below
            other => panic!("{where_}: unknown kind `{other}`"),
        }
        *seen.entry(kind).or_default() += 1;
    }
    // The examples this test was written for are still found.
    for kind in [
        "task",
        "output",
        "hand",
        "scenario",
        "touch-settings",
        "hardware",
    ] {
        assert!(
            seen.contains_key(kind),
            "no `{kind}` example found: {seen:?}"
        );
    }
}

/// Runs one tour line; returns an error message when it fails.
fn tour_line(line: &str, dir: &Path) -> Result<(), String> {
    let code = line.split(" #").next().unwrap().trim();
    let (code, head) = match code.split_once(" | ") {
        Some((c, h)) if h.trim() == "head" => (c, true),
        Some(_) => return Err(format!("unsupported pipe: {line}")),
        None => (code, false),
    };
    let (code, redirect) = match code.split_once(" > ") {
        Some((c, f)) => (c, Some(f.trim())),
        None => (code, None),
    };
    let mut words = code.split_whitespace();
    if words.next() != Some("saen") {
        return Err(format!("not a saen command: {line}"));
    }
    let out = Command::new(env!("CARGO_BIN_EXE_saen"))
        .args(words)
        .current_dir(dir)
        .output()
        .map_err(|e| e.to_string())?;
    if !out.status.success() {
        return Err(format!(
            "`{code}` exited {:?}: {}",
            out.status.code(),
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    if head && out.stdout.is_empty() {
        return Err(format!("`{code}` printed nothing"));
    }
    if let Some(f) = redirect {
        std::fs::write(dir.join(f), &out.stdout).map_err(|e| e.to_string())?;
    }
    Ok(())
}

#[cfg(unix)]
#[test]
fn issue_16_the_readme_tour_runs_and_every_command_exits_0() {
    let dir = tempfile::tempdir().unwrap();
    for sub in ["tasks", "models", "examples", "crates"] {
        std::os::unix::fs::symlink(rel(sub), dir.path().join(sub)).unwrap();
    }
    let tours: Vec<Block> = all_blocks()
        .into_iter()
        .filter(|b| b.marker.as_ref().is_some_and(|m| m["kind"] == "shell"))
        .collect();
    assert_eq!(tours.len(), 1, "one tour in README.md");
    let mut lines = tours[0].text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "saen() { cargo run -q --release -p saen-cli -- \"$@\"; }"
    );
    let mut ran = 0;
    for line in lines.filter(|l| !l.trim().is_empty()) {
        if let Err(e) = tour_line(line, dir.path()) {
            panic!("README tour: {e}");
        }
        ran += 1;
    }
    assert!(ran >= 10, "{ran} tour lines");
    assert!(dir.path().join("scissors.svg").is_file());
    assert!(dir.path().join("run.mcap").is_file());
}
