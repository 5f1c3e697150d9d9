//! Parameters given as text by their variable names (`span[1].L = 1.5`),
//! for tools and tests that take them from a command line or a file.

use super::table::{Binding, Causality, VariableTable};
use r2r_core::machine::{FieldError, Machine, Value, VarType};
use std::fmt;

/// Why a parameter given as text was refused.
#[derive(Debug, Clone, PartialEq)]
pub enum TextError {
    UnknownParameter(String),
    /// The text is not a value of the parameter's type.
    NotA {
        name: String,
        text: String,
        ty: VarType,
    },
    /// The value is outside the parameter's row.
    Refused(FieldError),
}

impl fmt::Display for TextError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TextError::UnknownParameter(n) => write!(f, "{n}: no such parameter"),
            TextError::NotA { name, text, ty } => {
                write!(f, "{name}: '{text}' is not a {}", ty.name())
            }
            TextError::Refused(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for TextError {}

impl VariableTable {
    /// Sets the parameter `name` from its text form (`3.5`, `20`, `true`)
    /// in `machine`, checking its type and row; rules between fields are
    /// left to [`Machine::validate`] once every parameter is set.
    pub fn set_parameter_text(
        &self,
        machine: &mut Machine,
        name: &str,
        text: &str,
    ) -> Result<(), TextError> {
        let var = self
            .by_name(name)
            .filter(|v| v.causality == Causality::Parameter)
            .ok_or_else(|| TextError::UnknownParameter(name.to_string()))?;
        let Binding::Parameter(p) = var.binding else {
            return Err(TextError::UnknownParameter(name.to_string()));
        };
        let text = text.trim();
        let value = match var.ty {
            VarType::Real => text.parse().map(Value::Real).ok(),
            VarType::Integer => text.parse().map(Value::Integer).ok(),
            VarType::Boolean => match text {
                "true" | "1" => Some(Value::Boolean(true)),
                "false" | "0" => Some(Value::Boolean(false)),
                _ => None,
            },
        }
        .ok_or_else(|| TextError::NotA {
            name: name.to_string(),
            text: text.to_string(),
            ty: var.ty,
        })?;
        machine.set_parameter(p, value).map_err(TextError::Refused)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_is_parsed_by_type_and_checked_by_row() {
        let mut m = Machine::preset("two_span").expect("preset");
        let t = VariableTable::new(&m);
        t.set_parameter_text(&mut m, "span[2].L", " 1.25 ")
            .expect("L");
        assert_eq!(m.spans[1].L, 1.25);
        t.set_parameter_text(&mut m, "n", "30").expect("n");
        assert_eq!(m.parameters.n, 30);
        t.set_parameter_text(&mut m, "r2r_coupled", "false")
            .expect("bool");
        assert!(!m.parameters.r2r_coupled);
        assert!(matches!(
            t.set_parameter_text(&mut m, "n", "3.5"),
            Err(TextError::NotA { .. })
        ));
        assert!(matches!(
            t.set_parameter_text(&mut m, "span[2].L", "-1"),
            Err(TextError::Refused(_))
        ));
        assert!(matches!(
            t.set_parameter_text(&mut m, "v_ref", "1"),
            Err(TextError::UnknownParameter(_))
        ));
    }
}
