//! Quasi-static axial and torsional modes (opt-in): their own inertia neglected, their
//! stiffness kept, so that the deflection follows the load.
//!
//! The modal coordinates δ_s of the chosen kinds keep no rate (δ̇_s = δ̈_s = 0 in the
//! equations) and are solved each evaluation from their rows of Korayem & Shafei's
//! I(Θ) u̇ = Re (eq. 54) with u̇_s = 0: the inertial and gravity load of the rest of the
//! motion, [I(Θ)]_sd u̇_d + h_s(Θ, u), balances K_ss δ_s (static condensation of the fast
//! modes, the singular-perturbation limit of a stiff mode). The dynamic rows
//! [I(Θ)]_dd u̇_d = Re_d keep the geometry of the deflected links. Kelvin–Voigt damping
//! K_v δ̇_s is dropped with the rate: relative to the stiffness it is ω τ_KV, with the
//! retardation time τ_KV = K_v/E (1.8e-9 s for the default aluminium) and ω the frequency of
//! the load (the rigid and bending motion, below 2 kHz): below 2e-5 of the elastic force.
//!
//! The two sets are coupled through the geometry (δ_s lengthens and twists the links), so
//! the solution is a fixed point, found from δ_s = 0 at every evaluation by the Newton-like
//! iteration δ_s ← δ_s − K_ss⁻¹ r_s(δ_s) (r_s the residual of the s rows): K_ss is the
//! exact derivative of the elastic part; what is left, the change of the links' geometry
//! and inertia with δ_s, contracts by 2e-5 to 1.2e-3 a pass on MobileFlex3 (measured), so
//! two passes suffice ([`PASSES`]). Starting from zero every time keeps an
//! evaluation a pure function of the state (FMU states restore bit for bit).

use super::gibbs_appell::cholesky_solve_in_place;
use super::link_modes::ModeKind;
use super::mobile_manipulator::{cst, FlexScalar};
use super::{FlexError, MobileManipulator, Workspace};
use nalgebra::{DMatrix, DVector, Scalar};

/// Passes of the fixed-point iteration, always: a fixed cost and a smooth right-hand side
/// (a pass count that varied with the state would make it jump). Measured on MobileFlex3
/// (`tests/real_time.rs`): the first correction (from δ_s = 0) is the whole deflection
/// (1e-5 at rest, 7e-5 in motion), the second 2e-5 of it at rest and 1.2e-3 in motion (the
/// centrifugal load's dependence on δ_s), the third 1e-6, then rounding. With two passes the
/// accelerations see δ_s to 1.2e-3 of itself (≈ 1e-7) and the outputs get the corrected δ_s
/// (to 1e-6 of itself). Against the fixed point converged to 1e-10, the bench's motion of
/// MobileFlex3 (dopri45 rel 1e-10) differs by 3e-9 m at 0.3 s and 6e-6 m at 1 s, where the
/// arm whips at several rad/s: far below the quasi-static model's own error (the tests).
pub const PASSES: usize = 2;

/// Above this fraction of the largest |δ_s| the last correction means the load changes too
/// fast, or the modes are too soft, for a quasi-static treatment: the evaluation fails.
const VALIDITY: f64 = 0.1;

/// Which coordinates are quasi-static, the factor of their stiffness, and the scratch of
/// one evaluation (allocated once by [`QuasiStatic::new`]), in the scalar T: f64, or dual
/// numbers ([`QuasiStatic::in_scalar`]) for the exact directional derivative of the two
/// passes.
#[derive(Clone, Debug)]
pub struct QuasiStatic<T: Scalar = f64> {
    /// Indices in Θ (and in the quasi-velocities) of the quasi-static modal coordinates.
    coords: Vec<usize>,
    /// Indices of the quasi-velocities that stay dynamic.
    dynamic: Vec<usize>,
    /// K_ss⁻¹ (a few coordinates: a dense inverse).
    compliance: DMatrix<T>,
    theta: Vec<T>,
    u: Vec<T>,
    q_in: Vec<T>,
    bias: DVector<T>,
    reduced: DMatrix<T>,
    accel: DVector<T>,
    residual: DVector<T>,
    step: DVector<T>,
    /// Passes of the last evaluation.
    iterations: usize,
}

impl QuasiStatic<f64> {
    /// The modes of the given kinds become quasi-static; `None` when the model has none.
    pub fn new(mm: &MobileManipulator, kinds: &[ModeKind]) -> Result<Option<Self>, FlexError> {
        let lay = mm.layout();
        let mut coords = Vec::new();
        for lm in mm.links() {
            for (j, mode) in lm.modes().iter().enumerate() {
                if kinds.contains(&mode.kind()) {
                    coords.push(lm.offset() + 1 + j);
                }
            }
        }
        if coords.is_empty() {
            return Ok(None);
        }
        let dynamic: Vec<usize> = (0..lay.quasi).filter(|i| !coords.contains(i)).collect();
        // K_ss: the links' stiffness blocks restricted to the quasi-static coordinates
        // (no stiffness couples two links).
        let ns = coords.len();
        let mut k = DMatrix::<f64>::zeros(ns, ns);
        for (a, &i) in coords.iter().enumerate() {
            for (b, &j) in coords.iter().enumerate() {
                if let Some(lm) = mm
                    .links()
                    .iter()
                    .find(|lm| i > lm.offset() && i <= lm.offset() + lm.modes().len())
                {
                    let o = lm.offset() + 1;
                    if j >= o && j < o + lm.modes().len() {
                        k[(a, b)] = lm.integrals().stiffness[(i - o, j - o)];
                    }
                }
            }
        }
        let compliance = k.cholesky().map(|c| c.inverse()).ok_or_else(|| {
            FlexError::InvalidParameter(
                "the quasi-static modes' stiffness is not positive definite".into(),
            )
        })?;
        let nd = dynamic.len();
        Ok(Some(Self {
            coords,
            dynamic,
            compliance,
            theta: vec![0.0; lay.theta],
            u: vec![0.0; lay.quasi],
            q_in: vec![0.0; lay.quasi],
            bias: DVector::zeros(lay.quasi),
            reduced: DMatrix::zeros(nd, nd),
            accel: DVector::zeros(nd),
            residual: DVector::zeros(ns),
            step: DVector::zeros(ns),
            iterations: 0,
        }))
    }

    /// The same quasi-static coordinates with the scratch in another scalar.
    pub fn in_scalar<T: FlexScalar>(&self) -> QuasiStatic<T> {
        let v = |x: &[f64]| x.iter().map(|&a| cst::<T>(a)).collect::<Vec<T>>();
        QuasiStatic {
            coords: self.coords.clone(),
            dynamic: self.dynamic.clone(),
            compliance: self.compliance.map(cst::<T>),
            theta: v(&self.theta),
            u: v(&self.u),
            q_in: v(&self.q_in),
            bias: self.bias.map(cst::<T>),
            reduced: self.reduced.map(cst::<T>),
            accel: self.accel.map(cst::<T>),
            residual: self.residual.map(cst::<T>),
            step: self.step.map(cst::<T>),
            iterations: 0,
        }
    }
}

impl<T: FlexScalar> QuasiStatic<T> {
    /// Indices in Θ of the quasi-static coordinates.
    pub fn coords(&self) -> &[usize] {
        &self.coords
    }

    /// Passes the last evaluation took.
    pub fn iterations(&self) -> usize {
        self.iterations
    }

    /// Θ of the last evaluation, the quasi-static δ_s solved.
    pub fn theta(&self) -> &[T] {
        &self.theta
    }

    /// Quasi-velocities of the last evaluation (the quasi-static rates are zero).
    pub fn u(&self) -> &[T] {
        &self.u
    }

    /// Time derivative of the full state x ([`super::StateLayout`]): that of
    /// [`MobileManipulator::derivatives`] with the quasi-static coordinates solved, their
    /// rates and accelerations zero (x's δ_s and δ̇_s are ignored).
    #[allow(clippy::too_many_arguments)] // the inputs of `MobileManipulator::derivatives`
    pub fn derivatives(
        &mut self,
        mm: &MobileManipulator,
        ws: &mut Workspace<T>,
        x: &[T],
        tau_joints: &[T],
        tau_r: T,
        tau_l: T,
        dx: &mut [T],
    ) -> Result<(), FlexError> {
        let l = mm.layout();
        for (name, v) in [("x", x.len()), ("dx", dx.len())] {
            if v != l.len {
                return Err(FlexError::Dimension(format!(
                    "{name} has length {v} but must have length {}",
                    l.len
                )));
            }
        }
        if let Some(i) = x.iter().position(|v| !v.value().is_finite()) {
            return Err(FlexError::NonFinite(format!("x[{i}] = {}", x[i].value())));
        }
        if tau_joints.len() != mm.links().len() {
            return Err(FlexError::Dimension(format!(
                "tau_joints has length {} but must have length {}",
                tau_joints.len(),
                mm.links().len()
            )));
        }
        for (name, v) in [
            ("tau_joints", tau_joints),
            ("tau_r, tau_l", &[tau_r, tau_l]),
        ] {
            if let Some(i) = v.iter().position(|v| !v.value().is_finite()) {
                return Err(FlexError::NonFinite(format!(
                    "{name}[{i}] = {}",
                    v[i].value()
                )));
            }
        }
        mm.input_forces_in(tau_joints, tau_r, tau_l, &mut self.q_in);
        mm.position_rates(x, dx);
        for &i in &self.coords {
            dx[i] = T::zero();
        }
        let q_in = std::mem::take(&mut self.q_in);
        let res = self.quasi_accelerations(mm, ws, x, &q_in, &mut dx[l.velocities..]);
        self.q_in = q_in;
        res
    }

    /// x with the quasi-static coordinates of the last evaluation: δ_s solved, δ̇_s = 0.
    pub fn resolved_state(&self, mm: &MobileManipulator, x: &[T], out: &mut [T]) {
        let l = mm.layout();
        out.copy_from_slice(x);
        for &i in &self.coords {
            out[i] = self.theta[i];
            out[l.velocities + i] = T::zero();
        }
    }

    /// Solves δ_s and the quasi-accelerations u̇ (zero for the quasi-static coordinates) at
    /// (Θ, u) of the full state x (its δ_s and δ̇_s are ignored) under the generalised
    /// input forces `q_in` ([`MobileManipulator::input_forces`]).
    pub fn quasi_accelerations(
        &mut self,
        mm: &MobileManipulator,
        ws: &mut Workspace<T>,
        x: &[T],
        q_in: &[T],
        udot: &mut [T],
    ) -> Result<(), FlexError> {
        let lay = mm.layout();
        let kernel = T::kernel(mm);
        self.theta.copy_from_slice(&x[..lay.theta]);
        self.u
            .copy_from_slice(&x[lay.velocities..lay.velocities + lay.quasi]);
        for &i in &self.coords {
            self.theta[i] = T::zero();
            self.u[i] = T::zero();
        }
        for pass in 1..=PASSES {
            kernel.configure(ws, &self.theta);
            kernel.bias_terms(ws, &self.theta, &self.u, &mut self.bias);
            kernel.build_inertia(ws);
            // Dynamic rows: I_dd u̇_d = Q_d − bias_d.
            for (a, &i) in self.dynamic.iter().enumerate() {
                self.accel[a] = q_in[i] - self.bias[i];
                for (b, &j) in self.dynamic.iter().enumerate() {
                    self.reduced[(a, b)] = ws.inertia[(i, j)];
                }
            }
            cholesky_solve_in_place(&mut self.reduced, &mut self.accel)?;
            // Residual of the quasi-static rows, r_s = I_sd u̇_d + bias_s − Q_s, and the
            // correction K_ss⁻¹ r_s.
            for (a, &i) in self.coords.iter().enumerate() {
                let mut r = self.bias[i] - q_in[i];
                for (b, &j) in self.dynamic.iter().enumerate() {
                    r += ws.inertia[(i, j)] * self.accel[b];
                }
                self.residual[a] = r;
            }
            self.step
                .gemv(T::one(), &self.compliance, &self.residual, T::zero());
            // The checks choose no branch of the equations: on the value alone.
            let mut largest: f64 = 0.0;
            let mut change: f64 = 0.0;
            for (a, &i) in self.coords.iter().enumerate() {
                self.theta[i] -= self.step[a];
                largest = largest.max(self.theta[i].value().abs());
                change = change.max(self.step[a].value().abs());
            }
            if !(change.is_finite() && largest.is_finite()) {
                return Err(FlexError::NonFinite(format!(
                    "quasi-static deflection, pass {pass}: correction {change}"
                )));
            }
            if pass == PASSES && change > VALIDITY * largest {
                return Err(FlexError::ModeSolve(format!(
                    "the quasi-static axial/torsional deflection did not settle: its correction \
                     after {PASSES} passes is {:.2} of it (a load too fast or modes too soft for \
                     model.quasi_static_axial_torsion)",
                    change / largest
                )));
            }
        }
        // The outputs (theta) carry the last correction; the accelerations saw the deflection
        // before it.
        for (a, &i) in self.dynamic.iter().enumerate() {
            udot[i] = self.accel[a];
        }
        for &i in &self.coords {
            udot[i] = T::zero();
        }
        self.iterations = PASSES;
        Ok(())
    }
}
