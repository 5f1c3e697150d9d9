//! The linearised plant of a machine at an operating point
//! (`analysis::linearize`, derivation in docs/linearisation.md):
//!
//!     cargo run --release --example linearise -- [preset] [v m/s] [T N] [n] [out dir]
//!
//! defaults `one_span 1.0 30.0 50 target/linearise`. Writes `A.csv`,
//! `B.csv`, `C.csv`, `D.csv` (with the input/output names as headers),
//! `poles.csv` (re, im, frequency in Hz, damping ratio) and `bode.csv`
//! (frequency, then magnitude and phase of every motor torque to every span
//! tension and mid-span displacement); then `scripts/plot_bode.py` draws
//! `bode.png` when a Python with matplotlib is found (`.venv/bin/python`,
//! else `python3`).

use r2r_core::analysis::linearize::{linearize, steady_state, OperatingPoint};
use r2r_core::Machine;
use std::fmt::Write as _;
use std::path::PathBuf;

fn matrix_csv(m: &nalgebra::DMatrix<f64>, cols: &[String], rows: &[String]) -> String {
    let mut s = String::from("row");
    for c in cols {
        let _ = write!(s, ",{c}");
    }
    s.push('\n');
    for i in 0..m.nrows() {
        s.push_str(&rows[i]);
        for j in 0..m.ncols() {
            let _ = write!(s, ",{:e}", m[(i, j)]);
        }
        s.push('\n');
    }
    s
}

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let preset = args.first().map_or("one_span", String::as_str);
    let num = |i: usize, default: f64| -> Result<f64, String> {
        args.get(i).map_or(Ok(default), |a| {
            a.parse()
                .map_err(|_| format!("argument {}: '{a}' is not a number", i + 1))
        })
    };
    let (v, t, n) = (num(1, 1.0)?, num(2, 30.0)?, num(3, 50.0)? as i64);
    let dir = PathBuf::from(args.get(4).map_or("target/linearise", String::as_str));
    let mut machine = Machine::preset(preset)
        .ok_or_else(|| format!("no preset '{preset}' (one_span, two_span, uflex)"))?;
    machine.parameters.n = n;
    let steady =
        steady_state(&machine, OperatingPoint { v, T: t }).map_err(|e| format!("{e:?}"))?;
    let lin = linearize(&steady);
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let write = |name: &str, text: String| {
        let path = dir.join(name);
        std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))
    };
    let states: Vec<String> = (0..lin.A.nrows()).map(|j| format!("x{j}")).collect();
    write("A.csv", matrix_csv(&lin.A, &states, &states))?;
    write("B.csv", matrix_csv(&lin.B, &lin.inputs, &states))?;
    write("C.csv", matrix_csv(&lin.C, &states, &lin.outputs))?;
    write("D.csv", matrix_csv(&lin.D, &lin.inputs, &lin.outputs))?;

    let mut poles = lin
        .poles()
        .ok_or("the eigenvalue iteration did not converge")?;
    poles.sort_by(|a, b| {
        a.im.abs()
            .total_cmp(&b.im.abs())
            .then(a.re.total_cmp(&b.re))
    });
    let mut s = String::from("re,im,f_hz,damping_ratio\n");
    for p in &poles {
        let zeta = if p.norm() > 0.0 {
            -p.re / p.norm()
        } else {
            0.0
        };
        let _ = writeln!(
            s,
            "{:e},{:e},{:e},{:e}",
            p.re,
            p.im,
            p.im.abs() / (2.0 * std::f64::consts::PI),
            zeta
        );
    }
    write("poles.csv", s)?;

    // Every motor torque to every span tension and mid-span displacement.
    let pairs: Vec<(usize, usize)> = lin
        .inputs
        .iter()
        .enumerate()
        .filter(|(_, name)| name.ends_with(".tau"))
        .flat_map(|(k, _)| {
            lin.outputs
                .iter()
                .enumerate()
                .filter(|(_, o)| o.ends_with(".T") || o.ends_with(".w_50_rel"))
                .map(move |(i, _)| (i, k))
        })
        .collect();
    let mut s = String::from("f_hz");
    for &(i, k) in &pairs {
        let _ = write!(
            s,
            ",|{0}/{1}|,arg({0}/{1})_deg",
            lin.outputs[i], lin.inputs[k]
        );
    }
    s.push('\n');
    let points = 241;
    for p in 0..points {
        let f = 10f64.powf(-1.0 + 4.0 * p as f64 / (points - 1) as f64);
        let Some(g) = lin.frequency_response(2.0 * std::f64::consts::PI * f) else {
            continue;
        };
        let _ = write!(s, "{f:e}");
        for &(i, k) in &pairs {
            let _ = write!(
                s,
                ",{:e},{:e}",
                g[(i, k)].norm(),
                g[(i, k)].arg().to_degrees()
            );
        }
        s.push('\n');
    }
    write("bode.csv", s)?;
    println!(
        "{preset} at v = {v} m/s, T = {t} N, n = {n}: {} states, {} inputs, {} outputs; slowest oscillating pole {:.3} Hz; written to {}",
        lin.A.nrows(),
        lin.inputs.len(),
        lin.outputs.len(),
        poles.iter().find(|p| p.im.abs() > 1e-6).map_or(0.0, |p| p.im.abs() / (2.0 * std::f64::consts::PI)),
        dir.display()
    );

    let script = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scripts/plot_bode.py");
    let venv = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(".venv/bin/python");
    let python = if venv.exists() {
        venv
    } else {
        PathBuf::from("python3")
    };
    match std::process::Command::new(&python)
        .arg(&script)
        .arg(dir.join("bode.csv"))
        .arg(dir.join("bode.png"))
        .status()
    {
        Ok(st) if st.success() => println!("Bode plot: {}", dir.join("bode.png").display()),
        Ok(st) => eprintln!("plot_bode.py failed ({st}); the CSV files are written"),
        Err(e) => eprintln!("no Python to draw the plot ({e}); the CSV files are written"),
    }
    Ok(())
}
