//! modelDescription.xml, documentation/index.html and the GUID, generated
//! from the variable table the runtime uses ([`crate::fmi2::variables`]),
//! so that the description and the behaviour cannot drift apart.

use crate::fmi2::logger::CATEGORIES;
use crate::fmi2::variables::{Causality, Value, VarType, Variable, VariableTable, UNITS};
use crate::machine::Machine;
use crate::model::{Model, StateKind};
use sha2::{Digest, Sha256};
use std::fmt::Write;

/// DefaultExperiment of every FMU (FMU.md).
pub const DEFAULT_START: f64 = 0.0;
pub const DEFAULT_STOP: f64 = 10.0;
pub const DEFAULT_STEP: f64 = 0.001;
pub const DEFAULT_TOLERANCE: f64 = 1e-6;

/// GUID of the FMU built from `machine`: SHA-256 of its canonical TOML and
/// the crate version, as `{8-4-4-4-12}` hex digits.
pub fn guid(machine: &Machine) -> String {
    let mut h = Sha256::new();
    h.update(machine.to_toml().as_bytes());
    h.update(b"\0r2r-web ");
    h.update(env!("CARGO_PKG_VERSION").as_bytes());
    let d = h.finalize();
    let hex: String = d.iter().take(16).map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

/// Text safe inside an XML attribute or element.
pub fn xml_escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

/// A Real as the shortest text that reads back to the same number.
pub fn fmt_real(x: f64) -> String {
    if x == 0.0 {
        "0".to_string()
    } else if (1e-4..1e15).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

fn fmt_value(v: &Value) -> String {
    match v {
        Value::Real(x) => fmt_real(*x),
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => b.to_string(),
    }
}

fn fmt_bound(ty: VarType, x: f64) -> String {
    match ty {
        VarType::Integer => format!("{}", x as i64),
        _ => fmt_real(x),
    }
}

fn variable_xml(out: &mut String, v: &Variable) {
    let _ = write!(
        out,
        "    <ScalarVariable name=\"{}\" valueReference=\"{}\" causality=\"{}\" variability=\"{}\"",
        xml_escape(&v.name),
        v.vr,
        v.causality.xml_name(),
        v.variability.xml_name()
    );
    if let Some(i) = v.initial() {
        let _ = write!(out, " initial=\"{i}\"");
    }
    let _ = write!(
        out,
        " description=\"{}\">\n      <{}",
        xml_escape(&v.description),
        v.ty.xml_name()
    );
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
    out.push_str("/>\n    </ScalarVariable>\n");
}

/// The complete modelDescription.xml of the FMU built from `machine`.
pub fn model_description_xml(machine: &Machine) -> String {
    let table = VariableTable::new(machine);
    let id = machine.model_identifier();
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{}\" guid=\"{}\" description=\"{}\" generationTool=\"r2r-web {}\" variableNamingConvention=\"structured\" numberOfEventIndicators=\"0\">",
        xml_escape(&id),
        guid(machine),
        xml_escape(&machine.description),
        env!("CARGO_PKG_VERSION")
    );
    let _ = writeln!(
        x,
        "  <CoSimulation modelIdentifier=\"{}\" needsExecutionTool=\"false\" canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"true\" maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" providesDirectionalDerivative=\"false\"/>",
        xml_escape(&id)
    );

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
        x.push_str("/>\n    </Unit>\n");
    }
    x.push_str("  </UnitDefinitions>\n");

    x.push_str("  <LogCategories>\n");
    for (name, what) in CATEGORIES {
        let _ = writeln!(
            x,
            "    <Category name=\"{name}\" description=\"{}\"/>",
            xml_escape(what)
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

    x.push_str("  <ModelVariables>\n");
    for (i, v) in table.variables().iter().enumerate() {
        let _ = writeln!(x, "    <!-- {} -->", i + 1);
        variable_xml(&mut x, v);
    }
    x.push_str("  </ModelVariables>\n");

    // Outputs with their direct dependencies on inputs; every output is
    // also an initial unknown (initial = calculated), depending on all
    // knowns (no dependencies attribute).
    x.push_str("  <ModelStructure>\n    <Outputs>\n");
    let outputs: Vec<&Variable> = table
        .variables()
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    for v in &outputs {
        let deps: Vec<String> = v
            .depends_on
            .iter()
            .map(|&vr| table.index_of(vr).to_string())
            .collect();
        let _ = writeln!(
            x,
            "      <Unknown index=\"{}\" dependencies=\"{}\"/>",
            table.index_of(v.vr),
            deps.join(" ")
        );
    }
    x.push_str("    </Outputs>\n    <InitialUnknowns>\n");
    for v in &outputs {
        let _ = writeln!(x, "      <Unknown index=\"{}\"/>", table.index_of(v.vr));
    }
    x.push_str("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    x
}

fn kind_name(k: StateKind) -> &'static str {
    match k {
        StateKind::Angle => "roll angle theta (rad)",
        StateKind::Speed => "roll speed Omega (rad/s)",
        StateKind::Tension => "elastic tension T~ (N)",
        StateKind::Displacement => "transverse displacement w (m)",
        StateKind::Velocity => "transverse velocity wdot (m/s)",
    }
}

/// Range of the absolute tolerance of each kind of state at `rtol`.
fn tolerance_rows(machine: &Machine, rtol: f64) -> Vec<(StateKind, f64, f64)> {
    let Ok(model) = Model::new(machine.clone()) else {
        return Vec::new();
    };
    let atol = model.abs_tolerances(rtol);
    let kinds = model.layout().kinds();
    let mut rows = Vec::new();
    for kind in [
        StateKind::Angle,
        StateKind::Speed,
        StateKind::Tension,
        StateKind::Displacement,
        StateKind::Velocity,
    ] {
        let vals: Vec<f64> = kinds
            .iter()
            .zip(&atol)
            .filter(|(k, _)| **k == kind)
            .map(|(_, a)| *a)
            .collect();
        if let (Some(lo), Some(hi)) = (
            vals.iter().copied().reduce(f64::min),
            vals.iter().copied().reduce(f64::max),
        ) {
            rows.push((kind, lo, hi));
        }
    }
    rows
}

/// documentation/index.html: every variable with unit, start and
/// description, and the equations in brief.
pub fn documentation_html(machine: &Machine) -> String {
    let table = VariableTable::new(machine);
    let id = machine.model_identifier();
    let e = xml_escape;
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{id}</title>\n<style>body{{font-family:sans-serif;max-width:70em;margin:auto}}table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:2px 6px;text-align:left}}pre{{background:#f6f6f6;padding:6px}}</style>\n</head>\n<body>\n<h1>{id}</h1>\n<p>{}</p>\n<p>FMI 2.0 Co-Simulation FMU generated by r2r-web {} from the machine description <code>resources/</code>. GUID <code>{}</code>.</p>\n",
        e(&machine.description),
        env!("CARGO_PKG_VERSION"),
        guid(machine)
    );
    h.push_str(
        "<h2>Rolls and spans</h2>\n<table>\n<tr><th>#</th><th>roll</th><th>kind</th></tr>\n",
    );
    for (k, r) in machine.rolls.iter().enumerate() {
        let _ = writeln!(
            h,
            "<tr><td>{}</td><td>{}</td><td>{:?}</td></tr>",
            k + 1,
            e(&r.name),
            r.kind
        );
    }
    h.push_str(
        "</table>\n<p>Span <code>span[i]</code> is the free web between roll i and roll i+1.</p>\n",
    );

    h.push_str("<h2>Equations in brief</h2>\n<pre>\n");
    h.push_str(
        "Winder radius      R = R0 -/+ h*theta/(2*pi)   (unwinder -, rewinder +)\n\
         Winder inertia     J(R) = 0.5*pi*W*(Rc^4*(rho_r - rho_w) + rho_w*R^4)\n\
         Roll               J*dOmega/dt = R*(T_down - T_up) + tau - C*sgn(Omega) - b_v*Omega\n\
         \x20                  [- (dJ/dt)*Omega with inertia_rate_term = true]\n\
         \x20                  sgn(Omega) = Omega/sqrt(Omega^2 + friction_eps^2)\n\
         Span tension       L*dT~/dt = EA*(V_down - V_up) + T_in*V_up - T*V_down   (upwind transport)\n\
         \x20                  T = max(T~ + D*(V_down - V_up)/L, 0) when T~ > 0, else 0 (slack)\n\
         Transverse string  w_tt + 2*v*w_xt + (v^2 - c^2)*w_xx + dv/dt*w_x + (d/m)*(w_t + v*w_x) = 0\n\
         \x20                  c^2 = T/m, v = (V_up + V_down)/2, central differences on n intervals\n\
         Boundaries         w_0 = radius term + e*sin(theta) + disturbance; w_n = radius term + e*sin(theta)\n\
         \x20                  boundary control (g_v + g_c > 0): dw_n/dt = -max(g_v*v + g_c*c, 0)*(w_n - w_(n-1))/dx\n\
         Energy             E = 0.5*m*Int (w_t + v*w_x)^2 dx + 0.5*T*Int w_x^2 dx\n\
         First frequency    f1 = c/(2L)*(1 - v*^2), v* = |v|/max(c, 1e-9 m/s); 0 when slack or v* >= 1\n\
         Speed regulation   tau = d/dt(J*v_d/R) - lambda*(J/R)*(V - v_d) - R*(T_down - T_up) + friction  (control_mode = 1)\n\
         Prescribed speed   every roll at v_ref, tensions at T_init (r2r_coupled = false)\n\
         Initial state      Omega = v0/R0, theta = 0, T~ = T_init, w = a0*sin(a0_mode*pi*x/L), w_t = b0*exp(x/L)*sin(pi*x/L)\n\
         End of run         a winder at its core radius, or a non-finite state: fmi2Discard\n",
    );
    h.push_str("</pre>\n");

    h.push_str("<h2>Tolerances</h2>\n<p>The integrator's relative tolerance is the importer's (fmi2SetupExperiment) or else the parameter <code>rtol</code>. The integrator is classical Runge-Kutta 4 with an embedded 3rd-order error estimate and step-size control; every state is held to its own tolerance (maximum norm), and every communication step ends exactly on its time, so results do not depend on the communication step beyond the tolerance. Absolute tolerances are set per kind of state from the machine's own magnitudes, so that results do not depend on the choice of units.");
    let rows = tolerance_rows(machine, DEFAULT_TOLERANCE);
    if rows.is_empty() {
        h.push_str("</p>\n");
    } else {
        let _ = writeln!(
            h,
            " For rtol = {}:</p>\n<table>\n<tr><th>state</th><th>absolute tolerance</th></tr>",
            fmt_real(DEFAULT_TOLERANCE)
        );
        for (k, lo, hi) in rows {
            let range = if lo == hi {
                fmt_real(lo)
            } else {
                format!("{} .. {}", fmt_real(lo), fmt_real(hi))
            };
            let _ = writeln!(h, "<tr><td>{}</td><td>{range}</td></tr>", kind_name(k));
        }
        h.push_str("</table>\n");
    }

    h.push_str("<h2>Variables</h2>\n<table>\n<tr><th>name</th><th>vr</th><th>type</th><th>causality</th><th>variability</th><th>unit</th><th>start</th><th>range</th><th>description</th></tr>\n");
    for v in table.variables() {
        let start = v.start.as_ref().map(fmt_value).unwrap_or_default();
        let range = if v.range.min.is_some() || v.range.max.is_some() {
            v.range.describe()
        } else {
            String::new()
        };
        let _ = writeln!(
            h,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            e(&v.name),
            v.vr,
            v.ty.xml_name(),
            v.causality.xml_name(),
            v.variability.xml_name(),
            e(v.unit.unwrap_or("")),
            e(&start),
            e(&range),
            e(&v.description)
        );
    }
    h.push_str("</table>\n<h2>Log categories</h2>\n<ul>\n");
    for (name, what) in CATEGORIES {
        let _ = writeln!(h, "<li><code>{name}</code>: {}</li>", e(what));
    }
    h.push_str("</ul>\n</body>\n</html>\n");
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn guid_is_stable_and_differs_between_machines() {
        let a = Machine::preset("one_span").expect("preset");
        let b = Machine::preset("two_span").expect("preset");
        let g = guid(&a);
        assert_eq!(g, guid(&a.clone()));
        assert_ne!(g, guid(&b));
        assert_eq!(g.len(), 38);
        let parts: Vec<usize> = g
            .trim_matches(|c| c == '{' || c == '}')
            .split('-')
            .map(str::len)
            .collect();
        assert_eq!(parts, [8, 4, 4, 4, 12]);
        let mut c = a.clone();
        c.spans[0].L = 1.5;
        assert_ne!(guid(&c), g);
    }

    #[test]
    fn reals_round_trip_through_text() {
        for x in [
            117e9,
            0.000275,
            1e-3,
            1e-6,
            8190.0,
            -0.15 * 30.0,
            0.02443,
            1e300,
            5e-324,
        ] {
            assert_eq!(fmt_real(x).parse::<f64>().ok(), Some(x), "{x}");
        }
    }
}
