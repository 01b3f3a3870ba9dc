//! The certified Gauss–Legendre route and the disks it rests on, against sources that share none
//! of their code: every disk operation against MPC evaluating the same function at points of the
//! disk at four times the precision; the certified integrals against their closed forms; a false
//! bound on the ellipse caught by the exact value; and a pole inside the interval refused.

use brdfnorm::numeric::quadrature::{Claim, gauss_legendre_certified};
use brdfnorm::numeric::{Ball, CBall, Enclosure, Mag};
use proptest::prelude::*;
use rug::float::Constant;
use rug::{Complex, Float};

const P: u32 = 64;
const HIGH: u32 = 256;

/// Whether the disk contains the complex point w: |w − m| ≤ r, decided at high precision with the
/// radius read as the upper bound it is (w is itself within 2^(−HIGH) of the true value).
fn holds(d: &CBall, w: &Complex) -> bool {
    if !d.is_finite() {
        return true;
    }
    let m = d.re().mid();
    let im = d.im().mid();
    let dist = Complex::with_val(
        HIGH,
        (
            Float::with_val(HIGH, w.real() - &m),
            Float::with_val(HIGH, w.imag() - &im),
        ),
    )
    .abs()
    .real()
    .clone();
    dist <= Float::with_val(HIGH, &d.rad().to_float() * (1.0 + 1e-15))
        + Float::with_val(HIGH, 1e-70)
}

/// Points of the disk m ± r: its centre, and eight on its rim.
fn points(re: f64, im: f64, r: f64) -> Vec<Complex> {
    (0..=8)
        .map(|k| {
            let (dr, di) = if k == 0 {
                (0.0, 0.0)
            } else {
                let t = f64::from(k) * std::f64::consts::FRAC_PI_4;
                // Just inside the rim: the radius is a bound, and the rim point rounds.
                (r * 0.999_999 * t.cos(), r * 0.999_999 * t.sin())
            };
            Complex::with_val(
                HIGH,
                (
                    Float::with_val(HIGH, re) + dr,
                    Float::with_val(HIGH, im) + di,
                ),
            )
        })
        .collect()
}

fn disk(re: f64, im: f64, r: f64) -> CBall {
    CBall::new(
        Float::with_val(P, re),
        Float::with_val(P, im),
        Mag::from_float(&Float::with_val(64, r)),
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]
    /// Every operation's disk holds the function's value at every sampled point of its input.
    #[test]
    fn disk_operations_contain_the_values_at_their_points(
        re in 0.05f64..3.0, im in -2.0f64..2.0, r_exp in 2i32..30,
        re2 in -2.0f64..2.0, im2 in -2.0f64..2.0,
    ) {
        let r = 2f64.powi(-r_exp);
        let z = disk(re, im, r);
        let w = disk(re2, im2, r / 2.0);
        let zs = points(re, im, r);
        let w0 = Complex::with_val(HIGH, (re2, im2));
        type Op = (&'static str, fn(&CBall) -> CBall, fn(&Complex) -> Complex);
        let ops: [Op; 6] = [
            ("sqrt", CBall::sqrt, |x| Complex::with_val(HIGH, x.sqrt_ref())),
            ("ln", CBall::ln, |x| Complex::with_val(HIGH, x.ln_ref())),
            ("exp", CBall::exp, |x| Complex::with_val(HIGH, x.exp_ref())),
            ("sin", CBall::sin, |x| Complex::with_val(HIGH, x.sin_ref())),
            ("cos", CBall::cos, |x| Complex::with_val(HIGH, x.cos_ref())),
            ("atan", CBall::atan, |x| Complex::with_val(HIGH, x.atan_ref())),
        ];
        for (name, f, g) in ops {
            let out = f(&z);
            for x in &zs {
                prop_assert!(holds(&out, &g(x)), "{} on {} {} ± {}", name, re, im, r);
            }
        }
        // sin and cos from one evaluation, and zᵏ by its mean-value radius (k up to 40, where
        // a radius k·r·(|m| + r)^(k−1) taken too small would miss the far points).
        let (sin, cos) = z.sin_cos();
        for x in &zs {
            prop_assert!(holds(&sin, &Complex::with_val(HIGH, x.sin_ref())), "sin_cos: sin");
            prop_assert!(holds(&cos, &Complex::with_val(HIGH, x.cos_ref())), "sin_cos: cos");
        }
        for k in [0u32, 1, 2, 7, 40] {
            let power = z.pow_u(k);
            for x in &zs {
                let want = Complex::with_val(HIGH, rug::ops::Pow::pow(x, k));
                prop_assert!(holds(&power, &want), "pow_u {} on {} {} ± {}", k, re, im, r);
            }
        }
        let (sum, prod, quot) = (z.add(&w), z.mul(&w), w.div(&z));
        for x in &zs {
            prop_assert!(holds(&sum, &Complex::with_val(HIGH, x + &w0)), "add");
            prop_assert!(holds(&prod, &Complex::with_val(HIGH, x * &w0)), "mul");
            prop_assert!(holds(&quot, &Complex::with_val(HIGH, &w0 / x)), "div");
        }
    }
}

/// Points of the disk m ± r: its centre and 32 on the rim, pulled in by 10⁻¹² of r so that the
/// offsets' f64 rounding cannot push them out (a looser pull would hide a missing r² term for
/// small r).
fn rim(re: f64, im: f64, r: f64) -> Vec<Complex> {
    let mut out = vec![Complex::with_val(HIGH, (re, im))];
    let reach = r * (1.0 - 1e-12);
    for k in 0..32 {
        let t = f64::from(k) * std::f64::consts::PI / 16.0;
        let (dr, di) = (reach * t.cos(), reach * t.sin());
        out.push(Complex::with_val(
            HIGH,
            (
                Float::with_val(HIGH, re) + dr,
                Float::with_val(HIGH, im) + di,
            ),
        ));
    }
    out
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]
    /// Sine and cosine near their zeros, where each disk's radius uses the other function's
    /// modulus at the centre: a slope of |sin m| or |cos m| without the r·cosh term would miss
    /// the rim (at m = 0, cos w − 1 ≈ −w²/2), and so would the two slopes swapped.
    #[test]
    fn sine_and_cosine_disks_hold_near_their_zeros(
        quarter in -2i32..=4, off in -0.1f64..0.1, im in -1.0f64..1.0, r_exp in 1i32..30,
    ) {
        let re = f64::from(quarter) * std::f64::consts::FRAC_PI_2 + off;
        let r = 2f64.powi(-r_exp);
        let z = disk(re, im, r);
        let (sin, cos) = z.sin_cos();
        for x in rim(re, im, r) {
            let (s, c) = (Complex::with_val(HIGH, x.sin_ref()), Complex::with_val(HIGH, x.cos_ref()));
            prop_assert!(holds(&sin, &s), "sin_cos: sin on {} {} ± {}", re, im, r);
            prop_assert!(holds(&cos, &c), "sin_cos: cos on {} {} ± {}", re, im, r);
            prop_assert!(holds(&z.sin(), &s), "sin on {} {} ± {}", re, im, r);
            prop_assert!(holds(&z.cos(), &c), "cos on {} {} ± {}", re, im, r);
        }
    }
}

/// Near a zero of sine on the real line, the cosine's disk is about r·(|sin m| + r) wide — the
/// width the band's u^(n−1) needs at large n — not r·cosh r, as a slope of 1 would make it.
#[test]
fn a_cosine_disk_near_a_zero_of_sine_is_narrow() {
    for (m, r) in [(0.0, 1e-3), (0.01, 1e-3), (0.13, 0.016), (-0.05, 1e-6)] {
        let (sin, cos) = disk(m, 0.0, r).sin_cos();
        let want = r * (f64::sin(f64::abs(m)) + r * 1.01) * 1.01 + 1e-18;
        assert!(
            cos.rad().to_float().to_f64() <= want,
            "cos at {m} ± {r}: {} > {want}",
            cos.rad().to_float().to_f64()
        );
        // The sine's slope is |cos| ≈ 1 there: its disk is about r wide, and no narrower.
        assert!(
            sin.rad().to_float().to_f64() >= r * 0.99,
            "sin at {m} ± {r}"
        );
    }
}

#[test]
fn disks_across_a_cut_or_a_zero_are_refused() {
    // √ and ln across (−∞, 0]; atan across i·[1, ∞); division by a disk around 0.
    let across = disk(-1.0, 0.0, 0.5);
    assert!(!across.sqrt().is_finite() && !across.ln().is_finite());
    assert!(!disk(0.0, 1.5, 0.6).atan().is_finite());
    assert!(!disk(1.0, 0.0, 0.1).div(&disk(0.0, 0.0, 0.01)).is_finite());
    // Just off them, finite.
    assert!(disk(-1.0, 0.6, 0.5).sqrt().is_finite() && disk(0.7, 1.5, 0.6).atan().is_finite());
}

/// Runge's 1/(1 + 25t²): poles at ±i/5, near the interval.
fn runge<T: Enclosure>(t: &T) -> T {
    let one = T::constant(&Ball::exact(Float::with_val(P, 1)));
    let c = T::constant(&Ball::exact(Float::with_val(P, 25)));
    one.div(&one.add(&c.mul(&t.mul(t))))
}

/// e^(sin 3t)·√(t + 1/10): entire factor times a branch point just left of 0.
fn bumpy<T: Enclosure>(t: &T) -> T {
    let three = T::constant(&Ball::exact(Float::with_val(P, 3)));
    let tenth = T::constant(&Ball::rational(&rug::Rational::from((1, 10)), 200));
    three.mul(t).sin().exp().mul(&t.add(&tenth).sqrt())
}

#[test]
fn certified_integrals_hold_against_their_closed_forms() {
    let p = 200;
    let (zero, one) = (Float::with_val(p, 0), Float::with_val(p, 1));
    let tol = Float::with_val(p, 1) >> 170u32;
    // ∫₀¹ dt/(1 + 25t²) = atan(5)/5.
    let q = gauss_legendre_certified(&runge::<Ball>, &runge::<CBall>, &zero, &one, p, &tol, 4096);
    let exact = Float::with_val(HIGH, Float::with_val(HIGH, 5).atan()) / 5u32;
    assert!(q.converged && q.claim == Claim::Bound);
    assert!(
        Float::with_val(HIGH, &q.value - &exact).abs() <= q.error,
        "Runge"
    );
    assert!(
        q.error < Float::with_val(64, 1) >> 160u32,
        "Runge: bound {}",
        q.error
    );
    // ∫₋₁² e^(sin 3t)·√(t + 1/10) over [0, 2]: no closed form; against the same integrand at
    // twice the precision and a hundredth of the tolerance, the two bounds must overlap.
    let two = Float::with_val(p, 2);
    let a = gauss_legendre_certified(&bumpy::<Ball>, &bumpy::<CBall>, &zero, &two, p, &tol, 4096);
    let hp = 400;
    let b = gauss_legendre_certified(
        &bumpy::<Ball>,
        &bumpy::<CBall>,
        &Float::with_val(hp, 0),
        &Float::with_val(hp, 2),
        hp,
        &(Float::with_val(hp, 1) >> 300u32),
        4096,
    );
    assert!(a.converged && b.converged);
    let gap = Float::with_val(hp, &a.value - &b.value).abs();
    assert!(
        gap <= Float::with_val(hp, &a.error + &b.error),
        "bumpy: {gap} vs {}",
        a.error
    );
    // ∫₀^π sin = 2 exactly.
    let pi = Float::with_val(p, Constant::Pi);
    let q = gauss_legendre_certified(
        &|t: &Ball| t.sin(),
        &|t: &CBall| t.sin(),
        &zero,
        &pi,
        p,
        &tol,
        4096,
    );
    let pi_err = Float::with_val(HIGH, Float::with_val(HIGH, Constant::Pi) - &pi).abs();
    // The rule integrates over [0, π̃]: 2 − (1 + cos π̃) ≈ 2 − (π − π̃)²/2.
    assert!(
        Float::with_val(HIGH, &q.value - 2u32).abs() <= Float::with_val(HIGH, &q.error + &pi_err)
    );
}

#[test]
fn a_false_ellipse_bound_is_caught_and_a_pole_is_refused() {
    let p = 200;
    let (zero, one) = (Float::with_val(p, 0), Float::with_val(p, 1));
    let tol = Float::with_val(p, 1) >> 170u32;
    let exact = Float::with_val(HIGH, Float::with_val(HIGH, 5).atan()) / 5u32;
    // The disk evaluation scaled by 10⁻⁶⁰: |f| claimed far smaller than it is, so the rule
    // trusts too few nodes — the "bound" no longer holds, and the exact value says so.
    let lying = |t: &CBall| {
        let v = runge::<CBall>(t);
        let m = v.abs_upper().to_float() * Float::with_val(64, 1e-60);
        CBall::new(
            Float::with_val(64, 0),
            Float::with_val(64, 0),
            Mag::from_float(&m),
        )
    };
    let q = gauss_legendre_certified(&runge::<Ball>, &lying, &zero, &one, p, &tol, 4096);
    let actual = Float::with_val(HIGH, &q.value - &exact).abs();
    assert!(
        actual > q.error,
        "a false M went unnoticed: {actual} ≤ {}",
        q.error
    );
    // 1/(t − 1/3) has a pole inside [0, 1]: no disk about it is analytic, the panels run out,
    // and the result is refused (not converged, an infinite bound) — never a finite wrong one.
    let third = Ball::rational(&rug::Rational::from((1, 3)), p);
    let third_z = CBall::from_ball(&third.with_prec(64));
    let f = |t: &Ball| t.sub(&third).recip();
    let fz = |t: &CBall| {
        let one = CBall::from_ball(&Ball::exact(Float::with_val(64, 1)));
        one.div(&t.sub(&third_z))
    };
    let q = gauss_legendre_certified(&f, &fz, &zero, &one, p, &tol, 256);
    assert!(!q.converged && !q.error.is_finite());
}
