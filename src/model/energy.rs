//! MODEL.md §4: vibration energy, first natural frequency, dimensionless speed.
