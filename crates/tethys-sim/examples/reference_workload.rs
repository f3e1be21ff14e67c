//! The reference workload of the performance work, timed: for each controller (SMC, NSM, NFTSM,
//! CNFT-ASTA) it runs the 20 s closed loop of `docs/performance.md` (200,000 RK4 steps, 20,000
//! controller samples) several times and prints the median wall time, one line per controller:
//!
//! ```text
//! <controller> median_ms=<x> rk4_steps_per_s=<y>
//! ```
//!
//! Run it with `cargo run --release -p tethys-sim --example reference_workload`.
//!
//! Options:
//! - `--repeats N` (default 11; also `TETHYS_REPEATS=N`): runs per controller, e.g. 1 under
//!   `valgrind --tool=callgrind`;
//! - `--only NAME`: one controller;
//! - `--hash`: instead of timing, print `<controller> trace_hash=<hex> samples=<n>`, the
//!   [`TraceHash`] of every recorded bit of one run of the workload and of the paper scenario of
//!   `scenarios/paper.toml` (`Ts = 0.01`, `q(0) = (0.15, 0.15)`), to check that an optimisation
//!   leaves the trajectories bit-identical.

#[path = "../benches/common/mod.rs"]
mod common;

use std::hint::black_box;
use std::time::Instant;
use tethys_core::{JointState, Vector};
use tethys_sim::{Discard, SimConfig, TraceHash};

fn main() {
    let mut repeats: usize = std::env::var("TETHYS_REPEATS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(11);
    let mut only: Option<String> = None;
    let mut hash = false;
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--repeats" => {
                repeats = args
                    .next()
                    .and_then(|v| v.parse().ok())
                    .expect("--repeats takes a positive integer");
            }
            "--only" => only = Some(args.next().expect("--only takes a controller name")),
            "--hash" => hash = true,
            other => panic!("unknown argument {other}; see the example's doc comment"),
        }
    }
    let repeats = repeats.max(1);
    let names = common::CONTROLLERS
        .iter()
        .filter(|n| only.as_deref().is_none_or(|o| o == **n));

    if hash {
        let paper = SimConfig::new(20.0, 0.01, 10).expect("valid timing");
        let paper_x0 = JointState::new(Vector::<2>::new(0.15, 0.15), Vector::zeros());
        for name in names {
            for (label, config, x0) in [
                ("workload", common::config(), common::x0()),
                ("paper", paper, paper_x0),
            ] {
                let mut h = TraceHash::new();
                common::run_named(name, common::arm(), x0, &config, &mut h);
                println!(
                    "{name} {label} trace_hash={:016x} samples={}",
                    h.value(),
                    h.samples()
                );
            }
        }
        return;
    }

    let config = common::config();
    #[allow(clippy::cast_precision_loss)]
    let steps = common::rk4_steps(&config) as f64;
    for name in names {
        let mut times: Vec<f64> = (0..repeats)
            .map(|_| {
                let start = Instant::now();
                let outcome =
                    common::run_named(name, common::arm(), common::x0(), &config, &mut Discard);
                black_box(outcome);
                start.elapsed().as_secs_f64()
            })
            .collect();
        times.sort_by(f64::total_cmp);
        let median = times[times.len() / 2];
        println!(
            "{name} median_ms={:.2} rk4_steps_per_s={:.0}",
            median * 1e3,
            steps / median
        );
    }
}
