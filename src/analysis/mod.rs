//! Modal analysis of a discretised span and the Wickert-Mote closed-form
//! solution (MODEL.md §4, §10).

pub mod modal;
