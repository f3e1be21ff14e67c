//! The gain checker's inputs, as arbitrary f64 bit patterns (subnormals, extremes, NaN): a
//! report is made or refused, and a certificate never rests on a number that is not finite.
#![no_main]

use libfuzzer_sys::fuzz_target;
use tethys_gains::{DEFAULT_MARGIN, GainBounds, Gains, OperatingRange, Report, Verdict, check};

fuzz_target!(|data: &[u8]| {
    let mut x = data
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().unwrap_or([0; 8])));
    let mut next = || x.next().unwrap_or(1.0);
    let (lm, lmax, delta) = (next(), next(), next());
    let (alpha, beta, k1, k2) = (next(), next(), next(), next());
    let (Ok(bounds), Ok(gains)) = (
        GainBounds::new(lm, lmax, delta),
        Gains::new(alpha, beta, k1, k2),
    ) else {
        return;
    };
    let (sigma2, lp, edot_min, edot_max) = (next(), next(), next(), next());
    let from_range = OperatingRange::new(sigma2, lp, edot_min, edot_max)
        .ok()
        .and_then(|range| Report::for_operating_range(range, delta, gains, DEFAULT_MARGIN).ok());
    for r in check(&bounds, &gains).ok().into_iter().chain(from_range) {
        let _ = r.render_text();
        let _ = serde_json::to_string_pretty(&r);
        if r.certified {
            assert_eq!(r.verdict, Verdict::Certified);
            let min_eigs = [r.omega_min_eig, r.psi_min_eig];
            assert!(
                min_eigs.iter().all(|e| e.is_some_and(|v| v.is_finite() && v > 0.0)),
                "certified on {min_eigs:?}"
            );
            let rates = r.rates.as_ref().expect("a certificate has rates");
            assert!(format!("{rates:?}").find("NaN").is_none(), "rates {rates:?}");
        }
    }
});
