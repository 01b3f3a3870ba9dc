//! The arbitrary-precision rules through one harness: accuracy and honest error estimates against
//! exact values (the lobes from the derived closed forms, polynomials), and Gauss–Legendre's degree
//! of exactness at working precision.

use brdfnorm::derivation::builtin::energy;
use brdfnorm::lobe::Lobe;
use brdfnorm::lobe::float::{ExactValue, exact_approx};
use brdfnorm::numeric::quadrature::{
    Quadrature, gauss_legendre_mp, gauss_legendre_nodes_mp, romberg_mp, tanh_sinh,
};
use proptest::prelude::*;
use rug::float::Constant;
use rug::ops::Pow;
use rug::{Float, Rational};

const PREC: u32 = 340; // ~100 digits

fn lobe_t(lobe: Lobe, n: i64) -> impl Fn(&Float) -> Float {
    move |t: &Float| {
        let p = t.prec();
        let h = Float::with_val(p, t + 1u32) / 2u32;
        match lobe {
            Lobe::Phong => t.clone().pow(n as i32),
            Lobe::PhongBrdf => t.clone().pow(n as i32 + 1),
            Lobe::BlinnPhongBrdf => h.pow(Float::with_val(p, n) / 2u32) * t,
            Lobe::BlinnPhong => h.pow(Float::with_val(p, n) / 2u32),
        }
    }
}

/// ∫₀¹ f(t) dt = E/(2π), exact to far more bits than PREC.
fn exact(lobe: Lobe, n: i64) -> Float {
    let e = energy::<Rational>(lobe, n).unwrap();
    let v = exact_approx(ExactValue::Energy(&e), PREC + 64)
        .value()
        .clone();
    v / (Float::with_val(PREC + 64, Constant::Pi) * 2u32)
}

fn honest(q: &Quadrature, exact: &Float, what: &str) {
    let actual = Float::with_val(PREC + 64, &q.value - exact).abs();
    // The exact value's own rounding at PREC bits is allowed for.
    let slack = Float::with_val(PREC + 64, exact.abs_ref()) >> (PREC - 4);
    assert!(
        actual <= Float::with_val(PREC + 64, &q.error + &slack),
        "{what}: actual {actual:.3e} > claimed {:.3e}",
        q.error
    );
}

#[test]
fn rules_are_honest_on_the_lobes() {
    let zero = Float::with_val(PREC, 0);
    let one = Float::with_val(PREC, 1);
    let mut converged = 0;
    for lobe in Lobe::ALL {
        for n in [0i64, 1, 10, 100] {
            let x = exact(lobe, n);
            let f = lobe_t(lobe, n);
            for (name, q) in [
                ("tanh-sinh", tanh_sinh(&f, &zero, &one, PREC, PREC - 24)),
                (
                    "gauss-legendre-96",
                    gauss_legendre_mp(&f, &zero, &one, 96, PREC, PREC - 24),
                ),
                ("romberg", romberg_mp(&f, &zero, &one, PREC, PREC - 24, 16)),
            ] {
                if q.converged {
                    converged += 1;
                    honest(&q, &x, &format!("{name} on {lobe} n = {n}"));
                }
            }
        }
    }
    assert!(converged >= 30, "only {converged} of 48 converged");
}

#[test]
fn nodes_agree_with_f64_and_sum_to_two() {
    let nodes = gauss_legendre_nodes_mp(20, 300);
    let f64_nodes = brdfnorm::numeric::quadrature::gauss_legendre_nodes(20);
    for ((x, _), (y, _)) in nodes.iter().zip(f64_nodes.iter()) {
        assert!((x.to_f64() - y).abs() < 1e-15);
    }
    let sum = nodes
        .iter()
        .fold(Float::with_val(300, 0), |acc, (_, w)| acc + w);
    assert!((sum - 2u32).abs() < Float::with_val(300, 1) >> 290);
    // Cached: the same allocation comes back.
    assert!(std::rc::Rc::ptr_eq(
        &nodes,
        &gauss_legendre_nodes_mp(20, 300)
    ));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]
    /// k points integrate polynomials of degree ≤ 2k − 1 exactly, at working precision.
    #[test]
    fn exact_to_degree_2k_minus_1(k in 2usize..12, coeffs in prop::collection::vec(-9i32..10, 1..24)) {
        let deg = (2 * k - 1).min(coeffs.len() - 1);
        let c = coeffs[..=deg].to_vec();
        let f = |t: &Float| c.iter().rev().fold(Float::with_val(200, 0), |acc, &x| acc * t + x);
        let exact: Rational = c.iter().enumerate().map(|(i, &x)| Rational::from((x, i as i64 + 1))).sum();
        let q = gauss_legendre_mp(&f, &Float::with_val(200, 0), &Float::with_val(200, 1), k, 200, 150);
        let diff = Float::with_val(200, &q.value - &exact).abs();
        prop_assert!(diff < Float::with_val(200, 1) >> 180, "k = {}: {}", k, diff);
    }
}

#[test]
fn romberg_flags_an_endpoint_singularity() {
    // ∫₀¹ t^(−1/2) dt: the trapezoid sums see f(0) = ∞.
    let f = |t: &Float| Float::with_val(t.prec(), t.recip_sqrt_ref());
    let q = romberg_mp(
        &f,
        &Float::with_val(PREC, 0),
        &Float::with_val(PREC, 1),
        PREC,
        200,
        12,
    );
    assert!(!q.converged);
    // Polynomials are exact after a few levels.
    let g = |t: &Float| Float::with_val(t.prec(), t * t) * t;
    let q = romberg_mp(
        &g,
        &Float::with_val(PREC, 0),
        &Float::with_val(PREC, 1),
        PREC,
        300,
        12,
    );
    assert!(
        q.converged
            && (q.value - Float::with_val(PREC, 0.25)).abs() < Float::with_val(PREC, 1) >> 300
    );
}
