//! Test fixtures: nominal models and the four paper controllers.

use tethys_controllers::{CnftAsta, Controller, Nftsmc, Nsmc, Smc};
use tethys_core::{Matrix, Vector};
use tethys_plant::{Dynamics, UnderwaterTwoLink};

/// The paper's arm, used as both plant and nominal model.
pub(crate) fn arm() -> UnderwaterTwoLink {
    UnderwaterTwoLink::paper()
}

/// `M0 q̈ = τ` with a constant symmetric positive definite `M0` and no bias.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ConstantMass(pub(crate) Matrix<2>);

impl ConstantMass {
    /// A coupled mass matrix, about the size of the paper arm's.
    pub(crate) fn coupled() -> Self {
        Self(Matrix::<2>::new(12.0, 4.0, 4.0, 3.4))
    }
}

impl Dynamics<2> for ConstantMass {
    fn mass_matrix(&self, _q: &Vector<2>) -> Matrix<2> {
        self.0
    }
    fn coriolis_matrix(&self, _q: &Vector<2>, _qd: &Vector<2>) -> Matrix<2> {
        Matrix::<2>::zeros()
    }
    fn gravity(&self, _q: &Vector<2>) -> Vector<2> {
        Vector::<2>::zeros()
    }
}

/// The four controllers of the paper with Table 1's parameters, Controller 1–3 and CNFT-ASTA.
pub(crate) fn paper_controllers<D>(model: D) -> [(&'static str, Box<dyn Controller<2>>); 4]
where
    D: Dynamics<2> + Clone + 'static,
{
    [
        ("SMC", Box::new(Smc::paper(model.clone()))),
        ("NSM", Box::new(Nsmc::paper(model.clone()))),
        ("NFTSM", Box::new(Nftsmc::paper(model.clone()))),
        ("CNFT-ASTA", Box::new(CnftAsta::paper(model))),
    ]
}

/// `q̈ = τ − g` with a constant torque `g` ("a weight"): unit masses, so that a torque limit
/// below `|g|` keeps a joint clipped whatever the error.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Weight(pub(crate) Vector<2>);

impl Dynamics<2> for Weight {
    fn mass_matrix(&self, _q: &Vector<2>) -> Matrix<2> {
        Matrix::<2>::identity()
    }
    fn coriolis_matrix(&self, _q: &Vector<2>, _qd: &Vector<2>) -> Matrix<2> {
        Matrix::<2>::zeros()
    }
    fn gravity(&self, _q: &Vector<2>) -> Vector<2> {
        self.0
    }
}
