//! Diverging simulations of every catalog FMU and what a master does about them: a step that
//! blows up returns fmi2Discard with the reason logged and the state at the last good point;
//! the master rolls back with fmi2SetFMUstate and retries with a smaller step.

mod common;

use common::*;
use robofmu::cosim::interface::Kind;
use std::sync::atomic::{AtomicUsize, Ordering};

static NEXT_ENV: AtomicUsize = AtomicUsize::new(90_000);
fn env() -> usize {
    NEXT_ENV.fetch_add(1, Ordering::SeqCst)
}

/// The mechanical plants (robots): forces or torques in, motion out, so that huge inputs
/// really make them diverge. Controllers and trajectory generators saturate or have no state.
fn is_plant(e: &robofmu::fmi2::catalog::FmuEntry) -> bool {
    e.interface.n_inputs > 0 && e.interface.value_reference("energy.kinetic").is_some()
}

/// The robots of the catalog, written out: a robot that stops being one (or a new one) fails
/// the tests until this list is updated.
const PLANTS: &[&str] = &[
    "RRRArm",
    "Zoro1",
    "GoughStewart",
    "Quattro",
    "MobileFlex2",
    "MobileFlex3",
];

fn plants() -> Vec<&'static robofmu::fmi2::catalog::FmuEntry> {
    let found: Vec<&str> = robofmu::catalog()
        .iter()
        .filter(|e| is_plant(e))
        .map(|e| e.interface.model_identifier.as_str())
        .collect();
    let (mut a, mut b) = (found.clone(), PLANTS.to_vec());
    a.sort_unstable();
    b.sort_unstable();
    assert_eq!(a, b, "the robots of the catalog are not PLANTS");
    PLANTS.iter().map(|id| entry(id)).collect()
}

/// What a load case of the retry test does to a robot.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Retry {
    /// The step budget runs out at h0 and the retried run matches the reference.
    Exercised,
    /// The robot leaves its workspace under this load: a discard for a domain reason that its
    /// own suite tests, not the budget.
    LeavesDomain,
    /// The load does not drive the robot hard enough to exhaust the budget at h0.
    BudgetSuffices,
}

/// The two load cases, and what each robot is expected to do under them (measured): the
/// retry loop must be exercised on exactly these robot/case pairs.
const CASES: [&str; 2] = ["every input at 30", "masses and inertias / 1000"];
const EXPECTED: &[(&str, [Retry; 2])] = &[
    ("RRRArm", [Retry::Exercised, Retry::Exercised]),
    ("Zoro1", [Retry::Exercised, Retry::Exercised]),
    // Measured: neither load drives it hard enough to exhaust 12 internal steps per 20 ms,
    // and it stays in its workspace for the 0.2 s.
    (
        "GoughStewart",
        [Retry::BudgetSuffices, Retry::BudgetSuffices],
    ),
    // Measured: its arm-range stops hold it in its workspace under both loads, so the budget
    // runs out and the retried run matches the reference (52 and 61 discards, end states
    // within 1.7e-6 and 1.3e-6).
    ("Quattro", [Retry::Exercised, Retry::Exercised]),
    ("MobileFlex2", [Retry::Exercised, Retry::Exercised]),
    ("MobileFlex3", [Retry::Exercised, Retry::Exercised]),
];

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// The last call was a discard, and the log says so with a reason.
fn discard_logged(s: &Session) -> String {
    let log = s.log();
    let line = log
        .iter()
        .find(|l| l.status == DISCARD && l.message.contains("discarded"))
        .unwrap_or_else(|| panic!("{}: discard without a log line: {log:?}", s.id()));
    line.message.clone()
}

#[test]
fn a_non_finite_blow_up_is_discarded_and_the_master_rolls_back() {
    let fmi = Fmi::load();
    let api = fmi.api();
    for e in plants() {
        let s = Session::initialised(
            &api,
            e,
            env(),
            Some(1e-8),
            &[],
            &[("solver.max_steps", 10_000)],
        );
        let u = s.input_vrs();
        for k in 0..50 {
            assert_eq!(s.do_step(k as f64 * 1e-3, 1e-3), OK);
        }
        let t = 0.05;
        let saved = s.get_state();
        let before = bits(&s.observe());
        // A huge torque: the accelerations overflow within the step.
        assert_eq!(s.set_real(&u, &vec![1e300; u.len()]), OK);
        assert_eq!(s.do_step(t, 0.01), DISCARD, "{}", s.id());
        let why = discard_logged(&s);
        let (st, t_good) = s.last_successful_time();
        assert_eq!(st, OK);
        assert!(
            (t..t + 0.01).contains(&t_good),
            "{}: last good time {t_good}",
            s.id()
        );
        // The state kept is a good one: its outputs can be read and are finite.
        let (st, y) = s.get_real(&s.observed());
        assert!(
            st == OK && y.iter().all(|v| v.is_finite()),
            "{}: {st} {y:?} {:?}",
            s.id(),
            s.log()
        );
        assert_eq!(s.do_step(t_good, 1e-3), ERROR, "stepFailed allows no step");
        s.log();
        // The master rolls back and goes on with sane inputs.
        assert_eq!(s.set_state(saved), OK, "{:?}", s.log());
        assert_eq!(bits(&s.observe()), before, "{}: rollback is exact", s.id());
        for k in 0..10 {
            assert_eq!(s.do_step(t + k as f64 * 1e-3, 1e-3), OK, "{:?}", s.log());
        }
        s.free_state(saved);
        eprintln!("{}: discarded at t = {t_good}: {why}", s.id());
    }
}

/// Parameters of an FMU with the physics pushed towards blowing up: every mass and inertia
/// (unit kg, kg.m2) scaled by `mass_scale`, and the mechanical stops' springs and dampers with
/// them, so that the lighter robot's stops ring at the same frequencies.
fn scaled_masses(
    e: &robofmu::fmi2::catalog::FmuEntry,
    mass_scale: f64,
) -> Vec<(&'static str, f64)> {
    e.interface
        .variables
        .iter()
        .filter_map(|v| match v.kind {
            Kind::Real {
                unit: Some("kg" | "kg.m2" | "N/m" | "N.m/rad" | "N.s/m2" | "N.m.s/rad2"),
                start: Some(x),
                ..
            } if v.causality == robofmu::cosim::interface::Causality::Parameter && x > 0.0 => {
                Some((v.name.as_str(), x * mass_scale))
            }
            _ => None,
        })
        .collect()
}

struct Outcome {
    end: Vec<f64>,
    discards: usize,
    smallest: f64,
}

/// The master of FMI 2.0 §4.2.2 with rollback: before each step it takes an FMU state; a
/// discarded step is rolled back and retried with half the step, a good one lets the step grow
/// back towards `h0`. The FMU's step budget is `budget` internal steps.
fn master(
    api: &Api,
    e: &robofmu::fmi2::catalog::FmuEntry,
    params: &[(&str, f64)],
    input: f64,
    budget: i32,
    h0: f64,
    stop: f64,
) -> Option<Outcome> {
    let s = Session::initialised(
        api,
        e,
        env(),
        Some(1e-10),
        params,
        &[("solver.max_steps", budget)],
    );
    let u = s.input_vrs();
    assert_eq!(s.set_real(&u, &vec![input; u.len()]), OK);
    let (mut t, mut h) = (0.0, h0);
    let mut discards = 0;
    let mut smallest = h0;
    let mut state = std::ptr::null_mut();
    while t < stop - 1e-12 {
        let hs = h.min(stop - t);
        assert_eq!(unsafe { (api.get_fmu_state)(s.c, &mut state) }, OK);
        let here = bits(&s.observe());
        match s.do_step(t, hs) {
            OK => {
                t += hs;
                h = (2.0 * h).min(h0);
            }
            DISCARD => {
                discards += 1;
                if !discard_logged(&s).contains("solver.max_steps") {
                    // Not the budget: the robot left its domain (workspace, singularity).
                    s.free_state(state);
                    return None;
                }
                assert_eq!(s.set_state(state), OK, "{:?}", s.log());
                assert_eq!(bits(&s.observe()), here, "{}: rollback is exact", s.id());
                h = hs / 2.0;
                smallest = smallest.min(h);
                assert!(h > 1e-9, "{}: retrying down to h = {h} at t = {t}", s.id());
            }
            st => panic!("{}: status {st}: {:?}", s.id(), s.log()),
        }
    }
    s.free_state(state);
    Some(Outcome {
        end: s.observe(),
        discards,
        smallest,
    })
}

#[test]
fn a_master_retrying_discarded_steps_smaller_gets_through_a_blow_up() {
    let fmi = Fmi::load();
    let api = fmi.api();
    let (h0, stop, budget) = (0.02, 0.2, 12);
    let mut seen = Vec::new();
    for e in plants() {
        let cases = [
            // Torques far beyond what the step budget can follow at h0 ...
            (Vec::new(), 30.0),
            // ... or moderate torques on an arm a thousand times lighter.
            (scaled_masses(e, 1e-3), 0.05),
        ];
        let id = e.interface.model_identifier.as_str();
        let mut outcome = [Retry::LeavesDomain; 2];
        for (c, (params, input)) in cases.into_iter().enumerate() {
            let what = CASES[c];
            // The same run with an unbounded budget and short steps: the reference.
            let reference = master(&api, e, &params, input, 1_000_000, 1e-3, stop);
            let retried = master(&api, e, &params, input, budget, h0, stop);
            let (Some(reference), Some(retried)) = (reference, retried) else {
                eprintln!("{id}, {what}: leaves its domain under this load");
                continue;
            };
            assert_eq!(
                reference.discards, 0,
                "{id}, {what}: the unbounded run was discarded"
            );
            if retried.discards == 0 {
                eprintln!("{id}, {what}: the budget of {budget} steps never ran out");
                outcome[c] = Retry::BudgetSuffices;
                continue;
            }
            outcome[c] = Retry::Exercised;
            let mut worst = 0.0f64;
            for (k, (a, b)) in retried.end.iter().zip(&reference.end).enumerate() {
                let d = (a - b).abs() / (1.0 + a.abs().max(b.abs()));
                if d > 1e-5 {
                    eprintln!("  observed value #{k}: {a} against {b}");
                }
                worst = worst.max(d);
            }
            eprintln!(
                "{id}, {what}: {} discards, smallest retry {:.1e} s, end state within {worst:.1e} of the reference",
                retried.discards, retried.smallest
            );
            // Both runs integrate to rel_tol 1e-10; measured: 1.6e-9 (RRRArm) to 1.1e-7 (Zoro1).
            assert!(worst < 1e-5, "{id}, {what}: {worst:e}");
        }
        seen.push((id, outcome));
    }
    assert_eq!(
        seen, EXPECTED,
        "robot x load case: expected {EXPECTED:?}, saw {seen:?}"
    );
}
