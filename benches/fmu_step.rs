//! Speed of the serial-arm FMUs, each number next to a peer measured in the same run:
//! forward dynamics by ABA against CRBA + Cholesky on the same chain, and one 1 ms
//! fmi2DoStep through the C ABI against the bare right-hand-side evaluations it contains.
//!
//! `cargo bench --bench fmu_step` (release build of the cdylib first:
//! `cargo build --release --lib`). Prints a table; asserts nothing about time.

use libloading::Library;
use nalgebra::SVector;
use robofmu::dynamics::arms::{rrr_arm, zoro1, zoro1_default, RrrParams};
use robofmu::dynamics::serial_chain::{ChainData, SerialChain};
use std::ffi::{c_char, c_int, c_void, CString};
use std::hint::black_box;
use std::time::Instant;

/// Median over `rounds` of the mean time per call of `f` in batches of `batch` calls (ns).
fn time_ns(rounds: usize, batch: usize, mut f: impl FnMut()) -> f64 {
    let mut v: Vec<f64> = (0..rounds)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..batch {
                f();
            }
            t.elapsed().as_nanos() as f64 / batch as f64
        })
        .collect();
    v.sort_by(f64::total_cmp);
    v[rounds / 2]
}

fn random_states<const N: usize>(n: usize) -> Vec<[SVector<f64, N>; 3]> {
    // xorshift: reproducible without a dependency.
    let mut s = 0x9E37_79B9_7F4A_7C15u64;
    let mut r = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    (0..n)
        .map(|_| std::array::from_fn(|_| SVector::from_fn(|_, _| 3.0 * r())))
        .collect()
}

fn dynamics_row<const N: usize>(name: &str, chain: &SerialChain<N>) {
    let states = random_states::<N>(64);
    let mut data = ChainData::new();
    let mut k = 0;
    let aba = time_ns(31, 20_000, || {
        let [q, qd, tau] = &states[k % 64];
        k += 1;
        black_box(
            chain
                .aba(black_box(q), black_box(qd), black_box(tau), &mut data)
                .ok(),
        );
    });
    let crba = time_ns(31, 20_000, || {
        let [q, qd, tau] = &states[k % 64];
        k += 1;
        let m = chain.mass_matrix(black_box(q), &mut data);
        let h = chain.bias_torques(black_box(q), black_box(qd), &mut data);
        black_box(m.cholesky().map(|c| c.solve(&(tau - h))));
    });
    println!(
        "{name:<8} forward dynamics  ABA {aba:8.1} ns   CRBA+Cholesky {crba:8.1} ns   ratio ABA/CRBA {:.2}",
        aba / crba
    );
}

type Status = c_int;

#[repr(C)]
struct Callbacks {
    logger: *const c_void,
    allocate: *const c_void,
    free: *const c_void,
    step_finished: *const c_void,
    env: *mut c_void,
}

fn do_step_row(lib: &Library, id: &str, n_joints: usize) {
    let e = robofmu::catalog()
        .iter()
        .find(|e| e.interface.model_identifier == id)
        .expect("model in catalog");
    unsafe {
        type Inst = unsafe extern "C" fn(
            *const c_char,
            c_int,
            *const c_char,
            *const c_char,
            *const Callbacks,
            c_int,
            c_int,
        ) -> *mut c_void;
        let inst: libloading::Symbol<Inst> = lib.get(b"fmi2Instantiate").unwrap();
        let setup: libloading::Symbol<
            unsafe extern "C" fn(*mut c_void, c_int, f64, f64, c_int, f64) -> Status,
        > = lib.get(b"fmi2SetupExperiment").unwrap();
        let enter: libloading::Symbol<unsafe extern "C" fn(*mut c_void) -> Status> =
            lib.get(b"fmi2EnterInitializationMode").unwrap();
        let exit: libloading::Symbol<unsafe extern "C" fn(*mut c_void) -> Status> =
            lib.get(b"fmi2ExitInitializationMode").unwrap();
        let set: libloading::Symbol<
            unsafe extern "C" fn(*mut c_void, *const u32, usize, *const f64) -> Status,
        > = lib.get(b"fmi2SetReal").unwrap();
        let get: libloading::Symbol<
            unsafe extern "C" fn(*mut c_void, *const u32, usize, *mut f64) -> Status,
        > = lib.get(b"fmi2GetReal").unwrap();
        let step: libloading::Symbol<unsafe extern "C" fn(*mut c_void, f64, f64, c_int) -> Status> =
            lib.get(b"fmi2DoStep").unwrap();
        let free: libloading::Symbol<unsafe extern "C" fn(*mut c_void)> =
            lib.get(b"fmi2FreeInstance").unwrap();
        let cb = Callbacks {
            logger: std::ptr::null(),
            allocate: std::ptr::null(),
            free: std::ptr::null(),
            step_finished: std::ptr::null(),
            env: std::ptr::null_mut(),
        };
        let name = CString::new("bench").unwrap();
        let guid = CString::new(e.guid).unwrap();
        let c = inst(name.as_ptr(), 1, guid.as_ptr(), std::ptr::null(), &cb, 0, 0);
        assert!(!c.is_null());
        assert_eq!(setup(c, 1, 1e-6, 0.0, 0, 0.0), 0);
        assert_eq!(enter(c), 0);
        let vr = |n: &str| e.interface.value_reference(n).unwrap();
        let q0: Vec<u32> = (1..=n_joints).map(|i| vr(&format!("qd0[{i}]"))).collect();
        let v: Vec<f64> = (0..n_joints).map(|i| 0.5 + 0.1 * i as f64).collect();
        set(c, q0.as_ptr(), q0.len(), v.as_ptr());
        assert_eq!(exit(c), 0);
        let tau: Vec<u32> = (1..=n_joints).map(|i| vr(&format!("tau[{i}]"))).collect();
        let q: Vec<u32> = (1..=n_joints).map(|i| vr(&format!("q[{i}]"))).collect();
        let mut out = vec![0.0; n_joints];
        let mut t = 0.0;
        let h = 1e-3;
        let u = vec![0.05; n_joints];
        let per_step = time_ns(21, 500, || {
            set(c, tau.as_ptr(), tau.len(), u.as_ptr());
            assert_eq!(step(c, t, h, 1), 0);
            get(c, q.as_ptr(), q.len(), out.as_mut_ptr());
            t += h;
        });
        free(c);
        println!(
            "{id:<8} one 1 ms fmi2DoStep through the C ABI (set tau, step, get q): {:7.2} µs  ({:.0}x real time)",
            per_step / 1e3,
            1e6 / per_step
        );
    }
}

fn main() {
    let rrr = rrr_arm(&RrrParams::default()).unwrap();
    let z = zoro1(&zoro1_default()).unwrap();
    dynamics_row("RRRArm", &rrr);
    dynamics_row("Zoro1", &z);
    let path =
        std::env::var("ROBOFMU_LIB").unwrap_or_else(|_| "target/release/librobofmu.so".into());
    let lib = unsafe { Library::new(&path) }
        .unwrap_or_else(|e| panic!("{path}: {e} (cargo build --release --lib)"));
    do_step_row(&lib, "RRRArm", 3);
    do_step_row(&lib, "Zoro1", 6);
}
