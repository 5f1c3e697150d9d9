//! The three golden scenarios of tests/data/golden (an independent numpy/scipy
//! implementation of MODEL.md at tolerance 1e-10), run through the Rust core
//! directly: inputs applied per row as value + rate, every output column
//! compared at every communication point. Tensions, speeds, angles (and the
//! roll geometry) to 1e-6 of each signal's largest magnitude, displacements
//! and energies to 1e-4, booleans exactly.

use crate::data;

use data::golden_text;
use r2r_core::model::{InputValues, Outputs};
use r2r_core::simulation::{Simulation, StepOutcome};
use r2r_core::Machine;
use r2r_interface::{input_slot, Variable, VariableTable};

struct Table {
    header: Vec<String>,
    rows: Vec<Vec<f64>>,
}

fn read_csv(name: &str) -> Table {
    let text = golden_text(name);
    let mut lines = text.lines().filter(|l| !l.trim().is_empty());
    let header: Vec<String> = lines
        .next()
        .expect("header")
        .split(',')
        .map(|s| s.trim().to_string())
        .collect();
    let rows = lines
        .map(|l| {
            l.split(',')
                .map(|s| {
                    s.trim()
                        .parse::<f64>()
                        .unwrap_or_else(|e| panic!("{name}: {s}: {e}"))
                })
                .collect()
        })
        .collect();
    Table { header, rows }
}

/// The scalar fields and the flat `parameters` object of a scenario file
/// (the golden JSON files are flat: numbers, booleans and strings).
struct Scenario {
    parameters: Vec<(String, String)>,
    fields: Vec<(String, String)>,
}

impl Scenario {
    fn field(&self, key: &str) -> &str {
        &self
            .fields
            .iter()
            .find(|(k, _)| k == key)
            .unwrap_or_else(|| panic!("scenario field {key}"))
            .1
    }
    fn number(&self, key: &str) -> f64 {
        self.field(key).parse().expect(key)
    }
}

fn pairs(body: &str) -> Vec<(String, String)> {
    body.split(',')
        .filter_map(|kv| {
            let (k, v) = kv.split_once(':')?;
            Some((
                k.trim().trim_matches('"').to_string(),
                v.trim().trim_matches('"').to_string(),
            ))
        })
        .collect()
}

fn read_scenario(name: &str) -> Scenario {
    let text = golden_text(name);
    let open = text.find("\"parameters\"").expect("parameters");
    let start = open + text[open..].find('{').expect("{");
    let end = start + text[start..].find('}').expect("}");
    let parameters = pairs(&text[start + 1..end]);
    let rest = format!("{}{}", &text[1..open], &text[end + 1..text.len() - 1]);
    Scenario {
        parameters,
        fields: pairs(&rest),
    }
}

/// Sets one parameter by its FMU name on a machine description.
// Names resolve through the FMU's own variable table, so the core is
// driven exactly as the FMU maps its variables.
fn variable<'a>(table: &'a VariableTable, name: &str) -> &'a Variable {
    table
        .by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
}

fn output(table: &VariableTable, out: &Outputs, name: &str) -> f64 {
    table
        .read_output(out, variable(table, name).binding)
        .unwrap_or_else(|| panic!("{name} is not an output"))
        .to_f64()
}

fn set_input(table: &VariableTable, values: &mut InputValues, name: &str, x: f64) {
    *input_slot(values, variable(table, name).binding)
        .unwrap_or_else(|| panic!("{name} is not an input")) = x;
}

fn column_tolerance(name: &str) -> f64 {
    let field = name.rsplit_once('.').map(|(_, f)| f).unwrap_or(name);
    match field {
        "w_25" | "w_50" | "w_75" | "w_probe" | "w_50_rel" | "E" => 1e-4,
        "slack" => 0.0,
        _ => 1e-6,
    }
}

/// Runs scenario `stem` and returns the worst error of each column, relative
/// to its tolerance (pass: every value <= 1).
/// `extra`: parameters set after the scenario's own (the integrator).
fn run(stem: &str, extra: &[(&str, &str)]) -> Vec<(String, f64, f64)> {
    run_with_series(stem, extra).0
}

/// [`run`], and every column's value at every communication point.
type Series = Vec<Vec<f64>>;
fn run_with_series(stem: &str, extra: &[(&str, &str)]) -> (Vec<(String, f64, f64)>, Series) {
    let sc = read_scenario(&format!("{stem}.json"));
    let preset = sc
        .field("fmu")
        .trim_start_matches("r2r_")
        .trim_end_matches(".fmu")
        .to_string();
    let mut m = Machine::preset(&preset).expect("preset");
    let table = VariableTable::new(&m);
    let extra = extra.iter().map(|&(k, v)| (k, v));
    for (k, v) in sc.parameters.iter().map(|(k, v)| (&**k, &**v)).chain(extra) {
        table
            .set_parameter_text(&mut m, k, v)
            .unwrap_or_else(|e| panic!("{e}"));
    }
    let inputs = read_csv(sc.field("inputs"));
    let golden = read_csv(sc.field("outputs"));
    let rtol = sc.number("tolerance");
    let mut sim = Simulation::new(m.clone(), 0.0, rtol).expect("valid machine");
    let (nr, ns) = (m.rolls.len(), m.spans.len());

    let columns: Vec<(usize, String)> = golden
        .header
        .iter()
        .enumerate()
        .skip(1)
        .filter(|(_, h)| !h.starts_with("wickert_mote."))
        .map(|(i, h)| (i, h.clone()))
        .collect();
    let mut worst = vec![0.0f64; columns.len()];
    let mut series = Vec::new();
    let scale: Vec<f64> = columns
        .iter()
        .map(|(c, _)| golden.rows.iter().map(|r| r[*c].abs()).fold(0.0, f64::max))
        .collect();

    for (row, g) in golden.rows.iter().enumerate() {
        let t = g[0];
        assert!(
            (sim.time() - t).abs() <= 1e-12 * t.abs().max(1.0),
            "{stem}: time {} vs golden {t}",
            sim.time()
        );
        let out = sim.outputs().clone();
        series.push(vec![0.0; columns.len()]);
        for (ci, (c, name)) in columns.iter().enumerate() {
            let ours = output(&table, &out, name);
            series[row][ci] = ours;
            let err = (ours - g[*c]).abs();
            let tol = column_tolerance(name) * scale[ci];
            let rel = if tol > 0.0 {
                err / tol
            } else if err == 0.0 {
                0.0
            } else {
                f64::INFINITY
            };
            if rel > worst[ci] && rel > 1.0 {
                eprintln!("{stem} t={t} {name}: ours {ours:e} golden {:e}", g[*c]);
            }
            worst[ci] = worst[ci].max(rel);
        }
        let Some(next) = golden.rows.get(row + 1).map(|r| r[0]) else {
            break;
        };
        let mut value = InputValues::zeros(nr, ns);
        let mut rate = InputValues::zeros(nr, ns);
        value.v_ref = m.parameters.v0;
        let inp = &inputs.rows[row];
        assert!((inp[0] - t).abs() <= 1e-12 * t.abs().max(1.0), "input time");
        for (i, h) in inputs.header.iter().enumerate().skip(1) {
            match h.strip_suffix(":rate") {
                Some(base) => set_input(&table, &mut rate, base, inp[i]),
                None => set_input(&table, &mut value, h, inp[i]),
            }
        }
        sim.set_inputs(value, rate).expect("inputs of this machine");
        let outcome = sim.do_step(next - sim.time()).expect("step");
        assert!(
            !matches!(outcome, StepOutcome::Discard(_)),
            "{stem}: run ended at {}",
            sim.time()
        );
    }
    let errors = columns
        .into_iter()
        .zip(worst)
        .zip(scale)
        .map(|(((_, n), w), s)| (n, w, s))
        .collect();
    (errors, series)
}

fn check(stem: &str) {
    check_with(stem, &[]);
}

fn check_with(stem: &str, extra: &[(&str, &str)]) {
    let result = run(stem, extra);
    for (name, w, s) in &result {
        eprintln!(
            "{stem} {extra:?} {name}: worst error {w:.3e} of tolerance (max |signal| {s:.4e})"
        );
    }
    let failed: Vec<_> = result.iter().filter(|(_, w, _)| *w > 1.0).collect();
    assert!(
        failed.is_empty(),
        "{stem}: columns out of tolerance: {failed:?}"
    );
}

#[test]
fn g1_one_span_ramp() {
    check("g1_one_span_ramp");
}

#[test]
fn g2_uflex_torques() {
    check("g2_uflex_torques");
}

#[test]
fn g3_prescribed_wm() {
    check("g3_prescribed_wm");
}

/// The same three with Verner 6(5) (`integrator = 2`).
#[test]
fn golden_runs_with_verner() {
    for stem in ["g1_one_span_ramp", "g2_uflex_torques", "g3_prescribed_wm"] {
        check_with(stem, &[("integrator", "2")]);
    }
}

/// The golden scenarios on the grid at n = 50..400 and on the modal string
/// at K = 4..32, against the modal string at K = 96 (docs/PERFORMANCE.md
/// "The modal string against the grid"): the worst displacement or energy
/// column's largest difference relative to its largest magnitude. Prints;
/// run with `cargo test --test integration golden:: -- --ignored --nocapture`.
#[test]
#[ignore]
fn golden_scenarios_grid_and_modal_side_by_side() {
    for stem in ["g1_one_span_ramp", "g2_uflex_torques", "g3_prescribed_wm"] {
        let (names, reference) = {
            let (e, s) = run_with_series(stem, &[("string_model", "1"), ("K", "96")]);
            (e.into_iter().map(|x| x.0).collect::<Vec<_>>(), s)
        };
        let strings = names
            .iter()
            .enumerate()
            .filter(|(_, n)| column_tolerance(n) == 1e-4)
            .map(|(i, _)| i)
            .collect::<Vec<_>>();
        let error = |s: &Series| {
            strings
                .iter()
                .map(|&c| {
                    let peak = reference.iter().map(|r| r[c].abs()).fold(0.0, f64::max);
                    let d = s.iter().zip(&reference).map(|(a, r)| (a[c] - r[c]).abs());
                    d.fold(0.0, f64::max) / peak
                })
                .fold(0.0, f64::max)
        };
        let mut line = format!("{stem}:");
        for n in ["50", "100", "200", "400"] {
            let (_, s) = run_with_series(stem, &[("n", n)]);
            line += &format!(" grid n = {n} {:.2e};", error(&s));
        }
        for k in ["4", "8", "16", "32"] {
            let (_, s) = run_with_series(stem, &[("string_model", "1"), ("K", k)]);
            line += &format!(" modal K = {k} {:.2e};", error(&s));
        }
        eprintln!("{line}");
    }
}
