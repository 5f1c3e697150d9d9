//! The modal string against the grid (docs/PERFORMANCE.md "The modal
//! string"; not a test):
//!
//!     cargo run --release -p r2r-bench --bin modal [-- accuracy|speed] [PRESET]
//!
//! The benchmark scenario (src/scenario.rs: speed regulation, `v_ref`
//! ramping to 1 m/s, `b0 = 0.1` m/s on span 1) for 5 s with 1 ms
//! communication steps, on `PRESET` (default uflex).
//!
//! `accuracy`: the grid at n = 50, 100, 200, 400 and the modal string at
//! K = 4, 8, 16, 32, each at rtol 1e-9 (Verner 6(5), so that the time
//! integration's error is below the discretisation's), against the modal
//! string at K = 96 (the converged reference); also the grid's Richardson
//! extrapolation `(4*e(400) - e(200))/3` against the same reference, as a
//! check that the two discretisations converge to one solution. Each
//! figure: the largest difference of every span's `w_50` at every 10th
//! communication point relative to that span's largest `|w_50|` (the worst
//! span), and the same for `T` relative to its largest `|T|`.
//!
//! `speed`: RK4(3) at rtol 1e-6 (the FMU's default), grid n = 50 and 200
//! and the modal string at K = 4, 8, 16, 32, in one run, best CPU time of
//! three: real-time factor, right-hand sides, accepted and rejected steps.
//! `n=N` or `K=K` (repeatable) runs only those (e.g. under callgrind).

use r2r_bench::scenario;

use r2r_core::machine::StringModel;
use r2r_core::model::InputValues;
use r2r_core::simulation::{Simulation, StepOutcome};
use r2r_core::solver::Method;

const DURATION: f64 = 5.0;
const STEP: f64 = 1e-3;
const SAMPLE_EVERY: usize = 10;

#[derive(Debug, Clone, Copy)]
enum Strings {
    Grid(i64),
    Modal(i64),
}

impl std::fmt::Display for Strings {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Strings::Grid(n) => write!(f, "grid n = {n}"),
            Strings::Modal(k) => write!(f, "modal K = {k}"),
        }
    }
}

/// CPU time of the calling thread (s), if the kernel reports it.
fn thread_cpu_seconds() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = text.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

struct Run {
    seconds: f64,
    rhs: u64,
    accepted: u64,
    rejected: u64,
    states: usize,
    /// Per sample: every span's `w_50`, then every span's `T`.
    samples: Vec<Vec<f64>>,
}

fn run(preset: &str, strings: Strings, method: Method, rtol: f64) -> Result<Run, String> {
    let mut machine = scenario::machine(preset, None)?;
    match strings {
        Strings::Grid(n) => machine.parameters.n = n,
        Strings::Modal(k) => {
            machine.parameters.string_model = StringModel::Modal;
            machine.parameters.K = k;
        }
    }
    let (rolls, spans) = (machine.rolls.len(), machine.spans.len());
    let mut sim =
        Simulation::with_method(machine, 0.0, rtol, method).map_err(|e| format!("{e:?}"))?;
    let states = sim.state().len();
    let mut value = InputValues::zeros(rolls, spans);
    let mut rate = InputValues::zeros(rolls, spans);
    let mut samples = Vec::new();
    let cpu = thread_cpu_seconds();
    let wall = std::time::Instant::now();
    let steps = (DURATION / STEP).round() as usize;
    for k in 0..steps {
        (value.v_ref, rate.v_ref) = scenario::v_ref(k as f64 * STEP);
        sim.set_inputs_from(&value, &rate)
            .map_err(|e| e.to_string())?;
        if let StepOutcome::Discard(why) = sim.do_step(STEP).map_err(|e| e.to_string())? {
            return Err(format!("{strings}: ended at t = {}: {why:?}", sim.time()));
        }
        if (k + 1) % SAMPLE_EVERY == 0 {
            let out = sim.outputs();
            let w = out.spans.iter().map(|s| s.w_50);
            samples.push(w.chain(out.spans.iter().map(|s| s.T)).collect());
        }
    }
    let seconds = match (cpu, thread_cpu_seconds()) {
        (Some(a), Some(b)) => b - a,
        _ => wall.elapsed().as_secs_f64(),
    };
    let stats = sim.stats();
    Ok(Run {
        seconds,
        rhs: stats.rhs_evals,
        accepted: stats.accepted,
        rejected: stats.rejected,
        states,
        samples,
    })
}

/// Worst span's largest difference relative to its largest magnitude, for
/// the signals `range` of each sample.
fn error(a: &[Vec<f64>], reference: &[Vec<f64>], range: std::ops::Range<usize>) -> f64 {
    range
        .map(|s| {
            let peak = reference.iter().map(|r| r[s].abs()).fold(0.0, f64::max);
            let diff = a
                .iter()
                .zip(reference)
                .map(|(x, r)| (x[s] - r[s]).abs())
                .fold(0.0, f64::max);
            diff / peak
        })
        .fold(0.0, f64::max)
}

fn accuracy(preset: &str) -> Result<(), String> {
    let rtol = 1e-9;
    let method = Method::Verner65;
    let reference = run(preset, Strings::Modal(96), method, rtol)?;
    let spans = reference.samples[0].len() / 2;
    println!("{preset}: against modal K = 96 (rtol {rtol:e}, {method:?})");
    println!("| strings | states | w_50 error | T error |");
    println!("|---|---|---|---|");
    let mut grid = Vec::new();
    for strings in [
        Strings::Grid(50),
        Strings::Grid(100),
        Strings::Grid(200),
        Strings::Grid(400),
        Strings::Modal(4),
        Strings::Modal(8),
        Strings::Modal(16),
        Strings::Modal(32),
    ] {
        let r = run(preset, strings, method, rtol)?;
        let (ew, et) = (
            error(&r.samples, &reference.samples, 0..spans),
            error(&r.samples, &reference.samples, spans..2 * spans),
        );
        println!("| {strings} | {} | {ew:.2e} | {et:.2e} |", r.states);
        if matches!(strings, Strings::Grid(200 | 400)) {
            grid.push(r.samples);
        }
    }
    // Richardson on the second-order grid: (4*e400 - e200)/3.
    let extrapolated: Vec<Vec<f64>> = grid[1]
        .iter()
        .zip(&grid[0])
        .map(|(f, c)| f.iter().zip(c).map(|(f, c)| (4.0 * f - c) / 3.0).collect())
        .collect();
    println!(
        "| grid Richardson (200, 400) | | {:.2e} | {:.2e} |",
        error(&extrapolated, &reference.samples, 0..spans),
        error(&extrapolated, &reference.samples, spans..2 * spans)
    );
    Ok(())
}

fn speed(preset: &str, only: &[Strings]) -> Result<(), String> {
    println!("{preset}: 5 s, 1 ms steps, RK4(3), rtol 1e-6; best CPU time of three");
    println!("| strings | states | real-time factor | rhs | accepted | rejected |");
    println!("|---|---|---|---|---|---|");
    for strings in [
        Strings::Grid(50),
        Strings::Grid(200),
        Strings::Modal(4),
        Strings::Modal(8),
        Strings::Modal(16),
        Strings::Modal(32),
    ]
    .into_iter()
    .filter(|s| only.is_empty() || only.iter().any(|o| o.to_string() == s.to_string()))
    {
        let mut best: Option<Run> = None;
        for _ in 0..3 {
            let r = run(preset, strings, Method::Rk43, 1e-6)?;
            if best.as_ref().is_none_or(|b| r.seconds < b.seconds) {
                best = Some(r);
            }
        }
        let r = best.ok_or("no run")?;
        println!(
            "| {strings} | {} | {:.0}x | {} | {} | {} |",
            r.states,
            DURATION / r.seconds,
            r.rhs,
            r.accepted,
            r.rejected
        );
    }
    Ok(())
}

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let only: Vec<Strings> = args
        .iter()
        .filter_map(|a| {
            let (key, value) = a.split_once('=')?;
            let value = value.parse().ok()?;
            match key {
                "n" => Some(Strings::Grid(value)),
                "K" => Some(Strings::Modal(value)),
                _ => None,
            }
        })
        .collect();
    let preset = args
        .iter()
        .find(|a| !matches!(a.as_str(), "accuracy" | "speed") && !a.contains('='))
        .map_or("uflex", |s| s.as_str());
    let (acc, spd) = (
        args.iter().any(|a| a == "accuracy"),
        args.iter().any(|a| a == "speed"),
    );
    if acc || !spd {
        accuracy(preset)?;
    }
    if spd || !acc {
        speed(preset, &only)?;
    }
    Ok(())
}
