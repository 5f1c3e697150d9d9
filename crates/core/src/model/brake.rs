//! A braked idler's stiction (MODEL.md §2) as switches of (t, y), as the
//! traction's are (`traction_switches.rs`): a turning roll whose speed
//! crosses 0 is held where the torque on it is within its breakaway
//! torque `C_static`, a held one breaks away where the torque reaches it.
//! Both read one evaluation of the model at (t, y), so they see the
//! tensions exactly as the right-hand side does.

use super::switches::LineEvent;
use super::{Buffers, Model};

impl Model {
    /// Brake `j`'s roll (machine index) and its breakaway torque.
    fn brake_roll(&self, j: usize) -> Option<(usize, f64)> {
        let k = self.machine.braked_rolls().nth(j)?;
        Some((k, self.machine.rolls[k].C_static?))
    }

    /// The torque on roll `k` at (t, y) but its Coulomb friction:
    /// `R*(T_down - T_up) + tau - b_v*Omega` (an idler has no `dJ/dt`).
    /// A braked roll is an idler (validation): both spans exist.
    pub fn brake_torque_at(&self, t: f64, k: usize, y: &[f64]) -> f64 {
        self.brake_torque_in(k, &self.evaluated(t, y))
    }

    /// [`Model::brake_torque_at`] from the evaluation `sc` at (t, y).
    fn brake_torque_in(&self, k: usize, sc: &Buffers<f64>) -> f64 {
        let st = &sc.rolls[k];
        let (t_up, t_down) = (sc.spans[k - 1].tension, sc.spans[k].tension);
        st.r * (t_down - t_up) + st.tau - self.machine.rolls[k].b_v * st.omega
    }

    /// The switch of brake `j` at (t, y): held, `C_static - |torque|`;
    /// turning in sense `s`, `s*Omega`, or where the roll is exactly at
    /// rest (just broken away) `s*torque - C`, the side its acceleration
    /// takes it to. Both `>= 0` while the mode holds.
    /// `evaluation`: the one at (t, y), if at hand.
    pub(super) fn brake_indicator(
        &self,
        t: f64,
        j: usize,
        y: &[f64],
        evaluation: Option<&Buffers<f64>>,
    ) -> f64 {
        let Some((k, c_static)) = self.brake_roll(j) else {
            return 1.0;
        };
        let torque = || self.evaluated_or(t, y, evaluation, |sc| self.brake_torque_in(k, sc));
        match self.modes.brake[j] {
            0 => c_static - torque().abs(),
            s => {
                let s = f64::from(s);
                let omega = y[self.layout.omega(k)];
                if omega != 0.0 {
                    s * omega
                } else {
                    s * torque() - self.machine.rolls[k].C
                }
            }
        }
    }

    /// At a switch: a held roll whose torque has reached `C_static` breaks
    /// away in the torque's sense; a turning one that has come to rest
    /// (its `Omega := 0`, the located crossing's last bit) is held if the
    /// torque there is within `C_static`, and else turns the other way at
    /// once (held and broken away in one event).
    pub(super) fn apply_brake_switches(&mut self, t: f64, y: &mut [f64]) -> Vec<LineEvent> {
        let mut events = Vec::new();
        for j in 0..self.modes.brake.len() {
            let Some((k, c_static)) = self.brake_roll(j) else {
                continue;
            };
            let sense = |torque: f64| if torque > 0.0 { 1 } else { -1 };
            let mode = self.modes.brake[j];
            if mode == 0 {
                let torque = self.brake_torque_at(t, k, y);
                if c_static - torque.abs() >= 0.0 {
                    continue;
                }
                let turning = sense(torque);
                self.modes.brake[j] = turning;
                events.push(LineEvent::BrokeAway { roll: k, turning });
                continue;
            }
            if self.brake_indicator(t, j, y, None) >= 0.0 {
                continue;
            }
            y[self.layout.omega(k)] = 0.0;
            let torque = self.brake_torque_at(t, k, y);
            events.push(LineEvent::Held { roll: k });
            if torque.abs() <= c_static {
                self.modes.brake[j] = 0;
            } else {
                let turning = sense(torque);
                self.modes.brake[j] = turning;
                events.push(LineEvent::BrokeAway { roll: k, turning });
            }
        }
        events
    }
}
