//! `saen emulate`: a hardware file's servos on a pseudo-terminal, until Ctrl-C (or the
//! vanish fault), and optionally a touch skin sending taxel frames over UDP or a serial
//! pseudo-terminal.

use std::net::{Ipv4Addr, SocketAddr};
use std::time::Duration;

use miette::{Result, miette};
use saen_dynamixel::HardwareConfig;
use saen_dynamixel::config::SkinLink;
use saen_dynamixel::emulator::{Emulator, Faults, LinkedPty, SkinSender};
use saen_session::StopFlag;
use saen_touch::TaxelStatus;

use super::touch::{default_settings, press_frame, read_frame_file};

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

/// The skin's frame from `--skin-press` or `--skin-frame`, if either is given.
fn skin_pressures(args: &EmulateArgs, hw: &HardwareConfig) -> Result<Option<Vec<f32>>> {
    let robot = &hw.robot;
    let frame = if let Some(path) = &args.skin_frame {
        read_frame_file(robot, path)?
    } else if !args.skin_press.is_empty() {
        press_frame(robot, &args.skin_press, &default_settings())?
    } else {
        return Ok(None);
    };
    let values = frame.pressure.iter().zip(&frame.status);
    // A faulty taxel goes out as NaN, as a skin flags one.
    let pressures = values
        .map(|(&p, &s)| {
            if s == TaxelStatus::Ok {
                p as f32
            } else {
                f32::NAN
            }
        })
        .collect();
    Ok(Some(pressures))
}

/// A skin sender, if the arguments ask for one.
fn skin_sender(args: &EmulateArgs, hw: &HardwareConfig) -> Result<Option<SkinSender>> {
    let Some(pressures) = skin_pressures(args, hw)? else {
        return Ok(None);
    };
    if let Some(s) = args.skin_stop_after
        && !(s.is_finite() && s >= 0.0)
    {
        return Err(miette!("--skin-stop-after must be ≥ 0 s"));
    }
    let period = hw.skin.as_ref().map_or(0.02, |s| s.scan_period_s);
    let every = Duration::from_secs_f64(period);
    let ms = period * 1e3;
    if let Some(link) = &args.skin_serial {
        let sender = SkinSender::serial(
            link,
            pressures,
            every,
            args.skin_stop_after,
            args.skin_noise,
        )
        .map_err(|e| miette!("{e}"))?;
        let noise = if args.skin_noise {
            " (with garbage and cut frames)"
        } else {
            ""
        };
        eprintln!(
            "saen emulate: a serial skin sends taxel frames on {} every {ms:.1} ms{noise}",
            link.display()
        );
        return Ok(Some(sender));
    }
    let udp = hw.skin.as_ref().and_then(|s| match &s.link {
        SkinLink::Udp(a) => Some(*a),
        _ => None,
    });
    let to: SocketAddr = match (&args.skin_to, udp) {
        (Some(text), _) => text
            .parse()
            .map_err(|_| miette!("--skin-to {text}: expected IP:PORT"))?,
        (None, Some(udp)) if udp.ip().is_unspecified() => (Ipv4Addr::LOCALHOST, udp.port()).into(),
        (None, Some(udp)) => udp,
        (None, None) => {
            return Err(miette!(
                "the emulated skin needs --skin-to IP:PORT or --skin-serial LINK (the hardware file has no [skin] udp)"
            ));
        }
    };
    let sender =
        SkinSender::new(to, pressures, every, args.skin_stop_after).map_err(|e| miette!("{e}"))?;
    eprintln!("saen emulate: a skin sends taxel frames to {to} every {ms:.1} ms");
    Ok(Some(sender))
}

pub fn run(args: &EmulateArgs) -> Result<()> {
    let faults = faults(args)?;
    let hw = HardwareConfig::load(&args.hardware).map_err(|e| miette!("{e}"))?;
    let mut emulator = Emulator::new(&hw, faults).map_err(|e| miette!("{e}"))?;
    let skin = skin_sender(args, &hw)?;
    let mut pty = LinkedPty::open(&args.link).map_err(|e| miette!("{e}"))?;
    eprintln!(
        "saen emulate: {} servos of `{}` on {} (Ctrl-C stops)",
        hw.servos.len(),
        hw.robot.name(),
        args.link.display()
    );
    let stop = StopFlag::ctrl_c();
    let done = StopFlag::new();
    let skin = skin.map(|sender| {
        let (start, stop, done) = (emulator.run_start(), stop.clone(), done.clone());
        std::thread::spawn(move || sender.run(&start, &|| stop.is_raised() || done.is_raised()))
    });
    let served = emulator.serve_on(&mut pty, &|| stop.is_raised());
    done.raise();
    drop(pty);
    if let Some(sent) = skin.and_then(|h| h.join().ok()) {
        eprintln!(
            "saen emulate: skin sent {} frames ({} sends failed)",
            sent.frames, sent.failed
        );
    }
    let stats = served.map_err(|e| miette!("{e}"))?;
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
