//! Criterion benches of the closed loop (docs/performance.md):
//!
//! - `rk4/step`: one RK4 step of the paper's underwater arm with the paper's disturbance
//!   (four plant evaluations, four disturbance evaluations);
//! - `workload/<controller>`: the whole reference workload (200,000 RK4 steps, 20,000
//!   controller samples) for SMC, NSM, NFTSM and CNFT-ASTA, HOSTDO alongside (see
//!   `benches/common/mod.rs`);
//! - `sweep/threads/<n>`: 1,000 short CNFT-ASTA runs (`T = 0.25 s`: 2,500 RK4 steps each) over
//!   true-plant mass factors in `[0.8, 1.2]`, on a local rayon pool of `n = 1` and `n = 2`
//!   threads.
//!
//! Run with `cargo bench -p tethys-sim --bench sim`; a quick pass:
//! `cargo bench -p tethys-sim --bench sim -- --warm-up-time 1 --measurement-time 3`.

mod common;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use rayon::prelude::*;
use std::hint::black_box;
use std::time::Duration;
use tethys_core::{JointState, Vector};
use tethys_sim::{Discard, PaperDisturbance, rk4_step};

/// The runs of the sweep.
const SWEEP_RUNS: usize = 1_000;
/// The horizon of one sweep run, s.
const SWEEP_T_END: f64 = 0.25;

fn rk4(c: &mut Criterion) {
    let arm = common::arm();
    let x = JointState::new(Vector::<2>::new(0.3, -0.7), Vector::<2>::new(0.8, -2.0));
    let tau = Vector::<2>::new(30.0, 10.0);
    let mut group = c.benchmark_group("rk4");
    group.throughput(Throughput::Elements(1));
    group.bench_function("step", |b| {
        b.iter(|| {
            rk4_step(
                black_box(&arm),
                &PaperDisturbance,
                black_box(7.5),
                black_box(&x),
                black_box(&tau),
                1e-4,
            )
            .unwrap()
        });
    });
    group.finish();
}

fn workload(c: &mut Criterion) {
    let config = common::config();
    let mut group = c.benchmark_group("workload");
    group.sample_size(20);
    group.throughput(Throughput::Elements(common::rk4_steps(&config)));
    for name in common::CONTROLLERS {
        group.bench_function(name, |b| {
            b.iter(|| {
                common::run_named(
                    black_box(name),
                    common::arm(),
                    common::x0(),
                    &config,
                    &mut Discard,
                )
            });
        });
    }
    group.finish();
}

/// The sweep: the sum of the final joint angles of every run (so none is optimised away).
fn sweep_once() -> f64 {
    let config = common::config_for(SWEEP_T_END);
    (0..SWEEP_RUNS)
        .into_par_iter()
        .map(|i| {
            let plant = common::swept_plant(i, SWEEP_RUNS);
            let mut sim = common::closed_loop(plant, common::cnft_asta());
            let outcome = common::run(&mut sim, common::x0(), &config, &mut Discard);
            outcome.final_state.q.sum()
        })
        .sum()
}

fn sweep(c: &mut Criterion) {
    let config = common::config_for(SWEEP_T_END);
    let mut group = c.benchmark_group("sweep");
    group.sample_size(10);
    group.throughput(Throughput::Elements(
        common::rk4_steps(&config) * SWEEP_RUNS as u64,
    ));
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a rayon pool");
        group.bench_with_input(BenchmarkId::new("threads", threads), &pool, |b, pool| {
            b.iter(|| pool.install(sweep_once));
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3));
    targets = rk4, workload, sweep
}
criterion_main!(benches);
