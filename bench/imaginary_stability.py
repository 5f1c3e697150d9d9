"""Stability of explicit Runge-Kutta pairs on the imaginary axis (not a test):

    python3 bench/imaginary_stability.py

The string modes of the model are undamped (purely imaginary eigenvalues) and
the idlers' axial modes nearly so (docs/PERFORMANCE.md, "Choice of method"),
so an explicit pair for the FMUs must keep |R(iy)| <= 1 on a long stretch of
the imaginary axis. For each candidate this prints, from its Butcher tableau,
the coefficients gamma_k = b^T A^(k-1) 1 of its stability polynomial
R(z) = sum gamma_k z^k, the order conditions b.c^(k-1) = 1/k it meets, the
interval [0, I] of y with |R(iy)| <= 1, that interval per evaluation of a
step, and |R(iy)| at a few points. Then, for stage counts and orders without
a tableau here, the largest interval any method of that kind can have: R is
then the Taylor polynomial of exp plus free coefficients, which a grid search
sets. docs/PERFORMANCE.md, "Explicit pairs measured", has the table.

Tableaux (the propagated solution; evaluations per step count the
first-same-as-last stage once):
- RK4: Kutta (1901).
- Dormand-Prince 5(4): Dormand & Prince, J. Comput. Appl. Math. 6 (1980) 19-26.
- Tsitouras 5(4): Ch. Tsitouras, Comput. Math. Appl. 62 (2011) 770-775.
- Cash-Karp 5(4): Cash & Karp, ACM TOMS 16 (1990) 201-222.
- Bogacki-Shampine 5(4): Bogacki & Shampine, Comput. Math. Appl. 32 (1996) 15-28.
- Verner 6(5) "efficient": J. H. Verner, Numer. Algorithms 53 (2010) 383-396
  (crates/core/src/solver/verner65.rs, whose tests check the same |R(iy)| values).

Standard library only.
"""

import itertools


def gammas(a, b):
    """gamma_k = b^T A^(k-1) 1, k = 0..s (gamma_0 = 1)."""
    s = len(b)
    v = [1.0] * s
    g = [1.0]
    for _ in range(s):
        g.append(sum(bi * vi for bi, vi in zip(b, v)))
        v = [sum(a[i][j] * v[j] for j in range(s)) for i in range(s)]
    return g


def r_abs(g, y):
    return abs(sum(c * (1j * y) ** k for k, c in enumerate(g)))


def interval(g, dy=1e-3, y_max=12.0):
    """The largest I with |R(iy)| <= 1 on [0, I] (to dy)."""
    y = 0.0
    while y < y_max:
        if r_abs(g, y + dy) > 1.0 + 1e-12:
            return y
        y += dy
    return y_max


def order_met(a, b, c, up_to=6):
    """The largest k with the bushy-tree conditions sum b c^(j-1) = 1/j for j <= k."""
    rows = max(abs(sum(row) - ci) for row, ci in zip(a, c))
    assert rows < 1e-12, "row sums are not the nodes"
    k = 0
    for j in range(1, up_to + 1):
        if abs(sum(bi * ci ** (j - 1) for bi, ci in zip(b, c)) - 1.0 / j) > 1e-12:
            break
        k = j
    return k


def lower(rows):
    """Strictly lower triangular matrix from its rows (row i has i entries)."""
    s = len(rows)
    return [list(r) + [0.0] * (s - len(r)) for r in rows]


RK4 = dict(
    a=lower([[], [0.5], [0, 0.5], [0, 0, 1]]),
    b=[1 / 6, 1 / 3, 1 / 3, 1 / 6],
    c=[0, 0.5, 0.5, 1],
    evals=4,
)
DP5 = dict(
    a=lower([
        [], [1 / 5], [3 / 40, 9 / 40], [44 / 45, -56 / 15, 32 / 9],
        [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729],
        [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656],
    ]),
    b=[35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84],
    c=[0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1],
    evals=6,
)
TSIT5 = dict(
    a=lower([
        [], [0.161], [-0.008480655492356989, 0.335480655492357],
        [2.897153057105493, -6.359448489975075, 4.3622954328695815],
        [5.325864828439257, -11.748883564062828, 7.4955393428898365, -0.09249506636175525],
        [5.86145544294642, -12.92096931784711, 8.159367898576159, -0.071584973281401,
         -0.028269050394068383],
    ]),
    b=[0.09646076681806523, 0.01, 0.4798896504144996, 1.379008574103742,
       -3.290069515436081, 2.324710524099774],
    c=[0, 0.161, 0.327, 0.9, 0.9800255409045097, 1],
    evals=6,
)
CASH_KARP = dict(
    a=lower([
        [], [1 / 5], [3 / 40, 9 / 40], [3 / 10, -9 / 10, 6 / 5],
        [-11 / 54, 5 / 2, -70 / 27, 35 / 27],
        [1631 / 55296, 175 / 512, 575 / 13824, 44275 / 110592, 253 / 4096],
    ]),
    b=[37 / 378, 0, 250 / 621, 125 / 594, 0, 512 / 1771],
    c=[0, 1 / 5, 3 / 10, 3 / 5, 1, 7 / 8],
    evals=6,
)
BS5 = dict(
    a=lower([
        [], [1 / 6], [2 / 27, 4 / 27], [183 / 1372, -162 / 343, 1053 / 1372],
        [68 / 297, -4 / 11, 42 / 143, 1960 / 3861],
        [597 / 22528, 81 / 352, 63099 / 585728, 58653 / 366080, 4617 / 20480],
        [174197 / 959244, -30942 / 79937, 8152137 / 19744439, 666106 / 1039181,
         -29421 / 29068, 482048 / 414219],
    ]),
    b=[587 / 8064, 0, 4440339 / 15491840, 24353 / 124800, 387 / 44800, 2152 / 5985,
       7267 / 94080],
    c=[0, 1 / 6, 2 / 9, 3 / 7, 2 / 3, 3 / 4, 1],
    evals=7,
)
VERNER65 = dict(
    a=lower([
        [], [0.06], [0.019239962962962962, 0.07669337037037037], [0.035975, 0, 0.107925],
        [1.3186834152331484, 0, -5.042058063628562, 4.220674648395414],
        [-41.872591664327516, 0, 159.4325621631375, -122.11921356501003, 5.531743066200054],
        [-54.430156935316504, 0, 207.06725136501848, -158.61081378459, 6.991816585950242,
         -0.018597231062203234],
        [-54.66374178728198, 0, 207.95280625538936, -159.2889574744995, 7.018743740796944,
         -0.018338785905045722, -0.0005119484997882099],
    ]),
    b=[0.03438957868357036, 0, 0, 0.25826245556335037, 0.4209371189673537,
       4.40539646966931, -176.48311902429865, 172.36413340141507],
    c=[0, 0.06, 0.09593333333333333, 0.1439, 0.4973, 0.9725, 0.9995, 1],
    evals=8,
)

PAIRS = [
    ("RK4(3)", RK4), ("Dormand-Prince 5(4)", DP5), ("Tsitouras 5(4)", TSIT5),
    ("Cash-Karp 5(4)", CASH_KARP), ("Bogacki-Shampine 5(4)", BS5),
    ("Verner 6(5)", VERNER65),
]
POINTS = (0.5, 1.0, 1.5, 2.0, 2.5, 3.0)


def best_free(order, stages, grids):
    """Largest interval of exp's Taylor polynomial of `order` plus free
    gamma_(order+1..stages) on the given grids."""
    taylor = [1.0]
    for k in range(1, order + 1):
        taylor.append(taylor[-1] / k)
    best = (0.0, None)
    for free in itertools.product(*grids):
        i = interval(taylor + list(free), dy=4e-3)
        if i > best[0]:
            best = (i, free)
    return interval(taylor + list(best[1])), best[1]


def main():
    print(f"{'pair':<22} {'order':>5} {'evals':>5} {'I':>6} {'I/eval':>6}  |R(iy)| at y = "
          + ", ".join(f"{y:g}" for y in POINTS))
    for name, m in PAIRS:
        g = gammas(m["a"], m["b"])
        i = interval(g)
        values = ", ".join(f"{r_abs(g, y):.6f}" for y in POINTS)
        print(f"{name:<22} {order_met(m['a'], m['b'], m['c']):>5} {m['evals']:>5} {i:>6.3f} "
              f"{i / m['evals']:>6.3f}  {values}")
    print("\nlargest interval of any method (free coefficients of R, grid search):")
    cases = [
        (4, 5, [[k * 1e-4 for k in range(0, 200)]]),
        (4, 6, [[k * 2e-4 for k in range(20, 60)], [k * 4e-5 for k in range(0, 50)]]),
        (5, 6, [[k * 5e-5 for k in range(0, 400)]]),
        (5, 7, [[k * 4e-5 for k in range(15, 65)], [k * 3e-5 for k in range(0, 20)]]),
        (6, 8, [[k * 5e-6 for k in range(0, 80)], [k * 1e-6 for k in range(0, 40)]]),
    ]
    for order, stages, grids in cases:
        i, free = best_free(order, stages, grids)
        coeffs = ", ".join(f"{c:.3g}" for c in free)
        print(f"order {order}, {stages} stages: I = {i:.2f}, I per evaluation {i / stages:.2f} "
              f"(gamma_{order + 1}.. = {coeffs})")


if __name__ == "__main__":
    main()
