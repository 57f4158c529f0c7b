//! Every serial arm FMU: joint torques in, joint states, end-effector pose and twist,
//! manipulability and energies out. What differs between arms (how the chain is built from
//! which parameters) is an [`ArmKind`]; everything else is written once here.
//!
//! State: `[q(N), qd(N), E_dissipated, W_input]`. The two energy integrals make the energy
//! balance `T + V + E_dissipated − W_input = const` observable from outside the FMU.
//! Joint ranges `joint[i].q_min`, `joint[i].q_max` carry mechanical stops (`stop.stiffness`,
//! `stop.damping`), off by default: the papers give no joint ranges, and the free dynamics
//! stay those of the papers (and Pinocchio's).

use crate::cosim::interface::{
    InputRef, InterfaceBuilder, OutputRef, ParamRef, Parameters, StateRef,
};
use crate::cosim::param_table::{kind, ParamTable};
use crate::cosim::scene::{colors, Part};
use crate::cosim::{Model, Scene, Sketch};
use crate::dynamics::end_stop::EndStops;
use crate::dynamics::serial_chain::{ChainData, JointDrive, SerialChain};
use crate::dynamics::spatial::Real;
use crate::models::ports::{
    components, initial_joint_state, joint_array, EnergyOutputs, EnergyStates, Quantity, RPY, WXYZ,
    XYZ,
};
use crate::models::stop_params::{StopKind, StopParams};
use nalgebra::{Matrix3, Rotation3, SMatrix, SVector};
use num_dual::Dual64;
use std::marker::PhantomData;

/// What makes one serial arm different from another: its own parameters, how they build the
/// chain, and the motor torque limits its controllers default to.
pub trait ArmKind<const N: usize>: Send + Sync + Sized + 'static {
    type Handles: Send + Sync + 'static;
    /// Motor torque limits (N·m) that the controller FMUs of this arm take as defaults.
    const TORQUE_LIMITS: [f64; N];
    fn declare(b: &mut InterfaceBuilder) -> Self::Handles;
    fn chain(
        h: &Self::Handles,
        p: &Parameters,
        drives: [JointDrive; N],
    ) -> Result<SerialChain<N>, String>;
}

/// Every parameter that defines an arm's dynamics: the arm's own ([`ArmKind`]) and the joint
/// drives `joint[i].viscous`, `.coulomb`, `.armature`. The robot FMU, its computed-torque
/// controller and its inverse-dynamics FMU declare them through this one type, so the three
/// share names, defaults and rules, and a controller's model can be set apart from the robot
/// it drives (a wrong `payload.mass`, say).
pub struct ArmParameters<A: ArmKind<N>, const N: usize> {
    pub arm: A::Handles,
    drives: ParamTable<Drives<N>>,
}

/// The joint drives by parameter: `joint[i].viscous`, `.coulomb`, `.armature`, 0 by default.
struct Drives<const N: usize> {
    viscous: [f64; N],
    coulomb: [f64; N],
    armature: [f64; N],
}

impl<const N: usize> Default for Drives<N> {
    fn default() -> Self {
        Drives {
            viscous: [0.0; N],
            coulomb: [0.0; N],
            armature: [0.0; N],
        }
    }
}

impl<A: ArmKind<N>, const N: usize> ArmParameters<A, N> {
    pub fn declare(b: &mut InterfaceBuilder) -> Self {
        let arm = A::declare(b);
        let mut drives = ParamTable::new();
        type Field<const N: usize> = fn(&mut Drives<N>) -> &mut [f64; N];
        let joint: [(&str, &str, &'static str, Field<N>); 3] = [
            (
                "viscous",
                "viscous friction coefficient",
                "N.m.s/rad",
                |d| &mut d.viscous,
            ),
            (
                "coulomb",
                "Coulomb friction torque (tanh-regularised)",
                "N.m",
                |d| &mut d.coulomb,
            ),
            (
                "armature",
                "rotor inertia reflected to the joint",
                "kg.m2",
                |d| &mut d.armature,
            ),
        ];
        for (name, what, unit, field) in joint {
            drives.array(
                b,
                &format!("joint[{{}}].{name}"),
                |i| format!("{what} of joint {}", i + 1),
                |d, _| d.unit(unit).min(0.0),
                field,
            );
        }
        ArmParameters { arm, drives }
    }

    /// The chain these parameters describe, or why they are not physical.
    pub fn chain(&self, p: &Parameters) -> Result<SerialChain<N>, String> {
        let d = self.drives.values(p);
        let drives = std::array::from_fn(|i| JointDrive {
            viscous: d.viscous[i],
            coulomb: d.coulomb[i],
            armature: d.armature[i],
        });
        A::chain(&self.arm, p, drives)
    }
}

/// The joint ranges by parameter: `[q_min, q_max]` per joint, one turn by default.
struct Ranges<const N: usize>([[f64; 2]; N]);

impl<const N: usize> Default for Ranges<N> {
    fn default() -> Self {
        Ranges([[-std::f64::consts::PI, std::f64::consts::PI]; N])
    }
}

/// Handles of every variable of a serial arm FMU.
pub struct ArmLayout<A: ArmKind<N>, const N: usize> {
    pub params: ArmParameters<A, N>,
    q0: [ParamRef; N],
    qd0: [ParamRef; N],
    tau: [InputRef; N],
    q: [OutputRef; N],
    qd: [OutputRef; N],
    qdd: [OutputRef; N],
    ee_p: [OutputRef; 3],
    ee_quat: [OutputRef; 4],
    ee_r: [OutputRef; 9],
    ee_rpy: [OutputRef; 3],
    ee_v: [OutputRef; 3],
    ee_w: [OutputRef; 3],
    manipulability: OutputRef,
    energy: EnergyOutputs,
    power: OutputRef,
    /// `joint[i].q_min`, `joint[i].q_max`.
    range: ParamTable<Ranges<N>>,
    stops: StopParams,
}

/// The serial-arm model: chain (immutable), workspaces in f64 (simulation) and in dual
/// numbers (exact directional derivatives), initial state.
pub struct SerialArm<A: ArmKind<N>, const N: usize> {
    chain: SerialChain<N>,
    data: ChainData<N>,
    dual: ChainData<N, Dual64>,
    l: &'static ArmLayout<A, N>,
    q0: SVector<f64, N>,
    qd0: SVector<f64, N>,
    /// The joint-range stops (stiffness 0: none).
    stops: [EndStops; N],
    _arm: PhantomData<A>,
}

/// Determinant by Gaussian elimination with partial pivoting (nalgebra's needs bounds a
/// const-generic N cannot name).
fn determinant<T: Real, const N: usize>(mut m: SMatrix<T, N, N>) -> T {
    let mut det = T::one();
    for c in 0..N {
        // The last of equal pivots wins (as `Iterator::max_by`).
        let p = (c..N)
            .reduce(|best, r| {
                if m[(r, c)].abs() >= m[(best, c)].abs() {
                    r
                } else {
                    best
                }
            })
            .unwrap_or(c);
        if m[(p, c)] == T::zero() {
            return T::zero();
        }
        if p != c {
            m.swap_rows(p, c);
            det = -det;
        }
        det *= m[(c, c)];
        for r in c + 1..N {
            let f = m[(r, c)] / m[(c, c)];
            for k in c..N {
                let t = f * m[(c, k)];
                m[(r, k)] -= t;
            }
        }
    }
    det
}

fn split<T: Real, const N: usize>(x: &[T]) -> (SVector<T, N>, SVector<T, N>) {
    (
        SVector::from_fn(|i, _| x[i]),
        SVector::from_fn(|i, _| x[N + i]),
    )
}

/// The equations of a serial arm, generic in the scalar: `f64` for simulation, dual numbers
/// for exact directional derivatives (the parameters stay f64 constants).
struct Equations<'a, A: ArmKind<N>, const N: usize> {
    chain: &'a SerialChain<N>,
    l: &'a ArmLayout<A, N>,
    stops: &'a [EndStops; N],
}

impl<A: ArmKind<N>, const N: usize> Equations<'_, A, N> {
    fn torques<T: Real>(&self, u: &[T]) -> SVector<T, N> {
        SVector::from_fn(|i, _| u[self.l.tau[i].0])
    }

    /// The torques of the range stops at (q, qd), and the power their dampers dissipate.
    fn stop_torques<T: Real>(&self, q: &SVector<T, N>, qd: &SVector<T, N>) -> (SVector<T, N>, T) {
        if self.stops[0].stiffness == 0.0 {
            return (SVector::zeros(), T::zero());
        }
        let t = SVector::from_fn(|i, _| self.stops[i].force(q[i], qd[i]));
        let p = (0..N).fold(T::zero(), |p, i| p + self.stops[i].dissipation(q[i], qd[i]));
        (t, p)
    }

    /// `dx = f(x, u)`: q' = qd, qd' = ABA(q, qd, tau + stops), the two energy integrals.
    fn derivatives<T: Real>(
        &self,
        data: &mut ChainData<N, T>,
        x: &[T],
        u: &[T],
        dx: &mut [T],
    ) -> Result<(), String> {
        let (q, qd) = split::<T, N>(x);
        let tau = self.torques(u);
        let (stop, stop_loss) = self.stop_torques(&q, &qd);
        let qdd = self
            .chain
            .aba(&q, &qd, &(tau + stop), data)
            .map_err(|e| e.to_string())?;
        dx[..N].copy_from_slice(qd.as_slice());
        dx[N..2 * N].copy_from_slice(qdd.as_slice());
        dx[2 * N] = self.chain.friction_torques(&qd).dot(&qd) + stop_loss;
        dx[2 * N + 1] = tau.dot(&qd);
        Ok(())
    }

    /// `y = g(x, u)`, every output in declaration order.
    fn outputs<T: Real>(
        &self,
        data: &mut ChainData<N, T>,
        x: &[T],
        u: &[T],
        y: &mut [T],
    ) -> Result<(), String> {
        let l = self.l;
        let (q, qd) = split::<T, N>(x);
        let tau = self.torques(u);
        let (stop, _) = self.stop_torques(&q, &qd);
        let qdd = self
            .chain
            .aba(&q, &qd, &(tau + stop), data)
            .map_err(|e| e.to_string())?;
        // One kinematics pass serves the pose, Jacobian, twist and both energies below
        // (each used to run its own: four passes per output evaluation).
        self.chain.forward_kinematics(&q, data);
        let jac: SMatrix<T, 6, N> = self.chain.jacobian_from_kinematics(data);
        let tool = *data.tool();
        let (v, w) = self.chain.tool_twist_from_kinematics(&qd, data);
        for i in 0..N {
            y[l.q[i].0] = q[i];
            y[l.qd[i].0] = qd[i];
            y[l.qdd[i].0] = qdd[i];
        }
        let rot: Matrix3<T> = tool.rot;
        for i in 0..3 {
            y[l.ee_p[i].0] = tool.pos[i];
            y[l.ee_v[i].0] = v[i];
            y[l.ee_w[i].0] = w[i];
            for c in 0..3 {
                y[l.ee_r[3 * i + c].0] = rot[(i, c)];
            }
        }
        for (k, val) in super::quaternion_wxyz(&rot).into_iter().enumerate() {
            y[l.ee_quat[k].0] = val;
        }
        let r3 = Rotation3::from_matrix_unchecked(rot);
        let (roll, pitch, yaw) = r3.euler_angles();
        y[l.ee_rpy[0].0] = roll;
        y[l.ee_rpy[1].0] = pitch;
        y[l.ee_rpy[2].0] = yaw;
        let jtj = jac.transpose() * jac;
        // max(det, 0), NaN included (as f64::max).
        let det = determinant(jtj);
        let det = if det > T::zero() { det } else { T::zero() };
        y[l.manipulability.0] = det.sqrt();
        y[l.energy.kinetic.0] = self.chain.kinetic_energy_from_kinematics(&qd, data);
        let springs = (0..N).fold(T::zero(), |e, i| e + self.stops[i].potential(q[i]));
        y[l.energy.potential.0] = self.chain.potential_energy_from_kinematics(data) + springs;
        y[l.energy.dissipated.0] = x[2 * N];
        y[l.energy.input.0] = x[2 * N + 1];
        y[l.power.0] = tau.dot(&qd);
        Ok(())
    }
}

impl<A: ArmKind<N>, const N: usize> SerialArm<A, N> {
    /// The equations and the two workspaces, borrowed apart.
    fn parts(
        &mut self,
    ) -> (
        Equations<'_, A, N>,
        &mut ChainData<N>,
        &mut ChainData<N, Dual64>,
    ) {
        let eq = Equations {
            chain: &self.chain,
            l: self.l,
            stops: &self.stops,
        };
        (eq, &mut self.data, &mut self.dual)
    }

    /// Inverse dynamics at the current chain parameters (for controllers and tests).
    pub fn chain(&self) -> &SerialChain<N> {
        &self.chain
    }
}

impl<A: ArmKind<N>, const N: usize> Model for SerialArm<A, N> {
    type Config = ();
    type Layout = ArmLayout<A, N>;

    fn declare(_: &(), b: &mut InterfaceBuilder) -> Self::Layout {
        let params = ArmParameters::declare(b);
        let (q0, qd0) = initial_joint_state(b);
        let tau: [InputRef; N] = joint_array(
            b,
            "tau",
            "motor torque at joint {}",
            Quantity::Torque,
            |_, d| d.input(),
        );
        // The state vector [q, qd, E_dissipated, W_input] for Model Exchange, with the true
        // structure of f: q' = qd, qd' = ABA(q, qd, tau), E' = friction(qd)·qd, W' = tau·qd.
        let sq = super::states(b, "q", N, "joint angle", "rad", "rad/s");
        let sqd = super::states(b, "qd", N, "joint rate", "rad/s", "rad/s2");
        let sx: Vec<StateRef> = sq.iter().chain(&sqd).copied().collect();
        // Joint 1 of every arm turns about the world vertical (DH z0), the axis of gravity:
        // M, C, g and friction are invariant under q1, which enters world-frame poses and
        // twists — and the stop torque of joint 1, so the accelerations list it too.
        // tests/me_abi.rs checks each declared (in)dependence on the binary.
        let invariant: Vec<StateRef> = sx.iter().copied().filter(|s| *s != sq[0]).collect();
        for i in 0..N {
            b.derivative_depends(sq[i], &[sqd[i]], &[]);
            b.derivative_depends(sqd[i], &sx, &tau);
        }
        // Joint friction is a function of each joint's own rate, the stops' dampers of its
        // angle and rate.
        let [s_diss, s_work] = super::energy_states(b, &sx, &sqd, &tau);
        let q = joint_array(b, "q", "angle of joint {}", Quantity::Angle, |i, d| {
            d.of_states(&[sq[i]]).output()
        });
        let qd = joint_array(
            b,
            "qd",
            "rate of joint {}",
            Quantity::AngularVelocity,
            |i, d| d.of_states(&[sqd[i]]).output(),
        );
        let qdd = joint_array(
            b,
            "qdd",
            "acceleration of joint {}",
            Quantity::AngularAcceleration,
            |_, d| d.of_states(&sx).output_fed_by(&tau),
        );
        let ee_p = components(
            b,
            "ee.p",
            "end-effector position {} (world)",
            XYZ,
            |_, d| d.unit("m").of_states(&sq).output(),
        );
        let ee_quat = components(
            b,
            "ee.quat",
            "end-effector orientation quaternion {} (w >= 0)",
            WXYZ,
            |_, d| d.unit("1").of_states(&sq).output(),
        );
        let ee_r = std::array::from_fn(|k| {
            let (r, c) = (k / 3 + 1, k % 3 + 1);
            b.real(
                format!("ee.R[{r},{c}]"),
                format!("end-effector rotation matrix, row {r} column {c} (world from tool)"),
            )
            .unit("1")
            .of_states(&sq)
            .output()
        });
        let ee_rpy = components(
            b,
            "ee.rpy",
            "end-effector {}, R = Rz(yaw) Ry(pitch) Rx(roll)",
            RPY,
            |_, d| d.angle().of_states(&sq).output(),
        );
        let ee_v = components(
            b,
            "ee.v",
            "end-effector linear velocity {} (world)",
            XYZ,
            |_, d| d.unit("m/s").of_states(&sx).output(),
        );
        let ee_w = components(
            b,
            "ee.w",
            "end-effector angular velocity {} (world)",
            XYZ,
            |_, d| d.unit("rad/s").of_states(&sx).output(),
        );
        let manipulability = b
            .real(
                "manipulability",
                "Yoshikawa measure sqrt(det(J^T J)) of the geometric Jacobian: 0 at a singularity",
            )
            .of_states(&invariant[..N - 1])
            .output();
        let energy = EnergyOutputs::declare(
            b,
            EnergyStates {
                kinetic: &invariant,
                // Gravity's potential is invariant under q1, the stop springs' is not.
                potential: &sq,
                dissipated: s_diss,
                input: s_work,
            },
        );
        let power = b
            .real("power.input", "power of the joint torques, sum tau_i qd_i")
            .unit("W")
            .of_states(&sqd)
            .output_fed_by(&tau);
        // Declared last, so that every other variable keeps its value reference.
        let mut range = ParamTable::<Ranges<N>>::new();
        for i in 0..N {
            for (k, (name, what)) in [("q_min", "lower end"), ("q_max", "upper end")]
                .into_iter()
                .enumerate()
            {
                range.real(
                    b,
                    &format!("joint[{}].{name}", i + 1),
                    &format!(
                        "{what} of the range of joint {} (the stops act beyond it)",
                        i + 1
                    ),
                    kind::angle,
                    move |r| &mut r.0[i][k],
                );
            }
        }
        let stops = StopParams::declare(
            b,
            "stop.",
            "the joints",
            "[joint[i].q_min, joint[i].q_max]; off by default",
            StopKind::Rotational,
            (0.0, 0.0),
        );
        ArmLayout {
            params,
            q0,
            qd0,
            tau,
            q,
            qd,
            qdd,
            ee_p,
            ee_quat,
            ee_r,
            ee_rpy,
            ee_v,
            ee_w,
            manipulability,
            energy,
            power,
            range,
            stops,
        }
    }

    fn build(_: &'static (), l: &'static Self::Layout, p: &Parameters) -> Result<Self, String> {
        let chain = l.params.chain(p)?;
        let (stiffness, damping) = l.stops.values(p);
        let mut stops = [EndStops {
            lower: 0.0,
            upper: 0.0,
            stiffness,
            damping,
        }; N];
        let range = l.range.values(p);
        for (i, s) in stops.iter_mut().enumerate() {
            [s.lower, s.upper] = range.0[i];
            if s.lower >= s.upper || s.lower.is_nan() || s.upper.is_nan() {
                return Err(format!(
                    "joint[{0}].q_min = {1} must be below joint[{0}].q_max = {2}",
                    i + 1,
                    s.lower,
                    s.upper
                ));
            }
        }
        Ok(SerialArm {
            chain,
            data: ChainData::new(),
            dual: ChainData::new(),
            l,
            q0: SVector::from_fn(|i, _| p.real(l.q0[i])),
            qd0: SVector::from_fn(|i, _| p.real(l.qd0[i])),
            stops,
            _arm: PhantomData,
        })
    }

    fn state_len(&self) -> usize {
        2 * N + 2
    }

    fn initial_state(&mut self, x: &mut [f64]) -> Result<(), String> {
        x[..N].copy_from_slice(self.q0.as_slice());
        x[N..2 * N].copy_from_slice(self.qd0.as_slice());
        x[2 * N] = 0.0;
        x[2 * N + 1] = 0.0;
        Ok(())
    }

    #[inline]
    fn derivatives(&mut self, _t: f64, x: &[f64], u: &[f64], dx: &mut [f64]) -> Result<(), String> {
        let (eq, data, _) = self.parts();
        eq.derivatives(data, x, u, dx)
    }

    fn outputs(&mut self, _t: f64, x: &[f64], u: &[f64], y: &mut [f64]) -> Result<(), String> {
        let (eq, data, _) = self.parts();
        eq.outputs(data, x, u, y)
    }

    fn provides_directional_derivative(_: &()) -> bool {
        true
    }

    fn dual_equations(
        &mut self,
        _t: f64,
        x: &[Dual64],
        u: &[Dual64],
        dx: &mut [Dual64],
        dy: &mut [Dual64],
    ) -> Result<(), String> {
        let (eq, _, data) = self.parts();
        eq.derivatives(data, x, u, dx)?;
        eq.outputs(data, x, u, dy)
    }

    fn sketch(&mut self, x: &[f64]) -> Sketch {
        let (q, _) = split::<f64, N>(x);
        self.chain.forward_kinematics(&q, &mut self.data);
        let mut line = vec![[0.0; 3]];
        for i in 1..=N {
            if let Some(f) = self.data.frame(i) {
                line.push(f.pos.into());
            }
        }
        line.push(self.data.tool().pos.into());
        Sketch {
            dots: line[1..].to_vec(),
            polylines: vec![line],
        }
    }

    /// Joint cylinders along their axes, links between consecutive joint origins, the axes of
    /// the base, of every joint frame and of the tool; sizes from the arm's reach.
    fn scene(&mut self, x: &[f64]) -> Scene {
        let (q, _) = split::<f64, N>(x);
        self.chain.forward_kinematics(&q, &mut self.data);
        let mut path = vec![nalgebra::Vector3::zeros()];
        path.extend((0..N).filter_map(|i| self.data.joint_frame(i).map(|f| f.pos)));
        path.push(self.data.tool().pos);
        // Distances between joint origins are fixed by the DH table: the same segments are
        // skipped (zero length) at every state, so the parts stay the same.
        let reach: f64 = path.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
        let reach = reach.max(1e-3);
        let mut scene = Scene::default();
        for w in path.windows(2) {
            if (w[1] - w[0]).norm() > 1e-6 * reach {
                scene
                    .parts
                    .push(Part::rod(w[0], w[1], 0.025 * reach, colors::LINK));
            }
        }
        let identity = nalgebra::Matrix3::identity();
        scene.parts.push(Part::placed(
            crate::cosim::Shape::Cylinder,
            nalgebra::Vector3::new(0.0, 0.0, -0.02 * reach),
            &identity,
            [0.25 * reach, 0.25 * reach, 0.04 * reach],
            colors::BASE,
        ));
        scene.parts.push(Part::axes(
            nalgebra::Vector3::zeros(),
            &identity,
            0.15 * reach,
        ));
        for i in 0..N {
            if let Some(f) = self.data.joint_frame(i) {
                let axis = f.rot.column(2).into_owned();
                scene
                    .parts
                    .push(Part::joint(f.pos, axis, 0.035 * reach, 0.09 * reach));
                scene.parts.push(Part::axes(f.pos, &f.rot, 0.08 * reach));
            }
        }
        let tool = *self.data.tool();
        scene
            .parts
            .push(Part::sphere(tool.pos, 0.03 * reach, colors::TOOL));
        scene
            .parts
            .push(Part::axes(tool.pos, &tool.rot, 0.12 * reach));
        scene
    }

    fn scene_outputs(&self) -> Vec<usize> {
        self.l.q.iter().map(|r| r.0).collect()
    }

    fn state_from_outputs(&mut self, y: &[f64], x: &mut [f64]) -> Result<(), String> {
        for (i, r) in self.l.q.iter().enumerate() {
            x[i] = y[r.0];
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cosim::interface::Slot;
    use crate::cosim::Described;
    use crate::models::zoro1::Zoro1;

    /// `outputs` runs one kinematics pass for pose, Jacobian, twist and energies; it must give
    /// bit for bit what the chain's self-contained functions give, each running its own pass.
    #[test]
    fn outputs_with_one_kinematics_pass_equal_the_separate_chain_functions() {
        let d: &'static Described<Zoro1> =
            Box::leak(Box::new(Described::new((), "Zoro1", "Zoro1", "test")));
        let values = d.interface.start_values();
        let p = Parameters {
            real: &values.real,
            int: &values.int,
            boolean: &values.boolean,
        };
        let mut m = Zoro1::build(&d.config, &d.layout, &p).unwrap();
        let l = &d.layout;
        let mut y = vec![0.0; d.interface.n_outputs];
        let mut u = vec![0.0; d.interface.n_inputs];
        let out = |name: &str, y: &[f64]| {
            let vr = d.interface.value_reference(name).unwrap();
            match d.interface.variables[vr as usize].slot {
                Slot::Output(k) => y[k],
                s => panic!("{name} is {s:?}"),
            }
        };
        for k in 0..20 {
            let x: Vec<f64> = (0..14)
                .map(|i| ((7 * k + 3 * i) as f64 * 0.731).sin() * 2.0)
                .collect();
            for (i, ui) in u.iter_mut().enumerate() {
                *ui = (k as f64 - i as f64) * 0.3;
            }
            m.outputs(0.0, &x, &u, &mut y).unwrap();
            let (q, qd) = split::<f64, 6>(&x);
            let tau = SVector::<f64, 6>::from_fn(|i, _| u[l.tau[i].0]);
            let chain = m.chain();
            let mut data = ChainData::new();
            let jac = chain.jacobian(&q, &mut data);
            let tool = *data.tool();
            let (v, w) = chain.tool_twist(&q, &qd, &mut data);
            let qdd = chain.aba(&q, &qd, &tau, &mut data).unwrap();
            for i in 0..3 {
                assert_eq!(out(&format!("ee.p[{}]", i + 1), &y), tool.pos[i]);
                assert_eq!(out(&format!("ee.v[{}]", i + 1), &y), v[i]);
                assert_eq!(out(&format!("ee.w[{}]", i + 1), &y), w[i]);
                for c in 0..3 {
                    assert_eq!(
                        out(&format!("ee.R[{},{}]", i + 1, c + 1), &y),
                        tool.rot[(i, c)]
                    );
                }
            }
            for i in 0..6 {
                assert_eq!(out(&format!("qdd[{}]", i + 1), &y), qdd[i]);
            }
            let manip = determinant(jac.transpose() * jac).max(0.0).sqrt();
            assert_eq!(out("manipulability", &y), manip);
            assert_eq!(
                out("energy.kinetic", &y),
                chain.kinetic_energy(&q, &qd, &mut data)
            );
            assert_eq!(
                out("energy.potential", &y),
                chain.potential_energy(&q, &mut data)
            );
        }
    }
}
