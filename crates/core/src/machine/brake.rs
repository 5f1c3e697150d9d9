//! A braked idler's breakaway torque (MODEL.md §2): the key `C_static` of
//! a roll, its row and the rules between it and the other keys.
//!
//! With `C_static` the roll's friction is exact Coulomb with stiction: it
//! turns against `C*sign` of its turning direction, or is held at rest
//! while the torque on it stays within `C_static`. Only idlers take it: a
//! winder or a driven roll has a motor that sets its speed, a dancer's roll
//! rides on a guide whose own stops are events already (LINES.md §2), and
//! the web slipping over a held roll (`mu` on the same roll) is refused
//! rather than left untested.

use super::line_rows::{on, row};
use super::parameters::{ParameterRow, Rolls};
use super::value::{Range, Value};
use super::{Machine, Roll, RollKind};
use crate::numbers::Short;

impl Roll {
    /// The roll's brake holds it at rest (`C_static` given).
    pub fn has_brake(&self) -> bool {
        self.C_static.is_some()
    }
}

impl Machine {
    /// The rolls with a breakaway torque, in web order.
    pub fn braked_rolls(&self) -> impl Iterator<Item = usize> + '_ {
        self.rolls
            .iter()
            .enumerate()
            .filter(|(_, r)| r.has_brake())
            .map(|(k, _)| k)
    }

    /// The rules between `C_static` and the other keys; its own range
    /// (finite, `>= 0`) is its row's.
    pub(super) fn validate_brake(&self, err: &mut dyn FnMut(String, String)) {
        for r in &self.rolls {
            let Some(c_static) = r.C_static else {
                continue;
            };
            let field = format!("{}.C_static", r.name);
            if r.kind != RollKind::Idler {
                err(
                    field.clone(),
                    format!(
                        "only an idler takes a breakaway torque, and '{}' is a {} (a motor \
                         sets a winder's or a driven roll's speed; a dancer's guide has its \
                         own stops)",
                        r.name,
                        r.kind.name()
                    ),
                );
            }
            if c_static.is_finite() && c_static < r.C {
                err(
                    field.clone(),
                    format!(
                        "{} is below C = {}: the breakaway torque must not be less than the \
                         running one (MODEL.md §2)",
                        Short(c_static),
                        Short(r.C)
                    ),
                );
            }
            if r.has_traction() {
                err(
                    field.clone(),
                    "not available together with mu on the same roll: the web slipping \
                     over a held roll is not modelled"
                        .into(),
                );
            }
            if !self.parameters.r2r_coupled {
                err(
                    field,
                    "not available with r2r_coupled = false: prescribed transport sets \
                     every roll's speed"
                        .into(),
                );
            }
        }
    }
}

/// `<roll>.C_static`: in the table of the rolls that give it.
pub const C_STATIC: ParameterRow = ParameterRow {
    range: Range::NON_NEGATIVE,
    variability: super::Variability::Fixed,
    description: "breakaway (static) friction torque of a braked idler, at least C: the roll is held at rest while the torque on it stays within it, and turns against exactly C otherwise (MODEL.md §2)",
    ..row(
        "C_static",
        "N.m",
        on(
            Rolls::Braked,
            |r| r.C_static.map(Value::Real),
            |r, v| v.real().map(|x| r.C_static = Some(x)),
        ),
    )
};
