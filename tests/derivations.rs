//! The built-in derivations: they hold, their results are those of docs/math.md, and every corrupted step is
//! rejected at exactly that step with a witness.

use brdfnorm::derivation::builtin::{self, derivation};
use brdfnorm::derivation::check::{CheckConfig, Strength, check};
use brdfnorm::derivation::{Derivation, Rule};
use brdfnorm::lobe::{Lobe, closed};
use brdfnorm::symbolic::{Affine, Atom, Bound, Closed, Expr, Integrand, Sides, Var};
use rug::Rational;

fn cfg() -> CheckConfig {
    CheckConfig {
        exact: (-6, 24),
        ..CheckConfig::default()
    }
}

#[test]
fn every_builtin_step_is_proved_symbolically() {
    for lobe in Lobe::ALL {
        let r = check(&derivation(lobe).unwrap(), &cfg(), None);
        assert!(r.holds, "{lobe}: {:?}", r.first_failure);
        for s in &r.steps[1..] {
            assert_eq!(s.strength, Strength::Symbolic, "{lobe} step {}", s.number);
            assert!(
                s.exact_checked > 0 && s.numeric_checked > 0,
                "{lobe} step {}",
                s.number
            );
        }
    }
}

#[test]
fn blinn_phong_brdf_steps_are_proved_except_minus_2_and_minus_4() {
    let r = check(&derivation(Lobe::BlinnPhongBrdf).unwrap(), &cfg(), None);
    for s in &r.steps[1..] {
        assert_eq!(
            s.verdict(),
            "proved for all n except n ∈ {−2, −4}",
            "step {}",
            s.number
        );
    }
    assert_eq!(r.factor.as_deref(), Some("(n+2)(n+4)/(8π(n + 2^(−n/2)))"));
    // Steps that divide by n + 2 or n + 4 are not applicable there; the integrals before them are
    // evaluated exactly there, with ln 2.
    assert_eq!(r.steps[6].not_applicable, vec![-2]);
    assert_eq!(r.steps[8].not_applicable, vec![-4, -2]);
    assert!(r.steps[5].not_applicable.is_empty());
    let at = check(&derivation(Lobe::BlinnPhongBrdf).unwrap(), &cfg(), Some(-2));
    assert_eq!(at.steps[5].value_at.as_deref(), Some("π·(4 − 4·ln 2)"));
    assert!(
        at.steps[6]
            .value_at
            .as_deref()
            .unwrap()
            .starts_with("not applicable: divides by zero")
    );
}

#[test]
fn chains_read_like_the_source_note() {
    let texts = |lobe| {
        derivation(lobe)
            .unwrap()
            .steps
            .iter()
            .map(|s| s.expr.to_string())
            .collect::<Vec<_>>()
    };
    let bp = texts(Lobe::BlinnPhongBrdf);
    assert_eq!(bp[4], "−2π ∫_1^0 ((1+t)/2)^(n/2) t dt");
    assert_eq!(bp[5], "2π ∫_0^1 ((1+t)/2)^(n/2) t dt");
    assert_eq!(
        bp[6],
        "2π([4/(n+2) ((1+t)/2)^((n+2)/2) t]_0^1 − 4/(n+2) ∫_0^1 ((1+t)/2)^((n+2)/2) dt)"
    );
    assert_eq!(bp[9], "8π/(n+2) (1 − 4/(n+4) (1 − 2^(−(n+4)/2)))");
    assert_eq!(bp[11], "8π(n + 2^(−n/2))/((n+2)(n+4))");
    let ph = texts(Lobe::Phong);
    assert_eq!(
        ph[3],
        "[−cos^(n+1) θ]_0^(π/2) − n ∫_0^(π/2) cos^n θ sin θ dθ"
    );
    assert_eq!(ph[4], "1 − n Iₙ");
    assert_eq!(ph[5], "1/(n+1)");
    assert_eq!(ph[7], "(n+1)/(2π)");
    assert_eq!(texts(Lobe::PhongBrdf)[7], "(n+2)/(2π)");
    assert_eq!(
        texts(Lobe::BlinnPhong).last().unwrap(),
        "(n+2)/(4π(2 − 2^(−n/2)))"
    );
}

/// The derived factors equal those of docs/math.md, as functions of n (canonical forms), and the derived
/// closed form agrees with the typed-in one of docs/math.md exactly at every integer n, limits included.
#[test]
fn derived_results_are_mathmd_closed_forms() {
    let n = |k: i64| Closed::affine(&Affine::n().add_const(k));
    let pi8 = Closed::int(8).mul(&Closed::pi_pow(1));
    let two = |a: i64, b: i64, d: i64| Closed::two_pow(&Affine::frac(a, b, d));
    let expect: [(Lobe, Expr); 4] = [
        (
            Lobe::Phong,
            Expr::Quot(
                Box::new(Expr::c(n(1))),
                Box::new(Expr::c(Closed::int(2).mul(&Closed::pi_pow(1)))),
            ),
        ),
        (
            Lobe::PhongBrdf,
            Expr::Quot(
                Box::new(Expr::c(n(2))),
                Box::new(Expr::c(Closed::int(2).mul(&Closed::pi_pow(1)))),
            ),
        ),
        (
            Lobe::BlinnPhongBrdf,
            Expr::Quot(
                Box::new(Expr::c(n(2).mul(&n(4)))),
                Box::new(Expr::c(pi8.mul(&two(-1, 0, 2).add(&n(0))))),
            ),
        ),
        (
            Lobe::BlinnPhong,
            Expr::Quot(
                Box::new(Expr::c(n(2))),
                Box::new(Expr::c(pi8.mul(&Closed::int(1).sub(&two(-1, -2, 2))))),
            ),
        ),
    ];
    for (lobe, want) in expect {
        let d = derivation(lobe).unwrap();
        let got = d
            .last("F")
            .unwrap()
            .eval_symbolic(&mut Sides::new())
            .unwrap();
        assert!(
            got.same(&want.eval_symbolic(&mut Sides::new()).unwrap()),
            "{lobe}: {got}"
        );
        for k in -12..=200 {
            let typed = closed::energy::<Rational>(lobe, k);
            let derived = builtin::energy::<Rational>(lobe, k);
            match (typed, derived) {
                (Ok(a), Ok(b)) => assert_eq!(a, b, "{lobe} n = {k}"),
                (Err(_), Err(_)) => {}
                (a, b) => panic!("{lobe} n = {k}: {a:?} vs {b:?}"),
            }
        }
    }
}

// ---- mutations: one corrupted step, rejected at exactly that step ---------------------------

fn mutate(lobe: Lobe, step: usize, f: impl FnOnce(&mut Expr)) -> (Derivation, usize) {
    let mut d = derivation(lobe).unwrap();
    f(&mut d.steps[step - 1].expr);
    (d, step)
}

fn assert_rejected_at(d: &Derivation, step: usize, witness_n: &str, lhs: &str, rhs: &str) {
    let r = check(d, &cfg(), None);
    assert_eq!(
        r.first_failure,
        Some(step),
        "{}",
        brdfnorm::report::derive_text(&r, (-6, 24), None)
    );
    let s = &r.steps[step - 1];
    assert_eq!(s.symbolic, "refuted");
    let w = s.witness.as_ref().expect("a witness");
    assert_eq!(
        (w.n.as_str(), w.lhs.as_str(), w.rhs.as_str()),
        (witness_n, lhs, rhs)
    );
    // Every rendering marks the false step in the display with its witness, and says what the
    // two sides are.
    let n = witness_n.replace('−', "-");
    let md = brdfnorm::report::derive_markdown(&r, (-6, 24), None);
    assert!(
        md.contains(&format!("\\times\\text{{ false at }}n = {n}")),
        "{md}"
    );
    assert!(
        md.contains(&format!("Step {step}, marked $\\times$ ("))
            && md.contains(&format!("at $n = {n}$ the left side is {lhs}")),
        "{md}"
    );
    let tex = brdfnorm::report::derive_latex(&r, (-6, 24), None);
    assert!(
        tex.contains(&format!("\\tag*{{$\\times$ false at $n = {n}$}}"))
            && tex.contains(&format!("at $n = {n}$ the left side is")),
        "{tex}"
    );
}

fn t_int(f: Integrand, lo: Bound, hi: Bound) -> Expr {
    Expr::Integral { f, lo, hi }
}

fn bp_t_integrand() -> Integrand {
    Integrand::monomial(
        Var::T,
        Closed::int(1),
        &[
            (Atom::HalfOnePlusT, Affine::frac(1, 0, 2)),
            (Atom::T, Affine::constant(1)),
        ],
    )
}

#[test]
fn a_dropped_minus_in_dt_is_rejected_at_the_substitution() {
    let (d, k) = mutate(Lobe::BlinnPhongBrdf, 5, |e| {
        *e = Expr::prod(vec![
            Expr::c(Closed::int(2).mul(&Closed::pi_pow(1))),
            t_int(bp_t_integrand(), Bound::One, Bound::Zero),
        ]);
    });
    assert_eq!(d.steps[k - 1].rule, Rule::Substitution);
    assert_rejected_at(&d, k, "0", "π", "−π");
}

#[test]
fn bounds_not_swapped_are_rejected_at_the_substitution() {
    let (d, k) = mutate(Lobe::BlinnPhongBrdf, 5, |e| {
        *e = Expr::prod(vec![
            Expr::c(Closed::int(-2).mul(&Closed::pi_pow(1))),
            t_int(bp_t_integrand(), Bound::Zero, Bound::One),
        ]);
    });
    assert_rejected_at(&d, k, "0", "π", "−π");
}

#[test]
fn a_wrong_antiderivative_2_over_n_plus_2_is_rejected_at_integration_by_parts() {
    let (d, k) = mutate(Lobe::BlinnPhongBrdf, 7, |e| {
        let c = Closed::int(2).mul(&Closed::ratfunc(brdfnorm::symbolic::RatFunc::new(
            brdfnorm::symbolic::Poly::constant(Rational::from(1)),
            Affine::n().add_const(2).to_poly(),
        )));
        let u = |e: Affine, with_t: bool| {
            let mut atoms = vec![(Atom::HalfOnePlusT, e)];
            if with_t {
                atoms.push((Atom::T, Affine::constant(1)));
            }
            Integrand::monomial(Var::T, Closed::int(1), &atoms)
        };
        let g = Affine::frac(1, 2, 2);
        *e = Expr::prod(vec![
            Expr::c(Closed::int(2).mul(&Closed::pi_pow(1))),
            Expr::minus(
                Expr::Bracket {
                    f: u(g.clone(), true).scale(&c),
                    lo: Bound::Zero,
                    hi: Bound::One,
                },
                Expr::prod(vec![
                    Expr::c(c.clone()),
                    t_int(u(g, false), Bound::Zero, Bound::One),
                ]),
            ),
        ]);
    });
    assert_eq!(d.steps[k - 1].rule, Rule::IntegrationByParts);
    assert_rejected_at(&d, k, "0", "π", "π/2");
}

#[test]
fn n_plus_3_for_n_plus_4_is_rejected_at_the_power_rule() {
    let d = derivation(Lobe::BlinnPhongBrdf).unwrap();
    let text = d.steps[8].expr.to_string();
    assert!(text.contains("4/(n+4)"), "{text}");
    let (d, k) = mutate(Lobe::BlinnPhongBrdf, 9, |e| {
        replace_const(e, &four_over(4), &four_over(3))
    });
    assert!(d.steps[k - 1].expr.to_string().contains("4/(n+3)"));
    assert_eq!(d.steps[k - 1].rule, Rule::PowerRule);
    // At n = 0: 4π(1 − (4/3)(1 − 1/4)) = 0, not E(0) = π.
    assert_rejected_at(&d, k, "0", "π", "0");
}

#[test]
fn n_plus_8_over_8pi_is_rejected_at_the_final_step_with_witness_1() {
    let (d, k) = mutate(Lobe::BlinnPhongBrdf, 13, |e| {
        *e = Expr::Quot(
            Box::new(Expr::c(Closed::affine(&Affine::n().add_const(8)))),
            Box::new(Expr::c(Closed::int(8).mul(&Closed::pi_pow(1)))),
        );
    });
    assert_eq!(d.steps[k - 1].rule, Rule::Reciprocal);
    assert_rejected_at(&d, k, "1", "(15/4 − 15/8·√2)/π", "(9/8)/π");
}

#[test]
fn a_sum_for_the_product_is_rejected_at_the_common_denominator() {
    let (d, k) = mutate(Lobe::BlinnPhongBrdf, 11, |e| {
        if let Expr::Quot(_, den) = e {
            **den = Expr::Sum(vec![
                Expr::c(Closed::affine(&Affine::n().add_const(2))),
                Expr::c(Closed::affine(&Affine::n().add_const(4))),
            ]);
        }
    });
    assert_rejected_at(&d, k, "0", "π", "4π/3");
}

#[test]
fn a_wrong_sign_of_f_prime_in_phong_is_rejected_at_integration_by_parts() {
    let (d, k) = mutate(Lobe::Phong, 4, |e| {
        if let Expr::Sum(v) = e {
            let rest = v.pop().unwrap();
            let Expr::Neg(inner) = rest else {
                panic!("− ∫ f′g")
            };
            v.push(*inner); // + ∫ instead of − ∫
        }
    });
    assert_rejected_at(&d, k, "1", "1/2", "3/2");
}

#[test]
fn an_off_by_one_exponent_is_rejected_where_it_is_written() {
    // Phong's remaining integral with cos^(n+1) in place of cosⁿ.
    let (d, k) = mutate(Lobe::Phong, 4, |e| {
        if let Expr::Sum(v) = e {
            let f = Integrand::monomial(
                Var::Theta,
                Closed::affine(&Affine::n()),
                &[
                    (Atom::Cos, Affine::n().add_const(1)),
                    (Atom::Sin, Affine::constant(1)),
                ],
            );
            v[1] = Expr::Neg(Box::new(t_int(f, Bound::Zero, Bound::HalfPi)));
        }
    });
    assert_rejected_at(&d, k, "1", "1/2", "2/3");
}

fn four_over(k: i64) -> Closed {
    Closed::int(4).mul(&Closed::ratfunc(brdfnorm::symbolic::RatFunc::new(
        brdfnorm::symbolic::Poly::constant(Rational::from(1)),
        Affine::n().add_const(k).to_poly(),
    )))
}

fn replace_const(e: &mut Expr, from: &Closed, to: &Closed) {
    match e {
        Expr::Const(c) if c == from => *c = to.clone(),
        Expr::Sum(v) | Expr::Prod(v) => v.iter_mut().for_each(|x| replace_const(x, from, to)),
        Expr::Quot(a, b) => {
            replace_const(a, from, to);
            replace_const(b, from, to);
        }
        Expr::Neg(a) | Expr::Named(_, a) => replace_const(a, from, to),
        _ => {}
    }
}

/// The index's one-line verdict agrees with the chain's domain: Phong's steps are proved under
/// different conditions (n > −1 for the integrals, n ≠ −1 for F = 1/E), which together say
/// "proved for n > −1" — never "not every step proved symbolically" (a contradiction the lobe
/// page, which says every step was proved, once had with the index).
#[test]
fn the_index_summary_states_the_chains_domain() {
    use brdfnorm::report::derivation_layout::summary;
    let expect = [
        (Lobe::Phong, "proved for $n > -1$"),
        (Lobe::PhongBrdf, "proved for $n > -2$"),
        (Lobe::BlinnPhongBrdf, "proved for $n \\ne -2, -4$"),
        (Lobe::BlinnPhong, "proved for $n \\ne -2$"),
    ];
    for (lobe, text) in expect {
        let r = check(
            &derivation(lobe).unwrap(),
            &CheckConfig::symbolic_only(),
            None,
        );
        assert_eq!(summary(&r).latex(), text, "{lobe}");
    }
    // A chain with a step proved only exactly is not summarized as proved.
    let mut r = check(&derivation(Lobe::Phong).unwrap(), &cfg(), None);
    r.steps[2].strength = Strength::Exact;
    assert_eq!(summary(&r).latex(), "not every step proved symbolically");
}
