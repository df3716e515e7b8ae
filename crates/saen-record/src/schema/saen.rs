//! JSON Schemas of saen's own channels. `t` is simulated time (s). A number that was not
//! finite when written (a NaN sensor value, an infinite E) is written as `null`; the schemas
//! keep `"type": "number"` so that viewers list the fields as plottable, and say so.

use serde_json::{Value, json};

const NULLABLE: &str = " (null if it was not finite)";

fn num(description: &str) -> Value {
    json!({ "type": "number", "description": format!("{description}{NULLABLE}") })
}

fn t() -> Value {
    json!({ "type": "number", "description": "simulated time (s)" })
}

fn string(description: &str) -> Value {
    json!({ "type": "string", "description": description })
}

fn object(title: &str, description: &str, properties: Value, required: &[&str]) -> Value {
    json!({
        "title": title,
        "type": "object",
        "description": description,
        "properties": properties,
        "required": required
    })
}

/// `saen.Transition` on `/saen/transitions`.
pub(super) fn transition() -> Value {
    object(
        "saen.Transition",
        "a State switch: the event that fired and the value that made it fire",
        json!({
            "t": t(),
            "from": string("State left (empty for the first State entered at the start)"),
            "to": string("State entered"),
            "event": string("label of the event that fired"),
            "value": num("the event's value: force N, time s, distance m or E")
        }),
        &["t", "from", "to", "event", "value"],
    )
}

/// `saen.Control` on `/saen/control`.
pub(super) fn control() -> Value {
    let point = object(
        "saen.ControlPoint",
        "one control point of the active Action",
        json!({
            "at": string("hand location"),
            "kind": { "type": "string", "enum": ["position", "velocity", "force"] },
            "share": num("this point's share of E, 0-1")
        }),
        &["at", "kind", "share"],
    );
    object(
        "saen.Control",
        "the controller each cycle: active State, integrated error E (eq. 11), solve rank",
        json!({
            "t": t(),
            "state": string("active State"),
            "E": num("integrated weighted velocity error (eq. 11)"),
            "rank": { "type": "integer", "description": "numerical rank of the weighted stacked Jacobian" },
            "points": { "type": "array", "items": point }
        }),
        &["t", "state", "E", "rank", "points"],
    )
}

/// `saen.Touch` on `/saen/touch`.
pub(super) fn touch() -> Value {
    let reading = object(
        "saen.ForceReading",
        "one watched location, for plots that filter by name",
        json!({
            "at": string("hand location"),
            "force": num("normal force (N)"),
            "threshold": num("the active State's threshold for it (N); null if not watched now")
        }),
        &["at", "force", "threshold"],
    );
    object(
        "saen.Touch",
        "normal forces at the watched locations",
        json!({
            "t": t(),
            "forces": {
                "type": "object",
                "description": "location name -> normal force (N)",
                "additionalProperties": num("normal force (N)")
            },
            "readings": { "type": "array", "items": reading }
        }),
        &["t", "forces", "readings"],
    )
}

/// `saen.Objects` on `/saen/objects`.
pub(super) fn objects() -> Value {
    let vec = |n: usize, d: &str| json!({ "type": "array", "items": { "type": "number" }, "minItems": n, "maxItems": n, "description": d });
    let body = object(
        "saen.Body",
        "a scenario body's pose in the world frame (z up)",
        json!({
            "name": string("<object>/<part>"),
            "position": vec(3, "position (m), world frame"),
            "orientation": vec(4, "unit quaternion [w, x, y, z], world frame")
        }),
        &["name", "position", "orientation"],
    );
    let joint = object(
        "saen.ObjectJoint",
        "a scenario joint (e.g. scissors/pivot)",
        json!({ "name": string("<object>/<joint>"), "angle": num("angle (rad)") }),
        &["name", "angle"],
    );
    object(
        "saen.Objects",
        "scenario bodies and joints",
        json!({
            "t": t(),
            "bodies": { "type": "array", "items": body },
            "joints": { "type": "array", "items": joint }
        }),
        &["t", "bodies", "joints"],
    )
}

/// `saen.Metric` on `/saen/metrics`.
pub(super) fn metric() -> Value {
    object(
        "saen.Metric",
        "a scenario metric (cut_length_m, tip_gap_m, sponge_picked, ...)",
        json!({ "t": t(), "name": string("metric name, unit in the suffix"), "value": num("value") }),
        &["t", "name", "value"],
    )
}

/// `saen.Contacts` on `/saen/contacts`.
pub(super) fn contacts() -> Value {
    let vec3 = |d: &str| json!({ "type": "array", "items": { "type": "number" }, "minItems": 3, "maxItems": 3, "description": d });
    let contact = object(
        "saen.Contact",
        "one contact point on the hand, in the robot's base frame",
        json!({
            "link": string("robot link touched"),
            "point": vec3("contact point (m), base frame"),
            "normal": vec3("outward unit normal of the link's surface there, base frame"),
            "force": num("normal force pressing on the link (N)"),
            "sensed": { "type": "boolean", "description": "true when the point lies on covered skin (the touch sensor's taxels took its force); false on bare skin" },
            "taxel": { "type": ["integer", "null"], "description": "index of the nearest taxel when sensed, else null" },
            "other": string("the body touching the link (`table`, `scissors/blade_a`, a link name)")
        }),
        &[
            "link", "point", "normal", "force", "sensed", "taxel", "other",
        ],
    );
    object(
        "saen.Contacts",
        "every contact on the hand after the cycle's physics step (a cycle without contacts after one with writes an empty list)",
        json!({
            "t": t(),
            "contacts": { "type": "array", "items": contact },
            "dropped": { "type": "integer", "description": "contacts beyond the recorder's cap, not listed" }
        }),
        &["t", "contacts", "dropped"],
    )
}

/// `saen.OperatorAction` on `/saen/operator`.
pub(super) fn operator() -> Value {
    object(
        "saen.OperatorAction",
        "a step of the scenario's scripted operator, when it was carried out",
        json!({
            "t": t(),
            "action": { "type": "string", "enum": ["place", "press", "fit", "attach", "remove"] },
            "object": string("the object acted on (for `press`: the hand location pressed)")
        }),
        &["t", "action", "object"],
    )
}

/// `saen.Skin` on `/saen/skin`: one touch scan, sparse (taxels with zero pressure left out).
pub(super) fn skin() -> Value {
    object(
        "saen.Skin",
        "one scan of the distributed touch sensor: the taxels with non-zero pressure",
        json!({
            "t": t(),
            "seq": { "type": "integer", "description": "scan number on the sensor's clock" },
            "stamp": num("when the scan sampled the skin (s, simulated)"),
            "taxels": { "type": "integer", "description": "number of taxels on the hand" },
            "index": { "type": "array", "items": { "type": "integer" }, "description": "taxel indices (hand description order) with non-zero pressure" },
            "pressure": { "type": "array", "items": num("normal pressure (Pa)"), "description": "their pressures, same order as index" }
        }),
        &["t", "seq", "stamp", "taxels", "index", "pressure"],
    )
}
