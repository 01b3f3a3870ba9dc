//! The enclosed Gauss rules against the theory rather than the code that computes them: the
//! moments a k-point rule integrates exactly, the elementary symmetric functions of the roots read
//! off the polynomial's coefficients, and the closed-form roots of small orders. Every check is an
//! exact rational that a ball must contain — a node or weight enclosure that is off by one radius
//! fails here. The ball evaluation of Pₖ is held to Bonnet's recurrence in exact rationals, and
//! the interval Newton test must refuse a guess that is not near a root.

use brdfnorm::numeric::quadrature::{
    enclose_legendre_root, gauss_laguerre_nodes_enclosed, gauss_legendre_nodes_enclosed,
    legendre_p_ball,
};
use brdfnorm::numeric::{Ball, Mag};
use proptest::prelude::*;
use rug::{Float, Integer, Rational};

/// Whether the ball contains the rational r, decided exactly.
fn holds(b: &Ball, r: &Rational) -> bool {
    let (Some(m), Some(rad)) = (b.mid_ref().to_rational(), b.rad().to_float().to_rational()) else {
        return false;
    };
    b.is_finite() && Rational::from(&m - r).abs() <= rad
}

/// Σ f(xᵢ)·wᵢ over the enclosed rule, in ball arithmetic.
fn moment(nodes: &[(Ball, Ball)], f: impl Fn(&Ball) -> Ball) -> Ball {
    let p = nodes[0].0.prec();
    nodes
        .iter()
        .fold(Ball::exact(Float::with_val(p, 0)), |s, (x, w)| {
            s.add(&f(x).mul(w))
        })
}

#[test]
fn legendre_rules_integrate_the_monomials_they_must() {
    for prec in [64u32, 200, 1000] {
        for k in [1usize, 2, 3, 4, 5, 8, 17, 64, 129] {
            let nodes = gauss_legendre_nodes_enclosed(k, prec);
            assert_eq!(nodes.len(), k);
            // ∫₋₁¹ x^(2j) dx = 2/(2j + 1), exact for 2j ≤ 2k − 1; odd moments vanish.
            for j in [0u32, 1, 2, (k as u32).saturating_sub(1)] {
                if 2 * j as usize > 2 * k - 1 {
                    continue;
                }
                let m = moment(&nodes, |x| x.pow_u(2 * j));
                let exact = Rational::from((2, 2 * j + 1));
                assert!(holds(&m, &exact), "k = {k}, prec = {prec}: ∫x^{}", 2 * j);
                let odd = moment(&nodes, |x| x.pow_u(2 * j + 1));
                assert!(holds(&odd, &Rational::new()), "k = {k}: odd moment");
            }
            // Σxᵢ² = k(k − 1)/(2k − 1), from the two leading coefficients of Pₖ.
            let p = nodes[0].0.prec();
            let s2 = nodes
                .iter()
                .fold(Ball::exact(Float::with_val(p, 0)), |s, (x, _)| {
                    s.add(&x.mul(x))
                });
            let ku = k as u64;
            let exact = Rational::from((ku * (ku - 1), 2 * ku - 1));
            assert!(holds(&s2, &exact), "k = {k}, prec = {prec}: Σx²");
            // Narrow: each node to within a few ulps of the working precision.
            for (x, w) in nodes.iter() {
                let tiny = Float::with_val(64, 1) >> (prec - 8);
                assert!(
                    x.rad().to_float() <= tiny,
                    "k = {k}: node radius {}",
                    x.rad().to_float()
                );
                assert!(w.rad().to_float() <= tiny, "k = {k}: weight radius");
            }
        }
    }
}

#[test]
fn small_legendre_roots_are_the_closed_forms() {
    let p = 300;
    // P₂: ±1/√3, weights 1. P₄: x² = (3 ± 2√(6/5))/7.
    let r2 = gauss_legendre_nodes_enclosed(2, 128);
    let inv = Float::with_val(p, 3).sqrt().recip();
    assert!(r2[0].0.contains(&inv) && r2[1].0.contains(&-inv.clone()));
    assert!(holds(&r2[0].1, &Rational::from(1)));
    let r4 = gauss_legendre_nodes_enclosed(4, 128);
    let root = |sign: i32| {
        let t = Float::with_val(p, Float::with_val(p, 6) / 5u32).sqrt() * 2u32 * sign;
        Float::with_val(p, (t + 3u32) / 7u32).sqrt()
    };
    assert!(r4[0].0.contains(&root(1)) && r4[1].0.contains(&root(-1)));
    assert!(!r4[0].0.contains(&root(-1)));
}

#[test]
fn laguerre_rules_integrate_the_moments_they_must() {
    for prec in [64u32, 256] {
        for k in [1usize, 2, 3, 6, 20, 64] {
            let nodes = gauss_laguerre_nodes_enclosed(k, prec);
            assert_eq!(nodes.len(), k);
            // ∫₀^∞ e^(−σ) σʲ dσ = j!, exact for j ≤ 2k − 1.
            for j in [0u32, 1, 2, 2 * k as u32 - 1]
                .into_iter()
                .filter(|&j| j < 2 * k as u32)
            {
                let m = moment(&nodes, |x| x.pow_u(j));
                let exact = Rational::from(Integer::from(Integer::factorial(j)));
                assert!(holds(&m, &exact), "k = {k}, prec = {prec}: ∫σ^{j}");
            }
            // Σσᵢ = k², from the two leading coefficients of Lₖ.
            let p = nodes[0].0.prec();
            let s = nodes
                .iter()
                .fold(Ball::exact(Float::with_val(p, 0)), |s, (x, _)| s.add(x));
            assert!(holds(&s, &Rational::from(k * k)), "k = {k}: Σσ");
        }
    }
}

#[test]
fn the_newton_test_refuses_a_guess_that_is_not_near_a_root() {
    let p = 200;
    // P₅'s roots are 0, ±0.538…, ±0.906…: points midway between two of them are no roots.
    for guess in [0.27, 0.72, -0.72] {
        let g = Float::with_val(p, guess);
        assert!(
            enclose_legendre_root(5, &g, p).is_none(),
            "{guess} was enclosed as a root"
        );
    }
    // The float root itself is accepted, and the ball is narrow and holds the root.
    let exact = {
        // x² = (35 − 2√70)/63 for the inner root of P₅ = (63x⁵ − 70x³ + 15x)/8.
        let q = 2 * p;
        let t = Float::with_val(q, 70).sqrt() * 2u32;
        Float::with_val(q, (Float::with_val(q, 35) - t) / 63u32).sqrt()
    };
    for bits in [64u32, 200] {
        let guess = Float::with_val(bits, &exact);
        let b = enclose_legendre_root(5, &guess, bits).expect("the root to its own precision");
        assert!(b.contains(&exact));
        assert!(b.rad().to_float() < Float::with_val(64, 1) >> (bits - 4));
    }
    // A 64-bit root is not a 200-bit one: asked to that precision, the test refuses it.
    assert!(enclose_legendre_root(5, &Float::with_val(64, &exact), 200).is_none());
}

/// Pₖ(x) and Pₖ′(x) exactly, by Bonnet's three-term recurrence in rationals — another basis and
/// another algorithm than the monomial form under test: (j + 1)Pⱼ₊₁ = (2j + 1)xPⱼ − jPⱼ₋₁ and
/// Pⱼ₊₁′ = Pⱼ₋₁′ + (2j + 1)Pⱼ.
fn legendre_exact(k: usize, x: &Rational) -> (Rational, Rational) {
    let (mut p0, mut p1) = (Rational::from(1), x.clone());
    let (mut d0, mut d1) = (Rational::new(), Rational::from(1));
    if k == 0 {
        return (p0, d0);
    }
    for j in 1..k {
        let jr = j as u64;
        let p2 = (Rational::from(x * &p1) * (2 * jr + 1) - Rational::from(&p0 * jr)) / (jr + 1);
        let d2 = &d0 + Rational::from(&p1 * (2 * jr + 1));
        (p0, p1) = (p1, p2);
        (d0, d1) = (d1, d2);
    }
    (p1, d1)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    /// Over a ball, the evaluation contains the exact values at its ends and its midpoint: the
    /// input's radius is carried, not only the roundings.
    #[test]
    fn legendre_balls_contain_the_exact_values(
        k in 1usize..60,
        m in -1.0f64..1.0,
        r_exp in 8u32..40,
        prec in prop::sample::select(vec![64u32, 128, 256]),
    ) {
        let x = Ball::new(Float::with_val(prec, m), Mag::pow2(-i64::from(r_exp)));
        let (v, d) = legendre_p_ball(k, &x);
        let mid = Rational::from_f64(m).unwrap();
        let r = Rational::from(1) >> r_exp;
        for point in [Rational::from(&mid - &r), mid.clone(), Rational::from(&mid + &r)] {
            let (pv, pd) = legendre_exact(k, &point);
            prop_assert!(holds(&v, &pv), "k = {}, x = {} ± 2^-{}: P", k, m, r_exp);
            prop_assert!(holds(&d, &pd), "k = {}, x = {} ± 2^-{}: P′", k, m, r_exp);
        }
    }
}
