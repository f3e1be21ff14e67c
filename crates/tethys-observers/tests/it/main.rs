//! Integration tests of the observers crate: HOSTDO convergence on a simulated plant.

mod convergence;
