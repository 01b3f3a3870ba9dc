//! Big-float evaluation with guaranteed digits (rug/MPFR).

mod ball;
pub mod binary;
mod complex_ball;
mod decimal;
mod error;
pub mod gmp_kernels;
mod interval;
mod mag;
pub mod over_pi;
pub mod pi;
pub mod precision;
pub mod quadrature;
pub mod split_product;
pub mod ziv_rounding;

pub use ball::Ball;
pub use complex_ball::{CBall, Enclosure};
pub use decimal::{Decimal, Digits, decide, exact_float, round_to_digits, truncated_digits};
pub use error::Error;
pub use interval::Interval;
pub use mag::Mag;
