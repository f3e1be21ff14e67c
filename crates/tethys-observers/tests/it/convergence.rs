//! Property 1: HOSTDO converges on the paper's arm to within the accuracy bounds derived in the
//! crate documentation, and the errors shrink with the sample period at the predicted orders.
//!
//! # Set-up
//!
//! The synthetic plant is `q̈ = M0⁻¹u + f(q, q̇) + Δ(t)` with the paper's nominal arm
//! ([`UnderwaterTwoLink::paper`]), so the lumped disturbance is exactly the injected `Δ(t)`
//! (NOTES 7). `Δ` is a bias plus two sines per joint with `|Δ̈| ≤ Σ a ω² ≤ 1 < ζ4 = 2`.
//!
//! The input `u(t, x)` is the nominal computed torque of a smooth reference motion with a PD term
//! (`ë + 6 ė + 9 e = Δ(t)` results), evaluated continuously: RK4 with `h = Ts/10` (`Ts/2` at
//! `Ts = 1e-4`) evaluates `u` and `Δ` at the stage times, and the observer gets the sample
//! `u_k = u(t_k, x_k)`. Open-loop sine torques are no good here: they make the underwater arm
//! tumble, and its motion then violates the precondition `|w| ≤ 1.5` below (a continuous input
//! also keeps the one-sample lag of `Δ̂` exactly `A_{k+1} − A_k`; a zero-order hold would add
//! `M0⁻¹(u_{k+1} − u_k)/2`).
//!
//! # Bounds (crate docs), per joint and sample, for `t ≥ 2 s`
//!
//! - `|q_k − x̂1,k| ≤ 2 μ1 Ts⁴ + ρ`, with `μ1 = 100` and a round-off floor `ρ = 64 ε (1 + |q|)`;
//! - `|Δ̂_k − Δ_k − (A_{k+1} − A_k)| ≤ 2 (μ3 + Ä/12) Ts²`, with `μ3 = 250`;
//! - hence `|Δ̂_k − Δ_k| ≤ Ts·J + 2 (μ3 + Ä/12) Ts²`, `J = max |A_{k+1} − A_k| / Ts`;
//! - the option `Δ̂ = x̂3 + z2` adds at most `ζ2 √(2 μ1) Ts²`.
//!
//! `A_k = q̈(t_k)` is the true acceleration and `Ä` the largest second difference of `A_k` over
//! `Ts²` in the window: properties of the plant's motion, not of the observer. `μ1`, `μ3` hold for
//! `|w| ≤ 1.5`, where `w_k` is the perturbation of the `Ts`-free error map; each run checks this
//! precondition from the true samples.

use proptest::prelude::*;
use tethys_core::{JointState, Vector, math};
use tethys_observers::{DisturbanceOutput, Hostdo, HostdoGains, Observer};
use tethys_plant::{Dynamics, UnderwaterTwoLink};

/// `μ1` and `μ3` of the `Ts`-free error map for the paper's gains and `|w| ≤ W_MAX` (pinned by
/// the unit test `ts_free_error_map_has_the_stated_attractor`).
const MU1: f64 = 100.0;
const MU3: f64 = 250.0;
const W_MAX: f64 = 1.5;
/// Margin on the theoretical constants.
const MARGIN: f64 = 2.0;
/// The largest `Σ a ω²` of the disturbance family, rad/s⁴: a bound on `|Δ̈|`, half of `ζ4 = 2`.
const DELTA_DDOT_MAX: f64 = 1.0;
/// The transient is over by then, s (observed: at most 1.7 s for `|Δ(0)| ≤ 1`).
const T_SETTLE: f64 = 2.0;
/// Stiffness and damping of the plant's input law, 1/s² and 1/s (a double pole at 3 rad/s).
const KP: f64 = 9.0;
const KD: f64 = 6.0;

/// `bias + Σ a sin(ω t + φ)`.
#[derive(Clone, Copy, Debug)]
struct Sines {
    bias: f64,
    /// `(a, ω, φ)`.
    terms: [(f64, f64, f64); 2],
}

impl Sines {
    fn at(&self, t: f64) -> f64 {
        self.derivative(t, 0)
    }

    /// The `order`-th time derivative at `t`.
    fn derivative(&self, t: f64, order: i32) -> f64 {
        let shift = f64::from(order) * core::f64::consts::FRAC_PI_2;
        let sines: f64 = self
            .terms
            .iter()
            .map(|&(a, w, p)| a * w.powi(order) * math::sin(w * t + p + shift))
            .sum();
        if order == 0 { self.bias + sines } else { sines }
    }

    /// `sup |d²/dt²| = Σ |a| ω²`.
    fn second_derivative_bound(&self) -> f64 {
        self.terms.iter().map(|&(a, w, _)| a.abs() * w * w).sum()
    }
}

#[derive(Clone, Copy, Debug)]
struct Case {
    /// The initial offset from the reference, rad.
    offset: Vector<2>,
    disturbance: [Sines; 2],
    reference: [Sines; 2],
}

impl Case {
    fn delta(&self, t: f64) -> Vector<2> {
        Vector::<2>::new(self.disturbance[0].at(t), self.disturbance[1].at(t))
    }

    fn reference(&self, t: f64, order: i32) -> Vector<2> {
        Vector::<2>::new(
            self.reference[0].derivative(t, order),
            self.reference[1].derivative(t, order),
        )
    }

    fn initial_state(&self) -> JointState<2> {
        JointState::new(self.reference(0.0, 0) + self.offset, Vector::zeros())
    }

    /// The plant's input `u(t, x)`: the nominal computed torque that would give
    /// `ë + KD ė + KP e = 0` without `Δ`. With `Δ` the motion obeys `ë + KD ė + KP e = Δ(t)`:
    /// smooth and bounded, and so is `u`.
    fn torque(&self, model: &UnderwaterTwoLink, t: f64, x: &JointState<2>) -> Vector<2> {
        let qdd = self.reference(t, 2)
            - (x.q - self.reference(t, 0)) * KP
            - (x.qd - self.reference(t, 1)) * KD;
        model.inverse_dynamics(&x.q, &x.qd, &qdd)
    }
}

/// A smooth disturbance: two sines, each with `a ω² ≤ DELTA_DDOT_MAX / 2` and `a ≤ 1`, so that
/// `|Δ̈| ≤ DELTA_DDOT_MAX`, and a bias that puts `Δ(0)` in `[−1, 1]` rad/s². Over time `|Δ|`
/// reaches up to 5 rad/s². (The transient of the observer, started at `x̂3 = 0`, grows like
/// `√|Δ(0)|`, by homogeneity; see the notes.)
fn disturbance() -> impl Strategy<Value = Sines> {
    let term = (0.0..=1.0_f64, 0.2..3.0_f64, 0.0..6.3_f64).prop_map(|(r, w, p)| {
        let a = r * (0.5 * DELTA_DDOT_MAX / (w * w)).min(1.0);
        (a, w, p)
    });
    (-1.0..1.0_f64, term.clone(), term).prop_map(|(initial, t1, t2)| {
        let terms = [t1, t2];
        let at_zero: f64 = terms.iter().map(|&(a, _, p)| a * math::sin(p)).sum();
        Sines {
            bias: initial - at_zero,
            terms,
        }
    })
}

/// A reference joint motion: a posture in `[−1, 1]` rad plus two sines of up to 0.5 rad at up to
/// 2 rad/s.
fn reference() -> impl Strategy<Value = Sines> {
    let term = (0.0..0.5_f64, 0.3..2.0_f64, 0.0..6.3_f64);
    (-1.0..1.0_f64, term.clone(), term).prop_map(|(bias, t1, t2)| Sines {
        bias,
        terms: [t1, t2],
    })
}

fn case() -> impl Strategy<Value = Case> {
    (
        (-0.2..0.2_f64, -0.2..0.2_f64),
        disturbance(),
        disturbance(),
        reference(),
        reference(),
    )
        .prop_map(|((a, b), d1, d2, r1, r2)| Case {
            offset: Vector::<2>::new(a, b),
            disturbance: [d1, d2],
            reference: [r1, r2],
        })
}

/// What is known at the sample `t_k`, before the observer's update.
#[derive(Clone, Copy, Debug)]
struct Sample {
    t: f64,
    q: Vector<2>,
    /// `A_k = q̈(t_k)`, the true acceleration.
    accel: Vector<2>,
    /// `Δ_k`.
    delta: Vector<2>,
    /// `Δ̂_k = x̂3,k`.
    estimate: Vector<2>,
    /// `Δ̂_k = x̂3,k + z2,k−1` (the option).
    estimate_option: Vector<2>,
    /// `ε1,k = q_k − x̂1,k`.
    epsilon1: Vector<2>,
}

/// The worst errors over `t ∈ [T_SETTLE, t_end)` (maxima over both joints), and the bound checks.
#[derive(Clone, Copy, Debug, Default)]
struct Report {
    /// `max |q − x̂1|`.
    position: f64,
    /// `max |Δ̂ − Δ|`, `Δ̂ = x̂3`.
    disturbance: f64,
    /// `max |Δ̂ − Δ − (A_{k+1} − A_k)|`.
    residual: f64,
    /// `max |Δ̂ − Δ − (A_{k+1} − A_k)|` for `Δ̂ = x̂3 + z2`.
    residual_option: f64,
    /// `J = max |A_{k+1} − A_k| / Ts`.
    jerk: f64,
    /// `Ä = max |A_{k+1} − 2 A_k + A_{k−1}| / Ts²`.
    jerk_rate: f64,
    /// `max |w_k|` over the whole run, or NaN where `Ts` is too small to compute it.
    w_max: f64,
    /// The last sample time at which `|q − x̂1|` exceeded its bound (0 if never).
    settled_after: f64,
    /// How many sample checks failed (0 when the bounds hold).
    violations: usize,
    /// The first failed check: `(t, what, value, bound)`.
    first_violation: Option<(f64, &'static str, f64, f64)>,
}

fn rk4(model: &UnderwaterTwoLink, case: &Case, x: &JointState<2>, t: f64, h: f64) -> JointState<2> {
    let f = |t: f64, q: &Vector<2>, qd: &Vector<2>| {
        let u = case.torque(model, t, &JointState::new(*q, *qd));
        model.forward_dynamics(q, qd, &u).unwrap() + case.delta(t)
    };
    let (q, v) = (x.q, x.qd);
    let k1v = f(t, &q, &v);
    let k1q = v;
    let k2q = v + k1v * (h / 2.0);
    let k2v = f(t + h / 2.0, &(q + k1q * (h / 2.0)), &k2q);
    let k3q = v + k2v * (h / 2.0);
    let k3v = f(t + h / 2.0, &(q + k2q * (h / 2.0)), &k3q);
    let k4q = v + k3v * h;
    let k4v = f(t + h, &(q + k3q * h), &k4q);
    JointState::new(
        q + (k1q + k2q * 2.0 + k3q * 2.0 + k4q) * (h / 6.0),
        v + (k1v + k2v * 2.0 + k3v * 2.0 + k4v) * (h / 6.0),
    )
}

/// `max_k |w_k|`, with `x̂3*_k = (q_{k+2} − 2 q_{k+1} + q_k)/Ts² − a_k`,
/// `x̂4*_k = (x̂3*_{k+1} − x̂3*_k)/Ts`, `w_k = (x̂4*_{k+1} − x̂4*_k)/Ts` (crate docs) and
/// `a_k = A_k − Δ_k`. These fourth differences of `q` carry a round-off of about `16 ε |q| / Ts⁴`:
/// 4e-3 at `Ts = 1e-3`, but 40 at `Ts = 1e-4`, where NaN is returned instead.
fn perturbation_bound(samples: &[Sample], ts: f64) -> f64 {
    if ts < 5e-4 {
        return f64::NAN;
    }
    let x3 = |k: usize| {
        let (q0, q1, q2) = (samples[k].q, samples[k + 1].q, samples[k + 2].q);
        (q2 - q1 * 2.0 + q0) / (ts * ts) - (samples[k].accel - samples[k].delta)
    };
    let x4 = |k: usize| (x3(k + 1) - x3(k)) / ts;
    (0..samples.len() - 4)
        .map(|k| ((x4(k + 1) - x4(k)) / ts).amax())
        .fold(0.0, f64::max)
}

/// Runs the plant and two observers (both outputs) from `x̂3 = x̂4 = 0` for `t_end` at the period
/// `ts`, and checks the bounds on `[T_SETTLE, t_end)`.
fn simulate(case: &Case, ts: f64, substeps: u32, t_end: f64) -> Report {
    let model = UnderwaterTwoLink::paper();
    let gains = HostdoGains::paper();
    let mut obs = Hostdo::new(model, gains);
    let mut alt =
        Hostdo::new(model, gains).with_output(DisturbanceOutput::ThirdStatePlusCorrection);
    let mut x = case.initial_state();
    obs.reset(&x);
    alt.reset(&x);

    let n = (t_end / ts).round() as usize;
    let h = ts / f64::from(substeps);
    let mut samples = Vec::with_capacity(n + 1);
    for k in 0..=n {
        let t = k as f64 * ts;
        let u = case.torque(&model, t, &x);
        let delta = case.delta(t);
        samples.push(Sample {
            t,
            q: x.q,
            accel: model.forward_dynamics(&x.q, &x.qd, &u).unwrap() + delta,
            delta,
            estimate: obs.disturbance().unwrap(),
            estimate_option: alt.disturbance().unwrap(),
            epsilon1: x.q - obs.states()[0],
        });
        if k == n {
            break;
        }
        obs.update(&x, &u, ts).unwrap();
        alt.update(&x, &u, ts).unwrap();
        for j in 0..substeps {
            x = rk4(&model, case, &x, t + f64::from(j) * h, h);
        }
    }

    let mut r = Report {
        w_max: perturbation_bound(&samples, ts),
        ..Report::default()
    };
    let first = samples.iter().position(|s| s.t >= T_SETTLE).unwrap().max(1);
    let window = first..n;
    let mut q_max = 0.0_f64;
    for k in window.clone() {
        let (a_prev, a, a_next) = (samples[k - 1].accel, samples[k].accel, samples[k + 1].accel);
        r.jerk = r.jerk.max((a_next - a).amax() / ts);
        r.jerk_rate = r
            .jerk_rate
            .max((a_next - a * 2.0 + a_prev).amax() / (ts * ts));
        q_max = q_max.max(samples[k].q.amax());
    }
    let floor = 64.0 * f64::EPSILON * (1.0 + q_max);
    let position_bound = MARGIN * MU1 * ts.powi(4) + floor;
    let residual_bound = MARGIN * (MU3 + r.jerk_rate / 12.0) * ts * ts;
    let option_extra = gains.zeta2() * (MARGIN * MU1).sqrt() * ts * ts;
    let disturbance_bound = ts * r.jerk + residual_bound;
    r.settled_after = samples
        .iter()
        .rev()
        .find(|s| s.epsilon1.amax() > position_bound)
        .map_or(0.0, |s| s.t);
    for k in window {
        let s = samples[k];
        let lag = samples[k + 1].accel - s.accel;
        let checks = [
            ("|q − x̂1|", s.epsilon1.amax(), position_bound),
            ("|Δ̂ − Δ|", (s.estimate - s.delta).amax(), disturbance_bound),
            (
                "|Δ̂ − Δ − lag|",
                (s.estimate - s.delta - lag).amax(),
                residual_bound,
            ),
            (
                "|Δ̂opt − Δ − lag|",
                (s.estimate_option - s.delta - lag).amax(),
                residual_bound + option_extra,
            ),
        ];
        r.position = r.position.max(checks[0].1);
        r.disturbance = r.disturbance.max(checks[1].1);
        r.residual = r.residual.max(checks[2].1);
        r.residual_option = r.residual_option.max(checks[3].1);
        for (what, got, bound) in checks {
            if got.is_nan() || got > bound {
                r.violations += 1;
                r.first_violation.get_or_insert((s.t, what, got, bound));
            }
        }
    }
    r
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// The disturbance family keeps `|Δ̈| ≤ Σ a ω²` within its budget and `|Δ(0)| ≤ 1`, and the
    /// budget is below `ζ4`.
    #[test]
    fn the_disturbance_family_respects_its_budget(d in disturbance()) {
        prop_assert!(d.second_derivative_bound() <= DELTA_DDOT_MAX + 1e-12);
        prop_assert!(d.at(0.0).abs() <= 1.0 + 1e-12);
        prop_assert!(DELTA_DDOT_MAX < HostdoGains::paper().zeta4());
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    /// At `Ts = 1e-3`, from `x̂3 = x̂4 = 0`, every sample after 2 s satisfies the derived bounds,
    /// for both outputs; the precondition `|w| ≤ 1.5` of the constants holds.
    #[test]
    fn hostdo_converges_on_the_paper_arm_within_the_derived_bounds(case in case()) {
        let r = simulate(&case, 1e-3, 10, 4.0);
        prop_assert!(r.w_max <= W_MAX, "precondition |w| ≤ {} fails: {:?}", W_MAX, r);
        prop_assert_eq!(r.violations, 0, "{:?}", r);
        prop_assert!(r.settled_after < T_SETTLE);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3))]

    /// Shrinking `Ts` tenfold (1e-3 → 1e-4) keeps the bounds and shrinks the errors at the
    /// predicted orders: `|Δ̂ − Δ|` about tenfold (first order, the lag), the residual after the
    /// lag about a hundredfold (`Ts²`), and `|q − x̂1|` about ten-thousandfold (`Ts⁴`).
    #[test]
    fn errors_shrink_with_the_sample_period(case in case()) {
        let coarse = simulate(&case, 1e-3, 10, 3.0);
        let fine = simulate(&case, 1e-4, 2, 3.0);
        prop_assert!(coarse.w_max <= W_MAX, "{:?}", coarse);
        prop_assert_eq!(coarse.violations, 0, "{:?}", coarse);
        prop_assert_eq!(fine.violations, 0, "{:?}", fine);
        let ratio = |f: f64, c: f64| f / c;
        prop_assert!(ratio(fine.disturbance, coarse.disturbance) <= 0.2, "{:?} vs {:?}", fine, coarse);
        prop_assert!(ratio(fine.residual, coarse.residual) <= 0.03, "{:?} vs {:?}", fine, coarse);
        prop_assert!(ratio(fine.position, coarse.position) <= 1e-3, "{:?} vs {:?}", fine, coarse);
    }
}
