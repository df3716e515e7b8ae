//! Replay: a record file streamed to a client in the file's order.

use std::sync::atomic::AtomicBool;
use std::time::Duration;

use mcap::read::{ChunkFlattener, Options};
use mcap::records::Record as McapRecord;
use saen_live::{Live, LiveConfig, ReplayOptions, SKIN_IMAGE};
use saen_record::{RecordConfig, RunInfo, RunRecorder, schema};

use crate::client::Client;
use crate::live::{produce, robot};

const WITHIN: Duration = Duration::from_secs(20);

/// `(topic, log time)` of every message in the file, in file order.
fn file_order(bytes: &[u8]) -> Vec<(String, u64)> {
    let mut topics = std::collections::BTreeMap::new();
    let mut out = Vec::new();
    for r in ChunkFlattener::new_with_options(bytes, Options::IgnoreEndMagic.into()).unwrap() {
        match r.unwrap() {
            McapRecord::Channel(c) => {
                topics.insert(c.id, c.topic.clone());
            }
            McapRecord::Message { header, .. } => {
                out.push((topics[&header.channel_id].clone(), header.log_time));
            }
            McapRecord::DataEnd(_) => break,
            _ => {}
        }
    }
    out
}

#[test]
fn replay_sends_the_record_in_order() {
    let robot = robot();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("run.mcap");
    let info = RunInfo::new("replay", &robot);
    let mut rec = RunRecorder::create(&path, &info, RecordConfig::default()).unwrap();
    produce(&mut rec, &robot, 200, Duration::ZERO);
    rec.finish().unwrap();
    let bytes = saen_live::read_bytes(&path).unwrap();
    let expected = file_order(&bytes);
    assert!(expected.iter().any(|(t, _)| t == schema::SKIN));

    // Queues large enough that nothing is dropped: the order is then exact.
    let config = LiveConfig {
        queue_messages: 1 << 14,
        client_backlog: 1 << 14,
        ..LiveConfig::default()
    };
    let live = Live::start("127.0.0.1:0".parse().unwrap(), Some(&robot), &config).unwrap();
    let mut client = Client::connect(live.addr(), WITHIN);
    let record_topics: Vec<&str> = schema::channels().iter().map(|c| c.topic).collect();
    client.wait_for_channels(&record_topics, WITHIN);
    client.subscribe(&[]);
    assert!(live.wait_for_subscriber(WITHIN, &AtomicBool::new(false)));
    std::thread::sleep(Duration::from_millis(200));
    let stop = AtomicBool::new(false);
    let options = ReplayOptions { speed: 4.0 };
    let summary = saen_live::replay(&path, &bytes, &live, options, &stop).unwrap();
    assert_eq!(summary.messages as usize, expected.len());
    assert!(summary.cut.is_none() && !summary.interrupted);
    let got = client.collect(WITHIN, |got| {
        got.iter()
            .filter(|r| r.topic != SKIN_IMAGE && !r.topic.starts_with("/saen/skin/"))
            .count()
            >= expected.len()
    });
    let live_summary = live.finish();
    assert_eq!(live_summary.dropped, 0);
    let order: Vec<(String, u64)> = got
        .iter()
        .filter(|r| record_topics.contains(&r.topic.as_str()))
        .map(|r| (r.topic.clone(), r.log_time))
        .collect();
    assert_eq!(order, expected);
    assert!(got.iter().any(|r| r.topic == SKIN_IMAGE));
}

#[test]
fn replay_refuses_a_bad_speed_and_a_file_that_is_not_mcap() {
    let robot = robot();
    let live = Live::start(
        "127.0.0.1:0".parse().unwrap(),
        Some(&robot),
        &LiveConfig::default(),
    )
    .unwrap();
    let stop = AtomicBool::new(false);
    let p = std::path::Path::new("x.mcap");
    for speed in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = saen_live::replay(p, b"", &live, ReplayOptions { speed }, &stop).unwrap_err();
        assert!(e.to_string().contains("speed"), "{e}");
    }
    let e = saen_live::replay(
        p,
        b"not an mcap file",
        &live,
        ReplayOptions::default(),
        &stop,
    )
    .unwrap_err();
    assert!(e.to_string().contains("x.mcap"), "{e}");
    live.finish();
}
