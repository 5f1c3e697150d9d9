//! The traction switches (LINES.md §3) as functions of (t, y), as the
//! other line switches are (`switches.rs`): a sticking roll starts to slip
//! where the tension difference reaches the static limit, a slipping one
//! grips again where the web's speed crosses the roll's. Both read one
//! evaluation of the model at (t, y), so they see the web's speeds over
//! the slipping rolls exactly as the right-hand side does.

use super::evaluation::evaluate;
use super::traction::traction_limit;
use super::{Buffers, Model, NO_INPUT_DIRECTION};

/// What the evaluation at (t, y) says of one traction roll.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TractionReading {
    /// The tensions either side.
    pub t_up: f64,
    pub t_down: f64,
    /// The roll's surface speed and the web's over it.
    pub v_roll: f64,
    pub v_web: f64,
    /// The static limit `F_max(mu)` (air-scaled) and the kinetic one.
    pub static_limit: f64,
    pub kinetic_limit: f64,
}

impl Model {
    /// Everything but the string accelerations at (t, y) into fresh
    /// buffers (the model's own are `&mut`): what the switches and the
    /// checks after each step read where a roll slips.
    pub(super) fn evaluated(&self, t: f64, y: &[f64]) -> Buffers<f64> {
        let (nr, ns) = (self.machine.rolls.len(), self.machine.spans.len());
        let mut sc = Buffers::new(nr, ns, self.line.as_ref(), self.traction.as_ref());
        evaluate(
            &self.machine,
            (self.line.as_ref(), self.traction.as_ref()),
            &self.modes,
            &self.inertia,
            &self.grids,
            self.basis.as_ref(),
            &self.layout,
            &self.inputs,
            (&NO_INPUT_DIRECTION, &NO_INPUT_DIRECTION),
            t,
            y,
            &mut sc,
        );
        sc
    }

    /// `f` of the evaluation at (t, y): `evaluation` where one is at hand
    /// (a look at the line's, `LineSpans::evaluation`), else a fresh one.
    pub(super) fn evaluated_or<R>(
        &self,
        t: f64,
        y: &[f64],
        evaluation: Option<&Buffers<f64>>,
        f: impl FnOnce(&Buffers<f64>) -> R,
    ) -> R {
        match evaluation {
            Some(sc) => f(sc),
            None => f(&self.evaluated(t, y)),
        }
    }

    /// Some roll slips: the spans' tensions then depend on the web's speed
    /// over it, which only an evaluation gives.
    pub(super) fn any_slip(&self) -> bool {
        self.modes.slip.iter().any(|&s| s != 0)
    }

    /// Traction roll `j`'s reading at (t, y).
    pub fn traction_reading(&self, t: f64, j: usize, y: &[f64]) -> Option<TractionReading> {
        self.traction.as_ref()?.rolls.get(j)?;
        self.traction_reading_in(j, &self.evaluated(t, y))
    }

    /// [`Model::traction_reading`] from the evaluation `sc` at (t, y).
    pub(super) fn traction_reading_in(
        &self,
        j: usize,
        sc: &Buffers<f64>,
    ) -> Option<TractionReading> {
        let tr = self.traction.as_ref()?.rolls.get(j)?;
        let k = tr.roll;
        let st = &sc.traction[j];
        let (t_up, t_down) = (sc.spans[k - 1].tension, sc.spans[k].tension);
        let limit = |mu: f64| traction_limit(mu, st.beta, st.nip, t_up, t_down);
        Some(TractionReading {
            t_up,
            t_down,
            v_roll: sc.rolls[k].v,
            v_web: sc.rolls[k].vw,
            static_limit: limit(st.mu_static),
            kinetic_limit: limit(st.air_factor * tr.mu_k),
        })
    }

    /// The switch of traction roll `j` at (t, y): sticking,
    /// `F_max(mu) - |T_down - T_up|`; slipping, `sgn*(V_web - R*Omega)`
    /// with the sign of the slip (both > 0 while the mode holds).
    /// `evaluation`: the one at (t, y), if at hand.
    pub(super) fn traction_indicator(
        &self,
        t: f64,
        j: usize,
        y: &[f64],
        evaluation: Option<&Buffers<f64>>,
    ) -> f64 {
        let reading = self.evaluated_or(t, y, evaluation, |sc| self.traction_reading_in(j, sc));
        let Some(r) = reading else {
            return 1.0;
        };
        match self.modes.slip[j] {
            0 => r.static_limit - (r.t_down - r.t_up).abs(),
            s => -f64::from(s) * (r.v_web - r.v_roll),
        }
    }

    /// At a switch: a sticking roll whose tension difference has reached
    /// its static limit slips (the roll slower than the web where the
    /// downstream tension is the higher: -1), a slipping one whose web has
    /// come to the roll's speed grips. With `web.D = 0` and `mu_k < mu` the
    /// tensions jump onto the kinetic relation at an onset, the web length
    /// between them conserved (`L_up*dT~_up = -L_down*dT~_down`). Returns
    /// the rolls (machine index) that switched, with their new slip.
    pub(super) fn apply_traction_switches(&mut self, t: f64, y: &mut [f64]) -> Vec<(usize, i8)> {
        let mut switched = Vec::new();
        let Some(data) = self.traction.clone() else {
            return switched;
        };
        for (j, tr) in data.rolls.iter().enumerate() {
            let Some(r) = self.traction_reading(t, j, y) else {
                continue;
            };
            let k = tr.roll;
            let slip = self.modes.slip[j];
            if slip == 0 {
                let difference = r.t_down - r.t_up;
                if r.static_limit - difference.abs() >= 0.0 {
                    continue;
                }
                let new = if difference > 0.0 { -1 } else { 1 };
                self.modes.slip[j] = new;
                switched.push((k, new));
                if self.machine.web.D == 0.0 && tr.mu_k < tr.mu {
                    self.jump_onto_kinetic(t, j, k, new, y);
                }
            } else if -f64::from(slip) * (r.v_web - r.v_roll) < 0.0 {
                self.modes.slip[j] = 0;
                switched.push((k, 0));
            }
        }
        switched
    }

    /// The jump of the two tensions beside traction roll `j` (roll `k`)
    /// onto the kinetic relation with `D = 0` (LINES.md §3): with
    /// `x = dT~_up`, `dT~_down = -(L_up/L_down)*x`, and the relation
    /// `T_hi - e*T_lo = c` after the jump.
    fn jump_onto_kinetic(&mut self, t: f64, j: usize, k: usize, slip: i8, y: &mut [f64]) {
        let sc = self.evaluated(t, y);
        let st = &sc.traction[j];
        let Some(tr) = self.traction.as_ref().map(|d| &d.rolls[j]) else {
            return;
        };
        let mu = st.air_factor * tr.mu_k;
        let e = crate::math::exp(mu * st.beta);
        let c = 2.0 * mu * st.nip;
        let length = |i: usize| match &self.line {
            Some(_) => sc.paths[i].span.length,
            None => self.machine.spans[i].L,
        };
        let ratio = length(k - 1) / length(k);
        let (t_up, t_down) = (sc.spans[k - 1].tension, sc.spans[k].tension);
        let x = if slip < 0 {
            // The web faster than the roll: T_down - e*T_up = c.
            (t_down - e * t_up - c) / (e + ratio)
        } else {
            (e * t_down + c - t_up) / (1.0 + e * ratio)
        };
        y[self.layout.tension(k - 1)] += x;
        y[self.layout.tension(k)] -= ratio * x;
    }
}

impl Model {
    /// The first nip whose load input (LINES.md §3) is negative at one of
    /// `times` on the current ramp: its input's name and value there.
    pub fn negative_nip_load(&self, times: &[f64]) -> Option<(String, f64)> {
        let data = self.traction.as_ref()?;
        let i = &self.inputs;
        data.rolls.iter().filter(|r| r.nip).find_map(|r| {
            let k = r.roll;
            times.iter().find_map(|&t| {
                let (v, _) = super::ramp(&i.value.load, &i.rate.load, k, t - i.t0);
                (v < 0.0).then(|| (format!("{}.N_nip", self.machine.rolls[k].name), v))
            })
        })
    }
}
