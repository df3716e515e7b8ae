//! Our MCAP writer against the Foxglove SDK's, on the messages of a real record.
//!
//! ```sh
//! cargo run --release -p saen-cli -- run tasks/scissors.toml --record run.mcap --quiet
//! cargo run --release -p saen-live --example mcap_writers -- run.mcap out-dir
//! ```
//!
//! Reads every message of `run.mcap` into memory, then writes them three ways into `out-dir`
//! (median wall time of 5 writes each, and the file size):
//!
//! - `record.mcap`: the `mcap` crate as saen-record's sink uses it (zstd, 256 KiB chunks, no
//!   seeking), the recorded JSON bytes as they are;
//! - `sdk-json.mcap`: the SDK's `McapWriter` (its default options: zstd), same JSON bytes on
//!   raw channels with the same schemas;
//! - `sdk-protobuf.mcap`: the SDK's `McapWriter` with `/tf`, `/scene` and `/joint_states` as the
//!   SDK's protobuf `FrameTransforms`, `SceneUpdate` and `JointStates` (converted from the JSON
//!   before timing; the time includes protobuf encoding), the other channels JSON.
//!
//! Also times encoding those three channels' messages as protobuf (prost) and as JSON (the
//! recorder's own serializers do that in `saen run`; here serde_json over the decoded values).

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::collections::BTreeMap;
use std::path::Path;
use std::time::Instant;

use foxglove::schemas::{
    Color, CubePrimitive, CylinderPrimitive, FrameTransform, FrameTransforms, JointState,
    JointStates, Pose, Quaternion, SceneEntity, SceneUpdate, SpherePrimitive, Timestamp, Vector3,
};
use foxglove::{Context, Encode, McapWriteOptions, PartialMetadata, Schema};
use mcap::read::{ChunkFlattener, Options};
use mcap::records::Record as McapRecord;
use serde_json::Value;

struct Msg {
    topic: String,
    log_time: u64,
    data: Vec<u8>,
}

struct Chan {
    topic: String,
    schema_name: String,
    schema: Vec<u8>,
}

fn read(path: &Path) -> (Vec<Chan>, Vec<Msg>) {
    let bytes = std::fs::read(path).unwrap();
    let mut schemas = BTreeMap::new();
    let mut chans = BTreeMap::new();
    let mut msgs = Vec::new();
    for r in ChunkFlattener::new_with_options(&bytes, Options::IgnoreEndMagic.into()).unwrap() {
        match r.unwrap() {
            McapRecord::Schema { header, data } => {
                schemas.insert(header.id, (header.name, data.to_vec()));
            }
            McapRecord::Channel(c) => {
                let (name, schema) = schemas[&c.schema_id].clone();
                chans.insert(
                    c.id,
                    Chan {
                        topic: c.topic,
                        schema_name: name,
                        schema,
                    },
                );
            }
            McapRecord::Message { header, data } => msgs.push(Msg {
                topic: chans[&header.channel_id].topic.clone(),
                log_time: header.log_time,
                data: data.to_vec(),
            }),
            McapRecord::DataEnd(_) => break,
            _ => {}
        }
    }
    (chans.into_values().collect(), msgs)
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or(f64::NAN)
}
fn v3(v: &Value) -> Option<Vector3> {
    Some(Vector3 {
        x: f(&v["x"]),
        y: f(&v["y"]),
        z: f(&v["z"]),
    })
}
fn quat(v: &Value) -> Option<Quaternion> {
    Some(Quaternion {
        x: f(&v["x"]),
        y: f(&v["y"]),
        z: f(&v["z"]),
        w: f(&v["w"]),
    })
}
fn time(v: &Value) -> Option<Timestamp> {
    Some(Timestamp::new(
        v["sec"].as_u64().unwrap_or(0) as u32,
        v["nsec"].as_u64().unwrap_or(0) as u32,
    ))
}
fn pose(v: &Value) -> Option<Pose> {
    Some(Pose {
        position: v3(&v["position"]),
        orientation: quat(&v["orientation"]),
    })
}
fn color(v: &Value) -> Option<Color> {
    Some(Color {
        r: f(&v["r"]),
        g: f(&v["g"]),
        b: f(&v["b"]),
        a: f(&v["a"]),
    })
}
fn arr(v: &Value) -> &[Value] {
    v.as_array().map_or(&[], |a| a.as_slice())
}

fn frame_transforms(v: &Value) -> FrameTransforms {
    FrameTransforms {
        transforms: arr(&v["transforms"])
            .iter()
            .map(|t| FrameTransform {
                timestamp: time(&t["timestamp"]),
                parent_frame_id: t["parent_frame_id"].as_str().unwrap_or("").to_string(),
                child_frame_id: t["child_frame_id"].as_str().unwrap_or("").to_string(),
                translation: v3(&t["translation"]),
                rotation: quat(&t["rotation"]),
            })
            .collect(),
    }
}

fn scene_update(v: &Value) -> SceneUpdate {
    SceneUpdate {
        deletions: Vec::new(),
        entities: arr(&v["entities"])
            .iter()
            .map(|e| SceneEntity {
                timestamp: time(&e["timestamp"]),
                frame_id: e["frame_id"].as_str().unwrap_or("").to_string(),
                id: e["id"].as_str().unwrap_or("").to_string(),
                cubes: arr(&e["cubes"])
                    .iter()
                    .map(|c| CubePrimitive {
                        pose: pose(&c["pose"]),
                        size: v3(&c["size"]),
                        color: color(&c["color"]),
                    })
                    .collect(),
                spheres: arr(&e["spheres"])
                    .iter()
                    .map(|c| SpherePrimitive {
                        pose: pose(&c["pose"]),
                        size: v3(&c["size"]),
                        color: color(&c["color"]),
                    })
                    .collect(),
                cylinders: arr(&e["cylinders"])
                    .iter()
                    .map(|c| CylinderPrimitive {
                        pose: pose(&c["pose"]),
                        size: v3(&c["size"]),
                        bottom_scale: f(&c["bottom_scale"]),
                        top_scale: f(&c["top_scale"]),
                        color: color(&c["color"]),
                    })
                    .collect(),
                ..SceneEntity::default()
            })
            .collect(),
    }
}

fn joint_states(v: &Value) -> JointStates {
    JointStates {
        timestamp: time(&v["timestamp"]),
        joints: arr(&v["joints"])
            .iter()
            .map(|j| JointState {
                name: j["name"].as_str().unwrap_or("").to_string(),
                position: j["position"].as_f64(),
                velocity: j["velocity"].as_f64(),
                ..JointState::default()
            })
            .collect(),
    }
}

enum Typed {
    Tf(FrameTransforms),
    Scene(SceneUpdate),
    Joints(JointStates),
    Json,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn time_it(runs: usize, mut f: impl FnMut()) -> f64 {
    median(
        (0..runs)
            .map(|_| {
                let t = Instant::now();
                f();
                t.elapsed().as_secs_f64()
            })
            .collect(),
    )
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (input, out) = match &args[..] {
        [_, i, o] => (Path::new(i), Path::new(o)),
        _ => {
            eprintln!("usage: mcap_writers <record.mcap> <out-dir>");
            std::process::exit(2);
        }
    };
    std::fs::create_dir_all(out).unwrap();
    let (chans, msgs) = read(input);
    let total: usize = msgs.iter().map(|m| m.data.len()).sum();
    println!(
        "{}: {} messages, {:.1} MB of JSON",
        input.display(),
        msgs.len(),
        total as f64 / 1e6
    );

    let ours = out.join("record.mcap");
    let t_ours = time_it(5, || {
        let file = std::io::BufWriter::new(std::fs::File::create(&ours).unwrap());
        let mut w = mcap::WriteOptions::new()
            .compression(Some(mcap::Compression::Zstd))
            .chunk_size(Some(256 * 1024))
            .disable_seeking(true)
            .create(file)
            .unwrap();
        let mut ids = BTreeMap::new();
        for c in &chans {
            let sid = w
                .add_schema(&c.schema_name, "jsonschema", &c.schema)
                .unwrap();
            ids.insert(
                c.topic.clone(),
                w.add_channel(sid, &c.topic, "json", &BTreeMap::new())
                    .unwrap(),
            );
        }
        for (seq, m) in msgs.iter().enumerate() {
            let header = mcap::records::MessageHeader {
                channel_id: ids[&m.topic],
                sequence: seq as u32,
                log_time: m.log_time,
                publish_time: m.log_time,
            };
            w.write_to_known_channel(&header, &m.data).unwrap();
        }
        w.finish().unwrap();
    });

    let sdk_json = out.join("sdk-json.mcap");
    let t_sdk_json = time_it(5, || {
        // The SDK creates a new file and refuses to overwrite one.
        let _ = std::fs::remove_file(&sdk_json);
        let ctx = Context::new();
        let raw: BTreeMap<_, _> = chans
            .iter()
            .map(|c| {
                let ch = ctx
                    .channel_builder(c.topic.clone())
                    .message_encoding("json")
                    .schema(Schema::new(
                        c.schema_name.clone(),
                        "jsonschema",
                        c.schema.clone(),
                    ))
                    .build_raw()
                    .unwrap();
                (c.topic.clone(), ch)
            })
            .collect();
        let w = ctx
            .mcap_writer_with_options(McapWriteOptions::new())
            .create_new_buffered_file(&sdk_json)
            .unwrap();
        for m in &msgs {
            raw[&m.topic].log_with_meta(&m.data, PartialMetadata::with_log_time(m.log_time));
        }
        w.close().unwrap();
    });

    let typed: Vec<Typed> = msgs
        .iter()
        .map(|m| {
            let v = || serde_json::from_slice::<Value>(&m.data).unwrap();
            match m.topic.as_str() {
                "/tf" => Typed::Tf(frame_transforms(&v())),
                "/scene" => Typed::Scene(scene_update(&v())),
                "/joint_states" => Typed::Joints(joint_states(&v())),
                _ => Typed::Json,
            }
        })
        .collect();
    let sdk_proto = out.join("sdk-protobuf.mcap");
    let t_sdk_proto = time_it(5, || {
        let _ = std::fs::remove_file(&sdk_proto);
        let ctx = Context::new();
        let tf = ctx.channel_builder("/tf").build::<FrameTransforms>();
        let scene = ctx.channel_builder("/scene").build::<SceneUpdate>();
        let joints = ctx.channel_builder("/joint_states").build::<JointStates>();
        let raw: BTreeMap<_, _> = chans
            .iter()
            .filter(|c| !["/tf", "/scene", "/joint_states"].contains(&c.topic.as_str()))
            .map(|c| {
                let ch = ctx
                    .channel_builder(c.topic.clone())
                    .message_encoding("json")
                    .schema(Schema::new(
                        c.schema_name.clone(),
                        "jsonschema",
                        c.schema.clone(),
                    ))
                    .build_raw()
                    .unwrap();
                (c.topic.clone(), ch)
            })
            .collect();
        let w = ctx
            .mcap_writer_with_options(McapWriteOptions::new())
            .create_new_buffered_file(&sdk_proto)
            .unwrap();
        for (m, t) in msgs.iter().zip(&typed) {
            let meta = PartialMetadata::with_log_time(m.log_time);
            match t {
                Typed::Tf(x) => tf.log_with_meta(x, meta),
                Typed::Scene(x) => scene.log_with_meta(x, meta),
                Typed::Joints(x) => joints.log_with_meta(x, meta),
                Typed::Json => raw[&m.topic].log_with_meta(&m.data, meta),
            }
        }
        w.close().unwrap();
    });

    // Encoding only, the three converted channels: protobuf vs JSON of the same values.
    let mut buf = Vec::with_capacity(1 << 20);
    let t_proto_enc = time_it(5, || {
        for t in &typed {
            buf.clear();
            match t {
                Typed::Tf(x) => x.encode(&mut buf).unwrap(),
                Typed::Scene(x) => x.encode(&mut buf).unwrap(),
                Typed::Joints(x) => x.encode(&mut buf).unwrap(),
                Typed::Json => {}
            }
        }
    });
    let values: Vec<Value> = msgs
        .iter()
        .zip(&typed)
        .filter(|(_, t)| !matches!(t, Typed::Json))
        .map(|(m, _)| serde_json::from_slice(&m.data).unwrap())
        .collect();
    let t_json_enc = time_it(5, || {
        for v in &values {
            buf.clear();
            serde_json::to_writer(&mut buf, v).unwrap();
        }
    });

    let size = |p: &Path| std::fs::metadata(p).unwrap().len() as f64 / 1e6;
    println!("writer                         file MB   write s (median of 5)");
    for (name, p, t) in [
        ("mcap crate as saen-record, JSON", &ours, t_ours),
        ("SDK McapWriter, JSON", &sdk_json, t_sdk_json),
        (
            "SDK McapWriter, protobuf tf/scene/joints",
            &sdk_proto,
            t_sdk_proto,
        ),
    ] {
        println!("{name:<42} {:>6.2}   {t:.3}", size(p));
    }
    println!(
        "encoding /tf, /scene, /joint_states ({} messages): protobuf {:.3} s, JSON {:.3} s (median of 5)",
        values.len(),
        t_proto_enc,
        t_json_enc
    );
}
