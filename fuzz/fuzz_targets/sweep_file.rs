//! A sweep file's text through parsing and the validation of its runs' scenarios (at most the
//! first 64), as `tethys check` does. Relative paths resolve against a folder that does not
//! exist.
#![no_main]

use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let file = Path::new("/nonexistent-tethys-fuzz/sweep.toml");
        if let Ok(spec) = tethys_scenario::sweep::parse(text, file) {
            for r in 0..spec.runs().min(64) {
                let _ = spec.scenario(r, &spec.values(r));
            }
        }
    }
});
