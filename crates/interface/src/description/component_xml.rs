//! modelDescription.xml and documentation/index.html of the FMU of a
//! hosted component (`crate::component`), from its rows as the plant's
//! come from its table (`xml.rs`, `html.rs`).

use super::xml::units_to_variables;
use super::{fmt_real, xml_escape};
use crate::component::{self, ComponentKind};
use crate::{Causality, VariableTable};
use r2r_core::machine::Machine;
use std::fmt::Write;

fn table_of(kind: ComponentKind, machine: &Machine) -> Result<VariableTable, String> {
    component::build(kind, machine)
        .map(|c| c.table().clone())
        .map_err(|e| format!("{}: {e}", kind.name()))
}

/// The complete modelDescription.xml of component `kind` for `machine`.
pub fn component_description_xml(kind: ComponentKind, machine: &Machine) -> Result<String, String> {
    let table = table_of(kind, machine)?;
    let id = kind.model_identifier(machine);
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{}\" guid=\"{}\" description=\"{}\" generationTool=\"r2r-web {}\" variableNamingConvention=\"structured\" numberOfEventIndicators=\"0\">",
        xml_escape(&id),
        table.guid(&component::guid(kind, machine)),
        xml_escape(&kind.description(machine)),
        env!("CARGO_PKG_VERSION")
    );
    // Snapshots of a component are not offered (its whole state is
    // reproducible from a rerun); variable steps are.
    let _ = writeln!(
        x,
        "  <CoSimulation modelIdentifier=\"{}\" needsExecutionTool=\"false\" canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"false\" maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" providesDirectionalDerivative=\"false\"/>",
        xml_escape(&id)
    );
    units_to_variables(&mut x, &table);
    x.push_str("  <ModelStructure>\n    <Outputs>\n");
    let outputs: Vec<_> = table.outputs().collect();
    for v in &outputs {
        let deps: Vec<String> = v.depends_on.iter().map(|d| d.to_string()).collect();
        let _ = writeln!(
            x,
            "      <Unknown index=\"{}\" dependencies=\"{}\"/>",
            v.vr,
            deps.join(" ")
        );
    }
    x.push_str("    </Outputs>\n    <InitialUnknowns>\n");
    for v in &outputs {
        let _ = writeln!(x, "      <Unknown index=\"{}\"/>", v.vr);
    }
    x.push_str("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    Ok(x)
}

/// The instantiationToken of the FMI 3.0 FMU of component `kind` for
/// `machine`: its GUID's derivation, marked as FMI 3.0's.
pub fn component_token3(kind: ComponentKind, machine: &Machine) -> Result<String, String> {
    let table = table_of(kind, machine)?;
    Ok(table.guid(&format!("{}\0fmi3", component::guid(kind, machine))))
}

/// The FMI 3.0 modelDescription.xml of component `kind` for `machine`:
/// Co-Simulation only, the same rows as FMI 2.0's, typed.
pub fn component_description_xml3(
    kind: ComponentKind,
    machine: &Machine,
) -> Result<String, String> {
    let table = table_of(kind, machine)?;
    let id = kind.model_identifier(machine);
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        "<fmiModelDescription fmiVersion=\"3.0\" modelName=\"{}\" instantiationToken=\"{}\" description=\"{}\" generationTool=\"r2r-web {}\" variableNamingConvention=\"structured\">",
        xml_escape(&id),
        component_token3(kind, machine)?,
        xml_escape(&kind.description(machine)),
        env!("CARGO_PKG_VERSION")
    );
    let _ = writeln!(
        x,
        "  <CoSimulation modelIdentifier=\"{}\" canHandleVariableCommunicationStepSize=\"true\" canGetAndSetFMUState=\"true\" canSerializeFMUState=\"true\"/>",
        xml_escape(&id)
    );
    super::xml::units_categories_experiment(&mut x, &table, |s| s.replace("fmi2", "fmi3"));
    x.push_str("  <ModelVariables>\n");
    super::xml3::time_and_table(&mut x, &table);
    x.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    let outputs: Vec<_> = table.outputs().collect();
    for v in &outputs {
        let deps: Vec<String> = v.depends_on.iter().map(|d| d.to_string()).collect();
        let _ = writeln!(
            x,
            "    <Output valueReference=\"{}\" dependencies=\"{}\"/>",
            v.vr,
            deps.join(" ")
        );
    }
    for v in &outputs {
        let _ = writeln!(x, "    <InitialUnknown valueReference=\"{}\"/>", v.vr);
    }
    x.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    Ok(x)
}

/// documentation/index.html of component `kind` for `machine`: every
/// variable with its causality, unit, range, start and description.
pub fn component_documentation_html(
    kind: ComponentKind,
    machine: &Machine,
) -> Result<String, String> {
    let table = table_of(kind, machine)?;
    let id = kind.model_identifier(machine);
    let mut h = String::new();
    let _ = writeln!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\"><title>{0}</title></head>\n<body>\n<h1>{0}</h1>\n<p>{1}</p>\n<p>Couple it as docs/coupling.md of r2r-web describes: the plant's outputs of the same names in, the torques out.</p>",
        xml_escape(&id),
        xml_escape(&kind.description(machine))
    );
    for c in [Causality::Input, Causality::Output, Causality::Parameter] {
        let _ = writeln!(
            h,
            "<h2>{}s</h2>\n<table>\n<tr><th>name</th><th>type</th><th>variability</th><th>unit</th><th>range</th><th>start</th><th>description</th></tr>",
            c.name()
        );
        for v in table.of_causality(c) {
            let range = match (v.range.min, v.range.max) {
                (None, None) => String::new(),
                (lo, hi) => format!(
                    "{} {} x {} {}",
                    lo.map_or("-inf".into(), fmt_real),
                    if v.range.min_exclusive {
                        "&lt;"
                    } else {
                        "&le;"
                    },
                    if v.range.max_exclusive {
                        "&lt;"
                    } else {
                        "&le;"
                    },
                    hi.map_or("inf".into(), fmt_real)
                ),
            };
            let _ = writeln!(
                h,
                "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{range}</td><td>{}</td><td>{}</td></tr>",
                xml_escape(&v.name),
                v.ty.name(),
                v.variability.name(),
                v.unit.unwrap_or(""),
                v.start.as_ref().map_or(String::new(), super::fmt_value),
                xml_escape(&v.description)
            );
        }
        h.push_str("</table>\n");
    }
    h.push_str("</body>\n</html>\n");
    Ok(h)
}
