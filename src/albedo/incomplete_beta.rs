//! The incomplete beta function B(x; a, ½) = ∫₀ˣ τ^(a−1)(1−τ)^(−½) dτ that Mallett and Yuksel's
//! closed forms need (docs/math.md, § Directional energy), and its reflection B(y; ½, a), as
//! series of positive ratio with a tail bound. MPFR has no incomplete beta, hence these.
//!
//! Both series are Euler's transformation of the hypergeometric series, chosen because their
//! terms never change sign after the first, so the sum has no cancellation and the tail is
//! bounded by a geometric series:
//!
//! - a·B(x; a, ½) = x^a (1−x)^½ Σₖ (a+½)ₖ/(a+1)ₖ · xᵏ, for a > −1 (the analytic continuation
//!   through a = 0, where it is 1), term ratio (a+½+k)/(a+1+k)·x < x;
//! - B(y; ½, a) = 2 y^½ (1−y)^a Σₖ (a+½)ₖ/(3/2)ₖ · yᵏ, for a > −½, term ratio
//!   (a+½+k)/(3/2+k)·y, monotone in k towards y.
//!
//! Used with x ≤ ½ and y = 1 − x < ½, so each converges at least as fast as 2⁻ᵏ; the second
//! rises for k < about a·y/(1−y) before it falls (large a), which costs terms, not accuracy.

use rug::Float;
use rug::ops::Pow;

/// A sum with an absolute error claim: the tail bound plus the rounding of every term
/// (each term's relative error grows by at most 5 ulps per step of the recurrence: four roundings in the ratio, one in the product).
pub(super) struct Series {
    /// The value.
    pub value: Float,
    /// A bound on |value − exact|.
    pub error: Float,
}

/// Σₖ tₖ with t₀ = `first`, t_(k+1) = tₖ·ratio(k); `limit` is lim ratio(k), and ratio(k) is
/// monotone from some k on, so once |ratio(K)| < 1 and |limit| < 1 the tail after t_K is at most
/// |t_K|·ρ/(1 − ρ) with ρ = max(|ratio(K)|, limit).
fn positive_ratio_sum(first: Float, ratio: &dyn Fn(u32, u32) -> Float, limit: &Float) -> Series {
    let p = first.prec();
    let mut sum = first.clone();
    let mut term = first;
    let mut k = 0u32;
    // |Σ| only grows (the terms after the first share a sign with it, or are too small to
    // flip it: |t₁| < |t₀|·|ratio(0)|, and the bound below is relative to the final |Σ|).
    loop {
        let r = ratio(k, p);
        term *= &r;
        sum += &term;
        k += 1;
        let rho = Float::with_val(p, r.abs_ref()).max(limit);
        if rho < 1u32 && k >= 2 {
            let tail = Float::with_val(p, term.abs_ref()) * &rho / Float::with_val(p, 1u32 - &rho);
            let rounding = (Float::with_val(p, sum.abs_ref()) * (5 * k + 8)) >> p;
            if tail <= rounding || term.is_zero() {
                let error = tail + rounding;
                return Series { value: sum, error };
            }
        }
    }
}

/// a·B(x; a, ½) for a > −1, 0 ≤ x ≤ ½ (so the term ratio is below ½).
pub(super) fn a_times_beta(x: &Float, a: &Float) -> Series {
    let p = x.prec();
    if x.is_zero() {
        // x^a → 0 for a > 0, 1 at a = 0 (the continuation), ∞ below: the callers never ask.
        let v = if a.is_zero() { 1 } else { 0 };
        return Series {
            value: Float::with_val(p, v),
            error: Float::with_val(p, 0),
        };
    }
    let first = Float::with_val(p, x.pow(a)) * Float::with_val(p, 1u32 - x).sqrt();
    let half = Float::with_val(p, 0.5);
    let ratio = |k: u32, p: u32| {
        let num = Float::with_val(p, a + &half) + k;
        let den = Float::with_val(p, a + 1u32) + k;
        num / den * x
    };
    let s = positive_ratio_sum(first, &ratio, x);
    let error = s.error + ((Float::with_val(p, s.value.abs_ref()) * 8u32) >> p);
    Series { error, ..s }
}

/// B(y; ½, a) for a > −½, 0 ≤ y < 1 (used with y < ½).
pub(super) fn beta_half_first(y: &Float, a: &Float) -> Series {
    let p = y.prec();
    let first = Float::with_val(p, y.sqrt_ref()) * Float::with_val(p, 1u32 - y).pow(a) * 2u32;
    let half = Float::with_val(p, 0.5);
    let ratio = |k: u32, p: u32| {
        let num = Float::with_val(p, a + &half) + k;
        let den = Float::with_val(p, 1.5) + k;
        num / den * y
    };
    let s = positive_ratio_sum(first, &ratio, y);
    let error = s.error + ((Float::with_val(p, s.value.abs_ref()) * 8u32) >> p);
    Series { error, ..s }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn f(v: f64) -> Float {
        Float::with_val(200, v)
    }

    #[test]
    fn closed_cases() {
        // a = ½: ½·B(x; ½, ½) = ½·2·arcsin√x = arcsin √x.
        let x = f(0.3);
        let s = a_times_beta(&x, &f(0.5));
        let want = Float::with_val(200, x.sqrt_ref()).asin();
        let d = Float::with_val(200, &s.value - &want).abs();
        assert!(d <= s.error, "{d} {}", s.error);
        assert!(s.error < 1e-55);
        // a = 1: B(x; 1, ½) = 2(1 − √(1−x)).
        let s = a_times_beta(&x, &f(1.0));
        let want = (1u32 - Float::with_val(200, 1u32 - &x).sqrt()) * 2u32;
        assert!(Float::with_val(200, &s.value - &want).abs() <= s.error);
        // a = 0 is the continuation: 1.
        let s = a_times_beta(&x, &f(0.0));
        assert!(Float::with_val(200, &s.value - 1u32).abs() <= s.error);
        // B(y; ½, 1) = ∫₀ʸ τ^(−½) dτ = 2√y.
        let y = f(0.2);
        let s = beta_half_first(&y, &f(1.0));
        let want = Float::with_val(200, y.sqrt_ref()) * 2u32;
        assert!(Float::with_val(200, &s.value - &want).abs() <= s.error);
        // Large a, many rising terms: B(½; ½, a) + B(½; a, ½) = B(a, ½) = Γ(a)Γ(½)/Γ(a+½)
        // (τ → 1 − τ), against MPFR's Γ.
        let (half, a) = (f(0.5), f(5000.0));
        let l = beta_half_first(&half, &a);
        let r = a_times_beta(&half, &a);
        let sum = Float::with_val(200, &r.value / &a) + &l.value;
        let g = |v: &Float| Float::with_val(200, v.ln_gamma_ref());
        let b = (g(&a) + g(&half) - g(&Float::with_val(200, &a + &half))).exp();
        assert!(Float::with_val(200, &sum - &b).abs() <= (l.error + r.error) * 2u32 + 1e-54);
    }
}
