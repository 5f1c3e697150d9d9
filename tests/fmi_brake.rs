//! A braked idler's stiction (MODEL.md §2, `C_static`) through the C ABI:
//! the parameter in the table, its holds and breakaways located inside
//! Co-Simulation steps and logged once each, an FMU state taken while
//! turning replaying across them bit for bit, and a breakaway torque
//! below the running one refused by fmi2Instantiate by name.

use crate::fmi_support;
use fmi_support::*;
use fmi_sys::fmi2::*;
use r2r_core::machine::Machine;

const TWO_SPAN: &str = include_str!("../modelDescription/two_span.toml");

/// two_span (n = 8), its winders regulated to 2 mm/s, the idler braked
/// with `C = 0.4 N m` and the key `c_static`.
fn braked_text(c_static: &str) -> String {
    TWO_SPAN
        .replacen("n = 50", "n = 8", 1)
        .replacen("v0 = 0.0", "v0 = 2e-3", 1)
        .replacen("control_mode = 0", "control_mode = 1", 1)
        .replacen(
            "J_roll = 0.001\nC = 0.004",
            &format!("J_roll = 0.001\nC = 0.4\nC_static = {c_static}"),
            1,
        )
}

/// The log's holds and breakaways, in order (`H`, `B`).
fn brake_log(f: &Fmu) -> String {
    f.take_log()
        .iter()
        .filter_map(|l| {
            if l.message.contains("'idler' came to rest") {
                Some('H')
            } else if l.message.contains("'idler' broke away forward") {
                Some('B')
            } else {
                None
            }
        })
        .collect()
}

/// 30 ms in 1 ms steps: 12 holds and 11 breakaways alternating, as the
/// core's run (`line_brake.rs`); each logged once, in logEvents with
/// status OK (the line working). The FMU state from 1 ms replays the rest
/// bit for bit, events and all.
#[test]
fn a_braked_idler_cycles_through_fmi2() {
    let m = Machine::from_toml(&braked_text("0.8")).expect("machine");
    let r = Resources::new(&m);
    let f = r.instantiate();
    f.initialize();
    assert_eq!(f.get_real("idler.C_static"), 0.8);
    assert_eq!(f.do_step(0.0, 1e-3), OK);
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(f.get_state(&mut state), OK);
    let before = brake_log(&f);
    let first = f.record(1e-3, 1e-3, 29);
    let log = before + &brake_log(&f);
    // Measured: the first hold at 0.139 ms, then a cycle every 2.65 ms.
    assert_eq!(log, "HBHBHBHBHBHBHBHBHBHBHBH", "{log}");
    assert_eq!(f.set_state(state), OK);
    let again = f.record(1e-3, 1e-3, 29);
    assert_eq!(again, first);
    assert_eq!(brake_log(&f), &log[1..]);
    assert_eq!(f.free_state(&mut state), OK);
}

/// The FMU's page names the braked idler with both torques, and its
/// variable table has the parameter.
#[test]
fn the_documentation_names_the_braked_idler() {
    let m = Machine::from_toml(&braked_text("0.8")).expect("machine");
    let page = r2r_interface::description::documentation_html(&m);
    assert!(page.contains("Braked idlers"), "no section");
    assert!(
        page.contains("idler (C = 0.4 N m, C_static = 0.8 N m)"),
        "no torques"
    );
    assert!(page.contains("idler.C_static"), "no parameter row");
}

/// `C_static` below `C`: fmi2Instantiate refuses, naming the roll's key
/// and both values.
#[test]
fn instantiate_names_a_breakaway_torque_below_the_running_one() {
    let good = Machine::from_toml(&braked_text("0.8")).expect("machine");
    let bad = braked_text("0.3");
    let dir = tempfile::tempdir().expect("tempdir");
    std::fs::write(dir.path().join(format!("{}.toml", good.name)), &bad).expect("write");
    let uri = format!("file://{}", dir.path().display()).replace(' ', "%20");
    let guid = r2r_interface::fmu_guid(&good);
    let (c, log, _l, _e) = try_instantiate(Some(&uri), Some(&guid), fmi2Type_fmi2CoSimulation);
    assert!(c.is_null(), "instantiated");
    let words = ["idler.C_static", "0.3", "C = 0.4"];
    assert!(
        log.iter()
            .any(|l| words.iter().all(|w| l.message.contains(w))),
        "{words:?} not in {log:?}"
    );
}

/// The library's symbol `name` as the function type `T`.
fn symbol<T: Copy>(lib: &libloading::Library, name: &[u8]) -> T {
    // SAFETY: the library the tests load; each caller names the symbol's
    // FMI 2.0 type.
    unsafe { *lib.get::<T>(name).expect("symbol") }
}

/// Model Exchange through the C ABI: explicit Euler (0.1 us) over the
/// first 6 ms, an event wherever the indicator `idler.brake` changes
/// side; each event's fmi2NewDiscreteStates holds or releases the idler
/// (the states changed at a hold, `Omega := 0`), and the events come in the
/// order and number the Co-Simulation run has by then.
#[test]
fn a_braked_idler_cycles_under_model_exchange() {
    type Call = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
    type Vector = unsafe extern "C" fn(fmi2Component, *mut fmi2Real, usize) -> fmi2Status;
    type SetVector = unsafe extern "C" fn(fmi2Component, *const fmi2Real, usize) -> fmi2Status;
    type SetTime = unsafe extern "C" fn(fmi2Component, fmi2Real) -> fmi2Status;
    type Discrete = unsafe extern "C" fn(fmi2Component, *mut fmi2EventInfo) -> fmi2Status;
    let lib = unsafe { libloading::Library::new(library_path()) }.expect("library");
    let enter_ct: Call = symbol(&lib, b"fmi2EnterContinuousTimeMode\0");
    let enter_event: Call = symbol(&lib, b"fmi2EnterEventMode\0");
    let derivatives: Vector = symbol(&lib, b"fmi2GetDerivatives\0");
    let states: Vector = symbol(&lib, b"fmi2GetContinuousStates\0");
    let indicators: Vector = symbol(&lib, b"fmi2GetEventIndicators\0");
    let set_states: SetVector = symbol(&lib, b"fmi2SetContinuousStates\0");
    let set_time: SetTime = symbol(&lib, b"fmi2SetTime\0");
    let discrete: Discrete = symbol(&lib, b"fmi2NewDiscreteStates\0");
    let m = Machine::from_toml(&braked_text("0.8")).expect("machine");
    let ex = r2r_core::exchange::Exchange::new(m.clone(), 0.0).expect("exchange");
    let names: Vec<String> = ex
        .indicator_list()
        .iter()
        .map(|i| i.name(ex.model()))
        .collect();
    let at = names
        .iter()
        .position(|n| n == "idler.brake")
        .expect("indicator");
    let (n, ni) = (ex.states().len(), names.len());
    let r = Resources::new(&m);
    let f = Fmu::instantiate_me(&r.uri(), &r.guid(), &m).expect("ME instance");
    f.initialize();
    // SAFETY (every call below): FMI contract; the buffers outlive the calls.
    let update = |f: &Fmu| {
        let mut changed = false;
        loop {
            let mut info = fmi2EventInfo {
                newDiscreteStatesNeeded: 0,
                terminateSimulation: 0,
                nominalsOfContinuousStatesChanged: 0,
                valuesOfContinuousStatesChanged: 0,
                nextEventTimeDefined: 0,
                nextEventTime: 0.0,
            };
            assert_eq!(
                unsafe { discrete(f.c, &mut info) },
                OK,
                "{:?}",
                f.take_log()
            );
            changed |= info.valuesOfContinuousStatesChanged != 0;
            if info.newDiscreteStatesNeeded == 0 {
                return changed;
            }
        }
    };
    update(&f);
    assert_eq!(unsafe { enter_ct(f.c) }, OK);
    let read = |f: &Fmu, get: Vector, len: usize| {
        let mut v = vec![f64::NAN; len];
        assert_eq!(unsafe { get(f.c, v.as_mut_ptr(), len) }, OK);
        v
    };
    let (mut t, h) = (0.0, 1e-7);
    let mut x = read(&f, states, n);
    let mut side = read(&f, indicators, ni)[at] >= 0.0;
    let mut changes = 0;
    for _ in 0..60_000 {
        let dx = read(&f, derivatives, n);
        x.iter_mut().zip(&dx).for_each(|(x, d)| *x += h * d);
        t += h;
        assert_eq!(unsafe { set_time(f.c, t) }, OK);
        assert_eq!(unsafe { set_states(f.c, x.as_ptr(), n) }, OK);
        if (read(&f, indicators, ni)[at] >= 0.0) == side {
            continue;
        }
        assert_eq!(unsafe { enter_event(f.c) }, OK);
        changes += usize::from(update(&f));
        assert_eq!(unsafe { enter_ct(f.c) }, OK);
        x = read(&f, states, n);
        side = read(&f, indicators, ni)[at] >= 0.0;
    }
    let log = brake_log(&f);
    // The CS run's events to 6 ms: holds at 0.14, 2.88, 5.53 ms.
    assert_eq!(log, "HBHBH", "{log}");
    assert_eq!(changes, 5);
}
