//! End-to-end runs with the real components: the paper's underwater arm, HOSTDO and the four
//! controllers, in the reproduction scenario of NOTES 22. These are smoke tests of the wiring
//! (completion, finiteness, the observer following Δ_true), not checks of the paper's numbers.

use tethys_controllers::{CnftAsta, Controller, Nftsmc, Nsmc, Smc};
use tethys_core::{JointState, Vector};
use tethys_observers::{Hostdo, HostdoGains, NoObserver, Observer};
use tethys_plant::UnderwaterTwoLink;
use tethys_sim::{
    ClosedLoop, EveryKth, Metrics, MetricsAccumulator, PaperDisturbance, PaperTrajectory, Sample,
    SimConfig, write_trace_csv,
};
use tethys_surfaces::Nftsm;

fn x0() -> JointState<2> {
    JointState::new(Vector::<2>::new(0.15, 0.15), Vector::zeros())
}

fn run<O: Observer<2>, C: Controller<2>>(
    observer: O,
    controller: C,
) -> (Metrics<2>, Vec<Sample<2>>) {
    let arm = UnderwaterTwoLink::paper();
    let config = SimConfig::new(20.0, 0.01, 10).unwrap();
    let mut sim =
        ClosedLoop::new(arm, arm, observer, controller).with_disturbance(PaperDisturbance);
    let mut rec = (
        MetricsAccumulator::for_config(&config, 5.0),
        EveryKth::new(100, Vec::new()).unwrap(),
    );
    let outcome = sim.run(&PaperTrajectory, x0(), &config, &mut rec).unwrap();
    assert!(outcome.is_completed(), "{:?}", outcome.stop);
    assert!(outcome.final_state.is_finite());
    (rec.0.finish(), rec.1.into_inner())
}

#[test]
fn paper_scenario_runs_with_every_controller() {
    let arm = UnderwaterTwoLink::paper();
    let hostdo = || Hostdo::new(arm, HostdoGains::paper());
    let results = [
        (
            "Controller 1 (SMC)",
            run(NoObserver::<2>::new(), Smc::paper(arm)),
        ),
        (
            "Controller 2 (NSM)",
            run(NoObserver::<2>::new(), Nsmc::paper(arm)),
        ),
        (
            "Controller 3 (NFTSM)",
            run(NoObserver::<2>::new(), Nftsmc::paper(arm)),
        ),
        (
            "Proposed (CNFT-ASTA + HOSTDO)",
            run(hostdo(), CnftAsta::<_, Nftsm, 2>::paper(arm)),
        ),
    ];
    for (name, (m, trace)) in &results {
        eprintln!(
            "{name}: IAE {:?} RMSE {:?} ECI {:?} int|e| {:?} max|e|(t≥5) {:?} TV {:?} reversals {:?} obs {:?}",
            m.iae.as_slice(),
            m.rmse.as_slice(),
            m.eci.as_slice(),
            m.integral_abs_error.as_slice(),
            m.max_abs_error_after_transient.map(|v| [v[0], v[1]]),
            m.torque_total_variation.as_slice(),
            m.torque_sign_reversals,
            m.observer_error_rms.map(|v| [v[0], v[1]]),
        );
        assert_eq!(m.samples, 2000);
        assert_eq!(trace.len(), 20);
        assert!(m.iae.iter().chain(m.eci.iter()).all(|v| v.is_finite()));
        // Every controller tracks (a loose wiring check, not the paper's numbers).
        assert!(
            m.max_abs_error_after_transient.unwrap().amax() < 0.05,
            "{name}"
        );
    }

    // The proposed loop: HOSTDO's Δ̂ reaches the controller and follows Δ_true; α and β are
    // recorded; the trace has the NOTES 24 header of the paper's scenario.
    let (m, trace) = &results[3].1;
    assert!(
        trace
            .iter()
            .all(|s| s.dhat.is_some() && s.telemetry.states.get("alpha").is_some())
    );
    assert!(m.observer_error_rms.unwrap().amax() < 0.1);
    let mut csv = Vec::new();
    write_trace_csv(&mut csv, trace).unwrap();
    let header = String::from_utf8(csv)
        .unwrap()
        .lines()
        .next()
        .unwrap()
        .to_owned();
    assert_eq!(
        header,
        "t,q1,q2,dq1,dq2,qd,e1,e2,u1,u2,s1,s2,dhat1,dhat2,dtrue1,dtrue2,al1,al2,be1,be2"
    );
    // The baselines have no Δ̂.
    assert!(
        results[..3]
            .iter()
            .all(|(_, (m, _))| m.observer_error_rms.is_none())
    );
}

/// A loop written outside the simulator, one `integrate_period` per sample in the order of
/// NOTES 21, gives the simulator's trajectory bit for bit (the contract of the Python package's
/// own-loop example).
#[test]
fn a_loop_over_integrate_period_is_the_simulator_bit_for_bit() {
    use tethys_controllers::ControlContext;
    use tethys_sim::{Trajectory, integrate_period};
    let arm = UnderwaterTwoLink::paper();
    let (ts, substeps) = (0.01, 10);
    let config = SimConfig::new(2.0, ts, substeps).unwrap();
    let make = || {
        (
            Hostdo::new(arm, HostdoGains::paper()),
            CnftAsta::<_, Nftsm, 2>::paper(arm),
        )
    };
    let (observer, controller) = make();
    let mut sim =
        ClosedLoop::new(arm, arm, observer, controller).with_disturbance(PaperDisturbance);
    let mut samples: Vec<Sample<2>> = Vec::new();
    sim.run(&PaperTrajectory, x0(), &config, &mut samples)
        .unwrap();

    let (mut observer, mut controller) = make();
    let mut x = x0();
    for (k, sample) in samples.iter().enumerate() {
        let t = k as f64 * ts;
        if k == 0 {
            observer.reset(&x);
        }
        let ctx = ControlContext {
            t,
            ts,
            state: x,
            reference: PaperTrajectory.sample(t),
            disturbance: observer.disturbance(),
        };
        let tau = controller.step(&ctx).unwrap();
        observer.update(&x, &tau, ts).unwrap();
        assert_eq!(sample.state, x, "state at k = {k}");
        assert_eq!(sample.tau, tau, "torque at k = {k}");
        x = integrate_period(&arm, &PaperDisturbance, t, &x, &tau, ts, substeps).unwrap();
    }
    assert_eq!(samples.len(), 200);
}
