//! FMI 3.0's dependencies, one list for both of their readers: the XML's
//! ModelStructure (`description/xml3.rs`, `<Output>` and
//! `<ContinuousStateDerivative>`) and the binary's
//! fmi3GetVariableDependencies (r2r-fmi3). The table's outputs and the
//! state derivatives are FMI 2.0's ([`model_structure`]); the arrays
//! `span[i].w` and `span[i].wdot` add a pattern per element, from the
//! profile's exact directional derivative (`Model::span_profiles_jvp`)
//! along each state and each input, the union over the same variants and
//! points as [`model_structure`]'s. The XML lists an array's union (its
//! dependencies are of whole variables); the binary gives each element's.

use crate::fmi3::{ArrayKind, Fmi3Layout};
use crate::structure::for_each_point;
use crate::{input_slot, model_structure, VarType, VariableTable};
use r2r_core::machine::Machine;
use std::collections::BTreeSet;

/// The knowns each element of one array depends on.
#[derive(Debug, Clone, PartialEq)]
pub struct ArrayDependencies {
    pub vr: u32,
    /// One sorted list of value references per element, upstream node first.
    pub elements: Vec<Vec<u32>>,
}

impl ArrayDependencies {
    /// The whole array's: the union of its elements'.
    pub fn union(&self) -> Vec<u32> {
        let all: BTreeSet<u32> = self.elements.iter().flatten().copied().collect();
        all.into_iter().collect()
    }
}

/// What each unknown of the FMI 3.0 FMU depends on, after initialization.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Dependencies3 {
    /// The table's outputs, in table order; None: on every known (the
    /// discrete outputs, as in FMI 2.0).
    pub outputs: Vec<(u32, Option<Vec<u32>>)>,
    /// The output arrays (`w`, `wdot`), in layout order.
    pub arrays: Vec<ArrayDependencies>,
    /// The state derivatives, in state order.
    pub derivatives: Vec<(u32, Vec<u32>)>,
}

/// The dependencies of the FMI 3.0 FMU of `machine` (its `table` and
/// `layout`).
pub fn dependencies3(
    machine: &Machine,
    table: &VariableTable,
    layout: &Fmi3Layout,
) -> Dependencies3 {
    let structure = model_structure(machine, table);
    let states: Vec<u32> = table.states().map(|v| v.vr).collect();
    let inputs: Vec<_> = table
        .inputs()
        .filter(|v| v.ty == VarType::Real)
        .map(|v| (v.vr, v.binding))
        .collect();
    let arrays: Vec<_> = layout
        .arrays
        .iter()
        .filter(|a| a.kind != ArrayKind::X)
        .collect();
    let mut sets: Vec<Vec<BTreeSet<u32>>> = vec![Vec::new(); arrays.len()];
    for_each_point(machine, states.len(), |model, y| {
        for c in 0..states.len() + inputs.len() {
            let mut dir = model.zero_direction();
            let known = match c.checked_sub(states.len()) {
                None => {
                    dir.states[c] = 1.0;
                    states[c]
                }
                Some(k) => {
                    let (vr, binding) = inputs[k];
                    match input_slot(&mut dir.inputs, binding) {
                        Some(x) => *x = 1.0,
                        None => continue,
                    }
                    vr
                }
            };
            let (_, slopes) = model.span_profiles_jvp(0.0, y, &dir);
            for (a, set) in arrays.iter().zip(sets.iter_mut()) {
                let Some(p) = slopes.get(a.span) else {
                    continue;
                };
                let values = if a.kind == ArrayKind::W {
                    &p.w
                } else {
                    &p.wdot
                };
                if set.len() < values.len() {
                    set.resize(values.len(), BTreeSet::new());
                }
                for (e, &d) in values.iter().enumerate() {
                    if d != 0.0 {
                        set[e].insert(known);
                    }
                }
            }
        }
    });
    Dependencies3 {
        outputs: structure.outputs,
        arrays: arrays
            .iter()
            .zip(sets)
            .map(|(a, set)| ArrayDependencies {
                vr: a.vr,
                elements: set.into_iter().map(|s| s.into_iter().collect()).collect(),
            })
            .collect(),
        derivatives: structure.derivatives,
    }
}
