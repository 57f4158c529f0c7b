//! Logging through the importer's callback, with the log categories of the model description.

use super::types::*;
use std::ffi::CString;

/// Log categories declared in every modelDescription.xml, in this order.
pub const CATEGORIES: &[(&str, &str)] = &[
    (
        "logStatusWarning",
        "warnings: something was adjusted or may be inaccurate",
    ),
    (
        "logStatusDiscard",
        "a step that could not be completed and why",
    ),
    (
        "logStatusError",
        "errors: bad arguments, illegal call order, invalid parameters",
    ),
    (
        "logStatusFatal",
        "fatal errors: the instance cannot be used any more",
    ),
    (
        "logCalls",
        "every FMI function call with its arguments (verbose)",
    ),
    ("logAll", "every message of every category"),
];

const WARNING: usize = 0;
const DISCARD: usize = 1;
const ERROR: usize = 2;
const FATAL: usize = 3;
pub const CALLS: usize = 4;
const ALL: usize = 5;

/// The importer's callbacks and which categories are on.
pub struct Logger {
    callbacks: fmi2CallbackFunctions,
    instance_name: CString,
    enabled: [bool; CATEGORIES.len()],
}

// The callback environment is an opaque pointer owned by the importer, which is responsible
// for calling each instance from one thread at a time (FMI 2.0 §2.1.5).
unsafe impl Send for Logger {}

fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', "\\0")).unwrap_or_default()
}

impl Logger {
    pub fn new(callbacks: fmi2CallbackFunctions, instance_name: &str, logging_on: bool) -> Self {
        // Status categories are on by default so that every non-OK status explains itself;
        // loggingOn switches on the verbose ones too.
        let mut enabled = [true, true, true, true, false, false];
        if logging_on {
            enabled = [true; CATEGORIES.len()];
        }
        Logger {
            callbacks,
            instance_name: c_string(instance_name),
            enabled,
        }
    }

    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("")
    }

    /// fmi2SetDebugLogging: all categories when none is named, else the named ones.
    pub fn set(&mut self, on: bool, categories: &[&str]) -> Result<(), String> {
        if categories.is_empty() {
            self.enabled = [on; CATEGORIES.len()];
            return Ok(());
        }
        let mut idx = Vec::with_capacity(categories.len());
        for c in categories {
            match CATEGORIES.iter().position(|(n, _)| n == c) {
                Some(i) => idx.push(i),
                None => {
                    let known: Vec<_> = CATEGORIES.iter().map(|(n, _)| *n).collect();
                    return Err(format!(
                        "unknown log category '{c}'; the categories are {}",
                        known.join(", ")
                    ));
                }
            }
        }
        for i in idx {
            if i == ALL {
                self.enabled = [on; CATEGORIES.len()];
            } else {
                self.enabled[i] = on;
            }
        }
        Ok(())
    }

    pub fn enabled(&self, category: usize) -> bool {
        self.enabled[category] || self.enabled[ALL]
    }

    fn emit(&self, status: fmi2Status, category: usize, message: &str) {
        if !self.enabled(category) {
            return;
        }
        let Some(log) = self.callbacks.logger else {
            return;
        };
        let cat = c_string(CATEGORIES[category].0);
        let msg = c_string(message);
        // The logger is printf-like: the message travels as the argument of "%s" so that a
        // '%' in it reaches the importer intact.
        unsafe {
            log(
                self.callbacks.componentEnvironment,
                self.instance_name.as_ptr(),
                status,
                cat.as_ptr(),
                c"%s".as_ptr(),
                msg.as_ptr(),
            );
        }
    }

    pub fn call(&self, message: &str) {
        self.emit(fmi2OK, CALLS, message);
    }

    pub fn warning(&self, message: &str) {
        self.emit(fmi2Warning, WARNING, message);
    }

    pub fn discard(&self, message: &str) {
        self.emit(fmi2Discard, DISCARD, message);
    }

    pub fn error(&self, message: &str) {
        self.emit(fmi2Error, ERROR, message);
    }

    pub fn fatal(&self, message: &str) {
        self.emit(fmi2Fatal, FATAL, message);
    }
}

/// Logs through bare callbacks before an instance exists (fmi2Instantiate failures).
pub fn log_without_instance(
    callbacks: Option<&fmi2CallbackFunctions>,
    instance_name: &str,
    message: &str,
) {
    if let Some(cb) = callbacks {
        Logger::new(*cb, instance_name, false).error(message);
    }
}
