//! The physical parameters of the 2-DOF arm of Section 4 (Table 1).

use crate::Error;

/// Physical parameters of the two-link planar arm of Section 4, in SI units.
///
/// The masses are point masses at the link tips, as in the paper's `M`, `C` and `G` of eq. (31)
/// (NOTES 3). The diameters, the densities and the drag coefficient only enter the hydrodynamic
/// torques of Appendix A. The masses are plain parameters and are *not* derived from the geometry;
/// [`with_rod_masses`](Self::with_rod_masses) derives them when wanted.
///
/// The fields are public, so a value may hold anything; the model constructors
/// ([`TwoLinkArm::new`](crate::TwoLinkArm::new), [`UnderwaterTwoLink::new`](crate::UnderwaterTwoLink::new))
/// check it with [`validate`](Self::validate).
///
/// ```
/// use tethys_plant::TwoLinkParams;
///
/// let p = TwoLinkParams::paper();
/// assert_eq!(p.m1, 3.39);
/// assert!(p.validate().is_ok());
///
/// // A nominal model that under-estimates both masses by 20 %:
/// let nominal = p.with_mass_factor(0.8);
/// assert!((nominal.m2 - 2.712).abs() < 1e-12);
///
/// // Gravity may be switched off; a negative gravity is rejected.
/// assert!(TwoLinkParams { g: 0.0, ..p }.validate().is_ok());
/// assert!(TwoLinkParams { g: -9.8, ..p }.validate().is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct TwoLinkParams {
    /// Mass of link 1, a point mass at its tip, kg.
    pub m1: f64,
    /// Mass of link 2 (and its payload), a point mass at its tip, kg.
    pub m2: f64,
    /// Length of link 1, `L1`, m.
    pub l1: f64,
    /// Length of link 2, `L2`, m.
    pub l2: f64,
    /// Diameter of link 1, `D1`, m (drag only).
    pub d1: f64,
    /// Diameter of link 2, `D2`, m (drag only).
    pub d2: f64,
    /// Fluid density `ρ_f`, kg/m³ (drag and buoyancy).
    pub rho_fluid: f64,
    /// Arm material density `ρ_m`, kg/m³ (buoyancy, and [`with_rod_masses`](Self::with_rod_masses)).
    pub rho_arm: f64,
    /// Normal drag coefficient of a slender cylinder `C_D`, dimensionless. Zero switches drag off.
    pub drag_coeff: f64,
    /// Gravitational acceleration `g`, m/s², acting along −y (angles are from the horizontal).
    /// Zero switches gravity and buoyancy off.
    pub g: f64,
}

impl TwoLinkParams {
    /// Table 1 as printed: `m1 = m2 = 3.39` kg, `L1 = L2 = 1` m, `D1 = D2 = 0.04` m,
    /// `ρ_f = 1000` kg/m³, `ρ_m = 2700` kg/m³, `C_D = 0.6`, `g = 9.8` m/s².
    ///
    /// The masses are the printed, rounded 3.39 kg, not the rod mass 3.3929 kg (NOTES 3).
    #[must_use]
    pub const fn paper() -> Self {
        Self {
            m1: 3.39,
            m2: 3.39,
            l1: 1.0,
            l2: 1.0,
            d1: 0.04,
            d2: 0.04,
            rho_fluid: 1000.0,
            rho_arm: 2700.0,
            drag_coeff: 0.6,
            g: 9.8,
        }
    }

    /// Checks every field.
    ///
    /// The masses, lengths, diameters and densities must be positive and finite; the drag
    /// coefficient and `g` must be non-negative and finite.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] naming the first offending field, in declaration order.
    pub fn validate(&self) -> Result<(), Error> {
        const POSITIVE: &str = "must be positive and finite";
        const NON_NEGATIVE: &str = "must be non-negative and finite";
        let checks: [(&'static str, f64, bool, &'static str); 10] = [
            ("m1", self.m1, is_positive(self.m1), POSITIVE),
            ("m2", self.m2, is_positive(self.m2), POSITIVE),
            ("l1", self.l1, is_positive(self.l1), POSITIVE),
            ("l2", self.l2, is_positive(self.l2), POSITIVE),
            ("d1", self.d1, is_positive(self.d1), POSITIVE),
            ("d2", self.d2, is_positive(self.d2), POSITIVE),
            (
                "rho_fluid",
                self.rho_fluid,
                is_positive(self.rho_fluid),
                POSITIVE,
            ),
            ("rho_arm", self.rho_arm, is_positive(self.rho_arm), POSITIVE),
            (
                "drag_coeff",
                self.drag_coeff,
                is_non_negative(self.drag_coeff),
                NON_NEGATIVE,
            ),
            ("g", self.g, is_non_negative(self.g), NON_NEGATIVE),
        ];
        for (field, value, ok, reason) in checks {
            if !ok {
                return Err(Error::InvalidParameter {
                    field,
                    value,
                    reason,
                });
            }
        }
        Ok(())
    }

    /// A copy with both masses multiplied by `k`, for uncertainty studies (Assumption 1).
    /// Not validated; the model constructors validate.
    #[must_use]
    pub fn with_mass_factor(self, k: f64) -> Self {
        Self {
            m1: self.m1 * k,
            m2: self.m2 * k,
            ..self
        }
    }

    /// A copy with the masses `m1` and `m2`, kg. Not validated; the model constructors validate.
    #[must_use]
    pub fn with_masses(self, m1: f64, m2: f64) -> Self {
        Self { m1, m2, ..self }
    }

    /// A copy whose masses are derived from the geometry, as solid rods:
    /// `m_i = ρ_m π (D_i / 2)² L_i` (3.3929 kg for Table 1; NOTES 3). Not validated.
    #[must_use]
    pub fn with_rod_masses(self) -> Self {
        let rod = |d: f64, l: f64| self.rho_arm * core::f64::consts::PI * 0.25 * d * d * l;
        Self {
            m1: rod(self.d1, self.l1),
            m2: rod(self.d2, self.l2),
            ..self
        }
    }

    /// The buoyancy ratio `ρ_f / ρ_m` of Appendix A, so that `τ_B = −(ρ_f/ρ_m) G(q)`.
    #[must_use]
    pub fn buoyancy_ratio(&self) -> f64 {
        self.rho_fluid / self.rho_arm
    }
}

fn is_positive(x: f64) -> bool {
    x.is_finite() && x > 0.0
}

fn is_non_negative(x: f64) -> bool {
    x.is_finite() && x >= 0.0
}

#[cfg(test)]
mod tests;
