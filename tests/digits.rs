//! Correct rounding: the Ziv loop, the decision rule and decimal formatting.

use brdfnorm::numeric::{Decimal, Interval, decide, round_to_digits, truncated_digits};
use proptest::prelude::*;
use rug::{Float, Rational};

#[test]
fn known_constants() {
    let pi =
        round_to_digits::<brdfnorm::numeric::Error, _>(50, 0, |p| Ok(Interval::pi(p))).unwrap();
    assert_eq!(
        pi.to_string(),
        "3.1415926535897932384626433832795028841971693993751"
    );
    let ln2 =
        round_to_digits::<brdfnorm::numeric::Error, _>(20, 0, |p| Ok(Interval::ln2(p))).unwrap();
    assert_eq!(ln2.to_string(), "0.69314718055994530942");
    // Round half: π to 3 digits is 3.14, to 5 is 3.1416 (…926 rounds up).
    assert_eq!(
        round_to_digits::<brdfnorm::numeric::Error, _>(5, 0, |p| Ok(Interval::pi(p)))
            .unwrap()
            .to_string(),
        "3.1416"
    );
}

#[test]
fn carry_propagates_into_a_new_decade() {
    // 9.9999996 to 6 digits is 10.0000.
    let x = Rational::from((99_999_996, 10_000_000));
    let d = round_to_digits::<brdfnorm::numeric::Error, _>(6, 0, |p| Ok(Interval::rational(&x, p)))
        .unwrap();
    assert_eq!(
        d,
        Decimal {
            negative: false,
            digits: "100000".into(),
            exp: 2
        }
    );
    assert_eq!(d.to_string(), "10.0000");
}

/// An enclosure reaching across a rounding midpoint is never decided, so the loop cannot print a
/// digit it does not know.
#[test]
fn midpoints_are_undecided() {
    // [0.125 − 2⁻⁴⁰, 0.125 + 2⁻⁴⁰]: 2 digits would need to know which side of 0.125 it is.
    let eps = Float::with_val(64, 2f64.powi(-40));
    let a = Interval::around(&Float::with_val(64, 0.125), &eps);
    assert_eq!(decide(&a, 2), None);
    // Entirely above the midpoint: decided, and up.
    let b = Interval::around(&Float::with_val(64, 0.126), &eps);
    assert_eq!(decide(&b, 2).unwrap().to_string(), "0.13");
    // Entirely below it: down.
    let c = Interval::around(&Float::with_val(64, 0.124), &eps);
    assert_eq!(decide(&c, 2).unwrap().to_string(), "0.12");
    // The whole line is never decided.
    assert_eq!(decide(&Interval::entire(64), 1), None);
}

#[test]
fn an_unbounded_enclosure_is_reported_not_printed() {
    let r = round_to_digits::<brdfnorm::numeric::Error, _>(10, 0, |p| Ok(Interval::entire(p)));
    assert!(matches!(
        r,
        Err(brdfnorm::numeric::Error::RoundingUndecided { .. })
    ));
}

/// A precision that stops mattering — an evaluator whose enclosure straddles the 2-digit midpoint
/// 0.125 at every precision — ends in an error after the finite schedule, never a hang.
#[test]
fn an_enclosure_that_never_narrows_fails_after_the_schedule() {
    let mut calls = 0u32;
    let mut precs = Vec::new();
    let r = round_to_digits::<brdfnorm::numeric::Error, _>(2, 0, |p| {
        calls += 1;
        precs.push(p);
        let eps = Float::with_val(p, 2f64.powi(-60));
        Ok(Interval::around(&Float::with_val(p, 0.125), &eps))
    });
    assert!(matches!(
        r,
        Err(brdfnorm::numeric::Error::RoundingUndecided { .. })
    ));
    assert_eq!(
        calls,
        brdfnorm::numeric::ziv_rounding::schedule_len(2, 0),
        "{precs:?}"
    );
    // Each retry at least doubles the precision, and the last attempt is at the cap.
    assert!(
        precs
            .windows(2)
            .all(|w| w[1] >= 2 * w[0] || w[1] == *precs.last().unwrap())
    );
    assert_eq!(
        *precs.last().unwrap(),
        brdfnorm::numeric::precision::max_precision(2)
    );
}

#[test]
fn digit_limits() {
    assert!(round_to_digits::<brdfnorm::numeric::Error, _>(0, 0, |p| Ok(Interval::pi(p))).is_err());
    assert!(
        round_to_digits::<brdfnorm::numeric::Error, _>(1_000_000_000, 0, |p| Ok(Interval::pi(p)))
            .is_err()
    );
}

#[test]
fn formatting() {
    let d = |digits: &str, exp| Decimal {
        negative: false,
        digits: digits.into(),
        exp,
    };
    assert_eq!(d("314", 1).to_string(), "3.14");
    assert_eq!(d("314", 3).to_string(), "314");
    assert_eq!(d("314", 4).to_string(), "3.14e3");
    assert_eq!(d("314", 0).to_string(), "0.314");
    assert_eq!(d("314", -2).to_string(), "0.00314");
    assert_eq!(d("314", -6).to_string(), "3.14e-7");
    assert_eq!(d("3", -6).to_scientific(), "3e-7");
}

proptest! {
    /// Rounding a rational p/q to D digits agrees with exact integer arithmetic.
    #[test]
    fn rounds_rationals_like_integer_arithmetic(num in 1u64..10_000_000_000, den in 1u64..1_000_000, d in 1u64..15) {
        let x = Rational::from((num, den));
        let got = round_to_digits::<brdfnorm::numeric::Error, _>(d, 0, |p| Ok(Interval::rational(&x, p)));
        // An exact tie cannot be decided, and is reported as an error rather than guessed.
        let got = match got { Ok(g) => g, Err(_) => return Ok(()) };
        // Reference: scale so that the integer part has d digits, round half up.
        let e = got.exp - d as i64;
        let scaled = if e >= 0 {
            x.clone() / rug::Integer::from(rug::Integer::u_pow_u(10, e as u32))
        } else {
            x.clone() * rug::Integer::from(rug::Integer::u_pow_u(10, (-e) as u32))
        };
        let rounded = (&scaled + Rational::from((1, 2))).floor();
        prop_assert_eq!(got.digits, rounded.numer().to_string());
    }
}

/// An exact tie can only be a point enclosure of a decimal midpoint (F(n) never is one: it is a
/// non-zero algebraic multiple of π^±1). It is rounded half to even, as MPFR's conversion does.
#[test]
fn an_exact_tie_rounds_half_to_even() {
    let at =
        |x: f64, d: u64| decide(&Interval::point(Float::with_val(64, x)), d).map(|d| d.to_string());
    assert_eq!(at(0.125, 2).as_deref(), Some("0.12"));
    assert_eq!(at(0.375, 2).as_deref(), Some("0.38"));
    assert_eq!(at(2.5, 1).as_deref(), Some("2"));
    // A hair above or below the tie is decided by the side, not by the tie rule.
    let eps = Float::with_val(64, 2f64.powi(-50));
    let above = Interval::around(&Float::with_val(64, 0.125 + 2f64.powi(-49)), &eps);
    assert_eq!(decide(&above, 2).unwrap().to_string(), "0.13");
}

/// MPFR's conversion rounded toward zero, as (negative, digits, exponent): the independent
/// reference for the exact truncation.
fn mpfr_truncated(x: &Float, n: usize) -> (bool, String, i64) {
    let (neg, s, e) = x.to_sign_string_exp_round(10, Some(n), rug::float::Round::Zero);
    (neg, s, i64::from(e.unwrap()))
}

proptest! {
    /// The exact truncation of the ball decision gives MPFR's toward-zero digits, at every
    /// binary exponent (fractions, integers, numbers far above 10ⁿ) and either sign.
    #[test]
    fn truncated_digits_are_mpfrs_toward_zero_digits(
        mant in any::<i64>().prop_filter("non-zero", |m| *m != 0),
        shift in -400i32..400, prec in 2u32..300, n in 1usize..120,
    ) {
        let x = Float::with_val(prec, mant) << shift;
        prop_assert_eq!(truncated_digits(&x, n as u64), Some(mpfr_truncated(&x, n)));
    }
}

#[test]
fn truncated_digits_of_long_numbers_split_in_halves_agree_with_mpfr() {
    // Above 2¹⁷ bits the integer is converted in two halves; 10⁵ digits of π and of 1/3·2⁻⁹⁰⁰⁰
    // (a long run of one digit, where a lost zero in the lower half would show).
    let p = 340_000;
    for x in [
        Float::with_val(p, rug::float::Constant::Pi),
        (Float::with_val(p, 1) / 3u32) >> 9000u32,
        Float::with_val(p, rug::ops::Pow::pow(Float::with_val(p, 10u32), 40_000u32)) + 7u32,
    ] {
        assert_eq!(
            truncated_digits(&x, 100_000),
            Some(mpfr_truncated(&x, 100_000))
        );
    }
    assert_eq!(truncated_digits(&Float::with_val(10, 0), 3), None);
}
