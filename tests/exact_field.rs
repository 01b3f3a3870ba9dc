//! Q(√2) and its ln 2 extension: field laws, exact sign, cross-backend agreement.

use std::cmp::Ordering;

use brdfnorm::exact::{DivisionByZero, QSqrt2, Rat, WithLn2};
use num_rational::BigRational;
use proptest::prelude::*;
use rug::{Float, Rational};

type Q = QSqrt2<Rational>;
type N = QSqrt2<BigRational>;

fn q(a: (i64, i64), b: (i64, i64)) -> Q {
    QSqrt2::new(Rational::from_frac(a.0, a.1), Rational::from_frac(b.0, b.1))
}

prop_compose! {
    fn arb_q()(an in -1000i64..1000, ad in 1i64..50, bn in -1000i64..1000, bd in 1i64..50) -> Q {
        q((an, ad), (bn, bd))
    }
}

proptest! {
    #[test]
    fn ring_laws(x in arb_q(), y in arb_q(), z in arb_q()) {
        prop_assert_eq!(x.add(&y), y.add(&x));
        prop_assert_eq!(x.mul(&y), y.mul(&x));
        prop_assert_eq!(x.add(&y).add(&z), x.add(&y.add(&z)));
        prop_assert_eq!(x.mul(&y).mul(&z), x.mul(&y.mul(&z)));
        prop_assert_eq!(x.mul(&y.add(&z)), x.mul(&y).add(&x.mul(&z)));
        prop_assert_eq!(x.sub(&x), Q::zero());
        prop_assert_eq!(x.mul(&Q::one()), x.clone());
    }

    #[test]
    fn division_inverts_multiplication(x in arb_q(), y in arb_q()) {
        if y.is_zero() {
            prop_assert_eq!(x.checked_div(&y), Err(DivisionByZero));
        } else {
            prop_assert_eq!(x.mul(&y).checked_div(&y).unwrap(), x.clone());
            prop_assert_eq!(y.mul(&y.inv().unwrap()), Q::one());
        }
    }

    /// The exact sign agrees with a 256-bit evaluation (the values here are far from 0 at that
    /// precision unless exactly 0), and order is antisymmetric and consistent with subtraction.
    #[test]
    fn exact_sign_matches_float(x in arb_q(), y in arb_q()) {
        let f = Float::with_val(256, x.a().to_rug()) + Float::with_val(256, x.b().to_rug()) * Float::with_val(256, 2).sqrt();
        let expect = f.cmp0().unwrap_or(Ordering::Equal);
        prop_assert_eq!(x.signum(), expect);
        prop_assert_eq!(x.cmp(&y), y.cmp(&x).reverse());
        prop_assert_eq!(x.cmp(&y), x.sub(&y).signum());
    }

    /// The pure-Rust backend computes exactly what GMP computes.
    #[test]
    fn backends_agree(x in arb_q(), y in arb_q(), k in -40i64..40) {
        let (xn, yn): (N, N) = (x.convert(), y.convert());
        prop_assert_eq!(xn.mul(&yn).convert::<Rational>(), x.mul(&y));
        prop_assert_eq!(xn.sub(&yn).convert::<Rational>(), x.sub(&y));
        prop_assert_eq!(xn.signum(), x.signum());
        prop_assert_eq!(N::pow2_half(k).convert::<Rational>(), Q::pow2_half(k));
        if !y.is_zero() {
            prop_assert_eq!(xn.checked_div(&yn).unwrap().convert::<Rational>(), x.checked_div(&y).unwrap());
        }
    }

    #[test]
    fn pow2_half_is_a_homomorphism(j in -60i64..60, k in -60i64..60) {
        prop_assert_eq!(Q::pow2_half(j).mul(&Q::pow2_half(k)), Q::pow2_half(j + k));
        prop_assert_eq!(Q::sqrt2().powi(j).unwrap(), Q::pow2_half(j));
    }
}

#[test]
fn sign_of_near_cancellation() {
    // 99/70 is a convergent of √2: 99/70 − √2 ≈ 7.2e−5 > 0, and 140/99 − √2 ≈ −3.6e−5 < 0.
    assert_eq!(q((99, 70), (-1, 1)).signum(), Ordering::Greater);
    assert_eq!(q((140, 99), (-1, 1)).signum(), Ordering::Less);
    assert_eq!(q((-99, 70), (1, 1)).signum(), Ordering::Less);
    assert!(q((99, 70), (0, 1)) > Q::sqrt2());
}

#[test]
fn display_forms() {
    assert_eq!(q((3, 4), (0, 1)).to_string(), "3/4");
    assert_eq!(q((0, 1), (1, 1)).to_string(), "√2");
    assert_eq!(q((0, 1), (-1, 1)).to_string(), "−√2");
    assert_eq!(q((1, 2), (-3, 4)).to_string(), "1/2 − 3/4·√2");
    assert_eq!(q((-1, 2), (3, 4)).to_string(), "−1/2 + 3/4·√2");
    assert_eq!(Q::zero().to_string(), "0");
    assert_eq!(Q::pow2_half(-64).to_string(), "1/2^32");
    assert_eq!(Q::pow2_half(-1).powi(-2).unwrap().to_string(), "2");
    assert_eq!(Q::zero().powi(-1), Err(DivisionByZero));
}

#[test]
fn ln2_values_sign_and_display() {
    let four = Q::from_i64(4);
    let e_minus2 = WithLn2::new(four.clone(), four.neg()); // 4(1 − ln 2) ≈ 1.227
    let e_minus4 = WithLn2::new(four.neg(), Q::from_i64(8)); // 4(2 ln 2 − 1) ≈ 1.545
    assert_eq!(e_minus2.signum(), Ordering::Greater);
    assert_eq!(e_minus4.signum(), Ordering::Greater);
    assert_eq!(e_minus2.to_string(), "4 − 4·ln 2");
    assert_eq!(e_minus4.to_string(), "−4 + 8·ln 2");
    // ln 2 − 0.693147 > 0 but ln 2 − 0.693148 < 0.
    let ln2 = WithLn2::<Rational>::ln2();
    let lo = WithLn2::algebraic(q((693_147, 1_000_000), (0, 1)));
    let hi = WithLn2::algebraic(q((693_148, 1_000_000), (0, 1)));
    assert_eq!(ln2.sub(&lo).signum(), Ordering::Greater);
    assert_eq!(ln2.sub(&hi).signum(), Ordering::Less);
    // Linear independence: equal iff both parts are.
    assert_ne!(ln2, WithLn2::algebraic(q((693_147, 1_000_000), (0, 1))));
    let (lo_f, hi_f) = e_minus2.enclose(200);
    assert!(lo_f <= hi_f && lo_f > 1.2274 && hi_f < 1.2275);
}
