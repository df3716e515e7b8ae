//! The robots shipped with saen (`models/`), embedded so that they load by
//! name from any working directory.

/// One shipped robot: its URDF and hand description texts.
#[derive(Debug, Clone, Copy)]
pub struct ShippedRobot {
    /// Name used on the command line and in task files.
    pub name: &'static str,
    /// One-line summary.
    pub summary: &'static str,
    /// URDF text.
    pub urdf: &'static str,
    /// Hand description (TOML) text.
    pub hand: &'static str,
}

/// All shipped robots.
pub const SHIPPED: &[ShippedRobot] = &[
    ShippedRobot {
        name: "right-hand",
        summary: "the seed's right hand, 17 DOF (palm joint, coupled DIP joints)",
        urdf: include_str!("../../../models/right-hand.urdf"),
        hand: include_str!("../../../models/right-hand.hand.toml"),
    },
    ShippedRobot {
        name: "left-hand-arm",
        summary: "the seed's left hand (16 DOF) on a K3S-like 6-axis arm, 22 DOF",
        urdf: include_str!("../../../models/left-hand-arm.urdf"),
        hand: include_str!("../../../models/left-hand-arm.hand.toml"),
    },
    ShippedRobot {
        name: "dual-arm",
        summary: "two arms with hands branching from one base link, 45 DOF",
        urdf: include_str!("../../../models/dual-arm.urdf"),
        hand: include_str!("../../../models/dual-arm.hand.toml"),
    },
    ShippedRobot {
        name: "leap-hand",
        summary: "the LEAP hand (right), 16 DOF on 16 Dynamixel XC330 servos, no touch sensor",
        urdf: include_str!("../../../models/leap-hand.urdf"),
        hand: include_str!("../../../models/leap-hand.hand.toml"),
    },
];

/// A shipped robot by name.
pub fn find(name: &str) -> Option<&'static ShippedRobot> {
    SHIPPED.iter().find(|r| r.name == name)
}

/// Names of all shipped robots.
pub fn names() -> Vec<&'static str> {
    SHIPPED.iter().map(|r| r.name).collect()
}
