//! fmi3GetNumberOfVariableDependencies and fmi3GetVariableDependencies
//! (`providesPerElementDependencies = true`): the lists the XML's
//! ModelStructure is written from (`r2r_interface::dependencies3`, of the
//! machine as packed), per element for the arrays.
//!
//! - From fmi3ExitInitializationMode on (the runtime dependencies): a
//!   table output or state derivative gives its `<Output>` or
//!   `<ContinuousStateDerivative>` list; a discrete output (declared
//!   without a list: on every known) and an event indicator give every
//!   input and continuous state; `span[i].w` and `span[i].wdot` give each
//!   element's knowns, element index 1 upstream. Everything else is a
//!   known or fixed: no dependencies.
//! - Before it (the initial dependencies): every `<InitialUnknown>`
//!   (declared without a list) depends on every known of Initialization
//!   Mode: `time`, the inputs, the parameters and `nodes`.
//!
//! The knowns are scalars (element index 0), each entry `fmi3Dependent`
//! (no structure claimed). The lists are the union over the switches an
//! importer may set, so a superset at any one operating point. After the
//! grid is changed in Configuration Mode the arrays' elements no longer
//! match the packed grid's: each array then gives its union for all its
//! elements (element index 0).

use super::{Instance, Target};
use crate::state_machine::State;
use fmi_sys::fmi3::{fmi3DependencyKind, fmi3DependencyKind_fmi3Dependent};
use r2r_interface::dependencies3::{dependencies3, Dependencies3};
use r2r_interface::fmi3::{ArrayKind, TIME_VR};
use r2r_interface::{Binding, Causality};

/// One dependency: (element of the dependent, independent, its element, kind).
pub type Entry = (usize, u32, usize, fmi3DependencyKind);

impl Instance {
    /// The lists, computed at the first call (a dual evaluation per known
    /// and sample point: 7 to 70 ms on the presets, measured).
    fn dependency_lists(&mut self) -> &Dependencies3 {
        if self.dependencies.is_none() {
            let lists = dependencies3(&self.packed, self.core.table(), &self.layout);
            self.dependencies = Some(lists);
        }
        self.dependencies.get_or_insert_with(Dependencies3::default)
    }

    /// The runtime knowns of an unknown declared without a list.
    fn all_knowns(&self) -> Vec<u32> {
        let t = self.table();
        t.inputs().chain(t.states()).map(|v| v.vr).collect()
    }

    /// The dependencies of `vr` now, or the refusal.
    pub fn variable_dependencies(&mut self, f: &str, vr: u32) -> Result<Vec<Entry>, String> {
        if self.hosted {
            return Err(format!(
                "{f}: not provided by this component FMU (providesPerElementDependencies = false)"
            ));
        }
        let dependent = |k: u32| (0, k, 0, fmi3DependencyKind_fmi3Dependent);
        let target = self.target(vr);
        if target.is_none() && vr != self.layout.nodes_vr {
            return Err(format!("{f}: unknown value reference {vr}"));
        }
        let initial = matches!(
            self.state,
            State::Instantiated | State::ConfigurationMode | State::InitializationMode
        );
        if initial {
            let unknown = match target {
                Some(Target::Scalar) => self
                    .table()
                    .get(vr)
                    .is_some_and(|v| matches!(v.causality, Causality::Output | Causality::Local)),
                Some(Target::Array(..)) => true,
                _ => false,
            };
            if !unknown {
                return Ok(Vec::new());
            }
            let t = self.table();
            let knowns = std::iter::once(TIME_VR)
                .chain(t.inputs().map(|v| v.vr))
                .chain(
                    t.variables()
                        .iter()
                        .filter(|v| v.causality == Causality::Parameter)
                        .map(|v| v.vr),
                )
                .chain(std::iter::once(self.layout.nodes_vr));
            return Ok(knowns.map(dependent).collect());
        }
        let nodes = self.nodes();
        let binding = self.table().get(vr).map(|v| (v.binding, v.causality));
        let all = self.all_knowns();
        let lists = self.dependency_lists();
        let entries = match target {
            Some(Target::Scalar) => match binding {
                Some((Binding::Derivative(_), _)) => lists
                    .derivatives
                    .iter()
                    .find(|(d, _)| *d == vr)
                    .map_or_else(Vec::new, |(_, l)| {
                        l.iter().copied().map(dependent).collect()
                    }),
                Some((_, Causality::Output)) => {
                    match lists.outputs.iter().find(|(o, _)| *o == vr) {
                        Some((_, Some(l))) => l.iter().copied().map(dependent).collect(),
                        _ => all.into_iter().map(dependent).collect(),
                    }
                }
                _ => Vec::new(),
            },
            Some(Target::Array(_, ArrayKind::X)) | Some(Target::Time) | None => Vec::new(),
            Some(Target::Array(..)) => match lists.arrays.iter().find(|a| a.vr == vr) {
                Some(a) if a.elements.len() == nodes => a
                    .elements
                    .iter()
                    .enumerate()
                    .flat_map(|(e, l)| {
                        l.iter()
                            .map(move |&k| (e + 1, k, 0, fmi3DependencyKind_fmi3Dependent))
                    })
                    .collect(),
                Some(a) => a.union().into_iter().map(dependent).collect(),
                None => all.into_iter().map(dependent).collect(),
            },
            Some(Target::Indicator(_)) => all.into_iter().map(dependent).collect(),
            Some(Target::Nodes) => Vec::new(),
        };
        Ok(entries)
    }
}
