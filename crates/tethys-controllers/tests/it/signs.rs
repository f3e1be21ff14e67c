//! Each reaching law pushes `s` towards zero: with no other terms (fresh integrals), the reaching
//! acceleration `a_re = −M0⁻¹ τ_re` has the sign of `s`, component by component.

use crate::models::arm;
use proptest::prelude::*;
use tethys_controllers::{
    AdaptiveSuperTwisting, CnftAsta, CnftAstaParams, ControlContext, Controller, Nftsmc, Nsmc, Smc,
};
use tethys_core::{JointState, Reference, Vector};
use tethys_plant::Dynamics;
use tethys_surfaces::Nftsm;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn reaching_torque_opposes_s(
        q in (-3.0f64..3.0, -3.0f64..3.0),
        e in (-1.0f64..1.0, -1.0f64..1.0),
        ed in (-1.0f64..1.0, -1.0f64..1.0),
        alpha0 in 0.01f64..5.0,
        k1 in prop_oneof![Just(0.0), 0.0f64..20.0],
    ) {
        let reference = Reference::hold(Vector::<2>::new(q.0, q.1));
        let ctx = ControlContext {
            t: 0.0,
            ts: 1e-3,
            state: JointState::new(reference.q + Vector::<2>::new(e.0, e.1), Vector::<2>::new(ed.0, ed.1)),
            reference,
            disturbance: None,
        };
        let model = arm();
        let params = CnftAstaParams { alpha0, k1, ..CnftAstaParams::paper() };
        let mut controllers: [(&str, Box<dyn Controller<2>>); 4] = [
            ("SMC", Box::new(Smc::paper(model))),
            ("NSM", Box::new(Nsmc::paper(model))),
            ("NFTSM", Box::new(Nftsmc::paper(model))),
            ("CNFT-ASTA", Box::new(CnftAsta::new(model, Nftsm::paper(), AdaptiveSuperTwisting::new(params).unwrap()))),
        ];
        let m0 = model.mass_matrix(&ctx.state.q);
        for (name, controller) in &mut controllers {
            controller.step(&ctx).unwrap();
            let tm = controller.telemetry();
            let a_re = -m0.cholesky().unwrap().solve(&tm.tau_re);
            for i in 0..2 {
                let (si, ai) = (tm.s[i], a_re[i]);
                prop_assert!(si * ai > 0.0 || (si == 0.0 && ai.abs() < 1e-12),
                    "{name}: s = {}, a_re = {a_re}", tm.s);
            }
            prop_assert!(tm.s.dot(&a_re) > 0.0 || tm.s == Vector::<2>::zeros());
        }
    }
}
