//! A written record, read back with the `mcap` crate alone: channels, schemas, encodings,
//! fields and values.

use std::collections::BTreeMap;

use saen_record::{RecordConfig, schema};
use serde_json::Value;

use crate::synthetic::{PERIOD, Synthetic, WATCHED};

struct Raw {
    channels: BTreeMap<String, (String, String, String, Value)>,
    messages: BTreeMap<String, Vec<(u64, Value)>>,
    summary: mcap::Summary,
    metadata: BTreeMap<String, BTreeMap<String, String>>,
    attachments: Vec<(String, String, Vec<u8>)>,
}

fn raw(path: &std::path::Path) -> Raw {
    let bytes = std::fs::read(path).unwrap();
    let mut channels = BTreeMap::new();
    let mut messages: BTreeMap<String, Vec<(u64, Value)>> = BTreeMap::new();
    for m in mcap::MessageStream::new(&bytes).unwrap() {
        let m = m.unwrap();
        let schema = m.channel.schema.as_ref().unwrap();
        channels.entry(m.channel.topic.clone()).or_insert_with(|| {
            (
                schema.name.clone(),
                schema.encoding.clone(),
                m.channel.message_encoding.clone(),
                serde_json::from_slice(&schema.data).unwrap(),
            )
        });
        let v: Value = serde_json::from_slice(&m.data).unwrap();
        messages
            .entry(m.channel.topic.clone())
            .or_default()
            .push((m.log_time, v));
    }
    let summary = mcap::Summary::read(&bytes).unwrap().unwrap();
    let mut metadata = BTreeMap::new();
    for index in &summary.metadata_indexes {
        let m = mcap::read::metadata(&bytes, index).unwrap();
        metadata.insert(m.name, m.metadata);
    }
    let mut attachments = Vec::new();
    for index in &summary.attachment_indexes {
        let a = mcap::read::attachment(&bytes, index).unwrap();
        attachments.push((a.name, a.media_type, a.data.into_owned()));
    }
    Raw {
        channels,
        messages,
        summary,
        metadata,
        attachments,
    }
}

fn record(cycles: usize) -> (tempfile::TempDir, Raw) {
    let dir = crate::tmp();
    let path = crate::written(&dir, cycles, RecordConfig::default());
    let raw = raw(&path);
    (dir, raw)
}

#[test]
fn every_channel_has_its_schema_and_encodings() {
    let (_dir, r) = record(300);
    let expected = [
        (schema::TF, "foxglove.FrameTransforms"),
        (schema::SCENE, "foxglove.SceneUpdate"),
        (schema::JOINT_STATES, "foxglove.JointStates"),
        (schema::TRANSITIONS, "saen.Transition"),
        (schema::CONTROL, "saen.Control"),
        (schema::TOUCH, "saen.Touch"),
        (schema::OBJECTS, "saen.Objects"),
        (schema::METRICS, "saen.Metric"),
        (schema::SKIN, "saen.Skin"),
    ];
    assert_eq!(r.channels.len(), expected.len());
    for (topic, name) in expected {
        let (schema_name, schema_enc, msg_enc, schema) = &r.channels[topic];
        assert_eq!(schema_name, name, "{topic}");
        assert_eq!(schema_enc, "jsonschema");
        assert_eq!(msg_enc, "json");
        assert_eq!(schema["type"], "object", "{topic}");
        // every required field of the schema is in every message
        let required: Vec<&str> = schema["required"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_str().unwrap())
            .collect();
        for (_, m) in &r.messages[topic] {
            for field in &required {
                assert!(m.get(field).is_some(), "{topic} lacks {field}: {m}");
            }
        }
    }
    let stats = r.summary.stats.as_ref().unwrap();
    assert!(stats.chunk_count >= 2, "{} chunks", stats.chunk_count);
}

#[test]
fn log_time_is_simulated_time() {
    let (_dir, r) = record(300);
    for (ns, m) in &r.messages[schema::CONTROL] {
        let t = m["t"].as_f64().unwrap();
        assert_eq!(*ns, (t * 1e9).round() as u64);
    }
    let times: Vec<u64> = r.messages[schema::JOINT_STATES]
        .iter()
        .map(|(ns, _)| *ns)
        .collect();
    assert_eq!(times.len(), 300);
    assert_eq!(times[10], (10.0 * PERIOD * 1e9_f64).round() as u64);
}

#[test]
fn joint_states_carry_names_positions_velocities() {
    let run = Synthetic::new(300);
    let (_dir, r) = record(300);
    let js = &r.messages[schema::JOINT_STATES];
    let names: Vec<String> = run.robot.model.dof_names().map(str::to_string).collect();
    assert_eq!(names.len(), 22);
    let m = &js[120].1;
    let joints = m["joints"].as_array().unwrap();
    let got_names: Vec<&str> = joints.iter().map(|j| j["name"].as_str().unwrap()).collect();
    assert_eq!(got_names, names);
    let q = run.q(120);
    for (i, j) in joints.iter().enumerate() {
        assert!((j["position"].as_f64().unwrap() - q[i]).abs() < 1e-12);
        assert!(j["velocity"].is_number());
    }
    assert_eq!(m["timestamp"]["sec"], 0);
    assert_eq!(m["timestamp"]["nsec"], 600_000_000);
}

#[test]
fn non_finite_values_are_written_as_null() {
    let (_dir, r) = record(100);
    let control = &r.messages[schema::CONTROL][37].1;
    assert!(control["E"].is_null());
    let touch = &r.messages[schema::TOUCH][37].1;
    assert!(touch["forces"][WATCHED[0]].is_null());
    let js = &r.messages[schema::JOINT_STATES][37].1;
    assert!(js["joints"][3]["position"].is_null());
    assert!(js["joints"][2]["position"].is_number());
}

#[test]
fn control_touch_objects_transitions_metrics_have_their_fields() {
    let (_dir, r) = record(400);
    let c = &r.messages[schema::CONTROL][5].1;
    assert_eq!(c["state"], "setup");
    assert_eq!(c["rank"], 18);
    assert!(c["E"].as_f64().unwrap() > 0.0);
    assert_eq!(c["points"][0]["at"], "index.tip");
    assert_eq!(c["points"][0]["kind"], "position");
    assert_eq!(c["points"][1]["share"], 0.4);

    let touch = &r.messages[schema::TOUCH];
    // cycle 60 is in `wait`, which watches little.tip at 1 N
    let m = &touch[60].1;
    assert_eq!(m["forces"].as_object().unwrap().len(), WATCHED.len());
    let reading = &m["readings"][0];
    assert_eq!(reading["at"], "little.tip");
    assert_eq!(reading["threshold"], 1.0);
    assert!(m["readings"][1]["threshold"].is_null());

    let o = &r.messages[schema::OBJECTS][0].1;
    assert_eq!(o["bodies"][0]["name"], "scissors/blade_upper");
    assert_eq!(o["bodies"][0]["position"].as_array().unwrap().len(), 3);
    assert_eq!(o["bodies"][0]["orientation"].as_array().unwrap().len(), 4);
    assert_eq!(o["joints"][0]["name"], "scissors/pivot");
    assert!(o["joints"][0]["angle"].is_number());

    let tr: Vec<&Value> = r.messages[schema::TRANSITIONS]
        .iter()
        .map(|(_, v)| v)
        .collect();
    assert_eq!(tr[0]["from"], "");
    assert_eq!(tr[0]["to"], "setup");
    assert_eq!(tr[1]["from"], "setup");
    assert_eq!(tr[1]["to"], "wait");
    assert_eq!(tr[1]["event"], "TimeUp(0.25 s)");
    assert!((tr[1]["t"].as_f64().unwrap() - 0.25).abs() < 1e-9);
    assert_eq!(tr[2]["event"], "ReachedToForce(little.tip ≥ 1 N)");

    let metrics = &r.messages[schema::METRICS];
    assert_eq!(metrics.len(), 4);
    assert_eq!(metrics[0].1["name"], "cut_length_m");
    assert!((metrics[0].1["value"].as_f64().unwrap() - 0.099).abs() < 1e-12);
}

#[test]
fn frame_transforms_chain_the_links_from_the_world() {
    let run = Synthetic::new(40);
    let (_dir, r) = record(40);
    let tf = &r.messages[schema::TF];
    // every 4th cycle by default
    assert_eq!(tf.len(), 10);
    let transforms = tf[0].1["transforms"].as_array().unwrap();
    let links = run.robot.model.links().len();
    // world → base, one per non-root link, world → each scissors blade
    assert_eq!(transforms.len(), 1 + (links - 1) + 2);
    assert_eq!(transforms[0]["parent_frame_id"], "world");
    assert_eq!(transforms[0]["child_frame_id"], "base_link");
    assert!((transforms[0]["translation"]["z"].as_f64().unwrap() - 0.1).abs() < 1e-12);
    assert_eq!(transforms[1]["parent_frame_id"], "base_link");
    assert_eq!(transforms[1]["child_frame_id"], "arm_link1");
    let last = &transforms[transforms.len() - 1];
    assert_eq!(last["parent_frame_id"], "world");
    assert_eq!(last["child_frame_id"], "scissors/blade_lower");
    for t in transforms {
        let q = &t["rotation"];
        let n: f64 = ["x", "y", "z", "w"]
            .iter()
            .map(|k| q[k].as_f64().unwrap().powi(2))
            .sum();
        assert!((n - 1.0).abs() < 1e-9);
        assert!(t["timestamp"]["sec"].is_u64());
    }
}

#[test]
fn the_scene_has_every_link_shape_in_the_world_frame() {
    let run = Synthetic::new(40);
    let (_dir, r) = record(40);
    let scene = &r.messages[schema::SCENE];
    assert_eq!(scene.len(), 2); // cycles 0 and 20
    let entities = scene[0].1["entities"].as_array().unwrap();
    let with_shapes = run
        .robot
        .model
        .links()
        .iter()
        .filter(|l| !l.collisions.is_empty())
        .count();
    assert_eq!(entities.len(), with_shapes + 2);
    let palm = entities.iter().find(|e| e["id"] == "palm").unwrap();
    assert_eq!(palm["frame_id"], "world");
    assert_eq!(palm["cubes"].as_array().unwrap().len(), 1);
    // a capsule is a cylinder and two spheres
    let prox = entities
        .iter()
        .find(|e| e["id"] == "index_proximal")
        .unwrap();
    assert_eq!(prox["cylinders"].as_array().unwrap().len(), 1);
    assert_eq!(prox["spheres"].as_array().unwrap().len(), 2);
    let cyl = &prox["cylinders"][0];
    assert_eq!(cyl["size"]["x"], cyl["size"]["y"]);
    assert_eq!(cyl["top_scale"], 1.0);
    for key in [
        "arrows",
        "lines",
        "triangles",
        "texts",
        "models",
        "metadata",
    ] {
        assert_eq!(prox[key], Value::Array(vec![]));
    }
    let blade = entities
        .iter()
        .find(|e| e["id"] == "scissors/blade_upper")
        .unwrap();
    assert_eq!(blade["cubes"].as_array().unwrap().len(), 1);
    assert_eq!(blade["cylinders"].as_array().unwrap().len(), 1);
    // the base cylinder stands on the world floor at base z = 0.1, centre 0.15 above it
    let base = entities.iter().find(|e| e["id"] == "base_link").unwrap();
    let z = base["cylinders"][0]["pose"]["position"]["z"]
        .as_f64()
        .unwrap();
    assert!((z - 0.25).abs() < 1e-9, "{z}");
}

#[test]
fn metadata_and_attachment_describe_the_run_and_robot() {
    let (_dir, r) = record(40);
    let run = &r.metadata["saen.run"];
    assert_eq!(run["task"], "synthetic-scissors");
    assert_eq!(run["robot"], "left-hand-arm");
    let header: saen_record::RunHeader = serde_json::from_str(&run["header"]).unwrap();
    assert_eq!(header.states.len(), 6);
    assert_eq!(header.dof_names.len(), 22);
    assert_eq!(header.watches.len(), 5);
    assert_eq!(header.objects.len(), 2);
    let robot = &r.metadata["saen.robot"];
    assert!(robot["urdf"].contains("<robot name=\"left-hand-arm\">"));
    assert_eq!(r.metadata["saen.end"]["how"], "finish");
    assert_eq!(r.metadata["saen.end"]["cycles"], "40");
    let (name, media, data) = &r.attachments[0];
    assert_eq!(name, "robot.urdf");
    assert_eq!(media, "application/xml");
    assert_eq!(data, robot["urdf"].as_bytes());
}

#[test]
fn a_wrong_dof_count_is_an_error_not_a_panic() {
    let dir = crate::tmp();
    let run = Synthetic::new(1);
    let mut rec = saen_record::RunRecorder::create(
        dir.path().join("x.mcap"),
        &run.info,
        RecordConfig::default(),
    )
    .unwrap();
    let q = vec![0.0; 3];
    let err = rec
        .cycle(&saen_record::Cycle {
            t: 0.0,
            q: &q,
            qd: &q,
            state: "setup",
            e: 0.0,
            rank: 0,
            points: &[],
            forces: &[],
        })
        .unwrap_err();
    assert!(err.to_string().contains("expected 22"), "{err}");
    rec.finish().unwrap();
}

/// What a tap sees: every message, in order, with its topic and log time.
#[derive(Clone, Default)]
struct Seen(std::sync::Arc<std::sync::Mutex<Vec<Tapped>>>);

/// `(topic, log time, bytes)` of one tapped message.
type Tapped = (&'static str, u64, Vec<u8>);

impl saen_record::MessageTap for Seen {
    fn message(&mut self, topic: &'static str, log_time_ns: u64, data: &[u8]) {
        self.0
            .lock()
            .unwrap()
            .push((topic, log_time_ns, data.to_vec()));
    }
}

#[test]
fn a_tap_sees_the_bytes_the_file_holds_and_a_stream_needs_no_file() {
    let robot = saen_model::Robot::load("right-hand").unwrap();
    let info = saen_record::RunInfo::new("tap", &robot);
    let q = robot.model.neutral_dofs();
    let qd = vec![0.0; q.len()];
    let mut pressure = vec![0.0; robot.hand.taxels.len()];
    pressure[3] = 120.0;
    pressure[7] = f64::NAN;
    let write = |rec: &mut saen_record::RunRecorder| {
        for k in 0..30 {
            let c = saen_record::Cycle {
                t: k as f64 * 0.005,
                q: &q,
                qd: &qd,
                state: "s",
                e: 0.0,
                rank: 1,
                points: &[],
                forces: &[],
            };
            rec.cycle(&c).unwrap();
        }
        rec.skin(0.15, 7, 0.14, &pressure).unwrap();
    };
    let dir = crate::tmp();
    let path = dir.path().join("tap.mcap");
    let seen = Seen::default();
    let mut rec = saen_record::RunRecorder::create(&path, &info, RecordConfig::default())
        .unwrap()
        .with_tap(Box::new(seen.clone()));
    write(&mut rec);
    let summary = rec.finish().unwrap();
    let tapped = seen.0.lock().unwrap().clone();
    assert_eq!(tapped.len() as u64, summary.messages);
    let r = raw(&path);
    let mut in_file: Vec<(u64, &str)> = Vec::new();
    for (topic, msgs) in &r.messages {
        in_file.extend(msgs.iter().map(|(t, _)| (*t, topic.as_str())));
    }
    assert_eq!(in_file.len(), tapped.len());
    let skin = tapped.iter().find(|(t, _, _)| *t == schema::SKIN).unwrap();
    let v: serde_json::Value = serde_json::from_slice(&skin.2).unwrap();
    assert_eq!(v["index"], serde_json::json!([3, 7]));
    assert_eq!(v["pressure"], serde_json::json!([120.0, null]));
    assert_eq!(v["taxels"], robot.hand.taxels.len());
    assert_eq!(r.messages[schema::SKIN][0].1, v);

    let streamed = Seen::default();
    let mut rec = saen_record::RunRecorder::stream(
        &info,
        RecordConfig::default(),
        Box::new(streamed.clone()),
    )
    .unwrap();
    write(&mut rec);
    let summary = rec.finish().unwrap();
    assert_eq!(summary.path, std::path::PathBuf::new());
    assert_eq!(summary.chunks, 0);
    let streamed = streamed.0.lock().unwrap().clone();
    let strip = |v: &[Tapped]| -> Vec<(&'static str, u64)> {
        v.iter().map(|(t, ns, _)| (*t, *ns)).collect()
    };
    assert_eq!(strip(&streamed), strip(&tapped));
}
