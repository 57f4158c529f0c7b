//! The `extern "C"` entry points of FMI 2.0 Co-Simulation and Model Exchange. Each one converts raw arguments to
//! slices (refusing null pointers where the standard forbids them), catches panics, and
//! forwards to [`Instance`]; a non-OK status is always accompanied by a log message.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::catalog;
use super::instance::{Instance, Outcome};
use super::logger::{log_without_instance, Logger, CALLS};
use super::machine::{allowed, FmuKind, Machine};
use super::state_format::SavedState;
use super::types::*;
use std::ffi::{c_char, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

fn panic_message(p: &Box<dyn std::any::Any + Send>) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".into()
    }
}

unsafe fn instance<'a>(c: fmi2Component) -> Option<&'a mut Instance> {
    if c.is_null() {
        return None;
    }
    let inst = &mut *(c as *mut Instance);
    inst.is_valid().then_some(inst)
}

/// Runs `f` on the instance behind `c`: refuses null/foreign pointers and the fatal state,
/// turns a panic into fmi2Fatal, logs every non-OK status.
fn guard(c: fmi2Component, function: &str, f: impl FnOnce(&mut Instance) -> Outcome) -> fmi2Status {
    let Some(inst) = (unsafe { instance(c) }) else {
        return fmi2Error;
    };
    if inst.machine == Machine::Fatal {
        inst.logger.fatal(&format!(
            "{function}: the instance is in the fatal state; only fmi2FreeInstance is allowed"
        ));
        return fmi2Error;
    }
    if inst.logger.enabled(CALLS) {
        inst.logger.call(function);
    }
    let inst_ptr: *mut Instance = inst;
    match catch_unwind(AssertUnwindSafe(|| f(unsafe { &mut *inst_ptr }))) {
        Ok(Ok(s)) => s,
        Ok(Err((s, msg))) => {
            let inst = unsafe { &mut *inst_ptr };
            let text = format!("{function}: {msg}");
            match s {
                fmi2Warning => inst.logger.warning(&text),
                fmi2Discard => inst.logger.discard(&text),
                fmi2Fatal => inst.logger.fatal(&text),
                _ => inst.logger.error(&text),
            }
            s
        }
        Err(p) => {
            let inst = unsafe { &mut *inst_ptr };
            inst.machine = Machine::Fatal;
            inst.logger.fatal(&format!(
                "{function}: internal error (panic: {}); the instance is unusable",
                panic_message(&p)
            ));
            fmi2Fatal
        }
    }
}

fn null_error<T>(what: &str) -> Result<T, (fmi2Status, String)> {
    Err((fmi2Error, format!("{what} is a null pointer")))
}

/// A slice from a C array, or an error naming the argument when it is null with n > 0.
unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], (fmi2Status, String)> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        null_error(what)
    } else {
        Ok(std::slice::from_raw_parts(p, n))
    }
}

unsafe fn slice_mut<'a, T>(
    p: *mut T,
    n: usize,
    what: &str,
) -> Result<&'a mut [T], (fmi2Status, String)> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        null_error(what)
    } else {
        Ok(std::slice::from_raw_parts_mut(p, n))
    }
}

unsafe fn c_str<'a>(p: fmi2String) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        CStr::from_ptr(p).to_str().ok()
    }
}

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    TYPES_PLATFORM.as_ptr() as *const c_char
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    VERSION.as_ptr() as *const c_char
}

/// `fmi2Instantiate` over the FMUs of `source`. The C symbol itself is defined by the crate
/// root, which knows the models and passes their catalog in (`crate::fmi2Instantiate`).
#[allow(clippy::too_many_arguments)] // fmi2Instantiate's seven, and the catalog
pub unsafe fn instantiate(
    source: &catalog::Source,
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let r = catch_unwind(|| {
        let cb = functions.as_ref();
        let name = c_str(instanceName);
        let fail = |msg: &str| {
            log_without_instance(cb, name.unwrap_or("?"), &format!("fmi2Instantiate: {msg}"));
            ptr::null_mut()
        };
        let Some(cb) = cb else {
            return ptr::null_mut();
        };
        let Some(name) = name else {
            return fail("instanceName is a null pointer or not UTF-8");
        };
        let kind = match fmuType {
            fmi2CoSimulation => FmuKind::CoSimulation,
            fmi2ModelExchange => FmuKind::ModelExchange,
            t => {
                return fail(&format!(
                    "fmuType = {t} is neither fmi2ModelExchange = 0 nor fmi2CoSimulation = 1"
                ))
            }
        };
        let Some(guid) = c_str(fmuGUID) else {
            return fail("fmuGUID is a null pointer or not UTF-8");
        };
        // A shipped FMU is compiled into the binary; a generated one (robofmu urdf|dh|flex)
        // is described by its resources, which may be NULL or "" (libcosim passes NULL):
        // then they are found next to the binary.
        let entry = match catalog::find((source.shipped)(), guid) {
            Some(e) => e,
            None => {
                let location = c_str(fmuResourceLocation);
                let loaded = super::resources::folder(location)
                    .and_then(|folder| (source.generated)(&folder, guid));
                match loaded {
                    Ok(e) => e,
                    Err(why) => {
                        return fail(&format!(
                            "fmuGUID {guid} does not match a shipped FMU of this binary ({}), and its resources do not describe it: {why}",
                            (source.shipped)()
                                .iter()
                                .map(|e| e.interface.model_identifier.as_str())
                                .collect::<Vec<_>>()
                                .join(", ")
                        ))
                    }
                }
            }
        };
        let logger = Logger::new(*cb, name, loggingOn != fmi2False);
        let inst = Box::new(Instance::new(logger, entry.instantiate(), entry.guid, kind));
        Box::into_raw(inst) as fmi2Component
    });
    r.unwrap_or(ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if let Some(inst) = instance(c) {
        let _ = catch_unwind(AssertUnwindSafe(|| {
            inst.invalidate();
            drop(Box::from_raw(c as *mut Instance));
        }));
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    guard(c, "fmi2SetDebugLogging", |inst| {
        inst.require("fmi2SetDebugLogging", allowed::DEBUG_LOGGING)?;
        let raw = slice(categories, nCategories, "categories")?;
        let mut names = Vec::with_capacity(raw.len());
        for &p in raw {
            match c_str(p) {
                Some(s) => names.push(s),
                None => return null_error("a category name"),
            }
        }
        inst.logger
            .set(loggingOn != fmi2False, &names)
            .map_err(|e| (fmi2Error, e))?;
        Ok(fmi2OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    guard(c, "fmi2SetupExperiment", |inst| {
        let tol = (toleranceDefined != fmi2False).then_some(tolerance);
        let stop = (stopTimeDefined != fmi2False).then_some(stopTime);
        inst.setup_experiment(tol, startTime, stop)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2EnterInitializationMode", |i| {
        i.enter_initialization_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2ExitInitializationMode", |i| {
        i.exit_initialization_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2Terminate", |i| i.terminate())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2Reset", |i| i.reset())
}

macro_rules! getter {
    ($name:ident, $t:ty, $method:ident) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut $t,
        ) -> fmi2Status {
            guard(c, stringify!($name), |inst| {
                let vrs = slice(vr, nvr, "vr")?;
                let out = slice_mut(value, nvr, "value")?;
                inst.$method(vrs, out)
            })
        }
    };
}

macro_rules! setter {
    ($name:ident, $t:ty, $method:ident) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const $t,
        ) -> fmi2Status {
            guard(c, stringify!($name), |inst| {
                let vrs = slice(vr, nvr, "vr")?;
                let vals = slice(value, nvr, "value")?;
                inst.$method(vrs, vals)
            })
        }
    };
}

getter!(fmi2GetReal, fmi2Real, get_real);
getter!(fmi2GetInteger, fmi2Integer, get_integer);
getter!(fmi2GetBoolean, fmi2Boolean, get_boolean);
setter!(fmi2SetReal, fmi2Real, set_real);
setter!(fmi2SetInteger, fmi2Integer, set_integer);
setter!(fmi2SetBoolean, fmi2Boolean, set_boolean);

#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    guard(c, "fmi2GetString", |inst| {
        let vrs = slice(vr, nvr, "vr")?;
        slice_mut(value, nvr, "value")?;
        inst.strings("fmi2GetString", vrs, allowed::GET)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    guard(c, "fmi2SetString", |inst| {
        let vrs = slice(vr, nvr, "vr")?;
        slice(value, nvr, "value")?;
        inst.strings("fmi2SetString", vrs, allowed::SET)
    })
}

unsafe fn saved<'a>(s: fmi2FMUstate) -> Result<&'a mut SavedState, (fmi2Status, String)> {
    if s.is_null() {
        return null_error("FMUstate");
    }
    let st = &mut *(s as *mut SavedState);
    if st.is_valid() {
        Ok(st)
    } else {
        Err((
            fmi2Error,
            "FMUstate is not a state of this FMU (or was freed)".into(),
        ))
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    guard(c, "fmi2GetFMUstate", |inst| {
        if state.is_null() {
            return null_error("FMUstate*");
        }
        let snapshot = inst.get_fmu_state()?;
        if (*state).is_null() {
            *state = Box::into_raw(Box::new(snapshot)) as fmi2FMUstate;
        } else {
            // FMI 2.0 §2.1.8: a non-NULL state is overwritten in place.
            *saved(*state)? = snapshot;
        }
        Ok(fmi2OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    guard(c, "fmi2SetFMUstate", |inst| {
        let s = saved(state)?;
        inst.set_fmu_state(s)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    guard(c, "fmi2FreeFMUstate", |_inst| {
        if state.is_null() {
            return null_error("FMUstate*");
        }
        if (*state).is_null() {
            return Ok(fmi2OK);
        }
        let s = saved(*state)?;
        s.invalidate();
        drop(Box::from_raw(*state as *mut SavedState));
        *state = ptr::null_mut();
        Ok(fmi2OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    guard(c, "fmi2SerializedFMUstateSize", |inst| {
        inst.require("fmi2SerializedFMUstateSize", allowed::FMU_STATE)?;
        let s = saved(state)?;
        if size.is_null() {
            return null_error("size");
        }
        *size = inst.serialize(s).len();
        Ok(fmi2OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    state: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    guard(c, "fmi2SerializeFMUstate", |inst| {
        inst.require("fmi2SerializeFMUstate", allowed::FMU_STATE)?;
        let s = saved(state)?;
        let bytes = inst.serialize(s);
        if bytes.len() > size {
            return Err((
                fmi2Error,
                format!(
                    "buffer of {size} bytes is too small for the state ({} bytes; ask fmi2SerializedFMUstateSize)",
                    bytes.len()
                ),
            ));
        }
        let out = slice_mut(serializedState as *mut u8, bytes.len(), "serializedState")?;
        out.copy_from_slice(&bytes);
        Ok(fmi2OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    guard(c, "fmi2DeSerializeFMUstate", |inst| {
        if state.is_null() {
            return null_error("FMUstate*");
        }
        let bytes = slice(serializedState as *const u8, size, "serializedState")?;
        let s = inst.deserialize(bytes)?;
        if (*state).is_null() {
            *state = Box::into_raw(Box::new(s)) as fmi2FMUstate;
        } else {
            *saved(*state)? = s;
        }
        Ok(fmi2OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    guard(c, "fmi2GetDirectionalDerivative", |inst| {
        let unknown = slice(vUnknown_ref, nUnknown, "vUnknown_ref")?;
        let known = slice(vKnown_ref, nKnown, "vKnown_ref")?;
        let dv_known = slice(dvKnown, nKnown, "dvKnown")?;
        let dv_unknown = slice_mut(dvUnknown, nUnknown, "dvUnknown")?;
        inst.get_directional_derivative(unknown, known, dv_known, dv_unknown)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    guard(c, "fmi2SetRealInputDerivatives", |inst| {
        let vrs = slice(vr, nvr, "vr")?;
        let orders = slice(order, nvr, "order")?;
        let vals = slice(value, nvr, "value")?;
        inst.set_input_derivatives(vrs, orders, vals)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    guard(c, "fmi2GetRealOutputDerivatives", |inst| {
        let vrs = slice(vr, nvr, "vr")?;
        let orders = slice(order, nvr, "order")?;
        let out = slice_mut(value, nvr, "value")?;
        inst.get_output_derivatives(vrs, orders, out)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    guard(c, "fmi2DoStep", |inst| {
        inst.do_step(currentCommunicationPoint, communicationStepSize)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2CancelStep", |_| {
        Err((
            fmi2Error,
            "steps run synchronously (canRunAsynchronuously = false): there is no step to cancel"
                .into(),
        ))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    guard(c, "fmi2GetStatus", |inst| {
        inst.require("fmi2GetStatus", allowed::STATUS)?;
        if value.is_null() {
            return null_error("value");
        }
        Err((
            fmi2Error,
            format!("status kind {s}: fmi2GetStatus only reports on asynchronous steps, which this FMU never runs"),
        ))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    guard(c, "fmi2GetRealStatus", |inst| {
        if value.is_null() {
            return null_error("value");
        }
        *value = inst.real_status(s)?;
        Ok(fmi2OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    guard(c, "fmi2GetIntegerStatus", |_| {
        Err((
            fmi2Error,
            format!("status kind {s}: FMI 2.0 defines no integer status"),
        ))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    guard(c, "fmi2GetBooleanStatus", |inst| {
        if value.is_null() {
            return null_error("value");
        }
        *value = if inst.boolean_status(s)? {
            fmi2True
        } else {
            fmi2False
        };
        Ok(fmi2OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    guard(c, "fmi2GetStringStatus", |_| {
        Err((
            fmi2Error,
            format!(
                "status kind {s}: no asynchronous step is pending, so there is no string status"
            ),
        ))
    })
}

// ---- Model Exchange (FMI 2.0 §3.2.2) ----

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2EnterEventMode", |i| i.enter_event_mode())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: fmi2Component,
    eventInfo: *mut fmi2EventInfo,
) -> fmi2Status {
    guard(c, "fmi2NewDiscreteStates", |inst| {
        if eventInfo.is_null() {
            return null_error("fmi2EventInfo*");
        }
        *eventInfo = inst.new_discrete_states()?;
        Ok(fmi2OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2EnterContinuousTimeMode", |i| {
        i.enter_continuous_time_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    guard(c, "fmi2CompletedIntegratorStep", |inst| {
        if enterEventMode.is_null() || terminateSimulation.is_null() {
            return null_error("enterEventMode or terminateSimulation");
        }
        let r = inst.completed_integrator_step()?;
        let b = |v: bool| if v { fmi2True } else { fmi2False };
        *enterEventMode = b(r.enter_event_mode);
        *terminateSimulation = b(r.terminate_simulation);
        Ok(if r.terminate_simulation {
            fmi2Warning
        } else {
            fmi2OK
        })
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    guard(c, "fmi2SetTime", |i| i.set_time(time))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    guard(c, "fmi2SetContinuousStates", |inst| {
        let x = slice(x, nx, "x")?;
        inst.set_continuous_states(x)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: fmi2Component,
    derivatives: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    guard(c, "fmi2GetDerivatives", |inst| {
        let out = slice_mut(derivatives, nx, "derivatives")?;
        inst.get_derivatives(out)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: fmi2Component,
    eventIndicators: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    guard(c, "fmi2GetEventIndicators", |inst| {
        slice_mut(eventIndicators, ni, "eventIndicators")?;
        inst.get_event_indicators(ni)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    guard(c, "fmi2GetContinuousStates", |inst| {
        let out = slice_mut(x, nx, "x")?;
        inst.get_continuous_states(out)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    guard(c, "fmi2GetNominalsOfContinuousStates", |inst| {
        let out = slice_mut(x_nominal, nx, "x_nominal")?;
        inst.get_nominals(out)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::ffi::CString;
    use std::sync::Mutex;

    static MESSAGES: Mutex<Vec<(fmi2Status, String)>> = Mutex::new(Vec::new());

    // Non-variadic stand-in for the printf-like logger; see tests/common/mod.rs.
    unsafe extern "C" fn logger(
        _env: fmi2ComponentEnvironment,
        _name: fmi2String,
        status: fmi2Status,
        _category: fmi2String,
        _format: fmi2String,
        message: fmi2String,
    ) {
        let m = CStr::from_ptr(message).to_string_lossy().into_owned();
        MESSAGES.lock().unwrap().push((status, m));
    }

    #[test]
    fn a_panic_becomes_fatal_with_a_log_line_and_locks_the_instance() {
        let cb = fmi2CallbackFunctions {
            logger: Some(unsafe {
                std::mem::transmute::<
                    unsafe extern "C" fn(
                        fmi2ComponentEnvironment,
                        fmi2String,
                        fmi2Status,
                        fmi2String,
                        fmi2String,
                        fmi2String,
                    ),
                    unsafe extern "C" fn(
                        fmi2ComponentEnvironment,
                        fmi2String,
                        fmi2Status,
                        fmi2String,
                        fmi2String,
                        ...
                    ),
                >(logger)
            }),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: ptr::null_mut(),
        };
        // The assembled crate's catalog (a test may see every layer).
        let guid = CString::new(crate::catalog()[0].guid).unwrap();
        let c = unsafe {
            crate::fmi2Instantiate(
                c"p".as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                ptr::null(),
                &cb,
                0,
                0,
            )
        };
        assert!(!c.is_null());
        let s = guard(c, "fmi2Test", |_| panic!("deliberate 100% failure"));
        assert_eq!(s, fmi2Fatal);
        let log = MESSAGES.lock().unwrap().clone();
        assert!(
            log.iter()
                .any(|(st, m)| *st == fmi2Fatal && m.contains("deliberate 100% failure")),
            "{log:?}"
        );
        // Nothing but fmi2FreeInstance is accepted afterwards.
        assert_eq!(unsafe { fmi2Reset(c) }, fmi2Error);
        unsafe { fmi2FreeInstance(c) };
    }
}
