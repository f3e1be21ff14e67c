//! Property 5: Table 1's gains fail (10) on every operating range a manipulator could have
//! (NOTES 16).
//!
//! Table 1 gives `k1 = 15`, `k2 = 0.1`, `σ2 = 1`, `l/p = 9/7` (NOTES 8); `α` and `β` start at 0 and
//! adapt, switching at `α = α_m = 0.5` (where `β = 2κα = 0.5`). Since
//! `λ_M⁴/λ_m³ ≥ λ_M`, (10)'s `k2 > 16 k1² λ_M⁴/λ_m³` needs `λ_M < k2/(16 k1²) = 1/36000 ≈ 2.78e-5`,
//! that is `|ė| < (2.78e-5 / (9/7))^{7/2} ≈ 4.7e-17` rad/s at the top of the range.

use tethys_gains::{GainBounds, Gains, OperatingRange, Report, names};

const TABLE1_K1: f64 = 15.0;
const TABLE1_K2: f64 = 0.1;

fn log_grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| lo * (hi / lo).powf(i as f64 / (n - 1) as f64))
        .collect()
}

/// Every range `1e-6 ≤ a ≤ b ≤ 100` rad/s, every `δ` tried, both adaptation points: (10) fails,
/// and its `k2` inequality fails (it does not depend on `δ`, `α` or `β`). Ω is not positive
/// definite either, so the certificate fails, not just its conservative sufficient condition.
#[test]
fn table1_fails_condition_10_on_every_operating_range() {
    let grid = log_grid(1e-6, 100.0, 41);
    let mut checked = 0;
    for gains in [Gains::table1_start(), Gains::table1_switch()] {
        for (i, &a) in grid.iter().enumerate() {
            for &b in &grid[i..] {
                for delta in [1e-3, 1.0, 10.0] {
                    let range = OperatingRange::new(1.0, 9.0 / 7.0, a, b).unwrap();
                    let report = Report::for_operating_range(range, delta, gains, 0.01).unwrap();
                    assert!(!report.holds_10, "(10) holds on [{a}, {b}] with {gains:?}");
                    let k2 = report
                        .conditions_10
                        .iter()
                        .find(|c| c.name == names::K2_10)
                        .unwrap();
                    assert!(
                        !k2.holds
                            && k2.threshold > 3600.0 * report.bounds.lambda_max() * (1.0 - 1e-12)
                    );
                    // Not only the printed inequality: Ω itself is indefinite there (it would
                    // need λ_M < 8.1e-5, see the notes), so no certificate exists.
                    assert!(!report.omega_pd && !report.certified, "[{a}, {b}]");
                    checked += 1;
                }
            }
        }
    }
    assert_eq!(checked, 2 * 41 * 42 / 2 * 3);
}

/// The λ_M that (10)'s `k2` bound would need, at best (`λ_m = λ_M`): `k2/(16 k1²) = 1/36000`, and
/// the `|ė|` it corresponds to, about 4.7e-17 rad/s. Just below, the inequality holds; just above,
/// it fails.
#[test]
fn table1_needs_lambda_max_below_2_8e_minus_5() {
    let needed = TABLE1_K2 / (16.0 * TABLE1_K1 * TABLE1_K1);
    assert!((needed - 1.0 / 36000.0).abs() < 1e-18);
    assert!((needed - 2.78e-5).abs() < 0.01e-5);
    let gains = Gains::table1_switch();
    let k2_holds = |lambda: f64| {
        let b = GainBounds::new(lambda, lambda, 1.0).unwrap();
        tethys_gains::conditions_10(&b, &gains)[3].holds
    };
    assert!(k2_holds(needed * (1.0 - 1e-9)));
    assert!(!k2_holds(needed * (1.0 + 1e-9)));

    let range = OperatingRange::paper_default();
    let edot = range.edot_at_gain(needed);
    assert!(
        (4.6e-17..4.8e-17).contains(&edot),
        "|edot| needed: {edot:e}"
    );
    assert!((range.gain_at(edot) - needed).abs() < 1e-12 * needed);
}

/// The default report says so plainly: by how much `k2` falls short, and what `λ_M` it would
/// need. On `|ė| ∈ [0.01, 1]` rad/s, `λ_m = (9/7) 0.01^{2/7} ≈ 0.345`, `λ_M = 9/7`, and the
/// threshold is about 2.4e5, a factor 2.4e6 above `k2 = 0.1`.
#[test]
fn table1_default_report_numbers() {
    let report = Report::for_operating_range(
        OperatingRange::paper_default(),
        1.0,
        Gains::table1_switch(),
        0.01,
    )
    .unwrap();
    let lm = 9.0 / 7.0 * 0.01f64.powf(2.0 / 7.0);
    assert!((report.bounds.lambda_min() - lm).abs() < 1e-12);
    let k2 = &report.conditions_10[3];
    let expected = 16.0 * 225.0 * (9.0f64 / 7.0).powi(4) / lm.powi(3);
    assert!((k2.threshold - expected).abs() < 1e-9 * expected);
    assert!((2.39e5..2.41e5).contains(&k2.threshold), "{}", k2.threshold);
    assert!((2.39e6..2.41e6).contains(&k2.shortfall_factor().unwrap()));
    assert!(report.summary.iter().any(|l| {
        l.contains("k2 = 0.1 is below the threshold 2.40e+05 of (10) by a factor 2.40e+06")
    }));
    assert!(
        report
            .summary
            .iter()
            .any(|l| l.contains("lambda_M < k2/(16 k1^2) = 2.78e-05")
                && l.contains("4.69e-17 rad/s"))
    );
    // (11) fails too, and neither Ω nor Ψ is definite: no certificate at all.
    assert!(!report.holds_11 && !report.omega_pd && !report.psi_pd && !report.certified);
    assert!(report.rates.is_none());

    // At the start of the adaptation, alpha = beta = 0: also alpha > 0 fails.
    let start = Report::for_operating_range(
        OperatingRange::paper_default(),
        1.0,
        Gains::table1_start(),
        0.01,
    )
    .unwrap();
    assert!(!start.conditions_10[0].holds && !start.conditions_11[0].holds);
    assert!(start.summary.iter().any(|l| l.contains("alpha = beta = 0")));
}
