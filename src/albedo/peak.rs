//! Where does the energy peak? For each lobe and range of exponents, what is known of the source
//! note's assumption E(α) ≤ E(0) for every light angle α ∈ [0, π/2) (docs/math.md, § Where does
//! the energy peak?), with the evidence computed on enclosures:
//!
//! - `phong`, n > −1: proved by inclusion — the lune the lobe is integrated over lies in the cap
//!   {R·V ≥ 0}, whose integral is E(0);
//! - `phong-brdf`, n ≥ 0: proved, E non-increasing, by two-point rearrangement (Baernstein and
//!   Taylor 1976); the evidence is E on a 5° grid at the range's ends and middle, each enclosure
//!   (from both computations) at most the one before;
//! - `phong-brdf`, −1 < n < 0: refuted — E(α) > E(0) for 0 < α < α*(n); the evidence is a
//!   certified counterexample, E(α*/2)/E(0) enclosed above 1;
//! - `phong-brdf`, −2 < n ≤ −1: refuted — E(α) = ∞ for every α > 0;
//! - `blinn-phong`: proved for n ≥ 0 (flat at n = 0) and refuted for n < 0, by a single
//!   crossing in u = N·H: E(α) − E(0) = ∫ (uⁿ − u₀ⁿ)·D(u) du with D ≥ 0 below u₀ = 1/√2 and
//!   ≤ 0 above; the evidence is, where refuted, a certified counterexample from the interval
//!   route ([`super::branch_and_bound`]), and where proved E(30°)/E(0) in the middle of the
//!   range by both computations, enclosed (n exact, 30° in a ball, the band's bound proven);
//! - `blinn-phong-brdf`: proved for n ≥ 0 (flat at n = 0) and refuted for n < 0, by dominance:
//!   the mass M_α(t) of N·V dω above N·H = t is at most M₀(t) for every t (the bathtub principle
//!   with Theorem 5's bound), and E(α) − E(0) = n∫ s^(n−1)(M_α − M₀) ds; the evidence is the same
//!   enclosure as for `blinn-phong`.
//!
//! Where E(0) itself is infinite (`phong` at n ≤ −1, `phong-brdf` at n ≤ −2) there is nothing to
//! normalize, and the range is reported as such.

use rug::float::Constant;
use rug::ops::Pow;
use rug::{Float, Rational};
use serde::Serialize;

use super::{Result, at_exponent, both, radians_ball, single};

use crate::lobe::Lobe;
use crate::numeric::{Ball, Interval};

/// Bits of the evidence's enclosures (at least).
const PREC: u32 = 128;

/// The most bits a counterexample is computed at.
const MAX_BITS: u32 = 8192;

/// What is known on a range.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Status {
    /// E(α) ≤ E(0) for every α and every n of the range, proved.
    Proved,
    /// The assumption fails at every n of the range, proved.
    Refuted,
    /// E(0) = ∞: the lobe cannot be normalized at all.
    Undefined,
}

/// How it is known.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Route {
    /// The lune lies in R's cap, whose integral is E(0) (Theorem 1).
    Inclusion,
    /// Two-point rearrangement of two non-decreasing functions of the cosine (Theorem 2).
    Rearrangement,
    /// Mallett and Yuksel's form bounded below near α = 0 (Theorem 3).
    SmallAngleGain,
    /// The lobe is not integrable across the arc R·V = 0 above the horizon (Theorem 4).
    Divergence,
    /// E(α) − E(0) = ∫ (uⁿ − u₀ⁿ)·D(u) du over u = N·H, D changing sign once at u₀ (Theorem 5).
    SingleCrossing,
    /// The mass of N·V dω above each N·H = t is largest at α = 0, by the bathtub principle; E is
    /// its integral against n·t^(n−1) (Theorem 6).
    Dominance,
    /// No proof known.
    None,
}

/// What was computed for a range.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum Evidence {
    /// E every `step_deg` from 0° to 85° at each exponent of `ns`, enclosed by both
    /// computations: whether each enclosure lies at or below the one before.
    NonIncreasing {
        /// The exponents, exact.
        ns: Vec<String>,
        /// The angle step, degrees.
        step_deg: u32,
        /// Whether every step was seen not to rise.
        holds: bool,
    },
    /// E(α)/E(0) at one exponent and angle, enclosed; a certificate when its lower end is above
    /// 1 and `certified`.
    Ratio {
        /// The exponent, exact.
        n: String,
        /// The angle, degrees, 4 digits.
        alpha_deg: String,
        /// α*(n) of Theorem 3, degrees, 4 digits, when the angle was chosen from it.
        alpha_star_deg: Option<String>,
        /// The enclosure's ends, 12 digits rounded outward.
        lo: String,
        /// Upper end.
        hi: String,
        /// The precision of the enclosure.
        bits: u32,
        /// Whether the enclosure lies above 1 (`true`), below (`false`), or neither (`null`).
        above_one: Option<bool>,
        /// The lower end of E(α)/E(0) − 1, 6 digits rounded down: the gain, when it is too small
        /// for `lo` to show.
        excess_lo: String,
        /// Whether the second, independent computation took part.
        cross_checked: bool,
    },
    /// A certified counterexample from the interval route (docs/math.md, § The interval
    /// route): E(0) − E(α) enclosed below 0 on cells of N·H at one exponent and angle.
    Witness {
        /// The exponent, exact.
        n: String,
        /// The angle, degrees, exact.
        alpha_deg: String,
        /// The enclosure of (E(0) − E(α))/E(0), 6 digits rounded outward: below 0.
        margin: [String; 2],
    },
    /// E(α) = ∞ for α > 0, by the argument of the theorem.
    Infinite,
    /// Theorem 3's gain at α*/2 is below 2^(−8192)·E(0) (n just below 0): not computed.
    TooFine {
        /// The exponent, exact.
        n: String,
        /// α*(n), degrees, 4 digits.
        alpha_star_deg: String,
        /// The bits it would take.
        bits: u32,
    },
    /// Nothing to compute: the argument is exact (an inclusion of domains, or E(0) = ∞).
    Exact,
}

/// One range of exponents and what is known there.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Finding {
    /// The lobe.
    pub lobe: Lobe,
    /// The range's lower end, exact, and whether it is excluded.
    pub lo: String,
    /// Whether `lo` is excluded.
    pub lo_open: bool,
    /// The upper end.
    pub hi: String,
    /// Whether `hi` is excluded.
    pub hi_open: bool,
    /// What is known.
    pub status: Status,
    /// How.
    pub route: Route,
    /// What was computed.
    pub evidence: Evidence,
}

/// A range of n: (lo, lo excluded, hi, hi excluded); `None` for an unbounded end.
type Piece = (Option<Rational>, bool, Option<Rational>, bool);

/// The pieces of the lobe's exponents on which one statement holds, lowest first.
fn pieces(lobe: Lobe) -> Vec<(Piece, Status, Route)> {
    let r = |v: i64| Some(Rational::from(v));
    match lobe {
        Lobe::Phong => vec![
            ((None, false, r(-1), false), Status::Undefined, Route::None),
            ((r(-1), true, None, false), Status::Proved, Route::Inclusion),
        ],
        Lobe::PhongBrdf => vec![
            ((None, false, r(-2), false), Status::Undefined, Route::None),
            (
                (r(-2), true, r(-1), false),
                Status::Refuted,
                Route::Divergence,
            ),
            (
                (r(-1), true, r(0), true),
                Status::Refuted,
                Route::SmallAngleGain,
            ),
            (
                (r(0), false, None, false),
                Status::Proved,
                Route::Rearrangement,
            ),
        ],
        Lobe::BlinnPhong => vec![
            (
                (None, false, r(0), true),
                Status::Refuted,
                Route::SingleCrossing,
            ),
            (
                (r(0), false, None, false),
                Status::Proved,
                Route::SingleCrossing,
            ),
        ],
        Lobe::BlinnPhongBrdf => vec![
            ((None, false, r(0), true), Status::Refuted, Route::Dominance),
            ((r(0), false, None, false), Status::Proved, Route::Dominance),
        ],
    }
}

/// The piece cut to [a, b], if they meet.
fn clip(p: &Piece, a: &Rational, b: &Rational) -> Option<(Rational, bool, Rational, bool)> {
    let (lo, lo_open) = match &p.0 {
        Some(l) if l >= a => (l.clone(), p.1),
        _ => (a.clone(), false),
    };
    let (hi, hi_open) = match &p.2 {
        Some(h) if h <= b => (h.clone(), p.3),
        _ => (b.clone(), false),
    };
    (lo < hi || (lo == hi && !lo_open && !hi_open)).then_some((lo, lo_open, hi, hi_open))
}

/// α*(n) = [π(n+2)/(K·(2/π)^(n+2))]^(1/n), K = √π·Γ(n/2 + ½)/Γ(n/2 + 1): for −1 < n < 0 and
/// 0 < α < α*, `phong-brdf`'s E(α) exceeds E(0) (docs/math.md, Theorem 3).
///
/// ```
/// use brdfnorm::albedo::peak::alpha_star;
/// use rug::Float;
/// let a = alpha_star(&Float::with_val(64, -0.5)).to_f64().to_degrees();
/// assert!((a - 18.3).abs() < 0.05, "{a}");
/// ```
pub fn alpha_star(n: &Float) -> Float {
    let p = n.prec();
    let pi = Float::with_val(p, Constant::Pi);
    let k = k_of(n);
    let n2 = Float::with_val(p, n + 2u32);
    let two_over_pi = Float::with_val(p, Float::with_val(p, 2u32) / &pi);
    let c = Float::with_val(p, &pi * &n2) / (k * Float::with_val(p, two_over_pi.pow(&n2)));
    Float::with_val(p, c.pow(Float::with_val(p, n.recip_ref())))
}

/// An angle in degrees, 4 significant digits (α* can be 10⁻⁶⁰⁰°).
fn degrees(a: &Float) -> String {
    let d = Float::with_val(a.prec(), a * 180u32) / Float::with_val(a.prec(), Constant::Pi);
    d.to_string_radix(10, Some(4))
}

/// K = √π·Γ(n/2 + ½)/Γ(n/2 + 1) of Theorem 3, at n's precision.
fn k_of(n: &Float) -> Float {
    let p = n.prec();
    let h = Float::with_val(p, n / 2u32);
    Float::with_val(p, Float::with_val(p, &h + 0.5).gamma()) / Float::with_val(p, &h + 1u32).gamma()
        * Float::with_val(p, Float::with_val(p, Constant::Pi).sqrt())
}

/// 12 significant digits of an end, rounded outward, written positionally (0.866…, 1.02…).
fn end(x: &Float, up: bool) -> String {
    use rug::float::Round;
    let (neg, digits, exp) =
        x.to_sign_string_exp_round(10, Some(12), if up { Round::Up } else { Round::Down });
    let digits = digits.trim_end_matches('0');
    let exp = exp.unwrap_or(0);
    let body = match usize::try_from(exp) {
        Ok(e) if e >= digits.len() => format!("{digits}{}", "0".repeat(e - digits.len())),
        Ok(0) => format!("0.{digits}"),
        Ok(e) => format!("{}.{}", &digits[..e], &digits[e..]),
        Err(_) => format!("0.{}{digits}", "0".repeat(exp.unsigned_abs() as usize)),
    };
    format!("{}{body}", if neg { "-" } else { "" })
}

/// E(α)/E(0) at n, enclosed at `prec` bits by both computations, or by the default one alone
/// above 512 bits or when the second does not converge (its quadrature cannot take the tⁿ
/// singularity of n ≤ −0.65).
fn ratio(
    lobe: Lobe,
    n: &Rational,
    alpha: &dyn Fn(u32) -> Ball,
    star: Option<String>,
    prec: u32,
) -> Result<Evidence> {
    let (a, zero) = (alpha(prec), Ball::exact(Float::with_val(prec, 0)));
    // n exactly (a rational such as 1/3 by the hull at its two roundings), α in its ball.
    let energy = |x: &Ball, cross: bool| {
        at_exponent(n, prec, |nf| {
            if cross {
                both(lobe, nf, x)
            } else {
                single(lobe, nf, x)
            }
        })
    };
    let pair =
        |cross: bool| -> Result<Interval> { Ok(energy(&a, cross)?.div(&energy(&zero, cross)?)) };
    let crossed = (prec <= 512).then(|| pair(true));
    let (q, cross) = match crossed {
        Some(Ok(q)) => (q, true),
        _ => (pair(false)?, false),
    };
    let above_one = if *q.lo() > 1 {
        Some(true)
    } else if *q.hi() < 1 {
        Some(false)
    } else {
        None
    };
    let excess = Float::with_val(prec, q.lo() - 1u32);
    Ok(Evidence::Ratio {
        n: n.to_string(),
        alpha_deg: degrees(a.mid_ref()),
        alpha_star_deg: star,
        lo: end(q.lo(), false),
        hi: end(q.hi(), true),
        bits: prec,
        above_one,
        excess_lo: excess.to_string_radix_round(10, Some(6), rug::float::Round::Down),
        cross_checked: cross,
    })
}

/// Theorem 3's test angle α = min(α*, π/2)/2 at n, and the bits that resolve its gain: the
/// theorem's lower bound on (E(α) − E(0))/E(0), [K(2α/π)^(n+2)/(n+2) − πα²]/(2π), with 64 bits
/// to spare.
fn gain_angle(n: &Rational) -> (Float, u32) {
    let nf = Float::with_val(64, n);
    let pi = Float::with_val(64, Constant::Pi);
    let a = Float::with_val(64, alpha_star(&nf).min(&Float::with_val(64, &pi / 2u32))) / 2u32;
    let n2 = Float::with_val(64, &nf + 2u32);
    let lift = Float::with_val(64, Float::with_val(64, &a * 2u32) / &pi).pow(&n2);
    let gain = (Float::with_val(64, &k_of(&nf) * lift) / &n2
        - Float::with_val(64, &pi * Float::with_val(64, a.square_ref())))
        / Float::with_val(64, &pi * 2u32);
    let bits = gain.get_exp().map_or(i64::MAX, |e| 64 - i64::from(e));
    (
        a,
        u32::try_from(bits.max(i64::from(PREC))).unwrap_or(u32::MAX),
    )
}

/// Whether E, enclosed by both computations every 5° from 0° to 85°, never rises at n.
fn non_increasing(lobe: Lobe, n: &Rational) -> Result<bool> {
    let mut before: Option<Interval> = None;
    for deg in (0..=85u32).step_by(5) {
        let alpha = radians_ball(f64::from(deg), PREC);
        let e = at_exponent(n, PREC, |nf| both(lobe, nf, &alpha))?;
        // An unbounded enclosure decides nothing (its comparisons would be with NaN).
        if !e.is_bounded() || before.as_ref().is_some_and(|b| e.hi() > b.lo()) {
            return Ok(false);
        }
        before = Some(e);
    }
    Ok(true)
}

/// What is known for the lobe on [a, b], range by range, with the evidence computed; `progress`
/// once per range.
///
/// # Errors
/// A computation of the evidence that does not converge.
///
/// ```
/// use brdfnorm::albedo::peak::{Status, findings};
/// use brdfnorm::lobe::Lobe;
/// use rug::Rational;
/// let f = findings(Lobe::Phong, &Rational::from(-3), &Rational::from(8), &|| ()).unwrap();
/// let s: Vec<Status> = f.iter().map(|x| x.status).collect();
/// assert_eq!(s, [Status::Undefined, Status::Proved]);
/// assert_eq!((f[1].lo.as_str(), f[1].lo_open, f[1].hi.as_str()), ("-1", true, "8"));
/// ```
pub fn findings(
    lobe: Lobe,
    a: &Rational,
    b: &Rational,
    progress: &dyn Fn(),
) -> Result<Vec<Finding>> {
    let mut out = Vec::new();
    for (piece, status, route) in pieces(lobe) {
        let Some((lo, lo_open, hi, hi_open)) = clip(&piece, a, b) else {
            continue;
        };
        let mid = Rational::from(&lo + &hi) / 2u32;
        let evidence = match (status, route) {
            (Status::Proved, Route::Rearrangement) => {
                let mut ns = vec![lo.clone(), mid.clone(), hi.clone()];
                ns.dedup();
                let mut holds = true;
                for n in &ns {
                    holds &= non_increasing(lobe, n)?;
                }
                Evidence::NonIncreasing {
                    ns: ns.iter().map(ToString::to_string).collect(),
                    step_deg: 5,
                    holds,
                }
            }
            (_, Route::SmallAngleGain) => {
                let star = degrees(&alpha_star(&Float::with_val(64, &mid)));
                let (a, bits) = gain_angle(&mid);
                if bits > MAX_BITS {
                    Evidence::TooFine {
                        n: mid.to_string(),
                        alpha_star_deg: star,
                        bits,
                    }
                } else {
                    ratio(
                        lobe,
                        &mid,
                        &|p| Ball::exact(Float::with_val(p, &a)),
                        Some(star),
                        bits,
                    )?
                }
            }
            (_, Route::Divergence) => Evidence::Infinite,
            // Where Theorems 5 and 6 refute, the interval route's search from 30° finds a
            // point where E(α) > E(0), enclosed (not at n = −1, where its weights divide by
            // n + 1: there, and where proved, the ratio at 30° enclosed by both routes).
            (Status::Refuted, Route::SingleCrossing | Route::Dominance) => {
                let o = super::branch_and_bound::prove(lobe, &mid, &mid, &30.into(), &|_| ());
                match o.witness {
                    Some(w) => Evidence::Witness {
                        n: w.n,
                        alpha_deg: w.alpha_deg,
                        margin: w.margin,
                    },
                    None => ratio(lobe, &mid, &|p| radians_ball(30.0, p), None, PREC)?,
                }
            }
            (_, Route::SingleCrossing | Route::Dominance) => {
                ratio(lobe, &mid, &|p| radians_ball(30.0, p), None, PREC)?
            }
            _ => Evidence::Exact,
        };
        out.push(Finding {
            lobe,
            lo: lo.to_string(),
            lo_open,
            hi: hi.to_string(),
            hi_open,
            status,
            route,
            evidence,
        });
        progress();
    }
    Ok(out)
}
