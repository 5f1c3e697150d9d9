//! The start values of the inputs (FMU.md "Inputs"): the torques that hold
//! the machine at rest under `T_init`, the disturbances at 0 and `v_ref` at
//! `v0`. One function, used by every interface, `Simulation::new` and the
//! examples alike.

use super::line::{holding_input, LineData};
use super::InputValues;
use crate::machine::{Machine, Roll, RollKind};

/// The torque that holds `roll` at rest under the tension `t_init`
/// (FMU.md): unwinder `-R0*T_init`, rewinder `+R0*T_init`, driven and idle
/// rolls 0.
pub fn holding_torque(roll: &Roll, t_init: f64) -> f64 {
    match roll.kind {
        RollKind::Unwinder => -roll.R0 * t_init,
        RollKind::Rewinder => roll.R0 * t_init,
        RollKind::Idler | RollKind::Driven | RollKind::Dancer => 0.0,
    }
}

/// Start values of every input of `machine`: the holding torques and
/// loads, no disturbance, `v_ref = v0`.
pub fn start_inputs(machine: &Machine) -> InputValues {
    let mut u = InputValues::zeros(machine.rolls.len(), machine.spans.len());
    for (tau, roll) in u.tau.iter_mut().zip(&machine.rolls) {
        *tau = holding_torque(roll, machine.parameters.T_init);
    }
    u.v_ref = machine.parameters.v0;
    // LINES.md §2: each dancer's loading holds it at `q_init` under T_init.
    if let Some(line) = LineData::of(machine) {
        for d in &line.dancers {
            u.load[d.roll] = holding_input(&line, d, machine.parameters.T_init);
        }
    }
    u
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn holding_torques_balance_the_initial_tension() {
        let m = Machine::preset("two_span").expect("preset");
        let u = start_inputs(&m);
        let t = m.parameters.T_init;
        assert_eq!(u.tau[0], -m.rolls[0].R0 * t);
        assert_eq!(u.tau[1], 0.0);
        assert_eq!(u.tau[2], m.rolls[2].R0 * t);
        assert_eq!(u.v_ref, m.parameters.v0);
        assert!(u.disturbance.iter().all(|&d| d == 0.0));
    }
}
