//! The error messages: each says what is wrong, where (path, line, column) and how to fix it.

use tethys_scenario::{Scenario, ScenarioError};

/// A minimal valid scenario; tests splice errors into it.
const BASE: &str = r#"
[timing]
t_end = 1.0
ts = 0.01

[reference]
kind = "paper"

[[controllers]]
kind = "smc"

[[controllers]]
kind = "nftsm"
[controllers.surface]
lp = 1.2857
"#;

fn parse_err(text: &str) -> ScenarioError {
    Scenario::from_toml_str(text).expect_err("the scenario should be rejected")
}

#[test]
fn base_scenario_is_valid() {
    Scenario::from_toml_str(BASE).unwrap();
}

#[test]
fn misspelled_top_level_key_suggests_the_nearest() {
    let text = BASE.replace(
        "[[controllers]]\nkind = \"smc\"",
        "[[contrllers]]\nkind = \"smc\"",
    );
    let e = parse_err(&text);
    assert!(matches!(e, ScenarioError::UnknownKey { .. }), "{e:?}");
    assert_eq!(
        e.to_string(),
        "line 9, column 3: unknown key `contrllers`, did you mean `controllers`?"
    );
}

#[test]
fn misspelled_nested_key_names_its_path_and_position() {
    let text = BASE.replace("t_end = 1.0", "t_edn = 1.0");
    let e = parse_err(&text);
    assert_eq!(
        e.to_string(),
        "line 3, column 1: unknown key `timing.t_edn`, did you mean `timing.t_end`?"
    );
    let text = BASE.replace("lp = 1.2857", "lpp = 1.2857");
    let e = parse_err(&text);
    assert_eq!(e.path(), Some("controllers[1].surface.lpp"));
    assert_eq!(e.position(), Some((15, 1)));
    assert!(
        e.to_string()
            .ends_with("did you mean `controllers[1].surface.lp`?"),
        "{e}"
    );
}

#[test]
fn unrelated_unknown_key_lists_the_valid_keys() {
    let text = BASE.replace("t_end = 1.0", "t_end = 1.0\nwhatever = 3");
    let e = parse_err(&text);
    let msg = e.to_string();
    assert!(
        msg.contains("unknown key `timing.whatever` (expected one of: `t_end`"),
        "{msg}"
    );
}

#[test]
fn misspelled_kind_suggests_the_nearest_choice() {
    let text = BASE.replace("kind = \"smc\"", "kind = \"smcc\"");
    let e = parse_err(&text);
    assert_eq!(
        e.to_string(),
        "line 10, column 8: `controllers[0].kind` = \"smcc\" is not a valid choice, did you mean `smc`?"
    );
}

#[test]
fn wrong_type_gives_line_and_column() {
    let text = BASE.replace("ts = 0.01", "ts = \"fast\"");
    let e = parse_err(&text);
    assert!(matches!(e, ScenarioError::WrongType { .. }), "{e:?}");
    assert_eq!(e.position(), Some((4, 6)));
    assert_eq!(e.path(), Some("timing.ts"));
    let msg = e.to_string();
    assert!(
        msg.starts_with("line 4, column 6: `timing.ts`: invalid type: string"),
        "{msg}"
    );
    assert!(msg.contains("expected a number"), "{msg}");
}

#[test]
fn wrong_type_inside_an_array_of_tables_gives_its_path() {
    let text = BASE.replace("lp = 1.2857", "lp = true");
    let e = parse_err(&text);
    assert_eq!(e.path(), Some("controllers[1].surface.lp"));
    assert_eq!(e.position(), Some((15, 6)));
}

#[test]
fn wrong_length_of_a_joint_array() {
    let text = format!("{BASE}\n[initial]\nq0 = [0.1, 0.2, 0.3]\n");
    let e = parse_err(&text);
    assert!(matches!(e, ScenarioError::Invalid { .. }), "{e:?}");
    assert_eq!(e.path(), Some("initial.q0"));
    assert_eq!(
        e.to_string(),
        "line 18, column 6: `initial.q0`: got 3 values, but the arm has N = 2 joints (give one \
         number for every joint, or 2)"
    );
    // More than seven values can fit no arm: a type error at the value.
    let text = format!("{BASE}\n[initial]\nq0 = [0, 0, 0, 0, 0, 0, 0, 0]\n");
    let e = parse_err(&text);
    assert!(matches!(e, ScenarioError::WrongType { .. }), "{e:?}");
    assert_eq!(e.path(), Some("initial.q0"));
}

#[test]
fn out_of_range_exponent_names_the_key_path_and_the_rule() {
    let text = BASE.replace("lp = 1.2857", "lp = 0.778");
    let e = parse_err(&text);
    assert!(matches!(e, ScenarioError::Invalid { .. }), "{e:?}");
    assert_eq!(e.path(), Some("controllers[1].surface.lp"));
    assert_eq!(e.position(), Some((15, 6)));
    let msg = e.to_string();
    assert!(
        msg.starts_with("line 15, column 6: `controllers[1].surface.lp`: got 0.778; "),
        "{msg}"
    );
    assert!(msg.contains("must lie in (1, 2)"), "{msg}");
}

#[test]
fn table_1_literal_exponent_is_explained() {
    let text = BASE.replace("lp = 1.2857", "l = 7\np = 9");
    let e = parse_err(&text);
    assert_eq!(e.path(), Some("controllers[1].surface.l"));
    let msg = e.to_string();
    assert!(msg.contains("l = 7, p = 9"), "{msg}");
    assert!(msg.contains("9/7"), "{msg}");
}

#[test]
fn phi_not_above_the_exponent_is_rejected() {
    let text = BASE.replace("lp = 1.2857", "lp = 1.5\nphi = 1.4");
    let e = parse_err(&text);
    assert_eq!(e.path(), Some("controllers[1].surface.phi"));
}

#[test]
fn negative_mass_is_rejected_with_its_path() {
    let text = format!("{BASE}\n[plant]\nm1 = -1.0\n");
    let e = parse_err(&text);
    assert_eq!(e.path(), Some("plant.m1"));
    assert!(
        e.to_string()
            .contains("got -1; must be positive and finite"),
        "{e}"
    );
}

#[test]
fn key_of_another_kind_is_rejected_with_the_kinds_keys() {
    let text = BASE.replace("kind = \"smc\"", "kind = \"smc\"\nk1 = 3.0");
    let e = parse_err(&text);
    assert_eq!(e.path(), Some("controllers[0].k1"));
    let msg = e.to_string();
    assert!(matches!(e, ScenarioError::UnknownKey { .. }), "{e:?}");
    assert_eq!(
        msg,
        "line 11, column 1: unknown key `controllers[0].k1` (a controller of kind `smc` has: \
         k, gamma, eta), did you mean `controllers[0].k`?"
    );
}

/// The tables whose keys depend on their kind (a controller, its surface, the observer) are
/// read whole and then into the kind's parameters: their errors still name the key, its line
/// and column, and the nearest key among the kind's and the common ones.
#[test]
fn tables_of_a_kind_report_the_key_and_its_position() {
    let e = parse_err(&BASE.replace("kind = \"smc\"", "kind = \"smc\"\nk = \"fast\""));
    assert!(matches!(e, ScenarioError::WrongType { .. }), "{e:?}");
    assert_eq!(e.path(), Some("controllers[0].k"));
    assert_eq!(e.position(), Some((11, 5)), "{e}");
    assert!(e.to_string().contains("expected a number"), "{e}");
    // A wrong type inside an array names the entry.
    let e = parse_err(&BASE.replace("kind = \"smc\"", "kind = \"smc\"\nk = [1.0, \"a\"]"));
    assert_eq!(e.path(), Some("controllers[0].k[1]"), "{e}");
    assert_eq!(e.position(), Some((11, 11)), "{e}");
    // Without a kind, a key no kind has comes first (a typo of `kind`, say), with every key.
    let e = parse_err(&BASE.replace("kind = \"smc\"", "knd = \"smc\""));
    assert_eq!(
        e.to_string(),
        "line 10, column 1: unknown key `controllers[0].knd`, did you mean `controllers[0].kind`?"
    );
    // The kind's keys are said once, the kind's name must be a string, an inline table is
    // pointed at where it is written, and a quoted key keeps its position.
    let e = parse_err(&BASE.replace("kind = \"smc\"", "kind = \"smc\"\nomega1 = 4.0"));
    assert_eq!(
        e.to_string(),
        "line 11, column 1: unknown key `controllers[0].omega1` (a controller of kind `smc` has: \
         k, gamma, eta)"
    );
    let e = parse_err(&BASE.replace("kind = \"smc\"", "kind = 5"));
    assert_eq!(
        e.to_string(),
        "line 10, column 8: `controllers[0].kind`: invalid type: integer `5`, expected a string"
    );
    let e = parse_err(&BASE.replace("kind = \"smc\"", "kind = \"smc\"\nk = { a = 1 }"));
    assert_eq!(e.position(), Some((11, 5)), "{e}");
    let e = parse_err(&BASE.replace("kind = \"smc\"", "kind = \"smc\"\n\"a b\" = 1"));
    assert_eq!(e.position(), Some((11, 1)), "{e}");
    // A typo of a key every controller has.
    let e = parse_err(&BASE.replace("kind = \"smc\"", "kind = \"smc\"\ncompnsate = true"));
    assert_eq!(e.position(), Some((11, 1)), "{e}");
    assert!(
        e.to_string()
            .ends_with("did you mean `controllers[0].compensate`?"),
        "{e}"
    );
    // A per-joint value of the wrong length inside a surface, and the surface's own keys.
    let e = parse_err(&BASE.replace("lp = 1.2857", "lp = 1.2857\nsigma1 = []"));
    assert_eq!(e.path(), Some("controllers[1].surface.sigma1"), "{e}");
    assert_eq!(e.position(), Some((16, 10)), "{e}");
    let e = parse_err(&BASE.replace("lp = 1.2857", "lp = 1.2857\nsigma0 = 1.0"));
    assert_eq!(
        e.to_string(),
        "line 16, column 1: unknown key `controllers[1].surface.sigma0` (the surface of `nftsm` \
         has: sigma1, sigma2, phi, lp, l, p), did you mean `controllers[1].surface.sigma1`?"
    );
    let e = parse_err(&format!("{BASE}\n[observer]\nzeta5 = 1.0\n"));
    assert_eq!(
        e.to_string(),
        "line 18, column 1: unknown key `observer.zeta5` (observer `hostdo` has: zeta1, zeta2, \
         zeta3, zeta4, output), did you mean `observer.zeta1`?"
    );
    let e = parse_err(&format!(
        "{BASE}\n[observer]\nkind = \"none\"\nzeta1 = 1.0\n"
    ));
    assert!(
        e.to_string()
            .contains("unknown key `observer.zeta1` (observer `none` takes no parameters)"),
        "{e}"
    );
}

#[test]
fn ts_not_a_multiple_of_h() {
    let text = BASE.replace("ts = 0.01", "ts = 0.01\nh = 0.003");
    let e = parse_err(&text);
    assert_eq!(e.path(), Some("timing.h"));
    assert!(
        e.to_string().contains("must be a whole multiple of h"),
        "{e}"
    );
    // A true multiple is accepted and gives the substeps.
    let ok = Scenario::from_toml_str(&BASE.replace("ts = 0.01", "ts = 0.01\nh = 0.002")).unwrap();
    assert_eq!(ok.timing.substeps, 5);
}

#[test]
fn substeps_and_h_together_are_rejected() {
    let text = BASE.replace("ts = 0.01", "ts = 0.01\nh = 0.001\nsubsteps = 10");
    let e = parse_err(&text);
    assert_eq!(e.path(), Some("timing.h"));
    assert!(e.to_string().contains("either `substeps` or `h`"), "{e}");
}

#[test]
fn horizon_shorter_than_a_sample_period() {
    let text = BASE.replace("t_end = 1.0", "t_end = 0.005");
    let e = parse_err(&text);
    assert_eq!(e.path(), Some("timing.t_end"));
    assert_eq!(e.position(), Some((3, 9)));
    assert!(
        e.to_string().contains("shorter than one sample period"),
        "{e}"
    );
}

#[test]
fn horizon_not_a_whole_number_of_sample_periods() {
    let text = BASE.replace("t_end = 1.0", "t_end = 1.005");
    let e = parse_err(&text);
    assert_eq!(e.path(), Some("timing.t_end"));
    assert!(
        e.to_string()
            .contains("not a whole number of sample periods"),
        "{e}"
    );
    // Decimal round-off of an exact multiple is accepted (0.3 / 0.01 = 29.999999999999996).
    let ok = BASE.replace("t_end = 1.0", "t_end = 0.3");
    assert!(Scenario::from_toml_str(&ok).is_ok());
}

#[test]
fn missing_required_pieces() {
    let no_timing = BASE.replace("[timing]\nt_end = 1.0\nts = 0.01\n", "");
    let e = parse_err(&no_timing);
    assert!(matches!(e, ScenarioError::MissingKey { .. }), "{e:?}");
    assert_eq!(e.path(), Some("timing"));

    let no_ts = BASE.replace("ts = 0.01\n", "");
    let e = parse_err(&no_ts);
    assert_eq!(e.path(), Some("timing.ts"));
    assert_eq!(e.position().map(|p| p.0), Some(2)); // the `[timing]` table

    let no_reference = BASE.replace("[reference]\nkind = \"paper\"\n", "");
    assert_eq!(parse_err(&no_reference).path(), Some("reference"));

    let no_kind = BASE.replace("kind = \"smc\"\n", "");
    assert_eq!(parse_err(&no_kind).path(), Some("controllers[0].kind"));

    let step = BASE.replace("kind = \"paper\"", "kind = \"step\"\ntarget = 1.0");
    assert_eq!(parse_err(&step).path(), Some("reference.time"));
}

#[test]
fn empty_controller_list() {
    let e = parse_err(
        "controllers = []\n[timing]\nt_end = 1.0\nts = 0.01\n[reference]\nkind = \"paper\"\n",
    );
    assert!(matches!(e, ScenarioError::MissingKey { .. }), "{e:?}");
    assert_eq!(e.path(), Some("controllers"));
    let e = parse_err("[timing]\nt_end = 1.0\nts = 0.01\n[reference]\nkind = \"paper\"\n");
    assert_eq!(e.path(), Some("controllers"));
}

#[test]
fn duplicate_names_are_rejected() {
    let text = BASE.replace("kind = \"nftsm\"", "kind = \"nftsm\"\nname = \"smc\"");
    let e = parse_err(&text);
    assert_eq!(e.path(), Some("controllers[1].name"));
    assert!(
        e.to_string().contains("already the name of controllers[0]"),
        "{e}"
    );
}

#[test]
fn compensation_without_observer_is_rejected() {
    let text = format!("{BASE}\n[observer]\nkind = \"none\"\n")
        .replace("kind = \"smc\"", "kind = \"smc\"\ncompensate = true");
    let e = parse_err(&text);
    assert_eq!(e.path(), Some("controllers[0].compensate"));
}

#[test]
fn noise_is_not_a_reference_and_needs_a_seed() {
    let text = BASE.replace(
        "kind = \"paper\"",
        "kind = \"noise\"\nrms = 1.0\nomega_cutoff = 2.0\nseed = 1",
    );
    assert_eq!(parse_err(&text).path(), Some("reference.kind"));
    let text = format!("{BASE}\n[disturbance]\nkind = \"noise\"\nrms = 1.0\nomega_cutoff = 2.0\n");
    let e = parse_err(&text);
    assert_eq!(e.path(), Some("disturbance.seed"));
    assert!(e.to_string().contains("explicit seed"), "{e}");
}

#[test]
fn mass_factor_with_explicit_mass_is_rejected() {
    let text = format!("{BASE}\n[nominal]\nmass_factor = 0.8\nm1 = 3.0\n");
    let e = parse_err(&text);
    assert_eq!(e.path(), Some("nominal.mass_factor"));
    let text = format!("{BASE}\n[nominal]\nmass_factor = 0.0\n");
    assert_eq!(parse_err(&text).path(), Some("nominal.mass_factor"));
}

#[test]
fn invalid_toml_gives_line_and_column() {
    let e = parse_err("[timing\nt_end = 1.0\n");
    assert!(matches!(e, ScenarioError::Syntax { line: 1, .. }), "{e:?}");
    assert!(e.to_string().starts_with("line 1, column "), "{e}");
}

#[test]
fn torque_limit_must_be_positive() {
    let text = format!("{BASE}\n[limits]\ntorque = [10.0, -1.0]\n");
    let e = parse_err(&text);
    assert_eq!(e.path(), Some("limits.torque"));
    assert!(e.to_string().contains("got -1"), "{e}");
}

#[test]
fn missing_file_is_a_file_error() {
    let e = Scenario::from_file("/nonexistent/scenario.toml").unwrap_err();
    assert!(matches!(e, ScenarioError::File { .. }), "{e:?}");
    assert!(
        e.to_string()
            .starts_with("/nonexistent/scenario.toml: cannot read the file: "),
        "{e}"
    );
}

/// Issue 16, case 6: what `run` refuses before time starts, validation refuses too, naming the
/// key: an initial state beyond the divergence limit, and parameters that break the dynamics.
#[test]
fn validation_refuses_what_the_loop_would_refuse_before_time_starts() {
    let cases = [
        (
            "[initial]\nq0 = [1e15, 0.0]\n",
            "initial.q0[0]",
            "divergence limit",
        ),
        (
            "[initial]\nqd0 = [0.0, 1e308]\n",
            "initial.qd0[1]",
            "divergence limit",
        ),
        ("[plant]\nl1 = 1e-308\n", "plant.l1", "[1e-3, 100] m"),
        ("[nominal]\nl2 = 1e-300\n", "nominal.l2", "[1e-3, 100] m"),
    ];
    for (table, path, says) in cases {
        let e = parse_err(&format!("{BASE}{table}"));
        assert_eq!(e.path(), Some(path), "{table}: {e}");
        assert!(e.to_string().contains(says), "{table}: {e}");
        assert!(!e.to_string().contains('\n'), "{e}");
    }
    // The same through an override, as `--set 'initial.q0[1]=1e308'` gives it.
    let s = Scenario::from_toml_str(BASE).unwrap();
    let e = s.with_override("initial.q0[1]", 1e308).unwrap_err();
    assert_eq!(e.path(), Some("initial.q0[1]"), "{e}");
}

/// Issue 16, case 2: physical parameters have plausible ranges, with a message; a factor that
/// takes a nominal value out of range is named as the factor.
#[test]
fn physical_parameters_have_plausible_ranges() {
    let cases = [
        ("[plant]\nd1 = 1e308\n", "plant.d1", "[1e-4, 10] m"),
        ("[plant]\nm2 = 1e9\n", "plant.m2", "(0, 1e6] kg"),
        ("[plant]\nrho_fluid = 1e9\n", "plant.rho_fluid", "kg/m³"),
        ("[plant]\ng = 1e6\n", "plant.g", "m/s²"),
        (
            "[plant]\ndrag_coeff = 1e4\n",
            "plant.drag_coeff",
            "[0, 100]",
        ),
        (
            "[nominal]\nmass_factor = 1e7\n",
            "nominal.mass_factor",
            "(0, 1e6] kg",
        ),
    ];
    for (table, path, says) in cases {
        let e = parse_err(&format!("{BASE}{table}"));
        assert_eq!(e.path(), Some(path), "{table}: {e}");
        assert!(e.to_string().contains(says), "{table}: {e}");
    }
    // The ends of the ranges are accepted.
    Scenario::from_toml_str(&format!("{BASE}[plant]\nl1 = 1e-3\nd1 = 10.0\nm1 = 1e6\n")).unwrap();
}

/// Issue 16, case 7: a huge value is printed in its short form, not as a 301-digit decimal.
#[test]
fn huge_values_are_printed_short_in_messages() {
    let e = parse_err(&format!("{BASE}[plant]\nm1 = 1e300\n"));
    let m = e.to_string();
    assert!(m.contains("got 1e300;"), "{m}");
    assert!(m.len() < 200, "{m}");
}

/// Issue 16, case 7: messages that used to mislead.
#[test]
fn messages_say_what_is_wrong() {
    // Too many joint values: the count given and the most joints, not "invalid length 8".
    let e = parse_err(&format!(
        "{BASE}[initial]\nq0 = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\n"
    ));
    assert_eq!(e.path(), Some("initial.q0"), "{e}");
    assert!(
        e.to_string().contains("array of 10 values") && e.to_string().contains("at most 7"),
        "{e}"
    );
    let e = parse_err(&format!("{BASE}[limits]\ntorque = []\n"));
    assert!(e.to_string().contains("empty array"), "{e}");
    // A number of substeps beyond u32 is not "expected a non-negative integer".
    let e = parse_err(&BASE.replace("ts = 0.01", "ts = 0.01\nsubsteps = 100000000000"));
    assert_eq!(e.path(), Some("timing.substeps"), "{e}");
    assert!(e.to_string().contains("at most 1000000"), "{e}");
    // A duplicate key is named.
    let e = parse_err(&BASE.replace("ts = 0.01", "ts = 0.01\nts = 0.02"));
    assert!(e.to_string().contains("duplicate key `ts`"), "{e}");
    // T = NaN is not "shorter than one sample period".
    let e = parse_err(&BASE.replace("t_end = 1.0", "t_end = nan"));
    assert_eq!(e.path(), Some("timing.t_end"), "{e}");
    assert!(e.to_string().contains("finite number of seconds"), "{e}");
    assert!(!e.to_string().contains("shorter"), "{e}");
}

/// Issue 16, case 8: a seed beyond TOML's integers is refused with its range (it could not be
/// written back into `scenario.toml`, nor overridden).
#[test]
fn a_seed_beyond_toml_integers_is_refused() {
    let noisy = "[sensor]\nkind = \"noisy\"\nsigma_q = 0.001\nseed = ";
    let e = parse_err(&format!("{BASE}{noisy}18446744073709551615\n"));
    assert_eq!(e.path(), Some("sensor.seed"), "{e}");
    assert!(e.to_string().contains("9223372036854775807"), "{e}");
    let s = Scenario::from_toml_str(&format!("{BASE}{noisy}9223372036854775807\n")).unwrap();
    // The largest one writes back and takes overrides.
    assert_eq!(Scenario::from_toml_str(&s.to_toml_string()).unwrap(), s);
    s.with_override("timing.t_end", 0.5).unwrap();
}

/// Issue 16, case 10: a pathological text (millions of unknown keys, a huge array) is refused
/// by its length before any parsing.
#[test]
fn a_text_beyond_one_mebibyte_is_refused_unparsed() {
    let many_keys: String = (0..200_000).map(|i| format!("k{i} = 1\n")).collect();
    let e = parse_err(&format!("{BASE}{many_keys}"));
    assert!(matches!(e, ScenarioError::TooLarge { .. }), "{e:?}");
    assert!(e.to_string().contains("at most 1048576 bytes"), "{e}");
    let array = format!("[initial]\nq0 = [{}0]\n", "0, ".repeat(400_000));
    let e = parse_err(&format!("{BASE}{array}"));
    assert!(matches!(e, ScenarioError::TooLarge { .. }), "{e:?}");
    // Just under the limit, the usual errors (here the first unknown key).
    let few: String = (0..1000).map(|i| format!("k{i} = 1\n")).collect();
    let e = parse_err(&format!("{BASE}{few}"));
    assert!(matches!(e, ScenarioError::UnknownKey { .. }), "{e:?}");
}
