//! The Model Exchange ModelStructure (src/interface/structure.rs, from the
//! exact Jacobian's sparsity) checked numerically: at a state away from the
//! one it was derived at, every state is perturbed in turn by a finite
//! difference; a derivative or output that moves must declare that state.

use r2r_core::machine::Machine;
use r2r_core::model::{InputRamp, InputValues, Model, Outputs};
use r2r_core::solver::System;
use r2r_interface::Value;
use r2r_interface::{model_structure, read_output, start_inputs, VariableTable};

#[test]
fn every_dependency_on_a_state_that_moves_is_declared() {
    for name in ["one_span", "two_span"] {
        let m = Machine::preset(name).expect("preset");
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
        let mut checked = 0;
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
                    checked += 1;
                }
            }
            for (vr, deps) in &structure.outputs {
                let Some(deps) = deps else { continue };
                let v = table.get(*vr).expect("output");
                let (Some(Value::Real(a)), Some(Value::Real(b))) =
                    (read_output(&o0, v.binding), read_output(&o1, v.binding))
                else {
                    continue;
                };
                if a != b {
                    assert!(
                        deps.contains(&states[j]),
                        "{name}: {} moves with state {j}",
                        v.name
                    );
                    checked += 1;
                }
            }
        }
        // Measured: 695 (one_span) and 1560 (two_span) moving entries.
        println!("{name}: {checked} moving entries checked");
        assert!(checked > 50, "{name}: only {checked} entries moved");
    }
}
