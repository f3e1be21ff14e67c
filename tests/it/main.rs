//! The cross-crate tests of the workspace, one integration binary: the fast evaluation paths
//! against the plain ones on Table 2 (`fast_paths`), and the reproduction end to end
//! (`repro`).

mod fast_paths;
mod repro;
