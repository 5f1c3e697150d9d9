//! The core's integration tests (model, simulation, analysis, golden runs)
//! in one test binary, so that they link once: `cargo test --test core`,
//! or one group with a filter, e.g. `cargo test -p r2r-core --test core model_string::`.

#[path = "../../../../tests/support/data.rs"]
mod data;

mod analysis_modal;
mod analysis_wickert_mote;
mod geometry_dancer;
mod geometry_span;
mod geometry_span_equation;
mod line_brake;
mod line_events;
mod line_model;
mod line_step_checks;
mod line_traction;
mod line_validation;
mod model_alloc;
mod model_both_ends;
mod model_machine;
mod model_modal;
mod model_rhs;
mod model_string;
mod model_validation;
mod simulation_slack;
mod simulation_snapshot;
mod wickert_mote;
