//! Traction on the rolls (LINES.md §3): the capstan limit over the wrap
//! plus the nip, stick and slip, the web's speed over a slipping roll, and
//! the air film that takes traction away at speed.
//!
//! A sticking roll carries the web at its surface speed (the model as it
//! was). Over a slipping roll the web moves at its own speed `V_web`, the
//! value for which the kinetic relation
//! `T_down - T_up = sgn(V_web - R*Omega)*F_max(mu_k)` holds at every
//! instant. Each adjacent span's transmitted tension is linear in the web
//! speeds at its ends (Kelvin-Voigt, `web.D > 0`), so the relations of the
//! slipping rolls are one tridiagonal linear system in their speed
//! differences `dV = V_web - R*Omega`; with `D = 0` the tensions are states
//! and the relation holds through its rate, again linear in `dV` through
//! the tension equations. docs/model.md, "Traction", derives both.

use super::scalar::Scalar;
use crate::geometry::{wrap_angle, Vec2};
use crate::machine::{Machine, ETA_AIR};

/// One roll with traction.
#[derive(Debug, Clone, PartialEq)]
pub struct TractionRoll {
    /// Its roll's index.
    pub roll: usize,
    pub mu: f64,
    pub mu_k: f64,
    /// `beta` of a machine without geometry; `None`: from the path.
    pub beta: Option<f64>,
    /// A nip presses it (input `<name>.N_nip`, in the loads' slot).
    pub nip: bool,
}

/// Air entrainment's parameters (LINES.md §3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Air {
    /// `sigma_air` (m).
    pub roughness: f64,
    /// `eta_air` (Pa.s).
    pub viscosity: f64,
    /// The web's width `b` (m): the film sees the tension per width.
    pub width: f64,
}

/// What the description fixes of the machine's traction.
#[derive(Debug, Clone, PartialEq)]
pub struct TractionData {
    pub rolls: Vec<TractionRoll>,
    /// Each roll's entry in `rolls`.
    pub of_roll: Vec<Option<usize>>,
    pub air: Option<Air>,
}

impl TractionData {
    /// The traction of a validated machine; `None` where no roll gives `mu`.
    pub fn of(machine: &Machine) -> Option<TractionData> {
        let mut of_roll = vec![None; machine.rolls.len()];
        let mut rolls = Vec::new();
        for k in machine.traction_rolls() {
            let r = &machine.rolls[k];
            of_roll[k] = Some(rolls.len());
            rolls.push(TractionRoll {
                roll: k,
                mu: r.mu?,
                mu_k: r.kinetic_friction()?,
                beta: r.beta,
                nip: r.has_nip(),
            });
        }
        if rolls.is_empty() {
            return None;
        }
        let air = machine.web.sigma_air.map(|roughness| Air {
            roughness,
            viscosity: machine.web.eta_air.unwrap_or(ETA_AIR),
            width: machine.web.b,
        });
        Some(TractionData {
            rolls,
            of_roll,
            air,
        })
    }
}

/// One traction roll's quantities at one instant.
#[derive(Debug, Clone, Copy)]
pub struct TractionState<T> {
    /// The wrap angle.
    pub beta: T,
    /// The nip's load (0 without a nip) and its rate.
    pub nip: T,
    pub nip_rate: T,
    /// The air film's thickness (0 without air entrainment) and the factor
    /// it scales the coefficients by (1 without).
    pub h_air: T,
    pub air_factor: T,
    /// The coefficient in use: `mu` sticking, `mu_k` slipping, scaled.
    pub mu_eff: T,
    /// The static coefficient, scaled (the stick limit's).
    pub mu_static: T,
}

impl<T: Scalar> TractionState<T> {
    pub fn zero() -> Self {
        let z = T::cst(0.0);
        TractionState {
            beta: z,
            nip: z,
            nip_rate: z,
            h_air: z,
            air_factor: T::cst(1.0),
            mu_eff: z,
            mu_static: z,
        }
    }
}

/// The air film over a roll (Knox and Sweeney's foil bearing) and the
/// factor it scales friction by (Ducotey and Good), LINES.md §3:
/// `h = 0.643*R*(6*eta*U/T_w)^(2/3)`, `U` the mean of the web's and the
/// roll's surface speeds, `T_w = T_mean/b`; the factor
/// `clamp((3*sigma - h)/(2*sigma), 0, 1)`. No tension to press the web
/// down: the film is far thicker than any roughness (factor 0) as soon as
/// anything moves.
pub fn air_film<T: Scalar>(air: &Air, radius: T, speed: T, tension: T) -> (T, T) {
    let u = speed.abs();
    if u.re() == 0.0 {
        return (T::cst(0.0), T::cst(1.0));
    }
    // A floor of 1e-12 N/m keeps the film finite (and far beyond any
    // roughness) where no tension presses the web down.
    let per_width = (tension / air.width).max(1e-12);
    let h = radius * 0.643 * (u * (6.0 * air.viscosity) / per_width).pow_m(2.0 / 3.0);
    let s = air.roughness;
    let f = (-h + 3.0 * s) / (2.0 * s);
    let factor = if f.re() >= 1.0 {
        T::cst(1.0)
    } else {
        f.max(0.0)
    };
    (h, factor)
}

/// The traction limit `F_max = min(T_up, T_down)*(exp(mu*beta) - 1) +
/// 2*mu*N` (LINES.md §3).
#[inline]
pub fn traction_limit<T: Scalar>(mu: T, beta: T, nip: T, t_up: T, t_down: T) -> T {
    let lower = if t_up.re() <= t_down.re() {
        t_up
    } else {
        t_down
    };
    lower * ((mu * beta).exp_m() - 1.0) + mu * nip * 2.0
}

/// The wrap angle of roll `k` between the directions arriving and leaving.
pub fn path_wrap<T: Scalar>(d_in: Vec2<T>, d_out: Vec2<T>, sign: f64) -> T {
    wrap_angle(d_in, d_out, sign)
}

/// A span's transmitted tension (or, with `D = 0`, its rate) as a linear
/// function of the speed differences at its ends:
/// `base + up*dV_up + down*dV_down`.
#[derive(Debug, Clone, Copy)]
pub struct SpanLinear<T> {
    pub base: T,
    pub up: T,
    pub down: T,
}

/// The speed differences `dV_k = V_web - R*Omega` of every roll (0 where
/// the web sticks) for which each slipping roll's kinetic relation holds:
/// the tensions (`D > 0`) or their rates (`D = 0`, `rates`) are `spans`,
/// linear in `dV`; `right` the relation's right-hand side per traction
/// roll (`2*mu_k*N`, or its rate). `work` holds the elimination's factors
/// (one per roll). A slipping roll whose relation does not involve its own
/// speed (both spans slack) carries the web at its surface speed.
#[allow(clippy::too_many_arguments)]
pub fn slip_speeds<T: Scalar>(
    data: &TractionData,
    slip: &[i8],
    states: &[TractionState<T>],
    right: impl Fn(usize) -> T,
    spans: &[SpanLinear<T>],
    work: &mut [(T, T)],
    dv: &mut [T],
) {
    let zero = T::cst(0.0);
    let nr = dv.len();
    // Thomas's elimination on rows a*dV_{k-1} + b*dV_k + c*dV_{k+1} = d;
    // a sticking roll's row is dV_k = 0. Each row is weakly diagonally
    // dominant (|b| = |a| + |c| when both spans are taut), and the winders'
    // rows are identities, so no pivoting is needed.
    let mut prev = (zero, zero);
    for k in 0..nr {
        let row = data.of_roll[k].and_then(|j| {
            let s = -slip[j];
            if s == 0 || k == 0 || k + 1 >= nr {
                return None;
            }
            let st = &states[j];
            let e = (st.mu_eff * st.beta).exp_m();
            // s = +1: T_down - e*T_up = c; s = -1: T_up - e*T_down = c.
            let (p, q) = if s > 0 {
                (T::cst(1.0), -e)
            } else {
                (-e, T::cst(1.0))
            };
            let (lo, hi) = (&spans[k - 1], &spans[k]);
            let a = q * lo.up;
            let b = q * lo.down + p * hi.up;
            let c = p * hi.down;
            let d = right(j) - q * lo.base - p * hi.base;
            (b.re() != 0.0).then_some((a, b, c, d))
        });
        let (a, b, c, d) = row.unwrap_or((zero, T::cst(1.0), zero, zero));
        let m = b - a * prev.0;
        prev = (c / m, (d - a * prev.1) / m);
        work[k] = prev;
    }
    let mut next = zero;
    for k in (0..nr).rev() {
        let (c, d) = work[k];
        next = d - c * next;
        dv[k] = next;
    }
}

/// One traction pass of an evaluation, after the tensions at the rolls'
/// surface speeds: each traction roll's wrap (`beta_of`), nip load, air
/// film and coefficient; then, if any roll slips, the web's speed over it
/// (`sc.rolls[k].vw`) from the spans' linear forms (`linear`: tensions for
/// `D > 0`, their rates for `D = 0`). Returns whether any roll slips: the
/// caller then forms the spans' tensions again from `vw`.
#[allow(clippy::too_many_arguments)]
pub(super) fn traction_pass<T: Scalar>(
    data: &TractionData,
    modes: &super::line::Modes,
    inputs: &super::InputRamp,
    (du, du_rate): (&super::InputValues, &super::InputValues),
    dt: f64,
    rate_form: bool,
    sc: &mut super::Buffers<T>,
    beta_of: impl Fn(usize, &super::Buffers<T>) -> T,
    linear: impl Fn(usize, &super::Buffers<T>) -> SpanLinear<T>,
) -> bool {
    let zero = T::cst(0.0);
    let mut any = false;
    for (j, tr) in data.rolls.iter().enumerate() {
        let k = tr.roll;
        let beta = match tr.beta {
            Some(b) => T::cst(b),
            None => beta_of(k, sc),
        };
        let (nip, nip_rate) = if tr.nip {
            let (v, r) = super::ramp(&inputs.value.load, &inputs.rate.load, k, dt);
            (
                super::evaluation::input(v, &du.load, k),
                super::evaluation::input(r, &du_rate.load, k),
            )
        } else {
            (zero, zero)
        };
        let (h_air, factor) = match &data.air {
            Some(air) => {
                let roll = &sc.rolls[k];
                let t_mean = (sc.spans[k - 1].tension + sc.spans[k].tension) * 0.5;
                air_film(air, roll.r, (roll.vw + roll.v) * 0.5, t_mean)
            }
            None => (zero, T::cst(1.0)),
        };
        let slipping = modes.slip.get(j).copied().unwrap_or(0) != 0;
        any |= slipping;
        let mu_static = factor * tr.mu;
        sc.traction[j] = TractionState {
            beta,
            nip,
            nip_rate,
            h_air,
            air_factor: factor,
            mu_eff: if slipping {
                factor * tr.mu_k
            } else {
                mu_static
            },
            mu_static,
        };
    }
    if !any {
        return false;
    }
    for i in 0..sc.spans.len() {
        sc.linear[i] = linear(i, sc);
    }
    let super::Buffers {
        traction,
        linear,
        solve,
        slip_dv,
        ..
    } = sc;
    let right = |j: usize| {
        let st = &traction[j];
        let n = if rate_form { st.nip_rate } else { st.nip };
        st.mu_eff * n * 2.0
    };
    slip_speeds(data, &modes.slip, traction, right, linear, solve, slip_dv);
    for (k, roll) in sc.rolls.iter_mut().enumerate() {
        if data.of_roll[k].is_some_and(|j| modes.slip[j] != 0) {
            roll.vw = roll.v + sc.slip_dv[k];
        }
    }
    true
}
