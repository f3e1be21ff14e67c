//! Unit tests of the `gains` flags.

use super::*;

fn parse(args: &[&str]) -> Result<GainsArgs, clap::Error> {
    GainsArgs::try_parse_from(std::iter::once("gains").chain(args.iter().copied()))
}

/// No flags: the checker's defaults (Table 1 at the switching value on the default range).
#[test]
fn defaults() {
    let a = parse(&[]).unwrap();
    assert!(a.lambda_min.is_none() && a.lambda_max.is_none() && !a.json);
    assert_eq!(a.inputs(), CheckInputs::default());
    assert_eq!(parse_ratio(LP_DEFAULT), Ok(CheckInputs::default().lp));
}

/// `--lambda-m` and `--lambda-M` are distinct, needed together, and exclude the range flags.
#[test]
fn lambda_flags() {
    let a = parse(&["--lambda-m", "1", "--lambda-M", "1.5"]).unwrap();
    assert_eq!((a.lambda_min, a.lambda_max), (Some(1.0), Some(1.5)));
    assert_eq!(a.inputs().lambda, Some((1.0, 1.5)));
    assert!(parse(&["--lambda-m", "1"]).is_err());
    assert!(parse(&["--lambda-M", "1"]).is_err());
    for extra in [
        ["--edot-min", "0.1"],
        ["--edot-max", "2"],
        ["--sigma2", "2"],
        ["--lp", "1.5"],
    ] {
        let mut args = vec!["--lambda-m", "1", "--lambda-M", "2"];
        args.extend(extra);
        let err = parse(&args).unwrap_err();
        assert_eq!(
            err.kind(),
            clap::error::ErrorKind::ArgumentConflict,
            "{extra:?}"
        );
    }
    assert!(parse(&["--lambda-m", "1", "--lambda-M", "2", "--delta", "0.3"]).is_ok());
}

/// `--lp` takes a fraction; bad values are validation errors that name the input.
#[test]
fn values_and_validation() {
    let a = parse(&["--lp", "4/3", "--edot-min", "0.1", "--edot-max", "2"]).unwrap();
    assert!((a.lp - 4.0 / 3.0).abs() < 1e-15);
    assert!(parse(&["--lp", "1/0"]).is_err());
    assert!(parse(&["--k2", "abc"]).is_err());
    let name = |args: &[&str]| match parse(args).unwrap().report() {
        Err(tethys_gains::Error::InvalidParameter { name, .. }) => name,
        Err(tethys_gains::Error::InvertedRange { lower_name, .. }) => lower_name,
        other => panic!("expected an input error, got {other:?}"),
    };
    assert_eq!(name(&["--k2", "-1"]), "k2");
    assert_eq!(name(&["--lp", "7/9"]), "lp");
    assert_eq!(name(&["--edot-min", "2", "--edot-max", "1"]), "edot_min");
    assert_eq!(name(&["--lambda-m", "2", "--lambda-M", "1"]), "lambda_m");
    assert_eq!(name(&["--margin", "0"]), "margin");
}

/// `run` writes text, or JSON with `--json`, and failing gains are not an error.
#[test]
fn run_writes_text_and_json() {
    let mut out = Vec::new();
    parse(&[]).unwrap().run(&mut out).unwrap();
    let text = String::from_utf8(out).unwrap();
    assert!(text.contains("Conditions (10)") && text.contains("FAILS"));
    let mut out = Vec::new();
    parse(&["--json"]).unwrap().run(&mut out).unwrap();
    let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
    assert_eq!(v["all_hold"], false);
    assert_eq!(v["gains"]["k1"], 15.0);
}

/// The struct embeds as a subcommand of another command line (as `tethys gains`).
#[test]
fn embeds_as_a_subcommand() {
    #[derive(clap::Parser)]
    struct Outer {
        #[command(subcommand)]
        cmd: Cmd,
    }
    #[derive(clap::Subcommand)]
    enum Cmd {
        Gains(GainsArgs),
    }
    let outer =
        Outer::try_parse_from(["tethys", "gains", "--lambda-m", "1", "--lambda-M", "2"]).unwrap();
    let Cmd::Gains(args) = outer.cmd;
    assert_eq!(args.lambda_max, Some(2.0));
}
