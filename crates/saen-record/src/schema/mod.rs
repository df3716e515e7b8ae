//! The channels of a run record: topics, schema names and the JSON Schemas written with them.
//!
//! Every channel has message encoding `json` and schema encoding `jsonschema`. The Foxglove
//! channels use Foxglove's schema names so that its 3D panel recognises them; their JSON
//! Schemas are written here from Foxglove's documented message definitions. saen's own
//! channels have `saen.*` schema names.

mod foxglove;
mod saen;

use serde_json::Value;

/// Message encoding of every channel.
pub const MESSAGE_ENCODING: &str = "json";
/// Schema encoding of every channel.
pub const SCHEMA_ENCODING: &str = "jsonschema";

/// Topic of the frame transforms (`foxglove.FrameTransforms`): `world` → `base_link`, each
/// link from its parent link, and `world` → each scenario body.
pub const TF: &str = "/tf";
/// Topic of the 3-D scene (`foxglove.SceneUpdate`): every link's and body's collision shapes
/// as primitives posed in the `world` frame.
pub const SCENE: &str = "/scene";
/// Topic of the joint states (`foxglove.JointStates`): per DOF its name, position, velocity.
pub const JOINT_STATES: &str = "/joint_states";
/// Topic of State transitions (`saen.Transition`).
pub const TRANSITIONS: &str = "/saen/transitions";
/// Topic of the controller's state each cycle (`saen.Control`).
pub const CONTROL: &str = "/saen/control";
/// Topic of watched forces (`saen.Touch`).
pub const TOUCH: &str = "/saen/touch";
/// Topic of scenario bodies and joints (`saen.Objects`).
pub const OBJECTS: &str = "/saen/objects";
/// Topic of scenario metrics (`saen.Metric`).
pub const METRICS: &str = "/saen/metrics";
/// Topic of every contact on the hand (`saen.Contacts`), base frame.
pub const CONTACTS: &str = "/saen/contacts";
/// Topic of the scripted operator's actions (`saen.OperatorAction`).
pub const OPERATOR: &str = "/saen/operator";
/// Topic of the touch skin's scans (`saen.Skin`): the pressed taxels of each scan.
pub const SKIN: &str = "/saen/skin";

/// Metadata record holding the [`RunHeader`](crate::RunHeader) (key `header`, JSON).
pub const META_RUN: &str = "saen.run";
/// Metadata record holding the robot's URDF (keys `name`, `urdf`).
pub const META_ROBOT: &str = "saen.robot";
/// Metadata record written when the record is finalized (keys `how`, `wall_s`, `cycles`, …).
pub const META_END: &str = "saen.end";
/// Name of the URDF attachment.
pub const URDF_ATTACHMENT: &str = "robot.urdf";

/// One channel: topic, schema name and JSON Schema.
#[derive(Debug, Clone)]
pub struct ChannelSpec {
    /// Topic.
    pub topic: &'static str,
    /// Schema name.
    pub schema_name: &'static str,
    /// The JSON Schema.
    pub schema: Value,
}

/// Every channel of a run record, in the order they are registered.
pub fn channels() -> Vec<ChannelSpec> {
    vec![
        ChannelSpec {
            topic: TF,
            schema_name: "foxglove.FrameTransforms",
            schema: foxglove::frame_transforms(),
        },
        ChannelSpec {
            topic: SCENE,
            schema_name: "foxglove.SceneUpdate",
            schema: foxglove::scene_update(),
        },
        ChannelSpec {
            topic: JOINT_STATES,
            schema_name: "foxglove.JointStates",
            schema: foxglove::joint_states(),
        },
        ChannelSpec {
            topic: TRANSITIONS,
            schema_name: "saen.Transition",
            schema: saen::transition(),
        },
        ChannelSpec {
            topic: CONTROL,
            schema_name: "saen.Control",
            schema: saen::control(),
        },
        ChannelSpec {
            topic: TOUCH,
            schema_name: "saen.Touch",
            schema: saen::touch(),
        },
        ChannelSpec {
            topic: OBJECTS,
            schema_name: "saen.Objects",
            schema: saen::objects(),
        },
        ChannelSpec {
            topic: METRICS,
            schema_name: "saen.Metric",
            schema: saen::metric(),
        },
        ChannelSpec {
            topic: CONTACTS,
            schema_name: "saen.Contacts",
            schema: saen::contacts(),
        },
        ChannelSpec {
            topic: OPERATOR,
            schema_name: "saen.OperatorAction",
            schema: saen::operator(),
        },
        ChannelSpec {
            topic: SKIN,
            schema_name: "saen.Skin",
            schema: saen::skin(),
        },
    ]
}
