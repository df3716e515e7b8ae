//! Forward kinematics and Jacobians of points on links.
//!
//! [`Kinematics`] is a preallocated workspace: [`Kinematics::update`] computes
//! every link pose for a DOF vector, after which point positions and
//! Jacobians are read without allocating. All poses and vectors are in the
//! *base frame* (the root link's frame).

pub mod facing;
mod forward;
mod jacobian;
mod point;

pub use forward::Kinematics;
pub use point::BodyPoint;
