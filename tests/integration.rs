//! The integration tests of the top package, one module per file of
//! tests/, in one test binary: it links once (30 binaries each linked every
//! crate and compiled their generic code again: 94 s of CI's CPU), and its
//! long tests (the Wine and qemu runs, the speed-law study) share the two
//! cores instead of each holding one while the other waits. Run one file
//! with a filter: `cargo test --test integration fmi_state::`.
//! tests/fmi_soak.rs is its own binary: it measures the process's RSS.

#[path = "support/data.rs"]
mod data;
mod fmi3_support;
mod fmi_support;
mod fuzz_harness;
mod platform_support;
#[path = "support/speed_loop.rs"]
mod speed_loop;

mod controllers_loop;
mod controllers_units;
mod controllers_winder;
mod exchange;
mod fmi3;
mod fmi3_cs;
mod fmi3_derivatives;
mod fmi3_platforms;
mod fmi_brake;
mod fmi_controllers;
mod fmi_description;
mod fmi_events;
mod fmi_header;
mod fmi_import;
mod fmi_messages;
mod fmi_modal;
mod fmi_real_line;
mod fmi_runtime;
mod fmi_state;
mod fmu_platforms;
mod fuzz_replay;
mod golden;
mod interface_dependencies;
mod linearize;
mod me_structure;
mod model_derivatives;
mod speed_law_extrapolation;
