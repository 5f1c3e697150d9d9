//! The Model Exchange ModelStructure (src/interface/structure.rs, from the
//! exact Jacobian's sparsity) checked numerically: at a state away from the
//! one it was derived at, every state is perturbed in turn by a finite
//! difference; a derivative or output that moves must declare that state.
//! Every output row of the table must have its entry, read a value from the
//! model's outputs and (if real) move with some state unless it holds none,
//! so a row that stops matching the model's outputs fails here.

use r2r_core::machine::{Machine, RollKind};
use r2r_core::model::{InputRamp, InputValues, Model, Outputs};
use r2r_core::solver::System;
use r2r_interface::Value;
use r2r_interface::{model_structure, start_inputs, VariableTable};

#[test]
fn every_dependency_on_a_state_that_moves_is_declared() {
    // The thesis lines but uflex (the slowest), and the real lines
    // (LINES.md §2, §4): dancer and load-cell states.
    let machines = ["one_span", "two_span", "dancer_line", "pendulum_dancer"]
        .map(|name| Machine::preset(name).expect("preset"));
    for m in machines {
        let name = m.name.as_str();
        let table = VariableTable::new(&m);
        let structure = model_structure(&m, &table);
        let states: Vec<u32> = table.states().map(|v| v.vr).collect();
        assert_eq!(structure.derivatives.len(), states.len(), "{name}");
        let mut model = Model::new(m.clone()).expect("valid");
        let mut y = vec![0.0; model.state_len()];
        model.initial_state(&mut y);
        // A generic point, other than the ones of structure.rs.
        let scales = model.abs_tolerances(1.0);
        for (k, (x, s)) in y.iter_mut().zip(&scales).enumerate() {
            *x += 3e-3 * (1.0 + (k % 5) as f64) * x.abs().max(1e3 * s);
        }
        let u = start_inputs(&m);
        model
            .set_inputs(InputRamp {
                t0: 0.0,
                value: u.clone(),
                rate: InputValues::zeros(u.tau.len(), u.disturbance.len()),
            })
            .expect("inputs of this machine");
        let n = y.len();
        let (mut f0, mut f1) = (vec![0.0; n], vec![0.0; n]);
        let (mut o0, mut o1) = (Outputs::default(), Outputs::default());
        model.rhs(0.0, &y, &mut f0);
        model.outputs(0.0, &y, &mut o0);
        // Every output row of the table has its entry, in table order.
        let outputs: Vec<_> = table.outputs().collect();
        let listed: Vec<u32> = structure.outputs.iter().map(|(vr, _)| *vr).collect();
        let rows: Vec<u32> = outputs.iter().map(|v| v.vr).collect();
        assert_eq!(listed, rows, "{name}: ModelStructure outputs vs table");
        // Every real output reads a value and has its dependency list (None
        // is only for discrete outputs): a row whose name or binding stops
        // matching the model's outputs fails here, not silently.
        let mut real_outputs = 0;
        for (v, (_, deps)) in outputs.iter().zip(&structure.outputs) {
            match table.read_output(&o0, v.binding) {
                Some(Value::Real(_)) => {
                    assert!(
                        deps.is_some(),
                        "{name}: real output {} has no dependency list",
                        v.name
                    );
                    real_outputs += 1;
                }
                Some(_) => {}
                None => panic!(
                    "{name}: output {} reads nothing from the model's outputs",
                    v.name
                ),
            }
        }
        let (mut der_checked, mut out_checked) = (0, 0);
        let mut moved = vec![false; outputs.len()];
        for j in 0..n {
            let mut yp = y.clone();
            yp[j] += 1e-6 * y[j].abs().max(1e3 * scales[j]);
            model.rhs(0.0, &yp, &mut f1);
            model.outputs(0.0, &yp, &mut o1);
            for (r, (a, b)) in f0.iter().zip(&f1).enumerate() {
                if a != b {
                    let (_, deps) = &structure.derivatives[r];
                    assert!(
                        deps.contains(&states[j]),
                        "{name}: der row {r} moves with state {j}"
                    );
                    der_checked += 1;
                }
            }
            for (i, (v, (_, deps))) in outputs.iter().zip(&structure.outputs).enumerate() {
                let (Some(Value::Real(a)), Some(Value::Real(b))) = (
                    table.read_output(&o0, v.binding),
                    table.read_output(&o1, v.binding),
                ) else {
                    continue; // discrete: checked above
                };
                if a != b {
                    let deps = deps.as_ref().expect("checked above");
                    assert!(
                        deps.contains(&states[j]),
                        "{name}: {} moves with state {j}",
                        v.name
                    );
                    out_checked += 1;
                    moved[i] = true;
                }
            }
        }
        let still: Vec<&str> = outputs
            .iter()
            .zip(&moved)
            .filter(|(_, m)| !**m)
            .map(|(v, _)| v.name.as_str())
            .collect();
        println!(
            "{name}: {der_checked} derivative and {out_checked} output entries moved ({real_outputs} real outputs; not moving with any state: {still:?})"
        );
        // Every real output moves with some state but those that hold none:
        // the motor torques (inputs passed through) and the constant radius
        // and inertia of idlers and driven rolls; and the Boolean slack.
        let constant = |n: &str| {
            n.ends_with(".slack")
                || n.ends_with(".broken")
                || n.ends_with(".at_stop")
                || n.ends_with(".tau_motor")
                || m.rolls.iter().any(|r| {
                    matches!(
                        r.kind,
                        RollKind::Idler | RollKind::Driven | RollKind::Dancer
                    ) && (n == format!("{}.R", r.name) || n == format!("{}.J", r.name))
                })
        };
        let unexpected: Vec<&&str> = still.iter().filter(|n| !constant(n)).collect();
        assert!(
            unexpected.is_empty(),
            "{name}: outputs that move with no state: {unexpected:?}"
        );
        // Measured: 552 and 143 (one_span), 1295 and 265 (two_span), 2952
        // and 546 (dancer_line), 3004 and 560 (pendulum_dancer).
        let (der_min, out_min) = match name {
            "one_span" => (55, 14),
            "two_span" => (130, 26),
            _ => (295, 54),
        };
        assert!(
            der_checked > der_min,
            "{name}: only {der_checked} derivative entries moved"
        );
        assert!(
            out_checked > out_min,
            "{name}: only {out_checked} output entries moved"
        );
    }
}
