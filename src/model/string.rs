//! MODEL.md §4: the finite-difference axially moving string, boundary sources, boundary control.
