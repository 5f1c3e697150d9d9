//! The interface-neutral description of an FMU's variables: one table per
//! machine, built from the parameter rows (`crate::machine::PARAMETERS`),
//! the input rows (`inputs.rs`) and the output rows (`outputs.rs`), with the
//! declared output-on-input dependencies (`dependencies.rs`). Every face —
//! FMI 2.0 Co-Simulation in `crate::fmi2`, the XML and HTML in
//! `crate::description`, tools and tests — maps this table; none declares a
//! variable of its own. No FMI types here.

mod dependencies;
mod inputs;
mod log;
mod outputs;
mod states;
mod structure;
mod table;
mod text;
mod units;

pub use crate::machine::{Range, Value, VarType, Variability};
pub use crate::model::start_inputs;
pub use inputs::{input_slot, read_input, InputKind, InputRow, INPUTS};
pub use log::LOG_CATEGORIES;
pub use outputs::{read_output, OutputRow, RollOutput, SpanOutput, ROLL_OUTPUTS, SPAN_OUTPUTS};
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
pub fn fmu_guid(machine: &crate::machine::Machine) -> String {
    VariableTable::new(machine).guid(&machine.guid())
}
