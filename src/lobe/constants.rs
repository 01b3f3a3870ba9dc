//! The constants a shader or an engine stores: F(n) correctly rounded to f32 and to f64, with the
//! exact value and 30 digits beside them; and the same for a table of integer exponents.
//! Rendering them as GLSL, HLSL, WGSL or Rust source is the report layer's.

use rayon::prelude::*;
use serde::Serialize;

use super::{Exponent, Lobe, Quantity, Result, binary, closed, digits};
use crate::numeric::binary::Binary;

/// The most entries `--table` makes.
pub const MAX_TABLE: i64 = 1 << 20;

/// The constant for one exponent: both roundings, the exact value (integer n) and 30 digits.
///
/// # Errors
/// Outside the lobe's domain.
///
/// ```
/// use brdfnorm::lobe::{Exponent, Lobe, constants::constant_for};
/// // phong-brdf at n = 0: F = 1/π = 0.318309886183790671537767526745…
/// let c = constant_for(Lobe::PhongBrdf, "0", &Exponent::from_integer(0)).unwrap();
/// assert_eq!((c.f32, c.f64), (std::f32::consts::FRAC_1_PI, std::f64::consts::FRAC_1_PI));
/// assert_eq!(c.digits, "0.318309886183790671537767526745");
/// assert_eq!(c.exact, "1/π");
/// ```
pub fn constant_for(lobe: Lobe, typed: &str, n: &Exponent) -> Result<Constant> {
    let f32v = binary(lobe, Quantity::Factor, n, Binary::F32)? as f32;
    let f64v = binary(lobe, Quantity::Factor, n, Binary::F64)?;
    let exact = match n.exact_integer() {
        Ok(k) => closed::energy::<rug::Rational>(lobe, k)?
            .factor()
            .to_string(),
        Err(_) => format!("F({})", n.value()),
    };
    Ok(Constant {
        lobe,
        n: typed.trim().to_string(),
        value: n.value().clone(),
        f32: f32v,
        f64: f64v,
        exact,
        digits: digits(lobe, Quantity::Factor, n, 30)?.to_string(),
    })
}

/// (f32, f64) roundings of F(a), …, F(b), in parallel.
///
/// # Errors
/// A range longer than [`MAX_TABLE`], or an exponent outside the lobe's domain.
///
/// ```
/// use brdfnorm::lobe::{Lobe, constants::table};
/// // phong: F(n) = (n+1)/(2π); F(1) = 1/π.
/// let rows = table(Lobe::Phong, 0, 3).unwrap();
/// assert_eq!(rows.len(), 4);
/// assert_eq!(rows[1], (std::f32::consts::FRAC_1_PI, std::f64::consts::FRAC_1_PI));
/// assert!(table(Lobe::Phong, -1, 3).is_err(), "phong diverges at n = −1");
/// ```
pub fn table(lobe: Lobe, a: i64, b: i64) -> Result<Vec<(f32, f64)>> {
    super::checked_range(a, b, super::MAX_EXACT_N, MAX_TABLE as u64, "a table")?;
    (a..=b)
        .into_par_iter()
        .map(|k| {
            let n = Exponent::from_integer(k);
            Ok((
                binary(lobe, Quantity::Factor, &n, Binary::F32)? as f32,
                binary(lobe, Quantity::Factor, &n, Binary::F64)?,
            ))
        })
        .collect()
}

/// One constant: what it is and its correctly rounded values.
#[derive(Clone, Debug, Serialize)]
pub struct Constant {
    /// The lobe.
    pub lobe: Lobe,
    /// The exponent as typed.
    pub n: String,
    /// The exponent's exact value (what the constant's name is made from).
    #[serde(skip)]
    pub value: rug::Rational,
    /// F(n) correctly rounded to f32.
    pub f32: f32,
    /// F(n) correctly rounded to f64.
    pub f64: f64,
    /// The exact value (integer n) or the formula.
    pub exact: String,
    /// 30 correctly rounded significant digits.
    pub digits: String,
}
