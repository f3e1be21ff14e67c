//! Mutated scenario files never make the binary panic: `tethys check` and a short
//! `tethys run` on them exit with 0, 1 or 2 (never 101), print no "panicked", and a failure is
//! one `error:` line.

use crate::common::{temp_dir, tethys_in};
use proptest::prelude::*;
use tethys_scenario::examples;

/// Replacement tokens for numbers: out of range, wrong type, non-finite, huge and tiny.
const TOKENS: [&str; 12] = [
    "-1",
    "0",
    "0.5",
    "1e9",
    "-1e-9",
    "7",
    "nan",
    "inf",
    "\"x\"",
    "true",
    "[1, 2, 3]",
    "{ a = 1 }",
];

#[derive(Clone, Debug)]
enum Mutation {
    /// Delete `len` characters at a position.
    Delete { at: usize, len: usize },
    /// Replace the number nearest after a position with a token.
    Number { at: usize, token: usize },
    /// Duplicate a line.
    DuplicateLine { line: usize },
    /// Swap two lines.
    SwapLines { a: usize, b: usize },
    /// Insert a character.
    Insert { at: usize, c: char },
    /// Transpose two adjacent characters (a typo).
    Transpose { at: usize },
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), 1..8usize).prop_map(|(at, len)| Mutation::Delete { at, len }),
        (any::<usize>(), 0..TOKENS.len()).prop_map(|(at, token)| Mutation::Number { at, token }),
        any::<usize>().prop_map(|line| Mutation::DuplicateLine { line }),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::SwapLines { a, b }),
        (
            any::<usize>(),
            prop::sample::select(vec!['[', ']', '=', '"', '.', '\n', '#', ',', 'x', '{'])
        )
            .prop_map(|(at, c)| Mutation::Insert { at, c }),
        any::<usize>().prop_map(|at| Mutation::Transpose { at }),
    ]
}

fn apply(text: &str, m: &Mutation) -> String {
    let mut chars: Vec<char> = text.chars().collect();
    let n = chars.len().max(1);
    match *m {
        Mutation::Delete { at, len } => {
            let at = at % n;
            let end = (at + len).min(chars.len());
            chars.drain(at.min(chars.len())..end);
        }
        Mutation::Number { at, token } => {
            let s: String = chars.iter().collect();
            let start = at % n;
            let pos = s
                .char_indices()
                .skip(start)
                .find(|(_, c)| c.is_ascii_digit())
                .map(|(i, _)| i);
            if let Some(i) = pos {
                let end = s[i..]
                    .find(|c: char| !(c.is_ascii_digit() || c == '.' || c == 'e' || c == '-'))
                    .map_or(s.len(), |e| i + e);
                return format!("{}{}{}", &s[..i], TOKENS[token], &s[end..]);
            }
        }
        Mutation::DuplicateLine { line } => {
            let mut lines: Vec<&str> = text.lines().collect();
            if !lines.is_empty() {
                let i = line % lines.len();
                let l = lines[i];
                lines.insert(i, l);
            }
            return lines.join("\n");
        }
        Mutation::SwapLines { a, b } => {
            let mut lines: Vec<&str> = text.lines().collect();
            if !lines.is_empty() {
                let (a, b) = (a % lines.len(), b % lines.len());
                lines.swap(a, b);
            }
            return lines.join("\n");
        }
        Mutation::Insert { at, c } => chars.insert(at % n, c),
        Mutation::Transpose { at } => {
            if chars.len() > 1 {
                let i = at % (chars.len() - 1);
                chars.swap(i, i + 1);
            }
        }
    }
    chars.into_iter().collect()
}

#[track_caller]
fn assert_no_panic(r: &crate::common::Run, what: &str) {
    assert!(
        matches!(r.code, 0..=2),
        "{what}: exit status {}: {}",
        r.code,
        r.stderr
    );
    assert!(!r.stderr.contains("panicked"), "{what}: {}", r.stderr);
    if r.code != 0 {
        let errors = r.stderr.lines().filter(|l| l.starts_with("error:")).count();
        assert!(errors >= 1, "{what}: no error line: {}", r.stderr);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn mutated_scenarios_never_panic(
        example in 0..examples::ALL.len(),
        mutations in prop::collection::vec(mutation(), 1..4),
    ) {
        let (name, text) = examples::ALL[example];
        let mutated = mutations.iter().fold(text.to_owned(), |t, m| apply(&t, m));
        let dir = temp_dir("fuzz");
        let file = dir.join(format!("{name}.toml"));
        std::fs::write(&file, &mutated).unwrap();
        let file = file.to_str().unwrap();
        let check = tethys_in(&dir, &["check", file]);
        assert_no_panic(&check, "check");
        // A short run with the timing forced small, whatever the mutation did to it.
        let run = tethys_in(&dir, &[
            "run", file, "--out", "o", "--no-plots", "-q",
            "--set", "timing.ts=0.01", "--set", "timing.substeps=2", "--set", "timing.T=0.05",
        ]);
        assert_no_panic(&run, "run");
        if run.code == 0 {
            prop_assert!(dir.join("o/metrics.json").exists());
        } else {
            prop_assert!(!dir.join("o").exists() || !dir.join("o/metrics.json").exists());
        }
    }
}
