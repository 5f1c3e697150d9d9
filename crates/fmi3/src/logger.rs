//! Messages to the importer through FMI 3.0's `fmi3LogMessageCallback`
//! (instance environment, status, category, message; not variadic), as a
//! sink of the shared logger (`r2r_fmi2::logger::Logger::with_sink`),
//! which filters by the categories of FMU.md.

use fmi_sys::fmi3::{fmi3InstanceEnvironment, fmi3LogMessageCallback};
use r2r_fmi2::logger::{c_text, Sink};

/// The sink calling `callback` with `env`. The messages name FMI 3.0's
/// functions: the core takes their names from `crate::instance::FMI3`.
pub fn sink(callback: fmi3LogMessageCallback, env: fmi3InstanceEnvironment) -> Sink {
    Box::new(move |status, category, message| {
        let Some(f) = callback else { return };
        let category = c_text(category);
        let message = c_text(message);
        // SAFETY: the importer's callback and environment, given together
        // to fmi3Instantiate* for the instance's lifetime; the strings are
        // NUL-terminated and outlive the call.
        unsafe { f(env, status as _, category.as_ptr(), message.as_ptr()) }
    })
}
