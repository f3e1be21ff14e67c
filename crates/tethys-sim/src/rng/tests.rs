//! Tests of the generator and of the Box–Muller deviates.

use super::SplitMix64;

#[test]
fn first_outputs_match_the_reference_implementation() {
    // Reference values of SplitMix64 seeded with 0 (Vigna's splitmix64.c).
    let mut g = SplitMix64::new(0);
    assert_eq!(g.next_u64(), 0xE220_A839_7B1D_CDAF);
    assert_eq!(g.next_u64(), 0x6E78_9E6A_A1B9_65F4);
    assert_eq!(g.next_u64(), 0x06C4_5D18_8009_454F);
}

#[test]
fn normal_pairs_have_unit_variance_and_zero_mean() {
    let mut g = SplitMix64::new(7);
    let n = 20_000;
    let (mut sum, mut sum_sq, mut cross) = (0.0, 0.0, 0.0);
    for _ in 0..n {
        let (a, b) = g.next_normal_pair();
        assert!(a.is_finite() && b.is_finite());
        sum += a + b;
        sum_sq += a * a + b * b;
        cross += a * b;
    }
    let m = f64::from(2 * n);
    assert!((sum / m).abs() < 0.03, "mean {}", sum / m);
    assert!((sum_sq / m - 1.0).abs() < 0.03, "variance {}", sum_sq / m);
    assert!(
        (cross / f64::from(n)).abs() < 0.03,
        "correlation {}",
        cross / f64::from(n)
    );
}
