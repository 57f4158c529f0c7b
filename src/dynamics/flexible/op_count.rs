//! Operation count of one evaluation of the equations of motion, by running the generic
//! Gibbs–Appell kernel on a counting number, against Korayem & Shafei's Table 1 (mobile base) and its
//! growth in n and m (Korayem & Shafei's Figs. 3–4). Used by the tests (`op_count_tests.rs`) and by
//! `packaging op-count` (table and figure).
//!
//! Two counts: "raw" (every arithmetic operation executed, including those nalgebra's generic
//! products do with the constants 0 and 1) and "non-trivial" (operations with an exact ±1 or a
//! structural 0 operand, see `Counted`, not counted: what a hand-specialised implementation
//! that exploits unit vectors and structural zeros would do, as an operation count by hand
//! does). Subtractions count as sums; divisions, square roots and sin/cos pairs are counted
//! apart.

// The arithmetic impls bump counters, which clippy takes for suspicious arithmetic.
#![allow(clippy::suspicious_arithmetic_impl)]

use super::gibbs_appell::KernelScalar;
use super::{FlexError, LinkParams, MobileManipulator, MobileManipulatorParams, ModeCounts};
use nalgebra::{DMatrix, DVector};
use std::cell::Cell;
use std::fmt;
use std::ops::{
    Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Rem, RemAssign, Sub, SubAssign,
};

thread_local! {
    static COUNTS: Cell<Counts> = const { Cell::new(Counts::ZERO) };
}

/// Operations counted on [`Counted`] numbers.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Counts {
    pub mul: u64,
    pub add: u64,
    /// Products with an exact 0 or ±1 factor (included in `mul`).
    pub mul_trivial: u64,
    /// Sums with an exact 0 operand (included in `add`).
    pub add_trivial: u64,
    pub div: u64,
    /// sin_cos pairs and square roots.
    pub transcendental: u64,
}

impl Counts {
    const ZERO: Counts = Counts {
        mul: 0,
        add: 0,
        mul_trivial: 0,
        add_trivial: 0,
        div: 0,
        transcendental: 0,
    };

    pub fn products(&self) -> u64 {
        self.mul - self.mul_trivial
    }

    pub fn sums(&self) -> u64 {
        self.add - self.add_trivial
    }
}

fn bump(f: impl FnOnce(&mut Counts)) {
    COUNTS.with(|c| {
        let mut v = c.get();
        f(&mut v);
        c.set(v);
    });
}

fn take_counts() -> Counts {
    COUNTS.with(|c| c.replace(Counts::ZERO))
}

/// An f64 that counts the operations done on it. `zero` marks a structural zero: an exact 0
/// constant or input, or a result that is zero whatever the rounding (a product with such a
/// factor, a sum of two). A sum that cancels to 0 by chance is not one, so the count follows
/// the structure of the algorithm (as a count by hand does), not the luck of the rounding.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Counted {
    pub(crate) v: f64,
    zero: bool,
}

impl Counted {
    pub(crate) fn new(v: f64) -> Self {
        Counted { v, zero: v == 0.0 }
    }
    fn with(v: f64, zero: bool) -> Self {
        Counted { v, zero }
    }
}

impl PartialEq for Counted {
    fn eq(&self, o: &Self) -> bool {
        self.v == o.v
    }
}
impl PartialOrd for Counted {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        self.v.partial_cmp(&o.v)
    }
}

fn sum(a: Counted, b: Counted, v: f64) -> Counted {
    bump(|c| {
        c.add += 1;
        if a.zero || b.zero {
            c.add_trivial += 1;
        }
    });
    Counted::with(v, a.zero && b.zero)
}

impl Add for Counted {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        sum(self, o, self.v + o.v)
    }
}
impl Sub for Counted {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        sum(self, o, self.v - o.v)
    }
}
impl Mul for Counted {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        let unit = |x: f64| x == 1.0 || x == -1.0;
        bump(|c| {
            c.mul += 1;
            if self.zero || o.zero || unit(self.v) || unit(o.v) {
                c.mul_trivial += 1;
            }
        });
        Counted::with(self.v * o.v, self.zero || o.zero)
    }
}
impl Div for Counted {
    type Output = Self;
    fn div(self, o: Self) -> Self {
        bump(|c| c.div += 1);
        Counted::with(self.v / o.v, self.zero)
    }
}
impl Rem for Counted {
    type Output = Self;
    fn rem(self, o: Self) -> Self {
        bump(|c| c.div += 1);
        Counted::with(self.v % o.v, self.zero)
    }
}
impl Neg for Counted {
    type Output = Self;
    fn neg(self) -> Self {
        Counted::with(-self.v, self.zero)
    }
}
impl AddAssign for Counted {
    fn add_assign(&mut self, o: Self) {
        *self = *self + o;
    }
}
impl SubAssign for Counted {
    fn sub_assign(&mut self, o: Self) {
        *self = *self - o;
    }
}
impl MulAssign for Counted {
    fn mul_assign(&mut self, o: Self) {
        *self = *self * o;
    }
}
impl DivAssign for Counted {
    fn div_assign(&mut self, o: Self) {
        *self = *self / o;
    }
}
impl RemAssign for Counted {
    fn rem_assign(&mut self, o: Self) {
        *self = *self % o;
    }
}
impl fmt::Display for Counted {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.v)
    }
}
impl num_traits::Zero for Counted {
    fn zero() -> Self {
        Counted::new(0.0)
    }
    fn is_zero(&self) -> bool {
        self.v == 0.0
    }
}
impl num_traits::One for Counted {
    fn one() -> Self {
        Counted::new(1.0)
    }
}
impl num_traits::Num for Counted {
    type FromStrRadixErr = num_traits::ParseFloatError;
    fn from_str_radix(s: &str, r: u32) -> Result<Self, Self::FromStrRadixErr> {
        f64::from_str_radix(s, r).map(Counted::new)
    }
}
impl nalgebra::SimdValue for Counted {
    const LANES: usize = 1;
    type Element = Counted;
    type SimdBool = bool;
    fn splat(val: Self) -> Self {
        val
    }
    fn extract(&self, _: usize) -> Self {
        *self
    }
    unsafe fn extract_unchecked(&self, _: usize) -> Self {
        *self
    }
    fn replace(&mut self, _: usize, val: Self) {
        *self = val;
    }
    unsafe fn replace_unchecked(&mut self, _: usize, val: Self) {
        *self = val;
    }
    fn select(self, cond: bool, other: Self) -> Self {
        if cond {
            self
        } else {
            other
        }
    }
}
impl nalgebra::Field for Counted {}
impl KernelScalar for Counted {
    fn from_f64(v: f64) -> Self {
        Counted::new(v)
    }
    fn sin_cos(self) -> (Self, Self) {
        bump(|c| c.transcendental += 1);
        let (s, c) = self.v.sin_cos();
        (Counted::with(s, self.zero), Counted::new(c))
    }
    fn sqrt(self) -> Self {
        bump(|c| c.transcendental += 1);
        Counted::with(self.v.sqrt(), self.zero)
    }
}

/// Exponents (of n, of m) of the monomials of Korayem & Shafei's Table 1, in its order.
pub const BASIS: [(i32, i32); 9] = [
    (2, 2),
    (2, 1),
    (1, 2),
    (1, 1),
    (0, 2),
    (0, 1),
    (2, 0),
    (1, 0),
    (0, 0),
];

/// Names of the [`BASIS`] monomials.
pub const BASIS_NAMES: [&str; 9] = ["n²m²", "n²m", "nm²", "nm", "m²", "m", "n²", "n", "1"];

/// Table 1 of Korayem & Shafei, mobile base, products in the [`BASIS`] (n_f = n: every link flexible).
pub const TABLE1_PRODUCTS: [f64; 9] = [42.0, 30.0, -36.0, 69.0, -6.0, -42.0, 475.5, -340.5, 27.0];

/// Table 1 of Korayem & Shafei, mobile base, sums in the [`BASIS`].
pub const TABLE1_SUMS: [f64; 9] = [53.5, 52.5, -53.5, 49.5, 1.0, -49.0, 351.0, -180.0, -47.0];

/// Value at (n, m) of a polynomial with coefficients in the [`BASIS`].
pub fn polynomial(coefficients: &[f64; 9], n: usize, m: usize) -> f64 {
    BASIS
        .iter()
        .zip(coefficients)
        .map(|(&(a, b), c)| c * (n as f64).powi(a) * (m as f64).powi(b))
        .sum()
}

/// Least-squares fit of `points` (n, m, value) in the [`BASIS`] (SVD; needs at least 3
/// distinct n at 3 distinct m for the 9 columns to be independent).
pub fn fit(points: &[(usize, usize, f64)]) -> [f64; 9] {
    let a = DMatrix::from_fn(points.len(), 9, |r, k| {
        let (n, m, _) = points[r];
        (n as f64).powi(BASIS[k].0) * (m as f64).powi(BASIS[k].1)
    });
    let b = DVector::from_iterator(points.len(), points.iter().map(|p| p.2));
    let x = a
        .svd(true, true)
        .solve(&b, 1e-12)
        .expect("SVD with both factors");
    std::array::from_fn(|k| x[k])
}

/// The paper's case for the count: n links with m bending modes each in the plane of its own
/// joint (one transverse direction, as MobileFlex2), mobile base.
pub fn paper_case(n: usize, m: usize) -> Result<MobileManipulator, FlexError> {
    let mut p = MobileManipulatorParams::mobile_flex2();
    let modes = ModeCounts {
        bending_y: m,
        ..ModeCounts::default()
    };
    p.links = vec![LinkParams::aluminium_rod(modes); n];
    MobileManipulator::new(p)
}

/// A generic state (no accidental zeros or ones): Θ, u, Q.
pub fn generic_state(model: &MobileManipulator) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let l = model.layout();
    let theta = (0..l.theta).map(|i| 0.0123 + 0.1 * i as f64).collect();
    let u = (0..l.quasi).map(|i| 0.37 + 0.05 * i as f64).collect();
    let q = (0..l.quasi).map(|i| 0.2 + 0.1 * i as f64).collect();
    (theta, u, q)
}

/// Counts of one evaluation at a generic state: the equations (configure, bias terms and
/// I(Θ): what Table 1 counts, "deriving the motion equations") and the full forward dynamics
/// (the same plus Re = Q − bias and the Cholesky solve).
pub fn count(model: &MobileManipulator) -> (Counts, Counts) {
    let k = model.kernel().convert::<Counted>();
    let mut ws = k.workspace();
    let (theta, u, q) = generic_state(model);
    let wrap = |v: &[f64]| v.iter().map(|&x| Counted::new(x)).collect::<Vec<_>>();
    let (theta, u, q) = (wrap(&theta), wrap(&u), wrap(&q));
    let mut udot = vec![Counted::new(0.0); u.len()];
    let mut bias = DVector::from_element(u.len(), Counted::new(0.0));
    take_counts();
    k.configure(&mut ws, &theta);
    k.bias_terms(&mut ws, &theta, &u, &mut bias);
    k.build_inertia(&mut ws);
    let equations = take_counts();
    // A generic state gives a positive definite I(Θ): the solve cannot fail here.
    k.forward_dynamics(&mut ws, &theta, &u, &q, &mut udot)
        .expect("I(Θ) positive definite at the generic state");
    let full = take_counts();
    (equations, full)
}

/// The (n, m) points of the growth study: n = 1..6 at m = 1, 2, 3 (Fig. 4 of Korayem & Shafei holds m
/// constant) and m = 1..6 at n = 2, 3 (Fig. 3 holds n constant), sorted by (n, m).
pub fn growth_grid() -> Vec<(usize, usize)> {
    let mut g: Vec<(usize, usize)> = (1..=6)
        .flat_map(|n| (1..=3).map(move |m| (n, m)))
        .chain(
            [2, 3]
                .into_iter()
                .flat_map(|n| (1..=6).map(move |m| (n, m))),
        )
        .collect();
    g.sort_unstable();
    g.dedup();
    g
}

/// One point of the growth study.
#[derive(Clone, Copy, Debug)]
pub struct GrowthRow {
    pub n: usize,
    pub m: usize,
    /// The equations (configure + Re + I(Θ)).
    pub equations: Counts,
    /// With the Cholesky solve.
    pub full: Counts,
}

impl GrowthRow {
    /// Table 1 (products, sums) at this point.
    pub fn table1(&self) -> (f64, f64) {
        (
            polynomial(&TABLE1_PRODUCTS, self.n, self.m),
            polynomial(&TABLE1_SUMS, self.n, self.m),
        )
    }
}

/// Counts at every point of `points`.
pub fn growth(points: &[(usize, usize)]) -> Result<Vec<GrowthRow>, FlexError> {
    points
        .iter()
        .map(|&(n, m)| {
            let (equations, full) = count(&paper_case(n, m)?);
            Ok(GrowthRow {
                n,
                m,
                equations,
                full,
            })
        })
        .collect()
}

/// The count is exactly a polynomial in the [`BASIS`] from this n on (every m ≥ 1). Every
/// link k ≥ 3 is alike (twist α_k = 0, so Rx(α_k) = I and the planar bending modes keep
/// exact zeros in its rotations), and each added link adds work that is affine in the links
/// before and after it: the I(Θ) column of a coordinate of link j runs the acceleration pass
/// from link j outwards and the backward pass over all links (eqs. 93–102), so the total is
/// quadratic in n; per link the loops are at most double loops over the modes (C9_kf, eq. 33;
/// the modal-mass loop costs nothing non-trivial on a unit quasi-acceleration), so it is
/// quadratic in m. Links 1 and 2 differ (α_1 = −90°, α_2 = +90°: dense rotations, cos 90° =
/// 6e-17 is not 0), so n = 1 and n = 2 fall below the polynomial; with α_2 = 0 it holds from
/// n = 2.
pub const POLYNOMIAL_FROM_N: usize = 3;

/// Fits of our non-trivial (products, sums) of the equations over the `rows` with
/// n ≥ [`POLYNOMIAL_FROM_N`].
pub fn fit_rows(rows: &[GrowthRow]) -> ([f64; 9], [f64; 9]) {
    let pts = |f: fn(&Counts) -> u64| -> Vec<(usize, usize, f64)> {
        rows.iter()
            .filter(|r| r.n >= POLYNOMIAL_FROM_N)
            .map(|r| (r.n, r.m, f(&r.equations) as f64))
            .collect()
    };
    (fit(&pts(Counts::products)), fit(&pts(Counts::sums)))
}

/// Rounds off the fit's rounding noise (and −0) for printing.
fn tidy(x: f64) -> f64 {
    (x * 1e6).round() / 1e6 + 0.0
}

/// The growth table, the fitted coefficients and the deviations below n =
/// [`POLYNOMIAL_FROM_N`] as text.
pub fn report(rows: &[GrowthRow]) -> String {
    let mut s = String::from(
        " n m | ours: products  sums | Table 1: products   sums | ours/Table 1: products  sums \
         | with Cholesky: products  sums\n",
    );
    for r in rows {
        let (tp, ts) = r.table1();
        let (p, a) = (r.equations.products(), r.equations.sums());
        s.push_str(&format!(
            "{:2}{:2} | {:15}{:6} | {:17}{:7} | {:22.3}{:6.3} | {:23}{:6}\n",
            r.n,
            r.m,
            p,
            a,
            tp,
            ts,
            p as f64 / tp,
            a as f64 / ts,
            r.full.products(),
            r.full.sums()
        ));
    }
    let (fp, fs) = fit_rows(rows);
    s.push_str(&format!(
        "\nleast-squares fit over n >= {POLYNOMIAL_FROM_N} in the basis of Table 1 \
         (ours | Table 1):\n"
    ));
    for k in 0..9 {
        s.push_str(&format!(
            "{:>5}: products {:9.3} | {:7.1}    sums {:9.3} | {:7.1}\n",
            BASIS_NAMES[k],
            tidy(fp[k]),
            TABLE1_PRODUCTS[k],
            tidy(fs[k]),
            TABLE1_SUMS[k]
        ));
    }
    let worst = rows
        .iter()
        .filter(|r| r.n >= POLYNOMIAL_FROM_N)
        .map(|r| {
            let dp = r.equations.products() as f64 - polynomial(&fp, r.n, r.m);
            let ds = r.equations.sums() as f64 - polynomial(&fs, r.n, r.m);
            dp.abs().max(ds.abs())
        })
        .fold(0.0, f64::max);
    s.push_str(&format!(
        "largest |count - fit| at n >= {POLYNOMIAL_FROM_N}: {worst:.2e}\n\
         count - fit below n = {POLYNOMIAL_FROM_N} (products / sums):"
    ));
    for r in rows.iter().filter(|r| r.n < POLYNOMIAL_FROM_N) {
        s.push_str(&format!(
            " ({}, {}) {:.0} / {:.0}",
            r.n,
            r.m,
            tidy(r.equations.products() as f64 - polynomial(&fp, r.n, r.m)),
            tidy(r.equations.sums() as f64 - polynomial(&fs, r.n, r.m))
        ));
    }
    s.push('\n');
    s
}
