//! The numbers the paper prints: Table 2 and the ECI percentages of Section 4, copied verbatim.

use tethys_scenario::ControllerKind;

/// One controller's row pair of the paper's Table 2 (link 1, link 2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PaperRow {
    /// The controller family.
    pub kind: ControllerKind,
    /// The paper's name for it.
    pub paper_name: &'static str,
    /// IAE of links 1 and 2, rad (summed over the samples, eq. (32)).
    pub iae: [f64; 2],
    /// RMSE of links 1 and 2, rad.
    pub rmse: [f64; 2],
    /// ECI of links 1 and 2, N²·m² (summed over the samples).
    pub eci: [f64; 2],
}

/// Table 2 of the paper, "Tracking performance comparisons", as printed.
pub const TABLE2: [PaperRow; 4] = [
    PaperRow {
        kind: ControllerKind::Smc,
        paper_name: "Controller 1",
        iae: [18.120, 15.813],
        rmse: [0.022718, 0.021560],
        eci: [4.1162e6, 7.4115e5],
    },
    PaperRow {
        kind: ControllerKind::Nsm,
        paper_name: "Controller 2",
        iae: [7.7463, 7.7831],
        rmse: [0.016877, 0.016592],
        eci: [4.5057e6, 8.1977e5],
    },
    PaperRow {
        kind: ControllerKind::Nftsm,
        paper_name: "Controller 3",
        iae: [5.7875, 5.5934],
        rmse: [0.014082, 0.013763],
        eci: [4.2817e6, 7.5878e5],
    },
    PaperRow {
        kind: ControllerKind::CnftAsta,
        paper_name: "Proposed",
        iae: [3.4521, 5.2355],
        rmse: [0.011636, 0.012449],
        eci: [2.0673e6, 3.9025e5],
    },
];

/// The paper's ECI percentages (Section 4, after Table 2): the proposed controller's ECI as a
/// percentage of Controller 1, 2 and 3's (rows), for links 1 and 2 (columns): "only 50.2% and
/// 52.7% for Controller 1, 45.9% and 47.6% for Controller 2, and 48.3% and 51.4% for
/// Controller 3".
pub const ECI_PERCENT: [(ControllerKind, [f64; 2]); 3] = [
    (ControllerKind::Smc, [50.2, 52.7]),
    (ControllerKind::Nsm, [45.9, 47.6]),
    (ControllerKind::Nftsm, [48.3, 51.4]),
];

/// The paper's row for `kind`.
#[must_use]
pub fn row(kind: ControllerKind) -> Option<&'static PaperRow> {
    TABLE2.iter().find(|r| r.kind == kind)
}

/// The paper's name of a controller family: `Controller 1`, …, `Proposed`.
#[must_use]
pub fn paper_name(kind: ControllerKind) -> &'static str {
    row(kind).map_or("?", |r| r.paper_name)
}

#[cfg(test)]
mod tests;
