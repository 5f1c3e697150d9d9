//! MODEL.md §5: speed regulation by computed torque.
