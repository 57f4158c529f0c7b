//! `RRRArm`: the 3-DOF R-R-R arm of Parekh with point masses (doc/models.md §1).

use super::serial_arm::{ArmKind, SerialArm};
use crate::cosim::interface::{InterfaceBuilder, ParamRef, Parameters};
use crate::dynamics::arms::{rrr_arm, RrrParams, RRR_TORQUE_LIMITS};
use crate::dynamics::serial_chain::{JointDrive, SerialChain};

pub struct Rrr;

pub struct RrrHandles {
    length: [ParamRef; 4],
    mass: [ParamRef; 4],
    payload: ParamRef,
    g: ParamRef,
}

const LENGTH_ROLE: [&str; 4] = [
    "d1 of the DH table: base height",
    "d2: offset along joint 2",
    "d3: upper arm",
    "a4: tool link (fixed 4th DH row)",
];

impl ArmKind<3> for Rrr {
    type Handles = RrrHandles;
    const TORQUE_LIMITS: [f64; 3] = RRR_TORQUE_LIMITS;

    fn declare(b: &mut InterfaceBuilder) -> RrrHandles {
        let def = RrrParams::default();
        let length = std::array::from_fn(|i| {
            b.real(
                format!("L[{}]", i + 1),
                format!("length L{} ({})", i + 1, LENGTH_ROLE[i]),
            )
            .unit("m")
            .min(0.0)
            .start(def.length[i])
            .parameter()
        });
        let mass = std::array::from_fn(|i| {
            b.real(
                format!("m[{}]", i + 1),
                format!(
                    "point mass m{} at the origin of frame {} (distal end of link {})",
                    i + 1,
                    i + 1,
                    i + 1
                ),
            )
            .unit("kg")
            .min(0.0)
            .start(def.mass[i])
            .parameter()
        });
        let payload = b
            .real("payload.mass", "payload at the tool origin, added to m4")
            .unit("kg")
            .min(0.0)
            .start(def.payload_mass)
            .parameter();
        let g = b
            .real(
                "g",
                "gravitational acceleration, along -z of the base frame",
            )
            .unit("m/s2")
            .min(0.0)
            .start(def.g)
            .parameter();
        RrrHandles {
            length,
            mass,
            payload,
            g,
        }
    }

    fn chain(
        h: &RrrHandles,
        p: &Parameters,
        drives: [JointDrive; 3],
    ) -> Result<SerialChain<3>, String> {
        let params = RrrParams {
            length: p.reals(&h.length),
            mass: p.reals(&h.mass),
            payload_mass: p.real(h.payload),
            g: p.real(h.g),
            drives,
        };
        rrr_arm(&params).map_err(|e| e.to_string())
    }
}

pub type RrrArm = SerialArm<Rrr, 3>;
