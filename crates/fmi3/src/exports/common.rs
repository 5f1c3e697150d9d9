//! Version, logging, instantiation, Configuration and Initialization
//! Mode, termination, reset and freeing.

use super::{dispatch, null_arg, slice, text, ERROR, OK};
use crate::instance::{CoSimMode, Instance};
use crate::logger::sink;
use crate::state_machine::{Call, Kind, State};
use fmi_sys::fmi3::*;
use r2r_fmi2::instance::{Instance as Core, Kind as CoreKind};
use r2r_fmi2::logger::Logger;
use r2r_fmi2::resources::{load_component, load_machine};
use std::ffi::c_char;
use std::panic::catch_unwind;
use std::path::Path;
use std::ptr;

const _: fmi3GetVersionTYPE = Some(fmi3GetVersion);
const _: fmi3SetDebugLoggingTYPE = Some(fmi3SetDebugLogging);
const _: fmi3InstantiateModelExchangeTYPE = Some(fmi3InstantiateModelExchange);
const _: fmi3InstantiateCoSimulationTYPE = Some(fmi3InstantiateCoSimulation);
const _: fmi3FreeInstanceTYPE = Some(fmi3FreeInstance);
const _: fmi3EnterConfigurationModeTYPE = Some(fmi3EnterConfigurationMode);
const _: fmi3ExitConfigurationModeTYPE = Some(fmi3ExitConfigurationMode);
const _: fmi3EnterInitializationModeTYPE = Some(fmi3EnterInitializationMode);
const _: fmi3ExitInitializationModeTYPE = Some(fmi3ExitInitializationMode);
const _: fmi3EnterEventModeTYPE = Some(fmi3EnterEventMode);
const _: fmi3TerminateTYPE = Some(fmi3Terminate);
const _: fmi3ResetTYPE = Some(fmi3Reset);

#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    fmi3Version.as_ptr() as *const c_char
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    const F: &str = "fmi3SetDebugLogging";
    // SAFETY: FMI contract on the pointers.
    unsafe {
        dispatch(instance, Call::SetDebugLogging, F, |inst| {
            let Some(cats) = slice(categories, nCategories) else {
                return null_arg(inst, F, "categories");
            };
            let names: Vec<String> = cats.iter().map(|&s| text(s).unwrap_or_default()).collect();
            inst.core.set_debug_logging(loggingOn, &names) as fmi3Status
        })
    }
}

/// The body of both instantiate functions.
///
/// # Safety
/// FMI 3.0 contract: NULL or valid strings; `env` and `log` the importer's.
#[allow(clippy::too_many_arguments)]
unsafe fn instantiate(
    fname: &str,
    kind: Kind,
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    loggingOn: fmi3Boolean,
    env: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
    cosim: CoSimMode,
) -> fmi3Instance {
    let result = catch_unwind(|| {
        // SAFETY: FMI contract: NULL or valid strings.
        let (name, token, resources) = unsafe {
            (
                text(instanceName),
                text(instantiationToken),
                text(resourcePath),
            )
        };
        let _ = name;
        let logger = || Logger::with_sink(sink(log, env), loggingOn);
        let fail = |msg: String| {
            logger().log_always(
                ERROR as _,
                r2r_fmi2::logger::Category::StatusError,
                &format!("{fname}: {msg}"),
            );
            ptr::null_mut()
        };
        let Some(resources) = resources else {
            return fail("resourcePath is NULL".into());
        };
        let dir = Path::new(&resources);
        let loaded = load_machine(dir).and_then(|m| Ok((m, load_component(dir)?)));
        let (machine, component) = match loaded {
            Ok(m) => m,
            Err(e) => return fail(e.to_string()),
        };
        let core_kind = match kind {
            Kind::ModelExchange => CoreKind::ModelExchange,
            Kind::CoSimulation => CoreKind::CoSimulation,
        };
        // A hosted controller or drive (r2r_interface::component) or the plant.
        let mut inst = match component {
            None => Instance::new(Core::of_kind(logger(), machine, core_kind), kind),
            Some(_) if kind == Kind::ModelExchange => {
                return fail("this controller/drive FMU is Co-Simulation only".into())
            }
            Some(k) => {
                let hosted = match r2r_interface::component::build(k, &machine) {
                    Ok(c) => c,
                    Err(e) => return fail(e.to_string()),
                };
                match Instance::hosting(Core::hosting(logger(), machine, hosted), k) {
                    Ok(i) => i,
                    Err(e) => return fail(e),
                }
            }
        };
        inst.cosim = cosim;
        if token.as_deref() != Some(inst.token()) {
            let expected = inst.token().to_string();
            drop(inst);
            return fail(format!(
                "instantiationToken {} does not match the machine description in the resources ({expected})",
                token.as_deref().unwrap_or("NULL")
            ));
        }
        Box::into_raw(Box::new(inst)) as fmi3Instance
    });
    result.unwrap_or(ptr::null_mut())
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    let _ = visible;
    // SAFETY: the importer's contract, passed on.
    unsafe {
        instantiate(
            "fmi3InstantiateModelExchange",
            Kind::ModelExchange,
            instanceName,
            instantiationToken,
            resourcePath,
            loggingOn,
            instanceEnvironment,
            logMessage,
            CoSimMode::default(),
        )
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    earlyReturnAllowed: fmi3Boolean,
    requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    // No variable is an intermediate one (intermediateUpdate="false" on
    // every variable): the list is empty or ignored.
    let _ = (
        visible,
        requiredIntermediateVariables,
        nRequiredIntermediateVariables,
    );
    let cosim = CoSimMode {
        event_mode_used: eventModeUsed,
        early_return_allowed: earlyReturnAllowed,
        intermediate_update: intermediateUpdate,
        env: instanceEnvironment,
    };
    // SAFETY: the importer's contract, passed on.
    unsafe {
        instantiate(
            "fmi3InstantiateCoSimulation",
            Kind::CoSimulation,
            instanceName,
            instantiationToken,
            resourcePath,
            loggingOn,
            instanceEnvironment,
            logMessage,
            cosim,
        )
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    // SAFETY: instance comes from fmi3Instantiate*; after the legality
    // check nothing else refers to it, and the importer may not use it again.
    unsafe {
        let status = dispatch(instance, Call::FreeInstance, "fmi3FreeInstance", |_| OK);
        if status == OK {
            let _ = catch_unwind(|| drop(Box::from_raw(instance as *mut Instance)));
        }
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: FMI contract.
    unsafe {
        dispatch(
            instance,
            Call::EnterConfigurationMode,
            "fmi3EnterConfigurationMode",
            |_| OK,
        )
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: FMI contract.
    unsafe {
        dispatch(
            instance,
            Call::ExitConfigurationMode,
            "fmi3ExitConfigurationMode",
            |inst| inst.exit_configuration_mode(),
        )
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    let tol = toleranceDefined.then_some(tolerance);
    let stop = stopTimeDefined.then_some(stopTime);
    // SAFETY: FMI contract.
    unsafe {
        dispatch(
            instance,
            Call::EnterInitializationMode,
            "fmi3EnterInitializationMode",
            |inst| {
                let s = inst.core.setup_experiment(tol, startTime, stop);
                if s != OK as _ {
                    return s as fmi3Status;
                }
                inst.core.enter_initialization_mode() as fmi3Status
            },
        )
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: FMI contract.
    unsafe {
        dispatch(
            instance,
            Call::ExitInitializationMode,
            "fmi3ExitInitializationMode",
            |inst| {
                let s = inst.core.exit_initialization_mode() as fmi3Status;
                if s != ERROR {
                    inst.state = match inst.kind {
                        Kind::ModelExchange => State::EventMode,
                        Kind::CoSimulation => State::StepMode,
                    };
                }
                s
            },
        )
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: FMI contract.
    unsafe {
        dispatch(
            instance,
            Call::EnterEventMode,
            "fmi3EnterEventMode",
            |inst| match inst.kind {
                Kind::ModelExchange => inst.core.enter_event_mode() as fmi3Status,
                Kind::CoSimulation => OK,
            },
        )
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: FMI contract.
    unsafe {
        dispatch(instance, Call::Terminate, "fmi3Terminate", |inst| {
            inst.core.terminate() as fmi3Status
        })
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: FMI contract.
    unsafe { dispatch(instance, Call::Reset, "fmi3Reset", |inst| inst.reset()) }
}
