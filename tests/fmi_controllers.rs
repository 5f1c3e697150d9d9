//! The Rust master over the C ABI (docs/coupling.md): plant, tension PI
//! and one drive per motor roll, each an instance of the same cdylib, the
//! component named by `resources/component.toml`; the loop of
//! examples/closed_loop_fmpy.py, with the same numbers.

use crate::fmi_support;
use fmi_support::*;

use r2r_core::Machine;
use r2r_interface::component::{self, ComponentKind, ComponentSpec, SPEC_FILE};

fn instantiate(machine: &Machine, kind: Option<ComponentKind>) -> (Resources, Fmu) {
    let res = Resources::new(machine);
    let guid = match kind {
        Some(k) => {
            std::fs::write(res.path().join(SPEC_FILE), ComponentSpec::text(k)).expect("spec");
            component::fmu_guid(k, machine).expect("component")
        }
        None => r2r_interface::fmu_guid(machine),
    };
    let mut fmu = Fmu::instantiate(&res.uri(), &guid, machine).expect("instantiate");
    if let Some(k) = kind {
        fmu.table = component::build(k, machine)
            .expect("component")
            .table()
            .clone();
    }
    (res, fmu)
}

fn v_ref(t: f64) -> (f64, f64) {
    if t < 2.0 {
        (0.5 * t, 0.5)
    } else {
        (1.0, 0.0)
    }
}

/// Measured (h = 1 ms, 3 s): span[4] within 0.019 % of 30 N on the ramp
/// (0.5 s <= t < 2 s), as through fmpy (tests/python/test_closed_loop.py);
/// every roll at 1 m/s at the end.
#[test]
fn the_c_abi_master_holds_span_4_on_the_uflex_ramp() {
    let m = Machine::preset("uflex").expect("preset");
    let (_rp, plant) = instantiate(&m, None);
    let (_rc, ctrl) = instantiate(&m, Some(ComponentKind::TensionPi));
    let motors = ["unwinder", "rewinder"];
    let mut drives = Vec::new();
    let mut holds = Vec::new();
    for roll in motors {
        let (r, d) = instantiate(&m, Some(ComponentKind::Drive));
        // The holding torque: the start value of the plant's input (FMU.md).
        let start = match plant
            .table
            .by_name(&format!("{roll}.tau"))
            .and_then(|v| v.start)
        {
            Some(r2r_interface::Value::Real(x)) => x,
            other => panic!("{roll}.tau start {other:?}"),
        };
        assert_eq!(d.set_real("tau_start", start), OK);
        holds.push(start);
        drives.push((r, d));
    }
    for f in [&plant, &ctrl]
        .into_iter()
        .chain(drives.iter().map(|(_, d)| d))
    {
        f.initialize();
    }
    let measured: Vec<String> = ctrl
        .table
        .inputs()
        .map(|v| v.name.clone())
        .filter(|n| plant.table.by_name(n).is_some())
        .collect();
    assert!(measured.contains(&"span[4].T".to_string()));
    let h = 1e-3;
    let mut worst: f64 = 0.0;
    let mut last = Vec::new();
    // Largest |tau_ref - holding torque| of each motor's command.
    let mut torque_moved = vec![0.0_f64; motors.len()];
    let speeds: Vec<String> = plant
        .table
        .outputs()
        .map(|v| v.name.clone())
        .filter(|n| n.ends_with(".V"))
        .collect();
    let mut speed_error_end = f64::NAN;
    for k in 0..=3000 {
        let t = k as f64 * h;
        let (v, rate) = v_ref(t);
        for n in &measured {
            assert_eq!(ctrl.set_real(n, plant.get_real(n)), OK, "{n}");
        }
        assert_eq!(ctrl.set_real("v_ref", v), OK);
        assert_eq!(ctrl.set_real("v_ref_rate", rate), OK);
        for ((roll, (_, d)), (w, hold)) in motors
            .iter()
            .zip(&drives)
            .zip(torque_moved.iter_mut().zip(&holds))
        {
            let cmd = ctrl.get_real(&format!("{roll}.tau"));
            *w = w.max((cmd - hold).abs());
            assert_eq!(d.set_real("tau_ref", cmd), OK);
            assert_eq!(
                plant.set_real(&format!("{roll}.tau"), d.get_real("tau")),
                OK
            );
        }
        assert_eq!(plant.set_real("v_ref", v), OK);
        let rel = (plant.get_real("span[4].T") / ctrl.get_real("span[4].T_set") - 1.0).abs();
        if (0.5..2.0).contains(&t) {
            worst = worst.max(rel);
        }
        if k == 3000 {
            last = (1..=4)
                .map(|i| plant.get_real(&format!("span[{i}].T")))
                .collect();
            speed_error_end = speeds
                .iter()
                .map(|n| (plant.get_real(n) - 1.0).abs())
                .fold(0.0, f64::max);
            break;
        }
        for f in [&plant, &ctrl]
            .into_iter()
            .chain(drives.iter().map(|(_, d)| d))
        {
            assert!(f.do_step(t, h) <= WARNING);
        }
    }
    println!(
        "t = 3 s: span tensions {last:?}; worst on the ramp {worst:.3e}; \
         |V - 1| of {} rolls {speed_error_end:.3e} m/s; torques moved {torque_moved:?} N.m",
        speeds.len()
    );
    // Measured: 1.9e-4.
    assert!(worst < 0.02 * 0.1, "{worst}");
    // Started at rest with T_set = T_init, a controller that outputs the
    // holding torques would pass the bound above with the line at rest:
    // the line must reach 1 m/s and the commands leave the holding torques.
    // Measured: |V - 1| 5.8e-6 m/s; commands moved 2.8 (unwinder), 0.078
    // (rewinder) N.m.
    assert!(
        speed_error_end < 6e-5,
        "end |V - 1| = {speed_error_end} m/s"
    );
    for (moved, min) in torque_moved.iter().zip([0.28, 7.8e-3]) {
        assert!(*moved > min, "torques moved {torque_moved:?} N.m");
    }
}
