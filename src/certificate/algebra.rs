//! The checker's numbers: polynomials in n over Q, sums of such polynomials times π^k·2^(a·n + b),
//! and quotients of those, kept with their denominators as a list of factors so that where a
//! value is undefined stays visible.

use std::collections::BTreeMap;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{ToPrimitive, Zero};

/// A rational number.
pub type Q = BigRational;

pub(super) fn q(v: i64) -> Q {
    Q::from_integer(BigInt::from(v))
}

pub(super) fn half() -> Q {
    Q::new(1.into(), 2.into())
}

/// A polynomial in n, coefficients lowest degree first, no trailing zero.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Default)]
pub struct Poly(pub Vec<Q>);

impl Poly {
    pub(super) fn constant(c: Q) -> Poly {
        Poly(vec![c]).trim()
    }
    /// a·n + b.
    pub(super) fn affine(a: &Q, b: &Q) -> Poly {
        Poly(vec![b.clone(), a.clone()]).trim()
    }
    fn trim(mut self) -> Poly {
        while self.0.last().is_some_and(Zero::is_zero) {
            self.0.pop();
        }
        self
    }
    pub(super) fn is_zero(&self) -> bool {
        self.0.is_empty()
    }
    pub(super) fn degree(&self) -> usize {
        self.0.len().saturating_sub(1)
    }
    pub(super) fn add(&self, o: &Poly) -> Poly {
        let mut c = vec![Q::zero(); self.0.len().max(o.0.len())];
        for (i, x) in self.0.iter().enumerate() {
            c[i] += x;
        }
        for (i, x) in o.0.iter().enumerate() {
            c[i] += x;
        }
        Poly(c).trim()
    }
    pub(super) fn scale(&self, k: &Q) -> Poly {
        Poly(self.0.iter().map(|x| x * k).collect()).trim()
    }
    pub(super) fn mul(&self, o: &Poly) -> Poly {
        if self.is_zero() || o.is_zero() {
            return Poly::default();
        }
        let mut c = vec![Q::zero(); self.0.len() + o.0.len() - 1];
        for (i, x) in self.0.iter().enumerate() {
            for (j, y) in o.0.iter().enumerate() {
                c[i + j] += x * y;
            }
        }
        Poly(c).trim()
    }
    pub(super) fn eval(&self, n: &Q) -> Q {
        self.0.iter().rev().fold(Q::zero(), |acc, c| acc * n + c)
    }
    /// The quotient by (n − r) when r is a root.
    pub(super) fn deflate(&self, r: &Q) -> Option<Poly> {
        if self.is_zero() || !self.eval(r).is_zero() {
            return None;
        }
        // Synthetic division, highest coefficient first.
        let mut out = vec![Q::zero(); self.0.len() - 1];
        let mut carry = Q::zero();
        for i in (1..self.0.len()).rev() {
            carry = &carry * r + &self.0[i];
            out[i - 1] = carry.clone();
        }
        Some(Poly(out).trim())
    }
}

/// π^pi·2^(two_a·n + two_b), with 0 ≤ two_b < 1 (the integer part of the power of two belongs to
/// the coefficient).
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct Basis {
    pub pi: i64,
    pub two_a: Q,
    pub two_b: Q,
}

impl Basis {
    pub(super) fn one() -> Basis {
        Basis {
            pi: 0,
            two_a: Q::zero(),
            two_b: Q::zero(),
        }
    }
    /// π^pi·2^(a·n + b) as a basis element and the rational 2^floor(b) split off — kept whole
    /// when |floor(b)| is too large to write out (the basis is then not normalized, which can only
    /// make two equal values look different, never two different ones equal).
    pub(super) fn new(pi: i64, a: Q, b: Q) -> (Basis, Q) {
        let fl = b.floor();
        let Some(k) = fl
            .to_integer()
            .to_i32()
            .filter(|k| k.unsigned_abs() <= 100_000)
        else {
            return (
                Basis {
                    pi,
                    two_a: a,
                    two_b: b,
                },
                q(1),
            );
        };
        let two_k = Q::from_integer(BigInt::from(2).pow(k.unsigned_abs()));
        let factor = if k >= 0 { two_k } else { two_k.recip() };
        (
            Basis {
                pi,
                two_a: a,
                two_b: b - fl,
            },
            factor,
        )
    }
    fn mul(&self, o: &Basis) -> (Basis, Q) {
        // Powers of π are capped at parse time (|pi| ≤ 10⁶ per term), so a sum cannot reach the
        // end of i64 in any certificate that fits in memory.
        Basis::new(
            self.pi.saturating_add(o.pi),
            &self.two_a + &o.two_a,
            &self.two_b + &o.two_b,
        )
    }
}

/// Σ pᵢ(n)·basisᵢ, each basis element once, no zero polynomial.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Default)]
pub struct ExpPoly(pub BTreeMap<Basis, Poly>);

impl ExpPoly {
    pub(super) fn term(b: Basis, p: Poly) -> ExpPoly {
        let mut m = BTreeMap::new();
        if !p.is_zero() {
            m.insert(b, p);
        }
        ExpPoly(m)
    }
    pub(super) fn poly(p: Poly) -> ExpPoly {
        ExpPoly::term(Basis::one(), p)
    }
    pub(super) fn is_zero(&self) -> bool {
        self.0.is_empty()
    }
    pub(super) fn add(&self, o: &ExpPoly) -> ExpPoly {
        let mut m = self.0.clone();
        for (b, p) in &o.0 {
            let s = m.get(b).map_or_else(|| p.clone(), |x| x.add(p));
            if s.is_zero() {
                m.remove(b);
            } else {
                m.insert(b.clone(), s);
            }
        }
        ExpPoly(m)
    }
    pub(super) fn neg(&self) -> ExpPoly {
        ExpPoly(
            self.0
                .iter()
                .map(|(b, p)| (b.clone(), p.scale(&q(-1))))
                .collect(),
        )
    }
    pub(super) fn mul(&self, o: &ExpPoly) -> ExpPoly {
        let mut acc = ExpPoly::default();
        for (b1, p1) in &self.0 {
            for (b2, p2) in &o.0 {
                let (b, k) = b1.mul(b2);
                acc = acc.add(&ExpPoly::term(b, p1.mul(p2).scale(&k)));
            }
        }
        acc
    }
}

/// num / (den₁·den₂·…): a value of the class, defined where no factor of its denominator
/// vanishes.
#[derive(Clone, Debug, PartialEq)]
pub struct Value {
    pub num: ExpPoly,
    pub den: Vec<ExpPoly>,
}

impl Value {
    pub(super) fn of(num: ExpPoly) -> Value {
        Value {
            num,
            den: Vec::new(),
        }
    }
    pub(super) fn rational(r: Q) -> Value {
        Value::of(ExpPoly::poly(Poly::constant(r)))
    }
    fn den_product(&self) -> ExpPoly {
        self.den
            .iter()
            .fold(ExpPoly::poly(Poly::constant(q(1))), |a, d| a.mul(d))
    }
    pub(super) fn add(&self, o: &Value) -> Value {
        // Over the least common list of denominator factors (a factor common to both is kept
        // once), so that a sum does not gain zeros its terms do not have.
        let mut pool = self.den.clone();
        let (mut den, mut num_o) = (self.den.clone(), o.num.clone());
        let mut num_s = self.num.clone();
        for d in &o.den {
            match pool.iter().position(|x| x == d) {
                Some(i) => {
                    pool.remove(i);
                }
                None => {
                    num_s = num_s.mul(d);
                    den.push(d.clone());
                }
            }
        }
        for d in &pool {
            num_o = num_o.mul(d);
        }
        Value {
            num: num_s.add(&num_o),
            den,
        }
    }
    pub(super) fn neg(&self) -> Value {
        Value {
            num: self.num.neg(),
            den: self.den.clone(),
        }
    }
    pub(super) fn mul(&self, o: &Value) -> Value {
        let mut den = self.den.clone();
        den.extend(o.den.iter().cloned());
        Value {
            num: self.num.mul(&o.num),
            den,
        }
    }
    /// self / o; `o`'s numerator becomes a factor of the denominator.
    pub(super) fn div(&self, o: &Value) -> Value {
        let mut den = self.den.clone();
        den.push(o.num.clone());
        Value {
            num: self.num.mul(&o.den_product()),
            den,
        }
    }
    /// Whether self = o wherever both are defined.
    pub(super) fn same(&self, o: &Value) -> bool {
        self.num
            .mul(&o.den_product())
            .add(&self.den_product().mul(&o.num).neg())
            .is_zero()
    }
}
