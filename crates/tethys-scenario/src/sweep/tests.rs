//! Tests of the sweep-file parser and of the run numbering.

use super::*;
use std::path::Path;

const INLINE: &str = r#"
seed = 7
[scenario]
name = "inline"
[scenario.timing]
t_end = 0.1
ts = 0.01
[scenario.reference]
kind = "paper"
[[scenario.controllers]]
kind = "nftsm"
[[scenario.controllers]]
kind = "cnft-asta"
"#;

fn parse_text(text: &str) -> Result<SweepSpec, ScenarioError> {
    parse(text, Path::new("s.toml"))
}

#[track_caller]
fn error(text: &str) -> String {
    parse_text(text).unwrap_err().to_string()
}

#[test]
fn grid_order_is_file_order_with_the_last_key_fastest() {
    let spec = parse_text(&format!(
        "{INLINE}\n[grid]\n\"plant.m1\" = [1.0, 2.0, 3.0]\n\"nominal.mass_factor\" = [0.5, 1.5]\n"
    ))
    .unwrap();
    assert_eq!(spec.parameters(), ["plant.m1", "nominal.mass_factor"]);
    assert_eq!(spec.runs(), 6);
    assert_eq!(spec.values(0), [1.0, 0.5]);
    assert_eq!(spec.values(1), [1.0, 1.5]);
    assert_eq!(spec.values(2), [2.0, 0.5]);
    assert_eq!(spec.values(5), [3.0, 1.5]);
    let s = spec.scenario(5, &spec.values(5)).unwrap();
    assert_eq!(s.plant.arm.m1, 3.0);
    assert_eq!(s.nominal.mass_factor, Some(1.5));
}

#[test]
fn monte_carlo_draws_depend_only_on_seed_and_draw_index() {
    let text = format!(
        "{INLINE}\n[grid]\n\"plant.m1\" = [1.0, 2.0]\n[monte_carlo]\nruns = 3\n\
         \"plant.drag_coeff\" = {{ uniform = [0.3, 0.9] }}\n\"initial.q0[0]\" = {{ normal = [0.1, 0.01] }}\n\
         \"plant.m2\" = {{ log_uniform = [1.0, 4.0] }}\n"
    );
    let spec = parse_text(&text).unwrap();
    assert_eq!(spec.runs(), 6);
    // Common random numbers: grid point 1 sees the draws of grid point 0.
    for draw in 0..3 {
        let (a, b) = (spec.values(draw), spec.values(3 + draw));
        assert_eq!(a[1..], b[1..]);
        assert_eq!((a[0], b[0]), (1.0, 2.0));
        assert!((0.3..0.9).contains(&a[1]));
        assert!((1.0..4.0).contains(&a[3]));
    }
    assert_ne!(spec.values(0), spec.values(1));
    // Another seed, other draws; the same seed, the same draws.
    let other = parse_text(&text.replace("seed = 7", "seed = 8")).unwrap();
    assert_ne!(other.values(0), spec.values(0));
    assert_eq!(parse_text(&text).unwrap().values(4), spec.values(4));
}

#[test]
fn linspace_and_aliases() {
    let spec = parse_text(&format!(
        "{INLINE}\n[grid]\ntiming.T = {{ linspace = [0.1, 0.2, 3] }}\n"
    ))
    .unwrap();
    assert_eq!(spec.parameters(), ["timing.t_end"]);
    // Every value is a whole number of sample periods (Ts = 0.01 s), as the scenario requires.
    assert_eq!(spec.grid[0].values, [0.1, 0.15000000000000002, 0.2]);
}

#[test]
fn controllers_select_and_order() {
    let spec = parse_text(&format!(
        "controllers = [\"cnft-asta\"]\n{INLINE}\n[monte_carlo]\nruns = 2\n"
    ))
    .unwrap();
    assert_eq!(spec.controller_names(), ["cnft-asta"]);
    assert_eq!(spec.runs(), 2);
}

#[test]
fn errors_name_the_place_and_the_fix() {
    let e = error(&format!("sed = 1\n{INLINE}"));
    assert_eq!(
        e,
        "s.toml: line 1, column 1: unknown key `sed`, did you mean `seed`?"
    );
    let e = error(INLINE);
    assert!(e.contains("nothing to sweep"), "{e}");
    let e = error(&format!("{INLINE}\n[grid]\n\"plant.mass\" = [1.0]\n"));
    assert!(
        e.starts_with(
            "s.toml: line 16, column 1: [grid] plant.mass = 1: cannot override `plant.mass`"
        ),
        "{e}"
    );
    let e = error(&format!("{INLINE}\n[grid]\n\"plant.m1\" = [1.0, -2.0]\n"));
    assert!(
        e.starts_with("s.toml: line 16, column 20: [grid] plant.m1 = -2"),
        "{e}"
    );
    let e = error(&format!(
        "{INLINE}\n[monte_carlo]\nruns = 2\n\"plant.m1\" = {{ unifrom = [1, 2] }}\n"
    ));
    assert!(
        e.contains("unknown distribution `unifrom`, did you mean `uniform`?"),
        "{e}"
    );
    let e = error(&format!(
        "{INLINE}\n[monte_carlo]\nruns = 2\n\"plant.m1\" = {{ uniform = [2, 1] }}\n"
    ));
    assert!(e.contains("needs lo < hi"), "{e}");
    let e = error(&format!("{INLINE}\n[monte_carlo]\nruns = 0\n"));
    assert!(
        e.contains("`monte_carlo.runs` must be an integer ≥ 1"),
        "{e}"
    );
    let e = error(&format!(
        "controllers = [\"cnft\"]\n{INLINE}\n[monte_carlo]\nruns = 1\n"
    ));
    assert!(e.contains("no controller named `cnft`"), "{e}");
    let e = error(&format!(
        "{INLINE}\n[set]\n\"plant.m1\" = 2\n[grid]\n\"plant.m1\" = [1.0]\n"
    ));
    assert!(
        e.contains("`plant.m1` is given twice (first at line 16"),
        "{e}"
    );
    let e = error("seed = 1\n[grid]\n\"plant.m1\" = [1.0]\n");
    assert!(e.contains("missing key `scenario`"), "{e}");
}

#[test]
fn inline_scenario_errors_point_into_the_sweep_file() {
    let text = INLINE.replace("t_end = 0.1", "t_end = \"long\"");
    let e = error(&text);
    assert!(
        e.starts_with("s.toml: line 6, column 9: `timing.t_end`"),
        "{e}"
    );
    let text = INLINE.replace("[scenario.timing]", "[scenario.timming]");
    let e = error(&text);
    assert!(e.contains("timming"), "{e}");
    assert!(e.starts_with("s.toml: line 5, column "), "{e}");
}

#[test]
fn a_scenario_file_is_read_relative_to_the_sweep_file() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/sweeps");
    let spec = read(&dir.join("sweep-mass.toml")).unwrap();
    assert_eq!(spec.name, "sweep-mass");
    assert_eq!(spec.runs(), 20);
    assert_eq!(spec.controller_names(), ["nftsm", "cnft-asta"]);
    assert_eq!(spec.base.timing.t_end, 2.0);
    assert!(is_sweep(
        &std::fs::read_to_string(dir.join("sweep-mass.toml")).unwrap()
    ));
    assert!(!is_sweep(crate::examples::PAPER));
}

#[test]
fn draw_seeds_are_not_shifted_streams() {
    // Consecutive draw indices must not give overlapping SplitMix64 streams.
    let mut a = SplitMix64::new(draw_seed(1, 0));
    let mut b = SplitMix64::new(draw_seed(1, 1));
    let (a1, a2) = (a.next_u64(), a.next_u64());
    let b1 = b.next_u64();
    assert_ne!(a2, b1);
    assert_ne!(a1, b1);
}

/// `[set]` keeps an integer exact, as `--set` does: a seed beyond 2⁵³ is not rounded.
#[test]
fn set_keeps_integers_exact() {
    let seed: i64 = 9_007_199_254_740_993; // 2⁵³ + 1, not an f64
    let text = format!(
        "{INLINE}[scenario.sensor]\nkind = \"noisy\"\nsigma_q = 0.001\nseed = 1\n\
         [set]\n\"sensor.seed\" = {seed}\n[grid]\n\"timing.t_end\" = [0.1]\n"
    );
    let spec = parse_text(&text).unwrap();
    let crate::SensorSpec::Noisy(n) = &spec.base.sensor else {
        panic!("a noisy sensor");
    };
    assert_eq!(n.seed, u64::try_from(seed).unwrap());
}

/// The shards of N partition the runs: every run in exactly one shard, each shard in order.
#[test]
fn shards_partition_the_runs() {
    let spec = parse_text(&format!(
        "{INLINE}\n[grid]\n\"nominal.mass_factor\" = {{ linspace = [0.5, 1.5, 11] }}\n"
    ))
    .unwrap();
    assert_eq!(spec.runs_of(None), (0..11).collect::<Vec<_>>());
    for count in 1..=12 {
        let mut seen = vec![0; 11];
        for index in 0..count {
            let shard = Shard { index, count };
            let runs = spec.runs_of(Some(shard));
            assert!(runs.windows(2).all(|w| w[0] < w[1]), "{shard:?}: {runs:?}");
            for r in runs {
                assert!(shard.contains(r));
                seen[usize::try_from(r).unwrap()] += 1;
            }
        }
        assert!(seen.iter().all(|n| *n == 1), "N = {count}: {seen:?}");
    }
}
