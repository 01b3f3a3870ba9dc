//! Is the reflected energy largest with the light along the normal? For each lobe and exponent n,
//! decide whether E(α) ≤ E(0) for all α ∈ [0°, 90°).
//!
//! Evidence, per n: a scan of E(α)/E(0) at every 0.5° (computation (a) at 64 bits), a
//! golden-section refinement around every interior local maximum, and the curvature at α = 0 —
//! E is even in α (rotating L by ±α about the normal mirrors the configuration), so E′(0) = 0 and
//! the sign of E″(0) decides the neighbourhood of 0; it is taken from a second difference at
//! 256 bits. A scanned ratio above 1 is re-evaluated with both computations at 30 digits before
//! it is reported as a counterexample, together with the factor 1/max E that would normalize
//! the lobe.

use rayon::prelude::*;
use rug::{Float, Rational};
use serde::Serialize;

use super::{Error, Result};
use super::{both, energy_scan, primary, radians_ball, ratio_fast};
use crate::lobe::Lobe;
use crate::numeric::{Ball, round_to_digits};

/// The largest exponent the maximum check takes: the 64-bit scan resolves the peak of E(α)/E(0)
/// to well within its width up to here.
pub const MAX_N: i64 = 4096;

/// The most exponents one check takes.
pub const MAX_POINTS: usize = 100_000;

/// The exponents start, start + step, … ≤ end as the check takes them, stepped exactly: real
/// exponents from 0 to [`MAX_N`], at most [`MAX_POINTS`] of them.
///
/// # Errors
/// [`super::Error::CheckMaxRange`] naming the range.
///
/// ```
/// use brdfnorm::albedo::maximum::exponents;
/// use rug::Rational;
/// let r = |a: i64, b: i64| Rational::from((a, b));
/// assert_eq!(exponents(&r(0, 1), &r(256, 1), &r(1, 1)).unwrap().len(), 257);
/// let quarters: Vec<Rational> = (2..=8).map(|k| r(k, 4)).collect();
/// assert_eq!(exponents(&r(1, 2), &r(2, 1), &r(1, 4)).unwrap(), quarters);
/// assert!(exponents(&r(-1, 1), &r(3, 1), &r(1, 1)).is_err());
/// assert!(exponents(&r(0, 1), &r(5000, 1), &r(1, 1)).is_err());
/// assert!(exponents(&r(0, 1), &r(1, 1), &r(0, 1)).is_err());
/// // A decimal step is exact: 0.3 · 3 is 9/10, not 0.8999999999999999.
/// let tenths: Vec<Rational> = [0, 3, 6, 9].map(|k| r(k, 10)).to_vec();
/// assert_eq!(exponents(&r(0, 1), &r(1, 1), &r(3, 10)).unwrap(), tenths);
/// ```
pub fn exponents(start: &Rational, end: &Rational, step: &Rational) -> Result<Vec<Rational>> {
    let bad = || super::Error::CheckMaxRange {
        start: start.to_string(),
        end: end.to_string(),
        step: step.to_string(),
    };
    if *start < 0 || *end > MAX_N || start > end || *step <= 0 {
        return Err(bad());
    }
    let count = (Rational::from(end - start) / step).floor();
    if count >= MAX_POINTS as i64 {
        return Err(bad());
    }
    let count = count.numer().to_i64().ok_or_else(bad)?;
    Ok((0..=count)
        .map(|k| start + Rational::from(step * k))
        .collect())
}

/// Scan step, degrees.
pub const STEP_DEG: f64 = 0.5;

/// The verdict for one lobe and exponent.
#[derive(Clone, Debug, Serialize)]
pub struct Verdict {
    /// The lobe.
    pub lobe: Lobe,
    /// The exponent, exact (`9/10`).
    #[serde(rename = "n")]
    pub n_exact: String,
    /// The exponent, the nearest double (the scan's exponent).
    #[serde(rename = "n_value")]
    pub n: f64,
    /// Whether E(α) ≤ E(0) on the whole scan (and the refinements).
    pub holds: bool,
    /// Whether E is constant in α (n = 0 of the Blinn–Phong lobes: the Lambert case).
    pub flat: bool,
    /// The largest E(α)/E(0) at α > 0 and where (degrees).
    pub max_ratio: f64,
    /// Where.
    pub max_at_deg: f64,
    /// E″(0)/E(0), per radian².
    pub curvature: f64,
    /// For a violation: E(α*)/E(0) to 30 digits (both computations agreeing).
    pub counterexample: Option<String>,
    /// For a violation: 1/max E, the factor that would normalize the lobe, to 30 digits.
    pub true_factor: Option<String>,
}

fn curvature(lobe: Lobe, n: f64) -> Result<f64> {
    // Phong's E″(0) is 0 for n ≥ 2 (E loses only O(α^(n+1))), which 2^(−24) at 256 bits shows
    // as below 10⁻⁴⁰; the Blinn–Phong lobes' E″(0) is of order E(0), which 2^(−16) at 96 bits
    // resolves to 2^(−32) at a tenth of the cost of their quadrature at 256 bits.
    let (p, step) = match lobe {
        Lobe::Phong | Lobe::PhongBrdf => (256, 24u32),
        _ => (96, 16u32),
    };
    let nf = Float::with_val(p, n);
    let h = Float::with_val(p, 1) >> step;
    let (e0, _) = primary(lobe, &nf, &Float::with_val(p, 0))?;
    let (eh, _) = primary(lobe, &nf, &h)?;
    // E even: E(h) = E(0) + E″(0)h²/2 + O(h⁴).
    let d = Float::with_val(p, &eh - &e0) * 2u32 / Float::with_val(p, &h * &h) / &e0;
    Ok(d.to_f64())
}

/// Golden-section maximum of the ratio on [lo, hi] degrees (64 bits, 60 steps: 10⁻¹² of the
/// bracket).
fn refine(lobe: Lobe, n: f64, lo: f64, hi: f64) -> Result<(f64, f64)> {
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let (mut a, mut b) = (lo, hi);
    let f = |x: f64| ratio_fast(lobe, n, x);
    let (mut x1, mut x2) = (b - g * (b - a), a + g * (b - a));
    let (mut f1, mut f2) = (f(x1)?, f(x2)?);
    for _ in 0..60 {
        if f1 < f2 {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + g * (b - a);
            f2 = f(x2)?;
        } else {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - g * (b - a);
            f1 = f(x1)?;
        }
    }
    let x = (a + b) / 2.0;
    Ok((x, f(x)?))
}

/// What a scan says: whether E(α) ≤ E(0) holds, and the largest ratio at α > 0 and where.
#[derive(Clone, Debug, PartialEq)]
pub struct Assessment {
    /// The verdict.
    pub holds: bool,
    /// Whether the ratio is 1 everywhere.
    pub flat: bool,
    /// The largest E(α)/E(0) at α > 0.
    pub max_ratio: f64,
    /// Where, degrees.
    pub max_at_deg: f64,
}

/// Judges a scan of E(α)/E(0) (`ratios` at `angles`, degrees, starting at 0) and E″(0)/E(0):
/// every interior local maximum (a strict rise from the left) is refined by `refine(lo, hi)`;
/// the assumption holds if no ratio exceeds 1 by more than the 64-bit resolution (10⁻¹²) and
/// E″(0) ≤ 0 (below 10⁻⁴⁰ counts as 0).
///
/// # Errors
/// Those of `refine`.
pub fn assess(
    angles: &[f64],
    ratios: &[f64],
    curvature: f64,
    refine: &dyn Fn(f64, f64) -> Result<(f64, f64)>,
) -> Result<Assessment> {
    let flat = ratios.iter().all(|r| (r - 1.0).abs() < 1e-12);
    let (mut max_ratio, mut max_at) = (f64::NEG_INFINITY, 0.0);
    for (i, (&a, &r)) in angles.iter().zip(ratios).enumerate().skip(1) {
        // A plateau at the 64-bit resolution is not a peak.
        let interior_peak = i + 1 < ratios.len() && r > ratios[i - 1] && r >= ratios[i + 1];
        let (a, r) = if interior_peak && !flat {
            refine(angles[i - 1], angles[i + 1])?
        } else {
            (a, r)
        };
        if r > max_ratio {
            max_ratio = r;
            max_at = a;
        }
    }
    // Phong with n ≥ 2 loses only O(α^(n+1)) of its energy at small α, so E″(0) = 0 there.
    let holds = flat || (max_ratio <= 1.0 + 1e-12 && curvature <= 1e-40);
    Ok(Assessment {
        holds,
        flat,
        max_ratio,
        max_at_deg: max_at,
    })
}

/// The verdict for one lobe and exponent.
///
/// # Errors
/// A quadrature that does not converge.
pub fn verdict(lobe: Lobe, n: f64) -> Result<Verdict> {
    let steps = (90.0 / STEP_DEG) as usize; // α = 0, 0.5, …, 89.5
    let angles: Vec<f64> = (0..steps).map(|i| i as f64 * STEP_DEG).collect();
    let e0 = energy_scan(lobe, n, 0.0)?;
    let ratios: Vec<f64> = angles
        .iter()
        .map(|&a| Ok(energy_scan(lobe, n, a)? / e0))
        .collect::<Result<_>>()?;
    let flat = ratios.iter().all(|r| (r - 1.0).abs() < 1e-12);
    let curvature = if flat { 0.0 } else { curvature(lobe, n)? };
    let a = assess(&angles, &ratios, curvature, &|lo, hi| {
        refine(lobe, n, lo, hi)
    })?;
    let (holds, max_ratio, max_at) = (a.holds, a.max_ratio, a.max_at_deg);
    let (counterexample, true_factor) = if holds {
        (None, None)
    } else {
        let nn = n;
        let ratio = round_to_digits::<Error, _>(30, 8, |p| {
            let nf = Float::with_val(p, nn);
            let a = both(lobe, &nf, &radians_ball(max_at, p))?;
            Ok(a.div(&both(lobe, &nf, &Ball::exact(Float::with_val(p, 0)))?))
        })?;
        let factor = round_to_digits::<Error, _>(30, 8, |p| {
            let nf = Float::with_val(p, nn);
            Ok(both(lobe, &nf, &radians_ball(max_at, p))?.recip())
        })?;
        (Some(ratio.to_string()), Some(factor.to_string()))
    };
    Ok(Verdict {
        lobe,
        n_exact: n.to_string(),
        n,
        holds,
        flat,
        max_ratio,
        max_at_deg: max_at,
        curvature,
        counterexample,
        true_factor,
    })
}

/// Verdicts for every lobe and exponent of `ns` (see [`exponents`]), in parallel; `progress`
/// once per verdict. The scan runs at the double nearest each exponent (rounded to nearest:
/// rug's `Rational::to_f64` truncates, and 9/10 would be scanned at 0.8999999999999999); the
/// verdict names the exponent exactly as well.
///
/// # Errors
/// As [`verdict`].
pub fn check(
    lobes: &[Lobe],
    ns: &[Rational],
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<Verdict>> {
    let jobs: Vec<(Lobe, &Rational)> = lobes
        .iter()
        .flat_map(|&l| ns.iter().map(move |n| (l, n)))
        .collect();
    jobs.par_iter()
        .map(|&(l, n)| {
            let v = verdict(l, rug::Float::with_val(53, n).to_f64()).map(|mut v| {
                v.n_exact = n.to_string();
                v
            });
            progress();
            v
        })
        .collect()
}
