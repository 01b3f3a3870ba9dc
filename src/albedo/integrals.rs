//! The two integrals both albedo computations share: the power tail ∫ₓ¹ t^m dt in closed form,
//! and the acceptance of a quadrature that is one piece of a larger E.

use rug::Float;

use super::{Error, Result};
use crate::numeric::Ball;
use crate::numeric::quadrature::{NotConverged, Quadrature, agrees};

/// ∫ₓ¹ t^m dt = (1 − x^(m+1))/(m+1), as −expm1((m+1)·ln x)/(m+1) (and −ln x at m = −1).
pub(super) fn power_tail(x: &Float, m: &Float) -> Float {
    let p = x.prec();
    if x.is_zero() {
        return Float::with_val(p, m + 1u32).recip();
    }
    let m1 = Float::with_val(p, m + 1u32);
    let lx = Float::with_val(p, x.ln_ref());
    if m1.is_zero() {
        return -lx;
    }
    -Float::with_val(p, Float::with_val(p, &lx * &m1).exp_m1()) / m1
}

/// [`power_tail`] on balls, for x > 0: every m in the ball and x in its ball at once.
pub(super) fn power_tail_ball(x: &Ball, m: &Ball) -> Ball {
    let p = x.prec();
    let m1 = m.add(&Ball::exact(Float::with_val(p, 1)));
    let lx = x.ln();
    if m1.mid_ref().is_zero() && m1.rad().is_zero() {
        return lx.neg();
    }
    lx.mul(&m1).expm1().neg().div(&m1)
}

/// A quadrature result is usable when its error claim is small against the whole E it joins
/// (`scale`), whether or not it met its own relative target: the clipped part can be a tiny
/// fraction of E near α = 0.
pub(super) fn accept(q: Quadrature, scale: &Float, part: &'static str) -> Result<Quadrature> {
    let p = scale.prec();
    if q.value.is_finite()
        && (q.converged || agrees(&q.error, &q.value, Some(scale), p.saturating_sub(20)))
    {
        Ok(q)
    } else {
        Err(Error::Quadrature {
            part,
            source: NotConverged {
                evaluations: q.evaluations,
            },
        })
    }
}
