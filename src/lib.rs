//! The root package of the workspace: it holds no code of its own, only the
//! integration tests that cross the crates (`tests/`: the packed FMUs through
//! C, fmpy and the `fmi` importer, against the core) and the examples a user
//! copies (`examples/`). The layers are the crates (docs/architecture.md):
//! `r2r-core` → `r2r-interface` → `r2r-fmi2`, `fmu-build`, `r2r-cli`.

#![forbid(unsafe_code)]
