//! Expressions of a derivation: constants, sums, products, quotients, integrals and brackets, with
//! three evaluations — symbolic (a [`Canon`] and its side conditions), exact at an integer n (the
//! integrals by direct integration, [`crate::exact::HalfPoly`]), and numeric at a real n (the
//! integrals by tanh–sinh quadrature in their own variable).

use std::collections::BTreeMap;
use std::fmt;

use rug::float::Constant;
use rug::ops::Pow;
use rug::{Float, Rational};

use super::affine::Affine;
use super::constant::{Canon, Closed};
use super::side::Sides;
use super::substitution::{At, Evaluated, PowerPart, Reduced, Surd, power_integral};
use super::term::{Atom, Bound, Integrand, OutOfClass, Var};
use crate::exact::{HalfPoly, Point, QSqrt2, WithLn2};
use crate::numeric::quadrature::tanh_sinh;

/// An expression of a derivation chain.
#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    /// A constant in n.
    Const(Closed),
    /// A sum.
    Sum(Vec<Expr>),
    /// A product.
    Prod(Vec<Expr>),
    /// A quotient.
    Quot(Box<Expr>, Box<Expr>),
    /// −e.
    Neg(Box<Expr>),
    /// ∫_lo^hi f d(var).
    Integral {
        /// The integrand; its variable is the integration variable.
        f: Integrand,
        /// Lower bound.
        lo: Bound,
        /// Upper bound.
        hi: Bound,
    },
    /// ∫₀^{2π} ∫₀^{π/2} f dθ dφ (f includes the sin θ of dω).
    Double(Integrand),
    /// ∫_Ω f dω over the upper hemisphere.
    Hemisphere(Integrand),
    /// \[f\]_lo^hi.
    Bracket {
        /// The function in brackets.
        f: Integrand,
        /// Lower bound.
        lo: Bound,
        /// Upper bound.
        hi: Bound,
    },
    /// A named value (e.g. Iₙ): shown by name, evaluated as the inner expression.
    Named(String, Box<Expr>),
    /// ∫ in any variable, reduced by substitution to power integrals ([`super::substitution`]).
    Reduced(Box<Reduced>),
    /// \[F\]_a^b in any variable.
    Evaluated(Box<Evaluated>),
}

/// Why an exact or numeric evaluation does not apply at this n.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum NotApplicable {
    /// A division by zero at this n.
    #[error("divides by zero at n = {0}")]
    DivisionByZero(String),
    /// An integral that diverges at this n.
    #[error("diverges at n = {0}")]
    Diverges(String),
    /// Outside what the evaluation models.
    #[error("{0}")]
    Outside(String),
}

/// Exact values Σ c·π^p·(ln 2)^k with c ∈ Q(√2): a ring, enough for every step at integer n.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct ExactVal {
    terms: BTreeMap<(i32, u32), QSqrt2<Rational>>,
}

impl ExactVal {
    fn from_parts(pi: i32, v: &WithLn2<Rational>) -> Self {
        let mut e = ExactVal::default();
        e.push((pi, 0), v.alg().clone());
        e.push((pi, 1), v.ln2_part().clone());
        e
    }
    fn push(&mut self, k: (i32, u32), v: QSqrt2<Rational>) {
        let s = match self.terms.remove(&k) {
            Some(o) => o.add(&v),
            None => v,
        };
        if !s.is_zero() {
            self.terms.insert(k, s);
        }
    }
    fn from_closed(c: &Closed, n: i64) -> Result<Self, NotApplicable> {
        if !c.in_qsqrt2_at(n) {
            return Err(NotApplicable::Outside(format!(
                "at n = {n} a power of 2 in {c} is not in Q(√2)"
            )));
        }
        let m = c
            .eval_exact(n)
            .map_err(|_| NotApplicable::DivisionByZero(n.to_string()))?;
        let mut e = ExactVal::default();
        for (pi, v) in m {
            e.push((pi, 0), v);
        }
        Ok(e)
    }
    fn add(&self, o: &ExactVal) -> ExactVal {
        let mut e = self.clone();
        for (k, v) in &o.terms {
            e.push(*k, v.clone());
        }
        e
    }
    fn neg(&self) -> ExactVal {
        ExactVal {
            terms: self.terms.iter().map(|(k, v)| (*k, v.neg())).collect(),
        }
    }
    fn mul(&self, o: &ExactVal) -> ExactVal {
        let mut e = ExactVal::default();
        for ((p1, l1), v1) in &self.terms {
            for ((p2, l2), v2) in &o.terms {
                e.push((p1 + p2, l1 + l2), v1.mul(v2));
            }
        }
        e
    }
    fn div(&self, o: &ExactVal, n: i64) -> Result<ExactVal, NotApplicable> {
        if o.terms.is_empty() {
            return Err(NotApplicable::DivisionByZero(n.to_string()));
        }
        if o.terms.len() != 1 {
            return Err(NotApplicable::Outside(format!(
                "at n = {n} the divisor {o} is a sum with a ln 2 term"
            )));
        }
        let ((p, l), v) = o.terms.iter().next().expect("one term");
        if *l != 0 {
            return Err(NotApplicable::Outside(format!(
                "at n = {n} the divisor {o} has a ln 2 factor"
            )));
        }
        let inv = v
            .inv()
            .map_err(|_| NotApplicable::DivisionByZero(n.to_string()))?;
        Ok(ExactVal {
            terms: self
                .terms
                .iter()
                .map(|((p2, l2), w)| ((p2 - p, *l2), w.mul(&inv)))
                .collect(),
        })
    }
    /// Whether this is 0.
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }
}

/// `π·(8/15 + 4/15·√2)`, `π·(4 − 4·ln 2)` — grouped by π power.
impl fmt::Display for ExactVal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.terms.is_empty() {
            return f.write_str("0");
        }
        let mut by_pi: BTreeMap<i32, (QSqrt2<Rational>, QSqrt2<Rational>, bool)> = BTreeMap::new();
        let mut other = Vec::new();
        for ((p, l), v) in &self.terms {
            let e = by_pi
                .entry(*p)
                .or_insert((QSqrt2::zero(), QSqrt2::zero(), false));
            match l {
                0 => e.0 = v.clone(),
                1 => e.1 = v.clone(),
                _ => {
                    e.2 = true;
                    other.push(format!("({v})·π^{p}·ln^{l} 2"));
                }
            }
        }
        let parts: Vec<String> = by_pi
            .iter()
            .rev()
            .map(|(p, (a, b, _))| {
                let inner = WithLn2::new(a.clone(), b.clone()).to_string();
                let pi = match p {
                    0 => String::new(),
                    1 => "π".into(),
                    -1 => "/π".into(),
                    k => format!("·π^{k}"),
                };
                match *p {
                    0 => inner,
                    -1 if !inner.contains([' ', '/']) => format!("{inner}/π"),
                    -1 => format!("({inner})/π"),
                    _ if inner == "1" => pi,
                    _ => format!("{pi}·({inner})"),
                }
            })
            .chain(other)
            .collect();
        f.write_str(&parts.join(" + "))
    }
}

impl Expr {
    /// A constant.
    pub fn c(c: Closed) -> Expr {
        Expr::Const(c)
    }
    /// The product of the given factors.
    pub fn prod(v: Vec<Expr>) -> Expr {
        Expr::Prod(v)
    }
    /// a − b.
    pub fn minus(a: Expr, b: Expr) -> Expr {
        Expr::Sum(vec![a, Expr::Neg(Box::new(b))])
    }

    /// The value as a canonical constant, with the side conditions its evaluation needs.
    ///
    /// # Errors
    /// [`OutOfClass`] when an integral or bracket leaves the class.
    pub fn eval_symbolic(&self, sides: &mut Sides) -> Result<Canon, OutOfClass> {
        let pole = |_| OutOfClass("division by zero".into());
        let canon = match self {
            Expr::Const(c) => Canon::closed(c.clone()),
            Expr::Sum(v) => {
                let mut acc = Canon::closed(Closed::zero());
                for e in v {
                    acc = acc.add(&e.eval_symbolic(sides)?);
                }
                acc
            }
            Expr::Prod(v) => {
                let mut acc = Canon::closed(Closed::int(1));
                for e in v {
                    acc = acc.mul(&e.eval_symbolic(sides)?);
                }
                acc
            }
            Expr::Quot(a, b) => {
                let d = b.eval_symbolic(sides)?;
                a.eval_symbolic(sides)?.div(&d).map_err(pole)?
            }
            Expr::Neg(a) => a.eval_symbolic(sides)?.neg(),
            Expr::Integral { f, lo, hi } => Canon::closed(integral_symbolic(f, *lo, *hi, sides)?),
            Expr::Double(f) => Canon::closed(two_pi().mul(&integral_symbolic(
                f,
                Bound::Zero,
                Bound::HalfPi,
                sides,
            )?)),
            Expr::Hemisphere(f) => {
                let with_sin = f.mul(&sin_theta());
                Canon::closed(two_pi().mul(&integral_symbolic(
                    &with_sin,
                    Bound::Zero,
                    Bound::HalfPi,
                    sides,
                )?))
            }
            Expr::Bracket { f, lo, hi } => Canon::closed(f.at(*hi, sides)?.sub(&f.at(*lo, sides)?)),
            Expr::Named(_, e) => e.eval_symbolic(sides)?,
            Expr::Reduced(r) => {
                let mut acc = Closed::zero();
                for p in &r.parts {
                    acc = acc.add(&power_integral(p, sides)?);
                }
                Canon::closed(acc)
            }
            Expr::Evaluated(b) => {
                let (c, s) = b.value.clone()?;
                sides.extend(&s);
                Canon::closed(c)
            }
        };
        for p in canon.poles() {
            sides.exclude(p);
        }
        Ok(canon)
    }

    /// The exact value at integer n.
    ///
    /// # Errors
    /// [`NotApplicable`] at a division by zero or a divergent integral.
    pub fn eval_exact(&self, n: i64) -> Result<ExactVal, NotApplicable> {
        Ok(match self {
            Expr::Const(c) => ExactVal::from_closed(c, n)?,
            Expr::Sum(v) => v
                .iter()
                .try_fold(ExactVal::default(), |acc, e| Ok(acc.add(&e.eval_exact(n)?)))?,
            Expr::Prod(v) => {
                let one = ExactVal::from_closed(&Closed::int(1), n)?;
                v.iter().try_fold(one, |acc, e| {
                    Ok::<_, NotApplicable>(acc.mul(&e.eval_exact(n)?))
                })?
            }
            Expr::Quot(a, b) => a.eval_exact(n)?.div(&b.eval_exact(n)?, n)?,
            Expr::Neg(a) => a.eval_exact(n)?.neg(),
            Expr::Integral { f, lo, hi } => integral_exact(f, *lo, *hi, n)?,
            Expr::Double(f) => ExactVal::from_closed(&two_pi(), n)?.mul(&integral_exact(
                f,
                Bound::Zero,
                Bound::HalfPi,
                n,
            )?),
            Expr::Hemisphere(f) => {
                let with_sin = f.mul(&sin_theta());
                ExactVal::from_closed(&two_pi(), n)?.mul(&integral_exact(
                    &with_sin,
                    Bound::Zero,
                    Bound::HalfPi,
                    n,
                )?)
            }
            Expr::Bracket { f, lo, hi } => {
                let at = |b: Bound| -> Result<ExactVal, NotApplicable> {
                    let value = memo(&BRACKETS, &(f.clone(), b), || {
                        let mut s = Sides::new();
                        f.at(b, &mut s).map(|c| (c, s))
                    });
                    let (c, s) = value
                        .as_ref()
                        .as_ref()
                        .map_err(|e| NotApplicable::Outside(e.0.clone()))?;
                    if !s.admits(&Rational::from(n)) {
                        return Err(NotApplicable::Diverges(n.to_string()));
                    }
                    ExactVal::from_closed(c, n)
                };
                at(*hi)?.add(&at(*lo)?.neg())
            }
            Expr::Named(_, e) => e.eval_exact(n)?,
            Expr::Reduced(r) => r.parts.iter().try_fold(ExactVal::default(), |acc, p| {
                Ok::<_, NotApplicable>(acc.add(&power_part_exact(p, n)?))
            })?,
            Expr::Evaluated(b) => {
                let (c, sides) = b
                    .value
                    .as_ref()
                    .map_err(|e| NotApplicable::Outside(e.0.clone()))?;
                if !sides.admits(&Rational::from(n)) {
                    return Err(NotApplicable::Diverges(n.to_string()));
                }
                ExactVal::from_closed(c, n)?
            }
        })
    }

    /// The value at real n as a float of `prec` bits (integrals by tanh–sinh in their own
    /// variable: θ-integrals are not converted to t, so this shares nothing with the other two).
    ///
    /// # Errors
    /// [`NotApplicable`] at a pole, or where quadrature does not converge.
    pub fn eval_numeric(&self, n: &Rational, prec: u32) -> Result<Float, NotApplicable> {
        let here = || n.to_string();
        Ok(match self {
            Expr::Const(c) => c
                .eval_float(n, prec)
                .ok_or_else(|| NotApplicable::DivisionByZero(here()))?,
            Expr::Sum(v) => {
                let mut acc = Float::with_val(prec, 0);
                for e in v {
                    acc += e.eval_numeric(n, prec)?;
                }
                acc
            }
            Expr::Prod(v) => {
                let mut acc = Float::with_val(prec, 1);
                for e in v {
                    acc *= e.eval_numeric(n, prec)?;
                }
                acc
            }
            Expr::Quot(a, b) => {
                let d = b.eval_numeric(n, prec)?;
                if d.is_zero() {
                    return Err(NotApplicable::DivisionByZero(here()));
                }
                a.eval_numeric(n, prec)? / d
            }
            Expr::Neg(a) => -a.eval_numeric(n, prec)?,
            Expr::Integral { f, lo, hi } => integral_numeric(f, *lo, *hi, n, prec)?,
            Expr::Double(f) => {
                Float::with_val(prec, Constant::Pi)
                    * 2u32
                    * integral_numeric(f, Bound::Zero, Bound::HalfPi, n, prec)?
            }
            Expr::Hemisphere(f) => {
                let with_sin = f.mul(&sin_theta());
                Float::with_val(prec, Constant::Pi)
                    * 2u32
                    * integral_numeric(&with_sin, Bound::Zero, Bound::HalfPi, n, prec)?
            }
            Expr::Bracket { f, lo, hi } => {
                let at = |b: Bound| eval_integrand(f, &bound_float(b, prec), n, prec);
                at(*hi) - at(*lo)
            }
            Expr::Named(_, e) => e.eval_numeric(n, prec)?,
            Expr::Reduced(r) => reduced_numeric(r, n, prec)?,
            Expr::Evaluated(b) => {
                let at = |p: &At| form_float_at(&b.form, p, n, prec);
                at(&b.hi)? - at(&b.lo)?
            }
        })
    }

    /// The first integral in the expression (depth first), e.g. to name it.
    pub fn first_integral(&self) -> Option<&Expr> {
        match self {
            Expr::Integral { .. } => Some(self),
            Expr::Sum(v) | Expr::Prod(v) => v.iter().find_map(Expr::first_integral),
            Expr::Quot(a, b) => a.first_integral().or_else(|| b.first_integral()),
            Expr::Neg(a) | Expr::Named(_, a) => a.first_integral(),
            _ => None,
        }
    }
}

fn two_pi() -> Closed {
    Closed::int(2).mul(&Closed::pi_pow(1))
}

fn sin_theta() -> Integrand {
    Integrand::monomial(
        Var::Theta,
        Closed::int(1),
        &[(Atom::Sin, Affine::constant(1))],
    )
}

/// ∫ of an integrand in the class: θ-integrals over [0, π/2] through t = cos θ; t-integrals over
/// [0, 1] term by term (tᵉ by the power rule; tᵏ((1+t)/2)ᵉ with integer k ≥ 0 through u = (1+t)/2).
fn integral_symbolic(
    f: &Integrand,
    lo: Bound,
    hi: Bound,
    sides: &mut Sides,
) -> Result<Closed, OutOfClass> {
    match (f.var(), lo, hi) {
        (_, a, b) if a == b => Ok(Closed::zero()),
        (Var::Theta, Bound::HalfPi, Bound::Zero)
        | (Var::T, Bound::One, Bound::Zero)
        | (Var::Phi, Bound::TwoPi, Bound::Zero) => Ok(integral_symbolic(f, hi, lo, sides)?.neg()),
        (Var::Theta, Bound::Zero, Bound::HalfPi) => {
            // ∫₀^{π/2} f dθ = −∫₁⁰ h dt = ∫₀¹ h dt
            integral_symbolic(&f.substitute_cos()?, Bound::Zero, Bound::One, sides)
        }
        (Var::Phi, Bound::Zero, Bound::TwoPi) => {
            let mut acc = Closed::zero();
            for (p, c) in f.terms() {
                if !p.is_empty() {
                    return Err(OutOfClass("a φ-integrand depending on φ".into()));
                }
                acc = acc.add(&c.mul(&two_pi()));
            }
            Ok(acc)
        }
        (Var::T, Bound::Zero, Bound::One) => {
            let mut acc = Closed::zero();
            for (p, c) in f.terms() {
                acc = acc.add(&c.mul(&t_monomial_integral(p, sides)?));
            }
            Ok(acc)
        }
        _ => Err(OutOfClass(format!(
            "∫ from {} to {} in {}",
            lo.text(),
            hi.text(),
            f.var().symbol()
        ))),
    }
}

/// ∫₀¹ t^e1 ((1+t)/2)^e3 dt for the shapes of the class.
fn t_monomial_integral(p: &super::term::Powers, sides: &mut Sides) -> Result<Closed, OutOfClass> {
    let e1 = p.get(&Atom::T).cloned().unwrap_or(Affine::constant(0));
    let e3 = p
        .get(&Atom::HalfOnePlusT)
        .cloned()
        .unwrap_or(Affine::constant(0));
    if p.keys().any(|a| !matches!(a, Atom::T | Atom::HalfOnePlusT)) {
        return Err(OutOfClass("mixed variables".into()));
    }
    if e3.is_zero() {
        // ∫₀¹ t^e dt = 1/(e+1), converging for e + 1 > 0.
        let e = e1.add_const(1);
        sides.positive(&e);
        if e.as_constant().is_some_and(|k| k.cmp0().is_le()) {
            return Err(OutOfClass("∫₀¹ t^e dt diverges".into()));
        }
        return Ok(Closed::ratfunc(
            super::RatFunc::poly(super::Poly::constant(Rational::from(1)))
                .checked_div(&super::RatFunc::poly(e.to_poly()))
                .ok_or_else(|| OutOfClass("1/0".into()))?,
        ));
    }
    let k = e1
        .as_constant()
        .filter(|k| *k.denom() == 1 && k.cmp0().is_ge())
        .and_then(|k| k.numer().to_i64())
        .ok_or_else(|| {
            OutOfClass("t^e · ((1+t)/2)^e′ with e not a constant natural number".into())
        })?;
    // t = 2u − 1, dt = 2 du: Σⱼ C(k,j) 2^j (−1)^(k−j) · 2 ∫_{1/2}^{1} u^(e3+j) du, and
    // ∫_{1/2}^{1} u^s du = (1 − 2^(−(s+1)))/(s+1) for s ≠ −1.
    let mut acc = Closed::zero();
    let mut binom = Rational::from(1);
    for j in 0..=k {
        let s1 = e3.add_const(j + 1);
        sides.nonzero(&s1);
        let sign = if (k - j) % 2 == 0 { 1 } else { -1 };
        let coef = Rational::from(&binom * sign) * (Rational::from(1) << (j + 1) as u32);
        let bracket = Closed::int(1).sub(&Closed::two_pow(&s1.scale(&Rational::from(-1))));
        let inv = super::RatFunc::constant(Rational::from(1))
            .checked_div(&super::RatFunc::poly(s1.to_poly()))
            .ok_or_else(|| OutOfClass("∫ u⁻¹ du gives ln 2, outside the symbolic class".into()))?;
        acc = acc.add(&bracket.scale(&inv).scale(&super::RatFunc::constant(coef)));
        binom = binom * Rational::from(k - j) / Rational::from(j + 1);
    }
    Ok(acc)
}

/// The exact integral at integer n by direct integration (HalfPoly), after the same change of
/// variables as the symbolic route; ln 2 appears where the power rule meets u⁻¹.
fn integral_exact(f: &Integrand, lo: Bound, hi: Bound, n: i64) -> Result<ExactVal, NotApplicable> {
    let outside = |e: OutOfClass| NotApplicable::Outside(e.0);
    match (f.var(), lo, hi) {
        (_, a, b) if a == b => Ok(ExactVal::default()),
        (Var::Theta, Bound::HalfPi, Bound::Zero)
        | (Var::T, Bound::One, Bound::Zero)
        | (Var::Phi, Bound::TwoPi, Bound::Zero) => Ok(integral_exact(f, hi, lo, n)?.neg()),
        (Var::Theta, Bound::Zero, Bound::HalfPi) => {
            let t = substituted(f);
            let t = t.as_ref().as_ref().map_err(|e| outside(e.clone()))?;
            integral_exact(t, Bound::Zero, Bound::One, n)
        }
        (Var::Phi, Bound::Zero, Bound::TwoPi) => {
            let mut acc = ExactVal::default();
            for (p, c) in f.terms() {
                if !p.is_empty() {
                    return Err(NotApplicable::Outside(
                        "a φ-integrand depending on φ".into(),
                    ));
                }
                acc = acc.add(&ExactVal::from_closed(&c.mul(&two_pi()), n)?);
            }
            Ok(acc)
        }
        (Var::T, Bound::Zero, Bound::One) => {
            let nq = Rational::from(n);
            let mut acc = ExactVal::default();
            for (p, c) in f.terms() {
                let coef = ExactVal::from_closed(c, n)?;
                let twice = |a: Atom| -> Result<i64, NotApplicable> {
                    let e = p.get(&a).map_or(Rational::new(), |x| x.eval(&nq));
                    let t = Rational::from(&e * 2u32);
                    if *t.denom() != 1 {
                        return Err(NotApplicable::Outside(format!(
                            "exponent {e} is not a half-integer"
                        )));
                    }
                    t.numer()
                        .to_i64()
                        .ok_or_else(|| NotApplicable::Outside("exponent too large".into()))
                };
                let (t2, u2) = (twice(Atom::T)?, twice(Atom::HalfOnePlusT)?);
                let value = if u2 == 0 {
                    HalfPoly::monomial(t2, Rational::from(1)).integrate(Point::Zero, Point::Pow2(0))
                } else {
                    if t2 < 0 || t2 % 2 != 0 {
                        return Err(NotApplicable::Outside(
                            "t^e·((1+t)/2)^e′ with e not natural".into(),
                        ));
                    }
                    // (2u − 1)^k · u^(u2/2) · 2 on [1/2, 1]
                    let k = t2 / 2;
                    let mut poly = HalfPoly::zero();
                    let mut binom = Rational::from(1);
                    for j in 0..=k {
                        let sign = if (k - j) % 2 == 0 { 1 } else { -1 };
                        poly.add_term(u2 + 2 * j, Rational::from(&binom * sign) << (j + 1) as u32);
                        binom = binom * Rational::from(k - j) / Rational::from(j + 1);
                    }
                    poly.integrate(Point::Pow2(-1), Point::Pow2(0))
                };
                let value = value.map_err(|_| NotApplicable::Diverges(n.to_string()))?;
                acc = acc.add(&coef.mul(&ExactVal::from_parts(0, &value)));
            }
            Ok(acc)
        }
        _ => Err(NotApplicable::Outside(format!(
            "∫ from {} to {}",
            lo.text(),
            hi.text()
        ))),
    }
}

type Memo<K, V> = std::cell::RefCell<std::collections::HashMap<K, std::rc::Rc<V>>>;

thread_local! {
    /// The n-independent symbolic work of an exact evaluation — t = cos θ, the bracket's value as a
    /// constant in n — done once per integrand and thread, not once per exponent of a sweep.
    static SUBSTITUTED: Memo<Integrand, Result<Integrand, OutOfClass>> = Memo::default();
    static BRACKETS: Memo<(Integrand, Bound), Result<(Closed, Sides), OutOfClass>> = Memo::default();
}

fn memo<K: std::hash::Hash + Eq + Clone, V>(
    cell: &'static std::thread::LocalKey<Memo<K, V>>,
    key: &K,
    compute: impl FnOnce() -> V,
) -> std::rc::Rc<V> {
    if let Some(v) = cell.with(|c| c.borrow().get(key).cloned()) {
        return v;
    }
    let v = std::rc::Rc::new(compute());
    cell.with(|c| {
        let mut c = c.borrow_mut();
        if c.len() > 4096 {
            c.clear();
        }
        c.insert(key.clone(), v.clone());
    });
    v
}

fn substituted(f: &Integrand) -> std::rc::Rc<Result<Integrand, OutOfClass>> {
    memo(&SUBSTITUTED, f, || f.substitute_cos())
}

fn bound_float(b: Bound, prec: u32) -> Float {
    match b {
        Bound::Zero => Float::with_val(prec, 0),
        Bound::One => Float::with_val(prec, 1),
        Bound::HalfPi => Float::with_val(prec, Constant::Pi) / 2u32,
        Bound::TwoPi => Float::with_val(prec, Constant::Pi) * 2u32,
    }
}

/// f(x) at real n, directly from the atoms (cos, sin and powers in MPFR).
fn eval_integrand(f: &Integrand, x: &Float, n: &Rational, prec: u32) -> Float {
    let mut acc = Float::with_val(prec, 0);
    for (p, c) in f.terms() {
        let Some(mut v) = c.eval_float(n, prec) else {
            return Float::with_val(prec, f64::NAN);
        };
        for (a, e) in p {
            let base = match a {
                Atom::Cos => Float::with_val(prec, x.cos_ref()),
                Atom::Sin => Float::with_val(prec, x.sin_ref()),
                Atom::CosHalf => Float::with_val(prec, Float::with_val(prec, x / 2u32).cos_ref()),
                Atom::HalfOnePlusCos => (Float::with_val(prec, x.cos_ref()) + 1u32) / 2u32,
                Atom::T => x.clone(),
                Atom::HalfOnePlusT => Float::with_val(prec, x + 1u32) / 2u32,
            };
            let ev = Float::with_val(prec, e.eval(n));
            let base = base.max(&Float::with_val(prec, 0));
            v *= if base.is_zero() {
                if ev.is_zero() {
                    Float::with_val(prec, 1)
                } else {
                    base
                }
            } else {
                base.pow(&ev)
            };
        }
        acc += v;
    }
    acc
}

fn integral_numeric(
    f: &Integrand,
    lo: Bound,
    hi: Bound,
    n: &Rational,
    prec: u32,
) -> Result<Float, NotApplicable> {
    if f.var() == Var::Phi {
        // φ-integrands are constants in φ.
        let width = bound_float(hi, prec) - bound_float(lo, prec);
        return Ok(eval_integrand(f, &Float::with_val(prec, 0), n, prec) * width);
    }
    let (a, b) = (bound_float(lo, prec), bound_float(hi, prec));
    let (a, b, sign) = if a <= b { (a, b, 1) } else { (b, a, -1) };
    let g = |x: &Float| eval_integrand(f, x, n, prec);
    let q = tanh_sinh(&g, &a, &b, prec, prec.saturating_sub(24));
    if !q.converged || !q.value.is_finite() {
        return Err(NotApplicable::Outside(format!(
            "quadrature did not converge at n = {n}"
        )));
    }
    Ok(if sign < 0 { -q.value } else { q.value })
}

fn bound_sup(b: Bound) -> String {
    let t = b.text();
    if t.len() > 1 && t.contains('/') || t.chars().count() > 1 {
        format!("({t})")
    } else {
        t.to_string()
    }
}

/// Whether text has a + or − outside parentheses (after its first character).
fn top_level_sum(s: &str) -> bool {
    let mut depth = 0i32;
    for (i, ch) in s.char_indices() {
        match ch {
            '(' | '[' => depth += 1,
            ')' | ']' => depth -= 1,
            '+' | '−' if depth == 0 && i > 0 => return true,
            _ => {}
        }
    }
    false
}

fn needs_parens_in_product(e: &Expr) -> bool {
    match e {
        Expr::Sum(v) => v.len() > 1,
        Expr::Const(c) => {
            let s = c.to_string();
            s.char_indices()
                .any(|(i, ch)| i > 0 && (ch == '+' || ch == '−') && !s[..i].contains('('))
                || s.contains(' ') && !s.contains('/')
        }
        Expr::Neg(_) => true,
        _ => false,
    }
}

/// The plain-text form a reader would write: `2π ∫_0^(π/2) cos^n θ sin θ dθ`.
impl fmt::Display for Expr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Expr::Const(c) => write!(f, "{c}"),
            Expr::Sum(v) => {
                for (i, e) in v.iter().enumerate() {
                    let (neg, inner) = match e {
                        Expr::Neg(x) => (true, x.as_ref()),
                        other => (false, other),
                    };
                    let s = if (neg && matches!(inner, Expr::Sum(_)))
                        || (matches!(inner, Expr::Const(_)) && top_level_sum(&inner.to_string()))
                    {
                        format!("({inner})")
                    } else {
                        inner.to_string()
                    };
                    match (i, neg) {
                        (0, true) => write!(f, "−{s}")?,
                        (0, false) => write!(f, "{s}")?,
                        (_, true) => write!(f, " − {s}")?,
                        (_, false) => match s.strip_prefix('−') {
                            Some(rest) => write!(f, " − {rest}")?,
                            None => write!(f, " + {s}")?,
                        },
                    }
                }
                Ok(())
            }
            Expr::Prod(v) => {
                let parts: Vec<String> = v
                    .iter()
                    .map(|e| {
                        if needs_parens_in_product(e) {
                            format!("({e})")
                        } else {
                            e.to_string()
                        }
                    })
                    .collect();
                // Juxtapose a plain coefficient and a parenthesis as a reader would: 8π(…), (n+2)(n+4).
                let mut out = String::new();
                for (i, p) in parts.iter().enumerate() {
                    if i > 0 {
                        let prev = &parts[i - 1];
                        let tight = p.starts_with('(') && !prev.contains(['/', ' ', ']']);
                        if !tight {
                            out.push(' ');
                        }
                    }
                    out.push_str(p);
                }
                f.write_str(&out)
            }
            Expr::Quot(a, b) => {
                let num = a.to_string();
                let num = if matches!(a.as_ref(), Expr::Sum(_)) || top_level_sum(&num) {
                    format!("({num})")
                } else {
                    num
                };
                let den = b.to_string();
                let simple = !den.contains([' ', '/'])
                    && (!den.starts_with('(')
                        || den.matches('(').count() == 1 && den.ends_with(')'));
                let den = if simple { den } else { format!("({den})") };
                write!(f, "{num}/{den}")
            }
            Expr::Neg(a) => {
                if matches!(a.as_ref(), Expr::Sum(_)) {
                    write!(f, "−({a})")
                } else {
                    write!(f, "−{a}")
                }
            }
            Expr::Integral { f: g, lo, hi } => {
                let body = g.to_string();
                let body = if g.terms().count() > 1 {
                    format!("({body})")
                } else {
                    body
                };
                write!(
                    f,
                    "∫_{}^{} {body} d{}",
                    lo.text(),
                    bound_sup(*hi),
                    g.var().symbol()
                )
            }
            Expr::Double(g) => write!(f, "∫_0^(2π) ∫_0^(π/2) {g} dθ dφ"),
            Expr::Hemisphere(g) => write!(f, "∫_Ω {g} dω"),
            Expr::Bracket { f: g, lo, hi } => write!(f, "[{g}]_{}^{}", lo.text(), bound_sup(*hi)),
            Expr::Named(name, _) => f.write_str(name),
            Expr::Reduced(r) => write!(
                f,
                "∫_({})^({}) {} d{}",
                r.lo,
                r.hi,
                form_text(&r.form, &r.var),
                r.var
            ),
            Expr::Evaluated(b) => write!(
                f,
                "[{}]_({})^({})",
                form_text(&b.form, &b.var),
                point_text(&b.lo),
                point_text(&b.hi)
            ),
        }
    }
}

/// Transliterates the plain-text form into LaTeX math (`^(…)` becomes `^{…}`, π becomes `\pi`, …).
pub fn to_latex(text: &str) -> String {
    let mut out = String::new();
    let chars: Vec<char> = text.chars().collect();
    let mut i = 0;
    let mut stack: Vec<bool> = Vec::new(); // true: this '(' opened a `^{`
    while i < chars.len() {
        let c = chars[i];
        let next = chars.get(i + 1).copied();
        match c {
            '^' if next == Some('(') => {
                out.push_str("^{");
                stack.push(true);
                i += 2;
                continue;
            }
            '(' => {
                stack.push(false);
                out.push_str("\\left(");
            }
            ')' => {
                if stack.pop() == Some(true) {
                    out.push('}')
                } else {
                    out.push_str("\\right)")
                }
            }
            '[' => out.push_str("\\left["),
            ']' => out.push_str("\\right]"),
            '∫' => out.push_str("\\int"),
            'Ω' => out.push_str("\\Omega"),
            'π' => out.push_str("\\pi "),
            'θ' => out.push_str("\\theta "),
            'φ' => out.push_str("\\varphi "),
            'ω' => out.push_str("\\omega "),
            '·' => out.push_str("\\cdot "),
            '−' => out.push('-'),
            '≠' => out.push_str("\\neq "),
            '√' => {
                out.push_str("\\sqrt{2}");
                i += 2;
                continue;
            }
            '²' => out.push_str("^2"),
            '³' => out.push_str("^3"),
            'c' if text[char_offset(&chars, i)..].starts_with("cos") => {
                out.push_str("\\cos");
                i += 3;
                continue;
            }
            's' if text[char_offset(&chars, i)..].starts_with("sin") => {
                out.push_str("\\sin");
                i += 3;
                continue;
            }
            'd' if matches!(next, Some('θ' | 't' | 'φ' | 'ω'))
                && (i == 0 || chars[i - 1] == ' ') =>
            {
                out.push_str("\\,d");
            }
            _ => out.push(c),
        }
        i += 1;
    }
    out
}

fn char_offset(chars: &[char], i: usize) -> usize {
    chars[..i].iter().map(|c| c.len_utf8()).sum()
}

fn point_text(p: &At) -> String {
    match p {
        At::Angle(r) => format!("{r}π"),
        At::Plain(z) => z.to_string(),
    }
}

fn form_text(f: &super::substitution::Form, var: &str) -> String {
    use super::substitution::Base;
    let mut parts = Vec::new();
    for (p, c) in f.terms() {
        let mut s = format!("({c})");
        for (b, e) in p {
            let base = match b {
                Base::Lin(a, bb) => format!("({a} + {bb}·{var})"),
                Base::Cos(a, bb, k) => format!("({a} + {bb}·cos({k}·{var}))"),
                Base::Sin(a, bb, k) => format!("({a} + {bb}·sin({k}·{var}))"),
            };
            s.push_str(&format!("·{base}^({e})"));
        }
        parts.push(s);
    }
    if parts.is_empty() {
        "0".into()
    } else {
        parts.join(" + ")
    }
}

/// c(n)·∫_{z₀}^{z₁} z^s dz exactly at integer n: the power rule, or ln(z₁/z₀) where s = −1.
fn power_part_exact(p: &PowerPart, n: i64) -> Result<ExactVal, NotApplicable> {
    let coef = ExactVal::from_closed(&p.coef, n)?;
    let t = p.s.eval(&Rational::from(n)) + 1u32;
    let outside = |what: String| NotApplicable::Outside(what);
    let value = if t.is_zero() {
        if p.z0.is_zero() || p.z1.is_zero() {
            return Err(NotApplicable::Diverges(n.to_string()));
        }
        let ratio =
            p.z1.checked_div(&p.z0)
                .map_err(|_| NotApplicable::Diverges(n.to_string()))?;
        let half_log2 = surd_half_log2(&ratio)
            .ok_or_else(|| outside(format!("ln({ratio}) is not a multiple of ln 2")))?;
        WithLn2::new(
            QSqrt2::zero(),
            QSqrt2::rational(Rational::from((half_log2, 2))),
        )
    } else {
        let at = |z: &Surd| -> Result<QSqrt2<Rational>, NotApplicable> {
            if z.is_zero() {
                return if t.cmp0().is_gt() {
                    Ok(QSqrt2::zero())
                } else {
                    Err(NotApplicable::Diverges(n.to_string()))
                };
            }
            surd_rational_pow(z, &t).ok_or_else(|| outside(format!("({z})^({t}) is not in Q(√2)")))
        };
        let diff = at(&p.z1)?.sub(&at(&p.z0)?);
        WithLn2::algebraic(diff.scale(&Rational::from(t.recip_ref())))
    };
    Ok(coef.mul(&ExactVal::from_parts(0, &value)))
}

/// k when z > 0 is 2^(k/2).
fn surd_half_log2(z: &Surd) -> Option<i64> {
    use super::substitution::pow2_exponent;
    if z.b().is_zero() {
        pow2_exponent(z.a()).map(|k| 2 * k)
    } else if z.a().is_zero() {
        pow2_exponent(z.b()).map(|k| 2 * k + 1)
    } else {
        None
    }
}

/// z^t in Q(√2) for rational t, when it is there: integer t, or z a power of √2 with 2·t·log₂z
/// an integer.
fn surd_rational_pow(z: &Surd, t: &Rational) -> Option<QSqrt2<Rational>> {
    if *t.denom() == 1 {
        return z.powi(t.numer().to_i64()?).ok();
    }
    let k = surd_half_log2(z)?; // z = 2^(k/2)
    let e = Rational::from(t * k); // 2^(e/2)
    (*e.denom() == 1)
        .then(|| QSqrt2::pow2_half(e.numer().to_i64().unwrap_or(i64::MAX)))
        .filter(|_| e.numer().to_i64().is_some())
}

/// b^e, with a base that the class guarantees to be ≥ 0 on the interval clamped at 0 when the
/// exponent is not an integer (rounding can push cos(π/2) below 0), and 0^e = 0 for e > 0.
fn float_pow(base: Float, e: &Rational, prec: u32) -> Float {
    if *e.denom() == 1
        && let Some(k) = e.numer().to_i32()
    {
        return base.pow(k);
    }
    let base = base.max(&Float::with_val(prec, 0));
    if base.is_zero() {
        return if e.cmp0().is_gt() {
            base
        } else if e.is_zero() {
            Float::with_val(prec, 1)
        } else {
            Float::with_val(prec, f64::INFINITY)
        };
    }
    base.pow(&Float::with_val(prec, e))
}

/// F at a point of the class, from the exact value of each base (so cos(π/2) is 0, not a tiny
/// number of either sign).
fn form_float_at(
    f: &super::substitution::Form,
    p: &At,
    n: &Rational,
    prec: u32,
) -> Result<Float, NotApplicable> {
    let mut acc = Float::with_val(prec, 0);
    for (pw, c) in f.terms() {
        let mut v = c
            .eval_float(n, prec)
            .ok_or_else(|| NotApplicable::DivisionByZero(n.to_string()))?;
        for (b, e) in pw {
            let z = super::substitution::base_at(b, p).map_err(|e| NotApplicable::Outside(e.0))?;
            let (a, r2) = z.float_parts(prec);
            let base = a + r2;
            let ev = e.eval(n);
            if base.is_zero() && ev.cmp0().is_le() && !ev.is_zero() {
                return Err(NotApplicable::DivisionByZero(n.to_string()));
            }
            v *= float_pow(base, &ev, prec);
        }
        acc += v;
    }
    Ok(acc)
}

/// A base of the integrand measured from an exact endpoint e: its value there and how it
/// changes over a distance s, precomputed once per quadrature.
enum FromEnd {
    /// a + b·(w + ds): `at` = a + b·w exactly.
    Lin { at: Float, b: Rational },
    /// a + b·trig(k(x + ds)) with c₀ = cos kx, s₀ = sin kx exactly; `sine` for sin.
    Trig {
        a: Rational,
        b: Rational,
        k: Rational,
        c0: Float,
        s0: Float,
        sine: bool,
    },
}

fn from_end(b: &super::substitution::Base, e: &At, prec: u32) -> FromEnd {
    use super::substitution::{Base, cos_pi, sin_pi};
    let exact = |z: Surd| {
        let (a, b) = z.float_parts(prec);
        a + b
    };
    match (b, e) {
        (Base::Lin(a, bb), At::Plain(w)) => FromEnd::Lin {
            at: exact(w.scale(bb).add(&Surd::rational(a.clone()))),
            b: bb.clone(),
        },
        (Base::Lin(a, bb), At::Angle(r)) => FromEnd::Lin {
            at: Float::with_val(prec, Constant::Pi) * Float::with_val(prec, r) * bb + a,
            b: bb.clone(),
        },
        (Base::Cos(a, bb, k) | Base::Sin(a, bb, k), e) => {
            let r = match e {
                At::Angle(r) => r.clone(),
                At::Plain(_) => Rational::new(),
            };
            let x = Rational::from(k * &r);
            let (c0, s0) = match (cos_pi(&x), sin_pi(&x)) {
                (Some(c0), Some(s0)) => (exact(c0), exact(s0)),
                _ => {
                    let t = Float::with_val(prec, Constant::Pi) * Float::with_val(prec, &x);
                    (
                        Float::with_val(prec, t.cos_ref()),
                        Float::with_val(prec, t.sin_ref()),
                    )
                }
            };
            FromEnd::Trig {
                a: a.clone(),
                b: bb.clone(),
                k: k.clone(),
                c0,
                s0,
                sine: matches!(b, Base::Sin(..)),
            }
        }
    }
}

/// The integrand at distance s from an exact endpoint, in direction dir: every base is its exact
/// value at the endpoint plus the change over s (cos(k(e ± s)) by the addition formula), so that
/// nodes a few ulps from the endpoint keep their relative accuracy — what tanh–sinh needs for an
/// integrable endpoint singularity such as cos^(−1/2)θ at π/2.
fn form_float_from(
    terms: &[(Closed, Vec<(FromEnd, Affine)>)],
    dir: i32,
    s: &Float,
    n: &Rational,
    prec: u32,
) -> Float {
    let ds = Float::with_val(prec, s * dir);
    let mut acc = Float::with_val(prec, 0);
    for (c, bases) in terms {
        let Some(mut v) = c.eval_float(n, prec) else {
            return Float::with_val(prec, f64::NAN);
        };
        for (b, ex) in bases {
            let base = match b {
                FromEnd::Lin { at, b } => Float::with_val(prec, &ds * b) + at,
                FromEnd::Trig {
                    a,
                    b,
                    k,
                    c0,
                    s0,
                    sine,
                } => {
                    let kd = Float::with_val(prec, &ds * k);
                    let (sd, cd) = kd.sin_cos(Float::new(prec));
                    let t = if *sine {
                        Float::with_val(prec, s0 * &cd) + Float::with_val(prec, c0 * &sd)
                    } else {
                        Float::with_val(prec, c0 * &cd) - Float::with_val(prec, s0 * &sd)
                    };
                    t * b + a
                }
            };
            v *= float_pow(base, &ex.eval(n), prec);
        }
        acc += v;
    }
    acc
}

fn reduced_numeric(r: &Reduced, n: &Rational, prec: u32) -> Result<Float, NotApplicable> {
    let a =
        r.lo.eval_float(n, prec)
            .ok_or_else(|| NotApplicable::Outside("a bound".into()))?;
    let b =
        r.hi.eval_float(n, prec)
            .ok_or_else(|| NotApplicable::Outside("a bound".into()))?;
    let dir = if a <= b { 1 } else { -1 };
    let half = Float::with_val(prec, &b - &a).abs() / 2u32;
    if half.is_zero() {
        return Ok(Float::with_val(prec, 0));
    }
    // The check compares D = prec/3.32 − 20 digits: 15 guard digits suffice for the value.
    let target = prec.saturating_sub(50);
    let zero = Float::with_val(prec, 0);
    let vanishes = |e: &At| {
        r.form.terms().any(|(p, _)| {
            p.keys()
                .any(|b| super::substitution::base_at(b, e).is_ok_and(|z| z.is_zero()))
        })
    };
    let halves: Vec<(&At, i32, Float)> = if vanishes(&r.ends.1) {
        // A base vanishing at the upper end: each half measured from its own endpoint.
        vec![(&r.ends.0, dir, half.clone()), (&r.ends.1, -dir, half)]
    } else {
        vec![(&r.ends.0, dir, half * 2u32)]
    };
    let mut total = Float::with_val(prec, 0);
    for (end, d, len) in halves {
        let terms: Vec<(Closed, Vec<(FromEnd, Affine)>)> = r
            .form
            .terms()
            .map(|(p, c)| {
                (
                    c.clone(),
                    p.iter()
                        .map(|(b, e)| (from_end(b, end, prec), e.clone()))
                        .collect(),
                )
            })
            .collect();
        let g = |s: &Float| form_float_from(&terms, d, s, n, prec);
        let q = tanh_sinh(&g, &zero, &len, prec, target);
        if !q.converged || !q.value.is_finite() {
            return Err(NotApplicable::Outside(format!(
                "quadrature did not converge at n = {n}"
            )));
        }
        total += q.value;
    }
    Ok(if dir < 0 { -total } else { total })
}
