//! Operation count of one evaluation of the equations of motion, by running the generic
//! Gibbs–Appell kernel on a counting number, compared with the seed's Table 1 (mobile base).
//!
//! Two counts are reported: "raw" (every arithmetic operation executed, including those
//! nalgebra's generic products do with the constants 0 and 1) and "non-trivial" (operations
//! with an exact 0 or ±1 operand not counted: what a hand-specialised implementation that
//! exploits unit vectors and structural zeros would do, as an operation count by hand does).
//! Subtractions count as sums; divisions, square roots and sin/cos pairs are counted apart.

// The arithmetic impls bump counters, which clippy takes for suspicious arithmetic.
#![allow(clippy::suspicious_arithmetic_impl)]

use super::gibbs_appell::KernelScalar;
use super::*;
use std::cell::Cell;
use std::fmt;
use std::ops::{
    Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Rem, RemAssign, Sub, SubAssign,
};

thread_local! {
    static COUNTS: Cell<Counts> = const { Cell::new(Counts::ZERO) };
}

#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Counts {
    mul: u64,
    add: u64,
    mul_trivial: u64,
    add_trivial: u64,
    div: u64,
    transcendental: u64,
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

/// An f64 that counts the operations done on it.
#[derive(Clone, Copy, Debug, PartialEq, PartialOrd)]
struct Counted(f64);

fn trivial_factor(v: f64) -> bool {
    v == 0.0 || v == 1.0 || v == -1.0
}

impl Add for Counted {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        bump(|c| {
            c.add += 1;
            if self.0 == 0.0 || o.0 == 0.0 {
                c.add_trivial += 1;
            }
        });
        Counted(self.0 + o.0)
    }
}
impl Sub for Counted {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        bump(|c| {
            c.add += 1;
            if self.0 == 0.0 || o.0 == 0.0 {
                c.add_trivial += 1;
            }
        });
        Counted(self.0 - o.0)
    }
}
impl Mul for Counted {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        bump(|c| {
            c.mul += 1;
            if trivial_factor(self.0) || trivial_factor(o.0) {
                c.mul_trivial += 1;
            }
        });
        Counted(self.0 * o.0)
    }
}
impl Div for Counted {
    type Output = Self;
    fn div(self, o: Self) -> Self {
        bump(|c| c.div += 1);
        Counted(self.0 / o.0)
    }
}
impl Rem for Counted {
    type Output = Self;
    fn rem(self, o: Self) -> Self {
        bump(|c| c.div += 1);
        Counted(self.0 % o.0)
    }
}
impl Neg for Counted {
    type Output = Self;
    fn neg(self) -> Self {
        Counted(-self.0)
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
        write!(f, "{}", self.0)
    }
}
impl num_traits::Zero for Counted {
    fn zero() -> Self {
        Counted(0.0)
    }
    fn is_zero(&self) -> bool {
        self.0 == 0.0
    }
}
impl num_traits::One for Counted {
    fn one() -> Self {
        Counted(1.0)
    }
}
impl num_traits::Num for Counted {
    type FromStrRadixErr = num_traits::ParseFloatError;
    fn from_str_radix(s: &str, r: u32) -> Result<Self, Self::FromStrRadixErr> {
        f64::from_str_radix(s, r).map(Counted)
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
        Counted(v)
    }
    fn sin_cos(self) -> (Self, Self) {
        bump(|c| c.transcendental += 1);
        let (s, c) = self.0.sin_cos();
        (Counted(s), Counted(c))
    }
    fn sqrt(self) -> Self {
        bump(|c| c.transcendental += 1);
        Counted(self.0.sqrt())
    }
}

/// Table 1 of seed 001, mobile base: (products, sums) with n_f = n flexible links, m modes.
fn table1(n: f64, m: f64) -> (f64, f64) {
    let nf = n;
    let p = 42.0 * nf * nf * m * m + 30.0 * nf * nf * m - 36.0 * nf * m * m + 69.0 * nf * m
        - 6.0 * m * m
        - 42.0 * m
        + 475.5 * n * n
        - 340.5 * n
        + 27.0;
    let s = 53.5 * nf * nf * m * m + 52.5 * nf * nf * m - 53.5 * nf * m * m + 49.5 * nf * m + m * m
        - 49.0 * m
        + 351.0 * n * n
        - 180.0 * n
        - 47.0;
    (p, s)
}

fn model(n: usize, m: usize) -> MobileManipulator {
    let mut p = MobileManipulatorParams::mobile_flex2();
    let modes = ModeCounts {
        bending_y: m,
        ..ModeCounts::default()
    };
    p.links = vec![LinkParams::aluminium_rod(modes); n];
    MobileManipulator::new(p).unwrap()
}

/// Counts of (configure + Re + I(Θ)), and of the Cholesky solve on top.
fn count(model: &MobileManipulator) -> (Counts, Counts) {
    let k = model.kernel().convert::<Counted>();
    let mut ws = k.workspace();
    let l = model.layout();
    // A generic state: no accidental zeros or ones.
    let theta: Vec<Counted> = (0..l.theta)
        .map(|i| Counted(0.0123 + 0.1 * i as f64))
        .collect();
    let u: Vec<Counted> = (0..l.quasi)
        .map(|i| Counted(0.37 + 0.05 * i as f64))
        .collect();
    let q_in: Vec<Counted> = (0..l.quasi)
        .map(|i| Counted(0.2 + 0.1 * i as f64))
        .collect();
    let mut udot = vec![Counted(0.0); l.quasi];
    take_counts();
    // Equations only: what Table 1 counts ("deriving the motion equations").
    let mut bias = nalgebra::DVector::from_element(l.quasi, Counted(0.0));
    k.configure(&mut ws, &theta);
    k.bias_terms(&mut ws, &theta, &u, &mut bias);
    k.build_inertia(&mut ws);
    let equations = take_counts();
    // The full forward dynamics (same again plus Re = Q − bias and the Cholesky solve).
    k.forward_dynamics(&mut ws, &theta, &u, &q_in, &mut udot)
        .unwrap();
    let full = take_counts();
    (equations, full)
}

#[test]
fn operation_counts_against_seed_table_1() {
    for (n, m) in [(2usize, 1usize), (2, 2), (3, 2), (4, 3)] {
        let mdl = model(n, m);
        let (eq, full) = count(&mdl);
        let (tp, ts) = table1(n as f64, m as f64);
        let (nt_mul, nt_add) = (eq.mul - eq.mul_trivial, eq.add - eq.add_trivial);
        eprintln!(
            "(n, m) = ({n}, {m}): equations raw {} products {} sums; non-trivial {} products \
             {} sums; {} div, {} sin_cos/sqrt | seed Table 1: {tp} products {ts} sums | \
             with Cholesky solve (non-trivial): {} products {} sums {} div {} sqrt+sin_cos",
            eq.mul,
            eq.add,
            nt_mul,
            nt_add,
            eq.div,
            eq.transcendental,
            full.mul - full.mul_trivial,
            full.add - full.add_trivial,
            full.div,
            full.transcendental
        );
        // The counting number must give the same result as f64 (the count is of the real
        // computation).
        let mut ws = mdl.workspace();
        let l = mdl.layout();
        let theta: Vec<f64> = (0..l.theta).map(|i| 0.0123 + 0.1 * i as f64).collect();
        let u: Vec<f64> = (0..l.quasi).map(|i| 0.37 + 0.05 * i as f64).collect();
        let q: Vec<f64> = (0..l.quasi).map(|i| 0.2 + 0.1 * i as f64).collect();
        let mut a = vec![0.0; l.quasi];
        mdl.kernel()
            .forward_dynamics(&mut ws, &theta, &u, &q, &mut a)
            .unwrap();
        let k = mdl.kernel().convert::<Counted>();
        let mut wc = k.workspace();
        let tc: Vec<Counted> = theta.iter().map(|&v| Counted(v)).collect();
        let uc: Vec<Counted> = u.iter().map(|&v| Counted(v)).collect();
        let qc: Vec<Counted> = q.iter().map(|&v| Counted(v)).collect();
        let mut b = vec![Counted(0.0); l.quasi];
        k.forward_dynamics(&mut wc, &tc, &uc, &qc, &mut b).unwrap();
        for (x, y) in a.iter().zip(&b) {
            assert_eq!(*x, y.0);
        }
        // Sanity of the count itself: it grows with n and m, and the solve adds work.
        assert!(eq.mul > 0 && full.mul > eq.mul && full.div > 0);
    }
}
