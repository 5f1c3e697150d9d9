//! The input rows (FMU.md "Inputs"): one [`Row`] per kind of input, whose
//! access is its typed key ([`InputKind`], which owns the name and the slot
//! in [`InputValues`]). Start values come from
//! [`r2r_core::model::start_inputs`].

use super::table::Binding;
use r2r_core::machine::row::input;
use r2r_core::machine::Row;
use r2r_core::model::{InputKind, InputValues};

const fn row(kind: InputKind, unit: &'static str, description: &'static str) -> Row<InputKind> {
    Row {
        description,
        ..input(kind.name(), unit, kind)
    }
}

/// Every input, in table order (that of [`InputKind::ALL`]): torques (web
/// order), disturbances, v_ref, the rate inputs, then the dancers' loading
/// (LINES.md §2: each linear dancer's `F`, then each pendulum's `tau`). A rate input adds to
/// the Co-Simulation input derivative of its input (MODEL.md §4, §5 read
/// "the rate"; see docs/contract-notes.md): Model Exchange has no input
/// derivatives, so an importer ramping `v_ref` or moving a disturbance
/// gives the rate here.
pub static INPUTS: [Row<InputKind>; 8] = [
    row(
        InputKind::Torque,
        "N.m",
        "motor torque (control_mode = 0; ignored with control_mode = 1)",
    ),
    row(
        InputKind::Disturbance,
        "m",
        "transverse displacement imposed at the span's upstream end",
    ),
    row(
        InputKind::SpeedReference,
        "m/s",
        "speed set-point (control_mode = 1) or prescribed speed (r2r_coupled = false)",
    ),
    row(
        InputKind::DisturbanceRate,
        "m/s",
        "rate of the disturbance, added to its input derivative (for Model Exchange, which has none)",
    ),
    row(
        InputKind::SpeedReferenceRate,
        "m/s2",
        "rate of v_ref, added to its input derivative (for Model Exchange, which has none): the speed law's feed-forward and the prescribed acceleration",
    ),
    row(
        InputKind::DancerForce,
        "N",
        "loading force on the linear dancer along its guide u (a cylinder or a weight set by a controller); starts at the force that holds the dancer at q_init under T_init",
    ),
    row(
        InputKind::DancerTorque,
        "N.m",
        "loading torque on the pendulum dancer's arm about its pivot, ccw positive; starts at the torque that holds the dancer at q_init under T_init",
    ),
    Row {
        range: r2r_core::machine::Range::NON_NEGATIVE,
        ..row(
            InputKind::NipLoad,
            "N",
            "load of the nip roll pressing the web on this roll (>= 0): adds 2*mu*N_nip to the traction limit (LINES.md §3)",
        )
    },
];

/// Current value of an input binding.
pub fn read_input(u: &InputValues, binding: Binding) -> Option<f64> {
    match binding {
        Binding::Input(kind, at) => u.get(kind, at),
        _ => None,
    }
}

/// Mutable slot of an input binding.
pub fn input_slot(u: &mut InputValues, binding: Binding) -> Option<&mut f64> {
    match binding {
        Binding::Input(kind, at) => u.slot(kind, at),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_are_in_key_order() {
        for (r, k) in INPUTS.iter().zip(InputKind::ALL) {
            assert_eq!((r.access, r.name), (k, k.name()));
        }
        assert_eq!(INPUTS.len(), InputKind::ALL.len());
    }
}
