//! Decentralised tension control as web lines use it (docs/coupling.md,
//! `r2r_<machine>_tension_pi.fmu`): one loop per motor roll, each either
//!
//! - **speed** (the master roll, which sets the line speed): a PI on the
//!   surface-speed error `e = v_ref - R*omega`, or
//! - **tension**: a PI on the tension error `e = T_set - T` of one adjacent
//!   span, measured by a load cell (the plant output `span[i].T`),
//!
//! on top of two feed-forwards (the decentralised structure of Pagilla,
//! Siraskar and Dwivedula, "Decentralized control of web processing lines",
//! IEEE Trans. Control Systems Technology 15(1), 2007, with PI loops):
//!
//! ```text
//! tau = R*(T_up* - T_down*)                       set-point feed-forward
//!     + J*(dv_ref/dt/R - v_ref*(dR/dt)/R^2)       inertia compensation, J*d(omega_ref)/dt
//!     + g*(Kp*e + I)                              PI, g = 1 (speed) or +-R (tension)
//! ```
//!
//! `T_up*`, `T_down*` are the set-points of the spans arriving at and
//! leaving the roll (0 where there is none), `T_set` of the controlled one.
//! The static torque balance of MODEL.md §2 is then met at the set-points,
//! and the PI corrects friction, inertia and model errors.
//!
//! **Acceleration filter**: the `dv_ref/dt` of the inertia compensation
//! passes a first-order lag `T_acc*da/dt = dv_ref/dt - a` (drive packages
//! call it the acceleration-feed-forward filter), because a reference whose
//! rate steps (the benchmark's linear ramp at its end) would otherwise step
//! every torque by `J*dv/R` at once and ring the line's axial modes
//! (docs/coupling.md, "Ramp end"). With the rate held over a step the lag
//! is solved exactly, `a += (dv_ref/dt - a)*(1 - exp(-h/T_acc))`; `T_acc =
//! 0` passes the rate through unfiltered. A tension loop's
//! PI output is a tension (N) turned into torque by `g = +R` when the roll
//! pulls its upstream span (raising torque raises tension) and `g = -R`
//! when it brakes its downstream span; so `Kp_T` is dimensionless and
//! `Ki_T` is in 1/s whatever the radius.
//!
//! **Taper** on the span wound onto the rewinder (D. R. Roisum, "The
//! Mechanics of Winding", TAPPI Press 1994; the two laws below are the pair
//! that winder drive packages offer): with taper fraction `k`, core radius
//! `R_core` and full-roll radius `R_max`,
//!
//! ```text
//! linear      T_set = T_ref*(1 - k*(R - R_core)/(R_max - R_core))    (R clamped to [R_core, R_max])
//! hyperbolic  T_set = T_ref*(1 - k*(1 - R_core/R))                   (R >= R_core)
//! ```
//!
//! Hyperbolic taper with `k = 1` is constant winding torque `T*R`.
//!
//! **Limits and anti-windup**: the command is limited to `[tau_min,
//! tau_max]` and the integrator is driven back by back-calculation with
//! tracking time `Tt` (not conditional integration: back-calculation also
//! unwinds when the set-point moves inside a saturation episode, and `Tt`
//! tunes how fast); `pi.rs` gives the per-step discretisation.

use crate::machine::{FieldError, Machine, RollKind};
use crate::model::roll;

use super::pi::Pi;
use super::speed_law::rest_inputs;
use super::winder::{self, BreakDetection, DancerLoop, Diameter, GainSchedule, GS_POINTS};
use super::{
    check_step, field_error, inertia_laws, motor_rolls, Block, BlockError, LimitNotice, LineInputs,
};

/// What a motor roll's loop regulates (`<roll>.mode`: 0 speed, 1 tension,
/// 2 speed with its reference trimmed by a dancer's position, `winder.rs`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LoopMode {
    Speed,
    Tension,
    Dancer,
}

/// `taper.mode`: 0 none, 1 linear, 2 hyperbolic (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TaperMode {
    None,
    Linear,
    Hyperbolic,
}

impl LoopMode {
    /// Every mode, in the order of its integer.
    pub const ALL: [LoopMode; 3] = [LoopMode::Speed, LoopMode::Tension, LoopMode::Dancer];

    /// The Integer parameter `<roll>.mode` (docs/coupling.md): the index
    /// in [`LoopMode::ALL`] (its row's range, `rows.rs`, follows from it).
    pub fn from_integer(field: &str, value: i64) -> Result<LoopMode, FieldError> {
        usize::try_from(value)
            .ok()
            .and_then(|i| LoopMode::ALL.get(i).copied())
            .ok_or_else(|| {
                field_error(
                    field,
                    format!(
                        "must be 0 (speed control), 1 (tension control) or 2 (dancer \
                         position control), got {value}"
                    ),
                )
            })
    }

    pub fn to_integer(self) -> i64 {
        // The declaration order is that of `ALL`.
        self as i64
    }
}

impl TaperMode {
    /// Every mode, in the order of its integer.
    pub const ALL: [TaperMode; 3] = [TaperMode::None, TaperMode::Linear, TaperMode::Hyperbolic];

    /// The Integer parameter `taper.mode` (docs/coupling.md): the index in
    /// [`TaperMode::ALL`] (its row's range, `rows.rs`, follows from it).
    pub fn from_integer(value: i64) -> Result<TaperMode, FieldError> {
        usize::try_from(value)
            .ok()
            .and_then(|i| TaperMode::ALL.get(i).copied())
            .ok_or_else(|| {
                field_error(
                    "taper.mode",
                    format!("must be 0 (none), 1 (linear) or 2 (hyperbolic), got {value}"),
                )
            })
    }

    pub fn to_integer(self) -> i64 {
        // The declaration order is that of `ALL`.
        self as i64
    }
}

/// The loop of one motor roll.
#[derive(Debug, Clone, PartialEq)]
#[allow(non_snake_case)]
pub struct RollLoop {
    pub mode: LoopMode,
    /// Controlled span (0-based, next to the roll), tension mode.
    pub span: usize,
    /// Tension PI: proportional (1) and integral (1/s) gain.
    pub Kp_T: f64,
    pub Ki_T: f64,
    /// Speed PI: proportional (N.m.s/m) and integral (N.m/m) gain.
    pub Kp_v: f64,
    pub Ki_v: f64,
    /// Back-calculation tracking time (s).
    pub Tt: f64,
    /// Torque limits (N.m).
    pub tau_min: f64,
    pub tau_max: f64,
    /// Dancer PI (mode 2): m/s of trim per m of position error (1/s), its
    /// integral (1/s2), and per m/s of dancer speed (1).
    pub Kp_x: f64,
    pub Ki_x: f64,
    pub Kd_x: f64,
    /// Friction compensation: Coulomb (N.m) and viscous (N.m.s/rad).
    pub tau_c: f64,
    pub b_f: f64,
    /// Start of the diameter estimate (m): the radius (R) estimate.
    pub R_est0: f64,
    /// A tension loop closes on the load cell's `T_ind` at an end of its span.
    pub load_cell: bool,
    /// Gain-schedule factors on the loop's Kp and Ki at the breakpoints.
    pub Kp_s: [f64; GS_POINTS],
    pub Ki_s: [f64; GS_POINTS],
}

#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(non_snake_case)]
pub struct Taper {
    pub mode: TaperMode,
    /// Taper fraction in [0, 1].
    pub k: f64,
    /// Radius where the taper starts (m).
    pub R_core: f64,
    /// Full-roll radius where the linear taper reaches `1 - k` (m).
    pub R_max: f64,
}

impl Taper {
    /// The tapered set-point at rewinder radius `r` (module docs).
    pub fn set_point(&self, t_ref: f64, r: f64) -> f64 {
        match self.mode {
            TaperMode::None => t_ref,
            TaperMode::Linear => {
                let x = ((r - self.R_core) / (self.R_max - self.R_core)).clamp(0.0, 1.0);
                t_ref * (1.0 - self.k * x)
            }
            TaperMode::Hyperbolic => {
                let r = r.max(self.R_core);
                t_ref * (1.0 - self.k * (1.0 - self.R_core / r))
            }
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
#[allow(non_snake_case)]
pub struct TensionPiParameters {
    /// One per motor roll, in the order of [`motor_rolls`].
    pub rolls: Vec<RollLoop>,
    /// Tension set-point of every span `span[i].T_ref` (N).
    pub T_ref: Vec<f64>,
    /// Taper of the last span's set-point (the web wound onto the rewinder).
    pub taper: Taper,
    /// Adds `J*d(omega_ref)/dt` to every loop.
    pub inertia_compensation: bool,
    /// Time constant of the first-order filter on the compensated
    /// acceleration `dv_ref/dt` (s); 0: no filter (module docs).
    pub T_acc: f64,
    /// One per dancer (`Machine::dancers`), `winder.rs`.
    pub dancers: Vec<DancerLoop>,
    pub diameter: Diameter,
    /// Regularisation speed of the Coulomb compensation's sign (rad/s).
    pub friction_eps: f64,
    pub schedule: GainSchedule,
    pub brk: BreakDetection,
}

/// Default of [`TensionPiParameters::T_acc`] (s), tuned on the uflex
/// benchmark ramp through the FMUs (docs/coupling.md, "Ramp end").
pub const DEFAULT_T_ACC: f64 = 0.01;

/// Speed-loop bandwidth of the default tuning (rad/s).
pub const DEFAULT_SPEED_BANDWIDTH: f64 = 20.0;

impl TensionPiParameters {
    /// The default tuning for `machine` (docs/coupling.md states it): the
    /// unwinder is the master in speed control, every other motor roll holds
    /// its upstream span's tension at `T_init`. Speed PI of bandwidth
    /// `wb` = [`DEFAULT_SPEED_BANDWIDTH`] on the whole line's mass (a master
    /// accelerates every roll: `M = sum_k J_k(R0_k)/R0_k^2`):
    /// `Kp_v = wb*R0*M`, `Ki_v = Kp_v*wb/4`; tension PI `Kp_T = 0.05`,
    /// `Ki_T = 5/s`; `Tt = Kp/Ki`; torque limits +-10 N.m; acceleration
    /// filter `T_acc` = [`DEFAULT_T_ACC`]. No taper; its
    /// parameters default to the rewinder's core and the radius at which it
    /// holds the unwinder's web.
    pub fn for_machine(machine: &Machine) -> Result<TensionPiParameters, BlockError> {
        let rho_w = machine.web.rho;
        let laws = inertia_laws(machine)?;
        let line_mass: f64 = machine
            .rolls
            .iter()
            .zip(&laws)
            .map(|(r, law)| roll::inertia(law, rho_w, r.R0) / (r.R0 * r.R0))
            .sum();
        let rolls = motor_rolls(machine)
            .into_iter()
            .map(|k| {
                let r = &machine.rolls[k];
                let kp_v = DEFAULT_SPEED_BANDWIDTH * r.R0 * line_mass;
                let ki_v = kp_v * DEFAULT_SPEED_BANDWIDTH / 4.0;
                let (kp_t, ki_t) = (0.05, 5.0);
                let speed = r.kind == RollKind::Unwinder;
                RollLoop {
                    mode: if speed {
                        LoopMode::Speed
                    } else {
                        LoopMode::Tension
                    },
                    span: if k == 0 { 0 } else { k - 1 },
                    Kp_T: kp_t,
                    Ki_T: ki_t,
                    Kp_v: kp_v,
                    Ki_v: ki_v,
                    Tt: if speed { kp_v / ki_v } else { kp_t / ki_t },
                    tau_min: -10.0,
                    tau_max: 10.0,
                    Kp_x: 10.0,
                    Ki_x: 2.0,
                    Kd_x: 0.0,
                    tau_c: 0.0,
                    b_f: 0.0,
                    R_est0: r.R0,
                    load_cell: false,
                    Kp_s: [1.0; GS_POINTS],
                    Ki_s: [1.0; GS_POINTS],
                }
            })
            .collect();
        let first = machine.rolls.first();
        let last = machine.rolls.last();
        let r_core = last.and_then(|r| r.Rc).unwrap_or(0.04);
        // Web area conservation: the unwinder's wound area ends on the rewinder.
        let r_max = match (first, last) {
            (Some(u), Some(w)) => {
                let (u_core, w0) = (u.Rc.unwrap_or(u.R0), w.R0);
                (w0 * w0 + u.R0 * u.R0 - u_core * u_core).sqrt()
            }
            _ => 2.0 * r_core,
        };
        Ok(TensionPiParameters {
            rolls,
            T_ref: vec![machine.parameters.T_init; machine.spans.len()],
            taper: Taper {
                mode: TaperMode::None,
                k: 0.0,
                R_core: r_core,
                R_max: r_max.max(2.0 * r_core),
            },
            inertia_compensation: true,
            T_acc: DEFAULT_T_ACC,
            dancers: machine
                .dancers()
                .map(|k| DancerLoop::for_roll(machine, k))
                .collect(),
            diameter: Diameter {
                T_f: 0.05,
                v_min: 0.05,
                use_estimate: false,
            },
            friction_eps: machine.parameters.friction_eps,
            schedule: GainSchedule {
                v: [0.0, 1.0, 2.0, 4.0],
            },
            brk: BreakDetection {
                fraction: 0.3,
                t_detect: 0.005,
                v_run: 0.05,
                decel: 2.0,
                tau_stop: 5.0,
            },
        })
    }

    /// Every invalid field, named as in docs/coupling.md.
    pub fn validate(&self, machine: &Machine) -> Result<(), Vec<FieldError>> {
        let mut errs = Vec::new();
        let motors = motor_rolls(machine);
        let ns = machine.spans.len();
        if self.rolls.len() != motors.len() {
            errs.push(field_error(
                "rolls",
                format!(
                    "needs one loop per motor roll ({}), got {}",
                    motors.len(),
                    self.rolls.len()
                ),
            ));
            return Err(errs);
        }
        let nd = machine.dancers().count();
        if self.dancers.len() != nd {
            errs.push(field_error(
                "dancers",
                format!(
                    "needs one loop per dancer ({nd}), got {}",
                    self.dancers.len()
                ),
            ));
        }
        if self.T_ref.len() != ns {
            errs.push(field_error(
                "span[i].T_ref",
                format!(
                    "needs one set-point per span ({ns}), got {}",
                    self.T_ref.len()
                ),
            ));
        }
        if !errs.is_empty() {
            return Err(errs);
        }
        // Every value against its row (`rows.rs`): gains, Tt, limits,
        // set-points, filter, taper; the rules between fields follow.
        errs = super::rows::check_rows(
            &super::rows::tension_pi_parameters(),
            Some(self),
            None,
            Some(machine),
            &motors,
            super::rows::items(machine, &motors),
        );
        let mut controlled: Vec<Option<&str>> = vec![None; ns];
        for (l, &k) in self.rolls.iter().zip(&motors) {
            let name = machine.rolls[k].name.as_str();
            let f = |field: &str| format!("{name}.{field}");
            let (kp, ki) = match l.mode {
                LoopMode::Speed | LoopMode::Dancer => ("Kp_v", "Ki_v"),
                LoopMode::Tension => ("Kp_T", "Ki_T"),
            };
            l.pi(l.mode)
                .validate_limits(&f("tau_min"), &f("tau_max"), &mut errs);
            if l.mode == LoopMode::Dancer && winder::dancer_of(machine, k).is_none() {
                errs.push(field_error(
                    f("mode"),
                    "is 2 (dancer position control) but the machine has no dancer",
                ));
            }
            if l.mode == LoopMode::Tension
                && l.load_cell
                && l.span < ns
                && winder::load_cell_of(machine, l.span).is_none()
            {
                errs.push(field_error(
                    f("load_cell"),
                    format!(
                        "is true but neither end of {} carries a load cell",
                        Machine::span_name(l.span)
                    ),
                ));
            }
            if l.Kp_v == 0.0 && l.Ki_v == 0.0 && l.mode != LoopMode::Tension
                || l.Kp_T == 0.0 && l.Ki_T == 0.0 && l.mode == LoopMode::Tension
            {
                errs.push(field_error(
                    f(kp),
                    format!(
                        "{} and {} are both 0: the loop does not regulate",
                        f(kp),
                        f(ki)
                    ),
                ));
            }
            if l.mode == LoopMode::Tension {
                let adjacent = l.span + 1 == k || l.span == k;
                if l.span >= ns || !adjacent {
                    errs.push(field_error(
                        f("span"),
                        format!("must be a span next to {name} (got span[{}])", l.span + 1),
                    ));
                } else if let Some(other) = controlled[l.span] {
                    errs.push(field_error(
                        f("span"),
                        format!(
                            "{} is already controlled by {other}: two tension loops on one span fight",
                            Machine::span_name(l.span)
                        ),
                    ));
                } else {
                    controlled[l.span] = Some(name);
                }
            }
        }
        if !self.rolls.iter().any(|l| l.mode == LoopMode::Speed) {
            errs.push(field_error(
                "mode",
                "no motor roll is in speed control (mode 0): the line speed would be undetermined",
            ));
        }
        winder::validate_breakpoints(&self.schedule, &mut errs);
        let t = &self.taper;
        if t.R_max.is_finite() && t.R_core.is_finite() && t.R_max <= t.R_core {
            errs.push(field_error(
                "taper.R_max",
                format!(
                    "must be finite and greater than taper.R_core ({}), got {}",
                    t.R_core, t.R_max
                ),
            ));
        }
        super::all_valid(errs)
    }
}

impl RollLoop {
    /// The PI of this loop in `mode`.
    pub(super) fn pi(&self, mode: LoopMode) -> Pi {
        let (kp, ki) = match mode {
            LoopMode::Speed | LoopMode::Dancer => (self.Kp_v, self.Ki_v),
            LoopMode::Tension => (self.Kp_T, self.Ki_T),
        };
        Pi {
            kp,
            ki,
            tt: self.Tt,
            u_min: self.tau_min,
            u_max: self.tau_max,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
#[allow(non_snake_case)]
pub struct TensionPiOutputs {
    /// Torque command per motor roll (N.m), `<roll>.tau`.
    pub tau: Vec<f64>,
    /// Set-point in effect per span (N), `span[i].T_set` (tapered on the last).
    pub T_set: Vec<f64>,
    /// The roll's command is at a torque limit, `<roll>.limited`.
    pub limited: Vec<bool>,
    /// Loading force per dancer (N; N.m for a pendulum), `<dancer>.F`.
    pub F: Vec<f64>,
    /// Radius estimate per motor roll (m), `<roll>.R_est`.
    pub R_est: Vec<f64>,
    /// A web break was detected, `web_break`.
    pub web_break: bool,
    /// Line speed reference in effect (m/s): `v_ref`, or the stop ramp
    /// after a web break, `v_line_ref`.
    pub v_line_ref: f64,
}

#[derive(Debug, Clone, PartialEq)]
#[allow(non_snake_case)]
pub struct TensionPiState {
    pub t: f64,
    pub inputs: LineInputs,
    /// Integrator per motor roll: N (tension loops) or N.m (speed loops).
    pub integral: Vec<f64>,
    /// Inside a torque-limit episode, per motor roll.
    pub limited: Vec<bool>,
    /// The filtered acceleration `a` of the inertia compensation (m/s2).
    pub acceleration: f64,
    /// Dancer-PI integrator per motor roll (m/s).
    pub integral_x: Vec<f64>,
    /// Radius estimate per motor roll (m).
    pub R_est: Vec<f64>,
    /// How long a break's sign has lasted (s).
    pub break_timer: f64,
    /// A break was detected; the stop ramp's reference (m/s).
    pub broken: bool,
    pub v_stop: f64,
}

#[derive(Debug, Clone)]
pub struct TensionPi {
    pub(super) machine: Machine,
    pub(super) motors: Vec<usize>,
    pub(super) params: TensionPiParameters,
    pub(super) laws: Vec<roll::Inertia>,
    pub(super) state: TensionPiState,
}

/// One loop's terms at the current inputs.
pub(super) struct LoopTerms {
    pi: Pi,
    base: f64,
    g: f64,
    e: f64,
}

impl TensionPi {
    /// The controller of `machine` with `params`, at time `t0`, its
    /// integrators at 0 and its inputs those of the line at rest.
    pub fn new(
        machine: Machine,
        params: TensionPiParameters,
        t0: f64,
    ) -> Result<TensionPi, BlockError> {
        let laws = inertia_laws(&machine)?;
        params.validate(&machine).map_err(BlockError::Invalid)?;
        if !t0.is_finite() {
            return Err(BlockError::InvalidStep("start time must be finite".into()));
        }
        let motors = motor_rolls(&machine);
        let inputs = rest_inputs(&machine, &laws, &motors);
        let n = motors.len();
        let r_est = params.rolls.iter().map(|l| l.R_est0).collect();
        let v_stop = inputs.v_ref;
        Ok(TensionPi {
            machine,
            motors,
            params,
            laws,
            state: TensionPiState {
                t: t0,
                inputs,
                integral: vec![0.0; n],
                limited: vec![false; n],
                acceleration: 0.0,
                integral_x: vec![0.0; n],
                R_est: r_est,
                break_timer: 0.0,
                broken: false,
                v_stop,
            },
        })
    }

    pub fn parameters(&self) -> &TensionPiParameters {
        &self.params
    }

    /// Web-order indices of the rolls whose torques [`TensionPi::outputs`] gives.
    pub fn motors(&self) -> &[usize] {
        &self.motors
    }

    /// Tunable parameters (gains, limits, set-points, taper): validated as a
    /// whole, nothing applied on error; the modes and controlled spans are
    /// fixed for a run.
    pub fn set_parameters(&mut self, params: TensionPiParameters) -> Result<(), BlockError> {
        params
            .validate(&self.machine)
            .map_err(BlockError::Invalid)?;
        let structure = |p: &TensionPiParameters| -> Vec<(LoopMode, usize)> {
            p.rolls.iter().map(|l| (l.mode, l.span)).collect()
        };
        if structure(&params) != structure(&self.params) {
            return Err(BlockError::Invalid(vec![field_error(
                "mode",
                "the loop modes and controlled spans are fixed for a run",
            )]));
        }
        self.params = params;
        Ok(())
    }

    /// Starts the acceleration filter in steady state at the current
    /// `v_ref_rate`, as at the start of a run (the integrators start at 0).
    pub fn settle_acceleration_filter(&mut self) {
        self.state.acceleration = self.state.inputs.v_ref_rate;
    }

    /// The acceleration the inertia compensation uses (module docs).
    pub(super) fn compensated_acceleration(&self) -> f64 {
        if self.params.T_acc > 0.0 {
            self.state.acceleration
        } else {
            self.state.inputs.v_ref_rate
        }
    }

    /// Set-points in effect: `T_ref`, tapered on the last span by the
    /// rewinder's measured radius.
    fn set_points(&self) -> Vec<f64> {
        let mut t_set = self.params.T_ref.clone();
        let last_roll = self.machine.rolls.len() - 1;
        let rewinder = self
            .motors
            .iter()
            .position(|&k| k == last_roll && self.machine.rolls[k].kind == RollKind::Rewinder);
        if let (Some(m), Some(t)) = (rewinder, t_set.last_mut()) {
            *t = self
                .params
                .taper
                .set_point(*t, self.state.inputs.rolls[m].R);
        }
        t_set
    }

    fn terms(&self, t_set: &[f64]) -> Vec<LoopTerms> {
        let m = &self.machine;
        let ns = m.spans.len();
        let u = &self.state.inputs;
        let broken = self.state.broken;
        // After a web break every loop follows the stop ramp (winder.rs).
        let (v, accel) = if broken {
            (self.state.v_stop, self.stop_rate())
        } else {
            (u.v_ref, self.compensated_acceleration())
        };
        self.motors
            .iter()
            .enumerate()
            .map(|(i, &k)| {
                let l = &self.params.rolls[i];
                let meas = u.rolls[i];
                let (r, j) = self.radius_and_inertia(i);
                let t_down = if k < ns { t_set[k] } else { 0.0 };
                let t_up = if k > 0 { t_set[k - 1] } else { 0.0 };
                let mut base = if broken { 0.0 } else { r * (t_up - t_down) };
                if self.params.inertia_compensation {
                    let dr = roll::radius_rate(&m.rolls[k], m.web.h, meas.omega);
                    base += j * (accel / r - v * dr / (r * r));
                }
                base += winder::friction(l.tau_c, l.b_f, meas.omega, self.params.friction_eps);
                let mode = self.mode(i);
                let (g, e) = match mode {
                    LoopMode::Speed => (1.0, v - r * meas.omega),
                    LoopMode::Dancer => (1.0, v + self.trim(i) - r * meas.omega),
                    LoopMode::Tension => {
                        // Pulling the upstream span raises its tension; braking
                        // the downstream one raises that.
                        let sign = if l.span + 1 == k { 1.0 } else { -1.0 };
                        (sign * r, t_set[l.span] - self.measured_tension(i))
                    }
                };
                LoopTerms {
                    pi: self.scheduled_pi(i, mode, v),
                    base,
                    g,
                    e,
                }
            })
            .collect()
    }
}

impl Block for TensionPi {
    type Inputs = LineInputs;
    type Outputs = TensionPiOutputs;
    type State = TensionPiState;

    fn time(&self) -> f64 {
        self.state.t
    }

    fn set_inputs(&mut self, inputs: &LineInputs) -> Result<(), BlockError> {
        inputs
            .validate(&self.machine, &self.motors)
            .map_err(BlockError::Invalid)?;
        winder::validate_inputs(&self.machine, &self.motors, inputs)
            .map_err(BlockError::Invalid)?;
        self.state.inputs = inputs.clone();
        Ok(())
    }

    fn outputs(&self) -> TensionPiOutputs {
        let t_set = self.set_points();
        let commands: Vec<_> = self
            .terms(&t_set)
            .iter()
            .zip(&self.state.integral)
            .map(|(l, &i)| l.pi.command(l.base, l.g, l.e, i))
            .collect();
        TensionPiOutputs {
            tau: commands.iter().map(|c| c.u).collect(),
            limited: commands.iter().map(|c| c.limited()).collect(),
            F: self.dancer_forces(&t_set),
            T_set: t_set,
            R_est: self.state.R_est.clone(),
            web_break: self.state.broken,
            v_line_ref: if self.state.broken {
                self.state.v_stop
            } else {
                self.state.inputs.v_ref
            },
        }
    }

    fn step(&mut self, t: f64, h: f64) -> Result<Vec<LimitNotice>, BlockError> {
        check_step(self.state.t, t, h)?;
        let t_set = self.set_points();
        let terms = self.terms(&t_set);
        let mut notices = Vec::new();
        for (i, l) in terms.iter().enumerate() {
            let integral = self.state.integral[i];
            let cmd = l.pi.command(l.base, l.g, l.e, integral);
            let limited = cmd.limited();
            if limited && !self.state.limited[i] {
                let name = &self.machine.rolls[self.motors[i]].name;
                let (which, limit) = if cmd.v > cmd.u {
                    ("tau_max", l.pi.u_max)
                } else {
                    ("tau_min", l.pi.u_min)
                };
                let what = match self.mode(i) {
                    LoopMode::Speed => "speed loop".to_string(),
                    LoopMode::Dancer => "dancer-trimmed speed loop".to_string(),
                    LoopMode::Tension => format!(
                        "tension loop on {}",
                        Machine::span_name(self.params.rolls[i].span)
                    ),
                };
                notices.push(LimitNotice {
                    variable: format!("{name}.{which}"),
                    message: format!(
                        "{name}.{which} = {limit:.3} N.m is too low: the {what} asks {:.3} N.m \
                         at t = {:.4} s; the command is held at the limit (back-calculation \
                         anti-windup) and the loop does not regulate until it leaves it",
                        cmd.v, self.state.t
                    ),
                });
            }
            self.state.limited[i] = limited;
            self.state.integral[i] = l.pi.advance(l.base, l.g, l.e, integral, h);
            self.advance_trim(i, limited, h);
        }
        self.advance_estimates(h);
        notices.extend(self.detect_break(&t_set, h));
        // The lag over the step with the rate held; with no filter the state
        // follows the rate, so that turning the filter on starts from it.
        let rate = self.state.inputs.v_ref_rate;
        let a = self.state.acceleration;
        self.state.acceleration = if self.params.T_acc > 0.0 {
            a - (rate - a) * crate::math::exp_m1(-h / self.params.T_acc)
        } else {
            rate
        };
        self.state.t += h;
        Ok(notices)
    }

    fn snapshot(&self) -> TensionPiState {
        self.state.clone()
    }

    fn restore(&mut self, state: &TensionPiState) {
        self.state = state.clone();
    }
}
