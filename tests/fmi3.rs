//! The FMI 3.0 face (`r2r-fmi3`) against the FMI 2.0 one and against
//! itself: Co-Simulation gives the FMI 2.0 FMU's bits on every preset; a
//! grid size set in Configuration Mode gives what a machine described with
//! that size gives; arrays have the structural parameter's size; calls
//! out of sequence are refused. fmpy's validation and runs are in
//! tests/python/test_fmi3.py.

use crate::fmi3_support;
use crate::fmi_support;

use fmi3_support::{Fmu3, ERROR as ERROR3, OK as OK3, WARNING as WARNING3};
use r2r_core::machine::{Machine, PRESETS};
use r2r_interface::fmi3::{ArrayKind, Fmi3Layout};
use r2r_interface::{VarType, VariableTable};

/// The input sequence both faces get: a disturbance of span 1 that moves
/// the web, so the profiles and every output change.
fn disturbance(k: usize) -> f64 {
    1e-4 * (0.7 * k as f64).sin()
}

const H: f64 = 0.01;
const STEPS: usize = 25;

#[test]
fn cs_outputs_equal_the_fmi2_ones_bit_for_bit_on_every_preset() {
    for (name, _) in PRESETS {
        let machine = Machine::preset(name).expect("preset");
        let res = fmi_support::Resources::preset(name);
        let two = res.instantiate();
        two.initialize();
        let three = Fmu3::cs(&machine);
        three.initialize(Some(1e-6));
        let dist = three.vr("span[1].disturbance");
        assert_eq!(dist, two.vr("span[1].disturbance"));
        let reals = three.outputs(VarType::Real);
        let ints = three.outputs(VarType::Integer);
        let bools = three.outputs(VarType::Boolean);
        for k in 0..STEPS {
            let t = k as f64 * H;
            let u = disturbance(k);
            assert_eq!(two.set_reals(&[dist], &[u]), fmi_support::OK);
            assert_eq!(three.set_f64(&[dist], &[u]), OK3);
            let s2 = two.do_step(t, H);
            let (s3, last) = three.do_step(t, H);
            assert_eq!(s3, s2, "{name} at t = {t}: {:?}", three.log());
            assert!(s3 == OK3 || s3 == WARNING3, "{name}: {:?}", three.log());
            // The FMU's own time (its sum of steps), within round-off.
            assert!((last - (t + H)).abs() <= 1e-12, "{name}: {last}");
            let (_, r2) = two.get_reals(&reals);
            let (s, r3) = three.get_f64(&reals, reals.len());
            assert_eq!(s, OK3);
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&r3), bits(&r2), "{name} at t = {}", t + H);
            let (_, i2) = two.get_integers(&ints);
            let mut i3 = vec![0; ints.len()];
            let (_, b2) = two.get_booleans(&bools);
            let mut b3 = vec![false; bools.len()];
            // SAFETY: sized buffers, a live instance.
            unsafe {
                let c = three.c;
                assert_eq!(
                    r2r_fmi3::fmi3GetInt32(c, ints.as_ptr(), ints.len(), i3.as_mut_ptr(), i3.len()),
                    OK3
                );
                assert_eq!(
                    r2r_fmi3::fmi3GetBoolean(
                        c,
                        bools.as_ptr(),
                        bools.len(),
                        b3.as_mut_ptr(),
                        b3.len()
                    ),
                    OK3
                );
            }
            assert_eq!(i3, i2, "{name}");
            assert_eq!(b3, b2.iter().map(|&b| b != 0).collect::<Vec<_>>(), "{name}");
        }
    }
}

/// The controllers and the drive as FMI 3.0 FMUs: the FMI 2.0 ones' bits
/// for the same inputs (each Real input a slow sine of its own).
#[test]
fn components_equal_their_fmi2_fmus_bit_for_bit() {
    use r2r_interface::component::{self, ComponentKind, ComponentSpec, SPEC_FILE};
    let machine = Machine::preset("uflex").expect("preset");
    for kind in ComponentKind::ALL {
        let res = fmi_support::Resources::new(&machine);
        std::fs::write(res.path().join(SPEC_FILE), ComponentSpec::text(kind)).expect("spec");
        let guid = component::fmu_guid(kind, &machine).expect("guid");
        let mut two = fmi_support::Fmu::instantiate(&res.uri(), &guid, &machine).expect("fmi2");
        two.table = component::build(kind, &machine).expect("c").table().clone();
        two.initialize();
        let three = Fmu3::component(&machine, kind);
        three.initialize(Some(1e-6));
        let inputs: Vec<u32> = three
            .table
            .inputs()
            .filter(|v| v.ty == VarType::Real)
            .map(|v| v.vr)
            .collect();
        let reals = three.outputs(VarType::Real);
        for k in 0..20 {
            let t = k as f64 * H;
            let u: Vec<f64> = (0..inputs.len())
                .map(|j| 0.1 * (0.3 * k as f64 + j as f64).sin())
                .collect();
            // A measurement out of its range is a warning, in both alike.
            let set2 = two.set_reals(&inputs, &u);
            assert_eq!(three.set_f64(&inputs, &u), set2, "{:?}", three.log());
            let s2 = two.do_step(t, H);
            let (s3, _) = three.do_step(t, H);
            assert_eq!(s3, s2, "{kind:?}: {:?}", three.log());
            let (_, r2) = two.get_reals(&reals);
            let (s, r3) = three.get_f64(&reals, reals.len());
            assert_eq!(s, OK3);
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&r3), bits(&r2), "{kind:?} at t = {}", t + H);
        }
    }
}

/// Every span's arrays after the run, and every Real output, as bits.
fn run_bits(f: &Fmu3) -> Vec<u64> {
    let layout = Fmi3Layout::new(&f.machine, &f.table);
    let dist = f.vr("span[1].disturbance");
    let (_, nodes) = f.get_u64(&[layout.nodes_vr]);
    let nodes = nodes[0] as usize;
    let reals = f.outputs(VarType::Real);
    let mut bits = Vec::new();
    for k in 0..10 {
        assert_eq!(f.set_f64(&[dist], &[disturbance(k)]), OK3);
        let (s, _) = f.do_step(k as f64 * H, H);
        assert!(s == OK3 || s == WARNING3, "{:?}", f.log());
        let (_, r) = f.get_f64(&reals, reals.len());
        bits.extend(r.iter().map(|x| x.to_bits()));
        for a in &layout.arrays {
            let (s, v) = f.get_f64(&[a.vr], nodes);
            assert_eq!(s, OK3, "{}: {:?}", a.name, f.log());
            bits.extend(v.iter().map(|x| x.to_bits()));
        }
    }
    bits
}

#[test]
fn a_grid_set_in_configuration_mode_equals_a_machine_built_with_it() {
    let machine = Machine::preset("two_span").expect("preset");
    let n_new = 16;
    assert_ne!(machine.parameters.n, n_new);
    let mut packed = machine.clone();
    packed.parameters.n = n_new;
    let reference = Fmu3::cs(&packed);
    reference.initialize(Some(1e-6));
    let expected = run_bits(&reference);

    let layout = Fmi3Layout::new(&machine, &VariableTable::new(&machine));
    // Through n (Int32) and through nodes (UInt64): either sets the grid.
    for via_nodes in [false, true] {
        let f = Fmu3::cs(&machine);
        // SAFETY: a live instance.
        assert_eq!(unsafe { r2r_fmi3::fmi3EnterConfigurationMode(f.c) }, OK3);
        let s = if via_nodes {
            f.set_u64(&[layout.nodes_vr], &[n_new as u64 + 1])
        } else {
            f.set_i32(&[f.vr("n")], &[n_new as i32])
        };
        assert_eq!(s, OK3, "{:?}", f.log());
        // SAFETY: a live instance.
        assert_eq!(unsafe { r2r_fmi3::fmi3ExitConfigurationMode(f.c) }, OK3);
        assert_eq!(f.get_u64(&[layout.nodes_vr]).1, vec![n_new as u64 + 1]);
        f.initialize(Some(1e-6));
        let x = layout
            .arrays
            .iter()
            .find(|a| a.kind == ArrayKind::X)
            .expect("x");
        let (s, xs) = f.get_f64(&[x.vr], n_new as usize + 1);
        assert_eq!(s, OK3);
        assert_eq!((xs[0], xs[n_new as usize]), (0.0, machine.spans[0].L));
        assert_eq!(run_bits(&f), expected, "via nodes: {via_nodes}");
        // The old size is refused now (and ends the instance).
        let (s, _) = f.get_f64(&[x.vr], machine.parameters.n as usize + 1);
        assert_eq!(s, ERROR3);
    }
}

#[test]
fn calls_out_of_sequence_and_misplaced_writes_are_refused() {
    let machine = Machine::preset("one_span").expect("preset");
    let f = Fmu3::cs(&machine);
    let (s, _) = f.do_step(0.0, H);
    assert_eq!(s, ERROR3);
    assert!(
        f.logged(&["fmi3DoStep", "Illegal call sequence"]),
        "{:?}",
        f.log()
    );

    // The structural parameter after Instantiated, another one in
    // Configuration Mode.
    let f = Fmu3::cs(&machine);
    // SAFETY: a live instance.
    let s = unsafe { r2r_fmi3::fmi3EnterInitializationMode(f.c, false, 0.0, 0.0, false, 0.0) };
    assert_eq!(s, OK3);
    assert_eq!(f.set_i32(&[f.vr("n")], &[10]), ERROR3);
    assert!(f.logged(&["n is a structural parameter"]), "{:?}", f.log());
    let f = Fmu3::cs(&machine);
    // SAFETY: a live instance.
    assert_eq!(unsafe { r2r_fmi3::fmi3EnterConfigurationMode(f.c) }, OK3);
    assert_eq!(f.set_i32(&[f.vr("control_mode")], &[1]), ERROR3);
    assert!(
        f.logged(&["is not a structural parameter"]),
        "{:?}",
        f.log()
    );

    // Arrays are calculated; a wrong nValues is refused before anything.
    let f = Fmu3::cs(&machine);
    f.initialize(None);
    let layout = Fmi3Layout::new(&machine, &f.table);
    let w = layout.arrays[0].vr;
    let nodes = machine.parameters.n as usize + 1;
    assert_eq!(f.set_f64(&[w], &vec![0.0; nodes]), ERROR3);
    let f = Fmu3::cs(&machine);
    f.initialize(None);
    let (s, _) = f.get_f64(&[w], nodes - 1);
    assert_eq!(s, ERROR3);
    assert!(f.logged(&["nValues"]), "{:?}", f.log());
}

/// Model Exchange: the arrays' interior nodes are the continuous states,
/// and the event indicators read as variables equal fmi3GetEventIndicators.
#[test]
fn me_arrays_hold_the_states_and_indicators_read_as_variables() {
    let machine = Machine::preset("two_span").expect("preset");
    let f = Fmu3::me(&machine);
    f.initialize(Some(1e-6));
    let layout = Fmi3Layout::new(&machine, &f.table);
    let mut nx = 0;
    let mut nz = 0;
    // SAFETY: a live instance, sized buffers.
    unsafe {
        assert_eq!(r2r_fmi3::fmi3GetNumberOfContinuousStates(f.c, &mut nx), OK3);
        assert_eq!(r2r_fmi3::fmi3GetNumberOfEventIndicators(f.c, &mut nz), OK3);
        assert_eq!(nz, layout.indicators.len());
        let mut ctm = vec![0.0; nx];
        assert_eq!(
            r2r_fmi3::fmi3GetContinuousStates(f.c, ctm.as_mut_ptr(), nx),
            OK3
        );
        // Move the states of the strings: w_j := 1e-6 * j.
        let block = r2r_core::model::StateLayout::new(&machine, machine.parameters.n as usize);
        let n = machine.parameters.n as usize;
        let b = block.strings[0];
        for j in 0..n - 1 {
            ctm[b.w + j] = 1e-6 * (j + 1) as f64;
        }
        let (mut a, mut b2, mut c, mut d, mut e, mut t) = (false, false, false, false, false, 0.0);
        assert_eq!(
            r2r_fmi3::fmi3UpdateDiscreteStates(
                f.c, &mut a, &mut b2, &mut c, &mut d, &mut e, &mut t
            ),
            OK3
        );
        assert_eq!(r2r_fmi3::fmi3EnterContinuousTimeMode(f.c), OK3);
        assert_eq!(
            r2r_fmi3::fmi3SetContinuousStates(f.c, ctm.as_ptr(), nx),
            OK3
        );
        let (s, w) = f.get_f64(&[layout.arrays[0].vr], n + 1);
        assert_eq!(s, OK3, "{:?}", f.log());
        assert_eq!(&w[1..n], &ctm[b.w..b.w + n - 1]);
        let mut z = vec![0.0; nz];
        assert_eq!(
            r2r_fmi3::fmi3GetEventIndicators(f.c, z.as_mut_ptr(), nz),
            OK3
        );
        let vrs: Vec<u32> = layout.indicators.iter().map(|i| i.vr).collect();
        let (s, zv) = f.get_f64(&vrs, nz);
        assert_eq!(s, OK3);
        assert_eq!(zv, z);
    }
}

/// Model Exchange's states are the packed grid's scalar variables: another
/// `n` is refused at fmi3ExitInitializationMode, with the reason.
#[test]
fn me_refuses_another_grid_at_initialization() {
    let machine = Machine::preset("one_span").expect("preset");
    let f = Fmu3::me(&machine);
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(r2r_fmi3::fmi3EnterConfigurationMode(f.c), OK3);
        assert_eq!(
            f.set_i32(&[f.vr("n")], &[machine.parameters.n as i32 + 2]),
            OK3
        );
        assert_eq!(r2r_fmi3::fmi3ExitConfigurationMode(f.c), OK3);
        let s = r2r_fmi3::fmi3EnterInitializationMode(f.c, false, 0.0, 0.0, false, 0.0);
        assert_eq!(s, OK3);
        assert_eq!(r2r_fmi3::fmi3ExitInitializationMode(f.c), ERROR3);
    }
    assert!(
        f.logged(&["fmi3ExitInitializationMode", "continuous states"]),
        "{:?}",
        f.log()
    );
}
