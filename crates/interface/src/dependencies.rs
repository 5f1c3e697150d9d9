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
//!   slipping roll, so the web's speed over the run of consecutive rolls
//!   with `mu` it belongs to and the tensions of the spans at that run:
//!   the outputs that read those tensions (span T, v, v_star, f1, E;
//!   tau_motor; V_web; a dancer's F_web; a load cell's forces, F_lc and
//!   T_ind only without a lag) depend on the run's nips (only while a roll
//!   slips: tests/interface_dependencies.rs sees them with every roll
//!   slipping). A machine with `mu` refuses prescribed transport too.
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
    let mut d = direct_without_nips(machine, binding, prescribable, v_ref);
    // A nip's load enters the kinetic relation of a slipping roll, and so
    // the web's speed over the chain of traction rolls it belongs to and
    // the tensions of the spans at that chain (MODEL.md §16).
    let spans: Vec<usize> = match binding {
        Binding::SpanOut(
            i,
            SpanOutput::T | SpanOutput::V | SpanOutput::VStar | SpanOutput::F1 | SpanOutput::E,
        ) => vec![i],
        Binding::RollOut(k, RollOutput::TauMotor) => roll_spans(machine, k),
        Binding::TractionOut(k, TractionOutput::VWeb) => roll_spans(machine, k),
        Binding::DancerOut(k, r2r_core::model::DancerOutput::FWeb) => roll_spans(machine, k),
        Binding::CellOut(k, o) => {
            // A lagged cell's F_lc (and T_ind from it) is a state.
            let lagged = machine.rolls[k].tau_lc.is_some_and(|l| l > 0.0);
            let force = matches!(
                o,
                r2r_core::model::LoadCellOutput::Fx | r2r_core::model::LoadCellOutput::Fy
            );
            if !lagged || force {
                roll_spans(machine, k)
            } else {
                Vec::new()
            }
        }
        _ => Vec::new(),
    };
    for i in spans {
        for k in chain_at_span(machine, i) {
            let nip = Binding::Input(InputKind::NipLoad, k);
            if machine.rolls[k].has_nip() && !d.contains(&nip) {
                d.push(nip);
            }
        }
    }
    d
}

/// The spans either side of roll `k`.
fn roll_spans(machine: &Machine, k: usize) -> Vec<usize> {
    [
        k.checked_sub(1),
        Some(k).filter(|&k| k < machine.spans.len()),
    ]
    .into_iter()
    .flatten()
    .collect()
}

/// The traction rolls whose slip speeds reach span `i`'s tension: the run
/// of consecutive rolls with `mu` through either of its ends (the
/// tridiagonal system of the slip speeds couples along such a run).
fn chain_at_span(machine: &Machine, i: usize) -> Vec<usize> {
    let has = |k: usize| machine.rolls.get(k).is_some_and(|r| r.has_traction());
    let mut out = Vec::new();
    let mut k = i;
    while has(k) {
        out.push(k);
        match k.checked_sub(1) {
            Some(j) => k = j,
            None => break,
        }
    }
    let mut k = i + 1;
    while has(k) {
        out.push(k);
        k += 1;
    }
    out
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
