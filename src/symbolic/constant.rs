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
    /// 0, the empty sum.
    ///
    /// ```
    /// use brdfnorm::symbolic::Closed;
    /// assert!(Closed::zero().is_zero());
    /// assert_eq!(Closed::zero().to_string(), "0");
    /// ```
    pub fn zero() -> Self {
        Closed::default()
    }
    /// The rational function r(n) (basis element 1).
    ///
    /// ```
    /// use brdfnorm::symbolic::{Closed, Poly, RatFunc};
    /// let r = RatFunc::new(Poly::constant(1.into()), Poly::linear(1.into(), 1.into())); // 1/(n+1)
    /// assert_eq!(Closed::ratfunc(r.clone()).as_ratfunc(), Some(r));
    /// ```
    pub fn ratfunc(r: RatFunc) -> Self {
        let mut c = Closed::zero();
        c.add_term(Basis::one(), r);
        c
    }
    /// The rational constant v.
    ///
    /// ```
    /// use brdfnorm::symbolic::Closed;
    /// use rug::Rational;
    /// assert_eq!(Closed::rational(Rational::from((3, 4))).to_string(), "3/4");
    /// ```
    pub fn rational(v: Rational) -> Self {
        Closed::ratfunc(RatFunc::constant(v))
    }
    /// The integer v.
    ///
    /// ```
    /// use brdfnorm::symbolic::Closed;
    /// assert_eq!(Closed::int(2).mul(&Closed::int(3)), Closed::int(6));
    /// ```
    pub fn int(v: i64) -> Self {
        Closed::rational(Rational::from(v))
    }
    /// The polynomial a·n + b.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Affine, Closed};
    /// assert_eq!(Closed::affine(&Affine::n().add_const(1)).to_string(), "n+1");
    /// ```
    pub fn affine(e: &Affine) -> Self {
        Closed::ratfunc(RatFunc::poly(e.to_poly()))
    }
    /// π^k for any integer k.
    ///
    /// ```
    /// use brdfnorm::symbolic::Closed;
    /// assert!(Closed::pi_pow(2).mul(&Closed::pi_pow(-2)).is_one());
    /// ```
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
    /// 2^(a·n + b), stored as 2^⌊b⌋ times the basis element 2^(a·n + {b}) with 0 ≤ {b} < 1.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Affine, Closed};
    /// // 2^(3/2) = 2·√2 at every n.
    /// let c = Closed::two_pow(&Affine::frac(0, 3, 2));
    /// assert_eq!(c.eval_exact(0).unwrap()[&0].to_string(), "2·√2");
    /// ```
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
    /// The terms rᵢ(n)·π^pᵢ·2^(aᵢn+bᵢ) as (basis element, coefficient), in the basis's order.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Affine, Closed};
    /// use rug::Rational;
    /// // 2^(3/2) = 2 · 2^(1/2): one term, fractional part 1/2, coefficient 2.
    /// let c = Closed::two_pow(&Affine::frac(0, 3, 2));
    /// let (b, r) = c.terms().next().unwrap();
    /// assert_eq!((b.two_b.clone(), r.as_constant()), (Rational::from((1, 2)), Some(2.into())));
    /// ```
    pub fn terms(&self) -> impl Iterator<Item = (&Basis, &RatFunc)> {
        self.terms.iter()
    }
    /// Whether this is 0 (decided exactly: the basis is linearly independent).
    ///
    /// ```
    /// use brdfnorm::symbolic::{Affine, Closed};
    /// let c = Closed::two_pow(&Affine::n()).add(&Closed::pi_pow(1));
    /// assert!(c.sub(&c).is_zero() && !c.is_zero());
    /// ```
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }
    /// Whether this is 1.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Affine, Closed};
    /// // 2^(n/2) · 2^(−n/2) = 1.
    /// let e = Affine::frac(1, 0, 2);
    /// let c = Closed::two_pow(&e).mul(&Closed::two_pow(&e.scale(&(-1).into())));
    /// assert!(c.is_one());
    /// ```
    pub fn is_one(&self) -> bool {
        // Compared with one shared 1: building Closed::int(1) normalizes a rational function
        // (a polynomial gcd), and this test runs on every exact evaluation.
        static ONE: std::sync::OnceLock<Closed> = std::sync::OnceLock::new();
        self == ONE.get_or_init(|| Closed::int(1))
    }
    /// The rational function, if the value has no π and no power of two.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Closed, RatFunc};
    /// assert_eq!(Closed::int(3).as_ratfunc(), Some(RatFunc::constant(3.into())));
    /// assert_eq!(Closed::pi_pow(1).as_ratfunc(), None);
    /// ```
    pub fn as_ratfunc(&self) -> Option<RatFunc> {
        match self.terms.len() {
            0 => Some(RatFunc::zero()),
            1 => self.terms.get(&Basis::one()).cloned(),
            _ => None,
        }
    }
    /// The sum, term by term on the basis.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Affine, Closed};
    /// // 2^(n/2) + 2^(n/2) = 2^(n/2 + 1).
    /// let h = Closed::two_pow(&Affine::frac(1, 0, 2));
    /// assert_eq!(h.add(&h), Closed::two_pow(&Affine::frac(1, 2, 2)));
    /// ```
    #[allow(clippy::should_implement_trait)]
    pub fn add(&self, o: &Closed) -> Closed {
        let mut c = self.clone();
        for (b, r) in &o.terms {
            c.add_term(b.clone(), r.clone());
        }
        c
    }
    /// The negation.
    ///
    /// ```
    /// use brdfnorm::symbolic::Closed;
    /// let c = Closed::pi_pow(1);
    /// assert!(c.add(&c.neg()).is_zero());
    /// ```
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
    /// The difference.
    ///
    /// ```
    /// use brdfnorm::symbolic::Closed;
    /// assert_eq!(Closed::int(5).sub(&Closed::int(7)), Closed::int(-2));
    /// ```
    #[allow(clippy::should_implement_trait)]
    pub fn sub(&self, o: &Closed) -> Closed {
        self.add(&o.neg())
    }
    /// The product: π powers and exponents of 2 add, and an integer part of the new exponent's
    /// constant moves into the coefficient.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Affine, Closed, Poly, RatFunc};
    /// // E(n) of blinn-phong-brdf, 8π(n + 2^(−n/2))/((n+2)(n+4)).
    /// let num = Closed::affine(&Affine::n()).add(&Closed::two_pow(&Affine::frac(-1, 0, 2)));
    /// let den = Poly::from_coeffs(vec![8.into(), 6.into(), 1.into()]); // (n+2)(n+4)
    /// let e = num.mul(&Closed::pi_pow(1)).scale(&RatFunc::new(Poly::constant(8.into()), den));
    /// assert_eq!(e.to_string(), "8π(n + 2^(−n/2))/((n+2)(n+4))");
    /// ```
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
    /// The product r(n)·self for a rational function r.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Closed, Poly, RatFunc};
    /// // (n+1)/2 times π⁻¹ is phong's F = (n+1)/(2π).
    /// let r = RatFunc::poly(Poly::linear((1, 2).into(), (1, 2).into()));
    /// assert_eq!(Closed::pi_pow(-1).scale(&r).to_string(), "(n+1)/(2π)");
    /// ```
    pub fn scale(&self, r: &RatFunc) -> Closed {
        self.mul(&Closed::ratfunc(r.clone()))
    }
    /// 1/self when self is a single term r(n)·π^p·2^(an+b) (a unit of the ring):
    /// (1/r)·π^(−p)·2^(−an−b); `None` for a sum (or 0).
    ///
    /// ```
    /// use brdfnorm::symbolic::{Affine, Closed};
    /// // 1/(2π·2^(n/2)) = π⁻¹·2^(−(n+2)/2).
    /// let c = Closed::pi_pow(1).mul(&Closed::two_pow(&Affine::frac(1, 2, 2)));
    /// let inv = Closed::pi_pow(-1).mul(&Closed::two_pow(&Affine::frac(-1, -2, 2)));
    /// assert_eq!(c.inv_monomial(), Some(inv));
    /// assert_eq!(Closed::int(1).add(&Closed::pi_pow(1)).inv_monomial(), None);
    /// ```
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
    /// The monic lcm of the coefficients' denominators.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Closed, Poly, RatFunc};
    /// let inv = |c: i32| RatFunc::new(Poly::constant(1.into()), Poly::linear(1.into(), c.into()));
    /// // 1/(n+1) + π/(n+2): denominator (n+1)(n+2) = n² + 3n + 2.
    /// let c = Closed::ratfunc(inv(1)).add(&Closed::pi_pow(1).scale(&inv(2)));
    /// assert_eq!(c.common_denominator().to_string(), "n² + 3n + 2");
    /// ```
    pub fn common_denominator(&self) -> Poly {
        self.terms
            .values()
            .fold(Poly::constant(Rational::from(1)), |l, r| {
                let g = l.gcd(r.den());
                l.mul(r.den()).divrem(&g).0.monic()
            })
    }
    /// The rational roots of the common denominator, largest first: the n where this constant, as
    /// written, has a pole (or a 0/0 point; see [`Closed::limit_exact`]).
    ///
    /// ```
    /// use brdfnorm::symbolic::{Closed, Poly, RatFunc};
    /// use rug::Rational;
    /// let inv = |c: i32| RatFunc::new(Poly::constant(1.into()), Poly::linear(1.into(), c.into()));
    /// let c = Closed::ratfunc(inv(1)).add(&Closed::pi_pow(1).scale(&inv(2)));
    /// assert_eq!(c.poles(), [Rational::from(-1), Rational::from(-2)]);
    /// ```
    pub fn poles(&self) -> Vec<Rational> {
        self.common_denominator()
            .rational_roots()
            .0
            .into_iter()
            .map(|(r, _)| r)
            .collect()
    }

    /// Whether every power of 2 in this constant lies in Q(√2) at integer n (2·(aᵢn + bᵢ) is an
    /// integer), so that [`Closed::eval_exact`] applies.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Affine, Closed};
    /// let c = Closed::two_pow(&Affine::frac(1, 0, 4)); // 2^(n/4)
    /// assert!(c.in_qsqrt2_at(2) && !c.in_qsqrt2_at(1));
    /// ```
    pub fn in_qsqrt2_at(&self, n: i64) -> bool {
        let nq = Rational::from(n);
        self.terms
            .keys()
            .all(|b| (b.two().eval(&nq) * 2u32).denom() == &1u32)
    }

    /// The exact value at integer n, grouped by π power: Σₚ πᵖ·xₚ with xₚ ∈ Q(√2) (zero groups are
    /// dropped). Requires [`Closed::in_qsqrt2_at`] (panics otherwise).
    ///
    /// # Errors
    /// [`Pole`] where a denominator vanishes.
    ///
    /// ```
    /// # use brdfnorm::symbolic::{Affine, Closed, Poly, RatFunc};
    /// # let num = Closed::affine(&Affine::n()).add(&Closed::two_pow(&Affine::frac(-1, 0, 2)));
    /// # let den = Poly::from_coeffs(vec![8.into(), 6.into(), 1.into()]);
    /// # let e = num.mul(&Closed::pi_pow(1)).scale(&RatFunc::new(Poly::constant(8.into()), den));
    /// // e = 8π(n + 2^(−n/2))/((n+2)(n+4)); at n = 1: 8(1 + 2^(−1/2))/15 · π.
    /// assert_eq!(e.eval_exact(1).unwrap()[&1].to_string(), "8/15 + 4/15·√2");
    /// assert!(e.eval_exact(-2).is_err());
    /// ```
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

    /// The limit at an integer n = r where the denominators vanish to first order and the value is
    /// 0/0, by l'Hôpital: with D the common denominator and N = D·self, the limit is N′(r)/D′(r),
    /// where d/dn 2^(an+b) = a·ln 2·2^(an+b) brings in ln 2. Grouped by π power. Meant for the
    /// points of [`Closed::poles`]; it does not check that D(r) = 0.
    ///
    /// # Errors
    /// [`Pole`] if N(r) ≠ 0 (a true pole) or D′(r) = 0 (D has a multiple zero at r, or is
    /// constant).
    ///
    /// ```
    /// # use brdfnorm::symbolic::{Affine, Closed, Poly, RatFunc};
    /// # let num = Closed::affine(&Affine::n()).add(&Closed::two_pow(&Affine::frac(-1, 0, 2)));
    /// # let den = Poly::from_coeffs(vec![8.into(), 6.into(), 1.into()]);
    /// # let e = num.mul(&Closed::pi_pow(1)).scale(&RatFunc::new(Poly::constant(8.into()), den));
    /// // e = 8π(n + 2^(−n/2))/((n+2)(n+4)): 4π(1 − ln 2) at −2, 4π(2 ln 2 − 1) at −4.
    /// assert_eq!(e.limit_exact(-2).unwrap()[&1].to_string(), "4 − 4·ln 2");
    /// assert_eq!(e.limit_exact(-4).unwrap()[&1].to_string(), "−4 + 8·ln 2");
    /// ```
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

    /// The value at a real n (an exact rational) as a float of `prec` bits — numeric evidence with
    /// no error bound; `None` at a pole of a coefficient.
    ///
    /// ```
    /// # use brdfnorm::symbolic::{Affine, Closed, Poly, RatFunc};
    /// # let num = Closed::affine(&Affine::n()).add(&Closed::two_pow(&Affine::frac(-1, 0, 2)));
    /// # let den = Poly::from_coeffs(vec![8.into(), 6.into(), 1.into()]);
    /// # let e = num.mul(&Closed::pi_pow(1)).scale(&RatFunc::new(Poly::constant(8.into()), den));
    /// // e = 8π(n + 2^(−n/2))/((n+2)(n+4)) at n = 1/2: 2.99559134391890373585…
    /// let v = e.eval_float(&rug::Rational::from((1, 2)), 64).unwrap();
    /// assert_eq!(v.to_f64(), 2.9955913439189037);
    /// ```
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
    /// The fraction c/1.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Canon, Closed};
    /// let c = Closed::pi_pow(1).add(&Closed::int(1));
    /// assert_eq!(Canon::closed(c.clone()).as_closed(), Some(&c));
    /// ```
    pub fn closed(c: Closed) -> Self {
        Canon {
            num: c,
            den: Closed::int(1),
        }
        .normalized()
    }
    /// The fraction N/D, normalized: rational-function denominators cleared into polynomials,
    /// D scaled as [`Canon::den`] says, and D = 1 whenever D is a single term (then N/D is a
    /// [`Closed`]).
    ///
    /// # Errors
    /// [`Pole`] when D = 0.
    ///
    /// ```
    /// # use brdfnorm::symbolic::{Affine, Canon, Closed, Poly, RatFunc};
    /// # let d = Closed::affine(&Affine::n()).add(&Closed::two_pow(&Affine::frac(-1, 0, 2)));
    /// # let num = Poly::from_coeffs(vec![8.into(), 6.into(), 1.into()]);
    /// # let num = Closed::ratfunc(RatFunc::poly(num));
    /// // F(n) of blinn-phong-brdf: (n+2)(n+4) over 8π(n + 2^(−n/2)).
    /// let f = Canon::fraction(num, d.mul(&Closed::pi_pow(1)).mul(&Closed::int(8))).unwrap();
    /// assert_eq!(f.to_string(), "(n+2)(n+4)/(8π(n + 2^(−n/2)))");
    /// assert!(Canon::fraction(Closed::int(1), Closed::zero()).is_err());
    /// ```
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
    /// The numerator N of the normalized N/D.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Canon, Closed};
    /// // 1/(2π) is a single term: the fraction is π⁻¹/2 over 1.
    /// let f = Canon::fraction(Closed::int(1), Closed::pi_pow(1).mul(&Closed::int(2))).unwrap();
    /// assert_eq!(f.num(), &Closed::pi_pow(-1).mul(&Closed::rational((1, 2).into())));
    /// ```
    pub fn num(&self) -> &Closed {
        &self.num
    }
    /// The denominator D of the normalized N/D: 1 unless it is a sum, and then scaled so that the
    /// coefficient of its first basis element (in the basis's order, which starts with the lowest
    /// power of π) has leading coefficient 1.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Canon, Closed};
    /// // 1/(4π + 2) = (1/2)/(2π + 1): the constant term is scaled to 1.
    /// let d = Closed::pi_pow(1).mul(&Closed::int(4)).add(&Closed::int(2));
    /// let f = Canon::fraction(Closed::int(1), d).unwrap();
    /// assert_eq!(f.den(), &Closed::pi_pow(1).mul(&Closed::int(2)).add(&Closed::int(1)));
    /// assert_eq!(f.num(), &Closed::rational((1, 2).into()));
    /// ```
    pub fn den(&self) -> &Closed {
        &self.den
    }
    /// The value as a single [`Closed`], when the denominator is 1.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Canon, Closed};
    /// let sum = Closed::pi_pow(1).add(&Closed::int(1));
    /// assert!(Canon::fraction(Closed::int(1), sum).unwrap().as_closed().is_none());
    /// ```
    pub fn as_closed(&self) -> Option<&Closed> {
        self.den.is_one().then_some(&self.num)
    }
    /// Whether the two fractions are the same function of n: N·D′ = N′·D, decided exactly in the
    /// canonical ring.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Canon, Closed};
    /// // 2/(2π + 2) = 1/(π + 1).
    /// let pi = Closed::pi_pow(1);
    /// let two_pi_2 = pi.mul(&Closed::int(2)).add(&Closed::int(2));
    /// let a = Canon::fraction(Closed::int(2), two_pi_2).unwrap();
    /// let b = Canon::fraction(Closed::int(1), pi.add(&Closed::int(1))).unwrap();
    /// assert!(a.same(&b));
    /// ```
    pub fn same(&self, o: &Canon) -> bool {
        self.num.mul(&o.den) == o.num.mul(&self.den)
    }
    /// The sum (N·D′ + N′·D)/(D·D′), normalized.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Canon, Closed};
    /// let x = Canon::fraction(Closed::int(1), Closed::pi_pow(1).add(&Closed::int(1))).unwrap();
    /// // 1/(π + 1) + π/(π + 1) = 1.
    /// let y = Canon::fraction(Closed::pi_pow(1), Closed::pi_pow(1).add(&Closed::int(1))).unwrap();
    /// assert!(x.add(&y).same(&Canon::closed(Closed::int(1))));
    /// ```
    #[allow(clippy::should_implement_trait)]
    pub fn add(&self, o: &Canon) -> Canon {
        Canon {
            num: self.num.mul(&o.den).add(&o.num.mul(&self.den)),
            den: self.den.mul(&o.den),
        }
        .normalized()
    }
    /// The negation −N/D.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Canon, Closed};
    /// let x = Canon::fraction(Closed::int(1), Closed::pi_pow(1).add(&Closed::int(1))).unwrap();
    /// assert!(x.add(&x.neg()).same(&Canon::closed(Closed::zero())));
    /// ```
    #[allow(clippy::should_implement_trait)]
    pub fn neg(&self) -> Canon {
        Canon {
            num: self.num.neg(),
            den: self.den.clone(),
        }
    }
    /// The product (N·N′)/(D·D′), normalized.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Canon, Closed};
    /// let s = Closed::pi_pow(1).add(&Closed::int(1));
    /// let x = Canon::fraction(Closed::int(1), s.clone()).unwrap();
    /// assert!(x.mul(&Canon::closed(s)).same(&Canon::closed(Closed::int(1))));
    /// ```
    #[allow(clippy::should_implement_trait)]
    pub fn mul(&self, o: &Canon) -> Canon {
        Canon {
            num: self.num.mul(&o.num),
            den: self.den.mul(&o.den),
        }
        .normalized()
    }
    /// The quotient (N·D′)/(D·N′).
    ///
    /// # Errors
    /// [`Pole`] when o = 0 identically.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Canon, Closed};
    /// let x = Canon::closed(Closed::pi_pow(1).add(&Closed::int(1)));
    /// assert!(x.div(&x).unwrap().same(&Canon::closed(Closed::int(1))));
    /// assert!(x.div(&Canon::closed(Closed::zero())).is_err());
    /// ```
    pub fn div(&self, o: &Canon) -> Result<Canon, Pole> {
        Canon::fraction(self.num.mul(&o.den), self.den.mul(&o.num))
    }
    /// N and D rescaled for display so that their rational contents form one lowest-terms ratio:
    /// (n+2)(n+4) over 8π(n + 2^(−n/2)) rather than (n+2)(n+4)/8 over π(n + 2^(−n/2)).
    ///
    /// ```
    /// use brdfnorm::symbolic::{Canon, Closed};
    /// // 3/(6π + 4) is shown as 3 over 2(3π + 2).
    /// let d = Closed::pi_pow(1).mul(&Closed::int(6)).add(&Closed::int(4));
    /// let (n, d) = Canon::fraction(Closed::int(3), d).unwrap().display_pair();
    /// assert_eq!((n.to_string(), d.to_string()), ("3".into(), "2(3π + 2)".into()));
    /// ```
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
    /// The rational n excluded because a denominator vanishes there (inside N or D, or D itself
    /// when it is a rational function of n alone), ascending.
    ///
    /// ```
    /// # use brdfnorm::symbolic::{Affine, Canon, Closed, Poly, RatFunc};
    /// # let num = Closed::affine(&Affine::n()).add(&Closed::two_pow(&Affine::frac(-1, 0, 2)));
    /// # let den = Poly::from_coeffs(vec![8.into(), 6.into(), 1.into()]);
    /// # let e = num.mul(&Closed::pi_pow(1)).scale(&RatFunc::new(Poly::constant(8.into()), den));
    /// // e = 8π(n + 2^(−n/2))/((n+2)(n+4)).
    /// assert_eq!(Canon::closed(e).poles(), [rug::Rational::from(-4), rug::Rational::from(-2)]);
    /// ```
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
