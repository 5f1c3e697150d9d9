//! The one row type of every variable of every FMU ([`Row`]): the plant's
//! parameters (`parameters.rs`), inputs, outputs, states and event
//! indicators, and the hosted controllers' variables
//! (`crate::controllers::rows`, `r2r-interface`) are each a `Row<A>`, the
//! common facts plus `access: A`, which says where the value lives. The
//! check of a value against its row, and its message, are written here
//! once ([`Row::refusal`], [`Row::check`]).

use super::value::{Range, Value, VarType, Variability};
use super::FieldError;
use crate::numbers::Short;

/// What a variable is to the importer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
    /// Continuous states, their derivatives and the event indicators
    /// (Model Exchange).
    Local,
}

impl Causality {
    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        }
    }
}

/// One variable's facts, and where its value lives (`access`).
#[derive(Clone, Copy)]
pub struct Row<A> {
    /// The whole name (`n`, `web.E`), or its last part for a row of each
    /// roll or span (`R0` of `<roll>.R0`).
    pub name: &'static str,
    pub ty: VarType,
    pub unit: Option<&'static str>,
    /// Reals must also be finite.
    pub range: Range,
    pub causality: Causality,
    /// Parameters: `Fixed` or `Tunable`; inputs and outputs: `Continuous`
    /// (Reals) or `Discrete`.
    pub variability: Variability,
    pub description: &'static str,
    pub access: A,
}

impl<A> std::fmt::Debug for Row<A> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Row")
            .field("name", &self.name)
            .finish_non_exhaustive()
    }
}

impl<A> Row<A> {
    /// Why `value` may not be this variable's (its type, finiteness and
    /// range), or `None`.
    pub fn refusal(&self, value: Value) -> Option<String> {
        if value.ty() != self.ty {
            return Some(format!("must be a {}", self.ty.name()));
        }
        (!self.range.admits(value)).then(|| self.range.rule(self.ty))
    }

    /// `value` for the variable named `name` (this row's, in its machine),
    /// or the error naming it, the reason and the value.
    pub fn check(&self, name: &str, value: Value) -> Result<(), FieldError> {
        match self.refusal(value) {
            None => Ok(()),
            Some(why) if value.ty() != self.ty => Err(FieldError::new(
                name,
                format!("{why} (got a {})", value.ty().name()),
            )),
            Some(why) => Err(FieldError::new(
                name,
                format!("{why} (got {})", shown(value)),
            )),
        }
    }

    /// The same facts with another access.
    pub const fn with<B: Copy>(&self, access: B) -> Row<B>
    where
        A: Copy,
    {
        Row {
            name: self.name,
            ty: self.ty,
            unit: self.unit,
            range: self.range,
            causality: self.causality,
            variability: self.variability,
            description: self.description,
            access,
        }
    }
}

/// A value as a message shows it (`-1`, `NaN`, `true`).
pub fn shown(v: Value) -> String {
    match v {
        Value::Real(x) if x.is_finite() => Short(x).to_string(),
        Value::Real(x) => x.to_string(),
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => b.to_string(),
    }
}

/// A row with the defaults of most: a fixed Real parameter of no range.
pub const fn parameter<A: Copy>(name: &'static str, unit: &'static str, access: A) -> Row<A> {
    Row {
        name,
        ty: VarType::Real,
        unit: Some(unit),
        range: Range::NONE,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        description: "",
        access,
    }
}

/// A continuous Real input of no range.
pub const fn input<A: Copy>(name: &'static str, unit: &'static str, access: A) -> Row<A> {
    Row {
        causality: Causality::Input,
        variability: Variability::Continuous,
        ..parameter(name, unit, access)
    }
}

/// A continuous Real output.
pub const fn output<A: Copy>(name: &'static str, unit: &'static str, access: A) -> Row<A> {
    Row {
        causality: Causality::Output,
        variability: Variability::Continuous,
        ..parameter(name, unit, access)
    }
}

/// A discrete Boolean output.
pub const fn flag<A: Copy>(name: &'static str, access: A) -> Row<A> {
    Row {
        ty: VarType::Boolean,
        unit: None,
        causality: Causality::Output,
        variability: Variability::Discrete,
        ..parameter(name, "", access)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_refusal_names_the_variable_the_rule_and_the_value() {
        let r = Row {
            range: Range::POSITIVE,
            ..parameter("L", "m", ())
        };
        let e = r
            .check("span[2].L", Value::Real(-1.5))
            .expect_err("refused");
        assert_eq!(
            e.to_string(),
            "span[2].L: must be finite and > 0 (got -1.5)"
        );
        let e = r
            .check("span[2].L", Value::Real(f64::NAN))
            .expect_err("NaN");
        assert_eq!(e.to_string(), "span[2].L: must be finite and > 0 (got NaN)");
        let e = r.check("span[2].L", Value::Integer(1)).expect_err("type");
        assert_eq!(e.to_string(), "span[2].L: must be a Real (got a Integer)");
        assert!(r.check("span[2].L", Value::Real(1e-300)).is_ok());
    }
}
