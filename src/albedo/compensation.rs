//! Energy-compensation tables: for each exponent n and each light direction on a grid uniform
//! in μ = cos α, the factor that makes the normalized lobe keep its energy at that angle —
//! 1/E(α) (the lobe times it has directional albedo 1) or, with `ratio`, E(α)/E(0) (the albedo of
//! the lobe normalized by F(n) = 1/E(0), for a renderer that divides by it) — each entry
//! correctly rounded to f32 by the Ziv loop on the default route.
//!
//! The grid is the texel centres of a K-texel row: μⱼ = (j + ½)/K for j = 0…K−1, so a shader
//! samples at texture coordinate μ with linear filtering and α = 90° (μ = 0, where E is not
//! defined for every lobe) is never a node.

use rug::{Float, Rational};
use serde::Serialize;

use super::{ALPHA_GUARD, Error, Result, at_exponent, single};
use crate::lobe::Lobe;
use crate::numeric::binary::{Binary, round_binary};
use crate::numeric::{Ball, Interval};

/// The most samples per row, and the most rows, a table takes.
pub const MAX_SAMPLES: usize = 4096;

/// What the table holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    /// 1/E(α): scale the unnormalized lobe by it.
    InverseEnergy,
    /// E(α)/E(0) = F(n)·E(α): the albedo of the normalized lobe.
    Ratio,
}

/// A compensation table: `values[i][j]` at exponent `ns[i]` and μ = `mu[j]`.
#[derive(Clone, Debug, Serialize)]
pub struct Table {
    /// The lobe.
    pub lobe: Lobe,
    /// What the entries are.
    pub quantity: Quantity,
    /// The exponents, one row each, as given.
    pub ns: Vec<String>,
    /// The grid μⱼ = cos αⱼ = (j + ½)/K.
    pub mu: Vec<f64>,
    /// The entries, correctly rounded to f32.
    pub values: Vec<Vec<f32>>,
}

/// The table of `quantity` for each exponent of `ns` (with its text, for the output) on the
/// `samples`-point grid in μ, rows in parallel; `progress` once per row.
///
/// # Errors
/// An exponent outside the lobe's domain (or `phong-brdf` at n ≤ −1, infinite off the normal),
/// a sample count outside 1..=[`MAX_SAMPLES`] or more than [`MAX_SAMPLES`] rows, or a value the
/// Ziv loop cannot round.
///
/// ```
/// use brdfnorm::albedo::compensation::{Quantity, table};
/// use brdfnorm::lobe::Lobe;
/// use rug::Rational;
/// // Lambert (blinn-phong-brdf at n = 0) is flat: E(α) = π at every angle.
/// let t = table(Lobe::BlinnPhongBrdf, &[(Rational::from(0), "0".into())], 4, Quantity::Ratio, &|| {})
///     .unwrap();
/// assert_eq!(t.mu, [0.125, 0.375, 0.625, 0.875]);
/// assert_eq!(t.values[0], [1.0f32; 4]);
/// let t = table(Lobe::BlinnPhongBrdf, &[(Rational::from(0), "0".into())], 2, Quantity::InverseEnergy, &|| {})
///     .unwrap();
/// assert_eq!(t.values[0], [std::f32::consts::FRAC_1_PI; 2]);
/// ```
pub fn table(
    lobe: Lobe,
    ns: &[(Rational, String)],
    samples: usize,
    quantity: Quantity,
    progress: &(dyn Fn() + Sync),
) -> Result<Table> {
    use rayon::prelude::*;
    if !(1..=MAX_SAMPLES).contains(&samples) || ns.is_empty() || ns.len() > MAX_SAMPLES {
        return Err(Error::TableSize {
            rows: ns.len(),
            samples,
            max: MAX_SAMPLES,
        });
    }
    for (n, text) in ns {
        lobe.check_domain(n)?;
        if lobe == Lobe::PhongBrdf && *n <= -1 {
            return Err(Error::ObliqueDiverges {
                lobe,
                n: text.clone(),
            });
        }
    }
    let mu: Vec<Rational> = (0..samples)
        .map(|j| Rational::from((2 * j as u64 + 1, 2 * samples as u64)))
        .collect();
    let values = ns
        .par_iter()
        .map(|(n, _)| {
            let row = mu
                .iter()
                .map(|m| entry(lobe, n, m, quantity))
                .collect::<Result<Vec<f32>>>();
            progress();
            row
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(Table {
        lobe,
        quantity,
        ns: ns.iter().map(|(_, t)| t.clone()).collect(),
        mu: mu.iter().map(Rational::to_f64).collect(),
        values,
    })
}

/// One entry, correctly rounded to f32: α = arccos μ enclosed at [`ALPHA_GUARD`] extra bits and n
/// exact, as in [`super::table`].
fn entry(lobe: Lobe, n: &Rational, mu: &Rational, quantity: Quantity) -> Result<f32> {
    let v = round_binary::<Error, _>(Binary::F32, |p| {
        let alpha = Ball::from_interval(&Interval::rational(mu, p + ALPHA_GUARD).acos());
        let e = at_exponent(n, p, |nf| single(lobe, nf, &alpha))?;
        Ok(match quantity {
            Quantity::InverseEnergy => e.recip(),
            Quantity::Ratio => {
                let zero = Ball::exact(Float::with_val(p, 0));
                e.div(&at_exponent(n, p, |nf| single(lobe, nf, &zero))?)
            }
        })
    })?;
    // The Ziv loop rounded to the nearest f32, so this conversion is exact.
    Ok(v as f32)
}
