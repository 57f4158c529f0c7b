//! Tests of the Quattro model against independent oracles written here: the closure
//! equation, finite differences of body positions, energies built body by body,
//! Lagrange's equations built numerically, virtual work and RK4 energy balance.

use super::*;
use nalgebra::{Matrix4, Vector3, Vector4};

type V3 = Vector3<f64>;

/// splitmix64: a tiny deterministic generator for the tests.
struct Rng(u64);
impl Rng {
    fn next_u64(&mut self) -> u64 {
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
        let u1 = self.uniform(1e-300, 1.0);
        let u2 = self.uniform(0.0, 1.0);
        (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
    }
}

fn model() -> Quattro {
    Quattro::new(QuattroParams::default()).unwrap()
}

/// Default model with every inertia term switched on (rotor armature).
fn model_with_armature() -> Quattro {
    Quattro::new(QuattroParams {
        armature: [0.010, 0.012, 0.008, 0.011],
        ..QuattroParams::default()
    })
    .unwrap()
}

fn random_pose(rng: &mut Rng, m: &Quattro) -> Pose {
    let h = m.home_pose();
    Pose {
        t: h.t
            + V3::new(
                rng.uniform(-0.1, 0.1),
                rng.uniform(-0.1, 0.1),
                rng.uniform(-0.1, 0.1),
            ),
        theta: rng.uniform(-0.4, 0.4),
    }
}

fn random_twist(rng: &mut Rng, scale: f64, wscale: f64) -> Twist {
    Twist {
        v: scale
            * V3::new(
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
            ),
        wz: wscale * rng.uniform(-1.0, 1.0),
    }
}

fn shifted(pose: &Pose, d: &[f64; 4], s: f64) -> Pose {
    Pose {
        t: pose.t + s * V3::new(d[0], d[1], d[2]),
        theta: pose.theta + s * d[3],
    }
}

fn tw4(t: &Twist) -> [f64; 4] {
    [t.v.x, t.v.y, t.v.z, t.wz]
}

// ---------- independent geometry, written from doc/models.md §4 ----------

struct TestGeo {
    p: QuattroParams,
}

impl TestGeo {
    fn pivot(&self, i: usize) -> V3 {
        let a = self.p.base_angle[i];
        self.p.base_radius * V3::new(a.cos(), a.sin(), 0.0)
    }
    fn arm_dir(&self, i: usize, q: f64) -> V3 {
        let a = self.p.base_angle[i];
        q.cos() * V3::new(a.cos(), a.sin(), 0.0) + q.sin() * V3::new(0.0, 0.0, -1.0)
    }
    fn joint(&self, i: usize, pose: &Pose) -> V3 {
        let eps = [-1.0, -1.0, 1.0, 1.0][i];
        let s = [1.0, -1.0, -1.0, 1.0][i];
        let x_e = V3::new(pose.theta.cos(), pose.theta.sin(), 0.0);
        pose.t - (V3::new(0.0, s * self.p.nacelle_w, 0.0) + eps * self.p.nacelle_h / 2.0 * x_e)
    }
    /// Body positions of leg i given its actuator angle: (S_p, S_a, x_a).
    fn bodies(&self, i: usize, pose: &Pose, q: f64) -> (V3, V3, V3) {
        let (l, big_l) = (self.p.arm_length, self.p.forearm_length);
        let x_p = self.arm_dir(i, q);
        let x_a = (self.joint(i, pose) - self.pivot(i) - l * x_p) / big_l;
        let s_p = self.pivot(i) + 0.5 * l * x_p;
        let s_a = self.pivot(i) + l * x_p + 0.5 * big_l * x_a;
        (s_p, s_a, x_a)
    }
}

/// Positions of everything that moves, as one vector per quantity, for FD.
#[derive(Clone, Copy)]
struct Config {
    q: [f64; 4],
    s_p: [V3; 4],
    s_a: [V3; 4],
    x_a: [V3; 4],
}

fn config(m: &Quattro, geo: &TestGeo, pose: &Pose) -> Config {
    let mut ws = m.workspace();
    let q = m.inverse_kinematics(&mut ws, pose).unwrap();
    let mut c = Config {
        q,
        s_p: [V3::zeros(); 4],
        s_a: [V3::zeros(); 4],
        x_a: [V3::zeros(); 4],
    };
    for i in 0..4 {
        let (sp, sa, xa) = geo.bodies(i, pose, q[i]);
        c.s_p[i] = sp;
        c.s_a[i] = sa;
        c.x_a[i] = xa;
    }
    c
}

/// Rates of every quantity by a 4th-order central difference along X + s Ẋ.
fn config_rates(m: &Quattro, geo: &TestGeo, pose: &Pose, xd: &[f64; 4]) -> Config {
    let d = 1e-4;
    let c = [-2.0, -1.0, 1.0, 2.0].map(|k| config(m, geo, &shifted(pose, xd, k * d)));
    let w = [1.0, -8.0, 8.0, -1.0];
    let mut r = c[0];
    for i in 0..4 {
        r.q[i] = (0..4).map(|k| w[k] * c[k].q[i]).sum::<f64>() / (12.0 * d);
        r.s_p[i] = (0..4).map(|k| w[k] * c[k].s_p[i]).sum::<V3>() / (12.0 * d);
        r.s_a[i] = (0..4).map(|k| w[k] * c[k].s_a[i]).sum::<V3>() / (12.0 * d);
        r.x_a[i] = (0..4).map(|k| w[k] * c[k].x_a[i]).sum::<V3>() / (12.0 * d);
    }
    r
}

/// Kinetic energy body by body from finite-difference velocities (independent of the
/// model's velocity and dynamics code).
fn kinetic_fd(m: &Quattro, geo: &TestGeo, pose: &Pose, xd: &[f64; 4]) -> f64 {
    let p = &geo.p;
    let r = config_rates(m, geo, pose, xd);
    let mut t = 0.0;
    for i in 0..4 {
        t += 0.5 * p.arm_mass * r.s_p[i].norm_squared()
            + 0.5 * (p.arm_inertia + p.armature[i]) * r.q[i] * r.q[i];
        t += 0.5 * p.forearm_mass * r.s_a[i].norm_squared()
            + 0.5 * p.forearm_inertia * r.x_a[i].norm_squared();
    }
    let v2 = xd[0] * xd[0] + xd[1] * xd[1] + xd[2] * xd[2];
    t + 0.5 * (p.nacelle_mass + p.payload_mass) * v2 + 0.5 * p.nacelle_inertia * xd[3] * xd[3]
}

fn potential_test(m: &Quattro, geo: &TestGeo, pose: &Pose) -> f64 {
    let p = &geo.p;
    let c = config(m, geo, pose);
    let mut v = (p.nacelle_mass + p.payload_mass) * p.g * pose.t.z;
    for i in 0..4 {
        v += p.g * (p.arm_mass * c.s_p[i].z + p.forearm_mass * c.s_a[i].z);
    }
    v
}

/// 4th-order central difference of f(s) at s = 0.
fn d1(f: impl Fn(f64) -> f64, h: f64) -> f64 {
    (f(-2.0 * h) - 8.0 * f(-h) + 8.0 * f(h) - f(2.0 * h)) / (12.0 * h)
}

/// 6th-order central difference of f(s) at s = 0 (for the 1e-9 static checks).
fn d1_6(f: impl Fn(f64) -> f64, h: f64) -> f64 {
    (-f(-3.0 * h) + 9.0 * f(-2.0 * h) - 45.0 * f(-h) + 45.0 * f(h) - 9.0 * f(2.0 * h) + f(3.0 * h))
        / (60.0 * h)
}

fn unit(k: usize) -> [f64; 4] {
    let mut e = [0.0; 4];
    e[k] = 1.0;
    e
}

// ---------------------------------- kinematics ----------------------------------

#[test]
fn home_height_puts_every_arm_at_30_degrees() {
    let m = model();
    // Closed form for the default symmetric geometry (see Quattro::new).
    let l = 0.375_f64;
    let big_l = 0.825_f64;
    let d = 0.275 + l * (30f64.to_radians()).cos() - 0.05f64.hypot(0.05);
    let z_h = -l * 0.5 - (big_l * big_l - d * d).sqrt();
    assert!((m.home_height() - z_h).abs() < 1e-14, "{}", m.home_height());
    assert!((m.home_height() - (-0.8205342140136693)).abs() < 1e-14);
    let mut ws = m.workspace();
    let q = m.inverse_kinematics(&mut ws, &m.home_pose()).unwrap();
    for (i, qi) in q.iter().enumerate() {
        assert!((qi - 30f64.to_radians()).abs() < 1e-12, "leg {i}: q = {qi}");
        assert!(ws.leg(i).singularity_measure > 0.9);
    }
    println!(
        "home: z_h = {:.16} m, q = {:?} rad, y_p·x_a = {:.6}, parallel measure = {:.6}",
        m.home_height(),
        q,
        ws.leg(0).singularity_measure,
        ws.parallel_measure()
    );
}

#[test]
fn ik_satisfies_closure_on_both_branches() {
    let geo = TestGeo {
        p: QuattroParams::default(),
    };
    let m_out = model();
    let m_in = Quattro::new(QuattroParams {
        branch: [ElbowBranch::In; 4],
        ..QuattroParams::default()
    })
    .unwrap();
    let mut inner_solved = 0;
    let mut rng = Rng(1);
    let mut ws = m_out.workspace();
    let mut worst: f64 = 0.0;
    for _ in 0..200 {
        let pose = random_pose(&mut rng, &m_out);
        let q = m_out.inverse_kinematics(&mut ws, &pose).unwrap();
        for i in 0..4 {
            let (_, _, x_a) = geo.bodies(i, &pose, q[i]);
            worst = worst.max((x_a.norm() - 1.0).abs());
            assert!((ws.leg(i).forearm_dir - x_a).norm() < 1e-13);
            assert!(ws.leg(i).singularity_measure > 0.0);
        }
        let mut wsi = m_in.workspace();
        if let Ok(qi) = m_in.inverse_kinematics(&mut wsi, &pose) {
            inner_solved += 1;
            for i in 0..4 {
                let (_, _, x_a) = geo.bodies(i, &pose, qi[i]);
                worst = worst.max((x_a.norm() - 1.0).abs());
                assert!(wsi.leg(i).singularity_measure < 0.0);
                assert!((qi[i] - q[i]).abs() > 0.1);
            }
        }
    }
    assert!(inner_solved > 100);
    assert!(worst < 1e-13, "closure error {worst:e}");
    println!("IK closure | |x_a| - 1 | max = {worst:e}");
}

#[test]
fn ik_then_numerical_fk_returns_the_pose() {
    let m = model();
    let mut ws = m.workspace();
    let mut rng = Rng(2);
    let mut worst: f64 = 0.0;
    for _ in 0..300 {
        let pose = random_pose(&mut rng, &m);
        let q = m.inverse_kinematics(&mut ws, &pose).unwrap();
        let fk = m.forward_kinematics(&mut ws, &q, &m.home_pose()).unwrap();
        let e = (fk.t - pose.t).amax().max((fk.theta - pose.theta).abs());
        worst = worst.max(e);
    }
    assert!(worst < 1e-12, "FK error {worst:e}");
    println!("IK -> FK max pose error = {worst:e}");
}

#[test]
fn jacobian_and_leg_rates_match_finite_differences() {
    let m = model();
    let geo = TestGeo {
        p: QuattroParams::default(),
    };
    let mut ws = m.workspace();
    let mut rng = Rng(3);
    let mut worst: f64 = 0.0;
    for _ in 0..50 {
        let pose = random_pose(&mut rng, &m);
        let tw = random_twist(&mut rng, 1.0, 3.0);
        let xd = tw4(&tw);
        m.velocity_kinematics(&mut ws, &pose, &tw).unwrap();
        let r = config_rates(&m, &geo, &pose, &xd);
        let jac = *ws.jacobian();
        for i in 0..4 {
            let leg = ws.leg(i);
            worst = worst.max((leg.qd - r.q[i]).abs());
            worst = worst.max((leg.forearm_dir_rate - r.x_a[i]).amax());
            let qd_j = (jac * Vector4::from(xd))[i];
            worst = worst.max((qd_j - r.q[i]).abs());
        }
    }
    assert!(worst < 1e-9, "rate error {worst:e}");
    println!("J / rates vs FD: max abs error = {worst:e}");
}

#[test]
fn forward_velocity_inverts_the_jacobian() {
    let m = model();
    let mut ws = m.workspace();
    let mut rng = Rng(4);
    for _ in 0..50 {
        let pose = random_pose(&mut rng, &m);
        let tw = random_twist(&mut rng, 1.0, 3.0);
        let qd = m.velocity_kinematics(&mut ws, &pose, &tw).unwrap();
        let back = m.forward_velocity(&mut ws, &pose, &qd).unwrap();
        assert!((back.v - tw.v).amax() < 1e-12 && (back.wz - tw.wz).abs() < 1e-12);
    }
}

// ---------------------------------- estimation ----------------------------------

#[test]
fn state_estimate_from_exact_sensors() {
    let m = model();
    let mut ws = m.workspace();
    let mut rng = Rng(5);
    let mut worst: f64 = 0.0;
    for _ in 0..200 {
        let pose = random_pose(&mut rng, &m);
        let tw = random_twist(&mut rng, 1.0, 3.0);
        let meas = m.sensor_signals(&mut ws, &pose, &tw).unwrap();
        let est = m.estimate_state(&meas).unwrap();
        let e = (est.pose.t - pose.t)
            .amax()
            .max((est.pose.theta - pose.theta).abs())
            .max((est.twist.v - tw.v).amax())
            .max((est.twist.wz - tw.wz).abs());
        worst = worst.max(e);
        assert!(est.pose_residual_rms < 1e-12 && (est.direction_norm - 1.0).abs() < 1e-12);
    }
    assert!(worst < 1e-10, "estimate error {worst:e}");
    println!("exact-sensor estimate: max error = {worst:e}");
}

#[test]
fn state_estimate_with_noisy_forearm_directions() {
    let m = model();
    let p = m.params().clone();
    let mut ws = m.workspace();
    let mut rng = Rng(6);
    let sigma = 1e-4;
    let n = 2000;
    let (mut et, mut eth, mut ev, mut ew) = (0.0, 0.0, 0.0, 0.0);
    for _ in 0..n {
        let pose = random_pose(&mut rng, &m);
        let tw = random_twist(&mut rng, 1.0, 3.0);
        let mut meas = m.sensor_signals(&mut ws, &pose, &tw).unwrap();
        for i in 0..4 {
            for k in 0..3 {
                meas.forearm_dir[i][k] += sigma * rng.gauss();
                meas.forearm_dir_rate[i][k] += sigma * rng.gauss();
            }
        }
        let est = m.estimate_state(&meas).unwrap();
        et += (est.pose.t - pose.t).norm_squared() / 3.0;
        eth += (est.pose.theta - pose.theta).powi(2);
        ev += (est.twist.v - tw.v).norm_squared() / 3.0;
        ew += (est.twist.wz - tw.wz).powi(2);
    }
    let nf = n as f64;
    let (et, eth, ev, ew) = (
        (et / nf).sqrt(),
        (eth / nf).sqrt(),
        (ev / nf).sqrt(),
        (ew / nf).sqrt(),
    );
    // Least-squares theory (Σε = 0 decouples t from x_e): σ_t = Lσ/2 per component,
    // σ_θ = Lσ·2/(2h)·(1/√2 … 1): bounded by Lσ/h.
    let st = p.forearm_length * sigma / 2.0;
    let sth = p.forearm_length * sigma / p.nacelle_h;
    println!(
        "noise σ = {sigma:e}: RMS t = {et:.3e} m (theory {st:.3e}), θ = {eth:.3e} rad (≤ {sth:.3e}), v = {ev:.3e} m/s, ω_z = {ew:.3e} rad/s"
    );
    assert!(et < 1.2 * st && et > 0.8 * st);
    assert!(eth < 1.2 * sth);
    assert!(ev < 1.2 * st + 1e-5 && ew < 1.2 * sth + 1e-4);
}

// ---------------------------------- dynamics ----------------------------------

#[test]
fn mass_matrix_is_the_hessian_of_the_body_kinetic_energy() {
    let m = model_with_armature();
    let geo = TestGeo {
        p: m.params().clone(),
    };
    let mut ws = m.workspace();
    let mut rng = Rng(7);
    let mut worst: f64 = 0.0;
    let mut worst_t: f64 = 0.0;
    for _ in 0..20 {
        let pose = random_pose(&mut rng, &m);
        let a = m.mass_matrix(&mut ws, &pose).unwrap();
        // Polarization: T(e_j + e_k) − T(e_j − e_k) = 2 A_jk for T = ½ Ẋᵀ A Ẋ.
        let mut a_fd = Matrix4::zeros();
        for j in 0..4 {
            for k in 0..4 {
                let mut p = unit(j);
                let mut q = unit(j);
                p[k] += 1.0;
                q[k] -= 1.0;
                a_fd[(j, k)] =
                    0.5 * (kinetic_fd(&m, &geo, &pose, &p) - kinetic_fd(&m, &geo, &pose, &q));
            }
        }
        worst = worst.max((a - a_fd).amax() / a_fd.amax());
        assert!((a - a.transpose()).amax() < 1e-14);
        // The model's body-by-body kinetic energy agrees with the FD one.
        let tw = random_twist(&mut rng, 1.0, 3.0);
        let e = m.energies(&mut ws, &pose, &tw).unwrap();
        let t_fd = kinetic_fd(&m, &geo, &pose, &tw4(&tw));
        worst_t = worst_t.max((e.kinetic() - t_fd).abs() / t_fd);
        let x = Vector4::from(tw4(&tw));
        worst_t = worst_t.max(((0.5 * x.transpose() * a * x)[0] - t_fd).abs() / t_fd);
    }
    assert!(worst < 1e-8, "A vs Hessian rel error {worst:e}");
    assert!(worst_t < 1e-8, "T rel error {worst_t:e}");
    println!("A vs Hessian of body kinetic energy: rel {worst:e}; T: rel {worst_t:e}");
}

#[test]
fn equations_of_motion_equal_numerical_lagrange_equations() {
    let m = model_with_armature();
    let geo = TestGeo {
        p: m.params().clone(),
    };
    let mut ws = m.workspace();
    let mut rng = Rng(8);
    let mut worst: f64 = 0.0;
    for _ in 0..6 {
        let pose = random_pose(&mut rng, &m);
        let tw = random_twist(&mut rng, 1.0, 3.0);
        let acc = random_twist(&mut rng, 5.0, 10.0);
        let (x, xd, xdd) = (pose, tw4(&tw), tw4(&acc));
        // p_j(X, Ẋ) = ∂T/∂Ẋ_j: central difference in Ẋ, exact for a quadratic form.
        let momentum = |pose: &Pose, xd: &[f64; 4], j: usize| {
            let mut a = *xd;
            let mut b = *xd;
            a[j] += 0.5;
            b[j] -= 0.5;
            kinetic_fd(&m, &geo, pose, &a) - kinetic_fd(&m, &geo, pose, &b)
        };
        let mut lagrange = Vector4::zeros();
        for j in 0..4 {
            // d/dt p_j along X(s) = X + sẊ + s²/2 Ẍ, Ẋ(s) = Ẋ + sẌ.
            let dpdt = d1(
                |s| {
                    let mut xs = [0.0; 4];
                    let mut vs = [0.0; 4];
                    for k in 0..4 {
                        xs[k] = s * xd[k] + 0.5 * s * s * xdd[k];
                        vs[k] = xd[k] + s * xdd[k];
                    }
                    momentum(&shifted(&x, &xs, 1.0), &vs, j)
                },
                1e-3,
            );
            let dtdx = d1(
                |s| kinetic_fd(&m, &geo, &shifted(&x, &unit(j), s), &xd),
                1e-3,
            );
            let dvdx = d1(
                |s| potential_test(&m, &geo, &shifted(&x, &unit(j), s)),
                1e-3,
            );
            lagrange[j] = dpdt - dtdx + dvdx;
        }
        m.dynamics_terms(&mut ws, &pose, &tw).unwrap();
        let model_side = ws.mass_matrix() * Vector4::from(xdd) + ws.bias();
        worst = worst.max((model_side - lagrange).amax());
        // Inverse dynamics: the actuators' generalized force Jᵀτ equals Lagrange's.
        let tau = m.inverse_dynamics(&mut ws, &pose, &tw, &acc).unwrap();
        let q_gen = ws.jacobian().transpose() * Vector4::from(tau);
        worst = worst.max((q_gen - lagrange).amax());
    }
    assert!(worst < 1e-6, "Lagrange mismatch {worst:e}");
    println!("A Ẍ + b vs numerical Lagrange equations: max abs {worst:e} (N, N·m)");
}

/// Bounded smooth test torques: holding torques + a PD pull towards home + random
/// sinusoids.
struct TorqueLaw {
    hold: [f64; 4],
    q_home: [f64; 4],
    amp: [[f64; 3]; 4],
    freq: [[f64; 3]; 4],
    phase: [[f64; 3]; 4],
}

impl TorqueLaw {
    fn new(m: &Quattro, rng: &mut Rng, amplitude: f64) -> Self {
        let mut ws = m.workspace();
        let hold = m.static_torques(&mut ws, &m.home_pose()).unwrap();
        let q_home = m.inverse_kinematics(&mut ws, &m.home_pose()).unwrap();
        let mut t = TorqueLaw {
            hold,
            q_home,
            amp: [[0.0; 3]; 4],
            freq: [[0.0; 3]; 4],
            phase: [[0.0; 3]; 4],
        };
        for i in 0..4 {
            for k in 0..3 {
                t.amp[i][k] = amplitude * rng.uniform(0.2, 1.0);
                t.freq[i][k] = rng.uniform(0.3, 3.0) * 2.0 * std::f64::consts::PI;
                t.phase[i][k] = rng.uniform(0.0, 6.3);
            }
        }
        t
    }
    fn eval(&self, t: f64, q: &[f64; 4], qd: &[f64; 4]) -> [f64; 4] {
        let mut tau = [0.0; 4];
        for i in 0..4 {
            tau[i] = self.hold[i] + 30.0 * (self.q_home[i] - q[i]) - 0.5 * qd[i];
            for k in 0..3 {
                tau[i] += self.amp[i][k] * (self.freq[i][k] * t + self.phase[i][k]).sin();
            }
        }
        tau
    }
}

/// Augmented RHS: the 8 states plus the net actuator work ∫ Σ (τ − τ_f) q̇ dt and the
/// friction work ∫ Σ τ_f q̇ dt.
fn rhs(
    m: &Quattro,
    ws: &mut QuattroWorkspace,
    law: &TorqueLaw,
    t: f64,
    y: &[f64; 10],
) -> [f64; 10] {
    let mut x = [0.0; 8];
    x.copy_from_slice(&y[..8]);
    let (pose, tw) = state_to_pose_twist(&x);
    let qd = m.velocity_kinematics(ws, &pose, &tw).unwrap();
    let q: [f64; 4] = std::array::from_fn(|i| ws.leg(i).q);
    let tau = law.eval(t, &q, &qd);
    let mut dx = [0.0; 8];
    m.derivatives(ws, &x, &tau, &mut dx).unwrap();
    let p = m.params();
    let mut out = [0.0; 10];
    out[..8].copy_from_slice(&dx);
    for i in 0..4 {
        let tf = p.viscous[i] * qd[i];
        out[8] += (tau[i] - tf) * qd[i];
        out[9] += tf * qd[i];
    }
    out
}

fn rk4_energy_run(m: &Quattro, law: &TorqueLaw, dt: f64, t_end: f64) -> (f64, f64, f64, f64) {
    let mut ws = m.workspace();
    let home = m.home_pose();
    let mut y = [0.0; 10];
    y[..8].copy_from_slice(&pose_twist_to_state(&home, &Twist::ZERO));
    let e0 = m.energies(&mut ws, &home, &Twist::ZERO).unwrap().total();
    let steps = (t_end / dt).round() as usize;
    let mut excursion: f64 = 0.0;
    for n in 0..steps {
        let t = n as f64 * dt;
        let k1 = rhs(m, &mut ws, law, t, &y);
        let y2: [f64; 10] = std::array::from_fn(|i| y[i] + 0.5 * dt * k1[i]);
        let k2 = rhs(m, &mut ws, law, t + 0.5 * dt, &y2);
        let y3: [f64; 10] = std::array::from_fn(|i| y[i] + 0.5 * dt * k2[i]);
        let k3 = rhs(m, &mut ws, law, t + 0.5 * dt, &y3);
        let y4: [f64; 10] = std::array::from_fn(|i| y[i] + dt * k3[i]);
        let k4 = rhs(m, &mut ws, law, t + dt, &y4);
        for i in 0..10 {
            y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        excursion = excursion.max((V3::new(y[0], y[1], y[2]) - home.t).norm());
    }
    let mut x = [0.0; 8];
    x.copy_from_slice(&y[..8]);
    let (pose, tw) = state_to_pose_twist(&x);
    let e1 = m.energies(&mut ws, &pose, &tw).unwrap().total();
    (e1 - e0, y[8], y[9], excursion)
}

#[test]
fn energy_balance_under_random_smooth_torques() {
    let m = model_with_armature();
    let mut rng = Rng(9);
    let law = TorqueLaw::new(&m, &mut rng, 1.0);
    let (de, work, _, exc) = rk4_energy_run(&m, &law, 1e-3, 5.0);
    let (de2, work2, _, _) = rk4_energy_run(&m, &law, 2e-3, 5.0);
    let err = (de - work).abs();
    let err2 = (de2 - work2).abs();
    println!(
        "energy balance over 5 s (RK4 dt = 1 ms): Δ(T+V) = {de:.9} J, ∫τ·q̇ = {work:.9} J, error {err:.3e} J (dt = 2 ms: {err2:.3e} J), max excursion {exc:.4} m"
    );
    assert!(exc > 0.01, "the test motion must move the nacelle");
    assert!(work.abs() > 0.1 || de.abs() > 0.1);
    assert!(err < 1e-7, "energy balance error {err:e}");

    // With viscous friction the actuators' net work still balances and friction dissipates.
    let mf = Quattro::new(QuattroParams {
        viscous: [0.05, 0.04, 0.06, 0.05],
        ..m.params().clone()
    })
    .unwrap();
    let (de, work, diss, _) = rk4_energy_run(&mf, &law, 1e-3, 5.0);
    println!(
        "with viscous friction: Δ(T+V) = {de:.9} J, net work {work:.9} J, dissipated {diss:.6} J"
    );
    assert!(diss > 1e-3);
    assert!((de - work).abs() < 1e-7);
}

#[test]
fn static_torques_satisfy_virtual_work_and_hold_the_pose() {
    let m = model_with_armature();
    let geo = TestGeo {
        p: m.params().clone(),
    };
    let mut ws = m.workspace();
    let mut rng = Rng(10);
    let mut worst_vw: f64 = 0.0;
    let mut worst_acc: f64 = 0.0;
    let mut poses = vec![m.home_pose()];
    for _ in 0..5 {
        poses.push(random_pose(&mut rng, &m));
    }
    for pose in &poses {
        let tau = m.static_torques(&mut ws, pose).unwrap();
        // Virtual work, with δq from the IK itself (no Jacobian): Σ τ_i δq_i = δV.
        for _ in 0..4 {
            let dir = [
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
            ];
            let work = d1_6(
                |s| {
                    let mut w = m.workspace();
                    let q = m
                        .inverse_kinematics(&mut w, &shifted(pose, &dir, s))
                        .unwrap();
                    (0..4).map(|i| tau[i] * q[i]).sum::<f64>()
                },
                1e-3,
            );
            let dv = d1_6(|s| potential_test(&m, &geo, &shifted(pose, &dir, s)), 1e-3);
            worst_vw = worst_vw.max((work - dv).abs());
        }
        // Jᵀ τ = ∂V/∂X (the weight wrench), gradient by finite differences.
        m.inverse_jacobian(&mut ws, pose).unwrap();
        let jt_tau = ws.jacobian().transpose() * Vector4::from(tau);
        for j in 0..4 {
            let dv = d1_6(
                |s| potential_test(&m, &geo, &shifted(pose, &unit(j), s)),
                1e-3,
            );
            worst_vw = worst_vw.max((jt_tau[j] - dv).abs());
        }
        let acc = m
            .forward_dynamics(&mut ws, pose, &Twist::ZERO, &tau)
            .unwrap();
        worst_acc = worst_acc.max(acc.v.amax()).max(acc.wz.abs());
    }
    assert!(worst_vw < 1e-9, "virtual work error {worst_vw:e}");
    assert!(worst_acc < 1e-9, "holding acceleration {worst_acc:e}");
    let h = m.static_torques(&mut ws, &m.home_pose()).unwrap();
    println!(
        "static: virtual work err {worst_vw:e}, residual accel {worst_acc:e}; home τ = {h:?} N·m"
    );
}

#[test]
fn inverse_and_forward_dynamics_round_trip() {
    let m = Quattro::new(QuattroParams {
        viscous: [0.05, 0.04, 0.06, 0.05],
        coulomb: [0.2, 0.1, 0.15, 0.3],
        armature: [0.01; 4],
        ..QuattroParams::default()
    })
    .unwrap();
    let mut ws = m.workspace();
    let mut rng = Rng(11);
    let (mut e_acc, mut e_tau): (f64, f64) = (0.0, 0.0);
    for _ in 0..200 {
        let pose = random_pose(&mut rng, &m);
        let tw = random_twist(&mut rng, 1.0, 3.0);
        let acc = random_twist(&mut rng, 10.0, 20.0);
        let tau = m.inverse_dynamics(&mut ws, &pose, &tw, &acc).unwrap();
        let back = m.forward_dynamics(&mut ws, &pose, &tw, &tau).unwrap();
        e_acc = e_acc
            .max((back.v - acc.v).amax())
            .max((back.wz - acc.wz).abs());
        let tau_r: [f64; 4] = std::array::from_fn(|_| rng.uniform(-20.0, 20.0));
        let a = m.forward_dynamics(&mut ws, &pose, &tw, &tau_r).unwrap();
        let t2 = m.inverse_dynamics(&mut ws, &pose, &tw, &a).unwrap();
        for i in 0..4 {
            e_tau = e_tau.max((t2[i] - tau_r[i]).abs() / 20.0);
        }
    }
    assert!(e_acc < 1e-10 && e_tau < 1e-10, "{e_acc:e} {e_tau:e}");
    println!("ID/FD round trip: accel abs {e_acc:e}, torque rel {e_tau:e}");
}

#[test]
fn computed_torque_linearises_and_tracks_with_sensor_feedback() {
    let m = model();
    let mut ws = m.workspace();
    let mut rng = Rng(12);
    // Γ = Â u + ĥ gives Ẍ = u exactly with the exact model (eq. 52).
    for _ in 0..50 {
        let pose = random_pose(&mut rng, &m);
        let tw = random_twist(&mut rng, 1.0, 3.0);
        let u = random_twist(&mut rng, 5.0, 10.0);
        let g = m.computed_torque(&mut ws, &pose, &tw, &u).unwrap();
        let a = m.forward_dynamics(&mut ws, &pose, &tw, &g).unwrap();
        assert!((a.v - u.v).amax() < 1e-10 && (a.wz - u.wz).abs() < 1e-10);
    }
    // Sensor-based computed torque (eq. 54) tracking a circle from a 1 cm / 0.05 rad offset.
    let home = m.home_pose();
    let (rad, w0) = (0.05, 2.0);
    let reference = |t: f64| Reference {
        pose: Pose {
            t: home.t + V3::new(rad * (w0 * t).cos(), rad * (w0 * t).sin(), 0.0),
            theta: 0.1 * (w0 * t).sin(),
        },
        twist: Twist {
            v: V3::new(-rad * w0 * (w0 * t).sin(), rad * w0 * (w0 * t).cos(), 0.0),
            wz: 0.1 * w0 * (w0 * t).cos(),
        },
        accel: Twist {
            v: V3::new(
                -rad * w0 * w0 * (w0 * t).cos(),
                -rad * w0 * w0 * (w0 * t).sin(),
                0.0,
            ),
            wz: -0.1 * w0 * w0 * (w0 * t).sin(),
        },
    };
    let gains = PdGains::critically_damped(20.0);
    let mut pose = Pose {
        t: home.t + V3::new(rad + 0.01, 0.0, -0.01),
        theta: 0.05,
    };
    let mut tw = Twist::ZERO;
    let dt = 1e-3;
    let mut wsc = m.workspace();
    let mut f = |t: f64, x: &[f64; 8]| -> [f64; 8] {
        let (p, v) = state_to_pose_twist(x);
        let meas = m.sensor_signals(&mut wsc, &p, &v).unwrap();
        let (tau, _) = m
            .sensor_computed_torque(&mut wsc, &meas, &reference(t), &gains)
            .unwrap();
        let mut dx = [0.0; 8];
        m.derivatives(&mut wsc, x, &tau, &mut dx).unwrap();
        dx
    };
    let mut x = pose_twist_to_state(&pose, &tw);
    for n in 0..3000 {
        let t = n as f64 * dt;
        let k1 = f(t, &x);
        let k2 = f(
            t + 0.5 * dt,
            &std::array::from_fn(|i| x[i] + 0.5 * dt * k1[i]),
        );
        let k3 = f(
            t + 0.5 * dt,
            &std::array::from_fn(|i| x[i] + 0.5 * dt * k2[i]),
        );
        let k4 = f(t + dt, &std::array::from_fn(|i| x[i] + dt * k3[i]));
        for i in 0..8 {
            x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
    (pose, tw) = state_to_pose_twist(&x);
    let r = reference(3.0);
    let e = (pose.t - r.pose.t)
        .amax()
        .max((pose.theta - r.pose.theta).abs());
    let ev = (tw.v - r.twist.v).amax().max((tw.wz - r.twist.wz).abs());
    println!("sensor-based CTC: pose error after 3 s = {e:e}, twist error {ev:e}");
    // Exact closed loop: e(t) = (e0 + (ė0 + ω e0) t) e^{−ωt}, ≈ 1e-24 at 3 s; RK4 rules.
    assert!(e < 1e-8 && ev < 1e-7, "{e:e} {ev:e}");
}

// ---------------------------------- error paths ----------------------------------

#[test]
fn unreachable_pose_is_an_error() {
    let m = model();
    let mut ws = m.workspace();
    let far = Pose {
        t: V3::new(0.0, 0.0, -2.0),
        theta: 0.0,
    };
    match m.inverse_kinematics(&mut ws, &far) {
        Err(QuattroError::Unreachable { ratio, .. }) => assert!(ratio.abs() > 1.0),
        other => panic!("expected Unreachable, got {other:?}"),
    }
    assert!(m
        .forward_dynamics(&mut ws, &far, &Twist::ZERO, &[0.0; 4])
        .is_err());
    let msg = m.inverse_kinematics(&mut ws, &far).unwrap_err().to_string();
    assert!(msg.contains("leg") && msg.contains("workspace"), "{msg}");
    // Forward kinematics of impossible actuator angles fails cleanly.
    assert!(m
        .forward_kinematics(&mut ws, &[3.0, -3.0, 3.0, -3.0], &m.home_pose())
        .is_err());
}

#[test]
fn near_serial_singularity_is_an_error() {
    let m = model();
    let mut ws = m.workspace();
    // Bisect the lowest reachable height below home: there the legs stretch out and
    // y_p·x_a → 0 (the parallel-manipulator paper, eq. 38).
    let ok = |z: f64, ws: &mut QuattroWorkspace| {
        let p = Pose {
            t: V3::new(0.0, 0.0, z),
            theta: 0.0,
        };
        !matches!(
            m.inverse_kinematics(ws, &p),
            Err(QuattroError::Unreachable { .. })
        )
    };
    let (mut lo, mut hi) = (-2.0, m.home_height());
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if ok(mid, &mut ws) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let p = Pose {
        t: V3::new(0.0, 0.0, hi + 1e-9),
        theta: 0.0,
    };
    match m.inverse_kinematics(&mut ws, &p) {
        Err(QuattroError::SerialSingularity { measure, tol, .. }) => {
            assert!(measure.abs() < tol);
        }
        other => panic!("expected SerialSingularity, got {other:?}"),
    }
    assert!(m
        .forward_dynamics(&mut ws, &p, &Twist::ZERO, &[0.0; 4])
        .is_err());
    // A tighter threshold accepts the same pose.
    let loose = Quattro::new(QuattroParams {
        serial_singularity_tol: 1e-9,
        ..QuattroParams::default()
    })
    .unwrap();
    let mut wl = loose.workspace();
    loose.inverse_kinematics(&mut wl, &p).unwrap();
    assert!(wl.leg(0).singularity_measure < 1e-3);
}

#[test]
fn non_finite_inputs_are_errors() {
    let m = model();
    let mut ws = m.workspace();
    let home = m.home_pose();
    let nan_pose = Pose {
        t: V3::new(f64::NAN, 0.0, -0.8),
        theta: 0.0,
    };
    assert!(matches!(
        m.inverse_kinematics(&mut ws, &nan_pose),
        Err(QuattroError::NonFinite { .. })
    ));
    let bad_tw = Twist {
        v: V3::zeros(),
        wz: f64::INFINITY,
    };
    assert!(matches!(
        m.forward_dynamics(&mut ws, &home, &bad_tw, &[0.0; 4]),
        Err(QuattroError::NonFinite { .. })
    ));
    assert!(matches!(
        m.forward_dynamics(&mut ws, &home, &Twist::ZERO, &[0.0, f64::NAN, 0.0, 0.0]),
        Err(QuattroError::NonFinite { .. })
    ));
    assert!(matches!(
        m.inverse_dynamics(&mut ws, &home, &Twist::ZERO, &bad_tw),
        Err(QuattroError::NonFinite { .. })
    ));
    let mut x = pose_twist_to_state(&home, &Twist::ZERO);
    x[3] = f64::NAN;
    let mut dx = [0.0; 8];
    assert!(m.derivatives(&mut ws, &x, &[0.0; 4], &mut dx).is_err());
    let mut meas = m.sensor_signals(&mut ws, &home, &Twist::ZERO).unwrap();
    meas.forearm_dir[2].y = f64::NAN;
    assert!(m.estimate_state(&meas).is_err());
    assert!(m
        .forward_kinematics(&mut ws, &[0.5, f64::NAN, 0.5, 0.5], &home)
        .is_err());
}

#[test]
fn invalid_parameters_are_rejected_with_clear_messages() {
    let e = Quattro::new(QuattroParams {
        arm_mass: -1.0,
        ..QuattroParams::default()
    })
    .unwrap_err();
    assert_eq!(e.to_string(), "arm.mass = -1 must be > 0");
    let e = Quattro::new(QuattroParams {
        forearm_length: f64::NAN,
        ..QuattroParams::default()
    })
    .unwrap_err();
    assert!(e.to_string().starts_with("forearm.length = NaN"));
    let e = Quattro::new(QuattroParams {
        viscous: [0.0, 0.0, -0.1, 0.0],
        ..QuattroParams::default()
    })
    .unwrap_err();
    assert_eq!(e.to_string(), "joint[3].viscous = -0.1 must be >= 0");
    let e = Quattro::new(QuattroParams {
        forearm_length: 0.3,
        ..QuattroParams::default()
    })
    .unwrap_err();
    assert!(
        e.to_string().contains("forearm.length = 0.3 must exceed"),
        "{e}"
    );
    assert!(Quattro::new(QuattroParams {
        nacelle_h: 0.0,
        ..QuattroParams::default()
    })
    .is_err());
}

#[test]
fn parallel_singularity_is_an_error_for_inverse_models_only() {
    let m = model();
    let mut ws = m.workspace();
    let home = m.home_pose();
    // Turning the nacelle by about 90° at the home point drives the direction matrix
    // through det = 0 (the rotation is no longer controlled by the legs): bisect it.
    let det = |theta: f64, ws: &mut QuattroWorkspace| {
        m.inverse_kinematics(ws, &Pose { t: home.t, theta })
            .unwrap();
        ws.parallel_measure()
    };
    let (mut lo, mut hi) = (1.0, 2.0);
    assert!(det(lo, &mut ws) > 0.0 && det(hi, &mut ws) < 0.0);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if det(mid, &mut ws) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let p = Pose {
        t: home.t,
        theta: lo,
    };
    println!("parallel singularity at theta = {lo:.12} rad");
    assert!(matches!(
        m.static_torques(&mut ws, &p),
        Err(QuattroError::ParallelSingularity { .. })
    ));
    assert!(matches!(
        m.inverse_dynamics(&mut ws, &p, &Twist::ZERO, &Twist::ZERO),
        Err(QuattroError::ParallelSingularity { .. })
    ));
    assert!(matches!(
        m.forward_velocity(&mut ws, &p, &[0.0; 4]),
        Err(QuattroError::ParallelSingularity { .. })
    ));
    let q = m.inverse_kinematics(&mut ws, &p).unwrap();
    assert!(m.forward_kinematics(&mut ws, &q, &p).is_err());
    // The Cartesian mass matrix stays positive definite: forward dynamics is defined.
    let a = m
        .forward_dynamics(&mut ws, &p, &Twist::ZERO, &[0.0; 4])
        .unwrap();
    assert!(a.v.iter().all(|x| x.is_finite()) && a.wz.is_finite());
}

#[test]
fn coulomb_friction_is_tanh_regularised() {
    // Oracle: inverse dynamics with friction minus without = c_v q̇ + c_c tanh(q̇ / v_eps),
    // with q̇ from the frictionless model; continuous through q̇ = 0 (no sign jump).
    let p = QuattroParams {
        viscous: [0.05, 0.04, 0.06, 0.05],
        coulomb: [0.2, 0.1, 0.15, 0.3],
        friction_velocity: 2e-3,
        ..QuattroParams::default()
    };
    let mf = Quattro::new(p.clone()).unwrap();
    let m0 = model();
    let mut ws = m0.workspace();
    let mut rng = Rng(41);
    let mut worst: f64 = 0.0;
    for k in 0..60 {
        let pose = random_pose(&mut rng, &m0);
        // Small twists put q̇ inside the regularisation band, large ones outside it.
        let scale = if k % 2 == 0 { 1e-3 } else { 1.0 };
        let tw = random_twist(&mut rng, scale, scale);
        let acc = random_twist(&mut rng, 5.0, 10.0);
        let qd = m0.velocity_kinematics(&mut ws, &pose, &tw).unwrap();
        let t0 = m0.inverse_dynamics(&mut ws, &pose, &tw, &acc).unwrap();
        let t1 = mf.inverse_dynamics(&mut ws, &pose, &tw, &acc).unwrap();
        for i in 0..4 {
            let want = p.viscous[i] * qd[i] + p.coulomb[i] * (qd[i] / p.friction_velocity).tanh();
            worst = worst.max((t1[i] - t0[i] - want).abs());
        }
    }
    println!("Quattro friction vs tanh oracle: {worst:.2e} N·m");
    assert!(worst < 1e-11);
    let at_rest = mf
        .inverse_dynamics(&mut ws, &mf.home_pose(), &Twist::ZERO, &Twist::ZERO)
        .unwrap();
    let rest0 = m0
        .inverse_dynamics(&mut ws, &m0.home_pose(), &Twist::ZERO, &Twist::ZERO)
        .unwrap();
    for i in 0..4 {
        assert!((at_rest[i] - rest0[i]).abs() < 1e-12);
    }
}
