//! `GoughStewart`: the 6-UPS platform of the parallel-manipulator paper, §3.1 (doc/models.md §3), driven by leg forces.
//!
//! State `[t(3), quat(4: w,x,y,z), v(3), ω(3), E_dissipated, W_input]`: the platform pose
//! and twist (the parallel-manipulator paper's Cartesian state, legs from closed-form inverse kinematics) plus two
//! energy integrals that make `T + V + E_dissipated − W_input = const` observable.
//! Every leg meets a mechanical stop at both ends of its stroke (`stop.stiffness`,
//! `stop.damping`), so that a platform left alone comes to rest on them. Every accepted
//! solver step renormalises the quaternion and checks the pose (condition of the inverse
//! Jacobian; the stroke too when `stop.stiffness = 0`); a singular pose ends the step with
//! fmi2Discard at the last good point.
//!
//! [`GsRobotParams`] is the one declaration of the robot's parameters, used by this FMU and
//! by the controller FMUs (`super::parallel_control`).
//!
//! - [`params`]: the robot's parameters and leg signals, declared once;
//! - [`plant`]: the robot FMU;
//! - [`controller`]: the robot as the controller FMUs see it.

pub mod controller;
pub mod params;
pub mod plant;

pub use controller::GsController;
pub use params::GsRobotParams;
pub use plant::GoughStewartFmu;
