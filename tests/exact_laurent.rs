//! Exact termwise integration of half-integer-exponent polynomials.

use brdfnorm::exact::{Divergent, HalfPoly, Point, QSqrt2, Rat, WithLn2};
use proptest::prelude::*;
use rug::Rational;

fn r(n: i64, d: i64) -> Rational {
    Rational::from_frac(n, d)
}

#[test]
fn power_rule_values() {
    // ∫₀¹ t^(1/2) dt = 2/3
    let p = HalfPoly::monomial(1, r(1, 1));
    assert_eq!(
        p.integrate(Point::Zero, Point::Pow2(0))
            .unwrap()
            .to_string(),
        "2/3"
    );
    // ∫_{1/2}^1 u du = 3/8
    let p = HalfPoly::monomial(2, r(1, 1));
    assert_eq!(
        p.integrate(Point::Pow2(-1), Point::Pow2(0))
            .unwrap()
            .to_string(),
        "3/8"
    );
    // ∫_{1/2}^1 u^(1/2) du = 2/3 (1 − 2^(−3/2)) = 2/3 − √2/6
    let p = HalfPoly::monomial(1, r(1, 1));
    assert_eq!(
        p.integrate(Point::Pow2(-1), Point::Pow2(0))
            .unwrap()
            .to_string(),
        "2/3 − 1/6·√2"
    );
    // ∫_{1/2}^1 du/u = ln 2
    let p = HalfPoly::monomial(-2, r(1, 1));
    assert_eq!(
        p.integrate(Point::Pow2(-1), Point::Pow2(0)).unwrap(),
        WithLn2::ln2()
    );
    // ∫_{1/2}^1 u^(−2) du = 1
    let p = HalfPoly::monomial(-4, r(1, 1));
    assert_eq!(
        p.integrate(Point::Pow2(-1), Point::Pow2(0))
            .unwrap()
            .to_string(),
        "1"
    );
}

#[test]
fn divergence_is_reported_not_computed() {
    let p = HalfPoly::monomial(-2, r(1, 1));
    assert_eq!(
        p.integrate(Point::Zero, Point::Pow2(0)),
        Err(Divergent { twice_exponent: -2 })
    );
    let p = HalfPoly::monomial(-3, r(1, 1));
    assert_eq!(
        p.integrate(Point::Zero, Point::Pow2(0)),
        Err(Divergent { twice_exponent: -3 })
    );
    // u^(−1/2) is integrable at 0: ∫₀¹ = 2.
    let p = HalfPoly::monomial(-1, r(1, 1));
    assert_eq!(
        p.integrate(Point::Zero, Point::Pow2(0))
            .unwrap()
            .to_string(),
        "2"
    );
}

#[test]
fn cancelling_terms_vanish() {
    let mut p = HalfPoly::monomial(4, r(3, 1));
    p.add_term(4, r(-3, 1));
    assert!(p.is_empty());
    assert_eq!(
        p.integrate(Point::Zero, Point::Pow2(0)).unwrap(),
        WithLn2::algebraic(QSqrt2::zero())
    );
}

proptest! {
    /// Additivity over the interval: ∫_{1/4}^{1/2} + ∫_{1/2}^{1} = ∫_{1/4}^{1}, ln terms included.
    #[test]
    fn integral_is_additive(terms in prop::collection::vec((-8i64..12, -20i64..20), 1..6)) {
        let mut p = HalfPoly::zero();
        for (e, c) in terms { p.add_term(e, r(c, 1)); }
        let a = p.integrate(Point::Pow2(-2), Point::Pow2(-1)).unwrap();
        let b = p.integrate(Point::Pow2(-1), Point::Pow2(0)).unwrap();
        let c = p.integrate(Point::Pow2(-2), Point::Pow2(0)).unwrap();
        prop_assert_eq!(a.add(&b), c);
    }

    /// The power rule against the fundamental theorem: for p = u^(e/2) with e ≠ −2,
    /// ∫_{1/2}^{1} p = (1 − 2^(−(e+2)/2))·2/(e+2).
    #[test]
    fn integral_matches_antiderivative(e in -30i64..30) {
        prop_assume!(e != -2);
        let p = HalfPoly::monomial(e, r(1, 1));
        let got = p.integrate(Point::Pow2(-1), Point::Pow2(0)).unwrap();
        let want = QSqrt2::one().sub(&QSqrt2::pow2_half(-(e + 2))).scale(&r(2, e + 2));
        prop_assert_eq!(got, WithLn2::algebraic(want));
    }

    /// Multiplication is linear: ∫ (p·q) computed two ways.
    #[test]
    fn product_distributes(a in -6i64..6, b in -6i64..6, c in -6i64..6) {
        let p = HalfPoly::monomial(a, r(2, 1));
        let mut q = HalfPoly::monomial(b, r(1, 1));
        q.add_term(c, r(-3, 1));
        let pq = p.mul(&q);
        let mut sum = HalfPoly::monomial(a + b, r(2, 1));
        sum.add_term(a + c, r(-6, 1));
        prop_assert_eq!(pq, sum);
    }
}
