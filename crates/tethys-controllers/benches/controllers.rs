//! Criterion benches of one `Controller::step` of each of the paper's controllers (SMC, NSM,
//! NFTSM, CNFT-ASTA), on the paper's underwater arm as nominal model, from a fresh controller
//! each time (so CNFT-ASTA's integrals and gains start where a run starts), at a state of the
//! reference workload's transient with a disturbance estimate present.
//!
//! Run with `cargo bench -p tethys-controllers --bench controllers` (see docs/performance.md).

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;
use tethys_controllers::{CnftAsta, ControlContext, Controller, Nftsmc, Nsmc, Smc};
use tethys_core::{JointState, Reference, Vector};
use tethys_plant::UnderwaterTwoLink;
use tethys_surfaces::Nftsm;

fn context() -> ControlContext<2> {
    ControlContext {
        t: 0.5,
        ts: 1e-3,
        state: JointState::new(Vector::<2>::new(0.12, 0.08), Vector::<2>::new(0.31, 0.27)),
        reference: Reference::new(
            Vector::<2>::new(0.2, 0.2),
            Vector::<2>::new(0.45, 0.45),
            Vector::<2>::new(-0.14, -0.14),
        ),
        disturbance: Some(Vector::<2>::new(0.35, -0.2)),
    }
}

fn bench_step<C: Controller<2> + Clone>(c: &mut Criterion, name: &str, controller: C) {
    let ctx = context();
    c.bench_function(&format!("controller_step/{name}"), |b| {
        b.iter_batched_ref(
            || controller.clone(),
            |ctrl| ctrl.step(black_box(&ctx)).unwrap(),
            BatchSize::SmallInput,
        );
    });
}

fn controllers(c: &mut Criterion) {
    let arm = UnderwaterTwoLink::paper();
    bench_step(c, "smc", Smc::paper(arm));
    bench_step(c, "nsm", Nsmc::paper(arm));
    bench_step(c, "nftsm", Nftsmc::paper(arm));
    bench_step(c, "cnft-asta", CnftAsta::<_, Nftsm, 2>::paper(arm));
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3));
    targets = controllers
}
criterion_main!(benches);
