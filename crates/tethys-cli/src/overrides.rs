//! `--set KEY=VALUE` overrides of scenario keys, and the aliases `timing.T` and `timing.Ts`.
//!
//! Keys are the override paths of the scenario crate
//! ([`Scenario::with_override`](tethys_scenario::Scenario::with_override)): dotted keys with
//! array indices from 0, such as `timing.t_end`, `nominal.mass_factor`, `controllers[3].k1`
//! or `initial.q0[0]`. Values are numbers (`0.5`, `2e-3`, or a fraction such as `9/7`).

use crate::error::CliError;
use std::path::Path;
use tethys_scenario::{Scenario, ScenarioError};

/// One `KEY=VALUE` override.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Override {
    /// The key path, after aliases.
    pub(crate) path: String,
    /// The value.
    pub(crate) value: f64,
    /// The value as an exact integer, when it was written as one (`sensor.seed=9007199254740993`
    /// is beyond what `value` holds exactly).
    pub(crate) integer: Option<i64>,
    /// The text as given, for messages.
    pub(crate) given: String,
}

pub(crate) use tethys_scenario::canonical_path;

/// Parses a number: a decimal (`0.5`, `2e-3`, `-1`) or a fraction (`9/7`).
pub(crate) fn parse_number(text: &str) -> Result<f64, String> {
    let parse = |t: &str| {
        let t = t.trim();
        t.parse::<f64>()
            .map_err(|_| format!("`{t}` is not a number"))
    };
    let value = match text.split_once('/') {
        Some((n, d)) => {
            let (n, d) = (parse(n)?, parse(d)?);
            if d == 0.0 {
                return Err(format!("`{}`: the denominator is zero", text.trim()));
            }
            n / d
        }
        None => parse(text)?,
    };
    if value.is_finite() {
        Ok(value)
    } else {
        Err(format!("`{}` is not a finite number", text.trim()))
    }
}

/// Parses `KEY=VALUE` (clap's value parser for `--set`).
pub(crate) fn parse_set(text: &str) -> Result<Override, String> {
    let Some((key, value)) = text.split_once('=') else {
        return Err(format!(
            "expected KEY=VALUE, for example timing.t_end=0.5 (got `{text}`)"
        ));
    };
    if key.trim().is_empty() {
        return Err(format!("the key is empty in `{text}`"));
    }
    let value_text = value;
    let value = parse_number(value)
        .map_err(|e| format!("{e}; only numeric keys can be set, for example timing.t_end=0.5"))?;
    Ok(Override {
        path: canonical_path(key),
        value,
        integer: value_text.trim().parse::<i64>().ok(),
        given: text.trim().to_owned(),
    })
}

/// Applies `overrides` in order to the scenario read from `file`.
///
/// # Errors
/// The first override that does not fit, as `<file>: --set KEY=VALUE: <why>`.
pub(crate) fn apply(
    scenario: Scenario,
    overrides: &[Override],
    file: &Path,
) -> Result<Scenario, CliError> {
    overrides.iter().try_fold(scenario, |s, o| {
        match o.integer {
            Some(i) => s.with_override_integer(&o.path, i),
            None => s.with_override(&o.path, o.value),
        }
        .map_err(|e| CliError::in_file(file, format!("--set {}: {}", o.given, describe(&e))))
    })
}

/// The message of an override error (the scenario crate's one line).
pub(crate) fn describe(e: &ScenarioError) -> String {
    e.to_string()
}

#[cfg(test)]
mod tests;
