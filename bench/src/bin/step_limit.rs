//! Which states hold RK4(3)'s step on the benchmark scenario
//! (src/scenario.rs: uflex, speed ramp, `b0 = 0.1` on span 1, rtol
//! 1e-6, 1 ms communication steps): the same RK4(3) pair, max norm and
//! controller as `solver::Rk43`, written out here so that every accepted step
//! can report the state whose weighted error is the largest. A measurement
//! for docs/PERFORMANCE.md, not a test:
//!
//!     cargo run --release -p r2r-bench --bin step_limit -- 50
//!
//! Prints the accepted and rejected steps (equal to the benchmark's), the
//! kind of the limiting state, its node index along the string and its span,
//! and a histogram of the step sizes.
use r2r_bench::scenario;

use r2r_core::model::{InputRamp, InputValues, Model};
use r2r_core::solver::System;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let n: i64 = args.first().and_then(|a| a.parse().ok()).unwrap_or(50);
    let rtol = 1e-6;
    let machine = scenario::machine("uflex", Some(n)).expect("preset");
    let (nr, ns) = (machine.rolls.len(), machine.spans.len());
    let mut model = Model::new(machine).expect("valid preset");
    let len = model.state_len();
    let mut y = vec![0.0; len];
    model.initial_state(&mut y);
    let atol = model.abs_tolerances(rtol);
    let kinds = model.layout().kinds();
    let lay = model.layout().clone();
    // Position of a string state in its span: node index j.
    let mut node = vec![usize::MAX; len];
    for b in &lay.strings {
        for j in 1..lay.n {
            node[b.w + j - 1] = j;
            node[b.wdot + j - 1] = j;
        }
    }
    let mut tally_kind = std::collections::BTreeMap::<String, usize>::new();
    let mut tally_node = vec![0usize; lay.n + 1];
    let mut tally_span = vec![0usize; lay.spans];
    let mut span_of = vec![usize::MAX; len];
    for (i, b) in lay.strings.iter().enumerate() {
        for j in 1..lay.n {
            span_of[b.w + j - 1] = i;
            span_of[b.wdot + j - 1] = i;
        }
    }
    let (mut k1, mut k2, mut k3, mut k4, mut k5) = (
        vec![0.0; len],
        vec![0.0; len],
        vec![0.0; len],
        vec![0.0; len],
        vec![0.0; len],
    );
    let (mut st, mut yn) = (vec![0.0; len], vec![0.0; len]);
    let mut t = 0.0;
    let mut h: f64 = 1e-5;
    let (mut acc, mut rej) = (0, 0);
    let mut err_old: f64 = 1e-4;
    let mut hist = vec![0usize; 12];
    for k in 0..5000 {
        let tc = k as f64 * 1e-3;
        let mut value = InputValues::zeros(nr, ns);
        let mut rate = InputValues::zeros(nr, ns);
        (value.v_ref, rate.v_ref) = scenario::v_ref(tc);
        model
            .set_inputs(InputRamp {
                t0: tc,
                value,
                rate,
            })
            .expect("inputs of this machine");
        let t_stop = tc + 1e-3;
        model.rhs(t, &y, &mut k1);
        while t < t_stop {
            let room = t_stop - t;
            let reach = h >= room * (1.0 - 1e-12);
            let hh = if reach { room } else { h };
            let half = 0.5 * hh;
            for i in 0..len {
                st[i] = y[i] + half * k1[i];
            }
            model.rhs(t + half, &st, &mut k2);
            for i in 0..len {
                st[i] = y[i] + half * k2[i];
            }
            model.rhs(t + half, &st, &mut k3);
            for i in 0..len {
                st[i] = y[i] + hh * k3[i];
            }
            model.rhs(t + hh, &st, &mut k4);
            for i in 0..len {
                yn[i] = y[i] + hh / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
            }
            model.rhs(t + hh, &yn, &mut k5);
            let mut worst = 0.0f64;
            let mut arg = 0;
            for i in 0..len {
                let sc = atol[i] + rtol * y[i].abs().max(yn[i].abs());
                let r = (hh / 6.0 * (k4[i] - k5[i]) / sc).abs();
                if r > worst {
                    worst = r;
                    arg = i;
                }
            }
            let expo = 1.0 / 4.0 - 0.75 * 0.04;
            if worst <= 1.0 {
                if !reach {
                    let key = format!("{:?}", kinds[arg]);
                    *tally_kind.entry(key).or_default() += 1;
                    if node[arg] != usize::MAX {
                        tally_node[node[arg]] += 1;
                        tally_span[span_of[arg]] += 1;
                    }
                    let b = ((hh / 1e-5).log2().max(0.0) as usize).min(11);
                    hist[b] += 1;
                }
                y.copy_from_slice(&yn);
                std::mem::swap(&mut k1, &mut k5);
                t = if reach { t_stop } else { t + hh };
                acc += 1;
                let fac = (worst.max(1e-300).powf(expo) / err_old.powf(0.04) / 0.9).clamp(0.1, 5.0);
                let hn = hh / fac;
                h = if reach { hn.max(h) } else { hn };
                err_old = worst.max(1e-4);
            } else {
                rej += 1;
                h = hh / (worst.powf(expo) / 0.9).min(5.0);
            }
        }
    }
    println!("n {n}: accepted {acc} rejected {rej}");
    println!("arg-max state kind of steps not cut by the stop time: {tally_kind:?}");
    println!("by node j: {:?}", tally_node);
    println!("by span: {tally_span:?}");
    println!("step histogram (log2 of h/1e-5 s): {hist:?}");
}
