//! Every check of `verify` can fail: wrong closed forms are substituted into the checking path and
//! must be rejected with a witness exponent and the two differing values.

use brdfnorm::exact::{QSqrt2, WithLn2};
use brdfnorm::lobe::{Energy, Exponent, Lobe, Quantity, closed};
use brdfnorm::verify::{self, Check, Config};
use rug::Rational;

fn run(lobes: &[Lobe], start: i64, end: i64, form: closed::ClosedForm<Rational>) -> verify::Report {
    let cfg = Config::new(lobes.to_vec(), start, end, 30).unwrap();
    verify::run_with(&cfg, form, brdfnorm::lobe::digits, &|| {})
}

fn energy(x: QSqrt2<Rational>) -> brdfnorm::lobe::Result<Energy<Rational>> {
    Ok(Energy {
        over_pi: WithLn2::algebraic(x),
    })
}

/// The widely quoted F = (n+8)/(8π), i.e. E/π = 8/(n+8): right at n = 0 only.
fn n_plus_8(lobe: Lobe, n: i64) -> brdfnorm::lobe::Result<Energy<Rational>> {
    if lobe != Lobe::BlinnPhongBrdf {
        return closed::energy(lobe, n);
    }
    energy(
        QSqrt2::from_i64(8)
            .checked_div(&QSqrt2::from_i64(n + 8))
            .unwrap(),
    )
}

/// A sum where the product belongs: 8(n + 2^(−n/2)) / ((n+2) + (n+4)).
fn sum_for_product(lobe: Lobe, n: i64) -> brdfnorm::lobe::Result<Energy<Rational>> {
    if lobe != Lobe::BlinnPhongBrdf || n == -3 {
        return closed::energy(lobe, n);
    }
    let num = QSqrt2::from_i64(n)
        .add(&QSqrt2::pow2_half(-n))
        .scale(&Rational::from(8));
    energy(num.checked_div(&QSqrt2::from_i64(2 * n + 6)).unwrap())
}

/// A dropped sign: 2^(+n/2) for 2^(−n/2), which agrees at n = 0 only.
fn dropped_sign(lobe: Lobe, n: i64) -> brdfnorm::lobe::Result<Energy<Rational>> {
    if lobe != Lobe::BlinnPhongBrdf || n == -2 || n == -4 {
        return closed::energy(lobe, n);
    }
    let num = QSqrt2::from_i64(n)
        .add(&QSqrt2::pow2_half(n))
        .scale(&Rational::from(8));
    energy(
        num.checked_div(&QSqrt2::from_i64((n + 2) * (n + 4)))
            .unwrap(),
    )
}

/// Off-by-one exponent: Phong with (n+2)/(2π) — the modified-Phong factor on the original lobe.
fn off_by_one(lobe: Lobe, n: i64) -> brdfnorm::lobe::Result<Energy<Rational>> {
    if lobe != Lobe::Phong {
        return closed::energy(lobe, n);
    }
    energy(
        QSqrt2::from_i64(2)
            .checked_div(&QSqrt2::from_i64(n + 2))
            .unwrap(),
    )
}

/// A wrong limit at the exceptional exponent: 4(1 + ln 2) instead of 4(1 − ln 2).
fn wrong_limit(lobe: Lobe, n: i64) -> brdfnorm::lobe::Result<Energy<Rational>> {
    if lobe == Lobe::BlinnPhongBrdf && n == -2 {
        return Ok(Energy {
            over_pi: WithLn2::new(QSqrt2::from_i64(4), QSqrt2::from_i64(4)),
        });
    }
    closed::energy(lobe, n)
}

#[test]
fn the_correct_forms_pass() {
    let r = run(&Lobe::ALL, -6, 40, closed::energy::<Rational>);
    assert!(r.passed(), "{}", brdfnorm::report::verify_text(&r));
    // Phong skips n ≤ −1 (5 values from −6) and phong-brdf n ≤ −2 (4 values) after agreeing on it.
    assert_eq!(r.lobes[0].skipped, 6);
    assert_eq!(r.lobes[1].skipped, 5);
}

#[test]
fn n_plus_8_over_8pi_is_rejected_at_n_1() {
    let r = run(&[Lobe::BlinnPhongBrdf], 0, 20, n_plus_8);
    assert!(!r.passed());
    let f = &r.lobes[0].failures[0];
    assert_eq!((f.n, f.check), (1, Check::Routes));
    assert_eq!(f.expected, "8π/9");
    assert_eq!(f.got, "π·(8/15 + 4/15·√2)");
    // n = 0 is the one exponent where (n+8)/(8π) is right: no failure is reported there.
    assert!(r.lobes[0].failures.iter().all(|f| f.n != 0));
    // Every other n fails, on the exact check and on both digit checks.
    assert_eq!(
        r.lobes[0]
            .failures
            .iter()
            .filter(|f| f.check == Check::Routes)
            .count(),
        20
    );
    assert!(
        r.lobes[0]
            .failures
            .iter()
            .any(|f| f.check == Check::FactorDigits && f.n == 1)
    );
}

#[test]
fn a_sum_for_the_product_is_rejected_at_n_0() {
    let r = run(&[Lobe::BlinnPhongBrdf], 0, 5, sum_for_product);
    let f = &r.lobes[0].failures[0];
    assert_eq!((f.n, f.check), (0, Check::Routes));
    assert_eq!(f.expected, "4π/3");
    assert_eq!(f.got, "π");
}

#[test]
fn a_dropped_sign_is_rejected_at_n_1() {
    let r = run(&[Lobe::BlinnPhongBrdf], 0, 5, dropped_sign);
    let f = &r.lobes[0].failures[0];
    assert_eq!((f.n, f.check), (1, Check::Routes));
    assert_eq!(f.expected, "π·(8/15 + 8/15·√2)");
}

#[test]
fn an_off_by_one_exponent_is_rejected_at_the_first_n() {
    let r = run(&[Lobe::Phong], 3, 6, off_by_one);
    let f = &r.lobes[0].failures[0];
    assert_eq!((f.n, f.check), (3, Check::Routes));
    assert_eq!((f.expected.as_str(), f.got.as_str()), ("2π/5", "π/2"));
    // The digit check fails too: F digits from the wrong exact value ≠ route (b)'s digits.
    let fd = r.lobes[0]
        .failures
        .iter()
        .find(|f| f.check == Check::FactorDigits)
        .unwrap();
    assert_eq!(fd.n, 3);
    assert_eq!(fd.expected, "0.795774715459476678844418816863");
    assert_eq!(fd.got, "0.636619772367581343075535053490");
}

#[test]
fn a_wrong_exceptional_limit_is_rejected_with_its_ln2_values() {
    let r = run(&[Lobe::BlinnPhongBrdf], -4, 0, wrong_limit);
    assert_eq!(
        r.lobes[0].failures.len(),
        3,
        "routes, E digits and F digits at n = −2"
    );
    let f = &r.lobes[0].failures[0];
    assert_eq!((f.n, f.check), (-2, Check::Routes));
    assert_eq!(
        (f.expected.as_str(), f.got.as_str()),
        ("π·(4 + 4·ln 2)", "π·(4 − 4·ln 2)")
    );
}

#[test]
fn disagreeing_on_divergence_is_a_failure() {
    fn claims_convergence(lobe: Lobe, n: i64) -> brdfnorm::lobe::Result<Energy<Rational>> {
        if lobe == Lobe::Phong && n == -1 {
            return energy(QSqrt2::from_i64(1));
        }
        closed::energy(lobe, n)
    }
    let r = run(&[Lobe::Phong], -1, 1, claims_convergence);
    let f = &r.lobes[0].failures[0];
    assert_eq!((f.n, f.check), (-1, Check::Divergence));
    assert_eq!(f.got, "phong diverges for n ≤ -1 (got n = -1)");
}

#[test]
fn config_rejects_bad_ranges_and_digits() {
    assert!(Config::new(vec![Lobe::Phong], 5, 1, 50).is_err());
    assert!(Config::new(vec![Lobe::Phong], 0, 10, 0).is_err());
    assert!(Config::new(vec![Lobe::Phong], 0, 10, 1_000_000_000).is_err());
    assert!(Config::new(vec![Lobe::Phong], 0, 2_000_000, 50).is_err());
    assert_eq!(brdfnorm::lobe::parse_range("0..10").unwrap(), (0, 9));
    assert_eq!(brdfnorm::lobe::parse_range("7").unwrap(), (7, 7));
    for bad in [
        "",
        "a..=b",
        "1..=",
        "..=3",
        "1.5..=3",
        "0..=99999999999999999999",
    ] {
        assert!(brdfnorm::lobe::parse_range(bad).is_err(), "{bad:?}");
    }
}

/// Printed digits that truncate instead of rounding: 5 extra digits, then the tail dropped.
fn truncating(
    lobe: Lobe,
    q: Quantity,
    n: &Exponent,
    d: u64,
) -> brdfnorm::lobe::Result<brdfnorm::numeric::Decimal> {
    let mut x = brdfnorm::lobe::digits(lobe, q, n, d + 5)?;
    x.digits.truncate(d as usize);
    Ok(x)
}

/// The digit check is a check of what `factor` prints: a printing path that truncates is
/// rejected at the first n whose next digit is 5 or more, with both values.
#[test]
fn printed_digits_that_truncate_are_rejected() {
    let cfg = Config::new(vec![Lobe::Phong], 0, 3, 30).unwrap();
    let r = verify::run_with(&cfg, closed::energy::<Rational>, truncating, &|| {});
    // Routes agree: only digit checks fail.
    assert!(
        r.lobes[0]
            .failures
            .iter()
            .all(|f| matches!(f.check, Check::EnergyDigits | Check::FactorDigits))
    );
    let f = r.lobes[0]
        .failures
        .iter()
        .find(|f| f.check == Check::FactorDigits)
        .unwrap();
    // F(0) = 1/(2π) = 0.159154943091895335768883763372|514…: rounds up in the 30th digit.
    assert_eq!(f.n, 0);
    assert_eq!(f.expected, "0.159154943091895335768883763372");
    assert_eq!(f.got, "0.159154943091895335768883763373");
}
