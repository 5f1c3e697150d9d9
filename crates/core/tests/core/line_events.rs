//! The real line's switches (LINES.md §2, §5) under Co-Simulation and
//! Model Exchange: a dancer driven onto its stop stays there and is
//! released, a span breaks where its tension reaches `sigma_break*A`, and
//! both are kept in the state across a snapshot.

use r2r_core::exchange::{EventUpdate, Exchange};
use r2r_core::machine::Machine;
use r2r_core::model::{start_inputs, InputValues, LineSpans, Outputs};
use r2r_core::simulation::{Notice, NoticeKind, Simulation, Snapshot, StepOutcome};

const DANCER_LINE: &str = include_str!("../../../../modelDescription/dancer_line.toml");

/// The dancer_line on a coarse string grid (n = 8: the switches do not
/// depend on it, and the runs stay short), with web on its rewinder (core
/// 0.03 m under the 0.04 m radius, the geometry unchanged: driving the
/// dancer down pays web off both winders, which the preset's empty
/// rewinder cannot), and `sigma_break` if given.
fn dancer_line(sigma_break: Option<f64>) -> Machine {
    dancer_line_at(sigma_break, 0.0)
}

/// As [`dancer_line`], the dancer starting at `q_init`.
fn dancer_line_at(sigma_break: Option<f64>, q_init: f64) -> Machine {
    let at = DANCER_LINE.rfind("Rc = 0.04").expect("the rewinder's core");
    let mut text = format!("{}Rc = 0.03{}", &DANCER_LINE[..at], &DANCER_LINE[at + 9..]);
    text = text.replacen("n = 50", "n = 8", 1);
    text = text.replacen("q_init = 0.0", &format!("q_init = {q_init:e}"), 1);
    if let Some(s) = sigma_break {
        text = text.replacen("sigma_break = 400e6", &format!("sigma_break = {s:e}"), 1);
    }
    Machine::from_toml(&text).expect("machine")
}

/// The dancer's roll in the machine (0-based).
fn dancer_roll(m: &Machine) -> usize {
    m.rolls
        .iter()
        .position(|r| r.is_dancer())
        .expect("a dancer")
}

fn notices(outcome: StepOutcome) -> Vec<Notice> {
    match outcome {
        StepOutcome::Warning(n) => n,
        StepOutcome::Ok => Vec::new(),
        StepOutcome::Discard(r) => panic!("run ended: {r:?}"),
    }
}

fn zero_rates(m: &Machine) -> InputValues {
    InputValues::zeros(m.rolls.len(), m.spans.len())
}

/// The start inputs with the dancer's load changed by `dl`.
fn loaded(m: &Machine, dl: f64) -> InputValues {
    let mut u = start_inputs(m);
    u.load[dancer_roll(m)] += dl;
    u
}

const STEP: f64 = 0.01;

/// `sigma_break` at which the web breaks at 1.5 times `T_init`.
fn breaking_line() -> Machine {
    let m = dancer_line(None);
    let area = m.web.b * m.web.h;
    dancer_line(Some(1.5 * m.parameters.T_init / area))
}

/// Steps `sim` by `STEP` to `t_end`, the dancer's outputs after each step
/// and every notice with the time of its step.
fn run(sim: &mut Simulation, t_end: f64, seen: &mut Vec<(f64, Notice)>) -> Vec<Outputs> {
    let mut out = Vec::new();
    while sim.time() < t_end - 0.5 * STEP {
        let n = notices(sim.do_step(STEP).expect("step"));
        seen.extend(n.iter().map(|n| (sim.time(), *n)));
        out.push(sim.outputs().clone());
    }
    out
}

fn stop_notices(seen: &[(f64, Notice)]) -> Vec<(f64, NoticeKind)> {
    seen.iter()
        .map(|(t, n)| (*t, n.kind))
        .filter(|(_, k)| matches!(k, NoticeKind::AtStop { .. } | NoticeKind::OffStop { .. }))
        .collect()
}

/// A load step drives the dancer down onto `q_max`: it stops there
/// (plastic: `q = q_max` exactly, `qdot = 0`), bounces off while the
/// winders' momentum slackens and tightens the spans, and stays once the
/// line has settled; the load set below its start value frees it.
#[test]
fn cs_dancer_stays_at_its_stop_and_is_released() {
    let m = dancer_line(None);
    let q_max = m.rolls[dancer_roll(&m)].q_max.expect("q_max");
    let mut sim = Simulation::new(m.clone(), 0.0, 1e-6).expect("sim");
    sim.set_inputs(loaded(&m, 2.0), zero_rates(&m))
        .expect("inputs");
    let mut seen = Vec::new();
    let out = run(&mut sim, 3.0, &mut seen);
    let stops = stop_notices(&seen);
    // Measured: first at 1.94 s (the stroke 0.05 m at 0.029 m/s, the
    // excess load 2 N against c_d = 50 N s/m and the winders' inertia),
    // the last of the bounces at 2.48 s.
    let (first, _) = stops[0];
    assert_eq!(stops[0].1, NoticeKind::AtStop { roll: 2, stop: 1 });
    assert!((1.5..2.3).contains(&first), "first stop at {first}");
    let (last, kind) = *stops.last().expect("notices");
    assert!(last < 2.8, "last stop notice at {last}");
    assert_eq!(kind, NoticeKind::AtStop { roll: 2, stop: 1 });
    // From the last notice on the dancer is held, exactly.
    let held_from = (last / STEP).round() as usize;
    for o in &out[held_from..] {
        let d = &o.dancers[0];
        assert_eq!(d.q.to_bits(), q_max.to_bits(), "q = {}", d.q);
        assert_eq!(d.qdot, 0.0);
        assert_eq!(d.at_stop, 1);
    }
    // No stop notice is a warning.
    assert!(stops.iter().all(|(_, k)| !k.is_warning()));
    // Released: the load 2 N under the start value pulls it up at once.
    sim.set_inputs(loaded(&m, -2.0), zero_rates(&m))
        .expect("inputs");
    let mut after = Vec::new();
    let out = run(&mut sim, 3.5, &mut after);
    assert_eq!(
        stop_notices(&after).first().map(|n| n.1),
        Some(NoticeKind::OffStop { roll: 2 })
    );
    assert!(after[0].0 <= 3.0 + 1.5 * STEP, "released at {}", after[0].0);
    let d = &out.last().expect("steps").dancers[0];
    assert_eq!(d.at_stop, 0);
    assert!(d.q < q_max && d.qdot < 0.0, "{d:?}");
}

/// The start inputs with the rewinder's torque doubled: the tension
/// climbs from `T_init` to the break at 1.5 times it.
fn pulling(m: &Machine) -> InputValues {
    let mut u = start_inputs(m);
    let rewinder = m.rolls.len() - 1;
    u.tau[rewinder] *= 2.0;
    u
}

/// The span nearest the rewinder breaks where its tension reaches
/// `sigma_break*A`: located inside the step, it carries nothing after,
/// `broken` is set, one Break notice (and not its slack besides), and the
/// rewinder, its web gone, runs away.
#[test]
fn cs_span_breaks_where_its_tension_reaches_the_limit() {
    let m = breaking_line();
    let limit = m.web.sigma_break.expect("sigma_break") * m.web.b * m.web.h;
    let last = m.spans.len() - 1;
    let rewinder = m.rolls.len() - 1;
    let mut sim = Simulation::new(m.clone(), 0.0, 1e-6).expect("sim");
    sim.set_inputs(pulling(&m), zero_rates(&m)).expect("inputs");
    let before = sim.snapshot();
    let mut seen = Vec::new();
    let out = run(&mut sim, 0.5, &mut seen);
    let breaks: Vec<_> = seen
        .iter()
        .filter(|(_, n)| n.kind == NoticeKind::Break)
        .collect();
    assert_eq!(breaks.len(), 1, "{seen:?}");
    assert_eq!(breaks[0].1.span, last);
    assert!(breaks[0].1.kind.is_warning());
    // Measured: in the first step (the rewinder's torque pulls span 4 up
    // to the limit within 10 ms).
    let t_break = breaks[0].0;
    assert!(t_break <= 2.0 * STEP, "broke at {t_break}");
    // Its slack is not a notice of its own: the break is.
    assert!(!seen
        .iter()
        .any(|(_, n)| n.kind == NoticeKind::Slack && n.span == last));
    let first = (t_break / STEP).round() as usize - 1;
    for o in &out[first..] {
        assert!(o.spans[last].broken);
        assert_eq!(o.spans[last].T, 0.0);
        assert!(o.spans[..last].iter().all(|s| !s.broken));
    }
    // The rewinder runs away: its speed grows all the while (measured
    // 6.9 rad/s after the first step, 330 rad/s at 0.5 s).
    let omega: Vec<f64> = out.iter().map(|o| o.rolls[rewinder].omega).collect();
    assert!(omega.windows(2).all(|w| w[1] > w[0]), "{omega:?}");
    assert!(omega[omega.len() - 1] > 20.0 * omega[0]);
    // Where: the step up to the break shortened by bisection on the
    // communication step, from the snapshot before it. Just before, the
    // tension is at the limit, to the tolerance.
    let at = |h: f64| {
        let mut s = Simulation::from_snapshot(&before).expect("restore");
        s.do_step(h).expect("step");
        let o = s.outputs().clone();
        (o.spans[last].broken, o.spans[last].T)
    };
    let (mut lo, mut hi) = (0.0, t_break);
    while hi - lo > 1e-9 {
        let mid = 0.5 * (lo + hi);
        if at(mid).0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let (broken_lo, t_lo) = at(lo);
    let (broken_hi, t_hi) = at(hi);
    assert!(!broken_lo && broken_hi);
    assert_eq!(t_hi, 0.0);
    // Measured: 2.1e-7 at the break at 0.91 ms (the tension's rate, about
    // 1.7e4 N/s, times the bracket's 1e-9 s, over 45 N).
    let gap = (limit - t_lo) / limit;
    assert!((0.0..1e-6).contains(&gap), "T = {t_lo} N against {limit} N");
}

/// The checks after every step read the line's spans from one pass over
/// the rolls (`Model::look_at_line`); they must give the span conditions
/// and switch indicators of the per-span functions (`Model::line_span`)
/// bit for bit, or Co-Simulation's switches would land where Model
/// Exchange's indicators do not (line_step_checks.rs's comparison):
/// checked along a run whose dancer moves onto its stop, stays there and
/// is released, and whose last span breaks.
#[test]
fn step_checks_from_one_pass_equal_the_per_span_values() {
    let m = breaking_line();
    let mut sim = Simulation::new(m.clone(), 0.0, 1e-6).expect("sim");
    let mut spans = LineSpans::default();
    let (mut compared, mut seen) = (0, Vec::new());
    for (load, t_end) in [(loaded(&m, 60.0), 0.3), (pulling(&m), 0.5)] {
        sim.set_inputs(load, zero_rates(&m)).expect("inputs");
        while sim.time() < t_end - 0.5 * STEP {
            seen.extend(
                notices(sim.do_step(STEP).expect("step"))
                    .iter()
                    .map(|n| n.kind),
            );
            compared += crate::line_step_checks::assert_one_look_agrees(&sim, &mut spans);
        }
    }
    // One stop and four breaks at each of the 50 steps; the run passed
    // through a stop and a break.
    assert_eq!(compared, 5 * 50);
    assert!(
        seen.iter().any(|k| matches!(k, NoticeKind::AtStop { .. })),
        "{seen:?}"
    );
    assert!(seen.contains(&NoticeKind::Break), "{seen:?}");
}

/// A snapshot taken with the dancer held at its stop and a span broken
/// (the break run at 0.3 s) continues, through its bytes and into a fresh
/// run of the machine, bit for bit as the uninterrupted run does.
#[test]
fn cs_snapshot_keeps_the_stop_and_the_break() {
    let m = breaking_line();
    let last = m.spans.len() - 1;
    let mut sim = Simulation::new(m.clone(), 0.0, 1e-6).expect("sim");
    sim.set_inputs(pulling(&m), zero_rates(&m)).expect("inputs");
    let mut seen = Vec::new();
    run(&mut sim, 0.3, &mut seen);
    let o = sim.outputs().clone();
    assert_eq!(o.dancers[0].at_stop, 1, "{:?}", o.dancers[0]);
    assert!(o.spans[last].broken);
    let bytes = sim.snapshot().to_bytes();
    let snap = Snapshot::from_bytes(&bytes).expect("decode");
    // Into a fresh run (every dancer free, no span broken) of the machine.
    let mut restored = Simulation::new(m.clone(), 0.0, 1e-6).expect("sim");
    restored.restore(&snap).expect("restore");
    assert_eq!(restored.model().modes(), sim.model().modes());
    let (mut a, mut b) = (Vec::new(), Vec::new());
    let ra = run(&mut sim, 0.6, &mut a);
    let rb = run(&mut restored, 0.6, &mut b);
    assert_eq!(a, b);
    assert_eq!(ra, rb);
    assert_eq!(sim.stats(), restored.stats());
    let bits = |s: &Simulation| s.state().iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&sim), bits(&restored));
    let d = &ra.last().expect("steps").dancers[0];
    assert_eq!((d.at_stop, d.qdot), (1, 0.0));
    // And the modes are what a fresh run would lose: without them the
    // restored run would differ (the dancer free, the span carrying).
    let mut fresh = Simulation::new(m, 0.0, 1e-6).expect("sim");
    assert_ne!(fresh.model().modes(), sim.model().modes());
    assert!(!fresh.outputs().spans[last].broken);
}

/// A Model Exchange importer in miniature: classical RK4 at a fixed step,
/// an indicator's sign change located by bisection to 1e-12 s, one Euler
/// step across it (as tests/exchange.rs does), the event handled there
/// and the states taken again when the event changed them.
struct Importer {
    ex: Exchange,
    t: f64,
    y: Vec<f64>,
    z: Vec<f64>,
    /// Each event's time and update.
    events: Vec<(f64, EventUpdate)>,
}

fn crossed(z0: &[f64], z1: &[f64]) -> bool {
    z0.iter().zip(z1).any(|(a, b)| (*a > 0.0) != (*b > 0.0))
}

impl Importer {
    fn new(m: &Machine) -> Importer {
        let mut ex = Exchange::new(m.clone(), 0.0).expect("exchange");
        ex.update_discrete_states().expect("initial event");
        let y = ex.states().to_vec();
        let mut z = vec![0.0; ex.indicator_list().len()];
        ex.event_indicators(&mut z).expect("indicators");
        Importer {
            ex,
            t: 0.0,
            y,
            z,
            events: Vec::new(),
        }
    }

    fn indicators_at(&mut self, t: f64, y: &[f64]) -> Vec<f64> {
        self.ex.set_time(t).expect("time");
        self.ex.set_states(y).expect("states");
        let mut z = vec![0.0; self.z.len()];
        self.ex.event_indicators(&mut z).expect("indicators");
        z
    }

    fn rk4(&mut self, h: f64) -> Vec<f64> {
        let (t, y) = (self.t, &self.y);
        let n = y.len();
        let mut k = vec![vec![0.0; n]; 4];
        let mut tmp = y.clone();
        for s in 0..4 {
            let c = [0.0, 0.5, 0.5, 1.0][s];
            if s > 0 {
                for j in 0..n {
                    tmp[j] = y[j] + c * h * k[s - 1][j];
                }
            }
            self.ex.set_time(t + c * h).expect("time");
            self.ex.set_states(&tmp).expect("states");
            self.ex.derivatives(&mut k[s]).expect("derivatives");
        }
        (0..n)
            .map(|j| y[j] + h / 6.0 * (k[0][j] + 2.0 * k[1][j] + 2.0 * k[2][j] + k[3][j]))
            .collect()
    }

    /// Event mode at the current (t, y): the update, and the states again
    /// when it says they changed.
    fn event(&mut self) {
        self.ex.set_time(self.t).expect("time");
        self.ex.set_states(&self.y).expect("states");
        let u = self.ex.update_discrete_states().expect("event");
        if u.states_changed {
            self.y = self.ex.states().to_vec();
        }
        self.events.push((self.t, u));
        let (t, y) = (self.t, self.y.clone());
        self.z = self.indicators_at(t, &y);
    }

    /// New inputs at the current time: an indicator they move across
    /// zero (a held dancer's net force) is an event at once.
    fn set_inputs(&mut self, u: InputValues) {
        self.ex.set_inputs(u).expect("inputs");
        let (t, y) = (self.t, self.y.clone());
        let z = self.indicators_at(t, &y);
        if crossed(&self.z, &z) {
            self.event();
        } else {
            self.z = z;
        }
    }

    fn advance(&mut self, t_end: f64, h: f64) {
        // A bound on the work: an importer that stops making progress
        // (events piling up at one time) fails rather than hangs.
        let mut budget = 10 * ((t_end - self.t) / h).ceil() as usize + 10_000;
        while self.t < t_end - 1e-12 {
            budget = budget.checked_sub(1).expect("no progress");
            let hs = h.min(t_end - self.t);
            let y1 = self.rk4(hs);
            let z1 = self.indicators_at(self.t + hs, &y1);
            if !crossed(&self.z, &z1) {
                self.t += hs;
                self.y = y1;
                self.z = z1;
                continue;
            }
            let (mut lo, mut hi) = (0.0, hs);
            while hi - lo > 1e-12 {
                let mid = 0.5 * (lo + hi);
                let y_mid = self.rk4(mid);
                let z_mid = self.indicators_at(self.t + mid, &y_mid);
                if crossed(&self.z, &z_mid) {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            let y_lo = if lo > 0.0 {
                self.rk4(lo)
            } else {
                self.y.clone()
            };
            self.ex.set_time(self.t + lo).expect("time");
            self.ex.set_states(&y_lo).expect("states");
            let mut f = vec![0.0; y_lo.len()];
            self.ex.derivatives(&mut f).expect("derivatives");
            self.y = y_lo
                .iter()
                .zip(&f)
                .map(|(y, f)| y + (hi - lo) * f)
                .collect();
            self.t += hi;
            self.event();
        }
    }

    fn outputs(&mut self) -> Outputs {
        let (t, y) = (self.t, self.y.clone());
        self.ex.set_time(t).expect("time");
        self.ex.set_states(&y).expect("states");
        self.ex.outputs().clone()
    }
}

/// The stop and the release under Model Exchange: the importer's own
/// integrator meets the dancer's `stop` indicator, the event clamps the
/// dancer (states changed), the right-hand side holds it there, and the
/// load set below its start value frees it. The first stop agrees with
/// Co-Simulation's.
#[test]
fn me_dancer_stays_at_its_stop_and_is_released() {
    let m = dancer_line(None);
    let q_max = m.rolls[dancer_roll(&m)].q_max.expect("q_max");
    let mut me = Importer::new(&m);
    me.set_inputs(loaded(&m, 2.0));
    // RK4 at 1e-4 s: below the line's fastest axial mode's stability
    // limit; 84 events to 3 s (measured), the stop and its bounces.
    me.advance(3.0, 1e-4);
    let stops: Vec<(f64, NoticeKind)> = me
        .events
        .iter()
        .flat_map(|(t, u)| u.notices.iter().map(move |n| (*t, n.kind)))
        .filter(|(_, k)| !k.is_warning())
        .collect();
    let first = stops[0];
    assert_eq!(first.1, NoticeKind::AtStop { roll: 2, stop: 1 });
    // Where Co-Simulation stops it: inside the same communication step
    // (measured: ME at 1.9391 s, CS in the step ending at 1.94 s).
    let mut sim = Simulation::new(m.clone(), 0.0, 1e-6).expect("sim");
    sim.set_inputs(loaded(&m, 2.0), zero_rates(&m))
        .expect("inputs");
    let mut seen = Vec::new();
    run(&mut sim, 2.0, &mut seen);
    let (t_cs, _) = stop_notices(&seen)[0];
    assert!(
        t_cs - STEP < first.0 && first.0 <= t_cs,
        "ME {} s, CS step ending {t_cs} s",
        first.0
    );
    // Each stop event changed the states, no other did.
    for (_, u) in &me.events {
        let stopped = u
            .notices
            .iter()
            .any(|n| matches!(n.kind, NoticeKind::AtStop { .. }));
        assert_eq!(u.states_changed, stopped, "{u:?}");
    }
    let o = me.outputs();
    let d = &o.dancers[0];
    assert_eq!(d.q.to_bits(), q_max.to_bits(), "{d:?}");
    assert_eq!((d.qdot, d.at_stop), (0.0, 1));
    me.set_inputs(loaded(&m, -2.0));
    let (t, u) = me.events.last().expect("events");
    assert_eq!(*t, 3.0);
    assert_eq!(u.notices[0].kind, NoticeKind::OffStop { roll: 2 });
    assert!(!u.states_changed);
    me.advance(3.5, 1e-4);
    let d = me.outputs().dancers[0];
    assert_eq!(d.at_stop, 0);
    assert!(d.q < q_max && d.qdot < 0.0, "{d:?}");
}

/// The break under Model Exchange: one event with a Break notice that
/// changed the states (`T~ := 0`), the span broken from then on; the ME
/// snapshot carries the break into a fresh run of the machine.
#[test]
fn me_break_is_an_event_and_is_kept_in_the_snapshot() {
    let m = breaking_line();
    let last = m.spans.len() - 1;
    let mut me = Importer::new(&m);
    me.set_inputs(pulling(&m));
    me.advance(0.05, 1e-4);
    let breaks: Vec<&(f64, EventUpdate)> = me
        .events
        .iter()
        .filter(|(_, u)| u.notices.iter().any(|n| n.kind == NoticeKind::Break))
        .collect();
    assert_eq!(breaks.len(), 1, "{:?}", me.events);
    let (t_break, u) = breaks[0];
    assert!(u.states_changed);
    assert_eq!(
        u.notices
            .iter()
            .filter(|n| n.kind == NoticeKind::Break)
            .count(),
        1
    );
    assert!(u
        .notices
        .iter()
        .all(|n| n.kind != NoticeKind::Slack || n.span != last));
    // Measured: 0.9069 ms; CS 0.9070 ms (the bracket of
    // cs_span_breaks_where_its_tension_reaches_the_limit).
    assert!(*t_break < 2e-3, "broke at {t_break}");
    let o = me.outputs();
    assert!(o.spans[last].broken);
    assert_eq!(o.spans[last].T, 0.0);
    let bytes = me.ex.snapshot().to_bytes();
    let snap = r2r_core::exchange::ExchangeSnapshot::from_bytes(&bytes).expect("decode");
    let mut fresh = Exchange::new(m.clone(), 0.0).expect("exchange");
    assert!(!fresh.model().modes().broken[last]);
    fresh.restore(&snap).expect("restore");
    assert_eq!(fresh.model().modes(), me.ex.model().modes());
    assert!(fresh.outputs().spans[last].broken);
}
