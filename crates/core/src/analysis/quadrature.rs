//! Composite Gauss-Legendre quadrature on [0, 1].
//!
//! Hand-written because it is a dozen lines and no dependency of the crate
//! offers it: the nodes are the roots of the Legendre polynomial `P_p`, found
//! by Newton's method from Tricomi's estimate `cos(pi*(i - 1/4)/(p + 1/2))`
//! (which lies in the basin of each root), the weights
//! `2/((1 - x^2)*P_p'(x)^2)`. A `p`-point rule is exact for polynomials of
//! degree `2p - 1`; the tests check that and an oscillatory integral.

/// Nodes and weights of a composite rule on [0, 1].
#[derive(Debug, Clone, PartialEq)]
pub struct Quadrature {
    pub nodes: Vec<f64>,
    pub weights: Vec<f64>,
}

/// `P_p(x)` and `P_p'(x)` by the three-term recurrence.
fn legendre(p: usize, x: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, x);
    for k in 2..=p {
        let k = k as f64;
        let p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
    }
    let dp = p as f64 * (x * p1 - p0) / (x * x - 1.0);
    (p1, dp)
}

/// The `p`-point Gauss-Legendre rule on [-1, 1], `p >= 1`.
pub fn gauss_legendre(p: usize) -> (Vec<f64>, Vec<f64>) {
    let p = p.max(1);
    if p == 1 {
        return (vec![0.0], vec![2.0]);
    }
    let mut nodes = Vec::with_capacity(p);
    let mut weights = Vec::with_capacity(p);
    for i in 1..=p {
        let mut x = (std::f64::consts::PI * (i as f64 - 0.25) / (p as f64 + 0.5)).cos();
        for _ in 0..100 {
            let (pp, dp) = legendre(p, x);
            let dx = pp / dp;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        let (_, dp) = legendre(p, x);
        nodes.push(x);
        weights.push(2.0 / ((1.0 - x * x) * dp * dp));
    }
    (nodes, weights)
}

impl Quadrature {
    /// `panels` equal panels on [0, 1], `points` Gauss-Legendre nodes each.
    pub fn composite(panels: usize, points: usize) -> Quadrature {
        let panels = panels.max(1);
        let (xs, ws) = gauss_legendre(points);
        let h = 1.0 / panels as f64;
        let mut nodes = Vec::with_capacity(panels * xs.len());
        let mut weights = Vec::with_capacity(panels * xs.len());
        for panel in 0..panels {
            let left = panel as f64 * h;
            for (x, w) in xs.iter().zip(&ws) {
                nodes.push(left + 0.5 * h * (x + 1.0));
                weights.push(0.5 * h * w);
            }
        }
        Quadrature { nodes, weights }
    }

    /// `Int_0^1 f dx`.
    pub fn integrate(&self, f: impl Fn(f64) -> f64) -> f64 {
        self.nodes
            .iter()
            .zip(&self.weights)
            .map(|(&x, &w)| w * f(x))
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_for_polynomials_of_degree_2p_minus_1() {
        for p in [2, 5, 16] {
            let q = Quadrature::composite(1, p);
            for deg in 0..2 * p {
                let got = q.integrate(|x| x.powi(deg as i32));
                let exact = 1.0 / (deg as f64 + 1.0);
                assert!((got - exact).abs() < 1e-14, "p={p} deg={deg}");
            }
        }
        // and not for degree 2p: on [0, 1] the error of x^(2p) is
        // (p!)^4/((2p+1)*((2p)!)^2) (the Gauss remainder with f^(2p) = (2p)!)
        for p in [2usize, 3, 5] {
            let fact = |n: usize| (1..=n).map(|i| i as f64).product::<f64>();
            let theory = fact(p).powi(4) / ((2 * p + 1) as f64 * fact(2 * p).powi(2));
            let q = Quadrature::composite(1, p);
            let error = 1.0 / (2.0 * p as f64 + 1.0) - q.integrate(|x| x.powi(2 * p as i32));
            assert!(
                (error - theory).abs() < 1e-9 * theory,
                "p={p}: {error} {theory}"
            );
        }
        let w: f64 = gauss_legendre(16).1.iter().sum();
        assert!((w - 2.0).abs() < 1e-14);
    }

    #[test]
    fn oscillatory_integral_to_round_off() {
        // Int_0^1 exp(x) sin(a x) dx = (exp(1)(sin a - a cos a) + a)/(1 + a^2)
        let a = 100.0 * std::f64::consts::PI * 1.5;
        let exact = ((1f64.exp()) * (a.sin() - a * a.cos()) + a) / (1.0 + a * a);
        let q = Quadrature::composite(216, 16);
        let got = q.integrate(|x| x.exp() * (a * x).sin());
        // round-off of summing 3456 terms of size up to e/432
        assert!((got - exact).abs() < 1e-14, "{got} {exact}");
    }
}
