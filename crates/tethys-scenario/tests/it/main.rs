//! Integration tests of the scenario layer: the example files, the error messages, overrides,
//! the round trip through TOML, runs, a mutation test of the parser, the defaults against the
//! components' own, and the keys of `docs/scenarios.md` against the schema.

mod alloc;
mod defaults;
mod doc_keys;
mod errors;
mod examples;
mod fuzz;
mod joint_gains;
mod overrides;
mod roundtrip;
mod runs;
mod urdf;
