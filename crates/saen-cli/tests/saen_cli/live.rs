//! `saen run --live` and `saen replay`: a Foxglove WebSocket protocol client receives the
//! stream while the binary runs. Ports are chosen by the server (`--live 127.0.0.1:0`) and
//! read from its stderr; every wait is bounded.

use std::io::{BufRead, BufReader};
use std::net::SocketAddr;
use std::process::{Child, Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use foxglove::Decode;
use foxglove::schemas::RawImage;

#[path = "../../../saen-live/tests/saen_live/client.rs"]
mod client;

use client::{Client, never_reading};

const WITHIN: Duration = Duration::from_secs(30);
const IMAGE: &str = "/saen/skin/image";

/// Starts `saen <args>` and returns it with the address from its `live: ws://…` line.
// The child is returned to the caller, which waits for it in `finish`.
#[allow(clippy::zombie_processes)]
fn spawn_live(args: &[&str]) -> (Child, SocketAddr, mpsc::Receiver<String>) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_saen"))
        .args(args)
        .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run saen");
    let stderr = child.stderr.take().unwrap();
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        for line in BufReader::new(stderr).lines().map_while(Result::ok) {
            let _ = tx.send(line);
        }
    });
    let until = Instant::now() + Duration::from_secs(120);
    loop {
        let left = until.saturating_duration_since(Instant::now());
        let line = rx.recv_timeout(left).expect("a `live:` line on stderr");
        if let Some(rest) = line.strip_prefix("live: ws://") {
            let addr = rest.split_whitespace().next().unwrap().parse().unwrap();
            return (child, addr, rx);
        }
    }
}

/// Waits (bounded) for the child and returns its stdout.
fn finish(mut child: Child) -> String {
    let until = Instant::now() + Duration::from_secs(120);
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            let mut out = String::new();
            std::io::Read::read_to_string(&mut child.stdout.take().unwrap(), &mut out).unwrap();
            assert!(status.success(), "saen failed: {out}");
            return out;
        }
        if Instant::now() > until {
            let _ = child.kill();
            let _ = child.wait();
            panic!("saen did not finish in time");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
}

fn tmp(name: &str) -> crate::common::TempPath {
    crate::common::TempPath::new(name)
}

#[test]
fn run_live_streams_tf_scene_and_skin_image_and_replay_streams_the_record_in_order() {
    let record = tmp("live-run.mcap");
    let record_s = record.to_str().unwrap();
    let (child, addr, _stderr) = spawn_live(&[
        "run",
        "tasks/scissors.toml",
        "--until",
        "3",
        "--realtime",
        "--quiet",
        "--record",
        record_s,
        "--live",
        "127.0.0.1:0",
    ]);
    let mut c = Client::connect(addr, WITHIN);
    c.wait_for_channels(&["/tf", "/scene", "/joint_states", IMAGE], WITHIN);
    let advertised = |topic: &str| {
        let a = c.channels.values().find(|a| a.topic == topic).unwrap();
        (a.encoding.clone(), a.schema_name.clone())
    };
    assert_eq!(
        advertised("/joint_states"),
        ("json".into(), "foxglove.JointStates".into())
    );
    assert_eq!(
        advertised(IMAGE),
        ("protobuf".into(), "foxglove.RawImage".into())
    );
    c.subscribe(&["/tf", "/scene", IMAGE]);
    let has = |got: &[client::Received], t: &str| got.iter().any(|r| r.topic == t);
    let got = c.collect(WITHIN, |g| {
        ["/tf", "/scene", IMAGE].iter().all(|t| has(g, t))
    });
    for t in ["/tf", "/scene", IMAGE] {
        assert!(has(&got, t), "no {t} from `saen run --live`");
    }
    let image = got.iter().find(|r| r.topic == IMAGE).unwrap();
    let image = RawImage::decode(&image.payload[..]).unwrap();
    assert!(image.width > 0 && image.height > 0);
    assert_eq!(image.data.len(), (image.step * image.height) as usize);
    drop(c);
    let out = finish(child);
    assert!(out.contains("live: "), "{out}");
    assert!(out.contains("record: "), "{out}");

    let (child, addr, _stderr) = spawn_live(&[
        "replay",
        record_s,
        "--live",
        "127.0.0.1:0",
        "--speed",
        "3",
        "--wait",
        "60",
    ]);
    let mut c = Client::connect(addr, WITHIN);
    c.wait_for_channels(&["/tf", "/scene", "/saen/transitions", IMAGE], WITHIN);
    c.subscribe(&[]);
    // Until the replay has gone quiet for a second (it ends after about 1 s of wall time).
    let mut last = Instant::now();
    let mut n = 0;
    let got = c.collect(Duration::from_secs(60), |g| {
        if g.len() != n {
            n = g.len();
            last = Instant::now();
        }
        n > 0 && last.elapsed() > Duration::from_secs(1)
    });
    let out = finish(child);
    assert!(out.contains("replay: "), "{out}");
    let times: Vec<u64> = got
        .iter()
        .filter(|r| !r.topic.starts_with("/saen/skin/"))
        .map(|r| r.log_time)
        .collect();
    assert!(times.len() > 100, "{} messages replayed", times.len());
    assert!(
        times.windows(2).all(|w| w[0] <= w[1]),
        "replay out of order"
    );
    for t in ["/tf", "/scene", "/saen/transitions", IMAGE] {
        assert!(has(&got, t), "no {t} from `saen replay`");
    }
}

/// Not a timing assert: prints the wall time per control cycle of the same run with and
/// without a client that subscribes to everything and never reads.
#[test]
fn a_client_that_never_reads_does_not_slow_the_run() {
    let mut per_cycle = Vec::new();
    for with_client in [false, true] {
        let (child, addr, _stderr) = spawn_live(&[
            "run",
            "tasks/scissors.toml",
            "--until",
            "4",
            "--quiet",
            "--live",
            "127.0.0.1:0",
        ]);
        let _client = with_client.then(|| never_reading(addr, WITHIN));
        let out = finish(child);
        let end = out.lines().find(|l| l.starts_with("end: ")).unwrap();
        let wall: f64 = end
            .split(" s simulated in ")
            .nth(1)
            .and_then(|s| s.split(' ').next())
            .and_then(|s| s.parse().ok())
            .unwrap();
        let live = out
            .lines()
            .find(|l| l.starts_with("live: "))
            .unwrap()
            .to_string();
        per_cycle.push((wall / (4.0 / 0.005), live));
    }
    eprintln!(
        "scissors --until 4 --live: {:.1} µs wall per cycle without a client ({}), {:.1} µs with a never-reading client ({})",
        per_cycle[0].0 * 1e6,
        per_cycle[0].1,
        per_cycle[1].0 * 1e6,
        per_cycle[1].1
    );
}
