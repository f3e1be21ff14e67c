//! The reference workload of the performance work (docs/performance.md), shared by the benches,
//! the `reference_workload` example and the allocation test.
//!
//! The paper's 2-DOF underwater arm (`UnderwaterTwoLink::paper()`, also the nominal model of the
//! loop, of HOSTDO and of the controllers), HOSTDO with Table 1's gains, the paper's reference and
//! disturbance, `T = 20 s`, `Ts = 1e-3 s`, RK4 with `h = 1e-4 s` (10 substeps), `q(0) = 0`,
//! `q̇(0) = 0`: 200,000 RK4 steps and 20,000 controller samples per run.
//!
//! All four controllers run with HOSTDO alongside. CNFT-ASTA compensates its `Δ̂`; the baselines
//! (SMC, NSM, NFTSM) do not, as the paper's Controllers 1–3 and `scenarios/paper.toml`. The
//! observer therefore costs the same in every run.
#![allow(dead_code)] // each bench, example and test uses a different part

use tethys_controllers::{CnftAsta, Controller, Nftsmc, Nsmc, Smc};
use tethys_core::JointState;
use tethys_observers::{Hostdo, HostdoGains};
use tethys_plant::{TwoLinkParams, UnderwaterTwoLink};
use tethys_sim::{ClosedLoop, Outcome, PaperDisturbance, PaperTrajectory, Recorder, SimConfig};
use tethys_surfaces::Nftsm;

/// The controllers of the workload, by the names the example prints.
pub(crate) const CONTROLLERS: [&str; 4] = ["smc", "nsm", "nftsm", "cnft-asta"];

/// The paper's arm: the true plant and every nominal model.
pub(crate) fn arm() -> UnderwaterTwoLink {
    UnderwaterTwoLink::paper()
}

/// `T = 20 s`, `Ts = 1e-3 s`, 10 RK4 substeps (`h = 1e-4 s`).
pub(crate) fn config() -> SimConfig {
    config_for(20.0)
}

/// The workload's timing over a horizon of `t_end` seconds.
pub(crate) fn config_for(t_end: f64) -> SimConfig {
    SimConfig::new(t_end, 1e-3, 10).expect("valid timing")
}

/// The number of RK4 steps of a run with `config`.
pub(crate) fn rk4_steps(config: &SimConfig) -> u64 {
    config.n_samples() * u64::from(config.substeps())
}

/// `q(0) = 0`, `q̇(0) = 0`.
pub(crate) fn x0() -> JointState<2> {
    JointState::zeros()
}

/// The observer of every run: HOSTDO with Table 1's gains on the paper's arm, `Δ̂ = x̂3`.
pub(crate) fn hostdo() -> Hostdo<UnderwaterTwoLink, 2> {
    Hostdo::new(arm(), HostdoGains::paper())
}

/// The loop type of the workload for the controller `C`.
pub(crate) type Workload<C> = ClosedLoop<
    UnderwaterTwoLink,
    UnderwaterTwoLink,
    Hostdo<UnderwaterTwoLink, 2>,
    C,
    PaperDisturbance,
>;

/// The loop with the true plant `plant`, the paper's arm as every nominal model, HOSTDO and
/// `controller`, against the paper's disturbance.
pub(crate) fn closed_loop<C: Controller<2>>(
    plant: UnderwaterTwoLink,
    controller: C,
) -> Workload<C> {
    ClosedLoop::new(plant, arm(), hostdo(), controller).with_disturbance(PaperDisturbance)
}

/// Controller 1 (SMC), not compensating.
pub(crate) fn smc() -> Smc<UnderwaterTwoLink, 2> {
    Smc::paper(arm())
}

/// Controller 2 (NSM), not compensating.
pub(crate) fn nsm() -> Nsmc<UnderwaterTwoLink, 2> {
    Nsmc::paper(arm())
}

/// Controller 3 (NFTSM), not compensating.
pub(crate) fn nftsm() -> Nftsmc<UnderwaterTwoLink, 2> {
    Nftsmc::paper(arm())
}

/// The proposed CNFT-ASTA controller, compensating HOSTDO's `Δ̂`.
pub(crate) fn cnft_asta() -> CnftAsta<UnderwaterTwoLink, Nftsm, 2> {
    CnftAsta::<_, Nftsm, 2>::paper(arm())
}

/// Runs `sim` along the paper's reference from `x0` and checks that it completed.
pub(crate) fn run<C: Controller<2>, R: Recorder<2>>(
    sim: &mut Workload<C>,
    x0: JointState<2>,
    config: &SimConfig,
    recorder: &mut R,
) -> Outcome<2> {
    let outcome = sim
        .run(&PaperTrajectory, x0, config, recorder)
        .expect("the workload runs");
    assert!(outcome.is_completed(), "{:?}", outcome.stop);
    outcome
}

/// Runs the named controller (one of [`CONTROLLERS`]) on the true plant `plant`.
pub(crate) fn run_named<R: Recorder<2>>(
    name: &str,
    plant: UnderwaterTwoLink,
    x0: JointState<2>,
    config: &SimConfig,
    recorder: &mut R,
) -> Outcome<2> {
    match name {
        "smc" => run(&mut closed_loop(plant, smc()), x0, config, recorder),
        "nsm" => run(&mut closed_loop(plant, nsm()), x0, config, recorder),
        "nftsm" => run(&mut closed_loop(plant, nftsm()), x0, config, recorder),
        "cnft-asta" => run(&mut closed_loop(plant, cnft_asta()), x0, config, recorder),
        other => panic!("unknown controller {other}"),
    }
}

/// The true plant of run `i` of an `n`-run mass sweep: both masses scaled by a factor spread
/// evenly over `[0.8, 1.2]` (the nominal models stay the paper's).
pub(crate) fn swept_plant(i: usize, n: usize) -> UnderwaterTwoLink {
    #[allow(clippy::cast_precision_loss)]
    let factor = 0.8 + 0.4 * i as f64 / (n.max(2) - 1) as f64;
    UnderwaterTwoLink::new(TwoLinkParams::paper().with_mass_factor(factor)).expect("valid masses")
}
