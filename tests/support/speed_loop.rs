//! The built-in speed regulation run that the external speed law is
//! compared with (tests/controllers_loop.rs, tests/speed_law_extrapolation.rs;
//! docs/coupling.md, "External speed law vs built-in"): the benchmark's
//! speed reference, the built-in run's span tensions and their difference.

use r2r_core::machine::ControlMode;
use r2r_core::model::InputValues;
use r2r_core::simulation::Simulation;
use r2r_core::Machine;

/// The benchmark's speed reference (bench/src/scenario.rs): 0 to 1 m/s at
/// 0.5 m/s^2, then constant; value and rate.
pub fn v_ref(t: f64) -> (f64, f64) {
    const RATE: f64 = 0.5;
    if t < 1.0 / RATE {
        (RATE * t, RATE)
    } else {
        (1.0, 0.0)
    }
}

/// Span tensions at each sample time.
pub type Tensions = Vec<Vec<f64>>;

pub fn tensions(sim: &mut Simulation) -> Vec<f64> {
    sim.outputs().spans.iter().map(|s| s.T).collect()
}

/// `m` under built-in speed regulation (`control_mode = 1`), `v_ref` and its
/// rate given at every 1 ms point as an importer does: the span tensions
/// every `sample` seconds up to `t_end`.
pub fn builtin_run(m: &Machine, t_end: f64, sample: f64) -> Tensions {
    let mut m = m.clone();
    m.parameters.control_mode = ControlMode::SpeedRegulation;
    let (nr, ns) = (m.rolls.len(), m.spans.len());
    let mut sim = Simulation::new(m, 0.0, 1e-6).expect("valid machine");
    let h = 1e-3;
    let every = (sample / h).round() as usize;
    let steps = (t_end / h).round() as usize;
    let mut rec = Vec::new();
    for n in 0..=steps {
        let (v, r) = v_ref(n as f64 * h);
        let mut value = InputValues::zeros(nr, ns);
        let mut rate = InputValues::zeros(nr, ns);
        value.v_ref = v;
        rate.v_ref = r;
        sim.set_inputs(value, rate).expect("inputs of this machine");
        if n % every == 0 {
            rec.push(tensions(&mut sim));
        }
        if n < steps {
            sim.do_step(h).expect("step");
        }
    }
    rec
}

/// The largest difference of any span's tension at any sample.
pub fn max_difference(a: &Tensions, b: &Tensions) -> f64 {
    a.iter()
        .zip(b)
        .flat_map(|(x, y)| x.iter().zip(y).map(|(p, q)| (p - q).abs()))
        .fold(0.0, f64::max)
}
