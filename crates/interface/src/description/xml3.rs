//! modelDescription.xml of the FMI 3.0 FMU of a machine (Model Exchange and
//! Co-Simulation in one binary): the same table as FMI 2.0's
//! (`xml.rs`), typed Float64/Int32/Boolean, with `n` a structural
//! parameter and the additions of [`crate::fmi3::Fmi3Layout`] (time, the
//! node count, the span arrays, the event indicators as variables).
//! Value references are the FMI 2.0 FMU's, and FMI 3.0's dependencies are
//! value references where FMI 2.0's are indices (the two are equal here).

use super::xml::type_attributes;
use super::xml_escape;
use crate::dependencies3::dependencies3;
use crate::fmi3::{nodes_of, ArrayKind, Fmi3Layout, NODES_NAME, TIME_VR};
use crate::{Causality, VarType, Variable, VariableTable};
use r2r_core::machine::Machine;
use std::fmt::Write;

/// The FMI 3.0 element of a type.
pub fn type_name3(ty: VarType) -> &'static str {
    match ty {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
    }
}

/// Whether `v` is the grid size `n`, a structural parameter in FMI 3.0.
pub fn is_structural(v: &Variable) -> bool {
    v.causality == Causality::Parameter && v.name == "n"
}

/// FMI 3.0's causality name of `v`.
fn causality3(v: &Variable) -> &'static str {
    if is_structural(v) {
        "structuralParameter"
    } else {
        v.causality.name()
    }
}

pub(super) fn variable_xml3(out: &mut String, v: &Variable) {
    let _ = write!(
        out,
        "    <{} name=\"{}\" valueReference=\"{}\" causality=\"{}\" variability=\"{}\"",
        type_name3(v.ty),
        xml_escape(&v.name),
        v.vr,
        causality3(v),
        v.variability.name()
    );
    // FMI 3.0 forbids `initial` on inputs, as 2.0 does.
    let initial = match v.causality {
        Causality::Parameter => Some("exact"),
        Causality::Output | Causality::Local => Some("calculated"),
        Causality::Input => None,
    };
    if let Some(i) = initial {
        let _ = write!(out, " initial=\"{i}\"");
    }
    let _ = write!(out, " description=\"{}\"", xml_escape(&v.description));
    type_attributes(out, v);
    out.push_str("/>\n");
}

/// The independent variable `time`, then every variable of `table`.
pub(super) fn time_and_table(x: &mut String, table: &VariableTable) {
    let _ = writeln!(
        x,
        "    <Float64 name=\"time\" valueReference=\"{TIME_VR}\" causality=\"independent\" variability=\"continuous\" description=\"simulation time (s)\"/>"
    );
    for v in table.variables() {
        variable_xml3(x, v);
    }
}

/// The complete FMI 3.0 modelDescription.xml of the FMU built from `machine`.
pub fn model_description_xml3(machine: &Machine) -> String {
    let table = VariableTable::new(machine);
    let layout = Fmi3Layout::new(machine, &table);
    let id = machine.model_identifier();
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        "<fmiModelDescription fmiVersion=\"3.0\" modelName=\"{}\" instantiationToken=\"{}\" description=\"{}\" generationTool=\"r2r-web {}\" variableNamingConvention=\"structured\">",
        xml_escape(&id),
        crate::fmu_token3(machine),
        xml_escape(&machine.description),
        env!("CARGO_PKG_VERSION")
    );
    let _ = writeln!(
        x,
        "  <ModelExchange modelIdentifier=\"{}\" needsCompletedIntegratorStep=\"true\" canGetAndSetFMUState=\"true\" canSerializeFMUState=\"true\" providesDirectionalDerivatives=\"true\" providesAdjointDerivatives=\"true\" providesPerElementDependencies=\"true\"/>",
        xml_escape(&id)
    );
    let _ = writeln!(
        x,
        "  <CoSimulation modelIdentifier=\"{}\" canHandleVariableCommunicationStepSize=\"true\" hasEventMode=\"true\" providesIntermediateUpdate=\"true\" canReturnEarlyAfterIntermediateUpdate=\"true\" maxOutputDerivativeOrder=\"{}\" canGetAndSetFMUState=\"true\" canSerializeFMUState=\"true\" providesDirectionalDerivatives=\"true\" providesAdjointDerivatives=\"true\" providesPerElementDependencies=\"true\"/>",
        xml_escape(&id),
        crate::OUTPUT_DERIVATIVE_ORDER
    );
    super::xml::units_categories_experiment(&mut x, &table, |s| s.replace("fmi2", "fmi3"));

    x.push_str("  <ModelVariables>\n");
    time_and_table(&mut x, &table);
    let n = machine.parameters.n;
    let _ = writeln!(
        x,
        "    <UInt64 name=\"{NODES_NAME}\" valueReference=\"{}\" causality=\"structuralParameter\" variability=\"fixed\" initial=\"exact\" description=\"grid nodes per span, n + 1 (set it or n; each sets the other)\" min=\"{}\" max=\"{}\" start=\"{}\"/>",
        layout.nodes_vr,
        nodes_of(2),
        nodes_of(5000),
        nodes_of(n)
    );
    for a in &layout.arrays {
        let (causality, variability) = match a.kind {
            ArrayKind::X => ("calculatedParameter", "fixed"),
            _ => ("output", "continuous"),
        };
        let _ = writeln!(
            x,
            "    <Float64 name=\"{}\" valueReference=\"{}\" causality=\"{causality}\" variability=\"{variability}\" initial=\"calculated\" description=\"{}\" unit=\"{}\">\n      <Dimension valueReference=\"{}\"/>\n    </Float64>",
            xml_escape(&a.name),
            a.vr,
            xml_escape(a.kind.description()),
            a.kind.unit(),
            layout.nodes_vr
        );
    }
    let declared: Vec<&str> = table.variables().iter().filter_map(|v| v.unit).collect();
    for ind in &layout.indicators {
        let _ = write!(
            x,
            "    <Float64 name=\"{}\" valueReference=\"{}\" causality=\"local\" variability=\"continuous\" initial=\"calculated\" description=\"event indicator: {}\"",
            xml_escape(&ind.name),
            ind.vr,
            xml_escape(ind.description)
        );
        if let Some(u) = ind.unit.filter(|u| declared.contains(u)) {
            let _ = write!(x, " unit=\"{}\"", xml_escape(u));
        }
        x.push_str("/>\n");
    }
    x.push_str("  </ModelVariables>\n");

    let structure = dependencies3(machine, &table, &layout);
    let list = |deps: &[u32]| -> String {
        let v: Vec<String> = deps.iter().map(|vr| vr.to_string()).collect();
        v.join(" ")
    };
    x.push_str("  <ModelStructure>\n");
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
                    "    <Output valueReference=\"{}\" dependencies=\"{}\"/>",
                    v.vr,
                    list(d)
                );
            }
            None => {
                let _ = writeln!(x, "    <Output valueReference=\"{}\"/>", v.vr);
            }
        }
    }
    // An array's dependencies are the union of its elements' (FMI 3.0
    // declares whole variables here; fmi3GetVariableDependencies gives
    // each element's). None known (an invalid machine): no attribute.
    for a in &structure.arrays {
        if a.elements.is_empty() {
            let _ = writeln!(x, "    <Output valueReference=\"{}\"/>", a.vr);
        } else {
            let _ = writeln!(
                x,
                "    <Output valueReference=\"{}\" dependencies=\"{}\"/>",
                a.vr,
                list(&a.union())
            );
        }
    }
    for (vr, d) in &structure.derivatives {
        let _ = writeln!(
            x,
            "    <ContinuousStateDerivative valueReference=\"{vr}\" dependencies=\"{}\"/>",
            list(d)
        );
    }
    let initial_unknowns = table
        .variables()
        .iter()
        .filter(|v| matches!(v.causality, Causality::Output | Causality::Local))
        .map(|v| v.vr)
        .chain(layout.arrays.iter().map(|a| a.vr));
    for vr in initial_unknowns {
        let _ = writeln!(x, "    <InitialUnknown valueReference=\"{vr}\"/>");
    }
    for ind in &layout.indicators {
        let _ = writeln!(x, "    <EventIndicator valueReference=\"{}\"/>", ind.vr);
    }
    x.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    x
}
