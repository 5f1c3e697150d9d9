//! FMI 3.0 derivatives over the array variables (`span[i].w`,
//! `span[i].wdot`): the directional derivative against central finite
//! differences and against the scalar call, the adjoint as its transpose,
//! the output derivatives against differences in time, the refusals of
//! wrong sizes and of arrays that are no known or no unknown; and the
//! core's messages naming FMI 3.0's functions.

use crate::fmi3_support;

use fmi3_support::{Fmu3, ERROR, OK};
use r2r_core::machine::Machine;
use r2r_interface::fmi3::{ArrayKind, Fmi3Layout};

/// fmi3GetDirectionalDerivative with `n_sens` sensitivities.
fn directional(
    f: &Fmu3,
    unknowns: &[u32],
    knowns: &[u32],
    seed: &[f64],
    n_sens: usize,
) -> (i32, Vec<f64>) {
    let mut out = vec![0.0; n_sens];
    // SAFETY: sized buffers.
    let s = unsafe {
        r2r_fmi3::fmi3GetDirectionalDerivative(
            f.c,
            unknowns.as_ptr(),
            unknowns.len(),
            knowns.as_ptr(),
            knowns.len(),
            seed.as_ptr(),
            seed.len(),
            out.as_mut_ptr(),
            out.len(),
        )
    };
    (s as i32, out)
}

/// fmi3GetAdjointDerivative with `n_sens` sensitivities.
fn adjoint(
    f: &Fmu3,
    unknowns: &[u32],
    knowns: &[u32],
    seed: &[f64],
    n_sens: usize,
) -> (i32, Vec<f64>) {
    let mut out = vec![0.0; n_sens];
    // SAFETY: sized buffers.
    let s = unsafe {
        r2r_fmi3::fmi3GetAdjointDerivative(
            f.c,
            unknowns.as_ptr(),
            unknowns.len(),
            knowns.as_ptr(),
            knowns.len(),
            seed.as_ptr(),
            seed.len(),
            out.as_mut_ptr(),
            out.len(),
        )
    };
    (s as i32, out)
}

/// The value reference of span `span`'s array `kind`.
fn array(layout: &Fmi3Layout, span: usize, kind: ArrayKind) -> u32 {
    layout
        .arrays
        .iter()
        .find(|a| a.span == span && a.kind == kind)
        .map(|a| a.vr)
        .expect("array")
}

/// Model Exchange, two_span with its first string moved: the derivative
/// of `span[1].w`, `span[1].wdot`, a tension and a state derivative with
/// respect to string, roll and input knowns equals central differences
/// of fmi3GetFloat64 (the arrays are linear in the states: to rounding),
/// and the scalars of the mixed call are the scalar call's, bit for bit.
#[test]
fn array_directional_derivatives_match_finite_differences() {
    let machine = Machine::preset("two_span").expect("preset");
    let f = Fmu3::me(&machine);
    f.initialize(Some(1e-8));
    let layout = Fmi3Layout::new(&machine, &f.table);
    let n = machine.parameters.n as usize;
    let nodes = n + 1;
    let block = r2r_core::model::StateLayout::new(&machine, n);
    let b = block.strings[0];
    let mut nx = 0;
    // SAFETY: a live instance, sized buffers.
    let mut x0 = unsafe {
        assert_eq!(r2r_fmi3::fmi3GetNumberOfContinuousStates(f.c, &mut nx), OK);
        let mut x = vec![0.0; nx];
        assert_eq!(
            r2r_fmi3::fmi3GetContinuousStates(f.c, x.as_mut_ptr(), nx),
            OK
        );
        let (mut a, mut b2, mut c, mut d, mut e, mut t) = (false, false, false, false, false, 0.0);
        assert_eq!(
            r2r_fmi3::fmi3UpdateDiscreteStates(
                f.c, &mut a, &mut b2, &mut c, &mut d, &mut e, &mut t
            ),
            OK
        );
        assert_eq!(r2r_fmi3::fmi3EnterContinuousTimeMode(f.c), OK);
        x
    };
    for j in 0..n - 1 {
        x0[b.w + j] = 1e-4 * ((j % 5) as f64 - 2.0);
        x0[b.wdot + j] = 1e-3 * ((j % 3) as f64 - 1.0);
    }
    let set_states = |x: &[f64]| {
        // SAFETY: sized buffer.
        assert_eq!(
            unsafe { r2r_fmi3::fmi3SetContinuousStates(f.c, x.as_ptr(), x.len()) },
            OK
        );
    };
    set_states(&x0);
    let states: Vec<u32> = f.table.states().map(|v| v.vr).collect();
    let der = f
        .table
        .derivatives()
        .map(|v| v.vr)
        .nth(b.wdot + 1)
        .expect("derivative");
    let unknowns = [
        array(&layout, 0, ArrayKind::W),
        f.vr("span[1].T"),
        array(&layout, 0, ArrayKind::Wdot),
        der,
    ];
    let n_sens = 2 * nodes + 2;
    let read = || {
        let (s, w) = f.get_f64(&unknowns[..3], 2 * nodes + 1);
        assert_eq!(s, OK, "{:?}", f.log());
        let mut dx = vec![0.0; nx];
        // SAFETY: sized buffer.
        let s = unsafe { r2r_fmi3::fmi3GetContinuousStateDerivatives(f.c, dx.as_mut_ptr(), nx) };
        assert_eq!(s, OK);
        let mut all = w;
        all.push(dx[b.wdot + 1]);
        all
    };
    let disturbance = f.vr("span[1].disturbance");
    // (known, index of the state or None for the input)
    let knowns = [
        (states[b.w + 1], Some(b.w + 1)),
        (states[b.wdot + 2], Some(b.wdot + 2)),
        (states[1], Some(1)),
        (disturbance, None),
    ];
    let mut worst = 0.0f64;
    for &(known, state) in &knowns {
        let (s, d) = directional(&f, &unknowns, &[known], &[1.0], n_sens);
        assert_eq!(s, OK as i32, "{:?}", f.log());
        let base = state.map_or(0.0, |k| x0[k]);
        let h = 1e-6 * base.abs().max(1.0);
        let at = |v: f64| {
            match state {
                Some(k) => {
                    let mut x = x0.clone();
                    x[k] = v;
                    set_states(&x);
                }
                None => assert_eq!(f.set_f64(&[known], &[v]), OK),
            }
            read()
        };
        let (up, down) = (at(base + h), at(base - h));
        at(base);
        for (i, (&di, (u, w))) in d.iter().zip(up.iter().zip(&down)).enumerate() {
            let fd = (u - w) / (2.0 * h);
            let err = (di - fd).abs() / (1.0 + di.abs());
            worst = worst.max(err);
            assert!(err < 1e-8, "known {known}, entry {i}: {di} vs {fd}");
        }
        // The string's own node: d w_j / d w_j = 1 exactly.
        if state == Some(b.w + 1) {
            assert_eq!(d[2], 1.0);
        }
        // The scalars of the mixed call are the scalar call's.
        let (s, scalars) = directional(&f, &[unknowns[1], unknowns[3]], &[known], &[1.0], 2);
        assert_eq!(s, OK as i32);
        assert_eq!(scalars[0].to_bits(), d[nodes].to_bits());
        assert_eq!(scalars[1].to_bits(), d[2 * nodes + 1].to_bits());
    }
    // Measured 1.1e-9 (the tension's and the state derivative's
    // differences' error; the arrays' entries are exact).
    assert!(worst < 1e-8, "worst {worst}");
}

/// Co-Simulation after a step: the adjoint with a unit seed on each
/// element of the serialized unknowns (two arrays and a scalar) is that
/// element's row of the directional derivatives.
#[test]
fn array_adjoint_is_the_transpose_of_the_directional_derivative() {
    let machine = Machine::preset("two_span").expect("preset");
    let f = Fmu3::cs(&machine);
    f.initialize(Some(1e-6));
    assert_eq!(f.set_f64(&[f.vr("span[1].disturbance")], &[1e-4]), OK);
    let (s, _) = f.do_step(0.0, 0.01);
    assert_eq!(s, OK);
    let layout = Fmi3Layout::new(&machine, &f.table);
    let nodes = machine.parameters.n as usize + 1;
    let unknowns = [
        array(&layout, 0, ArrayKind::W),
        f.vr("span[1].T"),
        array(&layout, 1, ArrayKind::Wdot),
    ];
    let knowns = [
        f.vr("unwinder.tau"),
        f.vr("v_ref"),
        f.vr("span[1].disturbance"),
        f.vr("span[1].disturbance_rate"),
    ];
    let n_u = 2 * nodes + 1;
    let columns: Vec<Vec<f64>> = knowns
        .iter()
        .map(|&k| {
            let (s, d) = directional(&f, &unknowns, &[k], &[1.0], n_u);
            assert_eq!(s, OK as i32, "{:?}", f.log());
            d
        })
        .collect();
    // span[1].w's upstream node is the disturbance itself.
    assert_eq!(columns[2][0], 1.0);
    for i in 0..n_u {
        let mut seed = vec![0.0; n_u];
        seed[i] = 1.0;
        let (s, adj) = adjoint(&f, &unknowns, &knowns, &seed, knowns.len());
        assert_eq!(s, OK as i32, "{:?}", f.log());
        for (j, col) in columns.iter().enumerate() {
            assert_eq!(adj[j], col[i], "element {i}, known {j}");
        }
    }
}

/// fmi3GetOutputDerivatives of an array and a scalar: the serialized first
/// derivatives equal central differences of three communication points.
#[test]
fn array_output_derivatives_match_differences_in_time() {
    let machine = Machine::preset("two_span").expect("preset");
    let f = Fmu3::cs(&machine);
    f.initialize(Some(1e-10));
    let layout = Fmi3Layout::new(&machine, &f.table);
    let nodes = machine.parameters.n as usize + 1;
    assert_eq!(f.set_f64(&[f.vr("span[1].disturbance")], &[1e-4]), OK);
    let vrs = [
        array(&layout, 0, ArrayKind::W),
        f.vr("span[1].T"),
        array(&layout, 0, ArrayKind::Wdot),
    ];
    let n = 2 * nodes + 1;
    let (t0, h) = (0.02, 1e-6);
    assert_eq!(f.do_step(0.0, t0 - h).0, OK);
    let before = f.get_f64(&vrs, n).1;
    assert_eq!(f.do_step(t0 - h, h).0, OK);
    let mut rate = vec![0.0; n];
    // SAFETY: sized buffers.
    let s = unsafe {
        r2r_fmi3::fmi3GetOutputDerivatives(
            f.c,
            vrs.as_ptr(),
            3,
            [1, 1, 1].as_ptr(),
            rate.as_mut_ptr(),
            n,
        )
    };
    assert_eq!(s, OK, "{:?}", f.log());
    assert_eq!(f.do_step(t0, h).0, OK);
    let after = f.get_f64(&vrs, n).1;
    let scale = rate.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let mut worst = 0.0f64;
    for i in 0..n {
        let fd = (after[i] - before[i]) / (2.0 * h);
        worst = worst.max((rate[i] - fd).abs() / (1.0 + scale));
    }
    // Measured 1.4e-7, a string node's acceleration; it falls as h^2
    // (1.4e-3 at h = 1e-4, 1.4e-5 at 1e-5): the difference's error.
    assert!(worst < 1e-6, "worst {worst}: {rate:?}");
}

/// Sizes counted per element, and arrays in a place they cannot be, are
/// refused with fmi3Error and a message naming the call and the reason.
#[test]
fn wrong_sizes_and_misplaced_arrays_are_refused() {
    let machine = Machine::preset("two_span").expect("preset");
    let layout = Fmi3Layout::new(&machine, &r2r_interface::VariableTable::new(&machine));
    let nodes = machine.parameters.n as usize + 1;
    let w = array(&layout, 0, ArrayKind::W);
    let x = array(&layout, 0, ArrayKind::X);
    let cases: [(&[u32], &[&str]); 3] = [
        (
            &[w],
            &["fmi3GetDirectionalDerivative", "nSensitivity = 1", "hold"],
        ),
        (
            &[x],
            &[
                "fmi3GetDirectionalDerivative",
                "span[1].x",
                "not an unknown",
            ],
        ),
        (
            &[],
            &["fmi3GetDirectionalDerivative", "span[1].w", "not a known"],
        ),
    ];
    for (k, (unknowns, words)) in cases.iter().enumerate() {
        let f = Fmu3::cs(&machine);
        f.initialize(Some(1e-6));
        let v_ref = f.vr("v_ref");
        let s = match k {
            0 => directional(&f, unknowns, &[v_ref], &[1.0], 1).0,
            1 => directional(&f, unknowns, &[v_ref], &[1.0], nodes).0,
            _ => directional(&f, &[f.vr("span[1].T")], &[w], &vec![1.0; nodes], 1).0,
        };
        assert_eq!(s, ERROR as i32);
        assert!(f.logged(words), "{words:?}: {:?}", f.log());
    }
    let f = Fmu3::cs(&machine);
    f.initialize(Some(1e-6));
    let (s, _) = adjoint(&f, &[w], &[f.vr("v_ref")], &[1.0], 1);
    assert_eq!(s, ERROR as i32);
    assert!(
        f.logged(&["fmi3GetAdjointDerivative", "nSeed = 1"]),
        "{:?}",
        f.log()
    );
    // An output as a known: refused in the call's own name.
    let f = Fmu3::cs(&machine);
    f.initialize(Some(1e-6));
    let (s, _) = adjoint(&f, &[w], &[f.vr("span[1].T")], &vec![1.0; nodes], 1);
    assert_eq!(s, ERROR as i32);
    assert!(
        f.logged(&["fmi3GetAdjointDerivative: span[1].T is not a known"]),
        "{:?}",
        f.log()
    );
    let f = Fmu3::cs(&machine);
    f.initialize(Some(1e-6));
    let mut out = [0.0];
    // SAFETY: sized buffers.
    let s = unsafe {
        r2r_fmi3::fmi3GetOutputDerivatives(f.c, &w, 1, [1].as_ptr(), out.as_mut_ptr(), 1)
    };
    assert_eq!(s, ERROR);
    assert!(
        f.logged(&["fmi3GetOutputDerivatives", "nValues = 1"]),
        "{:?}",
        f.log()
    );
}

/// The core's messages name the FMI 3.0 function called (its own table of
/// names), not FMI 2.0's.
#[test]
fn core_messages_name_fmi3_functions() {
    let machine = Machine::preset("one_span").expect("preset");
    let f = Fmu3::cs(&machine);
    // SAFETY: a live instance.
    let s = unsafe { r2r_fmi3::fmi3EnterInitializationMode(f.c, false, 0.0, 1.0, true, 0.5) };
    assert_eq!(s, ERROR);
    assert!(
        f.logged(&[
            "fmi3EnterInitializationMode: stopTime = 0.5 must be finite and >= startTime = 1"
        ]),
        "{:?}",
        f.log()
    );
    let f = Fmu3::cs(&machine);
    f.initialize(Some(1e-6));
    assert_eq!(f.set_f64(&[f.vr("span[1].T")], &[1.0]), ERROR);
    let g = Fmu3::me(&machine);
    g.initialize(None);
    // A state is set with fmi3SetContinuousStates, the message says.
    let state = g.table.states().next().map(|v| v.vr).expect("state");
    assert_eq!(g.set_f64(&[state], &[1.0]), ERROR);
    assert!(
        g.logged(&["fmi3SetContinuousStates (Model Exchange)"]),
        "{:?}",
        g.log()
    );
    for l in f.log().iter().chain(&g.log()) {
        assert!(!l.contains("fmi2"), "{l}");
    }
}

/// fmi3GetVariableDependencies: (element of the dependent, independent,
/// its element, kind) of `vr`, after fmi3GetNumberOfVariableDependencies.
fn dependencies(f: &Fmu3, vr: u32) -> Vec<(usize, u32, usize, i32)> {
    let mut n = 0;
    // SAFETY: a live instance, sized buffers.
    unsafe {
        assert_eq!(
            r2r_fmi3::fmi3GetNumberOfVariableDependencies(f.c, vr, &mut n),
            OK,
            "{:?}",
            f.log()
        );
        let (mut e, mut i, mut ei, mut k) = (vec![0; n], vec![0; n], vec![0; n], vec![0; n]);
        let s = r2r_fmi3::fmi3GetVariableDependencies(
            f.c,
            vr,
            e.as_mut_ptr(),
            i.as_mut_ptr(),
            ei.as_mut_ptr(),
            k.as_mut_ptr(),
            n,
        );
        assert_eq!(s, OK, "{:?}", f.log());
        (0..n).map(|j| (e[j], i[j], ei[j], k[j] as i32)).collect()
    }
}

/// The value of attribute `name` in one XML element's line.
fn attribute<'a>(line: &'a str, name: &str) -> Option<&'a str> {
    let start = line.find(&format!(" {name}=\""))? + name.len() + 3;
    line[start..].split('"').next()
}

/// fmi3GetVariableDependencies against the XML's ModelStructure (two_span,
/// Model Exchange): after initialization every `<Output>` and
/// `<ContinuousStateDerivative>` gives its list (an array: the union of
/// its elements', indexed 1 ..= nodes; no list: every input and state),
/// each element of `span[1].w` inside the string is its own state alone,
/// and every element's nonzero directional derivative is declared; before
/// initialization an initial unknown depends on every known there.
#[test]
fn variable_dependencies_are_the_model_structure_per_element() {
    use std::collections::BTreeSet;
    let machine = Machine::preset("two_span").expect("preset");
    let xml = r2r_interface::description::model_description_xml3(&machine);
    assert!(xml.contains("providesPerElementDependencies=\"true\""));
    let declared: Vec<(u32, Option<BTreeSet<u32>>)> = xml
        .lines()
        .map(str::trim_start)
        .filter(|l| l.starts_with("<Output ") || l.starts_with("<ContinuousStateDerivative "))
        .map(|l| {
            let vr = attribute(l, "valueReference")
                .and_then(|v| v.parse().ok())
                .expect("vr");
            let list = attribute(l, "dependencies").map(|d| {
                d.split_whitespace()
                    .map(|x| x.parse().expect("vr"))
                    .collect()
            });
            (vr, list)
        })
        .collect();
    let f = Fmu3::me(&machine);
    let layout = Fmi3Layout::new(&machine, &f.table);
    let nodes = machine.parameters.n as usize + 1;
    let t = &f.table;
    let inputs: Vec<u32> = t.inputs().map(|v| v.vr).collect();
    let states: Vec<u32> = t.states().map(|v| v.vr).collect();
    let parameters = t
        .variables()
        .iter()
        .filter(|v| v.causality == r2r_interface::Causality::Parameter)
        .count();
    let before = dependencies(&f, f.vr("span[1].T"));
    assert_eq!(
        before.len(),
        1 + inputs.len() + parameters + 1,
        "time, inputs, parameters, nodes"
    );
    assert!(before
        .iter()
        .all(|&(e, _, ei, k)| e == 0 && ei == 0 && k == 5));
    assert!(
        dependencies(&f, f.vr("v_ref")).is_empty(),
        "a known has none"
    );
    f.initialize(Some(1e-6));
    let every: BTreeSet<u32> = inputs.iter().chain(&states).copied().collect();
    let arrays: Vec<u32> = layout.arrays.iter().map(|a| a.vr).collect();
    let mut seen_arrays = 0;
    for (vr, list) in &declared {
        let got = dependencies(&f, *vr);
        let independents: BTreeSet<u32> = got.iter().map(|g| g.1).collect();
        assert_eq!(&independents, list.as_ref().unwrap_or(&every), "{vr}");
        // fmi3Dependent, scalar independents.
        assert!(got.iter().all(|&(_, _, ei, k)| ei == 0 && k == 5), "{vr}");
        if arrays.contains(vr) {
            seen_arrays += 1;
            assert!(got.iter().all(|g| (1..=nodes).contains(&g.0)), "{vr}");
        } else {
            assert!(got.iter().all(|g| g.0 == 0), "{vr}");
        }
    }
    assert_eq!(seen_arrays, 2 * machine.spans.len());
    // Inside the grid each node is its own state alone.
    let w = array(&layout, 0, ArrayKind::W);
    let got = dependencies(&f, w);
    let b = r2r_core::model::StateLayout::new(&machine, nodes - 1).strings[0];
    for e in 2..nodes {
        let of: Vec<u32> = got.iter().filter(|g| g.0 == e).map(|g| g.1).collect();
        assert_eq!(of, vec![states[b.w + e - 2]], "element {e}");
    }
    // Every nonzero element of the directional derivative is declared.
    for &a in &arrays[..] {
        if layout.array(a).is_some_and(|v| v.kind == ArrayKind::X) {
            continue;
        }
        let got: BTreeSet<(usize, u32)> = dependencies(&f, a).iter().map(|g| (g.0, g.1)).collect();
        for &k in &every {
            let (s, d) = directional(&f, &[a], &[k], &[1.0], nodes);
            assert_eq!(s, OK as i32, "{:?}", f.log());
            for (e, &x) in d.iter().enumerate() {
                assert!(
                    x == 0.0 || got.contains(&(e + 1, k)),
                    "array {a} element {} on {k}",
                    e + 1
                );
            }
        }
    }
}
