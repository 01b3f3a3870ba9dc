//! The interval route to "E(α) ≤ E(0)": branch and bound over boxes of exponents × light angles
//! (docs/math.md, § Where does the energy peak?, "The interval route").
//!
//! Every lobe's energy is a one-variable integral E(α) = ∫₀¹ xⁿ Φ_α(x) dx once the azimuth is done
//! in closed form — x = R·V for the Phong lobes, x = N·H for the Blinn–Phong lobes — so the loss
//! D(α; n) = E(0) − E(α) = ∫₀¹ xⁿ d_α(x) dx with d_α = Φ₀ − Φ_α **free of n**. On a box
//! [n₀, n₁] × [α₀, α₁] the prover encloses d_α on cells of x for all α of the box at once (interval
//! arithmetic), and the weight by monotonicity: xⁿ falls with n, so ∫_cell xⁿ lies between its
//! values at n₁ and n₀, each exact. A cell whose d is ≥ 0 counts with the smaller weight, one whose d
//! may be negative with the larger: D's lower bound holds for every (n, α) of the box, and the box
//! is proved when it is positive.
//!
//! At n = 0 the Blinn–Phong lobes are flat (E(α) = E(0), Lambert), so D → 0 there and no box
//! touching n = 0 could have a positive margin. Since ∫ d_α = 0, D = n∫ w·(−d_α) with
//! w = (1 − xⁿ)/n, which also falls with n (to −ln x at n = 0): boxes with n₁ ≤ 2 bound D/n instead.
//! Near α = 0 every margin vanishes too (E is even in α), so the route covers α ≥ δ > 0, and the
//! strip (0, δ) rests on the theorems alone.
//!
//! The search splits a strip of angles when a box fails, and a box of exponents where it fails;
//! where a point of the box has D < 0 it stops with that point as a certified counterexample.
//! The boxes and their enclosures are written as a certificate that [`super::box_check`]
//! re-verifies with its own enclosures.

use rug::float::Round;
use rug::{Float, Rational};

use super::box_check::{Certificate, NBox, Strip};
use crate::lobe::Lobe;
use crate::numeric::Interval;

/// Working precision: the cells' cancellations (the band's two terms, (1 − xⁿ)/n) need more than
/// 53 bits, and 128 costs little more than 96.
pub const PREC: u32 = 128;

/// Cells of a strip at first, and at most.
const CELLS: u32 = 64;
const MAX_CELLS: u32 = 2048;

/// The most boxes of one strip, so that a failing search ends.
const MAX_BOXES: usize = 20_000;

/// Boxes with n₁ at most this bound D/n (Blinn–Phong lobes).
const DIVIDED_UP_TO: u32 = 2;

/// What the search found.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Verdict {
    /// Every box of the range is proved: E(α) < E(0) (≤ at n = 0 for the flat lobes).
    Proved,
    /// A point with E(α) > E(0), enclosed.
    Refuted,
    /// Some boxes could be neither proved nor refuted at the finest resolution.
    Undecided,
}

/// A certified counterexample: D = E(0) − E(α) enclosed below 0 at one exponent and angle.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Witness {
    /// The exponent, exact.
    pub n: String,
    /// The angle in degrees, exact.
    pub alpha_deg: String,
    /// The enclosure of (E(0) − E(α))/E(0), 6 digits rounded outward.
    pub margin: [String; 2],
}

/// The outcome of [`prove`].
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Outcome {
    /// Proved, refuted or undecided.
    pub verdict: Verdict,
    /// The boxes, as the certificate that [`super::box_check::check`] re-verifies.
    #[serde(skip)]
    pub certificate: Certificate,
    /// How many strips of angles.
    pub strips: usize,
    /// How many boxes.
    pub boxes: usize,
    /// The smallest certified lower bound of (E(0) − E(α))/E(0) over the boxes that bound D
    /// itself, 6 digits rounded down.
    pub min_margin: Option<String>,
    /// The smallest lower bound of (E(0) − E(α))/(n·E(0)) over the boxes that bound D/n.
    pub min_margin_per_n: Option<String>,
    /// The counterexample, when refuted.
    pub witness: Option<Witness>,
    /// The (α, n) boxes neither proved nor refuted, degrees and exponents exact.
    pub undecided: Vec<[String; 4]>,
    /// Each proved box's certified margin, for charts.
    #[serde(skip)]
    pub margins: Vec<BoxMargin>,
}

/// One proved box and its certified margin, in doubles for drawing (the certificate holds the
/// exact box).
#[derive(Clone, Debug, PartialEq)]
pub struct BoxMargin {
    /// [n₀, n₁].
    pub n: (f64, f64),
    /// [α₀, α₁], degrees.
    pub alpha_deg: (f64, f64),
    /// log₁₀ of the lower bound of (E(0) − E(α))/E(0), or of (E(0) − E(α))/(n·E(0)) when
    /// `divided`.
    pub log10_margin: f64,
    /// Whether the margin is per unit of n.
    pub divided: bool,
}

/// sin α and cos α over α ∈ [lo, hi] ⊂ [0, π/2] (radians, enclosed), by monotonicity.
fn trig(alpha: &Interval) -> (Interval, Interval) {
    let p = alpha.prec();
    let quarter = Interval::pi(p).mul_pow2(-1);
    let sin_lo = Float::with_val_round(p, alpha.lo().sin_ref(), Round::Down).0;
    let cos_hi = Float::with_val_round(p, alpha.lo().cos_ref(), Round::Up).0;
    let (sin_hi, cos_lo) = if alpha.hi() < quarter.lo() {
        (
            Float::with_val_round(p, alpha.hi().sin_ref(), Round::Up).0,
            Float::with_val_round(p, alpha.hi().cos_ref(), Round::Down).0,
        )
    } else {
        (Float::with_val(p, 1), Float::with_val(p, 0))
    };
    (
        Interval::from_ends(sin_lo, sin_hi).clamp(0, 1),
        Interval::from_ends(cos_lo, cos_hi).clamp(0, 1),
    )
}

/// α in degrees (exact) as radians, enclosed.
fn radians(deg: &Rational, p: u32) -> Interval {
    Interval::rational(deg, p)
        .mul(&Interval::pi(p))
        .div(&Interval::rational(&Rational::from(180), p))
}

/// The graded layout of `k` cells on [lo, hi]: x_j = hi − (hi − lo)(1 − j/k)³, fine at the top,
/// where xⁿ gathers for large n and where the clipped integrand has its square-root edge.
fn layout(lo: &Float, hi: &Float, k: u32) -> Vec<Float> {
    let p = lo.prec();
    let w = Float::with_val(p, hi - lo);
    let mut xs: Vec<Float> = (0..=k)
        .map(|j| {
            let f = Float::with_val(p, k - j) / k;
            let f3 = Float::with_val(p, &f * &f) * &f;
            Float::with_val(p, hi - Float::with_val(p, &w * f3))
        })
        .collect();
    xs[0] = lo.clone();
    xs[k as usize] = hi.clone();
    xs
}

/// One cell of x and the enclosure of d_α on it over the strip's angles.
struct Cell {
    lo: Float,
    hi: Float,
    d: Interval,
}

fn int(v: i64, p: u32) -> Interval {
    Interval::point(Float::with_val(p, v))
}

/// d_α on a cell of t = R·V for the Phong lobes (module docs of `phong.rs`): with
/// r = cot α·t/√(1−t²) and β = arccos min(r, 1), the horizon keeps the azimuths |χ| ≤ π − β, so
/// `phong`: d = 2β; `phong-brdf`: d = 2πt(1 − cos α) + 2βt·cos α − 2 sin α·√(1−t²)·sin β.
fn phong_d(brdf: bool, t: &Interval, s: &Interval, c: &Interval, omc: &Interval) -> Interval {
    let p = t.prec();
    let root = int(1, p).sub(&t.mul(t)).clamp(0, 1).sqrt();
    let r = c.mul(t).div(&s.mul(&root)).clamp(0, 1);
    let beta = r.acos();
    if !brdf {
        return beta.mul_pow2(1);
    }
    let sin_beta = int(1, p).sub(&r.mul(&r)).clamp(0, 1).sqrt();
    let two_pi = Interval::pi(p).mul_pow2(1);
    two_pi
        .mul(t)
        .mul(omc)
        .add(&beta.mul(t).mul(c).mul_pow2(1))
        .sub(&s.mul(&root).mul(&sin_beta).mul_pow2(1))
}

/// Φ_α on a cell of u = N·H in the clipped band for the Blinn–Phong lobes (module docs of
/// `blinn.rs`): a = sin α·√(1−u²), b = cos α·u, κ = cos α(1 − 2u²)/(2ua) cut to [−1, 1],
/// φ₀ = arccos κ; A = 4(2a sin φ₀ + 2bφ₀), and for the BRDF lobe
/// B = 4(2u·Q₂ − cos α·Q₁) with Q₂ = a²(φ₀ + sin φ₀ cos φ₀) + 4ab sin φ₀ + 2b²φ₀.
fn blinn_band(brdf: bool, u: &Interval, s: &Interval, c: &Interval) -> Interval {
    let p = u.prec();
    let one = int(1, p);
    let u2 = u.mul(u);
    let a = s.mul(&one.sub(&u2).clamp(0, 1).sqrt());
    let b = c.mul(u);
    let kappa = c
        .mul(&one.sub(&u2.mul_pow2(1)))
        .div(&u.mul(&a).mul_pow2(1))
        .clamp(-1, 1);
    let phi = kappa.acos();
    let sin_phi = one.sub(&kappa.mul(&kappa)).clamp(0, 1).sqrt();
    let q1 = a.mul(&sin_phi).add(&b.mul(&phi)).mul_pow2(1);
    if !brdf {
        return q1.mul_pow2(2);
    }
    let q2 = a
        .mul(&a)
        .mul(&phi.add(&sin_phi.mul(&kappa)))
        .add(&a.mul(&b).mul(&sin_phi).mul_pow2(2))
        .add(&b.mul(&b).mul(&phi).mul_pow2(1));
    u.mul(&q2).mul_pow2(1).sub(&c.mul(&q1)).mul_pow2(2)
}

/// Φ₀ on a cell of u for the Blinn–Phong lobes: 8πu (or 8πu(2u² − 1)) above u₀ = 1/√2, 0 below,
/// either on a cell that straddles u₀.
fn blinn_normal(brdf: bool, u: &Interval) -> Interval {
    let p = u.prec();
    let eight_pi = Interval::pi(p).mul_pow2(3);
    let v = if brdf {
        eight_pi.mul(u).mul(&u.mul(u).mul_pow2(1).sub(&int(1, p)))
    } else {
        eight_pi.mul(u)
    };
    let half = Interval::point(Float::with_val(p, 2)).sqrt().mul_pow2(-1);
    if u.lo() >= half.hi() {
        v
    } else if u.hi() <= half.lo() {
        int(0, p)
    } else {
        v.hull(&int(0, p))
    }
}

/// The strip's cells for the lobe over angles [a0, a1] (degrees), `k` in the clipped part.
fn strip_data(lobe: Lobe, a0: &Rational, a1: &Rational, k: u32) -> Vec<Cell> {
    let p = PREC;
    let alpha = Interval::from_ends(radians(a0, p).lo().clone(), radians(a1, p).hi().clone());
    let (s, c) = trig(&alpha);
    // 1 − cos α = 2 sin²(α/2), without cancellation.
    let half = alpha.mul_pow2(-1);
    let sh = half.sin_cos_quarter().0;
    let omc = sh.mul(&sh).mul_pow2(1);
    let one = Float::with_val(p, 1);
    let cell = |x0: &Float, x1: &Float| Interval::from_ends(x0.clone(), x1.clone());
    let mut cells = Vec::new();
    let mut push = |xs: Vec<Float>, f: &dyn Fn(&Interval) -> Interval| {
        for w in xs.windows(2) {
            let x = cell(&w[0], &w[1]);
            cells.push(Cell {
                lo: w[0].clone(),
                hi: w[1].clone(),
                d: f(&x),
            });
        }
    };
    match lobe {
        Lobe::Phong | Lobe::PhongBrdf => {
            let brdf = lobe == Lobe::PhongBrdf;
            // Clipped below t = sin α; above it the whole circle counts and d = 2πt(1 − cos α)
            // (0 for `phong`).
            let top = s.hi().clone().min(&one);
            push(layout(&Float::with_val(p, 0), &top, k), &|t| {
                phong_d(brdf, t, &s, &c, &omc)
            });
            if brdf && top < 1 {
                let two_pi = Interval::pi(p).mul_pow2(1);
                push(layout(&top, &one, k / 2), &|t| two_pi.mul(t).mul(&omc));
            }
        }
        Lobe::BlinnPhong | Lobe::BlinnPhongBrdf => {
            let brdf = lobe == Lobe::BlinnPhongBrdf;
            // The band u ∈ [√((1 − sin α)/2), √((1 + sin α)/2)] over the strip's angles; below it
            // both Φ vanish, above it the whole circle counts and d is explicit:
            // 8πu(1 − cos α), or 8π sin²α·u(3u² − 2).
            let lo_end = int(1, p)
                .sub(&Interval::point(s.hi().clone()))
                .mul_pow2(-1)
                .clamp(0, 1)
                .sqrt();
            let hi_end = int(1, p)
                .add(&Interval::point(s.hi().clone()))
                .mul_pow2(-1)
                .sqrt();
            let start = lo_end.lo().clone();
            let top = hi_end.hi().clone().min(&one);
            push(layout(&start, &top, k), &|u| {
                blinn_normal(brdf, u).sub(&blinn_band(brdf, u, &s, &c))
            });
            if top < 1 {
                let eight_pi = Interval::pi(p).mul_pow2(3);
                let s2 = s.mul(&s);
                push(layout(&top, &one, k / 2), &|u| {
                    if brdf {
                        eight_pi
                            .mul(&s2)
                            .mul(u)
                            .mul(&u.mul(u).mul(&int(3, p)).sub(&int(2, p)))
                    } else {
                        eight_pi.mul(u).mul(&omc)
                    }
                });
            }
        }
    }
    cells
}

/// G with ∫_cell weight = G(x₁) − G(x₀): x^(m+1)/(m+1) for ∫ xᵐ (m + 1 > 0 when x = 0), and
/// (x − x^(m+1)/(m+1))/m for ∫ (1 − xᵐ)/m, whose limit at m = 0 is x − x ln x (∫ −ln x).
fn antiderivative(x: &Float, m: &Interval, divided: bool) -> Interval {
    let p = m.prec();
    if x.is_zero() {
        return int(0, p);
    }
    let xi = Interval::point(x.clone());
    if divided && m.is_point() && m.lo().is_zero() {
        return xi.sub(&xi.mul(&xi.ln()));
    }
    let m1 = m.add(&int(1, p));
    let power = xi.pow(&m1).div(&m1);
    if divided {
        xi.sub(&power).div(m)
    } else {
        power
    }
}

/// Each cell's weight at exponent m, enclosed: differences of [`antiderivative`] at the cells'
/// ends, each shared end evaluated once (the cells are contiguous).
fn weights(cells: &[Cell], m: &Interval, divided: bool) -> Vec<Interval> {
    let mut out = Vec::with_capacity(cells.len());
    let mut prev: Option<(&Float, Interval)> = None;
    for c in cells {
        let g0 = match prev.take() {
            Some((x, g)) if *x == c.lo => g,
            _ => antiderivative(&c.lo, m, divided),
        };
        let g1 = antiderivative(&c.hi, m, divided);
        out.push(g1.sub(&g0));
        prev = Some((&c.hi, g1));
    }
    out
}

/// The enclosure of D over [n0, n1] (of D/n when `divided`), from the strip's cells.
fn bound(cells: &[Cell], n0: &Rational, n1: &Rational, divided: bool) -> Interval {
    let p = PREC;
    let (m0, m1) = (Interval::rational(n0, p), Interval::rational(n1, p));
    // The weight falls with n: small at n₁, large at n₀.
    let small = weights(cells, &m1, divided);
    let large = if n0 == n1 {
        small.clone()
    } else {
        weights(cells, &m0, divided)
    };
    let zero = Float::with_val(p, 0);
    let (mut lo, mut hi) = (int(0, p), int(0, p));
    for ((cell, w_small), w_large) in cells.iter().zip(&small).zip(&large) {
        // D = Σ ∫ xⁿ d, or D/n = Σ ∫ w·(−d): the integrand's factor g.
        let g = if divided {
            cell.d.neg()
        } else {
            cell.d.clone()
        };
        if !g.is_bounded() {
            return Interval::entire(p);
        }
        let pick = |end: &Float, up: bool| -> Interval {
            let e = Interval::point(end.clone());
            // A positive factor counts with the weight that makes it least (lower bound) or most
            // (upper bound); a negative one the other way round.
            let w = if (*end >= zero) != up {
                w_small
            } else {
                w_large
            };
            e.mul(w)
        };
        lo = lo.add(&Interval::point(pick(g.lo(), false).lo().clone()));
        hi = hi.add(&Interval::point(pick(g.hi(), true).hi().clone()));
    }
    Interval::from_ends(lo.lo().clone(), hi.hi().clone())
}

/// E(0) at n (the closed forms of docs/math.md): 2π/(n+1), 2π/(n+2),
/// 8π(1 − 2^(−(n+2)/2))/(n+2), 8π[2(1 − 2^(−(n+4)/2))/(n+4) − (1 − 2^(−(n+2)/2))/(n+2)].
fn normal_energy(lobe: Lobe, n: &Rational, p: u32) -> Interval {
    let nn = Interval::rational(n, p);
    let two_pi = Interval::pi(p).mul_pow2(1);
    // (1 − 2^(−e/2))/e = ∫ u^(e−1) over [1/√2, 1], which is ln 2/2 at e = 0 (n = −2, −4).
    let tail = |k: i64| {
        let e = nn.add(&int(k, p));
        if e.is_point() && e.lo().is_zero() {
            return Interval::ln2(p).mul_pow2(-1);
        }
        int(1, p).sub(&e.mul_pow2(-1).neg().exp2()).div(&e)
    };
    match lobe {
        Lobe::Phong => two_pi.div(&nn.add(&int(1, p))),
        Lobe::PhongBrdf => two_pi.div(&nn.add(&int(2, p))),
        Lobe::BlinnPhong => Interval::pi(p).mul_pow2(3).mul(&tail(2)),
        Lobe::BlinnPhongBrdf => Interval::pi(p)
            .mul_pow2(3)
            .mul(&tail(4).mul_pow2(1).sub(&tail(2))),
    }
}

/// Six digits of a float, rounded toward `round`.
fn digits(x: &Float, round: Round) -> String {
    x.to_string_radix_round(10, Some(6), round)
}

/// Whether the lobe is flat at n = 0 (its E(α) is the same for every α), so that boxes near
/// n = 0 bound D/n.
fn flat_at_zero(lobe: Lobe) -> bool {
    matches!(lobe, Lobe::BlinnPhong | Lobe::BlinnPhongBrdf)
}

/// A proved box of exponents: [n₀, n₁], whether it bounds D/n, and the enclosure.
type Proved = (Rational, Rational, bool, Interval);

/// Cover [a, b] in n for one strip: the boxes, or the first box that fails at the finest width.
fn cover(
    lobe: Lobe,
    data: &[Cell],
    a: &Rational,
    b: &Rational,
) -> Result<Vec<Proved>, (Rational, Rational)> {
    // Start from the dyadic pieces cut at 1, 2, 4, …, which keep D/n boxes below 2.
    let mut cuts = vec![a.clone()];
    let mut c = Rational::from(1);
    while c < *b {
        if c > *a {
            cuts.push(c.clone());
        }
        c *= 2;
    }
    cuts.push(b.clone());
    let mut todo: Vec<(Rational, Rational)> = if a == b {
        vec![(a.clone(), b.clone())]
    } else {
        cuts.windows(2)
            .rev()
            .map(|w| (w[0].clone(), w[1].clone()))
            .collect()
    };
    let mut done = Vec::new();
    while let Some((n0, n1)) = todo.pop() {
        let divided = flat_at_zero(lobe) && n0 >= 0 && n1 <= DIVIDED_UP_TO;
        let d = bound(data, &n0, &n1, divided);
        if *d.lo() > 0 {
            done.push((n0, n1, divided, d));
            continue;
        }
        let w = Rational::from(&n1 - &n0);
        let scale = n1.clone().abs().max(Rational::from(1));
        if w * 4096u32 <= scale || done.len() + todo.len() > MAX_BOXES {
            return Err((n0, n1));
        }
        let mid = Rational::from(&n0 + &n1) / 2u32;
        todo.push((mid.clone(), n1));
        todo.push((n0, mid));
    }
    Ok(done)
}

/// A point counterexample: D enclosed below 0 at (n, α) with `k` cells.
fn witness(lobe: Lobe, n: &Rational, alpha_deg: &Rational, k: u32) -> Option<Witness> {
    let data = strip_data(lobe, alpha_deg, alpha_deg, k);
    let d = bound(&data, n, n, false);
    if *d.hi() >= 0 {
        return None;
    }
    let e0 = normal_energy(lobe, n, PREC);
    let m = d.div(&e0);
    Some(Witness {
        n: n.to_string(),
        alpha_deg: alpha_deg.to_string(),
        margin: [digits(m.lo(), Round::Down), digits(m.hi(), Round::Up)],
    })
}

/// What one strip of angles gave.
#[derive(Default)]
struct Part {
    strips: Vec<Strip>,
    margins: Vec<BoxMargin>,
    undecided: Vec<[String; 4]>,
    witness: Option<Witness>,
    min_plain: Option<Float>,
    min_divided: Option<Float>,
    count: usize,
}

impl Part {
    /// This part followed by `next` (the next strip up in α).
    fn absorb(&mut self, next: Part) {
        let lower = |slot: &mut Option<Float>, m: Option<Float>| {
            if let Some(m) = m
                && slot.as_ref().is_none_or(|x| m < *x)
            {
                *slot = Some(m);
            }
        };
        self.strips.extend(next.strips);
        self.margins.extend(next.margins);
        self.undecided.extend(next.undecided);
        self.witness = self.witness.take().or(next.witness);
        lower(&mut self.min_plain, next.min_plain);
        lower(&mut self.min_divided, next.min_divided);
        self.count += next.count;
    }
}

/// The search over [a, b] × [lo, hi] (module docs); stops early when `stop` is set (another
/// strip found a counterexample) and sets it when it finds one.
fn search(
    lobe: Lobe,
    a: &Rational,
    b: &Rational,
    lo: &Rational,
    hi: &Rational,
    stop: &std::sync::atomic::AtomicBool,
    tick: &(dyn Fn(&Rational) + Sync),
) -> Part {
    use std::sync::atomic::Ordering;
    // Each strip with its cells when they were already computed (by the refinement below).
    let mut todo: Vec<(Rational, Rational, u32, Option<Vec<Cell>>)> =
        vec![(lo.clone(), hi.clone(), CELLS, None)];
    let mut part = Part::default();
    while let Some((a0, a1, k, known)) = todo.pop() {
        if stop.load(Ordering::Relaxed) {
            break;
        }
        let data = known.unwrap_or_else(|| strip_data(lobe, &a0, &a1, k));
        match cover(lobe, &data, a, b) {
            Ok(boxes) => {
                let mut out = Vec::new();
                for (n0, n1, divided, d) in boxes {
                    // The relative margin: D/E(0) ≥ D_lo/E(0)(n₀), E(0) falling with n.
                    let e0 = normal_energy(lobe, &n0, PREC);
                    let m = Float::with_val_round(PREC, d.lo() / e0.hi(), Round::Down).0;
                    let slot = if divided {
                        &mut part.min_divided
                    } else {
                        &mut part.min_plain
                    };
                    part.margins.push(BoxMargin {
                        n: (n0.to_f64(), n1.to_f64()),
                        alpha_deg: (a0.to_f64(), a1.to_f64()),
                        log10_margin: Float::with_val(64, m.log10_ref()).to_f64(),
                        divided,
                    });
                    if slot.as_ref().is_none_or(|x| m < *x) {
                        *slot = Some(m);
                    }
                    out.push(NBox {
                        n: [n0.to_string(), n1.to_string()],
                        divided,
                        d: [digits(d.lo(), Round::Down), digits(d.hi(), Round::Up)],
                    });
                }
                part.count += out.len();
                part.strips.push(Strip {
                    alpha_deg: [a0.to_string(), a1.to_string()],
                    cells: k,
                    boxes: out,
                });
                tick(&Rational::from(&a1 - &a0));
            }
            Err((n0, n1)) => {
                // Where the failing box's middle already has D < 0, that is the answer.
                let nm = Rational::from(&n0 + &n1) / 2u32;
                let am = Rational::from(&a0 + &a1) / 2u32;
                if let Some(w) = witness(lobe, &nm, &am, k) {
                    part.witness = Some(w);
                    stop.store(true, Ordering::Relaxed);
                    break;
                }
                // Refine what limits the failing box: its cells (twice as many) or its angles
                // (each half), whichever lifts its lower bound more.
                let divided = flat_at_zero(lobe) && n0 >= 0 && n1 <= DIVIDED_UP_TO;
                let at = |cells: &[Cell]| bound(cells, &n0, &n1, divided).lo().clone();
                let mid = Rational::from(&a0 + &a1) / 2u32;
                let can_split = Rational::from(&a1 - &a0) * Rational::from(1u32 << 20) > 1u32;
                let halves = can_split.then(|| {
                    (
                        strip_data(lobe, &a0, &mid, k),
                        strip_data(lobe, &mid, &a1, k),
                    )
                });
                let doubled = (k < MAX_CELLS).then(|| strip_data(lobe, &a0, &a1, k * 2));
                let by_width = halves.as_ref().map(|(l, r)| at(l).min(&at(r)));
                let by_cells = doubled.as_deref().map(at);
                let more_cells = match (by_width, by_cells) {
                    (Some(w), Some(c)) => c > w,
                    (None, c) => c.is_some(),
                    (Some(_), None) => false,
                };
                if more_cells {
                    todo.push((a0, a1, k * 2, doubled));
                } else if let Some((left, right)) = halves {
                    todo.push((mid.clone(), a1, k, Some(right)));
                    todo.push((a0, mid, k, Some(left)));
                } else {
                    part.undecided.push([
                        a0.to_string(),
                        a1.to_string(),
                        n0.to_string(),
                        n1.to_string(),
                    ]);
                }
            }
        }
    }
    part
}

/// Prove E(α) < E(0) (≤ at n = 0 where the lobe is flat) for every n ∈ [a, b] and
/// α ∈ [δ, 90°] (degrees, exact), or find a point where E(α) > E(0). `progress` gets the fraction
/// of the angles covered.
///
/// ```
/// use brdfnorm::albedo::branch_and_bound::{Verdict, prove};
/// use brdfnorm::lobe::Lobe;
/// use rug::Rational;
/// // The Phong lobe on n ∈ [0, 8] for α ∈ [10°, 90°]: every box proved.
/// let o = prove(Lobe::Phong, &Rational::from(0), &Rational::from(8), &Rational::from(10), &|_| ());
/// assert_eq!(o.verdict, Verdict::Proved);
/// // Modified Phong at n = −1/2 gains energy off the normal (Theorem 3): refuted.
/// let h = Rational::from((-1, 2));
/// let o = prove(Lobe::PhongBrdf, &h, &h, &Rational::from(5), &|_| ());
/// assert_eq!(o.verdict, Verdict::Refuted);
/// ```
pub fn prove(
    lobe: Lobe,
    a: &Rational,
    b: &Rational,
    delta_deg: &Rational,
    progress: &(dyn Fn(f64) + Sync),
) -> Outcome {
    use rayon::prelude::*;
    let ninety = Rational::from(90);
    let span = Rational::from(&ninety - delta_deg).to_f64();
    // Strips cut at δ·(5/4)^j: the small angles, where margins are thinnest, get the most, and
    // both cores a share.
    let mut cuts = vec![delta_deg.clone()];
    while let Some(last) = cuts.last().filter(|x| **x < ninety) {
        let next = last.clone() * Rational::from((5, 4));
        // The last strip ends at 90° rather than leave a sliver.
        let near_end = Rational::from(&next * 5u32) > Rational::from(&ninety * 4u32);
        cuts.push(if near_end { ninety.clone() } else { next });
    }
    let covered = std::sync::Mutex::new(0f64);
    let tick = |w: &Rational| {
        if let Ok(mut c) = covered.lock() {
            *c += w.to_f64();
            progress(*c / span);
        }
    };
    let stop = std::sync::atomic::AtomicBool::new(false);
    let parts: Vec<Part> = cuts
        .windows(2)
        .collect::<Vec<_>>()
        .par_iter()
        .map(|w| search(lobe, a, b, &w[0], &w[1], &stop, &tick))
        .collect();
    let mut all = Part::default();
    for part in parts {
        all.absorb(part);
    }
    let Part {
        strips,
        margins,
        undecided,
        witness: witness_found,
        min_plain,
        min_divided,
        count,
    } = all;
    let verdict = if witness_found.is_some() {
        Verdict::Refuted
    } else if undecided.is_empty() {
        Verdict::Proved
    } else {
        Verdict::Undecided
    };
    Outcome {
        verdict,
        strips: strips.len(),
        margins,
        certificate: Certificate {
            format: super::box_check::FORMAT.into(),
            version: super::box_check::VERSION,
            lobe: lobe.name().into(),
            n: [a.to_string(), b.to_string()],
            alpha_deg: [delta_deg.to_string(), ninety.to_string()],
            strips,
        },
        boxes: count,
        min_margin: min_plain.map(|x| digits(&x, Round::Down)),
        min_margin_per_n: min_divided.map(|x| digits(&x, Round::Down)),
        witness: witness_found,
        undecided,
    }
}
