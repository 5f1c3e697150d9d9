//! Why a machine description or a parameter value was refused.

use std::fmt;
use std::ops::Deref;

/// One invalid field: its variable name (`span[2].L`, `web.E`, `n`) and the
/// reason.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FieldError {
    pub field: String,
    pub reason: String,
}

impl FieldError {
    pub fn new(field: impl Into<String>, reason: impl Into<String>) -> FieldError {
        FieldError {
            field: field.into(),
            reason: reason.into(),
        }
    }
}

impl fmt::Display for FieldError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.field, self.reason)
    }
}

impl std::error::Error for FieldError {}

/// Every invalid field of a machine (never empty).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InvalidMachine(pub Vec<FieldError>);

impl Deref for InvalidMachine {
    type Target = [FieldError];
    fn deref(&self) -> &[FieldError] {
        &self.0
    }
}

impl fmt::Display for InvalidMachine {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let parts: Vec<String> = self.0.iter().map(|e| e.to_string()).collect();
        write!(f, "invalid machine description: {}", parts.join("; "))
    }
}

impl std::error::Error for InvalidMachine {}

impl From<FieldError> for InvalidMachine {
    fn from(e: FieldError) -> InvalidMachine {
        InvalidMachine(vec![e])
    }
}

/// Why a machine description was refused: a TOML error, or every invalid field.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum MachineError {
    Parse(toml::de::Error),
    Invalid(InvalidMachine),
}

impl fmt::Display for MachineError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MachineError::Parse(e) => write!(f, "machine description: {e}"),
            MachineError::Invalid(errs) => errs.fmt(f),
        }
    }
}

impl std::error::Error for MachineError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            MachineError::Parse(e) => Some(e),
            MachineError::Invalid(e) => Some(e),
        }
    }
}

impl From<InvalidMachine> for MachineError {
    fn from(e: InvalidMachine) -> MachineError {
        MachineError::Invalid(e)
    }
}
