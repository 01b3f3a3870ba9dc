//! Midpoint–radius balls and their radius arithmetic, against exact rationals and evaluations at
//! four times the precision: every bound keeps its direction, every ball holds every value its
//! operation takes on its inputs' balls (not only at the midpoints), and the decimal decision
//! from one conversion agrees with deciding both ends.

use brdfnorm::numeric::ziv_rounding::Target;
use brdfnorm::numeric::{Ball, Digits, Interval, Mag};
use proptest::prelude::*;
use rug::float::Round;
use rug::{Float, Rational};

fn q(x: &Float) -> Rational {
    x.to_rational().expect("finite")
}

fn mag_q(m: Mag) -> Rational {
    q(&m.to_float())
}

/// |m − x| ≤ r, decided exactly.
fn holds(b: &Ball, x: &Rational) -> bool {
    !b.is_finite() || Rational::from(&q(b.mid_ref()) - x).abs() <= mag_q(b.rad())
}

/// A positive Mag from a mantissa and an exponent (its exact value is what is tested).
fn mag(m: u64, e: i64) -> Mag {
    Mag::from_u64(m).mul(&Mag::pow2(e))
}

/// 1 + 2^(−28): the most an upward 30-bit rounding may add.
fn slack() -> Rational {
    Rational::from(1) + (Rational::from(1) >> 28u32)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4_000))]

    /// add, mul, div round up and mul_lower, sub_lower round down, each by at most 2^(−28)
    /// relative; the exact value is between.
    #[test]
    fn mag_operations_round_in_their_direction(
        a in 1u64..u64::MAX, ea in -300i64..300, b in 1u64..u64::MAX, eb in -300i64..300,
    ) {
        let (ma, mb) = (mag(a, ea), mag(b, eb));
        let (x, y) = (mag_q(ma), mag_q(mb));
        let sum = Rational::from(&x + &y);
        let s = mag_q(ma.add(&mb));
        prop_assert!(sum <= s && s <= Rational::from(&sum * &slack()), "add");
        let prod = Rational::from(&x * &y);
        let m = mag_q(ma.mul(&mb));
        prop_assert!(prod <= m && m <= Rational::from(&prod * &slack()), "mul");
        prop_assert!(mag_q(ma.mul_lower(&mb)) <= prod, "mul_lower");
        let quot = Rational::from(&x / &y);
        let d = mag_q(ma.div(&mb));
        prop_assert!(quot <= d && d <= Rational::from(&quot * &slack()), "div");
        let diff = Rational::from(&x - &y);
        let l = mag_q(ma.sub_lower(&mb));
        if diff > 0 {
            prop_assert!(l <= diff && Rational::from(&l * &slack()) >= diff, "sub_lower");
        } else {
            prop_assert!(l == 0, "sub_lower below 0");
        }
        prop_assert_eq!(ma < mb, x < y, "order");
    }

    /// from_float bounds |x| above and from_float_lower below, each within 2⁻²⁹ of |x| (and
    /// equal to it when |x| fits in 30 bits), at precisions of one limb to several; expm1 and
    /// sqrt_lower keep their directions against MPFR at 256 bits.
    #[test]
    fn mag_conversions_and_functions_bound_the_value(
        num in -1_000_000_000i64..1_000_000_000, den in 1i64..1_000_000_000, e in -200i32..200,
        prec in 2u32..400,
    ) {
        let x = Float::with_val(prec, Rational::from((num, den))) << e;
        let ax = q(&x).abs();
        let (up, down) = (mag_q(Mag::from_float(&x)), mag_q(Mag::from_float_lower(&x)));
        prop_assert!(up >= ax && down <= ax);
        let tight = Rational::from((1, 1u64 << 29));
        let (most, least) = (&ax * (Rational::from(1) + &tight), &ax * (Rational::from(1) - &tight));
        prop_assert!(up <= most, "from_float loose");
        prop_assert!(down >= least, "from_float_lower loose");
        if prec <= 30 {
            prop_assert!(up == ax && down == ax, "a 30-bit |x| is held exactly");
        }
        let m = Mag::from_float(&x);
        if m.bit_length().is_some_and(|b| b < 20) {
            let exact = Float::with_val_round(256, m.to_float().exp_m1_ref(), Round::Down).0;
            prop_assert!(m.expm1().to_float() >= exact, "expm1");
        }
        let r = m.sqrt_lower().to_float();
        prop_assert!(Rational::from(&q(&r) * &q(&r)) <= mag_q(m), "sqrt_lower");
    }
}

/// A ball about `x` at `p` bits with radius |x|·2^(−k) (or exactly x, for k = 0), and a point
/// of it: the midpoint moved by t·r, t ∈ {−1, −½, 0, ½, 1} — an exact dyadic rational.
fn ball_and_point(x: &Rational, p: u32, k: u32, t: i32) -> (Ball, Rational) {
    let mid = Float::with_val(p, x);
    let rad = if k == 0 {
        Mag::ZERO
    } else {
        Mag::from_float(&mid).mul(&Mag::pow2(-i64::from(k)))
    };
    let point = q(&mid) + mag_q(rad) * Rational::from((t, 2));
    (Ball::new(mid, rad), point)
}

fn rational() -> impl Strategy<Value = Rational> {
    (-100_000i64..100_000, 1i64..10_000).prop_map(|(a, b)| Rational::from((a, b)))
}

/// The value of f at a dyadic rational point, enclosed at `p` bits by rounding down and up. The
/// point is held exactly (at as many bits as its numerator has): rounded to `p` bits first, it
/// could fall outside the ball it was drawn from.
fn ends_at(p: u32, x: &Rational, f: fn(&Float, u32) -> (Float, Float)) -> (Rational, Rational) {
    let bits = x.numer().significant_bits().max(p);
    let exact = Float::with_val(bits, x);
    assert!(q(&exact) == *x, "the point {x} is not dyadic");
    let (lo, hi) = f(&exact, p);
    (q(&lo), q(&hi))
}

/// Whether `got` holds f(x), decided on MPFR's enclosures of f(x) from `first` bits up: held when
/// both ends are in the ball, refused when neither interval meets the other, else decided again at
/// twice the precision (a bound as sharp as the series remainder of atan at a tiny x needs many
/// bits to tell from the value). Still undecided at 2¹⁶ bits, f(x) sits within 2⁻⁶⁰⁰⁰⁰ of the
/// ball's edge, and the ball is taken to hold it.
fn holds_value(got: &Ball, x: &Rational, first: u32, f: fn(&Float, u32) -> (Float, Float)) -> bool {
    if !got.is_finite() {
        return true;
    }
    let (m, r) = (q(got.mid_ref()), mag_q(got.rad()));
    let mut wide = first;
    loop {
        let (lo, hi) = ends_at(wide, x, f);
        if holds(got, &lo) && holds(got, &hi) {
            return true;
        }
        if hi < Rational::from(&m - &r) || lo > Rational::from(&m + &r) {
            return false;
        }
        if wide >= 1 << 16 {
            return true;
        }
        wide *= 2;
    }
}

macro_rules! directed {
    ($name:ident, $method:ident) => {
        fn $name(x: &Float, p: u32) -> (Float, Float) {
            (
                Float::with_val_round(p, x.$method(), Round::Down).0,
                Float::with_val_round(p, x.$method(), Round::Up).0,
            )
        }
    };
}
directed!(sqrt_ends, sqrt_ref);
directed!(exp_ends, exp_ref);
directed!(exp2_ends, exp2_ref);
directed!(expm1_ends, exp_m1_ref);
directed!(ln_ends, ln_ref);
directed!(sin_ends, sin_ref);
directed!(cos_ends, cos_ref);
directed!(atan_ends, atan_ref);

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4_000))]

    /// +, −, ×, ÷ of balls with radii from half the value down to nothing: the result holds the
    /// exact result at points of the inputs' balls, their ends included.
    #[test]
    fn arithmetic_holds_every_value_of_the_inputs(
        x in rational(), y in rational(), p in 16u32..300, kx in 0u32..200, ky in 0u32..200,
        tx in -2i32..=2, ty in -2i32..=2,
    ) {
        let (bx, px) = ball_and_point(&x, p, kx, tx);
        let (by, py) = ball_and_point(&y, p, ky, ty);
        prop_assert!(holds(&bx.add(&by), &Rational::from(&px + &py)), "add");
        prop_assert!(holds(&bx.sub(&by), &Rational::from(&px - &py)), "sub");
        prop_assert!(holds(&bx.mul(&by), &Rational::from(&px * &py)), "mul");
        prop_assert!(holds(&bx.mul_pow2(-7), &(px.clone() >> 7u32)), "mul_pow2");
        let c = Float::with_val(p, &y);
        prop_assert!(holds(&bx.mul_exact(&c), &Rational::from(&px * &q(&c))), "mul_exact");
        if py != 0 {
            prop_assert!(holds(&bx.div(&by), &Rational::from(&px / &py)), "div");
        }
    }

    /// x/z by integer division (from 4096 bits; by MPFR's below): the result holds the exact
    /// quotient at points of x's ball, for integers from one bit to several hundred, of either
    /// sign, and in integers stays as tight as MPFR's
    /// quotient of the midpoints (its radius within a few ulps of the input's relative radius).
    #[test]
    fn division_by_an_integer_holds_every_value(
        x in rational(), p in prop_oneof![16u32..300, 4096u32..4400], k in 0u32..200,
        t in -2i32..=2, z in any::<i64>().prop_filter("non-zero", |z| *z != 0), e in 0u32..400,
    ) {
        let (bx, px) = ball_and_point(&x, p, k, t);
        let z = rug::Integer::from(z) << e;
        let got = bx.div_integer(&z);
        prop_assert!(holds(&got, &Rational::from(&px / &z)), "{:?} / {}: {:?}", bx, z, got);
        prop_assert_eq!(got.prec(), p);
        if x != 0 && p >= 4096 {
            // |m/z|·(2^(−k) + 2^(−p+2)): the input's relative radius (its own upward rounding,
            // |z|'s downward one and the quotient's upward one, 2^(−28) each) plus the
            // truncation and the rounding of the quotient.
            let mid = q(bx.mid_ref()) / Rational::from(&z);
            let rel = if k == 0 { Rational::from(0) } else { Rational::from(1) >> k };
            let three = slack() * slack() * slack();
            let room = mid.abs() * (rel * three + (Rational::from(1) >> (p - 2)));
            prop_assert!(mag_q(got.rad()) <= room, "radius {:?} of {:?}", got.rad(), got);
        }
    }

    /// atan, √, exp, 2ˣ, expm1 and ln: the result holds f at points of the input ball, f enclosed
    /// from four times the precision plus 64 bits up.
    #[test]
    fn functions_hold_every_value_of_the_input(
        x in (-40_000i64..40_000, 1i64..1000), p in 16u32..300, k in 0u32..200, t in -2i32..=2,
    ) {
        let x = Rational::from(x);
        let (b, point) = ball_and_point(&x, p, k, t);
        let check = |name: &str, got: Ball, f: fn(&Float, u32) -> (Float, Float)| {
            assert!(holds_value(&got, &point, 4 * p + 64, f), "{name} of {b:?} at {point}: {got:?}");
        };
        check("atan", b.atan(), atan_ends);
        if point > 0 {
            check("sqrt", b.sqrt(), sqrt_ends);
            check("ln", b.ln(), ln_ends);
        }
        if x.clone().abs() < 50 {
            // xᵏ, sin and cos at the same points, against MPFR's directed roundings.
            for k in [0u32, 1, 2, 5, 37] {
                let want = |x: &Float| {
                    let p = x.prec();
                    (
                        Float::with_val_round(p, rug::ops::Pow::pow(x, k), Round::Down).0,
                        Float::with_val_round(p, rug::ops::Pow::pow(x, k), Round::Up).0,
                    )
                };
                // The point exactly (its bits span at most some 500 places), then xᵏ both ways.
                let (lo, hi) = want(&Float::with_val(1024, &point));
                let got = b.pow_u(k);
                assert!(holds(&got, &q(&lo)) && holds(&got, &q(&hi)), "pow_u {k} of {b:?}: {got:?}");
            }
            let (sin, cos) = b.sin_cos();
            check("sin_cos: sin", sin, sin_ends);
            check("sin_cos: cos", cos, cos_ends);
        }
        if x.clone().abs() < 1000 {
            check("exp", b.exp(), exp_ends);
            check("exp2", b.exp2(), exp2_ends);
            check("expm1", b.expm1(), expm1_ends);
        }
    }

    /// atan, ln and exp of an exact float, at one limb to past the table route's last precision
    /// (320 bits) and over exponents from 2⁻²⁰⁰ to 2²⁰⁰ (atan's four branches: either sign,
    /// either side of 1; ln on either side of 1 and next to it; exp up to 2²¹): the ball holds
    /// MPFR's value and is as tight as MPFR's correctly rounded one (within an ulp of the value).
    #[test]
    fn atan_ln_and_exp_of_a_float_are_held_to_an_ulp(
        num in -1_000_000_000i64..1_000_000_000, den in 1i64..1_000_000_000, e in -200i32..200,
        p in 2u32..400, near_one in any::<bool>(),
    ) {
        let x = if near_one {
            // 1 + num·2^(−|e|−30): where ln loses its relative accuracy if a reduction cancels.
            Float::with_val(p, 1) + (Float::with_val(p, num) >> (e.unsigned_abs() + 30))
        } else {
            Float::with_val(p, Rational::from((num, den))) << e
        };
        let ulp_bound = |v: &Float| {
            // One ulp of the result's midpoint, a p-bit float 0.1b…b·2^e: 2^(e − p).
            v.get_exp().map_or(Rational::from(0), |e| Rational::from(1) << (e - p as i32).max(-100_000))
        };
        let check = |name: &str, got: Ball, f: fn(&Float, u32) -> (Float, Float)| {
            prop_assert!(holds_value(&got, &q(&x), 4 * p + 64, f), "{} of {}: {:?}", name, x, got);
            prop_assert!(
                mag_q(got.rad()) <= ulp_bound(got.mid_ref()),
                "{} of {} at {} bits: radius {} above an ulp", name, x, p, got.rad().to_float()
            );
            Ok(())
        };
        check("atan", Ball::exact(x.clone()).atan(), atan_ends)?;
        if x > 0 {
            check("ln", Ball::exact(x.clone()).ln(), ln_ends)?;
        }
        if x.clone().abs() < (1u32 << 21) {
            // Past 2²⁰ MPFR's own exp serves: both sides of the switch.
            check("exp", Ball::exact(x.clone()).exp(), exp_ends)?;
        }
    }

    /// The decision from one conversion of the midpoint never differs from deciding both ends
    /// (at four times the precision, so that the ends themselves are exact): never a digit the
    /// ball does not determine.
    #[test]
    fn the_ball_decision_agrees_with_both_ends(
        x in rational(), p in 40u32..400, k in 20u32..400, d in 1u64..30,
    ) {
        prop_assume!(x != 0);
        let (b, _) = ball_and_point(&x, p, k.min(p + 8), 0);
        let (lo, hi) = b.ends(4 * p + 64);
        let reference = Digits(d).decide(&Interval::from_ends(lo, hi));
        let got = Digits(d).decide_ball(&b);
        if let Some(g) = &got {
            prop_assert_eq!(Some(g), reference.as_ref(), "{:?} to {} digits", b, d);
        }
    }
}

fn float(s: &str, p: u32) -> Float {
    Float::with_val(p, Float::parse(s).unwrap())
}

#[test]
fn a_ball_reaching_into_the_decade_below_is_undecided() {
    // 1.0000000001 ± 6·10⁻⁷ holds 0.9999994 (6 digits: 0.999999) and 1.0000006 (1.00000): the
    // boundary below 1 is 0.9999995, ten times nearer than a boundary of the decade above 1.
    let b = Ball::new(
        float("1.0000000001", 200),
        Mag::from_float(&float("6e-7", 64)),
    );
    assert_eq!(Digits(6).decide_ball(&b), None);
    // Within 4·10⁻⁷ it stays above 0.9999995 and below 1.000005: decided.
    let b = Ball::new(
        float("1.0000000001", 200),
        Mag::from_float(&float("4e-7", 64)),
    );
    assert_eq!(Digits(6).decide_ball(&b).unwrap().to_string(), "1.00000");
}

#[test]
fn a_ball_across_a_midpoint_is_undecided_and_one_beside_it_is_decided() {
    // 0.1235 is the midpoint between 0.123 and 0.124 at 3 digits.
    let near = Ball::new(
        float("0.12350001", 200),
        Mag::from_float(&float("2e-8", 64)),
    );
    assert_eq!(Digits(3).decide_ball(&near), None);
    let beside = Ball::new(
        float("0.12350001", 200),
        Mag::from_float(&float("5e-9", 64)),
    );
    assert_eq!(Digits(3).decide_ball(&beside).unwrap().to_string(), "0.124");
}

#[test]
fn a_carry_through_nines_moves_to_the_next_decade() {
    let b = Ball::new(float("0.99996", 200), Mag::from_float(&float("1e-9", 64)));
    let d = Digits(4).decide_ball(&b).unwrap();
    assert_eq!(
        (d.digits.as_str(), d.exp, d.to_string()),
        ("1000", 1, "1.000".to_string())
    );
}

#[test]
fn pi_decides_to_its_published_digits() {
    // 3.14159265358979323846264338327950288…
    let d = Digits(30).decide_ball(&Ball::pi(200)).unwrap();
    assert_eq!(d.to_string(), "3.14159265358979323846264338328");
}

#[test]
fn a_ball_a_fifth_of_a_unit_across_a_midpoint_is_undecided() {
    // 0.1235 − u/2 ± 0.7u, u = 10⁻⁵⁷ (the last digit a 200-bit midpoint is converted to at 3
    // digits): truncated, the midpoint's tail is 4999…9, one short of the boundary, and the ball
    // reaches 0.2u past 0.1235, where 3 digits round to 0.124.
    let u = Rational::from((1, rug::Integer::from(rug::Integer::u_pow_u(10, 57))));
    let mid = Rational::from((1235, 10_000)) - Rational::from(&u / 2u32);
    let b = Ball::new(
        Float::with_val(200, &mid),
        Mag::from_float(&Float::with_val(64, &u * Rational::from((7, 10)))),
    );
    assert_eq!(Digits(3).decide_ball(&b), None);
}

/// The table route's edges, which random draws rarely hit: ±1 and powers of two, where atan
/// changes branch and ln's reduction lands on c = 1 (ln 1 = 0 exactly); 45/64 and the float
/// below 90/64, the ends of ln's table; exp at ±2²⁰ and just past, where MPFR takes over;
/// arguments of 2^(±10⁶), where atan's t² and 1/x leave the range a double could hold; and the
/// precisions either side of the route's limits (7, 8, 320, 321 bits). Each against MPFR at 4p + 64
/// bits or more, within an ulp.
#[test]
fn atan_ln_and_exp_hold_their_edge_cases() {
    for p in [7u32, 8, 16, 53, 64, 119, 127, 128, 200, 320, 321] {
        let f = |s: &str| Float::with_val(p, Float::parse(s).unwrap());
        let below_90_64 = Float::with_val(p, 90) / 64u32 - (Float::with_val(p, 1) >> p);
        let xs = [
            f("1"),
            f("-1"),
            f("2"),
            f("0.5"),
            f("1024"),
            Float::with_val(p, 45) / 64u32,
            below_90_64,
            Float::with_val(p, 1u32 << 20),
            -Float::with_val(p, 1u32 << 20),
            Float::with_val(p, (1u32 << 20) + 1),
            Float::with_val(p, 1) >> 1_000_000i32,
            -(Float::with_val(p, 3) << 1_000_000i32),
        ];
        for x in xs {
            let ulp = |v: &Float| {
                v.get_exp()
                    .map_or(Rational::from(0), |e| Rational::from(1) << (e - p as i32))
            };
            let check = |name: &str, got: Ball, f: fn(&Float, u32) -> (Float, Float)| {
                assert!(
                    holds_value(&got, &q(&x), 4 * p + 64, f),
                    "{name} of {x} at {p} bits: {got:?}"
                );
                assert!(
                    mag_q(got.rad()) <= ulp(got.mid_ref()),
                    "{name} of {x} at {p} bits: radius above an ulp"
                );
            };
            check("atan", Ball::exact(x.clone()).atan(), atan_ends);
            if x > 0 {
                check("ln", Ball::exact(x.clone()).ln(), ln_ends);
            }
            if x.clone().abs() < (1u32 << 21) {
                check("exp", Ball::exact(x.clone()).exp(), exp_ends);
            }
        }
        // ln 1 = 0 and atan 0 = 0 exactly, as MPFR gives them.
        let one = Ball::exact(Float::with_val(p, 1)).ln();
        assert!(
            one.mid_ref().is_zero() && one.rad().is_zero(),
            "ln 1 at {p} bits: {one:?}"
        );
        let zero = Ball::exact(Float::with_val(p, 0)).atan();
        assert!(zero.mid_ref().is_zero() && zero.rad().is_zero());
    }
}
