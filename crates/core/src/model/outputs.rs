//! The outputs of FMU.md "Outputs" and LINES.md §2, §4 as records: one per
//! span, roll, dancer and load cell, with their real values in the order
//! of the keys (`keys.rs`).

/// Outputs of one span (FMU.md "Outputs").
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[allow(non_snake_case)]
pub struct SpanOutputs {
    pub T: f64,
    pub v: f64,
    pub v_star: f64,
    pub w_25: f64,
    pub w_50: f64,
    pub w_75: f64,
    pub w_probe: f64,
    pub w_50_rel: f64,
    pub E: f64,
    pub f1: f64,
    pub slack: bool,
    /// The span has broken (LINES.md §5).
    pub broken: bool,
}

/// Outputs of one dancer (LINES.md §2).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[allow(non_snake_case)]
pub struct DancerOutputs {
    pub q: f64,
    pub qdot: f64,
    /// The web's force along `dc/dq` (N, or N m for a pendulum).
    pub F_web: f64,
    /// -1 at `q_min`, 0 free, +1 at `q_max`.
    pub at_stop: i32,
}

impl DancerOutputs {
    /// From the real outputs in the order of [`DancerOutput::REAL`].
    pub(super) fn from_values(v: [f64; 3], at_stop: i32) -> DancerOutputs {
        DancerOutputs {
            q: v[0],
            qdot: v[1],
            F_web: v[2],
            at_stop,
        }
    }

    /// The real outputs in the order of [`DancerOutput::REAL`].
    pub fn values(&self) -> [f64; 3] {
        [self.q, self.qdot, self.F_web]
    }
}

/// Outputs of one load cell (LINES.md §4).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[allow(non_snake_case)]
pub struct LoadCellOutputs {
    /// The web's force on the roll (N).
    pub F_x: f64,
    pub F_y: f64,
    /// Its component along the measuring axis, after the lag.
    pub F_lc: f64,
    /// The tension an indicator calibrated for equal tensions shows.
    pub T_ind: f64,
}

impl LoadCellOutputs {
    pub(super) fn from_values(v: [f64; 4]) -> LoadCellOutputs {
        LoadCellOutputs {
            F_x: v[0],
            F_y: v[1],
            F_lc: v[2],
            T_ind: v[3],
        }
    }

    /// The outputs in the order of [`LoadCellOutput::ALL`].
    pub fn values(&self) -> [f64; 4] {
        [self.F_x, self.F_y, self.F_lc, self.T_ind]
    }
}

/// Outputs of one roll (FMU.md "Outputs"); `tau_motor` is 0 for idlers.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[allow(non_snake_case)]
pub struct RollOutputs {
    pub omega: f64,
    pub theta: f64,
    pub R: f64,
    pub J: f64,
    pub V: f64,
    pub tau_motor: f64,
}

#[derive(Debug, Clone, PartialEq, Default)]
pub struct Outputs {
    pub spans: Vec<SpanOutputs>,
    pub rolls: Vec<RollOutputs>,
    /// One per dancer, in web order (empty without dancers).
    pub dancers: Vec<DancerOutputs>,
    /// One per load cell, in web order.
    pub load_cells: Vec<LoadCellOutputs>,
    /// One per roll with traction, in web order (LINES.md §3).
    pub traction: Vec<TractionOutputs>,
}

/// Outputs of one roll with traction (LINES.md §3).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[allow(non_snake_case)]
pub struct TractionOutputs {
    /// The web's speed over the roll (its surface speed while sticking).
    pub V_web: f64,
    /// 0 sticking, +1 the roll faster than the web, -1 slower.
    pub slip: i32,
    /// The coefficient in use (`mu` sticking, `mu_k` slipping, air-scaled).
    pub mu_eff: f64,
    /// The air film's thickness (0 without air entrainment).
    pub h_air: f64,
    /// Air entrainment is on: `h_air` is one of the outputs.
    pub air: bool,
}

impl TractionOutputs {
    pub(super) fn from_values(v: [f64; 3], slip: i32, air: bool) -> TractionOutputs {
        TractionOutputs {
            V_web: v[0],
            slip,
            mu_eff: v[1],
            h_air: v[2],
            air,
        }
    }

    /// The real outputs in the order of [`TractionOutput::REAL`] (`h_air`
    /// only with air entrainment).
    pub fn values(&self) -> impl Iterator<Item = f64> {
        let n = if self.air { 3 } else { 2 };
        [self.V_web, self.mu_eff, self.h_air].into_iter().take(n)
    }
}

impl SpanOutputs {
    /// From the real outputs in the order of [`SpanOutput::REAL`].
    pub(super) fn from_values(v: [f64; 10], slack: bool, broken: bool) -> SpanOutputs {
        SpanOutputs {
            T: v[0],
            v: v[1],
            v_star: v[2],
            w_25: v[3],
            w_50: v[4],
            w_75: v[5],
            w_probe: v[6],
            w_50_rel: v[7],
            E: v[8],
            f1: v[9],
            slack,
            broken,
        }
    }

    /// The real outputs in the order of [`SpanOutput::REAL`] (tested in
    /// `keys.rs`).
    pub fn values(&self) -> [f64; 10] {
        [
            self.T,
            self.v,
            self.v_star,
            self.w_25,
            self.w_50,
            self.w_75,
            self.w_probe,
            self.w_50_rel,
            self.E,
            self.f1,
        ]
    }
}

impl RollOutputs {
    /// From the outputs in the order of [`RollOutput::ALL`].
    pub(super) fn from_values(v: [f64; 6]) -> RollOutputs {
        RollOutputs {
            omega: v[0],
            theta: v[1],
            R: v[2],
            J: v[3],
            V: v[4],
            tau_motor: v[5],
        }
    }

    /// The outputs in the order of [`RollOutput::ALL`].
    pub fn values(&self) -> [f64; 6] {
        [
            self.omega,
            self.theta,
            self.R,
            self.J,
            self.V,
            self.tau_motor,
        ]
    }
}
