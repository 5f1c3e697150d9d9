//! The checks after every Co-Simulation step and Model Exchange's event
//! indicators (`exchange::events::values`) read one look at the line
//! (`Model::look_at_line`), with one evaluation where rolls have traction
//! or a brake; they must give the values of the per-span and per-switch
//! functions bit for bit, or Co-Simulation's switches would land where
//! Model Exchange's indicators do not, and an indicator asked alone would
//! differ from the same one asked with the others. Checked through a slip on a line without geometry, through holds
//! and breakaways of a braked idler, and through a slip episode on the
//! preset pull_roll (geometry, two traction rolls). The dancer's stop and
//! the break are checked the same way in line_events.rs.

use r2r_core::exchange::events;
use r2r_core::machine::Machine;
use r2r_core::model::{start_inputs, InputValues, LineSpans};
use r2r_core::simulation::{NoticeKind, Simulation, StepOutcome};

const TWO_SPAN: &str = include_str!("../../../../modelDescription/two_span.toml");
const PULL_ROLL: &str = include_str!("../../../../modelDescription/pull_roll.toml");

/// At the simulation's (t, y): every span condition and line indicator
/// from one look at the line (into `spans`) against the per-span and
/// per-switch functions, and every event indicator from
/// `events::values` against the same one asked alone, bit for bit.
/// Returns how many line indicators were compared. line_events.rs runs it
/// through a dancer's stop and a break.
pub fn assert_one_look_agrees(sim: &Simulation, spans: &mut LineSpans) -> usize {
    let (t, y, model) = (sim.time(), sim.state(), sim.model());
    let mut compared = 0;
    model.look_at_line(t, y, spans);
    for i in 0..model.machine().spans.len() {
        let (one, each) = (
            model.span_condition_on(t, i, y, spans),
            model.span_condition(t, i, y),
        );
        assert_eq!(
            one.taut_margin.to_bits(),
            each.taut_margin.to_bits(),
            "t = {t}, span {i}"
        );
        assert_eq!(
            one.v_star.to_bits(),
            each.v_star.to_bits(),
            "t = {t}, span {i}"
        );
    }
    for w in model.line_switches() {
        let (one, each) = (
            model.line_indicator_on(t, w, y, spans),
            model.line_indicator(t, w, y),
        );
        assert_eq!(one.to_bits(), each.to_bits(), "t = {t}, {w:?}");
        compared += 1;
    }
    let list = events::indicators(model);
    let mut all = vec![0.0; list.len()];
    events::values(model, &list, t, y, &mut all);
    for (z, &which) in all.iter().zip(&list) {
        let alone = events::value(model, which, t, y);
        assert_eq!(z.to_bits(), alone.to_bits(), "t = {t}, {which:?}");
    }
    compared
}

/// [`assert_one_look_agrees`] at the end of every step; returns the
/// notices seen and how many line indicators were compared.
fn compare_each_step(
    sim: &mut Simulation,
    steps: usize,
    h: f64,
    inputs: impl Fn(f64) -> InputValues,
) -> (Vec<NoticeKind>, usize) {
    let m = sim.model().machine().clone();
    let rates = InputValues::zeros(m.rolls.len(), m.spans.len());
    let mut spans = LineSpans::default();
    let (mut seen, mut compared) = (Vec::new(), 0);
    for _ in 0..steps {
        sim.set_inputs(inputs(sim.time()), rates.clone())
            .expect("inputs");
        match sim.do_step(h).expect("step") {
            StepOutcome::Warning(n) => seen.extend(n.iter().map(|n| n.kind)),
            StepOutcome::Ok => {}
            StepOutcome::Discard(r) => panic!("run ended: {r:?}"),
        }
        compared += assert_one_look_agrees(sim, &mut spans);
    }
    (seen, compared)
}

/// two_span on a coarse grid (n = 8) at line speed `v0`, its idler's
/// friction keys replaced by `idler` (TOML lines).
fn two_span(v0: f64, control_mode: u8, idler: &str) -> Machine {
    let mut text = TWO_SPAN.replacen("n = 50", "n = 8", 1);
    text = text.replacen("v0 = 0.0", &format!("v0 = {v0:e}"), 1);
    text = text.replacen(
        "control_mode = 0",
        &format!("control_mode = {control_mode}"),
        1,
    );
    text = text.replacen("J_roll = 0.001\nC = 0.004", idler, 1);
    Machine::from_toml(&text).expect("machine")
}

/// A braked idler with traction slips at once and keeps slipping (the
/// machine of line_traction.rs's capstan test): the spans' ends read the
/// web's speed over it from the look's evaluation.
#[test]
fn a_slip_without_geometry_reads_one_evaluation() {
    let keys = "J_roll = 0.001\nC = 2.0\nmu = 0.3\nmu_k = 0.2\nbeta = 1.5707963267948966";
    let m = two_span(1.0, 0, keys);
    let mut sim = Simulation::new(m.clone(), 0.0, 1e-6).expect("sim");
    let (seen, compared) = compare_each_step(&mut sim, 20, 1e-3, |_| start_inputs(&m));
    assert_eq!(seen, [NoticeKind::Slip { roll: 1, slip: -1 }]);
    // One traction indicator at each of the 20 steps.
    assert_eq!(compared, 20);
}

/// The braked idler of line_brake.rs at 2 mm/s: held and broken away in
/// turn (10 ms: 4 holds and 3 breakaways at rtol 1e-6).
#[test]
fn holds_and_breakaways_read_one_evaluation() {
    let keys = "J_roll = 0.001\nC = 0.4\nC_static = 0.8";
    let m = two_span(0.002, 1, keys);
    let mut sim = Simulation::new(m.clone(), 0.0, 1e-6).expect("sim");
    let (seen, compared) = compare_each_step(&mut sim, 100, 1e-4, |_| start_inputs(&m));
    let holds = seen
        .iter()
        .filter(|k| matches!(k, NoticeKind::Held { .. }))
        .count();
    let breakaways = seen
        .iter()
        .filter(|k| matches!(k, NoticeKind::BreakAway { .. }))
        .count();
    assert!(holds >= 2 && breakaways >= 2, "{seen:?}");
    assert_eq!(compared, 100);
}

/// pull_roll (n = 4, no air film) at 2 m/s with its zones at 30 N, pull2's
/// motor pushing 4 N m harder from 0.05 s to 0.1 s (the gallery's
/// slip_episode, 0.3 s): pull2 slips and grips again, on a line whose
/// spans' ends move with the winders' radii.
#[test]
fn a_slip_episode_on_pull_roll_reads_one_evaluation() {
    let mut text = PULL_ROLL.replacen("n = 50", "n = 4", 1);
    text = text.replacen("v0 = 0.0", "v0 = 2.0", 1);
    text = text.replacen("sigma_air = 2e-6", "sigma_air = 1.0", 1);
    let m = Machine::from_toml(&text).expect("machine");
    let (r_pull, r_unwind, r_rewind, t_zone) = (0.1, 0.15, 0.04, 30.0);
    for (k, r) in [(0, r_unwind), (2, r_pull), (5, r_rewind)] {
        assert_eq!(m.rolls[k].R0, r, "roll {k}");
    }
    let inputs = |t: f64| {
        let mut u = start_inputs(&m);
        u.tau[0] = -r_unwind * t_zone;
        u.tau[5] = r_rewind * t_zone;
        u.tau[2] = 0.0;
        u.tau[3] = if (0.05..0.1).contains(&t) { 4.0 } else { 0.0 };
        u
    };
    let mut sim = Simulation::new(m.clone(), 0.0, 1e-6).expect("sim");
    let (seen, compared) = compare_each_step(&mut sim, 600, 5e-4, inputs);
    let slips: Vec<&NoticeKind> = seen
        .iter()
        .filter(|k| matches!(k, NoticeKind::Slip { .. } | NoticeKind::Grip { .. }))
        .collect();
    assert!(
        slips.contains(&&NoticeKind::Slip { roll: 3, slip: 1 })
            && slips.contains(&&NoticeKind::Grip { roll: 3 }),
        "{slips:?}"
    );
    // Two traction indicators at each of the 600 steps.
    assert_eq!(compared, 2 * 600);
}
