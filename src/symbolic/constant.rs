//! Constants in n: the ring spanned by π^p·2^(a·n+b) over rational functions of n, and fractions
//! of its elements. This is where equality is decided.
//!
//! A [`Closed`] is Σᵢ rᵢ(n)·π^pᵢ·2^(aᵢn+bᵢ) with each basis element normalized to 0 ≤ bᵢ < 1 (the
//! integer part of bᵢ is a rational factor of rᵢ). The basis is linearly independent over Q(n):
//! exponentials of different rates aᵢ are independent over rational functions, 2^b for b ∈ (0,1)
//! is irrational for the b that occur (b = 1/2), and π is transcendental. So two `Closed` are equal
//! exactly when their canonical maps are, and a [`Canon`] fraction N/D equals N′/D′ exactly when
//! N·D′ = N′·D.

use std::collections::BTreeMap;
use std::fmt;

use rug::float::Constant;
use rug::ops::Pow;
use rug::{Float, Integer, Rational};

use super::affine::Affine;
use super::poly::Poly;
use super::ratfunc::RatFunc;
use crate::exact::{QSqrt2, WithLn2};

/// π^pi · 2^(two_a·n + two_b) with 0 ≤ two_b < 1.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Basis {
    /// Power of π.
    pub pi: i32,
    /// Rate of the power of two in n.
    pub two_a: Rational,
    /// Fractional constant part of the power of two, in [0, 1).
    pub two_b: Rational,
}

impl Basis {
    fn one() -> Self {
        Basis {
            pi: 0,
            two_a: Rational::new(),
            two_b: Rational::new(),
        }
    }
    /// The basis element of π^pi·2^e, and the rational factor 2^floor(e.b) split off.
    fn normalize(pi: i32, e: &Affine) -> (Basis, Rational) {
        let (frac, floor) = e.b.clone().fract_floor(Integer::new());
        let k = floor.to_i32().expect("exponent of two within i32");
        (
            Basis {
                pi,
                two_a: e.a.clone(),
                two_b: frac,
            },
            Rational::from(1) << k,
        )
    }
    fn two(&self) -> Affine {
        Affine::new(self.two_a.clone(), self.two_b.clone())
    }
}

/// Σ rᵢ(n)·π^pᵢ·2^(aᵢn+bᵢ), canonical (no zero coefficients, each basis element once).
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct Closed {
    terms: BTreeMap<Basis, RatFunc>,
}

/// A pole: the value is not defined at this n (a denominator vanishes).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Pole;

impl Closed {
    /// 0.
    pub fn zero() -> Self {
        Closed::default()
    }
    /// The rational function r.
    pub fn ratfunc(r: RatFunc) -> Self {
        let mut c = Closed::zero();
        c.add_term(Basis::one(), r);
        c
    }
    /// The rational constant v.
    pub fn rational(v: Rational) -> Self {
        Closed::ratfunc(RatFunc::constant(v))
    }
    /// The integer v.
    pub fn int(v: i64) -> Self {
        Closed::rational(Rational::from(v))
    }
    /// The polynomial a·n + b.
    pub fn affine(e: &Affine) -> Self {
        Closed::ratfunc(RatFunc::poly(e.to_poly()))
    }
    /// π^k.
    pub fn pi_pow(k: i32) -> Self {
        let mut c = Closed::zero();
        c.add_term(
            Basis {
                pi: k,
                ..Basis::one()
            },
            RatFunc::constant(Rational::from(1)),
        );
        c
    }
    /// 2^e.
    pub fn two_pow(e: &Affine) -> Self {
        let (b, r) = Basis::normalize(0, e);
        let mut c = Closed::zero();
        c.add_term(b, RatFunc::constant(r));
        c
    }
    fn add_term(&mut self, b: Basis, r: RatFunc) {
        if r.is_zero() {
            return;
        }
        let sum = match self.terms.remove(&b) {
            Some(old) => old.add(&r),
            None => r,
        };
        if !sum.is_zero() {
            self.terms.insert(b, sum);
        }
    }
    /// The terms: basis element and coefficient.
    pub fn terms(&self) -> impl Iterator<Item = (&Basis, &RatFunc)> {
        self.terms.iter()
    }
    /// Whether this is 0.
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }
    /// Whether this is 1.
    pub fn is_one(&self) -> bool {
        *self == Closed::int(1)
    }
    /// The rational function, if the value has no π or power of two.
    pub fn as_ratfunc(&self) -> Option<RatFunc> {
        match self.terms.len() {
            0 => Some(RatFunc::zero()),
            1 => self.terms.get(&Basis::one()).cloned(),
            _ => None,
        }
    }
    /// a + b.
    #[allow(clippy::should_implement_trait)]
    pub fn add(&self, o: &Closed) -> Closed {
        let mut c = self.clone();
        for (b, r) in &o.terms {
            c.add_term(b.clone(), r.clone());
        }
        c
    }
    /// −a.
    #[allow(clippy::should_implement_trait)]
    pub fn neg(&self) -> Closed {
        Closed {
            terms: self
                .terms
                .iter()
                .map(|(b, r)| (b.clone(), r.neg()))
                .collect(),
        }
    }
    /// a − b.
    #[allow(clippy::should_implement_trait)]
    pub fn sub(&self, o: &Closed) -> Closed {
        self.add(&o.neg())
    }
    /// a·b.
    #[allow(clippy::should_implement_trait)]
    pub fn mul(&self, o: &Closed) -> Closed {
        let mut c = Closed::zero();
        for (b1, r1) in &self.terms {
            for (b2, r2) in &o.terms {
                let e = b1.two().add(&b2.two());
                let (b, f) = Basis::normalize(b1.pi + b2.pi, &e);
                c.add_term(b, r1.mul(r2).mul(&RatFunc::constant(f)));
            }
        }
        c
    }
    /// r·a.
    pub fn scale(&self, r: &RatFunc) -> Closed {
        self.mul(&Closed::ratfunc(r.clone()))
    }
    /// 1/a when a is a single term (a unit of the ring); `None` otherwise.
    pub fn inv_monomial(&self) -> Option<Closed> {
        if self.terms.len() != 1 {
            return None;
        }
        let (b, r) = self.terms.iter().next()?;
        let inv_r = RatFunc::constant(Rational::from(1)).checked_div(r)?;
        let (nb, f) = Basis::normalize(-b.pi, &b.two().scale(&Rational::from(-1)));
        let mut c = Closed::zero();
        c.add_term(nb, inv_r.mul(&RatFunc::constant(f)));
        Some(c)
    }
    /// The lcm of the coefficients' denominators (monic).
    pub fn common_denominator(&self) -> Poly {
        self.terms
            .values()
            .fold(Poly::constant(Rational::from(1)), |l, r| {
                let g = l.gcd(r.den());
                l.mul(r.den()).divrem(&g).0.monic()
            })
    }
    /// The rational roots of the denominators: where this constant has a pole.
    pub fn poles(&self) -> Vec<Rational> {
        self.common_denominator()
            .rational_roots()
            .0
            .into_iter()
            .map(|(r, _)| r)
            .collect()
    }

    /// Whether every power of 2 in this constant is in Q(√2) at integer n (2^(n/4) at n = 1 is
    /// not), so that [`Closed::eval_exact`] applies.
    pub fn in_qsqrt2_at(&self, n: i64) -> bool {
        let nq = Rational::from(n);
        self.terms
            .keys()
            .all(|b| (b.two().eval(&nq) * 2u32).denom() == &1u32)
    }

    /// The exact value at integer n, by π power: Σ over π^p of an element of Q(√2).
    ///
    /// # Errors
    /// [`Pole`] where a denominator vanishes.
    pub fn eval_exact(&self, n: i64) -> Result<BTreeMap<i32, QSqrt2<Rational>>, Pole> {
        let nq = Rational::from(n);
        let mut out: BTreeMap<i32, QSqrt2<Rational>> = BTreeMap::new();
        for (b, r) in &self.terms {
            let v = r.eval(&nq).ok_or(Pole)?;
            let x = QSqrt2::pow2_half(twice_integer(&b.two().eval(&nq))).scale(&v);
            let e = out.entry(b.pi).or_insert_with(QSqrt2::zero);
            *e = e.add(&x);
        }
        out.retain(|_, v| !v.is_zero());
        Ok(out)
    }

    /// The limit at integer n = r where the denominators vanish to first order, by l'Hôpital:
    /// with D the common denominator and N = D·self, the limit is N′(r)/D′(r), where
    /// d/dn 2^(an+b) = a·ln 2·2^(an+b) brings in ln 2. By π power.
    ///
    /// # Errors
    /// [`Pole`] if N(r) ≠ 0 (a true pole) or D has a multiple zero at r.
    pub fn limit_exact(&self, r: i64) -> Result<BTreeMap<i32, WithLn2<Rational>>, Pole> {
        let d = self.common_denominator();
        let rq = Rational::from(r);
        let dd = d.derivative().eval(&rq);
        if dd.cmp0().is_eq() {
            return Err(Pole);
        }
        let mut value: BTreeMap<i32, QSqrt2<Rational>> = BTreeMap::new();
        let mut deriv: BTreeMap<i32, WithLn2<Rational>> = BTreeMap::new();
        for (b, rf) in &self.terms {
            let p = rf.num().mul(&d.divrem(rf.den()).0);
            let two = QSqrt2::pow2_half(twice_integer(&b.two().eval(&rq)));
            let at = two.scale(&p.eval(&rq));
            let v = value.entry(b.pi).or_insert_with(QSqrt2::zero);
            *v = v.add(&at);
            // (P·2^e)′ = P′·2^e + P·a·ln 2·2^e
            let alg = two.scale(&p.derivative().eval(&rq));
            let ln2 = two.scale(&Rational::from(&p.eval(&rq) * &b.two_a));
            let e = deriv
                .entry(b.pi)
                .or_insert_with(|| WithLn2::algebraic(QSqrt2::zero()));
            *e = e.add(&WithLn2::new(alg, ln2));
        }
        if value.values().any(|v| !v.is_zero()) {
            return Err(Pole);
        }
        let dd = QSqrt2::rational(dd);
        Ok(deriv
            .into_iter()
            .map(|(k, v)| (k, v.div_algebraic(&dd).expect("D′(r) ≠ 0")))
            .collect())
    }

    /// The value at real n (exact rational) as a float of `prec` bits (numeric evidence, no bound).
    pub fn eval_float(&self, n: &Rational, prec: u32) -> Option<Float> {
        let mut acc = Float::with_val(prec, 0);
        for (b, r) in &self.terms {
            let v = r.eval(n)?;
            let two = Float::with_val(prec, b.two().eval(n)).exp2();
            let pi = Float::with_val(prec, Constant::Pi).pow(b.pi);
            acc += Float::with_val(prec, &v) * two * pi;
        }
        Some(acc)
    }
}

fn twice_integer(e: &Rational) -> i64 {
    let t = Rational::from(e * 2u32);
    assert!(*t.denom() == 1, "power of two 2^({e}) outside Q(√2)");
    t.numer().to_i64().expect("power of two within i64")
}

/// A fraction N/D of [`Closed`] values, normalized: no rational-function denominators inside
/// (cleared into polynomials), D = 1 whenever D is a single term.
#[derive(Clone, Debug)]
pub struct Canon {
    num: Closed,
    den: Closed,
}

impl Canon {
    /// N/1.
    pub fn closed(c: Closed) -> Self {
        Canon {
            num: c,
            den: Closed::int(1),
        }
        .normalized()
    }
    /// N/D.
    ///
    /// # Errors
    /// [`Pole`] when D = 0.
    pub fn fraction(num: Closed, den: Closed) -> Result<Self, Pole> {
        if den.is_zero() {
            return Err(Pole);
        }
        Ok(Canon { num, den }.normalized())
    }
    fn normalized(self) -> Canon {
        if let Some(inv) = self.den.inv_monomial() {
            return Canon {
                num: self.num.mul(&inv),
                den: Closed::int(1),
            };
        }
        // Clear rational-function denominators into polynomials, then make D's content 1.
        let l = self
            .num
            .common_denominator()
            .mul(&self.den.common_denominator());
        let lr = RatFunc::poly(l);
        let (num, den) = (self.num.scale(&lr), self.den.scale(&lr));
        let content = den
            .terms()
            .next()
            .map(|(_, r)| r.num().lead())
            .unwrap_or(Rational::from(1));
        let inv = RatFunc::constant(Rational::from(1) / content);
        Canon {
            num: num.scale(&inv),
            den: den.scale(&inv),
        }
    }
    /// The numerator.
    pub fn num(&self) -> &Closed {
        &self.num
    }
    /// The denominator (1 unless it is a sum).
    pub fn den(&self) -> &Closed {
        &self.den
    }
    /// The value as a single [`Closed`], when the denominator is 1.
    pub fn as_closed(&self) -> Option<&Closed> {
        self.den.is_one().then_some(&self.num)
    }
    /// Exact equality of the functions of n (cross-multiplication in the canonical ring).
    pub fn same(&self, o: &Canon) -> bool {
        self.num.mul(&o.den) == o.num.mul(&self.den)
    }
    /// a + b.
    #[allow(clippy::should_implement_trait)]
    pub fn add(&self, o: &Canon) -> Canon {
        Canon {
            num: self.num.mul(&o.den).add(&o.num.mul(&self.den)),
            den: self.den.mul(&o.den),
        }
        .normalized()
    }
    /// −a.
    #[allow(clippy::should_implement_trait)]
    pub fn neg(&self) -> Canon {
        Canon {
            num: self.num.neg(),
            den: self.den.clone(),
        }
    }
    /// a·b.
    #[allow(clippy::should_implement_trait)]
    pub fn mul(&self, o: &Canon) -> Canon {
        Canon {
            num: self.num.mul(&o.num),
            den: self.den.mul(&o.den),
        }
        .normalized()
    }
    /// a/b.
    ///
    /// # Errors
    /// [`Pole`] when b = 0 identically.
    pub fn div(&self, o: &Canon) -> Result<Canon, Pole> {
        Canon::fraction(self.num.mul(&o.den), self.den.mul(&o.num))
    }
    /// N and D rescaled for display so that their rational contents form one lowest-terms ratio:
    /// (n+2)(n+4) over 8π(n + 2^(−n/2)) rather than (n+2)(n+4)/8 over π(n + 2^(−n/2)).
    pub fn display_pair(&self) -> (Closed, Closed) {
        let (cn, cd) = (closed_content(&self.num), closed_content(&self.den));
        let ratio = Rational::from(&cn / &cd);
        let num = self
            .num
            .scale(&RatFunc::constant(Rational::from(ratio.numer() / &cn)));
        let den = self
            .den
            .scale(&RatFunc::constant(Rational::from(ratio.denom() / &cd)));
        (num, den)
    }
    /// The n excluded because a denominator vanishes there (rational roots).
    pub fn poles(&self) -> Vec<Rational> {
        let mut p = self.num.poles();
        p.extend(self.den.poles());
        // Zeros of a polynomial denominator D (when D is a rational function of n alone).
        if let Some(r) = self.den.as_ratfunc() {
            p.extend(r.num().rational_roots().0.into_iter().map(|(x, _)| x));
        }
        p.sort();
        p.dedup();
        p
    }
}

/// Writes a constant the way a derivation would: common denominator factored into linear factors,
/// rational content and π pulled out front: `8π(n + 2^(−n/2))/((n+2)(n+4))`, `(n+1)/(2π)`.
impl fmt::Display for Closed {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&render_closed(self).0)
    }
}

impl fmt::Display for Canon {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.den.is_one() {
            return f.write_str(&render_closed(&self.num).0);
        }
        let (num, den) = self.display_pair();
        let (n, n_atomic) = render_closed(&num);
        let (d, d_atomic) = render_closed(&den);
        let n = if n_atomic || !is_compound(&n) {
            n
        } else {
            format!("({n})")
        };
        let d = if d_atomic { d } else { format!("({d})") };
        write!(f, "{n}/{d}")
    }
}

/// Numerator polynomials over the common denominator, with powers of two that divide a constant
/// coefficient moved into the exponent (1/4·2^(−n/2) is shown as 2^(−(n+4)/2)).
fn display_parts(c: &Closed, common_pi: i32) -> (Poly, Vec<(Basis, Poly)>) {
    let den = c.common_denominator();
    let parts = c
        .terms()
        .map(|(b, r)| {
            let mut p = r.num().mul(&den.divrem(r.den()).0);
            let mut b = Basis {
                pi: b.pi - common_pi,
                ..b.clone()
            };
            if let Some(k) = p.as_constant().filter(|_| b.two_a.cmp0().is_ne()) {
                let twos = k.denom().find_one(0).unwrap_or(0);
                if twos > 0 && Integer::from(k.denom() >> twos) == 1 {
                    p = Poly::constant(Rational::from(&k << twos));
                    b.two_b = Rational::from(&b.two_b - twos);
                }
            }
            (b, p)
        })
        .collect();
    (den, parts)
}

/// The rational content of a constant as displayed: gcd of the numerator coefficients over the
/// lcm of their denominators, signed so that the first displayed term is positive.
fn content(parts: &[(Basis, Poly)]) -> Rational {
    let mut g_num = Integer::new();
    let mut l_den = Integer::from(1);
    for (_, p) in parts {
        for x in p.coeffs() {
            g_num.gcd_mut(x.numer());
            l_den.lcm_mut(x.denom());
        }
    }
    if g_num == 0 {
        return Rational::from(1);
    }
    let c = Rational::from((g_num, l_den));
    if parts.last().is_some_and(|(_, p)| p.lead().cmp0().is_lt()) {
        -c
    } else {
        c
    }
}

fn common_pi(c: &Closed) -> i32 {
    let pis: Vec<i32> = c.terms().map(|(b, _)| b.pi).collect();
    if pis.iter().all(|&p| p == pis[0]) {
        pis[0]
    } else {
        0
    }
}

/// The content of a constant (see [`content`]).
fn closed_content(c: &Closed) -> Rational {
    if c.is_zero() {
        return Rational::from(1);
    }
    content(&display_parts(c, common_pi(c)).1)
}

/// Whether a rendered factor is a sum or difference (needs parentheses when juxtaposed).
fn is_compound(s: &str) -> bool {
    let mut depth = 0i32;
    for (i, ch) in s.char_indices() {
        match ch {
            '(' => depth += 1,
            ')' => depth -= 1,
            '+' | '−' if depth == 0 && i > 0 => return true,
            ' ' if depth == 0 => return true,
            _ => {}
        }
    }
    false
}

/// The rendered text and whether it is a single factor (needs no parentheses as a divisor).
fn render_closed(c: &Closed) -> (String, bool) {
    if c.is_zero() {
        return ("0".into(), true);
    }
    let pi = common_pi(c);
    let (den, mut parts) = display_parts(c, pi);
    let content = content(&parts);
    let inv = Rational::from(1) / &content;
    for (_, p) in parts.iter_mut() {
        *p = p.scale(&inv);
    }
    parts.reverse();
    let mut inner = String::new();
    for (i, (b, p)) in parts.iter().enumerate() {
        let t = render_term(b, p);
        match (i, t.strip_prefix('−')) {
            (0, _) => inner.push_str(&t),
            (_, Some(rest)) => {
                inner.push_str(" − ");
                inner.push_str(rest);
            }
            (_, None) => {
                inner.push_str(" + ");
                inner.push_str(&t);
            }
        }
    }
    let (cn, cd) = (content.numer().clone(), content.denom().clone());
    let mut front = String::new();
    if cn == -1 {
        front.push('−');
    } else if cn != 1 {
        front.push_str(&fmt_int(&cn));
    }
    if pi > 0 {
        front.push_str(&pi_text(pi));
    }
    let numer = if inner == "1" {
        if front.is_empty() || front == "−" {
            format!("{front}1")
        } else {
            front.clone()
        }
    } else if front.is_empty() || front == "−" {
        if front == "−" && is_compound(&inner) {
            format!("−({inner})")
        } else {
            format!("{front}{inner}")
        }
    } else if is_compound(&inner) || inner.starts_with(|ch: char| ch.is_ascii_digit()) {
        format!("{front}({inner})")
    } else {
        format!("{front}{inner}")
    };
    let mut pieces: Vec<String> = Vec::new();
    if cd != 1 {
        pieces.push(cd.to_string());
    }
    if pi < 0 {
        pieces.push(pi_text(-pi));
    }
    let factors = factor_text(&den);
    let n_factors = factors.matches('(').count();
    if !factors.is_empty() {
        pieces.push(factors);
    }
    if pieces.is_empty() {
        let atomic = !is_compound(&numer) && !numer.contains('/');
        return (numer, atomic);
    }
    let den_s = pieces.concat();
    let den_s = if pieces.len() > 1 || n_factors > 1 {
        format!("({den_s})")
    } else {
        den_s
    };
    let numer = if is_compound(&numer) && !numer.starts_with("−(") {
        format!("({numer})")
    } else {
        numer
    };
    (format!("{numer}/{den_s}"), false)
}

fn fmt_int(v: &Integer) -> String {
    if *v < 0 {
        format!("−{}", Integer::from(-v))
    } else {
        v.to_string()
    }
}

fn pi_text(k: i32) -> String {
    match k {
        0 => String::new(),
        1 => "π".into(),
        k => format!("π^{k}"),
    }
}

fn render_term(b: &Basis, p: &Poly) -> String {
    let mut s = String::new();
    let two = b.two();
    let has_two = !two.is_zero();
    let pi = pi_text(b.pi);
    let poly_s = factor_text_poly(p);
    let is_one = poly_s == "1";
    let is_neg_one = poly_s == "−1";
    if !(is_one || is_neg_one) || (!has_two && pi.is_empty()) {
        s.push_str(&poly_s);
    } else if is_neg_one {
        s.push('−');
    }
    s.push_str(&pi);
    if has_two {
        if !(is_one || is_neg_one) {
            s.push('·');
        }
        if two.is_atomic() {
            s.push_str(&format!("2^{two}"))
        } else {
            s.push_str(&format!("2^({two})"))
        }
    }
    s
}

/// A polynomial as a product of linear factors where it splits over Q: `(n+2)(n+4)`, `n+1`, `3`.
fn factor_text_poly(p: &Poly) -> String {
    if p.degree().unwrap_or(0) <= 1 {
        return p.to_string().replace(' ', "");
    }
    let (roots, rest) = p.rational_roots();
    if roots.is_empty() || rest.degree() != Some(0) {
        return p.to_string();
    }
    let lead = rest.lead();
    let mut s = if lead == 1 {
        String::new()
    } else if lead == -1 {
        "−".into()
    } else {
        lead.to_string()
    };
    for (r, m) in roots {
        let f = Poly::linear(Rational::from(1), -r)
            .to_string()
            .replace(' ', "");
        for _ in 0..m {
            s.push_str(&format!("({f})"));
        }
    }
    s
}

/// The common denominator as text; empty for 1.
fn factor_text(d: &Poly) -> String {
    if d.degree() == Some(0) {
        return String::new();
    }
    let s = factor_text_poly(d);
    if s.starts_with('(') || d.degree() == Some(0) {
        s
    } else {
        format!("({s})")
    }
}
