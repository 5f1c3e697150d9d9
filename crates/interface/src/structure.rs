//! The ModelStructure of Model Exchange: on which states and inputs each
//! state derivative and each output depends, from the sparsity of the exact
//! Jacobian (`r2r_core::model::derivatives`, dual numbers). One evaluation
//! point could hide a dependency behind an accidental zero (a string at
//! rest, a holding torque), so the pattern is the union over perturbed
//! states and inputs and over the fixed switches an importer may set
//! (`control_mode`, `r2r_coupled`), which keep the state layout; the
//! declared output-on-input dependencies (`dependencies.rs`) are kept too.
//! tests/me_structure.rs checks the result against finite differences.

use super::table::{Binding, Causality, VariableTable};
use r2r_core::machine::{ControlMode, Machine};
use r2r_core::model::{start_inputs, InputKind, InputRamp, InputValues, Model, OutputKey};
use std::collections::BTreeSet;

/// Value references each unknown depends on, per unknown's value reference.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Structure {
    /// One entry per state derivative, in state order.
    pub derivatives: Vec<(u32, Vec<u32>)>,
    /// One entry per output, in table order; None: depends on every known
    /// (discrete outputs, whose switch the Jacobian does not see).
    pub outputs: Vec<(u32, Option<Vec<u32>>)>,
}

/// The Jacobian's input columns and output rows, by key.
type JacobianKeys = (Vec<(InputKind, usize)>, Vec<OutputKey>);

/// The machines whose union pattern is declared.
fn variants(machine: &Machine) -> Vec<Machine> {
    let mut out = Vec::new();
    for flip_control in [false, true] {
        for flip_coupled in [false, true] {
            let mut m = machine.clone();
            if flip_control {
                m.parameters.control_mode = match m.parameters.control_mode {
                    ControlMode::ExternalTorque => ControlMode::SpeedRegulation,
                    ControlMode::SpeedRegulation => ControlMode::ExternalTorque,
                };
            }
            if flip_coupled {
                m.parameters.r2r_coupled = !m.parameters.r2r_coupled;
            }
            out.push(m);
        }
    }
    out
}

/// A deterministic, uneven perturbation of `x` (relative `eps`, scale
/// `floor` for values near 0).
fn perturbed(x: f64, k: usize, eps: f64, floor: f64) -> f64 {
    let w = 1.0 + 0.37 * ((k * 7919) % 13) as f64;
    x + eps * w * x.abs().max(floor)
}

/// Calls `visit` with the model of every variant of `machine` (the
/// switches an importer may set, keeping `n_states` states) at each of the
/// points the declared patterns are the union over: the start state and
/// inputs, then both perturbed. `model_structure` and the FMI 3.0 arrays'
/// pattern (`crate::fmi3::dependencies3`) take the same points.
pub(crate) fn for_each_point(
    machine: &Machine,
    n_states: usize,
    mut visit: impl FnMut(&mut Model, &[f64]),
) {
    for m in variants(machine) {
        let Ok(mut model) = Model::new(m) else {
            continue;
        };
        if model.state_len() != n_states {
            continue;
        }
        let mut y0 = vec![0.0; model.state_len()];
        model.initial_state(&mut y0);
        let scales = model.abs_tolerances(1.0);
        let u0 = start_inputs(model.machine());
        for point in 0..2 {
            let y: Vec<f64> = y0
                .iter()
                .zip(&scales)
                .enumerate()
                .map(|(k, (&x, &s))| {
                    if point == 0 {
                        x
                    } else {
                        perturbed(x, k, 1e-2, 1e3 * s)
                    }
                })
                .collect();
            let shift = |v: &[f64], base: usize| -> Vec<f64> {
                v.iter()
                    .enumerate()
                    .map(|(k, &x)| perturbed(x, base + k, 0.05 * point as f64, 1.0))
                    .collect()
            };
            let value = InputValues {
                tau: shift(&u0.tau, 0),
                disturbance: shift(&u0.disturbance, 100),
                v_ref: perturbed(u0.v_ref, 200, 0.05 * point as f64, 1.0),
                disturbance_rate: shift(&u0.disturbance_rate, 300),
                v_ref_rate: perturbed(u0.v_ref_rate, 400, 0.05 * point as f64, 1.0),
                load: shift(&u0.load, 500),
            };
            let (nr, ns) = (u0.tau.len(), u0.disturbance.len());
            model
                .set_inputs(InputRamp {
                    t0: 0.0,
                    value,
                    rate: InputValues::zeros(nr, ns),
                })
                // The start inputs of this very model, perturbed: its shape.
                .expect("inputs shaped by the machine");
            visit(&mut model, &y);
        }
    }
}

/// The dependencies of `machine`'s derivatives and outputs (empty when the
/// machine is invalid: the FMU cannot be built from it then).
pub fn model_structure(machine: &Machine, table: &VariableTable) -> Structure {
    let states: Vec<u32> = table.states().map(|v| v.vr).collect();
    let mut a: BTreeSet<(usize, usize)> = BTreeSet::new();
    let mut b: BTreeSet<(usize, usize)> = BTreeSet::new();
    let mut c: BTreeSet<(usize, usize)> = BTreeSet::new();
    let mut d: BTreeSet<(usize, usize)> = BTreeSet::new();
    let mut keys: Option<JacobianKeys> = None;
    for_each_point(machine, states.len(), |model, y| {
        let jac = model.jacobian(0.0, y);
        let nz = |m: &nalgebra::DMatrix<f64>, set: &mut BTreeSet<(usize, usize)>| {
            for r in 0..m.nrows() {
                for col in 0..m.ncols() {
                    if m[(r, col)] != 0.0 {
                        set.insert((r, col));
                    }
                }
            }
        };
        nz(&jac.a, &mut a);
        nz(&jac.b, &mut b);
        nz(&jac.c, &mut c);
        nz(&jac.d, &mut d);
        keys.get_or_insert_with(|| (model.input_keys(), model.output_keys()));
    });
    let Some((input_keys, output_keys)) = keys else {
        return Structure::default();
    };
    // Inputs of the Jacobian that are FMU inputs (idlers have no torque),
    // found by key: no name is compared.
    let input_vr: Vec<Option<u32>> = input_keys
        .iter()
        .map(|&(kind, at)| {
            table
                .by_binding(Binding::Input(kind, at))
                .filter(|v| v.causality == Causality::Input)
                .map(|v| v.vr)
        })
        .collect();
    let deps = |row: usize, sa: &BTreeSet<(usize, usize)>, sb: &BTreeSet<(usize, usize)>| {
        let mut v: Vec<u32> = sa
            .range((row, 0)..(row + 1, 0))
            .map(|&(_, col)| states[col])
            .chain(
                sb.range((row, 0)..(row + 1, 0))
                    .filter_map(|&(_, col)| input_vr.get(col).copied().flatten()),
            )
            .collect();
        v.sort_unstable();
        v.dedup();
        v
    };
    let derivatives = table
        .derivatives()
        .filter_map(|v| match v.binding {
            Binding::Derivative(j) => Some((v.vr, deps(j, &a, &b))),
            _ => None,
        })
        .collect();
    let outputs = table
        .outputs()
        .map(|v| {
            // The Jacobian's row of this output's key; none for the
            // discrete outputs (slack), which the Jacobian does not see.
            let row = output_keys
                .iter()
                .position(|&k| Binding::from(k) == v.binding);
            let list = row.map(|r| {
                let mut l = deps(r, &c, &d);
                l.extend(&v.depends_on);
                l.sort_unstable();
                l.dedup();
                l
            });
            (v.vr, list)
        })
        .collect();
    Structure {
        derivatives,
        outputs,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use r2r_core::machine::VarType;

    /// The Jacobian's rows and columns, addressed by typed key, are the
    /// table's Real outputs and its inputs in the same order and under the
    /// same names: a renamed, reordered or missing row fails here.
    #[test]
    fn jacobian_keys_are_the_table_rows_in_order() {
        for (name, _) in r2r_core::machine::PRESETS {
            let m = Machine::preset(name).expect("preset");
            let table = VariableTable::new(&m);
            let model = Model::new(m.clone()).expect("model");
            let from_keys = |bindings: Vec<Binding>| -> Vec<(String, u32)> {
                bindings
                    .into_iter()
                    .filter_map(|b| table.by_binding(b).map(|v| (v.name.clone(), v.vr)))
                    .collect()
            };
            let outputs = from_keys(model.output_keys().into_iter().map(Binding::from).collect());
            let real_outputs: Vec<(String, u32)> = table
                .outputs()
                .filter(|v| v.ty == VarType::Real)
                .map(|v| (v.name.clone(), v.vr))
                .collect();
            assert_eq!(outputs, real_outputs, "{name}");
            let names = model.output_names();
            for (k, key) in model.output_keys().into_iter().enumerate() {
                if let Some(v) = table.by_binding(key.into()) {
                    assert_eq!(v.name, names[k], "{name}");
                }
            }
            let inputs = from_keys(
                model
                    .input_keys()
                    .into_iter()
                    .map(|(k, at)| Binding::Input(k, at))
                    .collect(),
            );
            let table_inputs: Vec<(String, u32)> =
                table.inputs().map(|v| (v.name.clone(), v.vr)).collect();
            assert_eq!(inputs, table_inputs, "{name}");
            // Only the idlers' torques and tau_motor are absent from the FMU.
            let idlers = m.rolls.iter().filter(|r| !r.kind.has_motor()).count();
            assert_eq!(model.input_len(), table_inputs.len() + idlers, "{name}");
            assert_eq!(model.output_len(), real_outputs.len() + idlers, "{name}");
        }
    }
}
