//! The term algebra: rational-function and ring laws, canonical uniqueness, and calculus identities
//! (d/dt of an antiderivative, integration by parts) over random terms of the class.

use brdfnorm::derivation::rules::integrate_by_parts;
use brdfnorm::symbolic::{Affine, Atom, Bound, Closed, Expr, Integrand, Poly, RatFunc, Sides, Var};
use proptest::prelude::*;
use rug::Rational;

fn poly(c: &[i64]) -> Poly {
    Poly::from_coeffs(c.iter().map(|&x| Rational::from(x)).collect())
}

prop_compose! {
    fn arb_poly()(c in prop::collection::vec(-6i64..7, 0..4)) -> Poly { poly(&c) }
}
prop_compose! {
    fn arb_nonzero_poly()(p in arb_poly(), k in 1i64..5) -> Poly { if p.is_zero() { poly(&[k]) } else { p } }
}
prop_compose! {
    fn arb_ratfunc()(p in arb_poly(), q in arb_nonzero_poly()) -> RatFunc { RatFunc::new(p, q) }
}
prop_compose! {
    /// r(n)·π^k·2^(a·n/2 + b/2)
    fn arb_closed()(terms in prop::collection::vec((arb_ratfunc(), 0i32..2, -1i64..2, -2i64..2), 0..3)) -> Closed {
        terms.into_iter().fold(Closed::zero(), |acc, (r, k, a, b)| {
            acc.add(&Closed::ratfunc(r).mul(&Closed::pi_pow(k)).mul(&Closed::two_pow(&Affine::frac(a, b, 2))))
        })
    }
}

proptest! {
    #[test]
    fn ratfunc_field_laws(a in arb_ratfunc(), b in arb_ratfunc(), c in arb_ratfunc()) {
        prop_assert_eq!(a.add(&b), b.add(&a));
        prop_assert_eq!(a.mul(&b).mul(&c), a.mul(&b.mul(&c)));
        prop_assert_eq!(a.mul(&b.add(&c)), a.mul(&b).add(&a.mul(&c)));
        prop_assert_eq!(a.sub(&a), RatFunc::zero());
        if !b.is_zero() {
            prop_assert_eq!(a.checked_div(&b).unwrap().mul(&b), a.clone());
        }
    }

    /// The same function written with a common factor normalizes to the same canonical form.
    #[test]
    fn canonical_forms_are_unique(p in arb_poly(), q in arb_nonzero_poly(), r in arb_nonzero_poly(), k in 1i64..9) {
        let scaled = RatFunc::new(p.mul(&r).scale(&Rational::from(k)), q.mul(&r).scale(&Rational::from(k)));
        prop_assert_eq!(scaled, RatFunc::new(p, q));
    }

    #[test]
    fn polynomial_division_and_gcd(a in arb_poly(), d in arb_nonzero_poly(), g in arb_nonzero_poly()) {
        let (q, r) = a.divrem(&d);
        prop_assert_eq!(q.mul(&d).add(&r), a.clone());
        prop_assert!(r.degree().is_none_or(|x| x < d.degree().unwrap_or(0).max(1)));
        let (x, y) = (a.mul(&g), d.mul(&g));
        let h = x.gcd(&y);
        if !x.is_zero() {
            prop_assert!(x.divrem(&h).1.is_zero() && y.divrem(&h).1.is_zero());
            prop_assert!(h.divrem(&g.monic()).1.is_zero(), "gcd contains the common factor");
        }
    }

    #[test]
    fn closed_ring_laws_and_evaluation(x in arb_closed(), y in arb_closed(), z in arb_closed(), n in 5i64..40) {
        prop_assert_eq!(x.mul(&y), y.mul(&x));
        prop_assert_eq!(x.mul(&y.add(&z)), x.mul(&y).add(&x.mul(&z)));
        prop_assert_eq!(x.add(&y).sub(&y), x.clone());
        // Evaluation at an integer n (away from poles) is a ring homomorphism into Q(√2)[π].
        if let (Ok(xv), Ok(yv), Ok(pv)) = (x.eval_exact(n), y.eval_exact(n), x.mul(&y).eval_exact(n)) {
            let mut prod = std::collections::BTreeMap::new();
            for (k1, v1) in &xv {
                for (k2, v2) in &yv {
                    let e = prod.entry(k1 + k2).or_insert_with(brdfnorm::exact::QSqrt2::<Rational>::zero);
                    *e = e.add(&v1.mul(v2));
                }
            }
            prod.retain(|_, v| !v.is_zero());
            prop_assert_eq!(pv, prod);
        }
    }

    /// d/dt of the power-rule antiderivative gives back the integrand, for t-terms and θ-terms.
    #[test]
    fn derivative_of_antiderivative(a in -2i64..3, b in -6i64..7, which in 0usize..3, c in arb_closed()) {
        prop_assume!(!c.is_zero());
        let e = Affine::frac(a, b, 2);
        let f = match which {
            0 => Integrand::monomial(Var::T, c, &[(Atom::T, e)]),
            1 => Integrand::monomial(Var::T, c, &[(Atom::HalfOnePlusT, e)]),
            _ => Integrand::monomial(Var::Theta, c, &[(Atom::Cos, e), (Atom::Sin, Affine::constant(1))]),
        };
        let mut sides = Sides::new();
        match f.antiderivative(&mut sides) {
            Ok(g) => prop_assert_eq!(g.derivative().unwrap(), f),
            Err(_) => prop_assert!(Affine::frac(a, b, 2).add_const(1).is_zero(), "only e = −1 may fail"),
        }
    }

    /// Integration by parts: [f g]₀¹ − ∫₀¹ f′ g = ∫₀¹ f g′, decided symbolically.
    #[test]
    fn integration_by_parts_identity(k in 0i64..4, a in 1i64..3, b in 0i64..6) {
        let f = Integrand::monomial(Var::T, Closed::int(1), &[(Atom::T, Affine::constant(k))]);
        let g_prime = Integrand::monomial(Var::T, Closed::int(1), &[(Atom::HalfOnePlusT, Affine::frac(a, b, 2))]);
        let mut sides = Sides::new();
        let (boundary, rest) = integrate_by_parts(&f, &g_prime, &mut sides).unwrap();
        let lhs = Expr::minus(
            Expr::Bracket { f: boundary, lo: Bound::Zero, hi: Bound::One },
            Expr::Integral { f: rest, lo: Bound::Zero, hi: Bound::One },
        );
        let rhs = Expr::Integral { f: f.mul(&g_prime), lo: Bound::Zero, hi: Bound::One };
        let (l, r) = (lhs.eval_symbolic(&mut sides).unwrap(), rhs.eval_symbolic(&mut sides).unwrap());
        prop_assert!(l.same(&r), "{} vs {}", l, r);
        // And exactly at an integer n away from the side conditions.
        prop_assert_eq!(lhs.eval_exact(7).unwrap(), rhs.eval_exact(7).unwrap());
    }
}

#[test]
fn equal_constants_written_differently_print_identically() {
    let n = |k: i64| Closed::affine(&Affine::n().add_const(k));
    let two = Closed::two_pow(&Affine::frac(-1, 0, 2));
    let a = Expr::Sum(vec![
        Expr::c(n(4)),
        Expr::c(Closed::int(-4)),
        Expr::c(two.clone()),
    ]);
    let b = Expr::Sum(vec![Expr::c(n(0)), Expr::c(two)]);
    let (ca, cb) = (
        a.eval_symbolic(&mut Sides::new()).unwrap(),
        b.eval_symbolic(&mut Sides::new()).unwrap(),
    );
    assert!(ca.same(&cb));
    assert_eq!(ca.to_string(), cb.to_string());
    assert_eq!(ca.to_string(), "n + 2^(−n/2)");
    // 2^(−(n+4)/2) = 2^(−n/2)/4 is one basis element with a rational factor.
    let x = Closed::two_pow(&Affine::frac(-1, -4, 2));
    let y = Closed::two_pow(&Affine::frac(-1, 0, 2)).mul(&Closed::rational(Rational::from((1, 4))));
    assert_eq!(x, y);
    assert_eq!(x.to_string(), "2^(−(n+4)/2)");
}

#[test]
fn display_of_constants_and_exponents() {
    let n = |k: i64| Closed::affine(&Affine::n().add_const(k));
    let q = |c: Closed, d: Closed| {
        brdfnorm::symbolic::Canon::fraction(c, d)
            .unwrap()
            .to_string()
    };
    assert_eq!(
        q(n(1), Closed::int(2).mul(&Closed::pi_pow(1))),
        "(n+1)/(2π)"
    );
    assert_eq!(q(Closed::int(2).mul(&Closed::pi_pow(1)), n(1)), "2π/(n+1)");
    assert_eq!(
        q(Closed::int(8).mul(&Closed::pi_pow(1)), n(2).mul(&n(4))),
        "8π/((n+2)(n+4))"
    );
    assert_eq!(Affine::frac(-1, -4, 2).to_string(), "−(n+4)/2");
    assert_eq!(Affine::frac(1, 2, 2).to_string(), "(n+2)/2");
    assert_eq!(Affine::frac(-1, 0, 1).to_string(), "−n");
    assert_eq!(Affine::frac(0, -3, 2).to_string(), "−3/2");
    assert_eq!(poly(&[8, 6, 1]).to_string(), "n² + 6n + 8");
    assert_eq!(
        poly(&[8, 6, 1]).rational_roots().0,
        vec![(Rational::from(-2), 1), (Rational::from(-4), 1)]
    );
}

#[test]
fn side_conditions_are_collected() {
    // ∫₀¹ t^n dt = 1/(n+1) needs n > −1.
    let f = Integrand::monomial(Var::T, Closed::int(1), &[(Atom::T, Affine::n())]);
    let mut s = Sides::new();
    let v = Expr::Integral {
        f,
        lo: Bound::Zero,
        hi: Bound::One,
    }
    .eval_symbolic(&mut s)
    .unwrap();
    assert_eq!(v.to_string(), "1/(n+1)");
    assert_eq!(s.to_string(), "n > −1");
    // ∫₀¹ ((1+t)/2)^(n/2) t dt excludes n = −2 and n = −4 (where ln 2 appears).
    let f = Integrand::monomial(
        Var::T,
        Closed::int(1),
        &[
            (Atom::HalfOnePlusT, Affine::frac(1, 0, 2)),
            (Atom::T, Affine::constant(1)),
        ],
    );
    let mut s = Sides::new();
    Expr::Integral {
        f,
        lo: Bound::Zero,
        hi: Bound::One,
    }
    .eval_symbolic(&mut s)
    .unwrap();
    assert_eq!(s.to_string(), "n ≠ −2, −4");
}
