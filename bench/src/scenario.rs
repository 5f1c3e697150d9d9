//! The benchmark scenario of docs/PERFORMANCE.md ("Command"), shared by the
//! programs that measure it (benchmark, step_limit, rosenbrock_steps,
//! step_cost, trajectory_digest): speed regulation (`control_mode = 1`) on a preset, `b0 = 0.1` m/s
//! on span 1, and `v_ref` ramping from 0 to 1 m/s at 0.5 m/s^2, then
//! constant, given as value and rate at every communication point.

use r2r_core::machine::ControlMode;
use r2r_core::Machine;

const RAMP_RATE: f64 = 0.5;
const V_FINAL: f64 = 1.0;

/// The scenario's machine: `preset` with `n` intervals per span (`None`
/// keeps the preset's grid).
pub fn machine(preset: &str, n: Option<i64>) -> Result<Machine, String> {
    let mut machine = Machine::preset(preset).ok_or(format!("no preset {preset}"))?;
    if let Some(n) = n {
        machine.parameters.n = n;
    }
    machine.parameters.control_mode = ControlMode::SpeedRegulation;
    machine.spans[0].b0 = 0.1;
    Ok(machine)
}

/// `v_ref` and its rate at time `t`.
pub fn v_ref(t: f64) -> (f64, f64) {
    let ramping = t < V_FINAL / RAMP_RATE;
    (
        (RAMP_RATE * t).min(V_FINAL),
        if ramping { RAMP_RATE } else { 0.0 },
    )
}
