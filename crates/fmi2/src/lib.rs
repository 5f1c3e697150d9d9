//! The FMI 2.0 layer (Co-Simulation and Model Exchange in one binary): it maps the interface table
//! (`r2r_interface`) to FMI types and value references and holds the
//! only `unsafe` of the crate (in `exports` and the logger's call into the
//! importer). Layout: `exports` (the C entry points, split by job),
//! `state_machine` (which call is legal when: one table for both kinds),
//! `instance` (one FMU instance), `fmu_state` (FMU state copies and their byte format),
//! `resources` (finding the machine description), `logger`, `hosted`
//! (an instance hosting a controller or drive, `r2r_interface::component`).

#![deny(unsafe_code)]

#[allow(unsafe_code)]
pub mod exports;
pub mod fmu_state;
mod hosted;
pub mod instance;
#[allow(unsafe_code)]
pub mod logger;
pub mod resources;
pub mod state_machine;

// Every C export as `r2r_fmi2::fmi2Xxx`, whatever file defines it.
pub use exports::*;
