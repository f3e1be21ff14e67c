//! Tests of [`NoObserver`] and of the `&mut` blanket implementation.

use super::*;

fn x(a: f64, b: f64, c: f64, d: f64) -> JointState<2> {
    JointState::new(Vector::<2>::new(a, b), Vector::<2>::new(c, d))
}

#[test]
fn no_observer_returns_the_measured_state_and_no_disturbance() {
    let mut obs = NoObserver::<2>::default();
    assert_eq!(obs, NoObserver::new());
    assert_eq!(obs.estimate(), JointState::zeros());
    assert_eq!(obs.disturbance(), None);
    obs.reset(&x(0.1, 0.2, 0.3, 0.4));
    assert_eq!(obs.estimate(), x(0.1, 0.2, 0.3, 0.4));
    for (k, m) in [x(1.0, -2.0, 3.0, -4.0), x(-0.5, 0.25, 0.0, 1e-300)]
        .iter()
        .enumerate()
    {
        obs.update(m, &Vector::<2>::new(5.0, 6.0), 1e-3 * (k + 1) as f64)
            .unwrap();
        assert_eq!(obs.estimate(), *m);
        assert_eq!(obs.disturbance(), None);
    }
}

#[test]
fn a_mutable_reference_is_an_observer_too() {
    fn drive<O: Observer<2>>(mut o: O, m: &JointState<2>) -> JointState<2> {
        o.reset(&JointState::zeros());
        o.update(m, &Vector::<2>::zeros(), 1e-3).unwrap();
        assert_eq!(o.disturbance(), None);
        o.estimate()
    }
    let mut obs = NoObserver::<2>::new();
    let m = x(0.7, 0.8, 0.9, 1.0);
    assert_eq!(drive(&mut obs, &m), m);
    assert_eq!(obs.estimate(), m);
    let dynamic: &mut dyn Observer<2> = &mut obs;
    dynamic.reset(&JointState::zeros());
    assert_eq!(dynamic.estimate(), JointState::zeros());
}
