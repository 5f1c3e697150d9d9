//! Runs a machine through the Rust core directly (no FMI), on a given
//! communication grid with given input values and rates, and writes every
//! output at every communication point. The Python tests compare the FMUs
//! against it, so it must drive `Simulation` exactly as an FMU importer
//! drives the FMU: inputs set at the start of each step, outputs read after.
//!
//!     cargo run --release --bin run_core -- MACHINE INPUTS.csv OUT.csv [NAME=VALUE ...]
//!
//! MACHINE is a TOML path or a preset name (one_span, two_span, uflex).
//! INPUTS.csv has the golden-scenario format: `time`, then `<input>` and
//! optionally `<input>:rate` columns with FMU.md input names; rows are the
//! communication points, the last row ends the run. Inputs without a column
//! keep FMU.md's start values. NAME=VALUE sets a parameter by its FMU.md name
//! (`n=20`, `span[1].b0=0.1`, `unwinder.R0=0.2`, `web.h=1e-4`); `tolerance=`
//! is the importer's tolerance (overrides `rtol`); `stop=` adds a last
//! communication point after the last row (the golden files' `stop_time`).

use r2r_core::model::{InputValues, Outputs};
use r2r_core::numbers::repr;
use r2r_core::simulation::{Simulation, StepOutcome};
use r2r_core::Machine;
use r2r_interface::{input_slot, start_inputs, Binding, Causality, VariableTable};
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
    // Every name resolves through the FMU's own variable table.
    let vars = VariableTable::new(&machine);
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
            vars.set_parameter_text(&mut machine, name, value)
                .map_err(|e| e.to_string())?;
        }
    }
    machine.validate().map_err(|errs| errs.to_string())?;

    let mut table = InputTable::read(&args[1], &machine, &vars)?;
    if let Some(stop) = stop {
        table.extend_to(stop)?;
    }
    let rtol = tolerance.unwrap_or(machine.parameters.rtol);
    let start = table.times[0];
    let mut sim = Simulation::new(machine.clone(), start, rtol).map_err(|e| e.to_string())?;

    if table.times.len() < 2 {
        return Err("need at least two communication points (or stop=)".into());
    }
    let mut out = header(&vars);
    let (value, rate) = table.row(0);
    sim.set_inputs(value, rate).map_err(|e| e.to_string())?;
    write_row(&mut out, &vars, sim.time(), sim.outputs());
    for k in 0..table.times.len() - 1 {
        if k > 0 {
            let (value, rate) = table.row(k);
            sim.set_inputs(value, rate).map_err(|e| e.to_string())?;
        }
        // The importer's step: the difference of its communication points.
        let h = table.times[k + 1] - table.times[k];
        let outcome = sim.do_step(h).map_err(|e| format!("step {k}: {e}"))?;
        write_row(&mut out, &vars, sim.time(), sim.outputs());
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

struct InputTable {
    times: Vec<f64>,
    /// Per row: values and rates.
    rows: Vec<(InputValues, InputValues)>,
}

impl InputTable {
    fn read(path: &str, machine: &Machine, vars: &VariableTable) -> Result<InputTable, String> {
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
            let binding: Binding = vars
                .by_name(input)
                .filter(|v| v.causality == Causality::Input)
                .map(|v| v.binding)
                .ok_or_else(|| format!("{path}: '{name}' is not an input of this machine"))?;
            columns.push((c, binding, is_rate));
        }
        // FMU.md start values: the holding torques and v_ref = v0.
        let start = start_inputs(machine);
        let (rolls, spans) = (machine.rolls.len(), machine.spans.len());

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
            for &(c, binding, is_rate) in &columns {
                let x = parse_f64(header[c], cells[c])?;
                let target = if is_rate { &mut rate } else { &mut value };
                if let Some(slot) = input_slot(target, binding) {
                    *slot = x;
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

/// Every output of the FMU, in its table's order.
fn header(vars: &VariableTable) -> String {
    let mut h = String::from("time");
    for v in vars.outputs() {
        let _ = write!(h, ",{}", v.name);
    }
    h.push('\n');
    h
}

/// One row, each number in its shortest round-trip form as a person
/// reads it (`numbers::repr`; Booleans as 0 and 1).
fn write_row(out: &mut String, vars: &VariableTable, t: f64, o: &Outputs) {
    out.push_str(&repr(t));
    for v in vars.outputs() {
        let x = vars
            .read_output(o, v.binding)
            .map_or(f64::NAN, |x| x.to_f64());
        out.push(',');
        out.push_str(&repr(x));
    }
    out.push('\n');
}
