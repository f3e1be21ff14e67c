//! Tests of [`NoObserver`] and of the `&mut T` and `Box<T>` pass-through implementations.

use super::*;

fn x(a: f64, b: f64, c: f64, d: f64) -> JointState<2> {
    JointState::new(Vector::<2>::new(a, b), Vector::<2>::new(c, d))
}

#[test]
fn no_observer_has_no_disturbance() {
    let mut obs = NoObserver::<2>::new();
    assert_eq!(obs.disturbance(), None);
    obs.reset(&x(0.1, 0.2, 0.3, 0.4));
    obs.update(&x(1.0, -2.0, 3.0, -4.0), &Vector::<2>::new(5.0, 6.0), 1e-3)
        .unwrap();
    assert_eq!(obs.disturbance(), None);
}

/// Reports as `Δ̂` the sum `q + τ + ts` of the latest update, and `reset`'s `q̇` after a reset,
/// so that each forwarded call leaves a trace.
struct Echo(Vector<2>);

impl Observer<2> for Echo {
    fn reset(&mut self, x0: &JointState<2>) {
        self.0 = x0.qd;
    }
    fn update(&mut self, measured: &JointState<2>, tau: &Vector<2>, ts: f64) -> Result<(), Error> {
        if ts <= 0.0 {
            return Err(Error::InvalidParameter {
                name: "ts",
                value: ts,
                reason: "must be positive",
            });
        }
        self.0 = measured.q + tau + Vector::<2>::repeat(ts);
        Ok(())
    }
    fn disturbance(&self) -> Option<Vector<2>> {
        Some(self.0)
    }
}

/// Drives any observer through reset, an update, and an update with `ts = 0`, which [`Echo`]
/// refuses (and [`NoObserver`], with nothing to advance, accepts).
fn drive(mut o: impl Observer<2>) -> [Option<Vector<2>>; 3] {
    o.reset(&x(0.0, 0.0, 0.5, -0.5));
    let after_reset = o.disturbance();
    o.update(&x(1.0, 2.0, 0.0, 0.0), &Vector::<2>::new(0.25, 0.5), 0.125)
        .unwrap();
    let after_update = o.disturbance();
    let _ = o.update(&x(0.0, 0.0, 0.0, 0.0), &Vector::zeros(), 0.0);
    [after_reset, after_update, o.disturbance()]
}

#[test]
fn references_and_boxes_forward_every_call() {
    let expected = [
        Some(Vector::<2>::new(0.5, -0.5)),
        Some(Vector::<2>::new(1.375, 2.625)),
        Some(Vector::<2>::new(1.375, 2.625)),
    ];
    assert_eq!(drive(Echo(Vector::zeros())), expected);
    let mut echo = Echo(Vector::zeros());
    assert_eq!(drive(&mut echo), expected);
    assert_eq!(echo.disturbance(), expected[2]);
    let dynamic: &mut dyn Observer<2> = &mut echo;
    assert_eq!(drive(dynamic), expected);
    let boxed: Box<dyn Observer<2>> = Box::new(Echo(Vector::zeros()));
    assert_eq!(drive(boxed), expected);
    assert_eq!(drive(Box::new(NoObserver::<2>::new())), [None; 3]);
}
