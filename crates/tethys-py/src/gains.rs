//! The gain checker of (10)–(11), the same code and report as `tethys gains --json`.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use tethys_gains::CheckInputs;

/// Checks the Lyapunov gain conditions (10)–(11) and the certificate behind them, and returns
/// the report of `tethys gains --json` as a dict.
///
/// Keyword arguments are the command line's flags with `_` for `-`: `alpha`, `beta`, `k1`, `k2`,
/// `lambda_m`, `lambda_M`, `delta`, `edot_min`, `edot_max`, `sigma2`, `lp`, `margin`. Defaults
/// are the command line's (Table 1's gains at the adaptation's switching value); `lambda_m` and
/// `lambda_M` go together and replace `edot_min`, `edot_max`, `sigma2` and `lp`.
#[pyfunction]
#[pyo3(signature = (**options))]
pub(crate) fn check_gains<'py>(
    py: Python<'py>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let mut inputs = CheckInputs::default();
    let (mut lambda_m, mut lambda_max, mut range_given) = (None, None, None);
    if let Some(options) = options {
        for (k, v) in options.iter() {
            let key: String = k.extract()?;
            if key == "json" {
                return Err(PyValueError::new_err(
                    "`json` is not an option here: the report is always a dict",
                ));
            }
            let value: f64 = v
                .extract()
                .map_err(|_| PyValueError::new_err(format!("`{key}` must be a number")))?;
            let field = match key.as_str() {
                "lambda_m" => {
                    lambda_m = Some(value);
                    continue;
                }
                "lambda_M" => {
                    lambda_max = Some(value);
                    continue;
                }
                "edot_min" => &mut inputs.edot_min,
                "edot_max" => &mut inputs.edot_max,
                "sigma2" => &mut inputs.sigma2,
                "lp" => &mut inputs.lp,
                "delta" => &mut inputs.delta,
                "alpha" => &mut inputs.alpha,
                "beta" => &mut inputs.beta,
                "k1" => &mut inputs.k1,
                "k2" => &mut inputs.k2,
                "margin" => &mut inputs.margin,
                other => {
                    return Err(PyValueError::new_err(format!("unknown option `{other}`")));
                }
            };
            if matches!(key.as_str(), "edot_min" | "edot_max" | "sigma2" | "lp") {
                range_given = Some(key.clone());
            }
            *field = value;
        }
    }
    inputs.lambda = match (lambda_m, lambda_max, range_given) {
        (None, None, _) => None,
        (Some(_), None, _) | (None, Some(_), _) => {
            return Err(PyValueError::new_err(
                "`lambda_m` and `lambda_M` must be given together",
            ));
        }
        (Some(_), Some(_), Some(range)) => {
            return Err(PyValueError::new_err(format!(
                "`lambda_m` and `lambda_M` replace the operating range: `{range}` cannot be given with them"
            )));
        }
        (Some(lm), Some(lmax), None) => Some((lm, lmax)),
    };
    let report = inputs
        .report()
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    let json = serde_json::to_string(&report).map_err(|e| PyValueError::new_err(e.to_string()))?;
    py.import("json")?.getattr("loads")?.call1((json,))
}
