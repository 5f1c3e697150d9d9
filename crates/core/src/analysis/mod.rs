//! Modal analysis of a discretised span and the Wickert-Mote closed-form
//! solution (MODEL.md §4, §10).

pub mod linearize;
pub mod modal;
pub mod quadrature;
pub mod wickert_mote;

pub use modal::{FreeResponse, ModalError, Mode, SpanParameters};
pub use wickert_mote::{DimensionalWickertMote, WickertMote, WickertMoteError};
