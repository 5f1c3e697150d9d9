//! The generic stepping core: a model, its integrator, its inputs and the
//! run's events, advanced one communication step at a time (placeholder API;
//! the numerics helper fills it in).
