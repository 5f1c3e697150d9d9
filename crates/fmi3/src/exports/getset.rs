//! fmi3Get/Set of Float64, Int32, Boolean (scalars and arrays) and UInt64
//! (the structural parameter `nodes`).

use super::{dispatch, null_arg, slice, slice_mut, OK};
use crate::instance::Status;
use crate::state_machine::Call;
use fmi_sys::fmi3::*;
use r2r_interface::{Value, VarType};

const _: fmi3GetFloat64TYPE = Some(fmi3GetFloat64);
const _: fmi3GetInt32TYPE = Some(fmi3GetInt32);
const _: fmi3GetBooleanTYPE = Some(fmi3GetBoolean);
const _: fmi3GetUInt64TYPE = Some(fmi3GetUInt64);
const _: fmi3SetFloat64TYPE = Some(fmi3SetFloat64);
const _: fmi3SetInt32TYPE = Some(fmi3SetInt32);
const _: fmi3SetBooleanTYPE = Some(fmi3SetBoolean);
const _: fmi3SetUInt64TYPE = Some(fmi3SetUInt64);

/// The body of the typed getters.
///
/// # Safety
/// FMI pointer contract: `vr` holds `nvr` references, `values` `n` values.
unsafe fn get<T>(
    c: fmi3Instance,
    name: &str,
    ty: VarType,
    (vr, nvr): (*const fmi3ValueReference, usize),
    (values, n): (*mut T, usize),
    convert: impl Fn(Value) -> T,
) -> Status {
    // SAFETY: see the function's contract.
    unsafe {
        dispatch(c, Call::Get, name, |inst| {
            let (Some(vrs), Some(out)) = (slice(vr, nvr), slice_mut(values, n)) else {
                return null_arg(inst, name, "valueReferences or values");
            };
            match inst.get(name, vrs, ty, n) {
                Ok(got) => {
                    for (o, v) in out.iter_mut().zip(got) {
                        *o = convert(v);
                    }
                    OK
                }
                Err(s) => s,
            }
        })
    }
}

/// The body of the typed setters.
///
/// # Safety
/// FMI pointer contract: `vr` holds `nvr` references, `values` `n` values.
unsafe fn set<T: Copy>(
    c: fmi3Instance,
    name: &str,
    ty: VarType,
    (vr, nvr): (*const fmi3ValueReference, usize),
    (values, n): (*const T, usize),
    convert: impl Fn(T) -> Value,
) -> Status {
    // SAFETY: see the function's contract.
    unsafe {
        dispatch(c, Call::Set, name, |inst| {
            let (Some(vrs), Some(given)) = (slice(vr, nvr), slice(values, n)) else {
                return null_arg(inst, name, "valueReferences or values");
            };
            let values: Vec<Value> = given.iter().map(|&x| convert(x)).collect();
            inst.set(name, vrs, &values, ty)
        })
    }
}

fn real(v: Value) -> f64 {
    match v {
        Value::Real(x) => x,
        Value::Integer(i) => i as f64,
        Value::Boolean(b) => f64::from(u8::from(b)),
    }
}

fn int(v: Value) -> i32 {
    match v {
        // Every Integer row's range lies in i32 (n <= 5000, modes 0/1).
        Value::Integer(i) => i.clamp(i32::MIN as i64, i32::MAX as i64) as i32,
        Value::Real(x) => x as i32,
        Value::Boolean(b) => i32::from(b),
    }
}

fn boolean(v: Value) -> bool {
    match v {
        Value::Boolean(b) => b,
        Value::Integer(i) => i != 0,
        Value::Real(x) => x != 0.0,
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    // SAFETY: FMI contract.
    unsafe {
        get(
            instance,
            "fmi3GetFloat64",
            VarType::Real,
            (valueReferences, nValueReferences),
            (values, nValues),
            real,
        )
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    // SAFETY: FMI contract.
    unsafe {
        get(
            instance,
            "fmi3GetInt32",
            VarType::Integer,
            (valueReferences, nValueReferences),
            (values, nValues),
            int,
        )
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    // SAFETY: FMI contract.
    unsafe {
        get(
            instance,
            "fmi3GetBoolean",
            VarType::Boolean,
            (valueReferences, nValueReferences),
            (values, nValues),
            boolean,
        )
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    // SAFETY: FMI contract.
    unsafe {
        set(
            instance,
            "fmi3SetFloat64",
            VarType::Real,
            (valueReferences, nValueReferences),
            (values, nValues),
            Value::Real,
        )
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    // `n` is set in Configuration Mode, where the table's Set row does
    // not hold: the structural row then.
    // SAFETY: FMI contract.
    unsafe {
        let configuring = (instance as *const crate::instance::Instance)
            .as_ref()
            .is_some_and(|i| i.state == crate::state_machine::State::ConfigurationMode);
        let call = if configuring {
            Call::SetStructural
        } else {
            Call::Set
        };
        dispatch(instance, call, "fmi3SetInt32", |inst| {
            let (Some(vrs), Some(given)) = (
                slice(valueReferences, nValueReferences),
                slice(values, nValues),
            ) else {
                return null_arg(inst, "fmi3SetInt32", "valueReferences or values");
            };
            let values: Vec<Value> = given.iter().map(|&x| Value::Integer(x.into())).collect();
            inst.set("fmi3SetInt32", vrs, &values, VarType::Integer)
        })
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    // SAFETY: FMI contract.
    unsafe {
        set(
            instance,
            "fmi3SetBoolean",
            VarType::Boolean,
            (valueReferences, nValueReferences),
            (values, nValues),
            Value::Boolean,
        )
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetUInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3UInt64,
    nValues: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetUInt64";
    // SAFETY: FMI contract.
    unsafe {
        dispatch(instance, Call::GetStructural, F, |inst| {
            let (Some(vrs), Some(out)) = (
                slice(valueReferences, nValueReferences),
                slice_mut(values, nValues),
            ) else {
                return null_arg(inst, F, "valueReferences or values");
            };
            if nValues != nValueReferences {
                return inst.error(&format!(
                    "{F}: nValues = {nValues}, but the value references hold {nValueReferences} values"
                ));
            }
            match inst.get_nodes(F, vrs) {
                Ok(got) => {
                    out.copy_from_slice(&got);
                    OK
                }
                Err(s) => s,
            }
        })
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetUInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3UInt64,
    nValues: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetUInt64";
    // SAFETY: FMI contract.
    unsafe {
        dispatch(instance, Call::SetStructural, F, |inst| {
            let (Some(vrs), Some(given)) = (
                slice(valueReferences, nValueReferences),
                slice(values, nValues),
            ) else {
                return null_arg(inst, F, "valueReferences or values");
            };
            if nValues != nValueReferences {
                return inst.error(&format!(
                    "{F}: nValues = {nValues}, but the value references hold {nValueReferences} values"
                ));
            }
            inst.set_nodes(F, vrs, given)
        })
    }
}
