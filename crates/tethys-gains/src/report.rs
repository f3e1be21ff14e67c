//! The checker's report: every inequality of (10)–(11), the matrices `Ω`, `Ψ`, `Q` with robust
//! definiteness verdicts, the rates (25), the minimal gains, a plain-language summary and the
//! caveats; rendered as text or JSON.

use core::fmt;
use std::fmt::Write as _;

use crate::bounds::{GainBounds, Gains, OperatingRange};
use crate::certificate::{QRange, Rates};
use crate::conditions::{Inequality, conditions_10, conditions_11, names};
use crate::definiteness::{Definiteness, check_positive_definite};
use crate::error::Error;
use crate::matrices::{OmegaEntries, PsiEntries};
use crate::minimal::{DEFAULT_MARGIN, MinimalGains, minimal_gains};

/// The caveats that every report carries: what the certificate does not cover.
pub const CAVEATS: [&str; 4] = [
    "Frozen gains: the proof differentiates V1 as if P, alpha and beta were constant (the P-dot, \
     alpha-dot and beta-dot terms are missing), so the certificate covers the frozen-gain system \
     only; a fast-varying P is not covered (NOTES 18).",
    "Not at edot_i = 0: P = sigma2 (l/p) |edot|^(l/p - 1) vanishes there, so lambda_m > 0 holds \
     only on an operating range |edot_i| in [a, b] with a > 0 (NOTES 17).",
    "Sufficient, not necessary: (10) implies Omega > 0 and (11) implies Psi > 0, but they are \
     conservative; the matrix verdicts are the sharper test (NOTES 19).",
    "Adaptation start: at alpha = beta = 0, Omega = 0 and psi11 = 0, so neither Omega nor Psi is \
     definite and nothing is certified until alpha and beta have grown (NOTES 18).",
];

/// A matrix of the certificate, its entries and its definiteness verdict.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct MatrixCheck<E> {
    /// The entries, as printed after (19).
    pub entries: E,
    /// The robust verdict (NOTES 19).
    pub definiteness: Definiteness,
}

/// The overall verdict of a report.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Verdict {
    /// `Ω`, `Ψ` and `Q` are positive definite, and every number behind that and the rates (25)
    /// is a normal f64: the frozen-gain certificate exists.
    Certified,
    /// At least one of `Ω`, `Ψ`, `Q` is not positive definite.
    NotCertified,
    /// A number the verdict rests on is `NaN`, underflows, or contradicts another (the
    /// inequalities hold but the matrix test disagrees): no verdict is given, and
    /// [`Report::undecided_reason`] says why.
    CannotDecide,
}

/// The full report of the gain checker. Build it with [`check`] or [`Report::new`].
///
/// Serialised as JSON it has, among others, the fields `conditions_10`, `conditions_11` (lists of
/// `{name, lhs, threshold, holds, …}`), `omega_pd`, `psi_pd`, `q_pd`, `omega_min_eig`,
/// `psi_min_eig` (numbers or `null`) and `all_hold`.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Report {
    /// The bounds used.
    pub bounds: GainBounds,
    /// The operating range of `|ė|` the bounds come from, if they were given that way.
    pub operating_range: Option<OperatingRange>,
    /// The gains checked.
    pub gains: Gains,
    /// The inequalities of (10), evaluated.
    pub conditions_10: [Inequality; 4],
    /// The inequalities of (11), evaluated.
    pub conditions_11: [Inequality; 5],
    /// Every inequality of (10) holds.
    pub holds_10: bool,
    /// Every inequality of (11) holds.
    pub holds_11: bool,
    /// Every inequality of (10) and of (11) holds.
    pub all_hold: bool,
    /// `Ω` of (19).
    pub omega: MatrixCheck<OmegaEntries>,
    /// `Ψ` of (19).
    pub psi: MatrixCheck<PsiEntries>,
    /// `Q` of (22)–(23) over `P ∈ [λ_m, λ_M]`.
    pub q: QRange,
    /// `Ω > 0`.
    pub omega_pd: bool,
    /// `Ψ > 0`.
    pub psi_pd: bool,
    /// `Q(P) > 0` for every `P ∈ [λ_m, λ_M]`.
    pub q_pd: bool,
    /// `λ_min(Ω)`, when `Ω > 0`.
    pub omega_min_eig: Option<f64>,
    /// `λ_min(Ψ)`, when `Ψ > 0`.
    pub psi_min_eig: Option<f64>,
    /// `Ω`, `Ψ` and `Q` are all positive definite: the frozen-gain Lyapunov certificate of
    /// Theorem 1 exists, whether or not the printed inequalities hold.
    pub certified: bool,
    /// The rates of (25), when [`certified`](Self::certified).
    pub rates: Option<Rates>,
    /// Certified, not certified, or cannot decide (then `certified` is `false`).
    pub verdict: Verdict,
    /// Why the verdict cannot be decided, when [`verdict`](Self::verdict) is
    /// [`Verdict::CannotDecide`].
    pub undecided_reason: Option<String>,
    /// The smallest `β`, `k1`, `k2` for these bounds and this `α` (when `α > 0`).
    pub minimal_gains: Option<MinimalGains>,
    /// Plain-language findings: which conditions fail and by how much.
    pub summary: Vec<String>,
    /// What the certificate does not cover ([`CAVEATS`]).
    pub caveats: Vec<&'static str>,
}

/// Checks `gains` against the bounds: the report with the default margin for the suggested gains.
///
/// ```
/// use tethys_gains::{check, GainBounds, Gains};
/// // NOTES 19: positive definite although (10) asks for k2 > 16.
/// let r = check(&GainBounds::new(1.0, 1.0, 0.1)?, &Gains::new(1.0, 100.0, 1.0, 6.0)?)?;
/// assert!(!r.holds_10 && r.omega_pd && r.psi_pd && r.certified);
/// # Ok::<(), tethys_gains::Error>(())
/// ```
///
/// # Errors
/// [`Error::NonFinite`] if the inputs are so extreme that a matrix entry overflows f64.
pub fn check(bounds: &GainBounds, gains: &Gains) -> Result<Report, Error> {
    Report::new(*bounds, None, *gains, DEFAULT_MARGIN)
}

impl Report {
    /// The report for `gains` under `bounds` (which came from `operating_range`, if given), with
    /// minimal gains suggested `margin` above their thresholds.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for a bad `margin`; [`Error::NonFinite`] if a matrix entry
    /// overflows f64.
    pub fn new(
        bounds: GainBounds,
        operating_range: Option<OperatingRange>,
        gains: Gains,
        margin: f64,
    ) -> Result<Self, Error> {
        crate::error::check_positive("margin", margin)?;
        crate::scale::check_no_underflow(&bounds, &gains)?;
        let conditions_10 = conditions_10(&bounds, &gains);
        let conditions_11 = conditions_11(&bounds, &gains);
        let holds_10 = conditions_10.iter().all(|c| c.holds);
        let holds_11 = conditions_11.iter().all(|c| c.holds);

        let omega_entries = OmegaEntries::new(&bounds, &gains);
        let psi_entries = PsiEntries::new(&bounds, &gains);
        let omega_m = omega_entries.matrix();
        let psi_m = psi_entries.matrix();
        if !omega_m.iter().all(|x| x.is_finite()) {
            return Err(Error::NonFinite {
                what: "an entry of Omega",
            });
        }
        if !psi_m.iter().all(|x| x.is_finite()) {
            return Err(Error::NonFinite {
                what: "an entry of Psi",
            });
        }
        let q = QRange::new(&bounds, &gains);
        if !q
            .matrix_at_lambda_max
            .iter()
            .chain(q.matrix_at_lambda_min.iter())
            .flatten()
            .all(|x| x.is_finite())
        {
            return Err(Error::NonFinite {
                what: "an entry of Q",
            });
        }
        let omega = MatrixCheck {
            entries: omega_entries,
            definiteness: check_positive_definite(&omega_m),
        };
        let psi = MatrixCheck {
            entries: psi_entries,
            definiteness: check_positive_definite(&psi_m),
        };
        let omega_pd = omega.definiteness.positive_definite;
        let psi_pd = psi.definiteness.positive_definite;
        let q_pd = q.positive_definite;
        let pd = omega_pd && psi_pd && q_pd;
        let rates = match (
            omega.definiteness.min_eig,
            psi.definiteness.min_eig,
            q.min_eig,
        ) {
            (Some(o), Some(p), Some(qmin)) if pd => Some(Rates::new(o, p, qmin, q.max_eig)),
            _ => None,
        };
        let undecided_reason = undecided(
            &conditions_10,
            &conditions_11,
            holds_10 && holds_11,
            [
                ("Omega", &omega.definiteness),
                ("Psi", &psi.definiteness),
                ("Q(lambda_m)", &q.at_lambda_min),
                ("Q(lambda_M)", &q.at_lambda_max),
            ],
            rates.as_ref(),
        );
        let verdict = match (&undecided_reason, pd) {
            (Some(_), _) => Verdict::CannotDecide,
            (None, true) => Verdict::Certified,
            (None, false) => Verdict::NotCertified,
        };
        let certified = verdict == Verdict::Certified;
        let rates = rates.filter(|_| certified);
        let minimal_gains = if gains.alpha() > 0.0 {
            minimal_gains(&bounds, gains.alpha(), margin).ok()
        } else {
            None
        };
        let mut report = Self {
            bounds,
            operating_range,
            gains,
            conditions_10,
            conditions_11,
            holds_10,
            holds_11,
            all_hold: holds_10 && holds_11,
            omega,
            psi,
            q,
            omega_pd,
            psi_pd,
            q_pd,
            omega_min_eig: omega.definiteness.min_eig,
            psi_min_eig: psi.definiteness.min_eig,
            certified,
            rates,
            verdict,
            undecided_reason,
            minimal_gains,
            summary: Vec::new(),
            caveats: CAVEATS.to_vec(),
        };
        report.summary = report.findings();
        Ok(report)
    }

    /// The report for gains on an operating range `|ė_i| ∈ [a, b]` (NOTES 17).
    ///
    /// # Errors
    /// As [`OperatingRange::bounds`] and [`Report::new`].
    pub fn for_operating_range(
        range: OperatingRange,
        delta: f64,
        gains: Gains,
        margin: f64,
    ) -> Result<Self, Error> {
        Self::new(range.bounds(delta)?, Some(range), gains, margin)
    }

    /// Every inequality, (10) first.
    pub fn inequalities(&self) -> impl Iterator<Item = &Inequality> {
        self.conditions_10.iter().chain(self.conditions_11.iter())
    }

    /// The report as text for a terminal (the same as its `Display`).
    #[must_use]
    pub fn render_text(&self) -> String {
        self.to_string()
    }

    fn findings(&self) -> Vec<String> {
        let mut out = Vec::new();
        let (a, b) = (self.gains.alpha(), self.gains.beta());
        if let Some(reason) = &self.undecided_reason {
            out.push(format!(
                "Cannot decide: {reason}. No verdict is given and nothing is certified; \
                 rescale the inputs."
            ));
            return out;
        }
        if self.all_hold {
            out.push(
                "All inequalities of (10) and (11) hold, so Omega > 0 and Psi > 0 (Theorem 1)."
                    .to_owned(),
            );
        } else {
            for (label, list) in [
                ("(10)", &self.conditions_10[..]),
                ("(11)", &self.conditions_11[..]),
            ] {
                let failed = list.iter().filter(|c| !c.holds).count();
                if failed > 0 {
                    out.push(format!(
                        "{label} fails: {failed} of its {} inequalities {}.",
                        list.len(),
                        if failed == 1 {
                            "does not hold"
                        } else {
                            "do not hold"
                        }
                    ));
                }
            }
            for c in self.inequalities().filter(|c| !c.holds) {
                out.push(describe_failure(c));
            }
        }
        if let Some(c) = self
            .conditions_10
            .iter()
            .find(|c| c.name == names::K2_10 && !c.holds)
        {
            let k1 = self.gains.k1();
            if k1 > 0.0 && c.lhs > 0.0 {
                let needed = c.lhs / (16.0 * k1 * k1);
                let mut line = format!(
                    "(10)'s k2 bound 16 k1^2 lambda_M^4/lambda_m^3 is at least 16 k1^2 lambda_M \
                     (equality when lambda_m = lambda_M), so with k1 = {} and k2 = {} it can only \
                     hold if lambda_M < k2/(16 k1^2) = {}",
                    num(k1),
                    num(c.lhs),
                    sci(needed)
                );
                if let Some(r) = &self.operating_range {
                    let _ = write!(
                        line,
                        ", that is |edot| < {} rad/s for sigma2 = {}, l/p = {}",
                        sci(r.edot_at_gain(needed)),
                        num(r.sigma2()),
                        num(r.lp())
                    );
                }
                line.push_str(" (NOTES 16).");
                out.push(line);
            }
        }
        if a == 0.0 && b == 0.0 {
            out.push(
                "alpha = beta = 0 (the start of adaptation): Omega = 0 and psi11 = 0, so neither \
                 Omega nor Psi is definite."
                    .to_owned(),
            );
        }
        for (name, pd, holds, cond, d) in [
            (
                "Omega",
                self.omega_pd,
                self.holds_10,
                "(10)",
                &self.omega.definiteness,
            ),
            (
                "Psi",
                self.psi_pd,
                self.holds_11,
                "(11)",
                &self.psi.definiteness,
            ),
        ] {
            match (pd, holds) {
                (true, false) => out.push(format!(
                    "{name} is positive definite (scaled min eigenvalue {}) although {cond} fails: \
                     the printed conditions are sufficient, not necessary (NOTES 19).",
                    opt(d.scaled_min_eig)
                )),
                (false, _) => out.push(format!(
                    "{name} is not positive definite{}.",
                    match d.scaled_min_eig {
                        Some(e) => format!(" (scaled min eigenvalue {})", sci(e)),
                        None => " (a diagonal entry is not positive)".to_owned(),
                    }
                )),
                (true, true) => {}
            }
        }
        if !self.q_pd {
            out.push("Q is not positive definite on all of [lambda_m, lambda_M].".to_owned());
        }
        match &self.rates {
            Some(r) => out.push(format!(
                "Frozen-gain certificate: Omega, Psi and Q are positive definite; V1-dot <= \
                 -rho1 V1^(1/2) - rho2 V1 with rho1 = {} and rho2 = {} (settling time <= 2 \
                 V1(0)^(1/2) / rho1).",
                sci(r.rho1),
                sci(r.rho2)
            )),
            None => out.push(
                "No Lyapunov certificate: Theorem 1's proof needs Omega, Psi and Q positive \
                 definite."
                    .to_owned(),
            ),
        }
        out
    }
}

/// Why the numbers of a report cannot decide its verdict, if they cannot: a `NaN` in an
/// inequality, a definiteness test whose numbers are `NaN` or underflow, the inequalities
/// holding while the matrix test says `Ω` or `Ψ` is not positive definite, or a rate that is
/// not a positive normal number.
fn undecided(
    c10: &[Inequality],
    c11: &[Inequality],
    all_hold: bool,
    matrices: [(&str, &Definiteness); 4],
    rates: Option<&Rates>,
) -> Option<String> {
    if let Some(c) = c10
        .iter()
        .chain(c11)
        .find(|c| c.lhs.is_nan() || c.threshold.is_nan())
    {
        return Some(format!("the inequality {} evaluates to NaN", c.name));
    }
    if let Some((name, _)) = matrices.iter().find(|(_, d)| !d.decided) {
        return Some(format!(
            "the definiteness of {name} cannot be decided in f64 (its smallest eigenvalue is \
             NaN or underflows)"
        ));
    }
    if all_hold && let Some((name, _)) = matrices[..2].iter().find(|(_, d)| !d.positive_definite) {
        return Some(format!(
            "(10) and (11) hold, which implies Omega > 0 and Psi > 0, but the f64 test finds \
             {name} not positive definite, so rounding decides"
        ));
    }
    let r = rates?;
    [
        ("rho1", r.rho1),
        ("rho1 as printed", r.rho1_printed),
        ("rho1 sharper", r.rho1_sharp),
        ("rho2", r.rho2),
    ]
    .iter()
    .find(|(_, v)| !(v.is_normal() && *v > 0.0))
    .map(|(name, v)| {
        format!(
            "the rate {name} = {} is not a positive normal f64 (it underflows or is NaN)",
            num(*v)
        )
    })
}

fn describe_failure(c: &Inequality) -> String {
    let cond = c.condition.label();
    if !c.threshold.is_finite() {
        return format!(
            "{} = {} cannot satisfy {cond}'s bound \"{}\": its denominator k1 lambda_m - 2 \
             lambda_M delta is not positive, so k1 must grow first.",
            c.gain,
            num(c.lhs),
            c.name
        );
    }
    match c.shortfall_factor() {
        Some(f) if c.lhs < c.threshold => format!(
            "{} = {} is below the threshold {} of {cond} by a factor {} ({}).",
            c.gain,
            num(c.lhs),
            sci(c.threshold),
            sci(f),
            c.name
        ),
        _ if c.lhs == c.threshold && c.threshold != 0.0 => format!(
            "{} = {} equals the threshold of {cond}, but the inequality is strict ({}).",
            c.gain,
            num(c.lhs),
            c.name
        ),
        _ => format!(
            "{} = {} is not above the threshold {} of {cond} ({}).",
            c.gain,
            num(c.lhs),
            num(c.threshold),
            c.name
        ),
    }
}

/// A number in scientific notation with three significant digits, `3.20e+09`.
#[must_use]
pub fn sci(x: f64) -> String {
    if !x.is_finite() || x == 0.0 {
        return num(x);
    }
    let s = format!("{x:.2e}");
    match s.split_once('e') {
        Some((mantissa, exp)) => {
            let e: i32 = exp.parse().unwrap_or(0);
            let sign = if e < 0 { '-' } else { '+' };
            format!("{mantissa}e{sign}{:02}", e.abs())
        }
        None => s,
    }
}

/// A number as a person would type it: `0.5`, `15`, `1.616e+25`.
#[must_use]
pub fn num(x: f64) -> String {
    if x == 0.0 {
        return "0".to_owned();
    }
    if x.is_nan() {
        return "NaN".to_owned();
    }
    if x.is_infinite() {
        return if x > 0.0 { "inf" } else { "-inf" }.to_owned();
    }
    let plain = format!("{x}");
    if (1e-3..1e6).contains(&x.abs()) {
        if plain.len() <= 10 {
            return plain;
        }
        let rounded = format!("{x:.6}");
        return rounded
            .trim_end_matches('0')
            .trim_end_matches('.')
            .to_owned();
    }
    // Shortest scientific form that round-trips, `{:e}` gives e.g. `1.616e25`.
    let s = format!("{x:e}");
    match s.split_once('e') {
        Some((mantissa, exp)) => {
            let e: i32 = exp.parse().unwrap_or(0);
            let sign = if e < 0 { '-' } else { '+' };
            if mantissa.len() > 10 {
                return sci(x);
            }
            format!("{mantissa}e{sign}{:02}", e.abs())
        }
        None => s,
    }
}

fn opt(x: Option<f64>) -> String {
    x.map_or_else(|| "-".to_owned(), sci)
}

fn verdict(ok: bool) -> &'static str {
    if ok { "holds" } else { "FAILS" }
}

fn yes_no(ok: bool) -> &'static str {
    if ok { "yes" } else { "no" }
}

fn write_definiteness(f: &mut fmt::Formatter<'_>, d: &Definiteness) -> fmt::Result {
    let verdict = if d.decided {
        yes_no(d.positive_definite)
    } else {
        "cannot decide"
    };
    write!(f, "  positive definite: {verdict}")?;
    match d.scaled_minors {
        Some(m) => write!(
            f,
            " (scaled leading minors {}, {}, {}; scaled min eigenvalue {}",
            sci(m[0]),
            sci(m[1]),
            sci(m[2]),
            opt(d.scaled_min_eig)
        )?,
        None => write!(f, " (a diagonal entry is not positive")?,
    }
    writeln!(
        f,
        "; min eigenvalue {}; raw f64 min eigenvalue {})",
        opt(d.min_eig),
        sci(d.raw_min_eig)
    )
}

impl fmt::Display for Report {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let b = &self.bounds;
        let g = &self.gains;
        writeln!(
            f,
            "Lyapunov gain conditions (10)-(11) of the CNFT-ASTA controller (Theorem 1)"
        )?;
        writeln!(f)?;
        writeln!(f, "Values used")?;
        if let Some(r) = &self.operating_range {
            writeln!(
                f,
                "  operating range |edot_i| in [{}, {}] rad/s, sigma2 = {}, l/p = {}",
                num(r.edot_min()),
                num(r.edot_max()),
                num(r.sigma2()),
                num(r.lp())
            )?;
            writeln!(
                f,
                "  P = sigma2 (l/p) |edot|^(l/p - 1) (13) gives lambda_m = {}, lambda_M = {}",
                sci(b.lambda_min()),
                sci(b.lambda_max())
            )?;
        } else {
            writeln!(
                f,
                "  lambda_m = {}, lambda_M = {} (Assumption 3)",
                num(b.lambda_min()),
                num(b.lambda_max())
            )?;
        }
        writeln!(f, "  delta = {} (Assumption 4)", num(b.delta()))?;
        writeln!(
            f,
            "  alpha = {}, beta = {}, k1 = {}, k2 = {}",
            num(g.alpha()),
            num(g.beta()),
            num(g.k1()),
            num(g.k2())
        )?;
        for (label, list, holds) in [
            (
                "(10), sufficient for Omega > 0",
                &self.conditions_10[..],
                self.holds_10,
            ),
            (
                "(11), sufficient for Psi > 0",
                &self.conditions_11[..],
                self.holds_11,
            ),
        ] {
            writeln!(f)?;
            writeln!(f, "Conditions {label}: {}", verdict(holds))?;
            for c in list {
                writeln!(
                    f,
                    "  [{}] {}\n          {} = {}  vs threshold {}",
                    if c.holds { " ok " } else { "FAIL" },
                    c.name,
                    c.gain,
                    num(c.lhs),
                    sci(c.threshold)
                )?;
            }
        }
        writeln!(f)?;
        let o = &self.omega.entries;
        writeln!(f, "Omega (after (19))")?;
        writeln!(
            f,
            "  Omega11 = {}, Omega13 = {}, Omega22 = {}, Omega23 = {}, Omega33 = {}",
            sci(o.omega11),
            sci(o.omega13),
            sci(o.omega22),
            sci(o.omega23),
            sci(o.omega33)
        )?;
        write_definiteness(f, &self.omega.definiteness)?;
        let p = &self.psi.entries;
        writeln!(f, "Psi (after (19))")?;
        writeln!(
            f,
            "  psi11 = {}, psi13 = {}, psi22 = {}, psi23 = {}, psi33 = {}",
            sci(p.psi11),
            sci(p.psi13),
            sci(p.psi22),
            sci(p.psi23),
            sci(p.psi33)
        )?;
        write_definiteness(f, &self.psi.definiteness)?;
        writeln!(
            f,
            "Q of (22)-(23) for every P in [lambda_m, lambda_M] (checked at both ends: lambda_min(Q(P)) is concave in P)"
        )?;
        writeln!(
            f,
            "  positive definite: {}; lambda_min(Q) = {}; lambda_max(Q) = {}",
            if self.q.at_lambda_min.decided && self.q.at_lambda_max.decided {
                yes_no(self.q_pd)
            } else {
                "cannot decide"
            },
            opt(self.q.min_eig),
            sci(self.q.max_eig)
        )?;
        writeln!(f)?;
        match &self.rates {
            Some(r) => {
                writeln!(f, "Rates (25), frozen P, alpha, beta")?;
                writeln!(
                    f,
                    "  rho1 = sqrt(lambda_min(Q)) lambda_min(Omega) / lambda_max(Q) = {}  (follows from (22)-(24), NOTES 18)",
                    sci(r.rho1)
                )?;
                writeln!(
                    f,
                    "  rho1 as printed, sqrt(lambda_min(Q) lambda_min(Omega)) / lambda_max(Q) = {}  (does not follow)",
                    sci(r.rho1_printed)
                )?;
                writeln!(
                    f,
                    "  rho1 sharper, lambda_min(Omega) / sqrt(lambda_max(Q)) = {}  (also follows)",
                    sci(r.rho1_sharp)
                )?;
                writeln!(
                    f,
                    "  rho2 = lambda_min(Psi) / lambda_max(Q) = {}",
                    sci(r.rho2)
                )?;
            }
            None => match &self.undecided_reason {
                Some(reason) => writeln!(f, "Rates (25): undefined (cannot decide: {reason})")?,
                None => writeln!(
                    f,
                    "Rates (25): undefined (Omega, Psi and Q must all be positive definite)"
                )?,
            },
        }
        if let Some(m) = &self.minimal_gains {
            writeln!(f)?;
            writeln!(
                f,
                "Minimal gains for alpha = {} (strict thresholds; suggestions {} % above)",
                num(m.alpha),
                num(100.0 * m.margin)
            )?;
            for t in [&m.beta, &m.k1, &m.k2] {
                writeln!(
                    f,
                    "  {} > {}  suggested {}  [{}]",
                    t.gain,
                    sci(t.strictly_greater_than),
                    sci(t.suggested),
                    t.binding
                )?;
            }
            writeln!(
                f,
                "  (the k2 threshold is taken at the suggested k1, which minimises it)"
            )?;
        }
        writeln!(f)?;
        writeln!(f, "Summary")?;
        for line in &self.summary {
            writeln!(f, "  - {line}")?;
        }
        writeln!(f)?;
        writeln!(f, "Caveats")?;
        for line in &self.caveats {
            writeln!(f, "  - {line}")?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests;
