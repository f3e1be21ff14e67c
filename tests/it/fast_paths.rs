//! The fast evaluation paths against the plain ones on the reproduction scenario's Table 2.
//!
//! Each of the four controllers of `Scenario::paper()` (NOTES 22: T = 20 s, Ts = 0.01 s,
//! q(0) = (0.15, 0.15) rad, nominal model = true model) runs three times:
//! - **the reproduction**, `tethys_scenario::run_controller`: what `cargo xtask repro` computes;
//! - **every fast path**, the same closed loop built here with `tethys-sim`: `UnderwaterTwoLink`
//!   as the plant and every nominal model (shared trigonometry, gravity and buoyancy as one term,
//!   the velocity torque as a quadratic form, the explicit 2 × 2 solve, and the loop's
//!   `TrigAnchor` for the stages), `PaperDisturbance` with its time anchor, and the library's
//!   terminal surfaces (powers by `exp(r ln |x|)`);
//! - **the plain path**: `Plain(UnderwaterTwoLink)` as the plant and every nominal model (the
//!   `Dynamics` defaults: `C q̇ + G + τ_w` term by term, a Cholesky solve, `libm` at every stage),
//!   the paper's disturbance without its anchor, and terminal surfaces written here from eq. (6)
//!   and (A3) with `pow`.
//!
//! Table 2's metrics (IAE, RMSE and ECI of eq. (32), and their integrals `∫|e| dt`, `∫τ² dt`)
//! must agree to 1e-6 relative. The closed loop amplifies last-bit differences (the sliding
//! modes switch), so this bounds what the fast paths may change in the reproduction's results.
//! A first check pins the loop built here to the scenario's: with the scenario's components it
//! reproduces `run_controller`'s metrics bit for bit.

use tethys::controllers::{
    AdaptiveSuperTwisting, ExponentialReaching, ReachingLaw, SlidingModeController,
};
use tethys::core::math::{abs_pow, sig};
use tethys::core::{JointState, TrackingError, Vector};
use tethys::observers::{Hostdo, HostdoGains};
use tethys::plant::{Dynamics, Plain, UnderwaterTwoLink};
use tethys::surfaces::{Linear, Nftsm, Nsm, SlidingSurface};
use tethys_scenario::{Scenario, run_controller};
use tethys_sim::{
    ClosedLoop, Disturbance, Metrics, MetricsAccumulator, PaperDisturbance, PaperTrajectory,
    SimConfig,
};

/// The tolerance on Table 2's metrics, relative.
const TOL: f64 = 1e-6;

/// The paper's disturbance through `torque` only (no time anchor): what the scenario's
/// disturbance type forwards.
struct WithoutAnchor;

impl Disturbance<2> for WithoutAnchor {
    fn torque(&self, t: f64, x: &JointState<2>) -> Vector<2> {
        PaperDisturbance.torque(t, x)
    }
    fn is_state_independent(&self) -> bool {
        true
    }
}

/// The NSM surface (A3), `s = e + σ ė^[r]`, evaluated with `pow` as printed.
struct PowNsm {
    sigma: f64,
    r: f64,
}

impl SlidingSurface<2> for PowNsm {
    fn value(&self, err: &TrackingError<2>) -> Vector<2> {
        err.e + err.ed.map(|v| self.sigma * sig(v, self.r))
    }
    fn gain(&self, err: &TrackingError<2>) -> Vector<2> {
        err.ed
            .map(|v| self.sigma * self.r * abs_pow(v, self.r - 1.0))
    }
    fn equivalent_acceleration(&self, err: &TrackingError<2>) -> Vector<2> {
        err.ed
            .map(|v| -sig(v, 2.0 - self.r) / (self.sigma * self.r))
    }
}

/// The NFTSM surface (6), `s = e + σ1 e^[φ] + σ2 ė^[r]`, evaluated with `pow` as printed:
/// `ë_eq = −(1/σ2)(1/r)(1 + σ1 φ |e|^{φ−1}) ė^[2−r]`.
struct PowNftsm {
    sigma1: f64,
    sigma2: f64,
    phi: f64,
    r: f64,
}

impl SlidingSurface<2> for PowNftsm {
    fn value(&self, err: &TrackingError<2>) -> Vector<2> {
        err.e
            + err.e.map(|v| self.sigma1 * sig(v, self.phi))
            + err.ed.map(|v| self.sigma2 * sig(v, self.r))
    }
    fn gain(&self, err: &TrackingError<2>) -> Vector<2> {
        err.ed
            .map(|v| self.sigma2 * self.r * abs_pow(v, self.r - 1.0))
    }
    fn equivalent_acceleration(&self, err: &TrackingError<2>) -> Vector<2> {
        err.e.zip_map(&err.ed, |e, ed| {
            let slope = 1.0 + self.sigma1 * self.phi * abs_pow(e, self.phi - 1.0);
            -slope * sig(ed, 2.0 - self.r) / (self.sigma2 * self.r)
        })
    }
}

fn pow_nsm() -> PowNsm {
    let s = Nsm::paper();
    PowNsm {
        sigma: s.sigma(),
        r: s.exponent().ratio(),
    }
}

fn pow_nftsm() -> PowNftsm {
    let s = Nftsm::paper();
    PowNftsm {
        sigma1: s.sigma1(),
        sigma2: s.sigma2(),
        phi: s.phi(),
        r: s.exponent().ratio(),
    }
}

/// The reproduction scenario's closed loop with the true plant `plant`, the nominal model
/// `model` (the loop's, HOSTDO's and the controller's), the surface, the law, the disturbance.
fn run<P, M, S, L, D>(
    plant: P,
    model: M,
    surface: S,
    law: L,
    compensate: bool,
    disturbance: D,
) -> Metrics<2>
where
    P: Dynamics<2>,
    M: Dynamics<2> + Clone,
    S: SlidingSurface<2>,
    L: ReachingLaw<2>,
    D: Disturbance<2>,
{
    let scenario = Scenario::paper();
    let config = SimConfig::new(
        scenario.timing.t_end,
        scenario.timing.ts,
        scenario.timing.substeps,
    )
    .unwrap();
    let controller = SlidingModeController::new(model.clone(), surface, law)
        .with_disturbance_compensation(compensate);
    let observer = Hostdo::new(model.clone(), HostdoGains::paper());
    let mut sim = ClosedLoop::new(plant, model, observer, controller).with_disturbance(disturbance);
    let (q0, qd0) = (scenario.initial.q0, scenario.initial.qd0);
    let x0 = JointState::new(
        Vector::<2>::new(q0.get(0), q0.get(1)),
        Vector::<2>::new(qd0.get(0), qd0.get(1)),
    );
    let mut metrics = MetricsAccumulator::for_config(&config, scenario.metrics.transient);
    let outcome = sim
        .run(&PaperTrajectory, x0, &config, &mut metrics)
        .unwrap();
    assert!(outcome.is_completed(), "{}", outcome.stop);
    metrics.finish()
}

/// The three runs of controller `index` of the scenario: (reproduction, built here with the
/// scenario's components, every fast path, plain path).
fn runs(index: usize) -> [Metrics<2>; 4] {
    let arm = UnderwaterTwoLink::paper();
    let plain = Plain(arm);
    let repro = run_controller(&Scenario::paper(), index).unwrap().metrics;
    macro_rules! three {
        ($fast_surface:expr, $pow_surface:expr, $law:expr, $compensate:expr) => {
            [
                repro,
                run(arm, arm, $fast_surface, $law, $compensate, WithoutAnchor),
                run(arm, arm, $fast_surface, $law, $compensate, PaperDisturbance),
                run(plain, plain, $pow_surface, $law, $compensate, WithoutAnchor),
            ]
        };
    }
    match index {
        0 => three!(
            Linear::paper(),
            Linear::paper(),
            ExponentialReaching::paper(),
            false
        ),
        1 => three!(Nsm::paper(), pow_nsm(), ExponentialReaching::paper(), false),
        2 => three!(
            Nftsm::paper(),
            pow_nftsm(),
            ExponentialReaching::paper(),
            false
        ),
        3 => three!(
            Nftsm::paper(),
            pow_nftsm(),
            AdaptiveSuperTwisting::paper(),
            true
        ),
        _ => unreachable!(),
    }
}

/// Table 2's columns: `(name, value per joint)`.
fn table2(m: &Metrics<2>) -> [(&'static str, Vector<2>); 5] {
    [
        ("IAE", m.iae),
        ("RMSE", m.rmse),
        ("ECI", m.eci),
        ("int_abs_e", m.integral_abs_error),
        ("int_tau_sq", m.integral_torque_sq),
    ]
}

/// The largest relative difference of Table 2's metrics between `a` and `b`.
fn largest_difference(a: &Metrics<2>, b: &Metrics<2>) -> (f64, String) {
    let mut worst = (0.0, String::new());
    for ((name, x), (_, y)) in table2(a).iter().zip(table2(b).iter()) {
        for j in 0..2 {
            let r = (x[j] - y[j]).abs() / y[j].abs();
            if r > worst.0 {
                worst = (r, format!("{name} joint {}: {} vs {}", j + 1, x[j], y[j]));
            }
        }
    }
    worst
}

fn check(index: usize) {
    let [repro, scenario_parts, fast, plain] = runs(index);
    let name = &Scenario::paper().controllers[index].name;
    // The loop built here is the reproduction's.
    assert_eq!(
        scenario_parts, repro,
        "{name}: the loop differs from the scenario's"
    );
    for (label, run) in [("reproduction", &repro), ("every fast path", &fast)] {
        let (r, what) = largest_difference(run, &plain);
        println!("{name}: {label} vs plain: largest relative difference {r:.2e} ({what})");
        assert!(r <= TOL, "{name}: {label} vs plain: {r:e} ({what})");
    }
}

#[test]
fn smc_fast_paths_keep_table_2() {
    check(0);
}

#[test]
fn nsm_fast_paths_keep_table_2() {
    check(1);
}

#[test]
fn nftsm_fast_paths_keep_table_2() {
    check(2);
}

#[test]
fn cnft_asta_fast_paths_keep_table_2() {
    check(3);
}
