//! The typed keys of the model's outputs and inputs: each output of a span
//! or a roll and each kind of input is one enum variant, with its name
//! (FMU.md) written here once. The Jacobian's rows and columns
//! ([`Model::output_keys`], [`Model::input_keys`]), the interface's rows and
//! its ModelStructure all address them by key, so a rename changes every
//! user at once and a missing or extra key is a compile error in a `match`.

use super::{
    DancerOutputs, InputValues, LoadCellOutputs, Model, RollOutputs, SpanOutputs, TractionOutputs,
};
use crate::machine::{DancerType, Machine, Value};

/// The outputs of a span, in FMU.md order; the Real ones first, in the
/// order of [`SpanOutputs::values`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum SpanOutput {
    T,
    V,
    VStar,
    W25,
    W50,
    W75,
    WProbe,
    W50Rel,
    E,
    F1,
    Slack,
    /// `span[i].broken` (Boolean; LINES.md §5): only in the table of a
    /// machine whose web can break, so not in [`SpanOutput::ALL`].
    Broken,
}

/// The outputs of a dancer (LINES.md §2), in FMU.md order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum DancerOutput {
    Q,
    QDot,
    FWeb,
    /// Integer -1, 0, +1.
    AtStop,
}

impl DancerOutput {
    pub const ALL: [DancerOutput; 4] = [
        DancerOutput::Q,
        DancerOutput::QDot,
        DancerOutput::FWeb,
        DancerOutput::AtStop,
    ];
    /// The Real ones: the Jacobian's rows of one dancer.
    pub const REAL: [DancerOutput; 3] = [DancerOutput::Q, DancerOutput::QDot, DancerOutput::FWeb];

    pub const fn name(self) -> &'static str {
        match self {
            DancerOutput::Q => "q",
            DancerOutput::QDot => "qdot",
            DancerOutput::FWeb => "F_web",
            DancerOutput::AtStop => "at_stop",
        }
    }

    pub fn get(self, d: &DancerOutputs) -> Value {
        Value::Real(match self {
            DancerOutput::Q => d.q,
            DancerOutput::QDot => d.qdot,
            DancerOutput::FWeb => d.F_web,
            DancerOutput::AtStop => return Value::Integer(i64::from(d.at_stop)),
        })
    }
}

/// The outputs of a load cell (LINES.md §4), in FMU.md order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum LoadCellOutput {
    Fx,
    Fy,
    Flc,
    TInd,
}

impl LoadCellOutput {
    pub const ALL: [LoadCellOutput; 4] = [
        LoadCellOutput::Fx,
        LoadCellOutput::Fy,
        LoadCellOutput::Flc,
        LoadCellOutput::TInd,
    ];

    pub const fn name(self) -> &'static str {
        match self {
            LoadCellOutput::Fx => "F_x",
            LoadCellOutput::Fy => "F_y",
            LoadCellOutput::Flc => "F_lc",
            LoadCellOutput::TInd => "T_ind",
        }
    }

    pub fn get(self, c: &LoadCellOutputs) -> Value {
        Value::Real(match self {
            LoadCellOutput::Fx => c.F_x,
            LoadCellOutput::Fy => c.F_y,
            LoadCellOutput::Flc => c.F_lc,
            LoadCellOutput::TInd => c.T_ind,
        })
    }
}

/// The outputs of a roll with traction (LINES.md §3), in FMU.md order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum TractionOutput {
    VWeb,
    /// Integer -1, 0, +1.
    Slip,
    MuEff,
    /// Only with air entrainment.
    HAir,
}

impl TractionOutput {
    pub const ALL: [TractionOutput; 4] = [
        TractionOutput::VWeb,
        TractionOutput::Slip,
        TractionOutput::MuEff,
        TractionOutput::HAir,
    ];
    /// The Real ones: the Jacobian's rows of one traction roll (`h_air`
    /// only with air entrainment).
    pub const REAL: [TractionOutput; 3] = [
        TractionOutput::VWeb,
        TractionOutput::MuEff,
        TractionOutput::HAir,
    ];

    pub const fn name(self) -> &'static str {
        match self {
            TractionOutput::VWeb => "V_web",
            TractionOutput::Slip => "slip",
            TractionOutput::MuEff => "mu_eff",
            TractionOutput::HAir => "h_air",
        }
    }

    pub fn get(self, t: &TractionOutputs) -> Value {
        Value::Real(match self {
            TractionOutput::VWeb => t.V_web,
            TractionOutput::Slip => return Value::Integer(i64::from(t.slip)),
            TractionOutput::MuEff => t.mu_eff,
            TractionOutput::HAir => t.h_air,
        })
    }

    /// Whether a machine has it on each traction roll.
    pub fn applies(self, machine: &Machine) -> bool {
        self != TractionOutput::HAir || machine.web.sigma_air.is_some()
    }
}

/// The outputs of a roll, in FMU.md order (that of [`RollOutputs::values`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum RollOutput {
    Omega,
    Theta,
    R,
    J,
    V,
    TauMotor,
}

impl SpanOutput {
    pub const ALL: [SpanOutput; 11] = [
        SpanOutput::T,
        SpanOutput::V,
        SpanOutput::VStar,
        SpanOutput::W25,
        SpanOutput::W50,
        SpanOutput::W75,
        SpanOutput::WProbe,
        SpanOutput::W50Rel,
        SpanOutput::E,
        SpanOutput::F1,
        SpanOutput::Slack,
    ];
    /// The Real outputs: the Jacobian's rows of one span.
    pub const REAL: [SpanOutput; 10] = [
        SpanOutput::T,
        SpanOutput::V,
        SpanOutput::VStar,
        SpanOutput::W25,
        SpanOutput::W50,
        SpanOutput::W75,
        SpanOutput::WProbe,
        SpanOutput::W50Rel,
        SpanOutput::E,
        SpanOutput::F1,
    ];

    /// The name's last part: `span[i].<name>`.
    pub const fn name(self) -> &'static str {
        match self {
            SpanOutput::T => "T",
            SpanOutput::V => "v",
            SpanOutput::VStar => "v_star",
            SpanOutput::W25 => "w_25",
            SpanOutput::W50 => "w_50",
            SpanOutput::W75 => "w_75",
            SpanOutput::WProbe => "w_probe",
            SpanOutput::W50Rel => "w_50_rel",
            SpanOutput::E => "E",
            SpanOutput::F1 => "f1",
            SpanOutput::Slack => "slack",
            SpanOutput::Broken => "broken",
        }
    }

    /// This output of `s`.
    pub fn get(self, s: &SpanOutputs) -> Value {
        Value::Real(match self {
            SpanOutput::T => s.T,
            SpanOutput::V => s.v,
            SpanOutput::VStar => s.v_star,
            SpanOutput::W25 => s.w_25,
            SpanOutput::W50 => s.w_50,
            SpanOutput::W75 => s.w_75,
            SpanOutput::WProbe => s.w_probe,
            SpanOutput::W50Rel => s.w_50_rel,
            SpanOutput::E => s.E,
            SpanOutput::F1 => s.f1,
            SpanOutput::Slack => return Value::Boolean(s.slack),
            SpanOutput::Broken => return Value::Boolean(s.broken),
        })
    }
}

impl RollOutput {
    pub const ALL: [RollOutput; 6] = [
        RollOutput::Omega,
        RollOutput::Theta,
        RollOutput::R,
        RollOutput::J,
        RollOutput::V,
        RollOutput::TauMotor,
    ];

    /// The name's last part: `<roll>.<name>`.
    pub const fn name(self) -> &'static str {
        match self {
            RollOutput::Omega => "omega",
            RollOutput::Theta => "theta",
            RollOutput::R => "R",
            RollOutput::J => "J",
            RollOutput::V => "V",
            RollOutput::TauMotor => "tau_motor",
        }
    }

    /// This output of `r`.
    pub fn get(self, r: &RollOutputs) -> Value {
        Value::Real(match self {
            RollOutput::Omega => r.omega,
            RollOutput::Theta => r.theta,
            RollOutput::R => r.R,
            RollOutput::J => r.J,
            RollOutput::V => r.V,
            RollOutput::TauMotor => r.tau_motor,
        })
    }
}

/// One output of one machine: of span `i` or of roll `k` (web order).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum OutputKey {
    Span(usize, SpanOutput),
    Roll(usize, RollOutput),
    /// Of the dancer on roll `k` (named `<roll>.q`).
    Dancer(usize, DancerOutput),
    /// Of the load cell on roll `k` (named `<roll>.F_x`).
    LoadCell(usize, LoadCellOutput),
    /// Of the traction roll `k` (named `<roll>.V_web`).
    Traction(usize, TractionOutput),
}

/// The kinds of input (FMU.md "Inputs"), in the order of the variable
/// table and of the Jacobian's input columns.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum InputKind {
    /// `<roll>.tau`, one per roll (the FMU has those of the motor rolls).
    Torque,
    /// `span[i].disturbance`, one per span.
    Disturbance,
    /// `v_ref`, one per machine.
    SpeedReference,
    /// `span[i].disturbance_rate`, one per span: the disturbance's rate as a
    /// value, for Model Exchange (no input derivatives there).
    DisturbanceRate,
    /// `v_ref_rate`, one per machine: `v_ref`'s rate as a value.
    SpeedReferenceRate,
    /// `<roll>.F`, the loading force of each linear dancer (LINES.md §2).
    DancerForce,
    /// `<roll>.tau`, the loading torque of each pendulum dancer (a dancer
    /// has no motor, so the name is free).
    DancerTorque,
    /// `<roll>.N_nip`, the load of each nip (LINES.md §3), `>= 0`; in the
    /// loads' slot (a nip's roll is no dancer).
    NipLoad,
}

/// Whose an input (or any per-item variable) is: the machine's (one), each
/// roll's (`<roll>.<name>`) or each span's (`span[i].<name>`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Owner {
    Machine,
    Roll,
    Span,
}

impl InputKind {
    pub const ALL: [InputKind; 8] = [
        InputKind::Torque,
        InputKind::Disturbance,
        InputKind::SpeedReference,
        InputKind::DisturbanceRate,
        InputKind::SpeedReferenceRate,
        InputKind::DancerForce,
        InputKind::DancerTorque,
        InputKind::NipLoad,
    ];

    /// Whether item `at` of `machine` has this input: every roll has a
    /// torque column (idlers' are zero, as before), but only a dancer of
    /// the right kind has a loading input.
    pub fn applies(self, machine: &Machine, at: usize) -> bool {
        let dancer = || machine.rolls.get(at).and_then(|r| r.dancer_type());
        match self {
            InputKind::DancerForce => dancer() == Some(DancerType::Linear),
            InputKind::DancerTorque => dancer() == Some(DancerType::Pendulum),
            InputKind::NipLoad => machine.rolls.get(at).is_some_and(|r| r.has_nip()),
            _ => true,
        }
    }

    /// The name's last part (`tau`), or the whole name (`v_ref`).
    pub const fn name(self) -> &'static str {
        match self {
            InputKind::Torque => "tau",
            InputKind::Disturbance => "disturbance",
            InputKind::SpeedReference => "v_ref",
            InputKind::DisturbanceRate => "disturbance_rate",
            InputKind::SpeedReferenceRate => "v_ref_rate",
            InputKind::DancerForce => "F",
            InputKind::DancerTorque => "tau",
            InputKind::NipLoad => "N_nip",
        }
    }

    pub const fn owner(self) -> Owner {
        match self {
            InputKind::Torque
            | InputKind::DancerForce
            | InputKind::DancerTorque
            | InputKind::NipLoad => Owner::Roll,
            InputKind::Disturbance | InputKind::DisturbanceRate => Owner::Span,
            InputKind::SpeedReference | InputKind::SpeedReferenceRate => Owner::Machine,
        }
    }
}

impl Owner {
    /// The name of item `at`'s variable `name` in `machine`.
    pub fn variable_name(self, machine: &Machine, at: usize, name: &str) -> String {
        match self {
            Owner::Machine => name.to_string(),
            Owner::Roll => match machine.rolls.get(at) {
                Some(r) => format!("{}.{name}", r.name),
                None => format!("roll[{}].{name}", at + 1),
            },
            Owner::Span => format!("{}.{name}", Machine::span_name(at)),
        }
    }
}

impl OutputKey {
    /// The output's name in `machine` (`span[1].T`, `unwinder.omega`).
    pub fn name(self, machine: &Machine) -> String {
        match self {
            OutputKey::Span(i, o) => Owner::Span.variable_name(machine, i, o.name()),
            OutputKey::Roll(k, o) => Owner::Roll.variable_name(machine, k, o.name()),
            OutputKey::Dancer(k, o) => Owner::Roll.variable_name(machine, k, o.name()),
            OutputKey::LoadCell(k, o) => Owner::Roll.variable_name(machine, k, o.name()),
            OutputKey::Traction(k, o) => Owner::Roll.variable_name(machine, k, o.name()),
        }
    }
}

impl InputValues {
    /// The value of input `kind` of item `at` (0 for the machine's own).
    pub fn get(&self, kind: InputKind, at: usize) -> Option<f64> {
        match kind {
            InputKind::Torque => self.tau.get(at).copied(),
            InputKind::Disturbance => self.disturbance.get(at).copied(),
            InputKind::SpeedReference => Some(self.v_ref),
            InputKind::DisturbanceRate => self.disturbance_rate.get(at).copied(),
            InputKind::SpeedReferenceRate => Some(self.v_ref_rate),
            InputKind::DancerForce | InputKind::DancerTorque | InputKind::NipLoad => {
                self.load.get(at).copied()
            }
        }
    }

    /// Its slot.
    pub fn slot(&mut self, kind: InputKind, at: usize) -> Option<&mut f64> {
        match kind {
            InputKind::Torque => self.tau.get_mut(at),
            InputKind::Disturbance => self.disturbance.get_mut(at),
            InputKind::SpeedReference => Some(&mut self.v_ref),
            InputKind::DisturbanceRate => self.disturbance_rate.get_mut(at),
            InputKind::SpeedReferenceRate => Some(&mut self.v_ref_rate),
            InputKind::DancerForce | InputKind::DancerTorque | InputKind::NipLoad => {
                self.load.get_mut(at)
            }
        }
    }
}

impl Model {
    /// The inputs in the order of the columns of [`super::Jacobian::b`] and
    /// `d`: per [`InputKind`] in its order, every item of its owner (every
    /// roll's torque, idlers' included: their columns are zero).
    pub fn input_keys(&self) -> Vec<(InputKind, usize)> {
        let m = &self.machine;
        InputKind::ALL
            .iter()
            .flat_map(|&kind| {
                let count = match kind.owner() {
                    Owner::Machine => 1,
                    Owner::Roll => m.rolls.len(),
                    Owner::Span => m.spans.len(),
                };
                (0..count)
                    .filter(move |&at| kind.applies(m, at))
                    .map(move |at| (kind, at))
            })
            .collect()
    }

    /// The Real outputs in the order of the rows of [`super::Jacobian::c`]
    /// and `d` and of [`Model::flatten_outputs`]: every span's
    /// ([`SpanOutput::REAL`]), then every roll's (`tau_motor` of idlers
    /// included; it is 0).
    pub fn output_keys(&self) -> Vec<OutputKey> {
        let spans = (0..self.machine.spans.len())
            .flat_map(|i| SpanOutput::REAL.map(|o| OutputKey::Span(i, o)));
        let rolls = (0..self.machine.rolls.len())
            .flat_map(|k| RollOutput::ALL.map(|o| OutputKey::Roll(k, o)));
        // The real line's after the thesis line's, so those keep their rows.
        let dancers = self
            .machine
            .dancers()
            .flat_map(|k| DancerOutput::REAL.map(|o| OutputKey::Dancer(k, o)));
        let cells = self
            .machine
            .load_cells()
            .flat_map(|k| LoadCellOutput::ALL.map(|o| OutputKey::LoadCell(k, o)));
        let m = &self.machine;
        let traction = m.traction_rolls().flat_map(move |k| {
            TractionOutput::REAL
                .into_iter()
                .filter(move |o| o.applies(m))
                .map(move |o| OutputKey::Traction(k, o))
        });
        spans
            .chain(rolls)
            .chain(dancers)
            .chain(cells)
            .chain(traction)
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `values()` and `from_values` follow the keys' order.
    #[test]
    fn output_values_are_in_key_order() {
        let s = SpanOutputs {
            T: 1.0,
            v: 2.0,
            v_star: 3.0,
            w_25: 4.0,
            w_50: 5.0,
            w_75: 6.0,
            w_probe: 7.0,
            w_50_rel: 8.0,
            E: 9.0,
            f1: 10.0,
            slack: true,
            broken: false,
        };
        for (k, x) in SpanOutput::REAL.iter().zip(s.values()) {
            assert_eq!(k.get(&s), Value::Real(x), "{}", k.name());
        }
        assert_eq!(SpanOutputs::from_values(s.values(), true, false), s);
        let r = RollOutputs {
            omega: 1.0,
            theta: 2.0,
            R: 3.0,
            J: 4.0,
            V: 5.0,
            tau_motor: 6.0,
        };
        for (k, x) in RollOutput::ALL.iter().zip(r.values()) {
            assert_eq!(k.get(&r), Value::Real(x), "{}", k.name());
        }
        assert_eq!(RollOutputs::from_values(r.values()), r);
        assert_eq!(&SpanOutput::ALL[..10], &SpanOutput::REAL);
    }

    /// Column `k` of the Jacobian seeds input `input_keys()[k]` alone.
    #[test]
    fn seeds_follow_the_input_keys() {
        let m = Machine::preset("uflex").expect("preset");
        let model = Model::new(m).expect("model");
        let keys = model.input_keys();
        assert_eq!(keys.len(), model.input_len());
        for (k, &(kind, at)) in keys.iter().enumerate() {
            let mut dir = model.zero_direction();
            model.seed_input(&mut dir, k);
            assert_eq!(dir.inputs.get(kind, at), Some(1.0), "{kind:?} {at}");
            assert_eq!(dir.inputs.all().sum::<f64>(), 1.0, "{kind:?} {at}");
        }
        assert_eq!(model.output_keys().len(), model.output_len());
    }
}
