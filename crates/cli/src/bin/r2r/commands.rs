//! The commands of `r2r`, each a thin layer over the core: the analysis is
//! the library's (r2r_core::analysis, simulation, schematic), the command
//! only picks the operating point and writes the table.

use crate::args::{json_str, num, table, Args, CliError, Format};
use r2r_core::analysis::linearize::{linearize, steady_state, OperatingPoint};
use r2r_core::analysis::modal::{modes, SpanParameters};
use r2r_core::analysis::wickert_mote::WickertMote;
use r2r_core::simulation::{Simulation, StepOutcome};
use r2r_core::Machine;
use r2r_interface::VariableTable;
use std::f64::consts::PI;

const USAGE: &str = "\
r2r: analyses of a roll-to-roll line from its machine description

usage: r2r COMMAND MACHINE [--set NAME=VALUE ...] [options] [--format csv|json]

MACHINE is a preset (one_span, two_span, uflex) or a TOML path; --set NAME=VALUE
sets a parameter by its FMU variable name (n=40, span[1].L=1.5, web.d=0).

commands:
  modes          mode shapes of a span at a speed and tension (discrete modal analysis)
  frequencies    natural frequencies over v* (discrete modal analysis and theory)
  wickert-mote   the closed-form free response of the axially moving string
  simulate       a run of the coupled model, every output at every communication point
  linearise      A, B, C, D, poles and Bode data at a steady operating point
  schematic      the SVG drawing of the line

r2r COMMAND --help gives each command's options.
";

pub fn run(argv: &[String]) -> Result<String, CliError> {
    let Some(cmd) = argv.first() else {
        return Err(CliError::Help(USAGE.into()));
    };
    let rest = &argv[1..];
    match cmd.as_str() {
        "--help" | "-h" | "help" => Err(CliError::Help(USAGE.into())),
        "modes" => cmd_modes(rest),
        "frequencies" => cmd_frequencies(rest),
        "wickert-mote" => cmd_wickert_mote(rest),
        "simulate" => cmd_simulate(rest),
        "linearise" | "linearize" => cmd_linearise(rest),
        "schematic" => cmd_schematic(rest),
        other => Err(CliError::Usage(format!("unknown command '{other}'"))),
    }
}

fn failed(e: impl std::fmt::Display) -> CliError {
    CliError::Failed(e.to_string())
}

/// Span `--span` (1-based) of `machine` at speed `v` and tension `T`.
#[allow(non_snake_case)]
fn span_at(machine: &Machine, a: &Args, v: f64, T: f64) -> Result<SpanParameters, CliError> {
    let i = a.usize_or("span", 1)?;
    let span = (i >= 1)
        .then(|| machine.spans.get(i - 1))
        .flatten()
        .ok_or_else(|| {
            CliError::Usage(format!(
                "--span {i}: the machine has spans 1..={}",
                machine.spans.len()
            ))
        })?;
    Ok(SpanParameters {
        v,
        T,
        m: machine.web.mass_per_length(),
        L: span.L,
        n: usize::try_from(machine.parameters.n).map_err(failed)?,
        d: machine.web.d,
    })
}

const MODES_HELP: &str = "\
r2r modes MACHINE [--span I] [--v M_PER_S | --v-star V] [--T N] [--count K] [--format csv|json]

Mode shapes of span I (default 1) at transport speed v (default the machine's v0)
and tension T (default T_init), from the eigen-analysis of the model's own
discretised string (r2r_core::analysis::modal; web.d is the air damping). Shapes
are normalised to a largest modulus of 1 and given at every grid node, the fixed
ends included. CSV columns: x_m, mode<k>_re, mode<k>_im; JSON adds the
frequencies (hz, and the continuum theory's theory_hz) and eigenvalues.
";

#[allow(non_snake_case)]
fn cmd_modes(argv: &[String]) -> Result<String, CliError> {
    let a = Args::parse(argv, &["span", "v", "v-star", "T", "count"], MODES_HELP)?;
    let machine = a.machine()?;
    let T = a.f64_or("T", machine.parameters.T_init)?;
    let c = (T / machine.web.mass_per_length()).sqrt();
    let v = match a.str("v-star") {
        Some(_) => a.f64_or("v-star", 0.0)? * c,
        None => a.f64_or("v", machine.parameters.v0)?,
    };
    let p = span_at(&machine, &a, v, T)?;
    let count = a.usize_or("count", 3)?;
    let found = modes(&p, count).map_err(failed)?;
    let n = p.n;
    let mut columns = vec!["x_m".to_string()];
    for k in 1..=found.len() {
        columns.push(format!("mode{k}_re"));
        columns.push(format!("mode{k}_im"));
    }
    let rows: Vec<Vec<f64>> = (0..=n)
        .map(|j| {
            let mut r = vec![p.L * j as f64 / n as f64];
            for m in &found {
                // Interior node j is entry j - 1; the ends are fixed.
                let z = if j == 0 || j == n {
                    Default::default()
                } else {
                    m.shape[j - 1]
                };
                r.push(z.re);
                r.push(z.im);
            }
            r
        })
        .collect();
    let body = table(&columns, &rows, a.format);
    Ok(match a.format {
        Format::Csv => body,
        Format::Json => {
            let list = |f: &dyn Fn(usize) -> f64| {
                (0..found.len())
                    .map(|k| num(f(k), a.format))
                    .collect::<Vec<_>>()
                    .join(",")
            };
            format!(
                "{{\"v_m_s\":{},\"T_N\":{},\"v_star\":{},\"hz\":[{}],\"theory_hz\":[{}],\"eigenvalue_re\":[{}],\"eigenvalue_im\":[{}],\"shapes\":{}}}\n",
                num(v, a.format),
                num(T, a.format),
                num(p.v_star(), a.format),
                list(&|k| found[k].hz),
                list(&|k| p.continuum_omega(k + 1) / (2.0 * PI)),
                list(&|k| found[k].eigenvalue.re),
                list(&|k| found[k].eigenvalue.im),
                body.trim_end()
            )
        }
    })
}

const FREQUENCIES_HELP: &str = "\
r2r frequencies MACHINE [--span I] [--T N] [--count K] [--points P] [--v-star-max V]

The first K (default 3) natural frequencies of span I (default 1) at tension T
(default T_init) over P (default 20) speeds 0 <= v* <= V (default 0.95), from the
discrete modal analysis (f<k>_modal_Hz) and from the continuum theory
f_k = k*c/(2L)*(1 - v*^2) (f<k>_theory_Hz). Columns: v_star, v_m_s, then both
per mode.
";

#[allow(non_snake_case)]
fn cmd_frequencies(argv: &[String]) -> Result<String, CliError> {
    let a = Args::parse(
        argv,
        &["span", "T", "count", "points", "v-star-max"],
        FREQUENCIES_HELP,
    )?;
    let machine = a.machine()?;
    let T = a.f64_or("T", machine.parameters.T_init)?;
    let count = a.usize_or("count", 3)?;
    let points = a.usize_or("points", 20)?.max(1);
    let v_max = a.f64_or("v-star-max", 0.95)?;
    if !(0.0..1.0).contains(&v_max) {
        return Err(CliError::Usage(format!(
            "--v-star-max {v_max}: must be in [0, 1) (subcritical)"
        )));
    }
    let c = (T / machine.web.mass_per_length()).sqrt();
    let mut columns = vec!["v_star".to_string(), "v_m_s".to_string()];
    for k in 1..=count {
        columns.push(format!("f{k}_modal_Hz"));
        columns.push(format!("f{k}_theory_Hz"));
    }
    let mut rows = Vec::with_capacity(points);
    for j in 0..points {
        let v_star = if points == 1 {
            0.0
        } else {
            v_max * (j as f64 / (points - 1) as f64)
        };
        let p = span_at(&machine, &a, v_star * c, T)?;
        let found = modes(&p, count).map_err(failed)?;
        let mut r = vec![v_star, v_star * c];
        for k in 0..count {
            r.push(found.get(k).map_or(f64::NAN, |m| m.hz));
            r.push(p.continuum_omega(k + 1) / (2.0 * PI));
        }
        rows.push(r);
    }
    Ok(table(&columns, &rows, a.format))
}

const WICKERT_MOTE_HELP: &str = "\
r2r wickert-mote [--v-star V] [--modes K] [--a0 A] [--mode J] [--b0 B] [--t-end T] [--steps S]

The Wickert-Mote closed-form free response of the axially moving string in
dimensionless variables (x* = x/L, t* = t*c/L, w* = w/L), from
r2r_core::analysis::wickert_mote: speed v* (default 0.5), K modes (default 20),
initial displacement A*sin(J*pi*x*) (defaults 0.01, 1) and velocity
B*sin(pi*x*) (default 0), S steps (default 200) to t* = T (default 4). No machine
is needed. Columns: t_star, w_x0.25, w_x0.5, w_x0.75.
";

fn cmd_wickert_mote(argv: &[String]) -> Result<String, CliError> {
    let a = Args::parse(
        argv,
        &["v-star", "modes", "a0", "mode", "b0", "t-end", "steps"],
        WICKERT_MOTE_HELP,
    )?;
    if a.machine.is_some() {
        return Err(CliError::Usage(
            "wickert-mote is dimensionless and takes no machine".into(),
        ));
    }
    let v = a.f64_or("v-star", 0.5)?;
    let count = a.usize_or("modes", 20)?;
    let a0 = a.f64_or("a0", 0.01)?;
    let mode = a.usize_or("mode", 1)? as f64;
    let b0 = a.f64_or("b0", 0.0)?;
    let t_end = a.f64_or("t-end", 4.0)?;
    let steps = a.usize_or("steps", 200)?.max(1);
    let wm = WickertMote::new(
        v,
        count,
        |x| a0 * (mode * PI * x).sin(),
        |x| b0 * (PI * x).sin(),
    )
    .map_err(failed)?;
    let probes = [0.25, 0.5, 0.75];
    let columns: Vec<String> = std::iter::once("t_star".to_string())
        .chain(probes.iter().map(|x| format!("w_x{x}")))
        .collect();
    let rows: Vec<Vec<f64>> = (0..=steps)
        .map(|j| {
            let t = t_end * j as f64 / steps as f64;
            std::iter::once(t)
                .chain(probes.iter().map(|x| wm.displacement(*x, t)))
                .collect()
        })
        .collect();
    Ok(table(&columns, &rows, a.format))
}

const SIMULATE_HELP: &str = "\
r2r simulate MACHINE [--set NAME=VALUE ...] [--stop S] [--step H] [--tolerance R]

Runs the coupled model (r2r_core::simulation, as the FMU does) from t = 0 to S
(default 1 s) in communication steps H (default 0.001 s) at relative tolerance R
(default the machine's rtol), the inputs at their FMU.md start values, and
writes time and every FMU output at every communication point (Booleans as
0/1). A scenario is a TOML machine description plus --set of its parameters;
for inputs that vary in time use the run_core binary with an input table.
The run ends early, with a message on stderr, where the model ends it
(a winder at its core, a non-finite state).
";

fn cmd_simulate(argv: &[String]) -> Result<String, CliError> {
    let a = Args::parse(argv, &["stop", "step", "tolerance"], SIMULATE_HELP)?;
    let machine = a.machine()?;
    let stop = a.f64_or("stop", 1.0)?;
    let h = a.f64_or("step", 0.001)?;
    if !(h > 0.0 && stop >= 0.0) {
        return Err(CliError::Usage("--step must be > 0 and --stop >= 0".into()));
    }
    let rtol = a.f64_or("tolerance", machine.parameters.rtol)?;
    let vars = VariableTable::new(&machine);
    let mut sim = Simulation::new(machine, 0.0, rtol).map_err(failed)?;
    let mut columns = vec!["time".to_string()];
    columns.extend(vars.outputs().map(|v| v.name.clone()));
    let row = |t: f64, sim: &mut Simulation| -> Vec<f64> {
        let o = sim.outputs();
        std::iter::once(t)
            .chain(vars.outputs().map(|v| {
                vars.read_output(o, v.binding)
                    .map_or(f64::NAN, |x| x.to_f64())
            }))
            .collect()
    };
    // The last step ends on `stop` even where `stop` is no multiple of `h`
    // (round-off in the quotient is not a step of its own).
    let steps = (stop / h - 1e-9).ceil().max(0.0) as usize;
    let mut rows = vec![row(0.0, &mut sim)];
    for k in 1..=steps {
        // Communication points k*h, as an importer's grid (no drift).
        let target = (k as f64 * h).min(stop);
        let outcome = sim.do_step(target - sim.time()).map_err(failed)?;
        let t = sim.time();
        rows.push(row(t, &mut sim));
        if let StepOutcome::Discard(reason) = outcome {
            eprintln!(
                "r2r simulate: the run ended at t = {} s: {reason:?}",
                r2r_core::numbers::Short(t)
            );
            break;
        }
    }
    Ok(table(&columns, &rows, a.format))
}

const LINEARISE_HELP: &str = "\
r2r linearise MACHINE [--v M_PER_S] [--T N] [--what poles|A|B|C|D|bode]
                      [--input NAME] [--output NAME] [--omega-min W] [--omega-max W] [--points P]

The linearised open-loop plant (torque inputs) at steady running: every surface
speed v (default v0) and span 1's tension T (default T_init), from
r2r_core::analysis::linearize (exact derivatives). --what poles (default): the
eigenvalues of A (re, im, f_Hz = |im|/2pi). A, B, C, D: the matrix, one row per
line, columns named by the states' index, the inputs or the outputs (JSON: all
four with the signal names). bode: gain and phase from --input to --output
(default the first of each; names as in the FMU) at P (default 100) frequencies
log-spaced from W_min (default 0.1) to W_max (default 1000) rad/s.
";

#[allow(non_snake_case)]
fn cmd_linearise(argv: &[String]) -> Result<String, CliError> {
    let a = Args::parse(
        argv,
        &[
            "v",
            "T",
            "what",
            "input",
            "output",
            "omega-min",
            "omega-max",
            "points",
        ],
        LINEARISE_HELP,
    )?;
    let machine = a.machine()?;
    let op = OperatingPoint {
        v: a.f64_or("v", machine.parameters.v0)?,
        T: a.f64_or("T", machine.parameters.T_init)?,
    };
    let steady = steady_state(&machine, op).map_err(|errs| {
        let parts: Vec<String> = errs.iter().map(|e| e.to_string()).collect();
        CliError::Failed(format!(
            "no steady state at v = {} m/s, T = {} N: {} (give the operating point with --v and --T)",
            r2r_core::numbers::Short(op.v),
            r2r_core::numbers::Short(op.T),
            parts.join("; ")
        ))
    })?;
    let lin = linearize(&steady);
    let what = a.str("what").unwrap_or("poles");
    let matrix = |m: &nalgebra::DMatrix<f64>, cols: Vec<String>| {
        let rows: Vec<Vec<f64>> = m.row_iter().map(|r| r.iter().copied().collect()).collect();
        (cols, rows)
    };
    let states: Vec<String> = (0..lin.A.ncols()).map(|j| format!("x{j}")).collect();
    match what {
        "poles" => {
            let poles = lin
                .poles()
                .ok_or_else(|| CliError::Failed("the eigenvalues of A did not converge".into()))?;
            let rows: Vec<Vec<f64>> = poles
                .iter()
                .map(|p| vec![p.re, p.im, p.im.abs() / (2.0 * PI)])
                .collect();
            let cols = ["re", "im", "f_Hz"].map(String::from).to_vec();
            Ok(table(&cols, &rows, a.format))
        }
        "A" | "B" | "C" | "D" if a.format == Format::Csv => {
            let (cols, rows) = match what {
                "A" => matrix(&lin.A, states),
                "B" => matrix(&lin.B, lin.inputs.clone()),
                "C" => matrix(&lin.C, states),
                _ => matrix(&lin.D, lin.inputs.clone()),
            };
            Ok(table(&cols, &rows, a.format))
        }
        "A" | "B" | "C" | "D" => {
            let mat = |m: &nalgebra::DMatrix<f64>| {
                let rows: Vec<String> = m
                    .row_iter()
                    .map(|r| {
                        let c: Vec<String> = r.iter().map(|x| num(*x, a.format)).collect();
                        format!("[{}]", c.join(","))
                    })
                    .collect();
                format!("[{}]", rows.join(","))
            };
            let names = |v: &[String]| v.iter().map(|s| json_str(s)).collect::<Vec<_>>().join(",");
            Ok(format!(
                "{{\"inputs\":[{}],\"outputs\":[{}],\"A\":{},\"B\":{},\"C\":{},\"D\":{}}}\n",
                names(&lin.inputs),
                names(&lin.outputs),
                mat(&lin.A),
                mat(&lin.B),
                mat(&lin.C),
                mat(&lin.D)
            ))
        }
        "bode" => {
            let pick = |flag: &str, names: &[String]| -> Result<usize, CliError> {
                match a.str(flag) {
                    None => Ok(0),
                    Some(n) => names.iter().position(|s| s == n).ok_or_else(|| {
                        CliError::Usage(format!("--{flag} {n}: not one of {}", names.join(", ")))
                    }),
                }
            };
            let i = pick("input", &lin.inputs)?;
            let o = pick("output", &lin.outputs)?;
            let (w0, w1) = (a.f64_or("omega-min", 0.1)?, a.f64_or("omega-max", 1000.0)?);
            if !(w0 > 0.0 && w1 > w0) {
                return Err(CliError::Usage(
                    "--omega-min must be > 0 and below --omega-max".into(),
                ));
            }
            let points = a.usize_or("points", 100)?.max(2);
            let mut rows = Vec::with_capacity(points);
            for j in 0..points {
                let w = w0 * (w1 / w0).powf(j as f64 / (points - 1) as f64);
                let g = lin
                    .frequency_response(w)
                    .map_or(f64::NAN.into(), |g| g[(o, i)]);
                rows.push(vec![
                    w,
                    w / (2.0 * PI),
                    g.norm(),
                    20.0 * g.norm().log10(),
                    g.arg().to_degrees(),
                ]);
            }
            let cols = ["omega_rad_s", "f_Hz", "gain", "gain_dB", "phase_deg"]
                .map(String::from)
                .to_vec();
            Ok(table(&cols, &rows, a.format))
        }
        other => Err(CliError::Usage(format!(
            "--what {other}: must be poles, A, B, C, D or bode"
        ))),
    }
}

const SCHEMATIC_HELP: &str = "\
r2r schematic MACHINE [--set NAME=VALUE ...] [--format csv|json]

The SVG drawing of the line (r2r_interface::schematic): rolls to scale, spans with
their lengths, the direction of travel. Written as is (with --format json:
{\"svg\": \"...\"}).
";

fn cmd_schematic(argv: &[String]) -> Result<String, CliError> {
    let a = Args::parse(argv, &[], SCHEMATIC_HELP)?;
    let machine = a.machine()?;
    let svg = r2r_interface::schematic::svg(&machine);
    Ok(match a.format {
        Format::Csv => svg,
        Format::Json => format!("{{\"svg\":{}}}\n", json_str(&svg)),
    })
}
