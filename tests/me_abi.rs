//! FMI 2.0 Model Exchange through the C ABI of the shipped binary, as an ME importer calls it:
//! the state machine of §3.2.3 as strictly as Co-Simulation's (wrong order, NaN states, wrong
//! array lengths, unknown value references are fmi2Error with a log line and change nothing),
//! FMU states in ME, the ModelStructure's dependencies against the binary's behaviour, and
//! fmi2GetDirectionalDerivative (exact Jacobian columns against central differences of the
//! binary, the declared sparsity, and its abuse).

mod common;

use common::*;
use robofmu::cosim::interface::{Feedthrough, Kind, Slot};
use std::ffi::{c_int, c_void};
use std::sync::atomic::{AtomicUsize, Ordering};

static NEXT_ENV: AtomicUsize = AtomicUsize::new(50_000);

const ME: c_int = 0;
const ROUNDING: f64 = 1e-10;
const NOISE: f64 = 0.2;
const CS: c_int = 1;

#[repr(C)]
#[derive(Debug, Default, Clone, Copy)]
struct EventInfo {
    new_discrete_states_needed: c_int,
    terminate_simulation: c_int,
    nominals_changed: c_int,
    values_changed: c_int,
    next_event_time_defined: c_int,
    next_event_time: f64,
}

type Arr = unsafe extern "C" fn(Component, *mut f64, usize) -> Status;
type Directional = unsafe extern "C" fn(
    Component,
    *const Vr,
    usize,
    *const Vr,
    usize,
    *const f64,
    *mut f64,
) -> Status;
type ArrIn = unsafe extern "C" fn(Component, *const f64, usize) -> Status;

/// One instance of one FMU, ME or CS, with the ME entry points resolved.
struct Me {
    fmi: Fmi,
    m: Model,
    env: usize,
    _cb: Box<Callbacks>,
    c: Component,
    nx: usize,
}

impl Me {
    fn new(id: &str, fmu_type: c_int) -> Me {
        let fmi = Fmi::load();
        let m = Model::get(id);
        let env = NEXT_ENV.fetch_add(1, Ordering::SeqCst);
        let cb = callbacks(env);
        let c = fmi.instantiate(id, fmu_type, &m.guid, None, &cb);
        assert!(!c.is_null(), "{:?}", take_log(env));
        let nx = m.iface.n_states;
        Me {
            fmi,
            m,
            env,
            _cb: cb,
            c,
            nx,
        }
    }

    /// Instantiated for ME, initialised with `params`, in Continuous-Time Mode.
    fn continuous(id: &str, params: &[(&str, f64)]) -> Me {
        let me = Me::new(id, ME);
        assert_eq!(me.fmi.setup(me.c, Some(1e-8), 0.0), OK);
        assert_eq!(me.fmi.enter_init(me.c), OK);
        for (n, v) in params {
            assert_eq!(me.fmi.set_real(me.c, &[me.m.vr(n)], &[*v]), OK, "{n}");
        }
        assert_eq!(me.fmi.exit_init(me.c), OK, "{:?}", me.log());
        let mut info = EventInfo::default();
        assert_eq!(me.new_discrete_states(&mut info), OK);
        assert_eq!(me.call0("fmi2EnterContinuousTimeMode"), OK);
        me
    }

    fn log(&self) -> Vec<LogLine> {
        take_log(self.env)
    }

    /// The last call was refused: a log line with status Error names every word.
    fn expect_error_logged(&self, words: &[&str]) {
        let log = self.log();
        assert!(
            log.iter()
                .any(|l| l.status == ERROR && words.iter().all(|w| l.message.contains(w))),
            "no error line with {words:?} in {log:#?}"
        );
    }

    fn call0(&self, name: &str) -> Status {
        self.fmi.call0(name, self.c)
    }

    fn arr(&self, name: &str, out: &mut [f64], n: usize) -> Status {
        let f = *unsafe { self.fmi.lib.get::<Arr>(name.as_bytes()) }.unwrap();
        assert!(n <= out.len());
        unsafe { f(self.c, out.as_mut_ptr(), n) }
    }

    fn states(&self) -> Vec<f64> {
        let mut x = vec![f64::NAN; self.nx];
        assert_eq!(
            self.arr("fmi2GetContinuousStates", &mut x, self.nx),
            OK,
            "{:?}",
            self.log()
        );
        x
    }

    fn derivatives(&self) -> (Status, Vec<f64>) {
        let mut dx = vec![f64::NAN; self.nx];
        let s = self.arr("fmi2GetDerivatives", &mut dx, self.nx);
        (s, dx)
    }

    fn set_states(&self, x: &[f64], n: usize) -> Status {
        let f = *unsafe { self.fmi.lib.get::<ArrIn>(b"fmi2SetContinuousStates") }.unwrap();
        unsafe { f(self.c, x.as_ptr(), n) }
    }

    fn set_time(&self, t: f64) -> Status {
        let f = *unsafe {
            self.fmi
                .lib
                .get::<unsafe extern "C" fn(Component, f64) -> Status>(b"fmi2SetTime")
        }
        .unwrap();
        unsafe { f(self.c, t) }
    }

    fn new_discrete_states(&self, info: &mut EventInfo) -> Status {
        let f = *unsafe {
            self.fmi
                .lib
                .get::<unsafe extern "C" fn(Component, *mut EventInfo) -> Status>(
                    b"fmi2NewDiscreteStates",
                )
        }
        .unwrap();
        unsafe { f(self.c, info) }
    }

    /// (status, enterEventMode, terminateSimulation)
    fn completed_step(&self) -> (Status, bool, bool) {
        let f = *unsafe {
            self.fmi
                .lib
                .get::<unsafe extern "C" fn(Component, c_int, *mut c_int, *mut c_int) -> Status>(
                    b"fmi2CompletedIntegratorStep",
                )
        }
        .unwrap();
        let (mut ev, mut term) = (-1, -1);
        let s = unsafe { f(self.c, 1, &mut ev, &mut term) };
        (s, ev == 1, term == 1)
    }

    /// fmi2GetDirectionalDerivative on raw pointers (null where the caller asks for it).
    fn directional_raw(
        &self,
        unknown: *const Vr,
        n_unknown: usize,
        known: *const Vr,
        n_known: usize,
        dv: *const f64,
        out: *mut f64,
    ) -> Status {
        let f = *unsafe {
            self.fmi
                .lib
                .get::<Directional>(b"fmi2GetDirectionalDerivative")
        }
        .unwrap();
        unsafe { f(self.c, unknown, n_unknown, known, n_known, dv, out) }
    }

    fn directional(&self, unknown: &[Vr], known: &[Vr], dv: &[f64]) -> (Status, Vec<f64>) {
        assert_eq!(known.len(), dv.len());
        let mut out = vec![f64::NAN; unknown.len()];
        let s = self.directional_raw(
            unknown.as_ptr(),
            unknown.len(),
            known.as_ptr(),
            known.len(),
            dv.as_ptr(),
            out.as_mut_ptr(),
        );
        (s, out)
    }

    fn get(&self, vrs: &[Vr]) -> Vec<f64> {
        let (s, v) = self.fmi.get_real(self.c, vrs);
        assert_eq!(s, OK, "{:?}", self.log());
        v
    }
}

impl Drop for Me {
    fn drop(&mut self) {
        self.fmi.free_instance(self.c);
    }
}

/// Every FMU of the catalog instantiates for ME, and an ME instance reports exactly the
/// states its modelDescription declares; the `der(state.*)` variables read through
/// fmi2GetReal equal fmi2GetDerivatives bit for bit, and the `state.*` variables equal
/// fmi2GetContinuousStates.
#[test]
fn every_fmu_has_model_exchange_with_its_declared_states() {
    for e in robofmu::catalog() {
        let id = e.interface.model_identifier.as_str();
        let me = Me::continuous(id, &[]);
        let (s, dx) = me.derivatives();
        assert_eq!(s, OK, "{id}: {:?}", me.log());
        let x = me.states();
        let state_vrs: Vec<Vr> = (0..me.nx)
            .map(|i| e.interface.state_variable(i).unwrap() as Vr)
            .collect();
        let der_vrs: Vec<Vr> = (0..me.nx)
            .map(|i| e.interface.derivative_variable(i).unwrap() as Vr)
            .collect();
        assert_eq!(me.get(&state_vrs), x, "{id}");
        assert_eq!(me.get(&der_vrs), dx, "{id}");
        // Zero event indicators: ni = 0 is fine, anything else an error.
        let mut z = [0.0; 1];
        assert_eq!(me.arr("fmi2GetEventIndicators", &mut z, 0), OK, "{id}");
        assert_eq!(me.arr("fmi2GetEventIndicators", &mut z, 1), ERROR, "{id}");
        me.expect_error_logged(&["ni = 1", "no event indicators"]);
        let mut nom = vec![0.0; me.nx];
        assert_eq!(
            me.arr("fmi2GetNominalsOfContinuousStates", &mut nom, me.nx),
            OK
        );
        assert!(nom.iter().all(|&v| v == 1.0), "{id}");
    }
}

/// Calls in the wrong state, and functions of the other interface, are refused with a log
/// line naming the call and the states that allow it; the instance goes on unharmed.
#[test]
fn wrong_order_is_an_error_with_a_message() {
    let me = Me::new("RRRArm", ME);
    let mut dx = [0.0; 8];
    assert_eq!(me.arr("fmi2GetDerivatives", &mut dx, 8), ERROR);
    me.expect_error_logged(&["fmi2GetDerivatives", "not allowed in state Instantiated"]);
    assert_eq!(me.call0("fmi2EnterContinuousTimeMode"), ERROR);
    me.expect_error_logged(&["fmi2EnterContinuousTimeMode", "EventMode"]);
    assert_eq!(me.fmi.setup(me.c, None, 0.0), OK);
    assert_eq!(me.fmi.enter_init(me.c), OK);
    assert_eq!(me.set_states(&[0.0; 8], 8), ERROR);
    me.expect_error_logged(&["fmi2SetContinuousStates", "InitializationMode"]);
    assert_eq!(me.fmi.exit_init(me.c), OK);
    // Event Mode after initialisation: no states may be set, no integrator step completed.
    assert_eq!(me.set_states(&[0.0; 8], 8), ERROR);
    me.expect_error_logged(&["fmi2SetContinuousStates", "EventMode"]);
    assert_eq!(me.completed_step().0, ERROR);
    me.expect_error_logged(&["fmi2CompletedIntegratorStep", "EventMode"]);
    // A Co-Simulation function on an ME instance.
    assert_eq!(me.fmi.do_step(me.c, 0.0, 1e-3), ERROR);
    me.expect_error_logged(&[
        "fmi2DoStep",
        "is a Co-Simulation",
        "instantiated for Model Exchange",
    ]);
    assert_eq!(me.call0("fmi2EnterContinuousTimeMode"), OK);
    let mut info = EventInfo::default();
    assert_eq!(me.new_discrete_states(&mut info), ERROR);
    me.expect_error_logged(&["fmi2NewDiscreteStates", "ContinuousTimeMode"]);
    assert_eq!(me.call0("fmi2EnterEventMode"), OK);
    assert_eq!(me.new_discrete_states(&mut info), OK);
    assert_eq!(info.values_changed, 0, "the RRR arm projects nothing");
    assert_eq!(me.call0("fmi2EnterContinuousTimeMode"), OK);
    assert_eq!(me.derivatives().0, OK);
    assert_eq!(me.fmi.terminate(me.c), OK);
    assert_eq!(me.set_time(1.0), ERROR);
    me.expect_error_logged(&["fmi2SetTime", "Terminated"]);
    // fmi2Reset goes back to Instantiated, where ME starts again.
    assert_eq!(me.fmi.reset(me.c), OK);
    assert_eq!(me.fmi.enter_init(me.c), OK);
    assert_eq!(me.fmi.exit_init(me.c), OK);

    // An ME function on a CS instance.
    let cs = Me::new("RRRArm", CS);
    assert_eq!(cs.fmi.enter_init(cs.c), OK);
    assert_eq!(cs.fmi.exit_init(cs.c), OK);
    let mut x = [0.0; 8];
    assert_eq!(cs.arr("fmi2GetContinuousStates", &mut x, 8), ERROR);
    cs.expect_error_logged(&[
        "fmi2GetContinuousStates",
        "is a Model Exchange",
        "instantiated for Co-Simulation",
    ]);
    assert_eq!(cs.set_time(0.5), ERROR);
    cs.expect_error_logged(&["fmi2SetTime", "is a Model Exchange"]);
    assert_eq!(cs.fmi.do_step(cs.c, 0.0, 1e-3), OK);
}

/// NaN/Inf states, wrong nx and null pointers are errors that change nothing; NaN time too.
#[test]
fn bad_states_wrong_lengths_and_null_pointers_are_refused() {
    let me = Me::continuous("Zoro1", &[("q0[2]", 0.4)]);
    assert_eq!(me.nx, 14);
    let x0 = me.states();
    let (_, dx0) = me.derivatives();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut x = x0.clone();
        x[3] = bad;
        assert_eq!(me.set_states(&x, 14), ERROR);
        me.expect_error_logged(&["x[3]", "must be finite", "unchanged"]);
        assert_eq!(me.states(), x0);
    }
    assert_eq!(me.set_states(&x0, 13), ERROR);
    me.expect_error_logged(&["nx = 13", "14 continuous states"]);
    let mut big = vec![0.0; 15];
    assert_eq!(me.arr("fmi2GetDerivatives", &mut big, 15), ERROR);
    me.expect_error_logged(&["fmi2GetDerivatives", "nx = 15"]);
    assert_eq!(me.arr("fmi2GetContinuousStates", &mut big, 0), ERROR);
    me.expect_error_logged(&["nx = 0"]);
    assert_eq!(
        me.arr("fmi2GetNominalsOfContinuousStates", &mut big, 3),
        ERROR
    );
    me.expect_error_logged(&["nx = 3"]);
    let f = *unsafe { me.fmi.lib.get::<Arr>(b"fmi2GetDerivatives") }.unwrap();
    assert_eq!(unsafe { f(me.c, std::ptr::null_mut(), 14) }, ERROR);
    me.expect_error_logged(&["derivatives is a null pointer"]);
    let f = *unsafe { me.fmi.lib.get::<ArrIn>(b"fmi2SetContinuousStates") }.unwrap();
    assert_eq!(unsafe { f(me.c, std::ptr::null(), 14) }, ERROR);
    me.expect_error_logged(&["x is a null pointer"]);
    assert_eq!(me.set_time(f64::NAN), ERROR);
    me.expect_error_logged(&["time = NaN must be finite"]);
    let (_, dx) = me.derivatives();
    assert_eq!(dx, dx0, "nothing changed");
    assert_eq!(me.states(), x0);
    // Unknown value references, and a state variable, which only fmi2SetContinuousStates sets.
    let n = me.m.iface.variables.len() as Vr;
    let (s, _) = me.fmi.get_real(me.c, &[n]);
    assert_eq!(s, ERROR);
    me.expect_error_logged(&["unknown value reference"]);
    assert_eq!(me.fmi.set_real(me.c, &[n + 7], &[1.0]), ERROR);
    me.expect_error_logged(&["unknown value reference"]);
    assert_eq!(
        me.fmi.set_real(me.c, &[me.m.vr("state.q[1]")], &[1.0]),
        ERROR
    );
    me.expect_error_logged(&["state.q[1]", "cannot be set"]);
    // A fixed parameter after initialisation, a tunable one only in Event Mode.
    assert_eq!(me.fmi.set_real(me.c, &[me.m.vr("q0[1]")], &[1.0]), ERROR);
    me.expect_error_logged(&["q0[1] is a fixed parameter"]);
    let mut null_info: *mut EventInfo = std::ptr::null_mut();
    assert_eq!(me.call0("fmi2EnterEventMode"), OK);
    let f = *unsafe {
        me.fmi
            .lib
            .get::<unsafe extern "C" fn(Component, *mut EventInfo) -> Status>(
                b"fmi2NewDiscreteStates",
            )
    }
    .unwrap();
    assert_eq!(unsafe { f(me.c, null_info) }, ERROR);
    me.expect_error_logged(&["fmi2EventInfo* is a null pointer"]);
    null_info = &mut EventInfo::default();
    assert_eq!(unsafe { f(me.c, null_info) }, OK);
}

/// ME importers integrate through fmi2SetTime/fmi2SetContinuousStates; the derivatives then
/// follow the new point, and an FMU state taken in Continuous-Time Mode restores the time,
/// the states and the machine state, also after serialisation. A CS state is refused.
#[test]
fn fmu_state_in_model_exchange_round_trips() {
    let me = Me::continuous("Zoro1", &[("q0[2]", 0.4), ("qd0[3]", 1.0)]);
    let x0 = me.states();
    let (_, dx0) = me.derivatives();
    let mut saved: *mut c_void = std::ptr::null_mut();
    assert_eq!(me.fmi.get_state(me.c, &mut saved), OK);
    let (st, bytes) = me.fmi.serialize(me.c, saved);
    assert_eq!(st, OK);
    // Move: explicit Euler by 1 ms.
    let x1: Vec<f64> = x0.iter().zip(&dx0).map(|(x, d)| x + 1e-3 * d).collect();
    assert_eq!(me.set_time(1e-3), OK);
    assert_eq!(me.set_states(&x1, me.nx), OK);
    assert_eq!(me.states(), x1);
    let (_, dx1) = me.derivatives();
    assert_ne!(dx1, dx0);
    // der(q) = qd exactly.
    assert_eq!(&dx1[..6], &x1[6..12]);
    let (s, ev, term) = me.completed_step();
    assert_eq!((s, ev, term), (OK, false, false));
    assert_eq!(me.fmi.set_state(me.c, saved), OK);
    assert_eq!(me.states(), x0);
    assert_eq!(me.derivatives().1, dx0);
    assert_eq!(me.get(&[me.m.vr("time")]), vec![0.0]);
    // Still in Continuous-Time Mode: states can be set.
    assert_eq!(me.set_states(&x1, me.nx), OK);
    let mut restored: *mut c_void = std::ptr::null_mut();
    assert_eq!(me.fmi.deserialize(me.c, &bytes, &mut restored), OK);
    assert_eq!(me.fmi.set_state(me.c, restored), OK);
    assert_eq!(me.states(), x0);
    // A state of a CS instance of the same FMU (machine state StepComplete).
    let cs = Me::new("Zoro1", CS);
    assert_eq!(cs.fmi.enter_init(cs.c), OK);
    assert_eq!(cs.fmi.exit_init(cs.c), OK);
    let mut cs_state: *mut c_void = std::ptr::null_mut();
    assert_eq!(cs.fmi.get_state(cs.c, &mut cs_state), OK);
    let (_, cs_bytes) = cs.fmi.serialize(cs.c, cs_state);
    let mut foreign: *mut c_void = std::ptr::null_mut();
    assert_eq!(me.fmi.deserialize(me.c, &cs_bytes, &mut foreign), OK);
    assert_eq!(me.fmi.set_state(me.c, foreign), ERROR);
    me.expect_error_logged(&["StepComplete", "ModelExchange"]);
    assert_eq!(me.states(), x0);
    for mut s in [saved, restored, foreign] {
        assert_eq!(me.fmi.free_state(me.c, &mut s), OK);
    }
    assert_eq!(cs.fmi.free_state(cs.c, &mut cs_state), OK);
}

/// The Gough–Stewart platform's quaternion is a non-minimal state: an ME importer integrates
/// it freely, fmi2CompletedIntegratorStep asks for an event once the projection onto the unit
/// sphere would move it by more than PROJECTION_EVENT_TOLERANCE, and fmi2NewDiscreteStates
/// then applies it (valuesOfContinuousStatesChanged). A state outside the workspace asks
/// the importer to terminate, with a warning (leg strokes without their stops, whose
/// `stop.stiffness = 0` makes the stroke the workspace's edge again).
#[test]
fn quaternion_drift_triggers_a_projection_event_and_leaving_the_workspace_terminates() {
    let me = Me::continuous("GoughStewart", &[("stop.stiffness", 0.0)]);
    let x0 = me.states();
    let q = 3..7;
    let norm = |x: &[f64]| x[q.clone()].iter().map(|v| v * v).sum::<f64>().sqrt();
    assert!((norm(&x0) - 1.0).abs() < 1e-15);
    let tol = robofmu::cosim::PROJECTION_EVENT_TOLERANCE;
    // Drift below the bound: no event.
    let mut x = x0.clone();
    x[3] *= 1.0 + 0.5 * tol;
    assert_eq!(me.set_states(&x, me.nx), OK);
    assert_eq!(me.completed_step(), (OK, false, false));
    // Above it: an event, which projects.
    x[3] = x0[3] * (1.0 + 1e-6);
    assert_eq!(me.set_states(&x, me.nx), OK);
    assert_eq!(me.completed_step(), (OK, true, false));
    assert_eq!(me.call0("fmi2EnterEventMode"), OK);
    let mut info = EventInfo::default();
    assert_eq!(me.new_discrete_states(&mut info), OK);
    assert_eq!(info.values_changed, 1);
    assert_eq!(info.terminate_simulation, 0);
    let projected = me.states();
    assert!((norm(&projected) - 1.0).abs() < 1e-15);
    assert_eq!(me.call0("fmi2EnterContinuousTimeMode"), OK);
    // Far outside the leg stroke: terminateSimulation with a warning that says why.
    let mut far = projected.clone();
    far[2] += 5.0;
    assert_eq!(me.set_states(&far, me.nx), OK);
    assert_eq!(me.completed_step(), (WARNING, false, true));
    let log = me.log();
    assert!(
        log.iter().any(|l| l.status == WARNING
            && l.message.contains("terminateSimulation")
            && l.message.contains("workspace")),
        "{log:#?}"
    );
}

/// The ModelStructure is the true sparsity of f and g: for every FMU with states, at random
/// states and inputs around its initial point, perturbing a state or input (by 1e-3 resp.
/// 1e-2, relative) that an output or derivative does not list leaves it unchanged to
/// rounding (ROUNDING, relative: the determinant behind `manipulability` moves by 1e-13
/// under a change it does not depend on), and each derivative's listed dependencies are all
/// seen to act at some probe (the lists are not "everything"), and so are each output's,
/// but for the supersets named below. A dependency so weak that a
/// 1e-3 change moves its unknown by less than ROUNDING would go unseen. One declared superset
/// is exempt from the second check: the flexible manipulators' quasi-accelerations list every
/// quasi-velocity and input (some modes of MobileFlex3 decouple from the wheel torques and
/// some velocity products vanish, which the declaration does not work out); their
/// dependence on Θ is checked.
#[test]
fn model_structure_dependencies_match_the_binary() {
    for e in robofmu::catalog() {
        let iface = e.interface;
        if iface.n_states == 0 {
            continue;
        }
        let id = iface.model_identifier.as_str();
        // Generic parameters, so that every term the structure declares is active: friction
        // on, no centre of mass on a joint axis by symmetry (the defaults put ZORO-1's last
        // one on the axis of joint 6, where q6 then moves no acceleration), and a PID that
        // starts saturated (only then does its anti-windup make dI/dt depend on I, the rates
        // and the feed-forward; unsaturated, dI/dt = ki e) with a tracking time other than
        // kp/ki (with which the error's two terms in dI/dt cancel when saturated); stops on.
        let generic: Vec<(&str, f64)> = iface
            .variables
            .iter()
            .filter_map(|v| {
                let n = v.name.as_str();
                let zero = matches!(v.kind, Kind::Real { start: Some(s), .. } if s == 0.0);
                let friction = n.ends_with(".viscous") || n.ends_with(".coulomb");
                let com = n.starts_with("link[") && n.ends_with(".com[1]") && zero;
                // The serial arms' joint-range stops on, every joint beyond its upper end at
                // every probe (q within 0.1 rad of 0), so that the dependences through the
                // stops (the accelerations on q1, the dampers' losses on q) act.
                let range_end = n.starts_with("joint[") && n.ends_with(".q_max");
                match (friction, com, n.split('[').next()) {
                    _ if range_end => Some((n, -0.2)),
                    _ if n == "stop.stiffness" => Some((n, 100.0)),
                    _ if n == "stop.damping" => Some((n, 10.0)),
                    (true, _, _) => Some((n, 0.5)),
                    (_, true, _) => Some((n, 0.01)),
                    (_, _, Some("tau0")) => Some((n, 1e4)),
                    (_, _, Some("tracking_time")) => Some((n, 0.0123)),
                    _ => None,
                }
            })
            .collect();
        let me = Me::continuous(id, &generic);
        let x0 = me.states();
        let (unknowns, _, inputs) = jacobian_layout(iface);
        let u0 = me.get(&inputs);
        let vrs: Vec<Vr> = unknowns.iter().map(|u| u.0).collect();
        let mut seen = vec![(vec![false; iface.n_states], vec![false; inputs.len()]); vrs.len()];
        let mut rng = Rng(0x5eed ^ vrs.len() as u64);
        let probes = 3;
        for _ in 0..probes {
            // A random point near the initial one (small, to stay in every workspace).
            let x: Vec<f64> = x0.iter().map(|v| v + NOISE * (rng.unit() - 0.5)).collect();
            let u: Vec<f64> = u0.iter().map(|v| v + 1e-2 * (rng.unit() - 0.5)).collect();
            assert_eq!(me.set_states(&x, me.nx), OK, "{id}");
            assert_eq!(me.fmi.set_real(me.c, &inputs, &u), OK, "{id}");
            let y0 = me.get(&vrs);
            let scale: Vec<f64> = y0.iter().map(|v| v.abs().max(1.0)).collect();
            let mut check = |which: usize, is_state: bool, y: &[f64]| {
                for (k, (&a, &b)) in y.iter().zip(&y0).enumerate() {
                    let moved = (a - b).abs() > ROUNDING * scale[k];
                    let (states, ins) = (&unknowns[k].1, &unknowns[k].2);
                    let declared = if is_state {
                        states.contains(&which)
                    } else {
                        ins.contains(&which)
                    };
                    let name = &iface.variables[unknowns[k].0 as usize].name;
                    assert!(
                        declared || !moved,
                        "{id}: {name} moved by {} when {} {which} changed, but does not list it",
                        a - b,
                        if is_state { "state" } else { "input" }
                    );
                    if moved {
                        if is_state {
                            seen[k].0[which] = true;
                        } else {
                            seen[k].1[which] = true;
                        }
                    }
                }
            };
            for j in 0..me.nx {
                let mut xp = x.clone();
                xp[j] += 1e-3 * x[j].abs().max(1.0);
                assert_eq!(me.set_states(&xp, me.nx), OK);
                check(j, true, &me.get(&vrs));
            }
            assert_eq!(me.set_states(&x, me.nx), OK);
            for j in 0..inputs.len() {
                let mut up = u.clone();
                up[j] += 1e-2 * u[j].abs().max(1.0);
                assert_eq!(me.fmi.set_real(me.c, &inputs, &up), OK);
                check(j, false, &me.get(&vrs));
            }
            assert_eq!(me.fmi.set_real(me.c, &inputs, &u), OK);
        }
        for (k, (vr, states, ins)) in unknowns.iter().enumerate() {
            let v = &iface.variables[*vr as usize];
            // Outputs whose listed dependencies are a superset by construction: a serial
            // arm's end-effector pose and twist list every joint before it (the zeros of a
            // particular geometry, e.g. the height under a vertical first joint, are not
            // worked out), and the PID torque is constant at its saturation, where every
            // probe here holds it (its unsaturated branch is checked by
            // directional_derivatives_equal_central_differences_of_the_binary).
            let geometric = iface.value_reference("manipulability").is_some()
                && (v.name.starts_with("ee.") || v.name == "manipulability");
            let saturated = id.starts_with("PID") && v.name.starts_with("tau[");
            // With quasi-static modes an output lists their load too, which acts only when
            // model.quasi_static_axial_torsion is on (tests/flex_jacobian.rs probes both).
            let quasi_static = iface.value_reference("link[1].axial.delta[1]").is_some()
                || iface.value_reference("link[1].torsion.delta[1]").is_some();
            if matches!(v.slot, Slot::Output(_)) && (geometric || saturated || quasi_static) {
                continue;
            }
            let flex_row = id.starts_with("MobileFlex") && v.name.starts_with("der(state.u[");
            let superset = |s: usize| {
                let state = &iface.variables[iface.state_variable(s).unwrap()].name;
                flex_row && state.starts_with("state.u[")
            };
            let unseen: Vec<String> = states
                .iter()
                .filter(|&&s| !seen[k].0[s] && !superset(s))
                .map(|&s| {
                    iface.variables[iface.state_variable(s).unwrap()]
                        .name
                        .clone()
                })
                .chain(
                    ins.iter()
                        .filter(|&&i| !seen[k].1[i] && !flex_row)
                        .map(|&i| {
                            iface.variables[iface.input_variable(i).unwrap()]
                                .name
                                .clone()
                        }),
                )
                .collect();
            assert!(
                unseen.is_empty(),
                "{id}: {} lists {unseen:?} but never moved with them",
                v.name
            );
        }
    }
}

/// The unknowns of fmi2GetDirectionalDerivative (state derivatives, outputs) with their
/// declared dependencies (states, inputs), and the knowns (states, inputs), as value references.
type JacobianLayout = (Vec<(Vr, Vec<usize>, Vec<usize>)>, Vec<Vr>, Vec<Vr>);

fn jacobian_layout(iface: &robofmu::cosim::Interface) -> JacobianLayout {
    let unknowns = iface
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| matches!(v.slot, Slot::Derivative(_) | Slot::Output(_)))
        .map(|(vr, v)| {
            let states = v
                .state_deps
                .clone()
                .unwrap_or((0..iface.n_states).collect());
            let ins = match &v.feedthrough {
                Feedthrough::None => vec![],
                Feedthrough::Inputs(l) => l.clone(),
            };
            (vr as Vr, states, ins)
        })
        .collect();
    let states = (0..iface.n_states)
        .map(|s| iface.state_variable(s).unwrap() as Vr)
        .collect();
    let inputs = iface.inputs().map(|(i, _)| i as Vr).collect();
    (unknowns, states, inputs)
}

/// Every FMU of the catalog that declares providesDirectionalDerivative: each Jacobian
/// column (one state or input seeded) equals the central difference of the binary's own
/// fmi2GetReal, step h = 1e-6 of the known's size (at least 1e-6), to 1e-7 of the
/// column's scale plus the difference's rounding 4ε|y|/h (the PID laws are piecewise
/// linear, so away from a saturation kink there is no truncation error), in ME and in CS
/// alike (bit for bit); every entry ModelStructure declares independent is exactly 0. An FMU that does not declare it refuses the call with a message.
/// (The generated robots are checked against Pinocchio in tests/python/test_linearization.py.)
#[test]
fn directional_derivatives_equal_central_differences_of_the_binary() {
    const H: f64 = 1e-6;
    const TOL: f64 = 1e-7;
    // PID: joint 1 starts saturated (tau0 beyond its limit), the others not, so that both
    // branches of the saturation are differentiated. Serial arms: viscous friction on and
    // the joint-range stops on with every joint beyond its upper end (q_max = -0.2 below the
    // initial q >= 0.3), so that the stops' spring and damper are differentiated too. Coulomb
    // friction stays off here: at qd = 0 the third derivative of tanh(qd / 1e-3) puts the
    // central difference's truncation (h^2 f'''/6) far above TOL; its slope is checked in
    // serial_chain's unit tests and tests/python/test_linearization.py.
    // ZORO-1's link 6 off its axis: at the defaults it is symmetric about it, and no torque
    // of its inverse dynamics depends on q[6] (which the declaration allows).
    let candidates = [
        ("link[6].com[1]", 0.02),
        ("tau0[1]", 1e4),
        ("tracking_time[1]", 0.0123),
        ("stop.stiffness", 100.0),
        ("stop.damping", 10.0),
    ];
    let mut providing = 0;
    let mut arms = 0;
    let mut flexible = 0;
    for e in robofmu::catalog() {
        let iface = e.interface;
        let id = iface.model_identifier.as_str();
        let has = |n: &str| iface.value_reference(n).is_some();
        // A joint-driven arm (the parallel robots' stops keep their own parameters).
        let arm = has("stop.stiffness") && has("q0[1]");
        let mut params: Vec<(&str, f64)> = candidates
            .iter()
            .copied()
            .filter(|(n, _)| has(n) && (arm || !n.starts_with("stop.")))
            .collect();
        for (k, v) in iface.variables.iter().enumerate() {
            let n = v.name.as_str();
            if n.starts_with("joint[") && n.ends_with(".q_max") {
                params.push((n, -0.2));
            }
            // A generic pose: at q = 0 RRRArm's tool quaternion has w = 0, where the
            // convention w >= 0 makes it |w|, not differentiable.
            if arm && n.starts_with("q0[") {
                params.push((n, 0.3 + 0.05 * (k % 7) as f64));
            }
            if n.starts_with("joint[") && n.ends_with(".viscous") {
                params.push((n, 0.5));
            }
        }
        if !iface.provides_directional_derivative {
            let me = Me::new(id, ME);
            assert_eq!(me.fmi.setup(me.c, None, 0.0), OK);
            assert_eq!(me.fmi.enter_init(me.c), OK);
            let (s, _) = me.directional(&[], &[], &[]);
            assert_eq!(s, ERROR, "{id}");
            me.expect_error_logged(&["providesDirectionalDerivative = false"]);
            continue;
        }
        providing += 1;
        arms += arm as usize;
        // The flexible manipulators' equations solve with an inertia matrix whose stiff
        // modes amplify their rounding by κ ≈ 1e4 (tests/flex_jacobian.rs), so the
        // difference's rounding is κε/h ≈ 2e-7 of the column's scale at h = 1e-5; the step
        // on a modal amplitude (natural size 1e-4 m) is large, and its truncation h²|f'''|/6
        // (measured: it grows as h², 1.4e-6 at h = 1e-4) 1.4e-8 there: 1e-6 of the column's
        // scale holds both.
        let flex = id.starts_with("MobileFlex");
        flexible += flex as usize;
        let (step, tol) = if flex { (1e-5, 1e-6) } else { (H, TOL) };
        let me = Me::continuous(id, &params);
        let (unknowns, states, inputs) = jacobian_layout(iface);
        let vrs: Vec<Vr> = unknowns.iter().map(|u| u.0).collect();
        let x = me.states();
        let mut rng = Rng(7);
        // About the inputs' start values: a controller of a parallel robot starts at home (a
        // unit quaternion, legs in their stroke), the others at 0.
        let u: Vec<f64> = inputs
            .iter()
            .map(|&vr| {
                let start = match iface.variables[vr as usize].kind {
                    Kind::Real { start, .. } => start.unwrap_or(0.0),
                    _ => 0.0,
                };
                start + 0.1 * (rng.unit() - 0.5)
            })
            .collect();
        assert_eq!(me.fmi.set_real(me.c, &inputs, &u), OK);
        let cs = Me::new(id, CS);
        assert_eq!(cs.fmi.setup(cs.c, None, 0.0), OK);
        assert_eq!(cs.fmi.enter_init(cs.c), OK);
        for &(n, v) in &params {
            assert_eq!(cs.fmi.set_real(cs.c, &[cs.m.vr(n)], &[v]), OK);
        }
        assert_eq!(cs.fmi.exit_init(cs.c), OK, "{:?}", cs.log());
        assert_eq!(cs.fmi.set_real(cs.c, &inputs, &u), OK);
        let knowns = states
            .iter()
            .map(|&v| (v, true))
            .chain(inputs.iter().map(|&v| (v, false)));
        for (j, (known, is_state)) in knowns.enumerate() {
            let (s, col) = me.directional(&vrs, &[known], &[1.0]);
            assert_eq!(s, OK, "{id}: {:?}", me.log());
            let (s, col_cs) = cs.directional(&vrs, &[known], &[1.0]);
            assert_eq!(s, OK, "{id} CS: {:?}", cs.log());
            assert_eq!(col, col_cs, "{id}: ME and CS differ");
            // The step, relative to the known's size; `at` returns the step actually taken.
            let h = step
                * if is_state { x[j] } else { u[j - states.len()] }
                    .abs()
                    .max(1.0);
            let at = |d: f64| {
                if is_state {
                    let mut xp = x.clone();
                    xp[j] += d;
                    assert_eq!(me.set_states(&xp, me.nx), OK);
                } else {
                    let mut up = u.clone();
                    up[j - states.len()] += d;
                    assert_eq!(me.fmi.set_real(me.c, &inputs, &up), OK);
                }
                me.get(&vrs)
            };
            let (plus, minus) = (at(h), at(-h));
            assert_eq!(me.set_states(&x, me.nx), OK);
            assert_eq!(me.fmi.set_real(me.c, &inputs, &u), OK);
            let scale = col.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
            let mut nonzero = 0;
            let mut declared_by_any = false;
            for (k, (vr, sdeps, ideps)) in unknowns.iter().enumerate() {
                let name = &iface.variables[*vr as usize].name;
                let fd = (plus[k] - minus[k]) / (2.0 * h);
                // Truncation (none: piecewise linear) and the difference's rounding, ε|y|/h.
                let rounding = 4.0 * f64::EPSILON * plus[k].abs().max(minus[k].abs()) / h;
                assert!(
                    (col[k] - fd).abs() <= tol * scale + rounding,
                    "{id}: d {name} / d vr {known} = {} but central difference {fd}",
                    col[k]
                );
                let declared = if is_state {
                    sdeps.contains(&j)
                } else {
                    ideps.contains(&(j - states.len()))
                };
                // 0, or rounding: the flexible arm's joint 1 is vertical through Rx(-pi/2),
                // whose cos(-pi/2) is 6e-17 in f64, so a height moves with q1 by 1e-17.
                assert!(
                    declared || col[k].abs() <= 4.0 * f64::EPSILON * scale,
                    "{id}: {name} is declared independent of vr {known}, derivative {}",
                    col[k]
                );
                nonzero += (col[k] != 0.0) as usize;
                declared_by_any |= declared;
            }
            // An input no unknown is declared to depend on (q[1] of the inverse dynamics:
            // joint 1 turns about the axis of gravity) must move nothing, any other something.
            assert!(
                nonzero > 0 || !declared_by_any,
                "{id}: vr {known} moves nothing"
            );
        }
    }
    assert!(
        providing >= 18 && arms >= 2 && flexible >= 2,
        "PID3, PID6, RRRArm, Zoro1, GoughStewart, Quattro, MobileFlex2, MobileFlex3, the inverse dynamics and computed torque of the four robots and the sensor-based computed torque of the parallel ones provide directional derivatives ({providing}, {arms} arms, {flexible} flexible)"
    );
}

/// Abuse of fmi2GetDirectionalDerivative: the wrong state, unknown value references, a
/// parameter or an input as the wrong kind of variable, NaN seeds, a known listed twice, null
/// arrays with n > 0: fmi2Error with a message naming the argument, and the instance goes on.
/// A direction with several knowns is the sum of their columns (linearity).
#[test]
fn directional_derivative_abuse_is_an_error_with_a_message() {
    let id = "PID3";
    let m = Model::get(id);
    let fresh = Me::new(id, ME);
    let (s, _) = fresh.directional(&[m.vr("tau[1]")], &[m.vr("q[1]")], &[1.0]);
    assert_eq!(s, ERROR);
    fresh.expect_error_logged(&[
        "fmi2GetDirectionalDerivative",
        "not allowed in state Instantiated",
    ]);
    let me = Me::continuous(id, &[]);
    let n = m.iface.variables.len() as Vr;
    let (tau1, q1, state1) = (m.vr("tau[1]"), m.vr("q[1]"), m.vr("state.integral[1]"));
    let neither_known = "neither a continuous state nor an input";
    let neither_unknown = "neither a state derivative nor an output";
    type Case<'a> = (&'a [Vr], &'a [Vr], &'a [f64], &'a [&'a str]);
    let cases: [Case; 7] = [
        (&[tau1], &[n], &[1.0], &["unknown value reference"]),
        (&[n + 3], &[q1], &[1.0], &["unknown value reference"]),
        (
            &[tau1],
            &[m.vr("kp[1]")],
            &[1.0],
            &["vKnown_ref[0]", "kp[1]", neither_known],
        ),
        (&[tau1], &[tau1], &[1.0], &["tau[1]", neither_known]),
        (
            &[q1],
            &[q1],
            &[1.0],
            &["vUnknown_ref[0]", "q[1]", neither_unknown],
        ),
        (
            &[state1],
            &[q1],
            &[1.0],
            &["state.integral[1]", neither_unknown],
        ),
        (
            &[tau1],
            &[q1, q1],
            &[1.0, 2.0],
            &["vKnown_ref[1]", "listed twice"],
        ),
    ];
    for (unknown, known, dv, words) in cases {
        let (s, _) = me.directional(unknown, known, dv);
        assert_eq!(s, ERROR, "{words:?}");
        me.expect_error_logged(words);
    }
    for bad in [f64::NAN, f64::INFINITY] {
        let (s, _) = me.directional(&[tau1], &[q1], &[bad]);
        assert_eq!(s, ERROR);
        me.expect_error_logged(&["dvKnown[0]", "must be finite"]);
    }
    let (vr, mut out, dv) = ([tau1], [0.0], [1.0]);
    let (v, d, o) = (vr.as_ptr(), dv.as_ptr(), out.as_mut_ptr());
    let (nv, nd, no) = (std::ptr::null(), std::ptr::null(), std::ptr::null_mut());
    let null_cases = [
        (nv, v, d, o, "vUnknown_ref is a null pointer"),
        (v, nv, d, o, "vKnown_ref is a null pointer"),
        (v, v, nd, o, "dvKnown is a null pointer"),
        (v, v, d, no, "dvUnknown is a null pointer"),
    ];
    for (u, k, d, o, words) in null_cases {
        assert_eq!(me.directional_raw(u, 1, k, 1, d, o), ERROR);
        me.expect_error_logged(&[words]);
    }
    // Zero-length arrays may be null; the instance still works and is linear in the seed.
    assert_eq!(me.directional_raw(nv, 0, nv, 0, nd, no), OK);
    let (qd1, e1) = (m.vr("qd[1]"), m.vr("e[1]"));
    let (_, a) = me.directional(&[tau1, e1], &[q1], &[1.0]);
    let (_, b) = me.directional(&[tau1, e1], &[qd1], &[1.0]);
    let (s, ab) = me.directional(&[tau1, e1], &[q1, qd1], &[2.0, -3.0]);
    assert_eq!(s, OK);
    for k in 0..2 {
        assert!((ab[k] - (2.0 * a[k] - 3.0 * b[k])).abs() <= 1e-12 * a[k].abs().max(1.0));
    }
    // The PID law at rest (unsaturated): tau = kp e + kd ė + I, e = q_ref - q.
    let kp = me.get(&[m.vr("kp[1]")])[0];
    assert_eq!(a, vec![-kp, -1.0]);
}

/// One Jacobian check at the instance's current state `x` and inputs `u` (both already set):
/// every column (one state or input seeded) against the central difference of the binary's
/// own fmi2GetReal with step h = 1e-6 of the known's size (at least 1e-6), and every entry the
/// ModelStructure declares independent exactly 0. Returns the largest disagreement relative
/// to the column's scale, after the difference's rounding 4ε|y|/h is taken off.
fn jacobian_disagreement(me: &Me, iface: &robofmu::cosim::Interface, x: &[f64], u: &[f64]) -> f64 {
    const H: f64 = 1e-6;
    let id = iface.model_identifier.as_str();
    let (unknowns, states, inputs) = jacobian_layout(iface);
    let vrs: Vec<Vr> = unknowns.iter().map(|u| u.0).collect();
    assert_eq!(me.set_states(x, me.nx), OK);
    assert_eq!(me.fmi.set_real(me.c, &inputs, u), OK);
    let mut worst = 0.0_f64;
    let knowns = states
        .iter()
        .map(|&v| (v, true))
        .chain(inputs.iter().map(|&v| (v, false)));
    for (j, (known, is_state)) in knowns.enumerate() {
        let (s, col) = me.directional(&vrs, &[known], &[1.0]);
        assert_eq!(s, OK, "{id}: {:?}", me.log());
        let h = H * if is_state { x[j] } else { u[j - states.len()] }
            .abs()
            .max(1.0);
        let at = |d: f64| {
            if is_state {
                let mut xp = x.to_vec();
                xp[j] += d;
                assert_eq!(me.set_states(&xp, me.nx), OK);
            } else {
                let mut up = u.to_vec();
                up[j - states.len()] += d;
                assert_eq!(me.fmi.set_real(me.c, &inputs, &up), OK);
            }
            me.get(&vrs)
        };
        let (plus, minus) = (at(h), at(-h));
        assert_eq!(me.set_states(x, me.nx), OK);
        assert_eq!(me.fmi.set_real(me.c, &inputs, u), OK);
        let scale = col.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
        for (k, (vr, sdeps, ideps)) in unknowns.iter().enumerate() {
            let name = &iface.variables[*vr as usize].name;
            let fd = (plus[k] - minus[k]) / (2.0 * h);
            let rounding = 4.0 * f64::EPSILON * plus[k].abs().max(minus[k].abs()) / h;
            let err = ((col[k] - fd).abs() - rounding).max(0.0) / scale;
            assert!(
                col[k].is_finite() && err <= 1e-7,
                "{id}: d {name} / d vr {known} = {} but central difference {fd} (x = {x:?})",
                col[k]
            );
            worst = worst.max(err);
            let declared = if is_state {
                sdeps.contains(&j)
            } else {
                ideps.contains(&(j - states.len()))
            };
            assert!(
                declared || col[k] == 0.0,
                "{id}: {name} is declared independent of vr {known}, derivative {}",
                col[k]
            );
        }
    }
    worst
}

/// The parallel robots' exact Jacobians (forward mode through their dynamics) against central
/// differences of the binary (see [`jacobian_disagreement`]; tolerance 1e-7 of the column's
/// scale, the step h = 1e-6 leaving a truncation error ~h² and a rounding ε/h ≈ 2e-10) at
/// four states each: home at rest, two moving states off home (Gough–Stewart: turned, with
/// a quaternion 1e-3 off unit norm, so the normalisation inside the dynamics is
/// differentiated), and one pressed into the mechanical stops (asserted from the outputs:
/// every leg or arm beyond its range end, and the Gough–Stewart legs' passive joints beyond
/// theirs), so that the stops' active branch is differentiated.
#[test]
fn directional_derivatives_of_the_parallel_robots_at_several_states() {
    let mut rng = Rng(11);
    for (id, leg_q, q_max) in [
        ("GoughStewart", "leg[{}].q", "leg.q_max"),
        ("Quattro", "q[{}]", "stop.q_max"),
    ] {
        let legs = if id == "Quattro" { 4 } else { 6 };
        let iface = robofmu::catalog()
            .iter()
            .find(|e| e.interface.model_identifier == id)
            .unwrap()
            .interface;
        assert!(iface.provides_directional_derivative, "{id}");
        let (_, _, inputs) = jacobian_layout(iface);
        let leg_vrs = |me: &Me| -> Vec<Vr> {
            (1..=legs)
                .map(|i| me.m.vr(&leg_q.replace("{}", &i.to_string())))
                .collect()
        };
        // The inputs' start values hold the robot at home; add a little of every input.
        let probe = Me::continuous(id, &[]);
        let x0 = probe.states();
        let hold = probe.get(&inputs);
        let home_q = probe.get(&leg_vrs(&probe));
        let q_home_max = home_q.iter().cloned().fold(f64::MIN, f64::max);
        let mut worst = 0.0_f64;
        let noisy = |rng: &mut Rng, a: f64| -> Vec<f64> {
            hold.iter().map(|h| h + a * (rng.unit() - 0.5)).collect()
        };
        let moving = |rng: &mut Rng, x: &mut [f64]| {
            for c in &mut x[..3] {
                *c += 0.02 * (rng.unit() - 0.5);
            }
            if id == "GoughStewart" {
                // Turn by up to 0.09 rad about a random axis, then 1e-3 off unit norm.
                let a: Vec<f64> = (0..3).map(|_| 0.1 * (rng.unit() - 0.5)).collect();
                let q = [1.0, 0.5 * a[0], 0.5 * a[1], 0.5 * a[2]];
                let n = q.iter().map(|c| c * c).sum::<f64>().sqrt() / 1.001;
                for (c, qk) in x[3..7].iter_mut().zip(q) {
                    *c = qk / n;
                }
                for c in &mut x[7..13] {
                    *c = 0.2 * (rng.unit() - 0.5);
                }
            } else {
                x[3] += 0.2 * (rng.unit() - 0.5);
                for c in &mut x[4..8] {
                    *c = 0.2 * (rng.unit() - 0.5);
                }
            }
            // The energy integrals are states too.
            let n = x.len();
            x[n - 2] = 0.3;
            x[n - 1] = -0.7;
        };
        let mut x1 = x0.clone();
        moving(&mut rng, &mut x1);
        let mut x2 = x0.clone();
        moving(&mut rng, &mut x2);
        for (x, what) in [(&x0, "home"), (&x1, "moving 1"), (&x2, "moving 2")] {
            let u = noisy(&mut rng, 2.0);
            let e = jacobian_disagreement(&probe, iface, x, &u);
            eprintln!("{id}, {what}: worst disagreement {e:.1e} of the column scale");
            worst = worst.max(e);
        }
        drop(probe);
        // Pressed into a stop: the range ends 1 mm (1 mrad) beyond the longest leg (largest
        // arm angle) at home, and the robot moves 3 mm down (Quattro: arms turn down) or up
        // (Gough–Stewart: legs extend), slowly. (Deeper, the stop forces reach 1e4 N against
        // the 30 N that hold the platform, and the differences' rounding, ε·1e4/h, nears
        // the tolerance.)
        let end = q_home_max + 1e-3;
        // Gough–Stewart: the legs' passive joints too, their range 1 mrad from home.
        let joint_end = 1e-3;
        let mut params = vec![(q_max, end)];
        if id == "GoughStewart" {
            params.push(("stop.joint_angle", joint_end));
        }
        let me = Me::continuous(id, &params);
        let leg_dirs = |me: &Me| -> Vec<Vec<f64>> {
            (1..=legs)
                .map(|i| {
                    me.get(
                        &(1..=3)
                            .map(|k| me.m.vr(&format!("leg[{i}].u[{k}]")))
                            .collect::<Vec<_>>(),
                    )
                })
                .collect()
        };
        let home_dirs = if id == "GoughStewart" {
            leg_dirs(&me)
        } else {
            vec![]
        };
        let mut x3 = x0.clone();
        x3[2] += if id == "Quattro" { -3e-3 } else { 3e-3 };
        let v = if id == "Quattro" { 4 } else { 7 };
        x3[v + 2] = if id == "Quattro" { -1e-3 } else { 1e-3 };
        assert_eq!(me.set_states(&x3, me.nx), OK);
        let pressed = me.get(&leg_vrs(&me));
        assert!(
            pressed.iter().any(|&q| q > end + 5e-4),
            "{id}: no leg is pressed into its stop: {pressed:?}, range end {end}"
        );
        if id == "GoughStewart" {
            let tilt: Vec<f64> = leg_dirs(&me)
                .iter()
                .zip(&home_dirs)
                .map(|(a, b)| (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]).min(1.0).acos())
                .collect();
            assert!(
                tilt.iter().all(|&t| t > joint_end + 2e-4),
                "{id}: the passive joints are not pressed into their stops: {tilt:?} rad"
            );
        }
        let u = noisy(&mut rng, 2.0);
        let e = jacobian_disagreement(&me, iface, &x3, &u);
        eprintln!("{id}, in a stop: worst disagreement {e:.1e} of the column scale; legs {pressed:?}, range end {end}");
        worst = worst.max(e);
        eprintln!("{id}: exact Jacobian vs central differences, worst disagreement {worst:.1e} of the column scale");
    }
}
