//! An independent importer: the packaged uflex FMU opened with the `fmi`
//! crate (FMI 2.0 import), run through a preset scenario, and checked against
//! the same run through fmpy (`tests/python/fmpy_run.py`, started from here);
//! and one_span's Model Exchange interface through the crate's ME import
//! (instantiate, time, states, derivatives, event indicators, event mode,
//! fmi2NewDiscreteStates, fmi2CompletedIntegratorStep) by a small RK4 with
//! events located by bisection, against the same loop through fmpy
//! (`tests/python/fmpy_me_run.py`).
//!
//! Prerequisites (./scripts/test.sh provides both, in this order):
//! `target/fmu/r2r_uflex.fmu` (`cargo run --release -p fmu-build`) and the
//! venv `.venv` with fmpy. A missing one fails the test with that message.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, ModelExchange};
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
    let script = root().join("tests/python/fmpy_run.py");
    let args = [
        "uflex".to_string(),
        STOP.to_string(),
        STEP.to_string(),
        out.display().to_string(),
        format!("span[2].b0={B0}"),
    ];
    python_csv(&script, &args, out)
}

/// Runs a script of tests/python in the venv and reads the CSV it writes.
fn python_csv(script: &Path, args: &[String], out: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let python = root().join(".venv/bin/python");
    require(
        &python,
        "create the venv with fmpy first (./scripts/test.sh does: python3 -m venv .venv; pip install fmpy numpy matplotlib pytest)",
    );
    let status = Command::new(&python)
        .arg(script)
        .args(args)
        .status()
        .expect("start the venv's python");
    assert!(status.success(), "{} failed ({status})", script.display());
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

/// The scenario of tests/python/fmpy_me_run.py.
const ME_STEP: f64 = 5e-4;
const ME_STOP: f64 = 0.01;
const ME_RELEASE: f64 = 0.005;
const ME_H: f64 = 1e-6;

type MeInstance = fmi::fmi2::instance::Instance<fmi::ME>;

/// One ME instance with the inputs of the current communication step: at
/// every evaluation time the torques are set (as fmpy_me_run.py's master
/// does) before states and derivatives.
struct MeRun {
    inst: MeInstance,
    tau_vrs: [u32; 2],
    tau: [f64; 2],
    nz: usize,
    /// The state vector between steps (length nx).
    scratch: Vec<f64>,
}

impl MeRun {
    fn set_time(&mut self, t: f64) {
        ModelExchange::set_time(&mut self.inst, t).expect("fmi2SetTime");
        Common::set_real(&mut self.inst, &self.tau_vrs, &self.tau).expect("torques");
    }

    fn at(&mut self, t: f64, x: &[f64]) {
        self.set_time(t);
        ModelExchange::set_continuous_states(&mut self.inst, x).expect("fmi2SetContinuousStates");
    }

    fn f(&mut self, t: f64, x: &[f64]) -> Vec<f64> {
        self.at(t, x);
        let mut dx = vec![0.0; x.len()];
        ModelExchange::get_derivatives(&mut self.inst, &mut dx).expect("fmi2GetDerivatives");
        dx
    }

    fn z(&mut self, t: f64, x: &[f64]) -> Vec<f64> {
        self.at(t, x);
        let mut z = vec![0.0; self.nz];
        let ok = ModelExchange::get_event_indicators(&mut self.inst, &mut z)
            .expect("fmi2GetEventIndicators");
        assert!(ok, "fmi2GetEventIndicators discarded at t = {t}");
        z
    }

    /// Classical RK4, written as fmpy_me_run.py's (me_master.RK4) so that
    /// both do the same arithmetic.
    fn rk4(&mut self, t: f64, x: &[f64], h: f64) -> Vec<f64> {
        let k1 = self.f(t, x);
        let y: Vec<f64> = x.iter().zip(&k1).map(|(a, k)| a + 0.5 * h * k).collect();
        let k2 = self.f(t + 0.5 * h, &y);
        let y: Vec<f64> = x.iter().zip(&k2).map(|(a, k)| a + 0.5 * h * k).collect();
        let k3 = self.f(t + 0.5 * h, &y);
        let y: Vec<f64> = x.iter().zip(&k3).map(|(a, k)| a + h * k).collect();
        let k4 = self.f(t + h, &y);
        (0..x.len())
            .map(|j| x[j] + h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]))
            .collect()
    }

    /// From t to t_next or to the first located event (me_master.RK4.step);
    /// returns (state event, time) and leaves the FMU at the end state.
    fn step(&mut self, mut t: f64, t_next: f64) -> (bool, f64) {
        let mut x = std::mem::take(&mut self.scratch);
        ModelExchange::get_continuous_states(&mut self.inst, &mut x)
            .expect("fmi2GetContinuousStates");
        let crossed = |a: &[f64], b: &[f64]| a.iter().zip(b).any(|(p, q)| (*p > 0.0) != (*q > 0.0));
        let subs = ((t_next - t) / ME_H - 1e-9).ceil().max(1.0);
        let h = (t_next - t) / subs;
        let mut z0 = self.z(t, &x);
        while t < t_next {
            let hs = if t_next - t < 1.5 * h { t_next - t } else { h };
            let mut x1 = self.rk4(t, &x, hs);
            let z1 = self.z(t + hs, &x1);
            if crossed(&z0, &z1) {
                let (mut lo, mut hi) = (0.0, hs);
                while hi - lo > 1e-12 {
                    let mid = 0.5 * (lo + hi);
                    let xm = self.rk4(t, &x, mid);
                    if crossed(&z0, &self.z(t + mid, &xm)) {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                let x_lo = if lo > 0.0 {
                    self.rk4(t, &x, lo)
                } else {
                    x.clone()
                };
                let f = self.f(t + lo, &x_lo);
                x1 = (0..x.len()).map(|j| x_lo[j] + (hi - lo) * f[j]).collect();
                let t_end = if hi == hs { t + hs } else { t + hi };
                self.at(t_end, &x1);
                self.scratch = x;
                return (true, t_end);
            }
            t = if t_next - (t + hs) < 1e-12 {
                t_next
            } else {
                t + hs
            };
            x = x1;
            z0 = z1;
        }
        self.at(t_next, &x);
        self.scratch = x;
        (false, t_next)
    }

    /// Event mode, the event iteration, back to continuous time; whether
    /// the FMU ends the run.
    fn event(&mut self) -> bool {
        ModelExchange::enter_event_mode(&mut self.inst).expect("fmi2EnterEventMode");
        let terminate = new_discrete_states(&mut self.inst);
        ModelExchange::enter_continuous_time_mode(&mut self.inst)
            .expect("fmi2EnterContinuousTimeMode");
        terminate
    }
}

fn new_discrete_states(inst: &mut MeInstance) -> bool {
    loop {
        let mut flags = fmi::EventFlags::default();
        ModelExchange::new_discrete_states(inst, &mut flags).expect("fmi2NewDiscreteStates");
        if flags.terminate_simulation {
            return true;
        }
        if !flags.discrete_states_need_update {
            return false;
        }
    }
}

#[test]
fn fmi_crate_me_import_of_one_span_equals_fmpy() {
    let fmu = root().join("target/fmu/r2r_one_span.fmu");
    require(
        &fmu,
        "build the FMUs first: cargo run --release -p fmu-build (./scripts/test.sh runs it before cargo test)",
    );
    let tmp = tempfile::tempdir().expect("tempdir");
    let out = tmp.path().join("fmpy_me.csv");
    let (header, expected) = python_csv(
        &root().join("tests/python/fmpy_me_run.py"),
        &[out.display().to_string()],
        &out,
    );

    let import: Fmi2Import = fmi::import::from_path(&fmu).expect("open the FMU with the fmi crate");
    let md = import.model_description();
    assert!(
        md.model_exchange.is_some(),
        "the FMU declares Model Exchange"
    );
    let vr: HashMap<&str, u32> = md
        .get_model_variables()
        .map(|v| (v.name.as_str(), v.value_reference))
        .collect();
    let out_vrs: Vec<u32> = header[1..].iter().map(|n| vr[n.as_str()]).collect();
    let nx = md.num_states();
    let nz = md.num_event_indicators();
    let inst = import
        .instantiate_me("fmi-import-me", false, true)
        .expect("fmi2Instantiate (ModelExchange)");
    let mut run = MeRun {
        inst,
        tau_vrs: [vr["unwinder.tau"], vr["rewinder.tau"]],
        tau: [0.0, 0.0],
        nz,
        scratch: vec![0.0; nx],
    };
    Common::setup_experiment(&mut run.inst, Some(1e-8), 0.0, None).expect("fmi2SetupExperiment");
    Common::set_real(&mut run.inst, &[vr["span[1].b0"]], &[0.05]).expect("span[1].b0");
    Common::enter_initialization_mode(&mut run.inst).expect("fmi2EnterInitializationMode");
    Common::set_real(&mut run.inst, &run.tau_vrs, &run.tau).expect("torques");
    Common::exit_initialization_mode(&mut run.inst).expect("fmi2ExitInitializationMode");
    assert!(!new_discrete_states(&mut run.inst), "initial event update");
    ModelExchange::enter_continuous_time_mode(&mut run.inst).expect("fmi2EnterContinuousTimeMode");

    let n = (ME_STOP / ME_STEP).round() as usize;
    let times: Vec<f64> = (0..=n).map(|k| k as f64 * ME_STEP).collect();
    let mut values = vec![0.0; out_vrs.len()];
    Common::get_real(&mut run.inst, &out_vrs, &mut values).expect("fmi2GetReal");
    let mut rows = vec![values.clone()];
    let mut state_events = 0;
    let mut t = 0.0;
    for k in 0..n {
        let tau = if times[k] >= ME_RELEASE - 1e-12 {
            [-4.5, 1.5]
        } else {
            [0.0, 0.0]
        };
        if tau != run.tau {
            // An input event (where the torques change, as me_master does).
            run.tau = tau;
            run.set_time(t);
            assert!(!run.event(), "terminated at t = {t}");
        }
        while (t - times[k + 1]).abs() > 1e-13 {
            let (state_event, t_end) = run.step(t, times[k + 1]);
            t = t_end;
            run.set_time(t);
            let (mut enter, mut terminate) = (false, false);
            ModelExchange::completed_integrator_step(
                &mut run.inst,
                true,
                &mut enter,
                &mut terminate,
            )
            .expect("fmi2CompletedIntegratorStep");
            assert!(!terminate, "terminated at t = {t}");
            if state_event || enter {
                state_events += 1;
                assert!(!run.event(), "terminated at t = {t}");
            }
        }
        t = times[k + 1];
        Common::get_real(&mut run.inst, &out_vrs, &mut values).expect("fmi2GetReal");
        rows.push(values.clone());
    }
    Common::terminate(&mut run.inst).expect("fmi2Terminate");
    // Supercritical as the tension falls, slack 1.5e-10 s later, recovery.
    assert_eq!(state_events, 3, "state events located");
    assert_eq!(rows.len(), expected.len(), "number of communication points");
    let mut worst = (0.0_f64, "");
    for (c, name) in header[1..].iter().enumerate() {
        let scale = rows
            .iter()
            .map(|r| r[c])
            .chain(expected.iter().map(|r| r[c + 1]))
            .fold(0.0_f64, |m, x| m.max(x.abs()));
        let diff = rows
            .iter()
            .zip(&expected)
            .fold(0.0_f64, |m, (a, b)| m.max((a[c] - b[c + 1]).abs()));
        let rel = if scale > 0.0 { diff / scale } else { 0.0 };
        if rel > worst.0 {
            worst = (rel, name);
        }
    }
    eprintln!(
        "ME: worst relative difference fmi crate vs fmpy: {:e} ({})",
        worst.0, worst.1
    );
    // Both loops do the same IEEE operations in the same order: measured
    // bit-identical.
    assert!(worst.0 == 0.0, "{}: {:e}", worst.1, worst.0);
}
