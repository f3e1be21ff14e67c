//! Shared test cases: the three surfaces with random valid parameters, and a strategy of error
//! components that mixes special values (exact zeros, ±1e-300, ±1e6) with random ones.

use proptest::prelude::*;
use tethys_core::{Vector, sig, sig_vec};
use tethys_surfaces::{Exponent, Linear, Nftsm, Nsm, SlidingSurface};

/// One of the three surfaces.
#[derive(Clone, Copy, Debug)]
pub(crate) enum SurfaceCase {
    Linear(Linear),
    Nsm(Nsm),
    Nftsm(Nftsm),
}

impl SurfaceCase {
    pub(crate) fn surface(&self) -> &dyn SlidingSurface<2> {
        match self {
            Self::Linear(s) => s,
            Self::Nsm(s) => s,
            Self::Nftsm(s) => s,
        }
    }

    /// The velocity error that puts `(e, ė)` on the surface, `s(e, ė) = 0`.
    pub(crate) fn on_surface_velocity(&self, e: &Vector<2>) -> Vector<2> {
        match self {
            Self::Linear(s) => -s.sigma0() * e,
            Self::Nsm(s) => sig_vec(&(-e / s.sigma()), 1.0 / s.exponent().ratio()),
            Self::Nftsm(s) => {
                let pos = e.map(|x| x + s.sigma1() * sig(x, s.phi()));
                sig_vec(&(-pos / s.sigma2()), 1.0 / s.exponent().ratio())
            }
        }
    }

    /// The three paper surfaces.
    pub(crate) fn paper() -> [Self; 3] {
        [
            Self::Linear(Linear::paper()),
            Self::Nsm(Nsm::paper()),
            Self::Nftsm(Nftsm::paper()),
        ]
    }
}

/// Any of the three surfaces, with valid random parameters.
pub(crate) fn any_surface() -> impl Strategy<Value = SurfaceCase> {
    let sigma = 0.1f64..10.0;
    let ratio = 1.01f64..1.99;
    prop_oneof![
        sigma
            .clone()
            .prop_map(|s| SurfaceCase::Linear(Linear::new(s).unwrap())),
        (sigma.clone(), ratio.clone()).prop_map(|(s, r)| {
            SurfaceCase::Nsm(Nsm::new(s, Exponent::from_ratio(r).unwrap()).unwrap())
        }),
        (sigma.clone(), sigma, ratio, 0.001f64..2.0).prop_map(|(s1, s2, r, dphi)| {
            let exponent = Exponent::from_ratio(r).unwrap();
            SurfaceCase::Nftsm(Nftsm::new(s1, s2, r + dphi, exponent).unwrap())
        }),
        Just(SurfaceCase::Nftsm(Nftsm::paper())),
    ]
}

/// A component that is often a special value: ±0, ±1e-300, the smallest normal and subnormal
/// numbers, ±1e6, or a random value of moderate or large size.
pub(crate) fn component() -> impl Strategy<Value = f64> {
    prop_oneof![
        prop::sample::select(vec![
            0.0,
            -0.0,
            1e-300,
            -1e-300,
            f64::MIN_POSITIVE,
            5e-324,
            -5e-324,
            1e6,
            -1e6,
        ]),
        -10.0f64..10.0,
        -1e6f64..1e6,
    ]
}

/// A 2-vector of [`component`]s.
pub(crate) fn vector() -> impl Strategy<Value = Vector<2>> {
    (component(), component()).prop_map(|(a, b)| Vector::<2>::new(a, b))
}

/// `true` if every component is finite.
pub(crate) fn finite(v: &Vector<2>) -> bool {
    v.iter().all(|x| x.is_finite())
}
