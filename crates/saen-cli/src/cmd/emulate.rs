//! `saen emulate`: a hardware file's servos on a pseudo-terminal, until Ctrl-C (or the
//! vanish fault).

use std::time::Duration;

use miette::{Result, miette};
use saen_dynamixel::HardwareConfig;
use saen_dynamixel::emulator::{Emulator, Faults, LinkedPty};
use saen_session::StopFlag;

use crate::args::EmulateArgs;

fn id_at(flag: &str, text: &str, need_time: bool) -> Result<(u8, Option<f64>)> {
    let (id, at) = match text.split_once('@') {
        Some((i, a)) => (i, Some(a)),
        None => (text, None),
    };
    let id: u8 = id
        .trim()
        .parse()
        .map_err(|_| miette!("--{flag} {text}: `{id}` is not a servo ID (0–252)"))?;
    let at = match at {
        Some(a) => {
            let s: f64 = a
                .trim()
                .parse()
                .map_err(|_| miette!("--{flag} {text}: `{a}` is not a number of seconds"))?;
            if !(s.is_finite() && s >= 0.0) {
                return Err(miette!("--{flag} {text}: the time must be ≥ 0 s"));
            }
            Some(s)
        }
        None if need_time => return Err(miette!("--{flag} {text}: expected ID@SECONDS")),
        None => None,
    };
    Ok((id, at))
}

fn faults(args: &EmulateArgs) -> Result<Faults> {
    if !(0.0..=1.0).contains(&args.crc_error_rate) {
        return Err(miette!("--crc-error-rate must be in 0..=1"));
    }
    if !(args.late_ms.is_finite() && (0.0..=10_000.0).contains(&args.late_ms)) {
        return Err(miette!("--late-ms must be in 0..=10000"));
    }
    if !(args.faults_from.is_finite() && args.faults_from >= 0.0) {
        return Err(miette!("--faults-from must be ≥ 0 s"));
    }
    if let Some(v) = args.vanish_after
        && !(v.is_finite() && v >= 0.0)
    {
        return Err(miette!("--vanish-after must be ≥ 0 s"));
    }
    let drop = args
        .drop
        .iter()
        .map(|d| id_at("drop", d, false))
        .collect::<Result<Vec<_>>>()?;
    let alert = args
        .alert
        .iter()
        .map(|a| id_at("alert", a, true).map(|(id, t)| (id, t.unwrap_or(0.0))))
        .collect::<Result<Vec<_>>>()?;
    Ok(Faults {
        drop,
        alert,
        crc_error_rate: args.crc_error_rate,
        late: Duration::from_secs_f64(args.late_ms / 1e3),
        from: args.faults_from,
        vanish_after: args.vanish_after,
        seed: args.seed,
    })
}

pub fn run(args: &EmulateArgs) -> Result<()> {
    let faults = faults(args)?;
    let hw = HardwareConfig::load(&args.hardware).map_err(|e| miette!("{e}"))?;
    let mut emulator = Emulator::new(&hw, faults).map_err(|e| miette!("{e}"))?;
    let mut pty = LinkedPty::open(&args.link).map_err(|e| miette!("{e}"))?;
    eprintln!(
        "saen emulate: {} servos of `{}` on {} (Ctrl-C stops)",
        hw.servos.len(),
        hw.robot.name(),
        args.link.display()
    );
    let stop = StopFlag::ctrl_c();
    let stats = emulator
        .serve_on(&mut pty, &|| stop.is_raised())
        .map_err(|e| miette!("{e}"))?;
    drop(pty);
    eprintln!(
        "saen emulate: {} packets, {} sync reads, {} goal writes, {} bad CRCs in, {} corrupted out{}",
        stats.packets,
        stats.sync_reads,
        stats.goal_writes,
        stats.bad_crc,
        stats.corrupted,
        if stats.vanished { "; vanished" } else { "" }
    );
    Ok(())
}
