//! π by the Chudnovsky series against MPFR's π, x/π through the series' halves against x divided
//! by MPFR's π, and F's digits through it against an evaluation with MPFR's π alone.

use brdfnorm::lobe::{Exponent, Lobe};
use brdfnorm::numeric::over_pi::over_pi;
use brdfnorm::numeric::pi::{THRESHOLD_BITS, chudnovsky, chudnovsky_inv, inv_pi, pi};
use brdfnorm::numeric::{Ball, Mag};
use proptest::prelude::*;
use rug::float::{Constant, Round};
use rug::{Float, Rational};

#[test]
fn chudnovsky_is_mpfrs_pi_bit_for_bit_at_chosen_precisions() {
    for prec in [
        2u32, 3, 53, 64, 113, 1000, 4096, 30_000, 30_001, 65_536, 100_000, 333_333, 1_000_003,
    ] {
        assert_eq!(
            chudnovsky(prec),
            Float::with_val(prec, Constant::Pi),
            "prec {prec}"
        );
    }
    // The cached entry point agrees on both sides of the threshold.
    for prec in [THRESHOLD_BITS - 1, THRESHOLD_BITS, THRESHOLD_BITS + 7] {
        assert_eq!(pi(prec), Float::with_val(prec, Constant::Pi));
        assert_eq!(pi(prec), pi(prec));
    }
}

/// 1/π correctly rounded to `prec` bits from MPFR's π alone: its AGM value rounded down and up
/// at twice the precision plus 64 bits, each inverted outward, must round alike (they do at
/// every precision tested; a disagreement fails the test rather than guessing).
fn mpfr_inv_pi(prec: u32) -> Float {
    let wp = 2 * prec + 64;
    let lo = Float::with_val_round(wp, Constant::Pi, Round::Down).0;
    let hi = Float::with_val_round(wp, Constant::Pi, Round::Up).0;
    let a = Float::with_val_round(wp, 1 / &hi, Round::Down).0;
    let b = Float::with_val_round(wp, 1 / &lo, Round::Up).0;
    let (ra, rb) = (Float::with_val(prec, &a), Float::with_val(prec, &b));
    assert_eq!(ra, rb, "the reference itself is undecided at {prec} bits");
    ra
}

#[test]
fn the_series_reciprocal_is_mpfrs_inverse_pi_bit_for_bit() {
    for prec in [2u32, 53, 113, 4096, 30_000, 65_536, 333_333] {
        assert_eq!(chudnovsky_inv(prec), mpfr_inv_pi(prec), "prec {prec}");
    }
    // Both sides of the threshold, through the cache.
    for prec in [64, THRESHOLD_BITS - 1, THRESHOLD_BITS, THRESHOLD_BITS + 7] {
        assert_eq!(inv_pi(prec), mpfr_inv_pi(prec), "prec {prec}");
        assert_eq!(inv_pi(prec), inv_pi(prec));
    }
}

/// The halves' sum T/Q, merged exactly here, is within 2^(−wp−8) of 1/π·426880·√10005 (the
/// series' whole sum): the tail bound that `over_pi` widens its sum by, checked against MPFR's
/// π at 300 bits more.
#[test]
fn the_halves_sum_is_within_the_claimed_tail() {
    use brdfnorm::numeric::pi::{INV_PI_DENOMINATOR, series_halves};
    use rug::Integer;
    for wp in [THRESHOLD_BITS, 65_536, 100_003] {
        let h = series_halves(wp);
        let t = Integer::from(&h.t1 * &h.q2) + Integer::from(&h.p1 * &h.t2);
        let q = Integer::from(&h.q1 * &h.q2);
        let w = wp + 300;
        let sum = Float::with_val(w, Rational::from((t, q)));
        // The whole series' sum: 426880·10005/(√10005·π).
        let whole = Float::with_val(w, INV_PI_DENOMINATOR)
            / (Float::with_val(w, 10_005).sqrt() * Float::with_val(w, Constant::Pi));
        let err = Float::with_val(w, &sum - &whole).abs();
        assert!(
            err < (whole >> (wp + 8)),
            "wp {wp}: the tail exceeds 2^(−wp−8)"
        );
    }
}

/// x/π by [`over_pi`] holds x/π computed with MPFR's π at 300 bits more, and its radius is
/// within 2⁴ ulps of the value's (plus what x's own radius contributes), at each x and at
/// precisions on both sides of the threshold. Above it, each precision is used only here (the
/// property test below stays between 40 000 and 100 000 bits), so the first call sums the series
/// and the second uses the 1/π it kept; below it, both calls are x·(1/π).
fn check_over_pi(prec: u32, x: &Ball, exact_x: &Float) {
    let want = Float::with_val(
        prec + 300,
        exact_x / Float::with_val(prec + 300, Constant::Pi),
    );
    let allowance = Mag::from_float(&want)
        .mul(&Mag::pow2(4 - i64::from(prec)))
        .add(&x.rad().mul(&Mag::from_float(&Float::with_val(64, 0.32))));
    for call in ["series", "kept"] {
        let r = over_pi(prec, || x.clone());
        assert!(r.contains(&want), "{call} at {prec} bits: x/π not enclosed");
        assert!(
            r.rad() <= allowance,
            "{call} at {prec} bits: radius {} against {}",
            r.rad().to_float(),
            allowance.to_float()
        );
    }
}

#[test]
fn over_pi_encloses_x_over_mpfrs_pi_tightly() {
    for (i, prec) in [THRESHOLD_BITS - 3, THRESHOLD_BITS + 3, 100_501, 200_003]
        .into_iter()
        .enumerate()
    {
        // An exact integer, a negative one, a huge and a tiny power of two, and a ball with a
        // radius (√2 at the working precision): each at its own precision, so each first call
        // is a first.
        let prec = prec + 10 * i as u32;
        let cases: Vec<(Ball, Float)> = vec![
            (
                Ball::exact(Float::with_val(prec, 3)),
                Float::with_val(64, 3),
            ),
            (
                Ball::exact(Float::with_val(prec, -1_000_003)),
                Float::with_val(64, -1_000_003),
            ),
            (
                Ball::exact(Float::with_val(prec, 1) << 5000u32),
                Float::with_val(64, 1) << 5000u32,
            ),
            (
                Ball::exact(Float::with_val(prec, 1) >> 5000u32),
                Float::with_val(64, 1) >> 5000u32,
            ),
            (
                Ball::exact(Float::with_val(prec, 2)).sqrt(),
                Float::with_val(prec + 300, 2).sqrt(),
            ),
        ];
        for (j, (x, exact_x)) in cases.iter().enumerate() {
            check_over_pi(prec + j as u32, x, exact_x);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(8))]
    #[test]
    fn over_pi_holds_p_over_q_pi(prec in 40_000u32..=100_000, p in -10_000i64..10_000, q in 1i64..1000) {
        let r = Rational::from((p, q));
        let x = Ball::rational(&r, prec);
        let exact_x = Float::with_val(prec + 300, &r);
        let want = Float::with_val(prec + 300, &exact_x / Float::with_val(prec + 300, Constant::Pi));
        prop_assert!(over_pi(prec, || x.clone()).contains(&want));
        prop_assert!(over_pi(prec, || x.clone()).contains(&want));
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]
    #[test]
    fn chudnovsky_is_correctly_rounded(prec in 2u32..=100_000) {
        prop_assert_eq!(chudnovsky(prec), Float::with_val(prec, Constant::Pi));
    }

    #[test]
    fn inv_pi_is_correctly_rounded(prec in 2u32..=100_000) {
        prop_assert_eq!(inv_pi(prec), mpfr_inv_pi(prec));
    }
}

#[test]
fn f_digits_through_chudnovsky_match_mpfrs_pi() {
    // F_B(1001) = (n+2)(n+4)/(8π(2^(−n/2) + n)), 2^(−1001/2) = 2^(−501)·√2, with MPFR's π at a
    // precision well above the 20 000 digits compared.
    let d = 20_000;
    let p = 70_000;
    let n = 1001u32;
    let x = (Float::with_val(p, 2).sqrt() >> 501u32) + n;
    let f = Float::with_val(p, (n + 2) * (n + 4)) / (Float::with_val(p, Constant::Pi) * 8u32 * x);
    let want = f.to_string_radix(10, Some(d + 5));
    let got = brdfnorm::factor_digits(
        Lobe::BlinnPhongBrdf,
        &Exponent::from_integer(1001),
        d as u64,
    )
    .unwrap()
    .to_string();
    let digits = |s: &str| {
        s.replace('.', "")
            .chars()
            .take_while(|c| c.is_ascii_digit())
            .collect::<String>()
    };
    assert_eq!(digits(&got)[..d - 2], digits(&want)[..d - 2]);
}
