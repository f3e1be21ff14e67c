//! Criterion bench of one HOSTDO update (eq. (4), one forward-Euler step of `Ts = 1e-3 s`) with
//! the paper's underwater arm as nominal model and Table 1's gains, from a fresh observer each
//! time, with a non-zero output error (so all four signed powers are evaluated).
//!
//! Run with `cargo bench -p tethys-observers --bench hostdo` (see docs/performance.md).

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;
use tethys_core::{JointState, Vector};
use tethys_observers::{Hostdo, HostdoGains, Observer};
use tethys_plant::UnderwaterTwoLink;

fn hostdo(c: &mut Criterion) {
    let mut observer = Hostdo::new(UnderwaterTwoLink::paper(), HostdoGains::paper());
    observer.reset(&JointState::new(
        Vector::<2>::new(0.1, 0.05),
        Vector::<2>::new(0.3, 0.2),
    ));
    let measured = JointState::new(
        Vector::<2>::new(0.1003, 0.0498),
        Vector::<2>::new(0.31, 0.19),
    );
    let tau = Vector::<2>::new(30.0, 10.0);
    c.bench_function("hostdo/update", |b| {
        b.iter_batched_ref(
            || observer,
            |obs| {
                obs.update(black_box(&measured), black_box(&tau), 1e-3)
                    .unwrap()
            },
            BatchSize::SmallInput,
        );
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3));
    targets = hostdo
}
criterion_main!(benches);
