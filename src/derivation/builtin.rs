//! The built-in derivations of docs/math.md, performed by the kernel step for step.
//!
//! Each step's expression is computed from the previous one by the rule it names — the kernel
//! differentiates f, integrates g′, evaluates brackets and solves for the integral that
//! reappears — except the one "common denominator" line of the Blinn-Phong chain, which is
//! written out as the source note writes it and is checked like any other step.

use rug::Rational;

use super::fact::{Fact, LobeAngle};
use super::reappearing_integral::solve_linear;
use super::rules::{bracket_factored, canon_expr, integral_factored, integrate_by_parts};
use super::{Derivation, Rule, Step};
use crate::lobe::Lobe;
use crate::symbolic::{
    Affine, Atom, Bound, Canon, Closed, Expr, Integrand, OutOfClass, Sides, Var,
};

fn theta(c: Closed, pows: &[(Atom, Affine)]) -> Integrand {
    Integrand::monomial(Var::Theta, c, pows)
}
fn t(c: Closed, pows: &[(Atom, Affine)]) -> Integrand {
    Integrand::monomial(Var::T, c, pows)
}
fn one() -> Affine {
    Affine::constant(1)
}
fn two_pi() -> Closed {
    Closed::int(2).mul(&Closed::pi_pow(1))
}
fn step(subject: &str, expr: Expr, rule: Rule, facts: Vec<Fact>) -> Step {
    Step {
        subject: subject.into(),
        defines: None,
        expr,
        rule,
        facts,
    }
}

/// The first two steps of every chain: the energy as a hemisphere integral, and in spherical
/// coordinates (the integrand then carries the sin θ of dω).
fn opening(lobe: &Integrand, integrand: &Integrand, angle: LobeAngle) -> Vec<Step> {
    let fact = Fact::Lobe {
        lobe: lobe.clone(),
        angle,
    };
    vec![
        step(
            "E",
            Expr::Hemisphere(lobe.clone()),
            Rule::Definition,
            vec![fact],
        ),
        step(
            "E",
            Expr::Double(integrand.clone()),
            Rule::SphericalCoordinates,
            vec![],
        ),
    ]
}

/// A built-in derivation the kernel could not perform (an internal failure: never expected, since
/// the built-in chains are in the class by construction).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("the built-in derivation of {lobe} failed")]
pub struct BuiltinError {
    /// The lobe.
    pub lobe: Lobe,
    /// The step the kernel could not perform.
    #[source]
    pub source: OutOfClass,
}

/// The built-in derivation of a lobe.
///
/// # Errors
/// [`BuiltinError`] only if the kernel cannot perform a step (never for the built-in chains).
pub fn derivation(lobe: Lobe) -> Result<Derivation, BuiltinError> {
    let steps = match lobe {
        Lobe::Phong => phong(Affine::n()),
        Lobe::PhongBrdf => phong(Affine::n().add_const(1)),
        Lobe::BlinnPhongBrdf => blinn_phong(true),
        Lobe::BlinnPhong => blinn_phong(false),
    }
    .map_err(|source| BuiltinError { lobe, source })?;
    Ok(Derivation { lobe, steps })
}

/// docs/math.md, § Derivation 1: Phong, with lobe cos^w θ (w = n, or n + 1 for the modified
/// Phong BRDF).
fn phong(w: Affine) -> Result<Vec<Step>, OutOfClass> {
    let mut sides = Sides::new();
    let lobe = theta(Closed::int(1), &[(Atom::Cos, w.clone())]);
    let sin = theta(Closed::int(1), &[(Atom::Sin, one())]);
    let integrand = lobe.mul(&sin);
    let i_n = Expr::Integral {
        f: integrand.clone(),
        lo: Bound::Zero,
        hi: Bound::HalfPi,
    };
    let named = Expr::Named("Iₙ".into(), Box::new(i_n.clone()));
    let mut steps = opening(&lobe, &integrand, LobeAngle::Mirror);
    steps.extend([step(
        "E",
        Expr::prod(vec![Expr::c(two_pi()), named.clone()]),
        Rule::AzimuthIntegral,
        vec![Fact::Names {
            name: "Iₙ".into(),
            value: i_n.clone(),
        }],
    )]);
    // Iₙ by parts with f = cos^w θ, g′ = sin θ.
    let (boundary, rest) = integrate_by_parts(&lobe, &sin, &mut sides)?;
    let ibp = Expr::minus(
        Expr::Bracket {
            f: boundary.clone(),
            lo: Bound::Zero,
            hi: Bound::HalfPi,
        },
        integral_factored(&rest, Bound::Zero, Bound::HalfPi),
    );
    let mut first = step(
        "Iₙ",
        ibp,
        Rule::IntegrationByParts,
        vec![Fact::ByParts {
            f: lobe.clone(),
            g_prime: sin.clone(),
            f_prime: lobe.derivative()?,
            g: sin.antiderivative(&mut Sides::new())?,
        }],
    );
    first.defines = Some(i_n.clone());
    steps.push(first);
    // The remaining integral is a constant multiple of Iₙ itself.
    let (c, g) = super::rules::split_constant(&rest);
    let reappears = g == integrand;
    let rest_expr = if reappears {
        Expr::prod(vec![Expr::c(c), named.clone()])
    } else {
        integral_factored(&rest, Bound::Zero, Bound::HalfPi)
    };
    let at_bounds = boundary
        .at(Bound::HalfPi, &mut sides)?
        .sub(&boundary.at(Bound::Zero, &mut sides)?);
    let linear = Expr::minus(Expr::c(at_bounds), rest_expr);
    steps.push(step(
        "Iₙ",
        linear.clone(),
        Rule::EvaluateBrackets,
        // The boundary term is −cos^(w+1) θ: it vanishes at π/2 only for w + 1 > 0, said in
        // the lobe's own exponent (n + 1 or n + 2), never in the kernel's name w.
        vec![Fact::CosVanishes {
            exponent: w.add_const(1),
        }],
    ));
    let solved = solve_linear(&linear, "Iₙ", &mut sides)?;
    steps.push(step(
        "Iₙ",
        canon_expr(&solved),
        Rule::SolveLinear,
        vec![Fact::Reappears {
            name: "Iₙ".into()
        }],
    ));
    let e = Canon::closed(two_pi()).mul(&solved);
    steps.push(step(
        "E",
        canon_expr(&e),
        Rule::SubstituteValue,
        vec![Fact::Substitutes {
            subject: "E".into(),
            value: Expr::prod(vec![Expr::c(two_pi()), named.clone()]),
        }],
    ));
    steps.push(reciprocal(&e)?);
    Ok(steps)
}

fn reciprocal(e: &Canon) -> Result<Step, OutOfClass> {
    let f = Canon::closed(Closed::int(1))
        .div(e)
        .map_err(|_| OutOfClass("E = 0".into()))?;
    let mut s = step("F", canon_expr(&f), Rule::Reciprocal, vec![]);
    s.defines = Some(Expr::Quot(
        Box::new(Expr::c(Closed::int(1))),
        Box::new(canon_expr(e)),
    ));
    Ok(s)
}

/// docs/math.md, § Derivation 2: Blinn-Phong, with (`with_cos`) or without the BRDF's cos θ.
fn blinn_phong(with_cos: bool) -> Result<Vec<Step>, OutOfClass> {
    let mut sides = Sides::new();
    let n = Affine::n();
    let half_n = n.scale(&Rational::from((1, 2)));
    let cos_w: Vec<(Atom, Affine)> = if with_cos {
        vec![(Atom::Cos, one())]
    } else {
        vec![]
    };
    let mut lobe_atoms = vec![(Atom::CosHalf, n.clone())];
    lobe_atoms.extend(cos_w.iter().cloned());
    let lobe = theta(Closed::int(1), &lobe_atoms);
    let sin = theta(Closed::int(1), &[(Atom::Sin, one())]);
    let integrand = lobe.mul(&sin);
    let pi2 = Expr::c(two_pi());
    let mut steps = opening(&lobe, &integrand, LobeAngle::HalfVector);
    steps.extend([step(
        "E",
        Expr::prod(vec![
            pi2.clone(),
            Expr::Integral {
                f: integrand.clone(),
                lo: Bound::Zero,
                hi: Bound::HalfPi,
            },
        ]),
        Rule::AzimuthIntegral,
        vec![],
    )]);
    let halved = integrand.half_angle();
    steps.push(step(
        "E",
        Expr::prod(vec![
            pi2.clone(),
            Expr::Integral {
                f: halved.clone(),
                lo: Bound::Zero,
                hi: Bound::HalfPi,
            },
        ]),
        Rule::HalfAngle,
        vec![Fact::HalfAngleRange],
    ));
    let in_t = halved.substitute_cos()?;
    steps.push(step(
        "E",
        Expr::prod(vec![
            Expr::c(two_pi().neg()),
            Expr::Integral {
                f: in_t.clone(),
                lo: Bound::One,
                hi: Bound::Zero,
            },
        ]),
        Rule::Substitution,
        vec![Fact::Substitution {
            bounds: vec![(Bound::Zero, Bound::One), (Bound::HalfPi, Bound::Zero)],
        }],
    ));
    steps.push(step(
        "E",
        Expr::prod(vec![
            pi2.clone(),
            Expr::Integral {
                f: in_t.clone(),
                lo: Bound::Zero,
                hi: Bound::One,
            },
        ]),
        Rule::SwapBounds,
        vec![],
    ));
    let u = |e: Affine| t(Closed::int(1), &[(Atom::HalfOnePlusT, e)]);
    let g_prime = u(half_n.clone());
    if with_cos {
        // By parts with f = t, g′ = ((1+t)/2)^(n/2).
        let f = t(Closed::int(1), &[(Atom::T, one())]);
        let (boundary, rest) = integrate_by_parts(&f, &g_prime, &mut sides)?;
        let g = g_prime.antiderivative(&mut Sides::new())?;
        let ibp = Expr::minus(
            Expr::Bracket {
                f: boundary.clone(),
                lo: Bound::Zero,
                hi: Bound::One,
            },
            integral_factored(&rest, Bound::Zero, Bound::One),
        );
        steps.push(step(
            "E",
            Expr::prod(vec![pi2.clone(), ibp]),
            Rule::IntegrationByParts,
            vec![Fact::ByParts {
                f: f.clone(),
                g_prime: g_prime.clone(),
                f_prime: f.derivative()?,
                g,
            }],
        ));
        // Take the common constant 4/(n+2) out of the bracket and the integral.
        let (cb, bracket) = bracket_factored(&boundary, Bound::Zero, Bound::One);
        let (_, rest_unit) = super::rules::split_constant(&rest);
        let front = two_pi().mul(&cb);
        let factored = Expr::prod(vec![
            Expr::c(front.clone()),
            Expr::minus(
                bracket.clone(),
                Expr::Integral {
                    f: rest_unit.clone(),
                    lo: Bound::Zero,
                    hi: Bound::One,
                },
            ),
        ]);
        steps.push(step("E", factored, Rule::FactorConstant, vec![]));
        // The remaining integral by the power rule.
        let anti = rest_unit.antiderivative(&mut sides)?;
        let (ca, bracket2) = bracket_factored(&anti, Bound::Zero, Bound::One);
        let powered = Expr::prod(vec![
            Expr::c(front.clone()),
            Expr::minus(
                bracket.clone(),
                Expr::prod(vec![Expr::c(ca.clone()), bracket2]),
            ),
        ]);
        steps.push(step(
            "E",
            powered,
            Rule::PowerRule,
            vec![Fact::PowerRule {
                f: rest_unit.clone(),
                anti: anti.clone(),
            }],
        ));
        // Brackets.
        let b1 = boundary
            .scale(&cb.inv_monomial().expect("unit"))
            .at(Bound::One, &mut sides)?
            .sub(
                &boundary
                    .scale(&cb.inv_monomial().expect("unit"))
                    .at(Bound::Zero, &mut sides)?,
            );
        let anti_unit = anti.scale(&ca.inv_monomial().expect("unit"));
        let b2 = anti_unit
            .at(Bound::One, &mut sides)?
            .sub(&anti_unit.at(Bound::Zero, &mut sides)?);
        let evaluated = Expr::prod(vec![
            Expr::c(front.clone()),
            Expr::minus(Expr::c(b1), Expr::prod(vec![Expr::c(ca), Expr::c(b2)])),
        ]);
        steps.push(step("E", evaluated.clone(), Rule::EvaluateBrackets, vec![]));
        // The source note's common-denominator line, 8π((n+4) − 4 + 2^(−n/2))/((n+2)(n+4)).
        let aff = |k: i64| Expr::c(Closed::affine(&Affine::n().add_const(k)));
        let written = Expr::Quot(
            Box::new(Expr::prod(vec![
                Expr::c(Closed::int(8).mul(&Closed::pi_pow(1))),
                Expr::Sum(vec![
                    aff(4),
                    Expr::c(Closed::int(-4)),
                    Expr::c(Closed::two_pow(&half_n.scale(&Rational::from(-1)))),
                ]),
            ])),
            Box::new(Expr::prod(vec![aff(2), aff(4)])),
        );
        steps.push(step(
            "E",
            written,
            Rule::Simplify,
            vec![Fact::CommonDenominator],
        ));
    } else {
        let anti = g_prime.antiderivative(&mut sides)?;
        let (ca, bracket) = bracket_factored(&anti, Bound::Zero, Bound::One);
        steps.push(step(
            "E",
            Expr::prod(vec![Expr::c(two_pi().mul(&ca)), bracket]),
            Rule::PowerRule,
            vec![Fact::PowerRule {
                f: g_prime.clone(),
                anti: anti.clone(),
            }],
        ));
        let anti_unit = anti.scale(&ca.inv_monomial().expect("unit"));
        let b = anti_unit
            .at(Bound::One, &mut sides)?
            .sub(&anti_unit.at(Bound::Zero, &mut sides)?);
        steps.push(step(
            "E",
            Expr::prod(vec![Expr::c(two_pi().mul(&ca)), Expr::c(b)]),
            Rule::EvaluateBrackets,
            vec![],
        ));
    }
    let e = steps
        .last()
        .expect("steps")
        .expr
        .eval_symbolic(&mut sides)?;
    steps.push(step(
        "E",
        canon_expr(&e),
        Rule::Simplify,
        vec![Fact::CanonicalForm],
    ));
    steps.push(reciprocal(&e)?);
    Ok(steps)
}

/// E(n) as derived, in canonical form (the last E step), for each lobe — computed once.
pub fn derived_energy(lobe: Lobe) -> &'static Canon {
    use std::sync::OnceLock;
    static FORMS: OnceLock<Vec<Canon>> = OnceLock::new();
    let forms = FORMS.get_or_init(|| {
        Lobe::ALL
            .iter()
            .map(|&l| {
                let d = derivation(l).expect("built-in derivations stay in the class");
                d.last("E")
                    .expect("an E step")
                    .eval_symbolic(&mut Sides::new())
                    .expect("in class")
            })
            .collect()
    });
    &forms[Lobe::ALL
        .iter()
        .position(|&l| l == lobe)
        .expect("one of ALL")]
}

/// Route (a) as `verify` uses it: E(n) from the derived closed form, exactly, at integer n. At a
/// pole of the closed form (an exceptional exponent) it is the l'Hôpital limit of the same form
/// ([`crate::symbolic::Closed::limit_exact`]), which brings in ln 2.
///
/// # Errors
/// [`crate::lobe::Error::Diverges`] outside the lobe's domain.
///
/// ```
/// use brdfnorm::derivation::builtin::energy;
/// use brdfnorm::lobe::Lobe;
/// let e = energy::<rug::Rational>(Lobe::BlinnPhongBrdf, -4).unwrap();
/// assert_eq!(e.to_string(), "π·(−4 + 8·ln 2)");
/// ```
pub fn energy<R: crate::exact::Rat>(
    lobe: Lobe,
    n: i64,
) -> crate::lobe::Result<crate::lobe::Energy<R>> {
    use crate::exact::{QSqrt2, WithLn2};
    lobe.check_exact(n)?;
    let form = derived_energy(lobe)
        .as_closed()
        .expect("E is a sum of π·2^(an+b) terms");
    let over_pi: WithLn2<Rational> = match form.eval_exact(n) {
        Ok(mut by_pi) => WithLn2::algebraic(by_pi.remove(&1).unwrap_or_else(QSqrt2::zero)),
        Err(_) => form
            .limit_exact(n)
            .ok()
            .and_then(|mut m| m.remove(&1))
            .expect("the derived forms have removable singularities only"),
    };
    Ok(crate::lobe::Energy {
        over_pi: over_pi.convert(),
    })
}
