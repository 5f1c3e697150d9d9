//! r2r-core: the coupled dynamics of a roll-to-roll web-handling line (web
//! tension, roll dynamics, transverse web vibration), with no FMI in it.
//!
//! Modules, data flowing one way (docs/architecture.md): [`machine`] (TOML
//! descriptions, the parameter rows, validation, GUID) → [`model`]
//! (MODEL.md equations, start values) → [`solver`] (integration of any
//! [`solver::System`]) → [`simulation`] (the stepping core; beside it
//! [`exchange`] hands the model to an importer's integrator, Model
//! Exchange). [`analysis`] holds the span eigen-analysis, the Wickert-Mote
//! solution and the linearised plant; [`controllers`] the speed law, the
//! tension PI loops and the drive; [`codec`] the one byte format of
//! snapshots and FMU states; [`numbers`] the one way numbers are printed for
//! people (logs, pages); [`math`] the transcendental functions, the same
//! bits on every platform. The faces over it (the rows and descriptions in
//! `r2r-interface`, FMI 2.0 in `r2r-fmi2`, the `r2r` command) are other
//! crates, so nothing here can reach up to them.

#![forbid(unsafe_code)]

pub mod analysis;
pub mod codec;
pub mod controllers;
pub mod exchange;
pub mod geometry;
pub mod machine;
pub mod math;
pub mod model;
pub mod numbers;
pub mod simulation;
pub mod solver;

pub use machine::{FieldError, InvalidMachine, Machine, MachineError};
