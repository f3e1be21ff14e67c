//! Mutation test: parsing and validation never panic, whatever is done to an example file.
//! (The simulations are not run here.)

use proptest::prelude::*;
use tethys_scenario::{Scenario, examples};

/// Key names, values and fragments that the mutations splice in.
const WORDS: &[&str] = &[
    "kind",
    "controllers",
    "[[controllers]]",
    "[controllers.surface]",
    "lp",
    "l",
    "p",
    "phi",
    "t_end",
    "ts",
    "h",
    "substeps",
    "=",
    "\"",
    "[",
    "]",
    "{",
    "}",
    ",",
    ".",
    "\n",
    "#",
    "nan",
    "inf",
    "-inf",
    "-1",
    "0",
    "1e308",
    "-0.0",
    "1.2857",
    "7",
    "9",
    "\"smc\"",
    "\"cnft-asta\"",
    "\"per-joint\"",
    "\"noise\"",
    "[[reference.joints]]",
    "joints",
    "terms",
    "seed",
    "18446744073709551615",
    "9223372036854775807",
    "true",
    "[1, 2, 3]",
    "[]",
    "é",
    "\u{0}",
];

#[derive(Clone, Debug)]
enum Mutation {
    /// Replace the byte at a position (as a fraction of the length) with one of the words.
    Splice(f64, usize),
    /// Delete a line.
    DeleteLine(f64),
    /// Duplicate a line.
    DuplicateLine(f64),
    /// Swap two lines.
    SwapLines(f64, f64),
    /// Replace the value after the `=` of a line with a word.
    ReplaceValue(f64, usize),
    /// Replace the key before the `=` of a line with a word.
    ReplaceKey(f64, usize),
    /// Truncate the text.
    Truncate(f64),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let f = 0.0..1.0f64;
    let w = 0..WORDS.len();
    prop_oneof![
        (f.clone(), w.clone()).prop_map(|(a, b)| Mutation::Splice(a, b)),
        f.clone().prop_map(Mutation::DeleteLine),
        f.clone().prop_map(Mutation::DuplicateLine),
        (f.clone(), f.clone()).prop_map(|(a, b)| Mutation::SwapLines(a, b)),
        (f.clone(), w.clone()).prop_map(|(a, b)| Mutation::ReplaceValue(a, b)),
        (f.clone(), w).prop_map(|(a, b)| Mutation::ReplaceKey(a, b)),
        f.prop_map(Mutation::Truncate),
    ]
}

#[allow(
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss,
    clippy::cast_precision_loss
)]
fn at(fraction: f64, len: usize) -> usize {
    ((fraction * len as f64) as usize).min(len.saturating_sub(1))
}

fn apply(text: &str, m: &Mutation) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_owned).collect();
    let n = lines.len();
    match *m {
        Mutation::Splice(pos, w) => {
            let mut bytes = text.as_bytes().to_vec();
            if !bytes.is_empty() {
                let i = at(pos, bytes.len());
                bytes.splice(i..=i, WORDS[w].bytes());
            }
            return String::from_utf8_lossy(&bytes).into_owned();
        }
        Mutation::DeleteLine(pos) if n > 0 => {
            lines.remove(at(pos, n));
        }
        Mutation::DuplicateLine(pos) if n > 0 => {
            let i = at(pos, n);
            let l = lines[i].clone();
            lines.insert(i, l);
        }
        Mutation::SwapLines(a, b) if n > 0 => lines.swap(at(a, n), at(b, n)),
        Mutation::ReplaceValue(pos, w) if n > 0 => {
            let i = at(pos, n);
            if let Some(eq) = lines[i].find('=') {
                lines[i] = format!("{} {}", &lines[i][..=eq], WORDS[w]);
            }
        }
        Mutation::ReplaceKey(pos, w) if n > 0 => {
            let i = at(pos, n);
            if let Some(eq) = lines[i].find('=') {
                lines[i] = format!("{} {}", WORDS[w], &lines[i][eq..]);
            }
        }
        Mutation::Truncate(pos) => {
            let cut = at(pos, text.len());
            let cut = (0..=cut)
                .rev()
                .find(|c| text.is_char_boundary(*c))
                .unwrap_or(0);
            return text[..cut].to_owned();
        }
        _ => {}
    }
    lines.join("\n")
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn parsing_mutated_examples_never_panics(
        example in 0..examples::ALL.len(),
        mutations in proptest::collection::vec(mutation(), 1..6),
    ) {
        let mut text = examples::ALL[example].1.to_owned();
        for m in &mutations {
            text = apply(&text, m);
        }
        match Scenario::from_toml_str(&text) {
            Ok(s) => {
                // A scenario that parses writes out and reads back to itself, and validates.
                prop_assert!(s.validate().is_ok());
                let back = Scenario::from_toml_str(&s.to_toml_string());
                prop_assert!(back.is_ok(), "{:?}", back);
            }
            Err(e) => {
                // Every error renders to one non-empty line.
                let msg = e.to_string();
                prop_assert!(!msg.is_empty() && !msg.contains('\n'), "{}", msg);
            }
        }
    }
}
