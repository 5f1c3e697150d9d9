//! modelDescription.xml (`xml.rs`) and documentation/index.html
//! (`html.rs`), generated from the variable table every interface uses
//! ([`crate::VariableTable`]), so that the description and the
//! behaviour cannot drift apart. The GUID is the machine's
//! ([`r2r_core::machine::Machine::guid`]).

mod component_xml;
mod html;
mod xml;
mod xml3;

pub use component_xml::{
    component_description_xml, component_description_xml3, component_documentation_html,
    component_token3,
};
pub use html::documentation_html;
pub use xml::model_description_xml;
pub use xml3::{is_structural, model_description_xml3, type_name3};

use crate::{Value, VarType};

/// DefaultExperiment of every FMU (FMU.md).
pub const DEFAULT_START: f64 = 0.0;
pub const DEFAULT_STOP: f64 = 10.0;
pub const DEFAULT_STEP: f64 = 0.001;
pub const DEFAULT_TOLERANCE: f64 = 1e-6;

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

pub(crate) fn fmt_value(v: &Value) -> String {
    match v {
        Value::Real(x) => fmt_real(*x),
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => b.to_string(),
    }
}

pub(crate) fn fmt_bound(ty: VarType, x: f64) -> String {
    match ty {
        VarType::Integer => format!("{}", x as i64),
        _ => fmt_real(x),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
