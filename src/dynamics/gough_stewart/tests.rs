//! Tests against independent oracles written here: body positions computed from the
//! geometry (not from the model's code), velocities of every body by finite differences of
//! positions, kinetic and potential energy summed body by body, Lagrange's equations built
//! numerically, virtual work for statics, and a test-local RK4.

use super::*;
use nalgebra::{Matrix3, Rotation3, SVector, Vector3, Vector6};

// ---------------------------------------------------------------- random numbers
struct Rng(u64);
impl Rng {
    fn next_u64(&mut self) -> u64 {
        // splitmix64
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn uniform(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }
    fn gauss(&mut self) -> f64 {
        let u1 = self.uniform(f64::MIN_POSITIVE, 1.0);
        let u2 = self.uniform(0.0, 1.0);
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
    fn vec3(&mut self, half: f64) -> Vector3<f64> {
        Vector3::new(
            self.uniform(-half, half),
            self.uniform(-half, half),
            self.uniform(-half, half),
        )
    }
}

fn model() -> GoughStewart {
    GoughStewart::new(GoughStewartParams::default()).expect("defaults are valid")
}

/// A random pose in the workspace (±8 cm, ±10° about home) that passes the IK checks.
fn random_pose(m: &GoughStewart, rng: &mut Rng) -> Pose {
    let mut ws = GsWorkspace::new();
    loop {
        let t = Vector3::new(0.0, 0.0, HOME_HEIGHT) + rng.vec3(0.08);
        let pose = Pose::from_rpy(t, rng.vec3(0.175));
        if m.inverse_kinematics(&mut ws, &pose, &Twist::zero()).is_ok() {
            return pose;
        }
    }
}

fn random_twist(rng: &mut Rng) -> Twist {
    Twist::new(rng.vec3(0.3), rng.vec3(0.8))
}

/// 5-point central difference of a vector-valued function at 0, step h.
fn fd5<const N: usize>(h: f64, f: impl Fn(f64) -> SVector<f64, N>) -> SVector<f64, N> {
    (f(-2.0 * h) - f(-h) * 8.0 + f(h) * 8.0 - f(2.0 * h)) / (12.0 * h)
}

fn fd5s(h: f64, f: impl Fn(f64) -> f64) -> f64 {
    (f(-2.0 * h) - 8.0 * f(-h) + 8.0 * f(h) - f(2.0 * h)) / (12.0 * h)
}

// ---------------------------------------------------------------- the oracle
/// Independent description of the mechanism, from the parameters only. Configuration
/// coordinates `s = (t, φ)`: position and rotation vector about a reference orientation
/// `R0`, `R(s) = exp([φ]×) R0`. At `φ = 0`, `ṡ` is the twist `(v, ω)`.
struct Oracle {
    p: GoughStewartParams,
    a: [Vector3<f64>; 6],
    b: [Vector3<f64>; 6],
    r0: Matrix3<f64>,
}

/// Positions of everything that moves: t, R (9, column-major), then per leg the lower
/// centre, the upper centre and the leg direction.
type Config = SVector<f64, 66>;

impl Oracle {
    fn new(p: &GoughStewartParams, r0: Matrix3<f64>) -> Self {
        let a = std::array::from_fn(|i| {
            let ang = p.base_angles[i];
            Vector3::new(p.base_radius * ang.cos(), p.base_radius * ang.sin(), 0.0)
        });
        let b = std::array::from_fn(|i| {
            let ang = p.platform_angles[i];
            Vector3::new(
                p.platform_radius * ang.cos(),
                p.platform_radius * ang.sin(),
                0.0,
            )
        });
        Oracle {
            p: p.clone(),
            a,
            b,
            r0,
        }
    }

    fn rotation(&self, s: &Vector6<f64>) -> Matrix3<f64> {
        Rotation3::new(Vector3::new(s[3], s[4], s[5])).into_inner() * self.r0
    }

    fn config(&self, s: &Vector6<f64>) -> Config {
        let t = Vector3::new(s[0], s[1], s[2]);
        let rot = self.rotation(s);
        let mut c = Config::zeros();
        c.fixed_rows_mut::<3>(0).copy_from(&t);
        for k in 0..9 {
            c[3 + k] = rot[k];
        }
        for i in 0..6 {
            let tip = rot * self.b[i] + t; // B_i in the world
            let leg = tip - self.a[i];
            let u = leg / leg.norm();
            let s_b = self.a[i] + u * self.p.lower_com;
            let s_h = tip - u * self.p.upper_com;
            c.fixed_rows_mut::<3>(12 + 9 * i).copy_from(&s_b);
            c.fixed_rows_mut::<3>(15 + 9 * i).copy_from(&s_h);
            c.fixed_rows_mut::<3>(18 + 9 * i).copy_from(&u);
        }
        c
    }

    fn leg_lengths(&self, s: &Vector6<f64>) -> Vector6<f64> {
        let t = Vector3::new(s[0], s[1], s[2]);
        let rot = self.rotation(s);
        Vector6::from_fn(|i, _| (rot * self.b[i] + t - self.a[i]).norm())
    }

    /// Kinetic energy at (s, ṡ): every body velocity by differencing positions along
    /// s + σ ṡ; platform ω from Ṙ Rᵀ; leg ω = u × u̇.
    fn kinetic(&self, s: &Vector6<f64>, sd: &Vector6<f64>) -> f64 {
        let p = &self.p;
        let c = self.config(s);
        let cd = fd5(1e-3, |h| self.config(&(s + sd * h)));
        let v = cd.fixed_rows::<3>(0).into_owned();
        let rot = Matrix3::from_column_slice(&c.as_slice()[3..12]);
        let rot_dot = Matrix3::from_column_slice(&cd.as_slice()[3..12]);
        let wx = rot_dot * rot.transpose();
        let w = Vector3::new(
            0.5 * (wx[(2, 1)] - wx[(1, 2)]),
            0.5 * (wx[(0, 2)] - wx[(2, 0)]),
            0.5 * (wx[(1, 0)] - wx[(0, 1)]),
        );
        let i_p = Matrix3::new(
            p.platform_inertia[0],
            p.platform_inertia[3],
            p.platform_inertia[4],
            p.platform_inertia[3],
            p.platform_inertia[1],
            p.platform_inertia[5],
            p.platform_inertia[4],
            p.platform_inertia[5],
            p.platform_inertia[2],
        );
        let mut t = 0.5 * p.platform_mass * v.norm_squared()
            + 0.5 * w.dot(&(rot * i_p * rot.transpose() * w));
        for i in 0..6 {
            let vb = cd.fixed_rows::<3>(12 + 9 * i);
            let vh = cd.fixed_rows::<3>(15 + 9 * i);
            let u = c.fixed_rows::<3>(18 + 9 * i);
            let ud = cd.fixed_rows::<3>(18 + 9 * i);
            let w_leg = u.cross(&ud);
            t += 0.5 * p.lower_mass * vb.norm_squared()
                + 0.5 * p.upper_mass * vh.norm_squared()
                + 0.5 * (p.lower_inertia + p.upper_inertia) * w_leg.norm_squared();
        }
        t
    }

    fn potential(&self, s: &Vector6<f64>) -> f64 {
        let c = self.config(s);
        let g = self.p.g;
        let mut v = self.p.platform_mass * g * c[2];
        for i in 0..6 {
            v += self.p.lower_mass * g * c[14 + 9 * i] + self.p.upper_mass * g * c[17 + 9 * i];
        }
        v
    }

    /// Generalized forces of the leg forces, `Q_j = Σ f_i ∂q_i/∂s_j` (virtual work).
    fn generalized_forces(&self, s: &Vector6<f64>, f: &[f64; 6]) -> Vector6<f64> {
        let fv = Vector6::from_column_slice(f);
        Vector6::from_fn(|j, _| {
            let dq = fd5(1e-3, |h| {
                let mut sj = *s;
                sj[j] += h;
                self.leg_lengths(&sj)
            });
            dq.dot(&fv)
        })
    }

    fn gradient_potential(&self, s: &Vector6<f64>) -> Vector6<f64> {
        Vector6::from_fn(|j, _| {
            fd5s(1e-3, |h| {
                let mut sj = *s;
                sj[j] += h;
                self.potential(&sj)
            })
        })
    }
}

fn coords_at(pose: &Pose) -> Vector6<f64> {
    Vector6::new(
        pose.position.x,
        pose.position.y,
        pose.position.z,
        0.0,
        0.0,
        0.0,
    )
}

fn oracle_for(m: &GoughStewart, pose: &Pose) -> Oracle {
    Oracle::new(
        m.params(),
        pose.orientation.to_rotation_matrix().into_inner(),
    )
}

fn pose_error(a: &Pose, b: &Pose) -> (f64, f64) {
    (
        (a.position - b.position).norm(),
        a.orientation.angle_to(&b.orientation),
    )
}

// ---------------------------------------------------------------- construction
#[test]
fn defaults_are_valid_and_match_models_md() {
    let m = model();
    let p = m.params();
    assert_eq!(p.base_radius, 0.5);
    assert_eq!(p.platform_radius, 0.3);
    assert!((p.base_angles[3] - 135f64.to_radians()).abs() < 1e-15);
    assert!((p.platform_angles[5] - 285f64.to_radians()).abs() < 1e-15);
    assert_eq!((p.q_min, p.q_max), (0.45, 0.95));
    assert_eq!(p.g, 9.80665);
    // Home is inside the workspace, all legs equal by symmetry.
    let mut ws = GsWorkspace::new();
    let q = m.leg_lengths(&mut ws, &home_pose()).unwrap();
    for qi in q {
        assert!((qi - q[0]).abs() < 1e-15);
    }
    let (kf, k2) = (ws.condition_number(), ws.condition_number_2norm());
    println!(
        "home: q = {:.6} m, cond(J_inv): Frobenius {kf:.4}, 2-norm {k2:.4}",
        q[0]
    );
    assert!(k2 <= kf && kf <= 6.0 * k2 && kf < 20.0);
}

#[test]
fn invalid_parameters_are_rejected_with_name_value_and_rule() {
    let bad = |f: &dyn Fn(&mut GoughStewartParams)| {
        let mut p = GoughStewartParams::default();
        f(&mut p);
        GoughStewart::new(p).unwrap_err().to_string()
    };
    assert_eq!(
        bad(&|p| p.platform_mass = -1.0),
        "platform.mass = -1 must be finite and > 0"
    );
    assert!(bad(&|p| p.base_radius = 0.0).starts_with("base.radius = 0"));
    assert!(bad(&|p| p.upper_mass = f64::NAN).starts_with("leg.upper.mass = NaN"));
    assert!(bad(&|p| p.q_max = 0.4).starts_with("leg.q_max = 0.4 must be finite and > leg.q_min"));
    assert!(bad(&|p| p.lower_inertia = -0.1).starts_with("leg.lower.inertia = -0.1"));
    assert!(
        bad(&|p| p.platform_inertia = [1.0, 1.0, 1.0, 2.0, 0.0, 0.0])
            .contains("positive semi-definite")
    );
    assert!(bad(&|p| p.base_angles[4] = p.base_angles[1]).starts_with("base.angle[5]"));
    assert!(bad(&|p| p.platform_angles[2] = f64::INFINITY).starts_with("platform.angle[3] = inf"));
    assert!(bad(&|p| p.g = f64::NAN).starts_with("g = NaN"));
}

// ---------------------------------------------------------------- kinematics
#[test]
fn inverse_kinematics_rates_match_finite_differences() {
    let m = model();
    let mut rng = Rng(11);
    let mut ws = GsWorkspace::new();
    let mut worst: f64 = 0.0;
    for _ in 0..50 {
        let pose = random_pose(&m, &mut rng);
        let tw = random_twist(&mut rng);
        m.inverse_kinematics(&mut ws, &pose, &tw).unwrap();
        let o = oracle_for(&m, &pose);
        let s = coords_at(&pose);
        let sd = tw.to_vector();
        let qd_fd = fd5(1e-4, |h| o.leg_lengths(&(s + sd * h)));
        let c_fd = fd5(1e-4, |h| o.config(&(s + sd * h)));
        let c = o.config(&s);
        let qv = o.leg_lengths(&s);
        let jq = ws.jacobian_inverse() * sd;
        for (i, leg) in ws.legs().iter().enumerate() {
            let u = c.fixed_rows::<3>(18 + 9 * i).into_owned();
            let ud = c_fd.fixed_rows::<3>(18 + 9 * i).into_owned();
            worst = worst
                .max((leg.q - qv[i]).abs())
                .max((leg.u - u).norm())
                .max((leg.qd - qd_fd[i]).abs())
                .max((jq[i] - qd_fd[i]).abs())
                .max((leg.ud - ud).norm());
        }
    }
    println!("IK vs finite differences: worst error {worst:.2e}");
    assert!(worst < 1e-10, "worst {worst}");
}

#[test]
fn forward_kinematics_inverts_inverse_kinematics() {
    let m = model();
    let mut rng = Rng(1);
    let mut ws = GsWorkspace::new();
    let (mut worst_t, mut worst_r): (f64, f64) = (0.0, 0.0);
    let mut kappa: f64 = 0.0;
    for _ in 0..200 {
        let pose = random_pose(&m, &mut rng);
        let q = m.leg_lengths(&mut ws, &pose).unwrap();
        kappa = kappa.max(ws.condition_number());
        let found = m.forward_kinematics(&mut ws, &q, &home_pose()).unwrap();
        let (et, er) = pose_error(&found, &pose);
        worst_t = worst_t.max(et);
        worst_r = worst_r.max(er);
    }
    println!(
        "FK(IK(X)): worst position error {worst_t:.2e} m, orientation {worst_r:.2e} rad; \
         largest Frobenius cond(J_inv) met {kappa:.1}"
    );
    assert!(worst_t < 1e-12 && worst_r < 1e-12);
}

#[test]
fn forward_kinematics_from_home_over_a_wide_workspace() {
    // Poses up to ±15 cm and ±25° from home, Newton always started at home.
    let m = model();
    let mut rng = Rng(2);
    let mut ws = GsWorkspace::new();
    let (mut tried, mut same) = (0, 0);
    while tried < 300 {
        let t = Vector3::new(0.0, 0.0, HOME_HEIGHT) + rng.vec3(0.15);
        let pose = Pose::from_rpy(t, rng.vec3(0.44));
        let Ok(q) = m.leg_lengths(&mut ws, &pose) else {
            continue;
        };
        tried += 1;
        if let Ok(found) = m.forward_kinematics(&mut ws, &q, &home_pose()) {
            let (et, er) = pose_error(&found, &pose);
            if et < 1e-12 && er < 1e-12 {
                same += 1;
            }
        }
    }
    println!("FK from home, wide workspace: {same}/{tried} recovered to 1e-12");
    assert_eq!(same, tried);
}

#[test]
fn quaternion_derivative_and_renormalise() {
    let mut rng = Rng(5);
    let pose = Pose::from_rpy(rng.vec3(1.0), rng.vec3(1.0));
    let tw = random_twist(&mut rng);
    let x = pack_state(&pose, &tw);
    let mut dx = [0.0; STATE_LEN];
    pose_derivative(&x, &mut dx);
    // Exact motion with constant ω: quat(σ) = exp(σ ω) ⊗ quat(0).
    let dq = fd5(1e-4, |h| {
        let q = (UnitQuaternion::from_scaled_axis(tw.w * h) * pose.orientation).into_inner();
        SVector::<f64, 4>::new(q.w, q.i, q.j, q.k)
    });
    for k in 0..4 {
        assert!(
            (dx[3 + k] - dq[k]).abs() < 1e-11,
            "{k}: {} vs {}",
            dx[3 + k],
            dq[k]
        );
    }
    assert_eq!(&dx[0..3], tw.v.as_slice());
    let mut y = x;
    for c in &mut y[3..7] {
        *c *= 1.05;
    }
    renormalise(&mut y).unwrap();
    for k in 0..STATE_LEN {
        assert!((y[k] - x[k]).abs() < 1e-15);
    }
    let (p2, t2) = unpack_state(&y).unwrap();
    assert!(pose_error(&p2, &pose).1 < 1e-15 && t2 == tw);
}

// ---------------------------------------------------------------- leg sensing (eq. 56)
/// (u, q, u̇, q̇) of every leg.
type LegMeasurements = ([Vector3<f64>; 6], [f64; 6], [Vector3<f64>; 6], [f64; 6]);

/// Exact leg measurements (u, q, u̇, q̇) of a state, from the oracle geometry.
fn measure(o: &Oracle, pose: &Pose, tw: &Twist) -> LegMeasurements {
    let s = coords_at(pose);
    let sd = tw.to_vector();
    let c = o.config(&s);
    let cd = fd5(1e-3, |h| o.config(&(s + sd * h)));
    let q = o.leg_lengths(&s);
    let qd = fd5(1e-3, |h| o.leg_lengths(&(s + sd * h)));
    let u = std::array::from_fn(|i| c.fixed_rows::<3>(18 + 9 * i).into_owned());
    let ud = std::array::from_fn(|i| cd.fixed_rows::<3>(18 + 9 * i).into_owned());
    (u, q.into(), ud, qd.into())
}

#[test]
fn pose_and_twist_from_leg_measurements() {
    let m = model();
    let mut rng = Rng(3);
    let mut worst = [0.0f64; 6]; // pose (t, R), twist (v, ω), directions-only pose, q
    for _ in 0..100 {
        let pose = random_pose(&m, &mut rng);
        let tw = random_twist(&mut rng);
        let o = oracle_for(&m, &pose);
        let (u, q, ud, qd) = measure(&o, &pose, &tw);
        let est = m.estimate_pose_from_legs(&u, &q).unwrap();
        let (et, er) = pose_error(&est, &pose);
        let tw_est = m.estimate_twist(&est, &u, &q, &ud, &qd).unwrap();
        let (est2, q2) = m.estimate_pose_from_directions(&u).unwrap();
        let (et2, er2) = pose_error(&est2, &pose);
        let (tw3, qd3) = m
            .estimate_twist_from_directions(&est2, &u, &q2, &ud)
            .unwrap();
        let eq = (0..6)
            .map(|i| (q2[i] - q[i]).abs() + (qd3[i] - qd[i]).abs())
            .fold(0.0, f64::max);
        worst[0] = worst[0].max(et);
        worst[1] = worst[1].max(er);
        worst[2] = worst[2].max((tw_est.v - tw.v).norm());
        worst[3] = worst[3].max(
            (tw_est.w - tw.w)
                .norm()
                .max((tw3.to_vector() - tw.to_vector()).norm()),
        );
        worst[4] = worst[4].max(et2.max(er2));
        worst[5] = worst[5].max(eq);
    }
    println!(
        "exact legs: pose |Δt| {:.1e} m, angle {:.1e} rad; twist |Δv| {:.1e}, |Δω| {:.1e}; \
         from u only: pose {:.1e}, q and q̇ {:.1e}",
        worst[0], worst[1], worst[2], worst[3], worst[4], worst[5]
    );
    assert!(worst.iter().all(|&e| e < 1e-10), "{worst:?}");
}

#[test]
fn leg_sensing_with_noisy_directions() {
    let m = model();
    let mut rng = Rng(7);
    let sigma = 1e-4;
    let n = 400;
    let (mut rms_t, mut rms_r, mut rms_v, mut rms_w, mut rms_t2, mut rms_r2) =
        (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    let mut worst: f64 = 0.0;
    for _ in 0..n {
        let pose = random_pose(&m, &mut rng);
        let tw = random_twist(&mut rng);
        let o = oracle_for(&m, &pose);
        let (mut u, q, ud, qd) = measure(&o, &pose, &tw);
        for ui in u.iter_mut() {
            *ui += Vector3::new(rng.gauss(), rng.gauss(), rng.gauss()) * sigma;
        }
        let est = m.estimate_pose_from_legs(&u, &q).unwrap();
        let (et, er) = pose_error(&est, &pose);
        let tw_est = m.estimate_twist(&est, &u, &q, &ud, &qd).unwrap();
        let (ev, ew) = ((tw_est.v - tw.v).norm(), (tw_est.w - tw.w).norm());
        let (est2, _) = m.estimate_pose_from_directions(&u).unwrap();
        let (et2, er2) = pose_error(&est2, &pose);
        rms_t += et * et;
        rms_r += er * er;
        rms_v += ev * ev;
        rms_w += ew * ew;
        rms_t2 += et2 * et2;
        rms_r2 += er2 * er2;
        worst = worst.max(et).max(er).max(ev).max(ew);
    }
    let r = |x: f64| (x / n as f64).sqrt();
    println!(
        "noise σ = {sigma:.0e} on u: RMS |Δt| {:.2e} m, angle {:.2e} rad, |Δv| {:.2e} m/s, \
         |Δω| {:.2e} rad/s (worst {:.2e}); from u only: |Δt| {:.2e} m, angle {:.2e} rad",
        r(rms_t),
        r(rms_r),
        r(rms_v),
        r(rms_w),
        worst,
        r(rms_t2),
        r(rms_r2)
    );
    assert!(worst < 1e-2 && r(rms_t2) < 1e-2 && r(rms_r2) < 1e-1);
}

// ---------------------------------------------------------------- dynamics
#[test]
fn mass_matrix_is_the_hessian_of_kinetic_energy() {
    let m = model();
    let mut rng = Rng(21);
    let mut ws = GsWorkspace::new();
    let (mut worst_a, mut worst_t): (f64, f64) = (0.0, 0.0);
    for _ in 0..20 {
        let pose = random_pose(&m, &mut rng);
        let tw = random_twist(&mut rng);
        m.mass_matrix_and_bias(&mut ws, &pose, &tw).unwrap();
        let a = *ws.mass_matrix();
        let o = oracle_for(&m, &pose);
        let s = coords_at(&pose);
        // T is quadratic in ṡ: polarization gives the Hessian from T values.
        let t = |sd: Vector6<f64>| o.kinetic(&s, &sd);
        let e = |j: usize| Vector6::from_fn(|k, _| if k == j { 1.0 } else { 0.0 });
        let mut h = nalgebra::Matrix6::<f64>::zeros();
        for j in 0..6 {
            h[(j, j)] = 2.0 * t(e(j));
            for k in 0..j {
                let hjk = t(e(j) + e(k)) - t(e(j)) - t(e(k));
                h[(j, k)] = hjk;
                h[(k, j)] = hjk;
            }
        }
        worst_a = worst_a.max((a - h).amax() / h.amax());
        let t_model = m.energies(&mut ws, &pose, &tw).unwrap().kinetic();
        let t_oracle = o.kinetic(&s, &tw.to_vector());
        worst_t = worst_t.max((t_model - t_oracle).abs() / t_oracle);
    }
    println!("A(X) vs Hessian of T: worst relative {worst_a:.2e}; T body by body: {worst_t:.2e}");
    assert!(worst_a < 1e-8 && worst_t < 1e-10);
}

#[test]
fn equations_of_motion_equal_lagrange_equations() {
    let m = model();
    let mut rng = Rng(31);
    let mut ws = GsWorkspace::new();
    let mut worst: f64 = 0.0;
    let mut scale: f64 = 0.0;
    for _ in 0..10 {
        let pose = random_pose(&m, &mut rng);
        let tw = random_twist(&mut rng);
        let f0 = m.static_forces(&mut ws, &pose).unwrap();
        let f: [f64; 6] = std::array::from_fn(|i| f0[i] + rng.uniform(-50.0, 50.0));
        let acc = m.forward_dynamics(&mut ws, &pose, &tw, &f).unwrap();
        let o = oracle_for(&m, &pose);
        let s = coords_at(&pose);
        let sd = tw.to_vector();
        // At φ = 0 the coordinate accelerations are the twist rates (ω = J(φ) φ̇, J(0) = I,
        // and J̇ φ̇ = ½ φ̇ × φ̇ = 0).
        let sdd = acc.to_vector();
        // Generalized momenta p_j = ∂T/∂ṡ_j (exact central difference for a quadratic).
        let momentum = |s: &Vector6<f64>, sd: &Vector6<f64>| {
            Vector6::from_fn(|j, _| {
                let mut up = *sd;
                let mut dn = *sd;
                up[j] += 0.5;
                dn[j] -= 0.5;
                o.kinetic(s, &up) - o.kinetic(s, &dn)
            })
        };
        let dp_dt = fd5(1e-3, |h| momentum(&(s + sd * h), &(sd + sdd * h)));
        let dt_ds = Vector6::from_fn(|j, _| {
            fd5s(1e-3, |h| {
                let mut sj = s;
                sj[j] += h;
                o.kinetic(&sj, &sd)
            })
        });
        let dv_ds = o.gradient_potential(&s);
        let q_gen = o.generalized_forces(&s, &f);
        let residual = dp_dt - dt_ds + dv_ds - q_gen;
        worst = worst.max(residual.amax());
        scale = scale.max(q_gen.amax());
    }
    println!(
        "Lagrange residual: worst {worst:.2e} (N or N·m), relative to max |Q| = {scale:.1}: {:.2e}",
        worst / scale
    );
    assert!(worst < 1e-6, "worst {worst}");
}

#[test]
fn static_forces_balance_the_weight() {
    let m = model();
    let mut rng = Rng(41);
    let mut ws = GsWorkspace::new();
    let mut poses = vec![home_pose()];
    for _ in 0..5 {
        poses.push(random_pose(&m, &mut rng));
    }
    let (mut worst_w, mut worst_acc): (f64, f64) = (0.0, 0.0);
    for pose in &poses {
        let f = m.static_forces(&mut ws, pose).unwrap();
        let o = oracle_for(&m, pose);
        let s = coords_at(pose);
        // Virtual work: J_invᵀ f = ∂V/∂s (the weight wrench on the platform and legs).
        let lhs = o.generalized_forces(&s, &f);
        let rhs = o.gradient_potential(&s);
        worst_w = worst_w.max((lhs - rhs).amax());
        let acc = m
            .forward_dynamics(&mut ws, pose, &Twist::zero(), &f)
            .unwrap();
        worst_acc = worst_acc.max(acc.to_vector().amax());
    }
    let f_home = m.static_forces(&mut ws, &home_pose()).unwrap();
    println!(
        "static: wrench error {worst_w:.2e}, residual acceleration {worst_acc:.2e}; home forces {:.4} N",
        f_home[0]
    );
    assert!(worst_w < 1e-9 && worst_acc < 1e-9);
}

#[test]
fn inverse_and_forward_dynamics_round_trip() {
    let m = model();
    let mut rng = Rng(51);
    let mut ws = GsWorkspace::new();
    let (mut worst_acc, mut worst_f): (f64, f64) = (0.0, 0.0);
    for _ in 0..100 {
        let pose = random_pose(&m, &mut rng);
        let tw = random_twist(&mut rng);
        let acc = Twist::new(rng.vec3(2.0), rng.vec3(5.0));
        let f = m.inverse_dynamics(&mut ws, &pose, &tw, &acc).unwrap();
        let acc2 = m.forward_dynamics(&mut ws, &pose, &tw, &f).unwrap();
        worst_acc = worst_acc.max((acc2.to_vector() - acc.to_vector()).amax());
        let f2 = m.computed_torque(&mut ws, &pose, &tw, &acc2).unwrap();
        let df = (0..6).map(|i| (f2[i] - f[i]).abs()).fold(0.0, f64::max);
        worst_f = worst_f.max(df);
    }
    println!("round trip: acceleration {worst_acc:.2e}, forces {worst_f:.2e} N");
    assert!(worst_acc < 1e-10 && worst_f < 1e-10);
}

/// Test-local fixed-step RK4 on the flat state augmented with the actuator work W.
fn energy_run(m: &GoughStewart, dt: f64, seconds: f64) -> (f64, f64, f64) {
    // Returns (max |ΔE − W| (J), max |W| (J), largest excursion from home (m or rad)).
    let mut rng = Rng(61);
    let mut ws = GsWorkspace::new();
    let home = home_pose();
    let f_home = m.static_forces(&mut ws, &home).unwrap();
    let q_home = m.leg_lengths(&mut ws, &home).unwrap();
    // Bounded smooth forces: static + leg-space spring–damper (keeps the platform in the
    // workspace) + three random sinusoids per leg.
    let amp: [[f64; 3]; 6] =
        std::array::from_fn(|_| std::array::from_fn(|_| rng.uniform(-40.0, 40.0)));
    let freq: [[f64; 3]; 6] =
        std::array::from_fn(|_| std::array::from_fn(|_| rng.uniform(1.0, 12.0)));
    let phase: [[f64; 3]; 6] =
        std::array::from_fn(|_| std::array::from_fn(|_| rng.uniform(0.0, 6.3)));
    let rhs = |ws: &mut GsWorkspace, t: f64, y: &[f64; 14]| -> [f64; 14] {
        let x: [f64; 13] = std::array::from_fn(|k| y[k]);
        let (pose, tw) = unpack_state(&x).unwrap();
        m.inverse_kinematics(ws, &pose, &tw).unwrap();
        let f: [f64; 6] = std::array::from_fn(|i| {
            let l = ws.legs()[i];
            let wave: f64 = (0..3)
                .map(|k| amp[i][k] * (freq[i][k] * t + phase[i][k]).sin())
                .sum();
            f_home[i] - 3000.0 * (l.q - q_home[i]) - 30.0 * l.qd + wave
        });
        let mut dx = [0.0; 13];
        m.derivatives(ws, &x, &f, &mut dx).unwrap();
        let power = GoughStewart::actuator_power(ws, &f);
        std::array::from_fn(|k| if k < 13 { dx[k] } else { power })
    };
    let x0 = pack_state(
        &home,
        &Twist::new(
            Vector3::new(0.05, -0.03, 0.02),
            Vector3::new(0.1, 0.2, -0.3),
        ),
    );
    let mut y: [f64; 14] = std::array::from_fn(|k| if k < 13 { x0[k] } else { 0.0 });
    let energy = |ws: &mut GsWorkspace, y: &[f64; 14]| {
        let x: [f64; 13] = std::array::from_fn(|k| y[k]);
        let (pose, tw) = unpack_state(&x).unwrap();
        m.energies(ws, &pose, &tw).unwrap().total()
    };
    let e0 = energy(&mut ws, &y);
    let steps = (seconds / dt).round() as usize;
    let (mut worst, mut max_work, mut excursion): (f64, f64, f64) = (0.0, 0.0, 0.0);
    let add = |a: &[f64; 14], b: &[f64; 14], h: f64| -> [f64; 14] {
        std::array::from_fn(|k| a[k] + h * b[k])
    };
    for n in 0..steps {
        let t = n as f64 * dt;
        let k1 = rhs(&mut ws, t, &y);
        let k2 = rhs(&mut ws, t + 0.5 * dt, &add(&y, &k1, 0.5 * dt));
        let k3 = rhs(&mut ws, t + 0.5 * dt, &add(&y, &k2, 0.5 * dt));
        let k4 = rhs(&mut ws, t + dt, &add(&y, &k3, dt));
        y = std::array::from_fn(|k| y[k] + dt / 6.0 * (k1[k] + 2.0 * k2[k] + 2.0 * k3[k] + k4[k]));
        let e = energy(&mut ws, &y);
        worst = worst.max((e - e0 - y[13]).abs());
        max_work = max_work.max(y[13].abs());
        let x: [f64; 13] = std::array::from_fn(|k| y[k]);
        let (pose, _) = unpack_state(&x).unwrap();
        let (et, er) = pose_error(&pose, &home);
        excursion = excursion.max(et).max(er);
    }
    (worst, max_work, excursion)
}

#[test]
fn energy_balance_under_leg_forces() {
    let m = model();
    let (err1, work, excursion) = energy_run(&m, 1e-3, 5.0);
    let (err2, _, _) = energy_run(&m, 2e-3, 5.0);
    println!(
        "energy balance over 5 s: max |ΔE − W| = {err1:.2e} J (dt 1e-3), {err2:.2e} J (dt 2e-3), \
         ratio {:.1}; max |W| = {work:.2} J; largest excursion from home {excursion:.3} (m, rad)",
        err2 / err1
    );
    assert!(
        work > 1.0 && excursion > 0.01,
        "the forces must do real work"
    );
    assert!(err1 < 1e-7, "err {err1}");
    // Fourth-order convergence shows the residual is integration error (ideal ratio 16).
    assert!(err2 / err1 > 8.0);
}

// ---------------------------------------------------------------- control
#[test]
fn computed_torque_linearises_the_closed_loop() {
    // Eq. (52): with the exact model, forward dynamics under computed torque gives τ̇ = u,
    // also when the state is estimated from the leg variables (eq. 54).
    let m = model();
    let mut rng = Rng(71);
    let mut ws = GsWorkspace::new();
    let mut worst: f64 = 0.0;
    for _ in 0..20 {
        let pose = random_pose(&m, &mut rng);
        let tw = random_twist(&mut rng);
        let desired = random_pose(&m, &mut rng);
        let u = cartesian_pd_command(
            &pose,
            &tw,
            &desired,
            &Twist::zero(),
            &Twist::zero(),
            &PdGains {
                kp: 100.0,
                kd: 20.0,
            },
        );
        let o = oracle_for(&m, &pose);
        let (lu, lq, lud, lqd) = measure(&o, &pose, &tw);
        let (f, _, _) = m
            .computed_torque_from_legs(&mut ws, &lu, &lq, &lud, &lqd, &u)
            .unwrap();
        let acc = m.forward_dynamics(&mut ws, &pose, &tw, &f).unwrap();
        worst = worst.max((acc.to_vector() - u.to_vector()).amax());
    }
    println!("computed torque from leg sensing: |τ̇ − u| worst {worst:.2e}");
    assert!(worst < 1e-7);
}

// ---------------------------------------------------------------- error paths
#[test]
fn errors_instead_of_panics() {
    let m = model();
    let mut ws = GsWorkspace::new();
    let f = m.static_forces(&mut ws, &home_pose()).unwrap();
    let z = |h: f64| Pose::new(Vector3::new(0.0, 0.0, h), UnitQuaternion::identity());
    // Out of stroke, above and below.
    for h in [1.0, 0.3] {
        let e = m
            .forward_dynamics(&mut ws, &z(h), &Twist::zero(), &f)
            .unwrap_err();
        assert!(matches!(e, GsError::LegOutOfStroke { leg: 0, .. }), "{e}");
    }
    // Fichter's singularity: the platform turned 90° about its normal (all legs in stroke).
    for psi in [90.0f64, 89.999] {
        let pose = Pose::from_rpy(
            Vector3::new(0.0, 0.0, HOME_HEIGHT),
            Vector3::new(0.0, 0.0, psi.to_radians()),
        );
        let e = m
            .inverse_dynamics(&mut ws, &pose, &Twist::zero(), &Twist::zero())
            .unwrap_err();
        assert!(matches!(e, GsError::IllConditioned { .. }), "{e}");
        println!("psi = {psi}°: {e}");
    }
    // NaN inputs.
    let nan_pose = Pose::new(Vector3::new(0.0, f64::NAN, 0.6), UnitQuaternion::identity());
    assert!(matches!(
        m.forward_dynamics(&mut ws, &nan_pose, &Twist::zero(), &f),
        Err(GsError::NonFinite {
            what: "pose.p",
            index: 1
        })
    ));
    let mut f_nan = f;
    f_nan[3] = f64::NAN;
    assert!(matches!(
        m.forward_dynamics(&mut ws, &home_pose(), &Twist::zero(), &f_nan),
        Err(GsError::NonFinite {
            what: "f",
            index: 3
        })
    ));
    let nan_twist = Twist::new(Vector3::zeros(), Vector3::new(f64::NAN, 0.0, 0.0));
    assert!(m
        .inverse_dynamics(&mut ws, &home_pose(), &nan_twist, &Twist::zero())
        .is_err());
    assert!(m
        .inverse_dynamics(&mut ws, &home_pose(), &Twist::zero(), &nan_twist)
        .is_err());
    let mut x = pack_state(&home_pose(), &Twist::zero());
    let mut dx = [0.0; STATE_LEN];
    x[8] = f64::INFINITY;
    assert!(matches!(
        m.derivatives(&mut ws, &x, &f, &mut dx),
        Err(GsError::NonFinite {
            what: "state",
            index: 8
        })
    ));
    x[8] = 0.0;
    for c in &mut x[3..7] {
        *c = 0.0;
    }
    assert!(matches!(
        m.derivatives(&mut ws, &x, &f, &mut dx),
        Err(GsError::DegenerateQuaternion { .. })
    ));
    assert!(renormalise(&mut x).is_err());
    // Forward kinematics: lengths no pose has (one leg far longer than its neighbours).
    let q = [0.46, 0.94, 0.46, 0.94, 0.46, 0.46];
    let e = m.forward_kinematics(&mut ws, &q, &home_pose()).unwrap_err();
    println!("unreachable leg lengths: {e}");
    assert!(m
        .forward_kinematics(&mut ws, &[f64::NAN; 6], &home_pose())
        .is_err());
    // Degenerate measurements.
    let zero_u = [Vector3::zeros(); 6];
    assert!(m.estimate_pose_from_legs(&zero_u, &[0.6; 6]).is_err());
    let same_u = [Vector3::z(); 6];
    assert!(m.estimate_pose_from_directions(&same_u).is_err());
    // Messages name the variable, the value and the rule.
    let msg = GsError::LegOutOfStroke {
        leg: 2,
        length: 1.0,
        q_min: 0.45,
        q_max: 0.95,
    }
    .to_string();
    assert_eq!(msg, "leg[3].q = 1 m must lie in the stroke [0.45, 0.95] m");
}

// ---------------------------------------------------------------- actuator friction
#[test]
fn actuator_friction_is_regularised_coulomb_plus_viscous() {
    // Oracle: the frictional model under forces f equals the frictionless one under
    // f − φ(q̇) with φ_i = c_v q̇_i + c_c tanh(q̇_i / v_eps) computed here from eq. (16).
    let p = GoughStewartParams {
        viscous: [40.0, 35.0, 50.0, 45.0, 30.0, 42.0],
        coulomb: [5.0, 8.0, 6.0, 7.0, 4.0, 9.0],
        friction_velocity: 2e-3,
        ..GoughStewartParams::default()
    };
    let mf = GoughStewart::new(p.clone()).unwrap();
    let m0 = model();
    let mut ws = GsWorkspace::new();
    let mut rng = Rng(97);
    let (mut worst_fd, mut worst_rt): (f64, f64) = (0.0, 0.0);
    for _ in 0..100 {
        let pose = random_pose(&m0, &mut rng);
        let tw = random_twist(&mut rng);
        let f: [f64; 6] = std::array::from_fn(|_| rng.uniform(-300.0, 300.0));
        m0.inverse_kinematics(&mut ws, &pose, &tw).unwrap();
        let net: [f64; 6] = std::array::from_fn(|i| {
            let qd = ws.legs()[i].u.dot(&(tw.v + tw.w.cross(&ws.legs()[i].r)));
            f[i] - p.viscous[i] * qd - p.coulomb[i] * (qd / p.friction_velocity).tanh()
        });
        let a0 = m0.forward_dynamics(&mut ws, &pose, &tw, &net).unwrap();
        let a1 = mf.forward_dynamics(&mut ws, &pose, &tw, &f).unwrap();
        worst_fd = worst_fd.max((a1.to_vector() - a0.to_vector()).amax());
        // Dissipation is never negative.
        assert!(mf.friction_power(&ws) >= 0.0);
        let back = mf.inverse_dynamics(&mut ws, &pose, &tw, &a1).unwrap();
        worst_rt = worst_rt.max((0..6).map(|i| (back[i] - f[i]).abs()).fold(0.0, f64::max));
    }
    println!("friction: FD vs oracle {worst_fd:.2e} m/s², ID∘FD {worst_rt:.2e} N");
    assert!(worst_fd < 1e-10 && worst_rt < 1e-9);
    // Smooth through q̇ = 0: at rest no friction, at q̇ = v_eps exactly c_c tanh(1).
    let mut ws = GsWorkspace::new();
    mf.inverse_kinematics(&mut ws, &home_pose(), &Twist::zero())
        .unwrap();
    assert_eq!(mf.friction_forces(&ws), [0.0; 6]);
    let up = Twist::new(
        Vector3::new(0.0, 0.0, p.friction_velocity),
        Vector3::zeros(),
    );
    mf.inverse_kinematics(&mut ws, &home_pose(), &up).unwrap();
    let phi = mf.friction_forces(&ws);
    for (i, (leg, got)) in ws.legs().iter().zip(phi).enumerate() {
        let qd = leg.qd;
        let want = p.viscous[i] * qd + p.coulomb[i] * (qd / p.friction_velocity).tanh();
        assert!((got - want).abs() < 1e-12, "{got} vs {want}");
    }
    let bad = GoughStewart::new(GoughStewartParams {
        viscous: [0.0, -1.0, 0.0, 0.0, 0.0, 0.0],
        ..GoughStewartParams::default()
    })
    .unwrap_err();
    assert_eq!(
        bad.to_string(),
        "joint[2].viscous = -1 must be finite and >= 0"
    );
}

#[test]
fn rpy_motion_matches_finite_differences() {
    // Oracle: ω from [ω]× = Ṙ Rᵀ by central differences of R(rpy(t)), ω̇ by differences
    // of ω, along a smooth rpy(t).
    let rpy = |t: f64| Vector3::new(0.3 * t.sin(), -0.2 + 0.4 * t * t, 0.7 * (2.0 * t).cos());
    let rpy_d = |t: f64| Vector3::new(0.3 * t.cos(), 0.8 * t, -1.4 * (2.0 * t).sin());
    let rpy_dd = |t: f64| Vector3::new(-0.3 * t.sin(), 0.8, -2.8 * (2.0 * t).cos());
    let rot = |t: f64| {
        let r = rpy(t);
        Rotation3::from_euler_angles(r.x, r.y, r.z).into_inner()
    };
    let omega_fd = |t: f64| {
        let h = 1e-5;
        let rd = (rot(t + h) - rot(t - h)) / (2.0 * h);
        let s = rd * rot(t).transpose();
        Vector3::new(s[(2, 1)], s[(0, 2)], s[(1, 0)])
    };
    let mut worst: (f64, f64, f64) = (0.0, 0.0, 0.0);
    for k in 0..20 {
        let t = -1.0 + 0.1 * k as f64;
        let (q, w, wd) = rpy_motion(&rpy(t), &rpy_d(t), &rpy_dd(t));
        worst.0 = worst
            .0
            .max((q.to_rotation_matrix().into_inner() - rot(t)).amax());
        worst.1 = worst.1.max((w - omega_fd(t)).amax());
        let h = 1e-4;
        let wd_fd = (rpy_motion(&rpy(t + h), &rpy_d(t + h), &rpy_dd(t + h)).1
            - rpy_motion(&rpy(t - h), &rpy_d(t - h), &rpy_dd(t - h)).1)
            / (2.0 * h);
        worst.2 = worst.2.max((wd - wd_fd).amax());
    }
    println!(
        "rpy_motion: R {:.1e}, ω {:.1e}, ω̇ {:.1e}",
        worst.0, worst.1, worst.2
    );
    assert!(worst.0 < 1e-14 && worst.1 < 1e-8 && worst.2 < 1e-6);
}

#[test]
fn stop_forces_are_the_gradient_of_the_stops_spring_energy() {
    // Oracle: virtual work. At rest the dampers do nothing, so the wrench the leg and joint
    // stops exert on the platform, J_invᵀ s + (b without joint stops − b with them), must be
    // −∂V_stop/∂X for translations and rotations of the platform (5-point differences of
    // the stops' spring energy `Energies::stop_potential`). Checks the joint stops' partial
    // velocity ∂α/∂B = −P n / (q sin α) and the signs of both kinds of stop.
    let stops = GoughStewartParams {
        g: 0.0,
        stop_stiffness: 1e6,
        stop_damping: 1e7,
        joint_stop_stiffness: 1e4,
        joint_stop_damping: 2e4,
        ..GoughStewartParams::default()
    };
    let with = GoughStewart::new(stops.clone()).unwrap();
    let mut ws = GsWorkspace::new();
    // Turned by 1.45 rad about z and raised to 0.68 m: legs 4 and 6 press 21 mm and 13 mm
    // into their upper stops, and the joints of legs 1, 5 are 0.7° and 2.4° beyond their 30°.
    let pose = Pose::from_rpy(
        Vector3::new(0.02, -0.01, 0.68),
        Vector3::new(0.0, 0.0, 1.45),
    );
    let potential = |p: &Pose, m: &GoughStewart, ws: &mut GsWorkspace| {
        m.energies(ws, p, &Twist::zero())
            .unwrap()
            .stop_potential
            .iter()
            .sum::<f64>()
    };
    let leg_only = GoughStewart::new(GoughStewartParams {
        joint_stop_stiffness: 0.0,
        ..stops.clone()
    })
    .unwrap();
    let v_legs = potential(&pose, &leg_only, &mut ws);
    let v_all = potential(&pose, &with, &mut ws);
    assert!(
        v_legs > 10.0 && v_all - v_legs > 0.1,
        "{v_legs} J, {v_all} J"
    );
    // b holds the joint stops only (the leg stops act through J_invᵀ s).
    leg_only
        .mass_matrix_and_bias(&mut ws, &pose, &Twist::zero())
        .unwrap();
    let b_free = *ws.bias();
    with.mass_matrix_and_bias(&mut ws, &pose, &Twist::zero())
        .unwrap();
    let s = with.stop_forces(&ws);
    let wrench = ws.jacobian_inverse().tr_mul(&Vector6::from(s)) + b_free - ws.bias();
    let mut worst = 0.0f64;
    for k in 0..6 {
        let dv = fd5s(1e-7, |e| {
            let mut p = pose;
            if k < 3 {
                p.position[k] += e;
            } else {
                let mut axis = Vector3::zeros();
                axis[k - 3] = e;
                p.orientation = UnitQuaternion::from_scaled_axis(axis) * p.orientation;
            }
            potential(&p, &with, &mut GsWorkspace::new())
        });
        worst = worst.max((wrench[k] + dv).abs() / wrench.amax());
    }
    println!(
        "stops' wrench {:.1} (spring energy {v_all:.3} J): relative error against -dV/dX {worst:.1e}",
        wrench.amax()
    );
    assert!(worst < 1e-6);
}
