//! The end-of-session summary text: transition trace, time per State, loops, peak E, extra
//! numbers (a simulator's task metrics), and how and when the session ended.

use std::fmt::Write as _;

use saen_task::runner::{RunEnd, Runner};

use crate::SessionEnd;

/// The summary `saen run` prints; `extra` lines are `name: value` (e.g. a scenario's
/// `cut_length_m`), `notes` is text printed after them (e.g. the simulator's contacts on
/// bare skin); `plant_time` says what plant time was (`simulated`, `on the hand`).
pub fn text(
    runner: &Runner,
    session: &SessionEnd,
    extra: &[(String, f64)],
    notes: &str,
    plant_time: &str,
) -> String {
    let (end, failure) = (&session.end, session.failure.as_deref());
    let (sim_s, wall_s) = (session.plant_time, session.wall_s);
    let task = runner.task();
    let name = |s: saen_task::StateId| task.state(s).name.as_str();
    let mut out = String::new();
    let _ = writeln!(out, "transitions:");
    for t in runner.trace() {
        let from = t.from.map_or("", name);
        let _ = writeln!(
            out,
            "  {:8.3} s  {:>10} → {:<10} {}  ({:.4})",
            t.t,
            from,
            name(t.to),
            t.event,
            t.value
        );
    }
    let st = runner.stats();
    let _ = writeln!(out, "time per state:");
    for id in task.state_ids() {
        let i = id.index();
        if st.entries[i] > 0 {
            let _ = writeln!(
                out,
                "  {:<12} {:8.3} s  ({} entries)",
                name(id),
                st.time_in_state[i],
                st.entries[i]
            );
        }
    }
    let loops = st.loops_completed();
    let _ = writeln!(out, "loops completed: {loops}");
    let _ = writeln!(out, "peak E: {:.3e} at {:.3} s", st.peak_e.0, st.peak_e.1);
    if st.held_cycles + st.saturated_cycles + st.conflicts > 0 {
        let _ = writeln!(
            out,
            "cycles: {} held, {} with saturated joints, {} conflict notices",
            st.held_cycles, st.saturated_cycles, st.conflicts
        );
    }
    for (n, v) in extra {
        // NaN: a body the metric needs is not in the world (not placed
        // yet); the record has `null` there.
        if v.is_nan() {
            let _ = writeln!(out, "{n}: no value (its bodies are not present)");
        } else {
            let _ = writeln!(out, "{n}: {v:.4}");
        }
    }
    out.push_str(notes);
    let how = match (end, failure) {
        (_, Some(e)) => format!("stopped by an error: {e}"),
        (RunEnd::Terminal(s), _) => format!("reached terminal state `{}`", name(*s)),
        (RunEnd::TimeLimit, _) => "time limit".to_string(),
        (RunEnd::Interrupted, _) => "interrupted".to_string(),
    };
    let cpu = session.cpu_s.map_or(String::new(), |c| {
        format!(", {c:.2} s CPU ({:.2}x)", sim_s / c.max(1e-9))
    });
    let _ = writeln!(
        out,
        "end: {how}; {sim_s:.2} s {plant_time} in {wall_s:.2} s wall ({:.2}x real time){cpu}",
        sim_s / wall_s.max(1e-9)
    );
    out
}
