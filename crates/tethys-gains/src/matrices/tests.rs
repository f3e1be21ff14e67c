//! Unit tests of Ω, Ψ and Q.

use tethys_core::Vector;

use super::*;
use crate::ReducedSystem;

/// NOTES 18's example (1, 1.5, 0.2, 1, 25, 1, 100), by hand from the printed entries.
#[test]
fn entries_by_hand() {
    let b = GainBounds::new(1.0, 1.5, 0.2).unwrap();
    let g = Gains::new(1.0, 25.0, 1.0, 100.0).unwrap();
    let o = OmegaEntries::new(&b, &g);
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-12 * y.abs().max(1.0);
    // Ω11 = 25 + 0.75, Ω13 = −2.25, Ω22 = 100 + 3.75 − 0.675, Ω23 = −4.5, Ω33 = 0.5.
    assert!(close(o.omega11, 25.75));
    assert!(close(o.omega13, -2.25));
    assert!(close(o.omega22, 103.075));
    assert!(close(o.omega23, -4.5));
    assert!(close(o.omega33, 0.5));
    let p = PsiEntries::new(&b, &g);
    // ψ11 = 28 − 1.5·50.75·0.2, ψ13 = −0.3375, ψ22 = 101.5 − 1.5·201.5·0.2, ψ23 = −2.475, ψ33 = 1.
    assert!(close(p.psi11, 12.775));
    assert!(close(p.psi13, -0.3375));
    assert!(close(p.psi22, 41.05));
    assert!(close(p.psi23, -2.475));
    assert!(close(p.psi33, 1.0));
    let m = o.matrix();
    assert_eq!(m, m.transpose());
    assert_eq!(m[(0, 1)], 0.0);
}

/// At the adaptation start α = β = 0: Ω = 0 and ψ11 = 0 (NOTES 18).
#[test]
fn adaptation_start_zeroes_omega_and_psi11() {
    let b = GainBounds::new(0.3, 1.3, 1.0).unwrap();
    let g = Gains::table1_start();
    assert_eq!(OmegaEntries::new(&b, &g).matrix(), Matrix3::zeros());
    assert_eq!(PsiEntries::new(&b, &g).psi11, 0.0);
}

/// (22)–(23): V1 of (16) equals Σ_j ζ̄_jᵀ Q(P_jj) ζ̄_j with ζ̄_j = (s_j/‖s‖^{1/2}, s_j, v_j).
#[test]
fn q_represents_v1() {
    let b = GainBounds::new(0.7, 2.0, 0.3).unwrap();
    let g = Gains::new(1.3, 7.0, 2.5, 40.0).unwrap();
    let sys = ReducedSystem::new(b, g);
    for (p, s, v) in [
        (
            Vector::<2>::new(0.7, 2.0),
            Vector::<2>::new(0.3, -1.2),
            Vector::<2>::new(-0.4, 2.2),
        ),
        (
            Vector::<2>::new(1.1, 1.9),
            Vector::<2>::new(-1e-3, 4e-4),
            Vector::<2>::new(5.0, 0.1),
        ),
    ] {
        let root = s.norm().sqrt();
        let mut sum = 0.0;
        for j in 0..2 {
            let z = nalgebra::Vector3::new(s[j] / root, s[j], v[j]);
            sum += z.dot(&(q_matrix(&b, &g, p[j]) * z));
        }
        let v1 = sys.v1(&p, &s, &v);
        assert!((sum - v1).abs() <= 1e-12 * v1.abs(), "{sum} vs {v1}");
    }
}

/// Kahan's difference of products keeps a result that plain f64 loses to cancellation.
#[test]
fn difference_of_products_survives_cancellation() {
    let e = 2f64.powi(-30);
    // (1 + e)(1 − e) − 1·1 = −e² exactly; the naive product rounds 1 − e² to 1.
    assert_eq!((1.0 + e) * (1.0 - e) - 1.0, 0.0);
    assert_eq!(diff_of_products(1.0 + e, 1.0 - e, 1.0, 1.0), -e * e);
}
