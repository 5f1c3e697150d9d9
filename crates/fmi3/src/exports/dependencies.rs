//! fmi3GetNumberOfVariableDependencies and fmi3GetVariableDependencies:
//! the instance's lists (`crate::instance`'s `dependencies`).

use super::{dispatch, null_arg, put, slice_mut, OK};
use crate::state_machine::Call;
use fmi_sys::fmi3::*;

const _: fmi3GetNumberOfVariableDependenciesTYPE = Some(fmi3GetNumberOfVariableDependencies);
const _: fmi3GetVariableDependenciesTYPE = Some(fmi3GetVariableDependencies);

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    instance: fmi3Instance,
    valueReference: fmi3ValueReference,
    nDependencies: *mut usize,
) -> fmi3Status {
    const F: &str = "fmi3GetNumberOfVariableDependencies";
    // SAFETY: FMI contract.
    unsafe {
        dispatch(instance, Call::GetNumberOfVariableDependencies, F, |inst| {
            if nDependencies.is_null() {
                return null_arg(inst, F, "nDependencies");
            }
            match inst.variable_dependencies(F, valueReference) {
                Ok(entries) => {
                    put(nDependencies, entries.len());
                    OK
                }
                Err(m) => inst.error(&m),
            }
        })
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    instance: fmi3Instance,
    dependent: fmi3ValueReference,
    elementIndicesOfDependent: *mut usize,
    independents: *mut fmi3ValueReference,
    elementIndicesOfIndependents: *mut usize,
    dependencyKinds: *mut fmi3DependencyKind,
    nDependencies: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetVariableDependencies";
    // SAFETY: FMI contract.
    unsafe {
        dispatch(instance, Call::GetNumberOfVariableDependencies, F, |inst| {
            let (Some(ed), Some(ind), Some(ei), Some(kinds)) = (
                slice_mut(elementIndicesOfDependent, nDependencies),
                slice_mut(independents, nDependencies),
                slice_mut(elementIndicesOfIndependents, nDependencies),
                slice_mut(dependencyKinds, nDependencies),
            ) else {
                return null_arg(inst, F, "an output buffer");
            };
            let entries = match inst.variable_dependencies(F, dependent) {
                Ok(e) => e,
                Err(m) => return inst.error(&m),
            };
            if entries.len() != nDependencies {
                return inst.error(&format!(
                    "{F}: nDependencies = {nDependencies}, but value reference {dependent} has {} now (fmi3GetNumberOfVariableDependencies)",
                    entries.len()
                ));
            }
            for (k, &(e, i, ie, kind)) in entries.iter().enumerate() {
                ed[k] = e;
                ind[k] = i;
                ei[k] = ie;
                kinds[k] = kind;
            }
            OK
        })
    }
}
