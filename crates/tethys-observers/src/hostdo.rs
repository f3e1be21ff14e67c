//! The higher-order super-twisting disturbance observer (HOSTDO) of Section 3.1, eq. (4)–(5).

use crate::{Error, Observer};
use tethys_core::{JointState, Vector, sig, sign};
use tethys_plant::Dynamics;

/// The four HOSTDO gains `ζ1..ζ4` of eq. (4): the corrections are `z1 = ζ1 ε1^[3/4]`,
/// `z2 = ζ2 ε1^[1/2]`, `z3 = ζ3 ε1^[1/4]` and `z4 = ζ4 sgn(ε1)`.
///
/// All four are positive and finite; [`HostdoGains::new`] checks that once. `ζ4` must exceed the
/// bound on `|Δ̈|` (each joint) for the error dynamics (5) to converge; in the sampled observer
/// the bound is on `Δ̈ + Ts·a⃛` (see the crate docs). The other three gains set the shape of the
/// convergence (NOTES 15).
///
/// ```
/// use tethys_observers::{Error, HostdoGains};
///
/// let paper = HostdoGains::paper();
/// assert_eq!((paper.zeta1(), paper.zeta2(), paper.zeta3(), paper.zeta4()), (8.0, 22.0, 8.0, 2.0));
/// assert!(matches!(
///     HostdoGains::new(8.0, 22.0, -8.0, 2.0),
///     Err(Error::InvalidParameter { name: "zeta3", .. })
/// ));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HostdoGains {
    zeta1: f64,
    zeta2: f64,
    zeta3: f64,
    zeta4: f64,
}

impl HostdoGains {
    /// The gains `(ζ1, ζ2, ζ3, ζ4)`.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] named `zeta1` … `zeta4` for the first gain that is not positive
    /// and finite.
    pub fn new(zeta1: f64, zeta2: f64, zeta3: f64, zeta4: f64) -> Result<Self, Error> {
        Ok(Self {
            zeta1: Error::check_positive("zeta1", zeta1)?,
            zeta2: Error::check_positive("zeta2", zeta2)?,
            zeta3: Error::check_positive("zeta3", zeta3)?,
            zeta4: Error::check_positive("zeta4", zeta4)?,
        })
    }

    /// The gains of Table 1, `ζ = (8, 22, 8, 2)` (NOTES 15).
    #[must_use]
    pub const fn paper() -> Self {
        Self {
            zeta1: 8.0,
            zeta2: 22.0,
            zeta3: 8.0,
            zeta4: 2.0,
        }
    }

    /// `ζ1`, the gain of `ε1^[3/4]` in the `x̂1` equation.
    #[must_use]
    pub const fn zeta1(&self) -> f64 {
        self.zeta1
    }

    /// `ζ2`, the gain of `ε1^[1/2]` in the `x̂2` equation, rad^{1/2}/s².
    #[must_use]
    pub const fn zeta2(&self) -> f64 {
        self.zeta2
    }

    /// `ζ3`, the gain of `ε1^[1/4]` in the `x̂3` equation.
    #[must_use]
    pub const fn zeta3(&self) -> f64 {
        self.zeta3
    }

    /// `ζ4`, the gain of `sgn(ε1)` in the `x̂4` equation, rad/s⁴: an upper bound on the `|Δ̈|` the
    /// observer can follow.
    #[must_use]
    pub const fn zeta4(&self) -> f64 {
        self.zeta4
    }

    /// The corrections `[z1, z2, z3, z4]` of eq. (4) for the output error `ε1 = x1 − x̂1`.
    ///
    /// Every component is finite for finite `ε1`, and all four are exactly 0 at `ε1 = 0`
    /// (`sign(0) = 0`, NOTES 13).
    #[must_use]
    pub fn corrections<const N: usize>(&self, epsilon1: &Vector<N>) -> [Vector<N>; 4] {
        [
            epsilon1.map(|e| self.zeta1 * sig(e, 0.75)),
            epsilon1.map(|e| self.zeta2 * sig(e, 0.5)),
            epsilon1.map(|e| self.zeta3 * sig(e, 0.25)),
            epsilon1.map(|e| self.zeta4 * sign(e)),
        ]
    }
}

/// Which quantity [`Hostdo`] reports as the lumped-disturbance estimate `Δ̂` (NOTES 14).
///
/// With the `serde` feature it is written `"x3"` or `"x3+z2"`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum DisturbanceOutput {
    /// `Δ̂ = x̂3`, the observer's third state, which estimates `x3 = Δ` (the default).
    #[default]
    #[cfg_attr(feature = "serde", serde(rename = "x3"))]
    ThirdState,
    /// `Δ̂ = x̂3 + z2 = x̂3 + ζ2 ε1^[1/2]`: the third state plus the correction that enters the
    /// `x̂2` equation alongside it. This is the negative of the paper's printed formula
    /// `Δ̂ = −ζ2 ε1^[1/2] + v1`. The `ε1` is that of the latest [`update`](Observer::update),
    /// one sample old when the controller reads it.
    #[cfg_attr(feature = "serde", serde(rename = "x3+z2"))]
    ThirdStatePlusCorrection,
}

/// The higher-order super-twisting disturbance observer of eq. (4), sampled by forward Euler.
///
/// With `x1 = q`, `x2 = q̇`, `x3 = Δ` and `x4 = Δ̇` (eq. (2)), the observer is
///
/// ```text
/// x̂1' = x̂2 + z1
/// x̂2' = x̂3 + M0⁻¹(x1) u + f(x1, x2) + z2
/// x̂3' = x̂4 + z3
/// x̂4' = z4
/// ```
///
/// with `ε1 = x1 − x̂1` and `z1 = ζ1 ε1^[3/4]`, `z2 = ζ2 ε1^[1/2]`, `z3 = ζ3 ε1^[1/4]`,
/// `z4 = ζ4 sgn(ε1)`. `M0⁻¹u + f = M0⁻¹(u − C0 x2 − G0 − τ_w0)` is the nominal model's forward
/// dynamics at the *measured* `(q, q̇)` (NOTES 7, 15): [`Dynamics::forward_dynamics`] of the
/// owned model `D`. The output-error dynamics are then exactly eq. (5), a third-order
/// super-twisting (Levant) differentiator error system driven by `Δ̈`.
///
/// # Sampling (NOTES 20–21)
///
/// Each [`update`](Observer::update)`(x_k, τ_k, Ts)` is one forward-Euler step of `Ts`, after the
/// controller has read [`disturbance`](Observer::disturbance) and computed `τ_k`. All four
/// corrections use the same `ε1,k = q_k − x̂1,k`.
///
/// The Euler step makes `x̂3` estimate `Δ` with a lag of one sample of the total acceleration
/// `A = q̈`: after convergence, `Δ̂_k − Δ_k ≈ A_{k+1} − A_k ≈ Ts·d³q/dt³`, and `|q − x̂1| = O(Ts⁴)`.
/// The crate documentation derives both.
///
/// # Failures
///
/// [`update`](Observer::update) is all-or-nothing: it validates `Ts` and the input, evaluates the
/// nominal model and computes the new state, and commits it only if everything succeeded and is
/// finite. A failing nominal model ([`Error::Plant`]) or a non-finite result
/// ([`Error::NonFiniteResult`]) leaves the state as it was, so the caller may retry, reset or
/// stop.
///
/// # Example
///
/// ```
/// use tethys_core::{JointState, Matrix, Vector};
/// use tethys_observers::{DisturbanceOutput, Hostdo, HostdoGains, Observer};
/// use tethys_plant::Dynamics;
///
/// /// A unit inertia with no bias: q̈ = τ.
/// struct UnitMass;
/// impl Dynamics<1> for UnitMass {
///     fn mass_matrix(&self, _q: &Vector<1>) -> Matrix<1> { Matrix::<1>::identity() }
///     fn coriolis_matrix(&self, _q: &Vector<1>, _qd: &Vector<1>) -> Matrix<1> { Matrix::<1>::zeros() }
///     fn gravity(&self, _q: &Vector<1>) -> Vector<1> { Vector::<1>::zeros() }
/// }
///
/// let mut obs = Hostdo::new(UnitMass, HostdoGains::paper())
///     .with_output(DisturbanceOutput::ThirdState);
/// obs.reset(&JointState::new(Vector::<1>::new(0.1), Vector::<1>::zeros()));
/// assert_eq!(obs.disturbance(), Some(Vector::<1>::zeros()));
/// // The state is [x̂1, x̂2, x̂3, x̂4].
/// assert_eq!(obs.states()[0], Vector::<1>::new(0.1));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hostdo<D, const N: usize> {
    model: D,
    gains: HostdoGains,
    /// The gains of each joint: `gains` on every joint unless set by `with_joint_gains`.
    joint_gains: [HostdoGains; N],
    output: DisturbanceOutput,
    /// `x̂1`, rad.
    position: Vector<N>,
    /// `x̂2`, rad/s.
    velocity: Vector<N>,
    /// `x̂3`, rad/s².
    disturbance: Vector<N>,
    /// `x̂4`, rad/s³.
    disturbance_rate: Vector<N>,
    /// `ε1` of the latest update (0 after a reset).
    innovation: Vector<N>,
}

impl<D: Dynamics<N>, const N: usize> Hostdo<D, N> {
    /// A HOSTDO with the nominal model `model` (`M0`, `C0`, `G0`, `τ_w0` of Assumption 1) and the
    /// gains `gains`, reporting [`DisturbanceOutput::ThirdState`].
    ///
    /// The state starts at zero; call [`reset`](Observer::reset) with the initial measurement
    /// before the first update (NOTES 15).
    #[must_use]
    pub fn new(model: D, gains: HostdoGains) -> Self {
        Self {
            model,
            gains,
            joint_gains: [gains; N],
            output: DisturbanceOutput::ThirdState,
            position: Vector::zeros(),
            velocity: Vector::zeros(),
            disturbance: Vector::zeros(),
            disturbance_rate: Vector::zeros(),
            innovation: Vector::zeros(),
        }
    }

    /// The same observer, reporting `output` as `Δ̂` (NOTES 14).
    #[must_use]
    pub fn with_output(self, output: DisturbanceOutput) -> Self {
        Self { output, ..self }
    }

    /// The same observer with gains of its own on each joint: joint `i` uses `gains[i]` in
    /// eq. (4). Each `HostdoGains` was validated when it was made, and the observer is decoupled
    /// per joint in its corrections, so nothing else changes; with `N` equal gains it is the
    /// observer of [`new`](Self::new), to the bit.
    ///
    /// ```
    /// use tethys_observers::{Hostdo, HostdoGains};
    /// use tethys_plant::TwoLinkArm;
    ///
    /// // A larger ζ4 on the second joint, which carries the larger disturbance.
    /// let second = HostdoGains::new(8.0, 22.0, 8.0, 6.0)?;
    /// let obs = Hostdo::<_, 2>::new(TwoLinkArm::paper(), HostdoGains::paper())
    ///     .with_joint_gains([HostdoGains::paper(), second]);
    /// assert_eq!(obs.joint_gains()[1].zeta4(), 6.0);
    /// # Ok::<(), tethys_observers::Error>(())
    /// ```
    #[must_use]
    pub fn with_joint_gains(self, gains: [HostdoGains; N]) -> Self {
        Self {
            joint_gains: gains,
            ..self
        }
    }

    /// The gains of each joint (all equal to [`gains`](Self::gains) unless set by
    /// [`with_joint_gains`](Self::with_joint_gains)).
    #[must_use]
    pub fn joint_gains(&self) -> &[HostdoGains; N] {
        &self.joint_gains
    }

    /// The nominal model.
    #[must_use]
    pub fn model(&self) -> &D {
        &self.model
    }

    /// The gains `ζ1..ζ4` given to [`new`](Self::new) (every joint's, unless
    /// [`with_joint_gains`](Self::with_joint_gains) set others; see
    /// [`joint_gains`](Self::joint_gains)).
    #[must_use]
    pub fn gains(&self) -> &HostdoGains {
        &self.gains
    }

    /// Which quantity is reported as `Δ̂`.
    #[must_use]
    pub fn output(&self) -> DisturbanceOutput {
        self.output
    }

    /// The state estimate `(x̂1, x̂2)` (eq. (4)): position (rad) and velocity (rad/s). The closed
    /// loop feeds the measured state back, never this one ([`Observer`]).
    #[must_use]
    pub fn estimate(&self) -> JointState<N> {
        JointState::new(self.position, self.velocity)
    }

    /// The full observer state `[x̂1, x̂2, x̂3, x̂4]`: position (rad), velocity (rad/s), lumped
    /// disturbance (rad/s²) and its rate (rad/s³).
    #[must_use]
    pub fn states(&self) -> [Vector<N>; 4] {
        [
            self.position,
            self.velocity,
            self.disturbance,
            self.disturbance_rate,
        ]
    }

    /// `x̂3`, the estimate of `Δ`, rad/s², whichever [`DisturbanceOutput`] is chosen.
    #[must_use]
    pub fn third_state(&self) -> Vector<N> {
        self.disturbance
    }

    /// `x̂4`, the estimate of `Δ̇`, rad/s³.
    #[must_use]
    pub fn fourth_state(&self) -> Vector<N> {
        self.disturbance_rate
    }

    /// The output error `ε1 = q_k − x̂1,k` used by the latest update, rad (0 after a reset).
    #[must_use]
    pub fn innovation(&self) -> Vector<N> {
        self.innovation
    }

    /// The corrections `[z1, z2, z3, z4]` of the latest update.
    #[must_use]
    pub fn corrections(&self) -> [Vector<N>; 4] {
        self.joint_corrections(&self.innovation)
    }

    /// The corrections of eq. (4) for `epsilon1`, joint `i` with its own gains.
    fn joint_corrections(&self, epsilon1: &Vector<N>) -> [Vector<N>; 4] {
        let g = &self.joint_gains;
        [
            Vector::from_fn(|i, _| g[i].zeta1 * sig(epsilon1[i], 0.75)),
            Vector::from_fn(|i, _| g[i].zeta2 * sig(epsilon1[i], 0.5)),
            Vector::from_fn(|i, _| g[i].zeta3 * sig(epsilon1[i], 0.25)),
            Vector::from_fn(|i, _| g[i].zeta4 * sign(epsilon1[i])),
        ]
    }

    /// Restarts the observer from the measured state `x0` with a known disturbance `delta0`
    /// (rad/s²) and rate `delta_rate0` (rad/s³): `x̂ = (q0, q̇0, Δ0, Δ̇0)`. With zero `delta0`
    /// and `delta_rate0` this is [`reset`](Observer::reset).
    pub fn reset_with_disturbance(
        &mut self,
        x0: &JointState<N>,
        delta0: &Vector<N>,
        delta_rate0: &Vector<N>,
    ) {
        self.position = x0.q;
        self.velocity = x0.qd;
        self.disturbance = *delta0;
        self.disturbance_rate = *delta_rate0;
        self.innovation = Vector::zeros();
    }
}

/// `Err(NonFinite { what })` unless every component of `v` is finite.
fn check_finite<const N: usize>(what: &'static str, v: &Vector<N>) -> Result<(), Error> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(Error::NonFinite { what })
    }
}

fn all_finite<const N: usize>(vs: &[Vector<N>]) -> bool {
    vs.iter().all(|v| v.iter().all(|x| x.is_finite()))
}

impl<D: Dynamics<N>, const N: usize> Observer<N> for Hostdo<D, N> {
    /// `x̂1 = q0`, `x̂2 = q̇0`, `x̂3 = x̂4 = 0` (NOTES 15).
    fn reset(&mut self, x0: &JointState<N>) {
        self.reset_with_disturbance(x0, &Vector::zeros(), &Vector::zeros());
    }

    /// One forward-Euler step of eq. (4) over `ts`, with `ε1 = q − x̂1` from the measured `q` and
    /// `M0⁻¹u + f` from the nominal model at the measured `(q, q̇)` and the torque `τ_k`.
    ///
    /// # Errors
    ///
    /// - [`Error::InvalidParameter`] named `ts` unless `ts` is positive and finite;
    /// - [`Error::NonFinite`] for a NaN or infinite measured position, velocity or torque;
    /// - [`Error::Plant`] when the nominal model fails (its mass matrix is not positive definite);
    /// - [`Error::NonFiniteResult`] when the nominal acceleration or the new state overflows.
    ///
    /// On error the state is unchanged.
    fn update(&mut self, measured: &JointState<N>, tau: &Vector<N>, ts: f64) -> Result<(), Error> {
        let ts = Error::check_positive("ts", ts)?;
        check_finite("measured joint position", &measured.q)?;
        check_finite("measured joint velocity", &measured.qd)?;
        check_finite("torque", tau)?;

        // M0⁻¹ u + f(x1, x2) = M0⁻¹ (u − C0 q̇ − G0 − τ_w0), at the measured (q, q̇).
        let nominal = self
            .model
            .forward_dynamics(&measured.q, &measured.qd, tau)?;
        if !all_finite(&[nominal]) {
            return Err(Error::NonFiniteResult {
                what: "nominal acceleration",
            });
        }

        let epsilon1 = measured.q - self.position;
        let [z1, z2, z3, z4] = self.joint_corrections(&epsilon1);
        let next = [
            self.position + (self.velocity + z1) * ts,
            self.velocity + (self.disturbance + nominal + z2) * ts,
            self.disturbance + (self.disturbance_rate + z3) * ts,
            self.disturbance_rate + z4 * ts,
        ];
        if !all_finite(&next) {
            return Err(Error::NonFiniteResult {
                what: "observer state",
            });
        }
        let [position, velocity, disturbance, disturbance_rate] = next;
        self.position = position;
        self.velocity = velocity;
        self.disturbance = disturbance;
        self.disturbance_rate = disturbance_rate;
        self.innovation = epsilon1;
        Ok(())
    }

    /// `Δ̂` per [`DisturbanceOutput`]: `x̂3` (default) or `x̂3 + ζ2 ε1^[1/2]`.
    fn disturbance(&self) -> Option<Vector<N>> {
        Some(match self.output {
            DisturbanceOutput::ThirdState => self.disturbance,
            DisturbanceOutput::ThirdStatePlusCorrection => {
                let g = &self.joint_gains;
                self.disturbance
                    + Vector::<N>::from_fn(|i, _| g[i].zeta2 * sig(self.innovation[i], 0.5))
            }
        })
    }
}

#[cfg(test)]
mod tests;
