//! Tanh–sinh (double exponential) quadrature at arbitrary precision: the numeric witness for
//! integrals, evaluated in the integral's own variable.
//!
//! ∫ₐᵇ f = Σ_k h·wₖ·f(xₖ) with xₖ = a + (b−a)/(1 + e^(−2uₖ)), uₖ = (π/2)·sinh(kh),
//! wₖ = (b−a)·(π/2)·cosh(kh)/(2 cosh²uₖ). The step h halves until two levels agree to the target;
//! endpoint singularities of the kind cos^(n)θ at θ = π/2 (n > −1) are handled by the doubly
//! exponential decay of the weights. This is numeric evidence, without a rigorous error bound.

use rug::Float;
use rug::float::Constant;

/// What a quadrature's error claim is worth.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Claim {
    /// An enclosure: the rule's truncation error bounded by a theorem whose hypotheses were
    /// checked (the exact-degree rule: zero; Gauss–Legendre on a Bernstein ellipse), plus the
    /// radius of the rule's sum evaluated in ball arithmetic on enclosed nodes and weights (the
    /// interval Newton test) with an integrand evaluated on balls — no rounding is assumed.
    Bound,
    /// An extrapolation from the rule's own convergence (successive levels or orders): honest on
    /// the lobes in the test harness, but not a proof.
    Estimate,
}

impl Claim {
    /// `bound` or `estimate`, as printed.
    ///
    /// ```
    /// use brdfnorm::numeric::quadrature::Claim;
    /// assert_eq!((Claim::Bound.name(), Claim::Estimate.name()), ("bound", "estimate"));
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Claim::Bound => "bound",
            Claim::Estimate => "estimate",
        }
    }
}

/// The result of a quadrature.
#[derive(Clone, Debug)]
pub struct Quadrature {
    /// The estimate.
    pub value: Float,
    /// |last level − previous level|, an estimate of the error.
    pub error: Float,
    /// Integrand evaluations.
    pub evaluations: u64,
    /// Whether two levels agreed to the requested relative tolerance.
    pub converged: bool,
    /// Whether `error` is a proven bound or an estimate.
    pub claim: Claim,
}

/// Nodes on [0, 1] for one level: (s, w) with x = a + (b − a)·s, weight (b − a)·w·h.
type Level = Vec<(Float, Float)>;

/// A tanh–sinh quadrature whose successive levels never agreed to the target, or met a value
/// that is not finite.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("the tanh–sinh quadrature did not converge ({evaluations} integrand evaluations)")]
pub struct NotConverged {
    /// Integrand evaluations spent.
    pub evaluations: u64,
}

/// The convergence rule of every tanh–sinh result: the last two levels differ by at most
/// 2^(−target_bits) of `scale`, the larger of |estimate| and the size of the whole the integral
/// is part of (a clipped piece of a hemisphere integral can be a tiny fraction of it).
///
/// ```
/// use brdfnorm::numeric::quadrature::agrees;
/// use rug::Float;
/// let f = |x: f64| Float::with_val(64, x);
/// // A difference of 2^(−12) against an estimate of 1: within 2^(−10), not within 2^(−20) —
/// // unless the whole it belongs to is 2^10 times larger.
/// assert!(agrees(&f(1.0 / 4096.0), &f(1.0), None, 10));
/// assert!(!agrees(&f(1.0 / 4096.0), &f(1.0), None, 20));
/// assert!(agrees(&f(1.0 / 4096.0), &f(1.0), Some(&f(1024.0)), 20));
/// ```
pub fn agrees(diff: &Float, estimate: &Float, scale: Option<&Float>, target_bits: u32) -> bool {
    let p = estimate.prec();
    let mut s = Float::with_val(p, estimate.abs_ref());
    if let Some(w) = scale {
        s = s.max(&Float::with_val(p, w.abs_ref()));
    }
    *diff <= (s >> target_bits)
}

/// ∫ₐᵇ f(x) dx at `prec` bits to relative accuracy 2^(−target_bits) — in either orientation
/// (a > b gives −∫_b^a) — or [`NotConverged`]. With `scale`, the accuracy is relative to
/// max(|∫|, |scale|); see [`agrees`].
///
/// # Errors
/// [`NotConverged`] when the levels do not agree by level 12 or a node value is not finite.
///
/// ```
/// use brdfnorm::numeric::quadrature::integrate;
/// use rug::Float;
/// // ∫₁⁰ x² dx = −1/3, in the integral's own orientation.
/// let (a, b) = (Float::with_val(128, 1), Float::with_val(128, 0));
/// let v = integrate(&|x: &Float| Float::with_val(128, x * x), &a, &b, 128, 100, None).unwrap();
/// assert!((v + Float::with_val(128, 1) / 3u32).abs() < 1e-29);
/// ```
pub fn integrate(
    f: &dyn Fn(&Float) -> Float,
    a: &Float,
    b: &Float,
    prec: u32,
    target_bits: u32,
    scale: Option<&Float>,
) -> Result<Float, NotConverged> {
    let (lo, hi, negate) = if a <= b { (a, b, false) } else { (b, a, true) };
    let q = tanh_sinh_scaled(f, lo, hi, prec, target_bits, scale);
    if !q.converged || !q.value.is_finite() {
        return Err(NotConverged {
            evaluations: q.evaluations,
        });
    }
    Ok(if negate { -q.value } else { q.value })
}

/// One level's nodes with two exponentials per pair ±t (instead of a sinh and three
/// cosh/exp): with E = eᵗ and q = e^(−2u), u = (π/2)·sinh t,
/// s(±t) = 1/(1 + q) and q/(1 + q), and both weights are (π/2)·cosh t·2q/(1 + q)².
fn level_nodes(prec: u32, level: u32) -> Level {
    let pi = Float::with_val(prec, Constant::Pi);
    // Weights down to 2^(−2p): an endpoint singularity x^(−a) (a < 1) still contributes w·f ≈ s^(1−a)
    // where the weights alone are negligible, and MPFR floats reach such s without underflow.
    let tiny = Float::with_val(prec, 1) >> (2 * prec + 8);
    let (start, step) = if level == 0 { (0i64, 1) } else { (1, 2) };
    let mut out = Vec::new();
    let mut k = start;
    loop {
        let t = Float::with_val(prec, k) >> level;
        let e = Float::with_val(prec, t.exp_ref());
        let inv = Float::with_val(prec, e.recip_ref());
        let sinh = Float::with_val(prec, &e - &inv) / 2u32;
        let cosh = Float::with_val(prec, &e + &inv) / 2u32;
        let u = Float::with_val(prec, &sinh * &pi) / 2u32;
        let q = Float::with_val(prec, -Float::with_val(prec, &u * 2u32)).exp();
        let one_q = Float::with_val(prec, &q + 1u32);
        let w = Float::with_val(prec, &cosh * &pi) * &q / Float::with_val(prec, &one_q * &one_q);
        let mut any = false;
        if w > tiny {
            let hi = Float::with_val(prec, one_q.recip_ref());
            let lo = Float::with_val(prec, &q / &one_q);
            if hi < 1 {
                any = true;
                out.push((hi, w.clone()));
            }
            if k > 0 && lo.cmp0().is_some_and(|o| o.is_gt()) {
                any = true;
                out.push((lo, w));
            }
        }
        if (!any && k > 0) || k > 1 << 20 {
            break;
        }
        k += step;
    }
    out
}

/// ∫ₐᵇ f(x) dx (a ≤ b) at `prec` bits, aiming at relative accuracy 2^(−target_bits), with the
/// level-by-level record a study needs; [`integrate`] is the form that fails instead.
///
/// ```
/// use brdfnorm::numeric::quadrature::tanh_sinh;
/// use rug::Float;
/// // ∫₀¹ x^(−1/2) dx = 2: the endpoint singularity is absorbed by the weights.
/// let (a, b) = (Float::with_val(200, 0), Float::with_val(200, 1));
/// let q = tanh_sinh(&|x: &Float| Float::with_val(200, x.recip_sqrt_ref()), &a, &b, 200, 100);
/// assert!((q.value - 2u32).abs() < 1e-25);
/// ```
pub fn tanh_sinh(
    f: &dyn Fn(&Float) -> Float,
    a: &Float,
    b: &Float,
    prec: u32,
    target_bits: u32,
) -> Quadrature {
    tanh_sinh_scaled(f, a, b, prec, target_bits, None)
}

fn tanh_sinh_scaled(
    f: &dyn Fn(&Float) -> Float,
    a: &Float,
    b: &Float,
    prec: u32,
    target_bits: u32,
    scale: Option<&Float>,
) -> Quadrature {
    const MAX_LEVEL: u32 = 12;
    let width = Float::with_val(prec, b - a);
    let mut evaluations = 0u64;
    let mut sum = Float::with_val(prec, 0);
    let mut prev: Option<Float> = None;
    for level in 0..=MAX_LEVEL {
        let nodes = super::node_cache::nodes(
            super::node_cache::Rule::TanhSinhLevel,
            prec,
            level as usize,
            || level_nodes(prec, level),
        );
        for (s, w) in nodes.iter() {
            let x = Float::with_val(prec, &width * s) + a;
            evaluations += 1;
            sum += f(&x) * w;
        }
        let estimate = Float::with_val(prec, &sum * &width) >> level;
        if !estimate.is_finite() {
            // A NaN or infinity at some node: more levels cannot help.
            return Quadrature {
                value: estimate,
                error: Float::with_val(prec, f64::INFINITY),
                evaluations,
                converged: false,
                claim: Claim::Estimate,
            };
        }
        if let Some(p) = &prev {
            let diff = Float::with_val(prec, &estimate - p).abs();
            if level >= 3 && agrees(&diff, &estimate, scale, target_bits) {
                return Quadrature {
                    value: estimate,
                    error: diff,
                    evaluations,
                    converged: true,
                    claim: Claim::Estimate,
                };
            }
            if level == MAX_LEVEL {
                return Quadrature {
                    value: estimate,
                    error: diff,
                    evaluations,
                    converged: false,
                    claim: Claim::Estimate,
                };
            }
        }
        prev = Some(estimate);
    }
    unreachable!("the level loop returns")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integrates_smooth_and_endpoint_singular_functions() {
        let prec = 200;
        let zero = Float::with_val(prec, 0);
        let one = Float::with_val(prec, 1);
        // ∫₀¹ x³ = 1/4
        let q = tanh_sinh(
            &|x: &Float| Float::with_val(prec, x * x) * x,
            &zero,
            &one,
            prec,
            150,
        );
        assert!(q.converged);
        assert!((q.value - Float::with_val(prec, 0.25)).abs() < Float::with_val(prec, 1) >> 140);
        // ∫₀¹ x^(−1/2) = 2
        let q = tanh_sinh(
            &|x: &Float| Float::with_val(prec, x.recip_sqrt_ref()),
            &zero,
            &one,
            prec,
            120,
        );
        assert!(
            (q.value - Float::with_val(prec, 2)).abs() < Float::with_val(prec, 1) >> 100,
            "singular endpoint"
        );
    }
}
