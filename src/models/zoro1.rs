//! `Zoro1`: the ZORO-1 6-DOF arm of the ZORO-1 paper, modified DH table (doc/models.md §2).

use super::serial_arm::{ArmKind, SerialArm};
use crate::cosim::interface::{InterfaceBuilder, ParamRef, Parameters};
use crate::dynamics::arms::{zoro1, zoro1_default, DhArmParams, ZORO1_TORQUE_LIMITS};
use crate::dynamics::serial_chain::{JointDrive, SerialChain};

pub struct Zoro;

pub struct DhHandles<const N: usize> {
    alpha: [ParamRef; N],
    a: [ParamRef; N],
    d: [ParamRef; N],
    theta_offset: [ParamRef; N],
    mass: [ParamRef; N],
    com: [[ParamRef; 3]; N],
    inertia: [[ParamRef; 6]; N],
    payload: ParamRef,
    g: ParamRef,
}

const INERTIA: [&str; 6] = ["xx", "yy", "zz", "xy", "xz", "yz"];

/// Declares the `dh[i].*`, `link[i].*`, `payload.mass` and `g` parameters of a modified-DH
/// arm with defaults `def` (doc/models.md naming).
pub fn declare_dh_arm<const N: usize>(
    b: &mut InterfaceBuilder,
    def: &DhArmParams<N>,
) -> DhHandles<N> {
    let row = |b: &mut InterfaceBuilder,
               field: &str,
               what: &str,
               vals: &[f64; N],
               angle: bool|
     -> [ParamRef; N] {
        std::array::from_fn(|i| {
            let d = b.real(
                format!("dh[{}].{field}", i + 1),
                format!("{what} of DH row {} (modified convention)", i + 1),
            );
            let d = if angle { d.angle() } else { d.unit("m") };
            d.start(vals[i]).parameter()
        })
    };
    let alpha = row(
        b,
        "alpha",
        "alpha_{i-1}, twist about x_{i-1}",
        &def.alpha,
        true,
    );
    let a = row(b, "a", "a_{i-1}, distance along x_{i-1}", &def.a, false);
    let d = row(b, "d", "d_i, offset along z_i", &def.d, false);
    let theta_offset = row(
        b,
        "theta_offset",
        "constant added to q_i in theta_i",
        &def.theta_offset,
        true,
    );
    let mass = std::array::from_fn(|i| {
        b.real(
            format!("link[{}].mass", i + 1),
            format!("mass of link {}", i + 1),
        )
        .unit("kg")
        .min(0.0)
        .start(def.mass[i])
        .parameter()
    });
    let com = std::array::from_fn(|i| {
        std::array::from_fn(|k| {
            b.real(
                format!("link[{}].com[{}]", i + 1, k + 1),
                format!(
                    "centre of mass of link {}, {} in link frame {}",
                    i + 1,
                    ["x", "y", "z"][k],
                    i + 1
                ),
            )
            .unit("m")
            .start(def.com[i][k])
            .parameter()
        })
    });
    let inertia = std::array::from_fn(|i| {
        std::array::from_fn(|k| {
            let dd = b
                .real(
                    format!("link[{}].inertia[{}]", i + 1, k + 1),
                    format!(
                        "inertia I{} of link {} about its centre of mass, link frame axes",
                        INERTIA[k],
                        i + 1
                    ),
                )
                .unit("kg.m2")
                .start(def.inertia[i][k]);
            let dd = if k < 3 { dd.min(0.0) } else { dd };
            dd.parameter()
        })
    });
    let payload = b
        .real(
            "payload.mass",
            "point mass at the origin of the last frame (end effector)",
        )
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
    DhHandles {
        alpha,
        a,
        d,
        theta_offset,
        mass,
        com,
        inertia,
        payload,
        g,
    }
}

/// Reads the DH arm parameters back.
pub fn dh_params<const N: usize>(
    h: &DhHandles<N>,
    p: &Parameters,
    drives: [JointDrive; N],
) -> DhArmParams<N> {
    DhArmParams {
        alpha: p.reals(&h.alpha),
        a: p.reals(&h.a),
        d: p.reals(&h.d),
        theta_offset: p.reals(&h.theta_offset),
        mass: p.reals(&h.mass),
        com: h.com.map(|c| p.reals(&c)),
        inertia: h.inertia.map(|c| p.reals(&c)),
        payload_mass: p.real(h.payload),
        g: p.real(h.g),
        drives,
    }
}

impl ArmKind<6> for Zoro {
    type Handles = DhHandles<6>;
    const TORQUE_LIMITS: [f64; 6] = ZORO1_TORQUE_LIMITS;

    fn declare(b: &mut InterfaceBuilder) -> DhHandles<6> {
        declare_dh_arm(b, &zoro1_default())
    }

    fn chain(
        h: &DhHandles<6>,
        p: &Parameters,
        drives: [JointDrive; 6],
    ) -> Result<SerialChain<6>, String> {
        zoro1(&dh_params(h, p, drives)).map_err(|e| e.to_string())
    }
}

pub type Zoro1 = SerialArm<Zoro, 6>;
