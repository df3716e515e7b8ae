//! The live server fed by a `RunRecorder` tap: what a client receives, late joiners, and a
//! client that never reads.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use foxglove::Decode;
use foxglove::schemas::{RawImage, SceneUpdate};
use saen_live::skin::SkinPicture;
use saen_live::{Live, LiveConfig, SKIN_IMAGE, SKIN_SCENE};
use saen_model::Robot;
use saen_record::{Cycle, RecordConfig, RunInfo, RunRecorder};

use crate::client::{Client, never_reading};

const WITHIN: Duration = Duration::from_secs(20);

pub fn robot() -> Robot {
    Robot::load("right-hand").unwrap()
}

fn start(robot: &Robot, config: &LiveConfig) -> Live {
    Live::start("127.0.0.1:0".parse().unwrap(), Some(robot), config).unwrap()
}

/// Writes `cycles` synthetic cycles (5 ms apart) into `rec`: the hand at rest, a touch scan
/// every 4th cycle pressing taxel `k % taxels`. Returns the time per cycle (s) of each.
pub fn produce(rec: &mut RunRecorder, robot: &Robot, cycles: u64, pace: Duration) -> Vec<f64> {
    let q = robot.model.neutral_dofs();
    let qd = vec![0.0; q.len()];
    let mut pressure = vec![0.0; robot.hand.taxels.len()];
    let mut times = Vec::with_capacity(cycles as usize);
    for k in 0..cycles {
        let t = k as f64 * 0.005;
        let start = Instant::now();
        rec.cycle(&Cycle {
            t,
            q: &q,
            qd: &qd,
            state: "hold",
            e: 0.0,
            rank: q.len(),
            points: &[],
            forces: &[("index.tip", 0.5)],
        })
        .unwrap();
        if k % 4 == 0 {
            pressure.fill(0.0);
            let n = pressure.len();
            pressure[(k as usize / 4) % n] = 2000.0;
            rec.skin(t, k / 4, t, &pressure).unwrap();
        }
        times.push(start.elapsed().as_secs_f64());
        if !pace.is_zero() {
            std::thread::sleep(pace);
        }
    }
    times
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

#[test]
fn client_receives_tf_scene_and_a_skin_image_of_its_advertised_size() {
    let robot = robot();
    let live = start(&robot, &LiveConfig::default());
    let mut client = Client::connect(live.addr(), WITHIN);
    client.wait_for_channels(&["/tf", "/scene", SKIN_IMAGE, SKIN_SCENE], WITHIN);
    let image_channel = client
        .channels
        .values()
        .find(|c| c.topic == SKIN_IMAGE)
        .unwrap()
        .clone();
    assert_eq!(image_channel.schema_name, "foxglove.RawImage");
    assert_eq!(image_channel.encoding, "protobuf");
    let tf = client.channels.values().find(|c| c.topic == "/tf").unwrap();
    assert_eq!(
        (tf.encoding.as_str(), tf.schema_name.as_str()),
        ("json", "foxglove.FrameTransforms")
    );
    client.subscribe(&["/tf", "/scene", SKIN_IMAGE, SKIN_SCENE]);
    let stop = Arc::new(AtomicBool::new(false));
    let producer = {
        let (robot, stop) = (robot.clone(), Arc::clone(&stop));
        let info = RunInfo::new("live-test", &robot);
        let mut rec =
            RunRecorder::stream(&info, RecordConfig::default(), Box::new(live.tap())).unwrap();
        std::thread::spawn(move || {
            // Bounded: at most 4000 cycles, about 8 s.
            for _ in 0..100 {
                if stop.load(Ordering::SeqCst) {
                    break;
                }
                produce(&mut rec, &robot, 40, Duration::from_millis(2));
            }
            rec.finish().unwrap()
        })
    };
    let has = |got: &[crate::client::Received], topic: &str| got.iter().any(|r| r.topic == topic);
    let got = client.collect(WITHIN, |got| {
        ["/tf", "/scene", SKIN_IMAGE, SKIN_SCENE]
            .iter()
            .all(|t| has(got, t))
    });
    stop.store(true, Ordering::SeqCst);
    let recorded = producer.join().unwrap();
    let summary = live.finish();
    for topic in ["/tf", "/scene", SKIN_IMAGE, SKIN_SCENE] {
        assert!(has(&got, topic), "no {topic} received");
    }
    let tf: serde_json::Value =
        serde_json::from_slice(&got.iter().find(|r| r.topic == "/tf").unwrap().payload).unwrap();
    assert!(!tf["transforms"].as_array().unwrap().is_empty());
    let image = got.iter().find(|r| r.topic == SKIN_IMAGE).unwrap();
    let image = RawImage::decode(&image.payload[..]).unwrap();
    let picture = SkinPicture::new(&robot).unwrap();
    assert_eq!(
        (image.width as usize, image.height as usize),
        (picture.width(), picture.height())
    );
    assert_eq!(image.encoding, "rgb8");
    assert_eq!(image.step, 3 * image.width);
    assert_eq!(image.data.len(), (image.step * image.height) as usize);
    // One taxel is pressed: some pixels are the heat map's full-scale colour.
    let hot = saen_touch::picture::heat(1.0);
    assert!(image.data.chunks(3).any(|p| p == hot));
    let tiles = got.iter().find(|r| r.topic == SKIN_SCENE).unwrap();
    let tiles = SceneUpdate::decode(&tiles.payload[..]).unwrap();
    let n: usize = tiles.entities.iter().map(|e| e.cubes.len()).sum();
    assert_eq!(n, robot.hand.taxels.len());
    assert_eq!(summary.queued, recorded.messages);
    assert!(summary.published > 0 && summary.skin_images > 0);
}

#[test]
fn late_joiner_gets_the_latest_scene_at_once() {
    let robot = robot();
    let live = start(&robot, &LiveConfig::default());
    let info = RunInfo::new("late", &robot);
    let mut rec =
        RunRecorder::stream(&info, RecordConfig::default(), Box::new(live.tap())).unwrap();
    // 41 cycles: scenes at cycles 0, 20 and 40 (t = 0.2 s), then nothing more is produced.
    produce(&mut rec, &robot, 41, Duration::ZERO);
    let mut client = Client::connect(live.addr(), WITHIN);
    client.wait_for_channels(&["/scene", SKIN_IMAGE], WITHIN);
    client.subscribe(&["/scene", SKIN_IMAGE]);
    // The publisher may still be working through the queue when the client subscribes; either
    // way the latest scene and image (t = 0.2 s) must come without anything new produced.
    let latest = |got: &[crate::client::Received], topic: &str| {
        got.iter()
            .any(|r| r.topic == topic && r.log_time == 200_000_000)
    };
    let got = client.collect(WITHIN, |got| {
        latest(got, "/scene") && latest(got, SKIN_IMAGE)
    });
    assert!(latest(&got, "/scene"), "the latest scene did not come");
    assert!(
        latest(&got, SKIN_IMAGE),
        "the latest skin image did not come"
    );
    rec.finish().unwrap();
    live.finish();
}

/// Not a timing assert: prints the producer's median time per cycle with and without a client
/// that never reads, and checks that the run goes on and the server keeps publishing.
#[test]
fn a_client_that_never_reads_does_not_stop_the_producer() {
    let robot = robot();
    let info = RunInfo::new("slow", &robot);
    let mut medians = Vec::new();
    for with_client in [false, true] {
        let live = start(&robot, &LiveConfig::default());
        let _client = with_client.then(|| never_reading(live.addr(), WITHIN));
        let mut rec =
            RunRecorder::stream(&info, RecordConfig::default(), Box::new(live.tap())).unwrap();
        let times = produce(&mut rec, &robot, 2000, Duration::ZERO);
        rec.finish().unwrap();
        let summary = live.finish();
        assert!(summary.published > 0);
        if with_client {
            assert!(summary.subscriptions > 0);
        }
        medians.push(median(times));
    }
    eprintln!(
        "producer cycle (record encode + live tap), median: {:.1} µs without a client, {:.1} µs with a never-reading client",
        medians[0] * 1e6,
        medians[1] * 1e6
    );
}
