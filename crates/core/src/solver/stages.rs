//! The linear combinations of stage derivatives that an explicit
//! Runge-Kutta scheme forms between its evaluations,
//! `out = y + h*(a_1*k_1 + ... + a_S*k_S)`, written once for every scheme
//! with a tableau (Dormand-Prince, Verner). The sum runs left to right and
//! a single term is `y + (h*a)*k`, as the expressions written out per stage
//! were, so the schemes' results are the same bit for bit.
//! (RK4(3) keeps its own loops: its weights are halves and sixths of `h`,
//! formed once per step.)

/// `out_i = y_i + h*(a_1*k_1,i + ... + a_S*k_S,i)`.
#[inline(always)]
pub(super) fn stage<const S: usize>(out: &mut [f64], y: &[f64], h: f64, terms: [(f64, &[f64]); S]) {
    let n = out.len();
    let y = &y[..n];
    let (a, k) = split(terms, n);
    if S == 1 {
        let ha = h * a[0];
        for i in 0..n {
            out[i] = y[i] + ha * k[0][i];
        }
    } else {
        for i in 0..n {
            out[i] = y[i] + h * weighted(&a, &k, i);
        }
    }
}

/// `out_i = h*(a_1*k_1,i + ... + a_S*k_S,i)`: the difference of a pair's two
/// solutions, from the difference of their weights.
#[inline(always)]
pub(super) fn difference<const S: usize>(out: &mut [f64], h: f64, terms: [(f64, &[f64]); S]) {
    let n = out.len();
    let (a, k) = split(terms, n);
    for i in 0..n {
        out[i] = h * weighted(&a, &k, i);
    }
}

/// The weights, and the derivatives cut to the output's length (so that the
/// compiler drops the bounds checks of the loops above).
#[inline(always)]
fn split<const S: usize>(terms: [(f64, &[f64]); S], n: usize) -> ([f64; S], [&[f64]; S]) {
    (terms.map(|(a, _)| a), terms.map(|(_, k)| &k[..n]))
}

#[inline(always)]
fn weighted<const S: usize>(a: &[f64; S], k: &[&[f64]; S], i: usize) -> f64 {
    let mut sum = a[0] * k[0][i];
    for j in 1..S {
        sum += a[j] * k[j][i];
    }
    sum
}
