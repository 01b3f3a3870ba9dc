//! Exact numbers: Q, the field Q(√2), its ln 2 extension, and exactly integrable polynomials.
//!
//! No floating point is used on any path here except the explicit conversions to `rug::Float`,
//! which say their precision.
//!
//! ```
//! use brdfnorm::exact::{HalfPoly, Point};
//! use rug::Rational;
//! // ∫_{1/2}^{1} 4/u du = 4 ln 2, the energy E(−2)/π of blinn-phong, exactly.
//! let p = HalfPoly::monomial(-2, Rational::from(4));
//! assert_eq!(p.integrate(Point::Pow2(-1), Point::Pow2(0)).unwrap().to_string(), "4·ln 2");
//! ```

mod exact_value;
mod laurent;
mod ln2;
mod qsqrt2;
mod rational;

pub(crate) use exact_value::rational_multiple;
pub use exact_value::{ExactDivError, ExactVal};
pub use laurent::{Divergent, HalfPoly, Point};
pub use ln2::WithLn2;
pub use qsqrt2::{DivisionByZero, QSqrt2};
pub use rational::Rat;
