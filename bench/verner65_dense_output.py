"""The continuous extension of Verner's 6(5) pair in
crates/core/src/solver/verner65.rs (not a test; standard library only):

    python3 bench/verner65_dense_output.py

prints the constants W1, W4..W9 of that file. y(t0 + theta*h) is approximated
by y0 + h * sum_i b_i(theta) k_i over the step's own stages (stage 2, whose
buffer takes the error estimate, and stage 3, which the solution does not
need, left out; stage 9 is the derivative at the new point), with
b_i(theta) = sum_p W_i[p-1] theta^p, p = 1..5. The coefficients satisfy
exactly, for every theta, the eight order conditions of order 4
(sum_i b_i(theta) Phi_i(t) = theta^rho(t) / gamma(t) for the trees t of up to
four nodes) and b_i(1) = b_i, the pair's 6th-order weights (so the extension
is continuous across steps), and among those solutions minimise the squared
residuals of the nine order-5 conditions. The solution is then 4th order
inside the step, as Dormand-Prince's, without an evaluation more
(Verner's own interpolants need further stages). The tests in
crates/core/src/solver/tests.rs check the order on a linear and a nonlinear
problem.
"""

from imaginary_stability import VERNER65

STAGES = 9
POWERS = 5
USED = [0, 3, 4, 5, 6, 7, 8]  # stages 1, 4..9 (0-based)


def tableau():
    """The full 9-stage tableau: stage 9 is the new solution (row b, c = 1)."""
    a = [row + [0.0] for row in VERNER65["a"]] + [VERNER65["b"] + [0.0]]
    return a, VERNER65["b"] + [0.0], VERNER65["c"] + [1.0]


def trees(a, c):
    """(Phi, rho, gamma) of the rooted trees of up to five nodes."""
    def mv(v):
        return [sum(a[i][j] * v[j] for j in range(STAGES)) for i in range(STAGES)]

    def mul(u, v):
        return [x * y for x, y in zip(u, v)]

    one = [1.0] * STAGES
    c2, c3 = mul(c, c), mul(mul(c, c), c)
    ac, ac2 = mv(c), mv(c2)
    aac = mv(ac)
    up_to_4 = [(one, 1, 1), (c, 2, 2), (c2, 3, 3), (ac, 3, 6), (c3, 4, 4),
               (mul(c, ac), 4, 8), (ac2, 4, 12), (aac, 4, 24)]
    order_5 = [(mul(c3, c), 5, 5), (mul(c2, ac), 5, 10), (mul(c, ac2), 5, 15),
               (mul(c, aac), 5, 30), (mul(ac, ac), 5, 20), (mv(c3), 5, 20),
               (mv(mul(c, ac)), 5, 40), (mv(ac2), 5, 60), (mv(aac), 5, 120)]
    return up_to_4, order_5


def unknown(i, p):
    return i * POWERS + (p - 1)


def conditions(tree_list):
    """One row per tree and power of theta."""
    rows, rhs = [], []
    for phi, rho, gamma in tree_list:
        for p in range(1, POWERS + 1):
            row = [0.0] * (len(USED) * POWERS)
            for i, stage in enumerate(USED):
                row[unknown(i, p)] = phi[stage]
            rows.append(row)
            rhs.append(1.0 / gamma if p == rho else 0.0)
    return rows, rhs


def rref(rows, rhs, tol):
    """Reduced row echelon form of [rows | rhs]: (rows, pivot columns, the
    largest right-hand side of a zero row, i.e. the inconsistency)."""
    m = [r[:] + [v] for r, v in zip(rows, rhs)]
    n = len(rows[0])
    pivots, r = [], 0
    for col in range(n):
        if r == len(m):
            break
        best = max(range(r, len(m)), key=lambda i: abs(m[i][col]))
        if abs(m[best][col]) < tol:
            continue
        m[r], m[best] = m[best], m[r]
        m[r] = [x / m[r][col] for x in m[r]]
        for i in range(len(m)):
            if i != r and m[i][col] != 0.0:
                f = m[i][col]
                m[i] = [x - f * y for x, y in zip(m[i], m[r])]
        pivots.append(col)
        r += 1
    inconsistency = max((abs(m[i][n]) for i in range(r, len(m))), default=0.0)
    return m[:r], pivots, inconsistency


def solve():
    a, b, c = tableau()
    up_to_4, order_5 = trees(a, c)
    rows, rhs = conditions(up_to_4)
    for i, stage in enumerate(USED):
        row = [0.0] * (len(USED) * POWERS)
        for p in range(1, POWERS + 1):
            row[unknown(i, p)] = 1.0
        rows.append(row)
        rhs.append(b[stage])
    n = len(rows[0])
    reduced, pivots, inconsistency = rref(rows, rhs, 1e-10)
    # The general solution x0 + N z of the exact conditions ...
    free = [j for j in range(n) if j not in pivots]
    x0 = [0.0] * n
    for k, col in enumerate(pivots):
        x0[col] = reduced[k][n]
    basis = []
    for f in free:
        v = [0.0] * n
        v[f] = 1.0
        for k, col in enumerate(pivots):
            v[col] = -reduced[k][f]
        basis.append(v)
    # ... and z by least squares on the order-5 conditions (normal equations).
    f_rows, f_rhs = conditions(order_5)
    fb = [[sum(r[j] * v[j] for j in range(n)) for v in basis] for r in f_rows]
    r0 = [sum(r[j] * x0[j] for j in range(n)) - g for r, g in zip(f_rows, f_rhs)]
    m = len(basis)
    # The order-5 residuals do not fix z alone: a small ridge term picks
    # the smallest z among equal residuals.
    ridge = 1e-12
    gram = [[sum(row[p] * row[q] for row in fb) + (ridge if p == q else 0.0) for q in range(m)]
            for p in range(m)]
    grad = [-sum(row[p] * r for row, r in zip(fb, r0)) for p in range(m)]
    red, piv, _ = rref(gram, grad, 1e-18)
    z = [0.0] * m
    for k, col in enumerate(piv):
        z[col] = red[k][m]
    x = [x0[j] + sum(v[j] * zk for v, zk in zip(basis, z)) for j in range(n)]
    exact = max(abs(sum(r[j] * x[j] for j in range(n)) - g) for r, g in zip(rows, rhs))
    order5 = max(abs(sum(r[j] * x[j] for j in range(n)) - g) for r, g in zip(f_rows, f_rhs))
    return x, exact, order5, inconsistency


def main():
    x, exact, order5, inconsistency = solve()
    print(f"// order-4 conditions and b(1) = b: residual {exact:.1e} "
          f"(the tableau's rounding: {inconsistency:.1e}); order-5 residuals up to {order5:.1e}")
    for i, stage in enumerate(USED):
        values = ", ".join(repr(x[unknown(i, p)]) for p in range(1, POWERS + 1))
        print(f"const W{stage + 1}: [f64; 5] = [{values}];")


if __name__ == "__main__":
    main()
