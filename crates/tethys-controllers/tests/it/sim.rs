//! A minimal closed loop for the tests (NOTES 20–21): the controller is a zero-order hold at
//! `t_k = k·Ts`; the plant is classical RK4 with `h = Ts/10` and the torque held. No disturbance,
//! no observer.

use tethys_controllers::{ControlContext, Controller, Telemetry};
use tethys_core::{JointState, Reference, Vector};
use tethys_plant::Dynamics;

/// One sample of a run.
pub(crate) struct Sample {
    pub(crate) t: f64,
    pub(crate) telemetry: Telemetry<2>,
}

/// One RK4 step of `h` from `x` under the torque `tau`.
fn rk4<D: Dynamics<2>>(plant: &D, x: &JointState<2>, tau: &Vector<2>, h: f64) -> JointState<2> {
    let f = |q: &Vector<2>, qd: &Vector<2>| -> (Vector<2>, Vector<2>) {
        (
            *qd,
            plant
                .forward_dynamics(q, qd, tau)
                .expect("M(q) is positive definite"),
        )
    };
    let (k1q, k1v) = f(&x.q, &x.qd);
    let (k2q, k2v) = f(&(x.q + 0.5 * h * k1q), &(x.qd + 0.5 * h * k1v));
    let (k3q, k3v) = f(&(x.q + 0.5 * h * k2q), &(x.qd + 0.5 * h * k2v));
    let (k4q, k4v) = f(&(x.q + h * k3q), &(x.qd + h * k3v));
    JointState::new(
        x.q + h / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q),
        x.qd + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v),
    )
}

/// Runs `steps` controller periods of `ts` from `x0`, following `reference`.
pub(crate) fn run<D: Dynamics<2>>(
    plant: &D,
    controller: &mut dyn Controller<2>,
    x0: JointState<2>,
    reference: impl Fn(f64) -> Reference<2>,
    ts: f64,
    steps: usize,
) -> Vec<Sample> {
    let substeps = 10;
    let h = ts / f64::from(substeps);
    let mut x = x0;
    let mut samples = Vec::with_capacity(steps);
    for k in 0..steps {
        let t = k as f64 * ts;
        let ctx = ControlContext {
            t,
            ts,
            state: x,
            reference: reference(t),
            disturbance: None,
        };
        let tau = controller.step(&ctx).expect("finite input gives a torque");
        samples.push(Sample {
            t,
            telemetry: controller.telemetry(),
        });
        for _ in 0..substeps {
            x = rk4(plant, &x, &tau, h);
        }
    }
    samples
}
