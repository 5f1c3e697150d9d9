//! modelDescription.xml of the FMI 2.0 FMU of a machine: Model Exchange and
//! Co-Simulation in one binary (one modelIdentifier).

use super::{fmt_bound, fmt_real, fmt_value, xml_escape};
use super::{DEFAULT_START, DEFAULT_STEP, DEFAULT_STOP, DEFAULT_TOLERANCE};
use crate::{model_structure, Causality, VarType, Variable, VariableTable, LOG_CATEGORIES, UNITS};
use r2r_core::machine::Machine;
use std::fmt::Write;

/// `initial` attribute (parameters exact, outputs calculated, inputs none:
/// FMI 2.0 forbids `initial` on inputs).
fn initial(c: Causality) -> Option<&'static str> {
    match c {
        Causality::Parameter => Some("exact"),
        Causality::Output => Some("calculated"),
        Causality::Input => None,
        // States start at MODEL.md §7's initial state, computed from the
        // parameters; derivatives are calculated.
        Causality::Local => Some("calculated"),
    }
}

pub(super) fn variable_xml(out: &mut String, v: &Variable) {
    let _ = write!(
        out,
        "    <ScalarVariable name=\"{}\" valueReference=\"{}\" causality=\"{}\" variability=\"{}\"",
        xml_escape(&v.name),
        v.vr,
        v.causality.name(),
        v.variability.name()
    );
    if let Some(i) = initial(v.causality) {
        let _ = write!(out, " initial=\"{i}\"");
    }
    let _ = write!(
        out,
        " description=\"{}\">\n      <{}",
        xml_escape(&v.description),
        v.ty.name()
    );
    type_attributes(out, v);
    out.push_str("/>\n    </ScalarVariable>\n");
}

/// A variable's unit, bounds, start and the state it is the derivative of
/// (the state's index in ModelVariables, equal to its value reference):
/// the same attributes in FMI 2.0's type element and FMI 3.0's variable.
pub(super) fn type_attributes(out: &mut String, v: &Variable) {
    if let Some(u) = v.unit {
        let _ = write!(out, " unit=\"{}\"", xml_escape(u));
    }
    if v.ty != VarType::Boolean {
        if let Some(m) = v.range.min {
            let _ = write!(out, " min=\"{}\"", fmt_bound(v.ty, m));
        }
        if let Some(m) = v.range.max {
            let _ = write!(out, " max=\"{}\"", fmt_bound(v.ty, m));
        }
    }
    if let Some(s) = &v.start {
        let _ = write!(out, " start=\"{}\"", fmt_value(s));
    }
    if let Some(state) = v.derivative_of {
        let _ = write!(out, " derivative=\"{state}\"");
    }
}

/// The complete modelDescription.xml of the FMU built from `machine`.
pub fn model_description_xml(machine: &Machine) -> String {
    let table = VariableTable::new(machine);
    let id = machine.model_identifier();
    let indicators = r2r_core::model::Model::new(machine.clone())
        .map_or(0, |m| r2r_core::exchange::events::indicators(&m).len());
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{}\" guid=\"{}\" description=\"{}\" generationTool=\"r2r-web {}\" variableNamingConvention=\"structured\" numberOfEventIndicators=\"{indicators}\">",
        xml_escape(&id),
        table.guid(&machine.guid()),
        xml_escape(&machine.description),
        env!("CARGO_PKG_VERSION")
    );
    let _ = writeln!(
        x,
        "  <ModelExchange modelIdentifier=\"{}\" needsExecutionTool=\"false\" completedIntegratorStepNotNeeded=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" providesDirectionalDerivative=\"true\"/>",
        xml_escape(&id)
    );
    let _ = writeln!(
        x,
        "  <CoSimulation modelIdentifier=\"{}\" needsExecutionTool=\"false\" canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"true\" maxOutputDerivativeOrder=\"{}\" canRunAsynchronuously=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" providesDirectionalDerivative=\"true\"/>",
        xml_escape(&id),
        crate::OUTPUT_DERIVATIVE_ORDER
    );

    units_to_variables(&mut x, &table);

    // Outputs and derivatives with their dependencies on states and inputs
    // (`interface::model_structure`); the initial unknowns (outputs,
    // states, derivatives: all calculated) depend on every known.
    let structure = model_structure(machine, &table);
    let list = |deps: &[u32]| -> String {
        let idx: Vec<String> = deps
            .iter()
            .map(|&vr| table.index_of(vr).to_string())
            .collect();
        idx.join(" ")
    };
    x.push_str("  <ModelStructure>\n    <Outputs>\n");
    for v in table.outputs() {
        let deps = structure
            .outputs
            .iter()
            .find(|(vr, _)| *vr == v.vr)
            .and_then(|(_, d)| d.as_deref());
        match deps {
            Some(d) => {
                let _ = writeln!(
                    x,
                    "      <Unknown index=\"{}\" dependencies=\"{}\"/>",
                    table.index_of(v.vr),
                    list(d)
                );
            }
            None => {
                let _ = writeln!(x, "      <Unknown index=\"{}\"/>", table.index_of(v.vr));
            }
        }
    }
    x.push_str("    </Outputs>\n");
    if !structure.derivatives.is_empty() {
        x.push_str("    <Derivatives>\n");
        for (vr, d) in &structure.derivatives {
            let _ = writeln!(
                x,
                "      <Unknown index=\"{}\" dependencies=\"{}\"/>",
                table.index_of(*vr),
                list(d)
            );
        }
        x.push_str("    </Derivatives>\n");
    }
    x.push_str("    <InitialUnknowns>\n");
    let initial_unknowns = table
        .variables()
        .iter()
        .filter(|v| matches!(v.causality, Causality::Output | Causality::Local));
    for v in initial_unknowns {
        let _ = writeln!(x, "      <Unknown index=\"{}\"/>", table.index_of(v.vr));
    }
    x.push_str("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    x
}

/// The sections every FMU of this crate writes alike, plant or hosted
/// component: UnitDefinitions (the units the table uses), LogCategories,
/// DefaultExperiment and ModelVariables.
pub(super) fn units_to_variables(x: &mut String, table: &VariableTable) {
    units_categories_experiment(x, table, |s| s.to_string());
    x.push_str("  <ModelVariables>\n");
    for (i, v) in table.variables().iter().enumerate() {
        let _ = writeln!(x, "    <!-- {} -->", i + 1);
        variable_xml(x, v);
    }
    x.push_str("  </ModelVariables>\n");
}

/// UnitDefinitions (the units the table uses), LogCategories (their
/// descriptions through `text`: FMI 3.0 names its own statuses) and
/// DefaultExperiment: the sections both versions write alike.
pub(super) fn units_categories_experiment(
    x: &mut String,
    table: &VariableTable,
    text: impl Fn(&str) -> String,
) {
    x.push_str("  <UnitDefinitions>\n");
    let used: Vec<&str> = table.variables().iter().filter_map(|v| v.unit).collect();
    for (name, [kg, m, s, rad]) in UNITS {
        if !used.contains(&name) {
            continue;
        }
        let _ = write!(
            x,
            "    <Unit name=\"{}\">\n      <BaseUnit",
            xml_escape(name)
        );
        for (attr, e) in [("kg", kg), ("m", m), ("s", s), ("rad", rad)] {
            if e != 0 {
                let _ = write!(x, " {attr}=\"{e}\"");
            }
        }
        if let Some(f) = crate::units::factor(name) {
            let _ = write!(x, " factor=\"{f}\"");
        }
        x.push_str("/>\n    </Unit>\n");
    }
    x.push_str("  </UnitDefinitions>\n");

    x.push_str("  <LogCategories>\n");
    for (name, what) in LOG_CATEGORIES {
        let _ = writeln!(
            x,
            "    <Category name=\"{name}\" description=\"{}\"/>",
            xml_escape(&text(what))
        );
    }
    x.push_str("  </LogCategories>\n");
    let _ = writeln!(
        x,
        "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\" tolerance=\"{}\" stepSize=\"{}\"/>",
        fmt_real(DEFAULT_START),
        fmt_real(DEFAULT_STOP),
        fmt_real(DEFAULT_TOLERANCE),
        fmt_real(DEFAULT_STEP)
    );
}
