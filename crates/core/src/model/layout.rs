//! Where each state lives in the state vector.
//!
//! Order: for every roll `(theta_k, Omega_k)`, then for every span its
//! elastic tension `T~_i`, then for every span its string block
//! `w_1..w_{n-1}, wdot_1..wdot_{n-1}` followed by `w_n` when the span has
//! boundary control, then the upstream control displacement `z_0` when the
//! span has upstream boundary control (MODEL.md §4). A modal string
//! (`string_model = "modal"`) has the same block with the `K` sine
//! coefficients `q_1..q_K` and the velocity's `r_1..r_K` in place of the
//! nodes (docs/model.md "The modal string").

use crate::machine::{Machine, StringModel};

/// Kind of a state, for per-kind absolute tolerances (FMU.md).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StateKind {
    Angle,
    Speed,
    Tension,
    Displacement,
    Velocity,
    /// A dancer's coordinate `q` (m or rad).
    DancerPosition,
    /// Its rate `q'`.
    DancerSpeed,
    /// A load cell's lagged force `F_lc` (N).
    Force,
}

/// Offsets of one span's string block.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StringBlock {
    /// First interior displacement `w_1`; `w_j` at `w + j - 1`.
    pub w: usize,
    /// First interior velocity `wdot_1`; `wdot_j` at `wdot + j - 1`.
    pub wdot: usize,
    /// The downstream end node `w_n` when boundary control makes it a state.
    pub w_end: Option<usize>,
    /// The upstream end's control displacement `z_0 = w_0 - (roll-borne
    /// source + disturbance)` when upstream boundary control makes it a state.
    pub w_start: Option<usize>,
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct StateLayout {
    /// Grid intervals per span (also the nodes a modal string's outputs
    /// are read at).
    pub n: usize,
    /// Sine modes per span when the strings are modal, else `None`.
    pub modes: Option<usize>,
    pub rolls: usize,
    pub spans: usize,
    /// One block per span.
    pub strings: Vec<StringBlock>,
    /// Each dancer's `q` (its `q'` follows), in web order (LINES.md §2).
    pub dancers: Vec<usize>,
    /// Each load cell's lagged force, when it has a lag (LINES.md §4).
    pub cells: Vec<Option<usize>>,
    len: usize,
}

impl StateLayout {
    /// The layout of a validated machine (`n` in [2, 5000], see
    /// `crate::machine::PARAMETERS`); only [`crate::model::Model::new`]
    /// builds one, after validation.
    pub fn new(machine: &Machine, n: usize) -> StateLayout {
        let rolls = machine.rolls.len();
        let spans = machine.spans.len();
        // `K` in [1, 200] after validation; 1 rather than a panic otherwise.
        let modes = match machine.parameters.string_model {
            StringModel::Grid => None,
            StringModel::Modal => Some(usize::try_from(machine.parameters.K).unwrap_or(1).max(1)),
        };
        let nodes = modes.unwrap_or(n - 1);
        let mut next = 2 * rolls + spans;
        let mut strings = Vec::with_capacity(spans);
        for s in &machine.spans {
            let w = next;
            let wdot = w + nodes;
            next = wdot + nodes;
            let w_end = if s.has_boundary_control() {
                next += 1;
                Some(next - 1)
            } else {
                None
            };
            let w_start = if s.has_upstream_control() {
                next += 1;
                Some(next - 1)
            } else {
                None
            };
            strings.push(StringBlock {
                w,
                wdot,
                w_end,
                w_start,
            });
        }
        // The real line's states come after every state of the thesis's
        // line, so a machine without them has the layout it had.
        let mut dancers = Vec::new();
        for _ in machine.dancers() {
            dancers.push(next);
            next += 2;
        }
        let mut cells = Vec::new();
        for k in machine.load_cells() {
            if machine.rolls[k].tau_lc.unwrap_or(0.0) > 0.0 {
                cells.push(Some(next));
                next += 1;
            } else {
                cells.push(None);
            }
        }
        StateLayout {
            n,
            modes,
            rolls,
            spans,
            strings,
            dancers,
            cells,
            len: next,
        }
    }

    /// States in each half of a string block: the interior nodes `n - 1`,
    /// or the modes `K`.
    pub fn nodes(&self) -> usize {
        self.modes.unwrap_or(self.n - 1)
    }

    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Index of roll `k`'s angle.
    pub fn theta(&self, k: usize) -> usize {
        2 * k
    }

    /// Index of roll `k`'s angular speed.
    pub fn omega(&self, k: usize) -> usize {
        2 * k + 1
    }

    /// Index of span `i`'s elastic tension `T~_i`.
    pub fn tension(&self, i: usize) -> usize {
        2 * self.rolls + i
    }

    pub fn kinds(&self) -> Vec<StateKind> {
        let mut kinds = vec![StateKind::Displacement; self.len];
        for k in 0..self.rolls {
            kinds[self.theta(k)] = StateKind::Angle;
            kinds[self.omega(k)] = StateKind::Speed;
        }
        for i in 0..self.spans {
            kinds[self.tension(i)] = StateKind::Tension;
        }
        for b in &self.strings {
            for j in 0..self.nodes() {
                kinds[b.wdot + j] = StateKind::Velocity;
            }
        }
        for &q in &self.dancers {
            kinds[q] = StateKind::DancerPosition;
            kinds[q + 1] = StateKind::DancerSpeed;
        }
        for &f in self.cells.iter().flatten() {
            kinds[f] = StateKind::Force;
        }
        kinds
    }
}
