//! A start at static deflection: the modal coordinates that balance the load of gravity (and
//! of the initial joint and platform rates) with the links' stiffness, so that a motion can
//! begin without the ringing of an undeformed start.
//!
//! Korayem & Shafei start their simulations undeformed (δ = 0). Under gravity that is not an
//! equilibrium: at t = 0 every mode is released from δ = 0 and rings about its static
//! deflection, lightly damped (Kelvin–Voigt), for seconds. The deflection solved here is the
//! root of the modal rows of the inverse dynamics (eqs. 50–53) with the modal rates and all
//! accelerations zero, r(δ) = [∂S/∂u̇ + ∂D/∂u + ∂V/∂Θ]_modal = K δ + g(δ) = 0, found by the
//! iteration δ ← δ − K⁻¹ r(δ): K is the exact derivative of the elastic part, and what is
//! left, the change of the gravity and centrifugal load with the deflected geometry, is small
//! against the stiffness, so each pass gains several digits.

use super::{FlexError, MobileManipulator, Workspace};
use nalgebra::{DMatrix, DVector};

/// Passes before giving up: a load that the iteration cannot balance in this many is far
/// outside the small deflections the assumed modes describe.
const MAX_PASSES: usize = 50;

/// Converged when the last correction is below this fraction of the largest deflection
/// (a few ulp of it: the iteration stops at rounding).
const TOLERANCE: f64 = 1e-14;

/// A tip displaced by more than this fraction of its link's length is outside the small
/// deflections of the assumed modes (linear in δ): the start is refused, not made up.
const SMALL: f64 = 0.1;

/// The modal entries of `theta` (joint angles kept) set to the static deflection under
/// gravity and the load of the rates `u` (their modal entries are taken as zero). Returns
/// the number of passes; refuses a deflection that moves a link's tip by more than a tenth
/// of its length.
pub fn solve(
    mm: &MobileManipulator,
    ws: &mut Workspace,
    theta: &mut [f64],
    u: &[f64],
) -> Result<usize, FlexError> {
    let lay = mm.layout();
    if theta.len() != lay.theta || u.len() != lay.quasi {
        return Err(FlexError::Dimension(format!(
            "static deflection: theta has {} entries (needs {}), u {} (needs {})",
            theta.len(),
            lay.theta,
            u.len(),
            lay.quasi
        )));
    }
    // K_i⁻¹ of each link (no stiffness couples two links).
    let mut compliance = Vec::with_capacity(mm.links().len());
    for (i, lm) in mm.links().iter().enumerate() {
        let k: &DMatrix<f64> = &lm.integrals().stiffness;
        compliance.push(k.clone().cholesky().ok_or_else(|| {
            FlexError::InvalidParameter(format!(
                "link {}: the modal stiffness is not positive definite",
                i + 1
            ))
        })?);
    }
    let mut rates = u.to_vec();
    for lm in mm.links() {
        rates[lm.offset() + 1..=lm.offset() + lm.modes().len()].fill(0.0);
    }
    let zero = vec![0.0; lay.quasi];
    let mut load = vec![0.0; lay.quasi];
    for pass in 1..=MAX_PASSES {
        mm.inverse_dynamics(ws, theta, &rates, &zero, &mut load)?;
        let (mut correction, mut size) = (0.0_f64, 0.0_f64);
        for (lm, k) in mm.links().iter().zip(&compliance) {
            let o = lm.offset() + 1;
            let m = lm.modes().len();
            let step = k.solve(&DVector::from_column_slice(&load[o..o + m]));
            for (d, s) in theta[o..o + m].iter_mut().zip(step.iter()) {
                *d -= s;
                correction = correction.max(s.abs());
                size = size.max(d.abs());
            }
        }
        if correction <= TOLERANCE * size || correction == 0.0 {
            return within_small_deflections(mm, theta).map(|()| pass);
        }
    }
    Err(FlexError::ModeSolve(format!(
        "the static deflection did not converge in {MAX_PASSES} passes: the load is too large \
         for the links' stiffness (deflections beyond the assumed modes' small range)"
    )))
}

/// Every link's tip within [`SMALL`] of its length of its undeformed line.
fn within_small_deflections(mm: &MobileManipulator, theta: &[f64]) -> Result<(), FlexError> {
    for (i, lm) in mm.links().iter().enumerate() {
        let tip: nalgebra::Vector3<f64> = lm
            .modes()
            .iter()
            .enumerate()
            .map(|(j, mode)| theta[lm.offset() + 1 + j] * mode.sample(lm.length()).r)
            .sum();
        if tip.norm() > SMALL * lm.length() {
            return Err(FlexError::InvalidParameter(format!(
                "the static deflection moves the tip of link {} by {:.3e} m, more than {SMALL} of \
                 its length {} m: beyond the small deflections the assumed modes describe (a \
                 link too soft or too long for its load)",
                i + 1,
                tip.norm(),
                lm.length()
            )));
        }
    }
    Ok(())
}
