//! `Quattro`: the 4-RPa parallel robot of the parallel-manipulator paper, §3.2 (doc/models.md §4), driven by actuator
//! torques.
//!
//! State `[t_e(3), θ, v(3), ω_z, E_dissipated, W_input]`: the nacelle pose and twist (legs
//! from the closed-form inverse kinematics with the chosen elbow branches) plus two energy
//! integrals. Every arm meets a mechanical stop beyond `[stop.q_min, stop.q_max]`
//! (`stop.stiffness`, `stop.damping`), so that a robot left alone comes to rest on them; the
//! actuator inputs start at the torques that hold home. Every accepted step checks the serial
//! (the parallel-manipulator paper, eq. 38) and parallel singularities; reaching one ends the step with fmi2Discard at
//! the last good point.
//!
//! [`QuattroRobotParams`] is the one declaration of the robot's parameters, used by this
//! FMU and by the controller FMUs (`super::parallel_control`).
//!
//! - [`params`]: the robot's parameters and leg signals, declared once;
//! - [`plant`]: the robot FMU;
//! - [`controller`]: the robot as the controller FMUs see it.

pub mod controller;
pub mod params;
pub mod plant;

pub use controller::QuattroController;
pub use params::QuattroRobotParams;
pub use plant::QuattroFmu;
