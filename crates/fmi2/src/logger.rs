//! Messages to the importer through its variadic `fmi2CallbackLogger`,
//! filtered by the log categories of FMU.md.

use fmi_sys::fmi2::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};
use r2r_interface::LOG_CATEGORIES as CATEGORIES;
use std::ffi::CString;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    Events = 0,
    StatusWarning = 1,
    StatusDiscard = 2,
    StatusError = 3,
    StatusFatal = 4,
}

impl Category {
    fn name(self) -> &'static str {
        CATEGORIES[self as usize].0
    }
}

/// Another face's logger (the FMI 3.0 face's, `r2r-fmi3`): it receives
/// the status, the category's name and the message of every message that
/// passes the filter, instead of the FMI 2.0 callback.
pub type Sink = Box<dyn Fn(fmi2Status, &str, &str)>;

pub struct Logger {
    /// Set: messages go here rather than to `callback`.
    sink: Option<Sink>,
    callback: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    instance_name: CString,
    /// Enabled state of each entry of [`CATEGORIES`].
    enabled: [bool; 6],
}

/// Text made safe for a C string (interior NULs would cut it short).
pub fn c_text(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}

impl Logger {
    /// A logger calling `callback` with `env`.
    ///
    /// # Safety
    /// `callback` and `env` are the importer's, given together to
    /// fmi2Instantiate and valid for the instance's lifetime: every later
    /// [`Logger::log`] calls `callback` with `env`.
    pub unsafe fn new(
        callback: fmi2CallbackLogger,
        env: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Logger {
        Logger {
            sink: None,
            callback,
            env,
            instance_name: c_text(instance_name),
            enabled: [logging_on; 6],
        }
    }

    /// A logger that hands every message to `sink` (same categories and
    /// filter as the FMI 2.0 callback's).
    pub fn with_sink(sink: Sink, logging_on: bool) -> Logger {
        Logger {
            sink: Some(sink),
            callback: None,
            env: std::ptr::null_mut(),
            instance_name: c_text(""),
            enabled: [logging_on; 6],
        }
    }

    /// `fmi2SetDebugLogging`: with no categories every one is switched to
    /// `on`; else the named ones. Unknown names are returned, and then
    /// nothing is changed.
    pub fn set_debug_logging(&mut self, on: bool, names: &[String]) -> Result<(), Vec<String>> {
        if names.is_empty() {
            self.enabled = [on; 6];
            return Ok(());
        }
        let unknown: Vec<String> = names
            .iter()
            .filter(|n| !CATEGORIES.iter().any(|(c, _)| c == n))
            .cloned()
            .collect();
        if !unknown.is_empty() {
            return Err(unknown);
        }
        for n in names {
            if let Some(i) = CATEGORIES.iter().position(|(c, _)| c == n) {
                self.enabled[i] = on;
            }
        }
        Ok(())
    }

    pub fn is_enabled(&self, c: Category) -> bool {
        self.enabled[c as usize] || self.enabled[5]
    }

    /// Errors and fatal errors always reach the importer (as in the
    /// Reference FMUs: the standard expects the message of an fmi2Error to
    /// have been shown); the other categories only when enabled.
    pub fn log(&self, status: fmi2Status, category: Category, message: &str) {
        let always = matches!(category, Category::StatusError | Category::StatusFatal);
        if always || self.is_enabled(category) {
            self.log_always(status, category, message);
        }
    }

    /// A message that reaches the importer whatever logging is on: errors,
    /// and the warning that a measurement was not taken, which changes the
    /// results, so the run's log must say so (it is logged once per input
    /// and episode, so it cannot flood the log as debug messages would).
    pub fn log_always(&self, status: fmi2Status, category: Category, message: &str) {
        if let Some(sink) = &self.sink {
            sink(status, category.name(), message);
            return;
        }
        // SAFETY: callback and env came together from fmi2Instantiate.
        unsafe {
            emit(
                self.callback,
                self.env,
                &self.instance_name,
                status,
                category.name(),
                message,
            )
        };
    }
}

/// Calls the importer's logger with the message passed through "%s", so
/// that a '%' in a variable name or path cannot be read as a format.
///
/// # Safety
/// `callback` and `env` are the importer's, given to fmi2Instantiate.
pub unsafe fn emit(
    callback: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    instance_name: &CString,
    status: fmi2Status,
    category: &str,
    message: &str,
) {
    if let Some(f) = callback {
        let category = c_text(category);
        let message = c_text(message);
        // SAFETY: the caller's contract; all strings are NUL-terminated and
        // outlive the call.
        unsafe {
            f(
                env,
                instance_name.as_ptr(),
                status,
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            )
        }
    }
}
