//! A runner cycle without a State switch allocates nothing: events checked,
//! references sampled, eq. 12 solved, joint commands computed, plant stepped
//! (the ideal plant with its simulated touch sensor).
//!
//! Its own test binary: the counting allocator is process-wide.
#![allow(clippy::unwrap_used, missing_docs)]

use nalgebra::Vector3;
use saen_model::Robot;
use saen_task::event::PositionTarget;
use saen_task::plant::{IdealPlant, TouchScript};
use saen_task::runner::{Runner, RunnerOptions};
use saen_task::{ForceBelow, PositionGoal, ReachedToPosition, TaskBuilder, TimeUp};
use saen_touch::SensorConfig;
use stats_alloc::{INSTRUMENTED_SYSTEM, Region, StatsAlloc};

#[global_allocator]
static GLOBAL: &StatsAlloc<std::alloc::System> = &INSTRUMENTED_SYSTEM;

#[test]
fn a_steady_runner_cycle_allocates_nothing() {
    let mut b = TaskBuilder::new("alloc", Robot::load("right-hand").unwrap());
    let a = b.state("a");
    let done = b.terminal("done");
    b.position(
        a,
        "index.tip",
        PositionGoal::By(Vector3::new(0.0, 0.0, -0.005)),
        1.0,
    )
    .unwrap();
    b.force(a, "thumb.distal.front", 1.0, 0.5).unwrap();
    b.velocity(a, "middle.tip", Vector3::new(0.0, 0.0, -0.001))
        .unwrap();
    let (tip, pad) = (
        b.location("index.tip").unwrap(),
        b.location("thumb.distal.front").unwrap(),
    );
    b.on(
        a,
        ReachedToPosition::new(
            tip,
            PositionTarget::Absolute(nalgebra::Point3::new(9.0, 9.0, 9.0)),
            1e-3,
        ),
        done,
    );
    b.on(
        a,
        ForceBelow {
            at: pad,
            threshold: -1.0,
        },
        done,
    );
    b.on(a, TimeUp { duration: 100.0 }, done);
    let task = b.build(a).unwrap();
    let model = task.robot.model.clone();
    let q0: Vec<f64> = model.dof_limits().iter().map(|l| l.clamp(0.4)).collect();
    let mut plant =
        IdealPlant::new(model, &task.robot.hand, &q0, &SensorConfig::default()).unwrap();
    plant.script(TouchScript {
        location: "thumb.distal.front".into(),
        from: 0.0,
        until: f64::INFINITY,
        force: 0.8,
    });
    let mut r = Runner::new(task, &mut plant, &RunnerOptions::default()).unwrap();
    for _ in 0..10 {
        r.step(&mut plant).unwrap();
    }
    let region = Region::new(GLOBAL);
    for _ in 0..200 {
        r.step(&mut plant).unwrap();
    }
    let s = region.change();
    assert_eq!(r.trace().len(), 1, "no switch happened");
    assert_eq!((s.allocations, s.reallocations), (0, 0), "{s:?}");
    // In this test, not beside it: the counts are process-wide, and the
    // harness allocates when a test next to this one finishes.
    issue_15_setting_up_many_points_is_linear();
}

/// Bytes allocated by setting up a runner whose one State has `n` points.
fn setup_bytes(n: usize) -> usize {
    let mut b = TaskBuilder::new("many", Robot::load("right-hand").unwrap());
    let a = b.state("a");
    for _ in 0..n {
        b.velocity(a, "middle.tip", Vector3::new(0.0, 0.0, -0.001))
            .unwrap();
    }
    b.on(a, TimeUp { duration: 1.0 }, a);
    let task = b.build(a).unwrap();
    let model = task.robot.model.clone();
    let q0: Vec<f64> = model.dof_limits().iter().map(|l| l.clamp(0.4)).collect();
    let mut plant =
        IdealPlant::new(model, &task.robot.hand, &q0, &SensorConfig::default()).unwrap();
    let region = Region::new(GLOBAL);
    let r = Runner::new(task, &mut plant, &RunnerOptions::default()).unwrap();
    let bytes = region.change().bytes_allocated;
    drop(r);
    bytes
}

/// Issue 15: adding a State's points one by one re-planned the controller
/// each time (O(n²); `saen solve` with 16,000 points took 14 s). Counted in
/// bytes, not timed: ten times the points may cost at most 30 times the
/// bytes (linear is about 10, the old quadratic set-up about 100: 22.7 MB
/// for 300 points, 2.19 GB for 3000).
fn issue_15_setting_up_many_points_is_linear() {
    let (small, large) = (setup_bytes(300), setup_bytes(3000));
    assert!(
        large < 30 * small,
        "300 points: {small} B, 3000 points: {large} B"
    );
}
