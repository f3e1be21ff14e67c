//! Integration tests of the closed loop, with small mock components (see `mocks`).

mod determinism;
mod divergence;
mod dtrue;
mod memo;
mod mocks;
mod order;
mod paper;
mod recording;
mod rk4;
