//! Rational functions of n over Q in canonical form: numerator and denominator coprime, the
//! denominator monic. Two rational functions are equal exactly when their canonical forms are.

use std::fmt;

use rug::Rational;

use super::poly::Poly;

/// p(n)/q(n), canonical: gcd(p, q) = 1, q monic, and 0 is 0/1.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct RatFunc {
    num: Poly,
    den: Poly,
}

impl RatFunc {
    /// p/q in canonical form.
    ///
    /// # Panics
    /// If `q = 0` (callers divide only by nonzero rational functions).
    pub fn new(p: Poly, q: Poly) -> Self {
        assert!(!q.is_zero(), "rational function with zero denominator");
        if p.is_zero() {
            return RatFunc::zero();
        }
        let g = p.gcd(&q);
        let (p, _) = p.divrem(&g);
        let (q, _) = q.divrem(&g);
        let l = q.lead();
        RatFunc {
            num: p.scale(&Rational::from(1 / &l)),
            den: q.monic(),
        }
    }
    /// 0.
    pub fn zero() -> Self {
        RatFunc {
            num: Poly::zero(),
            den: Poly::constant(Rational::from(1)),
        }
    }
    /// The constant `v`.
    pub fn constant(v: Rational) -> Self {
        RatFunc::new(Poly::constant(v), Poly::constant(Rational::from(1)))
    }
    /// The polynomial `p`.
    pub fn poly(p: Poly) -> Self {
        RatFunc::new(p, Poly::constant(Rational::from(1)))
    }
    /// The numerator.
    pub fn num(&self) -> &Poly {
        &self.num
    }
    /// The (monic) denominator.
    pub fn den(&self) -> &Poly {
        &self.den
    }
    /// Whether this is 0.
    pub fn is_zero(&self) -> bool {
        self.num.is_zero()
    }
    /// The constant value, if constant.
    pub fn as_constant(&self) -> Option<Rational> {
        if self.den.degree() == Some(0) {
            self.num.as_constant()
        } else {
            None
        }
    }
    /// a + b.
    #[allow(clippy::should_implement_trait)]
    pub fn add(&self, o: &RatFunc) -> RatFunc {
        RatFunc::new(
            self.num.mul(&o.den).add(&o.num.mul(&self.den)),
            self.den.mul(&o.den),
        )
    }
    /// −a.
    #[allow(clippy::should_implement_trait)]
    pub fn neg(&self) -> RatFunc {
        RatFunc {
            num: self.num.neg(),
            den: self.den.clone(),
        }
    }
    /// a − b.
    #[allow(clippy::should_implement_trait)]
    pub fn sub(&self, o: &RatFunc) -> RatFunc {
        self.add(&o.neg())
    }
    /// a·b.
    #[allow(clippy::should_implement_trait)]
    pub fn mul(&self, o: &RatFunc) -> RatFunc {
        RatFunc::new(self.num.mul(&o.num), self.den.mul(&o.den))
    }
    /// a/b, or `None` when b = 0.
    pub fn checked_div(&self, o: &RatFunc) -> Option<RatFunc> {
        (!o.is_zero()).then(|| RatFunc::new(self.num.mul(&o.den), self.den.mul(&o.num)))
    }
    /// The value at a rational point, or `None` where the denominator vanishes.
    pub fn eval(&self, x: &Rational) -> Option<Rational> {
        let d = self.den.eval(x);
        (!d.cmp0().is_eq()).then(|| self.num.eval(x) / d)
    }
}

impl fmt::Display for RatFunc {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.den.degree() == Some(0) {
            return write!(f, "{}", self.num);
        }
        write!(f, "({})/({})", self.num, self.den)
    }
}
