//! Interval arithmetic: every enclosure contains the value it stands for.
//!
//! The reference for each check is independent of the enclosure under test: exact rational
//! arithmetic for +, −, ×, ÷ and √ (by squaring), and for E(n) and F(n) the same quantity
//! evaluated at four times the precision (its midpoint must lie inside the narrower-precision
//! enclosure). Every enclosure is also required to be tight — a whole-line answer would contain
//! everything and prove nothing.

use brdfnorm::exact::QSqrt2;
use brdfnorm::lobe::float::{ExactValue, energy_approx, exact_approx, factor_approx};
use brdfnorm::lobe::{Lobe, closed};
use brdfnorm::numeric::Interval;
use proptest::prelude::*;
use rug::{Float, Rational};

fn lobe_of(i: usize) -> Lobe {
    Lobe::ALL[i % Lobe::ALL.len()]
}

/// An enclosure at `p` bits must be tight and contain the midpoint of the same quantity at 4p.
fn assert_contains_4x<I: Into<Interval>>(what: &str, at: impl Fn(u32) -> I, p: u32, max_lost: u32) {
    let a: Interval = at(p).into();
    let wide: Interval = at(4 * p).into();
    assert!(
        a.lost_bits().is_some_and(|b| b <= max_lost),
        "{what} at {p} bits: {a:?} lost {:?} bits",
        a.lost_bits()
    );
    let x = wide.mid();
    assert!(
        a.contains(&x),
        "{what} at {p} bits: [{}, {}] misses the {}-bit value {}",
        a.lo(),
        a.hi(),
        4 * p,
        x
    );
}

/// A real exponent: an integer, a rational with a small denominator, or a point within 10⁻ᵏ of
/// a 0/0 exponent −2 or −4 (where the closed forms cancel).
fn exponent() -> impl Strategy<Value = Rational> {
    prop_oneof![
        (-5i64..3000).prop_map(Rational::from),
        (-400_000i64..4_000_000, 1i64..1000).prop_map(|(a, b)| Rational::from((a, b))),
        (0usize..2, 1u32..40, -9i64..10).prop_map(|(r, k, s)| {
            let root = if r == 0 { -2 } else { -4 };
            Rational::from(root)
                + Rational::from((
                    rug::Integer::from(s),
                    rug::Integer::from(rug::Integer::u_pow_u(10, k)),
                ))
        }),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(10_000))]

    /// 10⁴ random (lobe, n, precision, quantity): the real-n enclosure of E(n) or F(n), and for
    /// integer n also the exact-value enclosure, contains the value at four times the precision.
    #[test]
    fn every_enclosure_contains_the_value_at_four_times_the_precision(
        li in 0usize..4, n in exponent(), p in 24u32..700, factor in any::<bool>()
    ) {
        let lobe = lobe_of(li);
        // Out of the lobe's domain (Phong at n ≤ −1): take |n| instead of rejecting the case.
        let n = if lobe.check_domain(&n).is_ok() { n } else { Rational::from(n.abs_ref()) };
        let what = format!("{lobe} {} at n = {n}", if factor { "F" } else { "E" });
        // A handful of operations cost a few ulps; 2^(−n/2) amplifies the rounding of n/2 by
        // |n|·ln 2/2 (log₂|n| bits, the slack the product's Ziv loop allows for too).
        let max_lost = 16 + (n.clone().abs().to_f64() + 1.0).log2().ceil() as u32;
        let eval = |q: u32| if factor {
            factor_approx(lobe, &n, q).unwrap()
        } else {
            energy_approx(lobe, &n, q).unwrap()
        };
        assert_contains_4x(&what, eval, p, max_lost);
        if n.is_integer() && n.numer().to_i64().is_some_and(|k| k.unsigned_abs() <= brdfnorm::lobe::MAX_EXACT_N) {
            let k = n.numer().to_i64().unwrap();
            let e = closed::energy::<Rational>(lobe, k).unwrap();
            let f = e.factor();
            let v = if factor { ExactValue::Factor(&f) } else { ExactValue::Energy(&e) };
            assert_contains_4x(&format!("{what} (exact)"), |q| exact_approx(v, q), p, max_lost);
        }
    }

    /// +, −, ×, ÷ of rational enclosures contain the exact rational result.
    #[test]
    fn arithmetic_encloses_the_exact_rational_result(
        a in (-10_000i64..10_000, 1i64..10_000), b in (-10_000i64..10_000, 1i64..10_000),
        p in 8u32..200
    ) {
        let (x, y) = (Rational::from(a), Rational::from(b));
        let (ix, iy) = (Interval::rational(&x, p), Interval::rational(&y, p));
        let within = |i: &Interval, r: &Rational| {
            i.is_bounded() && *i.lo() <= *r && *r <= *i.hi()
        };
        prop_assert!(within(&ix.add(&iy), &Rational::from(&x + &y)));
        prop_assert!(within(&ix.sub(&iy), &Rational::from(&x - &y)));
        prop_assert!(within(&ix.mul(&iy), &Rational::from(&x * &y)));
        prop_assert!(within(&ix.neg(), &Rational::from(-&x)));
        if y != 0 {
            prop_assert!(within(&ix.div(&iy), &Rational::from(&x / &y)));
            prop_assert!(within(&iy.recip(), &Rational::from(1 / &y)));
        } else {
            prop_assert!(!ix.div(&iy).is_bounded());
        }
        // √|x|: lo² ≤ |x| ≤ hi², checked exactly.
        let ax = Rational::from(x.abs_ref());
        let r = Interval::rational(&ax, p).sqrt();
        let sq = |f: &Float| f.to_rational().unwrap().square();
        prop_assert!(sq(r.lo()) <= ax && ax <= sq(r.hi()));
    }

    /// exp, exp2, expm1, ln and xʸ contain the value at four times the precision; xʸ with an
    /// exponent affine in n (n/2), as the Blinn–Phong forms use it.
    #[test]
    fn functions_enclose_the_value_at_four_times_the_precision(
        a in (-3000i64..3000, 1i64..1000), n in -2000i64..2000, p in 48u32..300
    ) {
        // The condition numbers reach |x| ≈ 3000 for exp and |n/2| ≈ 1000 for xʸ: up to 12 bits
        // of width are the inputs' own, not the functions'.
        let x = Rational::from(a);
        let ix = |q| Interval::rational(&x, q);
        assert_contains_4x("exp", |q| ix(q).exp(), p, 16);
        assert_contains_4x("exp2", |q| ix(q).exp2(), p, 16);
        if x != 0 {
            assert_contains_4x("expm1", |q| ix(q).expm1(), p, 16);
        }
        let pos = Rational::from(x.abs_ref()) + 1u32;
        if pos != 1 {
            assert_contains_4x("ln", |q| Interval::rational(&pos, q).ln(), p, 12);
        }
        let half_n = Rational::from((n, 2));
        let base = Rational::from((1, 2)) + Rational::from(x.abs_ref()) / 4000u32;
        assert_contains_4x(
            "pow",
            |q| Interval::rational(&base, q).pow(&Interval::rational(&half_n, q)),
            p,
            24,
        );
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// sin and cos on the quarter turn contain the value at four times the precision; a
    /// precision change keeps the enclosure; the radius reaches both ends, checked exactly.
    #[test]
    fn quarter_turn_precision_change_and_radius_enclose(
        a in 0i64..1570, b in 1i64..1000, p in 24u32..300, q in 8u32..300
    ) {
        let x = Rational::from((a, 1000)) + Rational::from((1, 1000)) * Rational::from((1, b));
        assert_contains_4x("sin", |r| Interval::rational(&x, r).sin_cos_quarter().0, p, 16);
        assert_contains_4x("cos", |r| Interval::rational(&x, r).sin_cos_quarter().1, p, 16);
        let wide = Interval::rational(&x, p);
        let narrow = wide.with_prec(q);
        prop_assert!(*narrow.lo() <= *wide.lo() && *wide.hi() <= *narrow.hi());
        let exact = |f: &Float| f.to_rational().unwrap();
        let (m, r) = (exact(&wide.mid()), exact(&wide.radius()));
        prop_assert!(Rational::from(&m - &r) <= exact(wide.lo()));
        prop_assert!(exact(wide.hi()) <= Rational::from(&m + &r));
    }
}

/// The radius must reach the farther end even when the midpoint rounds towards the other one and
/// only the far distance is inexact at 64 bits: [1 − 2⁻¹¹, 1 + 2⁻¹¹ + 2⁻¹⁹⁹] at 200 bits has its
/// midpoint 1 + 2⁻²⁰⁰ rounded (half to even) to 1, so hi − mid = 2⁻¹¹ + 2⁻¹⁹⁹ > mid − lo = 2⁻¹¹.
#[test]
fn the_radius_reaches_the_farther_end() {
    let p = 200;
    let one = Rational::from(1);
    let lo = one.clone() - Rational::from((1, 2048));
    let hi = one.clone() + Rational::from((1, 2048)) + (Rational::from(1) >> 199u32);
    let i = Interval::from_ends(Float::with_val(p, &lo), Float::with_val(p, &hi));
    assert_eq!(i.mid(), 1);
    let r = i.radius().to_rational().unwrap();
    assert!(Rational::from(&hi - 1u32) <= r, "radius {r} < hi − mid");
}

/// π and √2 at many precisions, against MPFR's values at 4× (π) and exact squaring (√2); and the
/// element 1 + √2 of Q(√2) through the exact-value path.
#[test]
fn constants_are_enclosed() {
    for p in [2u32, 3, 10, 53, 64, 113, 1000, 5000] {
        let pi = Interval::pi(p);
        assert!(pi.contains(&Float::with_val(4 * p + 64, rug::float::Constant::Pi)));
        assert!(pi.lo() < pi.hi(), "π is irrational: never a point");
        let ln2 = Interval::ln2(p);
        assert!(ln2.contains(&Float::with_val(4 * p + 64, rug::float::Constant::Log2)));
        let s = Interval::point(Float::with_val(p, 2)).sqrt();
        let sq = |f: &Float| f.to_rational().unwrap().square();
        assert!(sq(s.lo()) < 2 && 2 < sq(s.hi()));
    }
    let x = QSqrt2::new(Rational::from(1), Rational::from(1));
    let i = brdfnorm::lobe::float::qsqrt2_approx(&x, 64);
    let wide = Float::with_val(400, 2).sqrt() + 1u32;
    assert!(i.contains(&wide));
}
