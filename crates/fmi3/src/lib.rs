//! The FMI 3.0 face of r2r-web (Model Exchange and Co-Simulation in one
//! binary). It maps the FMI 3.0 C ABI onto the instance core that the FMI
//! 2.0 face also uses (`r2r_fmi2::instance`: values, stepping, Model
//! Exchange, FMU states, checks and messages, none of them ABI) and onto
//! the interface rows (`r2r_interface`, whose `fmi3` module adds the
//! arrays, `nodes` and the indicators). Layout: `exports` (the C entry
//! points), `state_machine` (FMI 3.0's states as data), `instance` (what
//! FMI 3.0 adds to the core), `logger` (the FMI 3.0 callback).

#![deny(unsafe_code)]

#[allow(unsafe_code)]
pub mod exports;
pub mod instance;
#[allow(unsafe_code)]
mod logger;
pub mod state_machine;

pub use exports::*;
