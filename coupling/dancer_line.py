"""The dancer_line preset's numbers that the winder runs need
(tests/python/test_winder.py and examples/winder_fmpy.py): the span lengths
with the dancer moved or the unwinder small, the speed-PI tuning for a small
unwinder, and the line-speed profile."""

import math

# The dancer 0.03 m down lengthens both vertical spans by as much (the
# plant checks the given L against its geometry).
DANCER_AT_003 = {"span[2].L": 0.63, "span[3].L": 0.63}


def span1_length(r_unwind):
    """span[1]'s length with the unwinder at radius r_unwind: the common
    tangent to idler1 (0.8 m right, 0.15 m up, radius 0.038 m), both
    wrapped clockwise."""
    return math.sqrt(0.8**2 + 0.15**2 - (r_unwind - 0.038) ** 2)


def speed_gains(r_unwind):
    """The default speed-PI tuning of TensionPiParameters::for_machine
    (docs/coupling.md: Kp_v = wb*R0*M, Ki_v = Kp_v*wb/4, Tt = Kp_v/Ki_v,
    wb = 20 rad/s, M = sum J_k/R0_k^2) for the line with the unwinder at
    r_unwind and the rewinder's core at 0.03 m: the controller FMU holds
    the preset's, tuned for a 0.15 m unwinder, which at 0.045 m (J 125
    times smaller) gives a loop far beyond the 1 ms step."""
    def winder(r, rc):  # MODEL.md §2, the preset's rho_r, rho_w and W
        return math.pi / 2 * 0.1 * (r**4 * 8190 + rc**4 * (8050 - 8190))
    m = (winder(r_unwind, 0.04) / r_unwind**2 + 2 * 0.001 / 0.038**2 + 0.002 / 0.05**2
         + winder(0.04, 0.03) / 0.04**2)
    gains = {}
    for roll, r in (("unwinder", r_unwind), ("rewinder", 0.04)):
        kp = 20 * r * m
        gains.update({f"{roll}.Kp_v": kp, f"{roll}.Ki_v": kp * 5, f"{roll}.Tt": 0.2})
    return gains


def s_curve(v_final, t_ramp):
    """0 to v_final in t_ramp, its acceleration 0 at both ends: (v, dv/dt) at t."""
    def profile(t):
        if t < t_ramp:
            x = math.pi * t / t_ramp
            return 0.5 * v_final * (1 - math.cos(x)), 0.5 * v_final * math.pi / t_ramp * math.sin(x)
        return v_final, 0.0
    return profile
