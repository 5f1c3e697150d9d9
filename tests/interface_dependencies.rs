//! The declared output-on-input dependencies of the variable table
//! (src/interface/dependencies.rs) checked numerically: every input is
//! perturbed in turn at a generic state, in several configurations of the
//! fixed parameters. An output that moves must declare the input (the
//! declaration is sound), and every declared dependency must be seen to
//! move in at least one configuration (it is not padding).

use r2r_core::machine::{ControlMode, Machine, PRESETS};
use r2r_core::model::{InputRamp, InputValues, Model, Outputs};
use r2r_interface::{input_slot, start_inputs, Value, VariableTable};
use std::collections::BTreeSet;

/// The configurations that expose each kind of feedthrough: as described,
/// speed regulation, prescribed transport, and a coarse grid with the
/// probe in the first cell.
fn configurations(base: &Machine) -> Vec<(&'static str, Machine)> {
    let mut regulated = base.clone();
    regulated.parameters.control_mode = ControlMode::SpeedRegulation;
    let mut prescribed = base.clone();
    prescribed.parameters.r2r_coupled = false;
    let mut coarse = base.clone();
    coarse.parameters.n = 3;
    for s in &mut coarse.spans {
        s.x_probe = 0.1;
    }
    let mut all = vec![
        ("as described", base.clone()),
        ("speed regulation", regulated),
        ("prescribed transport", prescribed),
        ("n = 3, x_probe = 0.1", coarse),
    ];
    // A machine with dancers refuses prescribed transport (it would hold
    // the tensions a dancer moves with).
    all.retain(|(_, m)| m.validate().is_ok());
    all
}

fn outputs(model: &mut Model, t: f64, y: &[f64], value: &InputValues) -> Outputs {
    let zeros = InputValues::zeros(value.tau.len(), value.disturbance.len());
    model
        .set_inputs(InputRamp {
            t0: t,
            value: value.clone(),
            rate: zeros,
        })
        .expect("inputs of this machine");
    let mut out = Outputs::default();
    model.outputs(t, y, &mut out);
    out
}

#[test]
fn declared_dependencies_match_perturbed_inputs() {
    // Every preset: the thesis lines and the real ones (LINES.md §2, §4,
    // §5: a linear and a pendulum dancer, a load cell with a lag).
    for (name, _) in PRESETS {
        let base = Machine::preset(name).expect("preset");
        // Every declared (output, input) pair, by value reference.
        let declared: BTreeSet<(u32, u32)> = VariableTable::new(&base)
            .outputs()
            .flat_map(|o| o.depends_on.iter().map(move |&i| (o.vr, i)))
            .collect();
        let mut seen = BTreeSet::new();
        // With traction (MODEL.md §16) also every roll slipping: a nip's
        // load moves the tensions only there.
        let slips = base.traction_rolls().count();
        let modes = if slips == 0 { vec![0] } else { vec![0, -1] };
        for ((what, machine), slip) in configurations(&base)
            .into_iter()
            .flat_map(|c| modes.iter().map(move |&s| (c.clone(), s)))
        {
            let table = VariableTable::new(&machine);
            let mut model = Model::new(machine.clone()).expect("valid");
            let mut m = model.modes().clone();
            m.slip = vec![slip; slips];
            model.set_modes(m).expect("modes");
            // A generic state: every state moved off its symmetric start.
            let mut y = vec![0.0; model.state_len()];
            model.initial_state(&mut y);
            for (i, v) in y.iter_mut().enumerate() {
                *v += 1e-3 * (1.0 + v.abs()) * ((i + 1) as f64).sin();
            }
            let t = 0.1;
            let mut u = start_inputs(&machine);
            u.v_ref += 0.3;
            for d in &mut u.disturbance {
                *d = 1e-4;
            }
            let reference = outputs(&mut model, t, &y, &u);
            for input in table.inputs() {
                let mut w = u.clone();
                let slot = input_slot(&mut w, input.binding).expect("input slot");
                *slot += 1e-3 * (1.0 + slot.abs());
                let moved = outputs(&mut model, t, &y, &w);
                for o in table.outputs() {
                    let a = table.read_output(&reference, o.binding).expect("output");
                    let b = table.read_output(&moved, o.binding).expect("output");
                    // Exact comparison: an output that does not use the
                    // input is computed from identical numbers.
                    let changed = match (a, b) {
                        (Value::Real(a), Value::Real(b)) => a.to_bits() != b.to_bits(),
                        (a, b) => a != b,
                    };
                    if changed {
                        assert!(
                            o.depends_on.contains(&input.vr),
                            "{name} ({what}): {} moves with {} but does not declare it",
                            o.name,
                            input.name
                        );
                        seen.insert((o.vr, input.vr));
                    }
                }
            }
        }
        let table = VariableTable::new(&base);
        let never: Vec<String> = declared
            .difference(&seen)
            .map(|&(o, i)| {
                let n = |vr| table.get(vr).map_or("?", |v| v.name.as_str());
                format!("{} on {}", n(o), n(i))
            })
            .collect();
        assert!(
            never.is_empty(),
            "{name}: declared but never observed: {never:?}"
        );
    }
}
