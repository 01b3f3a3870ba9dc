//! Gauss–Legendre at arbitrary precision: nodes and weights by Halley's iteration on Pₖ at
//! tripling precision (Pₖ in the monomial basis, evaluated by rectangular splitting, see
//! `orthopoly`), only the non-negative half (the rule is symmetric), the roots in parallel; cached
//! per (precision, order), so a sweep over exponents computes them once.

use rayon::prelude::*;
use rug::Float;

use super::node_cache::EnclosedNodes;
use super::orthopoly::{
    EnclosedRoot, Legendre, RootFinder, disjoint, enclose_root, refine_root, three_orders,
};
use super::tanh_sinh::Quadrature;
use crate::numeric::{Ball, CBall, Mag};

/// Nodes and weights (xᵢ, wᵢ) on [−1, 1].
pub type Nodes = super::node_cache::Nodes;

/// The k-point Gauss–Legendre rule on [−1, 1] at `prec` bits as (xᵢ, wᵢ), nodes decreasing:
/// xᵢ the roots of Pₖ, wᵢ = 2/((1 − xᵢ²)·Pₖ′(xᵢ)²); only the non-negative half is computed
/// (the rule is symmetric, and the middle root of an odd Pₖ is exactly 0). Cached per thread and
/// (precision, order).
///
/// ```
/// use brdfnorm::numeric::quadrature::gauss_legendre_nodes_mp;
/// use rug::Float;
/// // P₃ = (5x³ − 3x)/2: x = √(3/5), 0, −√(3/5) with weights 5/9, 8/9, 5/9.
/// let r = gauss_legendre_nodes_mp(3, 128);
/// let x = (Float::with_val(128, 3) / 5u32).sqrt();
/// assert!(Float::with_val(128, &r[0].0 - &x).abs() < 1e-36 && r[1].0.is_zero());
/// assert!(Float::with_val(128, &r[1].1 - Float::with_val(128, 8) / 9u32).abs() < 1e-36);
/// ```
pub fn gauss_legendre_nodes_mp(k: usize, prec: u32) -> Nodes {
    super::node_cache::nodes(super::node_cache::Rule::GaussLegendre, prec, k, || {
        compute(k, prec)
    })
}

fn compute(k: usize, prec: u32) -> Vec<(Float, Float)> {
    let finder = Legendre::new(k);
    let guesses: Vec<f64> = super::gauss_legendre_nodes(k)
        .into_iter()
        .map(|(x, _)| x)
        .take(k.div_ceil(2))
        .collect();
    let half: Vec<(Float, Float)> = guesses
        .par_iter()
        .enumerate()
        .map(|(i, &x0)| {
            if k % 2 == 1 && i == k / 2 {
                // The middle root of an odd Pₖ is exactly 0.
                let x = Float::with_val(prec + finder.guard_bits(0.0), 0);
                let (_, d) = finder.eval(&x);
                let x = Float::with_val(prec, 0);
                return (x.clone(), weight(&x, &Float::with_val(prec, d)));
            }
            let (mut x, dp) = refine_root(&finder, x0, prec);
            let mut w = weight(&x, &dp);
            x.set_prec(prec);
            w.set_prec(prec);
            (x, w)
        })
        .collect();
    let mut nodes: Vec<(Float, Float)> = half.clone();
    for (x, w) in half.iter().rev() {
        if !x.is_zero() {
            nodes.push((Float::with_val(prec, -x), w.clone()));
        }
    }
    nodes
}

/// The k-point Gauss–Legendre rule on [−1, 1] enclosed: balls (Xᵢ, Wᵢ) at `prec` bits, nodes
/// decreasing, each Xᵢ proven to contain exactly one root xᵢ of Pₖ and Wᵢ to contain
/// wᵢ = 2/((1 − xᵢ²)·Pₖ′(xᵢ)²). Each root of the non-negative half is enclosed by the interval
/// Newton test (started from the float rule's node), the balls are checked pairwise disjoint —
/// so they hold k distinct roots, all of Pₖ's — and the rule is mirrored exactly. A root that
/// fails the test (none is known) gets the whole line as its ball, so every bound built on the
/// rule is infinite rather than wrong. Cached per thread and (precision, order) in the one node
/// cache.
///
/// ```
/// use brdfnorm::numeric::quadrature::gauss_legendre_nodes_enclosed;
/// use rug::Float;
/// // P₃ = (5x³ − 3x)/2: x = √(3/5), 0, −√(3/5) with weights 5/9, 8/9, 5/9.
/// let r = gauss_legendre_nodes_enclosed(3, 128);
/// let x = (Float::with_val(400, 3) / 5u32).sqrt();
/// assert!(r[0].0.contains(&x) && r[2].0.contains(&-x.clone()) && r[1].0.contains(&Float::new(64)));
/// assert!(r[0].1.contains(&(Float::with_val(400, 5) / 9u32)));
/// assert!(r[0].0.rad().to_float() < Float::with_val(64, 1) >> 125u32);
/// ```
pub fn gauss_legendre_nodes_enclosed(k: usize, prec: u32) -> EnclosedNodes {
    let k = k.max(1);
    super::node_cache::nodes(
        super::node_cache::Rule::GaussLegendreEnclosed,
        prec,
        k,
        || enclose(k, prec),
    )
}

/// Balls containing Pₖ(x) and Pₖ′(x) for every x in the ball `x`, by the integer monomial form
/// and rectangular splitting in ball arithmetic — the evaluation the enclosed nodes rest on. Its
/// radius carries x's radius times the cancelling sum Σ|aᵢ|·i·|x|^(i−1), so the precision of x
/// should exceed the bits wanted by about k·log₂(1 + √2) near x = ±1.
///
/// ```
/// use brdfnorm::numeric::Ball;
/// use brdfnorm::numeric::quadrature::legendre_p_ball;
/// use rug::Float;
/// // P₃(x) = (5x³ − 3x)/2: P₃(1/2) = −7/16, P₃′(1/2) = (15/4 − 3)/2 = 3/8.
/// let (v, d) = legendre_p_ball(3, &Ball::exact(Float::with_val(64, 0.5)));
/// assert!(v.contains(&Float::with_val(64, -0.4375)) && d.contains(&Float::with_val(64, 0.375)));
/// ```
pub fn legendre_p_ball(k: usize, x: &Ball) -> (Ball, Ball) {
    Legendre::new(k).eval_ball(x)
}

/// The root of Pₖ near `guess`, enclosed in a ball at `prec` bits by the interval Newton test
/// (docs/math.md § What "checked" means, Enclosed nodes), or `None` when the test fails — the guess is not within
/// about its own accuracy of a root. The test that [`gauss_legendre_nodes_enclosed`] applies to
/// each node, open to any guess.
///
/// ```
/// use brdfnorm::numeric::quadrature::enclose_legendre_root;
/// use rug::Float;
/// // P₂ = (3x² − 1)/2 has its root at 1/√3 = 0.57735…; 0.6 is not near enough to be proven.
/// let r = enclose_legendre_root(2, &(Float::with_val(128, 3).sqrt().recip()), 128).unwrap();
/// assert!(r.contains(&Float::with_val(300, 3).sqrt().recip()));
/// assert!(enclose_legendre_root(2, &Float::with_val(128, 0.6), 128).is_none());
/// ```
pub fn enclose_legendre_root(k: usize, guess: &Float, prec: u32) -> Option<Ball> {
    enclose_root(&Legendre::new(k.max(1)), guess, prec).map(|r| r.x.with_prec(prec))
}

fn enclose(k: usize, prec: u32) -> Vec<(Ball, Ball)> {
    let finder = Legendre::new(k);
    let floats = gauss_legendre_nodes_mp(k, prec);
    let half: Vec<(Ball, Ball)> = floats[..k.div_ceil(2)]
        .par_iter()
        .enumerate()
        .map(|(i, (x, _))| {
            let root = if k % 2 == 1 && i == k / 2 {
                // The middle root of an odd Pₖ is exactly 0 (Pₖ is odd).
                let zero = Ball::exact(Float::with_val(prec, 0));
                let (_, d) = finder.eval_ball(&zero);
                Some(EnclosedRoot { x: zero, d })
            } else {
                enclose_root(&finder, x, prec)
            };
            match root {
                Some(r) => {
                    let one_minus = Ball::exact(Float::with_val(r.x.prec(), 1)).sub(&r.x.mul(&r.x));
                    let w = Ball::exact(Float::with_val(r.x.prec(), 2))
                        .div(&one_minus.mul(&r.d.mul(&r.d)));
                    (r.x.with_prec(prec), w.with_prec(prec))
                }
                None => (Ball::entire(prec), Ball::entire(prec)),
            }
        })
        .collect();
    let mut nodes = half.clone();
    for (x, w) in half.iter().rev() {
        if !x.mid_ref().is_zero() || !x.rad().is_zero() {
            nodes.push((x.neg(), w.clone()));
        }
    }
    let xs: Vec<&Ball> = nodes.iter().map(|(x, _)| x).collect();
    if nodes.len() != k || !disjoint(&xs, true) {
        // Two balls that may hold the same root do not prove k roots: nothing is claimed.
        return vec![(Ball::entire(prec), Ball::entire(prec)); k];
    }
    nodes
}

fn weight(x: &Float, dp: &Float) -> Float {
    let prec = x.prec();
    let one_minus = Float::with_val(prec, 1) - Float::with_val(prec, x * x);
    Float::with_val(prec, 2) / (one_minus * Float::with_val(prec, dp * dp))
}

/// Σ wᵢ f(c + r xᵢ)·r and Σ |wᵢ f|·r on [a, b].
fn apply(
    f: &dyn Fn(&Float) -> Float,
    a: &Float,
    b: &Float,
    nodes: &[(Float, Float)],
) -> [Float; 2] {
    let prec = a.prec();
    let c = Float::with_val(prec, a + b) / 2u32;
    let r = Float::with_val(prec, b - a) / 2u32;
    let mut s = Float::with_val(prec, 0);
    let mut abs = Float::with_val(prec, 0);
    for (x, w) in nodes {
        let t = Float::with_val(prec, &r * x) + &c;
        let v = f(&t) * w;
        if v.is_sign_negative() {
            abs -= &v;
        } else {
            abs += &v;
        }
        s += v;
    }
    [s * &r, abs * r.abs()]
}

/// A ball containing Σ wᵢ f(c + r xᵢ)·r on [a, b] for the exact nodes and weights, from their
/// enclosures and an integrand that maps a ball of arguments to a ball containing every value;
/// the terms in parallel.
fn apply_ball(
    f: &(dyn Fn(&Ball) -> Ball + Sync),
    a: &Float,
    b: &Float,
    nodes: &[(Ball, Ball)],
) -> Ball {
    let prec = a.prec();
    let (c, r) = affine(a, b);
    node_sum(&|x: &Ball| f(&r.mul(x).add(&c)), nodes, prec).mul(&r)
}

/// The map x ↦ c + r·x of [−1, 1] onto [a, b], as balls (c, r) = ((a + b)/2, (b − a)/2).
fn affine(a: &Float, b: &Float) -> (Ball, Ball) {
    let (a, b) = (Ball::exact(a.clone()), Ball::exact(b.clone()));
    (a.add(&b).mul_pow2(-1), b.sub(&a).mul_pow2(-1))
}

/// A ball containing Σ wᵢ f(xᵢ) for the exact nodes and weights of any Gauss rule, from their
/// enclosures (the terms in parallel, summed in order).
pub(super) fn node_sum(
    f: &(dyn Fn(&Ball) -> Ball + Sync),
    nodes: &[(Ball, Ball)],
    prec: u32,
) -> Ball {
    let terms: Vec<Ball> = nodes.par_iter().map(|(x, w)| f(x).mul(w)).collect();
    terms
        .iter()
        .fold(Ball::exact(Float::with_val(prec, 0)), |s, t| s.add(t))
}

/// The value and error bound of a ball, as a bounded rule reports them: the midpoint, and the
/// radius plus `truncation` rounded up.
pub(super) fn bounded(
    sum: &Ball,
    truncation: &Float,
    evaluations: u64,
    target_bits: u32,
) -> Quadrature {
    let prec = sum.prec();
    let error = Float::with_val_round(
        prec,
        &sum.rad().to_float() + truncation,
        rug::float::Round::Up,
    )
    .0;
    let value = sum.mid();
    let converged = sum.is_finite()
        && error.is_finite()
        && error <= Float::with_val(prec, value.abs_ref()) >> target_bits;
    Quadrature {
        value,
        error,
        evaluations,
        converged,
        claim: super::Claim::Bound,
    }
}

/// ∫ₐᵇ f with the k-point Gauss–Legendre rule (k ≥ 4) at `prec` bits (a's and b's own precision
/// is not used). The error claim comes from the orders k/4, k/2, k, see
/// [`extrapolated_error`](super::extrapolated_error), floored by rounding; converged when the
/// claim is below 2^(−target_bits)·|G|. Evaluations: k + ⌈k/2⌉ + ⌈k/4⌉.
///
/// ```
/// use brdfnorm::numeric::quadrature::gauss_legendre_mp;
/// use rug::Float;
/// let (p, zero, one) = (256, Float::with_val(256, 0), Float::with_val(256, 1));
/// // ∫₀¹ eˣ dx = e − 1.
/// let exp = |x: &Float| Float::with_val(p, x.exp_ref());
/// let q = gauss_legendre_mp(&exp, &zero, &one, 40, p, 200);
/// let exact = Float::with_val(p, one.exp_ref()) - 1u32;
/// assert!(q.converged && Float::with_val(p, &q.value - &exact).abs() <= q.error);
/// ```
pub fn gauss_legendre_mp(
    f: &dyn Fn(&Float) -> Float,
    a: &Float,
    b: &Float,
    k: usize,
    prec: u32,
    target_bits: u32,
) -> Quadrature {
    let k = k.max(4);
    let (a, b) = (Float::with_val(prec, a), Float::with_val(prec, b));
    let full = apply(f, &a, &b, &gauss_legendre_nodes_mp(k, prec));
    let [half, _] = apply(f, &a, &b, &gauss_legendre_nodes_mp(k.div_ceil(2), prec));
    let [quarter, _] = apply(f, &a, &b, &gauss_legendre_nodes_mp(k.div_ceil(4), prec));
    three_orders(k, full, &half, &quarter, target_bits)
}

/// ∫ₐᵇ f for an f analytic on [a, b], by k-point Gauss–Legendre panels bisected until each
/// panel's rule agrees with the sum of the rule on its two halves to within its share of `tol`
/// (proportional to its width), at `prec` bits with the nodes of the one cache. `noise` is how
/// many ulps of its own size an integrand value may be off (a steep power tⁿ turns an ulp of t
/// into n): a panel whose two values differ by no more than that rounding floor is settled too,
/// since bisecting cannot get below it, and the floor joins the claim — so a precision too low
/// for the tolerance gives a wide claim at once instead of endless bisection.
///
/// The error claim is the sum of the panels' differences plus their floors — an estimate, not a
/// bound: for an analytic f the two-panel value is far more accurate than the difference says.
/// Near-singularities just off the interval (at distance d from an end) cost about
/// log₂((b − a)/d) levels of bisection there, not a slower rule everywhere. After `max_splits`
/// bisections the remaining panels are accepted as they are and the result is marked not
/// converged, its claim still the honest sum.
///
/// ```
/// use brdfnorm::numeric::quadrature::gauss_legendre_adaptive;
/// use rug::Float;
/// let p = 200;
/// let (zero, one) = (Float::with_val(p, 0), Float::with_val(p, 1));
/// // ∫₀¹ dx/(x + 10⁻⁶) = ln(1 + 10⁶): a pole just left of the interval.
/// let eps = Float::with_val(p, 1e-6);
/// let f = |x: &Float| Float::with_val(p, x + &eps).recip();
/// let tol = Float::with_val(p, 1) >> 180u32;
/// let q = gauss_legendre_adaptive(&f, &zero, &one, 24, p, &tol, 4, 10_000);
/// let exact = Float::with_val(p, Float::with_val(p, 1) / &eps + 1u32).ln();
/// assert!(q.converged && q.error < 1e-50);
/// assert!(Float::with_val(p, &q.value - &exact).abs() <= q.error);
/// ```
#[allow(clippy::too_many_arguments)]
pub fn gauss_legendre_adaptive(
    f: &dyn Fn(&Float) -> Float,
    a: &Float,
    b: &Float,
    k: usize,
    prec: u32,
    tol: &Float,
    noise: u32,
    max_splits: usize,
) -> Quadrature {
    let k = k.max(4);
    let nodes = gauss_legendre_nodes_mp(k, prec);
    let (a, b) = (Float::with_val(prec, a), Float::with_val(prec, b));
    let whole = Float::with_val(prec, &b - &a);
    let mut value = Float::with_val(prec, 0);
    let mut error = Float::with_val(prec, 0);
    let mut evaluations = k as u64;
    let mut converged = true;
    let mut splits = 0usize;
    let first = apply(f, &a, &b, &nodes);
    let mut stack = vec![(a, b, first)];
    let floor_ulps = noise.saturating_add(k as u32 + 8);
    while let Some((lo, hi, [g, _])) = stack.pop() {
        let mid = Float::with_val(prec, &lo + &hi) / 2u32;
        let left = apply(f, &lo, &mid, &nodes);
        let right = apply(f, &mid, &hi, &nodes);
        evaluations += 2 * k as u64;
        let two = Float::with_val(prec, &left[0] + &right[0]);
        let diff = Float::with_val(prec, &g - &two).abs();
        let share = Float::with_val(prec, tol * Float::with_val(prec, &hi - &lo)) / &whole;
        let floor = (Float::with_val(prec, &left[1] + &right[1]) * floor_ulps) >> prec;
        let settled = diff <= share || diff <= Float::with_val(prec, &floor * 2u32);
        if settled || splits >= max_splits {
            converged &= settled;
            value += two;
            error += diff + floor;
        } else {
            splits += 1;
            stack.push((mid.clone(), hi, right));
            stack.push((lo, mid, left));
        }
    }
    Quadrature {
        value,
        error,
        evaluations,
        converged,
        claim: super::Claim::Estimate,
    }
}

/// Where an integrand is analytic, for [`gauss_legendre_bounded`]: with x ∈ [−1, 1] mapped onto
/// [a, b], f(c + r·x) (c, r the interval's centre and half-width) is analytic inside the
/// Bernstein ellipse E_ρ — foci ±1, semi-axes summing to ρ > 1 — and |f| ≤ `max_abs` on it.
#[derive(Clone, Debug)]
pub struct Ellipse {
    /// ρ > 1, exactly.
    pub rho: rug::Rational,
    /// An upper bound of |f| on E_ρ (evaluated with outward rounding by the caller).
    pub max_abs: Float,
}

/// ∫ₐᵇ f with the k-point Gauss–Legendre rule and a proven error bound: for f analytic inside
/// the Bernstein ellipse E_ρ with |f| ≤ M there ([`Ellipse`]),
///
/// ```text
/// |∫ₐᵇ f − G_k| ≤ (b − a)/2 · 64·M / (15·(1 − ρ⁻²)·ρ^(2k))
/// ```
///
/// (docs/math.md, § What "checked" means: Trefethen's Theorem 19.3 in the k-point form),
/// evaluated in interval arithmetic and rounded up. G_k itself is evaluated in ball arithmetic on
/// the enclosed nodes and weights ([`gauss_legendre_nodes_enclosed`]), with `f` mapping a ball of
/// arguments to a ball of values, so the error is the truncation bound plus the sum's radius: an
/// enclosure of the integral over [a, b] as given (at `prec` bits), no allowance assumed. The
/// claim is [`super::Claim::Bound`]; converged when the error is below 2^(−target_bits)·|G|.
/// Evaluations: k.
///
/// ```
/// use brdfnorm::numeric::Ball;
/// use brdfnorm::numeric::quadrature::{Claim, Ellipse, gauss_legendre_bounded};
/// use rug::{Float, Rational};
/// let p = 256;
/// // ∫₀¹ eᵗ dt = e − 1; on [0, 1], x ↦ e^((1+x)/2) is entire and |e^((1+x)/2)| ≤ e^((1+a)/2)
/// // on E_ρ, a = (ρ + 1/ρ)/2 its semi-major axis. ρ = 8: a = 65/16, M ≤ e^(81/32) < 12.6.
/// let f = |t: &Ball| t.exp();
/// let e = Ellipse { rho: Rational::from(8), max_abs: Float::with_val(p, 12.6) };
/// let (zero, one) = (Float::with_val(p, 0), Float::with_val(p, 1));
/// let q = gauss_legendre_bounded(&f, &zero, &one, 20, p, &e, 100);
/// let exact = Float::with_val(p + 64, Float::with_val(p + 64, 1).exp_ref()) - 1u32;
/// assert_eq!(q.claim, Claim::Bound);
/// assert!(q.converged && Float::with_val(p + 64, &q.value - &exact).abs() <= q.error);
/// ```
pub fn gauss_legendre_bounded(
    f: &(dyn Fn(&Ball) -> Ball + Sync),
    a: &Float,
    b: &Float,
    k: usize,
    prec: u32,
    ellipse: &Ellipse,
    target_bits: u32,
) -> Quadrature {
    let k = k.max(1);
    let (a, b) = (Float::with_val(prec, a), Float::with_val(prec, b));
    let sum = apply_ball(f, &a, &b, &gauss_legendre_nodes_enclosed(k, prec));
    // |b − a| rounded up: the bound may only grow.
    let (lo, hi) = if a <= b { (&a, &b) } else { (&b, &a) };
    let width = Float::with_val_round(prec, hi - lo, rug::float::Round::Up).0;
    let truncation = ellipse_truncation(&(width >> 1u32), &ellipse.max_abs, &ellipse.rho, k);
    bounded(&sum, &truncation, k as u64, target_bits)
}

/// The Bernstein-ellipse bound h·64M/(15(1 − ρ⁻²)ρ^(2k)) of the k-point rule on a panel of
/// half-width h (both h and M upper bounds), in interval arithmetic and rounded up; +∞ for
/// ρ ≤ 1.
fn ellipse_truncation(half_width: &Float, max_abs: &Float, rho: &rug::Rational, k: usize) -> Float {
    use crate::numeric::Interval;
    if *rho <= 1 {
        return Float::with_val(64, rug::float::Special::Infinity);
    }
    let rho = Interval::rational(rho, 64);
    let one = Interval::point(Float::with_val(64, 1));
    let k_exp = Interval::point(Float::with_val(64, 2 * k as u64));
    let denom = one
        .sub(&rho.mul(&rho).recip())
        .mul(&rho.pow(&k_exp))
        .mul(&Interval::point(Float::with_val(64, 15)));
    let up = |x: &Float| Interval::point(Float::with_val_round(64, x, rug::float::Round::Up).0);
    let bound = up(half_width).mul(&up(max_abs).mul_pow2(6)).div(&denom);
    bound.hi().clone()
}

/// The Bernstein ellipses tried on each panel of [`gauss_legendre_certified`], as ρ = num/den
/// with ρ + 1/ρ = (num² + den²)/(num·den): wide ones for panels far from a singularity, narrow
/// ones next to it.
const RHOS: [(u64, u64); 4] = [(8, 1), (4, 1), (2, 1), (3, 2)];

/// The rule orders tried on each panel: a dozen, so that their enclosed nodes are cached (those
/// above max(prec/4, 48) are not tried; see [`gauss_legendre_certified`]). Steps of 4 up to 32
/// and 8 up to 48, where most panels of the albedo band land: a panel that needs 26 nodes takes
/// 28, not 32 (5 to 10 % fewer instructions for a lone grazing value at n ≤ 37).
const ORDERS: [usize; 12] = [8, 12, 16, 20, 24, 28, 32, 40, 48, 64, 96, 128];

/// ∫ₐᵇ f with a proven bound, for f analytic near [a, b]: Gauss–Legendre panels with the
/// Bernstein-ellipse bound, |f| bounded on each ellipse by evaluating f on a disk that contains
/// it — Petras' algorithm, as in Arb's `acb_calc_integrate`.
///
/// On a panel of centre c and half-width h, f is evaluated (`fz`, on [`CBall`]s at 64 bits) on
/// the disk of radius h(ρ + 1/ρ)/2 about c, which contains the ellipse E_ρ mapped onto the
/// panel. A finite result proves f analytic on the disk (every operation was applied where it
/// is analytic) and gives M ≥ |f| there, so the k-point rule is within
/// h·64M/(15(1 − ρ⁻²)ρ^(2k)) of the panel's integral. The widest ρ of {8, 4, 2, 3/2} whose disk
/// is analytic and whose bound meets the panel's share of `tol` (proportional to its width) with
/// one of the orders {8, …, 128} up to max(prec/4, 48) is used, with the fewest nodes that do, the rule itself evaluated on real balls (`f`) at the enclosed nodes
/// ([`gauss_legendre_nodes_enclosed`]) at `prec` bits. A panel on which 2hM already meets the
/// share counts as 0 ± 2hM (|∫| ≤ 2h·sup|f|); a panel that meets it in no way is bisected. After
/// `max_panels` panels the rest are bounded by 2hM (∞ where no disk was analytic) and the result
/// is marked not converged — its error still a bound.
///
/// `f` and `fz` must be the same function on the real line (one formula written once over
/// [`crate::numeric::Enclosure`] serves both). The claim is [`super::Claim::Bound`]: the sum of
/// the panels' truncation bounds and the radius of the balls' sum.
///
/// ```
/// use brdfnorm::numeric::quadrature::{Claim, gauss_legendre_certified};
/// use brdfnorm::numeric::{Ball, CBall, Enclosure};
/// use rug::Float;
/// // ∫₀¹ dt/(1 + 25t²) = atan(5)/5: poles at ±i/5, close to the interval.
/// fn runge<T: Enclosure>(t: &T) -> T {
///     let one = T::constant(&Ball::exact(Float::with_val(64, 1)));
///     let c = T::constant(&Ball::exact(Float::with_val(64, 25)));
///     one.div(&one.add(&c.mul(&t.mul(t))))
/// }
/// let p = 200;
/// let (zero, one) = (Float::with_val(p, 0), Float::with_val(p, 1));
/// let tol = Float::with_val(p, 1) >> 180u32;
/// let q = gauss_legendre_certified(&runge::<Ball>, &runge::<CBall>, &zero, &one, p, &tol, 1000);
/// let exact = Float::with_val(p + 64, Float::with_val(p + 64, 5).atan()) / 5u32;
/// assert!(q.converged && q.claim == Claim::Bound && q.error < 1e-54);
/// assert!(Float::with_val(p + 64, &q.value - &exact).abs() <= q.error);
/// ```
pub fn gauss_legendre_certified(
    f: &(dyn Fn(&Ball) -> Ball + Sync),
    fz: &(dyn Fn(&CBall) -> CBall + Sync),
    a: &Float,
    b: &Float,
    prec: u32,
    tol: &Float,
    max_panels: usize,
) -> Quadrature {
    use rug::float::Round;
    let (a, b) = (Float::with_val(prec, a), Float::with_val(prec, b));
    let whole = Float::with_val(prec, &b - &a).abs();
    let mut truncation = Float::with_val(64, 0);
    let mut evaluations = 0u64;
    let mut converged = true;
    // The panels are chosen first, a generation of bisections at a time (each generation's
    // disk bounds in parallel), and all their nodes are then evaluated in one parallel pass:
    // the cores stay busy, where a fork–join per panel left one idle while the other bounded
    // the next panel.
    let mut created = 1usize;
    let mut rules: Vec<(Float, Float, usize)> = Vec::new();
    let mut generation = vec![(a, b)];
    while !generation.is_empty() {
        let choose = |(lo, hi): &(Float, Float)| choose_panel(fz, lo, hi, &whole, tol, prec);
        // The first few panels are bounded here: a value that needs no more (a lobe whose band
        // is negligible, decided on a handful of disks) starts no thread pool, which costs more
        // than those disks.
        let choices: Vec<PanelChoice> = if generation.len() == 1 || created <= 8 {
            generation.iter().map(choose).collect()
        } else {
            generation.par_iter().map(choose).collect()
        };
        let mut next = Vec::new();
        for ((lo, hi), choice) in generation.into_iter().zip(choices) {
            evaluations += choice.disk_evaluations;
            // The bounds add up rounded up: the total may only grow.
            let mut add_up = |bound: &Float| {
                truncation = Float::with_val_round(64, &truncation + bound, Round::Up).0;
            };
            match choice.best {
                Some((0, bound)) => add_up(&bound),
                Some((k, bound)) => {
                    add_up(&bound);
                    evaluations += k as u64;
                    rules.push((lo, hi, k));
                }
                // As the depth-first loop did: a split while fewer than `max_panels` panels
                // are decided or pending, so up to max_panels + 1 in all.
                None if created < max_panels => {
                    created += 2;
                    let mid = Float::with_val(prec, &lo + &hi) / 2u32;
                    next.push((lo, mid.clone()));
                    next.push((mid, hi));
                }
                None => {
                    converged = false;
                    add_up(
                        &choice
                            .crude
                            .unwrap_or_else(|| Float::with_val(64, rug::float::Special::Infinity)),
                    );
                }
            }
        }
        generation = next;
    }
    // Left to right, so that the sum's rounding does not depend on the order panels were found.
    rules.sort_by(|x, y| x.0.partial_cmp(&y.0).expect("finite panel ends"));
    let sum = panels_sum(f, &rules, prec);
    let mut q = bounded(&sum, &truncation, evaluations, 0);
    q.converged = converged && q.error.is_finite();
    q
}

/// What [`gauss_legendre_certified`] does with one panel: `best` is (0, 2hM) when the crude
/// bound meets its share, (k, truncation bound) for the fewest nodes that do, `None` to bisect;
/// `crude` the least 2hM seen (the panel's bound if it may not be bisected).
struct PanelChoice {
    best: Option<(usize, Float)>,
    crude: Option<Float>,
    disk_evaluations: u64,
}

fn choose_panel(
    fz: &(dyn Fn(&CBall) -> CBall + Sync),
    lo: &Float,
    hi: &Float,
    whole: &Float,
    tol: &Float,
    prec: u32,
) -> PanelChoice {
    use rug::float::Round;
    const DISK_PREC: u32 = 64;
    // Enclosing a k-point rule's nodes costs some k²·(prec + 1.3k) bit operations, once per
    // order, against k integrand evaluations per panel: past about prec/4 nodes a panel is
    // cheaper bisected than served by a larger rule (measured on the albedo band at 25 and 60
    // digits, where the cap halves and quarters the instructions of a lone grazing value).
    let max_order = (prec as usize / 4).max(48);
    let half = Float::with_val_round(prec, hi - lo, Round::Up).0 >> 1u32;
    let share = if whole.is_zero() {
        tol.clone()
    } else {
        Float::with_val(prec, tol * Float::with_val(prec, hi - lo).abs()) / whole
    };
    // The disk's centre at 64 bits, its rounding added to the radius.
    let centre = Ball::exact(lo.clone())
        .add(&Ball::exact(hi.clone()))
        .mul_pow2(-1);
    let centre = centre.with_prec(DISK_PREC);
    let h = Mag::from_float(&half);
    let mut choice = PanelChoice {
        best: None,
        crude: None,
        disk_evaluations: 0,
    };
    for &(num, den) in &RHOS {
        let reach = Mag::from_u64(num * num + den * den)
            .div(&Mag::from_u64(2 * num * den))
            .mul(&h)
            .add(&centre.rad());
        let disk = CBall::new(centre.mid(), Float::with_val(DISK_PREC, 0), reach);
        let m = fz(&disk).abs_upper();
        choice.disk_evaluations += 1;
        if !m.is_finite() {
            continue;
        }
        let m = m.to_float();
        let whole_panel = Float::with_val_round(64, &m * &half, Round::Up).0 << 1u32;
        if choice.crude.as_ref().is_none_or(|c| whole_panel < *c) {
            choice.crude = Some(whole_panel.clone());
        }
        if whole_panel <= share {
            choice.best = Some((0, whole_panel));
            break;
        }
        let rho = rug::Rational::from((num, den));
        // ln of the bound in f64 steers past the orders that cannot meet the share (with a
        // nat to spare); the bound itself is then evaluated rigorously at the rest.
        let (ln_rho, ln_share) = ((num as f64 / den as f64).ln(), share.to_f64().ln());
        let ln_head =
            (half.to_f64() * m.to_f64() * 64.0 / 15.0).ln() - (1.0 - (-2.0 * ln_rho).exp()).ln();
        if let Some((k, t)) = ORDERS
            .iter()
            .filter(|&&k| k <= max_order)
            .filter(|&&k| ln_head - 2.0 * k as f64 * ln_rho <= ln_share + 1.0)
            .map(|&k| (k, ellipse_truncation(&half, &m, &rho, k)))
            .find(|(_, t)| *t <= share)
        {
            // The widest ellipse that meets the share: a narrower one needs more nodes
            // unless |f| grows faster than ρ^(2k) falls, which the lobes' bands do not.
            choice.best = Some((k, t));
            break;
        }
    }
    choice
}

/// Σ over the panels [lo, hi] of their k-point rules, each Σ wᵢ f(xᵢ) times the half-width: one
/// parallel pass over every node of every panel (the node sets, cached per thread, fetched
/// here), then the terms summed in order.
fn panels_sum(
    f: &(dyn Fn(&Ball) -> Ball + Sync),
    rules: &[(Float, Float, usize)],
    prec: u32,
) -> Ball {
    let node_sets: Vec<EnclosedNodes> = rules
        .iter()
        .map(|&(_, _, k)| gauss_legendre_nodes_enclosed(k, prec))
        .collect();
    let maps: Vec<(Ball, Ball)> = rules.iter().map(|(lo, hi, _)| affine(lo, hi)).collect();
    let items: Vec<(usize, &(Ball, Ball))> = node_sets
        .iter()
        .enumerate()
        .flat_map(|(i, nodes)| nodes.iter().map(move |n| (i, n)))
        .collect();
    if items.is_empty() {
        return Ball::exact(Float::with_val(prec, 0));
    }
    let terms: Vec<Ball> = items
        .par_iter()
        .map(|&(i, (x, w))| {
            let (c, r) = &maps[i];
            f(&r.mul(x).add(c)).mul(w)
        })
        .collect();
    let zero = || Ball::exact(Float::with_val(prec, 0));
    let mut panel_sums = vec![zero(); rules.len()];
    for (&(i, _), t) in items.iter().zip(&terms) {
        panel_sums[i] = panel_sums[i].add(t);
    }
    panel_sums
        .iter()
        .zip(&maps)
        .fold(zero(), |s, (p, (_, r))| s.add(&p.mul(r)))
}

/// ∫ₐᵇ p for a polynomial p of degree ≤ `degree`, with the ⌈(degree + 1)/2⌉-point rule, which
/// integrates it exactly: the only error is the rule's evaluation, done in ball arithmetic on the
/// enclosed nodes and weights ([`gauss_legendre_nodes_enclosed`]) with `p` mapping a ball of
/// arguments to a ball of values — so the error is the sum's radius, an enclosure. That `p` is a
/// polynomial of that degree is the caller's hypothesis (the lobes' tⁿ and ((1+t)/2)^(n/2) for
/// even n are). The integrand runs in parallel, hence `Sync`.
///
/// ```
/// use brdfnorm::numeric::Ball;
/// use brdfnorm::numeric::quadrature::gauss_legendre_poly_mp;
/// use rug::{Float, Rational};
/// // ∫₀¹ ((1+t)/2)^500·t dt = E(1000)/(2π) of blinn-phong-brdf = 4(1000 + 2^(−500))/(1002·1004).
/// let p = 3400;
/// let one = Ball::exact(Float::with_val(p, 1));
/// let f = |t: &Ball| t.add(&one).mul_pow2(-1).pow_u(500).mul(t);
/// let q = gauss_legendre_poly_mp(&f, &Float::with_val(p, 0), &Float::with_val(p, 1), 501, p);
/// let exact = (Rational::from(1000) + (Rational::from(1) >> 500u32)) * 4u32 / (1002u32 * 1004);
/// assert!(q.converged && q.evaluations == 251);
/// assert!(Float::with_val(p, &q.value - &exact).abs() <= q.error);
/// ```
pub fn gauss_legendre_poly_mp(
    f: &(dyn Fn(&Ball) -> Ball + Sync),
    a: &Float,
    b: &Float,
    degree: usize,
    prec: u32,
) -> Quadrature {
    let k = (degree / 2 + 1).max(1);
    let (a, b) = (Float::with_val(prec, a), Float::with_val(prec, b));
    let sum = apply_ball(f, &a, &b, &gauss_legendre_nodes_enclosed(k, prec));
    let mut q = bounded(&sum, &Float::with_val(prec, 0), k as u64, 0);
    q.converged = sum.is_finite();
    q
}
