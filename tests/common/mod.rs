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

type Instantiate = unsafe extern "C" fn(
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
