//! Route (a): the closed forms of docs/math.md evaluated exactly at integer n.
//!
//! At an exceptional exponent r the closed form N(n)/D(n) is 0/0; its value there is the limit
//! N′(r)/D′(r) (l'Hôpital, N and D analytic with simple zeros at r), computed exactly with
//! d/dn 2^(−n/2) = −(ln 2/2)·2^(−n/2). These limits are the values docs/math.md states
//! 4π(1 − ln 2), 4π(2 ln 2 − 1) and 4π ln 2.

use super::Result;
use crate::exact::{QSqrt2, Rat, WithLn2};

use super::{Energy, Lobe};

/// A closed form: E(n)/π for a lobe at integer n. The verifier takes one of these so that tests can
/// substitute a wrong formula and watch it be rejected.
pub type ClosedForm<R> = fn(Lobe, i64) -> Result<Energy<R>>;

/// E(n) by the closed form, exactly, at integer n (docs/math.md, § Derivation 1: Phong and
/// "Derivation 2: Blinn-Phong").
///
/// | lobe | E(n)/π |
/// |---|---|
/// | phong | 2/(n+1) |
/// | phong-brdf | 2/(n+2) |
/// | blinn-phong-brdf | 8(n + 2^(−n/2))/((n+2)(n+4)) |
/// | blinn-phong | 8(1 − 2^(−(n+2)/2))/(n+2) |
///
/// At the exceptional exponents (0/0) the value is the l'Hôpital limit N′(r)/D′(r): 4(1 − ln 2)
/// and 4(2 ln 2 − 1) for blinn-phong-brdf at −2 and −4, 4 ln 2 for blinn-phong at −2.
///
/// # Errors
/// [`super::Error::Diverges`] outside the lobe's domain (phong n ≤ −1, phong-brdf n ≤ −2);
/// [`super::Error::ExponentOutOfRange`] beyond |n| ≤ [`super::MAX_EXACT_N`] (the arithmetic on
/// n is i64, and 2^(−n/2) has |n|/2 bits).
///
/// ```
/// use brdfnorm::lobe::{Lobe, closed};
/// let e = closed::energy::<rug::Rational>(Lobe::BlinnPhongBrdf, 1).unwrap();
/// assert_eq!(e.to_string(), "π·(8/15 + 4/15·√2)");
/// assert_eq!(e.factor().to_string(), "(15/4 − 15/8·√2)/π");
/// let e = closed::energy::<rug::Rational>(Lobe::BlinnPhongBrdf, -2).unwrap();
/// assert_eq!(e.to_string(), "π·(4 − 4·ln 2)");
/// assert_eq!(closed::energy::<rug::Rational>(Lobe::Phong, 3).unwrap().to_string(), "π/2");
/// assert!(closed::energy::<rug::Rational>(Lobe::PhongBrdf, -2).is_err());
/// assert!(closed::energy::<rug::Rational>(Lobe::Phong, i64::MAX).is_err(), "no i64 overflow");
/// ```
pub fn energy<R: Rat>(lobe: Lobe, n: i64) -> Result<Energy<R>> {
    lobe.check_exact(n)?;
    let q = |v: i64| QSqrt2::<R>::from_i64(v);
    let alg = |x: QSqrt2<R>| WithLn2::algebraic(x);
    let div = |num: QSqrt2<R>, den: i64| {
        num.checked_div(&q(den))
            .expect("denominator nonzero off the exceptional set")
    };
    let over_pi = match lobe {
        Lobe::Phong => alg(div(q(2), n + 1)),
        Lobe::PhongBrdf => alg(div(q(2), n + 2)),
        Lobe::BlinnPhongBrdf => match n {
            // N(n) = n + 2^(−n/2), D(n) = (n+2)(n+4): N′ = 1 − (ln 2/2)·2^(−n/2), D′ = 2n + 6.
            -2 | -4 => {
                let n_prime = WithLn2::new(q(1), QSqrt2::pow2_half(-n).mul_pow2(-1).neg());
                n_prime.scale(&div(q(8), 2 * n + 6))
            }
            _ => alg(div(
                q(n).add(&QSqrt2::pow2_half(-n)).scale(&R::from_i64(8)),
                (n + 2) * (n + 4),
            )),
        },
        Lobe::BlinnPhong => match n {
            // N(n) = 1 − 2^(−(n+2)/2), D(n) = n + 2: N′(−2) = ln 2/2, D′ = 1.
            -2 => WithLn2::new(q(0), q(4)),
            _ => alg(div(
                q(1).sub(&QSqrt2::pow2_half(-(n + 2)))
                    .scale(&R::from_i64(8)),
                n + 2,
            )),
        },
    };
    Ok(Energy { over_pi })
}
