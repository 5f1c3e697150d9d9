//! r2r-interface: the interface-neutral description of every FMU's
//! variables, and what is written from it: modelDescription.xml and
//! documentation/index.html ([`description`]), the schematic
//! ([`schematic`]), and the hosted controllers' rows ([`component`]).
//! Depends on `r2r-core` only; every face (FMI 2.0 in `r2r-fmi2`, the `r2r`
//! command, fmu-build, tools and tests) maps these tables. No FMI types
//! and no unsafe here.
//!
//! Every variable of every FMU is one row of the one row type,
//! `r2r_core::machine::Row<A>` (name, type, unit, range, causality,
//! variability, description, and `access: A`, where the value lives), and
//! is checked by it alone (`Row::check`: the rule and the message naming the
//! variable and the value). The rows: the plant's parameters
//! (`r2r_core::machine::PARAMETERS`), inputs ([`INPUTS`], access the typed
//! key [`InputKind`]) and outputs ([`SPAN_OUTPUTS`] and [`SPAN_BROKEN`],
//! [`ROLL_OUTPUTS`], [`LINEAR_DANCER_OUTPUTS`], [`PENDULUM_DANCER_OUTPUTS`],
//! [`LOAD_CELL_OUTPUTS`], keys [`SpanOutput`], [`RollOutput`],
//! [`DancerOutput`], [`LoadCellOutput`]), the event indicators
//! (`r2r_core::exchange::events::INDICATORS`) and the hosted controllers'
//! (`r2r_core::controllers::rows`, expanded per roll and span by
//! [`component`]). The keys own the names; the Jacobian
//! (`r2r_core::model::Model::output_keys`, `input_keys`) and the
//! ModelStructure ([`model_structure`]) address outputs and inputs by key,
//! never by name. One table per machine ([`VariableTable`]) numbers them,
//! with the declared output-on-input dependencies (`dependencies.rs`).
//! Every face — FMI 2.0 in `r2r-fmi2`, the XML and HTML in
//! `crate::description`, tools and tests — maps this table; none declares a
//! variable of its own. No FMI types here.

#![forbid(unsafe_code)]

pub mod component;
mod dependencies;
pub mod dependencies3;
pub mod description;
pub mod fmi3;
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
pub use outputs::{
    dancer_outputs, RollOutputAccess, LINEAR_DANCER_OUTPUTS, LOAD_CELL_OUTPUTS,
    PENDULUM_DANCER_OUTPUTS, ROLL_OUTPUTS, SPAN_BROKEN, SPAN_OUTPUTS,
};
pub use r2r_core::machine::{Range, Row, Value, VarType, Variability};
pub use r2r_core::model::start_inputs;
pub use r2r_core::model::{
    DancerOutput, InputKind, LoadCellOutput, OutputKey, RollOutput, SpanOutput,
};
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

/// The instantiationToken of the FMI 3.0 FMU of `machine`: the GUID's
/// derivation with the FMI 3.0 additions (`fmi3::Fmi3Layout`) hashed in, so
/// that an FMI 2.0 description and an FMI 3.0 binary cannot be paired.
pub fn fmu_token3(machine: &r2r_core::machine::Machine) -> String {
    let table = VariableTable::new(machine);
    let layout = fmi3::Fmi3Layout::new(machine, &table);
    let mut base = format!("{}\0fmi3\0{}", machine.guid(), layout.nodes_vr);
    for a in &layout.arrays {
        base.push_str(&format!("\0{}={}", a.name, a.vr));
    }
    for i in &layout.indicators {
        base.push_str(&format!("\0{}={}", i.name, i.vr));
    }
    table.guid(&base)
}
