//! What the measurement programs of `src/bin/` share (bench/README.md):
//! the benchmark scenario of docs/PERFORMANCE.md ("Command") and the long
//! run through the C ABI of `soak` (scaled down by tests/fmi_soak.rs).
//! Not a library for users: the examples (`examples/`) are what a user
//! copies.

pub mod scenario;
pub mod soak;
