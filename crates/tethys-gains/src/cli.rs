//! The command line of the checker, parsed once here so that `cargo xtask gains` and the `tethys`
//! command line embed the very same [`GainsArgs`].
//!
//! Defaults (all printed under "Values used" in the report):
//!
//! | flag | default | why |
//! |---|---|---|
//! | `--edot-min`, `--edot-max` | 0.01, 1 rad/s | an operating range of `\|ė_i\|` that excludes `ė_i = 0` (NOTES 17); the paper's reference moves at up to 0.65 rad/s |
//! | `--sigma2`, `--lp` | 1, 9/7 | Table 1 (`l/p` read as 9/7, NOTES 8) |
//! | `--delta` | 1 | the paper gives no `δ`; 1 is a neutral unit bound `‖D‖ ≤ ‖s‖` |
//! | `--alpha`, `--beta` | 0.5, 0.5 | where the adaptation (9) switches: `α = α_m = 0.5` and `β = 2κα = 0.5` with `κ = 0.5`. At the adaptation start `α = β = 0` nothing can be definite |
//! | `--k1`, `--k2` | 15, 0.1 | Table 1 |
//! | `--margin` | 0.01 | relative margin of the suggested minimal gains |
//!
//! `--lambda-m` and `--lambda-M` (both together) replace the operating range and conflict with
//! `--edot-min`, `--edot-max`, `--sigma2` and `--lp`.

use std::io::Write;

use clap::Parser;

use crate::bounds::{GainBounds, Gains, OperatingRange};
use crate::error::Error;
use crate::minimal::DEFAULT_MARGIN;
use crate::report::Report;

/// Default `δ` of Assumption 4.
pub const DEFAULT_DELTA: f64 = 1.0;

/// Check the Lyapunov gain conditions (10)-(11) of Theorem 1 (CNFT-ASTA) for given gains.
///
/// Reports every inequality of (10) and (11), the matrices Omega and Psi of (19) and Q of (22)
/// with robust positive-definiteness verdicts, the rates rho1 and rho2 of (25), the minimal
/// gains, and what the certificate does not cover. The exit status is 0 whether or not the
/// gains pass; it is non-zero only for bad input.
///
/// ```
/// use clap::Parser;
/// use tethys_gains::cli::GainsArgs;
/// let args = GainsArgs::try_parse_from(["gains", "--lambda-m", "1", "--lambda-M", "1.5",
///     "--delta", "0.2", "--alpha", "1", "--beta", "25", "--k1", "1", "--k2", "100", "--json"])?;
/// let mut out = Vec::new();
/// args.run(&mut out)?;
/// let json: serde_json::Value = serde_json::from_slice(&out)?;
/// assert_eq!(json["all_hold"], true);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Debug, PartialEq, Parser)]
#[command(
    name = "gains",
    about = "Check the Lyapunov gain conditions (10)-(11) of Theorem 1 (CNFT-ASTA) for given gains.",
    long_about = "Check the Lyapunov gain conditions (10)-(11) of Theorem 1 (CNFT-ASTA) for given \
gains.\n\nReports every inequality of (10) and (11), the matrices Omega and Psi of (19) and Q of \
(22) with robust positive-definiteness verdicts, the rates rho1 and rho2 of (25), the minimal \
gains for the given alpha, and what the certificate does not cover (frozen P, alpha, beta; not \
at edot = 0).\n\nThe bounds of P come from --lambda-m/--lambda-M, or else from the operating \
range |edot_i| in [--edot-min, --edot-max] with --sigma2 and --lp (NOTES 17). Defaults: Table 1 \
(k1 = 15, k2 = 0.1, sigma2 = 1, l/p = 9/7), alpha = beta = 0.5 (where the adaptation switches), \
delta = 1, |edot| in [0.01, 1] rad/s.\n\nThe exit status is 0 whether or not the gains pass; it \
is non-zero only for bad input."
)]
pub struct GainsArgs {
    /// Lower bound lambda_m > 0 of the eigenvalues of P (Assumption 3). Needs --lambda-M;
    /// replaces the operating range [--edot-min, --edot-max].
    #[arg(
        long = "lambda-m",
        value_name = "LAMBDA_m",
        requires = "lambda_max",
        conflicts_with_all = ["edot_min", "edot_max", "sigma2", "lp"],
        allow_negative_numbers = true
    )]
    pub lambda_min: Option<f64>,

    /// Upper bound lambda_M >= lambda_m of the eigenvalues of P (Assumption 3). Needs --lambda-m.
    #[arg(
        long = "lambda-M",
        value_name = "LAMBDA_M",
        requires = "lambda_min",
        conflicts_with_all = ["edot_min", "edot_max", "sigma2", "lp"],
        allow_negative_numbers = true
    )]
    pub lambda_max: Option<f64>,

    /// Lower end of the operating range |edot_i| in [edot-min, edot-max], rad/s; gives
    /// lambda_m = sigma2 (l/p) edot-min^(l/p - 1) (NOTES 17).
    #[arg(
        long = "edot-min",
        value_name = "RAD_PER_S",
        default_value_t = 0.01,
        allow_negative_numbers = true
    )]
    pub edot_min: f64,

    /// Upper end of the operating range, rad/s; gives lambda_M = sigma2 (l/p) edot-max^(l/p - 1).
    #[arg(
        long = "edot-max",
        value_name = "RAD_PER_S",
        default_value_t = 1.0,
        allow_negative_numbers = true
    )]
    pub edot_max: f64,

    /// sigma2 of the surface (6), for the operating range (Table 1: 1).
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    pub sigma2: f64,

    /// l/p of the surface (6), in (1, 2), as a number or a fraction such as 9/7 (Table 1, NOTES 8).
    #[arg(long, value_name = "L/P", default_value = "9/7", value_parser = parse_ratio, allow_negative_numbers = true)]
    pub lp: f64,

    /// delta > 0 of Assumption 4, ||D|| <= delta ||s|| (the paper gives none).
    #[arg(long, default_value_t = DEFAULT_DELTA, allow_negative_numbers = true)]
    pub delta: f64,

    /// alpha >= 0 (default: alpha_m = 0.5, where the adaptation (9) switches).
    #[arg(long, default_value_t = 0.5, allow_negative_numbers = true)]
    pub alpha: f64,

    /// beta >= 0 (default: 2 kappa alpha_m = 0.5 with kappa = 0.5).
    #[arg(long, default_value_t = 0.5, allow_negative_numbers = true)]
    pub beta: f64,

    /// k1 >= 0 (Table 1: 15).
    #[arg(long, default_value_t = 15.0, allow_negative_numbers = true)]
    pub k1: f64,

    /// k2 >= 0 (Table 1: 0.1).
    #[arg(long, default_value_t = 0.1, allow_negative_numbers = true)]
    pub k2: f64,

    /// Relative margin of the suggested minimal gains above their thresholds.
    #[arg(long, default_value_t = DEFAULT_MARGIN, allow_negative_numbers = true)]
    pub margin: f64,

    /// Print the report as JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

impl GainsArgs {
    /// The validated inputs: bounds, the operating range they come from (if any), and gains.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] or [`Error::InvertedRange`] naming the offending input.
    pub fn inputs(&self) -> Result<(GainBounds, Option<OperatingRange>, Gains), Error> {
        let gains = Gains::new(self.alpha, self.beta, self.k1, self.k2)?;
        match (self.lambda_min, self.lambda_max) {
            (Some(lm), Some(lmax)) => Ok((GainBounds::new(lm, lmax, self.delta)?, None, gains)),
            _ => {
                let range =
                    OperatingRange::new(self.sigma2, self.lp, self.edot_min, self.edot_max)?;
                Ok((range.bounds(self.delta)?, Some(range), gains))
            }
        }
    }

    /// The report for these arguments.
    ///
    /// # Errors
    /// As [`inputs`](Self::inputs) and [`Report::new`].
    pub fn report(&self) -> Result<Report, Error> {
        let (bounds, range, gains) = self.inputs()?;
        Report::new(bounds, range, gains, self.margin)
    }

    /// Checks the gains and writes the report (text, or JSON with `--json`) to `out`.
    ///
    /// # Errors
    /// Bad input ([`Error::InvalidParameter`], [`Error::InvertedRange`], [`Error::NonFinite`]) or
    /// a failed write. Gains that fail the conditions are not an error.
    pub fn run(&self, out: &mut dyn Write) -> Result<(), Error> {
        let report = self.report()?;
        if self.json {
            writeln!(out, "{}", report.to_json()?)?;
        } else {
            write!(out, "{}", report.render_text())?;
        }
        Ok(())
    }
}

/// Parses `9/7` or `1.2857` as an f64.
fn parse_ratio(text: &str) -> Result<f64, String> {
    let parse = |t: &str| {
        t.trim()
            .parse::<f64>()
            .map_err(|e| format!("`{t}` is not a number: {e}"))
    };
    match text.split_once('/') {
        Some((num, den)) => {
            let (n, d) = (parse(num)?, parse(den)?);
            if d == 0.0 {
                Err("the denominator is zero".to_owned())
            } else {
                Ok(n / d)
            }
        }
        None => parse(text),
    }
}

#[cfg(test)]
mod tests;
