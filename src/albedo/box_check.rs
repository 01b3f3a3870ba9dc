//! The checker of [`super::branch_and_bound`]'s certificates: it re-verifies every box with its
//! own enclosure of the integrand and its own arithmetic of the weights, sharing with the prover
//! only the interval type and the definition of the cells (docs/math.md, § Where does the energy
//! peak?, "The interval route").
//!
//! A certificate claims, for a lobe, that E(α) < E(0) for every n ∈ [a, b] and α ∈ [δ, 90°]
//! (E(α) = E(0) at n = 0 for the Blinn–Phong lobes, which are flat there). It lists strips of
//! angles, each with its number of cells k and boxes of exponents, each box with the prover's
//! enclosure of D = E(0) − E(α) (or of D/n, `divided`) over the box. The checker accepts when:
//!
//! - the strips tile [δ, 90°] and each strip's boxes tile [a, b], ends matching exactly;
//! - on each box its own lower bound of D (or D/n) is > 0;
//! - and the prover's enclosure meets its own (a narrowed or moved enclosure that excludes the
//!   values the box takes is a false claim).
//!
//! Its formulas differ from the prover's where they can: the clipped azimuth is written through
//! its complement ψ = π − φ₀ (Blinn–Phong) and χ₀ = arccos(−r) (Phong), sin and cos come from the
//! interval library's quarter-turn enclosure, and the half-space test at u₀ = 1/√2 compares 2u²
//! with 1 exactly.

use rug::Float;
use rug::Rational;
use rug::float::Round;
use serde::{Deserialize, Serialize};

use crate::lobe::Lobe;
use crate::numeric::Interval;

/// The certificate's `format`.
pub const FORMAT: &str = "brdfnorm-peak-boxes";
/// The certificate's `version`.
pub const VERSION: u32 = 1;

/// The checker's precision.
const PREC: u32 = 128;

/// The most cells a strip may ask for.
const MAX_CELLS: u32 = 1 << 14;

/// A certificate: the boxes that prove E(α) < E(0) for a lobe on [a, b] × [δ, 90°].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Certificate {
    /// [`FORMAT`].
    pub format: String,
    /// [`VERSION`].
    pub version: u32,
    /// The lobe's name.
    pub lobe: String,
    /// The exponents [a, b], exact.
    pub n: [String; 2],
    /// The angles [δ, 90], degrees, exact.
    pub alpha_deg: [String; 2],
    /// The strips of angles, in order.
    pub strips: Vec<Strip>,
}

/// A strip of angles and its boxes of exponents.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Strip {
    /// [α₀, α₁], degrees, exact.
    pub alpha_deg: [String; 2],
    /// Cells in the clipped part (half as many above it).
    pub cells: u32,
    /// The boxes, in order of n.
    pub boxes: Vec<NBox>,
}

/// One box of exponents.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NBox {
    /// [n₀, n₁], exact.
    pub n: [String; 2],
    /// Whether the enclosure is of D/n rather than D.
    pub divided: bool,
    /// The prover's enclosure, decimal, rounded outward.
    pub d: [String; 2],
}

/// Why a certificate is rejected.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CheckError {
    /// Not a certificate of this format.
    #[error("not a brdfnorm peak-box certificate (format '{format}', version {version})")]
    Format {
        /// As read.
        format: String,
        /// As read.
        version: u32,
    },
    /// A field that does not parse.
    #[error("'{value}' is not {what}")]
    Field {
        /// The value.
        value: String,
        /// What it should be.
        what: &'static str,
    },
    /// The strips or boxes do not tile the range.
    #[error("the boxes do not cover the range: {0}")]
    Covering(String),
    /// A box that fails.
    #[error("strip {strip} (α ∈ {alpha}), box {index} (n ∈ {n}): {reason}")]
    Box {
        /// The strip's index.
        strip: usize,
        /// Its angles, "[α₀°, α₁°]".
        alpha: String,
        /// The box's index in the strip.
        index: usize,
        /// Its exponents, "[n₀, n₁]".
        n: String,
        /// What failed.
        reason: String,
    },
}

/// What the checker verified.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Checked {
    /// The lobe.
    pub lobe: Lobe,
    /// Strips and boxes verified.
    pub strips: usize,
    /// Boxes verified.
    pub boxes: usize,
}

fn rational(v: &str, what: &'static str) -> Result<Rational, CheckError> {
    v.parse::<Rational>().map_err(|_| CheckError::Field {
        value: v.into(),
        what,
    })
}

fn float(v: &str, round: Round) -> Result<Float, CheckError> {
    Float::parse(v)
        .map(|f| Float::with_val_round(PREC, f, round).0)
        .map_err(|_| CheckError::Field {
            value: v.into(),
            what: "a decimal number",
        })
}

fn num(v: i64) -> Interval {
    Interval::point(Float::with_val(PREC, v))
}

/// The cells of a strip: x_j = hi − (hi − lo)(1 − j/k)³ (the certificate format's layout).
fn cells(lo: &Float, hi: &Float, k: u32) -> Vec<Interval> {
    let mut pts = vec![lo.clone()];
    for j in 1..k {
        let r = Float::with_val(PREC, k - j) / k;
        let cube = Float::with_val(PREC, Float::with_val(PREC, &r * &r) * &r);
        let x = Float::with_val(PREC, hi - Float::with_val(PREC, hi - lo) * cube);
        pts.push(x);
    }
    pts.push(hi.clone());
    pts.windows(2)
        .map(|w| Interval::from_ends(w[0].clone(), w[1].clone()))
        .collect()
}

/// sin α, cos α and 1 − cos α = 2 sin²(α/2) over [α₀, α₁] degrees, from the quarter-turn
/// enclosures at the ends.
fn angles(a0: &Rational, a1: &Rational) -> (Interval, Interval, Interval) {
    let rad = |d: &Rational| {
        Interval::rational(d, PREC)
            .mul(&Interval::pi(PREC))
            .div(&num(180))
    };
    let (r0, r1) = (rad(a0), rad(a1));
    let (s0, c0) = r0.sin_cos_quarter();
    let (h0, _) = r0.mul_pow2(-1).sin_cos_quarter();
    let (h1, _) = r1.mul_pow2(-1).sin_cos_quarter();
    let (s1, c1) = if *a1 < 90 {
        r1.sin_cos_quarter()
    } else {
        (num(1), num(0))
    };
    let s = Interval::from_ends(s0.lo().clone(), s1.hi().clone()).clamp(0, 1);
    let c = Interval::from_ends(c1.lo().clone(), c0.hi().clone()).clamp(0, 1);
    let h = Interval::from_ends(h0.lo().clone(), h1.hi().clone());
    (s, c, h.mul(&h).mul_pow2(1))
}

/// d = Φ₀ − Φ_α on each cell of the strip, with the cell.
fn integrand(lobe: Lobe, a0: &Rational, a1: &Rational, k: u32) -> Vec<(Interval, Interval)> {
    let (s, c, omc) = angles(a0, a1);
    let one = Float::with_val(PREC, 1);
    let pi = Interval::pi(PREC);
    let mut out = Vec::new();
    match lobe {
        Lobe::Phong | Lobe::PhongBrdf => {
            let top = if *s.hi() < 1 {
                s.hi().clone()
            } else {
                one.clone()
            };
            for t in cells(&Float::with_val(PREC, 0), &top, k) {
                // The horizon keeps |χ| ≤ χ₀ = arccos(−r), r = cot α·t/√(1 − t²) cut to [0, 1].
                let root = num(1).sub(&t.mul(&t)).clamp(0, 1).sqrt();
                let r = t.mul(&c).div(&root.mul(&s)).clamp(0, 1);
                // π − χ₀ ∈ [0, π/2], the azimuths lost below the horizon.
                let lost = pi.sub(&r.neg().acos()).clamp(0, 2);
                let d = if lobe == Lobe::Phong {
                    lost.mul_pow2(1)
                } else {
                    // Φ₀ − Φ_α = 2πt − 2χ₀·t·cos α − 2 sin α·√(1 − t²)·sin χ₀, with the first
                    // two terms grouped as 2πt(1 − cos α) + 2(π − χ₀)·t·cos α so that nothing
                    // cancels.
                    let sin_chi = num(1).sub(&r.mul(&r)).clamp(0, 1).sqrt();
                    pi.mul(&t)
                        .mul(&omc)
                        .add(&lost.mul(&t).mul(&c))
                        .mul_pow2(1)
                        .sub(&s.mul(&root).mul(&sin_chi).mul_pow2(1))
                };
                out.push((t, d));
            }
            if lobe == Lobe::PhongBrdf && top < 1 {
                for t in cells(&top, &one, k / 2) {
                    let d = pi.mul_pow2(1).mul(&omc).mul(&t);
                    out.push((t, d));
                }
            }
        }
        Lobe::BlinnPhong | Lobe::BlinnPhongBrdf => {
            let brdf = lobe == Lobe::BlinnPhongBrdf;
            let sh = Interval::point(s.hi().clone());
            let start = num(1).sub(&sh).clamp(0, 1).mul_pow2(-1).sqrt().lo().clone();
            let end = num(1).add(&sh).mul_pow2(-1).sqrt().hi().clone();
            let top = if end < 1 { end } else { one.clone() };
            for u in cells(&start, &top, k) {
                let u2 = u.mul(&u);
                let a = s.mul(&num(1).sub(&u2).clamp(0, 1).sqrt());
                let b = c.mul(&u);
                // ψ = π − φ₀ = arccos(−κ) is the part of the azimuth circle below the horizon.
                let kappa = c
                    .mul(&num(1).sub(&u2.mul_pow2(1)))
                    .div(&a.mul(&u).mul_pow2(1))
                    .clamp(-1, 1);
                let psi = kappa.neg().acos();
                let sin_psi = num(1).sub(&kappa.mul(&kappa)).clamp(0, 1).sqrt();
                let kept = pi.sub(&psi);
                let q1 = b.mul(&kept).add(&a.mul(&sin_psi)).mul_pow2(1);
                // Above u₀ (2u² ≥ 1) the normal lobe counts the whole circle.
                let twice_sq = |x: &Float| Float::with_val(2 * PREC, x * x) * 2u32;
                let side = if twice_sq(u.lo()) >= 1 {
                    num(1)
                } else if twice_sq(u.hi()) <= 1 {
                    num(0)
                } else {
                    Interval::from_ends(Float::with_val(PREC, 0), one.clone())
                };
                let d = if brdf {
                    let q2 = a
                        .mul(&a)
                        .mul(&kept.sub(&sin_psi.mul(&kappa.neg())))
                        .add(&a.mul(&b).mul(&sin_psi).mul_pow2(2))
                        .add(&b.mul(&b).mul(&kept).mul_pow2(1));
                    let b_alpha = u.mul(&q2).mul_pow2(1).sub(&c.mul(&q1)).mul_pow2(2);
                    let b_zero = pi.mul_pow2(3).mul(&u).mul(&u2.mul_pow2(1).sub(&num(1)));
                    side.mul(&b_zero).sub(&b_alpha)
                } else {
                    side.mul(&pi.mul_pow2(3).mul(&u)).sub(&q1.mul_pow2(2))
                };
                out.push((u, d));
            }
            if top < 1 {
                for u in cells(&top, &one, k / 2) {
                    let d = if brdf {
                        let cubic = u.mul(&u).mul(&num(3)).sub(&num(2));
                        pi.mul_pow2(3).mul(&s).mul(&s).mul(&u).mul(&cubic)
                    } else {
                        pi.mul_pow2(3).mul(&omc).mul(&u)
                    };
                    out.push((u, d));
                }
            }
        }
    }
    out
}

/// ∫_cell xᵐ (`divided`: ∫_cell (1 − xᵐ)/m, −x ln x + x at m = 0).
fn weight(x: &Interval, m: &Rational, divided: bool) -> Interval {
    let (lo, hi) = (
        Interval::point(x.lo().clone()),
        Interval::point(x.hi().clone()),
    );
    if divided && *m == 0 {
        let f = |y: &Interval| {
            if y.lo().is_zero() {
                num(0)
            } else {
                y.sub(&y.mul(&y.ln()))
            }
        };
        return f(&hi).sub(&f(&lo));
    }
    let e = Interval::rational(&Rational::from(m + 1u32), PREC);
    let p = |y: &Interval| {
        if y.lo().is_zero() {
            num(0)
        } else {
            y.pow(&e).div(&e)
        }
    };
    let w = p(&hi).sub(&p(&lo));
    if divided {
        hi.sub(&lo).sub(&w).div(&Interval::rational(m, PREC))
    } else {
        w
    }
}

/// D (or D/n) over the box from the cells: each cell's factor with the weight at the end of
/// the box that makes its contribution least (for the lower bound) or most (upper).
/// `at_n0` and `at_n1` are the cells' weights at n₀ and n₁.
fn enclose(
    cells: &[(Interval, Interval)],
    at_n0: &[Interval],
    at_n1: &[Interval],
    divided: bool,
) -> Interval {
    let mut lo = Float::with_val(PREC, 0);
    let mut hi = Float::with_val(PREC, 0);
    for (((_, d), at0), at1) in cells.iter().zip(at_n0).zip(at_n1) {
        let g = if divided { d.neg() } else { d.clone() };
        if !g.is_bounded() {
            return Interval::entire(PREC);
        }
        let low = if *g.lo() >= 0 { &at1 } else { &at0 };
        let high = if *g.hi() >= 0 { &at0 } else { &at1 };
        let l = Interval::point(g.lo().clone()).mul(low);
        let h = Interval::point(g.hi().clone()).mul(high);
        lo = Float::with_val_round(PREC, &lo + l.lo(), Round::Down).0;
        hi = Float::with_val_round(PREC, &hi + h.hi(), Round::Up).0;
    }
    Interval::from_ends(lo, hi)
}

/// Re-verify a certificate (module docs).
///
/// # Errors
/// The first thing that fails: the format, a field, the covering, or a box, with its indices.
///
/// ```
/// use brdfnorm::albedo::{box_check::check, branch_and_bound::prove};
/// use brdfnorm::lobe::Lobe;
/// use rug::Rational;
/// let o = prove(Lobe::Phong, &Rational::from(0), &Rational::from(4), &Rational::from(20), &|_| ());
/// assert!(check(&o.certificate).is_ok());
/// let mut bad = o.certificate.clone();
/// bad.strips.pop();
/// assert!(check(&bad).is_err());
/// ```
pub fn check(cert: &Certificate) -> Result<Checked, CheckError> {
    if cert.format != FORMAT || cert.version != VERSION {
        return Err(CheckError::Format {
            format: cert.format.clone(),
            version: cert.version,
        });
    }
    let lobe: Lobe = cert.lobe.parse().map_err(|_| CheckError::Field {
        value: cert.lobe.clone(),
        what: "a lobe",
    })?;
    let a = rational(&cert.n[0], "an exponent")?;
    let b = rational(&cert.n[1], "an exponent")?;
    let delta = rational(&cert.alpha_deg[0], "an angle in degrees")?;
    let top = rational(&cert.alpha_deg[1], "an angle in degrees")?;
    let flat = matches!(lobe, Lobe::BlinnPhong | Lobe::BlinnPhongBrdf);
    if a > b || delta <= 0 || top != 90 {
        return Err(CheckError::Covering(format!(
            "the range must have a ≤ b and 0° < δ, up to 90°, not n ∈ [{a}, {b}], α ∈ [{delta}°, {top}°]"
        )));
    }
    let mut at = delta.clone();
    let mut boxes = 0;
    for (i, strip) in cert.strips.iter().enumerate() {
        let a0 = rational(&strip.alpha_deg[0], "an angle in degrees")?;
        let a1 = rational(&strip.alpha_deg[1], "an angle in degrees")?;
        if a0 != at || a1 <= a0 || a1 > 90 {
            return Err(CheckError::Covering(format!(
                "strip {i} is [{a0}°, {a1}°], but the strips so far end at {at}°"
            )));
        }
        if strip.cells == 0 || strip.cells > MAX_CELLS {
            return Err(CheckError::Field {
                value: strip.cells.to_string(),
                what: "a number of cells from 1 to 16384",
            });
        }
        at = a1.clone();
        let cells = integrand(lobe, &a0, &a1, strip.cells);
        let mut n_at = a.clone();
        let mut last: Option<(Rational, bool, Vec<Interval>)> = None;
        for (j, nb) in strip.boxes.iter().enumerate() {
            let n0 = rational(&nb.n[0], "an exponent")?;
            let n1 = rational(&nb.n[1], "an exponent")?;
            let fail = |reason: String| CheckError::Box {
                strip: i,
                alpha: format!("[{a0}°, {a1}°]"),
                index: j,
                n: format!("[{n0}, {n1}]"),
                reason,
            };
            if n0 != n_at || n1 < n0 || (n1 == n0 && a != b) || n1 > b {
                return Err(CheckError::Covering(format!(
                    "in strip {i} box {j} is n ∈ [{n0}, {n1}], but the boxes so far end at {n_at}"
                )));
            }
            if nb.divided && !(flat && n0 >= 0) {
                return Err(fail(
                    "D/n is only a bound for the Blinn–Phong lobes at n ≥ 0, flat at n = 0".into(),
                ));
            }
            if !nb.divided && n0 <= -1 && matches!(lobe, Lobe::Phong | Lobe::PhongBrdf) {
                return Err(fail("tⁿ is not integrable at 0 for n ≤ −1".into()));
            }
            // A box's n₀ is the last box's n₁: its weights are computed once.
            let at = |m: &Rational| -> Vec<Interval> {
                cells
                    .iter()
                    .map(|(x, _)| weight(x, m, nb.divided))
                    .collect()
            };
            let at0 = match last.take() {
                Some((m, dv, w)) if m == n0 && dv == nb.divided => w,
                _ => at(&n0),
            };
            let at1 = if n1 == n0 { at0.clone() } else { at(&n1) };
            let own = enclose(&cells, &at0, &at1, nb.divided);
            last = Some((n1.clone(), nb.divided, at1));
            if *own.lo() <= 0 {
                return Err(fail(format!(
                    "the checker's lower bound of {} is {}, not > 0",
                    if nb.divided { "D/n" } else { "D" },
                    own.lo().to_string_radix(10, Some(6))
                )));
            }
            let (lo, hi) = (float(&nb.d[0], Round::Down)?, float(&nb.d[1], Round::Up)?);
            if lo > *own.hi() || hi < *own.lo() {
                return Err(fail(format!(
                    "the stated enclosure [{}, {}] misses the checker's [{}, {}]",
                    nb.d[0],
                    nb.d[1],
                    own.lo().to_string_radix(10, Some(6)),
                    own.hi().to_string_radix(10, Some(6))
                )));
            }
            n_at = n1;
            boxes += 1;
        }
        if n_at != b || strip.boxes.is_empty() {
            return Err(CheckError::Covering(format!(
                "the boxes of strip {i} end at n = {n_at}, not {b}"
            )));
        }
    }
    if at != 90 {
        return Err(CheckError::Covering(format!(
            "the strips end at {at}°, not 90°"
        )));
    }
    Ok(Checked {
        lobe,
        strips: cert.strips.len(),
        boxes,
    })
}
