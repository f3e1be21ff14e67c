//! Unit tests of the command line.

use super::*;

fn parse(args: &[&str]) -> Result<GainsArgs, clap::Error> {
    GainsArgs::try_parse_from(std::iter::once("gains").chain(args.iter().copied()))
}

/// No flags: Table 1 at the switching value on the default operating range.
#[test]
fn defaults() {
    let a = parse(&[]).unwrap();
    assert_eq!((a.alpha, a.beta, a.k1, a.k2), (0.5, 0.5, 15.0, 0.1));
    assert_eq!((a.edot_min, a.edot_max, a.sigma2), (0.01, 1.0, 1.0));
    assert!((a.lp - 9.0 / 7.0).abs() < 1e-15);
    assert_eq!(a.delta, DEFAULT_DELTA);
    assert!(a.lambda_min.is_none() && a.lambda_max.is_none() && !a.json);
    let (b, range, g) = a.inputs().unwrap();
    assert_eq!(range, Some(OperatingRange::paper_default()));
    assert_eq!(g, Gains::table1_switch());
    assert!((b.lambda_max() - 9.0 / 7.0).abs() < 1e-15);
}

/// `--lambda-m` and `--lambda-M` are distinct, needed together, and exclude the range flags.
#[test]
fn lambda_flags() {
    let a = parse(&["--lambda-m", "1", "--lambda-M", "1.5"]).unwrap();
    assert_eq!((a.lambda_min, a.lambda_max), (Some(1.0), Some(1.5)));
    let (b, range, _) = a.inputs().unwrap();
    assert_eq!((b.lambda_min(), b.lambda_max(), range), (1.0, 1.5, None));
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
        Err(Error::InvalidParameter { name, .. }) => name,
        Err(Error::InvertedRange { lower_name, .. }) => lower_name,
        other => panic!("expected an input error, got {other:?}"),
    };
    assert_eq!(name(&["--k2", "-1"]), "k2");
    assert_eq!(name(&["--alpha", "-0.5"]), "alpha");
    assert_eq!(name(&["--lp", "7/9"]), "lp");
    assert_eq!(name(&["--delta", "0"]), "delta");
    assert_eq!(name(&["--edot-min", "0"]), "edot_min");
    assert_eq!(name(&["--edot-min", "2", "--edot-max", "1"]), "edot_min");
    assert_eq!(name(&["--lambda-m", "2", "--lambda-M", "1"]), "lambda_m");
    assert_eq!(name(&["--lambda-m", "0", "--lambda-M", "1"]), "lambda_m");
    assert_eq!(name(&["--margin", "0"]), "margin");
    let msg = parse(&["--lp", "7/9"])
        .unwrap()
        .report()
        .unwrap_err()
        .to_string();
    assert!(msg.contains("`lp`") && msg.contains("(1, 2)"), "{msg}");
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

/// The struct embeds as a subcommand of another command line (as the `tethys` CLI will).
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
