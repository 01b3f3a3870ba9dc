//! Integrals in any variable, decided by the substitutions people use: x = cos θ, u = (1+t)/2,
//! h = θ/2, c = cos h and their inverses.
//!
//! An integrand here is a sum of terms c(n)·Π bᵢ^eᵢ⁽ⁿ⁾ whose bases are affine in the variable v
//! (`a + b·v`) or in a cosine or sine of a rational multiple of it (`a + b·cos(k·v)`), with
//! exponents affine in n. Every such integral over bounds in the class reduces, term by term, to
//! a sum of power integrals
//!
//! ```text
//!     c(n) · ∫_{z₀}^{z₁} z^s(n) dz  =  c(n) · (z₁^(s+1) − z₀^(s+1)) / (s + 1),   s ≠ −1,
//! ```
//!
//! with z₀, z₁ ∈ Q(√2), z ≥ 0 on the interval (z₀ = 0 needs s + 1 > 0):
//!
//! 1. **angles** — ψ = k₀·v, where k₀ is the argument of the factors raised to a power that is
//!    not a natural number (all must share it), or the rational gcd of all arguments. Every other
//!    cos(jψ), sin(jψ) is a Chebyshev polynomial in cos ψ and sin ψ. A monomial cosⁱψ·sinʲψ with
//!    j odd takes w = cos ψ (sin ψ dψ = −dw, sin²ψ = 1 − w²), with i odd w = sin ψ; with both
//!    even and no power factor it is rewritten in cos 2ψ and reduced again; cos⁰·sin⁰ integrates
//!    to the length of the interval. The interval is split where w turns (cos at multiples of π,
//!    sin at odd multiples of π/2), so w is monotonic on each piece.
//! 2. **affine bases** — in the variable w, the factors with a power that is not a natural
//!    number must share one root r (a + b·w = b·(w − r)); z = σ·(w − r), with σ = ±1 chosen so
//!    that z ≥ 0 on the interval (a base that changes sign there is refused: it is not real for
//!    non-integer n). The other factors are a polynomial in w, hence in z.
//!
//! What is outside — two different power bases (a Beta integral such as ∫ x^n (1−x)^n dx),
//! ∫ cosⁿθ dθ without an odd sine, bounds such as π/6 whose cosine √3/2 is not in Q(√2), powers
//! 3ⁿ — is refused with the reason, and the checker falls back to a weaker strength.

use std::collections::BTreeMap;

use rug::Rational;
use rug::ops::Pow;

use super::affine::Affine;
use super::constant::Closed;
use super::poly::Poly;
use super::side::Sides;
use super::term::OutOfClass;
use crate::exact::QSqrt2;

/// A number a + b√2.
pub type Surd = QSqrt2<Rational>;

/// The largest angle bound, in multiples of π.
const MAX_TURNS: u32 = 64;

fn out(msg: impl Into<String>) -> OutOfClass {
    OutOfClass(msg.into())
}

/// The base of a factor, in the integration variable v.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Base {
    /// a + b·v (b ≠ 0).
    Lin(Rational, Rational),
    /// a + b·cos(k·v) (b ≠ 0, k > 0).
    Cos(Rational, Rational, Rational),
    /// a + b·sin(k·v) (b ≠ 0, k > 0).
    Sin(Rational, Rational, Rational),
}

impl Base {
    /// The variable v itself, as the affine base 0 + 1·v.
    ///
    /// ```
    /// use brdfnorm::symbolic::Affine;
    /// use brdfnorm::symbolic::substitution::{Base, Form};
    /// let x = Form::power(Base::var(), Affine::constant(1));
    /// assert!(x.is_polynomial_var() && !x.is_angular());
    /// ```
    pub fn var() -> Base {
        Base::Lin(Rational::new(), Rational::from(1))
    }
    fn is_trig(&self) -> bool {
        !matches!(self, Base::Lin(..))
    }
}

/// Σ c(n)·Π baseᵉ⁽ⁿ⁾: the integrand (or bracketed function) of the class.
#[derive(Clone, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Form {
    terms: BTreeMap<BTreeMap<Base, Affine>, Closed>,
}

impl Form {
    /// The constant c (no factor depends on the variable).
    ///
    /// ```
    /// use brdfnorm::symbolic::{Closed, substitution::Form};
    /// assert_eq!(Form::constant(Closed::pi_pow(1)).as_constant(), Some(Closed::pi_pow(1)));
    /// ```
    pub fn constant(c: Closed) -> Form {
        let mut f = Form::default();
        f.add_term(BTreeMap::new(), c);
        f
    }
    /// base^e with coefficient 1 (the constant 1 when e = 0).
    ///
    /// ```
    /// use brdfnorm::symbolic::{Affine, Closed};
    /// use brdfnorm::symbolic::substitution::{Base, Form};
    /// // cosⁿθ: the base 0 + 1·cos(1·θ).
    /// let c = Form::power(Base::Cos(0.into(), 1.into(), 1.into()), Affine::n());
    /// assert!(c.is_angular());
    /// assert_eq!(Form::power(Base::var(), Affine::constant(0)), Form::constant(Closed::int(1)));
    /// ```
    pub fn power(b: Base, e: Affine) -> Form {
        let mut p = BTreeMap::new();
        if !e.is_zero() {
            p.insert(b, e);
        }
        let mut f = Form::default();
        f.add_term(p, Closed::int(1));
        f
    }
    fn add_term(&mut self, p: BTreeMap<Base, Affine>, c: Closed) {
        if c.is_zero() {
            return;
        }
        let sum = match self.terms.remove(&p) {
            Some(o) => o.add(&c),
            None => c,
        };
        if !sum.is_zero() {
            self.terms.insert(p, sum);
        }
    }
    /// The terms, as (the bases' exponents, coefficient), each power product once.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Affine, Closed};
    /// use brdfnorm::symbolic::substitution::{Base, Form};
    /// let f = Form::power(Base::var(), Affine::n()).add(&Form::constant(Closed::int(1)));
    /// assert_eq!(f.terms().count(), 2);
    /// ```
    pub fn terms(&self) -> impl Iterator<Item = (&BTreeMap<Base, Affine>, &Closed)> {
        self.terms.iter()
    }
    /// The value, if the form does not depend on the variable.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Affine, substitution::{Base, Form}};
    /// assert_eq!(Form::power(Base::var(), Affine::n()).as_constant(), None);
    /// ```
    pub fn as_constant(&self) -> Option<Closed> {
        let mut c = Closed::zero();
        for (p, x) in &self.terms {
            if !p.is_empty() {
                return None;
            }
            c = c.add(x);
        }
        Some(c)
    }
    /// The sum; equal power products merge.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Affine, Closed, substitution::{Base, Form}};
    /// let x = Form::power(Base::var(), Affine::n());
    /// assert_eq!(x.add(&x), x.scale(&Closed::int(2)));
    /// ```
    #[allow(clippy::should_implement_trait)]
    pub fn add(&self, o: &Form) -> Form {
        let mut s = self.clone();
        for (p, c) in &o.terms {
            s.add_term(p.clone(), c.clone());
        }
        s
    }
    /// The product c·self for a constant c.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Affine, Closed, substitution::{Base, Form}};
    /// let x = Form::power(Base::var(), Affine::n());
    /// assert!(x.scale(&Closed::zero()).as_constant().unwrap().is_zero());
    /// ```
    pub fn scale(&self, c: &Closed) -> Form {
        let mut s = Form::default();
        for (p, x) in &self.terms {
            s.add_term(p.clone(), x.mul(c));
        }
        s
    }
    /// The negation −self.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Affine, substitution::{Base, Form}};
    /// let x = Form::power(Base::var(), Affine::n());
    /// assert!(x.add(&x.neg()).as_constant().unwrap().is_zero());
    /// ```
    #[allow(clippy::should_implement_trait)]
    pub fn neg(&self) -> Form {
        self.scale(&Closed::int(-1))
    }
    /// The product; exponents of equal bases add.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Affine, substitution::{Base, Form}};
    /// // vⁿ · v = v^(n+1).
    /// let v = |e: Affine| Form::power(Base::var(), e);
    /// assert_eq!(v(Affine::n()).mul(&v(Affine::constant(1))), v(Affine::n().add_const(1)));
    /// ```
    #[allow(clippy::should_implement_trait)]
    pub fn mul(&self, o: &Form) -> Form {
        let mut s = Form::default();
        for (p1, c1) in &self.terms {
            for (p2, c2) in &o.terms {
                let mut p = p1.clone();
                for (b, e) in p2 {
                    let sum = p.get(b).map_or(e.clone(), |x| x.add(e));
                    if sum.is_zero() {
                        p.remove(b);
                    } else {
                        p.insert(b.clone(), sum);
                    }
                }
                s.add_term(p, c1.mul(c2));
            }
        }
        s
    }
    /// The reciprocal of a single term c·Π bᵢ^eᵢ whose coefficient is a unit of the constants:
    /// (1/c)·Π bᵢ^(−eᵢ).
    ///
    /// # Errors
    /// [`OutOfClass`] for a sum of terms (a rational function of the variable), or a coefficient
    /// that is itself a sum.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Affine, Closed, substitution::{Base, Form}};
    /// let v = |e: Affine| Form::power(Base::var(), e);
    /// assert_eq!(v(Affine::constant(2)).recip().unwrap(), v(Affine::constant(-2)));
    /// assert!(v(Affine::n()).add(&Form::constant(Closed::int(1))).recip().is_err());
    /// ```
    pub fn recip(&self) -> Result<Form, OutOfClass> {
        let mut it = self.terms.iter();
        let (Some((p, c)), None) = (it.next(), it.next()) else {
            return Err(out(
                "division by a sum of functions of the integration variable",
            ));
        };
        let inv = c
            .inv_monomial()
            .ok_or_else(|| out("division by a sum inside a coefficient"))?;
        let q: BTreeMap<Base, Affine> = p
            .iter()
            .map(|(b, e)| (b.clone(), e.scale(&Rational::from(-1))))
            .collect();
        let mut f = Form::default();
        f.add_term(q, inv);
        Ok(f)
    }
    /// self^e: for a single term with coefficient 1 the exponents multiply,
    /// (Π bᵢ^eᵢ)^e = Π bᵢ^(eᵢe); a sum that is one affine base a + b·X (X = v, cos kv or
    /// sin kv) becomes the factor (a + b·X)^e.
    ///
    /// # Errors
    /// [`OutOfClass`] for a power of another sum, or an exponent that would be quadratic in n.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Affine, Closed, substitution::{Base, Form}};
    /// let v = Form::power(Base::var(), Affine::constant(1));
    /// // (v²)^(n/2) = vⁿ; (1 + v)ⁿ is the factor with base 1 + 1·v; (vⁿ)ⁿ is outside.
    /// let sq = v.mul(&v);
    /// assert_eq!(sq.pow(&Affine::frac(1, 0, 2)).unwrap(), Form::power(Base::var(), Affine::n()));
    /// let one_plus = v.add(&Form::constant(Closed::int(1))).pow(&Affine::n()).unwrap();
    /// assert_eq!(one_plus, Form::power(Base::Lin(1.into(), 1.into()), Affine::n()));
    /// assert!(Form::power(Base::var(), Affine::n()).pow(&Affine::n()).is_err());
    /// ```
    pub fn pow(&self, e: &Affine) -> Result<Form, OutOfClass> {
        let mut it = self.terms.iter();
        if let (Some((p, c)), None) = (it.next(), it.next())
            && c.is_one()
        {
            let mut q = BTreeMap::new();
            for (b, x) in p {
                let prod = match (x.as_constant(), e.as_constant()) {
                    (_, Some(k)) => x.scale(k),
                    (Some(k), None) => e.scale(k),
                    _ => return Err(out("an exponent quadratic in n")),
                };
                if !prod.is_zero() {
                    q.insert(b.clone(), prod);
                }
            }
            let mut f = Form::default();
            f.add_term(q, Closed::int(1));
            return Ok(f);
        }
        if let Some(b) = self.as_base() {
            return Ok(Form::power(b, e.clone()));
        }
        Err(out("a power of a sum that is not affine in the variable"))
    }
    /// The form as a single affine base a + b·X (X = v, cos kv or sin kv), if it is one.
    fn as_base(&self) -> Option<Base> {
        let mut a = Rational::new();
        let mut lin: Option<(Base, Rational)> = None;
        for (p, c) in &self.terms {
            let r = c.as_ratfunc()?.as_constant()?;
            if p.is_empty() {
                a = r;
                continue;
            }
            if p.len() != 1 || lin.is_some() {
                return None;
            }
            let (b, e) = p.iter().next()?;
            if e.as_constant() != Some(&Rational::from(1)) {
                return None;
            }
            let unit = match b {
                Base::Lin(x, y) if x.is_zero() && *y == 1 => b.clone(),
                Base::Cos(x, y, _) | Base::Sin(x, y, _) if x.is_zero() && *y == 1 => b.clone(),
                _ => return None,
            };
            lin = Some((unit, r));
        }
        let (unit, b) = lin?;
        Some(match unit {
            Base::Lin(..) => Base::Lin(a, b),
            Base::Cos(_, _, k) => Base::Cos(a, b, k),
            Base::Sin(_, _, k) => Base::Sin(a, b, k),
        })
    }
    /// Whether any factor is trigonometric (then the variable is an angle).
    ///
    /// ```
    /// use brdfnorm::symbolic::{Affine, substitution::{Base, Form}};
    /// let s = Form::power(Base::Sin(0.into(), 1.into(), 1.into()), Affine::constant(1));
    /// assert!(s.is_angular() && !s.is_polynomial_var());
    /// ```
    pub fn is_angular(&self) -> bool {
        self.terms.keys().any(|p| p.keys().any(Base::is_trig))
    }
    /// Whether any factor is affine in the variable itself.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Affine, substitution::{Base, Form}};
    /// let t = Form::power(Base::Lin(1.into(), 1.into()), Affine::n()); // (1 + t)ⁿ
    /// assert!(t.is_polynomial_var());
    /// ```
    pub fn is_polynomial_var(&self) -> bool {
        self.terms.keys().any(|p| p.keys().any(|b| !b.is_trig()))
    }
}

/// c(n)·∫_{z₀}^{z₁} z^s dz.
#[derive(Clone, Debug, PartialEq)]
pub struct PowerPart {
    /// The coefficient.
    pub coef: Closed,
    /// The exponent.
    pub s: Affine,
    /// Lower bound (z ≥ 0 on the interval unless s is an integer).
    pub z0: Surd,
    /// Upper bound.
    pub z1: Surd,
    /// The part as an antiderivative in the integral's own variable v: `(c, z)` for the term
    /// c·z(v)^(s+1)/(s+1), where z(v) is the base the part integrates over; set on the first
    /// piece of an interval cut where w turns (the later pieces repeat the same term), so that
    /// the terms of all parts with one sum to an antiderivative of the integrand.
    pub anti: Option<(Closed, Base)>,
}

/// cos(rπ) in Q(√2), if it lies there: for r a multiple of 1/4 or 1/3 (after reducing r mod 2);
/// `None` otherwise (cos(π/6) = √3/2 is not in Q(√2)).
///
/// ```
/// use brdfnorm::symbolic::substitution::cos_pi;
/// use rug::Rational;
/// assert_eq!(cos_pi(&Rational::from((1, 4))).unwrap().to_string(), "1/2·√2");
/// assert_eq!(cos_pi(&Rational::from((7, 3))).unwrap().to_string(), "1/2"); // cos(π/3)
/// assert_eq!(cos_pi(&Rational::from((1, 6))), None);
/// ```
pub fn cos_pi(r: &Rational) -> Option<Surd> {
    // Reduce r to [0, 2).
    let two = Rational::from(2);
    let q = Rational::from(r / &two).floor();
    let r = r - q * &two;
    let half_sqrt2 = Surd::new(Rational::new(), Rational::from((1, 2)));
    let table: [(Rational, Surd); 12] = [
        (Rational::from(0), Surd::one()),
        (Rational::from((1, 4)), half_sqrt2.clone()),
        (
            Rational::from((1, 3)),
            Surd::rational(Rational::from((1, 2))),
        ),
        (Rational::from((1, 2)), Surd::zero()),
        (
            Rational::from((2, 3)),
            Surd::rational(Rational::from((-1, 2))),
        ),
        (Rational::from((3, 4)), half_sqrt2.neg()),
        (Rational::from(1), Surd::from_i64(-1)),
        (Rational::from((5, 4)), half_sqrt2.neg()),
        (
            Rational::from((4, 3)),
            Surd::rational(Rational::from((-1, 2))),
        ),
        (Rational::from((3, 2)), Surd::zero()),
        (
            Rational::from((5, 3)),
            Surd::rational(Rational::from((1, 2))),
        ),
        (Rational::from((7, 4)), half_sqrt2.clone()),
    ];
    table.iter().find(|(k, _)| *k == r).map(|(_, v)| v.clone())
}

/// sin(rπ) = cos((1/2 − r)π), in Q(√2) when it lies there.
///
/// ```
/// use brdfnorm::symbolic::substitution::sin_pi;
/// use rug::Rational;
/// assert_eq!(sin_pi(&Rational::from((3, 4))).unwrap().to_string(), "1/2·√2");
/// assert_eq!(sin_pi(&Rational::from((3, 2))).unwrap().to_string(), "−1");
/// ```
pub fn sin_pi(r: &Rational) -> Option<Surd> {
    cos_pi(&(Rational::from((1, 2)) - r.clone()))
}

/// k when v = 2^k exactly (k an integer of either sign); `None` for anything else, including
/// v ≤ 0.
///
/// ```
/// use brdfnorm::symbolic::substitution::pow2_exponent;
/// use rug::Rational;
/// assert_eq!(pow2_exponent(&Rational::from((1, 8))), Some(-3));
/// assert_eq!(pow2_exponent(&Rational::from((3, 4))), None);
/// assert_eq!(pow2_exponent(&Rational::from(-2)), None);
/// ```
pub fn pow2_exponent(v: &Rational) -> Option<i64> {
    let (q, k) = (v.cmp0().is_gt()).then(|| split_two(v))?;
    (q == 1).then_some(k)
}

/// v > 0 rational as q·2^k with q free of factors 2.
fn split_two(v: &Rational) -> (Rational, i64) {
    let mut num = v.numer().clone();
    let mut den = v.denom().clone();
    let mut k = 0i64;
    let tz = num.find_one(0).unwrap_or(0);
    num >>= tz;
    k += tz as i64;
    let tz = den.find_one(0).unwrap_or(0);
    den >>= tz;
    k -= tz as i64;
    (Rational::from((num, den)), k)
}

/// v^e as a constant of the class, for a rational v > 0: 2^(k·e) when v = 2^k, and vᵐ for a
/// constant integer exponent |m| ≤ 64.
///
/// # Errors
/// [`OutOfClass`] for 3ⁿ and the like (only powers of 2 may have exponents in n).
///
/// ```
/// use brdfnorm::symbolic::{Affine, Closed, substitution::rational_pow};
/// use rug::Rational;
/// // (1/4)^(n/2) = 2^(−n); (3/2)² = 9/4; 3ⁿ is outside.
/// let q = rational_pow(&Rational::from((1, 4)), &Affine::frac(1, 0, 2)).unwrap();
/// assert_eq!(q, Closed::two_pow(&Affine::frac(-1, 0, 1)));
/// let sq = rational_pow(&Rational::from((3, 2)), &Affine::constant(2)).unwrap();
/// assert_eq!(sq, Closed::rational(Rational::from((9, 4))));
/// assert!(rational_pow(&Rational::from(3), &Affine::n()).is_err());
/// ```
pub fn rational_pow(v: &Rational, e: &Affine) -> Result<Closed, OutOfClass> {
    debug_assert!(v.cmp0().is_gt());
    let (q, k) = split_two(v);
    if q == 1 {
        return Ok(Closed::two_pow(&e.scale(&Rational::from(k))));
    }
    match e.as_constant() {
        Some(m) if *m.denom() == 1 && m.numer().to_i64().is_some_and(|m| m.abs() <= 64) => {
            let m = m.numer().to_i64().expect("small");
            let p = v.clone().pow(m.unsigned_abs() as u32);
            Ok(Closed::rational(if m < 0 { p.recip() } else { p }))
        }
        _ => Err(out(format!(
            "{v} to the power {e} (only powers of 2 have exponents in n)"
        ))),
    }
}

fn natural(e: &Affine) -> Option<u32> {
    let k = e.as_constant()?;
    (*k.denom() == 1 && k.cmp0().is_ge())
        .then(|| k.numer().to_u32())
        .flatten()
        .filter(|&k| k <= 64)
}

fn integer(e: &Affine) -> Option<i64> {
    let k = e.as_constant()?;
    (*k.denom() == 1)
        .then(|| k.numer().to_i64())
        .flatten()
        .filter(|k| k.abs() <= 64)
}

/// a + b√2 as the constant a + b·2^(1/2) of the class.
///
/// ```
/// use brdfnorm::symbolic::substitution::{Surd, surd_closed};
/// use rug::Rational;
/// let z = Surd::new(Rational::from(1), Rational::from(1)); // 1 + √2
/// assert_eq!(surd_closed(&z).eval_exact(0).unwrap()[&0], z);
/// ```
pub fn surd_closed(z: &Surd) -> Closed {
    Closed::rational(z.a().clone())
        .add(&Closed::rational(z.b().clone()).mul(&Closed::two_pow(&Affine::frac(0, 1, 2))))
}

/// z^e for z ∈ Q(√2), as a constant of the class: exactly for a constant integer e (|e| ≤ 64);
/// for other e, a positive rational or a positive multiple of √2 (b√2 = b·2^(1/2)).
///
/// # Errors
/// [`OutOfClass`] when z^e is not in the class: a negative z to a non-integer power (not real),
/// 0 to a non-integer power (the caller handles it), a negative power of 0, or (1 + √2)ⁿ.
///
/// ```
/// use brdfnorm::symbolic::{Affine, Closed, substitution::{Surd, surd_pow}};
/// use rug::Rational;
/// // (√2)ⁿ = 2^(n/2); (1 + √2)² = 3 + 2√2; (1 + √2)ⁿ is outside.
/// let r = surd_pow(&Surd::sqrt2(), &Affine::n()).unwrap();
/// assert_eq!(r, Closed::two_pow(&Affine::frac(1, 0, 2)));
/// let z = Surd::new(Rational::from(1), Rational::from(1));
/// let sq = surd_pow(&z, &Affine::constant(2)).unwrap();
/// assert_eq!(sq.eval_exact(0).unwrap()[&0].to_string(), "3 + 2·√2");
/// assert!(surd_pow(&z, &Affine::n()).is_err());
/// ```
pub fn surd_pow(z: &Surd, e: &Affine) -> Result<Closed, OutOfClass> {
    if let Some(m) = integer(e) {
        let p = z
            .powi(m)
            .map_err(|_| out("a negative power of 0 (a pole at the bound)"))?;
        return Ok(surd_closed(&p));
    }
    if z.is_zero() {
        return Err(out("0 to a power"));
    }
    if z.signum().is_lt() {
        return Err(out(format!(
            "a negative value to the power {e}: not real for non-integer n"
        )));
    }
    if z.b().is_zero() {
        return rational_pow(z.a(), e);
    }
    if z.a().is_zero() {
        // b√2 = b·2^(1/2)
        return Ok(rational_pow(z.b(), e)?.mul(&Closed::two_pow(&e.scale(&Rational::from((1, 2))))));
    }
    Err(out(format!("({z}) to the power {e}")))
}

/// c(n)·∫_{z₀}^{z₁} z^s dz = c(n)·(z₁^(s+1) − z₀^(s+1))/(s + 1) as a constant, recording s ≠ −1
/// and, when z₀ or z₁ is 0, s + 1 > 0 in `sides`.
///
/// # Errors
/// [`OutOfClass`] for s ≡ −1 (a logarithm), a constant exponent that diverges at 0, or a bound
/// whose power is outside the class.
///
/// ```
/// use brdfnorm::symbolic::{Affine, Closed, Sides};
/// use brdfnorm::symbolic::substitution::{PowerPart, Surd, power_integral};
/// use rug::Rational;
/// // ∫_{1/2}^{1} z^(n/2) dz = 2(1 − 2^(−(n+2)/2))/(n+2), blinn-phong's E/(4π);
/// // at n = 1: (8/3 − 2√2/3)/4 = 2/3 − √2/6.
/// let (z0, z1) = (Surd::rational(Rational::from((1, 2))), Surd::one());
/// let p = PowerPart { coef: Closed::int(1), s: Affine::frac(1, 0, 2), z0, z1, anti: None };
/// let v = power_integral(&p, &mut Sides::new()).unwrap();
/// assert_eq!(v.eval_exact(1).unwrap()[&0].to_string(), "2/3 − 1/6·√2");
/// ```
pub fn power_integral(p: &PowerPart, sides: &mut Sides) -> Result<Closed, OutOfClass> {
    let t = p.s.add_const(1);
    if t.is_zero() {
        return Err(out("∫ z⁻¹ dz is a logarithm, outside the symbolic class"));
    }
    sides.nonzero(&t);
    let at = |z: &Surd, sides: &mut Sides| -> Result<Closed, OutOfClass> {
        if z.is_zero() {
            match t.as_constant() {
                Some(k) if k.cmp0().is_gt() => {}
                Some(_) => return Err(out("the integral diverges at 0")),
                None => sides.positive(&t),
            }
            return Ok(Closed::zero());
        }
        surd_pow(z, &t)
    };
    let diff = at(&p.z1, sides)?.sub(&at(&p.z0, sides)?);
    let inv = super::RatFunc::constant(Rational::from(1))
        .checked_div(&super::RatFunc::poly(t.to_poly()))
        .ok_or_else(|| out("division by 0 in the power rule"))?;
    Ok(p.coef.mul(&diff).scale(&inv))
}

/// The polynomial (a + b·w)^m.
fn lin_pow(a: &Rational, b: &Rational, m: u32) -> Poly {
    let base = Poly::from_coeffs(vec![a.clone(), b.clone()]);
    (0..m).fold(Poly::constant(Rational::from(1)), |acc, _| acc.mul(&base))
}

/// Reduces c·Π (aᵢ + bᵢ w)^eᵢ over [w₀, w₁] to power integrals.
fn reduce_affine(
    coef: &Closed,
    factors: &[(Rational, Rational, Affine)],
    w0: &Surd,
    w1: &Surd,
    out_parts: &mut Vec<PowerPart>,
    w: Option<&Base>,
) -> Result<(), OutOfClass> {
    let (poly, powers): (Vec<_>, Vec<_>) =
        factors.iter().partition(|(_, _, e)| natural(e).is_some());
    let mut root: Option<Rational> = None;
    for (a, b, _) in &powers {
        let r = -a.clone() / b.clone();
        match &root {
            None => root = Some(r),
            Some(x) if *x == r => {}
            Some(_) => {
                return Err(out(
                    "powers of two different bases (a Beta-type integral, outside the class)",
                ));
            }
        }
    }
    let r = root.unwrap_or_default();
    let d0 = w0.sub(&Surd::rational(r.clone()));
    let d1 = w1.sub(&Surd::rational(r.clone()));
    let sigma: i64 = if powers.is_empty() {
        1
    } else {
        match (d0.signum(), d1.signum()) {
            (a, b) if a.is_ge() && b.is_ge() => 1,
            (a, b) if a.is_le() && b.is_le() => -1,
            _ => {
                return Err(out(
                    "a base that changes sign on the interval (not real for non-integer n)",
                ));
            }
        }
    };
    let sig = Rational::from(sigma);
    // (a + b w) = b σ z with z = σ (w − r).
    let mut k = Closed::int(sigma);
    let mut s = Affine::constant(0);
    for (_, b, e) in &powers {
        let v = Rational::from(b * &sig);
        let c = if v.cmp0().is_gt() {
            rational_pow(&v, e)?
        } else {
            let m = integer(e).ok_or_else(|| {
                out("a negative base to a non-integer power: not real for non-integer n")
            })?;
            let mag = rational_pow(&(-v), e)?;
            if m % 2 == 0 { mag } else { mag.neg() }
        };
        k = k.mul(&c);
        s = s.add(e);
    }
    // The natural powers as a polynomial in z: a + b(r + σz) = (a + b r) + bσ z.
    let mut p = Poly::constant(Rational::from(1));
    for (a, b, e) in &poly {
        let m = natural(e).expect("natural");
        p = p.mul(&lin_pow(
            &(a + Rational::from(b * &r)),
            &Rational::from(b * &sig),
            m,
        ));
    }
    let z0 = d0.scale(&sig);
    let z1 = d1.scale(&sig);
    for (j, q) in p.coeffs().iter().enumerate() {
        if q.is_zero() {
            continue;
        }
        let c = coef.mul(&k).mul(&Closed::rational(q.clone()));
        // z = σ(w − r), with w a function of the variable: v, cos(Kv) or sin(Kv).
        let z = w.map(|w| match w {
            Base::Lin(_, b) => Base::Lin(-Rational::from(&sig * &r), Rational::from(&sig * b)),
            Base::Cos(_, b, k) => Base::Cos(
                -Rational::from(&sig * &r),
                Rational::from(&sig * b),
                k.clone(),
            ),
            Base::Sin(_, b, k) => Base::Sin(
                -Rational::from(&sig * &r),
                Rational::from(&sig * b),
                k.clone(),
            ),
        });
        out_parts.push(PowerPart {
            anti: z.map(|z| (c.clone(), z)),
            coef: c,
            s: s.add_const(j as i64),
            z0: z0.clone(),
            z1: z1.clone(),
        });
    }
    Ok(())
}

/// A polynomial in C = cos ψ and S = sin ψ: exponents (i, j) to coefficients.
type TrigPoly = BTreeMap<(u32, u32), Rational>;

fn tp_mul(a: &TrigPoly, b: &TrigPoly) -> TrigPoly {
    let mut out = TrigPoly::new();
    for ((i1, j1), c1) in a {
        for ((i2, j2), c2) in b {
            let e = out.entry((i1 + i2, j1 + j2)).or_default();
            *e += Rational::from(c1 * c2);
        }
    }
    out.retain(|_, c| !c.is_zero());
    out
}

fn tp_one() -> TrigPoly {
    TrigPoly::from([((0, 0), Rational::from(1))])
}

/// cos(jψ) (or sin(jψ)) as a polynomial in C and S, by the angle-addition recurrence.
fn multiple_angle(j: u32, sine: bool) -> TrigPoly {
    // (cos kψ, sin kψ) → (cos(k+1)ψ, sin(k+1)ψ) = (C cos kψ − S sin kψ, S cos kψ + C sin kψ)
    let mut c = tp_one();
    let mut s = TrigPoly::new();
    let cc = TrigPoly::from([((1, 0), Rational::from(1))]);
    let ss = TrigPoly::from([((0, 1), Rational::from(1))]);
    for _ in 0..j {
        let mut nc = tp_mul(&cc, &c);
        for (k, v) in tp_mul(&ss, &s) {
            *nc.entry(k).or_default() -= v;
        }
        nc.retain(|_, v| !v.is_zero());
        let mut ns = tp_mul(&ss, &c);
        for (k, v) in tp_mul(&cc, &s) {
            *ns.entry(k).or_default() += v;
        }
        ns.retain(|_, v| !v.is_zero());
        c = nc;
        s = ns;
    }
    if sine { s } else { c }
}

/// The points in (ψ₀, ψ₁) (as multiples of π) where cos (or sin) turns.
fn turning_points(r0: &Rational, r1: &Rational, sine: bool) -> Vec<Rational> {
    let (lo, hi) = if r0 <= r1 { (r0, r1) } else { (r1, r0) };
    let offset = if sine {
        Rational::from((1, 2))
    } else {
        Rational::new()
    };
    // Turning points at offset + k.
    let mut k = (lo - offset.clone()).floor() + offset.clone();
    let mut pts = Vec::new();
    while k < *hi {
        if k > *lo {
            pts.push(k.clone());
        }
        k += 1;
    }
    if r0 > r1 {
        pts.reverse();
    }
    pts
}

fn rational_gcd(a: &Rational, b: &Rational) -> Rational {
    let num = a.numer().clone().gcd(b.numer());
    let den = a.denom().clone().lcm(b.denom());
    Rational::from((num, den))
}

/// Reduces c·Π trig and affine-in-trig factors over v ∈ [r₀π, r₁π] (an angle variable).
fn reduce_angle(
    coef: &Closed,
    factors: &BTreeMap<Base, Affine>,
    r0: &Rational,
    r1: &Rational,
    out_parts: &mut Vec<PowerPart>,
    depth: u32,
    scale: &Rational,
) -> Result<(), OutOfClass> {
    if depth > 8 {
        return Err(out("trigonometric powers too deep to reduce"));
    }
    let arg = |b: &Base| match b {
        Base::Cos(_, _, k) | Base::Sin(_, _, k) => k.clone(),
        Base::Lin(..) => unreachable!("angle integrands have trigonometric factors only"),
    };
    let powers: Vec<(&Base, &Affine)> = factors
        .iter()
        .filter(|(_, e)| natural(e).is_none())
        .collect();
    let k0 = if let Some((b, _)) = powers.first() {
        let k = arg(b);
        if powers.iter().any(|(b, _)| arg(b) != k) {
            return Err(out(
                "powers of trigonometric functions of different arguments",
            ));
        }
        let sine = matches!(b, Base::Sin(..));
        if powers
            .iter()
            .any(|(b, _)| matches!(b, Base::Sin(..)) != sine)
        {
            return Err(out(
                "non-integer powers of both cos and sin (a Beta-type integral, outside the class)",
            ));
        }
        k
    } else {
        factors
            .keys()
            .map(arg)
            .reduce(|a, b| rational_gcd(&a, &b))
            .unwrap_or_else(|| Rational::from(1))
    };
    let power_in_sine = powers
        .first()
        .is_some_and(|(b, _)| matches!(b, Base::Sin(..)));
    // The natural powers as a polynomial in C = cos ψ, S = sin ψ.
    let mut tp = tp_one();
    for (b, e) in factors {
        let Some(m) = natural(e) else { continue };
        let k = arg(b);
        let j = Rational::from(&k / &k0);
        if *j.denom() != 1 {
            return Err(out(
                "trigonometric arguments that are not multiples of one angle",
            ));
        }
        let j = j
            .numer()
            .to_u32()
            .filter(|&j| j <= 64)
            .ok_or_else(|| out("a multiple angle too large"))?;
        let (a, bb, sine) = match b {
            Base::Cos(a, bb, _) => (a, bb, false),
            Base::Sin(a, bb, _) => (a, bb, true),
            Base::Lin(..) => unreachable!(),
        };
        let mut f = multiple_angle(j, sine);
        for v in f.values_mut() {
            *v *= bb;
        }
        *f.entry((0, 0)).or_default() += a;
        f.retain(|_, v| !v.is_zero());
        for _ in 0..m {
            tp = tp_mul(&tp, &f);
        }
    }
    // ψ = k0·v: dv = dψ/k0, ψ from k0·r0·π to k0·r1·π.
    let (p0, p1) = (Rational::from(&k0 * r0), Rational::from(&k0 * r1));
    if p0.clone().abs() > MAX_TURNS || p1.clone().abs() > MAX_TURNS {
        return Err(out(format!(
            "an angle beyond ±{MAX_TURNS}π (the class cuts the interval at every turn)"
        )));
    }
    // The angle ψ as a multiple of the integral's own variable.
    let in_v = Rational::from(scale * &k0);
    let coef = coef.mul(&Closed::rational(k0.clone().recip()));
    let power_factors: Vec<(Rational, Rational, Affine)> = powers
        .iter()
        .map(|(b, e)| match b {
            Base::Cos(a, bb, _) | Base::Sin(a, bb, _) => (a.clone(), bb.clone(), (*e).clone()),
            Base::Lin(..) => unreachable!(),
        })
        .collect();
    for ((i, j), c) in tp {
        let c = coef.mul(&Closed::rational(c));
        let use_cos = if powers.is_empty() {
            if j % 2 == 1 {
                Some(true)
            } else if i % 2 == 1 {
                Some(false)
            } else {
                None
            }
        } else if power_in_sine {
            (i % 2 == 1).then_some(false)
        } else {
            (j % 2 == 1).then_some(true)
        };
        match use_cos {
            Some(cos_sub) => {
                // w = cos ψ: Cⁱ Sʲ dψ = −wⁱ (1−w²)^((j−1)/2) dw; w = sin ψ: Sʲ Cⁱ dψ = wʲ (1−w²)^((i−1)/2) dw.
                let (own, other) = if cos_sub { (i, j) } else { (j, i) };
                let half = (other - 1) / 2;
                let mut lins: Vec<(Rational, Rational, Affine)> = power_factors.clone();
                if own > 0 {
                    lins.push((
                        Rational::new(),
                        Rational::from(1),
                        Affine::constant(own as i64),
                    ));
                }
                if half > 0 {
                    lins.push((
                        Rational::from(1),
                        Rational::from(-1),
                        Affine::constant(half as i64),
                    ));
                    lins.push((
                        Rational::from(1),
                        Rational::from(1),
                        Affine::constant(half as i64),
                    ));
                }
                let sign = if cos_sub { -1 } else { 1 };
                let value = |r: &Rational| -> Result<Surd, OutOfClass> {
                    let v = if cos_sub { cos_pi(r) } else { sin_pi(r) };
                    v.ok_or_else(|| {
                        out(format!(
                            "{}({}π) is not in Q(√2)",
                            if cos_sub { "cos" } else { "sin" },
                            r
                        ))
                    })
                };
                let mut cuts = vec![p0.clone()];
                cuts.extend(turning_points(&p0, &p1, !cos_sub));
                cuts.push(p1.clone());
                let w_of_v = if cos_sub {
                    Base::Cos(Rational::new(), Rational::from(1), in_v.clone())
                } else {
                    Base::Sin(Rational::new(), Rational::from(1), in_v.clone())
                };
                for (i, w) in cuts.windows(2).enumerate() {
                    let (w0, w1) = (value(&w[0])?, value(&w[1])?);
                    let first = (i == 0).then_some(&w_of_v);
                    reduce_affine(
                        &c.mul(&Closed::int(sign)),
                        &lins,
                        &w0,
                        &w1,
                        out_parts,
                        first,
                    )?;
                }
            }
            None if i == 0 && j == 0 && powers.is_empty() => {
                // ∫ dψ = (p1 − p0)π: a power part with z from 0 to 1 and s = 0.
                let len = Closed::rational(Rational::from(&p1 - &p0)).mul(&Closed::pi_pow(1));
                out_parts.push(PowerPart {
                    coef: c.mul(&len),
                    s: Affine::constant(0),
                    z0: Surd::zero(),
                    z1: Surd::one(),
                    anti: Some((c, Base::Lin(Rational::new(), in_v.clone()))),
                });
            }
            None if powers.is_empty() => {
                // Both even: C² = (1 + cos 2ψ)/2, S² = (1 − cos 2ψ)/2, reduced in ψ again.
                let half = Rational::from((1, 2));
                let mut f = BTreeMap::new();
                let two = Rational::from(2);
                if i > 0 {
                    f.insert(
                        Base::Cos(half.clone(), half.clone(), two.clone()),
                        Affine::constant(i as i64 / 2),
                    );
                }
                if j > 0 {
                    f.insert(
                        Base::Cos(half.clone(), -half.clone(), two.clone()),
                        Affine::constant(j as i64 / 2),
                    );
                }
                // In the variable ψ itself: bounds p0, p1, unit argument.
                reduce_angle(&c, &f, &p0, &p1, out_parts, depth + 1, &in_v)?;
            }
            None => {
                return Err(out(if power_in_sine {
                    "a power of sin without an odd power of cos beside it (a Wallis-type integral, outside the class)"
                } else {
                    "a power of cos without an odd power of sin beside it (a Wallis-type integral, outside the class)"
                }));
            }
        }
    }
    Ok(())
}

/// The bounds of an angle integral as multiples of π, or of a plain one in Q(√2).
pub enum Bounds {
    /// v from r₀π to r₁π.
    Angle(Rational, Rational),
    /// v from w₀ to w₁.
    Plain(Surd, Surd),
}

/// The rational r when the constant is rπ (0 included); `None` otherwise.
///
/// ```
/// use brdfnorm::symbolic::{Closed, substitution::as_pi_multiple};
/// use rug::Rational;
/// let half_pi = Closed::pi_pow(1).mul(&Closed::rational(Rational::from((1, 2))));
/// assert_eq!(as_pi_multiple(&half_pi), Some(Rational::from((1, 2))));
/// assert_eq!(as_pi_multiple(&Closed::int(1)), None);
/// ```
pub fn as_pi_multiple(c: &Closed) -> Option<Rational> {
    if c.is_zero() {
        return Some(Rational::new());
    }
    let mut it = c.terms();
    let (b, r) = it.next()?;
    if it.next().is_some() || b.pi != 1 || !b.two_a.is_zero() || !b.two_b.is_zero() {
        return None;
    }
    r.as_constant()
}

/// The constant as a + b√2, if it is one: no π, and no power of 2 other than 2^(1/2).
///
/// ```
/// use brdfnorm::symbolic::{Affine, Closed, substitution::as_surd};
/// // 2^(3/2) = 2√2.
/// assert_eq!(as_surd(&Closed::two_pow(&Affine::frac(0, 3, 2))).unwrap().to_string(), "2·√2");
/// assert_eq!(as_surd(&Closed::pi_pow(1)), None);
/// ```
pub fn as_surd(c: &Closed) -> Option<Surd> {
    let mut z = Surd::zero();
    for (b, r) in c.terms() {
        let v = r.as_constant()?;
        if b.pi != 0 || !b.two_a.is_zero() {
            return None;
        }
        if b.two_b.is_zero() {
            z = z.add(&Surd::rational(v));
        } else if b.two_b == Rational::from((1, 2)) {
            z = z.add(&Surd::new(Rational::new(), v));
        } else {
            return None;
        }
    }
    Some(z)
}

/// Reduces ∫ f dv over the bounds to power integrals (module docs): their
/// [`power_integral`]s sum to the integral.
///
/// # Errors
/// [`OutOfClass`] with the reason when the integral leaves the class (two different power
/// bases, a Wallis-type ∫ cosⁿθ dθ, an angle bound beyond ±64π, a cosine not in Q(√2), …).
///
/// ```
/// use brdfnorm::symbolic::{Affine, Closed, Poly, RatFunc, Sides};
/// use brdfnorm::symbolic::substitution::{Base, Bounds, Form, power_integral, reduce};
/// use rug::Rational;
/// // ∫₀^{π/2} cosⁿθ·sin θ dθ = 1/(n+1).
/// let cos = Form::power(Base::Cos(0.into(), 1.into(), 1.into()), Affine::n());
/// let f = cos.mul(&Form::power(Base::Sin(0.into(), 1.into(), 1.into()), Affine::constant(1)));
/// let parts = reduce(&f, &Bounds::Angle(Rational::new(), Rational::from((1, 2)))).unwrap();
/// let s = &mut Sides::new();
/// let v = parts.iter().fold(Closed::zero(), |a, p| a.add(&power_integral(p, s).unwrap()));
/// assert_eq!(v.to_string(), "1/(n+1)");
/// ```
pub fn reduce(f: &Form, bounds: &Bounds) -> Result<Vec<PowerPart>, OutOfClass> {
    if let Bounds::Angle(r0, r1) = bounds {
        // The interval is cut where cos or sin turns: a bound is a limit on that work.
        let big = |r: &Rational| r.clone().abs() > MAX_TURNS;
        if big(r0) || big(r1) {
            return Err(out(format!(
                "an angle bound beyond ±{MAX_TURNS}π (the class cuts the interval at every turn)"
            )));
        }
    }
    let mut parts = Vec::new();
    for (p, c) in f.terms() {
        match bounds {
            Bounds::Angle(r0, r1) => {
                if p.keys().any(|b| !b.is_trig()) {
                    return Err(out("an integrand mixing an angle and its cosine"));
                }
                if p.is_empty() {
                    let len = Closed::rational(Rational::from(r1 - r0)).mul(&Closed::pi_pow(1));
                    parts.push(PowerPart {
                        coef: c.mul(&len),
                        s: Affine::constant(0),
                        z0: Surd::zero(),
                        z1: Surd::one(),
                        anti: Some((c.clone(), Base::var())),
                    });
                    continue;
                }
                reduce_angle(c, p, r0, r1, &mut parts, 0, &Rational::from(1))?;
            }
            Bounds::Plain(w0, w1) => {
                let mut lins = Vec::new();
                for (b, e) in p {
                    match b {
                        Base::Lin(a, bb) => lins.push((a.clone(), bb.clone(), e.clone())),
                        _ => {
                            return Err(out(
                                "a cosine of a variable whose bounds are not multiples of π",
                            ));
                        }
                    }
                }
                reduce_affine(c, &lins, w0, w1, &mut parts, Some(&Base::var()))?;
            }
        }
    }
    Ok(parts)
}

/// The value of one base at a point of the variable, in Q(√2).
///
/// # Errors
/// [`OutOfClass`] when the value is not in Q(√2) (cos(π/6)), or the point does not fit the
/// base (a trigonometric base at a point that is not a multiple of π).
///
/// ```
/// use brdfnorm::symbolic::substitution::{At, Base, base_at};
/// use rug::Rational;
/// // (1 + cos θ)/2 at θ = π/2 is 1/2; cos(π/6) = √3/2 is outside Q(√2).
/// let half = Rational::from((1, 2));
/// let b = Base::Cos(half.clone(), half.clone(), 1.into());
/// assert_eq!(base_at(&b, &At::Angle(half)).unwrap().to_string(), "1/2");
/// let c = Base::Cos(0.into(), 1.into(), 1.into());
/// assert!(base_at(&c, &At::Angle(Rational::from((1, 6)))).is_err());
/// ```
pub fn base_at(b: &Base, point: &At) -> Result<Surd, OutOfClass> {
    let trig =
        |a: &Rational, bb: &Rational, k: &Rational, sine: bool| -> Result<Surd, OutOfClass> {
            let At::Angle(r) = point else {
                return Err(out(
                    "a cosine of a variable at a point that is not a multiple of π",
                ));
            };
            let x = Rational::from(k * r);
            let v = if sine { sin_pi(&x) } else { cos_pi(&x) }
                .ok_or_else(|| out(format!("cos or sin of {x}π is not in Q(√2)")))?;
            Ok(v.scale(bb).add(&Surd::rational(a.clone())))
        };
    match b {
        Base::Lin(a, bb) => {
            let w = match point {
                At::Plain(w) => w.clone(),
                At::Angle(r) if r.is_zero() => Surd::zero(),
                At::Angle(_) => {
                    return Err(out("an angle as a polynomial variable at a multiple of π"));
                }
            };
            Ok(w.scale(bb).add(&Surd::rational(a.clone())))
        }
        Base::Cos(a, bb, k) => trig(a, bb, k, false),
        Base::Sin(a, bb, k) => trig(a, bb, k, true),
    }
}

/// f at a point, as a constant of the class; a term with a zero base vanishes, which needs its
/// exponent e > 0 (recorded in `sides` when e depends on n).
///
/// # Errors
/// [`OutOfClass`] for a value outside the class, or 0 to a constant power ≤ 0 (a pole).
///
/// ```
/// use brdfnorm::symbolic::{Affine, Closed, Sides};
/// use brdfnorm::symbolic::substitution::{At, Base, Form, form_at};
/// use rug::Rational;
/// // cos^(n+1)θ is 1 at θ = 0 and 0 at θ = π/2 when n > −1.
/// let f = Form::power(Base::Cos(0.into(), 1.into(), 1.into()), Affine::n().add_const(1));
/// let mut s = Sides::new();
/// assert_eq!(form_at(&f, &At::Angle(Rational::new()), &mut s).unwrap(), Closed::int(1));
/// assert!(form_at(&f, &At::Angle(Rational::from((1, 2))), &mut s).unwrap().is_zero());
/// assert_eq!(s.to_string(), "n > −1");
/// ```
pub fn form_at(f: &Form, point: &At, sides: &mut Sides) -> Result<Closed, OutOfClass> {
    let mut acc = Closed::zero();
    'terms: for (p, c) in f.terms() {
        let mut v = c.clone();
        for (b, e) in p {
            let z = base_at(b, point)?;
            if z.is_zero() {
                match e.as_constant() {
                    Some(k) if k.cmp0().is_gt() => {}
                    Some(_) => return Err(out("a pole at the bound (0 to a power ≤ 0)")),
                    None => sides.positive(e),
                }
                continue 'terms;
            }
            v = v.mul(&surd_pow(&z, e)?);
        }
        acc = acc.add(&v);
    }
    Ok(acc)
}

/// ∫_lo^hi f dv reduced to power integrals, with what the numeric check needs: the integrand
/// as written and its bounds.
#[derive(Clone, Debug, PartialEq)]
pub struct Reduced {
    /// The power integrals whose sum is the value.
    pub parts: Vec<PowerPart>,
    /// The integrand in its own variable.
    pub form: Form,
    /// The variable's name, for display.
    pub var: String,
    /// Lower bound.
    pub lo: Closed,
    /// Upper bound.
    pub hi: Closed,
    /// The bounds as exact points, for a quadrature that measures from each endpoint.
    pub ends: (At, At),
}

/// \[F\]_lo^hi in any variable: F at two points of the class.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluated {
    /// The bracketed function F.
    pub form: Form,
    /// The variable's name, for display.
    pub var: String,
    /// Lower point.
    pub lo: At,
    /// Upper point.
    pub hi: At,
    /// F(hi) − F(lo) as a constant with its side conditions, computed once at construction.
    pub value: Result<(Closed, Sides), OutOfClass>,
}

impl Evaluated {
    /// \[F\]_lo^hi = F(hi) − F(lo) for F in the variable `var`, evaluated once here (an
    /// [`OutOfClass`] result is kept in `value`, not raised).
    ///
    /// ```
    /// use brdfnorm::symbolic::{Affine, Closed, Poly, RatFunc};
    /// use brdfnorm::symbolic::substitution::{At, Base, Evaluated, Form};
    /// use rug::Rational;
    /// // [−cos^(n+1)θ/(n+1)]₀^{π/2} = 1/(n+1), for n > −1.
    /// let c = RatFunc::new(Poly::constant((-1).into()), Poly::linear(1.into(), 1.into()));
    /// let f = Form::power(Base::Cos(0.into(), 1.into(), 1.into()), Affine::n().add_const(1));
    /// let (lo, hi) = (At::Angle(Rational::new()), At::Angle(Rational::from((1, 2))));
    /// let e = Evaluated::new(f.scale(&Closed::ratfunc(c)), "θ".into(), lo, hi);
    /// let (v, sides) = e.value.unwrap();
    /// assert_eq!((v.to_string(), sides.to_string()), ("1/(n+1)".into(), "n > −1".into()));
    /// ```
    pub fn new(form: Form, var: String, lo: At, hi: At) -> Evaluated {
        let mut sides = Sides::new();
        let value = form_at(&form, &hi, &mut sides)
            .and_then(|h| Ok(h.sub(&form_at(&form, &lo, &mut sides)?)))
            .map(|c| (c, sides));
        Evaluated {
            form,
            var,
            lo,
            hi,
            value,
        }
    }
}

/// A point of a variable: rπ for an angle, a + b√2 otherwise.
#[derive(Clone, Debug, PartialEq)]
pub enum At {
    /// The angle rπ of an angle variable, given by r.
    Angle(Rational),
    /// The point w ∈ Q(√2) of a plain variable.
    Plain(Surd),
}
