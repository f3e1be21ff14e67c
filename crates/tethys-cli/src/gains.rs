//! `tethys gains` (and `cargo xtask gains`, which runs it): the flags of the gain-condition
//! checker of `tethys-gains`, parsed into its [`CheckInputs`], and the report written as text
//! or, with `--json`, as the JSON of its `serde` derives.
//!
//! The defaults are [`CheckInputs::default`]'s (documented in `tethys-gains`): Table 1 at the
//! switching value of the adaptation, `δ = 1`, `|ė| ∈ [0.01, 1]` rad/s. `--lambda-m` and
//! `--lambda-M` (both together) replace the operating range and conflict with `--edot-min`,
//! `--edot-max`, `--sigma2` and `--lp`.

use std::io::Write;

use clap::Parser;
use tethys_gains::{CheckInputs, Report};

/// Check the Lyapunov gain conditions (10)-(11) of Theorem 1 (CNFT-ASTA) for given gains.
///
/// Reports every inequality of (10) and (11), the matrices Omega and Psi of (19) and Q of (22)
/// with robust positive-definiteness verdicts, the rates rho1 and rho2 of (25), the minimal
/// gains, and what the certificate does not cover. The exit status is 0 whether or not the
/// gains pass; it is non-zero only for bad input.
///
/// ```
/// use clap::Parser;
/// use tethys_cli::gains::GainsArgs;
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
        default_value_t = CheckInputs::default().edot_min,
        allow_negative_numbers = true
    )]
    pub edot_min: f64,

    /// Upper end of the operating range, rad/s; gives lambda_M = sigma2 (l/p) edot-max^(l/p - 1).
    #[arg(
        long = "edot-max",
        value_name = "RAD_PER_S",
        default_value_t = CheckInputs::default().edot_max,
        allow_negative_numbers = true
    )]
    pub edot_max: f64,

    /// sigma2 of the surface (6), for the operating range (Table 1: 1).
    #[arg(long, default_value_t = CheckInputs::default().sigma2, allow_negative_numbers = true)]
    pub sigma2: f64,

    /// l/p of the surface (6), in (1, 2), as a number or a fraction such as 9/7 (Table 1, NOTES 8).
    // The default is written as the fraction for the help text; a test pins it to
    // `CheckInputs::default().lp`.
    #[arg(long, value_name = "L/P", default_value = LP_DEFAULT, value_parser = parse_ratio, allow_negative_numbers = true)]
    pub lp: f64,

    /// delta > 0 of Assumption 4, ||D|| <= delta ||s|| (the paper gives none).
    #[arg(long, default_value_t = CheckInputs::default().delta, allow_negative_numbers = true)]
    pub delta: f64,

    /// alpha >= 0 (default: alpha_m = 0.5, where the adaptation (9) switches).
    #[arg(long, default_value_t = CheckInputs::default().alpha, allow_negative_numbers = true)]
    pub alpha: f64,

    /// beta >= 0 (default: 2 kappa alpha_m = 0.5 with kappa = 0.5).
    #[arg(long, default_value_t = CheckInputs::default().beta, allow_negative_numbers = true)]
    pub beta: f64,

    /// k1 >= 0 (Table 1: 15).
    #[arg(long, default_value_t = CheckInputs::default().k1, allow_negative_numbers = true)]
    pub k1: f64,

    /// k2 >= 0 (Table 1: 0.1).
    #[arg(long, default_value_t = CheckInputs::default().k2, allow_negative_numbers = true)]
    pub k2: f64,

    /// Relative margin of the suggested minimal gains above their thresholds.
    #[arg(long, default_value_t = CheckInputs::default().margin, allow_negative_numbers = true)]
    pub margin: f64,

    /// Print the report as JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

/// `--lp`'s default, Table 1's `l/p` (NOTES 8).
const LP_DEFAULT: &str = "9/7";

impl GainsArgs {
    /// The checker's inputs (clap guarantees that the two lambda flags come together).
    #[must_use]
    pub fn inputs(&self) -> CheckInputs {
        CheckInputs {
            lambda: self.lambda_min.zip(self.lambda_max),
            edot_min: self.edot_min,
            edot_max: self.edot_max,
            sigma2: self.sigma2,
            lp: self.lp,
            delta: self.delta,
            alpha: self.alpha,
            beta: self.beta,
            k1: self.k1,
            k2: self.k2,
            margin: self.margin,
        }
    }

    /// The report for these arguments.
    ///
    /// # Errors
    /// Bad input, as [`CheckInputs::report`].
    pub fn report(&self) -> Result<Report, tethys_gains::Error> {
        self.inputs().report()
    }

    /// Checks the gains and writes the report (text, or pretty JSON and a newline with `--json`)
    /// to `out`.
    ///
    /// # Errors
    /// Bad input (as [`CheckInputs::report`]) or a failed write. Gains that fail the
    /// conditions are not an error.
    pub fn run(&self, out: &mut dyn Write) -> Result<(), Box<dyn std::error::Error>> {
        let report = self.report()?;
        if self.json {
            writeln!(out, "{}", serde_json::to_string_pretty(&report)?)?;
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
