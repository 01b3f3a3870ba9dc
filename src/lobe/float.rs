//! Big-float enclosures of E(n) and F(n) (midpoint–radius balls, [`Ball`]), for real n and for
//! exact values.
//!
//! **Real n** ([`energy_approx`]). The closed forms are 0/0 at n = −2 and n = −4, and evaluating
//! them as written cancels catastrophically nearby. Write n = r + ε about the nearest root
//! r ∈ {−2, −4} of N(n) = n + 2^(−n/2); since r + 2^(−r/2) = 0,
//!
//! ```text
//! N(n) = ε + 2^(−r/2)·(2^(−ε/2) − 1) = ε + 2^(−r/2)·expm1(−ε·ln2/2)
//! ```
//!
//! exactly, for every n. The factor ε of (n+2)(n+4) cancels symbolically, leaving
//! E/(8π) = (1 + 2^(−r/2)·expm1(−ε ln2/2)/ε) / m with m the other factor (n+4 or n+2), which has
//! only the mild cancellation of 1 − ln 2 or 1 − 2 ln 2 at ε → 0, and reaches the limits of
//! docs/math.md at ε = 0. ε and m are exact rationals (n is taken exactly as typed).
//! Blinn-Phong without the cosine is E = −8π·expm1(−ε ln2/2)/ε with ε = n + 2.
//!
//! **Exact values** ([`exact_approx`]): a + b√2 (+ (c + d√2)·ln 2), times π^±1.

use rug::{Float, Integer, Rational};

use super::Result;
use crate::exact::{QSqrt2, Rat, WithLn2};
use crate::numeric::Ball;
use crate::numeric::over_pi::over_pi;

use super::{Energy, Factor, Lobe};

/// An enclosure of E(n) at a real n (an exact rational) and working precision `prec` (see
/// [`Ball`]). Near the 0/0 exponents the cancelling factor is removed symbolically (module
/// docs), so the enclosure stays a few ulps wide even at n = −2 ± 10⁻³⁰ and at n = −2 itself,
/// where the limit 4π ln 2 (or 4π(1 − ln 2), 4π(2 ln 2 − 1)) is evaluated directly.
///
/// # Errors
/// [`super::Error::Diverges`] outside the lobe's domain.
///
/// ```
/// use brdfnorm::lobe::{Lobe, float};
/// use rug::Rational;
/// // blinn-phong at n = −2: E = 4π ln 2 = 8.7103443612144093…
/// let e = float::energy_approx(Lobe::BlinnPhong, &Rational::from(-2), 100).unwrap();
/// assert_eq!(e.mid().to_f64(), 8.710344361214409);
/// assert!(e.is_tight());
/// assert!(float::energy_approx(Lobe::Phong, &Rational::from(-1), 100).is_err());
/// ```
pub fn energy_approx(lobe: Lobe, n: &Rational, prec: u32) -> Result<Ball> {
    lobe.check_domain(n)?;
    let pi = Ball::pi(prec);
    let q = |r: Rational| Ball::rational(&r, prec);
    let e = match lobe {
        Lobe::Phong => pi.mul_pow2(1).div(&q(Rational::from(n + 1))),
        Lobe::PhongBrdf => pi.mul_pow2(1).div(&q(Rational::from(n + 2))),
        Lobe::BlinnPhongBrdf => {
            let (r, other): (i32, Rational) = if *n >= -3 {
                (-2, Rational::from(n + 4))
            } else {
                (-4, Rational::from(n + 2))
            };
            let eps = Rational::from(n - r);
            // 1 + 2^(−r/2)·expm1(−ε ln2/2)/ε, or its limit 1 − 2^(−r/2)·ln2/2 at ε = 0.
            let s = -r / 2; // 2^(−r/2) = 2^s
            let ratio = expm1_ratio(&eps, prec);
            let one = Ball::exact(Float::with_val(prec, 1));
            let num = one.add(&ratio.mul_pow2(s));
            pi.mul_pow2(3).mul(&num).div(&q(other))
        }
        Lobe::BlinnPhong => {
            let eps = Rational::from(n + 2);
            pi.mul_pow2(3).mul(&expm1_ratio(&eps, prec).neg())
        }
    };
    Ok(e)
}

/// expm1(−ε·ln2/2)/ε, and its limit −ln2/2 at ε = 0.
fn expm1_ratio(eps: &Rational, prec: u32) -> Ball {
    let half_ln2 = Ball::ln2(prec).mul_pow2(-1);
    if eps.is_zero() {
        return half_ln2.neg();
    }
    let e = Ball::rational(eps, prec);
    half_ln2.mul(&e).neg().expm1().div(&e)
}

/// An enclosure of F(n) = 1/E(n) at a real n (one division more than [`energy_approx`]).
///
/// # Errors
/// As [`energy_approx`].
///
/// ```
/// use brdfnorm::lobe::{Lobe, float};
/// use rug::Rational;
/// // blinn-phong-brdf at n = −4: F = 1/(4π(2 ln 2 − 1)) = 0.20600215678853759…
/// let f = float::factor_approx(Lobe::BlinnPhongBrdf, &Rational::from(-4), 100).unwrap();
/// assert_eq!(f.mid().to_f64(), 0.2060021567885376);
/// ```
pub fn factor_approx(lobe: Lobe, n: &Rational, prec: u32) -> Result<Ball> {
    Ok(energy_approx(lobe, n, prec)?.recip())
}

/// a + b√2 written over a common denominator as (A + B√2)/L with integers A, B, L.
///
/// Converting a and b to floats separately costs two full-precision divisions; this way the only
/// full-precision operations are √2 and one sum, and the caller divides by L once, in integers
/// ([`Ball::div_integer`], a pass over the long operand). B is carried at its own length
/// ([`Ball::short_integer`]), so B√2 is a pass too, not a full-length product; the numerator
/// is at `prec` bits.
fn over_common_denominator<R: Rat>(x: &QSqrt2<R>, prec: u32) -> (Ball, Integer) {
    let (a, b) = (x.a().to_rug(), x.b().to_rug());
    let l = Integer::from(a.denom().lcm_ref(b.denom()));
    let int_num = |r: &Rational| r.numer() * Integer::from(l.div_exact_ref(r.denom()));
    let big = Ball::integer(&int_num(&a), prec);
    let num = if b.is_zero() {
        big
    } else {
        let sqrt2 = Ball::exact(Float::with_val(prec, 2)).sqrt();
        big.add(&Ball::short_integer(&int_num(&b), prec).mul(&sqrt2))
    };
    (num, l)
}

/// An enclosure of an element a + b√2 of Q(√2) at `prec` bits: (A + B√2)/L over the common
/// denominator L, so that only √2, one product, one sum and one division are rounded.
///
/// ```
/// use brdfnorm::exact::QSqrt2;
/// use brdfnorm::lobe::float;
/// use rug::Rational;
/// // 1 + √2 = 2.41421356237309504…
/// let x = float::qsqrt2_approx(&QSqrt2::new(Rational::from(1), Rational::from(1)), 64);
/// assert_eq!(x.mid().to_f64(), 2.414213562373095);
/// ```
pub fn qsqrt2_approx<R: Rat>(x: &QSqrt2<R>, prec: u32) -> Ball {
    let (num, den) = over_common_denominator(x, prec);
    num.div_integer(&den)
}

/// An enclosure of an element α + β·ln 2 at `prec` bits (α and β by [`qsqrt2_approx`]; the sum's
/// cancellation shows in the enclosure's width).
///
/// ```
/// use brdfnorm::exact::{QSqrt2, WithLn2};
/// use brdfnorm::lobe::float;
/// use rug::Rational;
/// // 4 − 4 ln 2 = 1.22741127776021876…
/// let x = WithLn2::new(QSqrt2::<Rational>::from_i64(4), QSqrt2::from_i64(-4));
/// assert_eq!(float::with_ln2_approx(&x, 64).mid().to_f64(), 1.2274112777602189);
/// ```
pub fn with_ln2_approx<R: Rat>(x: &WithLn2<R>, prec: u32) -> Ball {
    let alg = qsqrt2_approx(x.alg(), prec);
    if x.ln2_part().is_zero() {
        return alg;
    }
    alg.add(&qsqrt2_approx(x.ln2_part(), prec).mul(&Ball::ln2(prec)))
}

/// An enclosure of an exact energy or factor at `prec` bits.
///
/// For E = π(A + B√2)/L the full-precision operations are: π's series (which ends in the one
/// full-precision division), √2 (odd n only), the sum and one product; B·√2 and the division by
/// L are passes over the long operand (L, A and B are integers of far fewer bits than p). Above
/// 2¹⁶ bits π and the algebraic part are computed side by side. F = (A + B√2)/(L·π) above 2¹⁶
/// bits divides by π within the series ([`crate::numeric::over_pi`]): √2 and √10005 and a
/// product by √10005 beside the series, the series' halves, one division and one product after
/// it.
///
/// ```
/// use brdfnorm::lobe::{Lobe, closed, float::{self, ExactValue}};
/// use rug::Rational;
/// // F(37) of blinn-phong-brdf = 41·39/(8π(2^(−37/2) + 37)) = 1.71951848277726811…
/// let f = closed::energy::<Rational>(Lobe::BlinnPhongBrdf, 37).unwrap().factor();
/// let x = float::exact_approx(ExactValue::Factor(&f), 64);
/// assert_eq!(x.mid().to_f64(), 1.719518482777268);
/// ```
pub fn exact_approx<R: Rat>(v: ExactValue<'_, R>, prec: u32) -> Ball {
    match v {
        ExactValue::Energy(Energy { over_pi }) => match over_pi.as_algebraic() {
            Some(alg) => {
                let (pi, (num, den)) = beside_pi(prec, || over_common_denominator(alg, prec));
                num.mul(&pi).div_integer(&den)
            }
            None => {
                let (pi, x) = beside_pi(prec, || with_ln2_approx(over_pi, prec));
                x.mul(&pi)
            }
        },
        // At high precision the one full-precision division is the series' own (over_pi) and
        // L is divided out in integers; below, one division by L·π costs less than a product
        // and a lookup of the cached 1/π.
        ExactValue::Factor(Factor::Algebraic { times_pi }) if prec >= BESIDE_PI_BITS => {
            over_pi(prec, || {
                let (num, den) = over_common_denominator(times_pi, prec);
                num.div_integer(&den)
            })
        }
        ExactValue::Factor(Factor::Algebraic { times_pi }) => {
            let (num, den) = over_common_denominator(times_pi, prec);
            num.div(&Ball::short_integer(&den, prec).mul(&Ball::pi(prec)))
        }
        ExactValue::Factor(Factor::Reciprocal { energy_over_pi }) => {
            let (pi, x) = beside_pi(prec, || with_ln2_approx(energy_over_pi, prec));
            x.mul(&pi).recip()
        }
        ExactValue::FactorOf(e) => exact_approx(ExactValue::Energy(e), prec).recip(),
    }
}

/// From this precision on, π and the rest of an exact value are computed side by side.
const BESIDE_PI_BITS: u32 = 1 << 16;

/// π and the π-free part `rest`, side by side once the precision pays for a second core (at a
/// million digits √2 would otherwise wait for π's series), in turn below that.
fn beside_pi<T: Send>(prec: u32, rest: impl FnOnce() -> T + Send) -> (Ball, T) {
    if prec >= BESIDE_PI_BITS {
        rayon::join(|| Ball::pi(prec), rest)
    } else {
        (Ball::pi(prec), rest())
    }
}

/// Either exact quantity, for [`exact_approx`].
#[derive(Debug)]
pub enum ExactValue<'a, R> {
    /// E(n).
    Energy(&'a Energy<R>),
    /// F(n).
    Factor(&'a Factor<R>),
    /// F(n) as 1/E(n), one division more than the exact E: where the exact inverse of E costs
    /// more than that division (a + b√2 with thousands of bits, at a hundred digits).
    FactorOf(&'a Energy<R>),
}

impl<R> Clone for ExactValue<'_, R> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<R> Copy for ExactValue<'_, R> {}
