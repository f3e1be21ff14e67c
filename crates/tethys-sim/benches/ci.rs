//! A CI-sized pass over the benches of docs/performance.md: the same code paths as
//! `benches/sim.rs` (one RK4 step, a short run of every controller of the reference workload,
//! a 16-run sweep on 2 threads), with short horizons and measurement times, so that
//! `cargo bench -p tethys-sim --bench ci` finishes in well under a minute. Its figures are a
//! smoke test, not the reported numbers.

mod common;

use criterion::{Criterion, criterion_group, criterion_main};
use rayon::prelude::*;
use std::hint::black_box;
use std::time::Duration;
use tethys_core::{JointState, Vector};
use tethys_sim::{Discard, PaperDisturbance, rk4_step};

fn ci(c: &mut Criterion) {
    let arm = common::arm();
    let x = JointState::new(Vector::<2>::new(0.3, -0.7), Vector::<2>::new(0.8, -2.0));
    let tau = Vector::<2>::new(30.0, 10.0);
    c.bench_function("ci/rk4_step", |b| {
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

    let short = common::config_for(0.1);
    for name in common::CONTROLLERS {
        c.bench_function(&format!("ci/workload_0.1s/{name}"), |b| {
            b.iter(|| {
                common::run_named(
                    black_box(name),
                    common::arm(),
                    common::x0(),
                    &short,
                    &mut Discard,
                )
            });
        });
    }

    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .expect("a rayon pool");
    c.bench_function("ci/sweep_16x0.1s/threads/2", |b| {
        b.iter(|| {
            pool.install(|| {
                (0..16)
                    .into_par_iter()
                    .map(|i| {
                        let plant = common::swept_plant(i, 16);
                        let mut sim = common::closed_loop(plant, common::cnft_asta());
                        common::run(&mut sim, common::x0(), &short, &mut Discard)
                            .final_state
                            .q
                            .sum()
                    })
                    .sum::<f64>()
            })
        });
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(10)
        .warm_up_time(Duration::from_millis(200))
        .measurement_time(Duration::from_millis(500));
    targets = ci
}
criterion_main!(benches);
