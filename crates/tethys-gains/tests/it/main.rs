//! The integration tests of `tethys-gains`, one binary (`docs/ARCHITECTURE.md`): the properties
//! of the checker, each in its module, with the exact-arithmetic helpers in [`common`].

mod common;
mod dynamics;
mod implications;
mod q_matrix;
mod robustness;
mod table1;
