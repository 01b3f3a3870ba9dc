//! Directional energy against sources outside the default route: Mallett and Yuksel's closed
//! forms evaluated by mpmath (`scripts/albedo-mpmath.py`, values pasted below), a plain double
//! integral over V by mpmath for the Blinn–Phong lobes, the recurrence against the closed form
//! at integer n, and a property test over random valid inputs against a second computation.

use brdfnorm::albedo::{Route, blinn, phong, primary, radians, secondary, table};
use brdfnorm::lobe::Lobe;
use brdfnorm::numeric::Ball;
use proptest::prelude::*;
use rug::ops::Pow;
use rug::{Float, Rational};

/// `python3 scripts/albedo-mpmath.py 25`: E(α) to 25 digits, mpmath at 45 digits.
const MALLETT_YUKSEL: [(&str, &str, f64, &str); 16] = [
    ("phong", "2.5", 10.0, "1.794409811310437974244320"),
    ("phong", "2.5", 30.0, "1.760741388880682760327648"),
    ("phong", "2.5", 60.0, "1.482085682330308923893051"),
    ("phong", "2.5", 85.0, "1.006213684516060124658864"),
    ("phong", "20.25", 10.0, "0.2956793085731570088923249"),
    ("phong", "20.25", 30.0, "0.2956792970255912097094615"),
    ("phong", "20.25", 60.0, "0.2935336243277653652619080"),
    ("phong", "20.25", 85.0, "0.1935583699066839391141296"),
    ("phong-brdf", "7", 10.0, "0.6875255132260111154256897"),
    ("phong-brdf", "7", 30.0, "0.6046268075253779743713709"),
    ("phong-brdf", "7", 60.0, "0.3564284817589256550322621"),
    ("phong-brdf", "7", 85.0, "0.1347027101126382306978533"),
    ("phong-brdf", "0.5", 10.0, "2.479958694007303835596878"),
    ("phong-brdf", "0.5", 30.0, "2.250894861118338466026329"),
    ("phong-brdf", "0.5", 60.0, "1.648797251829515532938660"),
    ("phong-brdf", "0.5", 85.0, "1.069857301441652012189199"),
];

/// A decimal such as "20.25" as an exact rational.
fn dec(s: &str) -> Rational {
    let (int, frac) = s.split_once('.').unwrap_or((s, ""));
    let digits: rug::Integer = format!("{int}{frac}").parse().unwrap();
    Rational::from((digits, rug::Integer::from(10).pow(frac.len() as u32)))
}

#[test]
fn phong_values_equal_mpmath_closed_forms_to_25_digits() {
    for (lobe, n, deg, want) in MALLETT_YUKSEL {
        let lobe: Lobe = lobe.parse().unwrap();
        let n = dec(n);
        let rows = table(lobe, &n, &[deg], 25, Route::Default).unwrap();
        assert_eq!(rows[0].energy, want, "{lobe} n = {n} α = {deg}°");
    }
}

/// mpmath's `quad` of the definition, ∫∫ (N·H)ⁿ w sin θ dθ dφ over the hemisphere of V (θ split
/// at α), at 22 digits; printed to 18.
const BLINN_DIRECT: [(&str, &str, f64, &str); 3] = [
    ("blinn-phong-brdf", "12.5", 30.0, "1.04238808154017177"),
    ("blinn-phong", "3", 60.0, "2.46879481578459914"),
    ("blinn-phong-brdf", "0.5", 80.0, "2.42547884213861207"),
];

#[test]
fn blinn_phong_values_equal_an_mpmath_double_integral() {
    for (lobe, n, deg, want) in BLINN_DIRECT {
        let lobe: Lobe = lobe.parse().unwrap();
        let n = dec(n);
        let rows = table(lobe, &n, &[deg], 18, Route::Default).unwrap();
        assert_eq!(rows[0].energy, want, "{lobe} n = {n} α = {deg}°");
    }
}

#[test]
fn the_recurrence_and_the_closed_form_agree_at_integer_n() {
    let p = 160;
    for lobe in [Lobe::Phong, Lobe::PhongBrdf] {
        for n in (0u32..=40).chain([100, 333, 1000]) {
            for deg in [0.0, 1.0, 20.0, 45.0, 46.0, 70.0, 89.9] {
                let a = radians(deg, p + 64);
                let r = phong::closed(lobe, n, &Ball::exact(a.clone()), p);
                let (m, err) = phong::mallett_yuksel(lobe, &Float::with_val(p, n), &a).unwrap();
                let gap = Float::with_val(p, r.mid() - &m).abs();
                let claim = err + r.radius();
                assert!(gap <= claim, "{lobe} n = {n} α = {deg}°: {gap} > {claim}");
                assert!(claim <= Float::with_val(p, r.mid().abs_ref()) >> 140u32);
            }
        }
    }
}

/// The double integral over V near normal light, where its bound once counted the inner
/// integrals next to the pole (large, of vanishing weight) in full and refused: it now gives a
/// value, and that value agrees with the half-vector route within the two claims.
#[test]
fn the_cross_check_near_normal_light_decides_and_agrees() {
    for (n, deg) in [
        (Rational::from((115, 2)), 0.006),
        (Rational::from(99), 2.169),
    ] {
        let lobe = Lobe::BlinnPhongBrdf;
        let (v, ev) = primary(lobe, &Float::with_val(128, &n), &radians(deg, 192)).unwrap();
        let (w, ew) = secondary(lobe, &Float::with_val(96, &n), &radians(deg, 160)).unwrap();
        let gap = Float::with_val(96, &v - &w).abs();
        let room = Float::with_val(96, &ev + &ew) * 2u32 + Float::with_val(96, v.abs_ref()) * 1e-24;
        assert!(gap <= room, "n = {n} α = {deg}°: {v} vs over-V {w} ± {ew}");
    }
}

#[test]
fn the_formerly_failing_inputs_succeed() {
    let r = table(
        Lobe::Phong,
        &"81/4".parse().unwrap(),
        &[10.0],
        25,
        Route::Default,
    )
    .unwrap();
    assert_eq!(r[0].energy, "0.2956793085731570088923249");
    let r = table(
        Lobe::Phong,
        &"25/2".parse().unwrap(),
        &[5.0],
        6,
        Route::Default,
    )
    .unwrap();
    assert_eq!(r[0].energy, "0.465421");
    // Off the normal the BRDF Phong lobe is infinite for n ≤ −1: said, not a quadrature failure.
    let e = table(
        Lobe::PhongBrdf,
        &Rational::from(-1),
        &[10.0],
        10,
        Route::Default,
    )
    .unwrap_err();
    assert!(
        e.is_bad_input() && e.to_string().contains("infinite"),
        "{e}"
    );
    let r = table(
        Lobe::PhongBrdf,
        &"-3/2".parse().unwrap(),
        &[0.0],
        10,
        Route::Default,
    )
    .unwrap();
    assert_eq!(r[0].energy, "12.56637061"); // 2π/(n+2) = 4π
}

fn lobe_strategy() -> impl Strategy<Value = Lobe> {
    prop_oneof![
        Just(Lobe::Phong),
        Just(Lobe::PhongBrdf),
        Just(Lobe::BlinnPhongBrdf),
        Just(Lobe::BlinnPhong)
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 500, ..ProptestConfig::default() })]

    /// Every valid (lobe, n, α, digits) gives digits, and the default route's value agrees with
    /// a second computation within the two claims: Phong against Mallett–Yuksel (integer n) or
    /// the R-frame quadrature (other n), Blinn–Phong against the f64 Gauss–Kronrod of the
    /// band (to 10⁻¹¹) and, for one case in 20 with n < 200 (its nested tanh–sinh gives up on
    /// sharper lobes), the double integral over V.
    #[test]
    fn every_valid_input_is_rounded_and_agrees_with_a_second_route(
        lobe in lobe_strategy(),
        n_milli in -1_900i64..=10_000_000,
        alpha_milli in 0u32..=89_900,
        digits in 6u64..=40,
        integer in any::<bool>(),
        slow in 0u32..20,
    ) {
        let mut n = Rational::from((n_milli, 1000));
        if integer {
            n = Rational::from(n.round_ref());
        }
        // The Phong lobes' domain off the normal: n > −1.
        if matches!(lobe, Lobe::Phong | Lobe::PhongBrdf) && n <= -1 {
            n = -n / 2 + Rational::from((1, 2)); // now in [1, 1.45]
        }
        let deg = f64::from(alpha_milli) / 1000.0;
        let rows = table(lobe, &n, &[deg], digits, Route::Default);
        prop_assert!(rows.is_ok(), "{lobe} n = {n} α = {deg}° D = {digits}: {rows:?}");
        let p = 128;
        let nf = Float::with_val(p, &n);
        let a = radians(deg, p + 64);
        let (v, ev) = primary(lobe, &nf, &a).unwrap();
        match lobe {
            Lobe::Phong | Lobe::PhongBrdf => {
                let (w, ew) = secondary(lobe, &nf, &a).unwrap();
                let gap = Float::with_val(p, &v - &w).abs();
                prop_assert!(gap <= Float::with_val(p, &ev + &ew) * 2u32 + Float::with_val(p, v.abs_ref()) * 1e-30,
                    "{lobe} n = {n} α = {deg}°: {v} vs {w}");
            }
            _ => {
                let f = blinn::h_frame_f64(lobe, nf.to_f64(), a.to_f64());
                let rel = ((v.to_f64() - f) / f).abs();
                prop_assert!(rel < 1e-11, "{lobe} n = {n} α = {deg}°: {v} vs f64 {f}");
                if slow == 0 && n < 200 {
                    let (w, ew) = secondary(lobe, &Float::with_val(96, &n), &radians(deg, 160)).unwrap();
                    let gap = Float::with_val(96, &v - &w).abs();
                    prop_assert!(gap <= Float::with_val(96, &ev + &ew) * 2u32 + Float::with_val(96, v.abs_ref()) * 1e-24,
                        "{lobe} n = {n} α = {deg}°: {v} vs over-V {w}");
                }
            }
        }
    }
}

/// An angle is the decimal typed, not the double nearest it: at 80.1° the double is 5.7·10⁻¹⁵
/// off, which moves E(α) from the 16th digit. mpmath, α = 80.1·π/180 exactly (the same energy as
/// scripts/albedo-mpmath.py): 0.4071630139736659154430653294141514686780…
#[test]
fn angles_are_the_decimals_typed() {
    let rows = table(
        Lobe::Phong,
        &rug::Rational::from(10),
        &[80.1],
        40,
        Route::Default,
    )
    .unwrap();
    assert_eq!(rows[0].energy, "0.4071630139736659154430653294141514686780");
    // phong-brdf n = 7 at 33.3°: 0.5835694234642199343764635682376123528532…
    let rows = table(
        Lobe::PhongBrdf,
        &rug::Rational::from(7),
        &[33.3],
        40,
        Route::Default,
    )
    .unwrap();
    assert_eq!(rows[0].energy, "0.5835694234642199343764635682376123528532");
}
