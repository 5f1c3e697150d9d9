//! An independent importer: the packaged uflex FMU opened with the `fmi`
//! crate (FMI 2.0 import), run through a preset scenario, and checked against
//! the same run through fmpy (`tests/python/fmpy_run.py`, started from here).
//!
//! Prerequisites (./scripts/test.sh provides both, in this order):
//! `target/fmu/r2r_uflex.fmu` (`cargo run --release -p fmu-build`) and the
//! venv `.venv` with fmpy. A missing one fails the test with that message.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::schema::fmi2::Causality;
use fmi::traits::FmiImport;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;

const STOP: f64 = 1.0;
const STEP: f64 = 0.01;
const B0: f64 = 0.05;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn require(path: &Path, how: &str) {
    assert!(path.exists(), "{} is missing: {how}", path.display());
}

/// The fmpy run: header and rows of every Real output.
fn fmpy_run(out: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let python = root().join(".venv/bin/python");
    require(
        &python,
        "create the venv with fmpy first (./scripts/test.sh does: python3 -m venv .venv; pip install fmpy numpy matplotlib pytest)",
    );
    let status = Command::new(&python)
        .arg(root().join("tests/python/fmpy_run.py"))
        .args(["uflex", &STOP.to_string(), &STEP.to_string()])
        .arg(out)
        .arg(format!("span[2].b0={B0}"))
        .status()
        .expect("start the venv's python");
    assert!(
        status.success(),
        "tests/python/fmpy_run.py failed ({status})"
    );
    let text = std::fs::read_to_string(out).expect("fmpy CSV");
    let mut lines = text.lines();
    let header: Vec<String> = lines
        .next()
        .expect("CSV header")
        .split(',')
        .map(String::from)
        .collect();
    let rows = lines
        .map(|l| {
            l.split(',')
                .map(|x| x.parse::<f64>().expect("number"))
                .collect()
        })
        .collect();
    (header, rows)
}

#[test]
fn fmi_crate_run_of_uflex_equals_fmpy() {
    let fmu = root().join("target/fmu/r2r_uflex.fmu");
    require(
        &fmu,
        "build the FMUs first: cargo run --release -p fmu-build (./scripts/test.sh runs it before cargo test)",
    );
    let tmp = tempfile::tempdir().expect("tempdir");
    let (header, expected) = fmpy_run(&tmp.path().join("fmpy.csv"));

    let import: Fmi2Import = fmi::import::from_path(&fmu).expect("open the FMU with the fmi crate");
    let md = import.model_description();
    assert_eq!(md.fmi_version, "2.0");
    let vr: HashMap<&str, u32> = md
        .get_model_variables()
        .map(|v| (v.name.as_str(), v.value_reference))
        .collect();
    let outputs: Vec<&str> = header[1..].iter().map(String::as_str).collect();
    let n_real_outputs = md
        .get_model_variables()
        .filter(|v| v.causality == Causality::Output && outputs.contains(&v.name.as_str()))
        .count();
    assert_eq!(
        n_real_outputs,
        outputs.len(),
        "fmpy recorded outputs this FMU does not declare"
    );
    let out_vrs: Vec<u32> = outputs.iter().map(|n| vr[n]).collect();

    let mut inst = import
        .instantiate_cs("fmi-import", false, true)
        .expect("fmi2Instantiate");
    Common::setup_experiment(&mut inst, Some(1e-6), 0.0, None).expect("fmi2SetupExperiment");
    Common::set_integer(&mut inst, &[vr["control_mode"]], &[1]).expect("control_mode");
    Common::set_real(&mut inst, &[vr["span[2].b0"]], &[B0]).expect("span[2].b0");
    Common::enter_initialization_mode(&mut inst).expect("fmi2EnterInitializationMode");
    Common::exit_initialization_mode(&mut inst).expect("fmi2ExitInitializationMode");

    // The protocol of fmpy_run.py: v_ref held at min(0.5 t, 1) over each step.
    let n = (STOP / STEP).round() as usize;
    let times: Vec<f64> = (0..=n).map(|k| k as f64 * STEP).collect();
    let mut rows = Vec::with_capacity(n + 1);
    let mut values = vec![0.0; out_vrs.len()];
    Common::get_real(&mut inst, &out_vrs, &mut values).expect("fmi2GetReal");
    rows.push(values.clone());
    for k in 0..n {
        if k > 0 {
            let v_ref = (0.5 * times[k]).min(1.0);
            Common::set_real(&mut inst, &[vr["v_ref"]], &[v_ref]).expect("v_ref");
        }
        inst.do_step(times[k], times[k + 1] - times[k], true)
            .unwrap_or_else(|e| panic!("fmi2DoStep at t = {}: {e:?}", times[k]));
        Common::get_real(&mut inst, &out_vrs, &mut values).expect("fmi2GetReal");
        rows.push(values.clone());
    }
    assert_eq!(rows.len(), expected.len(), "number of communication points");

    let mut worst = (0.0_f64, "");
    for (c, name) in outputs.iter().enumerate() {
        let ours: Vec<f64> = rows.iter().map(|r| r[c]).collect();
        let theirs: Vec<f64> = expected.iter().map(|r| r[c + 1]).collect();
        let scale = ours
            .iter()
            .chain(&theirs)
            .fold(0.0_f64, |m, x| m.max(x.abs()));
        let diff = ours
            .iter()
            .zip(&theirs)
            .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
        let rel = if scale > 0.0 { diff / scale } else { 0.0 };
        if rel > worst.0 {
            worst = (rel, name);
        }
        assert!(
            rel <= 1e-9,
            "{name}: fmi crate and fmpy differ by {rel:e} of the signal's max magnitude"
        );
    }
    eprintln!(
        "worst relative difference fmi crate vs fmpy: {:e} ({})",
        worst.0, worst.1
    );
    // The run did something: the line accelerated towards 0.5 m/s.
    let v = outputs
        .iter()
        .position(|n| *n == "span[1].v")
        .expect("span[1].v");
    assert!(rows[n][v] > 0.3, "span[1].v at 1 s = {}", rows[n][v]);
}
