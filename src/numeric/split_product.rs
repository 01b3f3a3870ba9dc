//! Long products on two cores: a·b as the two halves of the longer operand times the other.
//!
//! GMP multiplies on one core. With a = a₁·2^j + a₀, a·b = (a₁·b)·2^j + a₀·b, two products side
//! by side and one addition. `cargo bench --bench split_product` measures it against GMP's one
//! product here. One half of an n × n product takes 0.64 of the whole's time at 3.3·10⁵ bits
//! and 0.56 at 3.3·10⁶; of a 2n × n product, 0.82 and 0.57. The split product on two cores,
//! with its copies, its sum and the hand-off, takes 0.85 and 0.78 (n × n), 1.01 and 0.70
//! (2n × n). Its work is larger than GMP's. So the split is for steps that have the machine to
//! themselves (the product after π's series, the decimal conversion): where the other core is
//! busy, rayon runs the halves one after the other and the extra work is lost.
//!
//! ```
//! use brdfnorm::numeric::split_product::product;
//! use rug::Integer;
//! let a = Integer::from(Integer::u_pow_u(3, 200_000)) - 1u32;
//! let b = Integer::from(Integer::u_pow_u(7, 90_000)) * -1;
//! assert_eq!(product(&a, &b), Integer::from(&a * &b));
//! ```

use std::cmp::Ordering;

use rug::float::Round;
use rug::{Float, Integer};

/// From this length (in bits) of the longer operand on, a product is split...
pub const SPLIT_PRODUCT_BITS: u32 = 1 << 17;

/// ... when the shorter has this many bits or more.
pub const SHORT_BITS: u32 = 1 << 14;

/// Whether operands of these lengths (in bits) are split. A short operand of a few words makes
/// GMP's product one linear pass: nothing to share.
fn splits(long_bits: u32, short_bits: u32) -> bool {
    long_bits >= SPLIT_PRODUCT_BITS && short_bits >= SHORT_BITS
}

/// a·b exactly, the longer operand split in halves, one per core, from
/// [`SPLIT_PRODUCT_BITS`] bits on with a shorter operand of [`SHORT_BITS`] or more (module
/// docs).
pub fn product(a: &Integer, b: &Integer) -> Integer {
    let (long, short) = if a.significant_bits() >= b.significant_bits() {
        (a, b)
    } else {
        (b, a)
    };
    if !splits(long.significant_bits(), short.significant_bits()) {
        return Integer::from(a * b);
    }
    // Halves of |long| (shifts of a negative number would round toward −∞); the sign after.
    let abs = long.as_abs();
    let j = abs.significant_bits() / 2;
    let (high, low) = (
        Integer::from(&*abs >> j),
        Integer::from(abs.keep_bits_ref(j)),
    );
    let (high, low) = rayon::join(|| high * short, || low * short);
    let p = (high << j) + low;
    if long.is_negative() { -p } else { p }
}

/// x·y rounded to nearest at `prec` bits, with the direction of the rounding (as MPFR reports
/// it): the exact product of the mantissas by [`product`], rounded once, so the same value as
/// MPFR's product. Zeros, non-finite values and exponents near MPFR's range go to MPFR.
///
/// ```
/// use brdfnorm::numeric::split_product::float_product;
/// use rug::{Float, float::{Constant, Round}};
/// let x = Float::with_val(300_000, Constant::Pi);
/// let y = -Float::with_val(300_000, 2).sqrt();
/// assert_eq!(float_product(&x, &y, 300_000), Float::with_val_round(300_000, &x * &y, Round::Nearest));
/// ```
pub fn float_product(x: &Float, y: &Float, prec: u32) -> (Float, Ordering) {
    let mpfr = || Float::with_val_round(prec, x * y, Round::Nearest);
    // A mantissa has at most its precision's bits: where those would not split, MPFR's own
    // product saves the copies.
    let (long, short) = (x.prec().max(y.prec()), x.prec().min(y.prec()));
    if !splits(long, short) || !x.is_normal() || !y.is_normal() {
        return mpfr();
    }
    let (Some((mx, ex)), Some((my, ey))) = (x.to_integer_exp(), y.to_integer_exp()) else {
        return mpfr();
    };
    let shift = i64::from(ex) + i64::from(ey);
    let top = shift + i64::from(mx.significant_bits() + my.significant_bits());
    if shift.abs() > 1 << 28 || top.abs() > 1 << 28 {
        return mpfr();
    }
    let (mut v, dir) = Float::with_val_round(prec, product(&mx, &my), Round::Nearest);
    v <<= shift as i32;
    (v, dir)
}
