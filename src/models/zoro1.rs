//! `Zoro1`: the ZORO-1 6-DOF arm of the ZORO-1 paper, modified DH table (doc/models.md §2).

use super::serial_arm::{ArmKind, SerialArm};
use crate::cosim::interface::{InterfaceBuilder, Parameters};
use crate::cosim::param_table::{kind, ParamTable};
use crate::dynamics::arms::{zoro1, zoro1_default, DhArmParams, ZORO1_TORQUE_LIMITS};
use crate::dynamics::serial_chain::{JointDrive, SerialChain};
use crate::models::ports::XYZ;

pub struct Zoro;

const INERTIA: [&str; 6] = ["xx", "yy", "zz", "xy", "xz", "yz"];

/// Declares the `dh[i].*`, `link[i].*`, `payload.mass` and `g` parameters of a modified-DH
/// arm with defaults `def` (doc/models.md naming).
pub fn declare_dh_arm<const N: usize>(
    b: &mut InterfaceBuilder,
    def: DhArmParams<N>,
) -> ParamTable<DhArmParams<N>> {
    type Row<const N: usize> = fn(&mut DhArmParams<N>) -> &mut [f64; N];
    let mut t = ParamTable::with_defaults(def);
    let rows: [(&str, &str, bool, Row<N>); 4] = [
        ("alpha", "alpha_{i-1}, twist about x_{i-1}", true, |p| {
            &mut p.alpha
        }),
        ("a", "a_{i-1}, distance along x_{i-1}", false, |p| &mut p.a),
        ("d", "d_i, offset along z_i", false, |p| &mut p.d),
        (
            "theta_offset",
            "constant added to q_i in theta_i",
            true,
            |p| &mut p.theta_offset,
        ),
    ];
    for (field, what, angle, row) in rows {
        t.array(
            b,
            &format!("dh[{{}}].{field}"),
            |i| format!("{what} of DH row {} (modified convention)", i + 1),
            |d, _| {
                if angle {
                    kind::angle(d)
                } else {
                    kind::length(d)
                }
            },
            row,
        );
    }
    t.array(
        b,
        "link[{}].mass",
        |i| format!("mass of link {}", i + 1),
        |d, _| kind::mass(d),
        |p| &mut p.mass,
    );
    for i in 0..N {
        for (k, axis) in XYZ.into_iter().enumerate() {
            t.real(
                b,
                &format!("link[{}].com[{}]", i + 1, k + 1),
                &format!(
                    "centre of mass of link {}, {axis} in link frame {}",
                    i + 1,
                    i + 1
                ),
                kind::length,
                move |p| &mut p.com[i][k],
            );
        }
    }
    for i in 0..N {
        for (k, entry) in INERTIA.into_iter().enumerate() {
            // The diagonal entries are moments of inertia (>= 0), the others products.
            t.real(
                b,
                &format!("link[{}].inertia[{}]", i + 1, k + 1),
                &format!(
                    "inertia I{entry} of link {} about its centre of mass, link frame axes",
                    i + 1
                ),
                |d| {
                    if k < 3 {
                        kind::inertia(d)
                    } else {
                        d.unit("kg.m2")
                    }
                },
                move |p| &mut p.inertia[i][k],
            );
        }
    }
    t.real(
        b,
        "payload.mass",
        "point mass at the origin of the last frame (end effector)",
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

impl ArmKind<6> for Zoro {
    type Handles = ParamTable<DhArmParams<6>>;
    const TORQUE_LIMITS: [f64; 6] = ZORO1_TORQUE_LIMITS;

    fn declare(b: &mut InterfaceBuilder) -> Self::Handles {
        declare_dh_arm(b, zoro1_default())
    }

    fn chain(
        t: &Self::Handles,
        p: &Parameters,
        drives: [JointDrive; 6],
    ) -> Result<SerialChain<6>, String> {
        let params = DhArmParams {
            drives,
            ..t.values(p)
        };
        zoro1(&params).map_err(|e| e.to_string())
    }
}

pub type Zoro1 = SerialArm<Zoro, 6>;
