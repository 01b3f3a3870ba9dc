//! Directional energy: E(0) is the E(n) of docs/math.md; the Phong closed form against quadrature at
//! oblique light; the two Blinn–Phong computations against each other; Lambert's flat albedo;
//! the maximum check, including a scan that violates the assumption.

use brdfnorm::albedo::maximum::{assess, verdict};
use brdfnorm::albedo::{
    Route, angle_spread, both, phong, primary, radians, radians_ball, secondary, single, table,
};
use brdfnorm::lobe::Lobe;
use brdfnorm::lobe::float::energy_approx;
use brdfnorm::numeric::{Ball, Mag};
use rug::float::Constant;
use rug::ops::Pow;
use rug::{Float, Rational};

const P: u32 = 128;

fn rel(a: &Float, b: &Float) -> f64 {
    (Float::with_val(P, a - b) / b).abs().to_f64()
}

#[test]
fn at_normal_incidence_both_computations_give_math_md() {
    for lobe in Lobe::ALL {
        for n in [0u32, 1, 2, 3, 10, 37, 100] {
            let e = energy_approx(lobe, &Rational::from(n), P).unwrap();
            let nf = Float::with_val(P, n);
            let zero = Float::with_val(P, 0);
            let (a, _) = primary(lobe, &nf, &zero).unwrap();
            assert!(
                rel(&a, &e.mid()) < 1e-35,
                "{lobe} n = {n}: {a} vs {}",
                e.mid()
            );
            if n <= 10 {
                let (b, _) = secondary(lobe, &nf, &zero).unwrap();
                assert!(rel(&b, &e.mid()) < 1e-30, "{lobe} n = {n} (b): {b}");
            }
        }
    }
}

#[test]
fn phong_closed_form_agrees_with_quadrature_at_oblique_light() {
    for lobe in [Lobe::Phong, Lobe::PhongBrdf] {
        for n in [0u32, 1, 2, 5, 10, 37] {
            for deg in [10.0, 45.0, 80.0, 89.0] {
                let a = radians(deg, P);
                let closed = phong::closed(lobe, n, &Ball::exact(a.clone()), P).mid();
                let (quad, err) = phong::r_frame(lobe, &Float::with_val(P, n), &a).unwrap();
                assert!(rel(&closed, &quad) < 1e-33, "{lobe} n = {n} α = {deg}°");
                assert!(err.to_f64() < 1e-30);
            }
        }
    }
    // Phong n = 0: the lune's area 2(π − α).
    let a = radians(30.0, P);
    let expect = (Float::with_val(P, Constant::Pi) - &a) * 2u32;
    assert!(
        rel(
            &phong::closed(Lobe::Phong, 0, &Ball::exact(a.clone()), P).mid(),
            &expect
        ) < 1e-36
    );
}

#[test]
fn blinn_phong_half_vector_and_direct_integrals_agree() {
    for lobe in [Lobe::BlinnPhongBrdf, Lobe::BlinnPhong] {
        for (n, deg) in [(1.0, 20.0), (10.0, 60.0), (2.5, 85.0), (-1.0, 40.0)] {
            let nf = Float::with_val(96, n);
            let a = both(lobe, &nf, &radians_ball(deg, 96)).unwrap();
            // Two independent computations within 2^-70 of each other.
            assert!(
                a.lost_bits().is_some_and(|b| b <= 27),
                "{lobe} n = {n} α = {deg}°: {:?}",
                a.lost_bits()
            );
        }
    }
    // And Phong at a non-integer exponent: R-frame against the direct integral.
    let a = both(
        Lobe::PhongBrdf,
        &Float::with_val(96, 1.5),
        &radians_ball(50.0, 96),
    )
    .unwrap();
    assert!(a.lost_bits().is_some_and(|b| b <= 27));
}

#[test]
fn lambert_is_flat_and_sharp_lobes_lose_energy_towards_grazing() {
    let rows = table(
        Lobe::BlinnPhongBrdf,
        &Rational::from(0),
        &[0.0, 30.0, 60.0, 89.0],
        15,
        Route::CrossCheck,
    )
    .unwrap();
    for r in &rows {
        assert_eq!(r.albedo, "1.00000000000000", "α = {}", r.alpha_deg);
        assert_eq!(r.energy, "3.14159265358979");
    }
    for lobe in Lobe::ALL {
        let r = table(
            lobe,
            &Rational::from(64),
            &[0.0, 40.0, 80.0],
            10,
            Route::Default,
        )
        .unwrap();
        let v: Vec<f64> = r.iter().map(|x| x.albedo.parse().unwrap()).collect();
        // (Phong at 40° keeps all but ≈ sin⁶⁵ 40° ≈ 3·10⁻¹³ of its energy: 1 to 10 digits.)
        assert!(v[0] == 1.0 && v[1] <= v[0] && v[2] < v[1], "{lobe}: {v:?}");
        if lobe != Lobe::Phong {
            assert!(v[1] < v[0], "{lobe}: {v:?}");
        }
    }
}

#[test]
fn bad_requests_are_refused() {
    assert!(table(Lobe::Phong, &Rational::from(3), &[90.0], 10, Route::Default).is_err());
    assert!(table(Lobe::Phong, &Rational::from(3), &[10.0], 0, Route::Default).is_err());
    assert!(
        table(
            Lobe::Phong,
            &Rational::from(3),
            &[10.0],
            1_000_000_000,
            Route::Default
        )
        .is_err()
    );
    assert!(
        table(
            Lobe::Phong,
            &Rational::from(-3),
            &[10.0],
            10,
            Route::Default
        )
        .is_err()
    );
}

#[test]
fn the_maximum_holds_for_small_n_and_a_bump_is_caught() {
    for lobe in Lobe::ALL {
        for n in [0.0, 1.0, 4.0, 2.5] {
            let v = verdict(lobe, n).unwrap();
            assert!(v.holds, "{lobe} n = {n}: {v:?}");
            assert!(v.max_ratio <= 1.0 + 1e-12);
        }
    }
    // A scan with a bump above 1 at 30° is a violation, located by the refinement.
    let angles: Vec<f64> = (0..180).map(|i| f64::from(i) * 0.5).collect();
    let bump = |a: f64| 1.0 - 1e-4 * a + 0.01 * (-(a - 30.0).powi(2) / 4.0).exp();
    let ratios: Vec<f64> = angles.iter().map(|&a| bump(a)).collect();
    let r = assess(&angles, &ratios, -0.1, &|lo, hi| {
        // Golden section on the synthetic curve.
        let (mut a, mut b) = (lo, hi);
        for _ in 0..80 {
            let (x1, x2) = (b - 0.618 * (b - a), a + 0.618 * (b - a));
            if bump(x1) < bump(x2) { a = x1 } else { b = x2 }
        }
        Ok(((a + b) / 2.0, bump((a + b) / 2.0)))
    })
    .unwrap();
    assert!(!r.holds);
    assert!((r.max_at_deg - 30.0).abs() < 0.05, "{r:?}");
    assert!(r.max_ratio > 1.0);
    // A positive curvature at 0 alone is a violation too.
    let down: Vec<f64> = angles.iter().map(|a| 1.0 - 1e-3 * a).collect();
    assert!(
        !assess(&angles, &down, 1e-3, &|a, _| Ok((a, 0.0)))
            .unwrap()
            .holds
    );
    assert!(
        assess(&angles, &down, -1e-3, &|a, _| Ok((a, 0.0)))
            .unwrap()
            .holds
    );
}

#[test]
fn the_command_line_tables_checks_and_refuses() {
    let run = |args: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_brdfnorm"))
            .args(args)
            .output()
            .unwrap()
    };
    let out = run(&[
        "albedo",
        "blinn-phong-brdf",
        "--n",
        "0",
        "--angles",
        "45",
        "--digits",
        "10",
    ]);
    assert!(out.status.success());
    assert!(
        String::from_utf8(out.stdout)
            .unwrap()
            .contains("1.000000000")
    );
    let out = run(&["albedo", "phong", "--check-max", "--n", "0..=3", "--json"]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v.as_array().unwrap().len(), 4);
    // A real range, stepped exactly: 0.5, 0.75, …, 2 is 7 exponents.
    let out = run(&[
        "albedo",
        "phong-brdf",
        "--check-max",
        "--n",
        "0.5..=2",
        "--step",
        "0.25",
        "--json",
    ]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let rows = v.as_array().unwrap();
    let exact: Vec<&str> = rows.iter().map(|x| x["n"].as_str().unwrap()).collect();
    assert_eq!(exact, ["1/2", "3/4", "1", "5/4", "3/2", "7/4", "2"]);
    let ns: Vec<f64> = rows
        .iter()
        .map(|x| x["n_value"].as_f64().unwrap())
        .collect();
    assert_eq!(ns, [0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0]);
    let out = run(&["albedo", "--n", "3"]);
    assert_eq!(out.status.code(), Some(2));
    let out = run(&["albedo", "phong", "--n", "3", "--angles", "95"]);
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(String::from_utf8(out.stderr).unwrap().lines().count(), 1);
}

/// Theorem 2 of docs/math.md (§ Where does the energy peak?): for `phong-brdf` at real n ≥ 0,
/// E does not increase with α. Checked on enclosures from both computations (Mallett–Yuksel's
/// form or the recurrence, and the integral in R's frame), every 5°: each value's upper end is at
/// most the lower end of the one before.
#[test]
fn phong_brdf_energy_does_not_rise_off_the_normal_for_n_at_least_0() {
    for n in [0.0, 0.5, 3.7, 40.25] {
        let nf = Float::with_val(P, n);
        let mut before: Option<brdfnorm::numeric::Interval> = None;
        for deg in (0..=85).step_by(5) {
            let e = both(Lobe::PhongBrdf, &nf, &radians_ball(f64::from(deg), P)).unwrap();
            if let Some(b) = &before {
                assert!(
                    e.hi() <= b.lo(),
                    "n = {n}: E rises at {deg}°: {e:?} after {b:?}"
                );
            }
            before = Some(e);
        }
    }
}

/// Theorem 3 of docs/math.md: for `phong-brdf` at −1 < n < 0, E(α) > E(0) for every
/// 0 < α < α*(n) = [π(n+2)/(K·(2/π)^(n+2))]^(1/n), K = √π·Γ(n/2 + ½)/Γ(n/2 + 1). The bound
/// comes from Mallett and Yuksel's form; the check takes enclosures from both computations at
/// α*/2 and at α*·0.99, and at n = −1/2 the value 18.3° the text quotes.
#[test]
fn phong_brdf_energy_rises_off_the_normal_for_negative_n_below_the_proved_angle() {
    let pi = Float::with_val(P, Constant::Pi);
    // (Below n = −0.65 the R-frame quadrature, the independent computation, does not converge
    // at 128 bits: its t^n singularity at 0 is too strong for it.)
    for n in [-0.6, -0.5, -0.25, -0.1] {
        let nf = Float::with_val(P, n);
        let h = Float::with_val(P, &nf / 2u32);
        let k = Float::with_val(P, Float::with_val(P, &h + 0.5).gamma())
            / Float::with_val(P, &h + 1u32).gamma()
            * Float::with_val(P, pi.sqrt_ref());
        let two_over_pi = Float::with_val(P, 2u32) / &pi;
        let c = Float::with_val(P, &pi * Float::with_val(P, &nf + 2u32))
            / (k * Float::with_val(P, two_over_pi.pow(Float::with_val(P, &nf + 2u32))));
        let star = Float::with_val(P, c.pow(Float::with_val(P, nf.recip_ref())));
        if n == -0.5 {
            let deg = Float::with_val(P, &star * 180u32) / &pi;
            assert!((deg.to_f64() - 18.3).abs() < 0.05, "α* = {deg}°");
        }
        let e0 = both(Lobe::PhongBrdf, &nf, &Ball::exact(Float::with_val(P, 0))).unwrap();
        for f in [0.5, 0.99] {
            let a = Float::with_val(P, &star * f);
            let e = both(Lobe::PhongBrdf, &nf, &Ball::exact(a.clone())).unwrap();
            assert!(e.lo() > e0.hi(), "n = {n}, α = {a}: {e:?} ≤ E(0) = {e0:?}");
        }
    }
}

/// Theorem 6 of docs/math.md: for `blinn-phong-brdf`, E(α) < E(0) at every n > 0 and α > 0, and
/// E(α) > E(0) at every n < 0, from the dominance of the mass above each N·H. Checked with both
/// computations (over the half vector and over V, which share no code past the lobe) from near
/// normal to near grazing light, at exponents the theorem does not single out.
#[test]
fn blinn_phong_brdf_energy_peaks_at_the_normal_exactly_for_positive_n() {
    // 64 bits: the differences are above 10⁻⁴, and the double integral over V is slow.
    let p = 64;
    let zero = Ball::exact(Float::with_val(p, 0));
    // (Above n ≈ 100 the double integral over V does not reach its tolerance at 64 bits.)
    for n in [-1.5, -0.5, 0.5, 7.0, 37.25] {
        let nf = Float::with_val(p, n);
        let e0 = both(Lobe::BlinnPhongBrdf, &nf, &zero).unwrap();
        for deg in [3.0, 30.0, 60.0, 85.0] {
            let e = both(Lobe::BlinnPhongBrdf, &nf, &radians_ball(deg, p)).unwrap();
            if n > 0.0 {
                assert!(e.hi() < e0.lo(), "n = {n}, {deg}°: {e:?} ≥ E(0) = {e0:?}");
            } else {
                assert!(e.lo() > e0.hi(), "n = {n}, {deg}°: {e:?} ≤ E(0) = {e0:?}");
            }
        }
    }
}

/// `albedo --prove-max` splits each lobe's exponents where docs/math.md's theorems change, and
/// backs each with what it computed: phong-brdf is refuted on (−2, −1] and (−1, 0) — the second
/// with a counterexample enclosed above 1 by both computations — and proved on [0, B], where
/// the enclosures never rise; both Blinn–Phong lobes are refuted below 0 and proved from 0.
#[test]
fn prove_max_states_each_range_with_its_evidence() {
    use brdfnorm::albedo::peak::{Evidence, Route, Status, findings};
    let r = |v: i64| Rational::from(v);
    let f = findings(Lobe::PhongBrdf, &r(-3), &r(64), &|| ()).unwrap();
    let got: Vec<(Status, Route, &str, bool, &str, bool)> = f
        .iter()
        .map(|x| {
            (
                x.status,
                x.route,
                x.lo.as_str(),
                x.lo_open,
                x.hi.as_str(),
                x.hi_open,
            )
        })
        .collect();
    assert_eq!(
        got,
        [
            (Status::Undefined, Route::None, "-3", false, "-2", false),
            (Status::Refuted, Route::Divergence, "-2", true, "-1", false),
            (
                Status::Refuted,
                Route::SmallAngleGain,
                "-1",
                true,
                "0",
                true
            ),
            (
                Status::Proved,
                Route::Rearrangement,
                "0",
                false,
                "64",
                false
            ),
        ]
    );
    match &f[2].evidence {
        Evidence::Ratio {
            lo,
            cross_checked,
            alpha_star_deg,
            ..
        } => {
            assert!(lo.parse::<f64>().unwrap() > 1.0, "{lo}");
            assert!(*cross_checked);
            let a: f64 = alpha_star_deg.as_ref().unwrap().parse().unwrap();
            assert!((a - 18.31).abs() < 1e-2, "{a}");
        }
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        &f[3].evidence,
        Evidence::NonIncreasing { holds: true, .. }
    ));
    // Just below 0 the gain is 10⁻¹³⁸ of E(0) at α*/2: the enclosure is taken at the bits the
    // theorem's bound asks for, and still lies above 1.
    let tiny = Rational::from((-1, 100));
    let f = findings(Lobe::PhongBrdf, &tiny, &tiny, &|| ()).unwrap();
    match &f[0].evidence {
        Evidence::Ratio {
            bits,
            above_one,
            excess_lo,
            ..
        } => {
            assert!(
                *bits > 500 && *above_one == Some(true),
                "{bits} {above_one:?}"
            );
            assert!(excess_lo.parse::<f64>().unwrap() > 0.0, "{excess_lo}");
        }
        other => panic!("{other:?}"),
    }
    // A range inside one theorem is one finding.
    let f = findings(Lobe::Phong, &r(0), &r(8), &|| ()).unwrap();
    assert_eq!(f.len(), 1);
    assert_eq!(
        (f[0].status, f[0].route),
        (Status::Proved, Route::Inclusion)
    );
    // Blinn–Phong: refuted below 0, proved from 0 (Theorem 5); a certified counterexample below
    // 0 and the estimate of E(30°)/E(0) above, from the two quadratures, agree with the theorem.
    let f = findings(Lobe::BlinnPhong, &r(-1), &r(4), &|| ()).unwrap();
    let s: Vec<(Status, Route)> = f.iter().map(|x| (x.status, x.route)).collect();
    assert_eq!(
        s,
        [
            (Status::Refuted, Route::SingleCrossing),
            (Status::Proved, Route::SingleCrossing)
        ]
    );
    // Refuted: the interval route's counterexample, E(0) − E(α) enclosed below 0.
    let rises = |e: &Evidence| match e {
        Evidence::Witness { margin, .. } => margin[1].parse::<f64>().unwrap() < 0.0,
        other => panic!("{other:?}"),
    };
    let ends = |e: &Evidence| match e {
        Evidence::Ratio { lo, hi, .. } => (lo.parse::<f64>().unwrap(), hi.parse::<f64>().unwrap()),
        other => panic!("{other:?}"),
    };
    assert!(rises(&f[0].evidence) && ends(&f[1].evidence).1 < 1.0);
    // The BRDF lobe: refuted below 0, proved from 0 (Theorem 6), the estimates on the same sides.
    let f = findings(Lobe::BlinnPhongBrdf, &r(-1), &r(4), &|| ()).unwrap();
    let s: Vec<(Status, Route)> = f.iter().map(|x| (x.status, x.route)).collect();
    assert_eq!(
        s,
        [
            (Status::Refuted, Route::Dominance),
            (Status::Proved, Route::Dominance)
        ]
    );
    assert!(rises(&f[0].evidence) && ends(&f[1].evidence).1 < 1.0);
    // The command: exit 0 when all is proved, 1 when something is not, 2 for a bad range.
    let run = |args: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_brdfnorm"))
            .args(args)
            .output()
            .unwrap()
    };
    let o = run(&["albedo", "phong", "--prove-max", "--n", "0..=8"]);
    assert_eq!(o.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&o.stdout).contains("proved"));
    let o = run(&[
        "albedo",
        "phong-brdf",
        "--prove-max",
        "--n",
        "-0.5..=2",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let f = &v["findings"];
    assert_eq!(f[0]["status"], "refuted");
    assert_eq!(f[0]["evidence"]["kind"], "ratio");
    assert_eq!(f[1]["status"], "proved");
    // The interval route ran on [0, 2] and proved it.
    assert_eq!(v["interval_route"][0]["verdict"], "proved");
    let o = run(&["albedo", "--prove-max", "--n", "5..=1"]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.starts_with("brdfnorm: ") && err.lines().count() == 1,
        "{err}"
    );
}

/// A rational exponent is carried exactly, not rounded on the way in: at n = 1/3 the printed
/// E(0) is the closed form rounded once — 2π/(n + 1) = 3π/2 for phong (the route that brackets
/// n between its two roundings), and 8π(2^(−n/2) + n)/((n + 2)(n + 4)) for blinn-phong-brdf (the
/// route that carries n as a ball) — both evaluated here at 400 bits, independently of the table.
#[test]
fn a_rational_exponent_is_carried_exactly() {
    let q = 400;
    let third = Rational::from((1, 3));
    let pi = Float::with_val(q, Constant::Pi);
    let n = Float::with_val(q, &third);
    let phong = Float::with_val(q, &pi * 3u32) / 2u32;
    let two_pow = Float::with_val(q, -Float::with_val(q, &n / 2u32)).exp2();
    let blinn = Float::with_val(q, &pi * 8u32) * Float::with_val(q, two_pow + &n)
        / (Float::with_val(q, &n + 2u32) * Float::with_val(q, &n + 4u32));
    for (lobe, exact) in [(Lobe::Phong, phong), (Lobe::BlinnPhongBrdf, blinn)] {
        for angles in [[0.0, 45.0], [0.0, 89.0]] {
            let rows = table(lobe, &third, &angles, 25, Route::Default).unwrap();
            let printed = Float::with_val(q, Float::parse(&rows[0].energy).unwrap());
            // Both values lie in [1, 10): correctly rounded to 25 significant digits, the
            // printed value is within half of 10⁻²⁴.
            assert!((1.0..10.0).contains(&exact.to_f64()));
            let half_unit = Float::with_val(q, 10).pow(-24i32) / 2u32;
            let err = Float::with_val(q, &printed - &exact).abs();
            assert!(
                err <= half_unit,
                "{lobe}: {} against {exact:.30}",
                rows[0].energy
            );
            // And the oblique value decided too, its albedo below 1.
            assert!(
                rows[1].albedo.starts_with("0."),
                "{lobe}: {}",
                rows[1].albedo
            );
        }
    }
    // The ball route's enclosure at 64 bits holds the values at n = 1/3 itself: E(0) in closed
    // form, and E(45°) at 400 bits (its radius far below the 64-bit one).
    use brdfnorm::albedo::{blinn::h_frame_ball, radians_ball};
    use brdfnorm::numeric::Ball;
    let lobe = Lobe::BlinnPhongBrdf;
    let low = |p: u32, deg: f64| {
        h_frame_ball(lobe, &Ball::rational(&third, p), &radians_ball(deg, p), 24)
    };
    let e0 = low(64, 0.0).unwrap();
    let exact0 = {
        let n = Float::with_val(q, &third);
        let two_pow = Float::with_val(q, -Float::with_val(q, &n / 2u32)).exp2();
        Float::with_val(q, &pi * 8u32) * Float::with_val(q, two_pow + &n)
            / (Float::with_val(q, &n + 2u32) * Float::with_val(q, &n + 4u32))
    };
    assert!(
        e0.contains(&exact0),
        "E(0) at n = 1/3 outside the 64-bit ball"
    );
    let (e45, fine) = (low(64, 45.0).unwrap(), low(q, 45.0).unwrap());
    assert!(fine.rad() < e45.rad() && e45.contains(fine.mid_ref()));
}

/// E at an exact float α by the default route, as (value, claim) at 128 bits.
fn energy_at(lobe: Lobe, n: f64, alpha: &Float) -> (Float, Float) {
    primary(lobe, &Float::with_val(P, n), alpha).unwrap()
}

/// The ball m ± r with both ends exact floats.
fn angle_ball(m: f64, r: f64) -> Ball {
    Ball::new(
        Float::with_val(P, m),
        Mag::from_float(&Float::with_val(64, r)),
    )
}

/// The angle's rounding (docs/math.md, "The angle's rounding"): the bound r·sup|E′| holds between
/// the ends of the ball and its midpoint, E taken at each exact float by the default route. At
/// n = 0 the bound's constant is nearly met: `phong` E = 2(π − α) has |E′| = 2, so a constant a
/// quarter of 2π fails here, and `phong-brdf` E = π(1 + cos α)/2 has |E′| = (π/2)·sin α, so an
/// eighth of 2π fails near grazing light.
#[test]
fn the_angle_bound_covers_e_across_the_ball() {
    let cases = [
        (Lobe::Phong, 0.0, 0.7),
        (Lobe::Phong, 0.0, 1.5),
        (Lobe::PhongBrdf, 0.0, 1.5),
        (Lobe::PhongBrdf, 0.0, 1.569),
        (Lobe::Phong, -0.9, 1.2),
        (Lobe::Phong, -0.5, 0.05),
        (Lobe::PhongBrdf, -0.75, 1.0),
        (Lobe::Phong, 2.5, 1.4),
        (Lobe::PhongBrdf, 37.0, 1.56),
        (Lobe::Phong, 1000.0, 1.569),
    ];
    for (lobe, n, m) in cases {
        for r in [1e-3, 1e-7] {
            let ball = angle_ball(m, r);
            let bound = angle_spread(lobe, &Float::with_val(P, n), &ball);
            let (mid, cm) = energy_at(lobe, n, &Float::with_val(P, m));
            for end in [m - r, m + r] {
                let (e, ce) = energy_at(lobe, n, &Float::with_val(P, end));
                let gap = Float::with_val(P, &e - &mid).abs();
                assert!(
                    gap <= Float::with_val(P, &bound + &cm) + &ce,
                    "{lobe} n = {n} α = {m} ± {r}: |ΔE| = {gap} > {bound}"
                );
            }
        }
    }
    // The constants themselves (to the radius's 30-bit mantissa), at n = 0: 2π·r for both lobes,
    // π·r/(n + 1)·sinⁿ(m − r) below 0.
    let r = 1e-6;
    for lobe in [Lobe::Phong, Lobe::PhongBrdf] {
        let b = angle_spread(lobe, &Float::with_val(P, 0), &angle_ball(1.0, r));
        let want = 2.0 * std::f64::consts::PI * r;
        assert!(
            b.to_f64() >= want && b.to_f64() < want * (1.0 + 1e-8),
            "{lobe}: {b}"
        );
    }
    let b = angle_spread(Lobe::Phong, &Float::with_val(P, -0.5), &angle_ball(0.5, r));
    let want = std::f64::consts::PI * r / 0.5 * (0.5f64 - r).sin().powf(-0.5);
    assert!((b.to_f64() / want - 1.0).abs() < 1e-8, "{b} against {want}");
    // An exact angle has no spread; no bound applies where E(α) is infinite off the normal.
    let exact = Ball::exact(Float::with_val(P, 1));
    assert_eq!(angle_spread(Lobe::Phong, &Float::with_val(P, 3), &exact), 0);
    assert!(
        angle_spread(
            Lobe::PhongBrdf,
            &Float::with_val(P, -1),
            &angle_ball(1.0, r)
        )
        .is_infinite()
    );
}

/// Every route's enclosure over an angle ball holds E at the ball's ends: the values there come
/// from the second route (R's frame, the Mallett–Yuksel form, the double integral over V), which
/// shares no formula with the first. With a radius of 2⁻⁴⁰ E moves by some 10⁻¹³ across the
/// ball, so an enclosure that took α as the midpoint alone (10⁻³⁵ wide) misses both ends.
#[test]
fn an_angle_ball_is_enclosed_at_both_its_ends() {
    let r = (2.0f64).powi(-40);
    let cases = [
        (Lobe::Phong, 7.0, 0.9),
        (Lobe::Phong, 2.5, 1.3),
        (Lobe::PhongBrdf, 0.5, 0.4),
        (Lobe::PhongBrdf, 12.0, 1.5),
        (Lobe::BlinnPhong, 10.0, 1.0),
        (Lobe::BlinnPhongBrdf, 2.5, 1.2),
    ];
    for (lobe, n, m) in cases {
        let p = if lobe == Lobe::BlinnPhong || lobe == Lobe::BlinnPhongBrdf {
            96
        } else {
            P
        };
        let nf = Float::with_val(p, n);
        let ball = angle_ball(m, r);
        let e = single(lobe, &nf, &ball).unwrap();
        // The cross-checked enclosure holds the ends too (it widens the first one).
        let crossed = both(lobe, &nf, &ball).unwrap();
        assert!(e.radius() < 1e-9, "{lobe} n = {n}: {e:?}");
        for end in [m - r, m + r] {
            let (v, claim) = secondary(lobe, &nf, &Float::with_val(p, end)).unwrap();
            assert!(claim < 1e-20, "{lobe} n = {n} α = {end}: claim {claim}");
            for enc in [&e, &crossed] {
                assert!(
                    enc.lo() < &v && &v < enc.hi(),
                    "{lobe} n = {n} α = {end}: {v} outside {enc:?}"
                );
            }
        }
    }
}

/// The Blinn–Phong band at a caller's precision below 64 bits (n and α as doubles): it runs at
/// that precision (not at a floor above it), and its enclosure holds the value at 200 bits.
#[test]
fn the_blinn_band_serves_a_precision_below_64_bits() {
    use brdfnorm::albedo::blinn::h_frame;
    for lobe in [Lobe::BlinnPhongBrdf, Lobe::BlinnPhong] {
        let (n53, a53) = (Float::with_val(53, 37), Float::with_val(53, 0.5));
        let (v, e) = h_frame(lobe, &n53, &a53).expect("a 53-bit band");
        let (want, _) =
            h_frame(lobe, &Float::with_val(200, 37), &Float::with_val(200, 0.5)).unwrap();
        let gap = Float::with_val(200, &v - &want).abs();
        // Asked for 2⁻²⁹ of E (24 bits of slack at 53): a claim of that order.
        assert!(gap <= e && e < 1e-8, "{lobe:?}: gap {gap}, claimed {e}");
    }
}
