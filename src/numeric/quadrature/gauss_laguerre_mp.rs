//! Gauss–Laguerre at arbitrary precision, and the peak map that makes it the rule for sharp
//! lobes: ∫₀^∞ e^(−σ)·h(σ) dσ ≈ Σ wᵢ h(σᵢ), nodes the roots of Lₖ (Halley's iteration at tripling
//! precision, in parallel, then enclosed by the interval Newton test), wᵢ = 1/(σᵢ·Lₖ′(σᵢ)²);
//! cached per (precision, order). The rule's error is bounded on a tube about [0, ∞) where h is
//! analytic ([`gauss_laguerre_bounded`]), so every result is an enclosure.
//!
//! A lobe u^m on u ∈ [½, 1] (u = (1+t)/2, or u = t for Phong) peaks at u = 1 with width 1/m.
//! The map u = e^(−σ/M), M = m + 1, turns its integral into a Laplace integral whose remaining
//! factor h varies on the scale M, so that the rule's bound ≈ 2πk·(4M²)^(−k) *falls* as n grows
//! — the regime where every rule in the integral's own variable needs more nodes.

use rayon::prelude::*;
use rug::Float;

use super::node_cache::EnclosedNodes;
use super::orthopoly::{Laguerre, disjoint, enclose_root, laguerre_nodes_f64, refine_root};
use super::tanh_sinh::Quadrature;
use crate::numeric::{Ball, Mag};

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

/// ∫₀^∞ e^(−σ)·h(σ) dσ with the k-point Gauss–Laguerre rule and a proven bound. Let h be
/// analytic on the tube T_ρ = {z : dist(z, [0, ∞)) ≤ ρ}, |h| ≤ M_ρ there. The rule's remainder is
/// (k!)²/(2k)!·h^(2k)(ξ) for some ξ > 0 (the Hermite interpolant's error h^(2k)(ξ)·πₖ²/(2k)!,
/// integrated against e^(−σ), with ∫₀^∞ e^(−σ)πₖ² = (k!)² for the monic πₖ = (−1)ᵏk!·Lₖ), and
/// Cauchy's estimate on the disk of radius ρ about ξ, which lies in T_ρ, gives
/// |h^(2k)(ξ)| ≤ (2k)!·M_ρ/ρ^(2k):
///
/// ```text
/// |∫₀^∞ e^(−σ)h − G_k| ≤ (k!)²·M_ρ/ρ^(2k)
/// ```
///
/// `tube_max(ρ)` returns M_ρ rounded up (+∞ where no bound is known; a negative or NaN value
/// counts as none). The ρ that makes the bound smallest is searched in floating point (the
/// choice needs no rigour: the bound holds at every ρ), and the bound is evaluated there in
/// interval arithmetic. The sum is taken in ball arithmetic at the enclosed nodes and weights
/// ([`gauss_laguerre_nodes_enclosed`]), so the error is the truncation bound plus the sum's
/// radius, and the claim is [`super::Claim::Bound`]; converged when it is below
/// 2^(−target_bits)·|G|. Evaluations: k.
///
/// ```
/// use brdfnorm::numeric::Ball;
/// use brdfnorm::numeric::quadrature::{Claim, gauss_laguerre_bounded};
/// use rug::Float;
/// // ∫₀^∞ e^(−σ)·e^(−σ/2) dσ = 2/3; on the tube |e^(−z/2)| ≤ e^(ρ/2).
/// let p = 128;
/// let h = |s: &Ball| s.mul_pow2(-1).neg().exp();
/// let up = rug::float::Round::Up;
/// let tube = |rho: &Float| {
///     let half = Float::with_val_round(64, rho / 2u32, up).0;
///     Float::with_val_round(64, half.exp_ref(), up).0
/// };
/// let q = gauss_laguerre_bounded(&h, &tube, 64, p, 100);
/// let exact = Float::with_val(p, 2) / 3u32;
/// assert_eq!(q.claim, Claim::Bound);
/// assert!(q.converged && Float::with_val(p, &q.value - &exact).abs() <= q.error);
/// ```
pub fn gauss_laguerre_bounded(
    h: &(dyn Fn(&Ball) -> Ball + Sync),
    tube_max: &dyn Fn(&Float) -> Float,
    k: usize,
    prec: u32,
    target_bits: u32,
) -> Quadrature {
    let k = k.clamp(1, 400);
    let sum = super::gauss_legendre_mp::node_sum(h, &gauss_laguerre_nodes_enclosed(k, prec), prec);
    let truncation = laguerre_truncation(tube_max, k);
    super::gauss_legendre_mp::bounded(&sum, &truncation, k as u64, target_bits)
}

/// (k!)²·M_ρ/ρ^(2k) at the ρ that makes it least, rounded up: ln ρ searched by golden section on
/// [−2, 60] (the logarithm of the bound, ln M_ρ − 2k·ln ρ plus a constant, is convex in ln ρ when
/// ln M_ρ is, as for every tube bound built from exponentials; some twenty evaluations), then the
/// bound evaluated in interval arithmetic at that ρ.
fn laguerre_truncation(tube_max: &dyn Fn(&Float) -> Float, k: usize) -> Float {
    use crate::numeric::Interval;
    let q = 64;
    let rho_at = |t: f64| Float::with_val(q, t).exp();
    // Only to choose ρ: ln M_ρ − 2k·ln ρ in floating point (+∞ where M_ρ is).
    let objective = |t: f64| {
        let m = tube_max(&rho_at(t));
        if m.is_finite() && m > 0 {
            Float::with_val(q, m.ln_ref()).to_f64() - 2.0 * k as f64 * t
        } else {
            f64::INFINITY
        }
    };
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let (mut a, mut b) = (-2.0f64, 60.0f64);
    let (mut c, mut d) = (b - g * (b - a), a + g * (b - a));
    let (mut fc, mut fd) = (objective(c), objective(d));
    while b - a > 1e-2 {
        if fc <= fd {
            (b, d, fd) = (d, c, fc);
            c = b - g * (b - a);
            fc = objective(c);
        } else {
            (a, c, fc) = (c, d, fd);
            d = a + g * (b - a);
            fd = objective(d);
        }
    }
    let rho = rho_at((a + b) / 2.0);
    let m = tube_max(&rho);
    // A bound on |h| is finite and not negative; anything else bounds nothing.
    if !m.is_finite() || m < 0 || rho <= 0 {
        return Float::with_val(q, rug::float::Special::Infinity);
    }
    let fact = Interval::integer(&rug::Integer::from(rug::Integer::factorial(k as u32)), q);
    let rho_pow = Interval::point(rho).powu(2 * k as u32);
    let bound = fact.mul(&fact).mul(&Interval::point(m)).div(&rho_pow);
    bound.hi().clone()
}

/// ∫ᵤ₀¹ u^m·g(u) du for a polynomial g(u) = Σ aᵢuⁱ and m > −1, by the peak map u = e^(−σ/M),
/// M = m + 1, and [`gauss_laguerre_bounded`]: ∫₀¹ u^m g du = (1/M)∫₀^∞ e^(−σ)·g(e^(−σ/M)) dσ, whose
/// integrand is entire, and on the tube T_ρ |e^(−z/M)| ≤ e^(ρ/M), so |g| ≤ Σ|aᵢ|·e^(iρ/M) there.
/// The part below u₀ (for a lobe, the part of ∫₀¹ outside the hemisphere) is not subtracted but
/// bounded, |∫₀^u₀ u^m g| ≤ u₀^M/M·Σ|aᵢ|u₀ⁱ, and added to the error — so the claim is a bound on
/// the distance to ∫ᵤ₀¹, converged only when that part is below the target too. The rule's error
/// falls like (2M)^(−2k)·(k!)²·e^(2k)/k^(2k) ≈ 2πk·(4M²)^(−k) for g of degree ≪ M: sharper lobes
/// need *fewer* nodes. m ≤ −1, or u₀ outside [0, 1], gives an infinite error.
///
/// ```
/// use brdfnorm::numeric::quadrature::{Claim, peak_laguerre_bounded};
/// use rug::Float;
/// let p = 128;
/// // ∫_{1/2}^{1} u^500(4u − 2) du = E(1000)/(2π) of blinn-phong-brdf = 4000/(1002·1004)·(1 − …),
/// // the part below 1/2 some 2^(−501) of it.
/// let (m, lower) = (Float::with_val(p, 500), Float::with_val(p, 0.5));
/// let g = [Float::with_val(p, -2), Float::with_val(p, 4)];
/// let q = peak_laguerre_bounded(&m, &g, &lower, 32, p, 100);
/// let exact = Float::with_val(p, 4000) / (1002u32 * 1004u32);
/// assert!(q.converged && q.claim == Claim::Bound);
/// assert!(Float::with_val(p, &q.value - &exact).abs() <= q.error);
/// ```
pub fn peak_laguerre_bounded(
    m: &Float,
    coeffs: &[Float],
    lower: &Float,
    k: usize,
    prec: u32,
    target_bits: u32,
) -> Quadrature {
    use crate::numeric::Interval;
    let q = 64;
    let one = Ball::exact(Float::with_val(prec, 1));
    let big_m = Ball::exact(m.clone()).add(&one).with_prec(prec);
    let (m_lo, _) = big_m.ends(q);
    // The map needs M > 0, and the part below u₀ is bounded as stated for 0 ≤ u₀ ≤ 1.
    if m_lo <= 0 || *lower < 0 || *lower > 1 {
        return Quadrature {
            value: Float::with_val(prec, 0),
            error: Float::with_val(prec, rug::float::Special::Infinity),
            evaluations: 0,
            converged: false,
            claim: super::Claim::Bound,
        };
    }
    let a: Vec<Ball> = coeffs.iter().map(|c| Ball::exact(c.clone())).collect();
    let g = |u: &Ball| {
        a.iter()
            .rev()
            .fold(Ball::exact(Float::with_val(prec, 0)), |acc, c| {
                acc.mul(u).add(c)
            })
    };
    let h = |s: &Ball| g(&s.div(&big_m).neg().exp());
    // Σ|aᵢ|·yⁱ for y ≥ 0, rounded up; Horner from the top coefficient, so that a constant g
    // never multiplies y (which overflows to ∞ for the widest tubes).
    let up = rug::float::Round::Up;
    let abs = |c: &Float| Interval::point(Float::with_val_round(q, c.abs_ref(), up).0);
    let abs_sum = |y: &Interval| match coeffs.split_last() {
        None => Interval::point(Float::with_val(q, 0)),
        Some((top, rest)) => rest
            .iter()
            .rev()
            .fold(abs(top), |acc, c| acc.mul(y).add(&abs(c))),
    };
    let m_lo_i = Interval::point(m_lo.clone());
    let tube = |rho: &Float| {
        abs_sum(&Interval::point(rho.clone()).div(&m_lo_i).exp())
            .hi()
            .clone()
    };
    let rule = gauss_laguerre_bounded(&h, &tube, k, prec, target_bits);
    let scaled = Ball::new(rule.value, Mag::from_float(&rule.error)).div(&big_m);
    // ∫₀^u₀ u^m|g| ≤ u₀^M/M·Σ|aᵢ|u₀ⁱ (0 for u₀ = 0).
    let below = if lower.is_zero() {
        Float::with_val(q, 0)
    } else {
        let u0 = Interval::point(Float::with_val_round(q, lower, up).0);
        let pow = u0.ln().mul(&m_lo_i).exp();
        pow.div(&m_lo_i).mul(&abs_sum(&u0)).hi().clone()
    };
    super::gauss_legendre_mp::bounded(&scaled, &below, rule.evaluations, target_bits)
}
