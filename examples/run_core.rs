//! Runs a machine through the Rust core directly (no FMI), on a given
//! communication grid with given input values and rates, and writes every
//! output at every communication point. The Python tests compare the FMUs
//! against it, so it must drive `Simulation` exactly as an FMU importer
//! drives the FMU: inputs set at the start of each step, outputs read after.
//!
//!     cargo run --release --example run_core -- MACHINE INPUTS.csv OUT.csv [NAME=VALUE ...]
//!
//! MACHINE is a TOML path or a preset name (one_span, two_span, uflex).
//! INPUTS.csv has the golden-scenario format: `time`, then `<input>` and
//! optionally `<input>:rate` columns with FMU.md input names; rows are the
//! communication points, the last row ends the run. Inputs without a column
//! keep FMU.md's start values. NAME=VALUE sets a parameter by its FMU.md name
//! (`n=20`, `span[1].b0=0.1`, `unwinder.R0=0.2`, `web.h=1e-4`); `tolerance=`
//! is the importer's tolerance (overrides `rtol`); `stop=` adds a last
//! communication point after the last row (the golden files' `stop_time`).

use r2r_web::machine::RollKind;
use r2r_web::model::{InputValues, Outputs};
use r2r_web::simulation::{Simulation, StepOutcome};
use r2r_web::Machine;
use std::fmt::Write as _;
use std::process::ExitCode;

fn main() -> ExitCode {
    match run(std::env::args().skip(1).collect()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("run_core: error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run(args: Vec<String>) -> Result<(), String> {
    if args.len() < 3 {
        return Err(
            "usage: run_core MACHINE INPUTS.csv OUT.csv [NAME=VALUE ...] (see the source header)"
                .into(),
        );
    }
    let mut machine = load_machine(&args[0])?;
    let mut tolerance: Option<f64> = None;
    let mut stop: Option<f64> = None;
    for assignment in &args[3..] {
        let (name, value) = assignment
            .split_once('=')
            .ok_or_else(|| format!("'{assignment}': expected NAME=VALUE"))?;
        if name == "tolerance" {
            tolerance = Some(parse_f64(name, value)?);
        } else if name == "stop" {
            stop = Some(parse_f64(name, value)?);
        } else {
            machine = set_parameter(&machine, name, value)?;
        }
    }
    machine.validate().map_err(|errs| {
        errs.iter()
            .map(|e| e.to_string())
            .collect::<Vec<_>>()
            .join("; ")
    })?;

    let mut table = InputTable::read(&args[1], &machine)?;
    if let Some(stop) = stop {
        table.extend_to(stop)?;
    }
    let rtol = tolerance.unwrap_or(machine.parameters.rtol);
    let start = table.times[0];
    let mut sim = Simulation::new(machine.clone(), start, rtol).map_err(|errs| {
        errs.iter()
            .map(|e| e.to_string())
            .collect::<Vec<_>>()
            .join("; ")
    })?;

    if table.times.len() < 2 {
        return Err("need at least two communication points (or stop=)".into());
    }
    let mut out = header(&machine);
    let (value, rate) = table.row(0);
    sim.set_inputs(value, rate);
    write_row(&mut out, sim.time(), sim.outputs());
    for k in 0..table.times.len() - 1 {
        if k > 0 {
            let (value, rate) = table.row(k);
            sim.set_inputs(value, rate);
        }
        // The importer's step: the difference of its communication points.
        let h = table.times[k + 1] - table.times[k];
        let outcome = sim.do_step(h).map_err(|e| format!("step {k}: {e}"))?;
        write_row(&mut out, sim.time(), sim.outputs());
        match outcome {
            StepOutcome::Ok => {}
            StepOutcome::Warning(notices) => {
                for n in notices {
                    eprintln!(
                        "run_core: t = {}: span[{}] {:?}",
                        sim.time(),
                        n.span + 1,
                        n.kind
                    );
                }
            }
            StepOutcome::Discard(reason) => {
                eprintln!("run_core: run ended at t = {}: {reason:?}", sim.time());
                break;
            }
        }
    }
    std::fs::write(&args[2], out).map_err(|e| format!("{}: {e}", args[2]))?;
    let s = sim.stats();
    eprintln!(
        "run_core: t = {}, {} rhs evaluations, {} accepted, {} rejected steps",
        sim.time(),
        s.rhs_evals,
        s.accepted,
        s.rejected
    );
    Ok(())
}

fn load_machine(arg: &str) -> Result<Machine, String> {
    if let Some(m) = Machine::preset(arg) {
        return Ok(m);
    }
    let text = std::fs::read_to_string(arg).map_err(|e| format!("{arg}: {e}"))?;
    Machine::from_toml(&text).map_err(|e| format!("{arg}: {e}"))
}

fn parse_f64(name: &str, value: &str) -> Result<f64, String> {
    value
        .trim()
        .parse::<f64>()
        .map_err(|_| format!("{name}: '{value}' is not a number"))
}

/// Sets one parameter by its FMU.md name, going through the TOML form of the
/// machine so that every field is reachable without a table of names here.
fn set_parameter(machine: &Machine, name: &str, value: &str) -> Result<Machine, String> {
    let mut doc: toml::Table = toml::from_str(&machine.to_toml()).map_err(|e| e.to_string())?;
    let unknown = || format!("{name}: no such parameter");
    let (table, field): (&mut toml::Table, &str) = if let Some(rest) = name.strip_prefix("span[") {
        let (index, field) = rest.split_once("].").ok_or_else(unknown)?;
        let i: usize = index.parse().map_err(|_| unknown())?;
        let spans = doc
            .get_mut("span")
            .and_then(|s| s.as_array_mut())
            .ok_or_else(unknown)?;
        let span = i
            .checked_sub(1)
            .and_then(|i| spans.get_mut(i))
            .and_then(|s| s.as_table_mut())
            .ok_or_else(|| format!("{name}: no span {i}"))?;
        (span, field)
    } else if let Some((owner, field)) = name.split_once('.') {
        if owner == "web" {
            let web = doc
                .get_mut("web")
                .and_then(|w| w.as_table_mut())
                .ok_or_else(unknown)?;
            (web, field)
        } else {
            let rolls = doc
                .get_mut("roll")
                .and_then(|r| r.as_array_mut())
                .ok_or_else(unknown)?;
            let roll = rolls
                .iter_mut()
                .filter_map(|r| r.as_table_mut())
                .find(|r| r.get("name").and_then(|n| n.as_str()) == Some(owner))
                .ok_or_else(|| format!("{name}: no roll named '{owner}'"))?;
            (roll, field)
        }
    } else {
        let p = doc
            .get_mut("parameters")
            .and_then(|p| p.as_table_mut())
            .ok_or_else(unknown)?;
        (p, name)
    };
    let slot = table.get_mut(field).ok_or_else(unknown)?;
    *slot = match slot {
        toml::Value::Integer(_) => toml::Value::Integer(
            value
                .trim()
                .parse::<i64>()
                .map_err(|_| format!("{name}: '{value}' is not an integer"))?,
        ),
        toml::Value::Boolean(_) => toml::Value::Boolean(match value.trim() {
            "true" | "1" => true,
            "false" | "0" => false,
            _ => return Err(format!("{name}: '{value}' is not a Boolean")),
        }),
        toml::Value::Float(_) => toml::Value::Float(parse_f64(name, value)?),
        _ => return Err(unknown()),
    };
    // Parse without validating: validation comes once all parameters are set.
    toml::from_str::<Machine>(&toml::to_string(&doc).map_err(|e| e.to_string())?)
        .map_err(|e| format!("{name}: {e}"))
}

/// Where each input column goes in `InputValues`.
#[derive(Clone, Copy)]
enum Slot {
    Tau(usize),
    Disturbance(usize),
    VRef,
}

fn input_slot(machine: &Machine, name: &str) -> Option<Slot> {
    if name == "v_ref" {
        return Some(Slot::VRef);
    }
    if let Some(roll) = name.strip_suffix(".tau") {
        return machine
            .rolls
            .iter()
            .position(|r| r.name == roll && r.kind.has_motor())
            .map(Slot::Tau);
    }
    let span = name.strip_prefix("span[")?.strip_suffix("].disturbance")?;
    let i: usize = span.parse().ok()?;
    (1..=machine.spans.len())
        .contains(&i)
        .then(|| Slot::Disturbance(i - 1))
}

struct InputTable {
    times: Vec<f64>,
    /// Per row: values and rates.
    rows: Vec<(InputValues, InputValues)>,
}

impl InputTable {
    fn read(path: &str, machine: &Machine) -> Result<InputTable, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
        let mut lines = text.lines().filter(|l| !l.trim().is_empty());
        let header: Vec<&str> = lines
            .next()
            .ok_or_else(|| format!("{path}: empty file"))?
            .split(',')
            .map(str::trim)
            .collect();
        if header.first() != Some(&"time") {
            return Err(format!("{path}: the first column must be 'time'"));
        }
        let mut columns = Vec::new();
        for (c, name) in header.iter().enumerate().skip(1) {
            let (input, is_rate) = match name.strip_suffix(":rate") {
                Some(n) => (n, true),
                None => (*name, false),
            };
            let slot = input_slot(machine, input)
                .ok_or_else(|| format!("{path}: '{name}' is not an input of this machine"))?;
            columns.push((c, slot, is_rate));
        }
        // FMU.md start values: the holding torques and v_ref = v0.
        let (rolls, spans) = (machine.rolls.len(), machine.spans.len());
        let mut start = InputValues::zeros(rolls, spans);
        let t_init = machine.parameters.T_init;
        for (k, r) in machine.rolls.iter().enumerate() {
            start.tau[k] = match r.kind {
                RollKind::Unwinder => -r.R0 * t_init,
                RollKind::Rewinder => r.R0 * t_init,
                _ => 0.0,
            };
        }
        start.v_ref = machine.parameters.v0;

        let mut table = InputTable {
            times: Vec::new(),
            rows: Vec::new(),
        };
        for (l, line) in lines.enumerate() {
            let cells: Vec<&str> = line.split(',').map(str::trim).collect();
            if cells.len() != header.len() {
                return Err(format!(
                    "{path}: row {}: {} cells, expected {}",
                    l + 1,
                    cells.len(),
                    header.len()
                ));
            }
            let t = parse_f64("time", cells[0])?;
            if let Some(&last) = table.times.last() {
                if t <= last {
                    return Err(format!("{path}: row {}: time must increase", l + 1));
                }
            }
            let mut value = start.clone();
            let mut rate = InputValues::zeros(rolls, spans);
            for &(c, slot, is_rate) in &columns {
                let x = parse_f64(header[c], cells[c])?;
                let target = if is_rate { &mut rate } else { &mut value };
                match slot {
                    Slot::Tau(k) => target.tau[k] = x,
                    Slot::Disturbance(i) => target.disturbance[i] = x,
                    Slot::VRef => target.v_ref = x,
                }
            }
            table.times.push(t);
            table.rows.push((value, rate));
        }
        if table.times.is_empty() {
            return Err(format!("{path}: no communication point"));
        }
        Ok(table)
    }

    /// A last communication point at `stop`, the inputs of the last row held.
    fn extend_to(&mut self, stop: f64) -> Result<(), String> {
        let last = self.times[self.times.len() - 1];
        if stop.is_nan() || stop <= last {
            return Err(format!(
                "stop={stop} must be after the last row's time {last}"
            ));
        }
        let row = self.rows[self.rows.len() - 1].clone();
        self.times.push(stop);
        self.rows.push(row);
        Ok(())
    }

    fn row(&self, k: usize) -> (InputValues, InputValues) {
        self.rows[k].clone()
    }
}

fn header(machine: &Machine) -> String {
    let mut h = String::from("time");
    for i in 0..machine.spans.len() {
        for f in [
            "T", "v", "v_star", "w_25", "w_50", "w_75", "w_probe", "w_50_rel", "E", "f1", "slack",
        ] {
            let _ = write!(h, ",span[{}].{f}", i + 1);
        }
    }
    for r in &machine.rolls {
        for f in ["omega", "theta", "R", "J", "V", "tau_motor"] {
            let _ = write!(h, ",{}.{f}", r.name);
        }
    }
    h.push('\n');
    h
}

/// One row; `{:e}` of an f64 is its shortest exact round-trip form.
fn write_row(out: &mut String, t: f64, o: &Outputs) {
    let _ = write!(out, "{t:e}");
    for s in &o.spans {
        for x in [
            s.T, s.v, s.v_star, s.w_25, s.w_50, s.w_75, s.w_probe, s.w_50_rel, s.E, s.f1,
        ] {
            let _ = write!(out, ",{x:e}");
        }
        let _ = write!(out, ",{}", u8::from(s.slack));
    }
    for r in &o.rolls {
        for x in [r.omega, r.theta, r.R, r.J, r.V, r.tau_motor] {
            let _ = write!(out, ",{x:e}");
        }
    }
    out.push('\n');
}
