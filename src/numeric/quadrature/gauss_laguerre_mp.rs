//! Gauss–Laguerre at arbitrary precision, and the peak map that makes it the rule for sharp
//! lobes: ∫₀^∞ e^(−σ)·h(σ) dσ ≈ Σ wᵢ h(σᵢ), nodes the roots of Lₖ (Halley's iteration at tripling
//! precision, in parallel), wᵢ = 1/(σᵢ·Lₖ′(σᵢ)²); cached per (precision, order).
//!
//! A lobe u^m on u ∈ [½, 1] (u = (1+t)/2, or u = t for Phong) peaks at u = 1 with width 1/m.
//! The map u = e^(−σ/m) turns its integral into a Laplace integral whose remaining factor h
//! varies on the scale m, so that the rule's error ≈ 2√(πk)·(4m²)^(−k) relative *falls* as n
//! grows — the regime where every rule in the integral's own variable needs more nodes.

use rayon::prelude::*;
use rug::Float;

use super::node_cache::EnclosedNodes;
use super::orthopoly::{Laguerre, disjoint, enclose_root, laguerre_nodes_f64, refine_root};
use super::tanh_sinh::Quadrature;
use crate::numeric::Ball;

/// Nodes and weights (σᵢ, wᵢ) for the weight e^(−σ) on [0, ∞).
pub type LaguerreNodes = super::node_cache::Nodes;

/// The k-point Gauss–Laguerre rule for the weight e^(−σ) on [0, ∞) at `prec` bits as (σᵢ, wᵢ),
/// nodes increasing: σᵢ the roots of Lₖ, wᵢ = 1/(σᵢ·Lₖ′(σᵢ)²). k is clamped to 1 ≤ k ≤ 400 (the
/// f64 initial guesses degrade beyond). Cached per thread and (precision, order).
///
/// ```
/// use brdfnorm::numeric::quadrature::gauss_laguerre_nodes_mp;
/// use rug::Float;
/// // L₂ = (σ² − 4σ + 2)/2: σ = 2 ∓ √2, w = (2 ± √2)/4.
/// let r = gauss_laguerre_nodes_mp(2, 128);
/// let s2 = Float::with_val(128, 2).sqrt();
/// assert!(Float::with_val(128, &r[0].0 - (Float::with_val(128, 2) - &s2)).abs() < 1e-36);
/// let w0 = (Float::with_val(128, 2) + &s2) / 4u32;
/// assert!(Float::with_val(128, &r[0].1 - w0).abs() < 1e-36);
/// ```
pub fn gauss_laguerre_nodes_mp(k: usize, prec: u32) -> LaguerreNodes {
    let k = k.clamp(1, 400);
    super::node_cache::nodes(super::node_cache::Rule::GaussLaguerre, prec, k, || {
        compute(k, prec)
    })
}

fn compute(k: usize, prec: u32) -> Vec<(Float, Float)> {
    let finder = Laguerre::new(k);
    laguerre_nodes_f64(k)
        .par_iter()
        .map(|&x0| {
            let (mut x, dp) = refine_root(&finder, x0, prec);
            // The finder works with k!·Lₖ; the weight wants Lₖ′ itself.
            let wp = x.prec();
            let fact = Float::with_val(wp, rug::Integer::from(rug::Integer::factorial(k as u32)));
            let d = Float::with_val(wp, &dp / &fact);
            let mut w = Float::with_val(wp, 1) / (Float::with_val(wp, &d * &d) * &x);
            x.set_prec(prec);
            w.set_prec(prec);
            (x, w)
        })
        .collect()
}

/// The k-point Gauss–Laguerre rule enclosed: balls (Σᵢ, Wᵢ) at `prec` bits, nodes increasing,
/// each Σᵢ proven to contain exactly one root σᵢ of Lₖ and Wᵢ to contain wᵢ = 1/(σᵢ·Lₖ′(σᵢ)²),
/// by the interval Newton test started from the float rule's node, the balls checked pairwise
/// disjoint (so they hold all k roots). A root that fails the test (none is known) makes the
/// whole rule the whole line, so nothing built on it is claimed. k is clamped as in
/// [`gauss_laguerre_nodes_mp`]; cached in the one node cache.
///
/// ```
/// use brdfnorm::numeric::quadrature::gauss_laguerre_nodes_enclosed;
/// use rug::Float;
/// // L₂ = (σ² − 4σ + 2)/2: σ = 2 ∓ √2, w = (2 ± √2)/4.
/// let r = gauss_laguerre_nodes_enclosed(2, 128);
/// let s2 = Float::with_val(400, 2).sqrt();
/// assert!(r[0].0.contains(&(Float::with_val(400, 2) - &s2)));
/// assert!(r[1].1.contains(&((Float::with_val(400, 2) - &s2) / 4u32)));
/// ```
pub fn gauss_laguerre_nodes_enclosed(k: usize, prec: u32) -> EnclosedNodes {
    let k = k.clamp(1, 400);
    super::node_cache::nodes(
        super::node_cache::Rule::GaussLaguerreEnclosed,
        prec,
        k,
        || enclose(k, prec),
    )
}

fn enclose(k: usize, prec: u32) -> Vec<(Ball, Ball)> {
    let finder = Laguerre::new(k);
    let floats = gauss_laguerre_nodes_mp(k, prec);
    let fact = rug::Integer::from(rug::Integer::factorial(k as u32));
    let nodes: Vec<Option<(Ball, Ball)>> = floats
        .par_iter()
        .map(|(x, _)| {
            let r = enclose_root(&finder, x, prec)?;
            // The finder works with k!·Lₖ: Lₖ′ = d/k!, exactly representable as a ball quotient.
            let d = r.d.div(&Ball::integer(&fact, r.d.prec()));
            let w = Ball::exact(Float::with_val(r.x.prec(), 1)).div(&d.mul(&d).mul(&r.x));
            Some((r.x.with_prec(prec), w.with_prec(prec)))
        })
        .collect();
    let nodes: Option<Vec<(Ball, Ball)>> = nodes.into_iter().collect();
    match nodes {
        Some(n) if disjoint(&n.iter().map(|(x, _)| x).collect::<Vec<_>>(), false) => n,
        _ => vec![(Ball::entire(prec), Ball::entire(prec)); k],
    }
}

fn apply(h: &dyn Fn(&Float) -> Float, nodes: &[(Float, Float)], prec: u32) -> [Float; 2] {
    let mut s = Float::with_val(prec, 0);
    let mut abs = Float::with_val(prec, 0);
    for (x, w) in nodes {
        let v = h(x) * w;
        if v.is_sign_negative() {
            abs -= &v;
        } else {
            abs += &v;
        }
        s += v;
    }
    [s, abs]
}

/// ∫₀^∞ e^(−σ)·h(σ) dσ with the k-point rule (4 ≤ k ≤ 400) at `prec` bits; the error claim
/// from the orders k/4, k/2 and k as for Gauss–Legendre, floored by rounding; converged when it
/// is below 2^(−target_bits)·|G|.
///
/// ```
/// use brdfnorm::numeric::quadrature::gauss_laguerre_mp;
/// use rug::Float;
/// // ∫₀^∞ e^(−σ)·e^(−σ/2) dσ = 2/3.
/// let h = |s: &Float| Float::with_val(128, -Float::with_val(128, s / 2u32)).exp();
/// let q = gauss_laguerre_mp(&h, 64, 128, 80);
/// let exact = Float::with_val(128, 2) / 3u32;
/// assert!(q.converged && Float::with_val(128, &q.value - &exact).abs() <= q.error);
/// ```
pub fn gauss_laguerre_mp(
    h: &dyn Fn(&Float) -> Float,
    k: usize,
    prec: u32,
    target_bits: u32,
) -> Quadrature {
    let k = k.clamp(4, 400);
    let full = apply(h, &gauss_laguerre_nodes_mp(k, prec), prec);
    let [half, _] = apply(h, &gauss_laguerre_nodes_mp(k.div_ceil(2), prec), prec);
    let [quarter, _] = apply(h, &gauss_laguerre_nodes_mp(k.div_ceil(4), prec), prec);
    super::orthopoly::three_orders(k, full, &half, &quarter, target_bits)
}

/// ∫₀¹ u^m·g(u) du for m ≥ 0 by the peak map u = e^(−σ/M), M = m + 1:
/// = (1/M)∫₀^∞ e^(−σ)·g(e^(−σ/M)) dσ, with Gauss–Laguerre on k nodes. g must be analytic near
/// [0, 1]; the rule then converges at the rate (4M²)^(−k) times g's own variation. To
/// integrate over [u₀, 1] only, the caller passes `lower` = u₀: the part ∫₀^u₀ is then *not*
/// subtracted but bounded, by u₀^(m+1)/(m+1)·`g_bound`, and added to the error (the rule is not
/// converged when that bound exceeds the target) — for a lobe, the part of ∫₀¹ outside the
/// hemisphere.
pub struct PeakMap<'a> {
    /// The peak's exponent m (the lobe's power of u, plus the Jacobian's).
    pub m: &'a Float,
    /// g(u), analytic on [0, 1].
    pub g: &'a dyn Fn(&Float) -> Float,
    /// u₀: the integral wanted is over [u₀, 1].
    pub lower: &'a Float,
    /// A bound on |g| on [0, u₀].
    pub g_bound: &'a Float,
}

/// ∫ᵤ₀¹ u^m·g(u) du by the peak map, see [`PeakMap`]: the Gauss–Laguerre value of ∫₀¹, whose
/// error claim includes the bound g_bound·u₀^M/M on the part below u₀.
///
/// ```
/// use brdfnorm::numeric::quadrature::{PeakMap, peak_laguerre_mp};
/// use rug::Float;
/// let p = 128;
/// let (m, lower, one) = (Float::with_val(p, 500), Float::with_val(p, 0.5), Float::with_val(p, 1));
/// let g = |u: &Float| Float::with_val(p, u * 2u32) - 1u32;
/// let q = peak_laguerre_mp(&PeakMap { m: &m, g: &g, lower: &lower, g_bound: &one }, 32, p, 100);
/// // ∫_{1/2}^{1} u^500(2u − 1) du = E(1000)/(4π) of blinn-phong-brdf ≈ 2000/(1002·1004).
/// let exact = Float::with_val(p, 2000) / (1002u32 * 1004u32);
/// assert!(q.converged && Float::with_val(p, &q.value - &exact).abs() <= q.error);
/// ```
pub fn peak_laguerre_mp(map: &PeakMap<'_>, k: usize, prec: u32, target_bits: u32) -> Quadrature {
    let m = Float::with_val(prec, map.m + 1u32);
    let h = |s: &Float| -> Float {
        let u = Float::with_val(prec, -Float::with_val(prec, s / &m)).exp();
        (map.g)(&u)
    };
    let mut q = gauss_laguerre_mp(&h, k, prec, target_bits);
    q.value /= &m;
    q.error /= &m;
    // ∫₀^u₀ u^m |g| ≤ g_bound·u₀^M/M.
    let tail = Float::with_val(prec, Float::with_val(prec, map.lower.ln_ref()) * &m).exp() / &m
        * map.g_bound;
    q.error += tail;
    q.converged = q.converged && q.error <= Float::with_val(prec, q.value.abs_ref()) >> target_bits;
    q
}
