//! Every validation error of issue 2 item 1: each invalid field is named,
//! with its reason, by the machine, the model and the stepping core alike.

use r2r_core::machine::RollKind;
use r2r_core::model::Model;
use r2r_core::simulation::{SetupError, Simulation};
use r2r_core::{FieldError, Machine, MachineError};

/// Applies `change` to `preset` and checks that validation names `field`
/// with a reason containing `reason`.
fn refused(preset: &str, change: impl Fn(&mut Machine), field: &str, reason: &str) {
    let mut m = Machine::preset(preset).expect("preset");
    change(&mut m);
    let has = |errs: &[FieldError]| {
        errs.iter()
            .any(|e| e.field == field && e.reason.contains(reason))
    };
    let errs = m.validate().expect_err(field);
    assert!(
        has(&errs),
        "{field}: expected reason '{reason}', got {errs:?}"
    );
    let errs = Model::new(m.clone()).expect_err(field);
    assert!(has(&errs), "Model::new: {errs:?}");
    match Simulation::new(m.clone(), 0.0, 1e-6).expect_err(field) {
        SetupError::Machine(errs) => assert!(has(&errs), "Simulation::new: {errs:?}"),
        other => panic!("{field}: Simulation::new gave {other:?}"),
    }
    match Machine::from_toml(&m.to_toml()) {
        Err(MachineError::Invalid(errs)) => assert!(has(&errs), "from_toml: {errs:?}"),
        other => panic!("{field}: from_toml gave {other:?}"),
    }
}

#[test]
fn non_positive_geometry_and_material_are_refused() {
    for bad in [0.0, -1.0, f64::NAN] {
        refused("two_span", |m| m.spans[1].L = bad, "span[2].L", "> 0");
        refused("one_span", |m| m.web.h = bad, "web.h", "> 0");
        refused("one_span", |m| m.web.E = bad, "web.E", "> 0");
        refused("one_span", |m| m.web.rho = bad, "web.rho", "> 0");
        refused("one_span", |m| m.web.b = bad, "web.b", "> 0");
        refused(
            "one_span",
            |m| m.rolls[0].rho_r = Some(bad),
            "unwinder.rho_r",
            "> 0",
        );
        refused("two_span", |m| m.rolls[1].R0 = bad, "idler.R0", "> 0");
        refused(
            "one_span",
            |m| m.rolls[1].Rc = Some(bad),
            "rewinder.Rc",
            "> 0",
        );
        refused(
            "one_span",
            |m| m.rolls[1].W = Some(bad),
            "rewinder.W",
            "> 0",
        );
        refused(
            "uflex",
            |m| m.rolls[2].J_roll = Some(bad),
            "impression.J_roll",
            "> 0",
        );
    }
    refused(
        "uflex",
        |m| m.rolls[2].J_roll = None,
        "impression.J_roll",
        "required",
    );
    refused(
        "one_span",
        |m| m.rolls[0].Rc = None,
        "unwinder.Rc",
        "required",
    );
}

#[test]
fn unwinder_core_must_be_below_its_radius() {
    refused(
        "one_span",
        |m| m.rolls[0].Rc = Some(0.15),
        "unwinder.Rc",
        "below",
    );
    refused(
        "one_span",
        |m| m.rolls[0].Rc = Some(0.2),
        "unwinder.Rc",
        "below",
    );
}

#[test]
fn roll_order_and_names_are_checked() {
    refused(
        "two_span",
        |m| m.rolls[0].kind = RollKind::Idler,
        "unwinder.kind",
        "first roll must be the unwinder",
    );
    refused(
        "two_span",
        |m| m.rolls[2].kind = RollKind::Driven,
        "rewinder.kind",
        "last roll must be the rewinder",
    );
    refused(
        "uflex",
        |m| m.rolls[3].name = "idler1".into(),
        "idler1.name",
        "duplicate",
    );
}

#[test]
fn grid_probe_friction_and_gains_are_checked() {
    for n in [1, 0, -3, 5001] {
        refused("one_span", |m| m.parameters.n = n, "n", "2 to 5000");
    }
    for x in [-0.01, 1.01, f64::NAN] {
        refused(
            "two_span",
            |m| m.spans[1].x_probe = x,
            "span[2].x_probe",
            "[0, 1]",
        );
    }
    refused("uflex", |m| m.rolls[1].C = -1e-3, "idler1.C", ">= 0");
    refused("uflex", |m| m.rolls[4].b_v = -1.0, "rewinder.b_v", ">= 0");
    refused("one_span", |m| m.spans[0].g_v = -1.0, "span[1].g_v", ">= 0");
    refused("one_span", |m| m.spans[0].g_c = -0.5, "span[1].g_c", ">= 0");
    refused(
        "two_span",
        |m| m.spans[1].g_v_up = -1.0,
        "span[2].g_v_up",
        ">= 0",
    );
    refused(
        "one_span",
        |m| m.spans[0].g_c_up = -0.5,
        "span[1].g_c_up",
        ">= 0",
    );
}

#[test]
fn every_invalid_field_is_listed_at_once() {
    let mut m = Machine::preset("uflex").expect("preset");
    m.parameters.n = 1;
    m.web.E = -1.0;
    m.spans[3].L = 0.0;
    m.rolls[1].C = -1.0;
    m.spans[0].x_probe = 2.0;
    let errs = m.validate().expect_err("invalid");
    let fields: Vec<&str> = errs.iter().map(|e| e.field.as_str()).collect();
    for f in ["n", "web.E", "span[4].L", "idler1.C", "span[1].x_probe"] {
        assert!(fields.contains(&f), "{f} missing from {fields:?}");
    }
    assert_eq!(errs.len(), 5, "{errs:?}");
    // The messages name the field and the reason.
    let text = MachineError::Invalid(errs).to_string();
    assert!(text.contains("span[4].L: must be finite and > 0"), "{text}");
}
