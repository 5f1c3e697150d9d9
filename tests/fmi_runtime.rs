//! The FMI 2.0 CS runtime through the C ABI of the built cdylib: state
//! machine, value checks, logging, instantiation refusals, reset.

use crate::fmi_support;
use fmi_support::*;
use fmi_sys::fmi2::*;
use std::ffi::{CStr, CString};

fn one_span() -> (Resources, Fmu) {
    let r = Resources::preset("one_span");
    let f = r.instantiate();
    (r, f)
}

#[test]
fn version_and_platform() {
    let a = api();
    let v = unsafe { CStr::from_ptr((a.fmi2GetVersion.unwrap())()) };
    let p = unsafe { CStr::from_ptr((a.fmi2GetTypesPlatform.unwrap())()) };
    assert_eq!(v.to_str(), Ok("2.0"));
    assert_eq!(p.to_str(), Ok("default"));
}

#[test]
fn do_step_before_initialization_is_an_illegal_call() {
    let (_r, f) = one_span();
    assert_eq!(f.do_step(0.0, 1e-3), ERROR);
    assert!(
        f.logged(&["Illegal call sequence", "fmi2DoStep"]),
        "{:?}",
        f.take_log()
    );
    // The instance is now in the error state: a get is legal, a set is not.
    assert_eq!(f.get_reals(&[f.vr("v_ref")]).0, OK);
    assert_eq!(f.set_real("v_ref", 1.0), ERROR);
    assert!(f.logged(&["Illegal call sequence", "fmi2SetReal"]));
}

#[test]
fn state_table_cases() {
    let (_r, f) = one_span();
    // Instantiated: no get, no exit.
    assert_eq!(f.get_reals(&[f.vr("v_ref")]).0, ERROR);
    assert!(f.logged(&["Illegal call sequence", "fmi2GetReal"]));
    assert_eq!(f.reset(), OK);
    assert_eq!(f.exit_init(), ERROR);
    assert!(f.logged(&["Illegal call sequence", "fmi2ExitInitializationMode"]));
    assert_eq!(f.reset(), OK);
    // Initialization mode: outputs readable, setup no more.
    assert_eq!(f.setup(None, 0.0), OK);
    assert_eq!(f.enter_init(), OK);
    assert_eq!(f.get_reals(&[f.vr("span[1].T"), f.vr("unwinder.R")]).0, OK);
    assert_eq!(f.setup(None, 0.0), ERROR);
    assert!(f.logged(&["Illegal call sequence", "fmi2SetupExperiment"]));
    assert_eq!(f.reset(), OK);
    f.initialize();
    // Step complete: no enter init, cancel step never legal, terminate then no step.
    assert_eq!(f.enter_init(), ERROR);
    assert!(f.logged(&["Illegal call sequence", "fmi2EnterInitializationMode"]));
    assert_eq!(f.reset(), OK);
    f.initialize();
    assert_eq!(f.cancel_step(), ERROR);
    assert!(f.logged(&["Illegal call sequence", "fmi2CancelStep"]));
    assert_eq!(f.reset(), OK);
    f.initialize();
    assert_eq!(f.do_step(0.0, 1e-3), OK);
    assert_eq!(f.terminate(), OK);
    assert_eq!(f.do_step(1e-3, 1e-3), ERROR);
    assert!(f.logged(&["Illegal call sequence", "fmi2DoStep"]));
}

#[test]
fn fixed_parameter_after_initialization_is_refused_by_name() {
    let (_r, f) = one_span();
    f.initialize();
    let before = f.get_real("web.E");
    assert_eq!(f.set_real("web.E", 1e9), ERROR);
    assert!(
        f.logged(&["fmi2SetReal", "web.E", "fixed parameter"]),
        "{:?}",
        f.take_log()
    );
    assert_eq!(f.get_real("web.E"), before);
}

#[test]
fn tunable_parameters_and_inputs_can_be_set_after_initialization() {
    let (_r, f) = one_span();
    f.initialize();
    assert_eq!(f.set_real("span[1].x_probe", 0.25), OK);
    assert_eq!(f.set_real("unwinder.C", 0.01), OK);
    assert_eq!(f.set_integer("control_mode", 1), OK);
    assert_eq!(f.set_real("v_ref", 0.5), OK);
    assert_eq!(f.get_real("span[1].x_probe"), 0.25);
    assert_eq!(f.get_real("v_ref"), 0.5);
    assert_eq!(f.do_step(0.0, 1e-3), OK, "{:?}", f.take_log());
}

#[test]
fn output_cannot_be_set_and_wrong_type_or_unknown_vr_is_refused() {
    let (_r, f) = one_span();
    assert_eq!(f.set_real("span[1].T", 1.0), ERROR);
    assert!(f.logged(&["fmi2SetReal", "span[1].T", "output"]));
    assert_eq!(f.reset(), OK);
    assert_eq!(f.set_reals(&[99_999], &[1.0]), ERROR);
    assert!(f.logged(&["fmi2SetReal", "unknown value reference 99999"]));
    assert_eq!(f.reset(), OK);
    // n is an Integer.
    assert_eq!(f.set_reals(&[f.vr("n")], &[10.0]), ERROR);
    assert!(f.logged(&["fmi2SetReal", "(n)", "Integer"]));
    assert_eq!(f.reset(), OK);
    f.initialize();
    let vr = [f.vr("span[1].slack")];
    let mut out = [0i32];
    assert_eq!(
        unsafe { (api().fmi2GetInteger.unwrap())(f.c, vr.as_ptr(), 1, out.as_mut_ptr()) },
        ERROR
    );
    assert!(f.logged(&["fmi2GetInteger", "span[1].slack", "Boolean"]));
    // No String variables.
    assert_eq!(f.reset(), OK);
    let s = CString::new("x").unwrap();
    let vr = [f.vr("v_ref")];
    assert_eq!(
        unsafe { (api().fmi2SetString.unwrap())(f.c, vr.as_ptr(), 1, [s.as_ptr()].as_ptr()) },
        ERROR
    );
    assert!(f.logged(&["fmi2SetString", "v_ref", "not a String"]));
}

#[test]
fn non_finite_and_out_of_range_values_are_refused_and_nothing_is_applied() {
    let (_r, f) = one_span();
    f.initialize();
    let v_ref = f.get_real("v_ref");
    let dist = f.get_real("span[1].disturbance");
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(f.reset(), OK);
        f.initialize();
        // The good value first: it must not be applied either.
        let vrs = [f.vr("v_ref"), f.vr("span[1].disturbance")];
        assert_eq!(f.set_reals(&vrs, &[v_ref + 1.0, bad]), ERROR);
        assert!(
            f.logged(&["fmi2SetReal", "span[1].disturbance", "not finite"]),
            "{:?}",
            f.take_log()
        );
        assert!(f.logged(&["nothing of this call was applied"]));
        assert_eq!(f.get_real("v_ref"), v_ref);
        assert_eq!(f.get_real("span[1].disturbance"), dist);
    }
    assert_eq!(f.reset(), OK);
    let vrs = [f.vr("span[1].L"), f.vr("span[1].x_probe")];
    assert_eq!(f.set_reals(&vrs, &[2.0, 1.5]), ERROR);
    assert!(f.logged(&["span[1].x_probe", "out of range", "[0, 1]"]));
    assert_eq!(f.get_real("span[1].L"), 1.0);
}

#[test]
fn invalid_parameters_are_named_when_set_and_at_exit_initialization() {
    let (_r, f) = one_span();
    assert_eq!(f.set_real("span[1].L", -1.0), ERROR);
    assert!(f.logged(&["span[1].L", "must be > 0"]));
    assert_eq!(f.reset(), OK);
    assert_eq!(f.set_integer("n", 1), ERROR);
    assert!(
        f.logged(&["fmi2SetInteger", "n = 1", "[2, 5000]"]),
        "{:?}",
        f.take_log()
    );
    assert_eq!(f.reset(), OK);
    // Consistency is checked at exit: core radius above the initial radius.
    assert_eq!(f.setup(None, 0.0), OK);
    assert_eq!(f.enter_init(), OK);
    assert_eq!(f.set_real("unwinder.Rc", 0.2), OK);
    assert_eq!(f.set_real("rewinder.Rc", 0.05), OK);
    assert_eq!(f.exit_init(), ERROR);
    assert!(
        f.logged(&[
            "fmi2ExitInitializationMode",
            "unwinder.Rc",
            "below its initial radius"
        ]),
        "{:?}",
        f.take_log()
    );
    assert!(f.logged(&["fmi2ExitInitializationMode", "rewinder.Rc"]));
    // Reset brings back the start values, and a normal run works.
    assert_eq!(f.reset(), OK);
    f.initialize();
    assert_eq!(f.get_real("unwinder.Rc"), 0.04);
}

#[test]
fn wrong_communication_point_and_step_size_are_refused() {
    let (_r, f) = one_span();
    f.initialize();
    assert_eq!(f.do_step(0.0, 0.01), OK);
    // Round-off of n*h is accepted.
    assert_eq!(f.do_step(0.01 + 1e-12, 0.01), OK);
    assert_eq!(f.do_step(0.03, 0.01), ERROR);
    assert!(
        f.logged(&["fmi2DoStep", "currentCommunicationPoint"]),
        "{:?}",
        f.take_log()
    );
    assert_eq!(f.reset(), OK);
    f.initialize();
    assert_eq!(f.do_step(0.0, 0.0), ERROR);
    assert!(f.logged(&["fmi2DoStep", "communicationStepSize"]));
    assert_eq!(f.reset(), OK);
    f.initialize();
    assert_eq!(f.do_step(0.0, -1.0), ERROR);
}

#[test]
fn after_an_error_only_the_listed_calls_are_legal() {
    let (_r, f) = one_span();
    f.initialize();
    assert_eq!(f.do_step(0.0, 0.01), OK);
    let mut saved: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(f.get_state(&mut saved), OK);
    assert_eq!(f.do_step(5.0, 0.01), ERROR);
    // Legal: get, status, set FMU state, reset, free.
    assert_eq!(f.get_reals(&[f.vr("span[1].T")]).0, OK);
    assert_eq!(f.terminated().0, OK);
    assert_eq!(f.last_successful_time(), (OK, 0.01));
    // Illegal: stepping, setting, initialization, getting a state.
    assert_eq!(f.do_step(0.01, 0.01), ERROR);
    assert_eq!(f.set_real("v_ref", 1.0), ERROR);
    assert_eq!(f.enter_init(), ERROR);
    let mut other: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(f.get_state(&mut other), ERROR);
    assert!(other.is_null());
    // Back to the state taken before the error, and stepping goes on.
    assert_eq!(f.set_state(saved), OK);
    assert_eq!(f.do_step(0.01, 0.01), OK, "{:?}", f.take_log());
    assert_eq!(f.free_state(&mut saved), OK);
    assert!(saved.is_null());
}

#[test]
fn reset_reproduces_the_first_run_bit_for_bit() {
    let (_r, f) = one_span();
    let run = |f: &Fmu| {
        f.initialize();
        assert_eq!(f.set_real("unwinder.tau", -4.0), OK);
        assert_eq!(f.set_derivative("span[1].disturbance", 1, 1e-3), OK);
        f.record(0.0, 0.01, 20)
    };
    let first = run(&f);
    assert_eq!(f.reset(), OK);
    assert_eq!(f.get_reals(&[f.vr("unwinder.tau")]).0, ERROR); // Instantiated: no get
    assert_eq!(f.reset(), OK);
    let second = run(&f);
    assert_eq!(first, second);
}

#[test]
fn start_values_are_the_machine_description() {
    let (_r, f) = one_span();
    assert_eq!(f.setup(None, 0.0), OK);
    assert_eq!(f.enter_init(), OK);
    assert_eq!(f.get_real("unwinder.tau"), -0.15 * 30.0);
    assert_eq!(f.get_real("rewinder.tau"), 0.04 * 30.0);
    assert_eq!(f.get_real("v_ref"), 0.0);
    assert_eq!(f.get_real("web.E"), 117e9);
    let (s, n) = f.get_integers(&[f.vr("n")]);
    assert_eq!((s, n[0]), (OK, 50));
    let (s, b) = f.get_booleans(&[f.vr("r2r_coupled"), f.vr("span[1].slack")]);
    assert_eq!(s, OK);
    assert_eq!(b[0], 1);
}

#[test]
fn input_derivatives_order_one_only_and_inputs_only() {
    let (_r, f) = one_span();
    f.initialize();
    assert_eq!(f.set_derivative("v_ref", 1, 0.5), OK);
    assert_eq!(f.set_derivative("v_ref", 2, 0.5), ERROR);
    assert!(f.logged(&["fmi2SetRealInputDerivatives", "v_ref", "order 2"]));
    assert_eq!(f.reset(), OK);
    f.initialize();
    assert_eq!(f.set_derivative("span[1].T", 1, 0.5), ERROR);
    assert!(f.logged(&["fmi2SetRealInputDerivatives", "span[1].T", "not an input"]));
    assert_eq!(f.reset(), OK);
    f.initialize();
    assert_eq!(f.set_derivative("v_ref", 1, f64::NAN), ERROR);
}

#[test]
fn unsupported_functions_are_refused_with_a_log() {
    let (_r, f) = one_span();
    f.initialize();
    let vr = [f.vr("span[1].T")];
    let known = [f.vr("v_ref")];
    let mut out = [0.0];
    let s = unsafe {
        (api().fmi2GetDirectionalDerivative.unwrap())(
            f.c,
            vr.as_ptr(),
            1,
            known.as_ptr(),
            1,
            [1.0].as_ptr(),
            out.as_mut_ptr(),
        )
    };
    // Provided (exact, tests/python/test_model_exchange.py); an output as
    // a known is refused with the reason.
    assert_eq!(s, OK);
    assert!(out[0].is_finite());
    let s = unsafe {
        (api().fmi2GetDirectionalDerivative.unwrap())(
            f.c,
            vr.as_ptr(),
            1,
            vr.as_ptr(),
            1,
            [1.0].as_ptr(),
            out.as_mut_ptr(),
        )
    };
    assert_eq!(s, ERROR);
    assert!(f.logged(&[
        "fmi2GetDirectionalDerivative",
        "span[1].T",
        "is not a known"
    ]));
    assert_eq!(f.reset(), OK);
    f.initialize();
    let output_derivative = |order: i32, out: &mut [f64; 1]| unsafe {
        (api().fmi2GetRealOutputDerivatives.unwrap())(
            f.c,
            vr.as_ptr(),
            1,
            [order].as_ptr(),
            out.as_mut_ptr(),
        )
    };
    // First order is provided (checked against a central difference in
    // tests/python/test_output_derivatives.py); the second is refused.
    out[0] = f64::NAN;
    assert_eq!(output_derivative(1, &mut out), OK);
    assert!(out[0].is_finite());
    assert_eq!(output_derivative(2, &mut out), ERROR);
    assert!(f.logged(&[
        "fmi2GetRealOutputDerivatives",
        "span[1].T",
        "order 2",
        "maxOutputDerivativeOrder = 1"
    ]));
}

#[test]
fn debug_logging_categories() {
    let (_r, f) = one_span();
    let set = |on: i32, names: &[&str]| {
        let c: Vec<CString> = names.iter().map(|n| CString::new(*n).unwrap()).collect();
        let p: Vec<_> = c.iter().map(|s| s.as_ptr()).collect();
        unsafe { (api().fmi2SetDebugLogging.unwrap())(f.c, on, p.len(), p.as_ptr()) }
    };
    assert_eq!(set(1, &["logEvents", "logStatusWarning"]), OK);
    assert_eq!(set(0, &[]), OK);
    assert_eq!(set(1, &["logAll"]), OK);
    assert_eq!(set(1, &["logEvents", "logNonsense"]), ERROR);
    assert!(f.logged(&["fmi2SetDebugLogging", "logNonsense"]));
}

#[test]
fn status_queries() {
    let (_r, f) = one_span();
    f.initialize();
    assert_eq!(f.do_step(0.0, 0.01), OK);
    assert_eq!(f.terminated(), (OK, false));
    assert_eq!(f.last_successful_time(), (OK, 0.01));
    let mut st = 99;
    assert_eq!(
        unsafe { (api().fmi2GetStatus.unwrap())(f.c, fmi2StatusKind_fmi2DoStepStatus, &mut st) },
        OK
    );
    assert_eq!(st, OK);
    // Not available from this FMU: fmi2Discard, and the instance carries on.
    assert_eq!(
        unsafe { (api().fmi2GetStatus.unwrap())(f.c, fmi2StatusKind_fmi2PendingStatus, &mut st) },
        DISCARD
    );
    assert_eq!(f.do_step(0.01, 0.01), OK);
}

#[test]
fn instantiate_refuses_unknown_guid_missing_resources_and_unknown_kinds() {
    let r = Resources::preset("one_span");
    let (c, log, _l, _e) = try_instantiate(
        Some(&r.uri()),
        Some("{00000000-0000-0000-0000-000000000000}"),
        fmi2Type_fmi2CoSimulation,
    );
    assert!(c.is_null());
    assert!(
        log.iter()
            .any(|l| l.message.contains("fmi2Instantiate") && l.message.contains("fmuGUID")),
        "{log:?}"
    );

    let (c, log, _l, _e) = try_instantiate(
        Some("file:///nonexistent/r2r/resources"),
        Some(&r.guid()),
        fmi2Type_fmi2CoSimulation,
    );
    assert!(c.is_null());
    assert!(
        log.iter().any(|l| l.message.contains("fmi2Instantiate")
            && l.message.contains("/nonexistent/r2r/resources")),
        "{log:?}"
    );

    let (c, log, _l, _e) = try_instantiate(None, Some(&r.guid()), fmi2Type_fmi2CoSimulation);
    assert!(c.is_null());
    assert!(log
        .iter()
        .any(|l| l.message.contains("fmuResourceLocation is NULL")));

    // Model Exchange is supported; an fmuType of neither kind is refused.
    let (c, _log, _l, _e) =
        try_instantiate(Some(&r.uri()), Some(&r.guid()), fmi2Type_fmi2ModelExchange);
    assert!(!c.is_null());
    unsafe { (api().fmi2FreeInstance.unwrap())(c) };
    let (c, log, _l, _e) = try_instantiate(Some(&r.uri()), Some(&r.guid()), 7);
    assert!(c.is_null());
    assert!(log
        .iter()
        .any(|l| l.message.contains("must be fmi2ModelExchange")));

    // An empty resources folder.
    let empty = tempfile::tempdir().unwrap();
    let (c, log, _l, _e) = try_instantiate(
        Some(&format!("file://{}", empty.path().display())),
        Some(&r.guid()),
        fmi2Type_fmi2CoSimulation,
    );
    assert!(c.is_null());
    assert!(log
        .iter()
        .any(|l| l.message.contains("no machine description")));

    // The file:/ form works.
    let (c, _log, _l, _e) = try_instantiate(
        Some(&format!("file:{}", r.path().display()).replace(' ', "%20")),
        Some(&r.guid()),
        fmi2Type_fmi2CoSimulation,
    );
    assert!(!c.is_null());
    unsafe { (api().fmi2FreeInstance.unwrap())(c) };
}

#[test]
fn instances_run_in_threads_like_one_after_another() {
    let r = Resources::preset("two_span");
    let run = |f: &Fmu| {
        f.initialize();
        assert_eq!(f.set_real("unwinder.tau", -4.6), OK);
        f.record(0.0, 0.01, 10)
    };
    let serial: Vec<Vec<u64>> = (0..4).map(|_| run(&r.instantiate())).collect();
    let parallel: Vec<Vec<u64>> = std::thread::scope(|s| {
        let hs: Vec<_> = (0..4).map(|_| s.spawn(|| run(&r.instantiate()))).collect();
        hs.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(serial, parallel);
}

/// Tunable parameters set after initialisation change the outputs that
/// follow, not only the stored field: each is compared with a twin
/// instance run identically without the change.
#[test]
fn tunable_parameters_change_the_outputs_that_follow() {
    let r = Resources::preset("one_span");
    let run = |change: &dyn Fn(&Fmu)| {
        let f = r.instantiate();
        // A displaced, moving web, so that the probe position and the
        // friction matter.
        assert_eq!(f.set_real("span[1].a0", 1e-3), OK);
        assert_eq!(f.set_real("v0", 0.5), OK);
        assert_eq!(f.set_real("v_ref", 0.5), OK);
        f.initialize();
        assert_eq!(f.do_step(0.0, 1e-3), OK);
        change(&f);
        let at_once = f.get_real("span[1].w_probe");
        // A strong change may slacken the span (fmi2Warning): still a step.
        let status = f.do_step(1e-3, 1e-2);
        assert!(status == OK || status == WARNING, "{:?}", f.take_log());
        let names = [
            "span[1].w_probe",
            "unwinder.tau_motor",
            "rewinder.tau_motor",
            "unwinder.omega",
            "rewinder.omega",
        ];
        let after: Vec<f64> = names.iter().map(|n| f.get_real(n)).collect();
        (at_once, after)
    };
    let (probe0, base) = run(&|_| {});
    // x_probe moves the probe at once (the outputs follow the parameter).
    let (probe, moved) = run(&|f| assert_eq!(f.set_real("span[1].x_probe", 0.25), OK));
    assert_ne!(probe, probe0, "w_probe did not follow x_probe");
    assert_ne!(moved[0], base[0]);
    // Speed regulation replaces the input torques by computed ones.
    let (_, regulated) = run(&|f| {
        assert_eq!(f.set_integer("control_mode", 1), OK);
        assert_eq!(f.set_real("v_ref", 0.6), OK);
    });
    assert_ne!(regulated[1], base[1], "tau_motor ignored control_mode");
    assert_ne!(regulated[2], base[2]);
    // lambda changes the regulation's torques.
    let (_, stiffer) = run(&|f| {
        assert_eq!(f.set_integer("control_mode", 1), OK);
        assert_eq!(f.set_real("v_ref", 0.6), OK);
        assert_eq!(f.set_real("lambda", 50.0), OK);
    });
    assert_ne!(stiffer[1], regulated[1], "tau_motor ignored lambda");
    // More friction on a roll slows it down relative to the twin.
    let (_, braked) = run(&|f| assert_eq!(f.set_real("rewinder.C", 5.0), OK));
    assert!(braked[4] < base[4], "{} vs {}", braked[4], base[4]);
    let (_, damped) = run(&|f| assert_eq!(f.set_real("unwinder.b_v", 5.0), OK));
    assert!(damped[3] < base[3], "{} vs {}", damped[3], base[3]);
}

/// FMI 2.0: with a stop time defined in fmi2SetupExperiment, a step past
/// it is an error with a message; up to it is fine.
#[test]
fn do_step_past_a_defined_stop_time_is_an_error() {
    let (_r, f) = one_span();
    // SAFETY: FMI contract.
    let status = unsafe { (api().fmi2SetupExperiment.unwrap())(f.c, 0, 0.0, 0.0, 1, 0.01) };
    assert_eq!(status, OK);
    assert_eq!(f.enter_init(), OK);
    assert_eq!(f.exit_init(), OK);
    assert_eq!(f.do_step(0.0, 0.005), OK);
    // 0.005 + 0.005 lands on the stop time up to round-off: accepted.
    assert_eq!(f.do_step(0.005, 0.005), OK, "{:?}", f.take_log());
    assert_eq!(f.do_step(0.01, 1e-3), ERROR);
    assert!(
        f.logged(&["fmi2DoStep", "stop time", "0.01"]),
        "{:?}",
        f.take_log()
    );
}
