//! One source for every default: a scenario that gives only the required keys builds exactly
//! the components' own defaults (`paper()`, `Default`), field by field and bit for bit, and the
//! reproduction scenario uses the same values.

use tethys_controllers::{
    AdaptiveSuperTwisting, CnftAstaParams, ExponentialReaching, ReachingLaw, ReachingParams,
};
use tethys_core::Vector;
use tethys_observers::{DisturbanceOutput, HostdoGains};
use tethys_plant::chain::Environment;
use tethys_plant::{Dynamics, TwoLinkParams, UnderwaterTwoLink};
use tethys_scenario::{
    ControlLaw, ControllerKind, ExponentSpec, JointValues, ObserverSpec, PlantModel, Scenario,
    SurfaceSpec, TimingSpec, UrdfSpec, inspect,
};
use tethys_surfaces::{Exponent, Linear, Nftsm, Nsm};

/// Only the required keys: the timing's horizon and period, a reference and one controller of
/// each kind.
const MINIMAL: &str = r#"
[timing]
t_end = 1.0
ts = 0.01

[reference]
kind = "paper"

[[controllers]]
kind = "smc"

[[controllers]]
kind = "nsm"

[[controllers]]
kind = "nftsm"

[[controllers]]
kind = "cnft-asta"
"#;

fn minimal() -> Scenario {
    Scenario::from_toml_str(MINIMAL).unwrap()
}

/// `a` and `b` have the same bits, or the test fails naming `what`.
#[track_caller]
fn same(what: &str, a: f64, b: f64) {
    assert_eq!(
        a.to_bits(),
        b.to_bits(),
        "the scenario's default of {what} is {a}, the component's is {b}"
    );
}

/// A per-joint value given as one number (broadcast), with the bits of `b`.
#[track_caller]
fn same_joints(what: &str, a: JointValues, b: f64) {
    assert!(
        a.is_broadcast(),
        "the default of {what} should be one number for every joint"
    );
    same(what, a.get(0), b);
}

#[track_caller]
fn same_exponent(what: &str, a: ExponentSpec, b: Exponent) {
    let built = match a {
        ExponentSpec::Odd { l, p } => Exponent::from_odd(l, p).unwrap(),
        ExponentSpec::Ratio(r) => Exponent::from_ratio(r).unwrap(),
    };
    same(what, built.ratio(), b.ratio());
    assert_eq!(built.odd_pair(), b.odd_pair(), "{what}: odd pair");
}

fn same_two_link(what: &str, a: &TwoLinkParams, b: &TwoLinkParams) {
    let fields = |p: &TwoLinkParams| {
        [
            ("m1", p.m1),
            ("m2", p.m2),
            ("l1", p.l1),
            ("l2", p.l2),
            ("d1", p.d1),
            ("d2", p.d2),
            ("rho_fluid", p.rho_fluid),
            ("rho_arm", p.rho_arm),
            ("drag_coeff", p.drag_coeff),
            ("g", p.g),
        ]
    };
    for ((name, x), (_, y)) in fields(a).into_iter().zip(fields(b)) {
        same(&format!("{what}.{name}"), x, y);
    }
}

#[test]
fn the_plant_and_the_nominal_model_default_to_table_1() {
    let s = minimal();
    assert_eq!(s.plant.model, PlantModel::Underwater);
    same_two_link("plant", &s.plant.arm, &TwoLinkParams::paper());
    let (model, nominal) = s.nominal.resolve(&s.plant);
    assert_eq!(model, PlantModel::Underwater);
    same_two_link("nominal", &nominal, &TwoLinkParams::paper());

    // The plant the runner builds is the paper's arm, to the bit.
    let paper = UnderwaterTwoLink::paper();
    for (q, qd) in [([0.15, 0.15], [0.0, 0.0]), ([-1.2, 0.7], [0.4, -2.0])] {
        let (q, qd) = (Vector::<2>::from(q), Vector::<2>::from(qd));
        for nominal in [false, true] {
            let t = inspect::<2>(&s, nominal, &q, &qd).unwrap();
            let m = paper.mass_matrix(&q);
            let h = paper.bias(&q, &qd);
            for (x, y) in t.mass_matrix.iter().zip(m.iter()) {
                same("the built plant's M(q)", *x, *y);
            }
            for (x, y) in t.bias.iter().zip(h.iter()) {
                same("the built plant's bias h(q, q̇)", *x, *y);
            }
        }
    }
}

#[test]
fn the_observer_defaults_to_the_hostdo_of_table_1() {
    let ObserverSpec::Hostdo(h) = minimal().observer else {
        panic!("the default observer is the HOSTDO");
    };
    let g = HostdoGains::paper();
    same_joints("observer.zeta1", h.zeta1, g.zeta1());
    same_joints("observer.zeta2", h.zeta2, g.zeta2());
    same_joints("observer.zeta3", h.zeta3, g.zeta3());
    same_joints("observer.zeta4", h.zeta4, g.zeta4());
    assert_eq!(h.output, DisturbanceOutput::default());
    // Built from the scenario's values, the gains equal the component's.
    let built = HostdoGains::new(
        h.zeta1.get(0),
        h.zeta2.get(0),
        h.zeta3.get(0),
        h.zeta4.get(0),
    )
    .unwrap();
    assert_eq!(built, g);
}

#[test]
fn the_controllers_default_to_their_laws_and_surfaces_of_table_1() {
    let s = minimal();
    let reaching = ReachingParams::paper();
    for c in &s.controllers {
        let kind = c.kind();
        let what = kind.as_str();
        // Whether to compensate is the reaching law's own default.
        let law_default = match kind {
            ControllerKind::CnftAsta => ReachingLaw::<2>::compensates_disturbance_by_default(
                &AdaptiveSuperTwisting::<2>::paper(),
            ),
            _ => {
                ReachingLaw::<2>::compensates_disturbance_by_default(&ExponentialReaching::paper())
            }
        };
        assert_eq!(c.compensate, law_default, "{what}.compensate");
        assert_eq!(c.torque_limit, None, "{what}.torque_limit");
        let check_reaching = |r: &tethys_scenario::ReachingSpec| {
            same_joints(&format!("{what}.k"), r.k, reaching.k);
            same_joints(&format!("{what}.gamma"), r.gamma, reaching.gamma);
            same_joints(&format!("{what}.eta"), r.eta, reaching.eta);
        };
        match &c.law {
            ControlLaw::Smc {
                reaching: r,
                surface,
            } => {
                check_reaching(r);
                same_joints(
                    "smc.surface.sigma0",
                    surface.sigma0,
                    Linear::paper().sigma0(),
                );
            }
            ControlLaw::Nsm {
                reaching: r,
                surface,
            } => {
                check_reaching(r);
                let n = Nsm::paper();
                same_joints("nsm.surface.sigma", surface.sigma, n.sigma());
                same_exponent("nsm.surface exponent", surface.exponent, n.exponent());
            }
            ControlLaw::Nftsm {
                reaching: r,
                surface,
            } => {
                check_reaching(r);
                check_nftsm("nftsm.surface", surface);
            }
            ControlLaw::CnftAsta { params: a, surface } => {
                let p = CnftAstaParams::paper();
                same_joints("cnft-asta.k1", a.k1, p.k1);
                same_joints("cnft-asta.k2", a.k2, p.k2);
                same("cnft-asta.omega1", a.omega1, p.omega1);
                same("cnft-asta.phi1", a.phi1, p.phi1);
                same("cnft-asta.alpha_m", a.alpha_m, p.alpha_m);
                same("cnft-asta.r0", a.r0, p.r0);
                same("cnft-asta.rho0", a.rho0, p.rho0);
                same("cnft-asta.kappa", a.kappa, p.kappa);
                same_joints("cnft-asta.alpha0", a.alpha0, p.alpha0);
                same_joints("cnft-asta.beta0", a.beta0, p.beta0);
                assert_eq!(a.adaptation, p.adaptation);
                assert_eq!(a.beta_placement, p.beta_placement);
                let SurfaceSpec::Nftsm(f) = surface else {
                    panic!("CNFT-ASTA runs on the NFTSM surface by default");
                };
                check_nftsm("cnft-asta.surface", f);
            }
        }
    }
}

fn check_nftsm(what: &str, s: &tethys_scenario::NftsmSurfaceSpec) {
    let n = Nftsm::paper();
    same_joints(&format!("{what}.sigma1"), s.sigma1, n.sigma1());
    same_joints(&format!("{what}.sigma2"), s.sigma2, n.sigma2());
    same_joints(&format!("{what}.phi"), s.phi, n.phi());
    same_exponent(&format!("{what} exponent"), s.exponent, n.exponent());
    // Built from the scenario's values, the surface equals the component's.
    let ExponentSpec::Odd { l, p } = s.exponent else {
        panic!("{what}: the default exponent is l/p = 9/7 as odd integers");
    };
    let built = Nftsm::new(
        s.sigma1.get(0),
        s.sigma2.get(0),
        s.phi.get(0),
        Exponent::from_odd(l, p).unwrap(),
    )
    .unwrap();
    assert_eq!(built, n, "{what}");
}

#[test]
fn the_timing_defaults_to_h_equal_to_ts_over_ten() {
    let s = minimal();
    assert_eq!(s.timing.substeps, TimingSpec::DEFAULT_SUBSTEPS);
    assert_eq!(TimingSpec::DEFAULT_SUBSTEPS, 10, "NOTES 20: h = Ts/10");
    assert_eq!(
        Scenario::paper().timing.substeps,
        TimingSpec::DEFAULT_SUBSTEPS
    );
}

/// The reproduction scenario uses the very same component defaults.
#[test]
fn the_paper_scenario_has_the_minimal_scenarios_components() {
    let s = minimal();
    let paper = Scenario::paper();
    assert_eq!(paper.plant, s.plant);
    assert_eq!(paper.nominal, s.nominal);
    assert_eq!(paper.observer, s.observer);
    assert_eq!(paper.controllers, s.controllers);
    assert_eq!(paper.metrics, s.metrics);
}

#[test]
fn a_urdf_plant_defaults_to_the_chains_environment() {
    let fixtures = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures");
    let text =
        format!("[plant]\nmodel = \"urdf\"\nurdf = \"arm3.urdf\"\ntip_link = \"tool0\"\n{MINIMAL}");
    let s = Scenario::from_toml_str_in(&text, &fixtures).unwrap();
    let u = s.plant.urdf.as_ref().unwrap();
    let env = Environment::air();
    for (i, (g, c)) in u.gravity.iter().zip(&u.current).enumerate() {
        same(&format!("plant.gravity[{i}]"), *g, env.gravity[i]);
        same(&format!("plant.current[{i}]"), *c, env.current[i]);
    }
    assert_eq!(u.gravity, UrdfSpec::default_gravity());
    assert_eq!(
        u.friction,
        tethys_plant::chain::FRICTION_BY_DEFAULT,
        "plant.friction"
    );
    // The fluid density of a URDF plant defaults to Table 1's, as the two-link arm's.
    same(
        "plant.rho_fluid",
        s.plant.arm.rho_fluid,
        TwoLinkParams::paper().rho_fluid,
    );
}
