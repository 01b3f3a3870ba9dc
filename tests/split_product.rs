//! Products on two cores against GMP's and MPFR's own products: the same integers, the same
//! correctly rounded floats with the same reported direction, the same balls.

use brdfnorm::numeric::Ball;
use brdfnorm::numeric::split_product::{SHORT_BITS, SPLIT_PRODUCT_BITS, float_product, product};
use proptest::prelude::*;
use rug::float::{Constant, Round};
use rug::{Float, Integer};

/// An integer of about `bits` bits with a pattern of its own (powers of 3 and 7 mixed), signed.
fn long_integer(bits: u32, seed: u32, negative: bool) -> Integer {
    let a = Integer::from(Integer::u_pow_u(3, bits * 100 / 159)) ^ Integer::from(seed);
    let b = Integer::from(Integer::u_pow_u(7, bits * 100 / 281 / 2));
    let z = (a + b).keep_bits(bits);
    if negative { -z } else { z }
}

#[test]
fn split_products_are_gmps_products() {
    let (t, short) = (SPLIT_PRODUCT_BITS, SHORT_BITS);
    // At and above both thresholds (split), and a long operand with a short one of a few words
    // below its threshold, which GMP takes in one pass.
    for (la, lb) in [
        (t, short),
        (t, t),
        (t + 1, t / 2),
        (3 * t, t),
        (t, 5 * t),
        (2_000_003, 1_000_001),
        (3 * t, short - 1),
    ] {
        for (na, nb) in [(false, false), (true, false), (false, true), (true, true)] {
            let a = long_integer(la, la ^ 0x5a5a, na);
            let b = long_integer(lb, lb ^ 0x3c3c, nb);
            assert_eq!(
                product(&a, &b),
                Integer::from(&a * &b),
                "{la} × {lb} bits, signs {na} {nb}"
            );
        }
    }
    // Zero and one against a long operand.
    let a = long_integer(3 * t, 1, true);
    assert_eq!(product(&a, &Integer::new()), 0);
    assert_eq!(product(&Integer::from(1), &a), a);
}

#[test]
fn float_products_are_mpfrs_correctly_rounded_products() {
    let pi = |p: u32| Float::with_val(p, Constant::Pi);
    // Each with a midpoint of 2^17 bits or more, so that the product is split.
    for (px, py, prec) in [
        (300_000u32, 300_000u32, 300_000u32),
        (300_000, 150_000, 300_000),
        (150_000, 300_000, 100_000),
        (200_000, 200_000, 400_001),
        (SPLIT_PRODUCT_BITS, SHORT_BITS, SPLIT_PRODUCT_BITS),
    ] {
        let x = pi(px) * -3i32;
        let y = Float::with_val(py, 2).sqrt() >> 700u32;
        assert_eq!(
            float_product(&x, &y, prec),
            Float::with_val_round(prec, &x * &y, Round::Nearest),
            "{px} × {py} bits to {prec}"
        );
    }
    // An exact product reports Equal.
    let x = Float::with_val(200_000, 3) << 100_000u32;
    let y = Float::with_val(200_000, -5i32);
    assert_eq!(
        float_product(&x, &y, 200_000),
        (
            Float::with_val(200_000, -15i32) << 100_000u32,
            std::cmp::Ordering::Equal
        )
    );
    // Ties: x = 2^p + 1 (p + 1 bits, odd) times a long 1 rounds to p bits by ties to even, down;
    // 2^p + 3 rounds up. Both with the direction MPFR reports.
    let p = 200_000u32;
    let one = Float::with_val(p, 1);
    for tail in [1u32, 3] {
        let x = Float::with_val(p + 1, Integer::from(Integer::u_pow_u(2, p)) + tail);
        let want = Float::with_val_round(p, &x * &one, Round::Nearest);
        assert_ne!(want.1, std::cmp::Ordering::Equal);
        assert_eq!(float_product(&x, &one, p), want, "2^p + {tail}");
    }
}

#[test]
fn balls_multiplied_on_two_cores_are_the_same_balls() {
    let a = Ball::pi(250_000);
    let b = Ball::exact(Float::with_val(250_000, 10_005)).sqrt().neg();
    let (m, n) = (a.mul(&b), a.mul_two_cores(&b));
    assert_eq!((m.mid(), m.rad()), (n.mid(), n.rad()));
    let want = Float::with_val(250_300, Constant::Pi) * -Float::with_val(250_300, 10_005).sqrt();
    assert!(n.contains(&want));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]
    #[test]
    fn split_product_law(la in 1u32..400_000, lb in 1u32..400_000, sa: bool, sb: bool, seed: u32) {
        let a = long_integer(la, seed, sa);
        let b = long_integer(lb, seed.rotate_left(7), sb);
        prop_assert_eq!(product(&a, &b), Integer::from(&a * &b));
    }

    #[test]
    fn float_product_rounds_as_mpfr(px in 64u32..300_000, py in 64u32..300_000, prec in 64u32..400_000, k in 1u32..1_000_000, e in -2000i32..2000) {
        let x = Float::with_val(px, Constant::Pi) * k;
        let y = Float::with_val(py, k + 7).sqrt() << e;
        prop_assert_eq!(float_product(&x, &y, prec), Float::with_val_round(prec, &x * &y, Round::Nearest));
    }
}
