//! Every unit the variable rows use, with its SI base-unit exponents.

/// Unit name and exponents of (kg, m, s, rad).
pub const UNITS: [(&str, [i32; 4]); 29] = [
    ("1", [0, 0, 0, 0]),
    ("1/s", [0, 0, -1, 0]),
    ("1/s2", [0, 0, -2, 0]),
    ("Hz", [0, 0, -1, 0]),
    ("J", [1, 2, -2, 0]),
    ("N", [1, 1, -2, 0]),
    ("N.m", [1, 2, -2, 0]),
    ("N.m/rad", [1, 2, -2, -1]),
    ("N.m.s/m", [1, 1, -1, 0]),
    ("N.m.s/rad", [1, 2, -1, -1]),
    ("N.m/s", [1, 2, -3, 0]),
    ("N.s", [1, 1, -1, 0]),
    ("N.s/m", [1, 0, -1, 0]),
    ("N/m", [1, 0, -2, 0]),
    ("N/s", [1, 1, -3, 0]),
    ("N.s/m2", [1, -1, -1, 0]),
    ("Pa", [1, -1, -2, 0]),
    ("Pa.s", [1, -1, -1, 0]),
    ("kg", [1, 0, 0, 0]),
    ("kg.m2", [1, 2, 0, 0]),
    ("kg/m3", [1, -3, 0, 0]),
    ("m", [0, 1, 0, 0]),
    ("m/s", [0, 1, -1, 0]),
    ("m/s2", [0, 1, -2, 0]),
    ("rad", [0, 0, 0, 1]),
    ("deg", [0, 0, 0, 1]),
    ("s", [0, 0, 1, 0]),
    ("rad/s", [0, 0, -1, 1]),
    ("rad/s2", [0, 0, -2, 1]),
];

/// The units of [`UNITS`] that are a multiple of their base units: the
/// value in base units is `factor * value` (FMI 2.0's `BaseUnit factor`).
pub const FACTORS: [(&str, f64); 1] = [("deg", std::f64::consts::PI / 180.0)];

/// The factor of `unit` to its base units, where it is not 1.
pub fn factor(unit: &str) -> Option<f64> {
    FACTORS.iter().find(|(n, _)| *n == unit).map(|(_, f)| *f)
}
