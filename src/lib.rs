//! r2r-web: the coupled dynamics of a roll-to-roll web-handling line (web
//! tension, roll dynamics, transverse web vibration) as FMI 2.0
//! Co-Simulation FMUs.
//!
//! Layers, data flowing one way (docs/architecture.md): [`machine`] (TOML
//! descriptions, the parameter rows, validation, GUID) → [`model`]
//! (MODEL.md equations, start values) → [`solver`] (integration) →
//! [`simulation`] (stepping core; beside it [`exchange`] hands the model to an
//! importer's integrator, Model Exchange) → [`interface`] (the variable table every
//! interface maps) → [`description`] (modelDescription.xml, documentation)
//! and `fmi2` (the C ABI, the only `unsafe`, behind the default feature
//! `fmi2`). [`analysis`] holds the span eigen-analysis and the Wickert-Mote
//! solution and the linearised plant; [`codec`] the one byte format of snapshots and FMU states;
//! [`numbers`] the one way numbers are printed for people (logs, pages);
//! [`math`] the transcendental functions, the same bits on every platform.

#![deny(unsafe_code)]

pub mod analysis;
pub mod codec;
pub mod component;
pub mod controllers;
pub mod description;
pub mod exchange;
#[cfg(feature = "fmi2")]
pub mod fmi2;
pub mod interface;
pub mod machine;
pub mod math;
pub mod model;
pub mod numbers;
pub mod schematic;
pub mod simulation;
pub mod solver;

pub use machine::{FieldError, InvalidMachine, Machine, MachineError};
