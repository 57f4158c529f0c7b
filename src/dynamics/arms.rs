//! The serial arms of the papers as `SerialChain`s, built from FMU-style parameter sets:
//! the R-R-R arm of Parekh (doc/models.md §1, standard DH) and the ZORO-1 6-DOF arm of
//! the ZORO-1 paper (doc/models.md §2, modified DH). Defaults are the doc/models.md values.

use crate::dynamics::rigid_body::{Frame, RigidBody};
use crate::dynamics::serial_chain::{ChainError, DhConvention, DhJoint, JointDrive, SerialChain};
use nalgebra::{Matrix3, Vector3};
use std::f64::consts::FRAC_PI_2;

/// Standard gravity (m/s²); Parekh prints 9.0892, a typo (doc/models.md).
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// ZORO-1 motor torque limits (N·m), joints 1..6: the ZORO-1 paper, §3.2 ("limitations in motor
/// torques"), values of doc/models.md §2. The controller FMUs default to them.
pub const ZORO1_TORQUE_LIMITS: [f64; 6] = [40.0, 40.0, 20.0, 5.0, 5.0, 2.0];

/// R-R-R motor torque limits (N·m), joints 1..3. Parekh sizes no motors; these are ours:
/// twice the larger of the peak inverse-dynamics torque of the reference move (every joint
/// 0 → 60° in 1.5 s, quintic, default parameters: 1.2, 11.8, 1.2 N·m) and the worst static
/// gravity torque over the workspace (0, 12.0, 2.2 N·m), rounded up to one significant digit
/// (`packaging/motor_sizing.py` recomputes both).
pub const RRR_TORQUE_LIMITS: [f64; 3] = [3.0, 30.0, 5.0];

/// Parameters of the R-R-R arm (Parekh, doc/models.md §1). FMI names in brackets.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RrrParams {
    /// Link lengths L1..L4 (m) [`L[1..4]`]: d1 = L1, d2 = L2, d3 = L3, tool a4 = L4.
    pub length: [f64; 4],
    /// Point masses m1..m4 (kg) [`m[1..4]`], m_i at the origin of frame i (frame 4 = tool).
    pub mass: [f64; 4],
    /// Payload (kg) at the tool origin, added to m4 [`payload.mass`].
    pub payload_mass: f64,
    /// Gravity magnitude (m/s²), along −z0 [`g`].
    pub g: f64,
    /// Joint friction and armature [`joint[i].viscous`, `.coulomb`, `.armature`].
    pub drives: [JointDrive; 3],
}

impl Default for RrrParams {
    fn default() -> Self {
        Self {
            length: [0.30, 0.10, 0.40, 0.15],
            mass: [2.0, 1.5, 1.5, 1.0],
            payload_mass: 0.5,
            g: STANDARD_GRAVITY,
            drives: [JointDrive::default(); 3],
        }
    }
}

fn check(name: String, value: f64, ok: bool, rule: &'static str) -> Result<(), ChainError> {
    if value.is_finite() && ok {
        Ok(())
    } else {
        Err(ChainError::InvalidParameter { name, value, rule })
    }
}

/// The R-R-R arm, standard DH (doc/models.md §1):
///
/// | i | θ_i | d_i | a_i | α_i |
/// |---|---|---|---|---|
/// | 1 | q1 | L1 | 0 | −90° |
/// | 2 | q2 − 90° | L2 | 0 | −90° |
/// | 3 | q3 | L3 | 0 | 0 |
/// | tool | 0 | 0 | L4 | 0 |
///
/// Point masses m_i at the origin of frame i; m4 + payload sits at the tool origin, rigid
/// with frame 3, so it is folded into body 3. Rules: L_i >= 0, m_i >= 0, payload >= 0,
/// g >= 0, all finite.
pub fn rrr_arm(params: &RrrParams) -> Result<SerialChain<3>, ChainError> {
    for k in 0..4 {
        let l = params.length[k];
        check(
            format!("L[{}]", k + 1),
            l,
            l >= 0.0,
            "must be finite and >= 0",
        )?;
        let m = params.mass[k];
        check(
            format!("m[{}]", k + 1),
            m,
            m >= 0.0,
            "must be finite and >= 0",
        )?;
    }
    let p = params.payload_mass;
    check(
        "payload.mass".into(),
        p,
        p >= 0.0,
        "must be finite and >= 0",
    )?;
    check(
        "g".into(),
        params.g,
        params.g >= 0.0,
        "must be finite and >= 0",
    )?;

    let [l1, l2, l3, l4] = params.length;
    let joints = [
        DhJoint::revolute(-FRAC_PI_2, 0.0, l1, 0.0),
        DhJoint::revolute(-FRAC_PI_2, 0.0, l2, -FRAC_PI_2),
        DhJoint::revolute(0.0, 0.0, l3, 0.0),
    ];
    let tool = Frame::dh(DhConvention::Standard, 0.0, l4, 0.0, 0.0);
    let point = |m: f64, p: Vector3<f64>, link: usize| {
        RigidBody::point_mass(m, p).map_err(|source| ChainError::InvalidBody { link, source })
    };
    let origin = Vector3::zeros();
    let body3 = point(params.mass[2], origin, 3)?.combined(&point(
        params.mass[3] + params.payload_mass,
        tool.pos,
        3,
    )?);
    let bodies = [
        point(params.mass[0], origin, 1)?,
        point(params.mass[1], origin, 2)?,
        body3,
    ];
    SerialChain::new(
        DhConvention::Standard,
        joints,
        bodies,
        params.drives,
        tool,
        Vector3::new(0.0, 0.0, -params.g),
    )
}

/// Parameters of an all-revolute DH arm (ZORO-1 and later ones), doc/models.md naming.
/// Row i: `alpha[i]`, `a[i]` (α_{i−1}, a_{i−1} for a modified table), `d[i]`,
/// `theta_offset[i]` [`dh[i].*`]; link i: `mass[i]` (kg), `com[i]` (m) and
/// `inertia[i]` = (xx, yy, zz, xy, xz, yz) (kg·m², tensor entries, about the centre of mass,
/// axes of link frame i) [`link[i].*`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DhArmParams<const N: usize> {
    pub alpha: [f64; N],
    pub a: [f64; N],
    pub d: [f64; N],
    pub theta_offset: [f64; N],
    pub mass: [f64; N],
    pub com: [[f64; 3]; N],
    pub inertia: [[f64; 6]; N],
    /// Point mass (kg) at the origin of frame N, the end effector [`payload.mass`].
    pub payload_mass: f64,
    /// Gravity magnitude (m/s²), along −z0 [`g`].
    pub g: f64,
    pub drives: [JointDrive; N],
}

/// ZORO-1 defaults (doc/models.md §2): modified DH table, link masses/com/inertias, 0.5 kg
/// payload, g = 9.80665.
pub fn zoro1_default() -> DhArmParams<6> {
    let deg = std::f64::consts::PI / 180.0;
    DhArmParams {
        alpha: [0.0, -90.0 * deg, 0.0, -90.0 * deg, 90.0 * deg, -90.0 * deg],
        a: [0.0, 0.0, 0.19, 0.0, 0.0, 0.0],
        d: [0.32, 0.0, 0.0, 0.23, 0.0, 0.11],
        theta_offset: [0.0, -90.0 * deg, 0.0, 0.0, 0.0, 0.0],
        mass: [2.0, 1.6, 1.2, 0.8, 0.4, 0.3],
        com: [
            [0.0, 0.0, -0.06],
            [0.095, 0.0, 0.0],
            [0.0, 0.045, 0.0],
            [0.0, 0.0, -0.045],
            [0.0, 0.0, 0.0],
            [0.0, 0.0, -0.055],
        ],
        inertia: [
            [0.010, 0.010, 0.006, 0.0, 0.0, 0.0],
            [0.0008, 0.0052, 0.0052, 0.0, 0.0, 0.0],
            [0.0020, 0.0010, 0.0020, 0.0, 0.0, 0.0],
            [0.0012, 0.0012, 0.0004, 0.0, 0.0, 0.0],
            [0.0002, 0.0002, 0.0002, 0.0, 0.0, 0.0],
            [0.0004, 0.0004, 0.0001, 0.0, 0.0, 0.0],
        ],
        payload_mass: 0.5,
        g: STANDARD_GRAVITY,
        drives: [JointDrive::default(); 6],
    }
}

/// An all-revolute DH arm from `params`, tool frame = frame N, payload folded into link N.
/// Rules: link masses, payload and g finite and >= 0, inertias physical (see
/// `RigidBody::validate`), DH numbers finite (checked by `SerialChain::new`).
pub fn revolute_dh_arm<const N: usize>(
    convention: DhConvention,
    params: &DhArmParams<N>,
) -> Result<SerialChain<N>, ChainError> {
    let p = params.payload_mass;
    check(
        "payload.mass".into(),
        p,
        p >= 0.0,
        "must be finite and >= 0",
    )?;
    check(
        "g".into(),
        params.g,
        params.g >= 0.0,
        "must be finite and >= 0",
    )?;
    let mut bodies = [RigidBody::massless(); N];
    for (i, body) in bodies.iter_mut().enumerate() {
        let [xx, yy, zz, xy, xz, yz] = params.inertia[i];
        let inertia = Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz);
        let link = i + 1;
        *body = RigidBody::new(params.mass[i], Vector3::from(params.com[i]), inertia)
            .map_err(|source| ChainError::InvalidBody { link, source })?;
    }
    if N > 0 {
        let payload = RigidBody::point_mass(p, Vector3::zeros())
            .map_err(|source| ChainError::InvalidBody { link: N, source })?;
        bodies[N - 1] = bodies[N - 1].combined(&payload);
    }
    let joints = std::array::from_fn(|i| {
        DhJoint::revolute(
            params.alpha[i],
            params.a[i],
            params.d[i],
            params.theta_offset[i],
        )
    });
    SerialChain::new(
        convention,
        joints,
        bodies,
        params.drives,
        Frame::identity(),
        Vector3::new(0.0, 0.0, -params.g),
    )
}

/// The ZORO-1 arm (the ZORO-1 paper, doc/models.md §2): modified (Craig) DH, end effector = frame 6.
pub fn zoro1(params: &DhArmParams<6>) -> Result<SerialChain<6>, ChainError> {
    revolute_dh_arm(DhConvention::Modified, params)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::serial_chain::test_support::{rk4_step, Rng};
    use crate::dynamics::serial_chain::ChainData;
    use nalgebra::SVector;

    /// Random R-R-R parameters around the defaults (lengths 0.05–0.5 m, masses 0.2–3 kg).
    fn random_rrr(rng: &mut Rng) -> RrrParams {
        RrrParams {
            length: [0; 4].map(|_| rng.uniform(0.05, 0.5)),
            mass: [0; 4].map(|_| rng.uniform(0.2, 3.0)),
            payload_mass: rng.uniform(0.0, 1.0),
            ..RrrParams::default()
        }
    }

    // Parekh's mass matrix, checked against doc/models.md §1 (a4 = +L4 along x3; C2 = cos q2
    // with θ2 = q2 − 90°, as Parekh's own table column "Cθ2 = S2, Sθ2 = −C2" says).
    //
    // Derivation (point masses, M = Σ m Jᵀ J). With frame axes, in frame-1-rotated
    // coordinates (q1 = 0 without loss): z1 = (0, 1, 0), o2 = (0, L2, L1),
    // z2 = (C2, 0, −S2), o3 = o2 + L3 z2, x2 = (S2, 0, C2), y2 = −z1,
    // x3 = C3 x2 + S3 y2, tool o4 = o3 + L4 x3.
    // - M11 = Σ m ρ², ρ = distance from the z0 axis. ρ²(o2) = L2², ρ²(o3) = L2² + L3² C2²
    //   (printed right) and o4's horizontal part is (L3 C2 + L4 S2 C3, L2 − L4 S3), so the
    //   m4 term is m4[(L3 C2 + L4 S2 C3)² + (L2 − L4 S3)²].
    // - M23 = m4 (z1 × (o4 − o1))·(z2 × (o4 − o2)) = m4 (−L3 x2 + L4 C3 z2)·(L4 y3)
    //   with y3 = −S3 x2 + C3 y2, hence M23 = +m4 L3 L4 S3.
    // - Likewise M12 = m3 L2 L3 S2 + m4 (L2 − L4 S3)(L3 S2 − L4 C2 C3) and
    //   M13 = m4 L4 (L2 S2 S3 − L3 C2 C3 − L4 S2).
    // Parekh prints M11's m4 term as (L4 S2 C3 − L3 C2)² + (L4 S3 + L2)² (in τ1; the M11
    // line itself also has m2 for m3 and drops the last square: typesetting), M23 =
    // −m4 L3 L4 S3, and M12, M13 as the expressions above with L4 → −L4. All four printed
    // entries are exactly those of a tool at −L4 along x3, which is what Parekh's printed
    // matrix A4 = T³₄ (translation −L4) says, against its own Table 1 (a4 = L4); M22, M33 are
    // even in L4 and agree either way. `seed_003_printed_entries_are_exact_for_tool_at_minus_l4`
    // checks that reading. The angle convention is not the cause: C2 = cos q2 throughout.
    #[test]
    fn rrr_mass_matrix_reproduces_seed_003_entries() {
        let mut rng = Rng(31);
        let mut worst: f64 = 0.0;
        for k in 0..20 {
            let mut p = if k == 0 {
                RrrParams::default()
            } else {
                random_rrr(&mut rng)
            };
            let [_, l2, l3, l4] = p.length;
            let q = rng.svec::<3>(3.0);
            let (c2, s2, c3, s3) = (q[1].cos(), q[1].sin(), q[2].cos(), q[2].sin());
            let chain = rrr_arm(&p).unwrap();
            let m = chain.mass_matrix(&q, &mut ChainData::new());
            let [_, m2, m3, _] = p.mass;
            let m4 = p.mass[3] + p.payload_mass;
            let expected = [
                [
                    m2 * l2 * l2
                        + m3 * (l2 * l2 + l3 * l3 * c2 * c2)
                        + m4 * ((l3 * c2 + l4 * s2 * c3).powi(2) + (l2 - l4 * s3).powi(2)),
                    m3 * l2 * l3 * s2 + m4 * (l2 - l4 * s3) * (l3 * s2 - l4 * c2 * c3),
                    m4 * l4 * (l2 * s2 * s3 - l3 * c2 * c3 - l4 * s2),
                ],
                [
                    0.0,
                    m3 * l3 * l3 + m4 * (l3 * l3 + l4 * l4 * c3 * c3),
                    m4 * l3 * l4 * s3,
                ],
                [0.0, 0.0, m4 * l4 * l4],
            ];
            for i in 0..3 {
                for j in i..3 {
                    worst = worst.max((m[(i, j)] - expected[i][j]).abs());
                }
            }
            // The printed m2 and m3 terms of M11 alone (no tool mass).
            p.mass[3] = 0.0;
            p.payload_mass = 0.0;
            let m_no_tool = rrr_arm(&p).unwrap().mass_matrix(&q, &mut ChainData::new());
            let printed = m2 * l2 * l2 + m3 * (l2 * l2 + l3 * l3 * c2 * c2);
            worst = worst.max((m_no_tool[(0, 0)] - printed).abs());
        }
        eprintln!("R-R-R M vs Parekh (corrected): {worst:e}");
        assert!(worst < 1e-12, "max |M - M_seed| = {worst:e}");
    }

    /// Parekh's printed M11 (τ1 form), M12, M13, M23 hold exactly for a tool at −L4.
    #[test]
    fn seed_003_printed_entries_are_exact_for_tool_at_minus_l4() {
        let mut rng = Rng(32);
        let mut worst: f64 = 0.0;
        for _ in 0..20 {
            let p = random_rrr(&mut rng);
            let [_, l2, l3, l4] = p.length;
            let [_, m2, m3, _] = p.mass;
            let m4 = p.mass[3] + p.payload_mass;
            let plus = rrr_arm(&p).unwrap();
            let tool = Frame::translation(Vector3::new(-l4, 0.0, 0.0));
            let body3 = RigidBody::point_mass(m3, Vector3::zeros())
                .unwrap()
                .combined(&RigidBody::point_mass(m4, tool.pos).unwrap());
            let [b1, b2, _] = *plus.bodies();
            let minus = SerialChain::new(
                DhConvention::Standard,
                *plus.joints(),
                [b1, b2, body3],
                *plus.drives(),
                tool,
                *plus.gravity(),
            )
            .unwrap();
            let q = rng.svec::<3>(3.0);
            let (c2, s2, c3, s3) = (q[1].cos(), q[1].sin(), q[2].cos(), q[2].sin());
            let m = minus.mass_matrix(&q, &mut ChainData::new());
            let printed = [
                (
                    (0, 0),
                    m2 * l2 * l2
                        + m3 * (l2 * l2 + l3 * l3 * c2 * c2)
                        + m4 * ((l4 * s2 * c3 - l3 * c2).powi(2) + (l4 * s3 + l2).powi(2)),
                ),
                (
                    (0, 1),
                    m3 * s2 * l2 * l3 + m4 * (l2 + l4 * s3) * (l4 * c2 * c3 + l3 * s2),
                ),
                (
                    (0, 2),
                    m4 * (l3 * l4 * c2 * c3 - l2 * l4 * s2 * s3 - l4 * l4 * s2),
                ),
                ((1, 1), m3 * l3 * l3 + m4 * (l3 * l3 + l4 * l4 * c3 * c3)),
                ((1, 2), -m4 * l3 * l4 * s3),
                ((2, 2), m4 * l4 * l4),
            ];
            for (ij, value) in printed {
                worst = worst.max((m[ij] - value).abs());
            }
            // And the sign of M23 really differs between the two tool offsets.
            let mp = plus.mass_matrix(&q, &mut ChainData::new());
            assert!((mp[(1, 2)] + m[(1, 2)]).abs() < 1e-12);
        }
        eprintln!("Parekh's printed entries, tool at -L4: {worst:e}");
        assert!(worst < 1e-12, "{worst:e}");
    }

    /// The ZORO-1 paper, eq. (3): ⁰₆T(1,4), (3,4) and (3,3) as printed, and (2,4) with the term
    /// + d6 s1 c23 c5 that the extraction dropped (s_i = sin q_i, θ2 = q2 − 90°).
    #[test]
    fn zoro1_forward_kinematics_matches_seed_004_closed_form() {
        let chain = zoro1(&zoro1_default()).unwrap();
        let (d1, a3, d4, d6) = (0.32, 0.19, 0.23, 0.11);
        let mut rng = Rng(33);
        let mut worst: f64 = 0.0;
        let mut data = ChainData::new();
        for _ in 0..20 {
            let q = rng.svec::<6>(3.0);
            chain.forward_kinematics(&q, &mut data);
            let (s, c): (Vec<f64>, Vec<f64>) = q.iter().map(|x| x.sin_cos()).unzip();
            let (s23, c23) = (q[1] + q[2]).sin_cos();
            let px = a3 * c[0] * s[1] + d4 * c[0] * c23
                - d6 * (s[0] * s[3] * s[4] + c[0] * s23 * c[3] * s[4] - c[0] * c23 * c[4]);
            let py = a3 * s[0] * s[1]
                + d4 * s[0] * c23
                + d6 * (c[0] * s[3] * s[4] - s[0] * s23 * c[3] * s[4] + s[0] * c23 * c[4]);
            let pz = d1 + a3 * c[1] - d4 * s23 - d6 * (s23 * c[4] + c23 * c[3] * s[4]);
            let r33 = -s23 * c[4] - c23 * c[3] * s[4];
            let t = data.tool();
            worst = worst
                .max((t.pos - Vector3::new(px, py, pz)).amax())
                .max((t.rot[(2, 2)] - r33).abs());
        }
        eprintln!("ZORO-1 FK vs the ZORO-1 paper, eq. (3): {worst:e}");
        assert!(worst < 1e-14, "{worst:e}");
    }

    /// Free motion (tau = 0, no friction) for `duration` s with classical RK4; returns
    /// max_t |E(t) − E(0)| / max_t T(t).
    fn energy_drift<const N: usize>(
        chain: &SerialChain<N>,
        q0: SVector<f64, N>,
        qd0: SVector<f64, N>,
        h: f64,
        duration: f64,
    ) -> f64 {
        let mut data = ChainData::new();
        let energy = |q: &SVector<f64, N>, qd: &SVector<f64, N>, d: &mut ChainData<N>| {
            let t = chain.kinetic_energy(q, qd, d);
            (t + chain.potential_energy(q, d), t)
        };
        let (e0, mut t_max) = energy(&q0, &qd0, &mut data);
        let (mut q, mut qd) = (q0, qd0);
        let mut drift: f64 = 0.0;
        let steps = (duration / h).round() as usize;
        for _ in 0..steps {
            rk4_step(chain, &mut data, &mut q, &mut qd, h);
            let (e, t) = energy(&q, &qd, &mut data);
            drift = drift.max((e - e0).abs());
            t_max = t_max.max(t);
        }
        drift / t_max
    }

    // RK4's local energy error is O(h⁵), so over 10 s the drift is O(h⁴). Both arms have
    // fast parts (ZORO-1's wrist: link 5 2e-4 kg·m², link 6 Izz 1e-4 kg·m²; the R-R-R tool
    // is a 0.15 m pendulum, ω ≈ 8 rad/s) and whip around chaotically under gravity: at
    // h = 1 ms the drift is ~1e-5 (ZORO-1) and ~1e-6 (R-R-R). Bound at h = 0.25 ms:
    // |ΔE| <= 1e-7 of the largest kinetic energy; halving h must cut the drift by >= 8
    // (16 asymptotically) — a drift from a modelling error would not shrink.
    // ~0.4 s in release, minutes in a debug build: ignored there (the 1 s variant below
    // runs in every build).
    #[test]
    #[cfg_attr(
        debug_assertions,
        ignore = "10 s of RK4 at 0.25 ms: run with --release"
    )]
    fn free_motion_conserves_energy() {
        let mut rng = Rng(34);
        let zoro = zoro1(&zoro1_default()).unwrap();
        let rrr = rrr_arm(&RrrParams::default()).unwrap();
        let (zq, zqd) = (rng.svec::<6>(1.5), rng.svec::<6>(1.0));
        let (rq, rqd) = (rng.svec::<3>(1.5), rng.svec::<3>(1.0));
        let results = [
            (
                "ZORO-1",
                2.5e-4,
                energy_drift(&zoro, zq, zqd, 5e-4, 10.0),
                energy_drift(&zoro, zq, zqd, 2.5e-4, 10.0),
            ),
            (
                "R-R-R",
                2.5e-4,
                energy_drift(&rrr, rq, rqd, 5e-4, 10.0),
                energy_drift(&rrr, rq, rqd, 2.5e-4, 10.0),
            ),
        ];
        for (name, h, coarse, fine) in results {
            eprintln!("{name}: relative energy drift over 10 s: h = {h:e} s: {fine:e}, 2h: {coarse:e}, ratio {:.1}", coarse / fine);
        }
        for (name, _, coarse, fine) in results {
            assert!(fine < 1e-7, "{name}: drift {fine:e}");
            assert!(
                coarse / fine > 8.0,
                "{name}: drift does not converge at 4th order"
            );
        }
    }

    /// 1 s of free motion at h = 0.5 ms, cheap enough for debug builds; same bound shape.
    #[test]
    fn free_motion_conserves_energy_short() {
        let mut rng = Rng(35);
        let zoro = zoro1(&zoro1_default()).unwrap();
        let rrr = rrr_arm(&RrrParams::default()).unwrap();
        let z = energy_drift(&zoro, rng.svec::<6>(1.5), rng.svec::<6>(1.0), 5e-4, 1.0);
        let r = energy_drift(&rrr, rng.svec::<3>(1.5), rng.svec::<3>(1.0), 5e-4, 1.0);
        eprintln!("relative energy drift over 1 s at h = 0.5 ms: ZORO-1 {z:e}, R-R-R {r:e}");
        assert!(z < 1e-7 && r < 1e-7, "{z:e} {r:e}");
    }

    #[test]
    fn parameters_are_validated_with_names() {
        let mut p = RrrParams::default();
        p.length[1] = -0.1;
        assert_eq!(
            rrr_arm(&p).unwrap_err().to_string(),
            "L[2] = -0.1 must be finite and >= 0"
        );
        let p = RrrParams {
            payload_mass: f64::NAN,
            ..RrrParams::default()
        };
        assert_eq!(
            rrr_arm(&p).unwrap_err().to_string(),
            "payload.mass = NaN must be finite and >= 0"
        );
        let mut p = RrrParams::default();
        p.drives[2].coulomb = -1.0;
        assert_eq!(
            rrr_arm(&p).unwrap_err().to_string(),
            "joint[3].coulomb = -1 must be finite and >= 0"
        );

        let mut z = zoro1_default();
        z.mass[1] = -1.0;
        assert_eq!(
            zoro1(&z).unwrap_err().to_string(),
            "link[2]: mass = -1 must be >= 0"
        );
        let mut z = zoro1_default();
        z.inertia[2] = [0.001, 0.001, 0.01, 0.0, 0.0, 0.0];
        let e = zoro1(&z).unwrap_err();
        assert!(matches!(e, ChainError::InvalidBody { link: 3, .. }), "{e}");
        assert!(e.to_string().contains("triangle inequality"));
        let mut z = zoro1_default();
        z.d[3] = f64::INFINITY;
        assert_eq!(
            zoro1(&z).unwrap_err().to_string(),
            "dh[4].d = inf must be finite"
        );
        let mut z = zoro1_default();
        z.g = -9.81;
        assert_eq!(
            zoro1(&z).unwrap_err().to_string(),
            "g = -9.81 must be finite and >= 0"
        );
        // Products of inertia enter as tensor entries, symmetric.
        let mut z = zoro1_default();
        z.inertia[0] = [0.010, 0.012, 0.006, 0.001, -0.0005, 0.0002];
        let chain = zoro1(&z).unwrap();
        let i = chain.bodies()[0].inertia_com;
        assert_eq!(
            (i[(0, 1)], i[(1, 0)], i[(0, 2)], i[(1, 2)]),
            (0.001, 0.001, -0.0005, 0.0002)
        );
        // Payload folded into link 6 at the frame-6 origin.
        let b6 = zoro1(&zoro1_default()).unwrap().bodies()[5];
        assert!((b6.mass - 0.8).abs() < 1e-15);
        assert!((b6.com - Vector3::new(0.0, 0.0, -0.055 * 0.3 / 0.8)).amax() < 1e-15);
    }
}
