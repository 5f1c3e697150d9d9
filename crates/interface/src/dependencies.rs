//! The declared direct dependencies of the outputs on the inputs
//! (modelDescription's ModelStructure/Outputs), conservative over every
//! value of the fixed parameters an importer may choose:
//! - `tau_motor` on its own `tau` (control_mode 0) and on `v_ref` and
//!   `v_ref_rate` (the computed torque of control_mode 1 uses v_d and its
//!   rate);
//! - with prescribed transport (r2r_coupled = false) every speed is set by
//!   `v_ref`: omega, V, span v, v_star, f1 and E depend on it; a machine
//!   with dancers refuses prescribed transport (`machine/line.rs`), so
//!   there they do not;
//! - a dancer's q, qdot and F_web and a load cell's forces read states
//!   only (the transmitted tensions from the rolls' and the dancers'
//!   speeds and positions; F_lc through its lag or directly), so they
//!   declare no input; `at_stop` and `broken` are discrete, listed with no
//!   `dependencies` attribute as `slack` is;
//! - span i's upstream boundary node w_0 is its `disturbance`: w_50_rel
//!   (chord), E (end-cell slope and boundary rate), w_probe (x_probe may be
//!   0) and w_25 (inside the first cell when n < 4) depend on it. w_50 and
//!   w_75 lie at or beyond node 1 for every n >= 2. E also reads the
//!   node's rate, so it depends on `disturbance_rate` too.
//!
//! - a nip's load `N_nip` (LINES.md §3) enters the kinetic relation of a
//!   slipping roll, so the web's speed over it and the tensions: every
//!   output that reads a tension (span T, v, v_star, f1, E; tau_motor;
//!   V_web, mu_eff, h_air; a dancer's F_web; a load cell's forces)
//!   depends on every nip of the machine (only while some roll slips: a
//!   sticking line does not read it). A machine with `mu` refuses
//!   prescribed transport too.
//!
//! tests/interface_dependencies.rs checks every declaration numerically,
//! perturbing each input in turn.

use super::table::Binding;
use r2r_core::machine::Machine;
use r2r_core::model::{InputKind, RollOutput, SpanOutput, TractionOutput};

/// The inputs output `binding` of `machine` depends on directly (none for
/// other bindings).
pub fn direct_dependencies(machine: &Machine, binding: Binding) -> Vec<Binding> {
    let v_ref = Binding::Input(InputKind::SpeedReference, 0);
    // Whether an importer may choose prescribed transport.
    let prescribable =
        machine.dancers().next().is_none() && machine.traction_rolls().next().is_none();
    // A nip's load enters the kinetic relation of a slipping roll, and so
    // the web's speed over it and every tension (LINES.md §3): each output
    // that reads a tension depends on every nip.
    let nips: Vec<Binding> = machine
        .traction_rolls()
        .filter(|&k| machine.rolls[k].has_nip())
        .map(|k| Binding::Input(InputKind::NipLoad, k))
        .collect();
    let mut d = direct_without_nips(machine, binding, prescribable, v_ref);
    let reads_tension = match binding {
        Binding::SpanOut(_, o) => matches!(
            o,
            SpanOutput::T | SpanOutput::V | SpanOutput::VStar | SpanOutput::F1 | SpanOutput::E
        ),
        Binding::RollOut(_, o) => o == RollOutput::TauMotor,
        Binding::TractionOut(_, o) => o != TractionOutput::Slip,
        Binding::DancerOut(_, o) => o == r2r_core::model::DancerOutput::FWeb,
        Binding::CellOut(..) => true,
        _ => false,
    };
    if reads_tension {
        d.extend(nips);
    }
    d
}

fn direct_without_nips(
    machine: &Machine,
    binding: Binding,
    prescribable: bool,
    v_ref: Binding,
) -> Vec<Binding> {
    let _ = machine;
    match binding {
        Binding::RollOut(k, RollOutput::TauMotor) => vec![
            Binding::Input(InputKind::Torque, k),
            v_ref,
            Binding::Input(InputKind::SpeedReferenceRate, 0),
        ],
        Binding::RollOut(_, RollOutput::Omega | RollOutput::V) if prescribable => vec![v_ref],
        Binding::SpanOut(i, o) => {
            let mut d = Vec::new();
            if prescribable
                && matches!(
                    o,
                    SpanOutput::V | SpanOutput::VStar | SpanOutput::F1 | SpanOutput::E
                )
            {
                d.push(v_ref);
            }
            if matches!(
                o,
                SpanOutput::W25 | SpanOutput::WProbe | SpanOutput::W50Rel | SpanOutput::E
            ) {
                d.push(Binding::Input(InputKind::Disturbance, i));
            }
            if o == SpanOutput::E {
                d.push(Binding::Input(InputKind::DisturbanceRate, i));
            }
            d
        }
        _ => Vec::new(),
    }
}
