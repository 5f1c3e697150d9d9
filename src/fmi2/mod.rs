//! The FMI 2.0 Co-Simulation layer: the only place with `unsafe`.
