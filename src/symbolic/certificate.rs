//! Writing what the kernel's evaluation of an expression used as a certificate node
//! ([`crate::certificate::format`]): constants as polynomials and powers, each integral of the
//! built-in class with the antiderivative (after t = cos θ for an integral in θ) that gives its
//! value, each integral in any variable with the antiderivative its reduction to power integrals
//! found, each bracket as written. The checker in [`crate::certificate`] re-verifies it without
//! this module.

use rug::Rational;

use super::affine::Affine;
use super::constant::Closed;
use super::expr::Expr;
use super::ratfunc::RatFunc;
use super::side::Sides;
use super::substitution::{At, Base, Form, Reduced};
use super::term::{Atom, Bound, Integrand, OutOfClass, Var};
use crate::certificate::format::{self, Node, Proof};

fn num(r: &Rational) -> String {
    r.to_string()
}

fn constant(c: &Closed) -> format::Constant {
    c.terms()
        .map(|(b, r)| format::Term {
            num: r.num().coeffs().iter().map(num).collect(),
            den: if r.den().coeffs() == [Rational::from(1)] {
                Vec::new()
            } else {
                r.den().coeffs().iter().map(num).collect()
            },
            pi: i64::from(b.pi),
            two: [num(&b.two_a), num(&b.two_b)],
        })
        .collect()
}

fn base(of: &str, a: &Rational, b: &Rational, k: &Rational) -> format::Base {
    format::Base {
        of: of.into(),
        a: num(a),
        b: num(b),
        k: num(k),
    }
}

/// The kernel's atoms as bases: t, (1+t)/2, cos θ, sin θ, (1+cos θ)/2, cos(θ/2).
fn atom(a: Atom) -> format::Base {
    let (one, half) = (Rational::from(1), Rational::from((1, 2)));
    let zero = Rational::new();
    match a {
        Atom::T => base("v", &zero, &one, &one),
        Atom::HalfOnePlusT => base("v", &half, &half, &one),
        Atom::Cos => base("cos", &zero, &one, &one),
        Atom::Sin => base("sin", &zero, &one, &one),
        Atom::HalfOnePlusCos => base("cos", &half, &half, &one),
        Atom::CosHalf => base("cos", &zero, &one, &half),
    }
}

fn factor(base: format::Base, e: &Affine) -> format::Factor {
    format::Factor {
        of: base.of,
        a: base.a,
        b: base.b,
        k: base.k,
        e: [num(&e.a), num(&e.b)],
    }
}

fn integrand(f: &Integrand) -> format::Integrand {
    f.terms()
        .map(|(p, c)| format::Monomial {
            c: constant(c),
            factors: p.iter().map(|(a, e)| factor(atom(*a), e)).collect(),
        })
        .collect()
}

/// A base of an integrand in any variable.
fn form_base(b: &Base) -> format::Base {
    match b {
        Base::Lin(a, bb) => base("v", a, bb, &Rational::from(1)),
        Base::Cos(a, bb, k) => base("cos", a, bb, k),
        Base::Sin(a, bb, k) => base("sin", a, bb, k),
    }
}

fn form(f: &Form) -> format::Integrand {
    f.terms()
        .map(|(p, c)| format::Monomial {
            c: constant(c),
            factors: p.iter().map(|(b, e)| factor(form_base(b), e)).collect(),
        })
        .collect()
}

/// A point: `r·π` for an angle, `a` or `a+b·√2` otherwise.
fn point(p: &At) -> String {
    match p {
        At::Angle(r) if r.is_zero() => "0".into(),
        At::Angle(r) => format!("{r}·π"),
        At::Plain(w) if w.b().is_zero() => num(w.a()),
        At::Plain(w) => format!("{}+{}·√2", w.a(), w.b()),
    }
}

/// An antiderivative of a reduced integral: Σ c·z(v)^(s+1)/(s+1) over the parts that carry
/// their term (one piece of each; see [`super::substitution::PowerPart::anti`]).
fn reduced_antiderivative(r: &Reduced) -> Result<format::Integrand, OutOfClass> {
    let mut out = Vec::new();
    for p in &r.parts {
        let Some((c, z)) = &p.anti else { continue };
        let s1 = p.s.add_const(1);
        out.push(format::Monomial {
            c: constant(&c.mul(&recip(&s1)?)),
            factors: vec![factor(form_base(z), &s1)],
        });
    }
    Ok(out)
}

fn var(v: Var) -> &'static str {
    match v {
        Var::T => "t",
        Var::Theta => "θ",
        Var::Phi => "φ",
    }
}

fn bound(b: Bound) -> &'static str {
    match b {
        Bound::HalfPi => "1/2·π",
        Bound::TwoPi => "2·π",
        other => other.text(),
    }
}

fn recip(e: &Affine) -> Result<Closed, OutOfClass> {
    RatFunc::constant(Rational::from(1))
        .checked_div(&RatFunc::poly(e.to_poly()))
        .map(Closed::ratfunc)
        .ok_or_else(|| OutOfClass("division by 0 in the power rule".into()))
}

/// An antiderivative in t of every monomial of the class: the power rule for tᵉ and ((1+t)/2)ᵉ,
/// and for tᵏ·((1+t)/2)ᵉ (k natural) the expansion t = 2u − 1, u = (1+t)/2:
/// Σⱼ C(k,j)·2ʲ·(−1)^(k−j)·2·u^(e+j+1)/(e+j+1).
fn antiderivative_t(f: &Integrand) -> Result<Integrand, OutOfClass> {
    let mut out = Integrand::zero(Var::T);
    for (p, c) in f.terms() {
        let e1 = p.get(&Atom::T);
        let e3 = p.get(&Atom::HalfOnePlusT);
        if p.keys().any(|a| !matches!(a, Atom::T | Atom::HalfOnePlusT)) {
            return Err(OutOfClass("a θ atom in an integrand in t".into()));
        }
        let term = match (e1, e3) {
            // One atom or none: the kernel's power rule (a constant integrates to c·t).
            (_, None) | (None, _) => Integrand::monomial(
                Var::T,
                c.clone(),
                &p.iter().map(|(a, e)| (*a, e.clone())).collect::<Vec<_>>(),
            )
            .antiderivative(&mut Sides::new())?,
            (Some(k), Some(e)) => {
                let k = k
                    .as_constant()
                    .filter(|k| *k.denom() == 1 && k.cmp0().is_ge())
                    .and_then(|k| k.numer().to_u32())
                    .ok_or_else(|| OutOfClass("tᵉ·((1+t)/2)ᵉ′ with e not natural".into()))?;
                let mut acc = Integrand::zero(Var::T);
                let mut binom = Rational::from(1);
                for j in 0..=k {
                    let s1 = e.add_const(i64::from(j) + 1);
                    let sign = if (k - j) % 2 == 0 { 1 } else { -1 };
                    let coef = Rational::from(&binom * sign) * (Rational::from(1) << (j + 1));
                    let cj = c.mul(&Closed::rational(coef)).mul(&recip(&s1)?);
                    acc = acc.add(&Integrand::monomial(
                        Var::T,
                        cj,
                        &[(Atom::HalfOnePlusT, s1)],
                    ));
                    binom = binom * Rational::from(k - j) / Rational::from(j + 1);
                }
                acc
            }
        };
        out = out.add(&term);
    }
    Ok(out)
}

/// cos at a bound of θ.
fn cos_bound(b: Bound) -> Result<&'static str, OutOfClass> {
    match b {
        Bound::Zero => Ok("1"),
        Bound::HalfPi => Ok("0"),
        other => Err(OutOfClass(format!(
            "cos {} is not a bound in t",
            other.text()
        ))),
    }
}

/// The proof of ∫_lo^hi f d(var) between bounds of the class.
fn proof(f: &Integrand, lo: Bound, hi: Bound) -> Result<Proof, OutOfClass> {
    match f.var() {
        Var::T => Ok(Proof::Antiderivative {
            antiderivative: integrand(&antiderivative_t(f)?),
        }),
        Var::Theta => {
            // f dθ = −h dt with h = substitute_cos(f), so g = −h.
            let g = f.substitute_cos()?.neg();
            Ok(Proof::Substitution {
                map: atom(Atom::Cos),
                var: "t".into(),
                g: integrand(&g),
                z_lo: cos_bound(lo)?.into(),
                z_hi: cos_bound(hi)?.into(),
                then: Box::new(Proof::Antiderivative {
                    antiderivative: integrand(&antiderivative_t(&g)?),
                }),
            })
        }
        Var::Phi => Err(OutOfClass(
            "an integral in φ alone is not carried by the certificate".into(),
        )),
    }
}

/// The certificate node of an expression, with a proof for each integral.
///
/// # Errors
/// [`OutOfClass`] for what the certificate does not carry: integrals in φ alone, and power
/// integrals ∫ z⁻¹ dz (a logarithm).
///
/// ```
/// use brdfnorm::symbolic::{Affine, Atom, Bound, Closed, Expr, Integrand, Var};
/// use brdfnorm::symbolic::certificate::node;
/// let pows = [(Atom::Cos, Affine::n()), (Atom::Sin, Affine::constant(1))];
/// let f = Integrand::monomial(Var::Theta, Closed::int(1), &pows);
/// let n = node(&Expr::Integral { f, lo: Bound::Zero, hi: Bound::HalfPi }).unwrap();
/// let json = serde_json::to_string(&n).unwrap();
/// assert!(json.contains("substitution") && json.contains("antiderivative"), "{json}");
/// ```
pub fn node(e: &Expr) -> Result<Node, OutOfClass> {
    let all = |v: &[Expr]| v.iter().map(node).collect::<Result<Vec<_>, _>>();
    Ok(match e {
        Expr::Const(c) => Node::Constant { value: constant(c) },
        Expr::Sum(v) => Node::Sum { terms: all(v)? },
        Expr::Prod(v) => Node::Product { factors: all(v)? },
        Expr::Quot(a, b) => Node::Quotient {
            num: Box::new(node(a)?),
            den: Box::new(node(b)?),
        },
        Expr::Neg(a) => Node::Negation {
            of: Box::new(node(a)?),
        },
        Expr::Named(n, v) => Node::Named {
            name: n.clone(),
            value: Box::new(node(v)?),
        },
        Expr::Integral { f, lo, hi } => Node::Integral {
            var: var(f.var()).into(),
            f: integrand(f),
            lo: bound(*lo).into(),
            hi: bound(*hi).into(),
            proof: proof(f, *lo, *hi)?,
        },
        Expr::Bracket { f, lo, hi } => Node::Bracket {
            var: var(f.var()).into(),
            f: integrand(f),
            lo: bound(*lo).into(),
            hi: bound(*hi).into(),
        },
        Expr::Double(f) => Node::Double {
            f: integrand(f),
            proof: proof(f, Bound::Zero, Bound::HalfPi)?,
        },
        Expr::Hemisphere(f) => {
            let sin = Integrand::monomial(
                Var::Theta,
                Closed::int(1),
                &[(Atom::Sin, Affine::constant(1))],
            );
            Node::Hemisphere {
                lobe: integrand(f),
                proof: proof(&f.mul(&sin), Bound::Zero, Bound::HalfPi)?,
            }
        }
        Expr::Reduced(r) => Node::Integral {
            var: r.var.clone(),
            f: form(&r.form),
            lo: point(&r.ends.0),
            hi: point(&r.ends.1),
            proof: Proof::Antiderivative {
                antiderivative: reduced_antiderivative(r)?,
            },
        },
        Expr::Evaluated(b) => Node::Bracket {
            var: b.var.clone(),
            f: form(&b.form),
            lo: point(&b.lo),
            hi: point(&b.hi),
        },
    })
}
