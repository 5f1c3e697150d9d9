//! The closed loop of examples/closed_loop_fmpy.py through the Rust core
//! (no FMI): the uflex plant, the decentralised tension PI with its default
//! tuning (unwinder the master in speed control, rewinder holding span 4)
//! and one drive per motor roll, coupled at a fixed communication step;
//! v_ref an S-curve from 0 to 1 m/s in 2 s. Writes a CSV (time, v_ref,
//! span tensions, motor-roll surface speeds, torque commands, shaft
//! torques) to stdout and a summary to stderr:
//!
//!     cargo run --release --example closed_loop_core [-- taper] > closed_loop.csv
//!
//! With `taper`, a linear taper of k = 0.5 up to R = 0.043 m on span 4.
//! docs/coupling.md describes the loop and its variables.

use r2r_core::controllers::drive::{Drive, DriveInputs, DriveParameters};
use r2r_core::controllers::tension_pi::{TaperMode, TensionPi, TensionPiParameters};
use r2r_core::controllers::{Block, LineInputs};
use r2r_core::model::InputValues;
use r2r_core::simulation::{Simulation, StepOutcome};
use r2r_core::Machine;
use std::f64::consts::PI;

const STEP: f64 = 1e-3;
const STOP: f64 = 3.0;
const T_RAMP: f64 = 2.0;

/// `0.5*(1 - cos(pi*t/T_RAMP))` to 1 m/s, and its rate.
fn v_ref(t: f64) -> (f64, f64) {
    if t < T_RAMP {
        let x = PI * t / T_RAMP;
        (0.5 * (1.0 - x.cos()), 0.5 * PI / T_RAMP * x.sin())
    } else {
        (1.0, 0.0)
    }
}

fn main() -> Result<(), String> {
    let machine = Machine::preset("uflex").ok_or("no preset uflex")?;
    let mut params = TensionPiParameters::for_machine(&machine).map_err(|e| e.to_string())?;
    if std::env::args().any(|a| a == "taper") {
        params.taper.mode = TaperMode::Linear;
        params.taper.k = 0.5;
        params.taper.R_max = 0.043;
    }
    let mut plant = Simulation::new(machine.clone(), 0.0, 1e-6).map_err(|e| format!("{e:?}"))?;
    let mut ctrl = TensionPi::new(machine.clone(), params, 0.0).map_err(|e| e.to_string())?;
    let motors = ctrl.motors().to_vec();
    let (nr, ns) = (machine.rolls.len(), machine.spans.len());
    let t_init = machine.parameters.T_init;
    let mut drives = Vec::new();
    for &k in &motors {
        // Each drive starts at the torque that holds the line at rest (FMU.md).
        let r0 = machine.rolls[k].R0;
        let hold = if k == 0 { -r0 * t_init } else { r0 * t_init };
        let p = DriveParameters {
            tau_start: hold,
            ..DriveParameters::default()
        };
        drives.push(Drive::new(p).map_err(|e| e.to_string())?);
    }
    let names: Vec<&str> = motors
        .iter()
        .map(|&k| machine.rolls[k].name.as_str())
        .collect();
    let mut header = vec!["time".to_string(), "v_ref".to_string()];
    header.extend((1..=ns).map(|i| format!("span[{i}].T")));
    header.extend(names.iter().map(|n| format!("{n}.V")));
    header.extend(names.iter().map(|n| format!("{n}.tau_cmd")));
    header.extend(names.iter().map(|n| format!("{n}.tau")));
    println!("{}", header.join(","));

    let steps = (STOP / STEP).round() as usize;
    for n in 0..=steps {
        let t = n as f64 * STEP;
        let (v, rate) = v_ref(t);
        let out = plant.outputs().clone();
        let inputs = LineInputs::from_outputs(&out, &motors, v, rate);
        ctrl.set_inputs(&inputs).map_err(|e| e.to_string())?;
        let commands = ctrl.outputs().tau;
        let mut shaft = Vec::new();
        for (d, &c) in drives.iter_mut().zip(&commands) {
            d.set_inputs(&DriveInputs { tau_ref: c })
                .map_err(|e| e.to_string())?;
            shaft.push(d.outputs().tau);
        }
        let mut row = vec![t, v];
        row.extend(out.spans.iter().map(|s| s.T));
        row.extend(motors.iter().map(|&k| out.rolls[k].V));
        row.extend(&commands);
        row.extend(&shaft);
        let text: Vec<String> = row.iter().map(|x| format!("{x:.9e}")).collect();
        println!("{}", text.join(","));
        if n == steps {
            let tensions: Vec<String> = out.spans.iter().map(|s| format!("{:.3}", s.T)).collect();
            eprintln!(
                "t = {t:.3} s: tensions [{}] N, set-point of span[{ns}] {:.3} N",
                tensions.join(", "),
                ctrl.outputs().T_set[ns - 1]
            );
            break;
        }
        let mut value = InputValues::zeros(nr, ns);
        for (&k, &x) in motors.iter().zip(&shaft) {
            value.tau[k] = x;
        }
        value.v_ref = v;
        plant
            .set_inputs(value, InputValues::zeros(nr, ns))
            .expect("inputs of this machine");
        match plant.do_step(STEP).map_err(|e| e.to_string())? {
            StepOutcome::Ok | StepOutcome::Warning(_) => {}
            StepOutcome::Discard(why) => return Err(format!("plant stopped at t = {t}: {why:?}")),
        }
        for notice in ctrl.step(t, STEP).map_err(|e| e.to_string())? {
            eprintln!("warning: {}", notice.message);
        }
        for d in drives.iter_mut() {
            for notice in d.step(t, STEP).map_err(|e| e.to_string())? {
                eprintln!("warning: {}", notice.message);
            }
        }
    }
    Ok(())
}
