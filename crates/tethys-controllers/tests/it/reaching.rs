//! Reaching on the nominal model (the paper's arm as plant and nominal model, no disturbance),
//! closed loop as in NOTES 20–21: controller at Ts = 1e-3 s, RK4 at h = Ts/10.
//!
//! Bounds, derived roughly:
//! - Switching baselines. On the nominal model `ṡ = −P ⊙ (k s + (γ + η) sgn s)` between samples,
//!   with `P = 1` (linear) or `σ r |ė|^{r−1}` (terminal). With the torque held over `Ts`, `s`
//!   moves by at most `Ts P (k|s| + γ + η)` per period plus `O(Ts²)`, so once inside it stays in a
//!   band `|s_i| ≲ P (γ + η) Ts ≈ 2.1e-3·P` (observed ≤ 1.2e-3, about `(γ + η) Ts / 2`). We assert
//!   `|s_i| ≤ 2 (γ + η) Ts = 4.2e-3` (P ≤ 1.3 for |ė| ≤ 1). Reaching from `|s0| ≤ 0.8`: with
//!   `P = 1`, `t ≤ ln(1 + k|s0|/(γ + η)) / k ≈ 0.11 s`; the terminal surfaces are slowed where
//!   `P` is small. We allow 0.5 s (observed ≤ 0.13 s).
//! - CNFT-ASTA. The law is continuous, so the sampled loop has no `O(Ts)` band: its residual
//!   comes from holding a continuous torque, `O(Ts²)` in `s` with constants of the order of the
//!   gains. We assert `|s_i| ≤ 1e-4 = 100 Ts²` (observed ≤ 1.2e-5 after 2.5 s, ≤ 7.1e-6 after
//!   3 s). Reaching is slower than for the baselines with Table 1's gains:
//!   `ṡ = −P (α s/‖s‖^{1/2} + k1 s + v)` and `P → 0` as `ė → 0`, with no constant push to move `ė`
//!   away; α starts at 0. We allow 2.5 s (observed: last sample above 1e-4 at 1.73 s).
//!
//! Observed values are the worst over 300 random cases (the test runs 16).

use crate::models::{arm, paper_controllers};
use crate::sim;
use proptest::prelude::*;
use tethys_core::{JointState, Reference, Vector};

const TS: f64 = 1e-3;

/// A slow reference: `q_d = c + 0.2 sin(0.5 t)` per joint.
fn slow_reference(c: Vector<2>) -> impl Fn(f64) -> Reference<2> + Copy {
    move |t: f64| {
        let (w, a) = (0.5, 0.2);
        let (sin, cos) = (w * t).sin_cos();
        Reference::new(
            c + Vector::repeat(a * sin),
            Vector::repeat(a * w * cos),
            Vector::repeat(-a * w * w * sin),
        )
    }
}

fn vec2(range: core::ops::RangeInclusive<f64>) -> impl Strategy<Value = Vector<2>> {
    (range.clone(), range).prop_map(|(a, b)| Vector::<2>::new(a, b))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    #[test]
    fn every_controller_reaches_and_stays_near_the_surface(
        c in vec2(-1.0..=1.0),
        e0 in vec2(-0.3..=0.3),
        ed0 in vec2(-0.5..=0.5),
    ) {
        let plant = arm();
        let reference = slow_reference(c);
        let r0 = reference(0.0);
        let x0 = JointState::new(r0.q + e0, r0.qd + ed0);
        for (name, mut controller) in paper_controllers(plant) {
            let (t_reach, bound) = if name == "CNFT-ASTA" {
                (2.5, 1e-4)
            } else {
                (0.5, 2.0 * (2.0 + 0.1) * TS)
            };
            let samples = sim::run(&plant, controller.as_mut(), x0, reference, TS, 3500);
            let worst = samples
                .iter()
                .filter(|s| s.t >= t_reach)
                .map(|s| s.telemetry.s.amax())
                .fold(0.0, f64::max);
            prop_assert!(worst <= bound, "{name}: max |s| = {worst:.3e} after {t_reach} s > {bound:.1e}");
        }
    }
}
