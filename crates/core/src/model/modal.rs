//! The modal string (docs/model.md "The modal string"): MODEL.md §4's
//! equation projected on `K` sine modes of the span's current length, the
//! end nodes carried by a linear lifting,
//!
//! ```text
//! w(s, t) = a(t)*(1 - s) + b(t)*s + sum_k q_k(t)*sin(k*pi*s),   s = x/L,
//! ```
//!
//! `a = w_0`, `b = w_n` (MODEL.md §4's end nodes: radius term,
//! eccentricity, disturbance, boundary control). The velocity state is the
//! sine coefficient of `w_t` itself, `r_k = 2*Int_0^1 w_t*sin(k*pi*s) ds`,
//! so that no boundary acceleration is needed:
//!
//! ```text
//! q_k' = r_k - (2/(k*pi))*(a' - (-1)^k*b')
//! r_k' = -(4v/L)*I1_k - (c^2 - v^2)*(k*pi/L)^2*q_k
//!        - (2/L)*(v' + (d/m)*v)*I3_k - (d/m)*r_k
//! ```
//!
//! with `I3_k = Int_0^L w_x*sin(k*pi*x/L) dx` and `I1_k` the same of
//! `w_xt`, both exact on the lifting plus the modes through the matrix
//! [`Basis`] holds. Generic over [`Scalar`] like the grid (`string`);
//! the length is a `T`, constant on a thesis machine and the current
//! span length on a line with geometry.

use super::scalar::Scalar;
use super::string::EndNodes;
use crate::math;
use std::f64::consts::PI;

/// The constants of `K` sine modes, formed once per model.
#[derive(Debug, Clone, PartialEq)]
pub struct Basis {
    k: usize,
    /// `G_kj = Int_0^1 sin(k*pi*s)*j*pi*cos(j*pi*s) ds`
    /// `= j*k*(1 - (-1)^(k+j))/(k^2 - j^2)` (0 for `k + j` even), row `k`:
    /// skew, which is why the fixed-end modal string conserves `H`.
    g: Vec<f64>,
    /// `2/(k*pi)`: the sine coefficient of the lifting's `1 - s` is
    /// `2/(k*pi)`, of `s` it is `-(-1)^k*2/(k*pi)`.
    lift: Vec<f64>,
    /// `(1 - (-1)^k)/(k*pi)`: `Int_0^1 sin(k*pi*s) ds`.
    mean: Vec<f64>,
    /// `(-1)^k`.
    sign: Vec<f64>,
    /// `k*pi` and its square.
    kpi: Vec<f64>,
    kpi2: Vec<f64>,
    /// The sines `sin(k*pi*s)`, `k = 1..K`, at the fractions `s` (its
    /// bits) the outputs read at every communication point (`w_25`,
    /// `w_50`, `w_75`, each span's `x_probe`): formed once by the
    /// recurrence of [`Basis::displacement`], so a cached fraction gives
    /// the same bits without its `sin_cos` (`cached_sines_are_the_recurrence`).
    sines: Vec<(u64, Vec<f64>)>,
}

impl Basis {
    pub fn new(k: usize) -> Basis {
        let mut g = vec![0.0; k * k];
        for row in 1..=k {
            for col in 1..=k {
                if (row + col) % 2 == 1 {
                    let (r, c) = (row as f64, col as f64);
                    g[(row - 1) * k + col - 1] = 2.0 * r * c / (r * r - c * c);
                }
            }
        }
        let kpi: Vec<f64> = (1..=k).map(|j| j as f64 * PI).collect();
        let sign: Vec<f64> = (1..=k)
            .map(|j| if j.is_multiple_of(2) { 1.0 } else { -1.0 })
            .collect();
        Basis {
            k,
            g,
            lift: kpi.iter().map(|x| 2.0 / x).collect(),
            mean: kpi.iter().zip(&sign).map(|(x, s)| (1.0 - s) / x).collect(),
            sign,
            kpi2: kpi.iter().map(|x| x * x).collect(),
            kpi,
            sines: Vec::new(),
        }
    }

    /// Caches the sines at `fractions` (clamped to [0, 1] as
    /// [`Basis::displacement`] clamps them; repeats are kept once).
    pub fn cache_fractions(&mut self, fractions: impl IntoIterator<Item = f64>) {
        for s in fractions {
            let s = s.clamp(0.0, 1.0);
            if self.sines.iter().any(|(bits, _)| *bits == s.to_bits()) {
                continue;
            }
            let mut sines = Vec::with_capacity(self.k);
            Self::recurrence(self.k, s, |sine| sines.push(sine));
            self.sines.push((s.to_bits(), sines));
        }
    }

    /// `sin(k*pi*s)` for `k = 1..=count`, in order, to `each`: the
    /// recurrence `sin((k+1)x) = 2*cos(x)*sin(kx) - sin((k-1)x)` from one
    /// [`math::sin_cos`] (the same bits on every platform).
    fn recurrence(count: usize, s: f64, mut each: impl FnMut(f64)) {
        let (s1, c1) = math::sin_cos(PI * s);
        let (mut prev, mut cur) = (0.0, s1);
        for _ in 0..count {
            each(cur);
            let next = 2.0 * c1 * cur - prev;
            (prev, cur) = (cur, next);
        }
    }

    /// Modes per span.
    pub fn len(&self) -> usize {
        self.k
    }

    pub fn is_empty(&self) -> bool {
        self.k == 0
    }

    /// `start + sum_j G_kj*x_j` (the zeros of `G` add exactly 0 to a
    /// finite sum: a dense row is cheaper than skipping them).
    #[inline]
    fn skew<T: Scalar>(&self, k: usize, x: &[T], start: T) -> T {
        let row = &self.g[k * self.k..(k + 1) * self.k];
        let mut sum = start;
        for (&g, &xj) in row.iter().zip(x) {
            sum += xj * g;
        }
        sum
    }

    /// `w_x` at the upstream (`s = 0`) and the downstream (`s = 1`) end:
    /// `(b - a)/L + sum_k q_k*k*pi/L*(1 or (-1)^k)`.
    pub fn end_slopes<T: Scalar>(&self, q: &[T], a: T, b: T, length: T) -> (T, T) {
        let (mut up, mut down) = (b - a, b - a);
        for ((&qk, &kpi), &s) in q.iter().zip(&self.kpi).zip(&self.sign) {
            up += qk * kpi;
            down += qk * (kpi * s);
        }
        (up / length, down / length)
    }

    /// The displacement's rates `dq = q'` and the velocity coefficients'
    /// `dr = r'` (module doc). Allocation-free.
    #[inline(always)]
    pub fn accelerations<T: Scalar>(
        &self,
        co: &Coefficients<T>,
        q: &[T],
        r: &[T],
        ends: &EndNodes<T>,
        dq: &mut [T],
        dr: &mut [T],
    ) {
        // The usual sizes with `k` a constant, so that the small loops
        // unroll (the same operations in the same order: the same bits).
        match self.k {
            4 => self.accelerations_of(4, co, q, r, ends, dq, dr),
            8 => self.accelerations_of(8, co, q, r, ends, dq, dr),
            16 => self.accelerations_of(16, co, q, r, ends, dq, dr),
            k => self.accelerations_of(k, co, q, r, ends, dq, dr),
        }
    }

    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn accelerations_of<T: Scalar>(
        &self,
        k: usize,
        co: &Coefficients<T>,
        q: &[T],
        r: &[T],
        ends: &EndNodes<T>,
        dq: &mut [T],
        dr: &mut [T],
    ) {
        let (q, r, dq, dr) = (&q[..k], &r[..k], &mut dq[..k], &mut dr[..k]);
        let (sign, lift) = (&self.sign[..k], &self.lift[..k]);
        let (mean, kpi2) = (&self.mean[..k], &self.kpi2[..k]);
        let (a, b, da, db) = (ends.w0, ends.wn, ends.w0_rate, ends.wn_rate);
        for ((d, &rj), (&s, &l)) in dq.iter_mut().zip(r).zip(sign.iter().zip(lift)) {
            *d = rj - (da - db * s) * l;
        }
        let inv_l = T::cst(1.0) / co.length;
        let mixed = co.v * inv_l * -4.0;
        let slope = -(co.dv + co.v * co.damping) * inv_l * 2.0;
        let stiffness = (co.c2 - co.v * co.v) * inv_l * inv_l;
        let (chord, chord_rate) = (b - a, db - da);
        let dq = &*dq;
        // One pass over each row of G for both sums, over its nonzero half
        // only: `G_ji` is 0 unless `i + j` is odd (the same parity 0- or
        // 1-based), and adding those zeros changed at most the sign of a
        // zero sum. The nonzeros in the same order: the same bits
        // (`sparse_rows_are_the_dense_sums` below).
        for (j, row) in self.g[..k * k].chunks_exact(k).enumerate() {
            let (mut i3, mut i1) = (chord * mean[j], chord_rate * mean[j]);
            let mut i = (j + 1) % 2;
            while i < k {
                i3 += q[i] * row[i];
                i1 += dq[i] * row[i];
                i += 2;
            }
            dr[j] = mixed * i1 - stiffness * q[j] * kpi2[j] + slope * i3 - r[j] * co.damping;
        }
    }

    /// `w` at `s = x/L` in [0, 1]: the lifting plus the modes, the sines
    /// from the cache ([`Basis::cache_fractions`]) or by the recurrence of
    /// [`Basis::recurrence`].
    pub fn displacement<T: Scalar>(&self, q: &[T], a: T, b: T, s: f64) -> T {
        self.field(q.iter().copied(), a, b, s)
    }

    /// The lifting `a*(1 - s) + b*s` plus `sum_k c_k*sin(k*pi*s)`.
    fn field<T: Scalar>(&self, c: impl Iterator<Item = T>, a: T, b: T, s: f64) -> T {
        let s = s.clamp(0.0, 1.0);
        let mut w = a * (1.0 - s) + b * s;
        match self.sines.iter().find(|(bits, _)| *bits == s.to_bits()) {
            Some((_, sines)) => {
                for (ck, &sine) in c.zip(sines) {
                    w += ck * sine;
                }
            }
            None => {
                let mut c = c;
                Self::recurrence(self.k, s, |sine| {
                    if let Some(ck) = c.next() {
                        w += ck * sine;
                    }
                });
            }
        }
        w
    }

    /// `w_t` at `s = x/L`: the lifting's rate plus the modes' rates
    /// `q_k' = r_k - (2/(k*pi))*(a' - (-1)^k*b')` (the module's equations),
    /// the sines as in [`Basis::displacement`]; no allocation. Generic so
    /// that the profile's directional derivative is exact
    /// (`model/profile.rs`).
    pub fn velocity<T: Scalar>(&self, r: &[T], a_rate: T, b_rate: T, s: f64) -> T {
        let rates = r
            .iter()
            .enumerate()
            .map(|(j, &rk)| rk - (a_rate - b_rate * self.sign[j]) * self.lift[j]);
        self.field(rates, a_rate, b_rate, s)
    }

    /// MODEL.md §4's energy `E = 0.5*m*Int (w_t + v*w_x)^2 dx + 0.5*T*Int w_x^2 dx`
    /// of the modal field, exactly (docs/model.md "The modal string").
    #[allow(clippy::too_many_arguments)]
    pub fn energy<T: Scalar>(
        &self,
        m: f64,
        tension: T,
        v: T,
        length: T,
        q: &[T],
        r: &[T],
        ends: &EndNodes<T>,
    ) -> T {
        let (a, b, da, db) = (ends.w0, ends.wn, ends.w0_rate, ends.wn_rate);
        let chord = b - a;
        let zero = T::cst(0.0);
        let (mut slope2, mut rate2, mut rate_lift, mut cross) = (zero, zero, zero, zero);
        for j in 0..self.k {
            let p = r[j] - (da - db * self.sign[j]) * self.lift[j];
            slope2 += q[j] * q[j] * self.kpi2[j];
            rate2 += p * p;
            rate_lift += p * (da - db * self.sign[j]) * self.lift[j];
            // q_j*Int l_t*w_x's mode part + p_j*I3_j
            cross += q[j] * (da - db) * self.mean[j] + p * self.skew(j, q, chord * self.mean[j]);
        }
        // Int w_x^2, Int w_t^2, Int w_t*w_x over [0, L].
        let wx2 = (chord * chord + slope2 * 0.5) / length;
        let wt2 = ((da * da + da * db + db * db) * (1.0 / 3.0) + rate_lift + rate2 * 0.5) * length;
        let wtwx = chord * (da + db) * 0.5 + cross;
        (wt2 + v * wtwx * 2.0 + v * v * wx2) * (m * 0.5) + tension * wx2 * 0.5
    }

    /// MODEL.md §10's Hamiltonian of the modal string with fixed ends:
    /// `H = 0.5*m*(L/2)*(sum r_k^2 + (c^2 - v^2)*sum (k*pi/L)^2*q_k^2)`,
    /// conserved by [`Basis::accelerations`] (the mixed term is skew).
    pub fn hamiltonian(&self, m: f64, c2: f64, v: f64, length: f64, q: &[f64], r: &[f64]) -> f64 {
        let kinetic: f64 = r.iter().map(|x| x * x).sum();
        let strain: f64 = q.iter().zip(&self.kpi2).map(|(x, k)| x * x * k).sum();
        0.25 * m * length * (kinetic + (c2 - v * v) * strain / (length * length))
    }

    /// MODEL.md §4's initial shape as coefficients: `a0*sin(a0_mode*pi*s)`
    /// is mode `|a0_mode|` itself (nothing when it is beyond `K` or 0), and
    /// `b0*exp(s)*sin(pi*s)` has `r_k = b0*(F(k-1) - F(k+1))`,
    /// `F(j) = (e*(-1)^j - 1)/(1 + (j*pi)^2)` (`2*Int_0^1 exp(s)*sin(pi*s)*sin(k*pi*s) ds`).
    pub fn initial(&self, a0: f64, mode: i64, b0: f64, q: &mut [f64], r: &mut [f64]) {
        let e = math::exp(1.0);
        let f = |j: usize| {
            let sign = if j.is_multiple_of(2) { 1.0 } else { -1.0 };
            let jpi = j as f64 * PI;
            (e * sign - 1.0) / (1.0 + jpi * jpi)
        };
        for k in 1..=self.k {
            q[k - 1] = if mode.unsigned_abs() == k as u64 {
                a0 * mode.signum() as f64
            } else {
                0.0
            };
            r[k - 1] = b0 * (f(k - 1) - f(k + 1));
        }
    }
}

/// Coefficients of one span's modal string at one instant (those of
/// `string::StringCoefficients`, with the length as a value: on a line it
/// changes, and `v`, `dv` are then the speed relative to the stretching
/// span and its rate in span units, docs/model.md "Real lines").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coefficients<T = f64> {
    pub v: T,
    pub dv: T,
    pub c2: T,
    /// Air damping per mass `d/m` (1/s).
    pub damping: f64,
    pub length: T,
}

impl<T: Scalar> Coefficients<T> {
    pub fn zero() -> Coefficients<T> {
        let zero = T::cst(0.0);
        Coefficients {
            v: zero,
            dv: zero,
            c2: zero,
            damping: 0.0,
            length: T::cst(1.0),
        }
    }
}

/// Boundary control at the downstream end on the modal string: MODEL.md
/// §4's `dw_n/dt = -max(g_v*v + g_c*c, 0)*w_x(L)`, the slope exact.
pub fn boundary_control_rate<T: Scalar>(g_v: f64, g_c: f64, v: T, c: T, slope: T) -> T {
    -(v * g_v + c * g_c).max(0.0) * slope
}

/// Boundary control at the upstream end on the modal string:
/// `dz_0/dt = max(g_c_up*c - g_v_up*v, 0)*w_x(0)`.
pub fn upstream_control_rate<T: Scalar>(g_v_up: f64, g_c_up: f64, v: T, c: T, slope: T) -> T {
    (c * g_c_up - v * g_v_up).max(0.0) * slope
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The closed forms against a midpoint sum of the integrals they stand for.
    #[test]
    fn closed_forms_match_quadrature() {
        let basis = Basis::new(6);
        let n = 20000;
        let h = 1.0 / n as f64;
        let mids = (0..n).map(|i| (i as f64 + 0.5) * h);
        for k in 1..=6usize {
            for j in 1..=6usize {
                let (kf, jf) = (k as f64 * PI, j as f64 * PI);
                let g: f64 = mids
                    .clone()
                    .map(|s| (kf * s).sin() * jf * (jf * s).cos() * h)
                    .sum();
                assert!((g - basis.g[(k - 1) * 6 + j - 1]).abs() < 1e-7, "G {k} {j}");
            }
        }
        let (mut q, mut r) = (vec![0.0; 6], vec![0.0; 6]);
        basis.initial(0.0, 1, 1.0, &mut q, &mut r);
        for k in 1..=6usize {
            let kf = k as f64 * PI;
            let proj: f64 = mids
                .clone()
                .map(|s| 2.0 * s.exp() * (PI * s).sin() * (kf * s).sin() * h)
                .sum();
            assert!((proj - r[k - 1]).abs() < 1e-7, "r {k}: {proj} {}", r[k - 1]);
        }
        let w = basis.displacement(&[0.1, 0.0, -0.2, 0.0, 0.0, 0.3], 0.5, -1.0, 0.3);
        let direct = 0.5 * 0.7 - 0.3 + 0.1 * (PI * 0.3).sin() - 0.2 * (3.0 * PI * 0.3).sin()
            + 0.3 * (6.0 * PI * 0.3).sin();
        assert!((w - direct).abs() < 1e-14);
    }

    /// The accelerations over the nonzero half of `G` against the dense
    /// row sums they replace (every `G_ji` with `i + j` even is 0): the
    /// same bits, for the unrolled sizes and the generic one.
    #[test]
    fn sparse_rows_are_the_dense_sums() {
        for k in [3, 4, 5, 8, 16, 17] {
            let basis = Basis::new(k);
            for (row, j) in (0..k * k).map(|x| (x / k, x % k)) {
                if (row + j) % 2 == 0 {
                    assert_eq!(basis.g[row * k + j], 0.0, "G {row} {j}");
                }
            }
            // Values of both signs and mixed magnitudes, no zeros.
            let value = |i: usize, scale: f64| scale * (1.0 + i as f64 * 0.37).sin() + 1e-3;
            let q: Vec<f64> = (0..k).map(|i| value(i, 1e-3)).collect();
            let r: Vec<f64> = (0..k).map(|i| value(i + 7, 0.2)).collect();
            let ends = EndNodes {
                w0: 0.002,
                w0_rate: -0.1,
                wn: -0.001,
                wn_rate: 0.2,
                z0_rate: 0.0,
            };
            let co = Coefficients {
                v: 1.3,
                dv: 0.4,
                c2: 900.0,
                damping: 0.05,
                length: 0.7,
            };
            let (mut dq, mut dr) = (vec![0.0; k], vec![0.0; k]);
            basis.accelerations(&co, &q, &r, &ends, &mut dq, &mut dr);
            // The dense form, as `accelerations_of` was written before.
            let (a, b, da, db) = (ends.w0, ends.wn, ends.w0_rate, ends.wn_rate);
            let inv_l = 1.0 / co.length;
            let mixed = co.v * inv_l * -4.0;
            let slope = -(co.dv + co.v * co.damping) * inv_l * 2.0;
            let stiffness = (co.c2 - co.v * co.v) * inv_l * inv_l;
            for j in 0..k {
                let dense_dq = r[j] - (da - db * basis.sign[j]) * basis.lift[j];
                assert_eq!(dq[j].to_bits(), dense_dq.to_bits(), "K {k} dq {j}");
            }
            for j in 0..k {
                let (mut i3, mut i1) = ((b - a) * basis.mean[j], (db - da) * basis.mean[j]);
                for i in 0..k {
                    i3 += q[i] * basis.g[j * k + i];
                    i1 += dq[i] * basis.g[j * k + i];
                }
                let dense =
                    mixed * i1 - stiffness * q[j] * basis.kpi2[j] + slope * i3 - r[j] * co.damping;
                assert_eq!(dr[j].to_bits(), dense.to_bits(), "K {k} dr {j}");
            }
        }
    }

    /// A cached fraction gives the bits of the recurrence it replaces
    /// (displacement and velocity), and the recurrence stays within 5e-15
    /// of direct sines relative to the field's scale (measured 4.6e-16,
    /// K = 16 at s = 1).
    #[test]
    fn cached_sines_are_the_recurrence() {
        for k in [1, 4, 8, 16] {
            let plain = Basis::new(k);
            let mut cached = Basis::new(k);
            let fractions = [0.25, 0.5, 0.75, 0.3, 1.2];
            cached.cache_fractions(fractions);
            // 1.2 is cached as 1.0 (clamped), repeats once.
            assert_eq!(cached.sines.len(), 5);
            let q: Vec<f64> = (0..k).map(|i| 1e-3 * (0.7 + i as f64).cos()).collect();
            let r: Vec<f64> = (0..k).map(|i| 0.2 * (1.3 + i as f64).sin()).collect();
            for s in fractions.into_iter().chain([0.1, -0.5]) {
                let (w, wc) = (
                    plain.displacement(&q, 0.002, -0.001, s),
                    cached.displacement(&q, 0.002, -0.001, s),
                );
                assert_eq!(w.to_bits(), wc.to_bits(), "K {k} w at {s}");
                let (v, vc) = (
                    plain.velocity(&r, -0.1, 0.2, s),
                    cached.velocity(&r, -0.1, 0.2, s),
                );
                assert_eq!(v.to_bits(), vc.to_bits(), "K {k} w_t at {s}");
                let sc = s.clamp(0.0, 1.0);
                let direct: f64 = 0.002 * (1.0 - sc) - 0.001 * sc
                    + q.iter()
                        .enumerate()
                        .map(|(j, qj)| qj * ((j + 1) as f64 * PI * sc).sin())
                        .sum::<f64>();
                let scale: f64 = 0.003 + q.iter().map(|x| x.abs()).sum::<f64>();
                assert!(
                    (w - direct).abs() <= 5e-15 * scale,
                    "K {k} at {s}: {w} {direct}"
                );
            }
        }
    }

    /// The exact energy against a midpoint sum of MODEL.md §4's integrand.
    #[test]
    fn energy_is_the_integral_of_the_field() {
        let basis = Basis::new(5);
        let (q, r) = (
            [0.01, -0.02, 0.003, 0.0, 0.004],
            [0.3, 0.1, -0.2, 0.05, 0.0],
        );
        let ends = EndNodes {
            w0: 0.002,
            w0_rate: -0.1,
            wn: -0.001,
            wn_rate: 0.2,
            z0_rate: 0.0,
        };
        let (m, tension, v, length) = (0.2, 30.0, 2.0, 0.7);
        let e = basis.energy(m, tension, v, length, &q, &r, &ends);
        let n = 20000;
        let h = 1.0 / n as f64;
        let mut sum = 0.0;
        for i in 0..n {
            let s = (i as f64 + 0.5) * h;
            let (mut wx, mut wt) = (
                (ends.wn - ends.w0) / length,
                ends.w0_rate * (1.0 - s) + ends.wn_rate * s,
            );
            for k in 0..5 {
                let kpi = (k + 1) as f64 * PI;
                let p = r[k] - (ends.w0_rate - ends.wn_rate * basis.sign[k]) * basis.lift[k];
                wx += q[k] * kpi / length * (kpi * s).cos();
                wt += p * (kpi * s).sin();
            }
            sum += (0.5 * m * (wt + v * wx).powi(2) + 0.5 * tension * wx * wx) * h * length;
        }
        assert!((e - sum).abs() < 1e-8 * sum.abs(), "{e} {sum}");
    }
}
