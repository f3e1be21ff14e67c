//! The reuse of a state-independent disturbance's torque at equal stage times
//! (`Disturbance::is_state_independent`): fewer evaluations, bit-identical trajectories.

use std::cell::Cell;
use tethys_controllers::{Controller, Smc};
use tethys_core::{JointState, Vector};
use tethys_observers::{Hostdo, HostdoGains};
use tethys_plant::UnderwaterTwoLink;
use tethys_sim::{
    ClosedLoop, Disturbance, PaperDisturbance, PaperTrajectory, SimConfig, TraceHash,
};

/// The paper's disturbance, counting its evaluations, declared state-independent or not.
struct Counted {
    calls: Cell<u64>,
    state_independent: bool,
}

impl Disturbance<2> for Counted {
    fn torque(&self, t: f64, x: &JointState<2>) -> Vector<2> {
        self.calls.set(self.calls.get() + 1);
        PaperDisturbance.torque(t, x)
    }
    fn is_state_independent(&self) -> bool {
        self.state_independent
    }
}

/// The trace hash and the number of disturbance evaluations of a 200-sample paper run.
fn run(state_independent: bool) -> (u64, u64) {
    let arm = UnderwaterTwoLink::paper();
    let disturbance = Counted {
        calls: Cell::new(0),
        state_independent,
    };
    let controller: Smc<UnderwaterTwoLink, 2> = Smc::paper(arm);
    let mut sim = ClosedLoop::new(arm, arm, Hostdo::new(arm, HostdoGains::paper()), controller)
        .with_disturbance(&disturbance);
    let config = SimConfig::new(0.2, 1e-3, 10).unwrap();
    let x0 = JointState::new(Vector::<2>::new(0.15, -0.1), Vector::zeros());
    let mut hash = TraceHash::new();
    let outcome = sim.run(&PaperTrajectory, x0, &config, &mut hash).unwrap();
    assert!(outcome.is_completed());
    assert!(sim.controller().telemetry().s.iter().all(|s| s.is_finite()));
    assert_eq!(hash.samples(), 200);
    (hash.value(), disturbance.calls.get())
}

#[test]
fn a_state_independent_disturbance_is_evaluated_once_per_stage_time_with_the_same_trajectory() {
    let (hash_every_stage, calls_every_stage) = run(false);
    let (hash_reused, calls_reused) = run(true);
    // Every stage: per period, t_k once, then 3 stages of the first substep and 4 of the 9 others.
    assert_eq!(calls_every_stage, 200 * (1 + 3 + 9 * 4));
    // Reused: at most one call per distinct stage time (t_s, t_s + h/2 and t_s + h per substep,
    // where t_s usually equals the previous substep's t_s + h), at least one per midpoint and end.
    assert!(calls_reused <= 200 * (1 + 10 * 2 + 9), "{calls_reused}");
    assert!(calls_reused >= 200 * 20, "{calls_reused}");
    assert_eq!(hash_reused, hash_every_stage);
}
