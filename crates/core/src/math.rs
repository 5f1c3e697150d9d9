//! The transcendental functions of the model, the controllers and the
//! solver, in one place, all from the `libm` crate (the pure-Rust port of
//! musl's libm).
//!
//! Why not `f64::sin` and friends: `std` calls the platform's C library
//! (glibc on linux64, msvcrt through mingw on win64), and those round `sin`,
//! `cos`, `exp`, `expm1` and `pow` differently in the last bit. An FMU's
//! linux64 and win64 binaries then drift apart from the first step (1.3e-9
//! of the string displacements over the golden one-span ramp,
//! docs/platforms.md). Compiled from the same Rust source into both, these
//! give the same bits everywhere; `tests/fmu_platforms.rs` checks the two
//! binaries agree.
//!
//! What needs no routing: `sqrt`, `abs`, `max`, `floor`, `signum`,
//! `clamp` are exact in IEEE 754 (one instruction or bit operations), and
//! `powi` is multiplications in a fixed order (LLVM expands a constant
//! exponent, and compiler-rt's `__powidf2`, which Rust's runtime carries on
//! every target, squares in the same sequence), so neither depends on a C
//! library. The test `tests::f64_path_calls_no_platform_math` keeps every
//! file of the f64 path (model, controllers, solver, simulation, exchange,
//! component) off the `std` functions. `analysis/` and the command line,
//! which no FMU runs, use `std`.
//!
//! The dual numbers of `model::scalar` take their real part and derivative
//! from here too, so a directional derivative is also the same on every
//! platform.

/// `sin(x)`.
#[inline]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}

/// `cos(x)`.
#[inline]
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}

/// `(sin(x), cos(x))`, bit-equal to [`sin`] and [`cos`] apart.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

/// `e^x`.
#[inline]
pub fn exp(x: f64) -> f64 {
    libm::exp(x)
}

/// `e^x - 1`, accurate for small `x`.
#[inline]
pub fn exp_m1(x: f64) -> f64 {
    libm::expm1(x)
}

/// `x^y` for a real exponent.
#[inline]
pub fn powf(x: f64, y: f64) -> f64 {
    libm::pow(x, y)
}

/// `log2(x)`.
#[inline]
pub fn log2(x: f64) -> f64 {
    libm::log2(x)
}

/// The angle of the point `(x, y)` from the positive x axis, in `[-pi, pi]`
/// (the span directions of `geometry`).
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in units in the last place (both finite, same sign).
    fn ulps(a: f64, b: f64) -> u64 {
        assert_eq!(a.is_sign_negative(), b.is_sign_negative(), "{a} vs {b}");
        a.to_bits().abs_diff(b.to_bits())
    }

    /// Arguments over the ranges the model meets: roll angles up to many
    /// turns, decay exponents of the controllers, the solver's step factors.
    fn arguments() -> impl Iterator<Item = f64> {
        // A fixed linear congruential sequence: reproducible, no crate.
        let mut s: u64 = 0x2545_f491_4f6c_dd1d;
        (0..20_000).map(move |_| {
            s = s
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        })
    }

    /// Against the platform's C library (glibc on linux64: an independent
    /// implementation) within 1 ulp. Measured on linux64: 9 534 of the
    /// 200 000 values (4.8 %) differ by 1 ulp, none by more (exp 10 %, pow
    /// 6-8 %, sin and cos 3 %, log2 1.5 %, exp_m1 none): the rounding that
    /// made linux64 and win64 differ.
    #[test]
    fn agrees_with_the_c_library_to_one_ulp() {
        let mut differ = 0usize;
        let mut total = 0usize;
        for u in arguments() {
            let theta = (u - 0.5) * 400.0; // +-200 rad, 32 turns each way
            let small = (u - 0.5) * 1e-3; // exp_m1 near zero
            let decay = -u * 40.0; // exp(-h/T) down to e^-40
            let base = 1e-300_f64.max(u * 2.0); // err.powf(-1/4) and similar
            let pairs = [
                (sin(theta), theta.sin()),
                (cos(theta), theta.cos()),
                (exp(decay), decay.exp()),
                (exp(theta / 10.0), (theta / 10.0).exp()),
                (exp_m1(small), small.exp_m1()),
                (exp_m1(decay), decay.exp_m1()),
                (powf(base, -0.25), base.powf(-0.25)),
                (powf(base, 0.2), base.powf(0.2)),
                (powf(base, 1.0 / 3.0), base.powf(1.0 / 3.0)),
                (log2(base), base.log2()),
            ];
            for (ours, c_lib) in pairs {
                let d = ulps(ours, c_lib);
                assert!(d <= 1, "{ours:e} vs the C library's {c_lib:e}: {d} ulp");
                differ += usize::from(d != 0);
                total += 1;
            }
        }
        assert!(differ * 100 < total * 6, "{differ} of {total} differ");
    }

    /// `atan2` against the C library over all four quadrants and the
    /// magnitudes of span directions (unit vectors) and centre offsets.
    /// Measured on linux64: every value within 1 ulp.
    #[test]
    fn atan2_agrees_with_the_c_library_to_one_ulp() {
        let mut prev = 0.3;
        for u in arguments() {
            let (y, x) = ((u - 0.5) * 20.0, (prev - 0.5) * 20.0);
            prev = u;
            let (ours, c_lib) = (atan2(y, x), y.atan2(x));
            assert!(ours.abs() <= std::f64::consts::PI, "{ours}");
            if ours != 0.0 {
                assert!(
                    ulps(ours, c_lib) <= 1,
                    "atan2({y}, {x}) = {ours:e} vs {c_lib:e}"
                );
            }
        }
        assert_eq!(atan2(0.0, 1.0), 0.0);
        assert_eq!(atan2(1.0, 0.0), std::f64::consts::FRAC_PI_2);
        assert_eq!(atan2(0.0, -1.0), std::f64::consts::PI);
        assert_eq!(atan2(-0.0, -1.0), -std::f64::consts::PI);
    }

    #[test]
    fn sin_cos_is_sin_and_cos() {
        for u in arguments() {
            let x = (u - 0.5) * 1e4;
            let (s, c) = sin_cos(x);
            assert_eq!(
                (s.to_bits(), c.to_bits()),
                (sin(x).to_bits(), cos(x).to_bits()),
                "{x}"
            );
        }
    }

    #[test]
    fn exact_cases() {
        assert_eq!(sin(0.0), 0.0);
        assert!(sin(-0.0).is_sign_negative());
        assert_eq!(cos(0.0), 1.0);
        assert_eq!(exp(0.0), 1.0);
        assert_eq!(exp(-800.0), 0.0);
        assert_eq!(exp_m1(1e-300), 1e-300);
        assert_eq!(powf(2.0, 10.0), 1024.0);
        assert_eq!(powf(0.25, 0.5), 0.5);
        assert_eq!(log2(0.125), -3.0);
        assert!(exp(f64::NAN).is_nan() && sin(f64::INFINITY).is_nan());
    }

    /// No file on the f64 path of an FMU calls the platform's functions.
    #[test]
    fn f64_path_calls_no_platform_math() {
        // This crate's sources, and the hosted components' in r2r-interface.
        let core = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
        let interface = core.join("../../interface/src");
        let calls = [
            ".sin(",
            ".cos(",
            ".tan(",
            ".sin_cos(",
            ".exp(",
            ".exp2(",
            ".exp_m1(",
            ".ln(",
            ".ln_1p(",
            ".log(",
            ".log2(",
            ".log10(",
            ".powf(",
            ".sinh(",
            ".cosh(",
            ".tanh(",
            ".asin(",
            ".acos(",
            ".atan(",
            ".atan2(",
            ".hypot(",
            ".cbrt(",
        ];
        let mut files = Vec::new();
        for dir in [
            core.join("model"),
            core.join("controllers"),
            core.join("solver"),
            core.join("simulation"),
            core.join("exchange"),
            // Not yet on an FMU's path, but written for it (LINES.md §1-2).
            core.join("geometry"),
            interface.join("component"),
        ] {
            let mut stack = vec![dir];
            while let Some(d) = stack.pop() {
                for entry in std::fs::read_dir(&d).expect("source folder") {
                    let p = entry.expect("entry").path();
                    if p.is_dir() {
                        stack.push(p);
                    } else if p.extension().is_some_and(|e| e == "rs")
                        // A `tests.rs` is a module's unit tests in their own
                        // file (`#[cfg(test)] mod tests;`): they may use std.
                        && p.file_name().is_some_and(|n| n != "tests.rs")
                    {
                        files.push(p);
                    }
                }
            }
        }
        assert!(files.len() > 20, "only {} files found", files.len());
        let mut found = Vec::new();
        for f in &files {
            let text = std::fs::read_to_string(f).expect("source");
            // The library code only: a file's unit tests may compare with std.
            let code = text.split("#[cfg(test)]").next().unwrap_or("");
            for (i, line) in code.lines().enumerate() {
                let line = line.split("//").next().unwrap_or("");
                for c in calls {
                    if line.contains(c) {
                        found.push(format!("{}:{}: {}", f.display(), i + 1, line.trim()));
                    }
                }
            }
        }
        assert!(
            found.is_empty(),
            "platform math on the f64 path (use crate::math):\n{}",
            found.join("\n")
        );
    }
}
