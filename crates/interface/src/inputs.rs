//! The input rows (FMU.md "Inputs"): one declaration per kind of input,
//! with its accessor into [`InputValues`]. Start values come from
//! [`r2r_core::model::start_inputs`].

use super::table::Binding;
use r2r_core::model::InputValues;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputKind {
    /// `<roll>.tau`, one per roll with a motor.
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
}

#[derive(Debug, Clone, Copy)]
pub struct InputRow {
    pub kind: InputKind,
    /// The name's last part (`tau`), or the whole name (`v_ref`).
    pub name: &'static str,
    pub unit: &'static str,
    pub description: &'static str,
}

/// Every input, in table order: torques (web order), disturbances, v_ref,
/// then the rate inputs. A rate input adds to the Co-Simulation input
/// derivative of its input (MODEL.md §4, §5 read "the rate"; see
/// docs/contract-notes.md): Model Exchange has no input derivatives, so an
/// importer ramping `v_ref` or moving a disturbance gives the rate here.
pub static INPUTS: [InputRow; 5] = [
    InputRow {
        kind: InputKind::Torque,
        name: "tau",
        unit: "N.m",
        description: "motor torque (control_mode = 0; ignored with control_mode = 1)",
    },
    InputRow {
        kind: InputKind::Disturbance,
        name: "disturbance",
        unit: "m",
        description: "transverse displacement imposed at the span's upstream end",
    },
    InputRow {
        kind: InputKind::SpeedReference,
        name: "v_ref",
        unit: "m/s",
        description: "speed set-point (control_mode = 1) or prescribed speed (r2r_coupled = false)",
    },
    InputRow {
        kind: InputKind::DisturbanceRate,
        name: "disturbance_rate",
        unit: "m/s",
        description: "rate of the disturbance, added to its input derivative (for Model Exchange, which has none)",
    },
    InputRow {
        kind: InputKind::SpeedReferenceRate,
        name: "v_ref_rate",
        unit: "m/s2",
        description: "rate of v_ref, added to its input derivative (for Model Exchange, which has none): the speed law's feed-forward and the prescribed acceleration",
    },
];

/// Current value of an input binding.
pub fn read_input(u: &InputValues, binding: Binding) -> Option<f64> {
    match binding {
        Binding::Input(InputKind::Torque, k) => u.tau.get(k).copied(),
        Binding::Input(InputKind::Disturbance, i) => u.disturbance.get(i).copied(),
        Binding::Input(InputKind::SpeedReference, _) => Some(u.v_ref),
        Binding::Input(InputKind::DisturbanceRate, i) => u.disturbance_rate.get(i).copied(),
        Binding::Input(InputKind::SpeedReferenceRate, _) => Some(u.v_ref_rate),
        _ => None,
    }
}

/// Mutable slot of an input binding.
pub fn input_slot(u: &mut InputValues, binding: Binding) -> Option<&mut f64> {
    match binding {
        Binding::Input(InputKind::Torque, k) => u.tau.get_mut(k),
        Binding::Input(InputKind::Disturbance, i) => u.disturbance.get_mut(i),
        Binding::Input(InputKind::SpeedReference, _) => Some(&mut u.v_ref),
        Binding::Input(InputKind::DisturbanceRate, i) => u.disturbance_rate.get_mut(i),
        Binding::Input(InputKind::SpeedReferenceRate, _) => Some(&mut u.v_ref_rate),
        _ => None,
    }
}
