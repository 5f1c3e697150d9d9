//! MODEL.md §2: winder radius and inertia, the roll equation, friction.
