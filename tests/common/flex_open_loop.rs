//! The open-loop torque program of the flexible mobile manipulator (Korayem & Shafei's robot at
//! its default parameters), shared by the real-time bench (`benches/real_time.rs`), its tests
//! (`tests/real_time.rs`) and the instruction count (`examples/step_cost.rs`): from
//! q0[2] = 0.3 rad and q̇0[1] = 0.5 rad/s, constant torques τ1 = 0.2 and τ2 = 1.5 N·m and wheel
//! torques τR = 0.3 and τL = 0.2 N·m (the other joints unactuated). Its torque steps on an
//! arm out of equilibrium excite every mode, and after 0.3 s the arm whips.

/// Start values, set before `exit_initialization`.
pub const START: [(&str, f64); 2] = [("qd0[1]", 0.5), ("q0[2]", 0.3)];

/// Inputs, set after it and held.
pub const TORQUES: [(&str, f64); 4] = [
    ("tau[1]", 0.2),
    ("tau[2]", 1.5),
    ("tauR", 0.3),
    ("tauL", 0.2),
];
