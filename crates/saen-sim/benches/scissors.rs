//! Real-time factor of the scissors scene (22-DOF left hand and arm,
//! scissors, paper): simulated seconds per wall second, one core.
//!
//! `cargo bench -p saen-sim --bench scissors` prints the RTF of 4 s of
//! simulation with moving fingers and the arm held by a PI velocity loop,
//! then lets criterion time one 5 ms control period. Knobs (environment):
//! `SAEN_SIM_DT` (physics step, s), `SAEN_SIM_ITERS` (solver iterations),
//! `SAEN_SIM_PGS` (PGS sweeps per substep),
//! `SAEN_SIM_ONE_MULTIBODY` (the whole robot as one multibody),
//! `SAEN_SIM_RTF_ONLY` (skip criterion).

// Bench code: a failure here is a broken bench, not a user input.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use std::hint::black_box;
use std::time::Instant;

use criterion::{Criterion, criterion_group, criterion_main};
use saen_config::Source;
use saen_model::Robot;
use saen_sim::{Scenario, Sim, SimConfig};

#[path = "../tests/saen_sim/support.rs"]
#[allow(dead_code)]
mod support;

const SCENE: &str = include_str!("../scenarios/scissors.toml");
const DT: f64 = 0.005;

fn scene() -> (Robot, Sim, support::ArmHold) {
    let scenario = Scenario::from_toml(&Source::new("scissors.toml", SCENE)).unwrap();
    let robot = Robot::load(&scenario.robot.name).unwrap();
    let mut config = SimConfig::default();
    // Knobs for measuring the cost of the physics step and solver iterations.
    if let Some(dt) = std::env::var("SAEN_SIM_DT")
        .ok()
        .and_then(|v| v.parse().ok())
    {
        config.physics_dt = dt;
    }
    if let Some(n) = std::env::var("SAEN_SIM_ITERS")
        .ok()
        .and_then(|v| v.parse().ok())
    {
        config.solver_iterations = n;
    }
    if let Some(n) = std::env::var("SAEN_SIM_PGS")
        .ok()
        .and_then(|v| v.parse().ok())
    {
        config.pgs_iterations = n;
    }
    if std::env::var("SAEN_SIM_ONE_MULTIBODY").is_ok() {
        config.multibody_per_chain = false;
    }
    let sim = Sim::new(&robot, &scenario, config).unwrap();
    let arm = support::ArmHold::new(&robot, &sim);
    (robot, sim, arm)
}

/// One control period: finger targets on a slow sine (the fingers press
/// the scissors on the table), the arm held, one `step`.
fn period(sim: &mut Sim, arm: &mut support::ArmHold, k: usize) {
    let t = k as f64 * DT;
    for (i, h) in arm.hand.iter_mut().enumerate().skip(6) {
        *h = 0.5 + 0.4 * (t * 2.0 + i as f64 * 0.3).sin();
    }
    arm.command(sim, DT);
    sim.step(DT).unwrap();
}

/// Time this thread has spent on a CPU (s), from Linux's schedstat; `None`
/// elsewhere. On a shared machine it is what one dedicated core would take.
fn cpu_time() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = text.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

fn rtf() {
    let (_, mut sim, mut arm) = scene();
    let n = (4.0 / DT) as usize;
    let start = Instant::now();
    let cpu0 = cpu_time();
    let mut weld = saen_sim::AttachmentError::default();
    for k in 0..n {
        period(&mut sim, &mut arm, k);
        let e = sim.attachment_error();
        weld.position = weld.position.max(e.position);
        weld.angle = weld.angle.max(e.angle);
    }
    let wall = start.elapsed().as_secs_f64();
    let cpu = cpu_time().zip(cpu0).map(|(b, a)| b - a);
    let contacts: usize = sim.link_contacts().iter().map(|c| c.points.len()).sum();
    println!(
        "scissors scene: {:.1} s simulated in {wall:.2} s wall, real-time factor {:.1}x \
         (on-CPU {}; physics step {} ms, {} solver iterations, {} PGS, {} robot contact points at the end)",
        sim.time(),
        sim.time() / wall,
        cpu.map_or_else(
            || "n/a".into(),
            |c| format!("{:.2} s, {:.1}x", c, sim.time() / c)
        ),
        sim.config().physics_dt * 1e3,
        sim.config().solver_iterations,
        sim.config().pgs_iterations,
        contacts
    );
    println!(
        "worst weld error {:.1e} m, {:.1e} rad; coupling error at the end {:.1e} rad",
        weld.position,
        weld.angle,
        sim.coupling_error()
    );
}

fn bench(c: &mut Criterion) {
    rtf();
    if std::env::var("SAEN_SIM_RTF_ONLY").is_ok() {
        return;
    }
    let (_, mut sim, mut arm) = scene();
    let mut k = 0;
    c.bench_function("scissors scene, one 5 ms control period", |b| {
        b.iter(|| {
            period(&mut sim, &mut arm, k);
            k += 1;
            black_box(sim.joint_positions()[0])
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
