//! Cost of the exact derivatives (`model::derivatives`; not a test):
//!
//!     cargo run --release -p r2r-bench --bin derivative_cost            # uflex, n = 50
//!     cargo run --release -p r2r-bench --bin derivative_cost -- two_span 200
//!
//! The operating point is the benchmark's (docs/PERFORMANCE.md): speed
//! regulation, `v_ref` ramping at 0.5 m/s^2, `b0 = 0.1` m/s on span 1,
//! taken after 1 s of simulation. Timed, each as CPU time of this thread
//! per call, best of three batches: one f64 right-hand side, one
//! right-hand side on dual numbers (`Model::rhs_jvp`), the state Jacobian
//! compressed by the stencil (`Model::state_jacobian`, dense, and
//! `Model::state_jacobian_entries`, sparse), and A, B, C, D
//! (`Model::jacobian`).

use r2r_core::model::InputValues;
use r2r_core::simulation::Simulation;
use r2r_core::solver::System;
use r2r_core::Machine;
use std::hint::black_box;
use std::time::Instant;

/// CPU time of the calling thread (s), if the kernel reports it.
fn thread_cpu_seconds() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = text.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

/// Seconds per call of `f`, best of three batches of at least 0.5 s each
/// (the kernel's per-thread CPU time advances in scheduler ticks).
fn per_call(mut f: impl FnMut()) -> f64 {
    (0..3)
        .map(|_| {
            let (wall, cpu) = (Instant::now(), thread_cpu_seconds());
            let mut calls = 0u64;
            loop {
                for _ in 0..10 {
                    f();
                }
                calls += 10;
                let seconds = match (cpu, thread_cpu_seconds()) {
                    (Some(a), Some(b)) => b - a,
                    _ => wall.elapsed().as_secs_f64(),
                };
                if seconds >= 0.5 {
                    break seconds / calls as f64;
                }
            }
        })
        .fold(f64::INFINITY, f64::min)
}

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let preset = args.iter().find(|a| a.parse::<i64>().is_err());
    let preset = preset.map_or("uflex", |s| s.as_str());
    let n = args.iter().find_map(|a| a.parse().ok()).unwrap_or(50);
    let mut machine = Machine::preset(preset).ok_or(format!("no preset {preset}"))?;
    machine.parameters.n = n;
    machine.parameters.control_mode = r2r_core::machine::ControlMode::SpeedRegulation;
    machine.spans[0].b0 = 0.1;
    let (rolls, spans) = (machine.rolls.len(), machine.spans.len());
    let mut sim = Simulation::new(machine, 0.0, 1e-6).map_err(|e| format!("{e:?}"))?;
    let (mut value, mut rate) = (
        InputValues::zeros(rolls, spans),
        InputValues::zeros(rolls, spans),
    );
    rate.v_ref = 0.5;
    for k in 0..1000 {
        value.v_ref = 0.5 * k as f64 * 1e-3;
        sim.set_inputs(value.clone(), rate.clone())
            .expect("inputs of this machine");
        sim.do_step(1e-3).map_err(|e| e.to_string())?;
    }
    let (t, y) = (sim.time(), sim.state().to_vec());
    let mut model = sim.model().clone();
    let len = y.len();
    let (mut dy, mut jvp) = (vec![0.0; len], vec![0.0; len]);
    let mut dir = model.zero_direction();
    dir.states
        .iter_mut()
        .enumerate()
        .for_each(|(i, d)| *d = (i as f64).sin());
    dir.inputs.v_ref = 1.0;

    let rhs = per_call(|| model.rhs(t, black_box(&y), &mut dy));
    let dual = per_call(|| model.rhs_jvp(t, black_box(&y), &dir, &mut dy, &mut jvp));
    let mut a = nalgebra::DMatrix::zeros(len, len);
    let mut banded_evals = 0;
    let banded = per_call(|| banded_evals = model.state_jacobian(t, black_box(&y), &mut a));
    let mut entries: Vec<(usize, usize, f64)> = Vec::new();
    let sparse = per_call(|| {
        entries.clear();
        model.state_jacobian_entries(t, black_box(&y), |r, c, v| entries.push((r, c, v)));
    });
    let mut full_evals = 0;
    let full = per_call(|| full_evals = model.jacobian(t, black_box(&y)).evaluations);
    let tensions: Vec<f64> = sim.outputs().spans.iter().map(|s| s.T).collect();
    println!(
        "{preset} n = {n} at t = {t} s: {len} states, {} inputs, {} outputs, T = {tensions:.1?} N",
        model.input_len(),
        model.output_len(),
    );
    println!("f64 right-hand side          {:9.2} us", rhs * 1e6);
    println!(
        "dual right-hand side (JVP)   {:9.2} us  ({:.1}x f64)",
        dual * 1e6,
        dual / rhs
    );
    println!(
        "state Jacobian A (stencil)   {:9.1} us  ({banded_evals} dual evaluations)",
        banded * 1e6
    );
    println!(
        "A as {} entries (sparse)  {:9.1} us  ({banded_evals} dual evaluations)",
        entries.len(),
        sparse * 1e6
    );
    println!(
        "A, B, C, D (by span)         {:9.1} us  ({full_evals} dual evaluations with outputs)",
        full * 1e6
    );
    println!(
        "A column by column would be  {:9.1} us  ({len} dual evaluations)",
        dual * len as f64 * 1e6
    );
    Ok(())
}
