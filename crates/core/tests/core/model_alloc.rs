//! The right-hand side allocates nothing (issue 2 item 3): a counting global
//! allocator watches each test's own thread (the count is per thread too:
//! the tests of this binary run in parallel, and one test's watched sizing
//! call must not show in another's count) across many evaluations of every preset,
//! in every mode that takes a different path through the model; nor does
//! a step of any integration method.

use r2r_core::machine::{ControlMode, StringModel};
use r2r_core::model::{InputRamp, InputValues, Model};
use r2r_core::solver::{Integrator, Method, Norm, Stepper, System, Tolerances};
use r2r_core::Machine;
use std::alloc::{GlobalAlloc, Layout, System as Heap};
use std::cell::Cell;

struct Counting;

thread_local! {
    static WATCHED: Cell<bool> = const { Cell::new(false) };
    /// Allocations of this thread while it was watched.
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn reset_allocations() {
    ALLOCATIONS.with(|n| n.set(0));
}

fn allocations() -> usize {
    ALLOCATIONS.with(|n| n.get())
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if WATCHED.with(|w| w.get()) {
            ALLOCATIONS.with(|n| n.set(n.get() + 1));
        }
        unsafe { Heap.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { Heap.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn rhs_does_not_allocate() {
    for (name, string) in cases() {
        for (coupled, mode, gains) in [
            (true, ControlMode::ExternalTorque, 0.0),
            (true, ControlMode::SpeedRegulation, 1.0),
            (false, ControlMode::ExternalTorque, 1.0),
        ] {
            let mut m = Machine::preset(name).expect("preset");
            m.parameters.string_model = string;
            for s in &mut m.spans {
                s.g_v_up = gains;
            }
            m.parameters.r2r_coupled = coupled;
            m.parameters.control_mode = mode;
            m.rolls[0].e = 1e-4;
            for s in &mut m.spans {
                s.g_v = gains;
                s.g_c = gains;
                s.b0 = 0.1;
            }
            let (mut model, mut y) = ramping(m);
            let mut dy = vec![0.0; y.len()];
            reset_allocations();
            WATCHED.with(|w| w.set(true));
            for step in 0..100 {
                model.rhs(step as f64 * 1e-3, &y, &mut dy);
                y[1] += 1e-3 * dy[1];
            }
            WATCHED.with(|w| w.set(false));
            assert_eq!(
                allocations(),
                0,
                "{name} {string:?} coupled={coupled} mode={mode:?}: rhs allocated"
            );
        }
    }
}

/// The exact derivatives reuse the model's dual buffers: after the first
/// call (which sizes them), directional derivatives and the sparse state
/// Jacobian allocate nothing.
#[test]
fn rhs_jvp_does_not_allocate_after_the_first_call() {
    for (name, string) in cases() {
        for (coupled, mode) in [
            (true, ControlMode::ExternalTorque),
            (true, ControlMode::SpeedRegulation),
            (false, ControlMode::ExternalTorque),
        ] {
            let mut m = Machine::preset(name).expect("preset");
            m.parameters.string_model = string;
            m.parameters.r2r_coupled = coupled;
            m.parameters.control_mode = mode;
            m.spans[0].g_v = 1.0;
            let mut model = Model::new(m).expect("valid");
            let mut y = vec![0.0; model.state_len()];
            model.initial_state(&mut y);
            let mut dir = model.zero_direction();
            dir.states.fill(1.0);
            dir.inputs.v_ref = 1.0;
            let (mut dy, mut jvp) = (vec![0.0; y.len()], vec![0.0; y.len()]);
            model.rhs_jvp(0.0, &y, &dir, &mut dy, &mut jvp);
            reset_allocations();
            WATCHED.with(|w| w.set(true));
            for step in 0..20 {
                model.rhs_jvp(step as f64 * 1e-3, &y, &dir, &mut dy, &mut jvp);
            }
            let mut sum = 0.0;
            model.state_jacobian_entries(0.0, &y, |_, _, v| sum += v);
            reset_allocations();
            model.state_jacobian_entries(0.0, &y, |_, _, v| sum += v);
            assert!(sum.is_finite());
            WATCHED.with(|w| w.set(false));
            assert_eq!(
                allocations(),
                0,
                "{name} {string:?} coupled={coupled} mode={mode:?}: rhs_jvp or state_jacobian_entries allocated"
            );
        }
    }
}

/// Every preset on the grid and on the modal string.
fn cases() -> impl Iterator<Item = (&'static str, StringModel)> {
    StringModel::ALL
        .into_iter()
        .flat_map(|s| ["one_span", "two_span", "uflex"].map(|name| (name, s)))
}

/// The model of `m` with `v_ref` ramping at 0.5 m/s^2 from 0, and its
/// initial state.
fn ramping(m: Machine) -> (Model, Vec<f64>) {
    let (nr, ns) = (m.rolls.len(), m.spans.len());
    let mut model = Model::new(m).expect("valid");
    let mut rate = InputValues::zeros(nr, ns);
    rate.v_ref = 0.5;
    model
        .set_inputs(InputRamp {
            t0: 0.0,
            value: InputValues::zeros(nr, ns),
            rate,
        })
        .expect("inputs of this machine");
    let mut y = vec![0.0; model.state_len()];
    model.initial_state(&mut y);
    (model, y)
}

/// Steps of every method (stages, error norm, controller, rejections)
/// reuse the buffers made with the stepper: the uflex ramp of the
/// benchmark, 200 steps after a first one.
#[test]
fn integrator_steps_do_not_allocate() {
    for method in Method::ALL {
        let mut m = Machine::preset("uflex").expect("preset");
        m.parameters.control_mode = ControlMode::SpeedRegulation;
        m.spans[0].b0 = 0.1;
        let (mut model, mut y) = ramping(m);
        let tol = Tolerances {
            rtol: 1e-6,
            atol: model.abs_tolerances(1e-6),
            norm: Norm::Max,
        };
        let mut stepper = Stepper::new(method, tol);
        stepper.set_stop_time(1.0);
        let mut t = 0.0;
        stepper.step(&mut model, &mut t, &mut y).expect("step");
        reset_allocations();
        WATCHED.with(|w| w.set(true));
        for _ in 0..200 {
            stepper.step(&mut model, &mut t, &mut y).expect("step");
        }
        WATCHED.with(|w| w.set(false));
        assert!(stepper.stats().accepted >= 201, "{method:?}");
        assert_eq!(allocations(), 0, "{method:?}: a step allocated");
    }
}
