//! MODEL.md §3: span tension, Kelvin-Voigt damping, slack, upwind transport.
