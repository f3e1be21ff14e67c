//! [`PerJoint`]: joint `i` follows its own surface exactly, and equal surfaces change nothing.

use crate::cases::{SurfaceCase, any_surface, vector};
use proptest::prelude::*;
use tethys_core::{TrackingError, Vector};
use tethys_surfaces::{PerJoint, SlidingSurface, SurfaceValue};

/// A surface case as a boxed one-joint surface.
struct Case(SurfaceCase);

impl SlidingSurface<1> for Case {
    fn value(&self, err: &TrackingError<1>) -> Vector<1> {
        surface1(&self.0).value(err)
    }
    fn gain(&self, err: &TrackingError<1>) -> Vector<1> {
        surface1(&self.0).gain(err)
    }
    fn equivalent_acceleration(&self, err: &TrackingError<1>) -> Vector<1> {
        surface1(&self.0).equivalent_acceleration(err)
    }
    fn evaluate(&self, err: &TrackingError<1>) -> SurfaceValue<1> {
        surface1(&self.0).evaluate(err)
    }
}

fn surface1(case: &SurfaceCase) -> &dyn SlidingSurface<1> {
    match case {
        SurfaceCase::Linear(s) => s,
        SurfaceCase::Nsm(s) => s,
        SurfaceCase::Nftsm(s) => s,
    }
}

fn same_bits(a: &Vector<2>, b: &Vector<2>) -> bool {
    a.iter()
        .zip(b.iter())
        .all(|(x, y)| x.to_bits() == y.to_bits())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// Two equal surfaces per joint are the one surface on both joints, to the bit.
    #[test]
    fn equal_surfaces_are_the_shared_surface(case in any_surface(), e in vector(), ed in vector()) {
        let err = TrackingError::new(e, ed);
        let shared = case.surface().evaluate(&err);
        let per_joint = PerJoint::new([Case(case), Case(case)]);
        let v = per_joint.evaluate(&err);
        prop_assert!(same_bits(&v.s, &shared.s), "s {} vs {}", v.s, shared.s);
        prop_assert!(same_bits(&v.gain, &shared.gain));
        prop_assert!(same_bits(&v.equivalent_acceleration, &shared.equivalent_acceleration));
        prop_assert!(same_bits(&per_joint.value(&err), &shared.s));
        prop_assert!(same_bits(&per_joint.gain(&err), &shared.gain));
        prop_assert!(same_bits(&per_joint.equivalent_acceleration(&err), &shared.equivalent_acceleration));
    }

    /// With two different surfaces, joint `i` is surface `i` on `(e_i, ė_i)`: the other joint's
    /// error does not reach it.
    #[test]
    fn each_joint_follows_its_own_surface(
        a in any_surface(),
        b in any_surface(),
        e in vector(),
        ed in vector(),
    ) {
        let err = TrackingError::new(e, ed);
        let v = PerJoint::new([Case(a), Case(b)]).evaluate(&err);
        for (i, case) in [a, b].iter().enumerate() {
            let alone = TrackingError::new(Vector::<1>::new(e[i]), Vector::<1>::new(ed[i]));
            let expected = surface1(case).evaluate(&alone);
            prop_assert_eq!(v.s[i].to_bits(), expected.s[0].to_bits());
            prop_assert_eq!(v.gain[i].to_bits(), expected.gain[0].to_bits());
            prop_assert_eq!(
                v.equivalent_acceleration[i].to_bits(),
                expected.equivalent_acceleration[0].to_bits()
            );
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// `&T` and `Box<T>` (also `Box<dyn SlidingSurface<N>>`) forward every method, to the bit.
    #[test]
    fn references_and_boxes_forward_every_method(case in any_surface(), e in vector(), ed in vector()) {
        fn all(s: impl SlidingSurface<2>, err: &TrackingError<2>) -> [Vector<2>; 6] {
            let v = s.evaluate(err);
            [s.value(err), s.gain(err), s.equivalent_acceleration(err), v.s, v.gain, v.equivalent_acceleration]
        }
        let err = TrackingError::new(e, ed);
        let (direct, boxed) = match case {
            SurfaceCase::Linear(s) => (all(s, &err), all(Box::new(s), &err)),
            SurfaceCase::Nsm(s) => (all(s, &err), all(Box::new(s), &err)),
            SurfaceCase::Nftsm(s) => (all(s, &err), all(Box::new(s), &err)),
        };
        let dynamic: Box<dyn SlidingSurface<2> + '_> = Box::new(case.surface());
        for (a, b) in [boxed, all(case.surface(), &err), all(dynamic, &err)].iter().flatten().zip(direct.iter().cycle()) {
            prop_assert!(same_bits(a, b), "{a} vs {b}");
        }
    }
}
