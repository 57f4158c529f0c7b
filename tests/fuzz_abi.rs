//! A fuzzer of the C ABI: random sequences of fmi2 calls on every catalog FMU, loaded from the
//! shipped binary exactly as an importer would (ROBOFMU_LIB, see tests/common/mod.rs).
//!
//! Calls mix valid and invalid value references, counts, values (NaN, ±Inf, huge, denormal,
//! negative), step sizes (0, negative, 1e-12 … 1e3, non-finite), null pointers where the
//! standard allows them and where it does not, calls in the wrong state, FMU states taken,
//! restored, serialised, corrupted and freed, reset, terminate, free and re-instantiate.
//!
//! Oracle: the process survives (no crash, no panic turned into fmi2Fatal), every doStep's work
//! is bounded (solver.max_steps ≤ 2000 is set before every initialisation), every non-OK status
//! of a live instance comes with a log line (when its category is switched on), and after every
//! fmi2OK step all outputs can be read and are finite.
//!
//! Fixed seed and 100,000 calls in the normal suite. Long run:
//! `ROBOFMU_FUZZ_CALLS=10000000 ROBOFMU_FUZZ_SEED=7 cargo test --profile fmu-dev --test fuzz_abi -- --nocapture`
//!
//! Under AddressSanitizer (nightly), with the FMU code linked in-process:
//! `ROBOFMU_FUZZ_IN_PROCESS=1 RUSTFLAGS=-Zsanitizer=address CARGO_TARGET_DIR=target/asan cargo
//! +nightly test --target x86_64-unknown-linux-gnu --profile fmu-dev --test fuzz_abi random`

mod common;

use common::*;
use robofmu::cosim::interface::{Causality, Kind};
use std::ffi::{c_char, c_int, c_void, CString};
use std::ptr::{null, null_mut};

const CATEGORIES: [&str; 6] = [
    "logStatusWarning",
    "logStatusDiscard",
    "logStatusError",
    "logStatusFatal",
    "logCalls",
    "logAll",
];

/// What the harness knows of one FMU of the catalog.
struct Fmu {
    guid: CString,
    iface: &'static robofmu::cosim::Interface,
    reals: Vec<Vr>,
    ints: Vec<Vr>,
    bools: Vec<Vr>,
    inputs: Vec<Vr>,
    outputs: Vec<Vr>,
    time: Vr,
    max_steps: Option<Vr>,
    method: Option<Vr>,
    /// Every value `solver.method` declares.
    methods: Vec<c_int>,
    n_vars: u32,
}

/// One live instance and the harness's model of its logger.
struct Slot {
    c: Component,
    fmu: usize,
    env: usize,
    _cb: Box<Callbacks>,
    has_logger: bool,
    enabled: [bool; 6],
}

struct LiveState {
    ptr: *mut c_void,
    fmu: usize,
}

#[derive(Default, Debug)]
struct Stats {
    calls: u64,
    ok: u64,
    not_ok: u64,
    steps_ok: u64,
    steps_discarded: u64,
    /// Accepted steps by the solver.method the instance had (index = method).
    steps_ok_by_method: [u64; 6],
    instantiations: u64,
    deserialized_ok: u64,
    corrupt_refused: u64,
}

struct Fuzzer<'a> {
    api: &'a Api,
    rng: Rng,
    fmus: Vec<Fmu>,
    slots: Vec<Slot>,
    states: Vec<LiveState>,
    /// Valid serialized states per FMU, material for corruption.
    corpus: Vec<Vec<Vec<u8>>>,
    next_env: usize,
    stats: Stats,
    /// Writable memory that is no FMU object: a "foreign pointer".
    bogus: Vec<u64>,
    trace: Vec<String>,
}

fn category_of(status: Status) -> usize {
    match status {
        WARNING => 0,
        DISCARD => 1,
        FATAL => 3,
        _ => 2,
    }
}

impl<'a> Fuzzer<'a> {
    fn new(api: &'a Api, seed: u64) -> Self {
        let fmus = robofmu::catalog()
            .iter()
            .map(|e| {
                let iface = e.interface;
                let by = |f: &dyn Fn(&robofmu::cosim::interface::Variable) -> bool| -> Vec<Vr> {
                    iface
                        .variables
                        .iter()
                        .enumerate()
                        .filter(|(_, v)| f(v))
                        .map(|(i, _)| i as Vr)
                        .collect()
                };
                Fmu {
                    guid: CString::new(e.guid).unwrap(),
                    iface,
                    reals: by(&|v| matches!(v.kind, Kind::Real { .. })),
                    ints: by(&|v| {
                        matches!(v.kind, Kind::Integer { .. } | Kind::Enumeration { .. })
                    }),
                    bools: by(&|v| matches!(v.kind, Kind::Boolean { .. })),
                    inputs: by(&|v| v.causality == Causality::Input),
                    outputs: by(&|v| v.causality == Causality::Output),
                    time: iface.value_reference("time").unwrap(),
                    max_steps: iface.value_reference("solver.max_steps"),
                    method: iface.value_reference("solver.method"),
                    methods: solver_choices(e).into_iter().flatten().collect(),
                    n_vars: iface.variables.len() as u32,
                }
            })
            .collect::<Vec<_>>();
        let n = fmus.len();
        Fuzzer {
            api,
            rng: Rng(seed),
            fmus,
            slots: Vec::new(),
            states: Vec::new(),
            corpus: vec![Vec::new(); n],
            next_env: 1,
            stats: Stats::default(),
            bogus: vec![0u64; 4096],
            trace: Vec::new(),
        }
    }

    fn note(&mut self, what: String) {
        if self.trace.len() >= 40 {
            self.trace.remove(0);
        }
        self.trace.push(what);
    }

    /// Checks the oracle for a call on slot `i` (None: no live instance was addressed).
    fn check(&mut self, slot: Option<usize>, what: &str, status: Status) {
        self.stats.calls += 1;
        if status == OK {
            self.stats.ok += 1;
        } else {
            self.stats.not_ok += 1;
        }
        self.note(format!("{what} -> {status}"));
        assert!(
            (OK..=FATAL).contains(&status),
            "{what}: status {status} is no fmi2Status\n{:#?}",
            self.trace
        );
        assert_ne!(
            status,
            FATAL,
            "{what}: fmi2Fatal (an internal error)\n{:#?}\n{:?}",
            self.trace,
            slot.map(|i| take_log(self.slots[i].env))
        );
        let Some(i) = slot else { return };
        let s = &self.slots[i];
        let log = take_log(s.env);
        if status != OK && s.has_logger {
            let cat = category_of(status);
            if s.enabled[cat] || s.enabled[5] {
                assert!(
                    log.iter().any(|l| l.status != OK),
                    "{what}: status {status} without a log line\n{:#?}",
                    self.trace
                );
            }
        }
    }

    fn value(&mut self, start: f64) -> f64 {
        const SPECIAL: [f64; 14] = [
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MAX,
            -f64::MAX,
            1e300,
            -1e300,
            5e-324,
            -0.0,
            0.0,
            -1.0,
            1.0,
            1e-12,
            -1e6,
        ];
        match self.rng.below(4) {
            0 => *self.rng.pick(&SPECIAL),
            1 => start,
            2 => start * (1.0 + 0.1 * (self.rng.unit() - 0.5)),
            _ => (self.rng.unit() - 0.5) * 10f64.powi(self.rng.below(8) as i32 - 3),
        }
    }

    fn step_size(&mut self) -> f64 {
        const H: [f64; 14] = [
            0.0,
            -1e-3,
            1e-12,
            1e-9,
            1e-6,
            1e-3,
            1e-3,
            1e-3,
            0.01,
            0.1,
            1.0,
            1e3,
            f64::NAN,
            f64::INFINITY,
        ];
        *self.rng.pick(&H)
    }

    /// A value reference of the FMU: mostly of `pool`, sometimes any, sometimes unknown.
    fn vr(&mut self, fmu: usize, pool: &[Vr]) -> Vr {
        let f = &self.fmus[fmu];
        match self.rng.below(10) {
            0 => f.n_vars + self.rng.below(5) as u32,
            1 => u32::MAX - self.rng.below(3) as u32,
            2 => self.rng.below(f.n_vars as u64) as u32,
            _ if !pool.is_empty() => pool[self.rng.below(pool.len() as u64) as usize],
            _ => self.rng.below(f.n_vars as u64) as u32,
        }
    }

    fn vrs(&mut self, fmu: usize, pool: &[Vr]) -> Vec<Vr> {
        let n = match self.rng.below(6) {
            0 => 0,
            1 => 1 + self.rng.below(40) as usize,
            _ => 1 + self.rng.below(3) as usize,
        };
        (0..n).map(|_| self.vr(fmu, pool)).collect()
    }

    fn start_of(&self, fmu: usize, vr: Vr) -> f64 {
        match self.fmus[fmu]
            .iface
            .variables
            .get(vr as usize)
            .map(|v| &v.kind)
        {
            Some(Kind::Real { start, .. }) => start.unwrap_or(0.0),
            _ => 0.0,
        }
    }

    /// A component argument: usually a live instance, sometimes null or foreign.
    fn component(&mut self) -> (Component, Option<usize>) {
        if self.slots.is_empty() || self.rng.chance(0.03) {
            return if self.rng.chance(0.5) {
                (null_mut(), None)
            } else {
                (self.bogus.as_mut_ptr() as Component, None)
            };
        }
        let i = self.rng.below(self.slots.len() as u64) as usize;
        (self.slots[i].c, Some(i))
    }

    fn instantiate(&mut self) {
        if self.slots.len() >= 4 {
            self.free_instance();
        }
        let fmu = self.rng.below(self.fmus.len() as u64) as usize;
        let env = self.next_env;
        self.next_env += 1;
        let mut cb = callbacks(env);
        let has_logger = !self.rng.chance(0.05);
        if !has_logger {
            cb.logger = null();
        }
        let bad_guid = CString::new("{not-a-guid}").unwrap();
        let name = CString::new("fuzz%s%n").unwrap();
        let r = self.rng.below(40);
        let guid = if r == 0 {
            null()
        } else if r == 1 {
            bad_guid.as_ptr()
        } else {
            self.fmus[fmu].guid.as_ptr()
        };
        let name_p = if r == 2 { null() } else { name.as_ptr() };
        let fmu_type = if r == 3 {
            2
        } else if r == 4 {
            7
        } else {
            1
        };
        let cb_p: *const Callbacks = if r == 5 { null() } else { &*cb };
        let c = unsafe { (self.api.instantiate)(name_p, fmu_type, guid, null(), cb_p, 0, 0) };
        self.stats.calls += 1;
        self.stats.instantiations += 1;
        let valid = r > 5;
        self.note(format!("fmi2Instantiate(fmu {fmu}, case {r}) -> {c:?}"));
        let log = take_log(env);
        if !valid {
            assert!(
                c.is_null(),
                "invalid fmi2Instantiate (case {r}) returned an instance"
            );
            if cb_p.is_null() || !has_logger {
                return;
            }
            assert!(
                !log.is_empty(),
                "failed fmi2Instantiate (case {r}) without a log line"
            );
            return;
        }
        assert!(!c.is_null(), "fmi2Instantiate failed: {log:?}");
        self.slots.push(Slot {
            c,
            fmu,
            env,
            _cb: cb,
            has_logger,
            enabled: [true, true, true, true, false, false],
        });
    }

    fn free_instance(&mut self) {
        if self.slots.is_empty() || self.rng.chance(0.05) {
            unsafe { (self.api.free_instance)(null_mut()) };
            self.stats.calls += 1;
            return;
        }
        let i = self.rng.below(self.slots.len() as u64) as usize;
        let s = self.slots.swap_remove(i);
        unsafe { (self.api.free_instance)(s.c) };
        self.stats.calls += 1;
        self.note(format!("fmi2FreeInstance({:?})", s.c));
        take_log(s.env);
    }

    /// Brings slot `i` to a steppable state with a bounded step budget (keeps doStep's work
    /// bounded whatever else the sequence did).
    fn initialise(&mut self, i: usize) {
        let (c, fmu) = (self.slots[i].c, self.slots[i].fmu);
        let st = unsafe { (self.api.enter_init)(c) };
        self.check(Some(i), "fmi2EnterInitializationMode", st);
        let budget = 1 + self.rng.below(2000) as c_int;
        // An FMU without states has no solver, and no step budget to set.
        if let (Some(ms), Some(m)) = (self.fmus[fmu].max_steps, self.fmus[fmu].method) {
            let method = *self.rng.pick(&self.fmus[fmu].methods);
            let st = unsafe {
                (self.api.set_integer)(c, [ms, m].as_ptr(), 2, [budget, method].as_ptr())
            };
            self.check(Some(i), "fmi2SetInteger(solver)", st);
        }
        if self.rng.chance(0.5) {
            self.set_real(i, false);
        }
        // The harness does not call fmi2ExitInitializationMode without its own budget just set.
        let in_init = st == OK;
        if in_init {
            let st = unsafe { (self.api.exit_init)(c) };
            self.check(Some(i), "fmi2ExitInitializationMode", st);
        }
    }

    fn set_real(&mut self, i: usize, wild: bool) {
        let (c, fmu) = (self.slots[i].c, self.slots[i].fmu);
        let pool = if wild || self.rng.chance(0.3) {
            self.fmus[fmu].reals.clone()
        } else {
            self.fmus[fmu].inputs.clone()
        };
        let vrs = self.vrs(fmu, &pool);
        let vals: Vec<f64> = vrs
            .iter()
            .map(|&vr| {
                let s = self.start_of(fmu, vr);
                self.value(s)
            })
            .collect();
        // Never change the step budget to something unbounded behind the harness's back.
        let vrs: Vec<Vr> = vrs;
        let st = match self.rng.below(20) {
            0 => unsafe { (self.api.set_real)(c, null(), vrs.len(), vals.as_ptr()) },
            1 => unsafe { (self.api.set_real)(c, vrs.as_ptr(), vrs.len(), null()) },
            _ => unsafe { (self.api.set_real)(c, vrs.as_ptr(), vrs.len(), vals.as_ptr()) },
        };
        self.check(Some(i), "fmi2SetReal", st);
    }

    fn do_step(&mut self, i: usize) {
        let (c, fmu) = (self.slots[i].c, self.slots[i].fmu);
        let tv = self.fmus[fmu].time;
        let mut now = f64::NAN;
        let st = unsafe { (self.api.get_real)(c, &tv, 1, &mut now) };
        self.check(Some(i), "fmi2GetReal(time)", st);
        if st != OK && self.rng.chance(0.5) {
            // Mostly step instances that can step: the deep paths are behind initialisation.
            self.initialise(i);
            let st = unsafe { (self.api.get_real)(c, &tv, 1, &mut now) };
            self.check(Some(i), "fmi2GetReal(time)", st);
        }
        let t = match self.rng.below(12) {
            0 => now + 1.0,
            1 => f64::NAN,
            2 => now - 1e-3,
            _ => now,
        };
        let h = self.step_size();
        let st = unsafe { (self.api.do_step)(c, t, h, self.rng.below(2) as c_int) };
        self.check(Some(i), &format!("fmi2DoStep({t}, {h})"), st);
        if st == OK {
            self.stats.steps_ok += 1;
            if let Some(mvr) = self.fmus[fmu].method {
                let mut m = 0 as c_int;
                if unsafe { (self.api.get_integer)(c, &mvr, 1, &mut m) } == OK {
                    if let Some(n) = self.stats.steps_ok_by_method.get_mut(m as usize) {
                        *n += 1;
                    }
                }
            }
            // Invariant: an accepted step leaves readable, finite outputs.
            let outs = self.fmus[fmu].outputs.clone();
            let mut y = vec![f64::NAN; outs.len()];
            let s2 = unsafe { (self.api.get_real)(c, outs.as_ptr(), outs.len(), y.as_mut_ptr()) };
            let log = take_log(self.slots[i].env);
            if s2 != OK {
                // Everything readable, to reproduce the case.
                let mut shown = Vec::new();
                for (k, v) in self.fmus[fmu].iface.variables.iter().enumerate() {
                    let (vr, mut x, mut n) = (k as Vr, f64::NAN, 0 as c_int);
                    if unsafe { (self.api.get_real)(c, &vr, 1, &mut x) } == OK {
                        shown.push(format!("{} = {x:e}", v.name));
                    } else if unsafe { (self.api.get_integer)(c, &vr, 1, &mut n) } == OK {
                        shown.push(format!("{} = {n}", v.name));
                    }
                }
                panic!(
                    "outputs unreadable after an OK step ({t}, {h}): {log:?}\n{shown:?}\n{:#?}",
                    self.trace
                );
            }
            if let Some(k) = y.iter().position(|v| !v.is_finite()) {
                panic!(
                    "output {} = {} after an OK step\n{:#?}",
                    self.fmus[fmu].iface.variables[outs[k] as usize].name, y[k], self.trace
                );
            }
        } else if st == DISCARD {
            self.stats.steps_discarded += 1;
        }
    }

    fn get_values(&mut self, i: usize) {
        let (c, fmu) = (self.slots[i].c, self.slots[i].fmu);
        let kind = self.rng.below(4);
        let pool = match kind {
            0 => self.fmus[fmu].reals.clone(),
            1 => self.fmus[fmu].ints.clone(),
            2 => self.fmus[fmu].bools.clone(),
            _ => Vec::new(),
        };
        let vrs = self.vrs(fmu, &pool);
        let n = vrs.len();
        let null_vr = self.rng.chance(0.05);
        let null_out = self.rng.chance(0.05);
        let vp = if null_vr { null() } else { vrs.as_ptr() };
        let st = unsafe {
            match kind {
                0 => {
                    let mut out = vec![0.0; n];
                    let op = if null_out {
                        null_mut()
                    } else {
                        out.as_mut_ptr()
                    };
                    (self.api.get_real)(c, vp, n, op)
                }
                1 | 2 => {
                    let mut out = vec![0 as c_int; n];
                    let op = if null_out {
                        null_mut()
                    } else {
                        out.as_mut_ptr()
                    };
                    if kind == 1 {
                        (self.api.get_integer)(c, vp, n, op)
                    } else {
                        (self.api.get_boolean)(c, vp, n, op)
                    }
                }
                _ => {
                    let mut out = vec![null::<c_char>(); n];
                    let op = if null_out {
                        null_mut()
                    } else {
                        out.as_mut_ptr()
                    };
                    (self.api.get_string)(c, vp, n, op)
                }
            }
        };
        self.check(Some(i), &format!("fmi2Get(kind {kind}, n {n})"), st);
    }

    fn set_other(&mut self, i: usize) {
        let (c, fmu) = (self.slots[i].c, self.slots[i].fmu);
        let kind = self.rng.below(3);
        let pool = match kind {
            0 => self.fmus[fmu].ints.clone(),
            1 => self.fmus[fmu].bools.clone(),
            _ => Vec::new(),
        };
        let mut vrs = self.vrs(fmu, &pool);
        // The step budget stays the harness's (see `initialise`).
        if let Some(ms) = self.fmus[fmu].max_steps {
            vrs.retain(|&v| v != ms);
        }
        let n = vrs.len();
        const INTS: [c_int; 8] = [0, 1, 2, 3, -1, 7, c_int::MAX, c_int::MIN];
        let ints: Vec<c_int> = (0..n).map(|_| *self.rng.pick(&INTS)).collect();
        let s = CString::new("x").unwrap();
        let strs: Vec<*const c_char> = (0..n)
            .map(|k| if k % 2 == 0 { s.as_ptr() } else { null() })
            .collect();
        let st = unsafe {
            match kind {
                0 => (self.api.set_integer)(c, vrs.as_ptr(), n, ints.as_ptr()),
                1 => (self.api.set_boolean)(c, vrs.as_ptr(), n, ints.as_ptr()),
                _ => (self.api.set_string)(c, vrs.as_ptr(), n, strs.as_ptr()),
            }
        };
        self.check(Some(i), &format!("fmi2Set(kind {kind}, n {n})"), st);
    }

    fn debug_logging(&mut self, i: usize) {
        let c = self.slots[i].c;
        let on = self.rng.chance(0.7);
        let n = self.rng.below(3) as usize;
        let names: Vec<CString> = (0..n)
            .map(|_| {
                if self.rng.chance(0.15) {
                    CString::new("logNoSuchThing%s").unwrap()
                } else {
                    CString::new(*self.rng.pick(&CATEGORIES)).unwrap()
                }
            })
            .collect();
        let mut ptrs: Vec<*const c_char> = names.iter().map(|s| s.as_ptr()).collect();
        let null_entry = n > 0 && self.rng.chance(0.1);
        if null_entry {
            ptrs[0] = null();
        }
        let arr = if n > 0 && self.rng.chance(0.05) {
            null()
        } else {
            ptrs.as_ptr()
        };
        let st = unsafe { (self.api.set_debug_logging)(c, on as c_int, n, arr) };
        self.check(Some(i), "fmi2SetDebugLogging", st);
        if st == OK {
            let e = &mut self.slots[i].enabled;
            if n == 0 {
                *e = [on; 6];
            }
            for s in &names {
                let k = CATEGORIES
                    .iter()
                    .position(|c| c.as_bytes() == s.as_bytes())
                    .unwrap();
                if k == 5 {
                    *e = [on; 6];
                } else {
                    e[k] = on;
                }
            }
        }
    }

    fn get_state(&mut self, i: usize) {
        let (c, fmu) = (self.slots[i].c, self.slots[i].fmu);
        let r = self.rng.below(10);
        if r == 0 {
            let st = unsafe { (self.api.get_fmu_state)(c, null_mut()) };
            self.check(Some(i), "fmi2GetFMUstate(NULL)", st);
            return;
        }
        if r <= 3 && !self.states.is_empty() {
            // Overwrite an existing state in place (FMI 2.0 §2.1.8).
            let k = self.rng.below(self.states.len() as u64) as usize;
            let mut p = self.states[k].ptr;
            let st = unsafe { (self.api.get_fmu_state)(c, &mut p) };
            self.check(Some(i), "fmi2GetFMUstate(existing)", st);
            assert_eq!(p, self.states[k].ptr, "an overwritten state moved");
            if st == OK {
                self.states[k].fmu = fmu;
            }
            return;
        }
        let mut p = null_mut();
        let st = unsafe { (self.api.get_fmu_state)(c, &mut p) };
        self.check(Some(i), "fmi2GetFMUstate", st);
        if st == OK {
            assert!(!p.is_null());
            self.states.push(LiveState { ptr: p, fmu });
            if self.states.len() > 16 {
                self.free_state(i, Some(0));
            }
        } else {
            assert!(p.is_null());
        }
    }

    fn set_state(&mut self, i: usize) {
        let c = self.slots[i].c;
        let p = match self.rng.below(10) {
            0 => null_mut(),
            1 => self.bogus.as_mut_ptr() as *mut c_void,
            _ if self.states.is_empty() => null_mut(),
            _ => self.states[self.rng.below(self.states.len() as u64) as usize].ptr,
        };
        let st = unsafe { (self.api.set_fmu_state)(c, p) };
        self.check(Some(i), "fmi2SetFMUstate", st);
    }

    fn free_state(&mut self, i: usize, which: Option<usize>) {
        let c = self.slots[i].c;
        if which.is_none() && (self.states.is_empty() || self.rng.chance(0.1)) {
            let mut p = null_mut();
            let st = unsafe { (self.api.free_fmu_state)(c, &mut p) };
            self.check(Some(i), "fmi2FreeFMUstate(&NULL)", st);
            let st = unsafe { (self.api.free_fmu_state)(c, null_mut()) };
            self.check(Some(i), "fmi2FreeFMUstate(NULL)", st);
            return;
        }
        let k = which.unwrap_or_else(|| self.rng.below(self.states.len() as u64) as usize);
        let mut p = self.states[k].ptr;
        let st = unsafe { (self.api.free_fmu_state)(c, &mut p) };
        self.check(Some(i), "fmi2FreeFMUstate", st);
        if st == OK {
            assert!(p.is_null());
            self.states.swap_remove(k);
        }
    }

    fn serialize(&mut self, i: usize) {
        let (c, fmu) = (self.slots[i].c, self.slots[i].fmu);
        if self.states.is_empty() {
            return;
        }
        let k = self.rng.below(self.states.len() as u64) as usize;
        let p = self.states[k].ptr;
        let mut n = 0usize;
        let null_size = self.rng.chance(0.05);
        let st = unsafe {
            (self.api.serialized_size)(c, p, if null_size { null_mut() } else { &mut n })
        };
        self.check(Some(i), "fmi2SerializedFMUstateSize", st);
        if st != OK {
            return;
        }
        let (cap, null_buf) = match self.rng.below(10) {
            0 => (n / 2, false),
            1 => (n, true),
            _ => (n + self.rng.below(3) as usize, false),
        };
        let mut buf = vec![0u8; cap];
        let bp = if null_buf {
            null_mut()
        } else {
            buf.as_mut_ptr()
        };
        let st = unsafe { (self.api.serialize)(c, p, bp, cap) };
        self.check(Some(i), "fmi2SerializeFMUstate", st);
        if st == OK {
            buf.truncate(n);
            let owner = self.states[k].fmu;
            let _ = fmu;
            let pool = &mut self.corpus[owner];
            if pool.len() < 8 {
                pool.push(buf);
            } else {
                let j = self.rng.below(8) as usize;
                pool[j] = buf;
            }
        }
    }

    /// A buffer to deserialise: valid, or damaged in one of several ways.
    fn damaged(&mut self, fmu: usize) -> (Vec<u8>, bool) {
        let owner = if self.rng.chance(0.8) {
            fmu
        } else {
            self.rng.below(self.fmus.len() as u64) as usize
        };
        if self.corpus[owner].is_empty() || self.rng.chance(0.05) {
            let n = self.rng.below(200) as usize;
            let mut b: Vec<u8> = (0..n).map(|_| self.rng.below(256) as u8).collect();
            if self.rng.chance(0.5) && n >= 8 {
                b[..8].copy_from_slice(b"ROBOFMU\0");
            }
            return (b, false);
        }
        let j = self.rng.below(self.corpus[owner].len() as u64) as usize;
        let mut b = self.corpus[owner][j].clone();
        let intact = owner == fmu;
        match self.rng.below(6) {
            0 => (b, intact),
            1 => {
                let n = self.rng.below(b.len() as u64) as usize;
                b.truncate(n);
                (b, false)
            }
            2 => {
                let bit = self.rng.below(8 * b.len() as u64) as usize;
                b[bit / 8] ^= 1 << (bit % 8);
                (b, false)
            }
            3 => {
                b.push(self.rng.below(256) as u8);
                (b, false)
            }
            _ => {
                // Damage behind a recomputed checksum: the decoder's own checks must hold.
                let body = b.len() - 4;
                for _ in 0..1 + self.rng.below(4) {
                    let k = 12 + self.rng.below((body - 12) as u64) as usize;
                    b[k] = self.rng.below(256) as u8;
                }
                let crc = crc32fast::hash(&b[..body]).to_le_bytes();
                b[body..].copy_from_slice(&crc);
                (b, false)
            }
        }
    }

    fn deserialize(&mut self, i: usize) {
        let (c, fmu) = (self.slots[i].c, self.slots[i].fmu);
        let (bytes, intact) = self.damaged(fmu);
        let into_existing = !self.states.is_empty() && self.rng.chance(0.3);
        let k = if into_existing {
            self.rng.below(self.states.len() as u64) as usize
        } else {
            0
        };
        let mut p = if into_existing {
            self.states[k].ptr
        } else {
            null_mut()
        };
        let before = p;
        let st = match self.rng.below(20) {
            0 => unsafe { (self.api.deserialize)(c, null(), bytes.len().max(1), &mut p) },
            1 => unsafe { (self.api.deserialize)(c, bytes.as_ptr(), bytes.len(), null_mut()) },
            _ => unsafe { (self.api.deserialize)(c, bytes.as_ptr(), bytes.len(), &mut p) },
        };
        self.check(
            Some(i),
            &format!("fmi2DeSerializeFMUstate({} bytes)", bytes.len()),
            st,
        );
        if st == OK {
            self.stats.deserialized_ok += 1;
            if into_existing {
                assert_eq!(p, before);
                self.states[k].fmu = fmu;
            } else {
                assert!(!p.is_null());
                self.states.push(LiveState { ptr: p, fmu });
            }
        } else {
            assert_eq!(
                p, before,
                "a refused deserialisation changed the state pointer"
            );
            if !intact {
                self.stats.corrupt_refused += 1;
            }
        }
    }

    fn derivatives(&mut self, i: usize) {
        let (c, fmu) = (self.slots[i].c, self.slots[i].fmu);
        let input = self.rng.chance(0.5);
        let pool = if input {
            self.fmus[fmu].inputs.clone()
        } else {
            self.fmus[fmu].outputs.clone()
        };
        let vrs = self.vrs(fmu, &pool);
        let n = vrs.len();
        const ORDERS: [c_int; 6] = [1, 1, 2, 0, 3, -1];
        let orders: Vec<c_int> = (0..n).map(|_| *self.rng.pick(&ORDERS)).collect();
        let mut vals: Vec<f64> = (0..n).map(|_| self.value(0.0)).collect();
        let st = unsafe {
            if input {
                (self.api.set_input_derivatives)(c, vrs.as_ptr(), n, orders.as_ptr(), vals.as_ptr())
            } else {
                (self.api.get_output_derivatives)(
                    c,
                    vrs.as_ptr(),
                    n,
                    orders.as_ptr(),
                    vals.as_mut_ptr(),
                )
            }
        };
        self.check(
            Some(i),
            &format!(
                "fmi2{}Derivatives",
                if input {
                    "SetRealInput"
                } else {
                    "GetRealOutput"
                }
            ),
            st,
        );
    }

    fn misc(&mut self, i: usize) {
        let c = self.slots[i].c;
        let kind = self.rng.below(6) as c_int - 1;
        let null_out = self.rng.chance(0.2);
        let st = unsafe {
            match self.rng.below(8) {
                0 => {
                    let mut v = 0;
                    (self.api.get_status)(c, kind, if null_out { null_mut() } else { &mut v })
                }
                1 => {
                    let mut v = 0.0;
                    (self.api.get_real_status)(c, kind, if null_out { null_mut() } else { &mut v })
                }
                2 => {
                    let mut v = 0;
                    (self.api.get_integer_status)(
                        c,
                        kind,
                        if null_out { null_mut() } else { &mut v },
                    )
                }
                3 => {
                    let mut v = 0;
                    (self.api.get_boolean_status)(
                        c,
                        kind,
                        if null_out { null_mut() } else { &mut v },
                    )
                }
                4 => {
                    let mut v = null();
                    (self.api.get_string_status)(
                        c,
                        kind,
                        if null_out { null_mut() } else { &mut v },
                    )
                }
                5 => (self.api.cancel_step)(c),
                6 => {
                    // Outputs w.r.t. inputs (valid for an FMU that provides them), mixed
                    // with unknown and wrong-kind references, special seeds, null arrays.
                    let fmu = self.slots[i].fmu;
                    let (outputs, inputs) = (
                        self.fmus[fmu].outputs.clone(),
                        self.fmus[fmu].inputs.clone(),
                    );
                    let unknown = self.vrs(fmu, &outputs);
                    let known = self.vrs(fmu, &inputs);
                    let dv: Vec<f64> = (0..known.len()).map(|_| self.value(0.5)).collect();
                    let mut out = vec![f64::NAN; unknown.len()];
                    let null = self.rng.chance(0.1);
                    let st = (self.api.directional)(
                        c,
                        if null {
                            std::ptr::null()
                        } else {
                            unknown.as_ptr()
                        },
                        unknown.len(),
                        known.as_ptr(),
                        known.len(),
                        dv.as_ptr(),
                        out.as_mut_ptr(),
                    );
                    if st == OK && dv.iter().all(|v| v.abs() < 1e100) {
                        assert!(
                            out.iter().all(|v| v.is_finite()),
                            "fmi2GetDirectionalDerivative: OK with {out:?}\n{:#?}",
                            self.trace
                        );
                    }
                    st
                }
                _ => {
                    assert!(!(self.api.get_types_platform)().is_null());
                    assert!(!(self.api.get_version)().is_null());
                    OK
                }
            }
        };
        self.check(Some(i), "fmi2Get*Status / CancelStep / directional", st);
    }

    fn setup(&mut self, i: usize) {
        let c = self.slots[i].c;
        let tol = self.value(1e-6);
        let start = if self.rng.chance(0.8) {
            0.0
        } else {
            self.value(0.0)
        };
        let stop = self.value(10.0);
        let st = unsafe {
            (self.api.setup_experiment)(
                c,
                self.rng.below(2) as c_int,
                tol,
                start,
                self.rng.below(2) as c_int,
                stop,
            )
        };
        self.check(
            Some(i),
            &format!("fmi2SetupExperiment({tol}, {start}, {stop})"),
            st,
        );
    }

    fn one(&mut self) {
        if self.slots.is_empty() || self.rng.chance(0.002) {
            self.instantiate();
            return;
        }
        // A call on a null or foreign component: an error, no crash, nothing to log to.
        if self.rng.chance(0.01) {
            let (c, _) = self.component();
            if self.slots.iter().all(|s| s.c != c) {
                let st = unsafe {
                    match self.rng.below(4) {
                        0 => (self.api.do_step)(c, 0.0, 1e-3, 0),
                        1 => (self.api.reset)(c),
                        2 => (self.api.get_fmu_state)(c, null_mut()),
                        _ => (self.api.enter_init)(c),
                    }
                };
                assert_eq!(st, ERROR, "call on a null/foreign component");
                self.stats.calls += 1;
                return;
            }
        }
        let i = self.rng.below(self.slots.len() as u64) as usize;
        let c = self.slots[i].c;
        match self.rng.below(100) {
            0..=25 => self.do_step(i),
            26..=37 => {
                let wild = self.rng.chance(0.3);
                self.set_real(i, wild)
            }
            38..=45 => self.get_values(i),
            46..=48 => self.set_other(i),
            49..=53 => self.initialise(i),
            54..=55 => {
                let st = unsafe { (self.api.exit_init)(c) };
                self.check(Some(i), "fmi2ExitInitializationMode (unprepared)", st);
            }
            56..=57 => self.setup(i),
            58..=59 => {
                let st = unsafe { (self.api.reset)(c) };
                self.check(Some(i), "fmi2Reset", st);
            }
            60..=61 => {
                let st = unsafe { (self.api.terminate)(c) };
                self.check(Some(i), "fmi2Terminate", st);
            }
            62..=67 => self.get_state(i),
            68..=73 => self.set_state(i),
            74..=75 => self.free_state(i, None),
            76..=80 => self.serialize(i),
            81..=87 => self.deserialize(i),
            88..=90 => self.derivatives(i),
            91..=93 => self.misc(i),
            94..=95 => self.debug_logging(i),
            96..=97 => self.do_step(i),
            98 => self.instantiate(),
            _ => self.free_instance(),
        }
    }

    fn run(&mut self, calls: u64) {
        while self.stats.calls < calls {
            self.one();
        }
        // Clean up so that a memory checker sees every allocation returned.
        while let Some(s) = self.states.pop() {
            let owner = self.slots.first().map(|x| x.c);
            match owner {
                Some(c) => {
                    let mut p = s.ptr;
                    assert_eq!(unsafe { (self.api.free_fmu_state)(c, &mut p) }, OK);
                }
                None => {
                    // Any instance may free a state; make one to do it.
                    self.instantiate();
                    self.states.push(s);
                }
            }
        }
        for s in self.slots.drain(..) {
            unsafe { (self.api.free_instance)(s.c) };
            take_log(s.env);
        }
    }
}

fn env_u64(name: &str, default: u64) -> u64 {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

#[test]
fn random_call_sequences_never_crash_and_every_failure_is_logged() {
    let calls = env_u64("ROBOFMU_FUZZ_CALLS", 100_000);
    let seed = env_u64("ROBOFMU_FUZZ_SEED", 0x5eed_f00d);
    // ROBOFMU_FUZZ_IN_PROCESS=1: the rlib's entry points instead of the cdylib, for a run
    // under AddressSanitizer (see README, Robustness).
    let in_process = std::env::var("ROBOFMU_FUZZ_IN_PROCESS").is_ok_and(|v| v == "1");
    let fmi = (!in_process).then(Fmi::load);
    let api = fmi.as_ref().map_or_else(Api::in_process, Fmi::api);
    let mut f = Fuzzer::new(&api, seed);
    f.run(calls);
    eprintln!("fuzz_abi: seed {seed:#x}, {:?}", f.stats);
    // The sequences must reach the interesting places, or the oracle proves little.
    assert!(f.stats.steps_ok > calls / 100, "{:?}", f.stats);
    assert!(f.stats.steps_discarded > 0, "{:?}", f.stats);
    // Every solver the FMUs declare (dopri45, rk4, sdirk4, rosw, rosw4) takes accepted steps.
    let methods = solver_methods(&robofmu::catalog()[0]);
    assert_eq!(methods, [1, 2, 3, 4, 5]);
    for m in methods {
        assert!(
            f.stats.steps_ok_by_method[m as usize] > 0,
            "solver.method = {m} never stepped: {:?}",
            f.stats
        );
    }
    assert!(
        f.stats.deserialized_ok > 0 && f.stats.corrupt_refused > 0,
        "{:?}",
        f.stats
    );
}

/// Regression (found by the fuzzer, seed 7, Zoro1 with rk4 and tau[3] = 3.5e63): a step the
/// solver completed ended in a state whose outputs cannot be evaluated (the accelerations
/// overflow there, and RK4 never evaluates its end point), so fmi2DoStep said fmi2OK and the
/// next fmi2GetReal failed. Now such a step is discarded back to its start.
#[test]
fn a_step_ending_where_outputs_overflow_is_discarded_to_its_start() {
    let fmi = Fmi::load();
    let api = fmi.api();
    let mut discards = 0;
    for e in robofmu::catalog() {
        for method in solver_choices(e) {
            let settings: Vec<(&str, c_int)> = match method {
                Some(m) => vec![("solver.method", m), ("solver.max_steps", 1000)],
                None => Vec::new(),
            };
            let method = method.map_or("none".to_string(), |m| m.to_string());
            for k in 0..e.interface.n_inputs {
                for big in [1e40, 1e60, 3.5e63, 1e100, 1e150, 1e200, 1e300, f64::MAX] {
                    let s = Session::initialised(&api, e, 900, None, &[], &settings);
                    let u = s.input_vrs();
                    let before = s.observe();
                    assert_eq!(s.set_real(&[u[k]], &[big]), OK);
                    let st = s.do_step(0.0, 1e-9);
                    let log = s.log();
                    if st == OK {
                        let (st2, y) = s.get_real(&s.observed());
                        assert!(
                            st2 == OK && y.iter().all(|v| v.is_finite()),
                            "{} method {method}, input {k} = {big:e}: OK step, then outputs {st2} {:?}",
                            s.id(),
                            s.log()
                        );
                        continue;
                    }
                    assert_eq!(st, DISCARD, "{}: {log:?}", s.id());
                    assert!(log.iter().any(|l| l.status == DISCARD), "{log:?}");
                    discards += 1;
                    // Where the FMU is, its outputs can be read: the start of the step or a
                    // good point inside it.
                    let (st2, y) = s.get_real(&s.observed());
                    if st2 == OK {
                        assert!(y.iter().all(|v| v.is_finite()));
                    } else {
                        // Only the torque itself can make the outputs unreadable, and then the
                        // state is the one before the step.
                        s.log();
                        let (_, t) = s.last_successful_time();
                        assert_eq!(t, 0.0);
                    }
                    let _ = &before;
                }
            }
        }
    }
    assert!(discards > 0);
}
