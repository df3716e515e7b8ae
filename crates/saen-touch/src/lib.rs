//! # saen-touch: the distributed touch sensor
//!
//! The seed's hands are covered with a distributed touch sensor behind soft
//! rubber skin: more than 500 measuring points (*taxels*), all scanned
//! within 20 ms, each giving the intensity of normal pressure and its
//! location (§2, Fig. 2). Force control (eq. 7) and the ReachedToForce event
//! read it. This crate is that sensor as the rest of saen sees it:
//!
//! - **frames** ([`TouchFrame`]): a pressure per taxel (Pa) with its scan
//!   number and time, and a per-taxel status;
//! - **sources** ([`TouchSource`]): something that scans at its own period
//!   and always offers the latest complete scan and its age — the simulated
//!   sensor ([`SimulatedSensor`]), a replay ([`ReplaySource`]), a real skin
//!   sending frames over UDP ([`UdpSkin`], in the [`wire`] format);
//! - **contacts to pressure** ([`ContactMapper`], [`ContactLoad`]): how
//!   contact forces from physics become taxel pressures, spread through the
//!   skin, and whether a contact point lies on covered skin at all
//!   ([`ContactMapper::covering`]; [`bare_skin`] lists where a hand has no
//!   taxels);
//! - **skin and sensor effects** ([`SensorConfig`], [`effects`]): spread,
//!   noise, quantization, saturation, dead and stuck taxels, scan delay —
//!   each switchable, all deterministic from a seed;
//! - **readouts** ([`TouchReadouts`]): normal force at a named location over
//!   its footprint, contact yes/no, total force and centre of pressure per
//!   link — with an explicit [`Reading::NoData`] where no working taxel
//!   can tell, never a silent zero and never NaN;
//! - **pictures** ([`picture`]): the taxel layout on an unfolded hand, like
//!   Fig. 2, optionally with a pressure heat map, as SVG.
//!
//! The layout itself — which taxels exist, on which link, where, facing
//! where, how large — is part of the hand description in `saen-model`
//! ([`saen_model::hand::TaxelLayout`]); a taxel's index there is its index
//! in every frame.
//!
//! What this crate is not: it has no physics (the simulator computes the
//! contacts and calls [`SimulatedSensor::set_contacts`]), no control (the
//! controller reads [`TouchReadouts`]) and no driver of a particular skin: a
//! real skin's firmware (or a bridge beside it) sends [`wire`] frames.
//!
//! ```
//! use saen_model::Robot;
//! use saen_touch::{ContactLoad, ReadoutConfig, SensorConfig, SimulatedSensor, TouchReadouts, TouchSource};
//!
//! let robot = Robot::load("right-hand").unwrap();
//! let mut sensor = SimulatedSensor::new(&robot.hand.taxels, &SensorConfig::default()).unwrap();
//! let mut readouts = TouchReadouts::new(&robot.hand, ReadoutConfig::default()).unwrap();
//! let pad = robot.location("index.distal.front").unwrap();
//! // The simulator: 1.5 N pressing into the pad (force on the hand, link frame).
//! let push = ContactLoad::push(pad.link, pad.point, pad.normal, 1.5);
//! sensor.set_contacts(0.0, &[push]);
//! // The controller, 5 ms later: the scan taken at t = 0 is 5 ms old.
//! let scan = sensor.latest(0.005).unwrap();
//! assert!((scan.age - 0.005).abs() < 1e-12);
//! readouts.update(scan.frame).unwrap();
//! let f = readouts.force(readouts.location("index.distal.front").unwrap()).force().unwrap();
//! assert!((f - 1.5).abs() < 1e-9);
//! ```

#![warn(missing_docs)]

mod bare;
mod by_link;
pub mod config;
mod contact;
pub mod effects;
mod error;
pub mod footprint;
mod frame;
pub mod frame_file;
pub mod picture;
mod readout;
mod receiver;
mod rng;
mod simulated;
mod source;
pub mod stream;
mod udp;
pub mod wire;
pub mod workload;

pub use bare::{BareSkin, bare_skin};
pub use config::TouchConfig;
pub use contact::{ContactLoad, ContactMapper, Pressed};
pub use effects::{Effects, Fault, SensorConfig};
pub use error::TouchError;
pub use footprint::ReadoutConfig;
pub use frame::{TaxelStatus, TouchFrame};
pub use readout::{Contact, LinkLoad, LocationId, MAX_PRESSURE, Reading, TouchReadouts};
pub use receiver::{SkinReceiver, SkinStats};
pub use simulated::SimulatedSensor;
pub use source::{ReplaySource, Scan, TouchSource};
pub use stream::StreamFramer;
pub use udp::{MAX_DRAIN, UdpSkin};
