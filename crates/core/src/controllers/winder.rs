//! The winder drive functions of the tension PI (docs/coupling.md,
//! "Winder functions"; the blocks that winder drive packages offer: a
//! survey of SIMOTION/DCC winder blocks, ABB winder programs, B&R mapp
//! Tension and Lenze i950 in issue 19):
//!
//! - **dancer-position control**: the loading force from the set-point,
//!   `F = G*T_set - F_0` (`G = 2` for a 180 degree wrap, `F_0` what the
//!   dancer's weight and spring add at `q_ref`: the plant's
//!   `T = (F + m_g*g - k_d*(q - q_0))/2`, LINES.md §2), and a PI on the position error
//!   trimming the speed reference of a motor roll in mode 2
//!   (`v_ref + s*(Kp_x*e + I_x + Kd_x*qdot)`, `e = q - q_ref`, `s = +1`
//!   when the dancer is upstream of the roll: a larger `q` stores more web,
//!   which the roll downstream takes up by running faster);
//! - **diameter estimation**: `R_raw = |v_line/omega|` through a first-order
//!   lag `T_f`, held while `|v_line| < v_min` (at rest `V/omega` is 0/0),
//!   started at `<roll>.R_est0`; with `diameter.use_estimate` the torque
//!   feed-forward, the inertia compensation (`J(R_est)` of the roll's law)
//!   and the speed error use it instead of the plant's radius;
//! - **friction compensation**: `tau_c*sgn(omega) + b_f*omega` added to the
//!   feed-forward, with the plant's regularised sign (MODEL.md §2);
//! - **gain scheduling**: each loop's gains times factors tabulated over
//!   `|v_ref|` at [`GS_POINTS`] breakpoints, interpolated linearly, held
//!   beyond the ends;
//! - **web-break detection**: while `|v_ref| > v_run`, a monitored tension
//!   (the spans next to the motor rolls, each tension loop's measurement and
//!   each load cell's `T_ind`) below
//!   `fraction*T_set`, or a dancer at a stop, for `t_detect` latches
//!   `web_break`; the block then ramps its own line-speed reference `v_stop`
//!   from `v_ref` to 0 at `decel`, every loop follows it in speed control
//!   (no tension feed-forward: there is no web) with its torque limited to
//!   `+-tau_stop`.

use crate::machine::{FieldError, Machine, Roll};
use crate::math;
use crate::model::line::{holding_input, LineData};
use crate::model::roll;

use super::pi::Pi;
use super::tension_pi::{LoopMode, TensionPi};
use super::{field_error, require_len, LimitNotice, LineInputs};

/// Breakpoints of the gain schedule.
pub const GS_POINTS: usize = 4;

/// A dancer's loading and position set-point (`<dancer>.G`, `.F_0`, `.q_ref`).
#[derive(Debug, Clone, PartialEq)]
#[allow(non_snake_case)]
pub struct DancerLoop {
    /// Geometry factor: loading force per N of set-point (1).
    pub G: f64,
    /// Force subtracted from `G*T_set` (N; N.m for a pendulum).
    pub F_0: f64,
    /// Position set-point (m, rad).
    pub q_ref: f64,
}

impl DancerLoop {
    /// `q_ref` the centre of the stroke; `G` and `F_0` from the plant's
    /// own dancer equation (`model::line::holding_input`, LINES.md §2):
    /// the input that holds the dancer at `q_ref` with tension `T` in both
    /// spans is affine in `T`, `G*T - F_0`, its wrap's geometry (2 for a
    /// 180 degree wrap along the guide), weight and spring included, on the
    /// start path. Roll `k` of `machine`, a dancer (else `G = 2`, `F_0 = 0`).
    pub fn for_roll(machine: &Machine, k: usize) -> DancerLoop {
        let r = &machine.rolls[k];
        let q_ref = r.stops().map_or(0.0, |(a, b)| 0.5 * (a + b));
        let holding = LineData::of(machine).and_then(|line| {
            let mut data = line.dancers.iter().find(|d| d.roll == k)?.clone();
            data.q_init = q_ref;
            let at = |t: f64| holding_input(&line, &data, t);
            Some((at(1.0) - at(0.0), -at(0.0)))
        });
        let (g, f_0) = holding.unwrap_or((2.0, 0.0));
        DancerLoop {
            G: g,
            F_0: f_0,
            q_ref,
        }
    }

    /// The loading force for the set-point `t_set`.
    pub fn force(&self, t_set: f64) -> f64 {
        self.G * t_set - self.F_0
    }
}

/// The diameter estimator (`diameter.*`).
#[derive(Debug, Clone, PartialEq)]
#[allow(non_snake_case)]
pub struct Diameter {
    /// Lag of the estimate (s); 0: the raw ratio.
    pub T_f: f64,
    /// Line speed below which the estimate is held (m/s).
    pub v_min: f64,
    /// The loops use the estimate instead of the plant's radius.
    pub use_estimate: bool,
}

impl Diameter {
    /// The estimate after a step `h` from `r_est` with `v_line`, `omega` held.
    pub fn advance(&self, r_est: f64, v_line: f64, omega: f64, h: f64) -> f64 {
        if v_line.abs() < self.v_min || omega == 0.0 {
            return r_est;
        }
        let raw = (v_line / omega).abs();
        if self.T_f > 0.0 {
            r_est - (raw - r_est) * math::exp_m1(-h / self.T_f)
        } else {
            raw
        }
    }
}

/// Web-break detection and the stop (`break.*`).
#[derive(Debug, Clone, PartialEq)]
pub struct BreakDetection {
    /// A tension below `fraction*T_set` is a break's sign; 0 turns detection off.
    pub fraction: f64,
    /// How long a sign must last (s).
    pub t_detect: f64,
    /// The line runs above this `|v_ref|` (m/s).
    pub v_run: f64,
    /// Deceleration of the stop ramp (m/s2).
    pub decel: f64,
    /// Torque limit of every roll during the stop (N.m).
    pub tau_stop: f64,
}

/// Breakpoints of the gain schedule over `|v_ref|` (m/s).
#[derive(Debug, Clone, PartialEq)]
pub struct GainSchedule {
    pub v: [f64; GS_POINTS],
}

/// `y` over the increasing `x`, interpolated at `v`, held beyond the ends.
pub fn interpolate(x: &[f64; GS_POINTS], y: &[f64; GS_POINTS], v: f64) -> f64 {
    if v <= x[0] {
        return y[0];
    }
    for k in 1..GS_POINTS {
        if v <= x[k] {
            let s = (v - x[k - 1]) / (x[k] - x[k - 1]);
            return y[k - 1] + s * (y[k] - y[k - 1]);
        }
    }
    y[GS_POINTS - 1]
}

/// Friction compensation torque `tau_c*sgn(omega) + b_f*omega`.
pub fn friction(tau_c: f64, b_f: f64, omega: f64, eps: f64) -> f64 {
    tau_c * roll::friction_sign(omega, eps) + b_f * omega
}

/// The breakpoints must increase strictly: each one not above the one
/// before is named.
pub fn validate_breakpoints(s: &GainSchedule, errs: &mut Vec<FieldError>) {
    for k in 1..GS_POINTS {
        let (a, b) = (s.v[k - 1], s.v[k]);
        if a.is_finite() && b.is_finite() && b <= a {
            errs.push(field_error(
                format!("gain_schedule.v{}", k + 1),
                format!("must be greater than gain_schedule.v{} ({a}), got {b}", k),
            ));
        }
    }
}

/// The winder inputs' shape (one per dancer and load cell) and values
/// (their rows: finite), every refusal named.
pub fn validate_inputs(
    machine: &Machine,
    motors: &[usize],
    u: &LineInputs,
) -> Result<(), Vec<FieldError>> {
    let mut errs = Vec::new();
    let (nd, nc) = (machine.dancers().count(), machine.load_cells().count());
    require_len(&mut errs, "dancers", u.dancers.len(), nd);
    require_len(&mut errs, "<roll>.T_ind", u.T_ind.len(), nc);
    if errs.is_empty() {
        errs = super::rows::check_rows(
            &super::winder_rows::winder_inputs(),
            None,
            Some(u),
            Some(machine),
            motors,
            super::rows::items(machine, motors),
        );
    }
    super::all_valid(errs)
}

/// Dancer `d` (roll index) is at or within 1 % of the stroke of a stop.
pub fn at_stop(r: &Roll, q: f64) -> bool {
    match r.stops() {
        Some((a, b)) => {
            let margin = 0.01 * (b - a);
            q <= a + margin || q >= b - margin
        }
        None => false,
    }
}

/// The dancer a motor roll `k` in dancer mode follows: the nearest one in
/// web order (upstream on a tie), its index among the machine's dancers and
/// the sign of the trim (+1 when the dancer is upstream).
pub fn dancer_of(machine: &Machine, k: usize) -> Option<(usize, f64)> {
    machine
        .dancers()
        .enumerate()
        .min_by_key(|&(_, d)| (d.abs_diff(k), d > k))
        .map(|(i, d)| (i, if d < k { 1.0 } else { -1.0 }))
}

/// The load cell (index among the machine's load cells) at either end of
/// span `i`.
pub fn load_cell_of(machine: &Machine, i: usize) -> Option<usize> {
    machine.load_cells().position(|k| k == i || k == i + 1)
}

// ---------------------------------------------------------------------------
// The functions in the tension PI's loops (`tension_pi.rs` calls them)
// ---------------------------------------------------------------------------

impl TensionPi {
    /// The mode loop `i` runs in: its own, or speed control after a break.
    pub(super) fn mode(&self, i: usize) -> LoopMode {
        if self.state.broken {
            LoopMode::Speed
        } else {
            self.params.rolls[i].mode
        }
    }

    /// The stop ramp's rate (m/s2): towards 0 at `decel`, 0 at rest.
    pub(super) fn stop_rate(&self) -> f64 {
        -self.params.brk.decel * self.state.v_stop.signum() * f64::from(self.state.v_stop != 0.0)
    }

    /// The radius and inertia loop `i` uses: the estimate and the inertia
    /// law at it on a winder with `diameter.use_estimate`, else measured.
    pub(super) fn radius_and_inertia(&self, i: usize) -> (f64, f64) {
        let k = self.motors[i];
        let meas = self.state.inputs.rolls[i];
        if self.params.diameter.use_estimate && self.machine.rolls[k].kind.is_winder() {
            let r = self.state.R_est[i];
            (r, roll::inertia(&self.laws[k], self.machine.web.rho, r))
        } else {
            (meas.R, meas.J)
        }
    }

    /// The dancer of loop `i`'s roll, its trim sign and position error.
    fn dancer_error(&self, i: usize) -> Option<(usize, f64, f64)> {
        let (d, sign) = dancer_of(&self.machine, self.motors[i])?;
        let q = self.state.inputs.dancers.get(d)?.q;
        Some((d, sign, q - self.params.dancers.get(d)?.q_ref))
    }

    /// The speed trim of loop `i` in dancer mode (m/s, module docs).
    pub(super) fn trim(&self, i: usize) -> f64 {
        let l = &self.params.rolls[i];
        match self.dancer_error(i) {
            Some((d, sign, e)) => {
                let qdot = self.state.inputs.dancers[d].qdot;
                sign * (l.Kp_x * e + self.state.integral_x[i] + l.Kd_x * qdot)
            }
            None => 0.0,
        }
    }

    /// The tension loop `i` closes on: the span's, or its load cell's.
    pub(super) fn measured_tension(&self, i: usize) -> f64 {
        let l = &self.params.rolls[i];
        let u = &self.state.inputs;
        match load_cell_of(&self.machine, l.span).filter(|_| l.load_cell) {
            Some(c) => u.T_ind[c],
            None => u.T[l.span],
        }
    }

    /// Loop `i`'s PI in `mode` with its gains scheduled at `|v|`, and
    /// after a break its limits within `+-tau_stop`.
    pub(super) fn scheduled_pi(&self, i: usize, mode: LoopMode, v: f64) -> Pi {
        let l = &self.params.rolls[i];
        let x = &self.params.schedule.v;
        let mut pi = l.pi(mode);
        pi.kp *= interpolate(x, &l.Kp_s, v.abs());
        pi.ki *= interpolate(x, &l.Ki_s, v.abs());
        if self.state.broken {
            let s = self.params.brk.tau_stop;
            let (lo, hi) = (pi.u_min.max(-s), pi.u_max.min(s));
            // Limits that exclude +-tau_stop altogether stay the loop's own.
            if lo < hi {
                (pi.u_min, pi.u_max) = (lo, hi);
            }
        }
        pi
    }

    /// Each dancer's loading force for the mean set-point of its spans.
    pub(super) fn dancer_forces(&self, t_set: &[f64]) -> Vec<f64> {
        self.machine
            .dancers()
            .zip(&self.params.dancers)
            .map(|(k, d)| {
                // A dancer has a span either side (validated line).
                let t = match (k.checked_sub(1).and_then(|a| t_set.get(a)), t_set.get(k)) {
                    (Some(a), Some(b)) => 0.5 * (a + b),
                    (Some(a), None) | (None, Some(a)) => *a,
                    (None, None) => 0.0,
                };
                d.force(t)
            })
            .collect()
    }

    /// The dancer integrator of loop `i` over a step `h` (held while the
    /// command is limited: conditional integration, the speed PI's own
    /// back-calculation handles its integrator).
    pub(super) fn advance_trim(&mut self, i: usize, limited: bool, h: f64) {
        if self.mode(i) != LoopMode::Dancer || limited {
            return;
        }
        if let Some((_, _, e)) = self.dancer_error(i) {
            self.state.integral_x[i] += self.params.rolls[i].Ki_x * e * h;
        }
    }

    /// Every motor roll's radius estimate over a step `h`.
    pub(super) fn advance_estimates(&mut self, h: f64) {
        let u = &self.state.inputs;
        for (r, m) in self.state.R_est.iter_mut().zip(&u.rolls) {
            *r = self.params.diameter.advance(*r, u.v_line, m.omega, h);
        }
    }

    /// A break's sign at the current inputs, described (module docs).
    fn break_sign(&self, t_set: &[f64]) -> Option<String> {
        let (b, u, m) = (&self.params.brk, &self.state.inputs, &self.machine);
        if b.fraction == 0.0 || u.v_ref.abs() <= b.v_run {
            return None;
        }
        let low = |t: f64, set: f64| set > 0.0 && t < b.fraction * set;
        for (i, &k) in self.motors.iter().enumerate() {
            let l = &self.params.rolls[i];
            let t = self.measured_tension(i);
            if l.mode == LoopMode::Tension && low(t, t_set[l.span]) {
                let name = &m.rolls[k].name;
                return Some(format!(
                    "{name}'s tension loop measures {t:.3} N on {}, below {} of its set-point {:.3} N",
                    Machine::span_name(l.span),
                    b.fraction,
                    t_set[l.span]
                ));
            }
        }
        for i in super::speed_law::adjacent_spans(m, &self.motors) {
            if low(u.T[i], t_set[i]) {
                return Some(format!(
                    "{}.T = {:.3} N is below {} of its set-point {:.3} N",
                    Machine::span_name(i),
                    u.T[i],
                    b.fraction,
                    t_set[i]
                ));
            }
        }
        for (c, k) in m.load_cells().enumerate() {
            let set = k
                .checked_sub(1)
                .and_then(|a| t_set.get(a))
                .copied()
                .unwrap_or(0.0);
            if low(u.T_ind[c], set) {
                return Some(format!(
                    "{}.T_ind = {:.3} N is below {} of the set-point {set:.3} N",
                    m.rolls[k].name, u.T_ind[c], b.fraction
                ));
            }
        }
        for (d, k) in m.dancers().enumerate() {
            let q = u.dancers[d].q;
            if at_stop(&m.rolls[k], q) {
                return Some(format!("{} is at a stop (q = {q:.4})", m.rolls[k].name));
            }
        }
        None
    }

    /// The detection over a step `h`, and the stop ramp; the notice when a
    /// break is detected (once: the flag latches until a reset).
    pub(super) fn detect_break(&mut self, t_set: &[f64], h: f64) -> Option<LimitNotice> {
        if self.state.broken {
            let v = self.state.v_stop;
            let dv = self.params.brk.decel * h;
            self.state.v_stop = if v.abs() <= dv {
                0.0
            } else {
                v - dv * v.signum()
            };
            return None;
        }
        let Some(why) = self.break_sign(t_set) else {
            self.state.break_timer = 0.0;
            return None;
        };
        self.state.break_timer += h;
        // Round-off of the sum of steps must not cost a step.
        if self.state.break_timer < self.params.brk.t_detect - 1e-9 * h {
            return None;
        }
        self.state.broken = true;
        self.state.v_stop = self.state.inputs.v_ref;
        // A tension loop's integrator is a tension: its speed loop starts at 0.
        for (i, l) in self.params.rolls.iter().enumerate() {
            if l.mode == LoopMode::Tension {
                self.state.integral[i] = 0.0;
            }
        }
        let b = &self.params.brk;
        Some(LimitNotice {
            variable: "web_break".into(),
            message: format!(
                "web break detected at t = {:.4} s: {why} for {:.3} s; the line stops on a \
                 ramp of {} m/s2 from {:.3} m/s (v_line_ref), every roll in speed control \
                 within +-{} N.m",
                self.state.t + h,
                self.state.break_timer,
                b.decel,
                self.state.v_stop,
                b.tau_stop
            ),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::controllers::{Block, BlockError};

    /// The dancer_line controller with `p` changed by `f`, and its inputs
    /// at rest with `u` changed by `g`.
    fn block(
        f: impl Fn(&mut super::super::tension_pi::TensionPiParameters),
        g: impl Fn(&mut LineInputs),
    ) -> Result<TensionPi, BlockError> {
        let m = Machine::preset("dancer_line").expect("preset");
        let mut p = super::super::tension_pi::TensionPiParameters::for_machine(&m)?;
        f(&mut p);
        let mut pi = TensionPi::new(m, p, 0.0)?;
        let mut u = pi.snapshot().inputs;
        g(&mut u);
        pi.set_inputs(&u)?;
        Ok(pi)
    }

    fn refusal(f: impl Fn(&mut super::super::tension_pi::TensionPiParameters)) -> String {
        match block(f, |_| {}) {
            Err(e) => e.to_string(),
            Ok(_) => panic!("accepted"),
        }
    }

    #[test]
    fn the_rules_between_winder_fields_are_refused_by_name() {
        let e = refusal(|p| p.schedule.v[2] = 0.5);
        assert!(
            e.contains("gain_schedule.v3: must be greater than gain_schedule.v2 (1), got 0.5"),
            "{e}"
        );
        let e = refusal(|p| {
            p.rolls[1].span = 0;
            p.rolls[1].load_cell = true;
        });
        assert!(e.contains("rewinder.span"), "{e}");
        let e = refusal(|p| p.brk.fraction = 1.0);
        assert!(
            e.contains("break.fraction: must be finite and in [0, 1) (got 1)"),
            "{e}"
        );
        let e = refusal(|p| p.dancers[0].G = -1.0);
        assert!(
            e.contains("dancer.G: must be finite and >= 0 (got -1)"),
            "{e}"
        );
        let one = Machine::preset("one_span").expect("preset");
        let mut p = super::super::tension_pi::TensionPiParameters::for_machine(&one).expect("p");
        p.rolls[1].mode = LoopMode::Dancer;
        let e = TensionPi::new(one, p, 0.0)
            .expect_err("no dancer")
            .to_string();
        assert!(
            e.contains(
                "rewinder.mode: is 2 (dancer position control) but the machine has no dancer"
            ),
            "{e}"
        );
    }

    /// The rewinder's tension loop on span[4] reads idler2's T_ind with
    /// `load_cell`: 10 N less indicated raises the command by Kp_T*R*10.
    #[test]
    fn a_load_cell_loop_closes_on_the_indicated_tension() {
        let lower = |u: &mut LineInputs| u.T_ind[0] -= 10.0;
        let span = block(|_| {}, lower).expect("block").outputs().tau[1];
        let cell = block(|p| p.rolls[1].load_cell = true, lower)
            .expect("block")
            .outputs()
            .tau[1];
        // Kp_T = 0.05, R = 0.04 m.
        assert!(
            (cell - span - 0.05 * 0.04 * 10.0).abs() < 1e-12,
            "{span} {cell}"
        );
    }

    /// Friction compensation adds tau_c*sgn(omega) + b_f*omega, and a gain
    /// schedule scales the P term by the interpolated factor.
    #[test]
    fn friction_and_the_schedule_enter_the_command() {
        let run = |u: &mut LineInputs| {
            u.rolls[0].omega = 5.0;
            u.v_ref = 1.5;
        };
        let wide = |p: &mut super::super::tension_pi::TensionPiParameters| {
            (p.rolls[0].tau_min, p.rolls[0].tau_max) = (-1e3, 1e3);
        };
        let base = block(wide, run).expect("block").outputs().tau[0];
        let fric = block(
            |p| {
                wide(p);
                p.rolls[0].tau_c = 0.01;
                p.rolls[0].b_f = 0.001;
            },
            run,
        )
        .expect("block")
        .outputs()
        .tau[0];
        assert!((fric - base - (0.01 + 0.005)).abs() < 1e-6, "{base} {fric}");
        // The speed error v_ref - R*omega = 1.5 - 0.15*5 = 0.75 m/s; the
        // factor at 1.5 m/s between 1 (v2 = 1) and 3 (v3 = 2) is 2.
        let kp = block(|_| {}, run).expect("block").parameters().rolls[0].Kp_v;
        let sched = block(
            |p| {
                wide(p);
                p.rolls[0].Kp_s = [1.0, 1.0, 3.0, 3.0];
            },
            run,
        )
        .expect("block")
        .outputs()
        .tau[0];
        assert!((sched - base - kp * 0.75).abs() < 1e-9, "{base} {sched}");
    }

    /// The loading force follows the set-point: F = G*T_set - F_0.
    #[test]
    fn the_loading_force_follows_the_set_point() {
        let pi = block(|p| p.T_ref = vec![40.0; 4], |_| {}).expect("block");
        assert!((pi.outputs().F[0] - (80.0 - 24.525)).abs() < 1e-9);
    }

    #[test]
    fn interpolation_is_linear_between_points_and_held_beyond() {
        let x = [0.0, 1.0, 2.0, 4.0];
        let y = [1.0, 2.0, 2.0, 0.0];
        assert_eq!(interpolate(&x, &y, -1.0), 1.0);
        assert_eq!(interpolate(&x, &y, 0.5), 1.5);
        assert_eq!(interpolate(&x, &y, 1.5), 2.0);
        assert_eq!(interpolate(&x, &y, 3.0), 1.0);
        assert_eq!(interpolate(&x, &y, 9.0), 0.0);
    }

    /// The lag against its closed form: a constant raw ratio `R` from
    /// `R0` gives `R + (R0 - R)*exp(-t/T_f)`; below `v_min` it holds.
    #[test]
    fn the_diameter_estimate_is_a_first_order_lag_held_at_rest() {
        let d = Diameter {
            T_f: 0.05,
            v_min: 0.01,
            use_estimate: true,
        };
        let (mut r, h) = (0.1, 1e-3);
        for _ in 0..100 {
            r = d.advance(r, 1.0, 1.0 / 0.08, h);
        }
        let exact = 0.08 + 0.02 * (-0.1f64 / 0.05).exp();
        assert!((r - exact).abs() < 1e-12, "{r} vs {exact}");
        assert_eq!(d.advance(r, 0.005, 0.0, h), r);
        assert_eq!(d.advance(r, 0.005, 3.0, h), r);
    }

    #[test]
    fn friction_compensation_is_coulomb_plus_viscous() {
        let tau = friction(0.01, 0.002, 10.0, 1e-3);
        assert!((tau - (0.01 + 0.02)).abs() < 1e-8, "{tau}");
        assert!((friction(0.01, 0.0, -10.0, 1e-3) + 0.01).abs() < 1e-8);
    }

    #[test]
    fn the_dancer_line_defaults_hold_its_set_point_at_the_centre() {
        let m = Machine::preset("dancer_line").expect("preset");
        let k = m.dancers().next().expect("a dancer");
        let d = DancerLoop::for_roll(&m, k);
        // The preset's comment: F = 60 - 24.525 = 35.475 N holds 30 N at q = 0.
        assert!((d.force(30.0) - 35.475).abs() < 1e-9, "{}", d.force(30.0));
        assert_eq!(d.q_ref, 0.0);
        // The rewinder (roll 4) follows the dancer (roll 2) upstream.
        assert_eq!(dancer_of(&m, 4), Some((0, 1.0)));
        assert_eq!(dancer_of(&m, 0), Some((0, -1.0)));
        // idler2 (roll 3) carries the cell of span[3] and span[4].
        assert_eq!(load_cell_of(&m, 3), Some(0));
        assert_eq!(load_cell_of(&m, 0), None);
    }
}
