//! The vocabulary of a variable's facts: its type, a value of that type, its
//! declared range and its variability. It sits at the bottom of the crate
//! (beside the parameter rows of `parameters.rs`, which need it) so that the
//! rows, the interface table and every face over it share one set of words;
//! `crate::interface` re-exports it.

use crate::numbers::Short;
use std::fmt;

/// Base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
}

impl VarType {
    /// The name FMI and the documentation use.
    pub fn name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
        }
    }
}

/// How a variable may change: parameters are fixed (set before the run) or
/// tunable (between steps); inputs and outputs are continuous (Reals) or
/// discrete (the others).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

impl Variability {
    pub fn name(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// A value of one of the three types the machine and the FMUs use.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i64),
    Boolean(bool),
}

/// A value of another type than the one asked for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct WrongType {
    pub expected: VarType,
    pub found: VarType,
}

impl fmt::Display for WrongType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "a {} value where a {} is expected",
            self.found.name(),
            self.expected.name()
        )
    }
}

impl std::error::Error for WrongType {}

impl Value {
    pub fn ty(self) -> VarType {
        match self {
            Value::Real(_) => VarType::Real,
            Value::Integer(_) => VarType::Integer,
            Value::Boolean(_) => VarType::Boolean,
        }
    }

    /// As a number (Booleans as 0 and 1), for range checks and messages.
    pub fn to_f64(self) -> f64 {
        match self {
            Value::Real(x) => x,
            Value::Integer(i) => i as f64,
            Value::Boolean(b) => f64::from(u8::from(b)),
        }
    }

    fn wrong(self, expected: VarType) -> WrongType {
        WrongType {
            expected,
            found: self.ty(),
        }
    }

    pub fn real(self) -> Result<f64, WrongType> {
        match self {
            Value::Real(x) => Ok(x),
            v => Err(v.wrong(VarType::Real)),
        }
    }

    pub fn integer(self) -> Result<i64, WrongType> {
        match self {
            Value::Integer(i) => Ok(i),
            v => Err(v.wrong(VarType::Integer)),
        }
    }

    pub fn boolean(self) -> Result<bool, WrongType> {
        match self {
            Value::Boolean(b) => Ok(b),
            v => Err(v.wrong(VarType::Boolean)),
        }
    }
}

/// Declared range; `*_exclusive` marks the physics' strict bounds (`> 0`),
/// which FMI's min/max cannot say: the description declares the bound, the
/// setter and the validation refuse it.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Range {
    pub min: Option<f64>,
    pub min_exclusive: bool,
    pub max: Option<f64>,
    pub max_exclusive: bool,
}

impl Range {
    pub const NONE: Range = Range {
        min: None,
        min_exclusive: false,
        max: None,
        max_exclusive: false,
    };
    pub const POSITIVE: Range = Range {
        min: Some(0.0),
        min_exclusive: true,
        max: None,
        max_exclusive: false,
    };
    pub const NON_NEGATIVE: Range = Range {
        min: Some(0.0),
        min_exclusive: false,
        max: None,
        max_exclusive: false,
    };
    pub const UNIT_INTERVAL: Range = Range::closed(0.0, 1.0);
    pub const OPEN_UNIT_INTERVAL: Range = Range {
        min: Some(0.0),
        min_exclusive: true,
        max: Some(1.0),
        max_exclusive: true,
    };
    pub const fn closed(min: f64, max: f64) -> Range {
        Range {
            min: Some(min),
            min_exclusive: false,
            max: Some(max),
            max_exclusive: false,
        }
    }
    pub const fn at_least(min: f64) -> Range {
        Range {
            min: Some(min),
            min_exclusive: false,
            max: None,
            max_exclusive: false,
        }
    }

    pub fn is_bounded(&self) -> bool {
        self.min.is_some() || self.max.is_some()
    }

    /// `x` lies inside the range (NaN never does).
    pub fn contains(&self, x: f64) -> bool {
        let above_min = match self.min {
            Some(m) if self.min_exclusive => x > m,
            Some(m) => x >= m,
            None => !x.is_nan(),
        };
        let below_max = match self.max {
            Some(m) if self.max_exclusive => x < m,
            Some(m) => x <= m,
            None => !x.is_nan(),
        };
        above_min && below_max
    }

    /// Why `x` is outside the range, or `None` when it is inside.
    pub fn violation(&self, x: f64) -> Option<String> {
        (!self.contains(x)).then(|| self.describe())
    }

    /// The bound alone: "> 0", "in [0, 1]", "" when unbounded.
    fn bound_text(&self) -> String {
        let lo = |a: f64| {
            format!(
                "{} {}",
                if self.min_exclusive { ">" } else { ">=" },
                Short(a)
            )
        };
        let hi = |b: f64| {
            format!(
                "{} {}",
                if self.max_exclusive { "<" } else { "<=" },
                Short(b)
            )
        };
        match (self.min, self.max) {
            (Some(a), Some(b)) => format!(
                "in {}{}, {}{}",
                if self.min_exclusive { "(" } else { "[" },
                Short(a),
                Short(b),
                if self.max_exclusive { ")" } else { "]" }
            ),
            (Some(a), None) => lo(a),
            (None, Some(b)) => hi(b),
            (None, None) => String::new(),
        }
    }

    /// "must be > 0", "must be in [0, 1]", ...
    pub fn describe(&self) -> String {
        if self.is_bounded() {
            format!("must be {}", self.bound_text())
        } else {
            "any finite value".to_string()
        }
    }

    /// The validation's reason for a value of type `ty` outside the range
    /// (or not finite): "must be finite and > 0", "must be an integer from 2
    /// to 5000", ...
    pub fn rule(&self, ty: VarType) -> String {
        match (ty, self.min, self.max) {
            (VarType::Integer, Some(a), Some(b)) => format!("must be an integer from {a} to {b}"),
            (VarType::Integer, _, _) if self.is_bounded() => {
                format!("must be an integer {}", self.bound_text())
            }
            (VarType::Real, _, _) if self.is_bounded() => {
                format!("must be finite and {}", self.bound_text())
            }
            (VarType::Real, _, _) => "must be finite".to_string(),
            _ => "any value".to_string(),
        }
    }

    /// Whether `value` satisfies the range and, for Reals, is finite.
    pub fn admits(&self, value: Value) -> bool {
        match value {
            Value::Real(x) => x.is_finite() && self.contains(x),
            Value::Integer(i) => self.contains(i as f64),
            Value::Boolean(_) => true,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_describe_their_bounds() {
        assert_eq!(
            Range::POSITIVE.violation(0.0).as_deref(),
            Some("must be > 0")
        );
        assert_eq!(Range::POSITIVE.violation(1e-300), None);
        assert_eq!(
            Range::UNIT_INTERVAL.violation(1.5).as_deref(),
            Some("must be in [0, 1]")
        );
        assert_eq!(
            Range::OPEN_UNIT_INTERVAL.violation(1.0).as_deref(),
            Some("must be in (0, 1)")
        );
        assert_eq!(
            Range::closed(2.0, 5000.0).violation(1.0).as_deref(),
            Some("must be in [2, 5000]")
        );
        assert!(Range::NONE.violation(f64::NAN).is_some());
        assert_eq!(
            Range::closed(2.0, 5000.0).rule(VarType::Integer),
            "must be an integer from 2 to 5000"
        );
        assert_eq!(
            Range::POSITIVE.rule(VarType::Real),
            "must be finite and > 0"
        );
        assert_eq!(Range::NONE.rule(VarType::Real), "must be finite");
        assert!(!Range::NONE.admits(Value::Real(f64::INFINITY)));
        assert!(Range::at_least(1.0).admits(Value::Integer(1)));
        assert!(!Range::at_least(1.0).admits(Value::Integer(0)));
    }

    #[test]
    fn values_refuse_the_wrong_type() {
        assert_eq!(Value::Real(1.5).real(), Ok(1.5));
        let e = Value::Boolean(true).integer().unwrap_err();
        assert_eq!(e.to_string(), "a Boolean value where a Integer is expected");
    }
}
