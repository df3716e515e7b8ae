//! JSON Schemas of the Foxglove messages saen writes, after Foxglove's documented definitions
//! (`FrameTransforms`, `SceneUpdate`, `JointStates` and their parts). Times are `{sec, nsec}`; quaternions
//! `{x, y, z, w}`; colours RGBA in 0–1.

use serde_json::{Value, json};

fn num(description: &str) -> Value {
    json!({ "type": "number", "description": description })
}

fn time(description: &str) -> Value {
    json!({
        "type": "object",
        "title": "time",
        "description": description,
        "properties": {
            "sec": { "type": "integer", "minimum": 0 },
            "nsec": { "type": "integer", "minimum": 0, "maximum": 999_999_999 }
        },
        "required": ["sec", "nsec"]
    })
}

fn duration(description: &str) -> Value {
    json!({
        "type": "object",
        "title": "duration",
        "description": description,
        "properties": {
            "sec": { "type": "integer" },
            "nsec": { "type": "integer", "minimum": 0, "maximum": 999_999_999 }
        },
        "required": ["sec", "nsec"]
    })
}

fn vector3(description: &str) -> Value {
    json!({
        "title": "foxglove.Vector3",
        "type": "object",
        "description": description,
        "properties": { "x": num("x"), "y": num("y"), "z": num("z") },
        "required": ["x", "y", "z"]
    })
}

fn quaternion(description: &str) -> Value {
    json!({
        "title": "foxglove.Quaternion",
        "type": "object",
        "description": description,
        "properties": { "x": num("x"), "y": num("y"), "z": num("z"), "w": num("w") },
        "required": ["x", "y", "z", "w"]
    })
}

fn pose(description: &str) -> Value {
    json!({
        "title": "foxglove.Pose",
        "type": "object",
        "description": description,
        "properties": {
            "position": vector3("position in 3-D space"),
            "orientation": quaternion("orientation in 3-D space")
        },
        "required": ["position", "orientation"]
    })
}

fn color() -> Value {
    json!({
        "title": "foxglove.Color",
        "type": "object",
        "description": "RGBA colour, each component 0-1",
        "properties": { "r": num("red"), "g": num("green"), "b": num("blue"), "a": num("alpha") },
        "required": ["r", "g", "b", "a"]
    })
}

fn frame_transform() -> Value {
    json!({
        "title": "foxglove.FrameTransform",
        "type": "object",
        "description": "the pose of a child frame in its parent frame",
        "properties": {
            "timestamp": time("time of the transform"),
            "parent_frame_id": { "type": "string", "description": "parent frame" },
            "child_frame_id": { "type": "string", "description": "child frame" },
            "translation": vector3("child origin in the parent frame (m)"),
            "rotation": quaternion("child orientation in the parent frame")
        },
        "required": ["timestamp", "parent_frame_id", "child_frame_id", "translation", "rotation"]
    })
}

/// `foxglove.FrameTransforms`.
pub(super) fn frame_transforms() -> Value {
    json!({
        "title": "foxglove.FrameTransforms",
        "type": "object",
        "description": "a list of frame transforms",
        "properties": {
            "transforms": { "type": "array", "items": frame_transform() }
        },
        "required": ["transforms"]
    })
}

fn sized_primitive(title: &str, description: &str, size: &str) -> Value {
    json!({
        "title": title,
        "type": "object",
        "description": description,
        "properties": {
            "pose": pose("centre and orientation"),
            "size": vector3(size),
            "color": color()
        },
        "required": ["pose", "size", "color"]
    })
}

fn cylinder() -> Value {
    json!({
        "title": "foxglove.CylinderPrimitive",
        "type": "object",
        "description": "a cylinder or truncated cone, flat faces perpendicular to its z axis",
        "properties": {
            "pose": pose("centre and orientation"),
            "size": vector3("size of the bounding box (m): diameters along x, y; height along z"),
            "bottom_scale": num("bottom face diameter / bounding box, 0-1"),
            "top_scale": num("top face diameter / bounding box, 0-1"),
            "color": color()
        },
        "required": ["pose", "size", "bottom_scale", "top_scale", "color"]
    })
}

/// Primitive kinds saen never fills (always empty arrays): described as plain objects.
fn unused(title: &str) -> Value {
    json!({ "type": "array", "items": { "title": title, "type": "object" } })
}

fn scene_entity() -> Value {
    json!({
        "title": "foxglove.SceneEntity",
        "type": "object",
        "description": "a visual element of the scene made of primitives sharing a frame",
        "properties": {
            "timestamp": time("time of the entity"),
            "frame_id": { "type": "string", "description": "frame of the primitives' poses" },
            "id": { "type": "string", "description": "replaces an earlier entity with this id" },
            "lifetime": duration("removed after this long; 0: until replaced"),
            "frame_locked": { "type": "boolean", "description": "follow frame_id as it moves" },
            "metadata": {
                "type": "array",
                "items": {
                    "title": "foxglove.KeyValuePair",
                    "type": "object",
                    "properties": { "key": { "type": "string" }, "value": { "type": "string" } },
                    "required": ["key", "value"]
                }
            },
            "arrows": unused("foxglove.ArrowPrimitive"),
            "cubes": {
                "type": "array",
                "items": sized_primitive("foxglove.CubePrimitive", "a box", "side lengths (m)")
            },
            "spheres": {
                "type": "array",
                "items": sized_primitive("foxglove.SpherePrimitive", "a sphere or ellipsoid", "diameters (m)")
            },
            "cylinders": { "type": "array", "items": cylinder() },
            "lines": unused("foxglove.LinePrimitive"),
            "triangles": unused("foxglove.TriangleListPrimitive"),
            "texts": unused("foxglove.TextPrimitive"),
            "models": unused("foxglove.ModelPrimitive")
        },
        "required": ["timestamp", "frame_id", "id", "lifetime", "frame_locked", "metadata",
                     "arrows", "cubes", "spheres", "cylinders", "lines", "triangles", "texts", "models"]
    })
}

/// `foxglove.SceneUpdate`.
pub(super) fn scene_update() -> Value {
    json!({
        "title": "foxglove.SceneUpdate",
        "type": "object",
        "description": "entities to add or replace, and entities to delete",
        "properties": {
            "deletions": {
                "type": "array",
                "items": {
                    "title": "foxglove.SceneEntityDeletion",
                    "type": "object",
                    "properties": {
                        "timestamp": time("entities before this time are deleted"),
                        "type": { "type": "integer", "description": "0: matching id, 1: all" },
                        "id": { "type": "string" }
                    },
                    "required": ["timestamp", "type", "id"]
                }
            },
            "entities": { "type": "array", "items": scene_entity() }
        },
        "required": ["deletions", "entities"]
    })
}

/// `foxglove.JointStates` (with saen's extra `t`, simulated seconds, which viewers ignore).
pub(super) fn joint_states() -> Value {
    let nullable = |d: &str| num(&format!("{d} (null if it was not finite)"));
    let joint = json!({
        "title": "foxglove.JointState",
        "type": "object",
        "description": "one DOF (actuated joint)",
        "properties": {
            "name": { "type": "string", "description": "joint name" },
            "position": nullable("rad for revolute joints, m for prismatic"),
            "velocity": nullable("rad/s or m/s")
        },
        "required": ["name", "position", "velocity"]
    });
    json!({
        "title": "foxglove.JointStates",
        "type": "object",
        "description": "the state of the robot's DOFs at a time, DOF order",
        "properties": {
            "timestamp": time("simulated time"),
            "t": num("simulated time (s)"),
            "joints": { "type": "array", "items": joint }
        },
        "required": ["timestamp", "joints"]
    })
}
