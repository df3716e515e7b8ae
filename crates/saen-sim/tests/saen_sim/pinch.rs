//! Issue 6: a 100 g box pinched between thumb and forefinger and lifted
//! 10 cm by the arm slips less than 2 mm over 2 s.

use nalgebra::{IsometryMatrix3, Rotation3, Translation3, Vector3};
use saen_model::{Robot, Shape};
use saen_sim::scenario::{
    Action, Material, ObjectKind, ObjectSpec, OperatorStep, Part, Placement, Trigger,
};
use saen_sim::{Actuation, Scenario, Sim, SimConfig};

use crate::common;
use crate::grasp::{self, PinchIk};
use crate::support::ArmHold;

/// Box side (m) and mass (kg).
const SIDE: f64 = 0.035;
const MASS: f64 = 0.1;
/// Control period (s).
const DT: f64 = 0.005;
/// Grip force the forefinger holds (N) and its force loop's integral gain (1/s).
const SQUEEZE: f64 = 4.0;
const GRIP_GAIN: f64 = 10.0;
/// Forefinger pad point moved toward the fingertip (m).
const PAD_SHIFT: f64 = 0.004;
/// Timeline (s): box placed and fingers closing, operator lets go, lift
/// from `LIFT` for 1 s, hold for 1 s.
const PLACE: f64 = 0.8;
const HOLD: f64 = 0.4;
const LIFT: f64 = 1.5;
const END: f64 = LIFT + 2.0;

/// The pinch scene and the touch posture.
pub fn pinch_scene(config: SimConfig) -> (Robot, Sim, Vec<f64>) {
    let robot = common::robot("left-hand-arm");
    let model = &robot.model;
    let mut q0 = model.neutral_dofs();
    for (n, v) in common::arm_ready() {
        let i = model.dof_names().position(|m| m == n).unwrap();
        q0[i] = v;
    }
    let mut ik = PinchIk::new(&robot);
    // The box's centre line toward the fingertip, clear of the middle segment.
    ik.shift_finger_pad(&robot, PAD_SHIFT);
    let pinch = ik
        .search(&robot, &q0, SIDE, 0.012, 300)
        .expect("no pinch posture");
    println!(
        "pinch posture: {} ↔ {} alignment {:.3}, pinch DOFs {:.3?}",
        grasp::FINGER_PAD,
        grasp::THUMB_PAD,
        pinch.pads.alignment(),
        grasp::PINCH_DOFS
            .iter()
            .map(|n| pinch.touch[model.dof_names().position(|m| m == *n).unwrap()])
            .collect::<Vec<_>>()
    );

    // The box between the pads: x along the pinch axis, y along the
    // forefinger's distal segment (so that its pad lies flat on a face).
    let mut kin = saen_model::Kinematics::new(std::sync::Arc::clone(model));
    kin.update(&pinch.touch).unwrap();
    let u = pinch.pads.axis();
    let distal = robot.location(grasp::FINGER_PAD).unwrap().link;
    let along = kin.vector_in_base(distal, &Vector3::x());
    let y = (along - u * along.dot(&u)).normalize();
    let rot = Rotation3::from_basis_unchecked(&[u, y, u.cross(&y)]);
    let box_pose = IsometryMatrix3::from_parts(Translation3::from(pinch.pads.center().coords), rot);
    let wrist = kin.point_pose(&robot.location("wrist").unwrap().body_point());

    let names: Vec<String> = model.dof_names().map(str::to_string).collect();
    let mut scenario = Scenario::robot_only("left-hand-arm");
    scenario.robot.initial = names.into_iter().zip(pinch.open.iter().copied()).collect();
    scenario.materials.push(Material {
        name: "plastic".into(),
        friction: 0.8,
        restitution: 0.0,
    });
    scenario.objects.push(ObjectSpec {
        name: "box".into(),
        kind: ObjectKind::Rigid {
            parts: vec![Part {
                name: "body".into(),
                shape: Shape::Box {
                    size: Vector3::repeat(SIDE),
                },
                pose: IsometryMatrix3::identity(),
            }],
            mass: MASS,
        },
        placement: Placement::default(),
        material: Some("plastic".into()),
        present: false,
    });
    // Placed where the pads will close on it, held still by the operator
    // while the fingers close.
    scenario.operator.push(OperatorStep {
        trigger: Trigger::At(PLACE),
        action: Action::Place {
            object: "box".into(),
            at: Placement::AtLocation {
                location: "wrist".into(),
                offset: wrist.inverse() * box_pose,
            },
            hold: HOLD,
            stiffness: None,
        },
    });
    let sim = Sim::new(&robot, &scenario, config).unwrap();
    (robot, sim, pinch.touch)
}

/// What a pinch-and-lift run measured.
#[derive(Debug, Clone, Copy)]
pub struct LiftResult {
    /// Rise of the box from the start of the lift to the end (m).
    pub rise: f64,
    /// Largest displacement of the box centre in the thumb's and in the
    /// forefinger's distal frames since the start of the lift (m).
    pub slip: f64,
    /// Largest rotation of the box in the same frames (rad).
    pub turn: f64,
    /// Contact points between the box and the robot at the end, and the
    /// normal forces on the two distal links (N).
    pub points: usize,
    pub thumb_force: f64,
    pub finger_force: f64,
}

/// Runs the pinch-and-lift.
pub fn pinch_and_lift(config: SimConfig, verbose: bool) -> LiftResult {
    let (robot, mut sim, touch) = pinch_scene(config);
    let mut ik = PinchIk::new(&robot);
    ik.shift_finger_pad(&robot, PAD_SHIFT);
    let axis = ik.pads(&touch).axis();
    let (mut sag, mut gripping, mut f_cmd) = (vec![0.0; touch.len()], false, SQUEEZE);
    let mut arm = ArmHold::new(&robot, &sim);
    let box_id = sim.body_id("box/body").unwrap();
    let thumb = robot.location(grasp::THUMB_PAD).unwrap().link;
    let finger = robot.location(grasp::FINGER_PAD).unwrap().link;
    let rel =
        |sim: &Sim, link| sim.link_pose(link).unwrap().inverse() * sim.body_pose(box_id).unwrap();
    let mut reference: Option<[IsometryMatrix3<f64>; 2]> = None;
    let (mut slip, mut turn, mut z0) = (0.0f64, 0.0f64, 0.0);
    let steps = (END / DT).round() as usize;
    for k in 0..steps {
        let t = k as f64 * DT;
        if (t - PLACE).abs() < 1e-9 {
            // The servos sag under the fingers' weight: the steady error seen
            // in the open posture is added to the targets.
            let (q, c) = (sim.joint_positions(), sim.commands());
            sag = (0..q.len())
                .map(|i| {
                    if sim.actuation()[i] == Actuation::Servo {
                        c[i] - q[i]
                    } else {
                        0.0
                    }
                })
                .collect();
            gripping = true;
        }
        if gripping {
            // The thumb is the anvil (at the touch posture), the forefinger
            // presses: its force command integrates the force error, like
            // the controller's force loop.
            let f = sim.link_contacts()[finger.index()]
                .points
                .iter()
                .filter(|p| p.other == box_id)
                .map(|p| p.force)
                .sum::<f64>();
            f_cmd = (f_cmd + GRIP_GAIN * (SQUEEZE - f) * DT).clamp(0.0, 3.0 * SQUEEZE);
            let press = ik.finger_press(&robot, &touch, &axis, f_cmd);
            for (i, h) in arm.hand.iter_mut().enumerate() {
                if sim.actuation()[i] == Actuation::Servo {
                    *h = touch[i] + sag[i] + press[i];
                }
            }
        }
        // 10 cm up in 1 s, smooth (sin² velocity profile, peak 0.2 m/s).
        arm.velocity = if (LIFT..LIFT + 1.0).contains(&t) {
            let s = (std::f64::consts::PI * (t - LIFT)).sin();
            Vector3::new(0.0, 0.0, 0.2 * s * s)
        } else {
            Vector3::zeros()
        };
        arm.target.translation.vector += arm.velocity * DT;
        arm.command(&mut sim, DT);
        sim.step(DT).unwrap();
        if sim.body_pose(box_id).is_none() {
            continue;
        }
        let now = [rel(&sim, thumb), rel(&sim, finger)];
        if verbose && k % 40 == 0 {
            println!(
                "t {t:.2}: box z {:.4} m, in thumb frame {:.4?} m, thumb {:.2} N, forefinger {:.2} N, weld error {:.1e} m",
                sim.body_pose(box_id).unwrap().translation.z,
                now[0].translation.vector.as_slice(),
                sim.link_contacts()[thumb.index()].total_force(),
                sim.link_contacts()[finger.index()].total_force(),
                sim.attachment_error().position,
            );
        }
        if (t - LIFT).abs() < 1e-9 {
            reference = Some(now);
            z0 = sim.body_pose(box_id).unwrap().translation.z;
        }
        if let Some(r) = &reference {
            for (a, b) in r.iter().zip(&now) {
                slip = slip.max((b.translation.vector - a.translation.vector).norm());
                turn = turn.max(a.rotation.angle_to(&b.rotation));
            }
        }
    }
    let points = sim
        .link_contacts()
        .iter()
        .flat_map(|c| &c.points)
        .filter(|p| p.other == box_id)
        .count();
    let touching: Vec<&str> = sim
        .link_contacts()
        .iter()
        .enumerate()
        .filter(|(_, c)| c.points.iter().any(|p| p.other == box_id))
        .map(|(l, _)| robot.model.links()[l].name.as_str())
        .collect();
    if verbose {
        let per_link: Vec<usize> = [thumb, finger]
            .iter()
            .map(|l| {
                sim.link_contacts()[l.index()]
                    .points
                    .iter()
                    .filter(|p| p.other == box_id)
                    .count()
            })
            .collect();
        println!(
            "box touched by {touching:?} at the end; points on thumb, forefinger distal: {per_link:?}"
        );
    }
    LiftResult {
        rise: sim.body_pose(box_id).map_or(f64::NAN, |p| p.translation.z) - z0,
        slip,
        turn,
        points,
        thumb_force: sim.link_contacts()[thumb.index()].total_force(),
        finger_force: sim.link_contacts()[finger.index()].total_force(),
    }
}

#[test]
fn issue_6_pinched_box_lifted_10_cm_slips_less_than_2_mm() {
    let r = pinch_and_lift(SimConfig::default(), true);
    println!(
        "pinch-and-lift: box rose {:.1} mm, slip {:.3} mm and {:.4} rad over 2 s; \
         {} contact points, thumb {:.2} N, forefinger {:.2} N",
        r.rise * 1e3,
        r.slip * 1e3,
        r.turn,
        r.points,
        r.thumb_force,
        r.finger_force
    );
    assert!(r.rise > 0.09, "box rose only {} m", r.rise);
    assert!(r.slip < 0.002, "slip {} m", r.slip);
}
