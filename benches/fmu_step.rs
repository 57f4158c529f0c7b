//! Speed of the serial-arm FMUs, each number next to a peer measured in the same run:
//! forward dynamics by ABA against CRBA + Cholesky on the same chain, and one 1 ms
//! fmi2DoStep through the C ABI against what it contains: the right-hand-side evaluations
//! (counted by running the FMU's own solver on the model in-process with the same options),
//! one output evaluation (the GetReal after the step), and the rest, solver + FMI layer.
//!
//! `cargo bench --bench fmu_step` (release build of the cdylib first:
//! `cargo build --release --lib`; `ROBOFMU_LIB=path` loads another build, and
//! `ROBOFMU_LIB_BEFORE=path` a second one whose doStep is timed in the same rounds, for
//! before/after comparisons; `ROBOFMU_GENERATED_FMU=folder` times only the doStep of the
//! generated FMU unzipped in that folder, with its own binary). Prints a table; asserts
//! nothing about time.

use libloading::Library;
use nalgebra::SVector;
use robofmu::cosim::interface::Slot;
use robofmu::cosim::solver::{DormandPrince, Options, Rhs};
use robofmu::cosim::{Described, Model, Parameters};
use robofmu::dynamics::arms::{rrr_arm, zoro1, zoro1_default, RrrParams};
use robofmu::dynamics::serial_chain::{ChainData, SerialChain};
use robofmu::fmi2::catalog::FmuEntry;
use robofmu::models::generated::{self, MANIFEST};
use robofmu::models::rrr_arm::RrrArm;
use robofmu::models::zoro1::Zoro1;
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

/// The state every doStep measurement starts from: qd0[i] = 0.5 + 0.1 (i − 1), tau[i] = 0.05.
fn qd0(i: usize) -> f64 {
    0.5 + 0.1 * i as f64
}
const TAU: f64 = 0.05;

type SetReal = unsafe extern "C" fn(*mut c_void, *const u32, usize, *const f64) -> Status;
type GetReal = unsafe extern "C" fn(*mut c_void, *const u32, usize, *mut f64) -> Status;
type DoStep = unsafe extern "C" fn(*mut c_void, f64, f64, c_int) -> Status;

const MODEL_EXCHANGE: c_int = 0;
const CO_SIMULATION: c_int = 1;

/// An instance of the FMU `e` describes (`kind`: fmi2ModelExchange or fmi2CoSimulation) in
/// initialisation mode, as an importer makes it: instantiated (`resources` the
/// fmuResourceLocation URI of a generated FMU), set up with a tolerance of 1e-6 for
/// Co-Simulation, none for Model Exchange (its solver is the importer's).
///
/// # Safety
/// `lib` must be a build of this crate.
unsafe fn enter_initialization(
    lib: &Library,
    e: &FmuEntry,
    kind: c_int,
    resources: Option<&str>,
) -> *mut c_void {
    type Inst = unsafe extern "C" fn(
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const Callbacks,
        c_int,
        c_int,
    ) -> *mut c_void;
    type Setup = unsafe extern "C" fn(*mut c_void, c_int, f64, f64, c_int, f64) -> Status;
    type Mode = unsafe extern "C" fn(*mut c_void) -> Status;
    let id = &e.interface.model_identifier;
    let inst: Inst = *lib.get(b"fmi2Instantiate").unwrap();
    let setup: Setup = *lib.get(b"fmi2SetupExperiment").unwrap();
    let enter: Mode = *lib.get(b"fmi2EnterInitializationMode").unwrap();
    let cb = Callbacks {
        logger: std::ptr::null(),
        allocate: std::ptr::null(),
        free: std::ptr::null(),
        step_finished: std::ptr::null(),
        env: std::ptr::null_mut(),
    };
    let name = CString::new("bench").unwrap();
    // Both libraries of a before/after run carry the same interface, hence GUID.
    let guid = CString::new(e.guid).unwrap();
    let location = resources.map(|r| CString::new(r).unwrap());
    let location_ptr = location.as_ref().map_or(std::ptr::null(), |l| l.as_ptr());
    let c = inst(name.as_ptr(), kind, guid.as_ptr(), location_ptr, &cb, 0, 0);
    assert!(
        !c.is_null(),
        "{id}: fmi2Instantiate failed (GUID of another build?)"
    );
    let cs = kind == CO_SIMULATION;
    let tolerance = if cs { 1e-6 } else { 0.0 };
    assert_eq!(setup(c, cs as c_int, tolerance, 0.0, 0, 0.0), 0);
    assert_eq!(enter(c), 0);
    c
}

/// One FMU instance of a loaded library, initialised and ready to step: measures
/// "set tau, 1 ms fmi2DoStep, get q" as an importer does it.
struct Stepper {
    c: *mut c_void,
    set: SetReal,
    get: GetReal,
    step: DoStep,
    free: unsafe extern "C" fn(*mut c_void),
    tau: Vec<u32>,
    q: Vec<u32>,
    u: Vec<f64>,
    out: Vec<f64>,
    t: f64,
}
impl Stepper {
    fn new(lib: &Library, id: &str, n_joints: usize) -> Self {
        let e = robofmu::catalog()
            .iter()
            .find(|e| e.interface.model_identifier == id)
            .expect("model in catalog");
        Self::of_entry(lib, e, n_joints, None)
    }

    /// An instance of the FMU `e` describes; `resources` is the fmuResourceLocation URI of a
    /// generated FMU (its resources/model.json).
    fn of_entry(lib: &Library, e: &FmuEntry, n_joints: usize, resources: Option<&str>) -> Self {
        type Mode = unsafe extern "C" fn(*mut c_void) -> Status;
        unsafe {
            let exit: Mode = *lib.get(b"fmi2ExitInitializationMode").unwrap();
            let set: SetReal = *lib.get(b"fmi2SetReal").unwrap();
            let c = enter_initialization(lib, e, CO_SIMULATION, resources);
            let vr = |n: &str| e.interface.value_reference(n).unwrap();
            let qd0_vr: Vec<u32> = (1..=n_joints).map(|i| vr(&format!("qd0[{i}]"))).collect();
            let v: Vec<f64> = (0..n_joints).map(qd0).collect();
            set(c, qd0_vr.as_ptr(), qd0_vr.len(), v.as_ptr());
            assert_eq!(exit(c), 0);
            Stepper {
                c,
                set,
                get: *lib.get(b"fmi2GetReal").unwrap(),
                step: *lib.get(b"fmi2DoStep").unwrap(),
                free: *lib.get(b"fmi2FreeInstance").unwrap(),
                tau: (1..=n_joints).map(|i| vr(&format!("tau[{i}]"))).collect(),
                q: (1..=n_joints).map(|i| vr(&format!("q[{i}]"))).collect(),
                u: vec![TAU; n_joints],
                out: vec![0.0; n_joints],
                t: 0.0,
            }
        }
    }

    fn step(&mut self) {
        let h = 1e-3;
        unsafe {
            (self.set)(self.c, self.tau.as_ptr(), self.tau.len(), self.u.as_ptr());
            assert_eq!((self.step)(self.c, self.t, h, 1), 0);
            (self.get)(self.c, self.q.as_ptr(), self.q.len(), self.out.as_mut_ptr());
        }
        self.t += h;
    }
}

impl Stepper {
    /// "set tau, get q" without a step: the new input invalidates the outputs, so the GetReal
    /// runs one output evaluation (plus the FMI layer's two calls).
    fn set_get(&mut self) {
        self.u[0] = -self.u[0];
        unsafe {
            (self.set)(self.c, self.tau.as_ptr(), self.tau.len(), self.u.as_ptr());
            (self.get)(self.c, self.q.as_ptr(), self.q.len(), self.out.as_mut_ptr());
        }
    }
}

impl Drop for Stepper {
    fn drop(&mut self) {
        unsafe { (self.free)(self.c) }
    }
}

/// The model of FMU `id` in-process, built as the FMU builds it, at the doStep start state.
struct InProcess<M: Model> {
    m: M,
    x: Vec<f64>,
    u: Vec<f64>,
    y: Vec<f64>,
    dx: Vec<f64>,
}

impl<M: Model<Config = ()>> InProcess<M> {
    fn new(id: &str, n_joints: usize) -> Self {
        let d: &'static Described<M> = Box::leak(Box::new(Described::new((), id, id, "bench")));
        let mut values = d.interface.start_values();
        for i in 0..n_joints {
            let vr = d
                .interface
                .value_reference(&format!("qd0[{}]", i + 1))
                .unwrap();
            if let Slot::RealParam(k) = d.interface.variables[vr as usize].slot {
                values.real[k] = qd0(i);
            }
        }
        let p = Parameters {
            real: &values.real,
            int: &values.int,
            boolean: &values.boolean,
        };
        let mut m = M::build(&d.config, &d.layout, &p).unwrap();
        let n = m.state_len();
        let mut x = vec![0.0; n];
        m.initial_state(&mut x).unwrap();
        InProcess {
            m,
            x,
            u: vec![TAU; d.interface.n_inputs],
            y: vec![0.0; d.interface.n_outputs],
            dx: vec![0.0; n],
        }
    }

    /// Right-hand-side evaluations per 1 ms communication step of the FMU's Dormand–Prince at
    /// the FMU's tolerances (rel 1e-6 as fmi2SetupExperiment gives it, abs 1e-9), over 1000
    /// steps from the doStep start state.
    fn evaluations_per_step(&mut self) -> f64 {
        struct F<'a, M: Model> {
            m: &'a mut M,
            u: &'a [f64],
        }
        impl<M: Model> Rhs for F<'_, M> {
            fn eval(&mut self, t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), String> {
                self.m.derivatives(t, x, self.u, dx)
            }
        }
        let mut x = self.x.clone();
        let mut solver = DormandPrince::new(x.len());
        let o = Options {
            rel_tol: 1e-6,
            abs_tol: 1e-9,
            max_steps: 1_000_000,
            max_step: 0.0,
        };
        let (mut h, steps, mut evaluations) = (0.0, 1000, 0);
        let mut f = F {
            m: &mut self.m,
            u: &self.u,
        };
        for k in 0..steps {
            let t = k as f64 * 1e-3;
            let st = solver
                .integrate(&mut f, t, t + 1e-3, &mut x, &mut h, &o)
                .unwrap();
            evaluations += st.evaluations;
        }
        evaluations as f64 / steps as f64
    }
}

/// Minimum over `rounds` of the mean ns per call of each measurement, the measurements
/// interleaved round by round so that a load change on the shared machine hits all alike
/// (the minimum is the estimate least disturbed by other processes).
fn interleaved(rounds: usize, batch: usize, fs: &mut [&mut dyn FnMut()]) -> Vec<f64> {
    let mut best = vec![f64::INFINITY; fs.len()];
    for _ in 0..rounds {
        for (k, f) in fs.iter_mut().enumerate() {
            let t = Instant::now();
            for _ in 0..batch {
                f();
            }
            best[k] = best[k].min(t.elapsed().as_nanos() as f64 / batch as f64);
        }
    }
    best
}

/// One 1 ms doStep through the C ABI and where its time goes: RHS evaluations × ns per RHS
/// (in-process), one output evaluation (the GetReal after the step), the rest = solver and
/// FMI layer. With `before`, the same doStep of a second build of the library, in the same
/// rounds.
fn do_step_rows<M: Model<Config = ()>>(
    id: &str,
    n_joints: usize,
    lib: &Library,
    before: Option<&Library>,
) {
    let mut after = Stepper::new(lib, id, n_joints);
    let mut prior = before.map(|b| Stepper::new(b, id, n_joints));
    let mut after_o = Stepper::new(lib, id, n_joints);
    let mut prior_o = before.map(|b| Stepper::new(b, id, n_joints));
    let evaluations = InProcess::<M>::new(id, n_joints).evaluations_per_step();
    let mut r = InProcess::<M>::new(id, n_joints);
    let mut o = InProcess::<M>::new(id, n_joints);
    let mut step_after = || after.step();
    let mut step_before = || {
        if let Some(s) = prior.as_mut() {
            s.step()
        }
    };
    let mut outputs_after = || after_o.set_get();
    let mut outputs_before = || {
        if let Some(s) = prior_o.as_mut() {
            s.set_get()
        }
    };
    let mut rhs = || {
        r.m.derivatives(0.0, black_box(&r.x), &r.u, &mut r.dx)
            .unwrap();
        black_box(&r.dx);
    };
    let mut outputs = || {
        o.m.outputs(0.0, black_box(&o.x), &o.u, &mut o.y).unwrap();
        black_box(&o.y);
    };
    let t = interleaved(
        41,
        1000,
        &mut [
            &mut step_after,
            &mut step_before,
            &mut rhs,
            &mut outputs,
            &mut outputs_after,
            &mut outputs_before,
        ],
    );
    let (step_ns, step_before_ns, rhs_ns, outputs_ns) = (t[0], t[1], t[2], t[3]);
    let (set_get_ns, set_get_before_ns) = (t[4], t[5]);
    let dynamics = evaluations * rhs_ns;
    let rest = step_ns - dynamics - outputs_ns;
    println!(
        "{id:<8} one 1 ms fmi2DoStep through the C ABI (set tau, step, get q): {:6.2} µs \
         ({:.0}x real time)",
        step_ns / 1e3,
        1e6 / step_ns
    );
    if before.is_some() {
        println!(
            "{id:<8}   the same with the library of ROBOFMU_LIB_BEFORE:            {:6.2} µs",
            step_before_ns / 1e3
        );
        println!(
            "{id:<8}   set tau + get q, no step (one output evaluation): {:.2} µs, with \
             ROBOFMU_LIB_BEFORE {:.2} µs",
            set_get_ns / 1e3,
            set_get_before_ns / 1e3
        );
    }
    println!(
        "{id:<8}   = {evaluations:.2} RHS evaluations x {rhs_ns:.0} ns = {:.2} µs dynamics \
         + {:.2} µs outputs (one evaluation, for the GetReal) + {:.2} µs solver and FMI layer \
         ({:.0} % of the step outside the model)",
        dynamics / 1e3,
        outputs_ns / 1e3,
        rest / 1e3,
        100.0 * rest / step_ns
    );
}

/// One 1 ms fmi2DoStep through the C ABI of a generated FMU unzipped in `folder`: its own
/// binary, its resources/model.json found through fmuResourceLocation.
fn generated_do_step_row(folder: &std::path::Path) {
    let folder = folder
        .canonicalize()
        .unwrap_or_else(|e| panic!("{}: {e}", folder.display()));
    let manifest = folder.join("resources").join(MANIFEST);
    let bytes = std::fs::read(&manifest).unwrap_or_else(|e| panic!("{}: {e}", manifest.display()));
    let e = FmuEntry::from(
        generated::entry(&bytes).unwrap_or_else(|e| panic!("{}: {e}", manifest.display())),
    );
    let id = e.interface.model_identifier.clone();
    let binary = folder.join(format!("binaries/linux64/{id}.so"));
    let lib = unsafe { Library::new(&binary) }
        .unwrap_or_else(|err| panic!("{}: {err}", binary.display()));
    let n_joints = (1..)
        .take_while(|i| e.interface.value_reference(&format!("tau[{i}]")).is_some())
        .count();
    let path = folder.join("resources");
    let path = path.to_str().expect("UTF-8 path");
    // fmuResourceLocation is a file: URI (FMI 2.0 §2.1.6): escape what a URI path cannot hold.
    let mut uri = String::from("file://");
    for b in path.bytes() {
        if b.is_ascii_alphanumeric() || b"/-._~".contains(&b) {
            uri.push(b as char);
        } else {
            uri.push_str(&format!("%{b:02X}"));
        }
    }
    let mut stepper = Stepper::of_entry(&lib, &e, n_joints, Some(&uri));
    let t = interleaved(41, 1000, &mut [&mut || stepper.step()]);
    println!(
        "{id:<8} one 1 ms fmi2DoStep through the C ABI (set tau, step, get q; {n_joints} joints, \
         generated FMU): {:6.2} µs ({:.0}x real time)",
        t[0] / 1e3,
        1e6 / t[0]
    );
    drop(stepper);
    let mut me = Derivatives::new(&lib, &e, &uri);
    let t = interleaved(41, 1000, &mut [&mut || me.call()]);
    // The peer: the same robot's ABA in Pinocchio, measured by the script in the same run.
    let peer = std::env::var("ROBOFMU_PEER_ABA_NS")
        .ok()
        .and_then(|v| v.parse::<f64>().ok())
        .map_or(String::new(), |p| {
            format!(" = {:.2} x Pinocchio's ABA ({p:.1} ns)", t[0] / p)
        });
    println!(
        "{id:<8} one fmi2SetContinuousStates + fmi2GetDerivatives through the C ABI (Model \
         Exchange, {} states): {:7.1} ns{peer}",
        me.x.len(),
        t[0]
    );
}

/// A Model Exchange instance in continuous-time mode: each call sets the states (two states
/// in turn, so that every call evaluates) and gets the derivatives, as an ME solver does.
struct Derivatives {
    c: *mut c_void,
    set_states: unsafe extern "C" fn(*mut c_void, *const f64, usize) -> Status,
    get_derivatives: unsafe extern "C" fn(*mut c_void, *mut f64, usize) -> Status,
    free: unsafe extern "C" fn(*mut c_void),
    x: Vec<f64>,
    x_other: Vec<f64>,
    dx: Vec<f64>,
}

impl Derivatives {
    fn new(lib: &Library, e: &FmuEntry, resources: &str) -> Self {
        type Mode = unsafe extern "C" fn(*mut c_void) -> Status;
        type States = unsafe extern "C" fn(*mut c_void, *mut f64, usize) -> Status;
        unsafe {
            let exit: Mode = *lib.get(b"fmi2ExitInitializationMode").unwrap();
            let continuous: Mode = *lib.get(b"fmi2EnterContinuousTimeMode").unwrap();
            let get_states: States = *lib.get(b"fmi2GetContinuousStates").unwrap();
            let c = enter_initialization(lib, e, MODEL_EXCHANGE, Some(resources));
            assert_eq!(exit(c), 0);
            assert_eq!(continuous(c), 0);
            let n = e.interface.n_states;
            let mut x = vec![0.0; n];
            assert_eq!(get_states(c, x.as_mut_ptr(), n), 0);
            // The other state: every joint coordinate and rate moved (q, then qd, lead the state).
            let x_other = x
                .iter()
                .enumerate()
                .map(|(i, v)| v + 0.1 * qd0(i))
                .collect();
            Derivatives {
                c,
                set_states: *lib.get(b"fmi2SetContinuousStates").unwrap(),
                get_derivatives: *lib.get(b"fmi2GetDerivatives").unwrap(),
                free: *lib.get(b"fmi2FreeInstance").unwrap(),
                x,
                x_other,
                dx: vec![0.0; n],
            }
        }
    }

    fn call(&mut self) {
        std::mem::swap(&mut self.x, &mut self.x_other);
        unsafe {
            assert_eq!((self.set_states)(self.c, self.x.as_ptr(), self.x.len()), 0);
            let n = self.dx.len();
            assert_eq!((self.get_derivatives)(self.c, self.dx.as_mut_ptr(), n), 0);
        }
    }
}

impl Drop for Derivatives {
    fn drop(&mut self) {
        unsafe { (self.free)(self.c) }
    }
}

fn main() {
    // A generated FMU alone (packaging/bench-vs-pinocchio.sh): ROBOFMU_GENERATED_FMU names the
    // folder it is unzipped in.
    if let Ok(folder) = std::env::var("ROBOFMU_GENERATED_FMU") {
        generated_do_step_row(std::path::Path::new(&folder));
        return;
    }
    let rrr = rrr_arm(&RrrParams::default()).unwrap();
    let z = zoro1(&zoro1_default()).unwrap();
    dynamics_row("RRRArm", &rrr);
    dynamics_row("Zoro1", &z);
    let load = |path: &str| {
        unsafe { Library::new(path) }
            .unwrap_or_else(|e| panic!("{path}: {e} (cargo build --release --lib)"))
    };
    let path =
        std::env::var("ROBOFMU_LIB").unwrap_or_else(|_| "target/release/librobofmu.so".into());
    let lib = load(&path);
    // A second build (e.g. of an earlier commit) to compare doStep before/after in one run.
    let before = std::env::var("ROBOFMU_LIB_BEFORE").ok().map(|p| load(&p));
    do_step_rows::<RrrArm>("RRRArm", 3, &lib, before.as_ref());
    do_step_rows::<Zoro1>("Zoro1", 6, &lib, before.as_ref());
}
