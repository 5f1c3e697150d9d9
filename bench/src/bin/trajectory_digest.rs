//! A digest of the benchmark scenario's trajectory (src/scenario.rs:
//! speed ramp, `b0 = 0.1` on span 1, rtol 1e-6, 1 ms communication steps),
//! to check that a change of the evaluation or of the solver leaves every
//! result bit for bit as it was: build and run it before and after, and
//! compare the lines. Not a test (the digest is no physical quantity):
//!
//!     cargo run --release -p r2r-bench --bin trajectory_digest
//!
//! Each line: preset, n (or the modal string's K), method, the work
//! counters and a 64-bit digest of every span's `T`, `w_50` and `E` every
//! 10th communication point and of the final state (their bit patterns,
//! FNV-style).
use r2r_bench::scenario;

use r2r_core::machine::StringModel;
use r2r_core::model::InputValues;
use r2r_core::simulation::Simulation;
use r2r_core::solver::Method;

const STEP: f64 = 1e-3;

fn mix(h: &mut u64, x: f64) {
    *h ^= x.to_bits();
    *h = h.wrapping_mul(0x0000_0100_0000_01b3).rotate_left(7);
}

fn main() -> Result<(), String> {
    // Dormand-Prince for 1 s only: its steps at n = 50 are the grid's
    // stability limit, and 1 s covers the ramp's start. `Some(K)`: the
    // modal string with K modes instead of the grid.
    let runs = [
        ("uflex", 50, None, Method::Rk43, 5000),
        ("uflex", 200, None, Method::Rk43, 5000),
        ("two_span", 50, None, Method::Rk43, 5000),
        ("uflex", 50, None, Method::DormandPrince54, 1000),
        ("uflex", 50, None, Method::Verner65, 1000),
        ("uflex", 50, Some(4), Method::Rk43, 5000),
        ("uflex", 50, Some(8), Method::Rk43, 5000),
        ("dancer_line", 50, None, Method::Rk43, 5000),
        ("pull_roll", 50, None, Method::Rk43, 5000),
    ];
    for (preset, n, modes, method, steps) in runs {
        let mut machine = scenario::machine(preset, Some(n))?;
        if let Some(k) = modes {
            machine.parameters.string_model = StringModel::Modal;
            machine.parameters.K = k;
        }
        let (rolls, spans) = (machine.rolls.len(), machine.spans.len());
        let mut sim =
            Simulation::with_method(machine, 0.0, 1e-6, method).map_err(|e| e.to_string())?;
        let mut value = InputValues::zeros(rolls, spans);
        let mut rate = InputValues::zeros(rolls, spans);
        let mut h = 0xcbf2_9ce4_8422_2325u64;
        for k in 0..steps {
            let t = k as f64 * STEP;
            (value.v_ref, rate.v_ref) = scenario::v_ref(t);
            sim.set_inputs(value.clone(), rate.clone())
                .map_err(|e| e.to_string())?;
            sim.do_step(STEP).map_err(|e| e.to_string())?;
            if k % 10 == 0 {
                for s in &sim.outputs().spans {
                    mix(&mut h, s.T);
                    mix(&mut h, s.w_50);
                    mix(&mut h, s.E);
                }
            }
        }
        for &x in sim.state() {
            mix(&mut h, x);
        }
        let s = sim.stats();
        let strings = match modes {
            Some(k) => format!("K = {k}"),
            None => format!("n = {n}"),
        };
        println!(
            "{preset} {strings} {method:?}: {} rhs, {} accepted, {} rejected, digest {h:016x}",
            s.rhs_evals, s.accepted, s.rejected
        );
    }
    Ok(())
}
