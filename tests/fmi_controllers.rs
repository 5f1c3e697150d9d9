//! The Rust master over the C ABI (docs/coupling.md): plant, tension PI
//! and one drive per motor roll, each an instance of the same cdylib, the
//! component named by `resources/component.toml`; the loop of
//! examples/closed_loop_fmpy.py, with the same numbers.

mod fmi_support;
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
/// (0.5 s <= t < 2 s), as through fmpy (tests/python/test_closed_loop.py).
#[test]
fn the_c_abi_master_holds_span_4_on_the_uflex_ramp() {
    let m = Machine::preset("uflex").expect("preset");
    let (_rp, plant) = instantiate(&m, None);
    let (_rc, ctrl) = instantiate(&m, Some(ComponentKind::TensionPi));
    let motors = ["unwinder", "rewinder"];
    let mut drives = Vec::new();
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
    for k in 0..=3000 {
        let t = k as f64 * h;
        let (v, rate) = v_ref(t);
        for n in &measured {
            assert_eq!(ctrl.set_real(n, plant.get_real(n)), OK, "{n}");
        }
        assert_eq!(ctrl.set_real("v_ref", v), OK);
        assert_eq!(ctrl.set_real("v_ref_rate", rate), OK);
        for (roll, (_, d)) in motors.iter().zip(&drives) {
            assert_eq!(
                d.set_real("tau_ref", ctrl.get_real(&format!("{roll}.tau"))),
                OK
            );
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
            break;
        }
        for f in [&plant, &ctrl]
            .into_iter()
            .chain(drives.iter().map(|(_, d)| d))
        {
            assert!(f.do_step(t, h) <= WARNING);
        }
    }
    println!("t = 3 s: span tensions {last:?}; worst on the ramp {worst:.3e}");
    assert!(worst < 0.02 * 0.1, "{worst}");
}
