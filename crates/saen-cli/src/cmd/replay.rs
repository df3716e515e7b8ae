//! `saen replay`: a run record streamed to Foxglove at its recorded pace, through the same
//! live server as `saen run --live`.

use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use miette::{Result, miette};
use saen_live::{Live, LiveConfig, ReplayOptions};
use saen_record::Record;

use crate::args::ReplayArgs;

pub fn run(args: &ReplayArgs) -> Result<ExitCode> {
    if !(args.speed.is_finite() && args.speed > 0.0) {
        return Err(miette!(
            "--speed must be a positive factor (1: recorded pace)"
        ));
    }
    if !(args.wait.is_finite() && args.wait >= 0.0) {
        return Err(miette!("--wait must be a number of seconds ≥ 0"));
    }
    let path = &args.record;
    let bytes = saen_live::read_bytes(path).map_err(|e| miette!("{e}"))?;
    let record = Record::from_bytes(path, &bytes).map_err(|e| miette!("{e}"))?;
    // Without the robot the record still streams; only the skin picture and tiles are missing.
    let robot = match record.robot() {
        Ok(r) => Some(r),
        Err(e) => {
            eprintln!("replay: no skin picture ({e})");
            None
        }
    };
    let live = Live::start(args.live, robot.as_ref(), &LiveConfig::default())
        .map_err(|e| miette!("--live: {e}"))?;
    let stop = Arc::new(AtomicBool::new(false));
    {
        let stop = Arc::clone(&stop);
        let _ = ctrlc::set_handler(move || stop.store(true, Ordering::SeqCst));
    }
    eprintln!(
        "live: ws://{} (Foxglove: open connection, Foxglove WebSocket)",
        live.addr()
    );
    if args.wait > 0.0 {
        eprintln!("replay: waiting up to {:.0} s for a client", args.wait);
        if live.wait_for_subscriber(Duration::from_secs_f64(args.wait), &stop) {
            // A client subscribes channel by channel: let it finish before the first message.
            std::thread::sleep(Duration::from_millis(300));
        } else if !stop.load(Ordering::SeqCst) {
            eprintln!("replay: no client came; streaming anyway");
        }
    }
    let options = ReplayOptions { speed: args.speed };
    let summary =
        saen_live::replay(path, &bytes, &live, options, &stop).map_err(|e| miette!("{e}"))?;
    let live = live.finish();
    outln!(
        "replay: {} messages over {:.2} s simulated ({} skipped){}{}",
        summary.messages,
        summary.sim_s,
        summary.skipped,
        if summary.interrupted {
            "; interrupted"
        } else {
            ""
        },
        summary
            .cut
            .as_deref()
            .map(|c| format!("; record cut: {c}"))
            .unwrap_or_default()
    );
    outln!(
        "live: {} messages queued, {} dropped (oldest first, publisher behind), {} published, {} skin images, {} subscriptions",
        live.queued,
        live.dropped,
        live.published,
        live.skin_images,
        live.subscriptions
    );
    Ok(ExitCode::SUCCESS)
}
