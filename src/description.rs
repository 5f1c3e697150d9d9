//! modelDescription.xml, documentation/index.html and the GUID, generated
//! from the variable table the runtime uses (placeholder API; the FMI helper
//! fills it in).

use crate::machine::Machine;

/// GUID of the FMU built from `machine`: derived from the machine
/// description and the crate version.
pub fn guid(machine: &Machine) -> String {
    let _ = machine;
    String::new()
}

/// The complete modelDescription.xml of the FMU built from `machine`.
pub fn model_description_xml(machine: &Machine) -> String {
    let _ = machine;
    String::new()
}

/// documentation/index.html: every variable with unit, start and
/// description, and the equations in brief.
pub fn documentation_html(machine: &Machine) -> String {
    let _ = machine;
    String::new()
}
