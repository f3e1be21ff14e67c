//! `tethys compare`: every controller of a scenario under the same plant, reference,
//! disturbance, sensor and initial state, in parallel, with a Table-2-like comparison, one
//! trace per controller and overlay figures.

use crate::cli::CompareArgs;
use crate::error::CliError;
use crate::load;
use crate::outdir::Staging;
use crate::plots;
use crate::report::{self, cell, metric_values, num_or_dash, planned_samples};
use crate::run::{scenario_header, scenario_json};
use crate::sweep::{list, table};
use crate::ui::Ui;
use rayon::prelude::*;
use serde_json::json;
use std::path::PathBuf;
use tethys_scenario::{RunOptions, RunOutput, Scenario, run_controller_n, with_joint_count};

/// The rows of Table 2 (controller × link: IAE, RMSE, ECI) plus the chattering index and how
/// the run ended.
fn table_2<const N: usize>(runs: &[RunOutput<N>], markdown: bool) -> String {
    let headers: Vec<String> = [
        "controller",
        "link",
        "IAE",
        "RMSE",
        "ECI",
        "Σ|Δτ| (chattering)",
        "stop",
    ]
    .iter()
    .map(|s| (*s).to_owned())
    .collect();
    let mut rows = Vec::new();
    for r in runs {
        for j in 0..N {
            let v = |name: &str| num_or_dash(metric_values(&r.metrics, name)[j]);
            let name = if j == 0 {
                r.name.clone()
            } else {
                String::new()
            };
            let stop = if j == 0 {
                report::status(&r.outcome).to_owned()
            } else {
                String::new()
            };
            rows.push(vec![
                if markdown && j == 0 {
                    format!("`{name}`")
                } else {
                    name
                },
                (j + 1).to_string(),
                v("IAE"),
                v("RMSE"),
                v("ECI"),
                v("tau_total_variation"),
                stop,
            ]);
        }
    }
    if markdown {
        report::markdown_table(&headers, &rows)
    } else {
        report::text_table(&headers, &rows)
    }
}

/// Every other metric, per controller and link (Markdown).
fn other_indices<const N: usize>(runs: &[RunOutput<N>]) -> String {
    let skip = ["IAE", "RMSE", "ECI"];
    let names: Vec<&str> = report::metric_names()
        .into_iter()
        .filter(|n| !skip.contains(n))
        .collect();
    let transient = runs.first().map_or(0.0, |r| r.metrics.transient);
    let headers: Vec<String> = ["controller".to_owned(), "link".to_owned()]
        .into_iter()
        .chain(names.iter().map(|n| report::metric_label(n, transient)))
        .collect();
    let mut rows = Vec::new();
    for r in runs {
        for j in 0..N {
            let mut row = vec![
                if j == 0 {
                    format!("`{}`", r.name)
                } else {
                    String::new()
                },
                (j + 1).to_string(),
            ];
            row.extend(
                names
                    .iter()
                    .map(|n| num_or_dash(metric_values(&r.metrics, n)[j])),
            );
            rows.push(row);
        }
    }
    report::markdown_table(&headers, &rows)
}

/// `tethys compare`.
///
/// # Errors
/// As `tethys run`.
pub(crate) fn compare(args: &CompareArgs, ui: Ui) -> Result<(), CliError> {
    let file = &args.scenario;
    let overrides = &args.set.set;
    let scenario = load::scenario(file, overrides)?;
    let indices: Vec<usize> = if args.controllers.is_empty() {
        (0..scenario.controllers.len()).collect()
    } else {
        let mut v = Vec::new();
        for name in &args.controllers {
            let i = load::controller_index(&scenario, name, file)?;
            if v.contains(&i) {
                return Err(CliError::usage(format!(
                    "--controller {name} is given twice"
                )));
            }
            v.push(i);
        }
        v
    };
    let out = args.out.clone().unwrap_or_else(|| {
        PathBuf::from("tethys-out")
            .join(load::file_safe(&load::stem(file)))
            .join("compare")
    });
    let n = scenario
        .joint_count()
        .map_err(|e| CliError::in_file(file, e))?;
    with_joint_count!(n, N => compare_n::<N>(args, ui, &scenario, &indices, &out), else {
        Err(CliError::in_file(file, format!("the arm has N = {n} joints; tethys supports 1 to 7")))
    })
}

/// `tethys compare` for an arm of `N` joints.
fn compare_n<const N: usize>(
    args: &CompareArgs,
    ui: Ui,
    scenario: &Scenario,
    indices: &[usize],
    out: &std::path::Path,
) -> Result<(), CliError> {
    let file = &args.scenario;
    let overrides = &args.set.set;
    let scenario = scenario.clone();
    let mut staging = Staging::replace(out, "compare")?;

    let started = std::time::Instant::now();
    let (runs, run_times): (Vec<RunOutput<N>>, Vec<f64>) = indices
        .par_iter()
        .map(|&i| {
            let t = std::time::Instant::now();
            run_controller_n::<N>(&scenario, i, &RunOptions::default())
                .map(|r| (r, t.elapsed().as_secs_f64()))
        })
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| CliError::in_file(file, e))?
        .into_iter()
        .unzip();
    let wall = started.elapsed().as_secs_f64();

    let safe = load::file_safe_names(runs.iter().map(|r| r.name.as_str()));
    for (r, name) in runs.iter().zip(&safe) {
        staging.write_with(&format!("trace_{name}.csv"), |w| {
            tethys_sim::write_trace_csv(w, &r.samples)
        })?;
    }
    let mut toml = scenario_header("compare", file, overrides);
    toml.push_str(&scenario.to_toml_string());
    staging.write("scenario.toml", toml.as_bytes())?;

    // compare.csv: one row per controller, every metric.
    let mut w = table::csv_writer(Vec::new());
    let csv_error = |e: csv::Error| CliError::input(format!("cannot write compare.csv: {e}"));
    let mut header: Vec<String> = [
        "controller",
        "kind",
        "compensate",
        "status",
        "stop_time",
        "samples",
    ]
    .iter()
    .map(|s| (*s).to_owned())
    .collect();
    header.extend(report::metric_columns::<N>());
    header.push("message".to_owned());
    w.write_record(&header).map_err(csv_error)?;
    for r in &runs {
        let mut rec = vec![
            r.name.clone(),
            r.kind.as_str().to_owned(),
            r.compensate.to_string(),
            report::status(&r.outcome).to_owned(),
            report::cell(Some(report::stop_time(&r.outcome))),
            r.outcome.samples.to_string(),
        ];
        rec.extend(report::metric_cells(&r.metrics).into_iter().map(cell));
        rec.push(if r.outcome.is_completed() {
            String::new()
        } else {
            r.outcome.stop.to_string()
        });
        w.write_record(&rec).map_err(csv_error)?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| csv_error(csv::Error::from(e.into_error())))?;
    staging.write("compare.csv", &bytes)?;

    let planned = planned_samples(&scenario);
    let name = scenario.name.clone().unwrap_or_else(|| load::stem(file));
    let drawn = if args.no_plots {
        plots::Drawn::default()
    } else {
        let labelled: Vec<(&str, &[tethys_sim::Sample<N>])> = runs
            .iter()
            .map(|r| (r.name.as_str(), r.samples.as_slice()))
            .collect();
        plots::draw_all(&mut staging, &labelled, &name, "")?
    };
    let doc = json!({
        "tethys_version": env!("CARGO_PKG_VERSION"),
        "command": "compare",
        "scenario": scenario_json(&scenario, file, overrides),
        "timing": report::timing_json(&scenario),
        "runs": runs.iter().zip(&run_times).map(|(r, t)| report::run_json(r, planned, *t)).collect::<Vec<_>>(),
        "wall_time_s": wall,
        "figures": drawn.files,
        "resolved_scenario": serde_json::to_value(&scenario).unwrap_or(serde_json::Value::Null),
    });
    let text = serde_json::to_string_pretty(&doc)
        .map_err(|e| CliError::input(format!("cannot write compare.json: {e}")))?;
    staging.write("compare.json", format!("{text}\n").as_bytes())?;

    let mut md = format!("# Comparison: `{name}`\n\n");
    if let Some(d) = &scenario.description {
        md.push_str(&format!("{d}\n\n"));
    }
    md.push_str(&format!(
        "Scenario file `{}`{}. {}. Every controller runs in its own closed loop under the same \
         plant, nominal model, observer, reference, disturbance, sensor and initial state.\n\n",
        file.display(),
        if overrides.is_empty() {
            String::new()
        } else {
            format!(
                " with {}",
                overrides
                    .iter()
                    .map(|o| format!("`--set {}`", o.given))
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        },
        report::timing_line(&scenario)
    ));
    md.push_str("## Tracking performance (as Table 2 of the paper)\n\n");
    md.push_str(
        "IAE = Σ|e(k)| (rad), RMSE = √(mean e(k)²) (rad), ECI = Στ(k)² (N²·m²) over the N \
         controller samples, eq. (32); IAE and ECI scale with 1/Ts. Σ|Δτ| is the total \
         variation of the torque, N·m (chattering).\n\n",
    );
    md.push_str(&table_2(&runs, true));
    md.push_str("\n## Other indices\n\n");
    md.push_str(&other_indices(&runs));
    md.push_str("\n## Runs\n\n");
    for r in &runs {
        md.push_str(&format!(
            "- {}: {} ({} of {planned} samples).\n",
            report::controller_description(r),
            r.outcome.stop,
            r.outcome.samples
        ));
    }
    if !drawn.files.is_empty() {
        md.push_str("\n## Figures\n\n");
        for f in &drawn.files {
            md.push_str(&format!("![{f}]({f})\n\n"));
        }
    }
    staging.write("compare.md", md.as_bytes())?;
    let written = staging.commit(&["compare.json", "compare.md"])?;

    for s in &drawn.skipped {
        ui.note(s);
    }
    let mut text = format!(
        "scenario `{name}` ({}): {} controllers; {}; ran in {} s\n\n",
        file.display(),
        runs.len(),
        report::timing_line(&scenario),
        report::seconds(wall)
    );
    text.push_str(&table_2(&runs, false));
    text.push_str(&format!("\nwrote {}\n", list(out, &written)));
    ui.print(&text);
    for r in runs.iter().filter(|r| !r.outcome.is_completed()) {
        ui.warn(&format!("`{}` {}", r.name, r.outcome.stop));
    }
    Ok(())
}
