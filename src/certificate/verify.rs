//! Re-deriving each step: the value of every integral from an antiderivative the checker
//! differentiates, every bracket by evaluation at its bounds, the two sides compared as exact
//! functions of n, and the claimed domain held against the conditions found on the way.

use std::str::FromStr;

use num_traits::{Signed, Zero};

use super::CertificateError;
use super::algebra::{Basis, ExpPoly, Poly, Q, Value, q, vanishes_at, zero_bound};
use super::format::{self, Node, Proof};
use super::integrand::{Affine, Atom, Integrand};

type Result<T> = std::result::Result<T, Fail>;

/// A fact that failed, before the step number is attached.
pub(super) struct Fail {
    fact: String,
    reason: String,
}

fn fail<T>(fact: impl Into<String>, reason: impl Into<String>) -> Result<T> {
    Err(Fail {
        fact: fact.into(),
        reason: reason.into(),
    })
}

fn rational(s: &str) -> Result<Q> {
    Q::from_str(s.trim()).or_else(|_| fail("a number", format!("{s:?} is not a rational")))
}

fn poly(c: &[String]) -> Result<Poly> {
    Ok(Poly(c.iter().map(|x| rational(x)).collect::<Result<_>>()?).add(&Poly::default()))
}

fn constant(c: &format::Constant) -> Result<Value> {
    let mut acc = Value::rational(Q::zero());
    for t in c {
        let (basis, k) = Basis::new(t.pi, rational(&t.two[0])?, rational(&t.two[1])?);
        let num = Value::of(ExpPoly::term(basis, poly(&t.num)?.scale(&k)));
        let v = if t.den.is_empty() {
            num
        } else {
            let den = poly(&t.den)?;
            if den.is_zero() {
                return fail("a constant", "a zero denominator");
            }
            num.div(&Value::of(ExpPoly::poly(den)))
        };
        acc = acc.add(&v);
    }
    Ok(acc)
}

fn integrand(f: &format::Integrand, var: &str) -> Result<Integrand> {
    let mut out = Vec::new();
    for m in f {
        let mut pow = super::integrand::Powers::new();
        for (a, e) in &m.pow {
            let atom = Atom::parse(a).ok_or_else(|| Fail {
                fact: "an integrand".into(),
                reason: format!("unknown atom {a:?}"),
            })?;
            if atom.var() != var {
                return fail("an integrand", format!("{a} in an integrand in {var}"));
            }
            pow.insert(
                atom,
                Affine {
                    a: rational(&e[0])?,
                    b: rational(&e[1])?,
                },
            );
        }
        out.push((constant(&m.c)?, pow));
    }
    Ok(Integrand(out))
}

/// What a side's evaluation needs of n: exponents that must be positive.
#[derive(Default)]
pub(super) struct Conditions {
    positive: Vec<Affine>,
    /// The facts checked, for the report.
    pub facts: usize,
}

fn two_pi() -> Value {
    let (b, _) = Basis::new(1, Q::zero(), Q::zero());
    Value::of(ExpPoly::term(b, Poly::constant(q(2))))
}

fn sin_theta() -> Integrand {
    let mut p = super::integrand::Powers::new();
    p.insert(Atom::Sin, Affine::constant(q(1)));
    Integrand(vec![(Value::rational(q(1)), p)])
}

pub(super) fn eval(node: &Node, cx: &mut Conditions) -> Result<Value> {
    Ok(match node {
        Node::Constant { value } => constant(value)?,
        Node::Sum { terms } => {
            let mut acc = Value::rational(Q::zero());
            for t in terms {
                acc = acc.add(&eval(t, cx)?);
            }
            acc
        }
        Node::Product { factors } => {
            let mut acc = Value::rational(q(1));
            for t in factors {
                acc = acc.mul(&eval(t, cx)?);
            }
            acc
        }
        Node::Quotient { num, den } => eval(num, cx)?.div(&eval(den, cx)?),
        Node::Negation { of } => eval(of, cx)?.neg(),
        Node::Named { value, .. } => eval(value, cx)?,
        Node::Integral {
            var,
            f,
            lo,
            hi,
            proof,
        } => {
            let f = integrand(f, var)?;
            integral(&f, var, lo, hi, proof, cx)?
        }
        Node::Bracket { var, f, lo, hi } => {
            let f = integrand(f, var)?;
            cx.facts += 1;
            difference(
                &f,
                lo,
                hi,
                &format!("the bracket [·]_{lo}^{hi} in {var}"),
                cx,
            )?
        }
        Node::Hemisphere { lobe, proof } => {
            let f = integrand(lobe, "θ")?;
            let with_sin = f.mul(&sin_theta());
            two_pi().mul(&integral(&with_sin, "θ", "0", "π/2", proof, cx)?)
        }
        Node::Double { f, proof } => {
            let f = integrand(f, "θ")?;
            two_pi().mul(&integral(&f, "θ", "0", "π/2", proof, cx)?)
        }
    })
}

/// F(hi) − F(lo), with the conditions the evaluation at the bounds needs.
fn difference(f: &Integrand, lo: &str, hi: &str, fact: &str, cx: &mut Conditions) -> Result<Value> {
    let mut at = |b: &str| f.at(b, &mut cx.positive).or_else(|r| fail(fact, r));
    Ok(at(hi)?.add(&at(lo)?.neg()))
}

/// cos at a bound of θ, as a bound of t.
fn cos_of(b: &str) -> Option<&'static str> {
    match b {
        "0" => Some("1"),
        "π/2" => Some("0"),
        _ => None,
    }
}

fn integral(
    f: &Integrand,
    var: &str,
    lo: &str,
    hi: &str,
    proof: &Proof,
    cx: &mut Conditions,
) -> Result<Value> {
    cx.facts += 1;
    let fact = format!("∫_{lo}^{hi} … d{var}");
    if !f.in_var(var) {
        return fail(
            fact,
            format!("the integrand is not a function of {var} alone"),
        );
    }
    let bounds_ok = match var {
        "t" => ["0", "1"].contains(&lo) && ["0", "1"].contains(&hi),
        "θ" => ["0", "π/2"].contains(&lo) && ["0", "π/2"].contains(&hi),
        _ => false,
    };
    if !bounds_ok {
        return fail(
            fact,
            format!("bounds {lo}, {hi} in {var} are outside the class"),
        );
    }
    if !f.integrable([lo, hi], &mut cx.positive) {
        return fail(fact, "the integrand is not integrable at a bound");
    }
    match proof {
        Proof::Antiderivative { antiderivative } => {
            if var != "t" {
                return fail(fact, "an antiderivative is checked in t only");
            }
            let a = integrand(antiderivative, "t")?;
            let d = a.derivative_t().or_else(|r| fail(&fact, r))?;
            if !d.same(f) {
                return fail(fact, "the antiderivative's derivative is not the integrand");
            }
            difference(&a, lo, hi, &fact, cx)
        }
        Proof::CosSubstitution {
            g,
            t_lo,
            t_hi,
            then,
        } => {
            if var != "θ" {
                return fail(fact, "t = cos θ needs an integral in θ");
            }
            let g = integrand(g, "t")?;
            let back = g.pulled_back().or_else(|r| fail(&fact, r))?;
            if !back.same(f) {
                return fail(fact, "f(θ) is not g(cos θ)·(−sin θ)");
            }
            let (Some(a), Some(b)) = (cos_of(lo), cos_of(hi)) else {
                return fail(fact, "a bound whose cosine is not 0 or 1");
            };
            if (a, b) != (t_lo.as_str(), t_hi.as_str()) {
                return fail(
                    fact,
                    format!("cos maps the bounds {lo}, {hi} to {a}, {b}, not {t_lo}, {t_hi}"),
                );
            }
            integral(&g, "t", a, b, then, cx)
        }
    }
}

/// The claimed domain, read.
struct Claim {
    lower: Option<Q>,
    excluded: Vec<Q>,
}

/// Holds the claim against what the sides need: every positivity condition a·n + b > 0 must
/// follow from n > L, and every zero of every denominator factor must be excluded or ≤ L.
fn domain_covers(claim: &Claim, cx: &Conditions, dens: &[ExpPoly]) -> Result<()> {
    for e in &cx.positive {
        let fact = "a convergence condition";
        if e.a.is_zero() {
            if !e.b.is_positive() {
                return fail(fact, format!("{} > 0 is false", e.b));
            }
            continue;
        }
        let root = -&e.b / &e.a;
        match &claim.lower {
            Some(l) if e.a.is_positive() && *l >= root => {}
            _ => {
                return fail(
                    fact,
                    format!(
                        "{}·n + {} > 0 needs n {} {root}, which the claimed domain does not imply",
                        e.a,
                        e.b,
                        if e.a.is_positive() { ">" } else { "<" }
                    ),
                );
            }
        }
    }
    for d in dens {
        let fact = "a denominator";
        if d.0.len() == 1 {
            let (_, p) = d.0.iter().next().expect("one term");
            let mut p = p.clone();
            for x in &claim.excluded {
                while let Some(r) = p.deflate(x) {
                    p = r;
                }
            }
            match p.degree() {
                0 => {}
                1 => {
                    let root = -&p.0[0] / &p.0[1];
                    if claim.lower.as_ref().is_none_or(|l| root > *l) {
                        return fail(
                            fact,
                            format!("it vanishes at n = {root}, which the claim does not exclude"),
                        );
                    }
                }
                _ => {
                    return fail(
                        fact,
                        "a factor of degree ≥ 2 whose zeros the claim does not name",
                    );
                }
            }
        } else {
            let bound = zero_bound(d);
            let found = claim.excluded.iter().filter(|x| vanishes_at(d, x)).count();
            if d.is_zero() || bound.is_none_or(|b| found < b) {
                return fail(
                    fact,
                    format!(
                        "it may vanish beyond the {found} excluded exponents where it does (at most {} zeros)",
                        bound.map_or("unknown".into(), |b| b.to_string())
                    ),
                );
            }
        }
    }
    Ok(())
}

/// Checks one step: both sides re-derived, compared, and the claimed domain justified.
pub(super) fn step(s: &format::Step) -> std::result::Result<usize, CertificateError> {
    let at = |f: Fail| CertificateError::Rejected {
        step: s.step,
        fact: f.fact,
        reason: f.reason,
    };
    let mut cx = Conditions::default();
    let lhs = eval(&s.lhs, &mut cx).map_err(at)?;
    let rhs = eval(&s.rhs, &mut cx).map_err(at)?;
    let claim = Claim {
        lower: s
            .domain
            .lower_bound
            .as_deref()
            .map(rational)
            .transpose()
            .map_err(at)?,
        excluded: s
            .domain
            .excluded
            .iter()
            .map(|x| rational(x))
            .collect::<Result<_>>()
            .map_err(at)?,
    };
    if !lhs.same(&rhs) {
        return Err(at(Fail {
            fact: "the two sides".into(),
            reason: "they differ as functions of n".into(),
        }));
    }
    let mut dens = lhs.den.clone();
    dens.extend(rhs.den.iter().cloned());
    domain_covers(&claim, &cx, &dens).map_err(at)?;
    Ok(cx.facts)
}
