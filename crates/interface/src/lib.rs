//! r2r-interface: the interface-neutral description of every FMU's
//! variables, and what is written from it: modelDescription.xml and
//! documentation/index.html ([`description`]), the schematic
//! ([`schematic`]), and the hosted controllers' rows ([`component`]).
//! Depends on `r2r-core` only; every face (FMI 2.0 in `r2r-fmi2`, the `r2r`
//! command, fmu-build, tools and tests) maps these tables. No FMI types
//! and no unsafe here.
//!
//! The interface-neutral description of an FMU's variables: one table per
//! machine, built from the parameter rows (`r2r_core::machine::PARAMETERS`),
//! the input rows (`inputs.rs`) and the output rows (`outputs.rs`), with the
//! declared output-on-input dependencies (`dependencies.rs`). Every face —
//! FMI 2.0 in `r2r-fmi2`, the XML and HTML in
//! `crate::description`, tools and tests — maps this table; none declares a
//! variable of its own. No FMI types here.

#![forbid(unsafe_code)]

pub mod component;
mod dependencies;
pub mod description;
mod inputs;
mod log;
mod outputs;
pub mod schematic;
mod states;
mod structure;
mod table;
mod text;
mod units;

pub use inputs::{input_slot, read_input, INPUTS};
pub use log::LOG_CATEGORIES;
pub use outputs::{read_output, RollOutputAccess, ROLL_OUTPUTS, SPAN_OUTPUTS};
pub use r2r_core::machine::{Range, Row, Value, VarType, Variability};
pub use r2r_core::model::start_inputs;
pub use r2r_core::model::{InputKind, OutputKey, RollOutput, SpanOutput};
pub use states::{layout_of, state_rows, StateRow};
pub use structure::{model_structure, Structure};
pub use table::{read_parameter, Binding, Causality, Variable, VariableTable};
pub use text::TextError;
pub use units::UNITS;

/// The highest order of output time derivative the plant's Co-Simulation
/// face gives (`fmi2GetRealOutputDerivatives`; the XML's
/// `maxOutputDerivativeOrder`): the first, exact, from
/// `Simulation::output_rates`.
pub const OUTPUT_DERIVATIVE_ORDER: i32 = 1;

/// The GUID of the plant FMU of `machine` (`VariableTable::guid` over the
/// machine's table), as modelDescription.xml declares it.
pub fn fmu_guid(machine: &r2r_core::machine::Machine) -> String {
    VariableTable::new(machine).guid(&machine.guid())
}
