//! The order within a sample period (NOTES 21), the counter-based sample times and the RK4
//! stage times of τ_edis (NOTES 20), pinned with logging mocks.

use crate::mocks::Arm2;
use std::cell::RefCell;
use std::rc::Rc;
use tethys_controllers::{ControlContext, Controller, Error as ControlError};
use tethys_core::{JointState, Matrix, Vector};
use tethys_observers::{Error as ObserverError, Observer};
use tethys_plant::Dynamics;
use tethys_sim::{ClosedLoop, Disturbance, PaperTrajectory, Sample, Sensor, SimConfig};

#[derive(Clone, Debug, PartialEq)]
enum Event {
    SensorReset,
    ControllerReset,
    ObserverReset(JointState<2>),
    Measure(u64, JointState<2>),
    Step {
        t: f64,
        dhat: Option<Vector<2>>,
        state: JointState<2>,
    },
    Update {
        measured: JointState<2>,
        tau: Vector<2>,
    },
    Disturbance {
        t: f64,
        x: JointState<2>,
    },
    Plant {
        tau: Vector<2>,
    },
    Nominal {
        tau: Vector<2>,
    },
}

type Log = Rc<RefCell<Vec<Event>>>;

struct LogSensor(Log);
impl Sensor<2> for LogSensor {
    fn measure(&mut self, k: u64, x: &JointState<2>) -> JointState<2> {
        // A deterministic offset, so that "measured" and "true" differ.
        let y = JointState::new(x.q + Vector::<2>::from_element(1e-3), x.qd);
        self.0.borrow_mut().push(Event::Measure(k, y));
        y
    }
    fn reset(&mut self) {
        self.0.borrow_mut().push(Event::SensorReset);
    }
}

/// τ_k = (k + 1, −(k + 1)) · 0.1, and a record of what the controller saw.
struct LogController(Log, u64);
impl Controller<2> for LogController {
    fn step(&mut self, ctx: &ControlContext<2>) -> Result<Vector<2>, ControlError> {
        self.0.borrow_mut().push(Event::Step {
            t: ctx.t,
            dhat: ctx.disturbance,
            state: ctx.state,
        });
        self.1 += 1;
        let v = 0.1 * self.1 as f64;
        Ok(Vector::<2>::new(v, -v))
    }
    fn reset(&mut self) {
        self.1 = 0;
        self.0.borrow_mut().push(Event::ControllerReset);
    }
}

/// Δ̂ = (number of updates so far) on both joints.
struct LogObserver(Log, f64);
impl Observer<2> for LogObserver {
    fn reset(&mut self, x0: &JointState<2>) {
        self.1 = 0.0;
        self.0.borrow_mut().push(Event::ObserverReset(*x0));
    }
    fn update(
        &mut self,
        measured: &JointState<2>,
        tau: &Vector<2>,
        _ts: f64,
    ) -> Result<(), ObserverError> {
        self.0.borrow_mut().push(Event::Update {
            measured: *measured,
            tau: *tau,
        });
        self.1 += 1.0;
        Ok(())
    }
    fn disturbance(&self) -> Option<Vector<2>> {
        Some(Vector::<2>::from_element(self.1))
    }
}

const TAU_EXT: f64 = 0.25;

struct LogDisturbance(Log);
impl Disturbance<2> for LogDisturbance {
    fn torque(&self, t: f64, x: &JointState<2>) -> Vector<2> {
        self.0.borrow_mut().push(Event::Disturbance { t, x: *x });
        Vector::<2>::from_element(TAU_EXT)
    }
}

/// Arm2, logging the torque of every forward-dynamics call (true plant or nominal model).
struct LogPlant(Log, bool);
impl Dynamics<2> for LogPlant {
    fn mass_matrix(&self, q: &Vector<2>) -> Matrix<2> {
        Arm2::new().mass_matrix(q)
    }
    fn coriolis_matrix(&self, q: &Vector<2>, qd: &Vector<2>) -> Matrix<2> {
        Arm2::new().coriolis_matrix(q, qd)
    }
    fn gravity(&self, q: &Vector<2>) -> Vector<2> {
        Arm2::new().gravity(q)
    }
    fn hydrodynamics(&self, q: &Vector<2>, qd: &Vector<2>) -> Vector<2> {
        Arm2::new().hydrodynamics(q, qd)
    }
    fn forward_dynamics(
        &self,
        q: &Vector<2>,
        qd: &Vector<2>,
        tau: &Vector<2>,
    ) -> Result<Vector<2>, tethys_plant::Error> {
        let event = if self.1 {
            Event::Nominal { tau: *tau }
        } else {
            Event::Plant { tau: *tau }
        };
        self.0.borrow_mut().push(event);
        Arm2::new().forward_dynamics(q, qd, tau)
    }
}

#[test]
fn the_order_within_a_period_and_the_sample_and_stage_times() {
    let log: Log = Rc::default();
    let ts = 0.01;
    let substeps = 3_u32;
    let config = SimConfig::new(0.1, ts, substeps).unwrap();
    let h = config.h();
    let mut sim = ClosedLoop::new(
        LogPlant(log.clone(), false),
        LogPlant(log.clone(), true),
        LogObserver(log.clone(), 0.0),
        LogController(log.clone(), 0),
    )
    .with_disturbance(LogDisturbance(log.clone()))
    .with_sensor(LogSensor(log.clone()));
    let x0 = JointState::new(Vector::<2>::new(0.15, 0.15), Vector::zeros());
    let mut trace: Vec<Sample<2>> = Vec::new();
    let outcome = sim.run(&PaperTrajectory, x0, &config, &mut trace).unwrap();
    assert!(outcome.is_completed());
    assert_eq!(trace.len(), 10);

    let events = log.borrow().clone();
    // Resets: sensor and controller first; the observer is reset with the first measurement.
    assert_eq!(events[0], Event::SensorReset);
    assert_eq!(events[1], Event::ControllerReset);
    let Event::Measure(0, y0) = events[2] else {
        panic!("{:?}", events[2])
    };
    assert_eq!(events[3], Event::ObserverReset(y0));
    let mut rest = events[4..].iter();

    let per_stage_calls = 4 * substeps as usize;
    for (k, s) in trace.iter().enumerate() {
        let k64 = k as u64;
        // t_k from the counter, bit for bit.
        let t_k = k as f64 * ts;
        assert_eq!(s.t.to_bits(), t_k.to_bits());
        assert_eq!(s.k, k64);

        // (1) measure (k = 0 was taken above).
        let y = if k == 0 {
            y0
        } else {
            match rest.next() {
                Some(Event::Measure(kk, y)) if *kk == k64 => *y,
                other => panic!("k = {k}: expected the measurement, got {other:?}"),
            }
        };
        assert_eq!(s.measured, y);
        assert_eq!(y.q, s.state.q + Vector::<2>::from_element(1e-3));

        // (2) the controller sees t_k, y_k and the Δ̂ from before the observer's update at k.
        match rest.next() {
            Some(Event::Step { t, dhat, state }) => {
                assert_eq!(t.to_bits(), t_k.to_bits());
                assert_eq!(*dhat, Some(Vector::<2>::from_element(k as f64)));
                assert_eq!(*state, y);
            }
            other => panic!("k = {k}: expected the controller step, got {other:?}"),
        }
        let v = 0.1 * (k + 1) as f64;
        let tau_k = Vector::<2>::new(v, -v);
        assert_eq!(s.tau, tau_k);
        assert_eq!(s.dhat, Some(Vector::<2>::from_element(k as f64)));

        // (3) the observer advances with y_k and τ_k.
        assert_eq!(
            rest.next(),
            Some(&Event::Update {
                measured: y,
                tau: tau_k
            })
        );

        // The record of Δ_true: τ_edis at (t_k, x_k), the true plant with τ_k + τ_edis, the
        // nominal model with τ_k.
        let held = tau_k + Vector::<2>::from_element(TAU_EXT);
        assert_eq!(
            rest.next(),
            Some(&Event::Disturbance { t: t_k, x: s.state })
        );
        assert_eq!(rest.next(), Some(&Event::Plant { tau: held }));
        assert_eq!(rest.next(), Some(&Event::Nominal { tau: tau_k }));

        // (4) RK4 over the period: τ_k held in every stage; τ_edis at the stage times.
        // The first stage of the first substep is the evaluation above.
        let mut times = Vec::new();
        for _ in 1..per_stage_calls {
            match rest.next() {
                Some(Event::Disturbance { t, .. }) => times.push(*t),
                other => panic!("k = {k}: expected a stage disturbance, got {other:?}"),
            }
            assert_eq!(rest.next(), Some(&Event::Plant { tau: held }), "k = {k}");
        }
        let mut expected = Vec::new();
        for j in 0..substeps {
            let t_s = t_k + f64::from(j) * h;
            if j > 0 {
                expected.push(t_s);
            }
            expected.extend([t_s + 0.5 * h, t_s + 0.5 * h, t_s + h]);
        }
        let bits = |v: &[f64]| v.iter().map(|t| t.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&times), bits(&expected), "k = {k}");
        assert!(times.iter().all(|t| *t >= t_k && *t <= t_k + ts + 1e-15));
        assert_eq!(s.tau_ext, Vector::<2>::from_element(TAU_EXT));
    }
    assert_eq!(rest.next(), None);
    assert_eq!(outcome.final_time.to_bits(), (10.0 * ts).to_bits());
}
