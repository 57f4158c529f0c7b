//! `RRRArm`: the 3-DOF R-R-R arm of Parekh with point masses (doc/models.md §1).

use super::serial_arm::{ArmKind, SerialArm};
use crate::cosim::interface::{InterfaceBuilder, Parameters};
use crate::cosim::param_table::{kind, ParamTable};
use crate::dynamics::arms::{rrr_arm, RrrParams, RRR_TORQUE_LIMITS};
use crate::dynamics::serial_chain::{JointDrive, SerialChain};

pub struct Rrr;

const LENGTH_ROLE: [&str; 4] = [
    "d1 of the DH table: base height",
    "d2: offset along joint 2",
    "d3: upper arm",
    "a4: tool link (fixed 4th DH row)",
];

impl ArmKind<3> for Rrr {
    type Handles = ParamTable<RrrParams>;
    const TORQUE_LIMITS: [f64; 3] = RRR_TORQUE_LIMITS;

    fn declare(b: &mut InterfaceBuilder) -> ParamTable<RrrParams> {
        let mut t = ParamTable::<RrrParams>::new();
        t.array(
            b,
            "L[{}]",
            |i| format!("length L{} ({})", i + 1, LENGTH_ROLE[i]),
            |d, _| kind::length(d).min(0.0),
            |p| &mut p.length,
        );
        t.array(
            b,
            "m[{}]",
            |i| {
                let n = i + 1;
                format!("point mass m{n} at the origin of frame {n} (distal end of link {n})")
            },
            |d, _| kind::mass(d),
            |p| &mut p.mass,
        );
        t.real(
            b,
            "payload.mass",
            "payload at the tool origin, added to m4",
            kind::mass,
            |p| &mut p.payload_mass,
        );
        t.real(
            b,
            "g",
            "gravitational acceleration, along -z of the base frame",
            |d| d.unit("m/s2").min(0.0),
            |p| &mut p.g,
        );
        t
    }

    fn chain(
        t: &ParamTable<RrrParams>,
        p: &Parameters,
        drives: [JointDrive; 3],
    ) -> Result<SerialChain<3>, String> {
        let params = RrrParams {
            drives,
            ..t.values(p)
        };
        rrr_arm(&params).map_err(|e| e.to_string())
    }
}

pub type RrrArm = SerialArm<Rrr, 3>;
