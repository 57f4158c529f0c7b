//! Joint-space computed-torque control of a serial chain, the parallel-manipulator paper, eqs. (50)–(52).
//!
//! With the inverse dynamic model Γ = A(q) q̈ + h(q, q̇) (eq. 50) and estimates Â, ĥ built from
//! the controller's own parameters, the control Γ = Â u + ĥ (eq. 51) with the PD +
//! feed-forward auxiliary acceleration
//!
//! ```text
//!   u = q̈_ref + Kd (q̇_ref − q̇) + Kp (q_ref − q)
//! ```
//!
//! turns the closed loop into q̈ = A⁻¹Â u + A⁻¹(ĥ − h) (eq. 52): for exact estimates the error
//! obeys ë + Kd ė + Kp e = 0 on every joint, decoupled and linear. Â u + ĥ is exactly the
//! recursive Newton–Euler inverse dynamics evaluated at (q, q̇, u), so the law costs one
//! O(N) RNEA pass and never forms Â.

use super::{require, InvalidParameter};
use crate::dynamics::serial_chain::{ChainData, SerialChain};
use crate::dynamics::spatial::{cst, Real};
use nalgebra::SVector;

/// Gains (1/s², 1/s) and the optional torque limits of the computed-torque law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ComputedTorque<const N: usize> {
    kp: SVector<f64, N>,
    kd: SVector<f64, N>,
    tau_max: Option<SVector<f64, N>>,
}

/// The state and reference a controller evaluates at one instant (f64, or dual numbers for
/// the law's exact derivatives).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tracking<const N: usize, T: Real = f64> {
    pub q_ref: SVector<T, N>,
    pub qd_ref: SVector<T, N>,
    pub qdd_ref: SVector<T, N>,
    pub q: SVector<T, N>,
    pub qd: SVector<T, N>,
}

impl<const N: usize> ComputedTorque<N> {
    /// Rules: Kp, Kd >= 0 and finite (0 gives the pure feed-forward, i.e. inverse dynamics of
    /// the reference at the measured state); limits, when given, > 0 and finite.
    pub fn new(
        kp: [f64; N],
        kd: [f64; N],
        tau_max: Option<[f64; N]>,
    ) -> Result<Self, InvalidParameter> {
        for i in 0..N {
            require(
                || format!("kp[{}]", i + 1),
                kp[i],
                kp[i] >= 0.0,
                "must be finite and >= 0",
            )?;
            require(
                || format!("kd[{}]", i + 1),
                kd[i],
                kd[i] >= 0.0,
                "must be finite and >= 0",
            )?;
            if let Some(t) = &tau_max {
                require(
                    || format!("tau_max[{}]", i + 1),
                    t[i],
                    t[i] > 0.0,
                    "must be finite and > 0",
                )?;
            }
        }
        Ok(ComputedTorque {
            kp: kp.into(),
            kd: kd.into(),
            tau_max: tau_max.map(Into::into),
        })
    }

    /// Kp = ω², Kd = 2ω: the error dynamics of every joint has a double pole at −ω.
    pub fn critically_damped_gains(omega: f64) -> ([f64; N], [f64; N]) {
        ([omega * omega; N], [2.0 * omega; N])
    }

    /// The auxiliary acceleration u = q̈_ref + Kd ė + Kp e.
    /// The gains are constants: in dual numbers their ε parts are 0.
    pub fn acceleration<T: Real>(&self, x: &Tracking<N, T>) -> SVector<T, N> {
        let kd = self.kd.map(cst::<T>);
        let kp = self.kp.map(cst::<T>);
        x.qdd_ref + kd.component_mul(&(x.qd_ref - x.qd)) + kp.component_mul(&(x.q_ref - x.q))
    }

    /// Γ = Â(q) u + ĥ(q, q̇) = RNEA(q, q̇, u) on the estimated `chain`, clamped to the limits.
    /// The clamp differentiates on its active branch: a torque on its limit is the constant
    /// limit (derivative 0), a torque inside passes its derivative through.
    pub fn torque<T: Real>(
        &self,
        chain: &SerialChain<N>,
        data: &mut ChainData<N, T>,
        x: &Tracking<N, T>,
    ) -> SVector<T, N> {
        let u = self.acceleration(x);
        let mut tau = chain.rnea(&x.q, &x.qd, &u, data);
        if let Some(lim) = &self.tau_max {
            for i in 0..N {
                // f64::clamp's branches (NaN passes through).
                let (lo, hi) = (cst::<T>(-lim[i]), cst::<T>(lim[i]));
                if tau[i] < lo {
                    tau[i] = lo;
                } else if tau[i] > hi {
                    tau[i] = hi;
                }
            }
        }
        tau
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::arms::{zoro1, zoro1_default};
    use crate::dynamics::serial_chain::test_support::Rng;

    /// Γ equals Â u + ĥ with Â from the composite-rigid-body algorithm and ĥ = RNEA(q, q̇, 0),
    /// and the exact closed loop gives q̈ = u (eq. 52 with Â = A, ĥ = h).
    #[test]
    fn law_is_mass_matrix_times_u_plus_bias_and_linearises() {
        let chain = zoro1(&zoro1_default()).unwrap();
        let mut data = ChainData::new();
        let (kp, kd) = ComputedTorque::<6>::critically_damped_gains(20.0);
        let ct = ComputedTorque::new(kp, kd, None).unwrap();
        let mut rng = Rng(41);
        for _ in 0..10 {
            let x = Tracking {
                q_ref: rng.svec(2.0),
                qd_ref: rng.svec(1.0),
                qdd_ref: rng.svec(3.0),
                q: rng.svec(2.0),
                qd: rng.svec(1.0),
            };
            let tau = ct.torque(&chain, &mut data, &x);
            let u = ct.acceleration(&x);
            let m = chain.mass_matrix(&x.q, &mut data);
            let h = chain.bias_torques(&x.q, &x.qd, &mut data);
            assert!((tau - (m * u + h)).amax() < 1e-12 * tau.amax().max(1.0));
            let qdd = chain.aba(&x.q, &x.qd, &tau, &mut data).unwrap();
            assert!((qdd - u).amax() < 1e-9 * u.amax().max(1.0));
        }
    }

    #[test]
    fn limits_clamp_and_bad_gains_are_refused() {
        let chain = zoro1(&zoro1_default()).unwrap();
        let mut data = ChainData::new();
        let ct = ComputedTorque::new(
            [1e4; 6],
            [100.0; 6],
            Some([40.0, 40.0, 20.0, 5.0, 5.0, 2.0]),
        )
        .unwrap();
        let z = SVector::<f64, 6>::zeros();
        let x = Tracking {
            q_ref: SVector::from([1.0; 6]),
            qd_ref: z,
            qdd_ref: z,
            q: z,
            qd: z,
        };
        // u = 1e4 rad/s² on every joint: the unclamped torques exceed the limits, the clamped
        // ones sit on them with the sign of the unclamped ones.
        let tau = ct.torque(&chain, &mut data, &x);
        let free = ComputedTorque::new([1e4; 6], [100.0; 6], None)
            .unwrap()
            .torque(&chain, &mut data, &x);
        let lim = [40.0, 40.0, 20.0, 5.0, 5.0, 2.0];
        let mut clamped = 0;
        for i in 0..6 {
            let want = free[i].clamp(-lim[i], lim[i]);
            assert_eq!(tau[i], want);
            clamped += usize::from(free[i].abs() > lim[i]);
        }
        assert!(
            clamped >= 4,
            "only {clamped} joints beyond their limit: {free}"
        );
        let e = ComputedTorque::<3>::new([1.0, -1.0, 1.0], [1.0; 3], None).unwrap_err();
        assert_eq!(e.to_string(), "kp[2] = -1 must be finite and >= 0");
        let e = ComputedTorque::<3>::new([1.0; 3], [1.0; 3], Some([1.0, 1.0, 0.0])).unwrap_err();
        assert_eq!(e.to_string(), "tau_max[3] = 0 must be finite and > 0");
    }
}
