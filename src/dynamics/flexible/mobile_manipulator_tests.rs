//! Tests of the Gibbs–Appell mobile manipulator against independent oracles:
//! - an energy oracle that integrates ½μ|v|² + ½ΩᵀJΩ over every link by quadrature with
//!   velocities from finite differences of a separate forward-kinematics routine (no
//!   recursion), in the unconstrained coordinates ξ = (Θ, X, Z, φ, θ_R, θ_L);
//! - Maggi's equations built numerically from that T, V and D: for the nonholonomic base
//!   they are Σ_r Φ_rk [d/dt ∂T/∂ξ̇_r − ∂T/∂ξ_r + ∂V/∂ξ_r + ∂D/∂ξ̇_r − Q_r] = 0 with
//!   ξ̇ = Φ(ξ) u (u the quasi-velocities): projecting the unconstrained Lagrange equations
//!   on the admissible directions eliminates the constraint multipliers, which is exactly
//!   what Gibbs–Appell does; the two must agree term by term;
//! - energy balance with RK4, closed-form platform accelerations, the rigid limit.

use super::mobile_manipulator::{joint_twist, paper_to_world};
use super::*;
use crate::dynamics::flexible::quadrature::GaussLegendre;
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};

// ---------------------------------------------------------------- independent kinematics

fn rx(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}
fn ry(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}
fn rz(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// Quadrature points of every link: (link, η, weight).
fn link_points(model: &MobileManipulator) -> Vec<(usize, f64, f64)> {
    let g = GaussLegendre::new(30).unwrap();
    let mut pts = Vec::new();
    for (i, l) in model.links().iter().enumerate() {
        for (eta, w) in g.composite(0.0, l.length(), 4) {
            pts.push((i, eta, w));
        }
    }
    pts
}

/// Everything the energy needs at one configuration ξ = (Θ, X, Z, φ, θ_R, θ_L).
struct Snapshot {
    /// Positions of the quadrature points (paper inertial frame).
    points: Vec<Vector3<f64>>,
    /// Absolute rotation of every link frame.
    frames: Vec<Matrix3<f64>>,
    tip: Vector3<f64>,
    g: Vector3<f64>,
}

fn snapshot(model: &MobileManipulator, pts: &[(usize, f64, f64)], xi: &[f64]) -> Snapshot {
    let nt = model.layout().theta;
    let (x, z, phi) = (xi[nt], xi[nt + 1], xi[nt + 2]);
    let pf = model.params().platform;
    let r0 = ry(phi);
    let a = Vector3::new(x, 0.0, z);
    let g = a + r0 * Vector3::new(pf.com_offset, 0.0, 0.0);
    let mut o = g + r0 * Vector3::new(0.0, pf.base_height, 0.0);
    let mut r = r0;
    let mut frames = Vec::new();
    let mut origins = Vec::new();
    for (i, l) in model.links().iter().enumerate() {
        r = r * rx(joint_twist(i + 1)) * rz(xi[l.offset()]);
        frames.push(r);
        origins.push(o);
        let mut tip = Vector3::new(l.length(), 0.0, 0.0);
        let mut th = Vector3::zeros();
        for (j, md) in l.modes().iter().enumerate() {
            let s = md.sample(l.length());
            tip += s.r * xi[l.offset() + 1 + j];
            th += s.theta * xi[l.offset() + 1 + j];
        }
        o += r * tip;
        // E′ = Rz(θz) Ry(θy) Rx(θx), composed here by products.
        r = r * rz(th.z) * ry(th.y) * rx(th.x);
    }
    let tip = o;
    let points = pts
        .iter()
        .map(|&(i, eta, _)| {
            let l = &model.links()[i];
            let mut rho = Vector3::new(eta, 0.0, 0.0);
            for (j, md) in l.modes().iter().enumerate() {
                rho += md.sample(eta).r * xi[l.offset() + 1 + j];
            }
            origins[i] + frames[i] * rho
        })
        .collect();
    Snapshot {
        points,
        frames,
        tip,
        g,
    }
}

fn n_xi(model: &MobileManipulator) -> usize {
    model.layout().theta + 5
}

/// ξ̇ = Φ(ξ) u.
fn phi_matrix(model: &MobileManipulator, phi: f64) -> DMatrix<f64> {
    let l = model.layout();
    let pf = model.params().platform;
    let mut m = DMatrix::zeros(n_xi(model), l.quasi);
    for k in 0..l.theta {
        m[(k, k)] = 1.0;
    }
    let (va, pd) = (l.theta, l.theta + 1);
    m[(l.theta, va)] = phi.cos(); // Ẋ
    m[(l.theta + 1, va)] = -phi.sin(); // Ż
    m[(l.theta + 2, pd)] = 1.0;
    m[(l.theta + 3, va)] = 1.0 / pf.wheel_radius;
    m[(l.theta + 3, pd)] = pf.half_track / pf.wheel_radius;
    m[(l.theta + 4, va)] = 1.0 / pf.wheel_radius;
    m[(l.theta + 4, pd)] = -pf.half_track / pf.wheel_radius;
    m
}

/// Mass matrix of T(ξ, ξ̇) = ½ ξ̇ᵀ M(ξ) ξ̇ in the unconstrained coordinates.
fn oracle_mass_matrix(
    model: &MobileManipulator,
    pts: &[(usize, f64, f64)],
    xi: &[f64],
) -> DMatrix<f64> {
    let n = n_xi(model);
    let nl = model.links().len();
    let h = 1e-3;
    // Jacobians by 4th-order central differences of the snapshot.
    let mut jp = vec![DMatrix::<f64>::zeros(3, n); pts.len()];
    let mut jw = vec![DMatrix::<f64>::zeros(3, n); nl];
    let mut jt = DMatrix::<f64>::zeros(3, n);
    let mut jg = DMatrix::<f64>::zeros(3, n);
    let base = snapshot(model, pts, xi);
    for r in 0..n {
        let snaps: Vec<Snapshot> = [-2.0 * h, -h, h, 2.0 * h]
            .iter()
            .map(|&st| {
                let mut x = xi.to_vec();
                x[r] += st;
                snapshot(model, pts, &x)
            })
            .collect();
        let comb3 = |f: &dyn Fn(&Snapshot) -> Vector3<f64>| {
            (f(&snaps[0]) - f(&snaps[1]) * 8.0 + f(&snaps[2]) * 8.0 - f(&snaps[3])) / (12.0 * h)
        };
        for (k, col) in jp.iter_mut().enumerate() {
            col.set_column(r, &comb3(&|s: &Snapshot| s.points[k]));
        }
        jt.set_column(r, &comb3(&|s: &Snapshot| s.tip));
        jg.set_column(r, &comb3(&|s: &Snapshot| s.g));
        for (i, col) in jw.iter_mut().enumerate() {
            let dr = (snaps[0].frames[i] - snaps[1].frames[i] * 8.0 + snaps[2].frames[i] * 8.0
                - snaps[3].frames[i])
                / (12.0 * h);
            let w = dr * base.frames[i].transpose();
            let ww = Vector3::new(
                w[(2, 1)] - w[(1, 2)],
                w[(0, 2)] - w[(2, 0)],
                w[(1, 0)] - w[(0, 1)],
            ) * 0.5;
            col.set_column(r, &(base.frames[i].transpose() * ww));
        }
    }
    let p = model.params();
    let mut m = DMatrix::<f64>::zeros(n, n);
    for (k, &(i, eta, w)) in pts.iter().enumerate() {
        let l = &model.links()[i];
        let sec = l.section();
        let rho = p.links[i].density;
        let jdiag = Matrix3::from_diagonal(&(Vector3::new(sec.polar, sec.iy, sec.iz) * rho));
        m += jp[k].transpose() * &jp[k] * (w * rho * sec.area);
        // Section angular velocity Ω = ω_i + θ̇(η) in frame i.
        let mut jo = jw[i].clone();
        for (j, md) in l.modes().iter().enumerate() {
            let th = md.sample(eta).theta;
            for a in 0..3 {
                jo[(a, l.offset() + 1 + j)] += th[a];
            }
        }
        m += jo.transpose() * jdiag * &jo * w;
    }
    m += jt.transpose() * &jt * p.tip_mass;
    m += jg.transpose() * &jg * p.platform.mass;
    let nt = model.layout().theta;
    m[(nt + 2, nt + 2)] += p.platform.yaw_inertia;
    m[(nt + 3, nt + 3)] += p.platform.wheel_inertia;
    m[(nt + 4, nt + 4)] += p.platform.wheel_inertia;
    m
}

/// V(ξ): gravity of links and tip mass + strain energy by quadrature of eq. (39).
fn oracle_potential(model: &MobileManipulator, pts: &[(usize, f64, f64)], xi: &[f64]) -> f64 {
    let s = snapshot(model, pts, xi);
    let p = model.params();
    let mut v = 0.0;
    for (k, &(i, eta, w)) in pts.iter().enumerate() {
        let l = &model.links()[i];
        let sec = l.section();
        let lp = &p.links[i];
        v += w * lp.density * sec.area * p.gravity * s.points[k].y;
        // Strain fields at η.
        let (mut dux, mut phy, mut phz, mut dthx, mut dthy, mut dthz) =
            (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        for (j, md) in l.modes().iter().enumerate() {
            let sm = md.sample(eta);
            let dj = xi[l.offset() + 1 + j];
            dux += sm.dr.x * dj;
            phz += (sm.dr.y - sm.theta.z) * dj;
            phy += (-sm.dr.z - sm.theta.y) * dj;
            dthx += sm.dtheta.x * dj;
            dthy += sm.dtheta.y * dj;
            dthz += sm.dtheta.z * dj;
        }
        let e = lp.youngs_modulus;
        let g = l.shear_modulus();
        v += 0.5
            * w
            * (sec.shear_factor * g * sec.area * (phy * phy + phz * phz)
                + e * sec.iy * dthy * dthy
                + e * sec.iz * dthz * dthz
                + e * sec.area * dux * dux
                + g * sec.torsion_constant * dthx * dthx);
    }
    v + p.tip_mass * p.gravity * s.tip.y
}

/// ∂D/∂ξ̇ from eq. (44) by quadrature (non-zero on the modal coordinates only).
fn oracle_damping_force(model: &MobileManipulator, xid: &[f64]) -> DVector<f64> {
    let g = GaussLegendre::new(30).unwrap();
    let mut out = DVector::zeros(n_xi(model));
    for (i, l) in model.links().iter().enumerate() {
        let lp = &model.params().links[i];
        let sec = l.section();
        for (eta, w) in g.composite(0.0, l.length(), 4) {
            let (mut vy, mut vz, mut cy, mut cz) = (0.0, 0.0, 0.0, 0.0);
            // Axial strain rate ∂²u/∂η∂t and twist-rate rate ∂²θx/∂η∂t.
            let (mut ea, mut tw) = (0.0, 0.0);
            for (j, md) in l.modes().iter().enumerate() {
                let s = md.sample(eta);
                let dj = xid[l.offset() + 1 + j];
                vy += s.r.y * dj;
                vz += s.r.z * dj;
                cy += s.d2r.y * dj;
                cz += s.d2r.z * dj;
                ea += s.dr.x * dj;
                tw += s.dtheta.x * dj;
            }
            let g_over_e = 1.0 / (2.0 * (1.0 + lp.poisson_ratio));
            for (j, md) in l.modes().iter().enumerate() {
                let s = md.sample(eta);
                out[l.offset() + 1 + j] += w
                    * (lp.air_damping * (s.r.y * vy + s.r.z * vz)
                        + lp.kelvin_voigt
                            * (sec.iz * s.d2r.y * cy
                                + sec.iy * s.d2r.z * cz
                                + sec.area * s.dr.x * ea
                                + g_over_e * sec.torsion_constant * s.dtheta.x * tw));
            }
        }
    }
    out
}

// ---------------------------------------------------------------------------- helpers

/// Deterministic pseudo-random numbers, uniform in [−1, 1) (also used by paper_inertia.rs).
pub(super) struct Lcg(pub(super) u64);
impl Lcg {
    pub(super) fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64) / ((1u64 << 53) as f64) * 2.0 - 1.0
    }
}

/// Random Θ, u, ξ (with platform pose) for a model.
fn random_state(model: &MobileManipulator, rng: &mut Lcg) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let l = model.layout();
    let mut theta = vec![0.0; l.theta];
    let mut u = vec![0.0; l.quasi];
    for lm in model.links() {
        theta[lm.offset()] = 1.5 * rng.next();
        u[lm.offset()] = 1.5 * rng.next();
        for j in 0..lm.modes().len() {
            theta[lm.offset() + 1 + j] = 0.02 * rng.next();
            u[lm.offset() + 1 + j] = 0.5 * rng.next();
        }
    }
    u[l.theta] = rng.next();
    u[l.theta + 1] = rng.next();
    let mut xi = theta.clone();
    xi.extend([
        rng.next(),
        rng.next(),
        3.0 * rng.next(),
        rng.next(),
        rng.next(),
    ]);
    (theta, u, xi)
}

fn models_under_test() -> Vec<(&'static str, MobileManipulator)> {
    let mut three = MobileManipulatorParams::mobile_flex3();
    three.platform.com_offset = 0.13;
    vec![
        (
            "MobileFlex2",
            MobileManipulator::new(MobileManipulatorParams::mobile_flex2()).unwrap(),
        ),
        ("MobileFlex3", MobileManipulator::new(three).unwrap()),
    ]
}

#[allow(clippy::too_many_arguments)]
fn rk4_step(
    model: &MobileManipulator,
    ws: &mut Workspace,
    x: &mut [f64],
    h: f64,
    tau: &dyn Fn(f64) -> (Vec<f64>, f64, f64),
    t: f64,
    extra: &dyn Fn(&MobileManipulator, &[f64]) -> f64,
    acc: &mut f64,
) {
    let n = x.len();
    let mut k = [vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]];
    let mut e = [0.0; 4];
    let mut xs = x.to_vec();
    for s in 0..4 {
        let c = [0.0, 0.5, 0.5, 1.0][s];
        if s > 0 {
            for i in 0..n {
                xs[i] = x[i] + c * h * k[s - 1][i];
            }
        }
        let (tj, tr, tl) = tau(t + c * h);
        let mut dx = vec![0.0; n];
        model.derivatives(ws, &xs, &tj, tr, tl, &mut dx).unwrap();
        k[s] = dx;
        e[s] = extra(model, &xs);
    }
    for i in 0..n {
        x[i] += h / 6.0 * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i]);
    }
    *acc += h / 6.0 * (e[0] + 2.0 * e[1] + 2.0 * e[2] + e[3]);
}

fn no_extra(_: &MobileManipulator, _: &[f64]) -> f64 {
    0.0
}

fn energy(model: &MobileManipulator, ws: &mut Workspace, x: &[f64]) -> (f64, f64) {
    let l = model.layout();
    let t = model
        .kinetic_energy(ws, &x[..l.theta], &x[l.velocities..])
        .unwrap();
    let v = model.potential_energy(ws, &x[..l.theta]).unwrap();
    (t, v)
}

// ------------------------------------------------------------------------------ tests

#[test]
fn inertia_matrix_is_the_hessian_of_the_kinetic_energy() {
    let mut rng = Lcg(7);
    for (name, model) in models_under_test() {
        let pts = link_points(&model);
        let mut ws = model.workspace();
        for _ in 0..3 {
            let (theta, u, xi) = random_state(&model, &mut rng);
            let nt = model.layout().theta;
            let m = oracle_mass_matrix(&model, &pts, &xi);
            let phi = phi_matrix(&model, xi[nt + 2]);
            let oracle = phi.transpose() * &m * &phi;
            let i = model.inertia_matrix(&mut ws, &theta).unwrap().clone();
            // Error scaled by √(I_kk I_ll), entry by entry.
            let mut worst: f64 = 0.0;
            for r in 0..i.nrows() {
                for c in 0..i.ncols() {
                    let sc = (oracle[(r, r)] * oracle[(c, c)]).sqrt();
                    worst = worst.max((i[(r, c)] - oracle[(r, c)]).abs() / sc);
                }
            }
            eprintln!("{name}: max |I − ∂²T/∂u²| / √(I_kk I_ll) = {worst:.2e}");
            assert!(worst < 1e-9, "{name}: {worst:e}");
            // Symmetric and positive definite.
            let asym = (&i - i.transpose()).amax() / i.amax();
            assert!(asym < 1e-14);
            let ev = i.clone().symmetric_eigenvalues();
            assert!(ev.min() > 0.0, "{name}: not positive definite");
            // The model's direct T equals ½uᵀIu and the oracle's T.
            let ud = DVector::from_column_slice(&u);
            let t_quad = 0.5 * ud.dot(&(&i * &ud));
            let t_dir = model.kinetic_energy(&mut ws, &theta, &u).unwrap();
            let xid = &phi * &ud;
            let t_or = 0.5 * xid.dot(&(&m * &xid));
            assert!((t_quad - t_dir).abs() < 1e-12 * t_dir, "{name}");
            assert!((t_or - t_dir).abs() < 1e-9 * t_dir, "{name}");
        }
    }
}

#[test]
fn inertia_without_recursion_symmetry_trick_is_symmetric_before_averaging() {
    // The unit-acceleration columns are computed independently; before averaging the
    // triangles they already agree (checks the recursion's consistency).
    let model = MobileManipulator::new(MobileManipulatorParams::mobile_flex3()).unwrap();
    let mut ws = model.workspace();
    let mut rng = Lcg(3);
    let (theta, _, _) = random_state(&model, &mut rng);
    let nq = model.layout().quasi;
    let mut cols = DMatrix::zeros(nq, nq);
    let zero_u = vec![0.0; nq];
    let mut out = vec![0.0; nq];
    let mut out0 = vec![0.0; nq];
    // Inverse dynamics with zero velocity and no gravity: columns of I plus K δ.
    let mut p = model.params().clone();
    p.gravity = 0.0;
    let model0 = MobileManipulator::new(p).unwrap();
    model0
        .inverse_dynamics(&mut ws, &theta, &zero_u, &zero_u, &mut out0)
        .unwrap();
    for k in 0..nq {
        let mut e = vec![0.0; nq];
        e[k] = 1.0;
        model0
            .inverse_dynamics(&mut ws, &theta, &zero_u, &e, &mut out)
            .unwrap();
        for r in 0..nq {
            cols[(r, k)] = out[r] - out0[r];
        }
    }
    let asym = (&cols - cols.transpose()).amax() / cols.amax();
    eprintln!("raw inertia asymmetry {asym:.2e}");
    // Round-off of the subtraction of K δ (≈ 1e4 N here) bounds what can be seen.
    assert!(asym < 1e-11);
    let _ = model;
}

#[test]
fn gibbs_appell_equals_maggi_lagrange_equations() {
    let mut rng = Lcg(11);
    for (name, model) in models_under_test() {
        let pts = link_points(&model);
        let mut ws = model.workspace();
        let l = model.layout();
        let n = n_xi(&model);
        for _ in 0..2 {
            let (theta, u, xi) = random_state(&model, &mut rng);
            let udot: Vec<f64> = (0..l.quasi).map(|_| 2.0 * rng.next()).collect();
            let tau: Vec<f64> = (0..l.links).map(|_| rng.next()).collect();
            let (tr, tl) = (rng.next(), rng.next());
            let phi = xi[l.theta + 2];
            let phim = phi_matrix(&model, phi);
            let ud = DVector::from_column_slice(&u);
            let xid = &phim * &ud;
            // ξ̈ = Φ u̇ + Φ̇ u.
            let mut xidd = &phim * DVector::from_column_slice(&udot);
            let (va, phid) = (u[l.theta], u[l.theta + 1]);
            xidd[l.theta] += -phi.sin() * phid * va;
            xidd[l.theta + 1] += -phi.cos() * phid * va;
            let h = 1e-3;
            let m0 = oracle_mass_matrix(&model, &pts, &xi);
            // Ṁ ξ̇ along the motion.
            let along = |s: f64| {
                let x: Vec<f64> = xi.iter().zip(xid.iter()).map(|(a, b)| a + s * b).collect();
                oracle_mass_matrix(&model, &pts, &x)
            };
            let mdot =
                (along(-2.0 * h) - along(-h) * 8.0 + along(h) * 8.0 - along(2.0 * h)) / (12.0 * h);
            let pdot = &m0 * &xidd + &mdot * &xid;
            // ∂T/∂ξ_r and ∂V/∂ξ_r.
            let mut dt = DVector::zeros(n);
            let mut dv = DVector::zeros(n);
            for r in 0..n {
                let at = |s: f64| {
                    let mut x = xi.clone();
                    x[r] += s;
                    let m = oracle_mass_matrix(&model, &pts, &x);
                    (
                        0.5 * xid.dot(&(&m * &xid)),
                        oracle_potential(&model, &pts, &x),
                    )
                };
                let (a, b, c, d) = (at(-2.0 * h), at(-h), at(h), at(2.0 * h));
                dt[r] = (a.0 - 8.0 * b.0 + 8.0 * c.0 - d.0) / (12.0 * h);
                dv[r] = (a.1 - 8.0 * b.1 + 8.0 * c.1 - d.1) / (12.0 * h);
            }
            let dd = oracle_damping_force(&model, xid.as_slice());
            let mut q = DVector::zeros(n);
            for (lm, t) in model.links().iter().zip(&tau) {
                q[lm.offset()] = *t;
            }
            q[l.theta + 3] = tr;
            q[l.theta + 4] = tl;
            let maggi = phim.transpose() * (pdot - dt + dv + dd - q);
            // Gibbs–Appell residual.
            let mut id = vec![0.0; l.quasi];
            model
                .inverse_dynamics(&mut ws, &theta, &u, &udot, &mut id)
                .unwrap();
            let mut qf = vec![0.0; l.quasi];
            model.input_forces(&tau, tr, tl, &mut qf).unwrap();
            let ga: Vec<f64> = id.iter().zip(&qf).map(|(a, b)| a - b).collect();
            // Scale of each row: the size of its inertial terms √(I_kk)·‖(u̇, u²)‖-like.
            let i = model.inertia_matrix(&mut ws, &theta).unwrap().clone();
            let mut worst: f64 = 0.0;
            for k in 0..l.quasi {
                let scale = id[k]
                    .abs()
                    .max(i[(k, k)].sqrt() * i.diagonal().map(|v| v.sqrt()).max());
                worst = worst.max((ga[k] - maggi[k]).abs() / scale);
            }
            eprintln!("{name}: max |GA − Maggi| / row scale = {worst:.2e}");
            assert!(
                worst < 1e-6,
                "{name}: {worst:e}\nGA {ga:?}\nMaggi {maggi:?}"
            );
        }
    }
}

#[test]
fn energy_is_conserved_without_damping_and_inputs() {
    let mut p = MobileManipulatorParams::mobile_flex2();
    for l in &mut p.links {
        l.air_damping = 0.0;
        l.kelvin_voigt = 0.0;
    }
    let model = MobileManipulator::new(p).unwrap();
    let mut ws = model.workspace();
    let l = model.layout();
    let mut x = vec![0.0; l.len];
    x[model.links()[1].offset()] = 0.3; // q2
    let v = l.velocities;
    x[v] = 1.0; // q̇1
    x[v + model.links()[1].offset()] = -0.5; // q̇2
    x[v + l.theta] = 0.3; // v_A
    x[v + l.theta + 1] = -0.4; // φ̇
    let (t0, v0) = energy(&model, &mut ws, &x);
    let zero = |_t: f64| (vec![0.0; 2], 0.0, 0.0);
    let h = 1e-4;
    let mut tmax = t0;
    let mut drift: f64 = 0.0;
    let mut dummy = 0.0;
    for k in 0..50_000 {
        rk4_step(
            &model,
            &mut ws,
            &mut x,
            h,
            &zero,
            k as f64 * h,
            &no_extra,
            &mut dummy,
        );
        if k % 100 == 99 {
            let (t, vv) = energy(&model, &mut ws, &x);
            tmax = tmax.max(t);
            drift = drift.max((t + vv - t0 - v0).abs());
        }
    }
    let rel = drift / tmax;
    eprintln!("energy drift over 5 s (h = 1e-4): {drift:.3e} J, relative to max T {rel:.2e}");
    assert!(rel < 1e-6);
}

#[test]
fn energy_lost_equals_integrated_dissipation() {
    let mut p = MobileManipulatorParams::mobile_flex3();
    for l in &mut p.links {
        l.air_damping = 5.0;
        l.kelvin_voigt = 5e5;
        // Keep the torsional/axial modes slow enough for a short test.
        l.youngs_modulus = 7e8;
    }
    let model = MobileManipulator::new(p).unwrap();
    let mut ws = model.workspace();
    let l = model.layout();
    let mut x = vec![0.0; l.len];
    let v = l.velocities;
    for lm in model.links() {
        for j in 0..lm.modes().len() {
            x[lm.offset() + 1 + j] = 0.002;
            x[v + lm.offset() + 1 + j] = 0.1;
        }
    }
    x[v] = 0.8;
    x[v + l.theta + 1] = 0.3;
    let (t0, v0) = energy(&model, &mut ws, &x);
    let zero = |_t: f64| (vec![0.0; 3], 0.0, 0.0);
    let diss = |m: &MobileManipulator, xs: &[f64]| {
        m.dissipation_power(&xs[m.layout().velocities..]).unwrap()
    };
    let h = 2e-5;
    let mut lost = 0.0;
    for k in 0..10_000 {
        rk4_step(
            &model,
            &mut ws,
            &mut x,
            h,
            &zero,
            k as f64 * h,
            &diss,
            &mut lost,
        );
    }
    let (t1, v1) = energy(&model, &mut ws, &x);
    let de = (t0 + v0) - (t1 + v1);
    let rel = (de - lost).abs() / lost;
    eprintln!("damped 0.2 s: energy lost {de:.6e} J, ∫2D dt {lost:.6e} J, rel {rel:.2e}");
    assert!(lost > 1e-3 * (t0 + v0).abs());
    assert!(rel < 1e-6);
}

#[test]
fn platform_drives_straight_and_turns_with_closed_form_accelerations() {
    // (a) Equal wheel torques, arm stretched forward: the system is symmetric about the
    // vertical plane through x0, so φ and y_A stay zero.
    let model = MobileManipulator::new(MobileManipulatorParams::mobile_flex2()).unwrap();
    let mut ws = model.workspace();
    let l = model.layout();
    let mut x = vec![0.0; l.len];
    x[model.links()[1].offset()] = -0.8; // link 2 folded down
    let drive = |_t: f64| (vec![0.0; 2], 0.5, 0.5);
    let mut d = 0.0;
    let mut max_side: f64 = 0.0;
    let mut prev = (x[l.pose], x[l.pose + 1]);
    for k in 0..5000 {
        rk4_step(
            &model,
            &mut ws,
            &mut x,
            2e-4,
            &drive,
            k as f64 * 2e-4,
            &no_extra,
            &mut d,
        );
        // Velocity of A from the trajectory, against the heading.
        let (dxa, dya) = (x[l.pose] - prev.0, x[l.pose + 1] - prev.1);
        let phi = x[l.pose + 2];
        max_side = max_side.max((-phi.sin() * dxa + phi.cos() * dya).abs());
        prev = (x[l.pose], x[l.pose + 1]);
    }
    eprintln!(
        "straight drive 1 s: x_A = {:.4} m, y_A = {:.1e}, φ = {:.1e}",
        x[l.pose],
        x[l.pose + 1],
        x[l.pose + 2]
    );
    assert!(x[l.pose] > 0.01);
    assert!(x[l.pose + 1].abs() < 1e-12 && x[l.pose + 2].abs() < 1e-12);
    assert!(max_side < 1e-12);

    // (b) Closed forms for a negligible arm (ρ = 1e-5, no tip mass): from rest,
    // v̇_A = (τR+τL)/(r(M + 2I_w/r²)), φ̈ = b(τR−τL)/(r(M d² + I_pw + 2I_w b²/r²)); spinning,
    // v̇_A = M d φ̇²/(M + 2I_w/r²) (the offset centre of mass pulls A forward).
    let mut p = MobileManipulatorParams::mobile_flex2();
    p.tip_mass = 0.0;
    for lk in &mut p.links {
        lk.density = 1e-5;
    }
    let light = MobileManipulator::new(p.clone()).unwrap();
    let mut ws = light.workspace();
    let pf = p.platform;
    let mt = pf.mass + 2.0 * pf.wheel_inertia / pf.wheel_radius.powi(2);
    let it = pf.mass * pf.com_offset.powi(2)
        + pf.yaw_inertia
        + 2.0 * pf.wheel_inertia * pf.half_track.powi(2) / pf.wheel_radius.powi(2);
    let theta = vec![0.0; l.theta];
    let mut u = vec![0.0; l.quasi];
    let mut ud = vec![0.0; l.quasi];
    light
        .quasi_accelerations(&mut ws, &theta, &u, &[0.0, 0.0], 0.7, -0.7, &mut ud)
        .unwrap();
    let phidd = pf.half_track * 1.4 / pf.wheel_radius / it;
    assert!(
        ud[l.theta].abs() < 1e-9,
        "turn in place: v̇_A = {}",
        ud[l.theta]
    );
    assert!((ud[l.theta + 1] - phidd).abs() < 1e-8 * phidd);
    light
        .quasi_accelerations(&mut ws, &theta, &u, &[0.0, 0.0], 0.7, 0.7, &mut ud)
        .unwrap();
    assert!((ud[l.theta] - 1.4 / pf.wheel_radius / mt).abs() < 1e-8);
    assert!(ud[l.theta + 1].abs() < 1e-9);
    u[l.theta + 1] = 2.0;
    light
        .quasi_accelerations(&mut ws, &theta, &u, &[0.0, 0.0], 0.0, 0.0, &mut ud)
        .unwrap();
    let expect = pf.mass * pf.com_offset * 4.0 / mt;
    assert!((ud[l.theta] - expect).abs() < 1e-8 * expect);
    // With d = 0, τR = −τL spins the (light) robot about A without moving it.
    // (Rigid counterpart: the light link's modes would be far too fast for this RK4.)
    let mut p0 = p.rigid_counterpart();
    p0.platform.com_offset = 0.0;
    let light0 = MobileManipulator::new(p0).unwrap();
    let mut ws0 = light0.workspace();
    let l = light0.layout();
    let mut x = vec![0.0; l.len];
    let spin = |_t: f64| (vec![0.0; 2], 0.3, -0.3);
    for k in 0..2000 {
        rk4_step(
            &light0,
            &mut ws0,
            &mut x,
            5e-4,
            &spin,
            k as f64 * 5e-4,
            &no_extra,
            &mut d,
        );
    }
    eprintln!(
        "spin 1 s (d = 0, light arm): φ = {:.3} rad, |A| = {:.1e} m",
        x[l.pose + 2],
        x[l.pose].hypot(x[l.pose + 1])
    );
    assert!(x[l.pose + 2] > 0.1);
    assert!(x[l.pose].hypot(x[l.pose + 1]) < 1e-8);
}

#[test]
fn world_frame_mapping_and_end_effector() {
    let model = MobileManipulator::new(MobileManipulatorParams::mobile_flex2()).unwrap();
    let mut ws = model.workspace();
    let l = model.layout();
    let pf = model.params().platform;
    let mut x = vec![0.0; l.len];
    // Straight arm, platform at (1, 2), yaw 90°: the arm points along +y_w.
    x[l.pose] = 1.0;
    x[l.pose + 1] = 2.0;
    x[l.pose + 2] = std::f64::consts::FRAC_PI_2;
    let pose = model.end_effector_pose(&mut ws, &x).unwrap();
    let reach = pf.com_offset + 1.0;
    assert!((pose.position - Vector3::new(1.0, 2.0 + reach, pf.base_height)).norm() < 1e-12);
    // q2 > 0 lifts the second link.
    x[model.links()[1].offset()] = 0.5;
    let up = model.end_effector_pose(&mut ws, &x).unwrap();
    assert!(up.position.z > pf.base_height + 0.2);
    // q1 > 0 turns the arm to the left (counter-clockwise from above) like φ.
    let mut x1 = vec![0.0; l.len];
    x1[0] = 0.3;
    let left = model.end_effector_pose(&mut ws, &x1).unwrap();
    assert!(left.position.y > 0.0);
    // Positive tip deflection of link 2 (in its joint plane, y2 = up) raises the tip, and the
    // rigid counterpart ignores it.
    x1[0] = 0.0;
    x1[model.links()[1].offset() + 1] = 0.01;
    let bent = model.end_effector_pose(&mut ws, &x1).unwrap();
    let rigid = model.rigid_end_effector_position(&mut ws, &x1).unwrap();
    assert!((bent.position.z - rigid.z - 0.01).abs() < 1e-12);
    assert!((bent.rotation.transpose() * bent.rotation - Matrix3::identity()).norm() < 1e-14);
    let _ = paper_to_world();
}

/// RK4 simulation of a torque profile; returns the end-effector path and the RMS values.
fn simulate(
    model: &MobileManipulator,
    seconds: f64,
    h: f64,
    record_every: usize,
) -> (Vec<Vector3<f64>>, Vec<f64>, Vec<f64>) {
    let mut ws = model.workspace();
    let l = model.layout();
    let mut x = vec![0.0; l.len];
    let tau = |t: f64| {
        (
            // Joint 2 holds link 2 about 60° below the horizontal (gravity torque ≈ 2 cos q2).
            vec![0.2 * (2.0 * t).sin(), 1.0 + 0.3 * (3.0 * t).sin()],
            0.3,
            0.2,
        )
    };
    let steps = (seconds / h).round() as usize;
    let mut path = Vec::new();
    let nl = model.links().len();
    let mut sq_q = vec![0.0; nl];
    let mut sq_d = vec![0.0; nl];
    let mut d = 0.0;
    for k in 0..steps {
        rk4_step(
            model,
            &mut ws,
            &mut x,
            h,
            &tau,
            k as f64 * h,
            &no_extra,
            &mut d,
        );
        for (i, lm) in model.links().iter().enumerate() {
            sq_q[i] += x[lm.offset()].powi(2);
            if !lm.modes().is_empty() {
                sq_d[i] += x[lm.offset() + 1].powi(2);
            }
        }
        if k % record_every == record_every - 1 {
            path.push(model.end_effector_pose(&mut ws, &x).unwrap().position);
        }
    }
    let rms = |v: Vec<f64>| v.iter().map(|s| (s / steps as f64).sqrt()).collect();
    (path, rms(sq_q), rms(sq_d))
}

#[test]
fn rigid_limit_converges_like_one_over_e() {
    let base = MobileManipulatorParams::mobile_flex2();
    let rigid = MobileManipulator::new(base.rigid_counterpart()).unwrap();
    // Sampled every 0.1 ms so that the fastest vibration (~0.6 ms period at E x1000) is seen.
    let (h, secs, every) = (2e-5, 0.6, 5);
    let (rpath, _, _) = simulate(&rigid, secs, h, every);
    let mut errs = Vec::new();
    for scale in [10.0, 100.0, 1000.0] {
        let mut p = base.clone();
        for l in &mut p.links {
            l.youngs_modulus *= scale;
        }
        let m = MobileManipulator::new(p).unwrap();
        let (path, _, _) = simulate(&m, secs, h, every);
        let err = path
            .iter()
            .zip(&rpath)
            .map(|(a, b)| (a - b).norm())
            .fold(0.0, f64::max);
        eprintln!("rigid limit: E x{scale}: max |p_ee − p_ee,rigid| = {err:.3e} m");
        errs.push(err);
    }
    for k in 1..errs.len() {
        let ratio = errs[k - 1] / errs[k];
        eprintln!("  error ratio for x10 in E: {ratio:.2}");
        assert!(ratio > 5.0 && ratio < 20.0, "ratio {ratio}");
    }
}

#[test]
fn damping_lowers_deflection_rms_but_not_joint_rms() {
    let pairs = [
        (0.025, 125.0),
        (0.125, 625.0),
        (0.225, 1125.0),
        (0.325, 1625.0),
        (0.425, 2125.0),
    ];
    let mut rows = Vec::new();
    for (g, kv) in pairs {
        let mut p = MobileManipulatorParams::mobile_flex2();
        for l in &mut p.links {
            l.air_damping = g;
            l.kelvin_voigt = kv;
        }
        let m = MobileManipulator::new(p).unwrap();
        let (_, rq, rd) = simulate(&m, 3.0, 2e-4, 1_000_000);
        eprintln!(
            "γ = {g}, K_v = {kv}: RMS q1 {:.6} q2 {:.6} rad, δ1 {:.6e} δ2 {:.6e} m",
            rq[0], rq[1], rd[0], rd[1]
        );
        rows.push((rq, rd));
    }
    for k in 1..rows.len() {
        for i in 0..2 {
            assert!(rows[k].1[i] < rows[k - 1].1[i], "link {i} RMS not falling");
            let dq = (rows[k].0[i] - rows[0].0[i]).abs() / rows[0].0[i];
            assert!(dq < 1e-3, "joint {i} RMS changed by {dq}");
        }
    }
}

#[test]
fn rejects_bad_inputs_without_panicking() {
    let mut p = MobileManipulatorParams::mobile_flex2();
    p.links[1].density = -1.0;
    let e = MobileManipulator::new(p).unwrap_err();
    assert!(format!("{e}").contains("link[2].rho"), "{e}");
    let mut p = MobileManipulatorParams::mobile_flex2();
    p.links[0].modes.bending_y = 99;
    assert!(MobileManipulator::new(p).is_err());
    let model = MobileManipulator::new(MobileManipulatorParams::mobile_flex2()).unwrap();
    let mut ws = model.workspace();
    let l = model.layout();
    let mut x = vec![0.0; l.len];
    let mut dx = vec![0.0; l.len];
    x[3] = f64::NAN;
    assert!(matches!(
        model.derivatives(&mut ws, &x, &[0.0, 0.0], 0.0, 0.0, &mut dx),
        Err(FlexError::NonFinite(_))
    ));
    x[3] = 0.0;
    assert!(matches!(
        model.derivatives(&mut ws, &x, &[0.0], 0.0, 0.0, &mut dx),
        Err(FlexError::Dimension(_))
    ));
    assert!(model
        .derivatives(&mut ws, &x[..5], &[0.0, 0.0], 0.0, 0.0, &mut dx)
        .is_err());
}

#[test]
fn evaluation_time_per_derivative_call() {
    for (name, params) in [
        ("MobileFlex2", MobileManipulatorParams::mobile_flex2()),
        ("MobileFlex3", MobileManipulatorParams::mobile_flex3()),
    ] {
        let model = MobileManipulator::new(params).unwrap();
        let mut ws = model.workspace();
        let l = model.layout();
        let mut rng = Lcg(5);
        let x: Vec<f64> = (0..l.len).map(|_| 0.1 * rng.next()).collect();
        let mut dx = vec![0.0; l.len];
        let tau = vec![0.1; l.links];
        let reps = 20_000;
        let start = std::time::Instant::now();
        for _ in 0..reps {
            model
                .derivatives(&mut ws, &x, &tau, 0.1, 0.2, &mut dx)
                .unwrap();
        }
        let us = start.elapsed().as_secs_f64() * 1e6 / reps as f64;
        eprintln!(
            "{name}: {} states, {} quasi-velocities, {us:.2} µs per derivatives() call",
            l.len, l.quasi
        );
        // Generous bound for an optimised build on the shared 2-core machine; an
        // unoptimised build is ~100x slower and is not timed.
        if !cfg!(debug_assertions) {
            assert!(us < 500.0, "{name}: {us} µs");
        }
    }
}

/// The drawn centre lines of `deflected_links` are the independent kinematics' points at the
/// same stations (`snapshot`), with the true δ (magnify 1) and with δ scaled (magnify 50, the
/// snapshot taken at the scaled δ): within 1e-12 m.
#[test]
fn deflected_links_follow_the_independent_kinematics() {
    for (name, model) in models_under_test() {
        let l = model.layout();
        let mut ws = model.workspace();
        let mut x = vec![0.0; l.len];
        for (k, v) in x[..l.theta + 3].iter_mut().enumerate() {
            *v = 0.3 * ((k as f64) * 1.7 + 0.4).sin();
        }
        for lm in model.links() {
            for j in 0..lm.modes().len() {
                x[lm.offset() + 1 + j] = 2e-3 * (j as f64 + 1.0);
            }
        }
        let stations = 7;
        for magnify in [1.0, 50.0] {
            let drawn = model
                .deflected_links(&mut ws, &x, stations, magnify)
                .unwrap();
            let mut xi = vec![0.0; n_xi(&model)];
            xi[..l.theta].copy_from_slice(&x[..l.theta]);
            for lm in model.links() {
                for j in 0..lm.modes().len() {
                    xi[lm.offset() + 1 + j] *= magnify;
                }
            }
            xi[l.theta] = x[l.pose];
            xi[l.theta + 1] = -x[l.pose + 1];
            xi[l.theta + 2] = x[l.pose + 2];
            let pts: Vec<(usize, f64, f64)> = model
                .links()
                .iter()
                .enumerate()
                .flat_map(|(i, lm)| {
                    (0..stations)
                        .map(move |k| (i, lm.length() * k as f64 / (stations - 1) as f64, 0.0))
                })
                .collect();
            let snap = snapshot(&model, &pts, &xi);
            let p = paper_to_world();
            let ours = drawn.iter().flat_map(|d| d.points.iter());
            for (k, (a, b)) in ours.zip(&snap.points).enumerate() {
                assert!(
                    (a - p * b).norm() < 1e-12,
                    "{name} x{magnify} point {k}: {a} {b}"
                );
            }
            let tip = drawn.last().unwrap().points.last().unwrap();
            assert!((tip - p * snap.tip).norm() < 1e-12, "{name} x{magnify} tip");
            for (i, d) in drawn.iter().enumerate() {
                let axis = p * snap.frames[i].column(2);
                assert!((d.joint_axis - axis).norm() < 1e-12, "{name} joint {i}");
            }
        }
    }
}

// ------------------------------------------------------------------ joint armature

fn with_armature(mut p: MobileManipulatorParams, ja: &[f64]) -> MobileManipulatorParams {
    for (l, a) in p.links.iter_mut().zip(ja) {
        l.armature = *a;
    }
    p
}

#[test]
fn armature_adds_to_the_joint_diagonal_of_the_inertia_matrix_only() {
    let ja = [0.03, 0.02, 0.01];
    let base = MobileManipulatorParams::mobile_flex3();
    let plain = MobileManipulator::new(base.clone()).unwrap();
    let geared = MobileManipulator::new(with_armature(base, &ja)).unwrap();
    let mut rng = Lcg(11);
    let theta: Vec<f64> = (0..plain.layout().theta)
        .map(|_| 0.5 * rng.next())
        .collect();
    let (mut w0, mut w1) = (plain.workspace(), geared.workspace());
    let a = plain.inertia_matrix(&mut w0, &theta).unwrap().clone();
    let b = geared.inertia_matrix(&mut w1, &theta).unwrap().clone();
    let mut expect = DMatrix::<f64>::zeros(a.nrows(), a.ncols());
    for (lm, j) in plain.links().iter().zip(ja) {
        expect[(lm.offset(), lm.offset())] = j;
    }
    let err = (&b - &a - &expect).abs().max();
    assert!(err < 1e-14 * a.abs().max(), "{err:e}");
}

#[test]
fn rigid_link_with_armature_accelerates_by_torque_over_total_inertia() {
    // One rigid link, g = 0, at rest. On any platform q̈ = τ (I⁻¹)_qq, and 1/(I⁻¹)_qq is the
    // joint's inertia with the platform reacting, which the armature raises by exactly J_a.
    // On a held platform (10⁶ kg, 10⁶ kg·m²: it moves by ~1e-7 of the arm) q̈ = τ / (J_link +
    // J_a) with J_link = ρAL³/3 + ρI L + m_tip L² about the joint axis (a rod about its end,
    // the section's own rotary inertia, the tip mass).
    let mut p = MobileManipulatorParams::mobile_flex2();
    p.links.truncate(1);
    p.links[0].modes = ModeCounts::rigid();
    p.gravity = 0.0;
    let (r, l, rho, mt) = (0.01, p.links[0].length, p.links[0].density, p.tip_mass);
    let area = std::f64::consts::PI * r * r;
    let j_link = rho * area * l.powi(3) / 3.0 + rho * area * r * r / 4.0 * l + mt * l * l;
    let tau = 3.0;
    let qdd = |p: &MobileManipulatorParams, ja: f64| {
        let model = MobileManipulator::new(with_armature(p.clone(), &[ja])).unwrap();
        let mut ws = model.workspace();
        let lay = model.layout();
        let x = vec![0.0; lay.len];
        let mut dx = vec![0.0; lay.len];
        model
            .derivatives(&mut ws, &x, &[tau], 0.0, 0.0, &mut dx)
            .unwrap();
        dx[lay.velocities]
    };
    let free0 = tau / qdd(&p, 0.0);
    let mut held = p.clone();
    held.platform.mass = 1e6;
    held.platform.yaw_inertia = 1e6;
    for ja in [0.0, 0.02, 1.0] {
        let shift = tau / qdd(&p, ja) - free0;
        assert!(
            (shift - ja).abs() < 1e-13,
            "mobile base: J_a {ja}, shift {shift}"
        );
        let (got, expect) = (qdd(&held, ja), tau / (j_link + ja));
        eprintln!("J_a = {ja}: q̈ = {got} rad/s², τ/(J_link + J_a) = {expect}");
        assert!((got / expect - 1.0).abs() < 1e-6, "{got} vs {expect}");
    }
}

#[test]
fn energy_balance_with_armature_and_joint_torques() {
    // Flexible MobileFlex2 on its mobile base, no damping, constant joint torques: the
    // energy T + V (T with ½J_a q̇²) grows by the work ∫Σ τ_i q̇_i dt.
    let mut p = with_armature(MobileManipulatorParams::mobile_flex2(), &[0.05, 0.02]);
    for l in &mut p.links {
        l.air_damping = 0.0;
        l.kelvin_voigt = 0.0;
    }
    let model = MobileManipulator::new(p).unwrap();
    let mut ws = model.workspace();
    let l = model.layout();
    let mut x = vec![0.0; l.len];
    let v = l.velocities;
    x[v] = 0.5;
    x[v + l.theta] = 0.2;
    let tau = [0.8, -0.4];
    let input = |_t: f64| (tau.to_vec(), 0.0, 0.0);
    let offsets: Vec<usize> = model.links().iter().map(|lm| lm.offset()).collect();
    let power = |m: &MobileManipulator, xs: &[f64]| {
        let v = m.layout().velocities;
        offsets
            .iter()
            .zip(tau)
            .map(|(o, t)| t * xs[v + o])
            .sum::<f64>()
    };
    let (t0, v0) = energy(&model, &mut ws, &x);
    let h = 5e-5;
    let mut work = 0.0;
    for k in 0..10_000 {
        rk4_step(
            &model,
            &mut ws,
            &mut x,
            h,
            &input,
            k as f64 * h,
            &power,
            &mut work,
        );
    }
    let (t1, v1) = energy(&model, &mut ws, &x);
    let de = (t1 + v1) - (t0 + v0);
    let rel = (de - work).abs() / work.abs();
    eprintln!("armature, 0.5 s: energy gained {de:.6e} J, input work {work:.6e} J, rel {rel:.2e}");
    assert!(work.abs() > 0.1 * (t0 + v0).abs());
    assert!(rel < 1e-7);
    // Without the armature in T the balance fails by far more than the bound.
    let armature_t = 0.5 * (0.05 * x[v].powi(2) + 0.02 * x[v + offsets[1]].powi(2));
    assert!(armature_t > 1e3 * (de - work).abs());
}

/// The rate pairs the implicit solvers eliminate hold exactly (bit for bit) at random states:
/// Θ' = u_Θ and φ' = φ̇; with quasi-static axial and torsional modes, whose rates are zero,
/// those coordinates are left out and every other pair still holds.
#[test]
fn rate_pairs_are_exact_rates_of_the_state() {
    use super::link_modes::ModeKind;
    let mut rng = Lcg(11);
    for (name, model) in models_under_test() {
        let l = model.layout();
        let mut ws = model.workspace();
        let mut qs = QuasiStatic::new(&model, &[ModeKind::Axial, ModeKind::Torsion]).unwrap();
        for _ in 0..5 {
            let (_, u, xi) = random_state(&model, &mut rng);
            let x: Vec<f64> = xi.iter().chain(&u).copied().collect();
            let tau: Vec<f64> = (0..l.links).map(|_| rng.next()).collect();
            let mut dx = vec![0.0; l.len];
            model
                .derivatives(&mut ws, &x, &tau, 0.3, -0.2, &mut dx)
                .unwrap();
            let pairs = model.rate_pairs(&[]);
            assert_eq!(pairs.len(), l.theta + 1, "{name}");
            for &(i, j) in &pairs {
                assert_eq!(dx[i].to_bits(), x[j].to_bits(), "{name}: pair ({i}, {j})");
            }
            if let Some(q) = qs.as_mut() {
                // A gentler state: the quasi-static fixed point refuses the random one's rates.
                let x: Vec<f64> = x.iter().map(|v| 0.1 * v).collect();
                q.derivatives(&model, &mut ws, &x, &tau, 0.3, -0.2, &mut dx)
                    .unwrap();
                let frozen = q.coords().to_vec();
                let pairs = model.rate_pairs(&frozen);
                assert_eq!(pairs.len(), l.theta + 1 - frozen.len(), "{name}");
                for &(i, j) in &pairs {
                    assert!(!frozen.contains(&i));
                    assert_eq!(
                        dx[i].to_bits(),
                        x[j].to_bits(),
                        "{name} qs: pair ({i}, {j})"
                    );
                }
                for &c in &frozen {
                    assert_eq!(dx[c], 0.0, "{name}: quasi-static coordinate {c}");
                }
            }
        }
    }
}

#[test]
fn static_deflection_is_a_minimum_of_the_independent_potential() {
    // The deflection solved from the inverse dynamics' modal rows (static_deflection) must be
    // where the quadrature potential V(ξ) of the separate kinematics (gravity of every point
    // and the strain energy of the mode fields, no mode integrals) is stationary in the modal
    // coordinates, the joint angles held: there its gradient is below 1e-7 of what it is
    // undeformed (the gravity load). Central differences of step 1e-2 of the deflection: V
    // is quadratic in δ but for the geometry's slight change (exact to that order), and the
    // rounding of V (a few J) over the step is 1e-9 of the load. A step of ±1e-3 of the
    // deflection along any modal coordinate raises V (a minimum, not a saddle).
    for (name, model) in models_under_test() {
        let pts = link_points(&model);
        let mut ws = model.workspace();
        let lay = model.layout();
        let mut theta = vec![0.0; lay.theta];
        for (k, lm) in model.links().iter().enumerate() {
            theta[lm.offset()] = [0.3, -0.4, 0.2][k];
        }
        let undeformed = theta.clone();
        let passes =
            static_deflection::solve(&model, &mut ws, &mut theta, &vec![0.0; lay.quasi]).unwrap();
        let xi_of = |th: &[f64]| {
            let mut xi = vec![0.0; n_xi(&model)];
            xi[..lay.theta].copy_from_slice(th);
            xi
        };
        let modal: Vec<usize> = (0..lay.theta)
            .filter(|k| !model.links().iter().any(|lm| lm.offset() == *k))
            .collect();
        let size = modal.iter().map(|&k| theta[k].abs()).fold(0.0, f64::max);
        let gradient = |th: &[f64]| -> Vec<f64> {
            let d = 1e-2 * size;
            modal
                .iter()
                .map(|&k| {
                    let (mut up, mut down) = (xi_of(th), xi_of(th));
                    up[k] += d;
                    down[k] -= d;
                    (oracle_potential(&model, &pts, &up) - oracle_potential(&model, &pts, &down))
                        / (2.0 * d)
                })
                .collect()
        };
        let norm = |g: &[f64]| g.iter().map(|v| v.abs()).fold(0.0, f64::max);
        let (at_rest, undeformed_load) = (norm(&gradient(&theta)), norm(&gradient(&undeformed)));
        println!(
            "{name}: {passes} passes, largest deflection {size:.3e}; |dV/ddelta| {at_rest:.2e} \
             there, {undeformed_load:.2e} undeformed"
        );
        assert!(size > 1e-5, "{name}: no deflection under gravity");
        assert!(
            at_rest < 1e-7 * undeformed_load,
            "{name}: {at_rest:e} vs {undeformed_load:e}"
        );
        let v0 = oracle_potential(&model, &pts, &xi_of(&theta));
        for &k in &modal {
            for s in [-1.0, 1.0] {
                let mut th = theta.clone();
                th[k] += s * 1e-3 * size;
                assert!(
                    oracle_potential(&model, &pts, &xi_of(&th)) > v0,
                    "{name}: V falls along coordinate {k}"
                );
            }
        }
    }
}

#[test]
fn static_deflection_refuses_wrong_lengths_and_does_not_touch_the_joints() {
    let model = MobileManipulator::new(MobileManipulatorParams::mobile_flex2()).unwrap();
    let lay = model.layout();
    let mut ws = model.workspace();
    let mut short = vec![0.0; lay.theta - 1];
    let err = static_deflection::solve(&model, &mut ws, &mut short, &vec![0.0; lay.quasi]);
    assert!(matches!(err, Err(FlexError::Dimension(_))), "{err:?}");
    let mut theta = vec![0.0; lay.theta];
    theta[model.links()[1].offset()] = 0.7;
    let before = theta.clone();
    static_deflection::solve(&model, &mut ws, &mut theta, &vec![0.0; lay.quasi]).unwrap();
    for lm in model.links() {
        assert_eq!(theta[lm.offset()], before[lm.offset()]);
    }
}

#[test]
fn static_deflection_of_the_horizontal_links_is_the_cantilevers_of_beam_theory() {
    // At q = 0 the outer links stand horizontal, held at their joints: each is a cantilever
    // under its own weight w = ρAg and the load its tip carries (the tip mass; on MobileFlex3's
    // link 2 also link 3's weight F and moment M). Timoshenko's tip deflection
    // F L³/(3EI) + M L²/(2EI) + w L⁴/(8EI) + F L/(κGA) + w L²/(2κGA) against the assumed
    // modes' Σ δ_j |r_j(L)|, which a Ritz basis underestimates (too stiff). Measured: the same
    // link and load -1.04 % with one bending mode (MobileFlex2, bound 2 %) and -0.31 % with
    // two (MobileFlex3's link 3, bound 0.5 %); MobileFlex3's link 2 under link 3's moment
    // -1.6 % with two (bound 2.5 %: every mode of the free end has zero curvature there, where
    // the moment puts M/EI, so the basis converges slowly on it).
    let cases: [(&str, MobileManipulatorParams, usize, f64); 3] = [
        (
            "MobileFlex2 link 2",
            MobileManipulatorParams::mobile_flex2(),
            1,
            2e-2,
        ),
        (
            "MobileFlex3 link 3",
            MobileManipulatorParams::mobile_flex3(),
            2,
            5e-3,
        ),
        (
            "MobileFlex3 link 2",
            MobileManipulatorParams::mobile_flex3(),
            1,
            2.5e-2,
        ),
    ];
    for (name, params, link, tol) in cases {
        let model = MobileManipulator::new(params.clone()).unwrap();
        let lay = model.layout();
        let mut ws = model.workspace();
        let mut theta = vec![0.0; lay.theta];
        static_deflection::solve(&model, &mut ws, &mut theta, &vec![0.0; lay.quasi]).unwrap();
        let lm = &model.links()[link];
        let len = lm.length();
        let mut tip = Vector3::zeros();
        for (j, mode) in lm.modes().iter().enumerate() {
            tip += theta[lm.offset() + 1 + j] * mode.sample(len).r;
        }
        let g = params.gravity;
        let weight = |i: usize| {
            let l = &model.links()[i];
            params.links[i].density * l.section().area * g
        };
        let w = weight(link);
        // Everything outboard: the links beyond (at their centres, horizontal) and the tip mass.
        let mut force = params.tip_mass * g;
        let mut moment = 0.0;
        let mut reach = 0.0;
        for i in link + 1..model.links().len() {
            let l = model.links()[i].length();
            force += weight(i) * l;
            moment += weight(i) * l * (reach + l / 2.0);
            reach += l;
        }
        moment += params.tip_mass * g * reach;
        let sec = lm.section();
        let (ei, kga) = (
            params.links[link].youngs_modulus * sec.iz,
            sec.shear_factor * lm.shear_modulus() * sec.area,
        );
        let beam = force * len.powi(3) / (3.0 * ei)
            + moment * len * len / (2.0 * ei)
            + w * len.powi(4) / (8.0 * ei)
            + force * len / kga
            + w * len * len / (2.0 * kga);
        let rel = tip.norm() / beam - 1.0;
        println!(
            "{name}: assumed modes {:.5e} m, beam theory {beam:.5e} m ({rel:+.2e})",
            tip.norm()
        );
        assert!(rel.abs() < tol, "{name}: {rel:e}");
    }
}
