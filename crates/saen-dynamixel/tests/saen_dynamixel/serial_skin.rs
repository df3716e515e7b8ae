//! A serial skin end to end over a pseudo-terminal: the emulator's sender writes taxel
//! frames (with garbage and cut frames), [`SerialSkin`] reads them back; once the sender
//! goes quiet the frames turn stale and read as no data.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, OnceLock};
use std::time::{Duration, Instant};

use saen_dynamixel::SerialSkin;
use saen_dynamixel::emulator::SkinSender;
use saen_touch::TouchSource;

/// Polls the skin every 2 ms until `until` s after `t0`; returns what the last poll saw and
/// whether any poll saw a frame with `want` pressures.
fn poll(skin: &mut SerialSkin, t0: Instant, until: f64, want: &[f64]) -> (bool, bool) {
    let mut seen = false;
    let mut last = false;
    while t0.elapsed().as_secs_f64() < until {
        let now = t0.elapsed().as_secs_f64();
        last = match skin.latest(now) {
            Some(scan) => {
                seen |= scan.frame.pressure == want;
                true
            }
            None => false,
        };
        std::thread::sleep(Duration::from_millis(2));
    }
    (seen, last)
}

#[test]
fn issue_11_a_serial_skin_resyncs_after_garbage_and_cut_frames_and_goes_stale() {
    let dir = tempfile::tempdir().unwrap();
    let link = dir.path().join("skin");
    let pressures = vec![0.0, 1500.0, 30.0];
    let period = Duration::from_millis(10);
    let sender = SkinSender::serial(&link, pressures.clone(), period, Some(0.4), true).unwrap();
    let run_start = Arc::new(OnceLock::new());
    let stop = Arc::new(AtomicBool::new(false));
    let (start, flag) = (Arc::clone(&run_start), Arc::clone(&stop));
    let thread = std::thread::spawn(move || sender.run(&start, &|| flag.load(Ordering::SeqCst)));
    let mut skin = SerialSkin::open(&link, 1_000_000, 3, period.as_secs_f64()).unwrap();
    let t0 = Instant::now();
    run_start.set(t0).unwrap();
    let want: Vec<f64> = pressures.iter().map(|p| f64::from(*p)).collect();
    let (seen, fresh) = poll(&mut skin, t0, 0.35, &want);
    assert!(seen && fresh, "frames arrive: {:?}", skin.stats());
    let s = skin.stats();
    assert!(s.frames >= 10, "{s:?}");
    assert!(s.malformed >= 1, "cut frames are found: {s:?}");
    assert!(s.skipped_bytes > 0, "garbage is skipped: {s:?}");
    assert_eq!((s.wrong_size, s.out_of_order, s.socket_errors), (0, 0, 0));
    // Quiet from 0.4 s: stale after two scan periods.
    let (_, fresh) = poll(&mut skin, t0, 0.6, &want);
    assert!(!fresh, "no data once the frames stop: {:?}", skin.stats());
    stop.store(true, Ordering::SeqCst);
    let sent = thread.join().unwrap();
    assert!(sent.frames >= 10, "{sent:?}");
}

#[test]
fn issue_11_a_serial_skin_at_an_unknown_speed_or_path_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let e = SerialSkin::open(&dir.path().join("none"), 1_000_000, 3, 0.02).unwrap_err();
    assert!(e.to_string().contains("cannot open it"), "{e}");
    let e = SerialSkin::open(&dir.path().join("none"), 12_345, 3, 0.02).unwrap_err();
    assert!(e.to_string().contains("12345 bit/s"), "{e}");
    assert!(SerialSkin::open(&dir.path().join("none"), 1_000_000, 0, 0.02).is_err());
}
