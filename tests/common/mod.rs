//! A minimal FMI 2.0 importer for the tests: loads the cdylib with libloading exactly as a
//! master would, and records every log message.
#![allow(dead_code, non_camel_case_types, clippy::missing_safety_doc)]

use libloading::{Library, Symbol};
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::PathBuf;
use std::sync::Mutex;

pub type Component = *mut c_void;
pub type Status = c_int;
pub const OK: Status = 0;
pub const WARNING: Status = 1;
pub const DISCARD: Status = 2;
pub const ERROR: Status = 3;
pub const FATAL: Status = 4;

/// One log message as the importer received it.
#[derive(Debug, Clone)]
pub struct LogLine {
    pub env: usize,
    pub instance: String,
    pub status: Status,
    pub category: String,
    pub message: String,
}

pub static LOG: Mutex<Vec<LogLine>> = Mutex::new(Vec::new());

/// The logger. FMI's logger is variadic; stable Rust cannot define a variadic function, so
/// this takes the one argument our FMUs pass with the "%s" format. On x86-64 System V a
/// variadic call passes it in the same register, so this is ABI-compatible for that use.
/// It checks the format, so a message sent as the format itself would be caught.
unsafe extern "C" fn logger(
    env: *mut c_void,
    instance: *const c_char,
    status: Status,
    category: *const c_char,
    format: *const c_char,
    arg: *const c_char,
) {
    let s = |p: *const c_char| {
        if p.is_null() {
            String::from("<null>")
        } else {
            CStr::from_ptr(p).to_string_lossy().into_owned()
        }
    };
    let fmt = s(format);
    let message = if fmt == "%s" {
        s(arg)
    } else {
        format!("<format was not %s: {fmt}>")
    };
    LOG.lock().unwrap().push(LogLine {
        env: env as usize,
        instance: s(instance),
        status,
        category: s(category),
        message,
    });
}

#[repr(C)]
pub struct Callbacks {
    pub logger: *const c_void,
    pub allocate: *const c_void,
    pub free: *const c_void,
    pub step_finished: *const c_void,
    pub env: *mut c_void,
}

unsafe extern "C" fn allocate(n: usize, size: usize) -> *mut c_void {
    libc_calloc(n, size)
}
unsafe extern "C" fn free(p: *mut c_void) {
    libc_free(p)
}
extern "C" {
    #[link_name = "calloc"]
    fn libc_calloc(n: usize, size: usize) -> *mut c_void;
    #[link_name = "free"]
    fn libc_free(p: *mut c_void);
}

pub fn callbacks(env: usize) -> Box<Callbacks> {
    Box::new(Callbacks {
        logger: logger as *const c_void,
        allocate: allocate as *const c_void,
        free: free as *const c_void,
        step_finished: std::ptr::null(),
        env: env as *mut c_void,
    })
}

/// Where the FMU binary is: $ROBOFMU_LIB, else next to the test executable's profile dir.
pub fn library_path() -> PathBuf {
    if let Ok(p) = std::env::var("ROBOFMU_LIB") {
        return PathBuf::from(p);
    }
    let exe = std::env::current_exe().unwrap();
    let dir = exe.parent().unwrap().parent().unwrap();
    dir.join("librobofmu.so")
}

pub type Instantiate = unsafe extern "C" fn(
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const Callbacks,
    c_int,
    c_int,
) -> Component;

pub struct Fmi {
    pub lib: Library,
}

macro_rules! sym {
    ($self:ident, $name:literal, $t:ty) => {{
        let s: Symbol<$t> = unsafe { $self.lib.get($name.as_bytes()) }
            .unwrap_or_else(|e| panic!("missing symbol {}: {e}", $name));
        *s
    }};
}

pub type Vr = u32;

impl Fmi {
    pub fn load() -> Fmi {
        let p = library_path();
        let lib = unsafe { Library::new(&p) }.unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        Fmi { lib }
    }

    pub fn has(&self, name: &str) -> bool {
        unsafe { self.lib.get::<*const c_void>(name.as_bytes()).is_ok() }
    }

    pub fn instantiate(
        &self,
        name: &str,
        fmu_type: c_int,
        guid: &str,
        resources: Option<&str>,
        cb: &Callbacks,
    ) -> Component {
        let f = sym!(self, "fmi2Instantiate", Instantiate);
        let n = CString::new(name).unwrap();
        let g = CString::new(guid).unwrap();
        let r = resources.map(|s| CString::new(s).unwrap());
        unsafe {
            f(
                n.as_ptr(),
                fmu_type,
                g.as_ptr(),
                r.as_ref().map_or(std::ptr::null(), |s| s.as_ptr()),
                cb,
                0,
                0,
            )
        }
    }

    pub fn free_instance(&self, c: Component) {
        let f = sym!(self, "fmi2FreeInstance", unsafe extern "C" fn(Component));
        unsafe { f(c) }
    }

    pub fn setup(&self, c: Component, tol: Option<f64>, start: f64) -> Status {
        let f = sym!(
            self,
            "fmi2SetupExperiment",
            unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> Status
        );
        unsafe { f(c, tol.is_some() as c_int, tol.unwrap_or(0.0), start, 0, 0.0) }
    }

    pub fn call0(&self, name: &str, c: Component) -> Status {
        let f: Symbol<unsafe extern "C" fn(Component) -> Status> =
            unsafe { self.lib.get(name.as_bytes()) }.unwrap();
        unsafe { f(c) }
    }

    pub fn enter_init(&self, c: Component) -> Status {
        self.call0("fmi2EnterInitializationMode", c)
    }
    pub fn exit_init(&self, c: Component) -> Status {
        self.call0("fmi2ExitInitializationMode", c)
    }
    pub fn terminate(&self, c: Component) -> Status {
        self.call0("fmi2Terminate", c)
    }
    pub fn reset(&self, c: Component) -> Status {
        self.call0("fmi2Reset", c)
    }

    pub fn set_real(&self, c: Component, vr: &[Vr], v: &[f64]) -> Status {
        let f = sym!(
            self,
            "fmi2SetReal",
            unsafe extern "C" fn(Component, *const Vr, usize, *const f64) -> Status
        );
        unsafe { f(c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }

    pub fn get_real(&self, c: Component, vr: &[Vr]) -> (Status, Vec<f64>) {
        let f = sym!(
            self,
            "fmi2GetReal",
            unsafe extern "C" fn(Component, *const Vr, usize, *mut f64) -> Status
        );
        let mut out = vec![f64::NAN; vr.len()];
        let s = unsafe { f(c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        (s, out)
    }

    pub fn get_real_raw(&self, c: Component, vr: *const Vr, n: usize, out: *mut f64) -> Status {
        let f = sym!(
            self,
            "fmi2GetReal",
            unsafe extern "C" fn(Component, *const Vr, usize, *mut f64) -> Status
        );
        unsafe { f(c, vr, n, out) }
    }

    pub fn set_integer(&self, c: Component, vr: &[Vr], v: &[c_int]) -> Status {
        let f = sym!(
            self,
            "fmi2SetInteger",
            unsafe extern "C" fn(Component, *const Vr, usize, *const c_int) -> Status
        );
        unsafe { f(c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }

    pub fn do_step(&self, c: Component, t: f64, h: f64) -> Status {
        let f = sym!(
            self,
            "fmi2DoStep",
            unsafe extern "C" fn(Component, f64, f64, c_int) -> Status
        );
        unsafe { f(c, t, h, 1) }
    }

    pub fn set_debug_logging(&self, c: Component, on: bool, cats: &[&str]) -> Status {
        let f = sym!(
            self,
            "fmi2SetDebugLogging",
            unsafe extern "C" fn(Component, c_int, usize, *const *const c_char) -> Status
        );
        let owned: Vec<CString> = cats.iter().map(|s| CString::new(*s).unwrap()).collect();
        let ptrs: Vec<*const c_char> = owned.iter().map(|s| s.as_ptr()).collect();
        unsafe { f(c, on as c_int, ptrs.len(), ptrs.as_ptr()) }
    }

    pub fn get_state(&self, c: Component, s: &mut *mut c_void) -> Status {
        let f = sym!(
            self,
            "fmi2GetFMUstate",
            unsafe extern "C" fn(Component, *mut *mut c_void) -> Status
        );
        unsafe { f(c, s) }
    }

    pub fn set_state(&self, c: Component, s: *mut c_void) -> Status {
        let f = sym!(
            self,
            "fmi2SetFMUstate",
            unsafe extern "C" fn(Component, *mut c_void) -> Status
        );
        unsafe { f(c, s) }
    }

    pub fn free_state(&self, c: Component, s: &mut *mut c_void) -> Status {
        let f = sym!(
            self,
            "fmi2FreeFMUstate",
            unsafe extern "C" fn(Component, *mut *mut c_void) -> Status
        );
        unsafe { f(c, s) }
    }

    pub fn serialize(&self, c: Component, s: *mut c_void) -> (Status, Vec<u8>) {
        let size = sym!(
            self,
            "fmi2SerializedFMUstateSize",
            unsafe extern "C" fn(Component, *mut c_void, *mut usize) -> Status
        );
        let ser = sym!(
            self,
            "fmi2SerializeFMUstate",
            unsafe extern "C" fn(Component, *mut c_void, *mut u8, usize) -> Status
        );
        let mut n = 0usize;
        let st = unsafe { size(c, s, &mut n) };
        if st != OK {
            return (st, vec![]);
        }
        let mut buf = vec![0u8; n];
        let st = unsafe { ser(c, s, buf.as_mut_ptr(), n) };
        (st, buf)
    }

    pub fn deserialize(&self, c: Component, bytes: &[u8], s: &mut *mut c_void) -> Status {
        let f = sym!(
            self,
            "fmi2DeSerializeFMUstate",
            unsafe extern "C" fn(Component, *const u8, usize, *mut *mut c_void) -> Status
        );
        unsafe { f(c, bytes.as_ptr(), bytes.len(), s) }
    }

    pub fn last_successful_time(&self, c: Component) -> (Status, f64) {
        let f = sym!(
            self,
            "fmi2GetRealStatus",
            unsafe extern "C" fn(Component, c_int, *mut f64) -> Status
        );
        let mut t = f64::NAN;
        let s = unsafe { f(c, 2, &mut t) };
        (s, t)
    }
}

/// GUID and value references from the catalog this test binary links (the same code the
/// cdylib was built from).
pub struct Model {
    pub guid: String,
    pub iface: &'static robofmu::cosim::Interface,
}

impl Model {
    pub fn get(id: &str) -> Model {
        let e = robofmu::catalog()
            .iter()
            .find(|e| e.interface.model_identifier == id)
            .unwrap_or_else(|| panic!("no FMU {id}"));
        Model {
            guid: e.guid.to_string(),
            iface: e.interface,
        }
    }
    pub fn vr(&self, name: &str) -> Vr {
        self.iface
            .value_reference(name)
            .unwrap_or_else(|| panic!("no variable {name}"))
    }
    pub fn vrs(&self, names: &[&str]) -> Vec<Vr> {
        names.iter().map(|n| self.vr(n)).collect()
    }
}

/// Messages logged with environment `env` since the last call, removed from the log.
pub fn take_log(env: usize) -> Vec<LogLine> {
    let mut log = LOG.lock().unwrap();
    let (mine, rest): (Vec<_>, Vec<_>) = log.drain(..).partition(|l| l.env == env);
    *log = rest;
    mine
}

/// Every FMI 2.0 Co-Simulation entry point as a raw function pointer, resolved once (the
/// fuzzer makes millions of calls; a symbol lookup per call would dominate).
pub struct Api {
    pub get_types_platform: unsafe extern "C" fn() -> *const c_char,
    pub get_version: unsafe extern "C" fn() -> *const c_char,
    pub set_debug_logging:
        unsafe extern "C" fn(Component, c_int, usize, *const *const c_char) -> Status,
    pub instantiate: Instantiate,
    pub free_instance: unsafe extern "C" fn(Component),
    pub setup_experiment: unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> Status,
    pub enter_init: unsafe extern "C" fn(Component) -> Status,
    pub exit_init: unsafe extern "C" fn(Component) -> Status,
    pub terminate: unsafe extern "C" fn(Component) -> Status,
    pub reset: unsafe extern "C" fn(Component) -> Status,
    pub get_real: unsafe extern "C" fn(Component, *const Vr, usize, *mut f64) -> Status,
    pub get_integer: unsafe extern "C" fn(Component, *const Vr, usize, *mut c_int) -> Status,
    pub get_boolean: unsafe extern "C" fn(Component, *const Vr, usize, *mut c_int) -> Status,
    pub get_string: unsafe extern "C" fn(Component, *const Vr, usize, *mut *const c_char) -> Status,
    pub set_real: unsafe extern "C" fn(Component, *const Vr, usize, *const f64) -> Status,
    pub set_integer: unsafe extern "C" fn(Component, *const Vr, usize, *const c_int) -> Status,
    pub set_boolean: unsafe extern "C" fn(Component, *const Vr, usize, *const c_int) -> Status,
    pub set_string:
        unsafe extern "C" fn(Component, *const Vr, usize, *const *const c_char) -> Status,
    pub get_fmu_state: unsafe extern "C" fn(Component, *mut *mut c_void) -> Status,
    pub set_fmu_state: unsafe extern "C" fn(Component, *mut c_void) -> Status,
    pub free_fmu_state: unsafe extern "C" fn(Component, *mut *mut c_void) -> Status,
    pub serialized_size: unsafe extern "C" fn(Component, *mut c_void, *mut usize) -> Status,
    pub serialize: unsafe extern "C" fn(Component, *mut c_void, *mut u8, usize) -> Status,
    pub deserialize: unsafe extern "C" fn(Component, *const u8, usize, *mut *mut c_void) -> Status,
    pub directional: unsafe extern "C" fn(
        Component,
        *const Vr,
        usize,
        *const Vr,
        usize,
        *const f64,
        *mut f64,
    ) -> Status,
    pub set_input_derivatives:
        unsafe extern "C" fn(Component, *const Vr, usize, *const c_int, *const f64) -> Status,
    pub get_output_derivatives:
        unsafe extern "C" fn(Component, *const Vr, usize, *const c_int, *mut f64) -> Status,
    pub do_step: unsafe extern "C" fn(Component, f64, f64, c_int) -> Status,
    pub cancel_step: unsafe extern "C" fn(Component) -> Status,
    pub get_status: unsafe extern "C" fn(Component, c_int, *mut Status) -> Status,
    pub get_real_status: unsafe extern "C" fn(Component, c_int, *mut f64) -> Status,
    pub get_integer_status: unsafe extern "C" fn(Component, c_int, *mut c_int) -> Status,
    pub get_boolean_status: unsafe extern "C" fn(Component, c_int, *mut c_int) -> Status,
    pub get_string_status: unsafe extern "C" fn(Component, c_int, *mut *const c_char) -> Status,
}

impl Fmi {
    /// Resolves every entry point; the pointers stay valid while `self` lives.
    pub fn api(&self) -> Api {
        Api {
            get_types_platform: sym!(self, "fmi2GetTypesPlatform", _),
            get_version: sym!(self, "fmi2GetVersion", _),
            set_debug_logging: sym!(self, "fmi2SetDebugLogging", _),
            instantiate: sym!(self, "fmi2Instantiate", _),
            free_instance: sym!(self, "fmi2FreeInstance", _),
            setup_experiment: sym!(self, "fmi2SetupExperiment", _),
            enter_init: sym!(self, "fmi2EnterInitializationMode", _),
            exit_init: sym!(self, "fmi2ExitInitializationMode", _),
            terminate: sym!(self, "fmi2Terminate", _),
            reset: sym!(self, "fmi2Reset", _),
            get_real: sym!(self, "fmi2GetReal", _),
            get_integer: sym!(self, "fmi2GetInteger", _),
            get_boolean: sym!(self, "fmi2GetBoolean", _),
            get_string: sym!(self, "fmi2GetString", _),
            set_real: sym!(self, "fmi2SetReal", _),
            set_integer: sym!(self, "fmi2SetInteger", _),
            set_boolean: sym!(self, "fmi2SetBoolean", _),
            set_string: sym!(self, "fmi2SetString", _),
            get_fmu_state: sym!(self, "fmi2GetFMUstate", _),
            set_fmu_state: sym!(self, "fmi2SetFMUstate", _),
            free_fmu_state: sym!(self, "fmi2FreeFMUstate", _),
            serialized_size: sym!(self, "fmi2SerializedFMUstateSize", _),
            serialize: sym!(self, "fmi2SerializeFMUstate", _),
            deserialize: sym!(self, "fmi2DeSerializeFMUstate", _),
            directional: sym!(self, "fmi2GetDirectionalDerivative", _),
            set_input_derivatives: sym!(self, "fmi2SetRealInputDerivatives", _),
            get_output_derivatives: sym!(self, "fmi2GetRealOutputDerivatives", _),
            do_step: sym!(self, "fmi2DoStep", _),
            cancel_step: sym!(self, "fmi2CancelStep", _),
            get_status: sym!(self, "fmi2GetStatus", _),
            get_real_status: sym!(self, "fmi2GetRealStatus", _),
            get_integer_status: sym!(self, "fmi2GetIntegerStatus", _),
            get_boolean_status: sym!(self, "fmi2GetBooleanStatus", _),
            get_string_status: sym!(self, "fmi2GetStringStatus", _),
        }
    }
}

impl Api {
    /// The same entry points linked into this test binary (the rlib), not loaded from the
    /// cdylib: for runs under a sanitizer, whose runtime a dlopen'ed binary cannot reach.
    pub fn in_process() -> Api {
        use robofmu::fmi2::export as x;
        /// A function pointer re-typed: same C ABI, the harness's pointer types differ from
        /// the crate's only in name.
        fn cast<T: Copy>(p: *const ()) -> T {
            assert_eq!(std::mem::size_of::<T>(), std::mem::size_of::<*const ()>());
            unsafe { std::mem::transmute_copy(&p) }
        }
        macro_rules! f {
            ($f:path) => {
                cast($f as *const ())
            };
        }
        Api {
            get_types_platform: f!(x::fmi2GetTypesPlatform),
            get_version: f!(x::fmi2GetVersion),
            set_debug_logging: f!(x::fmi2SetDebugLogging),
            instantiate: f!(robofmu::fmi2Instantiate),
            free_instance: f!(x::fmi2FreeInstance),
            setup_experiment: f!(x::fmi2SetupExperiment),
            enter_init: f!(x::fmi2EnterInitializationMode),
            exit_init: f!(x::fmi2ExitInitializationMode),
            terminate: f!(x::fmi2Terminate),
            reset: f!(x::fmi2Reset),
            get_real: f!(x::fmi2GetReal),
            get_integer: f!(x::fmi2GetInteger),
            get_boolean: f!(x::fmi2GetBoolean),
            get_string: f!(x::fmi2GetString),
            set_real: f!(x::fmi2SetReal),
            set_integer: f!(x::fmi2SetInteger),
            set_boolean: f!(x::fmi2SetBoolean),
            set_string: f!(x::fmi2SetString),
            get_fmu_state: f!(x::fmi2GetFMUstate),
            set_fmu_state: f!(x::fmi2SetFMUstate),
            free_fmu_state: f!(x::fmi2FreeFMUstate),
            serialized_size: f!(x::fmi2SerializedFMUstateSize),
            serialize: f!(x::fmi2SerializeFMUstate),
            deserialize: f!(x::fmi2DeSerializeFMUstate),
            directional: f!(x::fmi2GetDirectionalDerivative),
            set_input_derivatives: f!(x::fmi2SetRealInputDerivatives),
            get_output_derivatives: f!(x::fmi2GetRealOutputDerivatives),
            do_step: f!(x::fmi2DoStep),
            cancel_step: f!(x::fmi2CancelStep),
            get_status: f!(x::fmi2GetStatus),
            get_real_status: f!(x::fmi2GetRealStatus),
            get_integer_status: f!(x::fmi2GetIntegerStatus),
            get_boolean_status: f!(x::fmi2GetBooleanStatus),
            get_string_status: f!(x::fmi2GetStringStatus),
        }
    }
}

/// SplitMix64: a tiny deterministic generator, so that a failing fuzz run is replayed from
/// its seed alone (no dependency needed).
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// Uniform in 0..n (n > 0).
    pub fn below(&mut self, n: u64) -> u64 {
        self.next_u64() % n
    }
    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn pick<'a, T>(&mut self, xs: &'a [T]) -> &'a T {
        &xs[self.below(xs.len() as u64) as usize]
    }
}

/// An instance that is instantiated, initialised with `setup` values and ready to step, for
/// tests that drive every catalog FMU the same way.
pub struct Session<'a> {
    pub api: &'a Api,
    pub env: usize,
    pub cb: Box<Callbacks>,
    pub c: Component,
    pub iface: &'static robofmu::cosim::Interface,
}

impl<'a> Session<'a> {
    pub fn instantiate(api: &'a Api, entry: &robofmu::fmi2::catalog::FmuEntry, env: usize) -> Self {
        let cb = callbacks(env);
        let name = CString::new(entry.interface.model_identifier.as_str()).unwrap();
        let guid = CString::new(entry.guid).unwrap();
        let c = unsafe {
            (api.instantiate)(
                name.as_ptr(),
                1,
                guid.as_ptr(),
                std::ptr::null(),
                &*cb,
                0,
                0,
            )
        };
        assert!(!c.is_null(), "{:?}", take_log(env));
        Session {
            api,
            env,
            cb,
            c,
            iface: entry.interface,
        }
    }

    /// Instantiated, experiment set up with `tol`, `reals`/`ints` set by name, initialised.
    pub fn initialised(
        api: &'a Api,
        entry: &robofmu::fmi2::catalog::FmuEntry,
        env: usize,
        tol: Option<f64>,
        reals: &[(&str, f64)],
        ints: &[(&str, c_int)],
    ) -> Self {
        let s = Session::instantiate(api, entry, env);
        unsafe {
            let st = (api.setup_experiment)(
                s.c,
                tol.is_some() as c_int,
                tol.unwrap_or(0.0),
                0.0,
                0,
                0.0,
            );
            assert_eq!(st, OK);
            assert_eq!((api.enter_init)(s.c), OK);
        }
        for (n, v) in reals {
            assert_eq!(s.set_real(&[s.vr(n)], &[*v]), OK, "{n}: {:?}", s.log());
        }
        for (n, v) in ints {
            let vr = s.vr(n);
            let st = unsafe { (api.set_integer)(s.c, &vr, 1, v) };
            assert_eq!(st, OK, "{n}: {:?}", s.log());
        }
        let st = unsafe { (api.exit_init)(s.c) };
        assert_eq!(st, OK, "{:?}", s.log());
        s
    }

    pub fn id(&self) -> &str {
        &self.iface.model_identifier
    }
    pub fn vr(&self, name: &str) -> Vr {
        self.iface
            .value_reference(name)
            .unwrap_or_else(|| panic!("{}: no variable {name}", self.id()))
    }
    pub fn log(&self) -> Vec<LogLine> {
        take_log(self.env)
    }
    pub fn set_real(&self, vr: &[Vr], v: &[f64]) -> Status {
        assert_eq!(vr.len(), v.len());
        unsafe { (self.api.set_real)(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }
    pub fn get_real(&self, vr: &[Vr]) -> (Status, Vec<f64>) {
        let mut out = vec![f64::NAN; vr.len()];
        let s = unsafe { (self.api.get_real)(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        (s, out)
    }
    pub fn do_step(&self, t: f64, h: f64) -> Status {
        unsafe { (self.api.do_step)(self.c, t, h, 0) }
    }
    /// Value references of every output, then of `time`.
    pub fn observed(&self) -> Vec<Vr> {
        let mut v: Vec<Vr> = self
            .iface
            .variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == robofmu::cosim::interface::Causality::Output)
            .map(|(i, _)| i as Vr)
            .collect();
        v.push(self.vr("time"));
        v
    }
    /// Every output and `time`, asserting the call succeeds.
    pub fn observe(&self) -> Vec<f64> {
        let (s, v) = self.get_real(&self.observed());
        assert_eq!(s, OK, "{}: {:?}", self.id(), self.log());
        v
    }
    pub fn input_vrs(&self) -> Vec<Vr> {
        self.iface
            .variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == robofmu::cosim::interface::Causality::Input)
            .map(|(i, _)| i as Vr)
            .collect()
    }
    pub fn get_state(&self) -> *mut c_void {
        let mut s = std::ptr::null_mut();
        assert_eq!(unsafe { (self.api.get_fmu_state)(self.c, &mut s) }, OK);
        s
    }
    pub fn set_state(&self, s: *mut c_void) -> Status {
        unsafe { (self.api.set_fmu_state)(self.c, s) }
    }
    pub fn free_state(&self, mut s: *mut c_void) {
        assert_eq!(unsafe { (self.api.free_fmu_state)(self.c, &mut s) }, OK);
    }
    pub fn serialize(&self, s: *mut c_void) -> Vec<u8> {
        let mut n = 0usize;
        assert_eq!(unsafe { (self.api.serialized_size)(self.c, s, &mut n) }, OK);
        let mut buf = vec![0u8; n];
        assert_eq!(
            unsafe { (self.api.serialize)(self.c, s, buf.as_mut_ptr(), n) },
            OK
        );
        buf
    }
    /// Deserialises `bytes` into a new FMU state (null on failure) and the status.
    pub fn deserialize(&self, bytes: &[u8]) -> (Status, *mut c_void) {
        let mut s = std::ptr::null_mut();
        let st = unsafe { (self.api.deserialize)(self.c, bytes.as_ptr(), bytes.len(), &mut s) };
        (st, s)
    }
    pub fn last_successful_time(&self) -> (Status, f64) {
        let mut t = f64::NAN;
        let s = unsafe { (self.api.get_real_status)(self.c, 2, &mut t) };
        (s, t)
    }
}

impl Drop for Session<'_> {
    fn drop(&mut self) {
        unsafe { (self.api.free_instance)(self.c) };
    }
}

/// Every value of `solver.method` the FMU declares (its enumeration items, from 1): a method
/// added to the driver is covered by the tests that iterate this.
pub fn solver_methods(e: &robofmu::fmi2::catalog::FmuEntry) -> Vec<c_int> {
    let iface = e.interface;
    let vr = iface
        .value_reference("solver.method")
        .unwrap_or_else(|| panic!("{}: no solver.method", iface.model_identifier));
    match iface.variables[vr as usize].kind {
        robofmu::cosim::interface::Kind::Enumeration { type_index, .. } => {
            (1..=iface.enumerations[type_index].items.len() as c_int).collect()
        }
        ref k => panic!("{}: solver.method is {k:?}", iface.model_identifier),
    }
}

/// What a test iterates on an FMU: each `solver.method` it declares, or, for an FMU without
/// continuous states (it has no solver and declares no `solver.*` parameter), its one run
/// (`None`). Asks the FMU, so a stateful FMU that lost its solver fails.
pub fn solver_choices(e: &robofmu::fmi2::catalog::FmuEntry) -> Vec<Option<c_int>> {
    let iface = e.interface;
    if iface.value_reference("solver.method").is_some() {
        return solver_methods(e).into_iter().map(Some).collect();
    }
    let states = iface
        .variables
        .iter()
        .filter(|v| v.name.starts_with("state."))
        .count();
    assert_eq!(
        states, 0,
        "{}: states but no solver",
        iface.model_identifier
    );
    assert!(
        iface
            .variables
            .iter()
            .all(|v| !v.name.starts_with("solver.")),
        "{}: a solver.* parameter without solver.method",
        iface.model_identifier
    );
    vec![None]
}

/// The scope of a robustness test, written in the test: the FMUs it covers in full, those it
/// covers only in a cheaper variant (fewer steps) because the full run costs too much, and
/// every other FMU of the catalog with the reason it is left out. Each catalog FMU must appear
/// exactly once, so a model added to or removed from the catalog fails the test until its
/// scope is updated; a covered model that fails to initialise or diverges fails it too.
pub struct Scope {
    pub covered: &'static [&'static str],
    /// (FMU, why the full run is too costly): covered by the test's fewer-steps variant.
    pub fewer_steps: &'static [(&'static str, &'static str)],
    pub excluded: &'static [(&'static str, &'static str)],
}

impl Scope {
    fn check(&self, test: &str) {
        let mut named: Vec<&str> = self.covered.to_vec();
        named.extend(self.fewer_steps.iter().map(|(id, _)| *id));
        named.extend(self.excluded.iter().map(|(id, _)| *id));
        let mut sorted = named.clone();
        sorted.sort_unstable();
        let mut unique = sorted.clone();
        unique.dedup();
        assert_eq!(
            unique.len(),
            sorted.len(),
            "{test}: an FMU is named twice: {named:?}"
        );
        let mut catalog: Vec<&str> = robofmu::catalog()
            .iter()
            .map(|e| e.interface.model_identifier.as_str())
            .collect();
        catalog.sort_unstable();
        assert_eq!(
            sorted, catalog,
            "{test}: the scope must name every catalog FMU exactly once"
        );
    }

    /// The fully covered catalog entries, in the order written, after checking the scope
    /// against the catalog and printing what is left out and why.
    pub fn entries(&self, test: &str) -> Vec<&'static robofmu::fmi2::catalog::FmuEntry> {
        self.check(test);
        for (id, why) in self.fewer_steps {
            eprintln!("{test}: {id} only in the fewer-steps variant: {why}");
        }
        for (id, why) in self.excluded {
            eprintln!("{test}: {id} excluded: {why}");
        }
        self.covered.iter().map(|id| entry(id)).collect()
    }

    /// The entries of the fewer-steps variant (the ones excluded from the full run for cost).
    pub fn fewer_steps_entries(
        &self,
        test: &str,
    ) -> Vec<&'static robofmu::fmi2::catalog::FmuEntry> {
        self.check(test);
        assert!(!self.fewer_steps.is_empty(), "{test}: nothing to run");
        self.fewer_steps.iter().map(|(id, _)| entry(id)).collect()
    }
}

/// The catalog entry of a model identifier.
pub fn entry(id: &str) -> &'static robofmu::fmi2::catalog::FmuEntry {
    robofmu::catalog()
        .iter()
        .find(|e| e.interface.model_identifier == id)
        .unwrap_or_else(|| panic!("{id} is not in the catalog"))
}

/// The long open-loop runs (threads, long_runs) at the FMUs' default inputs: every FMU of at
/// most 30 continuous states that stays in its domain open loop (they cost O(states²) per step).
pub const OPEN_LOOP: Scope = Scope {
    covered: &[
        "RRRArm",
        "Zoro1",
        "MobileFlex2",
        "QuinticTrajectory3",
        "QuinticTrajectory4",
        "QuinticTrajectory6",
        "PID3",
        "PID6",
        "ComputedTorqueRRR",
        "ComputedTorqueZoro1",
        "InverseDynamicsRRR",
        "InverseDynamicsZoro1",
        "InverseDynamicsGoughStewart",
        "InverseDynamicsQuattro",
        "ComputedTorqueGoughStewart",
        "ComputedTorqueQuattro",
        "SensorCTGoughStewart",
        "SensorCTQuattro",
    ],
    fewer_steps: &[
        (
            "MobileFlex3",
            "51 states and 5.9 kHz modes (internal steps of microseconds): the full run takes hours",
        ),
        (
            "GoughStewart",
            "at its default inputs it sits at the unstable balance of its holding forces, and rounding decides when (about 6 s) it leaves it for its stops, so long runs of two integrations part; the fewer-steps runs stay at home (tests/python/test_parallel_out_of_the_box.py runs its 10 s)",
        ),
        (
            "Quattro",
            "the parallel robots' open-loop motion is covered by tests/python/test_parallel_out_of_the_box.py (10 s in three importers); here the fewer-steps runs, for cost",
        ),
    ],
    excluded: &[],
};
