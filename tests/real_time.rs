//! The fixed-cost real-time mode (`solver.method = rosw`, src/cosim/rosenbrock.rs) on the
//! flexible mobile manipulator (Korayem & Shafei): the same number of right-hand-side
//! evaluations in every communication step (counted in the model), the accuracy against a
//! tight-tolerance Dormand–Prince reference, the energy balance, and the Integer twin
//! `solver.method_index` that masters without Enumeration support (libcosim) set.
//! `cargo test --profile fmu-dev --test real_time` (about 1 min).

#[path = "common/flex_open_loop.rs"]
mod flex_open_loop;

use robofmu::cosim::rosenbrock::RosenbrockW;
use robofmu::cosim::solver::Rhs;
use robofmu::cosim::{StepOutcome, Unit};
use robofmu::dynamics::flexible::link_modes::ModeKind;
use robofmu::dynamics::flexible::{
    MobileManipulator, MobileManipulatorParams, QuasiStatic, Workspace,
};
use robofmu::fmi2::catalog::FmuEntry;

/// The equations of motion under constant torques, counting its evaluations.
struct Counted {
    mm: MobileManipulator,
    ws: Workspace,
    tau: Vec<f64>,
    calls: usize,
    /// Quasi-static axial and torsional modes, and the passes of its fixed point summed.
    qs: Option<QuasiStatic>,
    passes: usize,
    /// Gives the solver the model's W (`elastic_jacobian`), counted in `estimates`.
    elastic: bool,
    estimates: usize,
    /// The joint angles' columns, differenced beside the estimate (as the FMU does).
    joints: Vec<usize>,
    /// The other columns of rosw4's lagged correction (as the FMU has them).
    corrected: Vec<usize>,
}

impl Counted {
    fn new(p: MobileManipulatorParams) -> Self {
        let mm = MobileManipulator::new(p).unwrap();
        let mm_joints: Vec<usize> = mm.links().iter().map(|l| l.offset()).collect();
        let l = mm.layout();
        let corrected = (0..l.theta)
            .filter(|c| !mm_joints.contains(c))
            .chain(l.velocities..l.velocities + l.quasi)
            .collect();
        let ws = mm.workspace();
        let mut tau = vec![0.0; mm.links().len()];
        tau[0] = 0.2;
        tau[1] = 1.5;
        Counted {
            mm,
            ws,
            tau,
            calls: 0,
            qs: None,
            passes: 0,
            elastic: false,
            estimates: 0,
            joints: mm_joints,
            corrected,
        }
    }
    fn elastic(p: MobileManipulatorParams) -> Self {
        Counted {
            elastic: true,
            ..Self::new(p)
        }
    }
    fn quasi_static(p: MobileManipulatorParams) -> Self {
        let mut c = Self::new(p);
        c.qs = QuasiStatic::new(&c.mm, &[ModeKind::Axial, ModeKind::Torsion]).unwrap();
        assert!(c.qs.is_some());
        c
    }
    fn start(&self) -> Vec<f64> {
        let l = self.mm.layout();
        let mut x = vec![0.0; l.len];
        x[self.mm.links()[1].offset()] = 0.3;
        x[l.velocities] = 0.5;
        x
    }
}

impl Rhs for Counted {
    fn eval(&mut self, _t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), String> {
        self.calls += 1;
        match self.qs.as_mut() {
            Some(qs) => {
                let r = qs.derivatives(&self.mm, &mut self.ws, x, &self.tau, 0.3, 0.2, dx);
                self.passes += qs.iterations();
                r
            }
            None => self
                .mm
                .derivatives(&mut self.ws, x, &self.tau, 0.3, 0.2, dx),
        }
        .map_err(|e| e.to_string())
    }

    fn jacobian_estimate(
        &mut self,
        _t: f64,
        x: &[f64],
        w: &mut nalgebra::DMatrix<f64>,
    ) -> Result<bool, String> {
        if !self.elastic {
            return Ok(false);
        }
        self.estimates += 1;
        let frozen = self.qs.as_ref().map_or(&[][..], |q| q.coords());
        self.mm
            .elastic_jacobian(&mut self.ws, x, frozen, w)
            .map_err(|e| e.to_string())?;
        Ok(true)
    }

    fn differenced_columns(&self) -> &[usize] {
        if self.elastic {
            &self.joints
        } else {
            &[]
        }
    }

    fn corrected_columns(&self) -> &[usize] {
        if self.elastic {
            &self.corrected
        } else {
            &[]
        }
    }
}

#[test]
fn the_fixed_cost_mode_evaluates_the_same_number_of_times_every_step() {
    for (accurate, elastic, substeps) in [
        (false, false, 1),
        (false, false, 10),
        (false, true, 1),
        (false, true, 10),
        (true, false, 1),
        (true, true, 1),
        (true, true, 2),
    ] {
        let p = MobileManipulatorParams::mobile_flex3();
        let mut f = if elastic {
            Counted::elastic(p)
        } else {
            Counted::new(p)
        };
        let mut x = f.start();
        let n = x.len();
        let mut s = if accurate {
            RosenbrockW::accurate(n)
        } else {
            RosenbrockW::new(n)
        };
        // One evaluation at the start, then with the forward-difference Jacobian one per state
        // and one for ∂f/∂t; with the model's W one per joint angle (rosw) or one column of
        // the lagged correction (rosw4); four per substep less the first stage of the first.
        let differenced = match (elastic, accurate) {
            (false, _) => n + 1,
            (true, false) => f.joints.len(),
            (true, true) => RosenbrockW::LAGGED_PER_CALL,
        };
        let expected = s.evaluations_per_call(differenced, substeps);
        assert_eq!(expected, differenced + 4 * substeps);
        for k in 0..300 {
            let t = k as f64 * 1e-3;
            let (before, estimates_before) = (f.calls, f.estimates);
            let st = s
                .integrate(&mut f, t, t + 1e-3, &mut x, 1e-3 / substeps as f64, 100)
                .unwrap();
            let label =
                format!("step {k}, {substeps} substeps, elastic W {elastic}, rosw4 {accurate}");
            assert_eq!(f.calls - before, expected, "{label}");
            assert_eq!(st.evaluations, expected, "{label}");
            assert_eq!(
                f.estimates - estimates_before,
                usize::from(elastic),
                "{label}"
            );
            assert_eq!(st.jacobian_estimates, usize::from(elastic), "{label}");
            assert_eq!((st.accepted, st.rejected), (substeps, 0));
        }
        assert!(x.iter().all(|v| v.is_finite()));
    }
}

/// ∂f/∂x by central differences of the f64 equations (step 1e-6 of the state's scale: a
/// relative error near 1e-8 on these entries, far below the bounds it is compared with).
fn central_jacobian(f: &mut Counted, x: &[f64]) -> nalgebra::DMatrix<f64> {
    let n = x.len();
    let mut j = nalgebra::DMatrix::zeros(n, n);
    let (mut xp, mut fp, mut fm) = (x.to_vec(), vec![0.0; n], vec![0.0; n]);
    for c in 0..n {
        let d = 1e-6 * x[c].abs().max(1e-4);
        xp[c] = x[c] + d;
        f.eval(0.0, &xp, &mut fp).unwrap();
        xp[c] = x[c] - d;
        f.eval(0.0, &xp, &mut fm).unwrap();
        xp[c] = x[c];
        for r in 0..n {
            j[(r, c)] = (fp[r] - fm[r]) / (2.0 * d);
        }
    }
    j
}

/// What the fixed-cost mode's W must hold: the elastic estimate
/// (`MobileManipulator::elastic_jacobian`) equals ∂f/∂x on every modal coordinate's column
/// along the bench's motion, to the terms it leaves out (gravity's and the velocity terms'
/// change with the deflection, O(g/L, q̇²) against K/I ≈ ω²): measured 5e-3 at most on every
/// modal column but one, 1.4e-2 on the softest (a bending mode of the first link, whose ω² is
/// the smallest), so the bound is 3e-2; the fast modes the step damps are the model's. The
/// joint angles' columns, which it leaves out (the solver differences them), are where the
/// two differ entirely.
#[test]
fn the_elastic_estimate_is_the_jacobian_on_the_modal_coordinates() {
    let mut f = Counted::new(MobileManipulatorParams::mobile_flex3());
    let mut x = f.start();
    let l = f.mm.layout();
    let n = x.len();
    let mut dp = robofmu::cosim::solver::DormandPrince::new(n);
    let opts = robofmu::cosim::solver::Options {
        rel_tol: 1e-9,
        abs_tol: 1e-12,
        max_steps: 10_000_000,
        max_step: 0.0,
    };
    let mut h = 0.0;
    let mut w = nalgebra::DMatrix::zeros(n, n);
    let joints = f.joints.clone();
    let mut worst_modal: f64 = 0.0;
    let mut least_joint: f64 = f64::INFINITY;
    for sample in 0..6 {
        let t = 0.05 * sample as f64;
        if sample > 0 {
            dp.integrate(&mut f, t - 0.05, t, &mut x, &mut h, &opts)
                .unwrap();
        }
        let j = central_jacobian(&mut f, &x);
        f.mm.elastic_jacobian(&mut f.ws, &x, &[], &mut w).unwrap();
        // Acceleration rows, one column at a time.
        let rows = l.velocities..l.len;
        let column_error = |c: usize| -> f64 {
            let (mut d, mut r) = (0.0f64, 0.0f64);
            for i in rows.clone() {
                d += (j[(i, c)] - w[(i, c)]).powi(2);
                r += j[(i, c)].powi(2);
            }
            (d / r).sqrt()
        };
        for c in (0..l.theta).filter(|c| !joints.contains(c)) {
            worst_modal = worst_modal.max(column_error(c));
        }
        for &c in &joints {
            least_joint = least_joint.min(column_error(c));
        }
        // The kinematic rows are exact.
        for i in 0..l.velocities {
            for c in 0..n {
                assert!(
                    (j[(i, c)] - w[(i, c)]).abs() <= 1e-7 * (1.0 + j[(i, c)].abs()),
                    "t = {t}: row {i}, column {c}: {} against {}",
                    w[(i, c)],
                    j[(i, c)]
                );
            }
        }
    }
    eprintln!(
        "elastic estimate: worst relative column error on the modal coordinates {worst_modal:.2e}, \
         least on the joint angles {least_joint:.2e}"
    );
    assert!(worst_modal < 3e-2, "{worst_modal:e}");
    assert!(least_joint > 0.5, "{least_joint:e}");
}

/// Outputs after every 1 ms step of a unit started as `benches/real_time.rs` starts it:
/// (ee.p, q, energy balance E_kin + E_pot + E_dissipated − E_input).
struct Record {
    ee: Vec<[f64; 3]>,
    q: Vec<Vec<f64>>,
    balance: Vec<f64>,
    kinetic_peak: f64,
}

fn shipped(id: &str) -> &'static FmuEntry {
    robofmu::catalog()
        .iter()
        .find(|e| e.interface.model_identifier == id)
        .unwrap()
}

fn record(e: &FmuEntry, ints: &[(&str, i64)], reals: &[(&str, f64)], steps: usize) -> Record {
    let mut u = started(e, ints, reals, false);
    record_from(e, u.as_mut(), 0, steps)
}

/// A unit initialised as `benches/real_time.rs` starts it, the torques applied.
fn started(
    e: &FmuEntry,
    ints: &[(&str, i64)],
    reals: &[(&str, f64)],
    quasi_static: bool,
) -> Box<dyn Unit> {
    let vr = |n: &str| e.interface.value_reference(n).unwrap() as usize;
    let mut u: Box<dyn Unit> = e.instantiate();
    u.setup_experiment(Some(1e-10), 0.0, None);
    for &(n, v) in reals.iter().chain(&flex_open_loop::START) {
        u.set_real(vr(n), v).unwrap();
    }
    for &(n, v) in ints {
        u.set_integer(vr(n), v).unwrap();
    }
    u.set_boolean(vr(QUASI_STATIC), quasi_static).unwrap();
    u.exit_initialization().unwrap();
    for (n, v) in flex_open_loop::TORQUES {
        u.set_real(vr(n), v).unwrap();
    }
    u
}

/// `steps` steps of 1 ms from step `first` on, recorded.
fn record_from(e: &FmuEntry, u: &mut dyn Unit, first: usize, steps: usize) -> Record {
    let vr = |n: &str| e.interface.value_reference(n).unwrap() as usize;
    let joints = (1..)
        .take_while(|i| e.interface.value_reference(&format!("q[{i}]")).is_some())
        .count();
    let mut r = Record {
        ee: Vec::new(),
        q: Vec::new(),
        balance: Vec::new(),
        kinetic_peak: 0.0,
    };
    for k in first..first + steps {
        assert_eq!(
            u.do_step(k as f64 * 1e-3, 1e-3),
            StepOutcome::Ok,
            "step {k}"
        );
        let mut get = |n: &str| u.get_real(vr(n)).unwrap();
        r.ee.push(std::array::from_fn(|i| get(&format!("ee.p[{}]", i + 1))));
        r.q.push((1..=joints).map(|j| get(&format!("q[{j}]"))).collect());
        let kin = get("energy.kinetic");
        r.kinetic_peak = r.kinetic_peak.max(kin);
        r.balance
            .push(kin + get("energy.potential") + get("energy.dissipated") - get("energy.input"));
    }
    r
}

/// The FMU parameter of the quasi-static axial and torsional modes.
const QUASI_STATIC: &str = "model.quasi_static_axial_torsion";

/// Largest deviation of the end effector (m) and of the joint angles (rad).
fn deviation(a: &Record, b: &Record) -> (f64, f64) {
    let mut ee: f64 = 0.0;
    let mut q: f64 = 0.0;
    for k in 0..a.ee.len() {
        for i in 0..3 {
            ee = ee.max((a.ee[k][i] - b.ee[k][i]).abs());
        }
        for (x, y) in a.q[k].iter().zip(&b.q[k]) {
            q = q.max((x - y).abs());
        }
    }
    (ee, q)
}

/// Largest change of the energy balance from its start.
fn balance_drift(r: &Record) -> f64 {
    r.balance
        .iter()
        .map(|b| (b - r.balance[0]).abs())
        .fold(0.0, f64::max)
}

const ROSW: i64 = 4;
/// (FMU, substep, steps of 1 ms, bound on ee (m), bound on q (rad)) against dopri45 at
/// rel 1e-10, abs 1e-13 (its own error: 3e-11 m). The bounds are the measured errors with a
/// margin of 3 (2.2e-6 m, 6.4e-5 rad; 1.1e-5 m, 2.0e-4 rad): order 3 at ωh = 0.05 on the
/// 75 Hz bending mode of MobileFlex2, and on MobileFlex3 the amplitude of the 2.5–5.9 kHz
/// axial and torsional ringing that the L-stable method damps and the reference resolves
/// (halving the substep changes it by 13 % only). MobileFlex3 over 0.3 s: its reference costs
/// ~40 ms per step.
const CASES: [(&str, f64, usize, f64, f64); 2] = [
    ("MobileFlex2", 1e-4, 3000, 7e-6, 2e-4),
    ("MobileFlex3", 1e-4, 300, 3.5e-5, 6e-4),
];
/// The energy balance E_kin + E_pot + E_dissipated − E_input stays within this fraction of
/// the peak kinetic energy (measured 1.5e-5 and 8.3e-5: the energy of the damped fast modes,
/// which the method takes out without booking it as dissipated; the reference closes it to
/// 1e-10).
const ENERGY_BOUND: f64 = 3e-4;

const ROSW4: i64 = 5;
/// rosw4 (ROS34PW3 with the lagged Jacobian correction) on the same motion at 0.5 ms
/// substeps: the measured errors (1.3e-5 m, 3.5e-4 rad; 2.6e-5 m, 5.7e-4 rad) with a margin
/// of 3. This motion's torque steps from an arm out of equilibrium set every mode ringing,
/// and the error is that ringing, which the reference resolves and neither fixed-cost method
/// does (A-stable, |R(∞)| = 0.63, rosw4 damps the kHz modes over a few steps); in the PID
/// systems' smooth motion rosw4 at 0.5 ms is within 3e-7 m (`benches/real_time.rs`,
/// `tests/python/test_mobile_flex.py`).
const CASES_ROSW4: [(&str, f64, usize, f64, f64); 2] = [
    ("MobileFlex2", 5e-4, 3000, 4e-5, 1.1e-3),
    ("MobileFlex3", 5e-4, 300, 8e-5, 1.7e-3),
];

#[test]
fn rosw_follows_the_reference_and_closes_the_energy_balance() {
    for (method, (id, h, steps, ee_bound, q_bound)) in CASES
        .into_iter()
        .map(|c| (ROSW, c))
        .chain(CASES_ROSW4.into_iter().map(|c| (ROSW4, c)))
    {
        let label = if method == ROSW { "rosw" } else { "rosw4" };
        let e = shipped(id);
        let reference = record(e, &[], &[("solver.abs_tol", 1e-13)], steps);
        let run = record(
            e,
            &[("solver.method", method)],
            &[("solver.fixed_step", h)],
            steps,
        );
        let (ee, q) = deviation(&run, &reference);
        let (drift, drift_ref) = (balance_drift(&run), balance_drift(&reference));
        eprintln!(
            "{id} {label} h = {h:e}, {steps} ms: ee {ee:.2e} m, q {q:.2e} rad; energy balance drift \
             {drift:.2e} J (reference {drift_ref:.2e} J, peak kinetic {:.2e} J)",
            run.kinetic_peak
        );
        assert!(
            ee < ee_bound && q < q_bound,
            "{id} {label}: ee {ee:e}, q {q:e}"
        );
        assert!(
            drift < ENERGY_BOUND * run.kinetic_peak,
            "{id} {label}: drift {drift:e}"
        );
    }
}

#[test]
fn the_integer_twin_selects_the_same_solver_and_refuses_a_disagreement() {
    let e = shipped("MobileFlex2");
    let by_enum = record(
        e,
        &[("solver.method", ROSW)],
        &[("solver.fixed_step", 5e-4)],
        50,
    );
    let by_index = record(
        e,
        &[("solver.method_index", ROSW)],
        &[("solver.fixed_step", 5e-4)],
        50,
    );
    let both = record(
        e,
        &[("solver.method", ROSW), ("solver.method_index", ROSW)],
        &[("solver.fixed_step", 5e-4)],
        50,
    );
    let default = record(e, &[], &[("solver.fixed_step", 5e-4)], 50);
    let bits = |r: &Record| -> Vec<u64> { r.ee.iter().flatten().map(|v| v.to_bits()).collect() };
    assert_eq!(bits(&by_enum), bits(&by_index));
    assert_eq!(bits(&by_enum), bits(&both));
    assert_ne!(
        bits(&by_enum),
        bits(&default),
        "rosw and dopri45 gave the same bits"
    );
    // Both set, to different solvers: refused at initialisation with both names.
    let vr = |n: &str| e.interface.value_reference(n).unwrap() as usize;
    let mut u = e.instantiate();
    u.set_integer(vr("solver.method"), 3).unwrap();
    u.set_integer(vr("solver.method_index"), ROSW).unwrap();
    let err = u.exit_initialization().unwrap_err();
    assert!(
        err.contains("solver.method = 3") && err.contains("solver.method_index = 4"),
        "{err}"
    );
    // Out of range: refused when set.
    assert!(u.set_integer(vr("solver.method_index"), 6).is_err());
    assert!(u.set_integer(vr("solver.method_index"), -1).is_err());
}

/// MobileFlex3 with `model.quasi_static_axial_torsion` against the paper's model (dynamic
/// axial and torsional modes), both with dopri45 at rel 1e-10 over 0.1 s, at the default
/// Young's modulus and at 100 times it. The option drops the inertia and the rates of the
/// axial and torsional coordinates, terms of first order in their deflection δ_s ∝ 1/E: the
/// deviation and the energy balance's drift (the power of the dropped terms) must fall with
/// E (measured: ee 2.9e-5 → 6.2e-7 m, q 6.4e-4 → 9.3e-6 rad, drift 5.5e-5 → 6.6e-7 J, ratios
/// 46, 68 and 84; first order would be 100, and the bending modes stiffen with E as well).
/// It is not the fast modes' ringing: the dynamic model under rosw at 0.25 ms, which damps
/// it, stays 1.4e-5 m from its reference where the quasi-static one is 1.1e-4 m away (0.3 s).
/// Bounds: the measured values at the default E with a margin of 3, ratios above 20. Over
/// the bench's 1 s, as the arm whips at several rad/s, the deviation grows to 1.7e-2 m and
/// 4.9e-2 rad (`benches/real_time.rs`, MobileFlex3qs).
const QS_EE_BOUND: f64 = 9e-5;
const QS_Q_BOUND: f64 = 2e-3;
const QS_DRIFT_BOUND: f64 = 1.7e-4;

#[test]
fn quasi_static_axial_torsion_converges_to_the_dynamic_modes_as_they_stiffen() {
    let e = shipped("MobileFlex3");
    let steps = 100;
    let mut results = Vec::new();
    for scale in [1.0, 100.0] {
        let names: Vec<String> = (1..=3).map(|i| format!("link[{i}].E")).collect();
        let mut reals = vec![("solver.abs_tol", 1e-13)];
        for n in &names {
            reals.push((n.as_str(), 70e9 * scale));
        }
        let dynamic = record(e, &[], &reals, steps);
        let mut u = started(e, &[], &reals, true);
        let quasi = record_from(e, u.as_mut(), 0, steps);
        let (ee, q) = deviation(&quasi, &dynamic);
        let drift = balance_drift(&quasi);
        eprintln!(
            "MobileFlex3, E x {scale}: quasi-static axial/torsion against the dynamic modes over \
             {steps} ms: ee {ee:.2e} m, q {q:.2e} rad; energy balance drift {drift:.2e} J (peak \
             kinetic {:.2e} J, dynamic model's drift {:.2e} J)",
            quasi.kinetic_peak,
            balance_drift(&dynamic)
        );
        assert!(ee > 0.0, "the option changed nothing");
        results.push((ee, q, drift));
    }
    let [(ee, q, drift), (ee100, q100, drift100)] = results[..] else {
        unreachable!()
    };
    assert!(
        ee < QS_EE_BOUND && q < QS_Q_BOUND && drift < QS_DRIFT_BOUND,
        "ee {ee:e}, q {q:e}, drift {drift:e}"
    );
    assert!(
        ee / ee100 > 20.0 && q / q100 > 20.0 && drift / drift100 > 20.0,
        "ratios {} {} {}",
        ee / ee100,
        q / q100,
        drift / drift100
    );
}

#[test]
fn quasi_static_is_a_no_op_on_mobile_flex2_which_has_no_axial_or_torsional_mode() {
    let e = shipped("MobileFlex2");
    let mut a = started(e, &[], &[], false);
    let mut b = started(e, &[], &[], true);
    let (ra, rb) = (
        record_from(e, a.as_mut(), 0, 50),
        record_from(e, b.as_mut(), 0, 50),
    );
    let bits = |r: &Record| -> Vec<u64> { r.ee.iter().flatten().map(|v| v.to_bits()).collect() };
    assert_eq!(bits(&ra), bits(&rb));
}

#[test]
fn quasi_static_fixed_cost_mode_evaluates_the_same_number_of_times_every_step() {
    let mut f = Counted::quasi_static(MobileManipulatorParams::mobile_flex3());
    let mut x = f.start();
    let n = x.len();
    let mut s = RosenbrockW::new(n);
    let expected = s.evaluations_per_call(n + 1, 1);
    let mut passes = Vec::new();
    for k in 0..1000 {
        let t = k as f64 * 1e-3;
        let (before, passes_before) = (f.calls, f.passes);
        let st = s.integrate(&mut f, t, t + 1e-3, &mut x, 1e-3, 100).unwrap();
        assert_eq!(f.calls - before, expected, "step {k}");
        assert_eq!((st.accepted, st.rejected), (1, 0));
        passes.push(f.passes - passes_before);
    }
    let (lo, hi) = (passes.iter().min().unwrap(), passes.iter().max().unwrap());
    eprintln!(
        "quasi-static fixed point: {lo}..{hi} kernel passes per 1 ms step ({expected} evaluations)"
    );
    // Two passes per evaluation (quasi_static::PASSES), every step: the cost is fixed.
    assert_eq!((*lo, *hi), (2 * expected, 2 * expected));
    assert!(x.iter().all(|v| v.is_finite()));
}

#[test]
fn quasi_static_fmu_state_restores_bit_for_bit() {
    let e = shipped("MobileFlex3");
    let mut u = started(e, &[("solver.method", ROSW)], &[], true);
    record_from(e, u.as_mut(), 0, 20);
    let saved = u.state();
    let first = record_from(e, u.as_mut(), 20, 20);
    u.set_state(&saved).unwrap();
    let again = record_from(e, u.as_mut(), 20, 20);
    let bits = |r: &Record| -> Vec<u64> {
        r.ee.iter()
            .flatten()
            .chain(r.q.iter().flatten())
            .chain(&r.balance)
            .map(|v| v.to_bits())
            .collect()
    };
    assert_eq!(bits(&first), bits(&again));
}

/// The fastest real-time option with quasi-static axial and torsional modes, rk4 at 0.25 ms
/// (MobileFlex3qs in `benches/real_time.rs`), against its own model's dopri45 reference at
/// rel 1e-10 over 0.3 s. Bounds: measured (3.8e-5 m, 2.2e-4 rad) with a margin of 3. Far
/// from the 1e-6: rk4 at 0.25 ms runs at ωh ≈ 3 on the highest bending modes (near
/// 2 kHz), at its stability limit, and gets their amplitude and phase wrong.
const QS_RK4_EE_BOUND: f64 = 1.2e-4;
const QS_RK4_Q_BOUND: f64 = 6.5e-4;

#[test]
fn quasi_static_rk4_at_a_quarter_millisecond_follows_its_own_reference() {
    let e = shipped("MobileFlex3");
    let steps = 300;
    let mut r = started(e, &[], &[("solver.abs_tol", 1e-13)], true);
    let reference = record_from(e, r.as_mut(), 0, steps);
    let mut u = started(
        e,
        &[("solver.method", 2)],
        &[("solver.fixed_step", 2.5e-4)],
        true,
    );
    let run = record_from(e, u.as_mut(), 0, steps);
    let (ee, q) = deviation(&run, &reference);
    let (drift, drift_ref) = (balance_drift(&run), balance_drift(&reference));
    eprintln!(
        "MobileFlex3 quasi-static, rk4 h = 0.25 ms, {steps} ms: ee {ee:.2e} m, q {q:.2e} rad; \
         energy balance drift {drift:.2e} J (its reference {drift_ref:.2e} J)"
    );
    assert!(
        ee < QS_RK4_EE_BOUND && q < QS_RK4_Q_BOUND,
        "ee {ee:e}, q {q:e}"
    );
}
