//! Reports of runs: metric columns, number formatting, JSON documents and text and Markdown
//! tables. Every metric comes from [`tethys_sim::Metrics::rows`], so a metric added to the sim
//! crate shows up here without changes (with its raw name as the label).

use serde_json::{Value, json};
use std::fmt::Write as _;
use tethys_core::Vector;
use tethys_scenario::{RunOutput, Scenario};
use tethys_sim::{Metrics, Outcome, StopReason};

/// A metrics value with every optional metric present, to list all metric names.
fn all_metrics<const N: usize>() -> Metrics<N> {
    let zero = Vector::<N>::zeros();
    Metrics {
        samples: 0,
        ts: 1.0,
        transient: 0.0,
        iae: zero,
        rmse: zero,
        eci: zero,
        integral_abs_error: zero,
        integral_torque_sq: zero,
        max_abs_error_after_transient: Some(zero),
        torque_total_variation: zero,
        torque_sign_reversals: [0; N],
        observer_error_rms: Some(zero),
        disturbance_rms: zero,
        observer_relative_error: Some(zero),
        torque_hf_ratio: zero,
        initial_abs_error: zero,
        reaching_time: [Some(0.0); N],
        state_min: Default::default(),
        state_max: Default::default(),
    }
}

/// The metric names of the sim crate, in its order (`IAE`, `RMSE`, `ECI`, …).
pub(crate) fn metric_names() -> Vec<&'static str> {
    let mut names: Vec<&'static str> = Vec::new();
    for row in all_metrics::<1>().rows() {
        if !names.contains(&row.name) {
            names.push(row.name);
        }
    }
    names
}

/// The CSV columns of the metrics for `N` joints: `<name>_<joint>` (`IAE_1`, `IAE_2`,
/// `RMSE_1`, …).
pub(crate) fn metric_columns<const N: usize>() -> Vec<String> {
    all_metrics::<N>()
        .rows()
        .iter()
        .map(|r| format!("{}_{}", r.name, r.joint))
        .collect()
}

/// [`metric_columns`] for a joint count known at run time (1 ..= 7; empty otherwise).
pub(crate) fn metric_columns_for(joints: usize) -> Vec<String> {
    tethys_scenario::with_joint_count!(joints, N => metric_columns::<N>(), else Vec::new())
}

/// The value of every column of [`metric_columns`] for `metrics` (`None` where absent).
pub(crate) fn metric_cells<const N: usize>(metrics: &Metrics<N>) -> Vec<Option<f64>> {
    let rows = metrics.rows();
    all_metrics::<N>()
        .rows()
        .iter()
        .map(|c| {
            rows.iter()
                .find(|r| r.name == c.name && r.joint == c.joint)
                .map(|r| r.value)
        })
        .collect()
}

/// The values of metric `name` per joint (`None` where absent).
pub(crate) fn metric_values<const N: usize>(metrics: &Metrics<N>, name: &str) -> [Option<f64>; N] {
    let mut out = [None; N];
    for row in metrics.rows() {
        if row.name == name
            && let Some(slot) = row.joint.checked_sub(1).and_then(|j| out.get_mut(j))
        {
            *slot = Some(row.value);
        }
    }
    out
}

/// A label with the unit for a metric name.
pub(crate) fn metric_label(name: &str, transient: f64) -> String {
    match name {
        "IAE" => "IAE = Σ|e| (rad)".to_owned(),
        "RMSE" => "RMSE (rad)".to_owned(),
        "ECI" => "ECI = Στ² (N²·m²)".to_owned(),
        "int_abs_e" => "∫|e| dt (rad·s)".to_owned(),
        "int_tau_sq" => "∫τ² dt (N²·m²·s)".to_owned(),
        "max_abs_e_after_transient" => format!("max |e|, t ≥ {} s (rad)", num(transient)),
        "tau_total_variation" => "chattering: Σ|Δτ| (N·m)".to_owned(),
        "tau_sign_reversals" => "chattering: sign reversals of Δτ".to_owned(),
        "observer_error_rms" => format!("observer: RMS(Δ̂ − Δ), t ≥ {} s (rad/s²)", num(transient)),
        "observer_relative_error" => {
            format!("observer: RMS(Δ̂ − Δ) / RMS(Δ), t ≥ {} s", num(transient))
        }
        "disturbance_rms" => format!("RMS(Δ), t ≥ {} s (rad/s²)", num(transient)),
        "tau_hf_ratio" => format!(
            "chattering: high-frequency share of τ ({} s moving average)",
            num(tethys_sim::SMOOTHING_WINDOW)
        ),
        "reaching_time" => format!(
            "reaching time, |e| ≤ {}·|e(0)| (s)",
            num(tethys_sim::REACHING_FRACTION)
        ),
        other => other.to_owned(),
    }
}

/// The one spelling of an infinite value in every file and report the command line writes
/// (docs/scenarios.md, "Absent and non-finite values"): `inf` or `-inf`. `None` for a finite
/// value and for NaN: a NaN is no value at all, written as absent (JSON `null`, an empty CSV
/// cell, `–` in tables), so that no file ever holds `NaN`.
pub(crate) fn non_finite_word(v: f64) -> Option<&'static str> {
    if v == f64::INFINITY {
        Some("inf")
    } else if v == f64::NEG_INFINITY {
        Some("-inf")
    } else {
        None
    }
}

/// A value in a JSON report: `null` when absent or NaN, a number when finite, and the string of
/// [`non_finite_word`] when infinite (JSON has no infinity, and `null` means absent).
pub(crate) fn json_value(v: Option<f64>) -> Value {
    match v {
        Some(x) if !x.is_nan() => non_finite_word(x).map_or_else(|| json!(x), |w| json!(w)),
        _ => Value::Null,
    }
}

/// A number for people: 5 significant digits, in scientific notation outside [1e-3, 1e6).
pub(crate) fn num(v: f64) -> String {
    if let Some(word) = non_finite_word(v) {
        return word.to_owned();
    }
    if v.is_nan() {
        return "–".to_owned();
    }
    if v == 0.0 {
        return "0".to_owned();
    }
    let a = v.abs();
    if (1e-3..1e6).contains(&a) {
        #[allow(clippy::cast_possible_truncation)] // |log10| < 7
        let digits = (4 - a.log10().floor() as i32).clamp(0, 8);
        #[allow(clippy::cast_sign_loss)] // clamped to [0, 8]
        let s = format!("{v:.*}", digits as usize);
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_owned()
        } else {
            s
        }
    } else {
        format!("{v:.4e}")
    }
}

/// A wall-clock duration in seconds, to the millisecond.
pub(crate) fn seconds(v: f64) -> String {
    format!("{v:.3}")
}

/// `num` of an optional value, `–` when absent.
pub(crate) fn num_or_dash(v: Option<f64>) -> String {
    v.map_or_else(|| "–".to_owned(), num)
}

/// A CSV cell: shortest round-trip formatting, empty when absent, [`non_finite_word`] when not
/// finite.
pub(crate) fn cell(v: Option<f64>) -> String {
    match v {
        Some(v) if !v.is_nan() => {
            non_finite_word(v).map_or_else(|| tethys_core::Number(v).to_string(), str::to_owned)
        }
        _ => String::new(),
    }
}

/// `completed` or `diverged`.
pub(crate) fn status<const N: usize>(outcome: &Outcome<N>) -> &'static str {
    match outcome.stop {
        StopReason::Completed => "completed",
        StopReason::Diverged { .. } => "diverged",
    }
}

/// The time at which a run stopped: the divergence time, or the final time.
pub(crate) fn stop_time<const N: usize>(outcome: &Outcome<N>) -> f64 {
    match outcome.stop {
        StopReason::Completed => outcome.final_time,
        StopReason::Diverged { t, .. } => t,
    }
}

/// The outcome as JSON.
pub(crate) fn outcome_json<const N: usize>(outcome: &Outcome<N>, planned: u64) -> Value {
    let (diverged_at, reason) = match outcome.stop {
        StopReason::Completed => (None, None),
        StopReason::Diverged { t, reason } => (Some(t), Some(reason.to_string())),
    };
    json!({
        "status": status(outcome),
        "stop_reason": outcome.stop.to_string(),
        "samples": outcome.samples,
        "samples_planned": planned,
        "final_time": outcome.final_time,
        "final_state": {
            "q": outcome.final_state.q.iter().map(|x| json_value(Some(*x))).collect::<Vec<_>>(),
            "qd": outcome.final_state.qd.iter().map(|x| json_value(Some(*x))).collect::<Vec<_>>(),
        },
        "diverged_at": diverged_at,
        "divergence_reason": reason,
    })
}

/// The metrics as JSON: `samples`, `ts`, `transient`, then every metric of the sim crate as
/// an array over the joints (`null` where absent or NaN, `"inf"` or `"-inf"` where not
/// finite: [`json_value`]).
pub(crate) fn metrics_json<const N: usize>(metrics: &Metrics<N>) -> Value {
    let mut map = serde_json::Map::new();
    map.insert("samples".into(), json!(metrics.samples));
    map.insert("ts".into(), json!(metrics.ts));
    map.insert("transient".into(), json!(metrics.transient));
    for name in metric_names() {
        let values = metric_values(metrics, name);
        let value = if values.iter().all(Option::is_none) {
            Value::Null
        } else {
            Value::Array(values.iter().map(|v| json_value(*v)).collect())
        };
        let value = if name == "tau_sign_reversals" {
            json!(metrics.torque_sign_reversals.as_slice())
        } else {
            value
        };
        map.insert(name.to_owned(), value);
    }
    Value::Object(map)
}

/// The timing of a scenario as JSON.
pub(crate) fn timing_json(scenario: &Scenario) -> Value {
    let t = &scenario.timing;
    json!({
        "t_end": t.t_end,
        "ts": t.ts,
        "h": t.h(),
        "substeps": t.substeps,
        "samples": planned_samples(scenario),
    })
}

/// The number of controller samples the scenario asks for, round(T / Ts).
pub(crate) fn planned_samples(scenario: &Scenario) -> u64 {
    let n = (scenario.timing.t_end / scenario.timing.ts).round();
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    // validated: positive, finite
    let n = if n.is_finite() && n >= 0.0 {
        n as u64
    } else {
        0
    };
    n
}

/// One controller's run as JSON (name, kind, compensation, outcome, metrics, wall time).
pub(crate) fn run_json<const N: usize>(
    run: &RunOutput<N>,
    planned: u64,
    wall_seconds: f64,
) -> Value {
    json!({
        "name": run.name,
        "kind": run.kind.as_str(),
        "compensate": run.compensate,
        "outcome": outcome_json(&run.outcome, planned),
        "metrics": metrics_json(&run.metrics),
        "wall_time_s": wall_seconds,
    })
}

/// A plain-text table: the first column left-aligned, the others right-aligned.
pub(crate) fn text_table(headers: &[String], rows: &[Vec<String>]) -> String {
    let widths = widths(headers, rows);
    let mut out = String::new();
    let line = |out: &mut String, cells: &[String]| {
        for (i, (c, w)) in cells.iter().zip(&widths).enumerate() {
            let pad = w.saturating_sub(c.chars().count());
            if i == 0 {
                out.push_str(c);
                out.push_str(&" ".repeat(pad));
            } else {
                out.push_str("  ");
                out.push_str(&" ".repeat(pad));
                out.push_str(c);
            }
        }
        let trimmed = out.trim_end().len();
        out.truncate(trimmed);
        out.push('\n');
    };
    line(&mut out, headers);
    let rule: Vec<String> = widths.iter().map(|w| "-".repeat(*w)).collect();
    line(&mut out, &rule);
    for r in rows {
        line(&mut out, r);
    }
    out
}

/// A Markdown table (numbers right-aligned).
pub(crate) fn markdown_table(headers: &[String], rows: &[Vec<String>]) -> String {
    let mut out = String::new();
    let escape = |c: &String| c.replace('|', "\\|");
    let _ = writeln!(
        out,
        "| {} |",
        headers.iter().map(escape).collect::<Vec<_>>().join(" | ")
    );
    let align: Vec<&str> = (0..headers.len())
        .map(|i| if i == 0 { "---" } else { "---:" })
        .collect();
    let _ = writeln!(out, "| {} |", align.join(" | "));
    for r in rows {
        let cells: Vec<String> = r.iter().map(escape).collect();
        let _ = writeln!(out, "| {} |", cells.join(" | "));
    }
    out
}

fn widths(headers: &[String], rows: &[Vec<String>]) -> Vec<usize> {
    let mut w: Vec<usize> = headers.iter().map(|h| h.chars().count()).collect();
    for r in rows {
        for (i, c) in r.iter().enumerate() {
            if let Some(slot) = w.get_mut(i) {
                *slot = (*slot).max(c.chars().count());
            }
        }
    }
    w
}

/// The summary of one run: metrics × joints, then the stop reason.
pub(crate) fn run_summary_table<const N: usize>(run: &RunOutput<N>) -> String {
    let headers: Vec<String> = std::iter::once("metric".to_owned())
        .chain((1..=N).map(|j| format!("joint {j}")))
        .collect();
    let rows: Vec<Vec<String>> = metric_names()
        .into_iter()
        .filter(|name| {
            metric_values(&run.metrics, name)
                .iter()
                .any(Option::is_some)
        })
        .map(|name| {
            std::iter::once(metric_label(name, run.metrics.transient))
                .chain(
                    metric_values(&run.metrics, name)
                        .iter()
                        .map(|v| num_or_dash(*v)),
                )
                .collect()
        })
        .collect();
    text_table(&headers, &rows)
}

/// A one-line description of a controller: `smc (Controller 1), no Δ̂ compensation`.
pub(crate) fn controller_description<const N: usize>(run: &RunOutput<N>) -> String {
    let family = match run.kind.as_str() {
        "smc" => "Controller 1, (A2)",
        "nsm" => "Controller 2, (A3)",
        "nftsm" => "Controller 3, (A4)-(A6)",
        "cnft-asta" => "the proposed controller, (8)-(9)",
        _ => "",
    };
    let comp = if run.compensate {
        "compensates with the HOSTDO's Δ̂"
    } else {
        "no Δ̂ compensation"
    };
    format!("`{}` ({}: {family}; {comp})", run.name, run.kind)
}

/// A one-line description of the timing: `T = 20 s, Ts = 0.01 s, h = 0.001 s (2000 samples)`.
pub(crate) fn timing_line(scenario: &Scenario) -> String {
    let t = &scenario.timing;
    format!(
        "T = {} s, Ts = {} s, h = {} s ({} samples)",
        num(t.t_end),
        num(t.ts),
        num(t.h()),
        planned_samples(scenario)
    )
}

#[cfg(test)]
mod tests;
