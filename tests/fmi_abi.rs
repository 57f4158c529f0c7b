//! The FMI 2.0 C ABI of the shipped binary, called exactly as an importer would, with the
//! lessons of other exporters' bug trackers each a test.

mod common;

use common::*;
use std::ffi::c_void;
use std::sync::atomic::{AtomicUsize, Ordering};

static NEXT_ENV: AtomicUsize = AtomicUsize::new(1000);

/// A fresh environment id, so that parallel tests read only their own log lines.
fn env() -> usize {
    NEXT_ENV.fetch_add(1, Ordering::SeqCst)
}

struct Arm {
    fmi: Fmi,
    m: Model,
    cb: Box<Callbacks>,
    env: usize,
    c: Component,
}

impl Arm {
    fn new() -> Arm {
        let fmi = Fmi::load();
        let m = Model::get("RRRArm");
        let env = env();
        let cb = callbacks(env);
        let c = fmi.instantiate("arm", 1, &m.guid, None, &cb);
        assert!(!c.is_null(), "{:?}", take_log(env));
        Arm { fmi, m, cb, env, c }
    }

    fn initialised(params: &[(&str, f64)]) -> Arm {
        let a = Arm::new();
        assert_eq!(a.fmi.setup(a.c, Some(1e-9), 0.0), OK);
        assert_eq!(a.fmi.enter_init(a.c), OK);
        for (n, v) in params {
            assert_eq!(a.fmi.set_real(a.c, &[a.m.vr(n)], &[*v]), OK, "{n}");
        }
        assert_eq!(a.fmi.exit_init(a.c), OK, "{:?}", a.log());
        a
    }

    fn log(&self) -> Vec<LogLine> {
        take_log(self.env)
    }

    /// The status of the last call was not OK: it must have come with a log line that
    /// contains every one of `words`.
    fn expect_logged(&self, words: &[&str]) {
        let log = self.log();
        assert!(
            log.iter()
                .any(|l| words.iter().all(|w| l.message.contains(w))),
            "no log line with {words:?} in {log:#?}"
        );
    }

    fn get(&self, names: &[&str]) -> Vec<f64> {
        let (s, v) = self.fmi.get_real(self.c, &self.m.vrs(names));
        assert_eq!(s, OK);
        v
    }

    fn state_outputs(&self) -> Vec<f64> {
        self.get(&[
            "q[1]",
            "q[2]",
            "q[3]",
            "qd[1]",
            "qd[2]",
            "qd[3]",
            "energy.input",
        ])
    }
}

impl Drop for Arm {
    fn drop(&mut self) {
        self.fmi.free_instance(self.c);
        let _ = &self.cb;
    }
}

#[test]
fn every_fmi2_cosimulation_function_is_exported() {
    let fmi = Fmi::load();
    for f in [
        "fmi2GetTypesPlatform",
        "fmi2GetVersion",
        "fmi2SetDebugLogging",
        "fmi2Instantiate",
        "fmi2FreeInstance",
        "fmi2SetupExperiment",
        "fmi2EnterInitializationMode",
        "fmi2ExitInitializationMode",
        "fmi2Terminate",
        "fmi2Reset",
        "fmi2GetReal",
        "fmi2GetInteger",
        "fmi2GetBoolean",
        "fmi2GetString",
        "fmi2SetReal",
        "fmi2SetInteger",
        "fmi2SetBoolean",
        "fmi2SetString",
        "fmi2GetFMUstate",
        "fmi2SetFMUstate",
        "fmi2FreeFMUstate",
        "fmi2SerializedFMUstateSize",
        "fmi2SerializeFMUstate",
        "fmi2DeSerializeFMUstate",
        "fmi2GetDirectionalDerivative",
        "fmi2SetRealInputDerivatives",
        "fmi2GetRealOutputDerivatives",
        "fmi2DoStep",
        "fmi2CancelStep",
        "fmi2GetStatus",
        "fmi2GetRealStatus",
        "fmi2GetIntegerStatus",
        "fmi2GetBooleanStatus",
        "fmi2GetStringStatus",
    ] {
        assert!(fmi.has(f), "{f} is not exported");
    }
}

#[test]
fn wrong_guid_and_wrong_fmu_type_are_refused_with_a_log_line() {
    let fmi = Fmi::load();
    let m = Model::get("RRRArm");
    let e = env();
    let cb = callbacks(e);
    let c = fmi.instantiate("x", 1, "{00000000-0000-0000-0000-000000000000}", None, &cb);
    assert!(c.is_null());
    assert!(take_log(e)
        .iter()
        .any(|l| l.status == ERROR && l.message.contains("does not match")));
    let c = fmi.instantiate("x", 2, &m.guid, None, &cb);
    assert!(c.is_null());
    assert!(take_log(e)
        .iter()
        .any(|l| l.message.contains("fmuType = 2 is neither")));
}

#[test]
fn null_or_empty_resource_location_and_several_instances_in_any_free_order() {
    let fmi = Fmi::load();
    let m = Model::get("RRRArm");
    let cb = callbacks(env());
    let a = fmi.instantiate("a", 1, &m.guid, None, &cb);
    let b = fmi.instantiate("b", 1, &m.guid, Some(""), &cb);
    let c = fmi.instantiate("c", 1, &m.guid, Some("file:///nonexistent/"), &cb);
    assert!(!a.is_null() && !b.is_null() && !c.is_null());
    fmi.free_instance(a); // first in, first out
    fmi.free_instance(c);
    assert_eq!(fmi.setup(b, None, 0.0), OK, "b survives freeing a and c");
    fmi.free_instance(b);
    let d = fmi.instantiate("d", 1, &m.guid, None, &cb);
    assert!(!d.is_null());
    fmi.free_instance(d);
}

#[test]
fn unknown_value_reference_is_an_error_that_names_it() {
    let a = Arm::initialised(&[]);
    let (s, _) = a.fmi.get_real(a.c, &[999_999]);
    assert_eq!(s, ERROR);
    a.expect_logged(&["unknown value reference 999999"]);
    assert_eq!(a.fmi.set_real(a.c, &[999_999], &[1.0]), ERROR);
    a.expect_logged(&["999999"]);
    // The instance is still usable.
    assert_eq!(a.fmi.do_step(a.c, 0.0, 1e-3), OK);
}

#[test]
fn non_finite_inputs_are_refused_and_change_nothing() {
    let a = Arm::initialised(&[]);
    let tau = a.m.vrs(&["tau[1]", "tau[2]"]);
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(a.fmi.set_real(a.c, &tau, &[1.0, bad]), ERROR);
        a.expect_logged(&["tau[2]", "finite"]);
    }
    // Nothing of the refused call was applied, not even the valid first value.
    assert_eq!(a.get(&["tau[1]", "tau[2]"]), vec![0.0, 0.0]);
}

#[test]
fn parameters_are_fixed_after_initialisation() {
    let a = Arm::initialised(&[]);
    assert_eq!(a.fmi.set_real(a.c, &[a.m.vr("m[2]")], &[3.0]), ERROR);
    a.expect_logged(&["m[2]", "fixed parameter"]);
    assert_eq!(a.fmi.set_real(a.c, &[a.m.vr("q[1]")], &[3.0]), ERROR);
    a.expect_logged(&["q[1]", "cannot be set"]);
}

#[test]
fn call_order_is_enforced() {
    let a = Arm::new();
    assert_eq!(a.fmi.do_step(a.c, 0.0, 1e-3), ERROR);
    a.expect_logged(&["fmi2DoStep", "not allowed in state Instantiated"]);
    assert_eq!(a.fmi.exit_init(a.c), ERROR);
    a.expect_logged(&["fmi2ExitInitializationMode", "not allowed"]);
    let (s, _) = a.fmi.get_real(a.c, &[a.m.vr("q[1]")]);
    assert_eq!(
        s, ERROR,
        "outputs are not available before initialisation mode"
    );
    a.log();
    assert_eq!(a.fmi.enter_init(a.c), OK);
    assert_eq!(a.fmi.setup(a.c, None, 0.0), ERROR);
    a.expect_logged(&["fmi2SetupExperiment", "not allowed"]);
    assert_eq!(a.fmi.exit_init(a.c), OK);
    assert_eq!(a.fmi.terminate(a.c), OK);
    assert_eq!(a.fmi.do_step(a.c, 0.0, 1e-3), ERROR);
    a.expect_logged(&["not allowed in state Terminated"]);
}

#[test]
fn communication_point_and_step_size_are_checked() {
    let a = Arm::initialised(&[]);
    assert_eq!(a.fmi.do_step(a.c, 0.5, 1e-3), ERROR);
    a.expect_logged(&["currentCommunicationPoint = 0.5", "not the current time 0"]);
    assert_eq!(a.fmi.do_step(a.c, 0.0, 0.0), ERROR);
    a.expect_logged(&["communicationStepSize = 0", "positive"]);
    assert_eq!(a.fmi.do_step(a.c, 0.0, -1e-3), ERROR);
    a.expect_logged(&["communicationStepSize = -0.001"]);
    assert_eq!(a.fmi.do_step(a.c, f64::NAN, 1e-3), ERROR);
    a.expect_logged(&["finite"]);
    // A few ulps of master round-off are accepted, and the FMU adopts the master's clock.
    let t = 0.1 + 0.2; // 0.30000000000000004
    assert_eq!(a.fmi.do_step(a.c, 0.0, t), OK);
    assert_eq!(a.fmi.do_step(a.c, 0.3, 0.1), OK);
    assert_eq!(a.get(&["time"]), vec![0.3 + 0.1]);
}

#[test]
fn negative_mass_or_length_fails_initialisation_with_a_message() {
    for (name, v, words) in [
        ("m[2]", -1.0, vec!["m[2] = -1", "outside its range"]),
        ("L[3]", -0.4, vec!["L[3] = -0.4", "outside its range"]),
    ] {
        let a = Arm::new();
        assert_eq!(a.fmi.enter_init(a.c), OK);
        assert_eq!(a.fmi.set_real(a.c, &[a.m.vr(name)], &[v]), ERROR);
        a.expect_logged(&words);
    }
    // A value inside the XML range that the physics refuses fails at exitInitializationMode
    // and moves the instance into the error state.
    let a = Arm::new();
    assert_eq!(a.fmi.enter_init(a.c), OK);
    assert_eq!(
        a.fmi.set_real(a.c, &[a.m.vr("solver.fixed_step")], &[1e-3]),
        OK
    );
    assert_eq!(
        a.fmi.set_integer(a.c, &[a.m.vr("solver.method")], &[7]),
        ERROR
    );
    a.expect_logged(&["solver.method = 7"]);
    let a = Arm::new();
    assert_eq!(a.fmi.enter_init(a.c), OK);
    for n in ["m[1]", "m[2]", "m[3]", "m[4]", "payload.mass"] {
        assert_eq!(a.fmi.set_real(a.c, &[a.m.vr(n)], &[0.0]), OK);
    }
    assert_eq!(a.fmi.exit_init(a.c), ERROR);
    a.expect_logged(&["initialisation failed"]);
    assert_eq!(a.fmi.do_step(a.c, 0.0, 1e-3), ERROR);
    a.expect_logged(&["not allowed in state Error"]);
    assert_eq!(a.fmi.reset(a.c), OK, "reset leaves the error state");
}

#[test]
fn null_pointers_are_errors_not_crashes() {
    let a = Arm::initialised(&[]);
    let mut out = [0.0f64; 2];
    assert_eq!(
        a.fmi
            .get_real_raw(a.c, std::ptr::null(), 2, out.as_mut_ptr()),
        ERROR
    );
    a.expect_logged(&["vr is a null pointer"]);
    let vr = [a.m.vr("q[1]")];
    assert_eq!(
        a.fmi
            .get_real_raw(a.c, vr.as_ptr(), 1, std::ptr::null_mut()),
        ERROR
    );
    a.expect_logged(&["value is a null pointer"]);
    assert_eq!(
        a.fmi
            .get_real_raw(a.c, std::ptr::null(), 0, std::ptr::null_mut()),
        OK,
        "n = 0"
    );
    assert_eq!(a.fmi.set_state(a.c, std::ptr::null_mut()), ERROR);
    a.expect_logged(&["FMUstate is a null pointer"]);
    assert_eq!(a.fmi.do_step(std::ptr::null_mut(), 0.0, 1e-3), ERROR);
    assert_eq!(a.fmi.call0("fmi2Terminate", std::ptr::null_mut()), ERROR);
    let bogus = [0u64; 16];
    assert_eq!(
        a.fmi.call0("fmi2Reset", bogus.as_ptr() as *mut c_void),
        ERROR,
        "foreign pointer"
    );
}

#[test]
fn log_categories_are_checked_and_percent_signs_survive() {
    let a = Arm::new();
    assert_eq!(
        a.fmi
            .set_debug_logging(a.c, true, &["logStatusError", "logAll"]),
        OK
    );
    assert_eq!(a.fmi.set_debug_logging(a.c, true, &["log%s%d%n"]), ERROR);
    let log = a.log();
    let line = log
        .iter()
        .find(|l| l.message.contains("unknown log category"))
        .expect("logged");
    assert!(line.message.contains("'log%s%d%n'"), "{}", line.message);
    assert_eq!(line.category, "logStatusError");
    assert_eq!(line.instance, "arm");
    // Switching the error category off silences errors.
    assert_eq!(
        a.fmi
            .set_debug_logging(a.c, false, &["logStatusError", "logAll"]),
        OK
    );
    let calls = a.log();
    assert!(calls.iter().all(|l| l.category == "logCalls"), "{calls:?}");
    assert_eq!(a.fmi.do_step(a.c, 0.0, 1e-3), ERROR);
    assert!(a.log().is_empty());
}

#[test]
fn unsupported_optional_functions_return_error_with_a_message() {
    let a = Arm::initialised(&[]);
    assert_eq!(a.fmi.call0("fmi2CancelStep", a.c), ERROR);
    a.expect_logged(&["no step to cancel"]);
    let f: libloading::Symbol<
        unsafe extern "C" fn(
            Component,
            *const Vr,
            usize,
            *const Vr,
            usize,
            *const f64,
            *mut f64,
        ) -> Status,
    > = unsafe { a.fmi.lib.get(b"fmi2GetDirectionalDerivative") }.unwrap();
    let s = unsafe {
        f(
            a.c,
            std::ptr::null(),
            0,
            std::ptr::null(),
            0,
            std::ptr::null(),
            std::ptr::null_mut(),
        )
    };
    // RRRArm provides directional derivatives now: an empty request is answered (the columns,
    // and the refusal with a message by every FMU that does not provide them, are checked in
    // tests/me_abi.rs).
    assert_eq!(s, OK, "{:?}", take_log(a.env));
}

#[test]
fn reset_restores_time_states_and_parameters() {
    let a = Arm::initialised(&[("q0[2]", 0.7), ("payload.mass", 2.0)]);
    let first = a.state_outputs();
    for k in 0..100 {
        assert_eq!(a.fmi.do_step(a.c, k as f64 * 1e-2, 1e-2), OK);
    }
    assert_eq!(a.fmi.reset(a.c), OK);
    // After reset the parameters are the XML start values again ...
    assert_eq!(a.fmi.enter_init(a.c), OK);
    assert_eq!(
        a.get(&["q0[2]", "payload.mass", "time"]),
        vec![0.0, 0.5, 0.0]
    );
    // ... and the same settings reproduce the same run from the start.
    assert_eq!(
        a.fmi
            .set_real(a.c, &a.m.vrs(&["q0[2]", "payload.mass"]), &[0.7, 2.0]),
        OK
    );
    assert_eq!(a.fmi.exit_init(a.c), OK);
    assert_eq!(a.state_outputs(), first);
}

#[test]
fn a_step_that_cannot_be_finite_is_discarded_at_the_last_good_point() {
    let a = Arm::initialised(&[("q0[2]", 0.3)]);
    assert_eq!(a.fmi.do_step(a.c, 0.0, 0.01), OK);
    let good = a.state_outputs();
    assert_eq!(a.fmi.set_real(a.c, &[a.m.vr("tau[3]")], &[1e300]), OK);
    assert_eq!(a.fmi.do_step(a.c, 0.01, 0.01), DISCARD);
    a.expect_logged(&["discarded"]);
    let (s, t) = a.fmi.last_successful_time(a.c);
    assert_eq!(s, OK);
    assert!((0.01..0.02).contains(&t), "last good time {t}");
    let kept = a.state_outputs();
    assert!(kept.iter().all(|v| v.is_finite()), "{kept:?}");
    assert_eq!(
        a.fmi.do_step(a.c, t, 0.01),
        ERROR,
        "stepFailed allows no further step"
    );
    a.log();
    let _ = good;
}

#[test]
fn fmu_state_rollback_and_serialisation_continue_bit_for_bit() {
    let a = Arm::initialised(&[("q0[2]", 0.4), ("qd0[1]", 2.0)]);
    let tau = a.m.vrs(&["tau[1]", "tau[2]", "tau[3]"]);
    for k in 0..50 {
        assert_eq!(a.fmi.set_real(a.c, &tau, &[0.1, 1.0, -0.2]), OK);
        assert_eq!(a.fmi.do_step(a.c, k as f64 * 1e-3, 1e-3), OK);
    }
    let mut s: *mut c_void = std::ptr::null_mut();
    assert_eq!(a.fmi.get_state(a.c, &mut s), OK);
    let (st, bytes) = a.fmi.serialize(a.c, s);
    assert_eq!(st, OK);
    let run = |a: &Arm| -> Vec<f64> {
        let mut t = a.get(&["time"])[0];
        for _ in 0..200 {
            assert_eq!(a.fmi.set_real(a.c, &tau, &[0.3, -0.5, 0.1]), OK);
            assert_eq!(a.fmi.do_step(a.c, t, 1e-3), OK);
            t += 1e-3;
        }
        a.state_outputs()
    };
    let reference = run(&a);
    assert_eq!(a.fmi.set_state(a.c, s), OK);
    assert_eq!(run(&a), reference, "rollback with fmi2SetFMUstate");
    // Deserialised into a brand-new instance.
    let b = Arm::new();
    let mut s2: *mut c_void = std::ptr::null_mut();
    assert_eq!(b.fmi.deserialize(b.c, &bytes, &mut s2), OK);
    assert_eq!(b.fmi.set_state(b.c, s2), OK);
    assert_eq!(
        run(&b),
        reference,
        "serialise, deserialise in another instance"
    );
    // Corrupt and foreign states are refused with a reason.
    let mut s3: *mut c_void = std::ptr::null_mut();
    let mut flipped = bytes.clone();
    flipped[bytes.len() / 2] ^= 0x10;
    assert_eq!(b.fmi.deserialize(b.c, &flipped, &mut s3), ERROR);
    b.expect_logged(&["corrupt"]);
    assert_eq!(
        b.fmi.deserialize(b.c, &bytes[..bytes.len() - 9], &mut s3),
        ERROR
    );
    b.expect_logged(&["serialized FMU state"]);
    assert_eq!(
        b.fmi.deserialize(b.c, b"not a state at all", &mut s3),
        ERROR
    );
    b.expect_logged(&["not a robofmu FMU state"]);
    assert!(s3.is_null());
    let z = Model::get("Zoro1");
    let cbz = callbacks(b.env);
    let cz = b.fmi.instantiate("zoro", 1, &z.guid, None, &cbz);
    assert_eq!(b.fmi.deserialize(cz, &bytes, &mut s3), ERROR);
    b.expect_logged(&["belongs to the FMU with GUID"]);
    assert_eq!(b.fmi.set_state(cz, s), ERROR, "a state of another FMU");
    b.expect_logged(&["belongs to the FMU with GUID"]);
    b.fmi.free_instance(cz);
    assert_eq!(a.fmi.free_state(a.c, &mut s), OK);
    assert!(s.is_null());
    assert_eq!(b.fmi.free_state(b.c, &mut s2), OK);
}

#[test]
fn two_instances_stepped_alternately_equal_each_alone() {
    let p1 = [("q0[2]", 0.5), ("qd0[3]", 1.0)];
    let p2 = [("q0[1]", -0.3), ("payload.mass", 1.5)];
    let alone = |p: &[(&str, f64)]| {
        let a = Arm::initialised(p);
        for k in 0..300 {
            assert_eq!(a.fmi.do_step(a.c, k as f64 * 1e-3, 1e-3), OK);
        }
        a.state_outputs()
    };
    let (r1, r2) = (alone(&p1), alone(&p2));
    let a = Arm::initialised(&p1);
    let b = Arm::initialised(&p2);
    for k in 0..300 {
        assert_eq!(a.fmi.do_step(a.c, k as f64 * 1e-3, 1e-3), OK);
        assert_eq!(b.fmi.do_step(b.c, k as f64 * 1e-3, 1e-3), OK);
    }
    assert_eq!(a.state_outputs(), r1);
    assert_eq!(b.state_outputs(), r2);
}
