//! Numbers for people: times, tolerances and values in log messages and on
//! the documentation page, without the tails of binary rounding
//! (`t = 0.11 s`, not `t = 0.10999999999999999 s`).
//!
//! A value is rounded to [`SIGNIFICANT`] digits, then printed as the
//! shortest text of that rounded value: every digit a user typed or a
//! computation meant survives, the last one or two of the 17 that only
//! record how the sum was rounded do not. The modelDescription.xml keeps its
//! exact printing (`description::fmt_real`), which reads back bit for bit.

use std::fmt;

/// Significant digits kept. Binary tails show up from the 16th digit; 10
/// keeps a time of an hour to 1 µs.
pub const SIGNIFICANT: usize = 10;

/// `x` for display (see the module header). Works in `format!` arguments:
/// `format!("t = {} s", Short(t))`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Short(pub f64);

impl fmt::Display for Short {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&significant(self.0, SIGNIFICANT))
    }
}

/// `x` for display as a String (see [`Short`]).
pub fn short(x: f64) -> String {
    Short(x).to_string()
}

/// `x` rounded to `digits` significant digits (at least 1), in its
/// shortest text: for a tolerance or an estimate, where 3 or 4 digits say
/// all there is (`1.833e-9`, not `1.833333333e-9`).
pub fn significant(x: f64, digits: usize) -> String {
    let digits = digits.max(1);
    {
        if !x.is_finite() {
            return format!("{x}");
        }
        if x == 0.0 {
            return "0".to_string();
        }
        // `{:.9e}` rounds to 10 significant digits (correctly, by the
        // standard library); reading it back gives the rounded value.
        let rounded: f64 = format!("{x:.prec$e}", prec = digits - 1)
            .parse()
            .ok()
            // Near f64::MAX the rounded text reads back as infinity.
            .filter(|r: &f64| r.is_finite())
            .unwrap_or(x);
        if (1e-4..1e15).contains(&rounded.abs()) {
            format!("{rounded}")
        } else {
            format!("{rounded:e}")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn binary_tails_are_gone() {
        assert_eq!(short(0.1 + 0.01), "0.11");
        assert_eq!(short(0.10999999999999999), "0.11");
        assert_eq!(short(2.9999999999999997e-5), "3e-5");
        assert_eq!(short(0.1 + 0.2), "0.3");
        assert_eq!(short(-4.5), "-4.5");
        assert_eq!(short(1e-6), "1e-6");
        assert_eq!(short(117e9), "117000000000");
        assert_eq!(short(0.0), "0");
        assert_eq!(short(-0.0), "0");
        assert_eq!(short(f64::NAN), "NaN");
        assert_eq!(short(f64::NEG_INFINITY), "-inf");
    }

    #[test]
    fn meant_digits_stay() {
        // An hour in 1 ms steps keeps its milliseconds and microseconds.
        assert_eq!(short(3600.001), "3600.001");
        assert_eq!(short(3599.999999), "3599.999999");
        assert_eq!(short(0.000275), "0.000275");
        assert_eq!(short(1.234567891), "1.234567891");
        // Digits past the tenth are rounded, not cut.
        assert_eq!(short(1.23456789051), "1.234567891");
        assert_eq!(short(5e-324), "5e-324");
        assert_eq!(short(f64::MAX), "1.7976931348623157e308");
    }

    #[test]
    fn fewer_digits_for_estimates() {
        assert_eq!(significant(1.8333333333e-9, 4), "1.833e-9");
        assert_eq!(significant(8.810360676e-7, 4), "8.81e-7");
        assert_eq!(significant(2.9999999999999997e-5, 4), "3e-5");
        assert_eq!(significant(0.5, 0), "0.5");
    }
}
