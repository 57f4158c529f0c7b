//! Long and odd runs: 10^6 communication steps without clock drift, one long step against many
//! short ones, steps from 1e-9 s to 100 s. The FMUs covered are those of `OPEN_LOOP`
//! (tests/common), every other catalog FMU is named there with the reason; the ones left out for
//! cost (MobileFlex3) run each test's "fewer steps" variant: 10^4 steps of 10 µs, one 0.1 s
//! step against 100 of 1 ms, steps from 1e-9 s to 0.1 s.
//!
//! The 10^6-step run uses solver.method = rk4 with solver.fixed_step = h, one internal step
//! per communication step, so it takes seconds, not minutes (ROBOFMU_LONG_STEPS changes the
//! count).

mod common;

use common::*;
use std::sync::atomic::{AtomicUsize, Ordering};

static NEXT_ENV: AtomicUsize = AtomicUsize::new(80_000);
fn env() -> usize {
    NEXT_ENV.fetch_add(1, Ordering::SeqCst)
}

/// `n` steps of `h` (rk4, one internal step each; an FMU without states has no solver):
/// `time` stays within a rounding of k·h.
fn no_clock_drift(entries: &[&robofmu::fmi2::catalog::FmuEntry], n: u64, h: f64) {
    let fmi = Fmi::load();
    let api = fmi.api();
    for e in entries {
        let stateless = solver_choices(e) == [None];
        let (reals, ints) = if stateless {
            (vec![], vec![])
        } else {
            (vec![("solver.fixed_step", h)], vec![("solver.method", 2)])
        };
        let s = Session::initialised(&api, e, env(), None, &reals, &ints);
        let time = [s.vr("time")];
        let mut worst = 0.0f64;
        for k in 0..n {
            // The master computes its communication points as t = k·h, never by summation.
            let t = k as f64 * h;
            assert_eq!(s.do_step(t, h), OK, "{} step {k}: {:?}", s.id(), s.log());
            let (st, y) = s.get_real(&time);
            assert_eq!(st, OK);
            let want = (k + 1) as f64 * h;
            let ulps = (y[0] - want).abs() / (f64::EPSILON * want);
            worst = worst.max(ulps);
        }
        // time = (k·h) + h rounded once, against (k+1)·h rounded once: at most a rounding
        // apart, whatever k, so nothing accumulates (measured: 1 ulp at most).
        assert!(worst <= 2.0, "{}: time off by {worst} ulp", s.id());
        let y = s.observe();
        assert!(y.iter().all(|v| v.is_finite()), "{}: {y:?}", s.id());
        eprintln!(
            "{}: {n} steps of {h} s, time at most {worst:.2} eps·t from k·h, ends at {}",
            s.id(),
            y.last().unwrap()
        );
    }
}

#[test]
fn a_million_steps_of_one_millisecond_do_not_drift_from_the_master_clock() {
    let n: u64 = std::env::var("ROBOFMU_LONG_STEPS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1_000_000);
    let test = "a_million_steps_of_one_millisecond_do_not_drift_from_the_master_clock";
    no_clock_drift(&OPEN_LOOP.entries(test), n, 1e-3);
}

#[test]
fn fewer_steps_ten_thousand_steps_of_ten_microseconds_do_not_drift_for_the_costly_fmus() {
    let test =
        "fewer_steps_ten_thousand_steps_of_ten_microseconds_do_not_drift_for_the_costly_fmus";
    no_clock_drift(&OPEN_LOOP.fewer_steps_entries(test), 10_000, 1e-5);
}

/// One step of `n` ms against `n` steps of 1 ms, at relative tolerance 1e-10.
fn one_long_step_equals_many_short_ones(entries: &[&robofmu::fmi2::catalog::FmuEntry], n: usize) {
    let fmi = Fmi::load();
    let api = fmi.api();
    let tol = 1e-10;
    let long_step = n as f64 * 1e-3;
    for e in entries {
        // Joint damping where the FMU has it (`*.viscous`, doc/models.md naming): an undamped arm
        // falling under gravity is chaotic, and two correct integrations part within seconds.
        let damping: Vec<(&str, f64)> = e
            .interface
            .variables
            .iter()
            .filter(|v| v.name.ends_with(".viscous"))
            .map(|v| (v.name.as_str(), 0.05))
            .collect();
        let long = Session::initialised(&api, e, env(), Some(tol), &damping, &[]);
        let short = Session::initialised(&api, e, env(), Some(tol), &damping, &[]);
        assert_eq!(long.do_step(0.0, long_step), OK, "{:?}", long.log());
        for k in 0..n {
            assert_eq!(short.do_step(k as f64 * 1e-3, 1e-3), OK);
        }
        let (a, b) = (long.observe(), short.observe());
        let names: Vec<&str> = long
            .observed()
            .iter()
            .map(|&vr| e.interface.variables[vr as usize].name.as_str())
            .collect();
        let mut worst = (0.0, "");
        let mut worst_accel = (0.0, "");
        for ((x, y), n) in a.iter().zip(&b).zip(&names) {
            let d = (x - y).abs() / (1.0 + x.abs().max(y.abs()));
            // A parallel robot's platform acceleration at rest is its stiffness times the
            // pose difference: Quattro's nacelle yaw (inertia 0.002 kg·m², held by the legs)
            // turns the two runs' difference within the solver's tolerance (twists 4e-8 apart)
            // into 1.2e-6 rad/s² (measured).
            let w = if n.starts_with("twist_dot") {
                &mut worst_accel
            } else {
                &mut worst
            };
            if d > w.0 {
                *w = (d, n);
            }
        }
        assert!(
            worst_accel.0 < 1e-5,
            "{}: {} differs by {:e}",
            e.interface.model_identifier,
            worst_accel.1,
            worst_accel.0
        );
        eprintln!(
            "{}: 1 x {long_step} s against {n} x 1 ms at rel_tol {tol}: largest difference {:.2e} ({}), \
             platform accelerations {:.2e} ({})",
            e.interface.model_identifier, worst.0, worst.1, worst_accel.0, worst_accel.1
        );
        // Measured: 4.2e-8 (RRRArm, qdd[1]) and 1.9e-8 (Zoro1, qdd[5]).
        assert!(
            worst.0 < 1e-6,
            "{}: {} differs by {:e}",
            e.interface.model_identifier,
            worst.1,
            worst.0
        );
    }
}

#[test]
fn one_step_of_ten_seconds_equals_ten_thousand_steps_of_one_millisecond() {
    let test = "one_step_of_ten_seconds_equals_ten_thousand_steps_of_one_millisecond";
    one_long_step_equals_many_short_ones(&OPEN_LOOP.entries(test), 10_000);
}

#[test]
fn fewer_steps_one_step_of_a_tenth_of_a_second_equals_a_hundred_of_one_millisecond_for_the_costly_fmus(
) {
    let test = "fewer_steps_one_step_of_a_tenth_of_a_second_equals_a_hundred_of_one_millisecond_for_the_costly_fmus";
    one_long_step_equals_many_short_ones(&OPEN_LOOP.fewer_steps_entries(test), 100);
}

/// Steps of every size in `sizes`, in that order, each accepted with finite outputs.
fn odd_steps_are_accepted(entries: &[&robofmu::fmi2::catalog::FmuEntry], sizes: &[f64]) {
    let fmi = Fmi::load();
    let api = fmi.api();
    for e in entries {
        let s = Session::initialised(&api, e, env(), None, &[], &[]);
        let mut t = 0.0;
        for &h in sizes {
            assert_eq!(s.do_step(t, h), OK, "{}, h = {h}: {:?}", s.id(), s.log());
            t += h;
            let y = s.observe();
            assert_eq!(*y.last().unwrap(), t, "{}: time after h = {h}", s.id());
            assert!(y.iter().all(|v| v.is_finite()), "{}: {y:?}", s.id());
        }
    }
}

#[test]
fn steps_from_a_nanosecond_to_a_hundred_seconds_are_accepted() {
    let test = "steps_from_a_nanosecond_to_a_hundred_seconds_are_accepted";
    let sizes = [1e-9, 1e-8, 1e-6, 1e-4, 1e-3, 0.1, 1.0, 10.0, 100.0, 1e-9];
    odd_steps_are_accepted(&OPEN_LOOP.entries(test), &sizes);
}

#[test]
fn fewer_steps_steps_from_a_nanosecond_to_a_tenth_of_a_second_are_accepted_for_the_costly_fmus() {
    let test =
        "fewer_steps_steps_from_a_nanosecond_to_a_tenth_of_a_second_are_accepted_for_the_costly_fmus";
    let sizes = [1e-9, 1e-8, 1e-6, 1e-4, 1e-3, 0.01, 0.1, 1e-9];
    odd_steps_are_accepted(&OPEN_LOOP.fewer_steps_entries(test), &sizes);
}
