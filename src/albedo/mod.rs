//! Directional energy: E(α) = ∫_Ω lobe(L, V)·w(V) dω_V for light at polar angle α, with
//! w = cos θ_V for the BRDF lobes and 1 otherwise; E(0) is the E(n) of docs/math.md.
//!
//! Each lobe has a default route (a), in milliseconds, and an independent second one (b) for
//! `--cross-check` and the tests, both at any precision (docs/math.md, § Directional energy):
//!
//! - **Phong lobes**, R the mirror of L: (a) for integer n ≥ 0 the recurrence of
//!   [`phong::closed`] (axial moments of the lune {N·V ≥ 0, R·V ≥ 0} from the divergence theorem
//!   on the sphere), for other real n Mallett and Yuksel's closed form [`phong::mallett_yuksel`];
//!   (b) the other of the two closed forms for integer n, the integral in R's frame
//!   ([`phong::r_frame`]) otherwise.
//! - **Blinn–Phong lobes**: (a) the integral over the half vector with the azimuth done
//!   analytically, the clipped band made analytic in θ and integrated by adaptive Gauss–Legendre
//!   panels, [`blinn::h_frame`]; (b) the plain double integral over V by nested tanh–sinh,
//!   [`blinn::v_frame`].
//!
//! [`single`] gives (a) with its claim and [`both`] counts |a − b| in the bound; [`table`] rounds
//! to D digits when the bound decides every digit (Ziv's loop raises the precision until it
//! does). Scans and charts use [`energy_scan`], which resolves 10⁻¹² and prints no digit;
//! [`compensation`] tabulates 1/E(α) for renderers.

pub mod blinn;
pub mod box_check;
pub mod branch_and_bound;
pub mod compensation;
mod error;
mod incomplete_beta;
mod integrals;
pub mod maximum;
pub mod peak;
pub mod phong;

use rug::Float;
use rug::float::Constant;
use serde::Serialize;

use crate::lobe::Lobe;
use crate::numeric::{Ball, Interval, round_to_digits};
pub use error::{Error, Result};

/// α in degrees as radians at `prec` bits, within 3·2^(−prec) relative (three roundings to
/// nearest): π·d/180 with d the *shortest decimal
/// that reads back as `deg`* — the angle as typed, so 80.1 is 801/10 exactly, not the double
/// nearest it (which is 80.1 − 5.7·10⁻¹⁵, and moves E(α) from its 16th digit on).
///
/// ```
/// use brdfnorm::albedo::radians;
/// use rug::{Float, float::Constant};
/// // 80.1° = 89π/200.
/// let want = Float::with_val(300, Constant::Pi) * 89u32 / 200u32;
/// let got = radians(80.1, 200);
/// assert!(Float::with_val(300, &got - &want).abs() < Float::with_val(300, &want) >> 198u32);
/// ```
pub fn radians(deg: f64, prec: u32) -> Float {
    match typed_degrees(deg) {
        Some(d) => Float::with_val(prec, Float::with_val(prec, Constant::Pi) * &d) / 180u32,
        None => Float::with_val(prec, rug::float::Special::Nan),
    }
}

/// The angle as typed: the shortest decimal that reads back as `deg`, exactly. Display prints a
/// finite f64 as that decimal, positionally; the exact binary value stands in only if it could not
/// be read back (it always can). `None` for a non-finite `deg`.
fn typed_degrees(deg: f64) -> Option<rug::Rational> {
    match format!("{deg}").parse::<crate::lobe::Exponent>() {
        Ok(typed) => Some(typed.value().clone()),
        Err(_) => rug::Rational::from_f64(deg),
    }
}

/// The exponents of the albedo chart, with the one asked for added.
pub const CHART_EXPONENTS: [f64; 5] = [1.0, 4.0, 16.0, 64.0, 256.0];

/// The light angles the command uses when none are given, degrees.
pub const DEFAULT_ANGLES: [f64; 10] = [0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0, 89.0];

/// E(α) by computation (a), the default route, at `n`'s precision (α in radians, 0 ≤ α < π/2;
/// it may carry more bits than n, so that sin α and cos α are within an ulp), with its error
/// claim: the recurrence of [`phong::closed`] for integer n ≥ 0 of the Phong lobes, Mallett and
/// Yuksel's closed form [`phong::mallett_yuksel`] for other real n, the half-vector integral
/// [`blinn::h_frame`] for the Blinn–Phong lobes.
///
/// # Errors
/// `phong-brdf` at n ≤ −1 off the normal ([`Error::ObliqueDiverges`]), or a value that is not
/// finite.
pub fn primary(lobe: Lobe, n: &Float, alpha: &Float) -> Result<(Float, Float)> {
    match lobe {
        Lobe::Phong | Lobe::PhongBrdf => match integer(n) {
            Some(k) => {
                let e = phong::closed(lobe, k, &Ball::exact(alpha.clone()), n.prec());
                Ok((e.mid(), e.radius()))
            }
            None => phong::mallett_yuksel(lobe, n, alpha),
        },
        _ => blinn::h_frame(lobe, n, alpha),
    }
}

/// E(α) by computation (b), which shares no formula with (a): Mallett and Yuksel's closed form
/// for integer n of the Phong lobes, the integral in R's frame ([`phong::r_frame`]) for other n,
/// the double integral over V ([`blinn::v_frame`]) for the Blinn–Phong lobes. Slow (the last
/// two are nested or high-precision tanh–sinh): it runs under `--cross-check` and in the tests.
///
/// # Errors
/// As [`primary`], or a quadrature that does not converge.
pub fn secondary(lobe: Lobe, n: &Float, alpha: &Float) -> Result<(Float, Float)> {
    match lobe {
        Lobe::Phong | Lobe::PhongBrdf => match integer(n) {
            Some(_) => phong::mallett_yuksel(lobe, n, alpha),
            None => phong::r_frame(lobe, n, alpha),
        },
        _ => blinn::v_frame(lobe, n, alpha),
    }
}

fn integer(n: &Float) -> Option<u32> {
    if n.is_integer() && *n >= 0 && *n <= 1_000_000 {
        n.to_u32_saturating()
    } else {
        None
    }
}

/// A value and its error claim as an enclosure at `prec` bits: [value ∓ (claim + 4 ulps)], the
/// four ulps covering the final rounding of the value itself.
fn enclose(value: Float, claim: &Float, prec: u32) -> Interval {
    let ulps = Float::with_val(64, value.abs_ref()) >> (prec - 2);
    let claim = Float::with_val(claim.prec(), claim.abs_ref());
    let err = Float::with_val_round(64, &claim + &ulps, rug::float::Round::Up).0;
    Interval::around(&Float::with_val(prec, value), &err)
}

/// An enclosure of E(α) by the default route for every α in the ball `alpha` (an angle such as
/// [`radians_ball`] gives, its rounding in the radius), at `n`'s precision: the recurrence of
/// [`phong::closed`] on the ball's interval for integer n ≥ 0 of the Phong lobes, Mallett and
/// Yuksel's form at the midpoint widened by [`angle_spread`] for other n, [`blinn::h_frame_ball`]
/// on the ball for the Blinn–Phong lobes. Every part is a bound, so the enclosure is one.
///
/// # Errors
/// As [`primary`].
///
/// ```
/// use brdfnorm::albedo::{radians_ball, single};
/// use brdfnorm::lobe::Lobe;
/// use rug::Float;
/// use rug::float::Constant;
/// // Phong n = 0 is the lune's area 2(π − α): 5π/3 at 30°, which the enclosure holds.
/// let e = single(Lobe::Phong, &Float::with_val(128, 0), &radians_ball(30.0, 128)).unwrap();
/// assert!(e.contains(&(Float::with_val(300, Constant::Pi) * 5u32 / 3u32)));
/// ```
pub fn single(lobe: Lobe, n: &Float, alpha: &Ball) -> Result<Interval> {
    let p = n.prec();
    match lobe {
        Lobe::Phong | Lobe::PhongBrdf => match integer(n) {
            Some(k) => Ok(phong::closed(lobe, k, alpha, p)),
            None => {
                let (a, ea) = phong::mallett_yuksel(lobe, n, alpha.mid_ref())?;
                let spread = angle_spread(lobe, n, alpha);
                let claim = Float::with_val_round(64, &ea + &spread, rug::float::Round::Up).0;
                Ok(enclose(a, &claim, p))
            }
        },
        _ => {
            let e = blinn::h_frame_ball(lobe, &Ball::exact(n.clone()), alpha, 24)?;
            Ok(e.to_interval())
        }
    }
}

/// A bound on |E(α′) − E(α)| for the Phong lobes over the ball α = m ± r, rounded up: r times a
/// bound on |E′| (docs/math.md, § Directional energy, "The angle's rounding"). E depends on α
/// only through the angle between N and R, so turning N about the axis normal to both moves α
/// and leaves the lobe in place; the horizon's great circle then sweeps at speed at most 1, and
///
/// - `phong`: |E′| ≤ ∫ over the horizon of (R·V)₊ⁿ ds ≤ 2π for n ≥ 0; for −1 < n < 0, on the
///   horizon R·V = sin α·cos φ and cos φ ≥ 1 − 2φ/π give π·sinⁿα/(n + 1), largest at the ball's
///   lower end;
/// - `phong-brdf`: the weight N·V vanishes on the horizon, and its own rate of change is a
///   cosine, so |E′| ≤ ∫ over the sphere of (R·V)₊ⁿ = 2π/(n + 1) for n > −1.
///
/// Zero for an exact α; infinite where no bound applies (n ≤ −1 of `phong-brdf`, where E(α) is
/// itself infinite off the normal, a ball reaching 0 for n < 0 of `phong`, or a Blinn–Phong lobe,
/// whose routes take the ball themselves).
///
/// ```
/// use brdfnorm::albedo::angle_spread;
/// use brdfnorm::lobe::Lobe;
/// use brdfnorm::numeric::{Ball, Mag};
/// use rug::Float;
/// // α = 0.5 ± 2⁻³⁰ for Phong n = 8: at most 2π·2⁻³⁰.
/// let a = Ball::new(Float::with_val(64, 0.5), Mag::pow2(-30));
/// let s = angle_spread(Lobe::Phong, &Float::with_val(64, 8), &a);
/// assert!(s >= 6.283185307 / 1073741824.0 && s < 6.2832 / 1073741824.0);
/// ```
pub fn angle_spread(lobe: Lobe, n: &Float, alpha: &Ball) -> Float {
    let q = 64;
    if alpha.rad().is_zero() {
        return Float::with_val(q, 0);
    }
    let inf = Float::with_val(q, rug::float::Special::Infinity);
    let nb = Ball::exact(n.clone()).with_prec(q);
    // n + 1 at n's own precision before it is shortened: n may sit within 2⁻⁶⁴ of −1.
    let n1 = Ball::exact(n.clone())
        .add(&Ball::exact(Float::with_val(n.prec(), 1)))
        .with_prec(q);
    let two_pi = Ball::pi(q).mul_pow2(1);
    let bound = match lobe {
        Lobe::Phong if *n >= 0 => two_pi,
        Lobe::Phong if *n > -1 => {
            // sinⁿ is largest where sin is least: at the lower end while the ball stays in
            // (0, π/2], where sin increases.
            let (lo, hi) = alpha.ends(q);
            if lo <= 0 || hi > Ball::pi(q).mul_pow2(-1).ends(q).0 {
                return inf;
            }
            Ball::pi(q).mul(&Ball::exact(lo).sin().pow(&nb)).div(&n1)
        }
        Lobe::PhongBrdf if *n > -1 => two_pi.div(&n1),
        _ => return inf,
    };
    let (_, m) = bound.ends(q);
    Float::with_val_round(q, &m * &alpha.rad().to_float(), rug::float::Round::Up).0
}

/// E(α) from two independent computations at `n`'s precision, for every α in the ball: the
/// enclosure of [`single`] widened by |a − b| + b's claim, with b the second route ([`secondary`])
/// at the ball's midpoint. The widened enclosure holds E wherever [`single`]'s does; the gap shows
/// how far the routes agree.
///
/// # Errors
/// As [`secondary`].
pub fn both(lobe: Lobe, n: &Float, alpha: &Ball) -> Result<Interval> {
    let prec = n.prec();
    let a = single(lobe, n, alpha)?;
    if !a.is_bounded() {
        return Ok(a);
    }
    let (b, eb) = secondary(lobe, n, alpha.mid_ref())?;
    let m = a.mid();
    // |a − b| + b's claim + a's radius, each step rounded up (|a − b| from both roundings of
    // the difference, whichever is larger in magnitude).
    let (up, down) = (rug::float::Round::Up, rug::float::Round::Down);
    let gap = Float::with_val_round(64, &m - &b, up).0.abs();
    let gap = gap.max(&Float::with_val_round(64, &m - &b, down).0.abs());
    let claim_b = Float::with_val(eb.prec(), eb.abs_ref());
    let with_claim = Float::with_val_round(64, &gap + &claim_b, up).0;
    let diff = Float::with_val_round(64, &with_claim + &a.radius(), up).0;
    Ok(enclose(m, &diff, prec))
}

/// How [`table`] computes each value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Route {
    /// The default route alone ([`single`]).
    Default,
    /// Both computations, their disagreement counted in the bound ([`both`]).
    CrossCheck,
}

/// One row of the albedo table.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    /// The light angle, degrees.
    pub alpha_deg: f64,
    /// E(α), correctly rounded.
    pub energy: String,
    /// F(n)·E(α) = E(α)/E(0) (F = 1/E(0) exactly): the albedo of the normalized lobe,
    /// correctly rounded.
    pub albedo: String,
    /// With [`Route::CrossCheck`]: −log₁₀ of the relative radius of the cross-checked enclosure
    /// at the final precision — the gap between the two computations plus both their claims.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub agreement_digits: Option<f64>,
}

/// How far above 2^(−p) of E the Blinn–Phong band's bound may sit inside [`table`]'s Ziv loop:
/// the loop's precision carries twelve guard digits (40 bits) and 24 bits over the D digits
/// asked for, so at 2^(44 − p) the bound still lies some 20 bits below the D-th digit — a retry at
/// doubled precision about once in 10⁶ values, where a bound at 2^(24 − p) took a third more
/// nodes on every value. Derived from the guard digits (at 10/3 bits a digit), so that fewer
/// guard digits cannot leave the bound above the last digit.
const ZIV_SLACK_BITS: u32 = 24 + (crate::numeric::precision::GUARD_DIGITS * 10 / 3) as u32 - 20;

/// Extra bits of α's ball over the working precision: sin α and cos α then round once, and the
/// ball's radius (which enters E times the bound of [`angle_spread`]: 2π, or 2π/(n + 1), or
/// π·sinⁿα/(n + 1)) stays well below the working precision's last bit.
const ALPHA_GUARD: u32 = 64;

/// E(α), E(α)/E(0) to `digits` correctly rounded digits for each angle, by `route`. The Ziv loop
/// raises the working precision until the claim decides every digit; a quadrature that has not
/// converged only widens the claim, so every valid input ends in digits or in the loop's
/// precision limit (an internal failure, exit 1).
///
/// # Errors
/// Angles outside [0°, 90°), n outside the lobe's domain (or `phong-brdf` at n ≤ −1 off the
/// normal, where E(α) = ∞), or digits outside 1 ≤ D ≤ 60.
///
/// ```
/// use brdfnorm::albedo::{Route, table};
/// use brdfnorm::lobe::Lobe;
/// use rug::Rational;
/// // Phong n = 0 is the lune's area 2(π − α): 2π·(2/3) at α = 60°, and 2/3 of E(0).
/// let rows = table(Lobe::Phong, &Rational::from(0), &[60.0], 12, Route::Default).unwrap();
/// assert_eq!((rows[0].energy.as_str(), rows[0].albedo.as_str()), ("4.18879020479", "0.666666666667"));
/// ```
pub fn table(
    lobe: Lobe,
    n: &rug::Rational,
    angles: &[f64],
    digits: u64,
    route: Route,
) -> Result<Vec<Row>> {
    if !(1..=60).contains(&digits) {
        return Err(Error::DigitsOutOfRange(digits));
    }
    lobe.check_domain(n)?;
    // E(α) at the exponent n exactly, at precision p, for α given in degrees.
    let value = |p: u32, deg: f64| -> Result<Interval> {
        let blinn = matches!(lobe, Lobe::BlinnPhong | Lobe::BlinnPhongBrdf);
        if blinn && route == Route::Default {
            // Balls all through: n's rounding and α's are in the radius.
            let e = blinn::h_frame_ball(
                lobe,
                &Ball::rational(n, p),
                &radians_ball(deg, p),
                ZIV_SLACK_BITS,
            )?;
            return Ok(e.to_interval());
        }
        let alpha = radians_ball(deg, p);
        at_exponent(n, p, |nf| match route {
            Route::Default => single(lobe, nf, &alpha),
            Route::CrossCheck => both(lobe, nf, &alpha),
        })
    };
    // E(0), the same for every angle, once per precision the Ziv loops ask for.
    let normal = PerPrecision::default();
    let mut rows = Vec::new();
    for &deg in angles {
        if !(0.0..90.0).contains(&deg) {
            return Err(Error::AngleOutOfRange(deg));
        }
        // Both Ziv loops ask for E(α) at the same precisions: computed once per precision.
        let oblique = PerPrecision::default();
        let energy = |p: u32| oblique.get(p, || value(p, deg));
        let mut agreement = None;
        let e = round_to_digits::<Error, _>(digits, 8, |p| {
            let a = energy(p)?;
            if route == Route::CrossCheck {
                // Digits the two routes agree to: −log₁₀ of the cross-checked enclosure's
                // relative radius, |a − b| plus both claims (and the 4-ulp floor).
                let rel = Float::with_val(64, a.radius() / Float::with_val(64, a.mid().abs_ref()));
                agreement = Some(-rel.log10().to_f64());
            }
            Ok(a)
        })?;
        let r = round_to_digits::<Error, _>(digits, 8, |p| {
            // E(0) is closed form on every route.
            let e0 = normal.get(p, || value(p, 0.0))?;
            Ok(energy(p)?.div(&e0))
        })?;
        rows.push(Row {
            alpha_deg: deg,
            energy: e.to_string(),
            albedo: r.to_string(),
            agreement_digits: agreement,
        });
    }
    Ok(rows)
}

/// α in degrees as a ball at `prec` + 64 bits that contains π·d/180 for d the
/// angle as typed (see [`radians`]): π's enclosure times the exact rational.
///
/// ```
/// use brdfnorm::albedo::radians_ball;
/// use rug::{Float, float::Constant};
/// let a = radians_ball(30.0, 100);
/// assert!(a.contains(&(Float::with_val(400, Constant::Pi) / 6u32)));
/// ```
pub fn radians_ball(deg: f64, prec: u32) -> Ball {
    let p = prec + ALPHA_GUARD;
    match typed_degrees(deg) {
        Some(d) => Ball::pi(p).mul(&Ball::rational(&(d / 180u32), p)),
        None => Ball::entire(p),
    }
}

/// f at the exponent n exactly, from f at floats of `prec` bits: f(n) itself when n is one, and
/// otherwise the hull of f(n↓).hi and f(n↑).lo — E(α) is non-increasing in n for every lobe and
/// angle, since each integrand is a power uⁿ of some u ∈ [0, 1] times a weight ≥ 0 on a domain
/// that does not depend on n. So a rational such as 1/3 is carried exactly, not rounded.
pub(crate) fn at_exponent(
    n: &rug::Rational,
    prec: u32,
    f: impl Fn(&Float) -> Result<Interval>,
) -> Result<Interval> {
    let (down, _) = Float::with_val_round(prec, n, rug::float::Round::Down);
    if down == *n {
        return f(&down);
    }
    let (up, _) = Float::with_val_round(prec, n, rug::float::Round::Up);
    let (at_down, at_up) = (f(&down)?, f(&up)?);
    Ok(Interval::from_ends(
        at_up.lo().clone(),
        at_down.hi().clone(),
    ))
}

/// Enclosures memoized by working precision, for values two Ziv loops (or several angles) ask
/// for at the same precisions.
#[derive(Default)]
struct PerPrecision(std::cell::RefCell<std::collections::HashMap<u32, Interval>>);

impl PerPrecision {
    fn get(&self, p: u32, compute: impl FnOnce() -> Result<Interval>) -> Result<Interval> {
        if let Some(a) = self.0.borrow().get(&p) {
            return Ok(a.clone());
        }
        let a = compute()?;
        self.0.borrow_mut().insert(p, a.clone());
        Ok(a)
    }
}

/// E(α) for scans and charts, α in degrees: the default route at 64 bits for the Phong lobes
/// (microseconds), [`blinn::h_frame_f64`] for the Blinn–Phong lobes. Resolves 10⁻¹², and is
/// never the source of a printed digit.
///
/// # Errors
/// As [`primary`].
pub fn energy_scan(lobe: Lobe, n: f64, deg: f64) -> Result<f64> {
    match lobe {
        Lobe::Phong | Lobe::PhongBrdf => {
            let p = 64;
            let nf = Float::with_val(p, n);
            Ok(primary(lobe, &nf, &radians(deg, p + ALPHA_GUARD))?
                .0
                .to_f64())
        }
        _ => Ok(blinn::h_frame_f64(lobe, n, deg.to_radians())),
    }
}

/// E(α)/E(0) by [`energy_scan`], for charts and scans.
///
/// # Errors
/// As [`primary`].
pub fn ratio_fast(lobe: Lobe, n: f64, deg: f64) -> Result<f64> {
    Ok(energy_scan(lobe, n, deg)? / energy_scan(lobe, n, 0.0)?)
}

/// One albedo curve: the exponent n and the points (α in degrees, E(α)/E(0)).
pub type Curve = (f64, Vec<(f64, f64)>);

/// E(α)/E(0) against α for each exponent of `ns`, at α = 0, `step_deg`, 2·`step_deg`, … below
/// 90°, by [`energy_scan`]: the curves of the albedo charts.
///
/// # Errors
/// As [`primary`].
///
/// ```
/// use brdfnorm::{albedo::curves, lobe::Lobe};
/// let c = curves(Lobe::BlinnPhongBrdf, &[16.0], 30.0).unwrap();
/// let (n, points) = &c[0];
/// assert_eq!(*n, 16.0);
/// // α = 0°, 30°, 60°; the ratio is exactly 1 at α = 0.
/// assert_eq!(points.len(), 3);
/// assert!((points[0].1 - 1.0).abs() < 1e-15);
/// ```
pub fn curves(lobe: Lobe, ns: &[f64], step_deg: f64) -> Result<Vec<Curve>> {
    use rayon::prelude::*;
    let count = (90.0 / step_deg).ceil() as u32;
    ns.par_iter()
        .map(|&k| {
            // E(0) once per curve, not once per point.
            let e0 = energy_scan(lobe, k, 0.0)?;
            let pts = (0..count)
                .map(|i| {
                    let a = f64::from(i) * step_deg;
                    Ok((a, energy_scan(lobe, k, a)? / e0))
                })
                .collect::<Result<Vec<_>>>()?;
            Ok((k, pts))
        })
        .collect()
}
