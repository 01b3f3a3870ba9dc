//! Route (b): direct exact integration of the reduced integrand for one specific integer n.
//!
//! Nothing here knows a closed form. The integrand is written as a [`HalfPoly`] and integrated
//! term by term ([`HalfPoly::integrate`]):
//!
//! - Phong lobes: 2π ∫₀¹ t^w dt with w = n or n + 1 — a single power.
//! - Blinn-Phong lobes, [`energy`]: the substitution u = (1+t)/2 (t = 2u − 1, dt = 2 du,
//!   t ∈ \[0, 1\] ↦ u ∈ \[1/2, 1\]) turns ((1+t)/2)^(n/2)·t^c into 2u^(n/2)(2u − 1)^c, a
//!   polynomial with half-integer exponents for odd n; u⁻¹ terms integrate to ln 2 at the
//!   exceptional exponents.
//! - Blinn-Phong lobes, [`energy_binomial`], even n ≥ 0 only: the binomial expansion
//!   ((1+t)/2)^m = 2^(−m) Σₖ C(m,k) tᵏ in t itself, a third route sharing nothing with the
//!   substitution but the power rule. Its cost grows like m² big-number operations, so it serves
//!   tests and small ranges.

use super::{Error, Result};
use crate::exact::{HalfPoly, Point, Rat};

use super::{Energy, Lobe};

fn from_integral<R: Rat>(lobe: Lobe, n: i64, poly: &HalfPoly<R>, lo: Point) -> Result<Energy<R>> {
    lobe.check_domain(&rug::Rational::from(n))?;
    let v = poly
        .integrate(lo, Point::Pow2(0))
        .map_err(|_| Error::Diverges {
            lobe,
            bound: lobe.convergence_bound().unwrap_or(i64::MIN),
            n: n.to_string(),
        })?;
    Ok(Energy { over_pi: v })
}

/// E(n) by direct exact integration at integer n, knowing no closed form: E/π = 2∫₀¹ tʷ dt for
/// the Phong lobes (w = n, n + 1); for the Blinn-Phong lobes, after u = (1+t)/2,
/// E/π = ∫_{1/2}^{1} (8u^(n/2+1) − 4u^(n/2)) du (with the cosine) or ∫_{1/2}^{1} 4u^(n/2) du
/// (without), where a u⁻¹ term gives the ln 2 of the exceptional exponents.
///
/// # Errors
/// [`Error::Diverges`] outside the lobe's domain.
///
/// ```
/// use brdfnorm::lobe::{Lobe, direct};
/// // blinn-phong at n = −2: ∫_{1/2}^{1} 4u⁻¹ du = 4 ln 2.
/// let e = direct::energy::<rug::Rational>(Lobe::BlinnPhong, -2).unwrap();
/// assert_eq!(e.to_string(), "π·(4·ln 2)");
/// // phong-brdf: 2π/(n+2) = 2π/7 at n = 5.
/// let e = direct::energy::<rug::Rational>(Lobe::PhongBrdf, 5).unwrap();
/// assert_eq!(e.to_string(), "2π/7");
/// ```
pub fn energy<R: Rat>(lobe: Lobe, n: i64) -> Result<Energy<R>> {
    lobe.check_exact(n)?;
    let c = |v: i64| R::from_i64(v);
    match lobe {
        // E/π = 2 ∫₀¹ t^w dt
        Lobe::Phong => from_integral(lobe, n, &HalfPoly::monomial(2 * n, c(2)), Point::Zero),
        Lobe::PhongBrdf => {
            from_integral(lobe, n, &HalfPoly::monomial(2 * (n + 1), c(2)), Point::Zero)
        }
        // E/π = 2 ∫_{1/2}^{1} u^(n/2)·(2u − 1)·2 du = ∫ (8u^(n/2+1) − 4u^(n/2)) du
        Lobe::BlinnPhongBrdf => {
            let mut p = HalfPoly::monomial(n + 2, c(8));
            p.add_term(n, c(-4));
            from_integral(lobe, n, &p, Point::Pow2(-1))
        }
        // E/π = 2 ∫_{1/2}^{1} u^(n/2)·2 du
        Lobe::BlinnPhong => from_integral(lobe, n, &HalfPoly::monomial(n, c(4)), Point::Pow2(-1)),
    }
}

/// E(n) of a Blinn-Phong lobe by binomial expansion in t, for even n = 2m ≥ 0:
/// E/π = 2^(1−m) Σₖ C(m,k) ∫₀¹ t^(k+c) dt = 2^(1−m) Σₖ C(m,k)/(k+c+1), with c = 1 for the BRDF
/// and 0 without the cosine. `None` elsewhere (odd or negative n, where ((1+t)/2)^(n/2) is no
/// polynomial in t, and the Phong lobes, where it would be [`energy`] again).
///
/// ```
/// use brdfnorm::lobe::{Lobe, direct};
/// // n = 2: E/π = (1/2 + 1/3) = 5/6, the closed form 8(2 + 1/2)/(4·6).
/// let e = direct::energy_binomial::<rug::Rational>(Lobe::BlinnPhongBrdf, 2).unwrap();
/// assert_eq!(e.to_string(), "5π/6");
/// assert!(direct::energy_binomial::<rug::Rational>(Lobe::BlinnPhong, 3).is_none());
/// ```
pub fn energy_binomial<R: Rat>(lobe: Lobe, n: i64) -> Option<Energy<R>> {
    let with_t = match lobe {
        Lobe::BlinnPhongBrdf => 1,
        Lobe::BlinnPhong => 0,
        Lobe::Phong | Lobe::PhongBrdf => return None,
    };
    if n < 0 || n % 2 != 0 {
        return None;
    }
    let m = n / 2;
    // E/π = 2 · 2^(−m) Σₖ C(m,k) t^(k + with_t)
    let mut p = HalfPoly::zero();
    let mut binom = R::one().mul_pow2(1 - m);
    for k in 0..=m {
        p.add_term(2 * (k + with_t), binom.clone());
        binom = binom
            .mul(&R::from_i64(m - k))
            .checked_div(&R::from_i64(k + 1))
            .expect("k + 1 > 0");
    }
    let over_pi = p.integrate(Point::Zero, Point::Pow2(0)).ok()?;
    Some(Energy { over_pi })
}
