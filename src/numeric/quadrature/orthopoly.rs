//! Orthogonal polynomials with integer coefficients, evaluated fast at high precision, and their
//! roots by Newton's method at doubling precision: the nodes of the Gauss rules.
//!
//! At D digits the cost of a Gauss rule is its nodes. The three-term recurrence spends k
//! full-precision products per evaluation of Pₖ; written in the monomial basis with exact integer
//! coefficients, Pₖ is evaluated by rectangular splitting (Paterson–Stockmeyer) in about 2√k full
//! products and k integer×float products, which at 10³ digits are ten times cheaper. The monomial
//! basis cancels — Σ|aᵢ||x|ⁱ can exceed |Pₖ(x)| by 2^(k) and more — so every evaluation runs with
//! guard bits counted from that sum, and the roots keep the precision asked for.

use rug::{Assign, Float, Integer};

use crate::numeric::{Ball, Mag};

/// p(y) = Σᵢ aᵢ yⁱ with integer coefficients.
#[derive(Clone, Debug)]
pub(super) struct IntPoly {
    a: Vec<Integer>,
    /// The same coefficients as exact floats: MPFR multiplies a short float into a long one
    /// without converting an integer on every call.
    af: Vec<Float>,
    /// Their magnitudes, for the radius of each product in ball arithmetic.
    am: Vec<Mag>,
}

impl IntPoly {
    /// The coefficients from degree 0 upwards.
    pub(super) fn new(a: Vec<Integer>) -> IntPoly {
        let af = a
            .iter()
            .map(|c| Float::with_val(c.significant_bits().max(1), c))
            .collect::<Vec<Float>>();
        let am = af.iter().map(Mag::from_float).collect();
        IntPoly { a, af, am }
    }

    /// p′.
    pub(super) fn derivative(&self) -> IntPoly {
        IntPoly::new(
            self.a
                .iter()
                .enumerate()
                .skip(1)
                .map(|(i, c)| Integer::from(c * i as u64))
                .collect(),
        )
    }

    /// ln Σ|aᵢ|·yⁱ for y > 0, in f64 (for guard bits; a few bits of slack are harmless).
    pub(super) fn ln_abs_sum(&self, y: f64) -> f64 {
        let ln_y = y.ln();
        let terms: Vec<f64> = self
            .a
            .iter()
            .enumerate()
            .filter(|(_, c)| !c.is_zero())
            .map(|(i, c)| ln_integer(c) + i as f64 * ln_y)
            .collect();
        let max = terms.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        max + terms.iter().map(|t| (t - max).exp()).sum::<f64>().ln()
    }
}

/// ln|c| for a non-zero integer of any size.
pub(super) fn ln_integer(c: &Integer) -> f64 {
    let bits = c.significant_bits();
    let shift = bits.saturating_sub(60);
    let top = Integer::from(c.abs_ref()) >> shift;
    top.to_f64().ln() + f64::from(shift) * std::f64::consts::LN_2
}

/// p(y) and y·p′(y) at one point by rectangular splitting: the powers y⁰…yᵐ (m ≈ √deg full
/// products), block sums sᵦ = Σⱼ a_{bm+j}·yʲ (deg integer×float products, each used twice:
/// y·p′ = Σᵦ Yᵇ·(bm·sᵦ + Σⱼ j·a_{bm+j}·yʲ) with Y = yᵐ), and Horner in Y for both (2·deg/m full
/// products).
pub(super) fn eval_with_derivative(q: &IntPoly, y: &Float) -> (Float, Float) {
    let p = y.prec();
    let len = q.af.len();
    let m = ((len as f64).sqrt().ceil() as usize).max(1);
    let mut pows = Vec::with_capacity(m + 1);
    pows.push(Float::with_val(p, 1));
    for j in 1..=m {
        let next = Float::with_val(p, &pows[j - 1] * y);
        pows.push(next);
    }
    let blocks = len.div_ceil(m);
    let mut acc = Float::with_val(p, 0);
    let mut dacc = Float::with_val(p, 0);
    let mut term = Float::new(p);
    let mut jt = Float::new(p);
    for b in (0..blocks).rev() {
        let mut s = Float::with_val(p, &q.af[b * m]);
        let mut u = Float::with_val(p, 0);
        let block = &q.af[b * m + 1..((b + 1) * m).min(len)];
        for (j, (c, y_j)) in block.iter().zip(&pows[1..]).enumerate() {
            term.assign(y_j * c);
            jt.assign(&term * (j + 1) as u32);
            s += &term;
            u += &jt;
        }
        // r_b = bm·s_b + u_b.
        let r = Float::with_val(p, &s * (b * m) as u64) + &u;
        if b + 1 == blocks {
            acc = s;
            dacc = r;
        } else {
            acc *= &pows[m];
            acc += &s;
            dacc *= &pows[m];
            dacc += &r;
        }
    }
    (acc, dacc)
}

/// [`eval_with_derivative`] in ball arithmetic: balls containing p(y) and y·p′(y) for every y
/// in the ball `y` — the same rectangular splitting, each operation's rounding and the input's
/// radius carried in the result's radius. On a ball of radius ε about y the radius grows by about
/// ε·Σ|aᵢ|·i·|y|^(i−1), the cancelling sum: the guard bits that keep the midpoint accurate keep
/// the radius small too.
pub(super) fn eval_ball_with_derivative(q: &IntPoly, y: &Ball) -> (Ball, Ball) {
    let p = y.prec();
    let len = q.af.len();
    let m = ((len as f64).sqrt().ceil() as usize).max(1);
    let mut pows = Vec::with_capacity(m + 1);
    pows.push(Ball::exact(Float::with_val(p, 1)));
    for j in 1..=m {
        let next = pows[j - 1].mul(y);
        pows.push(next);
    }
    let blocks = len.div_ceil(m);
    let zero = Ball::exact(Float::with_val(p, 0));
    let (mut acc, mut dacc) = (zero.clone(), zero.clone());
    // The exponents j = 1…m within a block, as exact floats once, not once per coefficient.
    let js: Vec<(Float, Mag)> = (1..=m)
        .map(|j| (Float::with_val(64, j), Mag::from_u64(j as u64)))
        .collect();
    for b in (0..blocks).rev() {
        let mut s = Ball::exact(Float::with_val(p, &q.af[b * m]));
        let mut u = zero.clone();
        let end = ((b + 1) * m).min(len);
        let block = q.af[b * m + 1..end].iter().zip(&q.am[b * m + 1..end]);
        for (((c, c_abs), y_j), (j, j_abs)) in block.zip(&pows[1..]).zip(&js) {
            let term = y_j.mul_exact_bounded(c, c_abs);
            u = u.add(&term.mul_exact_bounded(j, j_abs));
            s = s.add(&term);
        }
        let r = s.mul_exact(&Float::with_val(64, b * m)).add(&u);
        if b + 1 == blocks {
            acc = s;
            dacc = r;
        } else {
            acc = acc.mul(&pows[m]).add(&s);
            dacc = dacc.mul(&pows[m]).add(&r);
        }
    }
    (acc, dacc)
}

/// A root of a Gauss rule's polynomial, enclosed: the ball `x` contains exactly one root, and `d`
/// contains p′ there (at the finder's scale).
#[derive(Clone, Debug)]
pub(super) struct EnclosedRoot {
    pub(super) x: Ball,
    pub(super) d: Ball,
}

/// The root near x̃, enclosed by the interval Newton test: with X = x̃ ± ε and
/// N = x̃ − p(x̃)/p′(X), N ⊂ X proves that X holds exactly one root ξ of p, and that ξ ∈ N
/// (docs/math.md § What "checked" means, Enclosed nodes).
///
/// Only p(x̃) and p′(x̃) need the full precision — one ball evaluation at the point, at `prec` +
/// guard bits. p′(X) is needed to a few bits, and p′ over any ball containing X will do, so it
/// is evaluated over X rounded outward to guard + 48 bits; p″ over that ball comes from the
/// differential equation. The weight's p′(ξ) is then p′(x̃) + p″(X)·(N − x̃) (mean value
/// theorem: ξ and the point between lie in N ⊂ X), to full precision without another
/// evaluation.
///
/// A node of a float rule is already a root to `prec` bits, and is tested as it is. Otherwise
/// (or when the monomial basis cancels more bits than `prec` has: ε ≈ 2^(−prec), and p′ over X
/// loses the guard bits) x̃ is polished by float Newton steps at max(prec, guard) + guard bits
/// and tested again. Returns `None` when the test fails, or when x̃ was not a root to about half
/// of `prec` bits (Newton would have wandered to another root).
pub(super) fn enclose_root(finder: &dyn RootFinder, x0: &Float, prec: u32) -> Option<EnclosedRoot> {
    let guard = finder.guard_bits(x0.to_f64());
    let exp = x0.get_exp().unwrap_or(0);
    let near = exp.saturating_sub(prec as i32 - 8);
    if let Some(r) = newton_test(finder, &Float::with_val(prec + guard + 16, x0), guard, near) {
        return Some(r);
    }
    let wp = prec.max(guard) + guard + 16;
    let mut xm = Float::with_val(wp, x0);
    for _ in 0..8 {
        let (v, d) = finder.eval(&xm);
        let step = Float::with_val(wp, &v / &d);
        xm -= &step;
        // Quadratic convergence: a step below 2^(−wp/2) (with a margin) leaves wp bits.
        let done = step.is_zero()
            || step.get_exp().unwrap_or(i32::MIN)
                < xm.get_exp().unwrap_or(0).saturating_sub(wp as i32 / 2 + 16);
        if done || !step.is_finite() {
            break;
        }
    }
    // A guess that was not a root to about half its precision is refused, not replaced by
    // whatever root Newton's method wandered to.
    let moved = Float::with_val(wp, &xm - x0);
    if !moved.is_zero()
        && moved
            .get_exp()
            .is_none_or(|e| e > exp.saturating_sub(prec as i32 / 2))
    {
        return None;
    }
    newton_test(finder, &xm, guard, i32::MAX)
}

/// The interval Newton test of [`enclose_root`] at x̃'s precision, if the Newton step is below
/// 2^`max_step_exp` (a looser x̃ is left to the polishing path). ε starts at four times the step
/// plus a few ulps and grows by 2⁸ on failure, four times.
fn newton_test(
    finder: &dyn RootFinder,
    xm: &Float,
    guard: u32,
    max_step_exp: i32,
) -> Option<EnclosedRoot> {
    let wp = xm.prec();
    let lp = guard + 48;
    let at = Ball::exact(xm.clone());
    let (v, d_at) = finder.eval_ball(&at);
    if !v.is_finite() || d_at.contains_zero() {
        return None;
    }
    // |p(x̃)|/|p′(x̃)| rounded up, plus 2^(EXP(x̃) − wp + 4) for the midpoint's own grid and the
    // evaluation's rounding.
    let step = Mag::from_float(v.mid_ref())
        .add(&v.rad())
        .div(&Mag::from_float_lower(d_at.mid_ref()).sub_lower(&d_at.rad()));
    if step
        .bit_length()
        .is_some_and(|b| b > i64::from(max_step_exp))
    {
        return None;
    }
    let ulp = Mag::pow2(i64::from(xm.get_exp().unwrap_or(0)) - i64::from(wp) + 4);
    let mut eps = step.mul(&Mag::from_u64(4)).add(&ulp);
    for _ in 0..4 {
        let wide = Ball::new(xm.clone(), eps).with_prec(lp);
        let (pw, dw) = finder.eval_ball(&wide);
        if !dw.contains_zero() {
            let n = at.sub(&v.div(&dw));
            // |mid(N) − x̃| + rad(N) < ε, every term rounded up: N inside X.
            let off = Ball::exact(n.mid()).sub(&at);
            let reach = Mag::from_float(off.mid_ref()).add(&off.rad()).add(&n.rad());
            if reach < eps {
                let curvature = finder.second_ball(&wide, &pw, &dw);
                let d = d_at.add(&curvature.mul(&n.sub(&at)));
                return (!d.contains_zero()).then_some(EnclosedRoot { x: n, d });
            }
        }
        eps = eps.mul(&Mag::pow2(8));
    }
    None
}

/// Whether the balls, in order, are pairwise disjoint: each lies strictly below (or above, if
/// `decreasing`) the next. Disjoint balls that each hold exactly one root hold distinct roots,
/// so k of them are all the roots of a degree-k polynomial.
pub(super) fn disjoint(xs: &[&Ball], decreasing: bool) -> bool {
    xs.windows(2).all(|w| {
        let (lo, hi) = if decreasing {
            (w[1], w[0])
        } else {
            (w[0], w[1])
        };
        let gap = hi.sub(lo);
        // hi − lo > r_lo + r_hi, the difference's own radius included.
        !gap.mid_ref().is_sign_negative()
            && Mag::from_float_lower(gap.mid_ref()).sub_lower(&gap.rad()) > lo.rad().add(&hi.rad())
    })
}

/// The error claim for a Gauss rule G(k) from d₀ = |G(k/2) − G(k/4)| and d₁ = |G(k) − G(k/2)|.
///
/// On an integrand analytic in an ellipse about the interval the error falls at least like
/// e(k) = C·ρ^(−k), so d₀ ≈ e(k/4), d₁ ≈ e(k/2) and
/// e(k) ≈ d₁³/d₀² — and less for the super-geometric convergence of entire integrands. The
/// extrapolation is claimed only on clear evidence of the asymptotic regime (d₁ ≤ 2⁻⁸·d₀);
/// otherwise the claim is d₁, which bounds the error of G(k/2) and so, conservatively, of G(k).
///
/// ```
/// use brdfnorm::numeric::quadrature::extrapolated_error;
/// use rug::Float;
/// let f = |e: i32| Float::with_val(64, Float::i_exp(1, e));
/// // Geometric regime: d₁³/d₀² = 2⁻⁶⁰/2⁻²⁰ = 2⁻⁴⁰.
/// assert_eq!(extrapolated_error(&f(-10), &f(-20)), f(-40));
/// // d₁ = 2⁻¹² > 2⁻⁸·d₀: no evidence, the claim stays d₁.
/// assert_eq!(extrapolated_error(&f(-10), &f(-12)), f(-12));
/// ```
pub fn extrapolated_error(d0: &Float, d1: &Float) -> Float {
    let p = d1.prec();
    if d0.is_zero() || Float::with_val(p, d1 << 8u32) > *d0 {
        return d1.clone();
    }
    let r = Float::with_val(p, d1 / d0);
    Float::with_val(p, &r * &r) * d1
}

/// Rounding in a sum of `terms` products each good to a few ulps: (8·terms + 64) ulps of
/// Σ|wᵢfᵢ|.
pub(super) fn rounding(abs: &Float, terms: usize, prec: u32) -> Float {
    Float::with_val(prec, abs * (8 * terms as u64 + 64)) >> prec
}

/// A Gauss rule's result from its sums at the orders k, k/2 and k/4 (`g` with Σ|wᵢfᵢ| `abs` for
/// order k): the claim of [`extrapolated_error`] floored by [`rounding`], converged when below
/// 2^(−target_bits)·|G|.
pub(super) fn three_orders(
    k: usize,
    [g, abs]: [Float; 2],
    half: &Float,
    quarter: &Float,
    target_bits: u32,
) -> super::Quadrature {
    let prec = g.prec();
    let d1 = Float::with_val(prec, &g - half).abs();
    let d0 = Float::with_val(prec, half - quarter).abs();
    let error = extrapolated_error(&d0, &d1).max(&rounding(&abs, k, prec));
    let converged = g.is_finite() && error <= Float::with_val(prec, g.abs_ref()) >> target_bits;
    super::Quadrature {
        value: g,
        error,
        evaluations: (k + k.div_ceil(2) + k.div_ceil(4)) as u64,
        converged,
        claim: super::Claim::Estimate,
    }
}

/// The Newton iteration of a Gauss rule: given x and the working precision, returns the value of
/// the polynomial and of its derivative at x (any common positive scale).
pub(super) trait RootFinder: Sync {
    /// (p(x), p′(x)) at x's precision.
    fn eval(&self, x: &Float) -> (Float, Float);
    /// Balls containing p(x) and p′(x) for every x in the ball (same scale as `eval`).
    fn eval_ball(&self, x: &Ball) -> (Ball, Ball);
    /// A ball containing p″ over the ball x, from balls v ∋ p and d ∋ p′ over it, by the
    /// polynomial's differential equation.
    fn second_ball(&self, x: &Ball, v: &Ball, d: &Ball) -> Ball;
    /// Guard bits to add to the working precision at the approximate root x.
    fn guard_bits(&self, x: f64) -> u32;
    /// [p″(x), p‴(x)] from p(x) and p′(x), by the polynomial's differential equation.
    fn higher(&self, x: &Float, v: &Float, d: &Float) -> [Float; 2];
    /// log₂ of Halley's error constant at the root near x, with a margin: 2·log₂|p″/p′| + 8.
    fn halley_bits(&self, x: f64) -> u32;
}

/// The root near x0 (accurate to ≈ 40 bits) to `prec` bits, by Halley's iteration at tripling
/// precision, and p′ there; both are returned with 16 bits beyond `prec`, so that a weight formula
/// with 1 − x² near x = ±1 (which cancels the leading bits) still has `prec` correct bits.
///
/// Below a thousand bits an evaluation costs nearly the same at any precision (the integer
/// coefficients are that long), so the number of steps matters more than their precision: Halley
/// triples the correct bits per step where Newton doubles them, and p″ is free from the
/// differential equation. The levels are prec, prec/3 + 30, …; after the last step,
/// p′(x_new) = p′ + p″δ + p‴δ²/2 + O(δ³) with δ = x_new − x_old < 2^(−prec/3−30), so the weight
/// needs no further evaluation.
pub(super) fn refine_root(finder: &dyn RootFinder, x0: f64, prec: u32) -> (Float, Float) {
    let guard = finder.guard_bits(x0);
    // Halley's error is ≈ C·e³ with C ≈ (p″/p′)² at the root (up to ≈ k⁴ near the ends of the
    // Legendre range): each level asks of the one before (p + c)/3 bits plus a margin, and the
    // f64 start is good to ≈ 50 bits.
    let c = finder.halley_bits(x0);
    let last = prec + 16;
    let mut levels = vec![last];
    let mut p = last;
    while p > 150u32.saturating_sub(c).max(60) {
        p = (p + c) / 3 + 24;
        levels.push(p);
    }
    levels.reverse();
    let mut x = Float::with_val(levels[0], x0);
    let mut dp = Float::new(prec);
    let mut i = 0;
    while i < levels.len() {
        let p = levels[i];
        let wp = p + guard;
        x.set_prec(p);
        let xw = Float::with_val(wp, &x);
        let (v, d) = finder.eval(&xw);
        let [d2, d3] = finder.higher(&xw, &v, &d);
        // Halley: δ = −(v/d)/(1 − (v/d)·d2/(2d)).
        let newton = Float::with_val(wp, &v / &d);
        let h = Float::with_val(wp, &newton * &d2) / Float::with_val(wp, &d * 2u32);
        let delta = -(newton / (Float::with_val(wp, 1) - h));
        x += &delta;
        i += 1;
        if p == last {
            let small = Float::with_val(64, 1) >> (last / 3 + 24);
            if Float::with_val(64, delta.abs_ref())
                > small * x.clone().abs().max(&Float::with_val(64, 1))
                && levels.len() < 64
            {
                // The level before did not deliver its bits: one more step at full precision.
                levels.push(last);
                continue;
            }
            let lin = Float::with_val(wp, &d2 * &delta);
            let quad = Float::with_val(wp, &d3 * Float::with_val(wp, &delta * &delta)) / 2u32;
            dp = d + lin + quad;
        }
    }
    dp.set_prec(last);
    (x, dp)
}

/// Pₖ(x)·2ᵏ = x^s·A(x²), s = k mod 2, with integer A; Pₖ′ from A and y·A′(y).
pub(super) struct Legendre {
    k: usize,
    a: IntPoly,
    /// A′, for Pₖ′ = 2x·A′(x²) on a ball about 0 (even k), where y·A′(y)/x cannot be divided.
    da: IntPoly,
}

impl Legendre {
    /// Pₖ(x) = 2^(−k)·Σᵢ (−1)ⁱ C(k, i)·C(2k − 2i, k)·x^(k−2i).
    pub(super) fn new(k: usize) -> Legendre {
        let d = k / 2;
        let ku = k as u32;
        let coeff = |j: usize| -> Integer {
            let i = (d - j) as u32;
            let c = Integer::from(Integer::binomial_u(ku, i))
                * Integer::from(Integer::binomial_u(2 * ku - 2 * i, ku));
            if i.is_multiple_of(2) { c } else { -c }
        };
        let a = IntPoly::new((0..=d).map(coeff).collect());
        let da = a.derivative();
        Legendre { k, a, da }
    }
}

impl RootFinder for Legendre {
    fn eval(&self, x: &Float) -> (Float, Float) {
        let p = x.prec();
        let y = Float::with_val(p, x * x);
        let (a, ya) = eval_with_derivative(&self.a, &y);
        // d/dx A(x²) = 2x·A′(y) = 2·(y·A′)/x; odd k: d/dx (x·A) = A + 2·(y·A′).
        let (v, d) = if self.k % 2 == 1 {
            let d = Float::with_val(p, &ya * 2u32) + &a;
            (a * x, d)
        } else {
            let d = Float::with_val(p, &ya * 2u32) / x;
            (a, d)
        };
        (v >> self.k as u32, d >> self.k as u32)
    }
    fn eval_ball(&self, x: &Ball) -> (Ball, Ball) {
        let y = x.mul(x);
        let (a, ya) = eval_ball_with_derivative(&self.a, &y);
        let (v, d) = if self.k % 2 == 1 {
            (a.mul(x), ya.mul_pow2(1).add(&a))
        } else if x.contains_zero() {
            let (da, _) = eval_ball_with_derivative(&self.da, &y);
            (a, da.mul(x).mul_pow2(1))
        } else {
            (a, ya.mul_pow2(1).div(x))
        };
        let s = -(self.k as i32);
        (v.mul_pow2(s), d.mul_pow2(s))
    }
    /// Pₖ″ = (2xPₖ′ − k(k + 1)Pₖ)/(1 − x²).
    fn second_ball(&self, x: &Ball, v: &Ball, d: &Ball) -> Ball {
        let p = x.prec();
        let kk = Float::with_val(64, self.k as u64 * (self.k as u64 + 1));
        let one_minus = Ball::exact(Float::with_val(p, 1)).sub(&x.mul(x));
        x.mul(d).mul_pow2(1).sub(&v.mul_exact(&kk)).div(&one_minus)
    }
    /// |Pₖ′| ≥ 1 at the roots, so the loss at x is log₂ Σ|aⱼ|x^(2j) − k bits, plus the powers' own
    /// rounding.
    fn guard_bits(&self, x: f64) -> u32 {
        let loss = self.a.ln_abs_sum((x * x).max(1e-6)) / std::f64::consts::LN_2 - self.k as f64;
        loss.max(0.0).ceil() as u32 + 2 * (usize::BITS - self.k.leading_zeros()) + 8
    }
    /// p″/p′ = 2x/(1 − x²) at a root.
    fn halley_bits(&self, x: f64) -> u32 {
        let r = (2.0 * x / (1.0 - x * x).max(1e-300)).abs().max(2.0);
        (2.0 * r.log2()).ceil() as u32 + 8
    }
    /// (1 − x²)Pₖ″ = 2xPₖ′ − k(k + 1)Pₖ and (1 − x²)Pₖ‴ = 4xPₖ″ − (k(k + 1) − 2)Pₖ′.
    fn higher(&self, x: &Float, v: &Float, d: &Float) -> [Float; 2] {
        let p = x.prec();
        let kk = self.k as u64 * (self.k as u64 + 1);
        let one_minus = Float::with_val(p, 1) - Float::with_val(p, x * x);
        let d2 = (Float::with_val(p, Float::with_val(p, x * d) * 2u32)
            - Float::with_val(p, v * kk))
            / &one_minus;
        let d3 = (Float::with_val(p, Float::with_val(p, x * &d2) * 4u32)
            - Float::with_val(p, d * (kk - 2)))
            / &one_minus;
        [d2, d3]
    }
}

/// k!·Lₖ(x) = Σᵢ (−1)ⁱ C(k, i)·(k!/i!)·xⁱ, the Laguerre polynomial scaled to integer coefficients.
pub(super) struct Laguerre {
    k: usize,
    a: IntPoly,
    /// Lₖ′'s coefficients, only for the guard bits.
    da: IntPoly,
}

impl Laguerre {
    pub(super) fn new(k: usize) -> Laguerre {
        let ku = k as u32;
        let mut a = Vec::with_capacity(k + 1);
        // k!/i! built from the top: k!/k! = 1, k!/(i−1)! = (k!/i!)·i.
        let mut falling = vec![Integer::from(1); k + 1];
        for i in (0..k).rev() {
            falling[i] = Integer::from(&falling[i + 1] * (i as u64 + 1));
        }
        for (i, f) in falling.iter().enumerate() {
            let c = Integer::from(Integer::binomial_u(ku, i as u32)) * f;
            a.push(if i.is_multiple_of(2) { c } else { -c });
        }
        let a = IntPoly::new(a);
        let da = a.derivative();
        Laguerre { k, a, da }
    }
    /// ln k!.
    fn ln_scale(&self) -> f64 {
        (1..=self.k).map(|i| (i as f64).ln()).sum()
    }
}

impl RootFinder for Laguerre {
    fn eval(&self, x: &Float) -> (Float, Float) {
        let (v, xd) = eval_with_derivative(&self.a, x);
        let d = xd / x;
        (v, d)
    }
    fn eval_ball(&self, x: &Ball) -> (Ball, Ball) {
        let (v, xd) = eval_ball_with_derivative(&self.a, x);
        let d = xd.div(x);
        (v, d)
    }
    /// Lₖ″ = ((x − 1)Lₖ′ − kLₖ)/x (any common scale).
    fn second_ball(&self, x: &Ball, v: &Ball, d: &Ball) -> Ball {
        let one = Ball::exact(Float::with_val(x.prec(), 1));
        let k = Float::with_val(64, self.k as u64);
        x.sub(&one).mul(d).sub(&v.mul_exact(&k)).div(x)
    }
    fn guard_bits(&self, x: f64) -> u32 {
        // |Lₖ′| ≥ 1 at the roots (the weight 1/(x·Lₖ′²) is below 1 where x ≥ 1, and the small
        // roots have |Lₖ′| ≈ k); the derivative's sum is within a factor k·x of the value's.
        let loss = (self.da.ln_abs_sum(x.max(1e-3)) - self.ln_scale()) / std::f64::consts::LN_2;
        loss.max(0.0).ceil() as u32 + 2 * (usize::BITS - self.k.leading_zeros()) + 8
    }
    /// p″/p′ = (x − 1)/x at a root.
    fn halley_bits(&self, x: f64) -> u32 {
        let r = ((x - 1.0) / x.max(1e-300)).abs().max(2.0);
        (2.0 * r.log2()).ceil() as u32 + 8
    }
    /// xLₖ″ = (x − 1)Lₖ′ − kLₖ and xLₖ‴ = (x − 2)Lₖ″ − (k − 1)Lₖ′ (any common scale).
    fn higher(&self, x: &Float, v: &Float, d: &Float) -> [Float; 2] {
        let p = x.prec();
        let k = self.k as u64;
        let d2 =
            (Float::with_val(p, Float::with_val(p, x - 1u32) * d) - Float::with_val(p, v * k)) / x;
        let d3 = (Float::with_val(p, Float::with_val(p, x - 2u32) * &d2)
            - Float::with_val(p, d * k.saturating_sub(1)))
            / x;
        [d2, d3]
    }
}

/// The k Gauss–Laguerre nodes in f64 (accurate to ≈ 10⁻¹² relative), by Newton from the
/// classical initial guesses (Stroud and Secrest, as in Numerical Recipes' `gaulag`).
pub(super) fn laguerre_nodes_f64(k: usize) -> Vec<f64> {
    let mut x: Vec<f64> = Vec::with_capacity(k);
    let n = k as f64;
    let mut z = 0.0f64;
    for i in 0..k {
        z = match i {
            0 => 3.0 / (1.0 + 2.4 * n),
            1 => z + 15.0 / (1.0 + 2.5 * n),
            _ => {
                let ai = (i - 1) as f64;
                z + (1.0 + 2.55 * ai) / (1.9 * ai) * (z - x[i - 2])
            }
        };
        for _ in 0..200 {
            // Lₖ and Lₖ₋₁ by the recurrence, rescaled to stay in range for large z.
            let (mut p1, mut p2) = (1.0f64, 0.0f64);
            for j in 1..=k {
                let p3 = p2;
                p2 = p1;
                p1 = ((2 * j - 1) as f64 - z) * p2 / j as f64 - (j - 1) as f64 * p3 / j as f64;
                if p1.abs() > 1e100 {
                    // Only the ratio p1/pp matters.
                    p1 *= 1e-100;
                    p2 *= 1e-100;
                }
            }
            let pp = (n * p1 - n * p2) / z;
            let dz = p1 / pp;
            z -= dz;
            if dz.abs() <= 1e-15 * z.abs() {
                break;
            }
        }
        x.push(z);
    }
    x
}
