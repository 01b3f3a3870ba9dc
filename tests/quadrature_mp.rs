//! The arbitrary-precision rules through one harness: accuracy and honest error estimates against
//! exact values (the lobes from the derived closed forms, polynomials), and Gauss–Legendre's degree
//! of exactness at working precision.

use brdfnorm::derivation::builtin::energy;
use brdfnorm::lobe::Lobe;
use brdfnorm::lobe::float::{ExactValue, exact_approx};
use brdfnorm::numeric::Ball;
use brdfnorm::numeric::quadrature::{
    Claim, Quadrature, gauss_laguerre_bounded, gauss_laguerre_nodes_mp, gauss_legendre_mp,
    gauss_legendre_nodes_mp, gauss_legendre_poly_mp, peak_laguerre_bounded, romberg_mp, tanh_sinh,
};
use proptest::prelude::*;
use rug::float::Constant;
use rug::ops::Pow;
use rug::{Float, Rational};

const PREC: u32 = 340; // ~100 digits

fn lobe_t(lobe: Lobe, n: i64) -> impl Fn(&Float) -> Float {
    move |t: &Float| {
        let p = t.prec();
        let h = Float::with_val(p, t + 1u32) / 2u32;
        match lobe {
            Lobe::Phong => t.clone().pow(n as i32),
            Lobe::PhongBrdf => t.clone().pow(n as i32 + 1),
            Lobe::BlinnPhongBrdf => h.pow(Float::with_val(p, n) / 2u32) * t,
            Lobe::BlinnPhong => h.pow(Float::with_val(p, n) / 2u32),
        }
    }
}

/// [`lobe_t`] on balls, for the bounded rules (n ≥ 0).
fn lobe_ball(lobe: Lobe, n: i64) -> impl Fn(&Ball) -> Ball + Sync {
    move |t: &Ball| {
        let p = t.prec();
        let h = t.add(&Ball::exact(Float::with_val(p, 1))).mul_pow2(-1);
        let half_n = Ball::rational(&Rational::from((n, 2)), p);
        match lobe {
            Lobe::Phong => t.pow_u(n as u32),
            Lobe::PhongBrdf => t.pow_u(n as u32 + 1),
            Lobe::BlinnPhongBrdf => h.pow(&half_n).mul(t),
            Lobe::BlinnPhong => h.pow(&half_n),
        }
    }
}

/// ∫₀¹ f(t) dt = E/(2π), exact to far more bits than PREC.
fn exact(lobe: Lobe, n: i64) -> Float {
    let e = energy::<Rational>(lobe, n).unwrap();
    let v = exact_approx(ExactValue::Energy(&e), PREC + 64).mid();
    v / (Float::with_val(PREC + 64, Constant::Pi) * 2u32)
}

fn honest(q: &Quadrature, exact: &Float, what: &str) {
    let actual = Float::with_val(PREC + 64, &q.value - exact).abs();
    // The exact value's own rounding at PREC bits is allowed for.
    let slack = Float::with_val(PREC + 64, exact.abs_ref()) >> (PREC - 4);
    assert!(
        actual <= Float::with_val(PREC + 64, &q.error + &slack),
        "{what}: actual {actual:.3e} > claimed {:.3e}",
        q.error
    );
}

#[test]
fn rules_are_honest_on_the_lobes() {
    let zero = Float::with_val(PREC, 0);
    let one = Float::with_val(PREC, 1);
    let half_pi = Float::with_val(PREC, Constant::Pi) / 2u32;
    let mut converged = 0;
    for lobe in Lobe::ALL {
        for n in [0i64, 1, 10, 100] {
            let x = exact(lobe, n);
            let f = lobe_t(lobe, n);
            // The θ-form: J = ∫₀^{π/2} f(cos θ)·sin θ dθ.
            let g = |th: &Float| {
                let p = th.prec();
                f(&Float::with_val(p, th.cos_ref())) * Float::with_val(p, th.sin_ref())
            };
            for (form, h, b) in [
                ("t", &f as &dyn Fn(&Float) -> Float, &one),
                ("θ", &g as &dyn Fn(&Float) -> Float, &half_pi),
            ] {
                for (name, q) in [
                    ("tanh-sinh", tanh_sinh(h, &zero, b, PREC, PREC - 24)),
                    (
                        "gauss-legendre-96",
                        gauss_legendre_mp(h, &zero, b, 96, PREC, PREC - 24),
                    ),
                    ("romberg", romberg_mp(h, &zero, b, PREC, PREC - 24, 13)),
                ] {
                    if q.converged {
                        converged += 1;
                        honest(
                            &q,
                            &x,
                            &format!("{name} on the {form}-form of {lobe} n = {n}"),
                        );
                    }
                }
            }
        }
    }
    assert!(converged >= 60, "only {converged} of 96 converged");
}

#[test]
fn nodes_agree_with_f64_and_sum_to_two() {
    let nodes = gauss_legendre_nodes_mp(20, 300);
    let f64_nodes = brdfnorm::numeric::quadrature::gauss_legendre_nodes(20);
    for ((x, _), (y, _)) in nodes.iter().zip(f64_nodes.iter()) {
        assert!((x.to_f64() - y).abs() < 1e-15);
    }
    let sum = nodes
        .iter()
        .fold(Float::with_val(300, 0), |acc, (_, w)| acc + w);
    assert!((sum - 2u32).abs() < Float::with_val(300, 1) >> 290);
    // Cached: the same allocation comes back.
    assert!(std::rc::Rc::ptr_eq(
        &nodes,
        &gauss_legendre_nodes_mp(20, 300)
    ));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]
    /// k points integrate polynomials of degree ≤ 2k − 1 exactly, at working precision.
    #[test]
    fn exact_to_degree_2k_minus_1(k in 1usize..40, coeffs in prop::collection::vec(-9i32..10, 1..80)) {
        let deg = (2 * k - 1).min(coeffs.len() - 1);
        let c = coeffs[..=deg].to_vec();
        // ∫₋₁¹ Σ cᵢ xⁱ = Σ_{i even} 2cᵢ/(i + 1).
        let exact: Rational = c.iter().enumerate().filter(|(i, _)| i % 2 == 0)
            .map(|(i, &x)| Rational::from((2 * x, i as i64 + 1))).sum();
        let nodes = gauss_legendre_nodes_mp(k, 200);
        prop_assert_eq!(nodes.len(), k);
        let sum = nodes.iter().fold(Float::with_val(200, 0), |acc, (x, w)| {
            acc + c.iter().rev().fold(Float::with_val(200, 0), |a, &ci| a * x + ci) * w
        });
        let diff = Float::with_val(200, &sum - &exact).abs();
        prop_assert!(diff < Float::with_val(200, 1) >> 180, "k = {}: {}", k, diff);
    }

    /// Gauss–Laguerre with k nodes gives ∫₀^∞ e^(−x) xʲ dx = j! for j ≤ 2k − 1.
    #[test]
    fn laguerre_moments(k in 1usize..48, j in 0u32..96) {
        let j = j % (2 * k as u32);
        let nodes = gauss_laguerre_nodes_mp(k, 300);
        let sum = nodes.iter().fold(Float::with_val(300, 0), |acc, (x, w)| {
            acc + Float::with_val(300, x.pow(j)) * w
        });
        let fact = Float::with_val(300, rug::Integer::from(rug::Integer::factorial(j)));
        let rel = Float::with_val(300, (sum - &fact) / &fact).abs();
        prop_assert!(rel < Float::with_val(300, 1) >> 280, "k = {} j = {}: {}", k, j, rel);
    }
}

#[test]
fn laguerre_nodes_for_k_2_are_2_minus_and_plus_sqrt_2() {
    let nodes = gauss_laguerre_nodes_mp(2, 400);
    let s2 = Float::with_val(400, 2).sqrt();
    let expect = [
        (
            Float::with_val(400, 2) - &s2,
            (Float::with_val(400, 2) + &s2) / 4u32,
        ),
        (
            Float::with_val(400, 2) + &s2,
            (Float::with_val(400, 2) - &s2) / 4u32,
        ),
    ];
    let tiny = Float::with_val(400, 1) >> 390;
    for ((x, w), (ex, ew)) in nodes.iter().zip(expect.iter()) {
        assert!(Float::with_val(400, x - ex).abs() < tiny, "{x} vs {ex}");
        assert!(Float::with_val(400, w - ew).abs() < tiny, "{w} vs {ew}");
    }
}

#[test]
fn large_legendre_orders_are_accurate_at_high_precision() {
    // k = 251 at 1000 digits is the order that integrates J(1000) exactly.
    let prec = 3400;
    let nodes = gauss_legendre_nodes_mp(251, prec);
    assert_eq!(nodes.len(), 251);
    let f64_nodes = brdfnorm::numeric::quadrature::gauss_legendre_nodes(251);
    for ((x, _), (y, _)) in nodes.iter().zip(f64_nodes.iter()) {
        assert!((x.to_f64() - y).abs() < 1e-14);
    }
    // Σ wᵢ xᵢ^(2j) = 2/(2j + 1) up to j = 250.
    for j in [0u32, 1, 37, 125, 250] {
        let sum = nodes.iter().fold(Float::with_val(prec, 0), |acc, (x, w)| {
            acc + Float::with_val(prec, x.pow(2 * j)) * w
        });
        let exact = Float::with_val(prec, 2) / (2 * j + 1);
        let rel = Float::with_val(prec, (sum - &exact) / &exact).abs();
        assert!(
            rel < Float::with_val(prec, 1) >> (prec - 24),
            "j = {j}: {rel:.3e}"
        );
    }
}

#[test]
fn exact_degree_rule_gives_j_1000_to_working_precision() {
    let x = exact(Lobe::BlinnPhongBrdf, 1000);
    let f = |t: &Ball| -> Ball {
        let one = Ball::exact(Float::with_val(t.prec(), 1));
        t.add(&one).mul_pow2(-1).pow_u(500).mul(t)
    };
    let q = gauss_legendre_poly_mp(
        &f,
        &Float::with_val(PREC, 0),
        &Float::with_val(PREC, 1),
        501,
        PREC,
    );
    assert!(q.converged);
    assert_eq!(q.evaluations, 251);
    honest(&q, &x, "exact-degree Gauss–Legendre on J(1000)");
    let rel = Float::with_val(PREC, Float::with_val(PREC, &q.value - &x) / &x).abs();
    assert!(rel < Float::with_val(PREC, 1) >> (PREC - 24), "{rel:.3e}");
    // Fewer nodes are not exact: the rule for degree 201 (101 nodes) misses by far more than
    // the working precision.
    let low = gauss_legendre_poly_mp(
        &f,
        &Float::with_val(PREC, 0),
        &Float::with_val(PREC, 1),
        201,
        PREC,
    );
    let err = Float::with_val(PREC, Float::with_val(PREC, &low.value - &x) / &x).abs();
    assert!(err > Float::with_val(PREC, 1) >> (PREC - 100), "{err:.3e}");
}

/// J(n) of Blinn–Phong-BRDF through the peak map: ∫_{1/2}^1 u^(n/2)·(4u − 2) du.
fn peak_bp_brdf(n: i64, k: usize, prec: u32, target: u32) -> Quadrature {
    brdfnorm::study::speed_accuracy::peak_laguerre(Lobe::BlinnPhongBrdf, n, k, prec, target)
}

#[test]
fn peak_laguerre_is_honest_and_flags_the_cut_off_tail() {
    for n in [10i64, 100, 1000, 10000] {
        let x = exact(Lobe::BlinnPhongBrdf, n);
        for k in [16usize, 48, 96] {
            let q = peak_bp_brdf(n, k, PREC, PREC - 24);
            // The claim includes the part of ∫₀¹ below u = 1/2, so it holds converged or not.
            honest(&q, &x, &format!("peak Laguerre n = {n} k = {k}"));
            let tail_bits = n / 2 + 1; // the tail is ≈ 2^(−n/2−1) of the integrand's scale
            if tail_bits < i64::from(PREC) - 40 {
                assert!(
                    !q.converged,
                    "n = {n}: the tail 2^(−{tail_bits}) was not flagged"
                );
            }
        }
    }
    // Where the tail is below the target, the rule converges: n = 10⁴ to 100 digits with 48 nodes.
    assert!(peak_bp_brdf(10000, 48, PREC, PREC - 24).converged);
    // And Phong's tⁿ is mapped to a constant: exact with the fewest nodes.
    let (m, zero) = (Float::with_val(PREC, 37), Float::with_val(PREC, 0));
    let q = peak_laguerre_bounded(&m, &[Float::with_val(PREC, 1)], &zero, 4, PREC, PREC - 24);
    assert!(q.converged && q.claim == Claim::Bound, "{q:?}");
    honest(&q, &exact(Lobe::Phong, 37), "peak Laguerre on Phong n = 37");
}

/// The Gauss–Laguerre tube bound (k!)²·M_ρ/ρ^(2k) against the exact error of ∫₀^∞ e^(−σ)e^(−σ/2)
/// = 2/3 and ∫₀^∞ e^(−σ)cos σ = 1/2 (|e^(−z/2)| ≤ e^(ρ/2) and |cos z| ≤ cosh ρ on the tube): a
/// bound at every order, and for e^(−σ/2), whose every derivative has one sign, not a vacuous one
/// — within 10⁶ of the error the rule makes up to k = 16 (a bound that forgot a factor (k!)² or
/// ρ^(2k) fails one side or the other; at higher k the remainder's unknown e^(−ξ/2) widens the
/// gap, as ξ moves out with the nodes). (cos σ's rule error cancels far below the remainder's
/// size, so only its bound is checked.)
#[test]
fn the_laguerre_tube_bound_holds_and_is_not_vacuous() {
    let up = rug::float::Round::Up;
    let exp_half = |s: &Ball| s.mul_pow2(-1).neg().exp();
    let tube_exp = |rho: &Float| {
        let half = Float::with_val_round(64, rho / 2u32, up).0;
        Float::with_val_round(64, half.exp_ref(), up).0
    };
    let cos = |s: &Ball| s.cos();
    let tube_cos = |rho: &Float| Float::with_val_round(64, rho.cosh_ref(), up).0;
    type Case<'a> = (
        &'a (dyn Fn(&Ball) -> Ball + Sync),
        &'a dyn Fn(&Float) -> Float,
        Float,
        bool,
    );
    let cases: [Case; 2] = [
        (&exp_half, &tube_exp, Float::with_val(PREC, 2) / 3u32, true),
        (&cos, &tube_cos, Float::with_val(PREC, 1) / 2u32, false),
    ];
    for (h, tube, exact, tight) in &cases {
        for k in [2usize, 4, 8, 16, 32, 64] {
            let q = gauss_laguerre_bounded(*h, *tube, k, PREC, PREC - 24);
            assert_eq!(q.claim, Claim::Bound);
            honest(&q, exact, &format!("Gauss–Laguerre k = {k}"));
            let actual = Float::with_val(PREC, &q.value - exact).abs();
            if *tight && k <= 16 {
                let limit = Float::with_val(PREC, &actual * 1e6f64);
                assert!(q.error < limit, "k = {k}: {} for {actual}", q.error);
            }
        }
    }
}

#[test]
fn laguerre_rule_claims_nothing_without_a_tube_bound() {
    // ∫₀^∞ e^(−x)|x − 1| dx = 2/e: |x − 1| is analytic on no tube about [0, ∞), so no bound
    // applies and the rule does not claim convergence.
    let h = |x: &Ball| {
        let d = x.sub(&Ball::exact(Float::with_val(PREC, 1)));
        d.mul(&d).sqrt()
    };
    let none = |_: &Float| Float::with_val(64, rug::float::Special::Infinity);
    let q = gauss_laguerre_bounded(&h, &none, 64, PREC, PREC - 24);
    assert!(!q.converged && q.error.is_infinite());
    let exact = Float::with_val(PREC, 2) / Float::with_val(PREC, 1u32).exp();
    honest(&q, &exact, "Gauss–Laguerre on |x − 1|");
    // A "bound" that is negative or NaN bounds nothing either, and the peak map refuses an
    // exponent m ≤ −1 (no map) and a cut u₀ outside [0, 1] (its bound on the part below is for
    // u₀ ≤ 1): each claims an infinite error, never a small one.
    let smooth = |x: &Ball| x.mul_pow2(-1).neg().exp();
    for bad in [-1.0f64, f64::NAN] {
        let q = gauss_laguerre_bounded(&smooth, &|_| Float::with_val(64, bad), 16, PREC, 100);
        assert!(!q.converged && q.error.is_infinite(), "M = {bad}");
    }
    let one = [Float::with_val(PREC, 1)];
    for (m, lower) in [(-1.0, 0.0), (-3.0, 0.5), (4.0, 1.5), (4.0, -0.5)] {
        let (m, lower) = (Float::with_val(PREC, m), Float::with_val(PREC, lower));
        let q = peak_laguerre_bounded(&m, &one, &lower, 16, PREC, 100);
        assert!(
            !q.converged && q.error.is_infinite(),
            "m = {m}, u₀ = {lower}"
        );
    }
}

#[test]
fn romberg_flags_an_endpoint_singularity() {
    // ∫₀¹ t^(−1/2) dt: the trapezoid sums see f(0) = ∞.
    let f = |t: &Float| Float::with_val(t.prec(), t.recip_sqrt_ref());
    let q = romberg_mp(
        &f,
        &Float::with_val(PREC, 0),
        &Float::with_val(PREC, 1),
        PREC,
        200,
        12,
    );
    assert!(!q.converged);
    // Polynomials are exact after a few levels.
    let g = |t: &Float| Float::with_val(t.prec(), t * t) * t;
    let q = romberg_mp(
        &g,
        &Float::with_val(PREC, 0),
        &Float::with_val(PREC, 1),
        PREC,
        300,
        12,
    );
    assert!(
        q.converged
            && (q.value - Float::with_val(PREC, 0.25)).abs() < Float::with_val(PREC, 1) >> 300
    );
}

/// The Bernstein-ellipse bound of Gauss–Legendre is a proof, not an estimate: on every lobe, n
/// and order it must hold against the exact value, and be tight enough to mean something.
#[test]
fn gauss_legendre_ellipse_bounds_hold_on_the_lobes() {
    use brdfnorm::numeric::quadrature::{Claim, Ellipse, gauss_legendre_bounded};
    use brdfnorm::study::speed_accuracy::lobe_ellipse;
    let zero = Float::with_val(PREC, 0);
    let one = Float::with_val(PREC, 1);
    let mut tight = 0;
    let mut caught = 0;
    for lobe in Lobe::ALL {
        for n in [0i64, 1, 2, 3, 7, 10, 37, 100, 1000] {
            let x = exact(lobe, n);
            let f = lobe_ball(lobe, n);
            for k in [4usize, 8, 16, 32, 64, 128] {
                let e = lobe_ellipse(lobe, n, k);
                let q = gauss_legendre_bounded(&f, &zero, &one, k, PREC, &e, PREC - 24);
                assert_eq!(q.claim, Claim::Bound);
                honest(&q, &x, &format!("bounded GL k={k} on {lobe} n={n}"));
                if q.error < Float::with_val(PREC, x.abs_ref()) >> 100u32 {
                    tight += 1;
                }
                // The same rule with |f| claimed 10⁸⁰ times smaller on the ellipse than it is: a
                // false hypothesis, whose "bound" the harness must catch somewhere.
                let wrong = Ellipse {
                    max_abs: Float::with_val(PREC, &e.max_abs) * Float::with_val(PREC, 1e-80),
                    ..e.clone()
                };
                let w = gauss_legendre_bounded(&f, &zero, &one, k, PREC, &wrong, PREC - 24);
                let actual = Float::with_val(PREC + 64, &w.value - &x).abs();
                if actual > w.error {
                    caught += 1;
                }
            }
        }
    }
    // Most (lobe, n ≤ 100, k ≥ 32) cases bound the error below 2⁻¹⁰⁰ relative.
    assert!(tight >= 40, "only {tight} bounds below 2^-100");
    assert!(caught > 0, "a false ellipse bound was never caught");
}
