//! Benchmark of the physics core (issue 2 item 6; not a test):
//!
//!     cargo run --release -p r2r-bench --bin benchmark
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
//! `cargo run --release -p r2r-bench --bin benchmark -- uflex 50`.
//!
//! `dp54` or `vern65` runs Dormand-Prince 5(4) or Verner 6(5) instead of
//! the default RK4(3).
//!
//! `-- accuracy` (with the same optional subset) instead runs every method
//! (`solver::Method::ALL`) at rtol 1e-4, 1e-6 and 1e-8 against
//! Dormand-Prince at 1e-11: work, CPU time (one run) and the largest
//! difference of every span's `T` and `w_50` at every 10th communication
//! point, relative to that signal's largest magnitude (the worst span).
//!
//! `-- steps` (same subset; the preset's own n when none is given) runs
//! every method at rtol 1e-6 with 1 ms and with 20 ms communication steps
//! and prints the largest difference at the common 20 ms points, in units
//! of rtol, over every span's `T`, `v`, `w_50` and every roll's `R`, each
//! relative to that signal's largest magnitude: the core's side of
//! tests/python/test_core_agreement.py's communication-step test (limit 10).
//!
//! `rtol=A,B,...` replaces the tolerances of either mode (default 1e-4,
//! 1e-6, 1e-8 for `accuracy`, 1e-6 for `steps`).

use r2r_bench::scenario;

use r2r_core::model::InputValues;
use r2r_core::simulation::{Simulation, StepOutcome};
use r2r_core::solver::Method;
use r2r_core::Machine;
use std::time::Instant;

const DURATION: f64 = 5.0;
const STEP: f64 = 1e-3;
const RTOL: f64 = 1e-6;
/// How often the accuracy mode compares (s).
const ACCURACY_SAMPLE: f64 = 10e-3;
/// The coarse communication step of the `steps` mode, and its sample interval.
const COARSE_STEP: f64 = 20e-3;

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
    /// Every span's `T`, then every span's `w_50`, then every span's `v`,
    /// then every roll's `R`, every `sample` seconds (when asked for).
    samples: Vec<Vec<f64>>,
}

/// The scenario with communication step `step`; `sample`: how often to
/// record the outputs (a multiple of `step`), if at all. `n = None` keeps
/// the preset's grid.
fn run(
    preset: &str,
    n: Option<i64>,
    method: Method,
    rtol: f64,
    step: f64,
    sample: Option<f64>,
) -> Result<Run, String> {
    let machine = scenario::machine(preset, n)?;
    let rolls = machine.rolls.len();
    let spans = machine.spans.len();
    let mut sim =
        Simulation::with_method(machine, 0.0, rtol, method).map_err(|e| format!("{e:?}"))?;
    let states = sim.state().len();
    let steps = (DURATION / step).round() as usize;
    let every = sample.map(|s| (s / step).round() as usize);
    let mut value = InputValues::zeros(rolls, spans);
    let mut rate = InputValues::zeros(rolls, spans);
    let mut warnings = 0;
    let mut samples = Vec::new();

    let start = Instant::now();
    let cpu_start = thread_cpu_seconds();
    for k in 0..steps {
        let t = k as f64 * step;
        (value.v_ref, rate.v_ref) = scenario::v_ref(t);
        sim.set_inputs(value.clone(), rate.clone())
            .expect("inputs of this machine");
        match sim.do_step(step).map_err(|e| e.to_string())? {
            StepOutcome::Ok => {}
            StepOutcome::Warning(w) => warnings += w.len(),
            StepOutcome::Discard(why) => {
                return Err(format!("run ended at t = {}: {why:?}", sim.time()))
            }
        }
        if every.is_some_and(|e| (k + 1) % e == 0) {
            let out = sim.outputs();
            let (spans, rolls) = (&out.spans, &out.rolls);
            let signals = spans.iter().map(|s| s.T);
            let signals = signals.chain(spans.iter().map(|s| s.w_50));
            let signals = signals.chain(spans.iter().map(|s| s.v));
            samples.push(signals.chain(rolls.iter().map(|r| r.R)).collect());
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

/// The largest difference of signal `j` of `a` from `reference` over the
/// samples, relative to the signal's largest magnitude.
fn difference(a: &[Vec<f64>], reference: &[Vec<f64>], j: usize) -> f64 {
    let scale = reference.iter().map(|r| r[j].abs()).fold(0.0, f64::max);
    let diff = a
        .iter()
        .zip(reference)
        .map(|(x, r)| (x[j] - r[j]).abs())
        .fold(0.0, f64::max);
    if scale > 0.0 {
        diff / scale
    } else {
        diff
    }
}

/// Worst `T` and worst `w_50` over the spans (the first `2*spans` signals).
fn errors(a: &[Vec<f64>], reference: &[Vec<f64>], spans: usize) -> (f64, f64) {
    let worst = |range: std::ops::Range<usize>| {
        range
            .map(|j| difference(a, reference, j))
            .fold(0.0, f64::max)
    };
    (worst(0..spans), worst(spans..2 * spans))
}

/// 1 ms against 20 ms communication steps for every method.
fn step_independence(presets: &[&str], grids: &[Option<i64>], rtols: &[f64]) {
    println!(
        "{:<9} {:>4} {:<16} {:>6} {:>10} {:>9} {:>9} {:>9} {:>9} {:>10} {:>10}",
        "preset",
        "n",
        "method",
        "rtol",
        "worst/rtol",
        "T",
        "w_50",
        "v",
        "R",
        "rhs 1 ms",
        "rhs 20 ms"
    );
    for preset in presets {
        for &n in grids {
            let spans = Machine::preset(preset).map_or(0, |m| m.spans.len());
            let grid = n.or(Machine::preset(preset).map(|m| m.parameters.n));
            for (method, &rtol) in Method::ALL
                .into_iter()
                .flat_map(|m| rtols.iter().map(move |r| (m, r)))
            {
                let fine = run(preset, n, method, rtol, STEP, Some(COARSE_STEP));
                let coarse = run(preset, n, method, rtol, COARSE_STEP, Some(COARSE_STEP));
                let (fine, coarse) = match (fine, coarse) {
                    (Ok(f), Ok(c)) => (f, c),
                    (Err(e), _) | (_, Err(e)) => {
                        println!("{preset:<9} {method:?} failed: {e}");
                        continue;
                    }
                };
                let signals = fine.samples.first().map_or(0, Vec::len);
                // Relative to rtol, per kind: T, w_50, v (spans each), R (rolls).
                let kind = |range: std::ops::Range<usize>| {
                    range
                        .map(|j| difference(&coarse.samples, &fine.samples, j) / rtol)
                        .fold(0.0, f64::max)
                };
                let (t, w, v, r) = (
                    kind(0..spans),
                    kind(spans..2 * spans),
                    kind(2 * spans..3 * spans),
                    kind(3 * spans..signals),
                );
                println!(
                    "{:<9} {:>4} {:<16} {:>6.0e} {:>10.2} {:>9.2} {:>9.2} {:>9.2} {:>9.2} {:>10} {:>10}",
                    preset,
                    grid.unwrap_or(0),
                    format!("{method:?}"),
                    rtol,
                    t.max(w).max(v).max(r),
                    t,
                    w,
                    v,
                    r,
                    fine.rhs,
                    coarse.rhs
                );
            }
        }
    }
}

fn accuracy(presets: &[&str], grids: &[i64], rtols: &[f64]) {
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
            let sample = Some(ACCURACY_SAMPLE);
            let spans = Machine::preset(preset).map_or(0, |m| m.spans.len());
            let reference = match run(
                preset,
                Some(n),
                Method::DormandPrince54,
                1e-11,
                STEP,
                sample,
            ) {
                Ok(r) => r.samples,
                Err(e) => {
                    println!("{preset:<9} {n:>4} reference failed: {e}");
                    continue;
                }
            };
            for method in Method::ALL {
                for &rtol in rtols {
                    match run(preset, Some(n), method, rtol, STEP, sample) {
                        Ok(r) => {
                            let (e_t, e_w) = errors(&r.samples, &reference, spans);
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
    // `dp54` or `vern65` select a method instead of the default RK4(3).
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let method = if args.iter().any(|a| a == "dp54") {
        Method::DormandPrince54
    } else if args.iter().any(|a| a == "vern65") {
        Method::Verner65
    } else {
        Method::default()
    };
    let accuracy_mode = args.iter().any(|a| a == "accuracy");
    let steps_mode = args.iter().any(|a| a == "steps");
    let rtols: Option<Vec<f64>> = args
        .iter()
        .find_map(|a| a.strip_prefix("rtol="))
        .map(|list| list.split(',').filter_map(|r| r.parse().ok()).collect());
    args.retain(|a| !a.starts_with("rtol="));
    args.retain(|a| !["dp54", "vern65", "accuracy", "steps"].contains(&a.as_str()));
    let presets: Vec<&str> = r2r_core::machine::PRESETS
        .iter()
        .map(|(name, _)| *name)
        .filter(|p| {
            args.is_empty()
                || args.iter().any(|a| a == p)
                || args.iter().all(|a| a.parse::<i64>().is_ok())
        })
        .collect();
    let mut grids: Vec<i64> = args.iter().filter_map(|a| a.parse().ok()).collect();
    if steps_mode {
        let grids: Vec<Option<i64>> = if grids.is_empty() {
            vec![None]
        } else {
            grids.into_iter().map(Some).collect()
        };
        step_independence(&presets, &grids, rtols.as_deref().unwrap_or(&[RTOL]));
        return;
    }
    if grids.is_empty() {
        grids = vec![50, 200];
    }
    if accuracy_mode {
        accuracy(
            &presets,
            &grids,
            rtols.as_deref().unwrap_or(&[1e-4, 1e-6, 1e-8]),
        );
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
                match run(preset, Some(n), method, RTOL, STEP, None) {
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
