//! The Wickert-Mote solution against the independent implementation's
//! `wickert_mote.*` columns of tests/data/golden/g3_prescribed_wm.csv
//! (one_span, prescribed transport at v* = 0.5, b0 = 0.01c, a0 = 0;
//! dimensionless w/L; L = 1 m there).

use crate::data::golden_text as golden;
use r2r_core::analysis::{DimensionalWickertMote, WickertMote};
use r2r_core::Machine;

/// The number after `"key":` in the (flat) scenario json.
fn json_number(text: &str, key: &str) -> f64 {
    let at = text
        .find(&format!("\"{key}\""))
        .unwrap_or_else(|| panic!("{key}"));
    let rest = &text[at + key.len() + 2..];
    let rest = rest.trim_start().trim_start_matches(':').trim_start();
    let end = rest
        .find(|ch: char| !(ch.is_ascii_digit() || "+-.eE".contains(ch)))
        .unwrap_or(rest.len());
    rest[..end].parse().unwrap_or_else(|e| panic!("{key}: {e}"))
}

struct Table {
    header: Vec<String>,
    rows: Vec<Vec<f64>>,
}

fn csv(name: &str) -> Table {
    let text = golden(name);
    let mut lines = text.lines();
    let header = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_string)
        .collect();
    let rows = lines
        .filter(|l| !l.trim().is_empty())
        .map(|l| l.split(',').map(|z| z.parse().unwrap()).collect())
        .collect();
    Table { header, rows }
}

impl Table {
    fn column(&self, name: &str) -> Vec<f64> {
        let j = self.header.iter().position(|h| h == name).unwrap();
        self.rows.iter().map(|r| r[j]).collect()
    }
}

/// The golden scenario: one_span at v* = v0/c, b(x) = (b0/c) exp(x) sin(pi x).
struct Scenario {
    c: f64,
    length: f64,
    tension: f64,
    m: f64,
    v0: f64,
    b0: f64,
    table: Table,
}

fn scenario() -> Scenario {
    let machine = Machine::preset("one_span").unwrap();
    let m = machine.web.mass_per_length();
    let tension = machine.parameters.T_init;
    let c = (tension / m).sqrt();
    let json = golden("g3_prescribed_wm.json");
    let v0 = json_number(&json, "v0");
    let b0 = json_number(&json, "span[1].b0");
    // the scenario is the seed's: v* = 0.5, b0 = 0.01*c
    assert!((v0 / c - 0.5).abs() < 1e-9 && (b0 / c - 0.01).abs() < 1e-9);
    Scenario {
        c,
        length: machine.spans[0].L,
        tension,
        m,
        v0,
        b0,
        table: csv("g3_prescribed_wm.csv"),
    }
}

const PROBES: [(f64, &str); 3] = [
    (0.25, "wickert_mote.w_25"),
    (0.5, "wickert_mote.w_50"),
    (0.75, "wickert_mote.w_75"),
];

/// Largest |solution(x, t) - golden| over the three probes, and the golden peak.
fn compare(s: &Scenario, solution: impl Fn(f64, f64) -> f64) -> (f64, f64) {
    let time = s.table.column("time");
    let (mut worst, mut peak) = (0.0f64, 0.0f64);
    for (x, col) in PROBES {
        for (t, e) in time.iter().zip(s.table.column(col)) {
            worst = worst.max((solution(x, *t) - e).abs());
            peak = peak.max(e.abs());
        }
    }
    (worst, peak)
}

fn dimensionless(s: &Scenario, modes: usize) -> WickertMote {
    let b = s.b0 / s.c;
    WickertMote::new(
        s.v0 / s.c,
        modes,
        |_| 0.0,
        |x| b * x.exp() * (std::f64::consts::PI * x).sin(),
    )
    .unwrap()
}

#[test]
fn matches_the_golden_columns_to_round_off_with_150_modes() {
    // The independent implementation sums 150 modes: with the same number
    // the two agree to round-off, which also pins down the scaling
    // (w/L, t*c/L, b* = b/c).
    let s = scenario();
    let wm = dimensionless(&s, 150);
    let (worst, peak) = compare(&s, |x, t| wm.displacement(x, t * s.c / s.length));
    println!(
        "150 modes: max error {:.2e} of peak {peak:.3e}",
        worst / peak
    );
    assert!(peak > 5e-3);
    // measured 6.3e-15 of the peak
    assert!(worst < 2e-14 * peak, "{worst:e}");
}

#[test]
fn fifty_modes_truncate_the_series_by_less_than_1e_4() {
    let s = scenario();
    let wm = dimensionless(&s, 50);
    let (worst, peak) = compare(&s, |x, t| wm.displacement(x, t * s.c / s.length));
    println!("50 modes: max error {:.2e} of peak", worst / peak);
    // measured 7.4e-5 of the peak
    assert!(worst < 1e-4 * peak, "{worst:e}");
}

#[test]
fn dimensional_wrapper_agrees() {
    // SI: a in m, b in m/s, x in m, t in s; w in m (= w/L since L = 1 m,
    // scaled by L below to stay general).
    let s = scenario();
    let (b0, length) = (s.b0, s.length);
    let wm = DimensionalWickertMote::new(
        s.v0,
        s.tension,
        s.m,
        length,
        150,
        |_| 0.0,
        |x| b0 * (x / length).exp() * (std::f64::consts::PI * x / length).sin(),
    )
    .unwrap();
    assert!((wm.c - s.c).abs() < 1e-12 * s.c);
    let (worst, peak) = compare(&s, |x, t| wm.displacement(x * length, t) / length);
    println!("dimensional: max error {:.2e} of peak", worst / peak);
    // measured 6.3e-15 of the peak, as the dimensionless solution
    assert!(worst < 2e-14 * peak, "{worst:e}");
    // the velocity at t = 0 is the initial b(x) in m/s (the series of a
    // velocity that does not vanish in slope at the ends converges slowly)
    for x in [0.25f64, 0.5, 0.75] {
        let b = b0 * x.exp() * (std::f64::consts::PI * x).sin();
        let err = (wm.velocity(x * length, 0.0) - b).abs() / b0;
        println!("x={x}: w_t(x, 0) error {err:.2e} of b0");
        assert!(err < 1e-4, "x={x}: {err:e}");
    }
}
