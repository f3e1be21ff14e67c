//! `tethys scenario init`, `tethys check` and `tethys gains`.

use crate::common::{entries, temp_dir, tethys_in, write};
use tethys_scenario::{Scenario, examples};

#[test]
fn init_writes_the_template_and_refuses_to_overwrite() {
    let dir = temp_dir("init");
    let r = tethys_in(&dir, &["scenario", "init"]).ok();
    assert!(r.stdout.contains("wrote scenario.toml"), "{}", r.stdout);
    let text = std::fs::read_to_string(dir.join("scenario.toml")).unwrap();
    assert_eq!(text, examples::TEMPLATE);
    let parsed = Scenario::from_toml_str(&text).unwrap();
    assert_eq!(parsed.timing.t_end, 5.0);
    // Again: refused, the file is unchanged.
    write(&dir, "scenario.toml", "# mine\n");
    tethys_in(&dir, &["scenario", "init"])
        .fails(1, &["`scenario.toml` exists; use --force to overwrite it"]);
    assert_eq!(
        std::fs::read_to_string(dir.join("scenario.toml")).unwrap(),
        "# mine\n"
    );
    tethys_in(&dir, &["scenario", "init", "--force"]).ok();
    assert_eq!(
        std::fs::read_to_string(dir.join("scenario.toml")).unwrap(),
        examples::TEMPLATE
    );
    assert_eq!(entries(&dir), ["scenario.toml"]);
}

#[test]
fn init_paper_writes_the_papers_scenario() {
    let dir = temp_dir("init-paper");
    tethys_in(
        &dir,
        &["scenario", "init", "--paper", "--out", "sub/p.toml"],
    )
    .ok();
    assert_eq!(
        Scenario::from_file(dir.join("sub/p.toml")).unwrap(),
        Scenario::paper()
    );
    let r = tethys_in(&dir, &["scenario", "init", "--paper", "--out", "-"]).ok();
    assert_eq!(r.stdout, examples::PAPER);
    // And the written files pass `tethys check`.
    tethys_in(&dir, &["scenario", "init", "--out", "t.toml"]).ok();
    let r = tethys_in(&dir, &["check", "sub/p.toml", "t.toml"]).ok();
    assert!(
        r.stdout
            .contains("ok: sub/p.toml: scenario `paper`: 4 controllers"),
        "{}",
        r.stdout
    );
    assert_eq!(r.stdout.lines().count(), 2);
}

#[test]
fn check_reports_every_invalid_file() {
    let dir = temp_dir("check");
    let good = write(&dir, "good.toml", examples::TEMPLATE);
    let bad = write(&dir, "bad.toml", "[[contrllers]]\n");
    let r = tethys_in(&dir, &["check", &good, &bad]);
    assert_eq!(r.code, 1);
    assert!(r.stdout.contains("ok: "), "{}", r.stdout);
    assert!(
        r.stderr.contains(&format!(
            "error: {bad}: line 1, column 3: unknown key `contrllers`"
        )),
        "{}",
        r.stderr
    );
    assert!(
        r.stderr.contains("error: 1 of 2 files is invalid"),
        "{}",
        r.stderr
    );
}

#[test]
fn gains_prints_the_checkers_report() {
    let dir = temp_dir("gains");
    let r = tethys_in(&dir, &["gains"]).ok();
    assert!(r.stdout.contains("Conditions (10)"), "{}", r.stdout);
    assert!(r.stdout.contains("k2 = 0.1"), "{}", r.stdout);
    // Failing gains are not an error: Table 1 fails (NOTES 16) with status 0.
    assert!(r.stdout.contains("FAIL"), "{}", r.stdout);
}

#[test]
fn gains_json_has_the_required_fields() {
    let dir = temp_dir("gains-json");
    let args = [
        "gains",
        "--lambda-m",
        "1",
        "--lambda-M",
        "1.5",
        "--delta",
        "0.2",
        "--alpha",
        "1",
        "--beta",
        "25",
        "--k1",
        "1",
        "--k2",
        "100",
        "--json",
    ];
    let r = tethys_in(&dir, &args).ok();
    let j: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    for key in [
        "bounds",
        "gains",
        "conditions_10",
        "conditions_11",
        "holds_10",
        "holds_11",
        "all_hold",
        "omega_pd",
        "psi_pd",
        "q_pd",
        "rates",
        "minimal_gains",
        "caveats",
    ] {
        assert!(j.get(key).is_some(), "missing `{key}` in {}", r.stdout);
    }
    assert_eq!(j["all_hold"], true);
    assert_eq!(j["gains"]["k2"], 100.0);
    // The same report as the library's run method, byte for byte: one implementation.
    use clap::Parser;
    let parsed = tethys_cli::gains::GainsArgs::try_parse_from(args).unwrap();
    let mut direct = Vec::new();
    parsed.run(&mut direct).unwrap();
    assert_eq!(r.stdout.as_bytes(), direct.as_slice());
}

#[test]
fn gains_bad_input_is_a_usage_error() {
    let dir = temp_dir("gains-bad");
    tethys_in(&dir, &["gains", "--k1", "-1"]).fails(2, &["tethys gains: ", "k1"]);
    let r = tethys_in(&dir, &["gains", "--lambda-m", "1"]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("--lambda-M"), "{}", r.stderr);
}

/// Issue 16: inputs that underflow are rejected like `--k1 1e308` (status 2, one line naming
/// the term), and a rate that underflows is "cannot decide", never a certificate.
#[test]
fn issue_16_gains_never_certifies_on_underflow() {
    let dir = temp_dir("gains-underflow");
    for args in [
        &["gains", "--sigma2", "1e-160"][..],
        &["gains", "--sigma2", "1e-160", "--json"],
        &["gains", "--sigma2", "1e-200"],
        &["gains", "--lambda-m", "1e-200", "--lambda-M", "1e-200"],
    ] {
        let r = tethys_in(&dir, args);
        assert!(r.stdout.is_empty(), "{args:?}: {}", r.stdout);
        r.fails(2, &["tethys gains: ", "too extreme", "underflows f64"]);
    }
    tethys_in(&dir, &["gains", "--k1", "1e308"]).fails(2, &["too extreme", "not finite"]);
    let r = tethys_in(&dir, &["gains", "--sigma2", "1e-130"]).ok();
    assert!(
        r.stdout.contains("Cannot decide: the rate rho1"),
        "{}",
        r.stdout
    );
    assert!(
        !r.stdout.contains("Frozen-gain certificate"),
        "{}",
        r.stdout
    );
    let r = tethys_in(&dir, &["gains", "--sigma2", "1e-130", "--json"]).ok();
    let j: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(j["certified"], false);
    assert_eq!(j["verdict"], "cannot_decide");
    assert!(j["rates"].is_null());
}
