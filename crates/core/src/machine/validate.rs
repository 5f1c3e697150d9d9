//! Validation of a machine description: every per-field rule comes from
//! the parameter rows (`parameters.rs`); only the rules between fields and
//! the structure (names, counts, roll order and kinds, which optional
//! fields a roll needs, core below radius) are written here.

use super::{FieldError, InvalidMachine, Machine, ParamRef, RollKind};

fn is_identifier(s: &str) -> bool {
    !s.is_empty() && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

impl Machine {
    /// Every invalid field with its reason.
    pub fn validate(&self) -> Result<(), InvalidMachine> {
        let mut errs = Vec::new();
        let mut err = |field: String, reason: &str| errs.push(FieldError::new(field, reason));

        if !is_identifier(&self.name) {
            err(
                "name".into(),
                "must be a non-empty identifier ([A-Za-z0-9_])",
            );
        }
        let nr = self.rolls.len();
        if nr < 2 {
            err(
                "roll".into(),
                "a machine needs at least 2 rolls (unwinder and rewinder)",
            );
        }
        if self.spans.len() + 1 != nr {
            err(
                "span".into(),
                &format!(
                    "there must be one span fewer than rolls ({} rolls, {} spans)",
                    nr,
                    self.spans.len()
                ),
            );
        }
        for (k, r) in self.rolls.iter().enumerate() {
            let f = |field: &str| format!("{}.{}", r.name, field);
            if !is_identifier(&r.name) || r.name.starts_with("span") || r.name.starts_with("web") {
                err(
                    format!("roll[{}].name", k + 1),
                    "must be a non-empty identifier ([A-Za-z0-9_]) not starting with 'span' or 'web'",
                );
            }
            if self.rolls[..k].iter().any(|o| o.name == r.name) {
                err(f("name"), "duplicate roll name");
            }
            let (first, last) = (k == 0, k + 1 == nr);
            if first && r.kind != RollKind::Unwinder {
                err(f("kind"), "the first roll must be the unwinder");
            }
            if last && r.kind != RollKind::Rewinder {
                err(f("kind"), "the last roll must be the rewinder");
            }
            if !first && r.kind == RollKind::Unwinder {
                err(f("kind"), "only the first roll may be an unwinder");
            }
            if !last && r.kind == RollKind::Rewinder {
                err(f("kind"), "only the last roll may be a rewinder");
            }
            let core = [("Rc", r.Rc), ("rho_r", r.rho_r), ("W", r.W)];
            if r.kind.is_winder() {
                for (name, value) in core {
                    if value.is_none() {
                        err(f(name), "required for a winder");
                    }
                }
                if r.J_roll.is_some() {
                    err(
                        f("J_roll"),
                        "not used by a winder (its inertia follows from Rc, rho_r, W)",
                    );
                }
                if let Some(rc) = r.Rc.filter(|rc| rc.is_finite() && r.R0.is_finite()) {
                    if r.kind == RollKind::Unwinder && rc >= r.R0 {
                        err(
                            f("Rc"),
                            "the unwinder's core radius must be below its initial radius R0",
                        );
                    }
                    if r.kind == RollKind::Rewinder && rc > r.R0 {
                        err(
                            f("Rc"),
                            "the rewinder's core radius must not exceed its initial radius R0",
                        );
                    }
                }
            } else {
                if r.J_roll.is_none() {
                    err(f("J_roll"), "required for an idler or driven roll");
                }
                for (name, value) in core {
                    if value.is_some() {
                        err(
                            f(name),
                            "only winders have a core (idlers and driven rolls use J_roll)",
                        );
                    }
                }
            }
        }

        // The line's geometry, dancers and load cells (LINES.md).
        self.validate_line(&mut |field, reason| errs.push(super::line::field_error(field, reason)));
        self.validate_traction(&mut |field, reason| {
            errs.push(super::line::field_error(field, reason))
        });
        self.validate_brake(&mut |field, reason| {
            errs.push(super::line::field_error(field, reason))
        });
        // A span length left to a geometry that has no web path is NaN, and
        // the path's own error says why; only that NaN is passed over (any
        // other NaN, a dancer's M or a roll's x, its row refuses).
        let no_path = self.has_geometry() && self.geometric_lengths().is_none();

        // Every field against its row.
        for p in self.parameter_list() {
            if let Some(value) = self.parameter(p.at) {
                let is_length =
                    matches!(p.row.access, super::Access::Span(..)) && p.row.name == "L";
                if no_path && is_length && matches!(value, super::Value::Real(x) if x.is_nan()) {
                    continue;
                }
                if let Err(e) = p.row.check(&p.name, value) {
                    errs.push(e);
                }
            }
        }

        if errs.is_empty() {
            Ok(())
        } else {
            Err(InvalidMachine(errs))
        }
    }

    /// The reference of the parameter named `name` (`span[2].L`), if any.
    pub fn parameter_ref(&self, name: &str) -> Option<ParamRef> {
        self.parameter_list()
            .into_iter()
            .find(|p| p.name == name)
            .map(|p| p.at)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each row refuses a value just outside its range, in a machine that
    /// is otherwise valid, and names the field.
    #[test]
    fn every_bounded_row_refuses_its_bound() {
        let m = Machine::preset("uflex").expect("preset");
        let mut checked = 0;
        for p in m.parameter_list() {
            let range = p.row.range;
            let outside = match (range.min, range.max) {
                (Some(a), _) if range.min_exclusive => a,
                (Some(a), _) => a - 1.0,
                (None, Some(b)) => b + 1.0,
                (None, None) => continue,
            };
            let value = match p.row.ty {
                super::super::VarType::Real => super::super::Value::Real(outside),
                super::super::VarType::Integer => super::super::Value::Integer(outside as i64),
                super::super::VarType::Boolean => continue,
            };
            let mut bad = m.clone();
            assert!(bad.set_parameter(p.at, value).is_err(), "{}", p.name);
            // Written around the row check, validation must catch it too.
            let row = p.row;
            match (row.access, value) {
                (super::super::Access::Machine(_, set), v)
                | (super::super::Access::MachineIf(_, set), v) => set(&mut bad, v).expect("type"),
                (super::super::Access::Roll(a), v) => {
                    (a.set)(&mut bad.rolls[p.at.at], v).expect("type")
                }
                (super::super::Access::Span(_, set), v) => {
                    set(&mut bad.spans[p.at.at], v).expect("type")
                }
            }
            // An enum cannot hold an invalid value (control_mode): nothing
            // to validate then; its row refused the value above.
            if bad.parameter(p.at) != Some(value) {
                continue;
            }
            let errs = bad.validate().expect_err(&p.name);
            assert!(
                errs.iter().any(|e| e.field == p.name),
                "{}: {errs:?}",
                p.name
            );
            checked += 1;
        }
        assert!(checked > 40, "{checked}");
    }
}
