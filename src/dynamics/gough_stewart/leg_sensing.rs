//! Pose and twist from the "redundant variables" — leg directions u_i and lengths q_i and
//! their rates (the parallel-manipulator paper, §4.2) — with linear algebra only, from the leg-pair relations
//! (eq. 56) `q_i u_i − q_j u_j = R (B_i − B_j) − (A_i − A_j)` and their time derivative.
//!
//! Least squares over all 15 pairs equals least squares over the centred points, by the
//! identity `Σ_{i<j} (x_i − x_j)(y_i − y_j)ᵀ = n Σ_i (x_i − x̄)(y_i − ȳ)ᵀ`; the code uses
//! the centred form. The platform points are planar (z = 0 in the platform frame), so the
//! relations fix the first two columns of R linearly; the third is their cross product.
//! With noisy data the two columns are replaced by the nearest orthonormal pair
//! (`C (CᵀC)^{-1/2}`, closed form for 2×2), the one non-linear step.

use super::{
    check_finite3, check_finite_slice, check_pose, re, GoughStewart, GsError, Pose, Twist, LEGS,
};
use crate::dynamics::spatial::{cst, Real};
use nalgebra::{Matrix2, Matrix3, Rotation3, SMatrix, SVector, UnitQuaternion, Vector2, Vector3};

/// Normalised copies of measured directions (a measured direction need not be unit).
fn unit_directions<T: Real>(u: &[Vector3<T>; LEGS]) -> Result<[Vector3<T>; LEGS], GsError> {
    let mut out = [Vector3::zeros(); LEGS];
    for (o, ui) in out.iter_mut().zip(u) {
        check_finite3(ui, "leg.u")?;
        let n = ui.norm();
        if re(n) < 1e-12 {
            return Err(GsError::DegenerateMeasurement {
                what: "a leg direction has zero length",
            });
        }
        *o = ui / n;
    }
    Ok(out)
}

/// Nearest orthonormal pair to the columns of `c` (3×2), completed to a rotation.
/// Generic in the scalar; the tests of degeneracy look at the real parts.
fn rotation_from_two_columns<T: Real>(c: &SMatrix<T, 3, 2>) -> Result<Matrix3<T>, GsError> {
    let s = c.transpose() * c; // 2×2 SPD when the columns are independent
    let det = s.determinant();
    let (det_re, trace_re) = (re(det), re(s.trace()));
    if det_re.is_nan() || det_re <= 1e-12 * trace_re.powi(2) {
        return Err(GsError::DegenerateMeasurement {
            what: "the leg data do not determine the orientation",
        });
    }
    // S^{1/2} = (S + √det I) / √(tr S + 2 √det) for a 2×2 SPD matrix.
    let sd = det.sqrt();
    let sqrt_s = (s + Matrix2::identity() * sd) / (s.trace() + sd * cst::<T>(2.0)).sqrt();
    let inv_sqrt = sqrt_s.try_inverse().ok_or(GsError::DegenerateMeasurement {
        what: "the leg data do not determine the orientation",
    })?;
    let o = c * inv_sqrt;
    let c1 = o.column(0).into_owned();
    let c2 = o.column(1).into_owned();
    Ok(Matrix3::from_columns(&[c1, c2, c1.cross(&c2)]))
}

impl GoughStewart {
    /// Pose from measured leg directions `u` and lengths `q` (eq. 56). `P_i = A_i + q_i u_i`
    /// are the platform points in the world; the pair relations give
    /// `[R e_x, R e_y] = (Σ (P_i − P̄) d_iᵀ) (Σ d_i d_iᵀ)⁻¹` with `d_i` the in-plane parts of
    /// `B_i − B̄`, then `t = P̄ − R B̄`. Exact for exact data.
    /// Generic in the scalar (dual numbers: the sensor-based controller's derivatives).
    pub fn estimate_pose_from_legs<T: Real>(
        &self,
        u: &[Vector3<T>; LEGS],
        q: &[T; LEGS],
    ) -> Result<Pose<T>, GsError> {
        check_finite_slice(q, "leg.q")?;
        let u = unit_directions(u)?;
        let pts: [Vector3<T>; LEGS] =
            std::array::from_fn(|i| self.base_points[i].map(cst::<T>) + u[i] * q[i]);
        let mean = pts.iter().sum::<Vector3<T>>() / cst::<T>(LEGS as f64);
        let mut m = SMatrix::<T, 3, 2>::zeros();
        for (pt, b) in pts.iter().zip(&self.platform_points) {
            let d = b - self.platform_centroid;
            m += (pt - mean) * Vector2::new(cst::<T>(d.x), cst::<T>(d.y)).transpose();
        }
        let rot = rotation_from_two_columns(&(m * self.planar_gram_inv.map(cst::<T>)))?;
        let t = mean - rot * self.platform_centroid.map(cst::<T>);
        Ok(Pose::new(
            t,
            UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(rot)),
        ))
    }

    /// Pose and leg lengths from leg directions alone: eq. (13) for all legs,
    /// `q_i u_i − [R e_x, R e_y] (B_i,x, B_i,y) − t = −A_i`, is linear in the 15 unknowns
    /// (q, the two columns of R, t) — the parallel-manipulator paper's remark that eq. (56) is linear in
    /// `{q_i, q_j, R}`. Solved by Householder QR (18×15); R is then orthonormalised and t, q
    /// re-fitted for that R: `t = −(Σ P_i)⁻¹ Σ P_i (R B_i − A_i)`, `q_i = u_iᵀ (R B_i + t − A_i)`,
    /// `P_i = I − u_i u_iᵀ`.
    pub fn estimate_pose_from_directions(
        &self,
        u: &[Vector3<f64>; LEGS],
    ) -> Result<(Pose, [f64; LEGS]), GsError> {
        let u = unit_directions(u)?;
        let mut a = SMatrix::<f64, 18, 15>::zeros();
        let mut rhs = SVector::<f64, 18>::zeros();
        for i in 0..LEGS {
            let b = self.platform_points[i];
            for k in 0..3 {
                let row = 3 * i + k;
                a[(row, i)] = u[i][k]; // q_i
                a[(row, 6 + k)] = -b.x; // column 1 of R
                a[(row, 9 + k)] = -b.y; // column 2 of R
                a[(row, 12 + k)] = -1.0; // t
                rhs[row] = -self.base_points[i][k];
            }
        }
        let qr = a.qr();
        let r = qr.r();
        let scale = r.diagonal().amax();
        let smallest = r.diagonal().amin();
        if smallest.is_nan() || smallest <= 1e-10 * scale {
            return Err(GsError::DegenerateMeasurement {
                what: "the leg directions do not determine the pose",
            });
        }
        let qtb = qr.q().tr_mul(&rhs);
        let x = r
            .solve_upper_triangular(&qtb)
            .ok_or(GsError::DegenerateMeasurement {
                what: "the leg directions do not determine the pose",
            })?;
        let c = SMatrix::<f64, 3, 2>::new(x[6], x[9], x[7], x[10], x[8], x[11]);
        let rot = rotation_from_two_columns(&c)?;
        // Re-fit t and q for the orthonormal R (closed form, 3×3).
        let mut sum_p = Matrix3::zeros();
        let mut sum_pw = Vector3::zeros();
        for ((ui, b), a) in u.iter().zip(&self.platform_points).zip(&self.base_points) {
            let p = Matrix3::identity() - ui * ui.transpose();
            sum_p += p;
            sum_pw += p * (rot * b - a);
        }
        let t = -(sum_p.try_inverse().ok_or(GsError::DegenerateMeasurement {
            what: "the leg directions are all parallel",
        })? * sum_pw);
        let q: [f64; LEGS] = std::array::from_fn(|i| {
            u[i].dot(&(rot * self.platform_points[i] + t - self.base_points[i]))
        });
        let quat = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(rot));
        Ok((Pose::new(t, quat), q))
    }

    /// Twist from the leg data and their rates (time derivative of eq. 56): the velocity of
    /// B_i is `Ḃ_i = q̇_i u_i + q_i u̇_i = v + ω × R B_i`. Least squares over the pairs:
    /// `ω = (Σ |δ_i|² I − δ_i δ_iᵀ)⁻¹ Σ δ_i × (Ḃ_i − Ḃ̄)` with `δ_i = R (B_i − B̄)`, then
    /// `v = Ḃ̄ − ω × R B̄`. Only the orientation of `pose` is used (e.g. from
    /// [`Self::estimate_pose_from_legs`]).
    /// Generic in the scalar, as [`Self::estimate_pose_from_legs`].
    pub fn estimate_twist<T: Real>(
        &self,
        pose: &Pose<T>,
        u: &[Vector3<T>; LEGS],
        q: &[T; LEGS],
        u_dot: &[Vector3<T>; LEGS],
        q_dot: &[T; LEGS],
    ) -> Result<Twist<T>, GsError> {
        check_pose(pose)?;
        check_finite_slice(q, "leg.q")?;
        check_finite_slice(q_dot, "leg.qd")?;
        for ud in u_dot {
            check_finite3(ud, "leg.ud")?;
        }
        let u = unit_directions(u)?;
        let rot = UnitQuaternion::new_normalize(*pose.orientation.quaternion())
            .to_rotation_matrix()
            .into_inner();
        let b_dot: [Vector3<T>; LEGS] = std::array::from_fn(|i| u[i] * q_dot[i] + u_dot[i] * q[i]);
        let mean = b_dot.iter().sum::<Vector3<T>>() / cst::<T>(LEGS as f64);
        let mut moment = Vector3::zeros();
        for (bd, b) in b_dot.iter().zip(&self.platform_points) {
            let delta = rot * (b - self.platform_centroid).map(cst::<T>);
            moment += delta.cross(&(bd - mean));
        }
        let w = rot * (self.rotational_gram_inv.map(cst::<T>) * (rot.transpose() * moment));
        let v = mean - w.cross(&(rot * self.platform_centroid.map(cst::<T>)));
        Ok(Twist::new(v, w))
    }

    /// Twist and leg rates from directions, lengths and direction rates only (q̇ unknown):
    /// eq. (17) `q_i u̇_i = P_i J_Bi τ` for all legs, least squares
    /// `(Σ J_Biᵀ P_i J_Bi) τ = Σ J_Biᵀ q_i P_i u̇_i`, then `q̇_i = u_iᵀ J_Bi τ` (eq. 16).
    pub fn estimate_twist_from_directions(
        &self,
        pose: &Pose,
        u: &[Vector3<f64>; LEGS],
        q: &[f64; LEGS],
        u_dot: &[Vector3<f64>; LEGS],
    ) -> Result<(Twist, [f64; LEGS]), GsError> {
        check_pose(pose)?;
        check_finite_slice(q, "leg.q")?;
        for ud in u_dot {
            check_finite3(ud, "leg.ud")?;
        }
        let u = unit_directions(u)?;
        let rot = UnitQuaternion::new_normalize(*pose.orientation.quaternion())
            .to_rotation_matrix()
            .into_inner();
        let mut normal = nalgebra::Matrix6::<f64>::zeros();
        let mut rhs = nalgebra::Vector6::<f64>::zeros();
        let mut jb = [SMatrix::<f64, 3, 6>::zeros(); LEGS];
        for i in 0..LEGS {
            let r = rot * self.platform_points[i];
            let mut j = SMatrix::<f64, 3, 6>::zeros();
            j.fixed_view_mut::<3, 3>(0, 0)
                .copy_from(&Matrix3::identity());
            j.fixed_view_mut::<3, 3>(0, 3)
                .copy_from(&(-r.cross_matrix()));
            let p = Matrix3::identity() - u[i] * u[i].transpose();
            normal += j.transpose() * p * j;
            rhs += j.transpose() * (p * u_dot[i] * q[i]);
            jb[i] = j;
        }
        let tau = normal
            .cholesky()
            .ok_or(GsError::DegenerateMeasurement {
                what: "the leg directions do not determine the twist",
            })?
            .solve(&rhs);
        let mut q_dot = [0.0; LEGS];
        for i in 0..LEGS {
            q_dot[i] = u[i].dot(&(jb[i] * tau));
        }
        Ok((Twist::from_vector(&tau), q_dot))
    }
}
