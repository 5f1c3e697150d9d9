//! Benchmark of the physics core (issue 2 item 6; not a test):
//!
//!     cargo run --release --example benchmark
//!
//! For each preset at n = 50 and n = 200: 5 s of speed regulation
//! (`control_mode = 1`), `v_ref` ramping from 0 to 1 m/s in 2 s (value and
//! rate 0.5 m/s^2 given at every communication point, then constant),
//! `b0 = 0.1` m/s on span 1, `rtol = 1e-6`, communication step 1 ms, as an
//! importer would drive the FMU. Only the stepping is timed (`set_inputs` +
//! `do_step`), best of three repetitions; output: real-time factor (simulated
//! time / CPU time of this thread, so that other load on a shared machine
//! does not count; the wall-clock factor beside it) and the work counters of
//! `Simulation::stats`. CPU time comes from /proc/thread-self/schedstat
//! (Linux, nanoseconds); elsewhere the wall clock stands in.
//! Optional arguments: preset names and/or n values to run a subset, e.g.
//! `cargo run --release --example benchmark -- uflex 50`.
//!
//! `-- accuracy` (with the same optional subset) instead runs RK4(3) and
//! Dormand-Prince 5(4) at rtol 1e-4, 1e-6 and 1e-8 against Dormand-Prince at
//! 1e-11: work, CPU time (one run) and the largest difference of every
//! span's `T` and `w_50` at every 10th communication point, relative to
//! that signal's largest magnitude (the worst span).

use r2r_web::machine::ControlMode;
use r2r_web::model::InputValues;
use r2r_web::simulation::{Simulation, StepOutcome};
use r2r_web::solver::Method;
use r2r_web::Machine;
use std::time::Instant;

const DURATION: f64 = 5.0;
const STEP: f64 = 1e-3;
const RAMP_RATE: f64 = 0.5;
const V_FINAL: f64 = 1.0;
const RTOL: f64 = 1e-6;
/// Every how many communication points the accuracy mode compares.
const SAMPLE_EVERY: usize = 10;

/// CPU time of the calling thread (s), if the kernel reports it.
fn thread_cpu_seconds() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = text.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

struct Run {
    /// CPU seconds (wall seconds where CPU time is unavailable).
    seconds: f64,
    wall: f64,
    rhs: u64,
    accepted: u64,
    rejected: u64,
    states: usize,
    warnings: usize,
    speed: f64,
    /// Every span's `T`, then every span's `w_50`, at every
    /// `SAMPLE_EVERY`-th communication point (when asked for).
    samples: Vec<Vec<f64>>,
}

fn run(preset: &str, n: i64, method: Method, rtol: f64, record: bool) -> Result<Run, String> {
    let mut machine = Machine::preset(preset).ok_or(format!("no preset {preset}"))?;
    machine.parameters.n = n;
    machine.parameters.control_mode = ControlMode::SpeedRegulation;
    machine.spans[0].b0 = 0.1;
    let rolls = machine.rolls.len();
    let spans = machine.spans.len();
    let mut sim =
        Simulation::with_method(machine, 0.0, rtol, method).map_err(|e| format!("{e:?}"))?;
    let states = sim.state().len();
    let steps = (DURATION / STEP).round() as usize;
    let mut value = InputValues::zeros(rolls, spans);
    let mut rate = InputValues::zeros(rolls, spans);
    let mut warnings = 0;
    let mut samples = Vec::new();

    let start = Instant::now();
    let cpu_start = thread_cpu_seconds();
    for k in 0..steps {
        let t = k as f64 * STEP;
        let ramping = t < V_FINAL / RAMP_RATE;
        value.v_ref = (RAMP_RATE * t).min(V_FINAL);
        rate.v_ref = if ramping { RAMP_RATE } else { 0.0 };
        sim.set_inputs(value.clone(), rate.clone())
            .expect("inputs of this machine");
        match sim.do_step(STEP).map_err(|e| e.to_string())? {
            StepOutcome::Ok => {}
            StepOutcome::Warning(w) => warnings += w.len(),
            StepOutcome::Discard(why) => {
                return Err(format!("run ended at t = {}: {why:?}", sim.time()))
            }
        }
        if record && (k + 1) % SAMPLE_EVERY == 0 {
            let spans = &sim.outputs().spans;
            let t = spans.iter().map(|s| s.T);
            samples.push(t.chain(spans.iter().map(|s| s.w_50)).collect());
        }
    }
    let wall = start.elapsed().as_secs_f64();
    let seconds = match (cpu_start, thread_cpu_seconds()) {
        (Some(a), Some(b)) => b - a,
        _ => wall,
    };
    let stats = sim.stats();
    let speed = sim.outputs().rolls.last().map_or(0.0, |r| r.V);
    Ok(Run {
        seconds,
        wall,
        rhs: stats.rhs_evals,
        accepted: stats.accepted,
        rejected: stats.rejected,
        states,
        warnings,
        speed,
        samples,
    })
}

/// The largest difference of `a` from `reference` over the samples,
/// relative to each signal's largest magnitude: worst `T`, worst `w_50`.
fn errors(a: &[Vec<f64>], reference: &[Vec<f64>]) -> (f64, f64) {
    let signals = reference.first().map_or(0, Vec::len);
    let spans = signals / 2;
    let mut worst = (0.0f64, 0.0f64);
    for j in 0..signals {
        let scale = reference.iter().map(|r| r[j].abs()).fold(0.0, f64::max);
        let diff = a
            .iter()
            .zip(reference)
            .map(|(x, r)| (x[j] - r[j]).abs())
            .fold(0.0, f64::max);
        let e = if scale > 0.0 { diff / scale } else { diff };
        if j < spans {
            worst.0 = worst.0.max(e);
        } else {
            worst.1 = worst.1.max(e);
        }
    }
    worst
}

fn accuracy(presets: &[&str], grids: &[i64]) {
    println!(
        "{:<9} {:>4} {:<16} {:>6} {:>9} {:>9} {:>8} {:>8} {:>9} {:>9}",
        "preset",
        "n",
        "method",
        "rtol",
        "CPU [s]",
        "rhs",
        "accepted",
        "rejected",
        "err T",
        "err w_50"
    );
    for preset in presets {
        for &n in grids {
            let reference = match run(preset, n, Method::DormandPrince54, 1e-11, true) {
                Ok(r) => r.samples,
                Err(e) => {
                    println!("{preset:<9} {n:>4} reference failed: {e}");
                    continue;
                }
            };
            for method in [Method::Rk43, Method::DormandPrince54] {
                for rtol in [1e-4, 1e-6, 1e-8] {
                    match run(preset, n, method, rtol, true) {
                        Ok(r) => {
                            let (e_t, e_w) = errors(&r.samples, &reference);
                            println!(
                                "{:<9} {:>4} {:<16} {:>6.0e} {:>9.4} {:>9} {:>8} {:>8} {:>9.1e} {:>9.1e}",
                                preset,
                                n,
                                format!("{method:?}"),
                                rtol,
                                r.seconds,
                                r.rhs,
                                r.accepted,
                                r.rejected,
                                e_t,
                                e_w
                            );
                        }
                        Err(e) => println!("{preset:<9} {n:>4} {method:?} {rtol:e} failed: {e}"),
                    }
                }
            }
        }
    }
}

fn main() {
    // `dp54` selects Dormand-Prince 5(4) instead of the default RK4(3).
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let method = if args.iter().any(|a| a == "dp54") {
        Method::DormandPrince54
    } else {
        Method::default()
    };
    let accuracy_mode = args.iter().any(|a| a == "accuracy");
    args.retain(|a| a != "dp54" && a != "accuracy");
    let presets: Vec<&str> = ["one_span", "two_span", "uflex"]
        .into_iter()
        .filter(|p| {
            args.is_empty()
                || args.iter().any(|a| a == p)
                || args.iter().all(|a| a.parse::<i64>().is_ok())
        })
        .collect();
    let mut grids: Vec<i64> = args.iter().filter_map(|a| a.parse().ok()).collect();
    if grids.is_empty() {
        grids = vec![50, 200];
    }
    if accuracy_mode {
        accuracy(&presets, &grids);
        return;
    }
    println!("method: {method:?}");
    let repeats = 3;
    println!(
        "{:<9} {:>4} {:>6} {:>9} {:>9} {:>9} {:>9} {:>8} {:>8} {:>8} {:>5} {:>8}",
        "preset",
        "n",
        "states",
        "CPU [s]",
        "RT (CPU)",
        "RT (wall)",
        "rhs",
        "accepted",
        "rejected",
        "us/rhs",
        "warn",
        "V_N"
    );
    for preset in &presets {
        for &n in &grids {
            let mut best: Option<Run> = None;
            for _ in 0..repeats {
                match run(preset, n, method, RTOL, false) {
                    Ok(r) => {
                        if best.as_ref().is_none_or(|b| r.seconds < b.seconds) {
                            best = Some(r);
                        }
                    }
                    Err(e) => {
                        println!("{preset:<9} {n:>4} failed: {e}");
                        break;
                    }
                }
            }
            if let Some(r) = best {
                println!(
                    "{:<9} {:>4} {:>6} {:>9.4} {:>9.1} {:>9.1} {:>9} {:>8} {:>8} {:>8.2} {:>5} {:>8.5}",
                    preset,
                    n,
                    r.states,
                    r.seconds,
                    DURATION / r.seconds,
                    DURATION / r.wall,
                    r.rhs,
                    r.accepted,
                    r.rejected,
                    1e6 * r.seconds / r.rhs as f64,
                    r.warnings,
                    r.speed
                );
            }
        }
    }
}
