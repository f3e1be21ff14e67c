//! The fractional exponent `l/p` (or `l'/p'`) of the terminal surfaces, eq. (6) and (A3).

use crate::Error;

/// The rule text for Table 1's literal `l = 7, p = 9` (NOTES 8).
const TABLE_1_LITERAL: &str =
    "l/p = 7/9 = 0.778 must lie in (1, 2); Table 1's l = 7, p = 9 reads as l/p = 9/7";
/// The rule text for any other ratio below 1.
const BELOW_ONE: &str = "l/p must lie in (1, 2) (Section 3.2); a ratio below 1 is often the reciprocal of the intended one";
/// The rule text for a ratio of 2 or more (or a non-finite one).
const NOT_IN_RANGE: &str = "l/p must lie in (1, 2) (Section 3.2)";

/// The exponent `r = l/p` of the velocity term `ė^[l/p]` of the NFTSM surface (6), or `l'/p'` of
/// the NSM surface (A3).
///
/// The paper requires `l` and `p` to be positive odd integers with `1 < l/p < 2`. The lower bound
/// keeps the gain `σ (l/p) |ė|^{l/p − 1}` of eq. (13) bounded (no singularity), the upper bound keeps
/// the equivalent acceleration `ė^[2 − l/p]` finite-time. Every `Exponent` satisfies `1 < r < 2`:
/// the constructors reject anything else and say which rule failed.
///
/// Table 1 prints `l = 7, p = 9`, which gives `7/9 < 1`; the only reading that satisfies the text is
/// `l/p = 9/7` (NOTES 8), which is [`Exponent::paper`].
///
/// ```
/// use tethys_surfaces::{Error, Exponent};
///
/// let r = Exponent::from_odd(9, 7).unwrap();
/// assert_eq!(r, Exponent::paper());
/// assert!((r.ratio() - 9.0 / 7.0).abs() < 1e-15);
///
/// // Table 1's literal reading is rejected, and the message points to 9/7.
/// let err = Exponent::from_odd(7, 9).unwrap_err();
/// assert!(matches!(err, Error::InvalidParameter { name: "lp", .. }));
/// assert!(err.to_string().contains("9/7"));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Exponent {
    ratio: f64,
    minus_one: f64,
    two_minus: f64,
    odd_pair: Option<(u32, u32)>,
}

impl Exponent {
    /// `l/p` from two positive odd integers `l` and `p`.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] named `l` or `p` if either is even or zero, and named `lp` if
    /// `l/p` is outside `(1, 2)`.
    pub fn from_odd(l: u32, p: u32) -> Result<Self, Error> {
        for (name, v) in [("l", l), ("p", p)] {
            if v % 2 == 0 {
                return Err(Error::InvalidParameter {
                    name,
                    value: f64::from(v),
                    rule: "must be a positive odd integer (Section 3.2)",
                });
            }
        }
        // u64 so that 2p cannot overflow.
        let (l64, p64) = (u64::from(l), u64::from(p));
        let pf = f64::from(p);
        let ratio = f64::from(l) / pf;
        if l64 <= p64 || l64 >= 2 * p64 {
            return Err(range_error(ratio, (l, p) == (7, 9)));
        }
        // (l − p)/p and (2p − l)/p from the integers (exact in f64 below 2^53), so that r − 1 and
        // 2 − r carry no cancellation error.
        Ok(Self {
            ratio,
            minus_one: (l64 - p64) as f64 / pf,
            two_minus: (2 * p64 - l64) as f64 / pf,
            odd_pair: Some((l, p)),
        })
    }

    /// `l/p` from the ratio itself, for exponents that are not a ratio of odd integers.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] named `lp` if `r` is not finite or outside `(1, 2)`.
    pub fn from_ratio(r: f64) -> Result<Self, Error> {
        if !(r > 1.0 && r < 2.0) {
            let looks_like_table_1 = (r - 7.0 / 9.0).abs() < 1e-9;
            return Err(range_error(r, looks_like_table_1));
        }
        Ok(Self {
            ratio: r,
            minus_one: r - 1.0,
            two_minus: 2.0 - r,
            odd_pair: None,
        })
    }

    /// `l/p = 9/7`, the reading of Table 1 that satisfies Section 3.2 (NOTES 8); the same value
    /// serves as `l'/p'` of the NSM surface.
    #[must_use]
    pub fn paper() -> Self {
        Self {
            ratio: 9.0 / 7.0,
            minus_one: 2.0 / 7.0,
            two_minus: 5.0 / 7.0,
            odd_pair: Some((9, 7)),
        }
    }

    /// The ratio `r = l/p`, in `(1, 2)`.
    #[must_use]
    pub fn ratio(&self) -> f64 {
        self.ratio
    }

    /// `r − 1 = l/p − 1`, in `(0, 1)`: the exponent of the gain `|ė|^{l/p − 1}`.
    #[must_use]
    pub fn minus_one(&self) -> f64 {
        self.minus_one
    }

    /// `2 − r = 2 − l/p`, in `(0, 1)`: the exponent of the equivalent acceleration `ė^[2 − l/p]`.
    #[must_use]
    pub fn two_minus(&self) -> f64 {
        self.two_minus
    }

    /// `(l, p)` if the exponent was built from odd integers, `None` if from a ratio.
    #[must_use]
    pub fn odd_pair(&self) -> Option<(u32, u32)> {
        self.odd_pair
    }
}

fn range_error(ratio: f64, table_1_literal: bool) -> Error {
    let rule = if table_1_literal {
        TABLE_1_LITERAL
    } else if ratio > 0.5 && ratio < 1.0 {
        BELOW_ONE
    } else {
        NOT_IN_RANGE
    };
    Error::InvalidParameter {
        name: "lp",
        value: ratio,
        rule,
    }
}
