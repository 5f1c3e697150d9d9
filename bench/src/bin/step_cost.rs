//! CPU time of one RK4(3) attempt and of its parts, at the benchmark's
//! operating point (uflex, speed ramp, `b0 = 0.1` on span 1, after 1 s):
//! one `f64` right-hand side, one attempt (four right-hand sides, the stage
//! sums and the error norm), and one attempt on a system whose right-hand
//! side does nothing (the stage sums and the error norm alone). A
//! measurement for docs/PERFORMANCE.md, not a test:
//!
//!     cargo run --release -p r2r-bench --bin step_cost -- 50
//!
//! Thread CPU time from /proc/thread-self/schedstat (Linux); three rounds,
//! the machine's load shows in their spread.
use r2r_bench::scenario;

use r2r_core::model::InputValues;
use r2r_core::simulation::Simulation;
use r2r_core::solver::{Interval, Rk43, Scheme, System};
use std::hint::black_box;

/// A system whose right-hand side leaves `dy` as it is.
struct Idle(usize);

impl System for Idle {
    fn len(&self) -> usize {
        self.0
    }
    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
        black_box((y, dy));
    }
}

/// CPU seconds of this thread (the wall clock where the kernel does not say).
fn cpu_seconds(start: &std::time::Instant) -> f64 {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse::<f64>().ok())
        .map_or_else(|| start.elapsed().as_secs_f64(), |ns| ns * 1e-9)
}

fn main() -> Result<(), String> {
    let n: i64 = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(50);
    let machine = scenario::machine("uflex", Some(n))?;
    let (rolls, spans) = (machine.rolls.len(), machine.spans.len());
    let mut sim = Simulation::new(machine, 0.0, 1e-6).map_err(|e| e.to_string())?;
    let mut value = InputValues::zeros(rolls, spans);
    let mut rate = InputValues::zeros(rolls, spans);
    for k in 0..1000 {
        let t = k as f64 * 1e-3;
        (value.v_ref, rate.v_ref) = scenario::v_ref(t);
        sim.set_inputs(value.clone(), rate.clone())
            .map_err(|e| e.to_string())?;
        sim.do_step(1e-3).map_err(|e| e.to_string())?;
    }
    let (t, y) = (sim.time(), sim.state().to_vec());
    let tol = sim.tolerances().clone();
    let mut model = sim.model().clone();
    let len = y.len();
    let mut f0 = vec![0.0; len];
    model.rhs(t, &y, &mut f0);
    let mut scheme = Rk43::new(len);
    let at = Interval {
        t0: t,
        h: 1e-4,
        t_new: t + 1e-4,
    };
    let clock = std::time::Instant::now();
    // Long enough (about a second a round) that the kernel's accounting
    // granularity (a few ms when idle) does not show.
    let calls = 1_000_000;
    println!("uflex n = {n}, {len} states: CPU time per call [us]");
    for round in 1..=3 {
        let mut dy = vec![0.0; len];
        let c = cpu_seconds(&clock);
        for _ in 0..calls {
            model.rhs(black_box(t), black_box(&y), &mut dy);
        }
        let rhs = (cpu_seconds(&clock) - c) / calls as f64;
        let (mut sink, attempts) = (0.0, calls / 4);
        let c = cpu_seconds(&clock);
        for _ in 0..attempts {
            sink += scheme.attempt(&mut model, at, black_box(&y), &f0, &tol);
        }
        let attempt = (cpu_seconds(&clock) - c) / attempts as f64;
        let mut idle = Idle(len);
        let c = cpu_seconds(&clock);
        for _ in 0..attempts {
            sink += scheme.attempt(&mut idle, at, black_box(&y), &f0, &tol);
        }
        let sums = (cpu_seconds(&clock) - c) / attempts as f64;
        black_box(sink);
        println!(
            "round {round}: rhs {:.3}, attempt {:.3} (4 rhs {:.3}), stage sums and error norm alone {:.3}",
            rhs * 1e6,
            attempt * 1e6,
            4.0 * rhs * 1e6,
            sums * 1e6
        );
    }
    Ok(())
}
