//! Enclosures: intervals [lo, hi] of MPFR floats with outward rounding — the rigorous arithmetic
//! every correctly rounded output of the crate is decided on (docs/math.md, § What "checked"
//! means).
//!
//! An [`Interval`] at precision p stands for a real x with lo ≤ x ≤ hi. Each operation computes
//! its lower end rounded toward −∞ and its upper end toward +∞ (MPFR's `Round::Down`/`Round::Up`,
//! correctly rounded in every direction for +, −, ×, ÷, √, exp, exp2, expm1, ln, sin, cos and
//! xʸ), so the
//! result encloses every value the operation can take on its inputs' intervals:
//!
//! - + and − are monotone in each argument: ends combine with ends;
//! - × and ÷ take the extremes over the four corner products (÷ by an interval containing 0 is
//!   the whole line, which decides nothing and makes the Ziv loop raise the precision);
//! - √, exp, exp2, expm1, ln and xᵏ (x ≥ 0) are increasing: applied to the ends;
//! - sin and cos on the quarter turn [0, π/2], where one increases and the other decreases;
//! - xʸ for x > 0 is monotone in x and in y separately, so its extremes are at the corners.
//!
//! No first-order analysis, no f64 in a bound: the enclosure is the argument. What it costs is
//! two roundings per operation where a point evaluation has one; the width it reports
//! ([`Interval::lost_bits`]) only steers how far the Ziv loop raises the precision.

use std::cmp::Ordering;

use rug::float::{Constant, Round};
use rug::ops::Pow;
use rug::{Float, Integer, Rational};

/// A closed interval [lo, hi] of floats of one precision enclosing a real number; the whole line
/// [−∞, +∞] when nothing is known (a division by an interval containing 0, an invalid operation).
#[derive(Clone, Debug, PartialEq)]
pub struct Interval {
    lo: Float,
    hi: Float,
}

/// `expr` rounded to `prec` bits toward −∞ (`Round::Down`) or +∞ (`Round::Up`).
fn rounded<T>(prec: u32, expr: T, round: Round) -> Float
where
    Float: rug::ops::AssignRound<T, Round = Round, Ordering = Ordering>,
{
    Float::with_val_round(prec, expr, round).0
}

impl Interval {
    /// The whole line: no information (the precision is kept for the operations that follow).
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// assert!(!Interval::entire(64).is_bounded());
    /// ```
    pub fn entire(prec: u32) -> Self {
        Interval {
            lo: Float::with_val(prec, rug::float::Special::NegInfinity),
            hi: Float::with_val(prec, rug::float::Special::Infinity),
        }
    }

    /// [lo, hi] from its ends, at the larger of their precisions; the whole line unless
    /// lo ≤ hi (a NaN end included).
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// use rug::Float;
    /// let i = Interval::from_ends(Float::with_val(64, 1), Float::with_val(64, 2));
    /// assert!(i.contains(&Float::with_val(64, 1.5)));
    /// assert!(!Interval::from_ends(Float::with_val(64, 2), Float::with_val(64, 1)).is_bounded());
    /// ```
    pub fn from_ends(lo: Float, hi: Float) -> Self {
        let prec = lo.prec().max(hi.prec());
        if lo <= hi {
            Interval {
                lo: rounded(prec, &lo, Round::Down),
                hi: rounded(prec, &hi, Round::Up),
            }
        } else {
            Self::entire(prec)
        }
    }

    /// The float v exactly: [v, v].
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// use rug::Float;
    /// let one = Interval::point(Float::with_val(64, 1));
    /// assert_eq!((one.lo().to_f64(), one.hi().to_f64(), one.prec()), (1.0, 1.0, 64));
    /// ```
    pub fn point(v: Float) -> Self {
        Interval {
            lo: v.clone(),
            hi: v,
        }
    }

    /// A value correctly rounded to nearest at its precision: the true value is within half an
    /// ulp of v, so [v⁻, v⁺] (v's neighbours) encloses it.
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// use rug::Float;
    /// let third = Interval::from_nearest(Float::with_val(53, 1) / 3u32);
    /// assert!(third.lo().to_f64() < 1.0 / 3.0 && 1.0 / 3.0 < third.hi().to_f64());
    /// ```
    pub fn from_nearest(v: Float) -> Self {
        let (mut lo, mut hi) = (v.clone(), v);
        lo.next_down();
        hi.next_up();
        Interval { lo, hi }
    }

    /// A value v with an error bound of the caller's own analysis, |x − v| ≤ err (a series tail,
    /// a quadrature bound): [v − err, v + err], rounded outward.
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// use rug::Float;
    /// let i = Interval::around(&Float::with_val(64, 1), &Float::with_val(64, 0.25));
    /// assert_eq!((i.lo().to_f64(), i.hi().to_f64()), (0.75, 1.25));
    /// ```
    pub fn around(v: &Float, err: &Float) -> Self {
        let prec = v.prec();
        let err = err.clone().abs();
        Interval {
            lo: rounded(prec, v - &err, Round::Down),
            hi: rounded(prec, v + &err, Round::Up),
        }
    }

    /// The rational r enclosed at `prec` bits: r rounded down and up.
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// use rug::{Float, Rational};
    /// let tenth = Interval::rational(&Rational::from((1, 10)), 53);
    /// assert_eq!(tenth.hi().to_f64(), 0.1); // the double 0.1 is above 1/10
    /// assert!(tenth.lo() < &Float::with_val(53, 0.1));
    /// ```
    pub fn rational(r: &Rational, prec: u32) -> Self {
        Interval {
            lo: rounded(prec, r, Round::Down),
            hi: rounded(prec, r, Round::Up),
        }
    }

    /// The integer z enclosed at `prec` bits (a point when z fits in `prec` bits).
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// use rug::Integer;
    /// assert!(Interval::integer(&Integer::from(12345), 64).is_point());
    /// assert!(!Interval::integer(&(Integer::from(1) << 80u32 | Integer::from(1)), 64).is_point());
    /// ```
    pub fn integer(z: &Integer, prec: u32) -> Self {
        Interval {
            lo: rounded(prec, z, Round::Down),
            hi: rounded(prec, z, Round::Up),
        }
    }

    /// π enclosed at `prec` bits: [π⁻, π⁺] about [`crate::numeric::pi::pi`], which is correctly
    /// rounded to nearest.
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// let pi = Interval::pi(53);
    /// assert!(pi.contains(&rug::Float::with_val(300, rug::float::Constant::Pi)));
    /// ```
    pub fn pi(prec: u32) -> Self {
        Self::from_nearest(super::pi::pi(prec))
    }

    /// ln 2 enclosed at `prec` bits (MPFR's ln 2 rounded down and up).
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// let l = Interval::ln2(53);
    /// assert!(l.lo().to_f64() <= std::f64::consts::LN_2 && std::f64::consts::LN_2 <= l.hi().to_f64());
    /// ```
    pub fn ln2(prec: u32) -> Self {
        Interval {
            lo: rounded(prec, Constant::Log2, Round::Down),
            hi: rounded(prec, Constant::Log2, Round::Up),
        }
    }

    /// The lower end.
    pub fn lo(&self) -> &Float {
        &self.lo
    }
    /// The upper end.
    pub fn hi(&self) -> &Float {
        &self.hi
    }
    /// The working precision in bits (both ends').
    ///
    /// ```
    /// assert_eq!(brdfnorm::numeric::Interval::ln2(200).prec(), 200);
    /// ```
    pub fn prec(&self) -> u32 {
        self.lo.prec()
    }
    /// The midpoint (lo + hi)/2 rounded to nearest: a representative, not a claim (the claim is
    /// the interval).
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// assert_eq!(Interval::pi(53).mid().to_f64(), std::f64::consts::PI);
    /// ```
    pub fn mid(&self) -> Float {
        if !self.is_bounded() {
            return Float::with_val(self.prec(), rug::float::Special::Nan);
        }
        let s = Float::with_val(self.prec() + 1, &self.lo + &self.hi);
        Float::with_val(self.prec(), s >> 1u32)
    }
    /// Whether both ends are finite.
    pub fn is_bounded(&self) -> bool {
        self.lo.is_finite() && self.hi.is_finite()
    }
    /// Whether lo = hi: the value is known exactly.
    pub fn is_point(&self) -> bool {
        self.is_bounded() && self.lo == self.hi
    }
    /// Whether x lies in [lo, hi].
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// use rug::Float;
    /// assert!(Interval::ln2(64).contains(&Float::with_val(500, rug::float::Constant::Log2)));
    /// ```
    pub fn contains(&self, x: &Float) -> bool {
        self.lo <= *x && *x <= self.hi
    }
    /// Whether 0 lies in [lo, hi] (the sign is undecided).
    pub fn contains_zero(&self) -> bool {
        !(self.lo > 0 || self.hi < 0)
    }

    /// How many of the p bits the width costs, about p + log₂((hi − lo)/|mid|) clamped to [0, p], 0
    /// for a point; `None` when unbounded or when 0 is enclosed (no relative accuracy at all).
    /// The Ziv loop uses it only to size the next precision.
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// // A correctly rounded value: the enclosure is two ulps wide, 2 bits.
    /// assert_eq!(Interval::pi(64).lost_bits(), Some(2));
    /// assert_eq!(Interval::entire(64).lost_bits(), None);
    /// ```
    pub fn lost_bits(&self) -> Option<u32> {
        if !self.is_bounded() || self.contains_zero() {
            return None;
        }
        if self.is_point() {
            return Some(0);
        }
        // Read off the exponents (2^(e−1) ≤ |x| < 2^e), not a logarithm: this runs on every
        // decision, and only steers the next precision.
        let w = Float::with_val_round(64, &self.hi - &self.lo, Round::Up).0;
        // 0 is excluded, so the end nearer 0 is lo for a positive interval, hi for a negative one.
        let m = if self.lo > 0 { &self.lo } else { &self.hi };
        let (Some(we), Some(me)) = (w.get_exp(), m.get_exp()) else {
            return Some(0);
        };
        let p = i64::from(self.prec());
        Some((p + i64::from(we) - i64::from(me)).clamp(0, p) as u32)
    }

    /// Whether the interval is bounded, excludes 0 and is relatively narrow, (hi − lo) <
    /// 2^(−10)·min(|lo|, |hi|): enough for a decision to be worth trying.
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// use rug::Float;
    /// assert!(Interval::pi(64).is_tight());
    /// assert!(!Interval::from_ends(Float::with_val(64, 1), Float::with_val(64, 2)).is_tight());
    /// ```
    pub fn is_tight(&self) -> bool {
        self.lost_bits()
            .is_some_and(|b| b.saturating_add(10) < self.prec() || self.is_point())
    }

    fn prec_with(&self, o: &Interval) -> u32 {
        self.prec().max(o.prec())
    }

    /// The sum: [lo₁ + lo₂ rounded down, hi₁ + hi₂ rounded up].
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// use rug::{Float, Rational};
    /// // 1/3 + 2/3 encloses 1.
    /// let s = Interval::rational(&Rational::from((1, 3)), 64).add(&Interval::rational(&Rational::from((2, 3)), 64));
    /// assert!(s.contains(&Float::with_val(64, 1)));
    /// ```
    pub fn add(&self, o: &Interval) -> Interval {
        if !self.is_bounded() || !o.is_bounded() {
            return Self::entire(self.prec_with(o));
        }
        let p = self.prec_with(o);
        Interval {
            lo: rounded(p, &self.lo + &o.lo, Round::Down),
            hi: rounded(p, &self.hi + &o.hi, Round::Up),
        }
    }

    /// The difference: [lo₁ − hi₂ rounded down, hi₁ − lo₂ rounded up]; cancellation shows as a
    /// wide interval relative to a small result.
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// use rug::Rational;
    /// // (1 + 2⁻⁴⁰) − 1 at 64 bits: the result is exact, 2⁻⁴⁰, but carries the inputs' ulps.
    /// let x = Interval::rational(&(Rational::from(1) + (Rational::from(1) >> 40u32)), 64);
    /// let d = x.sub(&Interval::rational(&Rational::from(1), 64));
    /// assert_eq!(d.mid().to_f64(), 2f64.powi(-40));
    /// ```
    pub fn sub(&self, o: &Interval) -> Interval {
        self.add(&o.neg())
    }

    /// −x: [−hi, −lo], exact.
    pub fn neg(&self) -> Interval {
        Interval {
            lo: Float::with_val(self.prec(), -&self.hi),
            hi: Float::with_val(self.prec(), -&self.lo),
        }
    }

    /// x·2^e, exact.
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// let x = Interval::pi(64).mul_pow2(3);
    /// assert_eq!(x.mid().to_f64(), 8.0 * std::f64::consts::PI);
    /// ```
    pub fn mul_pow2(&self, e: i32) -> Interval {
        Interval {
            lo: Float::with_val(self.prec(), &self.lo << e),
            hi: Float::with_val(self.prec(), &self.hi << e),
        }
    }

    /// The product: the extremes of the four corner products, rounded outward (two products when
    /// both factors are positive, the common case here).
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// use rug::Float;
    /// let sq = Interval::pi(64).mul(&Interval::pi(64));
    /// assert!(sq.contains(&Float::with_val(300, rug::float::Constant::Pi).square()));
    /// let m = Interval::pi(64).neg().mul(&Interval::ln2(64));
    /// assert!(m.hi() < &0);
    /// ```
    pub fn mul(&self, o: &Interval) -> Interval {
        let p = self.prec_with(o);
        if !self.is_bounded() || !o.is_bounded() {
            return Self::entire(p);
        }
        if self.lo >= 0 && o.lo >= 0 {
            return Interval {
                lo: rounded(p, &self.lo * &o.lo, Round::Down),
                hi: rounded(p, &self.hi * &o.hi, Round::Up),
            };
        }
        self.corners(o, p, |a, b, r| rounded(p, a * b, r))
    }

    /// The quotient: the extremes of the four corner quotients, rounded outward; the whole line
    /// when the divisor encloses 0.
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// use rug::Float;
    /// let one = Interval::point(Float::with_val(64, 1));
    /// assert!(one.div(&Interval::pi(64)).contains(&(1 / Float::with_val(300, rug::float::Constant::Pi))));
    /// assert!(!one.div(&Interval::point(Float::with_val(64, 0))).is_bounded());
    /// ```
    pub fn div(&self, o: &Interval) -> Interval {
        let p = self.prec_with(o);
        if !self.is_bounded() || !o.is_bounded() || o.contains_zero() {
            return Self::entire(p);
        }
        if self.lo >= 0 && o.lo > 0 {
            return Interval {
                lo: rounded(p, &self.lo / &o.hi, Round::Down),
                hi: rounded(p, &self.hi / &o.lo, Round::Up),
            };
        }
        self.corners(o, p, |a, b, r| rounded(p, a / b, r))
    }

    /// 1/x.
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// assert_eq!(Interval::pi(64).recip().mid().to_f64(), std::f64::consts::FRAC_1_PI);
    /// ```
    pub fn recip(&self) -> Interval {
        Interval::point(Float::with_val(self.prec(), 1)).div(self)
    }

    /// The extremes of f over the corners (lo₁|hi₁) × (lo₂|hi₂), each rounded in its direction.
    fn corners(
        &self,
        o: &Interval,
        p: u32,
        f: impl Fn(&Float, &Float, Round) -> Float,
    ) -> Interval {
        let pairs = [
            (&self.lo, &o.lo),
            (&self.lo, &o.hi),
            (&self.hi, &o.lo),
            (&self.hi, &o.hi),
        ];
        let mut lo = Float::with_val(p, rug::float::Special::Infinity);
        let mut hi = Float::with_val(p, rug::float::Special::NegInfinity);
        for (a, b) in pairs {
            let d = f(a, b, Round::Down);
            let u = f(a, b, Round::Up);
            if d.is_nan() || u.is_nan() {
                return Self::entire(p);
            }
            if d < lo {
                lo = d;
            }
            if u > hi {
                hi = u;
            }
        }
        Interval { lo, hi }
    }

    /// An increasing function applied to both ends, each rounded outward.
    fn increasing(&self, f: impl Fn(&Float, Round) -> Float) -> Interval {
        if !self.is_bounded() {
            return Self::entire(self.prec());
        }
        let (lo, hi) = (f(&self.lo, Round::Down), f(&self.hi, Round::Up));
        if lo.is_nan() || hi.is_nan() {
            return Self::entire(self.prec());
        }
        Interval { lo, hi }
    }

    /// √x, for x ≥ 0 (the whole line if the interval reaches below 0).
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// use rug::Float;
    /// let r = Interval::point(Float::with_val(64, 2)).sqrt();
    /// assert!(r.contains(&Float::with_val(300, 2).sqrt()));
    /// ```
    pub fn sqrt(&self) -> Interval {
        if self.lo < 0 {
            return Self::entire(self.prec());
        }
        let p = self.prec();
        self.increasing(|x, r| rounded(p, x.sqrt_ref(), r))
    }

    /// eˣ.
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// use rug::Float;
    /// assert!(Interval::ln2(64).exp().contains(&Float::with_val(64, 2)));
    /// ```
    pub fn exp(&self) -> Interval {
        let p = self.prec();
        self.increasing(|x, r| rounded(p, x.exp_ref(), r))
    }

    /// 2ˣ.
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// use rug::{Float, Rational};
    /// // 2^(−37/2) encloses the 300-bit value.
    /// let x = Interval::rational(&Rational::from((-37, 2)), 64).exp2();
    /// assert!(x.contains(&Float::with_val(300, Float::with_val(300, -18.5).exp2())));
    /// ```
    pub fn exp2(&self) -> Interval {
        let p = self.prec();
        self.increasing(|x, r| rounded(p, x.exp2_ref(), r))
    }

    /// eˣ − 1 without the cancellation of computing eˣ first (MPFR's expm1, increasing).
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// use rug::Float;
    /// assert!(Interval::ln2(64).expm1().contains(&Float::with_val(64, 1)));
    /// ```
    pub fn expm1(&self) -> Interval {
        let p = self.prec();
        self.increasing(|x, r| rounded(p, x.exp_m1_ref(), r))
    }

    /// ln x, for x > 0 (the whole line if the interval reaches 0 or below).
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// use rug::Float;
    /// let l = Interval::point(Float::with_val(64, 2)).ln();
    /// assert!(l.contains(&Float::with_val(300, rug::float::Constant::Log2)));
    /// ```
    pub fn ln(&self) -> Interval {
        if self.lo <= 0 {
            return Self::entire(self.prec());
        }
        let p = self.prec();
        self.increasing(|x, r| rounded(p, x.ln_ref(), r))
    }

    /// xᵏ for x ≥ 0 and an integer k (increasing there; the whole line if x reaches below 0).
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// use rug::{Float, Rational};
    /// let x = Interval::rational(&Rational::from((1, 3)), 64).powu(5);
    /// assert!(*x.lo() <= Rational::from((1, 243)) && Rational::from((1, 243)) <= *x.hi());
    /// assert!(Interval::point(Float::with_val(64, 0)).powu(3).is_point());
    /// ```
    pub fn powu(&self, k: u32) -> Interval {
        if self.lo < 0 {
            return Self::entire(self.prec());
        }
        let p = self.prec();
        self.increasing(|x, r| rounded(p, x.pow(k), r))
    }

    /// (sin x, cos x) for x in [0, π/2], where sin increases and cos decreases; the whole line for
    /// both if the interval leaves that quarter turn.
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// use rug::Float;
    /// let third_pi = Interval::pi(64).div(&Interval::point(Float::with_val(64, 3)));
    /// let (s, c) = third_pi.sin_cos_quarter();
    /// assert!(c.contains(&Float::with_val(64, 0.5)));
    /// assert!(s.contains(&(Float::with_val(300, 3).sqrt() / 2u32)));
    /// ```
    pub fn sin_cos_quarter(&self) -> (Interval, Interval) {
        let p = self.prec();
        let quarter = Self::pi(p).mul_pow2(-1);
        if !self.is_bounded() || self.lo < 0 || self.hi > quarter.lo {
            return (Self::entire(p), Self::entire(p));
        }
        let sin = self.increasing(|x, r| rounded(p, x.sin_ref(), r));
        let cos = Interval {
            lo: rounded(p, self.hi.cos_ref(), Round::Down),
            hi: rounded(p, self.lo.cos_ref(), Round::Up),
        };
        (sin, cos)
    }

    /// The enclosure cut to [a, b] (a ≤ b): for a quantity known on other grounds to lie there,
    /// such as a cosine computed as a quotient that rounding or a wide divisor pushed past ±1.
    /// An enclosure that misses [a, b] entirely is cut to its nearer end.
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// use rug::Float;
    /// let wide = Interval::from_ends(Float::with_val(64, -3), Float::with_val(64, 0.5));
    /// let c = wide.clamp(-1, 1);
    /// assert_eq!((c.lo().to_f64(), c.hi().to_f64()), (-1.0, 0.5));
    /// assert!(Interval::entire(64).clamp(0, 1).is_bounded());
    /// ```
    pub fn clamp(&self, a: i32, b: i32) -> Interval {
        let p = self.prec();
        let (fa, fb) = (Float::with_val(p, a), Float::with_val(p, b));
        let lo = if self.lo.is_nan() || self.lo < fa {
            fa.clone()
        } else {
            self.lo.clone().min(&fb)
        };
        let hi = if self.hi.is_nan() || self.hi > fb {
            fb
        } else {
            self.hi.clone().max(&fa)
        };
        Interval { lo, hi }
    }

    /// arccos x for x in [−1, 1], where it decreases (the whole line if the interval leaves it).
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// use rug::Float;
    /// let half = Interval::point(Float::with_val(64, 0.5)).acos();
    /// // arccos ½ = π/3.
    /// assert!(half.contains(&(Float::with_val(300, rug::float::Constant::Pi) / 3u32)));
    /// ```
    pub fn acos(&self) -> Interval {
        let p = self.prec();
        if !self.is_bounded() || self.lo < -1 || self.hi > 1 {
            return Self::entire(p);
        }
        Interval {
            lo: rounded(p, self.hi.acos_ref(), Round::Down),
            hi: rounded(p, self.lo.acos_ref(), Round::Up),
        }
    }

    /// The smallest interval holding both.
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// use rug::Float;
    /// let h = Interval::point(Float::with_val(64, 2)).hull(&Interval::point(Float::with_val(64, -1)));
    /// assert_eq!((h.lo().to_f64(), h.hi().to_f64()), (-1.0, 2.0));
    /// ```
    pub fn hull(&self, o: &Interval) -> Interval {
        if !self.is_bounded() || !o.is_bounded() {
            return Self::entire(self.prec_with(o));
        }
        let p = self.prec_with(o);
        let lo = if self.lo <= o.lo { &self.lo } else { &o.lo };
        let hi = if self.hi >= o.hi { &self.hi } else { &o.hi };
        Interval {
            lo: rounded(p, lo, Round::Down),
            hi: rounded(p, hi, Round::Up),
        }
    }

    /// The same enclosure at `prec` bits, rounded outward.
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// let narrow = Interval::pi(200).with_prec(53);
    /// assert!(narrow.prec() == 53 && narrow.contains(&Interval::pi(200).mid()));
    /// ```
    pub fn with_prec(&self, prec: u32) -> Interval {
        if !self.is_bounded() {
            return Self::entire(prec);
        }
        Interval {
            lo: rounded(prec, &self.lo, Round::Down),
            hi: rounded(prec, &self.hi, Round::Up),
        }
    }

    /// An upper bound of the distance from [`Interval::mid`] to either end, at 64 bits: the
    /// radius of the enclosure as a ball about its midpoint (+∞ when unbounded).
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// use rug::Float;
    /// let i = Interval::from_ends(Float::with_val(64, 1), Float::with_val(64, 2));
    /// assert_eq!(i.radius().to_f64(), 0.5);
    /// ```
    pub fn radius(&self) -> Float {
        if !self.is_bounded() {
            return Float::with_val(64, rug::float::Special::Infinity);
        }
        let m = self.mid();
        let up = rounded(64, &self.hi - &m, Round::Up);
        let down = rounded(64, &m - &self.lo, Round::Up);
        up.max(&down)
    }

    /// xʸ for x > 0: monotone in each argument, so the extremes lie at the four corners; the
    /// exponent may be any enclosure, e.g. one affine in n such as n/2 or −n/2.
    ///
    /// ```
    /// use brdfnorm::numeric::Interval;
    /// use rug::{Float, Rational};
    /// // (1/2)^(37/2) = 2^(−18.5).
    /// let half = Interval::rational(&Rational::from((1, 2)), 64);
    /// let x = half.pow(&Interval::rational(&Rational::from((37, 2)), 64));
    /// assert!(x.contains(&Float::with_val(300, Float::with_val(300, -18.5).exp2())));
    /// ```
    pub fn pow(&self, y: &Interval) -> Interval {
        let p = self.prec_with(y);
        if !self.is_bounded() || !y.is_bounded() || self.lo <= 0 {
            return Self::entire(p);
        }
        self.corners(y, p, |a, b, r| rounded(p, a.pow(b), r))
    }
}
