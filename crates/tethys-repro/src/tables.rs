//! The tables of the report, as Markdown and CSV: Table 2 beside the paper's, the ECI
//! percentages, the per-controller indices, side-by-side metrics, the claims and the sweep.

use crate::claims::{ClaimId, ClaimResult, g};
use crate::experiment::{ControllerResult, Experiment};
use crate::paper::{self, ECI_PERCENT};
use crate::sweep::{SweepResults, SweepRow, Tally};
use std::fmt::Write as _;
use tethys_scenario::ControllerKind;

/// The display name of a result: the paper's name and our family, for example
/// `Controller 1 (SMC)`, plus `+ HOSTDO` / `− HOSTDO` where the compensation differs from the
/// paper's choice.
#[must_use]
pub fn display_name(r: &ControllerResult) -> String {
    let family = match r.kind {
        ControllerKind::Smc => "SMC",
        ControllerKind::Nsm => "NSM",
        ControllerKind::Nftsm => "NFTSM",
        ControllerKind::CnftAsta => "CNFT-ASTA",
    };
    let paper_choice = r.kind == ControllerKind::CnftAsta;
    let suffix = match (r.compensate, paper_choice) {
        (true, false) => " + HOSTDO",
        (false, true) => " without HOSTDO",
        _ => "",
    };
    format!("{} ({family}){suffix}", paper::paper_name(r.kind))
}

fn ratio(ours: f64, paper: f64) -> String {
    if paper == 0.0 {
        "–".to_owned()
    } else {
        format!("{:.3}", ours / paper)
    }
}

/// Table 2 beside the paper's: ours, the paper's and the ratio ours/paper for IAE, RMSE and
/// ECI, and the sample-invariant ∫|e| dt and ∫τ² dt.
#[must_use]
pub fn table2_markdown(exp: &Experiment) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "| Controller | Link | IAE ours | IAE paper | ratio | RMSE ours (rad) | RMSE paper | ratio | ECI ours (N²m²) | ECI paper | ratio | ∫\\|e\\| dt (rad·s) | ∫τ² dt (N²m²·s) |"
    );
    let _ = writeln!(
        s,
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
    );
    for r in &exp.results {
        let row =
            paper::row(r.kind).filter(|_| r.compensate == (r.kind == ControllerKind::CnftAsta));
        for link in 0..2 {
            let m = &r.metrics;
            let (pi, pr, pe) = row.map_or((None, None, None), |p| {
                (Some(p.iae[link]), Some(p.rmse[link]), Some(p.eci[link]))
            });
            let cell = |v: Option<f64>| v.map_or_else(|| "–".to_owned(), g);
            let rat = |o: f64, p: Option<f64>| p.map_or_else(|| "–".to_owned(), |p| ratio(o, p));
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
                if link == 0 {
                    display_name(r)
                } else {
                    String::new()
                },
                link + 1,
                g(m.iae[link]),
                cell(pi),
                rat(m.iae[link], pi),
                g(m.rmse[link]),
                cell(pr),
                rat(m.rmse[link], pr),
                g(m.eci[link]),
                cell(pe),
                rat(m.eci[link], pe),
                g(m.integral_abs_error[link]),
                g(m.integral_torque_sq[link]),
            );
        }
    }
    s
}

/// Table 2 as CSV, one line per controller and link.
#[must_use]
pub fn table2_csv(exp: &Experiment) -> String {
    let mut s = String::from(
        "controller,paper_name,compensate,link,iae,iae_paper,iae_ratio,rmse,rmse_paper,rmse_ratio,eci,eci_paper,eci_ratio,int_abs_e,int_tau_sq\n",
    );
    for r in &exp.results {
        let row =
            paper::row(r.kind).filter(|_| r.compensate == (r.kind == ControllerKind::CnftAsta));
        for link in 0..2 {
            let m = &r.metrics;
            let p = |f: fn(&paper::PaperRow) -> [f64; 2]| row.map(|p| f(p)[link]);
            let cell = |v: Option<f64>| v.map_or_else(String::new, |v| format!("{v}"));
            let rat = |o: f64, v: Option<f64>| v.map_or_else(String::new, |v| format!("{}", o / v));
            let (pi, pr, pe) = (p(|p| p.iae), p(|p| p.rmse), p(|p| p.eci));
            let _ = writeln!(
                s,
                "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                r.name,
                paper::paper_name(r.kind),
                r.compensate,
                link + 1,
                m.iae[link],
                cell(pi),
                rat(m.iae[link], pi),
                m.rmse[link],
                cell(pr),
                rat(m.rmse[link], pr),
                m.eci[link],
                cell(pe),
                rat(m.eci[link], pe),
                m.integral_abs_error[link],
                m.integral_torque_sq[link],
            );
        }
    }
    s
}

/// The ECI percentages: the proposed controller's ECI as a percentage of each baseline's, the
/// paper's and ours.
#[must_use]
pub fn eci_percent_markdown(exp: &Experiment) -> String {
    let mut s = String::from(
        "| Proposed ECI as % of | Link | paper | ours | difference (points) |\n|---|---|---:|---:|---:|\n",
    );
    let proposed = exp.find(ControllerKind::CnftAsta, Some(true));
    for (kind, printed) in ECI_PERCENT {
        let base = exp.find(kind, Some(false));
        for (link, &paper) in printed.iter().enumerate() {
            let ours = match (proposed, base) {
                (Some(p), Some(b)) => Some(100.0 * p.metrics.eci[link] / b.metrics.eci[link]),
                _ => None,
            };
            let _ = writeln!(
                s,
                "| {} | {} | {:.1} % | {} | {} |",
                if link == 0 {
                    paper::paper_name(kind)
                } else {
                    ""
                },
                link + 1,
                paper,
                ours.map_or_else(|| "–".to_owned(), |o| format!("{o:.1} %")),
                ours.map_or_else(|| "–".to_owned(), |o| format!("{:+.1}", o - paper)),
            );
        }
    }
    s
}

/// Per-controller indices beyond eq. (32): steady-state error, chattering (total variation,
/// sign reversals, high-frequency share), observer error and reaching time.
#[must_use]
pub fn indices_markdown(exp: &Experiment) -> String {
    let mut s = String::from(
        "| Controller | Joint | max\\|e\\| t ≥ 2 s (rad) | Σ\\|Δτ\\| (N·m) | sign reversals of Δτ | reversals / s | HF share of τ | rms(Δ̂−Δ)/rms(Δ), t ≥ 2 s | reaching time (s) |\n|---|---|---:|---:|---:|---:|---:|---:|---:|\n",
    );
    for r in &exp.results {
        for j in 0..2 {
            let m = &r.metrics;
            #[allow(clippy::cast_precision_loss)]
            let per_second = m.torque_sign_reversals[j] as f64 / exp.t_end;
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} | {:.1} | {:.4} | {} | {} |",
                if j == 0 {
                    display_name(r)
                } else {
                    String::new()
                },
                j + 1,
                m.max_abs_error_after_transient
                    .map_or_else(|| "–".to_owned(), |v| g(v[j])),
                g(m.torque_total_variation[j]),
                m.torque_sign_reversals[j],
                per_second,
                m.torque_hf_ratio[j],
                m.observer_relative_error
                    .map_or_else(|| "–".to_owned(), |v| format!("{:.2} %", 100.0 * v[j])),
                m.reaching_time[j].map_or_else(|| "never / n/a".to_owned(), |t| format!("{t:.2}")),
            );
        }
    }
    s
}

/// Metrics of several experiments side by side (for example nominal and mismatched masses):
/// one line per controller and link, one column group per experiment.
#[must_use]
pub fn side_by_side_markdown(columns: &[(&str, &Experiment)]) -> String {
    let mut s = String::from("| Controller | Link |");
    for (label, _) in columns {
        let _ = write!(
            s,
            " IAE {label} | RMSE {label} | ECI {label} | max\\|e\\| t ≥ 2 s {label} |"
        );
    }
    s.push_str("\n|---|---|");
    for _ in columns {
        s.push_str("---:|---:|---:|---:|");
    }
    s.push('\n');
    let Some((_, first)) = columns.first() else {
        return s;
    };
    for r in &first.results {
        for link in 0..2 {
            let _ = write!(
                s,
                "| {} | {} |",
                if link == 0 {
                    display_name(r)
                } else {
                    String::new()
                },
                link + 1
            );
            for (_, exp) in columns {
                match exp.named(&r.name) {
                    Some(o) if o.completed() => {
                        let m = &o.metrics;
                        let _ = write!(
                            s,
                            " {} | {} | {} | {} |",
                            g(m.iae[link]),
                            g(m.rmse[link]),
                            g(m.eci[link]),
                            m.max_abs_error_after_transient
                                .map_or_else(|| "–".to_owned(), |v| g(v[link]))
                        );
                    }
                    Some(o) => {
                        let _ = write!(s, " diverged: {} | | | |", o.outcome.stop);
                    }
                    None => s.push_str(" – | – | – | – |"),
                }
            }
            s.push('\n');
        }
    }
    s
}

/// The claims with their verdicts and the checks behind them.
#[must_use]
pub fn claims_markdown(claims: &[ClaimResult]) -> String {
    let mut s = String::from("| Claim | Verdict | Checks passed |\n|---|---|---:|\n");
    for c in claims {
        let passed = c.checks.iter().filter(|k| k.passed).count();
        let _ = writeln!(
            s,
            "| {} | **{}** | {passed}/{} |",
            c.id.statement(),
            c.verdict,
            c.checks.len()
        );
    }
    s.push('\n');
    for c in claims {
        let _ = writeln!(s, "- **{}** ({}): {}", c.id.key(), c.verdict, c.id.method());
        for k in &c.checks {
            let _ = writeln!(
                s,
                "  - {} {}",
                if k.passed { "✓" } else { "✗" },
                k.description
            );
        }
    }
    s
}

/// The sweep's tallies: per claim, how many settings give each verdict, overall and per value
/// of each swept setting (counting `holds`).
#[must_use]
pub fn sweep_markdown(results: &SweepResults) -> String {
    let rows = &results.rows;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "| Claim | holds | partly | does not hold | n/a | holds at the reproduction setting |\n|---|---:|---:|---:|---:|---|"
    );
    let repro = rows.iter().find(|r| r.setting.is_reproduction());
    for id in ClaimId::ALL {
        let t = Tally::of(id, rows);
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} |",
            id.key(),
            t.holds,
            t.partly,
            t.does_not_hold,
            t.not_applicable,
            repro.map_or("–", |r| r.verdict(id).as_str())
        );
    }
    let diverged = rows
        .iter()
        .filter(|r| r.experiment.results.iter().any(|c| !c.completed()))
        .count();
    let _ = writeln!(
        s,
        "\nSettings with a diverged run: {diverged} of {}.\n",
        rows.len()
    );

    // Holds counts per value of each swept setting.
    type Key = fn(&SweepRow) -> f64;
    let groups: [(&str, &[f64], Key); 4] = [
        ("T (s)", results.sweep.axis(0), |r| r.setting.t_end),
        ("Ts (s)", results.sweep.axis(1), |r| r.setting.ts),
        ("q(0) (rad)", results.sweep.axis(2), |r| r.setting.q0),
        ("mass factor", results.sweep.axis(3), |r| {
            r.setting.mass_factor
        }),
    ];
    for (name, values, key) in groups {
        let _ = write!(s, "| holds, by {name} |");
        for v in values.iter() {
            let _ = write!(s, " {v} |");
        }
        s.push_str("\n|---|");
        for _ in values.iter() {
            s.push_str("---:|");
        }
        s.push('\n');
        for id in ClaimId::ALL {
            let _ = write!(s, "| {} |", id.key());
            for v in values.iter() {
                let subset: Vec<&SweepRow> = rows.iter().filter(|r| key(r) == *v).collect();
                let t = Tally::of(id, subset.iter().copied());
                let _ = write!(s, " {}/{} |", t.holds, t.total() - t.not_applicable);
            }
            s.push('\n');
        }
        s.push('\n');
    }
    s
}

/// The sweep as CSV: one line per setting, with every verdict and the four controllers' IAE,
/// RMSE and ECI.
#[must_use]
pub fn sweep_csv(rows: &[SweepRow]) -> String {
    let mut s = String::from("t_end,ts,q0,mass_factor");
    for id in ClaimId::ALL {
        let _ = write!(s, ",{}", id.key());
    }
    for kind in ControllerKind::ALL {
        for m in ["iae", "rmse", "eci"] {
            for link in 1..=2 {
                let _ = write!(s, ",{}_{m}{link}", kind.as_str());
            }
        }
    }
    s.push('\n');
    for r in rows {
        let st = r.setting;
        let _ = write!(s, "{},{},{},{}", st.t_end, st.ts, st.q0, st.mass_factor);
        for id in ClaimId::ALL {
            let _ = write!(s, ",{}", r.verdict(id));
        }
        for kind in ControllerKind::ALL {
            let c = r.experiment.find(kind, None);
            for f in [
                |c: &ControllerResult| c.metrics.iae,
                |c: &ControllerResult| c.metrics.rmse,
                |c: &ControllerResult| c.metrics.eci,
            ] {
                for link in 0..2 {
                    match c {
                        Some(c) => {
                            let _ = write!(s, ",{}", f(c)[link]);
                        }
                        None => s.push(','),
                    }
                }
            }
        }
        s.push('\n');
    }
    s
}
