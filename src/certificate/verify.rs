//! Re-deriving each step: the value of every integral from an antiderivative the checker
//! differentiates, every bracket by evaluation at its bounds, the two sides compared as exact
//! functions of n, and the claimed domain held against the conditions found on the way.

use std::str::FromStr;

use num_traits::{Signed, Zero};

use super::CertificateError;
use super::algebra::{Basis, ExpPoly, Poly, Q, Value, half, q};
use super::format::{self, Node, Proof};
use super::integrand::{Affine, Base, Integrand, Of, Point};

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
        if t.pi.unsigned_abs() > 1_000_000 {
            return fail(
                "a constant",
                format!("π^{} is beyond the checker's range", t.pi),
            );
        }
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

/// a + b·w for w = v, cos(kv) or sin(kv), from a factor's or a map's fields.
fn base(of: &str, a: &str, b: &str, k: &str) -> Result<Base> {
    let of = match of {
        "v" => Of::V,
        "cos" => Of::Cos,
        "sin" => Of::Sin,
        other => return fail("an integrand", format!("unknown base kind {other:?}")),
    };
    let (a, bb) = (rational(a)?, rational(b)?);
    let k = if of == Of::V { q(1) } else { rational(k)? };
    if bb.is_zero() || k.is_zero() {
        return fail("an integrand", "a base with b = 0 or k = 0");
    }
    Ok(Base::new(of, a, bb, k))
}

fn integrand(f: &format::Integrand) -> Result<Integrand> {
    let mut out = Vec::new();
    for m in f {
        let mut pow = Integrand(vec![(constant(&m.c)?, Default::default())]);
        for x in &m.factors {
            let e = Affine::new(rational(&x.e[0])?, rational(&x.e[1])?);
            pow = pow.mul(&Integrand::power(base(&x.of, &x.a, &x.b, &x.k)?, e));
        }
        out.extend(pow.0);
    }
    Ok(Integrand(out))
}

fn point(s: &str) -> Result<Point> {
    Point::parse(s).map_or_else(
        || fail("a bound", format!("{s:?} is not a, a+b·√2 or r·π")),
        Ok,
    )
}

/// What a side's evaluation needs of n: exponents that must be positive.
#[derive(Default)]
pub(super) struct Conditions {
    positive: Vec<Affine>,
    /// Denominators written in the sides: where one vanishes that side is undefined and the step
    /// claims nothing.
    written: Vec<ExpPoly>,
    /// The facts checked, for the report.
    pub facts: usize,
}

fn two_pi() -> Value {
    let (b, _) = Basis::new(1, Q::zero(), Q::zero());
    Value::of(ExpPoly::term(b, Poly::constant(q(2))))
}

fn sin_theta() -> Integrand {
    Integrand::power(
        Base::new(Of::Sin, Q::zero(), q(1), q(1)),
        Affine::constant(q(1)),
    )
}

fn quarter_turn() -> [Point; 2] {
    [Point::Angle(Q::zero()), Point::Angle(half())]
}

pub(super) fn eval(node: &Node, cx: &mut Conditions) -> Result<Value> {
    Ok(match node {
        Node::Constant { value } => constant(value)?,
        Node::Sum { terms } => terms
            .iter()
            .try_fold(Value::rational(Q::zero()), |acc, t| {
                Ok(acc.add(&eval(t, cx)?))
            })?,
        Node::Product { factors } => factors
            .iter()
            .try_fold(Value::rational(q(1)), |acc, t| Ok(acc.mul(&eval(t, cx)?)))?,
        Node::Quotient { num, den } => {
            let d = eval(den, cx)?;
            cx.written.push(d.num.clone());
            eval(num, cx)?.div(&d)
        }
        Node::Negation { of } => eval(of, cx)?.neg(),
        Node::Named { value, .. } => eval(value, cx)?,
        Node::Integral {
            var,
            f,
            lo,
            hi,
            proof,
        } => {
            let fact = format!("∫_{lo}^{hi} … d{var}");
            integral(&integrand(f)?, &[point(lo)?, point(hi)?], proof, &fact, cx)?
        }
        Node::Bracket { var, f, lo, hi } => {
            cx.facts += 1;
            let fact = format!("the bracket [·]_{lo}^{hi} in {var}");
            difference(&integrand(f)?, &[point(lo)?, point(hi)?], &fact, cx)?
        }
        Node::Hemisphere { lobe, proof } => {
            let f = integrand(lobe)?.mul(&sin_theta());
            let fact = "the hemisphere's ∫_0^{π/2} … dθ";
            two_pi().mul(&integral(&f, &quarter_turn(), proof, fact, cx)?)
        }
        Node::Double { f, proof } => {
            let fact = "the double integral's ∫_0^{π/2} … dθ";
            two_pi().mul(&integral(&integrand(f)?, &quarter_turn(), proof, fact, cx)?)
        }
    })
}

/// F(hi) − F(lo), with the conditions the evaluation at the bounds needs.
fn difference(f: &Integrand, b: &[Point; 2], fact: &str, cx: &mut Conditions) -> Result<Value> {
    let mut at = |p: &Point| f.at(p, &mut cx.positive).or_else(|r| fail(fact, r));
    Ok(at(&b[1])?.add(&at(&b[0])?.neg()))
}

/// ∫ f between the bounds, by its proof. An antiderivative F is accepted when F′ = f in the
/// normal form, with every base raised to a power that is not a natural number > 0 inside (so
/// that the normal form's rewrites hold and F is differentiable there); the value F(hi) − F(lo)
/// needs F continuous at the bounds, which [`Integrand::at`] makes a condition on n.
fn integral(
    f: &Integrand,
    b: &[Point; 2],
    proof: &Proof,
    fact: &str,
    cx: &mut Conditions,
) -> Result<Value> {
    cx.facts += 1;
    f.positive_between(&b[0], &b[1])
        .or_else(|r| fail(fact, r))?;
    match proof {
        Proof::Antiderivative { antiderivative } => {
            let a = integrand(antiderivative)?;
            a.positive_between(&b[0], &b[1])
                .or_else(|r| fail(fact, r))?;
            if !a.derivative().same(f) {
                return fail(fact, "the antiderivative's derivative is not the integrand");
            }
            difference(&a, b, fact, cx)
        }
        Proof::Substitution {
            map,
            var,
            g,
            z_lo,
            z_hi,
            then,
        } => {
            let u = base(&map.of, &map.a, &map.b, &map.k)?;
            if !u.monotone_between(&b[0], &b[1]) {
                return fail(
                    fact,
                    "the substitution's map is not monotone on the interval",
                );
            }
            let g = integrand(g)?;
            let back = g.pulled_back(&u).or_else(|r| fail(fact, r))?;
            if !back.same(f) {
                return fail(fact, format!("f is not g(u)·u′ for the map u = {u}"));
            }
            let z = [point(z_lo)?, point(z_hi)?];
            for (p, w) in b.iter().zip(&z) {
                if u.image(p).as_ref() != Some(w) {
                    return fail(fact, format!("u maps the bound {p} elsewhere than {w}"));
                }
            }
            integral(&g, &z, then, &format!("∫_{z_lo}^{z_hi} … d{var}"), cx)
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
    // A denominator the value of an integral brought (a power rule's s + 1) is a polynomial in
    // n; where it vanishes the integral may well be defined, so the claim must exclude its zeros.
    for d in dens.iter().filter(|d| !cx.written.contains(d)) {
        let fact = "a denominator";
        let mut p = match d.0.iter().next() {
            Some((b, p)) if d.0.len() == 1 && *b == Basis::one() => p.clone(),
            _ => return fail(fact, "a denominator that is not a polynomial in n"),
        };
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
