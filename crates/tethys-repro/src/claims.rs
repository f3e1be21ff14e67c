//! The paper's claims about Section 4, each turned into checks on an [`Experiment`] with a
//! verdict: holds, partly holds, or does not hold.
//!
//! Every threshold is stated here, fixed before looking at the paper's numbers, and none is
//! adjusted to make a claim pass:
//! - "nearly overlaps" ([`OVERLAP_TOLERANCE`]): `rms(Δ̂ − Δ) ≤ 10 % of rms(Δ)` after the
//!   transient;
//! - "chattering-free" ([`CHATTER_FACTOR`]): the proposed torque's total variation *and* its
//!   number of sign reversals of `Δτ` are at most a tenth (an order of magnitude below) of every
//!   baseline's, per joint;
//! - the ECI percentages "reproduce" ([`PERCENT_TOLERANCE`]) if ours are within 5 percentage
//!   points of the printed ones.

use crate::experiment::{ControllerResult, Experiment};
use crate::paper::{ECI_PERCENT, paper_name};
use tethys_scenario::ControllerKind;

/// Relative rms tolerance for "the estimate nearly overlaps the true disturbance".
pub const OVERLAP_TOLERANCE: f64 = 0.10;
/// The factor by which the proposed torque's variation and reversals must lie below every
/// baseline's for "chattering-free".
pub const CHATTER_FACTOR: f64 = 0.10;
/// Percentage points within which our ECI percentages count as reproducing the paper's.
pub const PERCENT_TOLERANCE: f64 = 5.0;

/// The baselines, in the paper's order.
pub const BASELINES: [ControllerKind; 3] = [
    ControllerKind::Smc,
    ControllerKind::Nsm,
    ControllerKind::Nftsm,
];

/// A verdict on one claim.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Verdict {
    /// Every check passes.
    Holds,
    /// Some checks pass, some do not.
    Partly,
    /// No check passes.
    DoesNotHold,
    /// The claim cannot be judged here (for example a run diverged, or nothing to reach).
    NotApplicable,
}

impl Verdict {
    /// `holds`, `partly`, `does not hold`, `n/a`.
    #[must_use]
    pub const fn as_str(self) -> &'static str {
        match self {
            Self::Holds => "holds",
            Self::Partly => "partly",
            Self::DoesNotHold => "does not hold",
            Self::NotApplicable => "n/a",
        }
    }

    fn of(checks: &[Check]) -> Self {
        let passed = checks.iter().filter(|c| c.passed).count();
        if checks.is_empty() {
            Self::NotApplicable
        } else if passed == checks.len() {
            Self::Holds
        } else if passed == 0 {
            Self::DoesNotHold
        } else {
            Self::Partly
        }
    }
}

impl core::fmt::Display for Verdict {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// One elementary check behind a verdict.
#[derive(Clone, Debug, PartialEq)]
pub struct Check {
    /// What is compared, with our numbers.
    pub description: String,
    /// Whether it passes.
    pub passed: bool,
}

/// The claims we judge, in report order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ClaimId {
    /// Table 2: the proposed controller has the lowest IAE on each link.
    LowestIae,
    /// Table 2: the proposed controller has the lowest RMSE on each link.
    LowestRmse,
    /// Table 2: the proposed controller has the lowest ECI on each link.
    LowestEci,
    /// Table 2 / Figure 5: Controller 1 has the worst IAE on each link.
    SmcWorstIae,
    /// Section 4: the proposed ECI is 50.2/52.7 %, 45.9/47.6 %, 48.3/51.4 % of Controllers 1–3.
    EciPercentages,
    /// Figure 5: Controllers 2 and 3 oscillate with a larger steady error than the proposed.
    SteadyAmplitude,
    /// Figure 3: the proposed controller reaches the reference fastest.
    FastestReaching,
    /// Figure 6: `Δ̂` nearly overlaps `Δ`.
    ObserverOverlap,
    /// Figure 4: the proposed torque is chattering-free, the baselines' are not.
    ChatteringFree,
}

impl ClaimId {
    /// All claims, in report order.
    pub const ALL: [Self; 9] = [
        Self::LowestIae,
        Self::LowestRmse,
        Self::LowestEci,
        Self::SmcWorstIae,
        Self::EciPercentages,
        Self::SteadyAmplitude,
        Self::FastestReaching,
        Self::ObserverOverlap,
        Self::ChatteringFree,
    ];

    /// A short identifier for tables and CSV columns.
    #[must_use]
    pub const fn key(self) -> &'static str {
        match self {
            Self::LowestIae => "lowest-iae",
            Self::LowestRmse => "lowest-rmse",
            Self::LowestEci => "lowest-eci",
            Self::SmcWorstIae => "smc-worst-iae",
            Self::EciPercentages => "eci-percentages",
            Self::SteadyAmplitude => "steady-amplitude",
            Self::FastestReaching => "fastest-reaching",
            Self::ObserverOverlap => "observer-overlap",
            Self::ChatteringFree => "chattering-free",
        }
    }

    /// The paper's claim, in words, with where it is made.
    #[must_use]
    pub const fn statement(self) -> &'static str {
        match self {
            Self::LowestIae => {
                "The proposed controller has the lowest IAE on both links (Table 2)."
            }
            Self::LowestRmse => {
                "The proposed controller has the lowest RMSE on both links (Table 2)."
            }
            Self::LowestEci => {
                "The proposed controller has the lowest ECI on both links: it \"consumes less input \
                 energy\" (Table 2 and the text after it)."
            }
            Self::SmcWorstIae => {
                "Controller 1 (SMC) shows the worst tracking precision: the largest IAE on both \
                 links (Table 2, Figure 5)."
            }
            Self::EciPercentages => {
                "The proposed ECI is only 50.2 % and 52.7 % of Controller 1's, 45.9 % and 47.6 % of \
                 Controller 2's, and 48.3 % and 51.4 % of Controller 3's (text after Table 2)."
            }
            Self::SteadyAmplitude => {
                "The steady tracking errors of Controllers 2 and 3 oscillate with a higher \
                 amplitude than the proposed controller's (Figure 5)."
            }
            Self::FastestReaching => {
                "The proposed controller approaches the desired trajectories with the highest \
                 reaching speed (Figure 3)."
            }
            Self::ObserverOverlap => {
                "The HOSTDO's estimates nearly overlap the lumped disturbance (Figure 6)."
            }
            Self::ChatteringFree => {
                "The proposed controller's torque has no noticeable chattering, while the three \
                 baselines' torques jump (Figure 4)."
            }
        }
    }

    /// How we test it.
    #[must_use]
    pub const fn method(self) -> &'static str {
        match self {
            Self::LowestIae | Self::LowestRmse | Self::LowestEci => {
                "Per link: the proposed value is below each baseline's (3 checks per link)."
            }
            Self::SmcWorstIae => "Per link: Controller 1's IAE is above each other controller's.",
            Self::EciPercentages => {
                "Per controller and link: 100·ECI(proposed)/ECI(baseline) within 5 percentage \
                 points of the printed value."
            }
            Self::SteadyAmplitude => {
                "Per link: max |e| over t ≥ 2 s of the proposed controller below Controller 2's \
                 and Controller 3's."
            }
            Self::FastestReaching => {
                "Per link: the first time |e| falls to 10 % of |e(0)| is earlier for the proposed \
                 controller than for each baseline (not applicable when e(0) = 0)."
            }
            Self::ObserverOverlap => {
                "Per link, on the proposed controller's run: rms(Δ̂ − Δ) over t ≥ 2 s at most 10 % \
                 of rms(Δ)."
            }
            Self::ChatteringFree => {
                "Per joint: the proposed torque's total variation Σ|Δτ| and its number of sign \
                 reversals of Δτ are each at most 10 % of every baseline's."
            }
        }
    }
}

/// One claim judged on one experiment.
#[derive(Clone, Debug, PartialEq)]
pub struct ClaimResult {
    /// Which claim.
    pub id: ClaimId,
    /// The verdict.
    pub verdict: Verdict,
    /// The checks behind it.
    pub checks: Vec<Check>,
}

/// Judges every claim of [`ClaimId::ALL`] on `experiment`.
///
/// The proposed controller is the first CNFT-ASTA run that compensates; the baselines are the
/// first SMC, NSM and NFTSM runs that do not. If one of them is missing, or any of them
/// diverged, every claim is [`Verdict::NotApplicable`].
#[must_use]
pub fn judge(experiment: &Experiment) -> Vec<ClaimResult> {
    let proposed = experiment.find(ControllerKind::CnftAsta, Some(true));
    let baselines: Option<Vec<&ControllerResult>> = BASELINES
        .iter()
        .map(|k| experiment.find(*k, Some(false)))
        .collect();
    let (Some(proposed), Some(baselines)) = (proposed, baselines) else {
        return not_applicable("the four controllers are not all present");
    };
    if !proposed.completed() || baselines.iter().any(|b| !b.completed()) {
        return not_applicable("a run diverged");
    }
    ClaimId::ALL
        .iter()
        .map(|&id| {
            let checks = checks(id, proposed, &baselines, experiment);
            ClaimResult {
                id,
                verdict: Verdict::of(&checks),
                checks,
            }
        })
        .collect()
}

fn not_applicable(why: &str) -> Vec<ClaimResult> {
    ClaimId::ALL
        .iter()
        .map(|&id| ClaimResult {
            id,
            verdict: Verdict::NotApplicable,
            checks: vec![Check {
                description: why.to_owned(),
                passed: false,
            }],
        })
        .collect()
}

fn checks(
    id: ClaimId,
    proposed: &ControllerResult,
    baselines: &[&ControllerResult],
    experiment: &Experiment,
) -> Vec<Check> {
    let mut out = Vec::new();
    let lower_than_baselines =
        |out: &mut Vec<Check>, metric: &str, value: &dyn Fn(&ControllerResult, usize) -> f64| {
            for link in 0..2 {
                for b in baselines {
                    let (p, q) = (value(proposed, link), value(b, link));
                    out.push(Check {
                        description: format!(
                            "link {}: {metric} proposed {} vs {} {}",
                            link + 1,
                            g(p),
                            paper_name(b.kind),
                            g(q)
                        ),
                        passed: p < q,
                    });
                }
            }
        };
    match id {
        ClaimId::LowestIae => lower_than_baselines(&mut out, "IAE", &|r, i| r.metrics.iae[i]),
        ClaimId::LowestRmse => lower_than_baselines(&mut out, "RMSE", &|r, i| r.metrics.rmse[i]),
        ClaimId::LowestEci => lower_than_baselines(&mut out, "ECI", &|r, i| r.metrics.eci[i]),
        ClaimId::SmcWorstIae => {
            let smc = baselines.iter().find(|b| b.kind == ControllerKind::Smc);
            if let Some(smc) = smc {
                let others = baselines
                    .iter()
                    .filter(|b| b.kind != ControllerKind::Smc)
                    .copied()
                    .chain(std::iter::once(proposed));
                for link in 0..2 {
                    for o in others.clone() {
                        let (s, v) = (smc.metrics.iae[link], o.metrics.iae[link]);
                        out.push(Check {
                            description: format!(
                                "link {}: IAE Controller 1 {} vs {} {}",
                                link + 1,
                                g(s),
                                paper_name(o.kind),
                                g(v)
                            ),
                            passed: s > v,
                        });
                    }
                }
            }
        }
        ClaimId::EciPercentages => {
            for (kind, printed) in ECI_PERCENT {
                if let Some(b) = baselines.iter().find(|b| b.kind == kind) {
                    for (link, &paper) in printed.iter().enumerate() {
                        let ours = 100.0 * proposed.metrics.eci[link] / b.metrics.eci[link];
                        out.push(Check {
                            description: format!(
                                "link {}: proposed/{} ECI ours {:.1} % vs paper {paper:.1} % ({:+.1} points)",
                                link + 1,
                                paper_name(kind),
                                ours,
                                ours - paper
                            ),
                            passed: (ours - paper).abs() <= PERCENT_TOLERANCE,
                        });
                    }
                }
            }
        }
        ClaimId::SteadyAmplitude => {
            let steady = |r: &ControllerResult, i: usize| {
                r.metrics
                    .max_abs_error_after_transient
                    .map_or(f64::NAN, |v| v[i])
            };
            for link in 0..2 {
                for b in baselines
                    .iter()
                    .filter(|b| matches!(b.kind, ControllerKind::Nsm | ControllerKind::Nftsm))
                {
                    let (p, q) = (steady(proposed, link), steady(b, link));
                    out.push(Check {
                        description: format!(
                            "link {}: max|e| (t ≥ {} s) proposed {} vs {} {} rad",
                            link + 1,
                            proposed.metrics.transient,
                            g(p),
                            paper_name(b.kind),
                            g(q)
                        ),
                        passed: p < q,
                    });
                }
            }
        }
        ClaimId::FastestReaching => {
            for link in 0..2 {
                if proposed.metrics.initial_abs_error[link] == 0.0 {
                    continue;
                }
                for b in baselines {
                    let (p, q) = (
                        proposed.metrics.reaching_time[link],
                        b.metrics.reaching_time[link],
                    );
                    let passed = match (p, q) {
                        (Some(p), Some(q)) => p < q,
                        (Some(_), None) => true,
                        (None, _) => false,
                    };
                    out.push(Check {
                        description: format!(
                            "link {}: reaching time proposed {} vs {} {}",
                            link + 1,
                            time(p),
                            paper_name(b.kind),
                            time(q)
                        ),
                        passed,
                    });
                }
            }
        }
        ClaimId::ObserverOverlap => {
            if let Some(rel) = proposed.metrics.observer_relative_error {
                for (link, rel) in rel.iter().enumerate() {
                    out.push(Check {
                        description: format!(
                            "link {}: rms(Δ̂ − Δ)/rms(Δ) over t ≥ {} s = {:.2} % (rms Δ = {} rad/s²)",
                            link + 1,
                            proposed.metrics.transient,
                            100.0 * rel,
                            g(proposed.metrics.disturbance_rms[link])
                        ),
                        passed: *rel <= OVERLAP_TOLERANCE,
                    });
                }
            }
        }
        ClaimId::ChatteringFree => {
            for link in 0..2 {
                for b in baselines {
                    let (p, q) = (
                        proposed.metrics.torque_total_variation[link],
                        b.metrics.torque_total_variation[link],
                    );
                    out.push(Check {
                        description: format!(
                            "joint {}: Σ|Δτ| proposed {} vs {} {} N·m (ratio {:.3})",
                            link + 1,
                            g(p),
                            paper_name(b.kind),
                            g(q),
                            p / q
                        ),
                        passed: p <= CHATTER_FACTOR * q,
                    });
                    let (p, q) = (
                        proposed.metrics.torque_sign_reversals[link],
                        b.metrics.torque_sign_reversals[link],
                    );
                    #[allow(clippy::cast_precision_loss)]
                    let (pf, qf) = (p as f64, q as f64);
                    out.push(Check {
                        description: format!(
                            "joint {}: sign reversals of Δτ proposed {p} ({:.1}/s) vs {} {q} (ratio {:.3})",
                            link + 1,
                            pf / experiment.t_end,
                            paper_name(b.kind),
                            pf / qf
                        ),
                        passed: pf <= CHATTER_FACTOR * qf,
                    });
                }
            }
        }
    }
    out
}

/// A number in 5 significant digits.
pub(crate) fn g(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let a = x.abs();
    if (1e-3..1e5).contains(&a) {
        #[allow(clippy::cast_possible_truncation)]
        let decimals = (4 - a.log10().floor() as i32).max(0);
        let decimals = usize::try_from(decimals).unwrap_or(0);
        format!("{x:.decimals$}")
    } else {
        format!("{x:.4e}")
    }
}

fn time(t: Option<f64>) -> String {
    t.map_or_else(|| "never".to_owned(), |t| format!("{t:.2} s"))
}

#[cfg(test)]
mod tests;
