//! Exponents affine in n: a·n + b with rational a, b.

use std::fmt;

use rug::{Integer, Rational};

use super::poly::Poly;

/// a·n + b.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Affine {
    /// Coefficient of n.
    pub a: Rational,
    /// Constant term.
    pub b: Rational,
}

impl Affine {
    /// a·n + b.
    pub fn new(a: Rational, b: Rational) -> Self {
        Affine { a, b }
    }
    /// (p·n + q)/d for integers.
    pub fn frac(p: i64, q: i64, d: i64) -> Self {
        Affine {
            a: Rational::from((p, d)),
            b: Rational::from((q, d)),
        }
    }
    /// The constant b.
    pub fn constant(b: i64) -> Self {
        Affine {
            a: Rational::new(),
            b: Rational::from(b),
        }
    }
    /// n.
    pub fn n() -> Self {
        Affine::frac(1, 0, 1)
    }
    /// The constant value, if a = 0.
    pub fn as_constant(&self) -> Option<&Rational> {
        self.a.cmp0().is_eq().then_some(&self.b)
    }
    /// Whether this is the constant 0.
    pub fn is_zero(&self) -> bool {
        self.a.cmp0().is_eq() && self.b.cmp0().is_eq()
    }
    /// self + o.
    #[allow(clippy::should_implement_trait)]
    pub fn add(&self, o: &Affine) -> Affine {
        Affine {
            a: Rational::from(&self.a + &o.a),
            b: Rational::from(&self.b + &o.b),
        }
    }
    /// self + c.
    pub fn add_const(&self, c: i64) -> Affine {
        Affine {
            a: self.a.clone(),
            b: Rational::from(&self.b + c),
        }
    }
    /// r·self.
    pub fn scale(&self, r: &Rational) -> Affine {
        Affine {
            a: Rational::from(&self.a * r),
            b: Rational::from(&self.b * r),
        }
    }
    /// The value at n.
    pub fn eval(&self, n: &Rational) -> Rational {
        Rational::from(&self.a * n) + &self.b
    }
    /// As a polynomial in n.
    pub fn to_poly(&self) -> Poly {
        Poly::linear(self.a.clone(), self.b.clone())
    }
    /// The n where this vanishes, if a ≠ 0.
    pub fn root(&self) -> Option<Rational> {
        (!self.a.cmp0().is_eq()).then(|| Rational::from(-&self.b) / &self.a)
    }
    /// Whether this is a single token in an exponent (no parentheses needed): `n`, `3`, `−1`.
    pub fn is_atomic(&self) -> bool {
        let s = self.to_string();
        !s.contains(['+', '/', ' '])
            && !s[s.char_indices().nth(1).map_or(s.len(), |(i, _)| i)..].contains('−')
    }
}

/// `n`, `n+1`, `n/2`, `(n+2)/2`, `−n/2`, `−(n+4)/2`, `1/2`, `−3`.
impl fmt::Display for Affine {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(b) = self.as_constant() {
            return if b.cmp0().is_lt() {
                write!(f, "−{}", Rational::from(-b))
            } else {
                write!(f, "{b}")
            };
        }
        // (p·n + q)/d with d = lcm of denominators, overall sign pulled out front.
        let d = self.a.denom().clone().lcm(self.b.denom());
        let p = Rational::from(&self.a * &d).numer().clone();
        let q = Rational::from(&self.b * &d).numer().clone();
        let neg = p < 0;
        let (p, q) = if neg { (-p, -q) } else { (p, q) };
        let mut inner = if p == 1 {
            "n".to_string()
        } else {
            format!("{p}n")
        };
        if q > 0 {
            inner += &format!("+{q}");
        } else if q < 0 {
            inner += &format!("−{}", Integer::from(-&q));
        }
        let body = if d == 1 {
            inner
        } else if q == 0 {
            format!("{inner}/{d}")
        } else {
            format!("({inner})/{d}")
        };
        let sign = if neg { "−" } else { "" };
        if neg && d == 1 && q != 0 {
            write!(f, "−({body})")
        } else {
            write!(f, "{sign}{body}")
        }
    }
}
