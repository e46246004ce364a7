//! `proptest` strategies for random polytopes, points and cones (feature `proptest`).
