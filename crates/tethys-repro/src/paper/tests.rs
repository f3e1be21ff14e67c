//! Unit tests of `paper`.

use super::*;

/// The quoted percentages are the printed Table 2 ratios, rounded to 0.1 %: the two
/// transcriptions agree.
#[test]
fn the_quoted_percentages_follow_from_the_printed_table() {
    let proposed = row(ControllerKind::CnftAsta).unwrap();
    for (kind, percent) in ECI_PERCENT {
        let baseline = row(kind).unwrap();
        for (link, printed) in percent.iter().enumerate() {
            let ratio = 100.0 * proposed.eci[link] / baseline.eci[link];
            assert!(
                (ratio - printed).abs() <= 0.05 + 1e-9,
                "{kind} link {}: {ratio} vs {printed}",
                link + 1
            );
        }
    }
}
