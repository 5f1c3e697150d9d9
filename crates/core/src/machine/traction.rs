//! Traction on a roll (LINES.md §3): the keys `mu`, `mu_k`, `beta`, `nip`
//! of a roll and `sigma_air`, `eta_air` of the web, their rows and the
//! rules between them.

use super::line_rows::{on, row};
use super::parameters::{Access, ParameterRow, Rolls};
use super::value::{Range, Value};
use super::{Machine, Roll};
use crate::numbers::Short;

/// The air's viscosity when `web.eta_air` is left out (Pa.s, air at 20 C).
pub const ETA_AIR: f64 = 1.8e-5;

impl Roll {
    /// The roll gives a friction coefficient: the web may slip on it.
    pub fn has_traction(&self) -> bool {
        self.mu.is_some()
    }
    /// A nip presses the web on it (input `<name>.N_nip`).
    pub fn has_nip(&self) -> bool {
        self.nip == Some(true)
    }
    /// `mu_k`, default `mu` (`None` without `mu`).
    pub fn kinetic_friction(&self) -> Option<f64> {
        self.mu_k.or(self.mu)
    }
}

impl Machine {
    /// The rolls with traction (`mu`), in web order.
    pub fn traction_rolls(&self) -> impl Iterator<Item = usize> + '_ {
        self.rolls
            .iter()
            .enumerate()
            .filter(|(_, r)| r.has_traction())
            .map(|(k, _)| k)
    }

    /// The rules of LINES.md §3 between fields.
    pub(super) fn validate_traction(&self, err: &mut dyn FnMut(String, String)) {
        let geometry = self.has_geometry();
        for r in &self.rolls {
            let f = |key: &str| format!("{}.{}", r.name, key);
            let Some(mu) = r.mu else {
                for (key, given) in [
                    ("mu_k", r.mu_k.is_some()),
                    ("beta", r.beta.is_some()),
                    ("nip", r.nip.is_some()),
                ] {
                    if given {
                        err(
                            f(key),
                            "a traction key on a roll without mu (the web never slips there)"
                                .into(),
                        );
                    }
                }
                continue;
            };
            if r.kind.is_winder() {
                err(
                    f("mu"),
                    "a winder winds the web on or off: it has no wrap to slip over".into(),
                );
            }
            if let Some(mu_k) = r.mu_k {
                if mu_k > mu {
                    err(
                        f("mu_k"),
                        format!(
                            "{} exceeds mu = {}: the kinetic coefficient must not exceed the \
                             static one, or the web could not grip again (LINES.md §3)",
                            Short(mu_k),
                            Short(mu)
                        ),
                    );
                }
            }
            match (geometry, r.beta) {
                (false, None) => err(
                    f("beta"),
                    "required with mu on a machine without geometry (x, y, wrap): the wrap \
                     angle has nowhere else to come from"
                        .into(),
                ),
                (true, Some(_)) => err(
                    f("beta"),
                    "the geometry (x, y, wrap) gives the wrap angle: leave beta out".into(),
                ),
                _ => {}
            }
            if r.has_nip() && r.is_dancer() {
                err(
                    f("nip"),
                    "a dancer's roll has no nip here (its loading input is the dancer's)".into(),
                );
            }
        }
        if !self.parameters.r2r_coupled && self.traction_rolls().next().is_some() {
            err(
                "r2r_coupled".into(),
                "false is not available with mu: prescribed transport holds the tensions, \
                 and the web slips with them"
                    .into(),
            );
        }
        if self.web.sigma_air.is_some() && self.traction_rolls().next().is_none() {
            err(
                "web.sigma_air".into(),
                "air entrainment scales the friction of rolls with mu, and no roll gives it".into(),
            );
        }
        if self.web.eta_air.is_some() && self.web.sigma_air.is_none() {
            err(
                "web.eta_air".into(),
                "the air's viscosity, without web.sigma_air (no air entrainment)".into(),
            );
        }
    }
}

pub const MU: ParameterRow = ParameterRow {
    range: Range::POSITIVE,
    variability: super::Variability::Fixed,
    description: "static friction coefficient between web and roll (LINES.md §3)",
    ..row(
        "mu",
        "1",
        on(
            Rolls::Traction,
            |r| r.mu.map(Value::Real),
            |r, v| v.real().map(|x| r.mu = Some(x)),
        ),
    )
};
pub const MU_K: ParameterRow = ParameterRow {
    range: Range::POSITIVE,
    variability: super::Variability::Fixed,
    description: "kinetic friction coefficient while the web slips (default mu, at most mu)",
    ..row(
        "mu_k",
        "1",
        on(
            Rolls::Traction,
            |r| r.kinetic_friction().map(Value::Real),
            |r, v| v.real().map(|x| r.mu_k = Some(x)),
        ),
    )
};
pub const BETA: ParameterRow = ParameterRow {
    range: Range {
        max: Some(2.0 * std::f64::consts::PI),
        max_exclusive: false,
        ..Range::POSITIVE
    },
    variability: super::Variability::Fixed,
    description: "wrap angle of the web on the roll (a machine without geometry)",
    ..row(
        "beta",
        "rad",
        on(
            Rolls::WrapAngle,
            |r| r.beta.map(Value::Real),
            |r, v| v.real().map(|x| r.beta = Some(x)),
        ),
    )
};

/// `web.sigma_air`: in the table when the description gives it.
pub const SIGMA_AIR: ParameterRow = ParameterRow {
    range: Range::POSITIVE,
    description: "combined rms roughness of web and rolls: the air film scales the friction by clamp((3*sigma_air - h_air)/(2*sigma_air), 0, 1) (LINES.md §3)",
    ..row(
        "web.sigma_air",
        "m",
        Access::MachineIf(
            |m| m.web.sigma_air.map(Value::Real),
            |m, v| v.real().map(|x| m.web.sigma_air = Some(x)),
        ),
    )
};

/// `web.eta_air`: in the table of a machine with air entrainment.
pub const ETA_AIR_ROW: ParameterRow = ParameterRow {
    range: Range::POSITIVE,
    description: "viscosity of the entrained air",
    ..row(
        "web.eta_air",
        "Pa.s",
        Access::MachineIf(
            |m| {
                m.web
                    .sigma_air
                    .map(|_| Value::Real(m.web.eta_air.unwrap_or(ETA_AIR)))
            },
            |m, v| v.real().map(|x| m.web.eta_air = Some(x)),
        ),
    )
};
