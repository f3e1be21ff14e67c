//! Property 4: the certificate along trajectories of the reduced sliding dynamics (14), `n = 2`.
//!
//! With a constant diagonal `P` in `[λ_m, λ_M]`, gains that satisfy (10)–(11), and a disturbance
//! allowed by Assumption 4 (`‖D‖ ≤ δ‖s‖`: the worst case for `V̇1`, `±δs`, a rotated `δRs`, and
//! `δ‖s‖u` for a fixed unit `u`), `V1` of (16) must never increase and `(s, v)` must reach a small
//! ball (`V1 ≤ 1e-12 V1(0)`) no later than the bound `2(V1(0)^{1/2} − V1_end^{1/2})/ρ1` of (25)
//! with NOTES 18's `ρ1`. The pointwise inequalities (19), (22) and (25) are checked at random
//! states too.
//!
//! Then the frozen-`P` caveat (NOTES 18): a `P(t)` that switches inside `[λ_m, λ_M]` at the
//! parametric resonance of the linear part (≈ 22.3 rad/s ≈ 2√(P̄ k2)) makes the same system
//! diverge, although every frozen `P` of the range is certified.

use crate::common::{self, above_one, decades};
use proptest::prelude::*;
use tethys_core::Vector;
use tethys_gains::{
    GainBounds, Gains, Rates, ReducedSystem, beta_threshold_10, check, k1_threshold, k2_threshold,
    minimal_gains, zeta,
};

type V2 = Vector<2>;

/// How the disturbance `D` is chosen, always with `‖D‖ ≤ δ‖s‖`.
#[derive(Clone, Copy, Debug)]
enum Disturbance {
    /// `D = δ‖s‖ P∇_sV1/‖P∇_sV1‖`: the largest `V̇1` allowed.
    Worst,
    /// `D = c δ s` with `c ∈ [−1, 1]`.
    Scaled(f64),
    /// `D = δ R(θ) s`, a rotation.
    Rotated(f64),
    /// `D = δ‖s‖ (cos θ, sin θ)`, a fixed direction.
    Fixed(f64),
}

impl Disturbance {
    fn at(self, sys: &ReducedSystem, p: &V2, s: &V2, v: &V2) -> V2 {
        let d = sys.bounds().delta();
        match self {
            Self::Worst => sys.worst_disturbance(p, s, v),
            Self::Scaled(c) => s * (c * d),
            Self::Rotated(th) => {
                let (sn, cs) = th.sin_cos();
                V2::new(cs * s[0] - sn * s[1], sn * s[0] + cs * s[1]) * d
            }
            Self::Fixed(th) => V2::new(th.cos(), th.sin()) * (d * s.norm()),
        }
    }
}

fn disturbance() -> impl Strategy<Value = Disturbance> {
    prop_oneof![
        2 => Just(Disturbance::Worst),
        1 => (-1.0..=1.0f64).prop_map(Disturbance::Scaled),
        1 => (0.0..std::f64::consts::TAU).prop_map(Disturbance::Rotated),
        1 => (0.0..std::f64::consts::TAU).prop_map(Disturbance::Fixed),
    ]
}

/// One classical RK4 step of (14) with `P = p(t)`.
fn rk4(
    sys: &ReducedSystem,
    p: &dyn Fn(f64) -> V2,
    dist: Disturbance,
    t: f64,
    s: &V2,
    v: &V2,
    h: f64,
) -> (V2, V2) {
    let f = |t: f64, s: &V2, v: &V2| {
        let pp = p(t);
        let d = dist.at(sys, &pp, s, v);
        sys.rhs(&pp, s, v, &d)
    };
    let (a_s, a_v) = f(t, s, v);
    let (b_s, b_v) = f(t + h / 2.0, &(s + a_s * (h / 2.0)), &(v + a_v * (h / 2.0)));
    let (c_s, c_v) = f(t + h / 2.0, &(s + b_s * (h / 2.0)), &(v + b_v * (h / 2.0)));
    let (d_s, d_v) = f(t + h, &(s + c_s * h), &(v + c_v * h));
    (
        s + (a_s + b_s * 2.0 + c_s * 2.0 + d_s) * (h / 6.0),
        v + (a_v + b_v * 2.0 + c_v * 2.0 + d_v) * (h / 6.0),
    )
}

/// The result of one run with a constant `P`.
#[derive(Debug)]
struct Run {
    v1_initial: f64,
    v1_final: f64,
    /// The largest step-to-step increase of `V1`, relative to `V1` before the step.
    max_relative_increase: f64,
    /// When `V1 ≤ 1e-12 V1(0)` was first reached.
    t_reach: Option<f64>,
    steps: usize,
}

/// The step as a fraction of the homogeneous time scale.
const STEP_FRACTION: f64 = 5e-3;
/// The step as a fraction of the time to reach `s = 0`.
const CROSSING_FRACTION: f64 = 0.3;
/// The ball that counts as converged: `V1 ≤ BALL · V1(0)`.
const BALL: f64 = 1e-9;
/// The tolerance on step-to-step increases of `V1` (relative to `V1`): RK4 truncation error at the
/// kinks of `V1` and (14) at `s = 0`.
const V1_TOLERANCE: f64 = 1e-9;

/// Integrates (14) with constant `P = diag(p)` from `(s0, v0)` until `V1 ≤ BALL·V1(0)`, or
/// `t_max`, or `max_steps`. The step is a small fraction of the fastest linear time scale and of
/// the homogeneous time scale `max{√(‖s‖/(λ_M β)), ‖v‖/β}`, which shrinks with the state.
fn run_constant_p(
    sys: &ReducedSystem,
    p: V2,
    dist: Disturbance,
    s0: V2,
    v0: V2,
    t_max: f64,
    max_steps: usize,
) -> Run {
    let b = sys.bounds();
    let g = sys.gains();
    let lmax = b.lambda_max();
    let fast = (lmax * g.k1())
        .max((lmax * g.k2()).sqrt())
        .max(lmax * g.alpha() * g.alpha() / g.beta().max(1e-300))
        .max(1e-12);
    let h_linear = 0.02 / fast;
    let v1_initial = sys.v1(&p, &s0, &v0);
    let (mut s, mut v) = (s0, v0);
    let (mut t, mut v1) = (0.0, v1_initial);
    let mut max_relative_increase: f64 = 0.0;
    let mut t_reach = None;
    let mut steps = 0;
    let pf = move |_t: f64| p;
    while t < t_max && steps < max_steps {
        // The homogeneous time scale of the super-twisting part: s ~ λ_M β τ², v ~ β τ.
        let tau = (s.norm() / (lmax * g.beta()))
            .sqrt()
            .max(v.norm() / g.beta());
        let mut h = h_linear.min(STEP_FRACTION * tau);
        // Resolve the approach to s = 0, where (14) and V1 are not smooth: the step shrinks with
        // the time ‖s‖/‖ṡ‖ to get there until s is negligible on the homogeneous scale
        // (‖s‖ ≤ 1e-12 λ_M β τ²); then one step of 2‖s‖/‖ṡ‖ crosses to about −s, and the
        // steps grow again on the other side.
        let d = dist.at(sys, &p, &s, &v);
        let speed = sys.rhs(&p, &s, &v, &d).0.norm();
        if speed > 0.0 && s.norm() > 0.0 {
            let near = s.norm() <= 1e-12 * lmax * g.beta() * tau * tau;
            let fraction = if near { 2.0 } else { CROSSING_FRACTION };
            h = h.min(fraction * s.norm() / speed);
        }
        let h = h.max(1e-300);
        let (s1, v1s) = rk4(sys, &pf, dist, t, &s, &v, h);
        s = s1;
        v = v1s;
        t += h;
        steps += 1;
        let v1_next = sys.v1(&p, &s, &v);
        max_relative_increase = max_relative_increase.max((v1_next - v1) / v1);
        v1 = v1_next;
        if v1 <= BALL * v1_initial {
            t_reach = Some(t);
            break;
        }
    }
    Run {
        v1_initial,
        v1_final: v1,
        max_relative_increase,
        t_reach,
        steps,
    }
}

fn config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases: common::cases(cases),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// Gains just or well above the thresholds of (10)–(11) for the bounds and `α`.
fn certified_gains(b: &GainBounds, alpha: f64, fb: f64, fk1: f64, fk2: f64) -> Gains {
    let beta = beta_threshold_10(b, alpha) * fb;
    let k1 = k1_threshold(b) * fk1;
    let k2 = k2_threshold(b, k1) * fk2;
    Gains::new(alpha, beta, k1, k2).unwrap()
}

fn rates(b: &GainBounds, g: &Gains) -> Rates {
    let report = check(b, g).unwrap();
    assert!(report.all_hold && report.certified, "{:?}", report.summary);
    report.rates.unwrap()
}

proptest! {
    #![proptest_config(config(24))]

    /// Constant `P`: `V1` never increases (beyond `V1_TOLERANCE`) and the state reaches the ball
    /// within the time bound of (25).
    #[test]
    fn v1_decreases_and_converges_in_finite_time(
        lm in decades(-0.7, 0.7),
        ratio in prop_oneof![Just(1.0), decades(0.0, 0.6)],
        delta in decades(-2.0, 0.0),
        alpha in decades(-0.7, 0.7),
        fb in prop_oneof![Just(1.0 + 1e-6), decades(0.005, 2.0)],
        fk1 in 1.5..3.0f64,
        fk2 in prop_oneof![Just(1.0 + 1e-6), 1.01..10.0f64],
        pu in prop::array::uniform2(0.0..=1.0f64),
        dist in disturbance(),
        s_dir in 0.0..std::f64::consts::TAU,
        v_dir in 0.0..std::f64::consts::TAU,
        s_mag in decades(-2.0, 1.0),
        v_mag in prop_oneof![Just(0.0), decades(-2.0, 1.0)],
    ) {
        let b = GainBounds::new(lm, lm * ratio, delta).unwrap();
        let g = certified_gains(&b, alpha, fb, fk1, fk2);
        let r = rates(&b, &g);
        let sys = ReducedSystem::new(b, g);
        let p = V2::new(
            lm + (b.lambda_max() - lm) * pu[0],
            lm + (b.lambda_max() - lm) * pu[1],
        );
        let s0 = V2::new(s_dir.cos(), s_dir.sin()) * s_mag;
        let v0 = V2::new(v_dir.cos(), v_dir.sin()) * v_mag;
        let run = run_constant_p(&sys, p, dist, s0, v0, f64::INFINITY, 2_000_000);
        prop_assert!(run.max_relative_increase <= V1_TOLERANCE,
            "V1 increased by {:e} (relative) {run:?}", run.max_relative_increase);
        let t = run.t_reach;
        prop_assert!(t.is_some(), "did not reach the ball in {} steps: {run:?}", run.steps);
        let bound = 2.0 * (run.v1_initial.sqrt() - run.v1_final.sqrt()) / r.rho1;
        prop_assert!(t.unwrap() <= bound, "reached at {:?} after the bound {bound}: {run:?}", t);
    }
}

proptest! {
    #![proptest_config(config(256))]

    /// Pointwise: at random states, with the worst admissible `D`, `V̇1` obeys (19), (22) and (25)
    /// with NOTES 18's `ρ1` (and the sharper `λ_min(Ω)/√λ_max(Q)`).
    #[test]
    fn v1_derivative_obeys_19_22_and_25_pointwise(
        lm in decades(-2.0, 2.0),
        ratio in prop_oneof![Just(1.0), decades(0.0, 1.5)],
        delta in decades(-2.0, 1.0),
        alpha in decades(-2.0, 2.0),
        fb in above_one(),
        fk1 in above_one(),
        fk2 in above_one(),
        pu in prop::array::uniform2(0.0..=1.0f64),
        s_dir in 0.0..std::f64::consts::TAU,
        v_dir in 0.0..std::f64::consts::TAU,
        s_mag in decades(-6.0, 3.0),
        v_mag in decades(-6.0, 3.0),
    ) {
        let b = GainBounds::new(lm, lm * ratio, delta).unwrap();
        let g = certified_gains(&b, alpha, fb, fk1, fk2);
        let report = check(&b, &g).unwrap();
        let r = report.rates.unwrap();
        let sys = ReducedSystem::new(b, g);
        let p = V2::new(
            lm + (b.lambda_max() - lm) * pu[0],
            lm + (b.lambda_max() - lm) * pu[1],
        );
        let s = V2::new(s_dir.cos(), s_dir.sin()) * s_mag;
        let v = V2::new(v_dir.cos(), v_dir.sin()) * v_mag;
        let d = sys.worst_disturbance(&p, &s, &v);
        let vdot = sys.v1_derivative(&p, &s, &v, &d);
        let z = zeta(&s, &v);
        let quad = |m: &nalgebra::Matrix3<f64>| {
            let zv = nalgebra::Vector3::new(z[0], z[1], z[2]);
            zv.dot(&(m * zv))
        };
        let omega = report.omega.entries.matrix();
        let psi = report.psi.entries.matrix();
        let bound19 = -quad(&omega) / s.norm().sqrt() - quad(&psi);
        // Rounding: V̇1 is a sum of terms as large as |ζᵀΩζ|/‖s‖^{1/2} + |ζᵀΨζ| + ….
        let scale = quad(&omega.abs()) / s.norm().sqrt() + quad(&psi.abs()) + vdot.abs();
        prop_assert!(vdot <= bound19 + 1e-10 * scale, "(19): {vdot} > {bound19}");
        let zz = z[0] * z[0] + z[1] * z[1] + z[2] * z[2];
        let bound22 = -report.omega_min_eig.unwrap() * zz / s.norm().sqrt()
            - report.psi_min_eig.unwrap() * zz;
        prop_assert!(vdot <= bound22 + 1e-10 * scale, "(22): {vdot} > {bound22}");
        let v1 = sys.v1(&p, &s, &v);
        let bound25 = -r.rho1 * v1.sqrt() - r.rho2 * v1;
        prop_assert!(vdot <= bound25 + 1e-10 * scale, "(25): {vdot} > {bound25}");
        let bound25_sharp = -r.rho1_sharp * v1.sqrt() - r.rho2 * v1;
        prop_assert!(vdot <= bound25_sharp + 1e-10 * scale, "(25) sharp: {vdot} > {bound25_sharp}");
        // (23): λ_min(Q)‖ζ‖² ≤ V1 ≤ λ_max(Q)‖ζ‖².
        let qmin = report.q.min_eig.unwrap();
        prop_assert!(qmin * zz <= v1 * (1.0 + 1e-10) && v1 <= report.q.max_eig * zz * (1.0 + 1e-10));
    }
}

/// A `P(t)` for the frozen-gain counterexample: `p(t) I` with `p` switching between `lo` and `hi`
/// at angular frequency `w` (a square wave).
fn square_wave(lo: f64, hi: f64, w: f64) -> impl Fn(f64) -> V2 {
    move |t: f64| {
        let x = if (w * t).sin() >= 0.0 { hi } else { lo };
        V2::new(x, x)
    }
}

/// The spectral radius of the monodromy matrix of the linear part of (14),
/// `ṡ = p(t)(−(k1 − c δ) s + v)`, `v̇ = −k2 s` (scalar, `D = c δ s`), over one period of `p`,
/// by RK4 with 20 000 steps per period.
fn floquet_multiplier(p: &dyn Fn(f64) -> V2, w: f64, k1_eff: f64, k2: f64) -> f64 {
    let period = std::f64::consts::TAU / w;
    let n = 20_000;
    let h = period / f64::from(n);
    let mut cols = [[1.0, 0.0], [0.0, 1.0]];
    for col in &mut cols {
        let (mut x, mut y) = (col[0], col[1]);
        for i in 0..n {
            let t = f64::from(i) * h;
            let f = |t: f64, x: f64, y: f64| {
                let pp = p(t)[0];
                (pp * (-k1_eff * x + y), -k2 * x)
            };
            let (a1, a2) = f(t, x, y);
            let (b1, b2) = f(t + h / 2.0, x + a1 * h / 2.0, y + a2 * h / 2.0);
            let (c1, c2) = f(t + h / 2.0, x + b1 * h / 2.0, y + b2 * h / 2.0);
            let (d1, d2) = f(t + h, x + c1 * h, y + c2 * h);
            x += (a1 + 2.0 * b1 + 2.0 * c1 + d1) * h / 6.0;
            y += (a2 + 2.0 * b2 + 2.0 * c2 + d2) * h / 6.0;
        }
        *col = [x, y];
    }
    // Eigenvalues of [[c00, c10], [c01, c11]].
    let (a, b, c, d) = (cols[0][0], cols[1][0], cols[0][1], cols[1][1]);
    let tr = a + d;
    let det = a * d - b * c;
    let disc = tr * tr / 4.0 - det;
    if disc >= 0.0 {
        (tr / 2.0).abs() + disc.sqrt()
    } else {
        det.sqrt()
    }
}

/// The outcome of a fixed-step run with a time-varying `P`.
#[derive(Debug)]
struct VaryingRun {
    /// `max ‖(s, v)‖` over the last tenth of the run.
    late_max: f64,
    /// `V1(t_end) / V1(0)`, with `V1` evaluated at the current `P`.
    v1_growth: f64,
    /// The largest step-to-step relative increase of `V1` while `V1 > 1e-6 V1(0)` (outside the
    /// ball where the fixed step's discretisation chatter dominates).
    max_relative_increase: f64,
}

/// Integrates (14) with `P = p(t)` and `D = c δ s` at a fixed step `h`.
fn run_varying_p(
    sys: &ReducedSystem,
    p: &dyn Fn(f64) -> V2,
    c: f64,
    s0: V2,
    t_end: f64,
    h: f64,
) -> VaryingRun {
    let (mut s, mut v) = (s0, V2::zeros());
    let steps = (t_end / h) as usize;
    let mut late_max: f64 = 0.0;
    let v1_initial = sys.v1(&p(0.0), &s, &v);
    let mut v1 = v1_initial;
    let mut max_relative_increase: f64 = 0.0;
    for k in 0..steps {
        let t = k as f64 * h;
        let (s1, v1s) = rk4(sys, p, Disturbance::Scaled(c), t, &s, &v, h);
        s = s1;
        v = v1s;
        let v1_next = sys.v1(&p(t + h), &s, &v);
        if v1 > 1e-6 * v1_initial {
            max_relative_increase = max_relative_increase.max((v1_next - v1) / v1);
        }
        v1 = v1_next;
        if k >= steps - steps / 10 {
            late_max = late_max.max((s.norm_squared() + v.norm_squared()).sqrt());
        }
        if !v1.is_finite() || v1 > 1e30 {
            late_max = f64::INFINITY;
            break;
        }
    }
    VaryingRun {
        late_max,
        v1_growth: v1 / v1_initial,
        max_relative_increase,
    }
}

/// NOTES 18's example gains, with the bounds `[λ_m, λ_M] = [1, 1.5]`.
fn notes18() -> ReducedSystem {
    let b = GainBounds::new(1.0, 1.5, 0.2).unwrap();
    let g = Gains::new(1.0, 25.0, 1.0, 100.0).unwrap();
    let report = check(&b, &g).unwrap();
    assert!(report.all_hold && report.certified);
    ReducedSystem::new(b, g)
}

/// The frozen-P caveat, reproduced: with NOTES 18's gains, (10)–(11) hold for `[λ_m, λ_M] =
/// [1, 1.5]`, so every constant `P` in that range is certified. A `P(t) = p(t) I` that switches
/// between 1 and 1.5 at 22.3 rad/s, with the admissible `D = δ s`, diverges: the linear part is
/// parametrically resonant (Floquet multiplier > 1), and the state grows by orders of magnitude.
/// The same run with either constant `P` converges, with `V1` decreasing throughout.
#[test]
fn switching_p_inside_the_certified_range_diverges() {
    let sys = notes18();
    let w = 22.3;
    let p = square_wave(1.0, 1.5, w);
    let k1_eff = 1.0 - 0.2; // D = δ s lowers k1 by δ in the linear part
    let mult = floquet_multiplier(&p, w, k1_eff, 100.0);
    assert!(mult > 1.03, "Floquet multiplier {mult}");
    // Each frozen P of the range is linearly stable: no resonance without switching.
    for c in [1.0, 1.5] {
        let frozen = move |_t: f64| V2::new(c, c);
        assert!(floquet_multiplier(&frozen, w, k1_eff, 100.0) < 1.0);
    }
    let s0 = V2::new(100.0, 50.0);
    let run = run_varying_p(&sys, &p, 1.0, s0, 60.0, 1e-4);
    assert!(run.late_max > 1e3 * s0.norm(), "{run:?}");
    assert!(run.v1_growth > 1e6, "{run:?}");
    for c in [1.0, 1.5] {
        let frozen = move |_t: f64| V2::new(c, c);
        let run = run_varying_p(&sys, &frozen, 1.0, s0, 60.0, 1e-4);
        assert!(run.late_max < 1e-2, "constant P = {c}: {run:?}");
        assert!(
            run.max_relative_increase <= 1e-9,
            "constant P = {c}: {run:?}"
        );
    }
}

/// NOTES 18's example as stated: `P = p(t) I` oscillating in `[0.5, 2]`. At every instant the
/// frozen `P(t)` satisfies (10)–(11) (with `λ_m = λ_M = p(t)`), and a constant `P` converges.
/// - Near the resonance (21.9 rad/s) a large state (‖s(0)‖ ≈ 112) diverges even with `D = 0`,
///   while a small one (‖s(0)‖ ≈ 1.1) still converges.
/// - At 100 rad/s, the frequency the note names, it does **not** diverge here: the linear part
///   is not resonant (multiplier < 1), and the state settles into a bounded oscillation that does
///   not converge either.
#[test]
fn notes18_oscillating_p_diverges_at_resonance_not_at_100_rad_per_s() {
    let sys = notes18();
    // The frozen P(t) = p I, p in [0.5, 2], satisfies (10)–(11) at every instant.
    for p in [0.5, 1.0, 1.25, 2.0] {
        let b = GainBounds::new(p, p, 0.2).unwrap();
        assert!(check(&b, sys.gains()).unwrap().all_hold, "p = {p}");
    }
    let sine = |w: f64| {
        move |t: f64| {
            let x = 1.25 + 0.75 * (w * t).sin();
            V2::new(x, x)
        }
    };
    let (small, large) = (V2::new(1.0, 0.5), V2::new(100.0, 50.0));
    let resonant = sine(21.9);
    assert!(floquet_multiplier(&resonant, 21.9, 1.0, 100.0) > 1.2);
    let run = run_varying_p(&sys, &resonant, 0.0, large, 30.0, 1e-4);
    assert!(run.late_max > 1e6, "resonant sine, large start: {run:?}");
    let run = run_varying_p(&sys, &resonant, 0.0, small, 30.0, 1e-4);
    assert!(run.late_max < 1e-2, "resonant sine, small start: {run:?}");
    let fast = sine(100.0);
    assert!(floquet_multiplier(&fast, 100.0, 1.0, 100.0) < 1.0);
    for s0 in [small, large] {
        let run = run_varying_p(&sys, &fast, 0.0, s0, 30.0, 1e-4);
        assert!(run.late_max < 10.0, "100 rad/s from {s0:?}: {run:?}");
        assert!(
            run.late_max > 1e-2,
            "100 rad/s from {s0:?} converged: {run:?}"
        );
    }
    let run = run_varying_p(&sys, &|_t| V2::new(1.25, 1.25), 0.0, large, 30.0, 1e-4);
    assert!(run.late_max < 1e-2, "constant P: {run:?}");
    assert!(run.max_relative_increase <= 1e-9, "constant P: {run:?}");
}

/// NOTES 18: the printed `ρ1 = √(λ_min(Q) λ_min(Ω))/λ_max(Q)` does not follow from (22)–(24),
/// and it is not merely unproven: where `λ_min(Ω) ≪ 1` it promises more than the dynamics
/// deliver. On a grid of states, with the worst admissible `D`, some state has
/// `V̇1 > −ρ1_printed V1^{1/2} − ρ2 V1`, while NOTES 18's `ρ1` holds at every grid state.
#[test]
fn printed_rho1_is_violated_where_lambda_min_omega_is_small() {
    let b = GainBounds::new(0.0122, 0.0122, 0.0154).unwrap();
    let m = minimal_gains(&b, 0.019, 0.01).unwrap();
    let g = m.suggested().unwrap();
    let report = check(&b, &g).unwrap();
    assert!(report.all_hold);
    let r = report.rates.unwrap();
    let omega_min = report.omega_min_eig.unwrap();
    assert!(omega_min < 1e-4, "lambda_min(Omega) = {omega_min}");
    assert!(r.rho1_printed > 100.0 * r.rho1);
    let sys = ReducedSystem::new(b, g);
    let p = V2::new(0.0122, 0.0122);
    let mut printed_violations = 0;
    for i in 0..=44 {
        for j in 0..=44 {
            for (a_s, a_v) in [(0.0, 0.0), (0.0, 1.3), (2.0, 0.4), (4.0, 5.0)] {
                let s =
                    V2::new(f64::cos(a_s), f64::sin(a_s)) * 10f64.powf(-8.0 + 0.25 * f64::from(i));
                let v =
                    V2::new(f64::cos(a_v), f64::sin(a_v)) * 10f64.powf(-8.0 + 0.25 * f64::from(j));
                let d = sys.worst_disturbance(&p, &s, &v);
                let vdot = sys.v1_derivative(&p, &s, &v, &d);
                let v1 = sys.v1(&p, &s, &v);
                let corrected = -r.rho1 * v1.sqrt() - r.rho2 * v1;
                assert!(
                    vdot <= corrected * (1.0 - 1e-9),
                    "corrected (25) fails at s = {s:?}, v = {v:?}"
                );
                let printed = -r.rho1_printed * v1.sqrt() - r.rho2 * v1;
                if vdot > printed {
                    printed_violations += 1;
                }
            }
        }
    }
    assert!(
        printed_violations > 0,
        "the printed rho1 held at every grid state"
    );
}
