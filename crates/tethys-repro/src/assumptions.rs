//! Every assumption the reproduction rests on, with its NOTES reference, who chose it (the
//! paper, a reading of the paper, or the project) and the test that pins it.

/// Where an assumption comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    /// Printed in the paper and used as printed.
    Paper,
    /// The paper is contradictory or wrong here; NOTES resolves it.
    Resolved,
    /// The paper does not say; the project chose it.
    Chosen,
}

impl Source {
    /// `paper`, `resolved typo/gap`, `chosen by the project`.
    #[must_use]
    pub const fn as_str(self) -> &'static str {
        match self {
            Self::Paper => "paper",
            Self::Resolved => "resolved (NOTES)",
            Self::Chosen => "chosen by the project",
        }
    }
}

/// One assumption.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Assumption {
    /// What is assumed.
    pub statement: &'static str,
    /// The NOTES item(s).
    pub notes: &'static str,
    /// Who decided.
    pub source: Source,
    /// The test (crate and name) that pins it.
    pub pinned_by: &'static str,
}

/// All assumptions, in the order of the report.
pub const ASSUMPTIONS: &[Assumption] = &[
    Assumption {
        statement: "Reproduction scenario: T = 20 s, Ts = 0.01 s (N = 2000 samples), q(0) = (0.15, 0.15) rad, q̇(0) = 0, \
                    nominal model = true model. The paper states none of these; they were chosen by a scan for the case \
                    closest to the paper's magnitudes, and the sensitivity sweep below shows how much the claims depend on them.",
        notes: "22",
        source: Source::Chosen,
        pinned_by: "tethys-scenario `scenario_paper_is_the_reproduction_scenario_of_notes_22`; tests/it/repro.rs `golden_metrics_match`",
    },
    Assumption {
        statement: "Reference q_d1 = q_d2 = sin(0.5t) + cos(0.15t) − 1 rad and disturbance τ_edis,1 = τ_edis,2 = 0.5 + 1.5 sin t N·m, as printed.",
        notes: "22",
        source: Source::Paper,
        pinned_by: "tethys-sim `paper_trajectory_values_and_derivatives`",
    },
    Assumption {
        statement: "Masses m1 = m2 = 3.39 kg as printed (the rod mass ρ_m π (D/2)² L = 3.3929 kg, rounded), as point masses at the link tips.",
        notes: "3",
        source: Source::Paper,
        pinned_by: "tethys-plant `masses_are_printed_and_rod_masses_are_an_option`, `paper_is_table_1_as_printed`",
    },
    Assumption {
        statement: "Gravity G1 = (m1+m2) L1 g cos q1 + m2 L2 g cos(q1+q2) (the printed c2 is a typo); C(q, q̇) is n×n.",
        notes: "1, 2",
        source: Source::Resolved,
        pinned_by: "tethys-plant `gravity_uses_cos_q1`, `gravity_is_gradient_of_potential`",
    },
    Assumption {
        statement: "Buoyancy τ_B = −(ρ_f/ρ_m) G(q); drag: normal component only, ½ ρ_f C_D D v_n|v_n| per unit length, exact piecewise-polynomial integrals; \
                    τ_w = τ_D + τ_B on the left of (1), so drag dissipates.",
        notes: "4, 5, 6, 6b",
        source: Source::Resolved,
        pinned_by: "tethys-plant `worked_example_notes_6b`, `drag_is_dissipative`, `buoyancy_opposes_gravity`",
    },
    Assumption {
        statement: "The lumped disturbance is what is left over, Δ = q̈_true − M0⁻¹τ − f(x1, x2); it is recorded as the 'true Δ' to judge the observer.",
        notes: "7",
        source: Source::Resolved,
        pinned_by: "tethys-sim `exact_nominal_model_gives_the_inverse_inertia_times_the_external_torque`, `model_mismatch_is_part_of_delta`",
    },
    Assumption {
        statement: "Exponents l/p = l'/p' = 9/7 (Table 1 prints l = 7, p = 9, i.e. 7/9, which the text's 1 < l/p < 2 forbids), φ = 1.3.",
        notes: "8",
        source: Source::Resolved,
        pinned_by: "tethys-surfaces `table_1_literal_exponent_is_rejected_and_points_to_9_over_7`",
    },
    Assumption {
        statement: "NSM (A3): equivalent-control coefficient p'/(σ'0 l'), not the printed (p'/σ'0) l'.",
        notes: "9",
        source: Source::Resolved,
        pinned_by: "tethys-surfaces `nsm_equivalent_coefficient_is_p_over_sigma_l`",
    },
    Assumption {
        statement: "Baselines: reaching gain 20, γ = 2, η = 0.1 for all three; Controller 3 uses the NFTSM surface (6). Only the proposed \
                    controller subtracts Δ̂; the baselines (A2)–(A6) have no estimate term (the HOSTDO still runs beside them).",
        notes: "10",
        source: Source::Resolved,
        pinned_by: "tethys-controllers `paper_constructors_use_table_1`, `disturbance_compensation_defaults_and_option`",
    },
    Assumption {
        statement: "Adaptive law (9): one pair (α_i, β_i) per joint driven by |s_i|; u_re uses α_i, β_i with the vector norm ‖s‖; \
                    β̇ = 2κα̇, κ = 0.5; α(0) = β(0) = 0 (ω2, Φ2 not needed).",
        notes: "11",
        source: Source::Resolved,
        pinned_by: "tethys-controllers `per_joint_and_scalar_adaptation_differ_as_specified`, `reaching_term_uses_per_joint_alpha_and_the_vector_norm`",
    },
    Assumption {
        statement: "β multiplies the integral from outside, β(t) ∫ s/‖s‖ dt, as printed in (8) (the proof's ∫ β s/‖s‖ dt is an option).",
        notes: "12",
        source: Source::Resolved,
        pinned_by: "tethys-controllers `beta_placement_options_integrate_as_specified`",
    },
    Assumption {
        statement: "sign(0) = 0; s/‖s‖^{1/2} and s/‖s‖ are 0 at s = 0; no output is NaN or infinite for finite input.",
        notes: "13",
        source: Source::Resolved,
        pinned_by: "tethys-core `exact_zeros_and_extremes_are_finite`; tethys-controllers `every_controller_output_is_finite`",
    },
    Assumption {
        statement: "Disturbance estimate Δ̂ = x̂3, the HOSTDO's third state (the printed formula gives −(x̂3 + z2)).",
        notes: "14",
        source: Source::Resolved,
        pinned_by: "tethys-observers `printed_formula_is_the_negative_of_third_state_plus_correction`",
    },
    Assumption {
        statement: "HOSTDO gains ζ = (8, 22, 8, 2); start x̂1 = q(0), x̂2 = q̇(0), x̂3 = x̂4 = 0; f uses the measured state.",
        notes: "15",
        source: Source::Resolved,
        pinned_by: "tethys-observers `paper_gains_are_table_1`, `reset_starts_on_the_measurement_with_zero_disturbance`",
    },
    Assumption {
        statement: "Sampling: zero-order hold at Ts with t_k = k·Ts from an integer counter; the plant is classical RK4 with h = Ts/10, \
                    τ_edis evaluated at the stage times while τ is held.",
        notes: "20",
        source: Source::Chosen,
        pinned_by: "tethys-sim `the_order_within_a_period_and_the_sample_and_stage_times`, `rk4_converges_at_fourth_order`; tests/it/repro.rs `halving_the_rk4_step_barely_changes_the_metrics`",
    },
    Assumption {
        statement: "Order within a period: measure x_k; compute τ_k from the current Δ̂, α, β and integrals; advance observer, α, β and the \
                    integrals by one forward-Euler step of Ts; integrate the plant over [t_k, t_k+1) with τ_k held.",
        notes: "21",
        source: Source::Chosen,
        pinned_by: "tethys-sim `the_order_within_a_period_and_the_sample_and_stage_times`",
    },
    Assumption {
        statement: "Metrics (32) over the N controller samples k = 0 … N−1 of the true state: IAE = Σ|e|, RMSE = √mean e², ECI = Σ τ². \
                    IAE and ECI scale with 1/Ts, so the sample-invariant ∫|e| dt and ∫τ² dt are reported beside them.",
        notes: "23",
        source: Source::Chosen,
        pinned_by: "tethys-sim `hand_computed_metrics`, `integrals_are_sample_invariant_while_sums_are_not`",
    },
    Assumption {
        statement: "Steady state means t ≥ 2 s (max |e|, observer error): the default `metrics.transient` of the scenario files.",
        notes: "—",
        source: Source::Chosen,
        pinned_by: "tests/it/repro.rs `observer_error_after_two_seconds_is_below_the_stated_bound`",
    },
    Assumption {
        statement: "Claim thresholds, fixed before comparing with the paper: 'nearly overlaps' = rms(Δ̂−Δ) ≤ 10 % of rms(Δ); 'chattering-free' = \
                    total variation and sign reversals of Δτ each ≤ 10 % of every baseline's; ECI percentages 'reproduce' within 5 points; \
                    'reaching' = first time |e| ≤ 10 % of |e(0)|; the torque's high-frequency share is measured against a 0.1 s moving average.",
        notes: "—",
        source: Source::Chosen,
        pinned_by: "tethys-repro `claims::tests`",
    },
    Assumption {
        statement: "Gain conditions (10)–(11) are checked for Table 1 at the switching value α = β = 0.5, k1 = 15, k2 = 0.1, on the operating range \
                    |ė_i| ∈ [0.01, 1] rad/s with δ = 1 (the paper gives neither the range nor δ).",
        notes: "16, 17",
        source: Source::Chosen,
        pinned_by: "tethys-gains (crate doc example: Table 1 fails (10))",
    },
    Assumption {
        statement: "Mass mismatch: the nominal masses are 0.8 × the true ones (the true arm stays Table 1); nothing else changes.",
        notes: "22",
        source: Source::Chosen,
        pinned_by: "tethys-scenario `mass_mismatch_scales_only_the_nominal_masses`",
    },
];
