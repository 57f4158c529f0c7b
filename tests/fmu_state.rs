//! Serialized FMU states (src/fmi2/state_format.rs) for every catalog FMU: every single bit
//! flip and every truncation of a real state, a state of another model and a state with
//! another parameter structure are refused with fmi2Error and a message; a valid state restored
//! in a new process continues bit for bit.

mod common;

use common::*;
use robofmu::fmi2::state_format;
use std::ffi::c_int;
use std::process::Command;
use std::sync::atomic::{AtomicUsize, Ordering};

static NEXT_ENV: AtomicUsize = AtomicUsize::new(50_000);
fn env() -> usize {
    NEXT_ENV.fetch_add(1, Ordering::SeqCst)
}

/// Every input a small offset from its start value (robots start at holding forces,
/// controllers at the robot's home signals, so small offsets keep every FMU in its domain).
fn near_start(iface: &robofmu::cosim::Interface, scale: f64) -> Vec<f64> {
    let start = iface.start_values().inputs;
    (0..start.len())
        .map(|i| start[i] + scale * (i as f64 + 1.0))
        .collect()
}

/// A run of 60 steps of 1 ms with every input near its start value: the state to serialise.
fn prepared<'a>(
    api: &'a Api,
    e: &robofmu::fmi2::catalog::FmuEntry,
    ints: &[(&str, c_int)],
) -> Session<'a> {
    let s = Session::initialised(api, e, env(), Some(1e-8), &[], ints);
    let u = s.input_vrs();
    for k in 0..60 {
        let vals = near_start(e.interface, 1e-5);
        assert_eq!(s.set_real(&u, &vals), OK);
        assert_eq!(s.do_step(k as f64 * 1e-3, 1e-3), OK, "{:?}", s.log());
    }
    s
}

/// 200 more steps with other inputs; every output and time as raw bits.
fn continuation(s: &Session) -> Vec<u64> {
    let u = s.input_vrs();
    let mut t = s.observe().last().copied().unwrap();
    for _ in 0..200 {
        let vals = near_start(s.iface, -3e-6);
        assert_eq!(s.set_real(&u, &vals), OK);
        assert_eq!(s.do_step(t, 1e-3), OK, "{:?}", s.log());
        t += 1e-3;
    }
    s.observe().iter().map(|v| v.to_bits()).collect()
}

/// The call failed with fmi2Error and said why in a line that names the FMU state.
fn refused(s: &Session, st: Status, what: &str) {
    assert_eq!(st, ERROR, "{}: {what} was accepted", s.id());
    let log = s.log();
    assert!(
        log.iter()
            .any(|l| l.status == ERROR && l.message.contains("FMU state")),
        "{}: {what}: no clear message in {log:?}",
        s.id()
    );
}

#[test]
fn every_bit_flip_and_truncation_of_a_real_state_is_refused() {
    let fmi = Fmi::load();
    let api = fmi.api();
    for e in robofmu::catalog() {
        let s = prepared(&api, e, &[]);
        let st = s.get_state();
        let bytes = s.serialize(st);
        s.free_state(st);
        let before = s.observe();
        let mut flips = 0;
        for bit in 0..8 * bytes.len() {
            let mut b = bytes.clone();
            b[bit / 8] ^= 1 << (bit % 8);
            let (status, p) = s.deserialize(&b);
            refused(&s, status, &format!("bit {bit} flipped"));
            assert!(p.is_null());
            flips += 1;
        }
        for n in 0..bytes.len() {
            let (status, _) = s.deserialize(&bytes[..n]);
            refused(&s, status, &format!("truncated to {n} bytes"));
        }
        let mut longer = bytes.clone();
        longer.push(0);
        let (status, _) = s.deserialize(&longer);
        refused(&s, status, "one byte appended");
        // Nothing of it touched the instance.
        assert_eq!(s.observe(), before);
        eprintln!(
            "{}: {flips} single-bit flips and {} truncations of a {}-byte state refused",
            s.id(),
            bytes.len(),
            bytes.len()
        );
    }
}

#[test]
fn a_state_of_another_model_or_another_structure_is_refused() {
    let fmi = Fmi::load();
    let api = fmi.api();
    let cat = robofmu::catalog();
    let states: Vec<Vec<u8>> = cat
        .iter()
        .map(|e| {
            let s = prepared(&api, e, &[]);
            let st = s.get_state();
            let b = s.serialize(st);
            s.free_state(st);
            b
        })
        .collect();
    for (i, e) in cat.iter().enumerate() {
        let s = Session::initialised(&api, e, env(), None, &[], &[]);
        for (j, b) in states.iter().enumerate() {
            if i == j {
                continue;
            }
            let (status, _) = s.deserialize(b);
            refused(&s, status, "a state of another FMU");
        }
        // The same GUID and a valid checksum around another structure: one real parameter
        // fewer, one continuous state more, an input too many.
        let good = state_format::decode(&states[i]).unwrap();
        type Edit = fn(&mut robofmu::cosim::UnitState);
        let edits: [(&str, Edit); 4] = [
            ("one parameter fewer", |u| {
                u.values.real.pop();
            }),
            ("one continuous state more", |u| u.x.push(0.0)),
            ("no continuous states", |u| u.x.clear()),
            ("an extra input", |u| {
                u.values.inputs.push(0.0);
                u.input_der1.push(0.0);
                u.input_der2.push(0.0);
            }),
        ];
        let before = s.observe();
        for (what, edit) in edits {
            let mut unit = good.unit.clone();
            edit(&mut unit);
            if unit == good.unit {
                // The edit changes nothing for this model (e.g. it has no continuous states).
                continue;
            }
            let forged =
                robofmu::fmi2::state_format::SavedState::new(&good.guid, good.machine, unit);
            let bytes = state_format::encode(&forged);
            let (status, p) = s.deserialize(&bytes);
            let status = if status == OK {
                // Refusing at fmi2SetFMUstate is as good, provided nothing changes.
                let st = s.set_state(p);
                s.free_state(p);
                st
            } else {
                status
            };
            refused(&s, status, what);
            assert_eq!(
                s.observe(),
                before,
                "{}: {what} changed the instance",
                s.id()
            );
        }
    }
}

const CHILD_FILE: &str = "ROBOFMU_CHILD_STATE_FILE";
const CHILD_FMU: &str = "ROBOFMU_CHILD_FMU";

/// Not a test of its own: the child process of the test below, which runs it with `--ignored`.
/// It loads the FMU, restores the state from the file and prints the continuation's bits.
#[test]
#[ignore = "the child process of a_state_restored_in_a_new_process_continues_bit_for_bit"]
fn child_restores_a_serialized_state() {
    let (file, id) = (
        std::env::var(CHILD_FILE).unwrap_or_else(|_| panic!("{CHILD_FILE} is not set")),
        std::env::var(CHILD_FMU).unwrap_or_else(|_| panic!("{CHILD_FMU} is not set")),
    );
    let bytes = std::fs::read(&file).unwrap();
    let fmi = Fmi::load();
    let api = fmi.api();
    let e = robofmu::catalog()
        .iter()
        .find(|e| e.interface.model_identifier == id)
        .unwrap();
    let s = Session::instantiate(&api, e, env());
    let (st, p) = s.deserialize(&bytes);
    assert_eq!(st, OK, "{:?}", s.log());
    assert_eq!(s.set_state(p), OK, "{:?}", s.log());
    s.free_state(p);
    let bits = continuation(&s);
    println!(
        "\nCHILD-RESULT {}",
        bits.iter()
            .map(|b| format!("{b:016x}"))
            .collect::<Vec<_>>()
            .join(" ")
    );
}

#[test]
fn a_state_restored_in_a_new_process_continues_bit_for_bit() {
    let fmi = Fmi::load();
    let api = fmi.api();
    for e in robofmu::catalog() {
        restored_in_a_new_process(&api, e, &[]);
    }
}

/// The fixed-cost solvers on the flexible mobile manipulators continue bit for bit too:
/// rosw (solver.method = 4) keeps no memory between steps beyond the state, rosw4 (5) its
/// lagged Jacobian correction, which the FMU state carries (60 steps in, the correction holds
/// most of its columns).
#[test]
fn a_state_restored_in_a_new_process_continues_bit_for_bit_with_rosw() {
    let fmi = Fmi::load();
    let api = fmi.api();
    for id in ["MobileFlex2", "MobileFlex3"] {
        let e = robofmu::catalog()
            .iter()
            .find(|e| e.interface.model_identifier == id)
            .unwrap();
        for method in [4, 5] {
            restored_in_a_new_process(&api, e, &[("solver.method", method)]);
        }
    }
}

/// Serialises the state of `prepared`, continues here and in a child process that restores
/// it, and compares the continuations bit for bit.
fn restored_in_a_new_process(
    api: &Api,
    e: &robofmu::fmi2::catalog::FmuEntry,
    ints: &[(&str, c_int)],
) {
    let exe = std::env::current_exe().unwrap();
    let s = prepared(api, e, ints);
    let st = s.get_state();
    let bytes = s.serialize(st);
    s.free_state(st);
    let here = continuation(&s);
    let file = std::env::temp_dir().join(format!(
        "robofmu-state-{}-{}-{}.bin",
        std::process::id(),
        s.id(),
        ints.iter()
            .map(|(n, v)| format!("{n}={v}"))
            .collect::<Vec<_>>()
            .join(",")
    ));
    std::fs::write(&file, &bytes).unwrap();
    let out = Command::new(&exe)
        .args([
            "--exact",
            "child_restores_a_serialized_state",
            "--ignored",
            "--nocapture",
            "--test-threads=1",
        ])
        .env(CHILD_FILE, &file)
        .env(CHILD_FMU, s.id())
        .output()
        .unwrap();
    std::fs::remove_file(&file).ok();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let line = stdout
        .lines()
        .find_map(|l| l.strip_prefix("CHILD-RESULT "))
        .unwrap_or_else(|| panic!("no result from the child: {stdout}"));
    let there: Vec<u64> = line
        .split(' ')
        .map(|h| u64::from_str_radix(h, 16).unwrap())
        .collect();
    assert_eq!(there, here, "{}: the new process diverged", s.id());
}
