//! The `r2r` binary (src/bin/r2r): its output parses, its numbers are the
//! library's, and bad input gives a clear message and exit code.

use r2r_core::analysis::modal::{modes, SpanParameters};
use r2r_core::numbers::repr;
use r2r_core::Machine;
use std::process::{Command, Output};

fn r2r(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_r2r"))
        .args(args)
        .output()
        .expect("run r2r")
}

fn stdout(args: &[&str]) -> String {
    let out = r2r(args);
    assert!(
        out.status.success(),
        "r2r {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("utf-8")
}

/// Header and rows of a CSV of numbers, each written as `numbers::repr`
/// writes it (the shortest text that reads back, laid out for people).
fn csv(text: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = text.lines();
    let header = lines
        .next()
        .expect("header")
        .split(',')
        .map(String::from)
        .collect::<Vec<_>>();
    let rows = lines
        .map(|l| {
            let r: Vec<f64> = l
                .split(',')
                .map(|c| {
                    let x: f64 = c.parse().expect(c);
                    assert_eq!(c, repr(x), "a cell as people read it");
                    x
                })
                .collect();
            assert_eq!(r.len(), header.len(), "{l}");
            r
        })
        .collect();
    (header, rows)
}

fn column(h: &[String], name: &str) -> usize {
    h.iter().position(|c| c == name).expect(name)
}

#[allow(non_snake_case)]
fn span_1(m: &Machine, v: f64, T: f64) -> SpanParameters {
    SpanParameters {
        v,
        T,
        m: m.web.mass_per_length(),
        L: m.spans[0].L,
        n: m.parameters.n as usize,
        d: m.web.d,
    }
}

#[test]
fn frequencies_are_the_libraries_modal_analysis_and_theory() {
    // Perturbed from the preset: another grid and tension.
    let text = stdout(&[
        "frequencies",
        "one_span",
        "--set",
        "n=24",
        "--T",
        "150",
        "--points",
        "4",
        "--count",
        "2",
    ]);
    let (h, rows) = csv(&text);
    assert_eq!(rows.len(), 4);
    let mut m = Machine::preset("one_span").unwrap();
    m.parameters.n = 24;
    let c = (150.0 / m.web.mass_per_length()).sqrt();
    for r in &rows {
        let v_star = r[column(&h, "v_star")];
        let p = span_1(&m, v_star * c, 150.0);
        let lib = modes(&p, 2).unwrap();
        // Printed in the shortest exact form: equal to the last bit, but
        // v = v* c may round differently in the binary; allow 1e-12.
        for k in 0..2 {
            let got = r[column(&h, &format!("f{}_modal_Hz", k + 1))];
            assert!(
                (got - lib[k].hz).abs() <= 1e-12 * lib[k].hz,
                "{got} vs {}",
                lib[k].hz
            );
            let theory = r[column(&h, &format!("f{}_theory_Hz", k + 1))];
            assert!(
                (theory - p.continuum_omega(k + 1) / std::f64::consts::TAU).abs() <= 1e-12 * theory
            );
            // The discrete string is close to the continuum at n = 24 for
            // v* <= 0.8 (measured: within 0.54 % for both modes; at v* = 0.95
            // the second mode is 2 % off, the grid's dispersion).
            if v_star <= 0.8 {
                assert!(
                    (got - theory).abs() < 0.01 * theory,
                    "v* = {v_star}: {got} vs {theory}"
                );
            }
        }
    }
    assert_eq!(rows.last().unwrap()[column(&h, "v_star")], 0.95);
}

#[test]
fn numbers_read_as_people_write_them() {
    // Issue 16 saw `5.208465766639872e2` and `0e0`.
    let text = stdout(&[
        "simulate", "one_span", "--set", "n=8", "--stop", "0.002", "--step", "0.001",
    ]);
    let first = text.lines().nth(1).expect("a row");
    assert!(first.starts_with("0,30,0,"), "{first}");
    assert_eq!(
        text.lines().nth(2).and_then(|l| l.split(',').next()),
        Some("0.001")
    );
    let json = stdout(&["modes", "one_span", "--count", "1", "--format", "json"]);
    assert!(
        json.starts_with("{\"v_m_s\":0,\"T_N\":30,\"v_star\":0,"),
        "{json}"
    );
}

#[test]
fn modes_json_parses_and_matches_the_library() {
    let text = stdout(&[
        "modes", "two_span", "--span", "2", "--v", "3", "--T", "90", "--format", "json",
    ]);
    let j: serde_json::Value = serde_json::from_str(&text).expect("JSON");
    let m = Machine::preset("two_span").unwrap();
    let p = SpanParameters {
        L: m.spans[1].L,
        ..span_1(&m, 3.0, 90.0)
    };
    let lib = modes(&p, 3).unwrap();
    let hz: Vec<f64> = j["hz"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert_eq!(hz.len(), 3);
    for (a, b) in hz.iter().zip(&lib) {
        assert_eq!(*a, b.hz);
    }
    let rows = j["shapes"]["rows"].as_array().unwrap();
    assert_eq!(rows.len(), p.n + 1, "every node, the ends included");
    // Fixed ends; the largest modulus of each shape is 1.
    assert_eq!(rows[0][1].as_f64(), Some(0.0));
    let max1 = rows
        .iter()
        .map(|r| r[1].as_f64().unwrap().hypot(r[2].as_f64().unwrap()))
        .fold(0.0, f64::max);
    assert!((max1 - 1.0).abs() < 1e-12, "{max1}");
}

#[test]
fn bad_machines_and_arguments_give_clear_errors_and_exit_codes() {
    let out = r2r(&["modes", "no_such_machine.toml"]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("no_such_machine.toml") && err.contains("not a preset"),
        "{err}"
    );

    let out = r2r(&["frequencies", "one_span", "--set", "span[1].L=-1"]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("span[1].L"), "{err}");

    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.toml");
    std::fs::write(&bad, "name = \"x\"\n[web]\nE = \"stiff\"\n").unwrap();
    let out = r2r(&["schematic", bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("bad.toml"));

    let out = r2r(&["modes", "one_span", "--speed", "3"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--speed"));
    let out = r2r(&["modes", "one_span", "--span", "7"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--span 7"));
    assert_eq!(r2r(&["fly"]).status.code(), Some(2));
}

#[test]
fn every_command_has_help() {
    let top = stdout(&["--help"]);
    for cmd in [
        "modes",
        "frequencies",
        "wickert-mote",
        "simulate",
        "linearise",
        "schematic",
    ] {
        assert!(top.contains(cmd), "{cmd}");
        let help = stdout(&[cmd, "--help"]);
        assert!(help.starts_with(&format!("r2r {cmd}")), "{help}");
    }
}

#[test]
fn schematic_is_the_librarys_svg() {
    let m = Machine::preset("uflex").unwrap();
    assert_eq!(
        stdout(&["schematic", "uflex"]),
        r2r_interface::schematic::svg(&m)
    );
}

#[test]
fn simulate_writes_every_output_at_every_communication_point() {
    let text = stdout(&[
        "simulate", "one_span", "--set", "n=8", "--stop", "0.02", "--step", "0.005",
    ]);
    let (h, rows) = csv(&text);
    assert_eq!(h[0], "time");
    let times: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    assert_eq!(times, vec![0.0, 0.005, 0.01, 0.015, 0.02]);
    // The same run through the library.
    let mut m = Machine::preset("one_span").unwrap();
    m.parameters.n = 8;
    let rtol = m.parameters.rtol;
    let mut sim = r2r_core::simulation::Simulation::new(m, 0.0, rtol).unwrap();
    for k in 1..=4 {
        sim.do_step(k as f64 * 0.005 - sim.time()).unwrap();
    }
    let t = sim.outputs().spans[0].T;
    let got = rows[4][column(&h, "span[1].T")];
    assert_eq!(got, t);
    // A stop time that is no multiple of the step ends on the stop time.
    let (_, rows) = csv(&stdout(&[
        "simulate", "one_span", "--set", "n=8", "--stop", "0.012", "--step", "0.005",
    ]));
    let times: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    assert_eq!(times, vec![0.0, 0.005, 0.01, 0.012]);
}

#[test]
fn linearise_gives_one_pole_per_state_and_a_bode_table() {
    let (h, poles) = csv(&stdout(&[
        "linearise",
        "one_span",
        "--set",
        "n=6",
        "--v",
        "5",
        "--T",
        "40",
    ]));
    assert_eq!(h, ["re", "im", "f_Hz"]);
    let m = {
        let mut m = Machine::preset("one_span").unwrap();
        m.parameters.n = 6;
        m
    };
    let model = r2r_core::model::Model::new(m).unwrap();
    assert_eq!(poles.len(), model.state_len());
    let (h, bode) = csv(&stdout(&[
        "linearise",
        "one_span",
        "--set",
        "n=6",
        "--v",
        "5",
        "--T",
        "40",
        "--what",
        "bode",
        "--points",
        "5",
    ]));
    assert_eq!(bode.len(), 5);
    assert!(bode.iter().all(|r| r[column(&h, "gain")].is_finite()));
    assert!((bode[4][0] - 1000.0).abs() < 1e-9);
}

#[test]
fn wickert_mote_starts_from_the_initial_shape() {
    let (h, rows) = csv(&stdout(&[
        "wickert-mote",
        "--v-star",
        "0.3",
        "--steps",
        "4",
    ]));
    assert_eq!(h, ["t_star", "w_x0.25", "w_x0.5", "w_x0.75"]);
    // a(x) = 0.01 sin(pi x): the modal sum reproduces it at t* = 0
    // (measured error 1.8e-8 with 20 modes).
    assert!((rows[0][2] - 0.01).abs() < 1e-6, "{}", rows[0][2]);
    assert_eq!(rows.len(), 5);
}
