//! Speed against accuracy: every quadrature rule along its cost ladder, the exact route and the
//! closed-form evaluation, timed (best of several repeats) and scored in correct digits against
//! the exact value of J(n) = ∫₀¹ f(t) dt = E(n)/(2π).

use std::time::Instant;

use rug::float::Constant;
use rug::ops::Pow;
use rug::{Float, Rational};
use serde::{Deserialize, Serialize};

use crate::derivation::builtin::energy;
use crate::lobe::float::{ExactValue, exact_approx};
use crate::lobe::{Exponent, Lobe, direct};
use crate::numeric::precision::BITS_PER_DIGIT;
use crate::numeric::quadrature::{
    Claim, Ellipse, Estimate, Quadrature, Sampling, clear_node_caches, gauss_kronrod,
    gauss_legendre, gauss_legendre_bounded, gauss_legendre_poly_mp, hemisphere_monte_carlo,
    peak_laguerre_bounded, romberg_mp, simpson, tanh_sinh, tanh_sinh_f64,
};
use crate::numeric::{Ball, Interval};

/// A way of computing J(n).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Method {
    /// Composite Simpson, f64.
    Simpson,
    /// Fixed Gauss–Legendre, f64.
    GaussLegendre,
    /// Adaptive G7K15, f64.
    GaussKronrod,
    /// Tanh–sinh, f64.
    TanhSinhF64,
    /// Monte Carlo over the hemisphere, uniform sampling, f64.
    MonteCarloUniform,
    /// Monte Carlo over the hemisphere, cosine-weighted, f64.
    MonteCarloCosine,
    /// Tanh–sinh at D digits (MPFR).
    TanhSinh,
    /// Gauss–Legendre at D digits (MPFR), nodes computed in the timing; for polynomial
    /// integrands also the order that is exact for their degree.
    GaussLegendreMp,
    /// Gauss–Laguerre after the peak map u = e^(−σ/(m+1)) (MPFR), nodes computed in the timing.
    GaussLaguerrePeak,
    /// Romberg at D digits (MPFR).
    Romberg,
    /// Direct exact integration, then rounding to D digits.
    Exact,
    /// The closed form, correctly rounded to D digits.
    ClosedForm,
}

impl Method {
    /// All methods.
    pub const ALL: [Method; 12] = [
        Method::Simpson,
        Method::GaussLegendre,
        Method::GaussKronrod,
        Method::TanhSinhF64,
        Method::MonteCarloUniform,
        Method::MonteCarloCosine,
        Method::TanhSinh,
        Method::GaussLegendreMp,
        Method::GaussLaguerrePeak,
        Method::Romberg,
        Method::Exact,
        Method::ClosedForm,
    ];
    /// The name on the command line and in outputs.
    pub fn name(self) -> &'static str {
        match self {
            Method::Simpson => "simpson",
            Method::GaussLegendre => "gauss-legendre",
            Method::GaussKronrod => "gauss-kronrod",
            Method::TanhSinhF64 => "tanh-sinh-f64",
            Method::MonteCarloUniform => "monte-carlo-uniform",
            Method::MonteCarloCosine => "monte-carlo-cosine",
            Method::TanhSinh => "tanh-sinh",
            Method::GaussLegendreMp => "gauss-legendre-mp",
            Method::GaussLaguerrePeak => "gauss-laguerre-peak",
            Method::Romberg => "romberg",
            Method::Exact => "exact",
            Method::ClosedForm => "closed-form",
        }
    }
    /// Whether the method runs in f64 (one point per rung) rather than at each requested D.
    pub fn is_f64(self) -> bool {
        matches!(
            self,
            Method::Simpson
                | Method::GaussLegendre
                | Method::GaussKronrod
                | Method::TanhSinhF64
                | Method::MonteCarloUniform
                | Method::MonteCarloCosine
        )
    }
}

impl std::str::FromStr for Method {
    type Err = super::Error;
    fn from_str(s: &str) -> super::Result<Self> {
        Method::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| super::Error::UnknownMethod {
                name: s.to_string(),
                expected: Method::ALL.map(Method::name).join(", "),
            })
    }
}

/// What the figures of a run are, and how far they hold.
pub const FIGURES: &str = "seconds: the best of the repeats' wall-clock times on this machine \
    (measurements, as noisy as the machine); correct digits: −log₁₀ of the relative error \
    against J(n) from its exact value evaluated at D + 30 digits (measurements, exact to well \
    below 0.01 digit); claimed digits: each rule's own error claim, labelled bound (a proof) or \
    estimate (an extrapolation) in the claim column.";

/// One measured point.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Point {
    /// The method.
    pub method: Method,
    /// The lobe.
    pub lobe: Lobe,
    /// The exponent.
    pub n: i64,
    /// The requested digits (arbitrary-precision methods) or none (f64).
    pub digits: Option<u64>,
    /// The rung of the cost ladder, e.g. `k=64`, `samples=10000`.
    pub cost: String,
    /// Best wall time over the repeats, seconds.
    pub seconds: f64,
    /// Correct significant digits against the exact value (capped at what was asked for, or 17).
    pub correct_digits: f64,
    /// Digits the method claims (from its error estimate), if it makes a claim.
    pub claimed_digits: Option<f64>,
    /// Whether the method claimed convergence.
    pub converged: bool,
    /// What the claim is worth — a proven bound or an estimate — when there is one.
    pub claim: Option<Claim>,
}

/// What to measure.
#[derive(Clone, Debug)]
pub struct Config {
    /// Lobes.
    pub lobes: Vec<Lobe>,
    /// Exponents (integers ≥ 0, so that the exact route applies).
    pub ns: Vec<i64>,
    /// Digit targets for the arbitrary-precision methods.
    pub digits: Vec<u64>,
    /// Methods.
    pub methods: Vec<Method>,
    /// Repeats per point (the best time is kept).
    pub repeats: u32,
}

fn digits_of(rel_err: &Float, cap: f64) -> f64 {
    if rel_err.is_zero() {
        return cap;
    }
    let d = -Float::with_val(64, rel_err.log10_ref()).to_f64();
    if d.is_nan() { 0.0 } else { d.clamp(0.0, cap) }
}

fn time<T>(repeats: u32, mut f: impl FnMut() -> T) -> (f64, T) {
    let mut best = f64::INFINITY;
    let mut out = None;
    for _ in 0..repeats.max(1) {
        let t = Instant::now();
        let v = f();
        best = best.min(t.elapsed().as_secs_f64());
        out = Some(v);
    }
    (best, out.expect("at least one repeat"))
}

fn f64_integrand(lobe: Lobe, n: i64) -> impl Fn(f64) -> f64 {
    f64_integrand_real(lobe, n as f64)
}

/// The t-form integrand on [0, 1] in f64, for a real exponent.
pub(crate) fn f64_integrand_real(lobe: Lobe, nf: f64) -> impl Fn(f64) -> f64 {
    move |t: f64| match lobe {
        Lobe::Phong => t.powf(nf),
        Lobe::PhongBrdf => t.powf(nf + 1.0),
        Lobe::BlinnPhongBrdf => ((1.0 + t) / 2.0).powf(nf / 2.0) * t,
        Lobe::BlinnPhong => ((1.0 + t) / 2.0).powf(nf / 2.0),
    }
}

/// The cost ladder of an f64 method: (label, parameter) — intervals, nodes, 10^−tol or 10^samples.
fn f64_ladder(m: Method) -> Vec<(String, u64)> {
    match m {
        Method::Simpson => (4..=16)
            .step_by(2)
            .map(|k| (format!("intervals={}", 1u64 << k), 1u64 << k))
            .collect(),
        Method::GaussLegendre => [4u64, 8, 16, 32, 64, 128, 256]
            .into_iter()
            .map(|k| (format!("k={k}"), k))
            .collect(),
        Method::GaussKronrod | Method::TanhSinhF64 => (4..=14)
            .step_by(2)
            .map(|d| (format!("tol=1e-{d}"), d))
            .collect(),
        _ => (2..=6).map(|k| (format!("samples=1e{k}"), k)).collect(),
    }
}

/// One rung of an f64 method on ∫₀¹ f; Monte Carlo estimates E = 2π·J over the hemisphere from
/// the lobe as a function of cos θ, so its value and error are divided by 2π.
pub(crate) fn run_f64(m: Method, param: u64, f: &dyn Fn(f64) -> f64) -> Estimate {
    let tol = |d: u64| 10f64.powi(-(d as i32));
    match m {
        Method::Simpson => simpson(f, 0.0, 1.0, param as usize, 1e-14),
        Method::GaussLegendre => gauss_legendre(f, 0.0, 1.0, param as usize, 1e-14),
        Method::GaussKronrod => gauss_kronrod(f, 0.0, 1.0, tol(param), 100_000),
        Method::TanhSinhF64 => tanh_sinh_f64(f, 0.0, 1.0, tol(param)),
        _ => {
            let sampling = if m == Method::MonteCarloUniform {
                Sampling::Uniform
            } else {
                Sampling::Cosine
            };
            let e = hemisphere_monte_carlo(f, sampling, 10u64.pow(param as u32), 1, 1e-14);
            let s = 2.0 * std::f64::consts::PI;
            Estimate {
                value: e.value / s,
                error: e.error / s,
                ..e
            }
        }
    }
}

/// The t-form integrand at MPFR precision; integer powers for even n (no exp/log).
fn mp_integrand(lobe: Lobe, n: i64) -> impl Fn(&Float) -> Float {
    move |t: &Float| {
        let p = t.prec();
        let half = Float::with_val(p, t + 1u32) / 2u32;
        let u = |e: i64| -> Float {
            if e % 2 == 0 {
                half.clone().pow(i32::try_from(e / 2).unwrap_or(i32::MAX))
            } else {
                half.clone().pow(Float::with_val(p, e) / 2u32)
            }
        };
        match lobe {
            Lobe::Phong => t.clone().pow(i32::try_from(n).unwrap_or(i32::MAX)),
            Lobe::PhongBrdf => t.clone().pow(i32::try_from(n + 1).unwrap_or(i32::MAX)),
            Lobe::BlinnPhongBrdf => u(n) * t,
            Lobe::BlinnPhong => u(n),
        }
    }
}

/// [`mp_integrand`] in ball arithmetic, for the bounded rules: a ball containing the integrand
/// at every t in the ball.
fn ball_integrand(lobe: Lobe, n: i64) -> impl Fn(&Ball) -> Ball + Sync {
    move |t: &Ball| {
        let one = Ball::exact(Float::with_val(t.prec(), 1));
        let half = t.add(&one).mul_pow2(-1);
        let power = |x: &Ball, e: i64| -> Ball {
            let k = u32::try_from(e.unsigned_abs()).unwrap_or(u32::MAX);
            if e < 0 {
                x.pow_u(k).recip()
            } else {
                x.pow_u(k)
            }
        };
        let u = |e: i64| -> Ball {
            if e % 2 == 0 {
                power(&half, e / 2)
            } else {
                half.pow(&Ball::rational(&Rational::from((e, 2)), t.prec()))
            }
        };
        match lobe {
            Lobe::Phong => power(t, n),
            Lobe::PhongBrdf => power(t, n + 1),
            Lobe::BlinnPhongBrdf => u(n).mul(t),
            Lobe::BlinnPhong => u(n),
        }
    }
}

/// The Bernstein ellipse for the k-point Gauss–Legendre bound of the t-form integrand at integer
/// n ≥ 0 on [0, 1] (t = (1 + x)/2; for n < 0, ρ = 1: no bound is claimed). On E_ρ, with a = (ρ + 1/ρ)/2 its semi-major axis,
/// |x| ≤ a, so |t| ≤ (1 + a)/2 and |1 + t| ≤ (3 + a)/2:
///
/// - Phong: tⁿ (tⁿ⁺¹ for phong-brdf) is entire, M = ((1 + a)/2)ⁿ;
/// - Blinn–Phong: ((1 + t)/2)^(n/2) (times t for blinn-phong-brdf) is analytic off the branch cut
///   t ≤ −1, i.e. x ≤ −3, which E_ρ avoids for a < 3 (ρ < 3 + √8); M = ((3 + a)/4)^(n/2)
///   (times (1 + a)/2).
///
/// ρ is chosen in f64 to minimize the bound (any ρ gives a valid one); M is then evaluated at
/// that exact ρ in interval arithmetic and rounded up.
///
/// ```
/// use brdfnorm::lobe::Lobe;
/// use brdfnorm::study::speed_accuracy::lobe_ellipse;
/// let e = lobe_ellipse(Lobe::BlinnPhongBrdf, 10, 32);
/// assert!(e.rho > 1 && e.rho < 5.83);
/// ```
pub fn lobe_ellipse(lobe: Lobe, n: i64, k: usize) -> Ellipse {
    if n < 0 {
        // tⁿ has a pole at t = 0 for the Phong lobes; the Blinn–Phong case would need |1 + t|
        // bounded below instead of above. Not analysed: ρ = 1, which gauss_legendre_bounded
        // reads as an infinite bound.
        return Ellipse {
            rho: Rational::from(1),
            max_abs: Float::with_val(64, rug::float::Special::Infinity),
        };
    }
    let n = n as f64;
    let (power, cosine, blinn) = match lobe {
        Lobe::Phong => (n, false, false),
        Lobe::PhongBrdf => (n + 1.0, false, false),
        Lobe::BlinnPhongBrdf => (n / 2.0, true, true),
        Lobe::BlinnPhong => (n / 2.0, false, true),
    };
    let log_m = |rho: f64| {
        let a = (rho + 1.0 / rho) / 2.0;
        if blinn {
            power * ((3.0 + a) / 4.0).ln() + if cosine { ((1.0 + a) / 2.0).ln() } else { 0.0 }
        } else {
            power * ((1.0 + a) / 2.0).ln()
        }
    };
    let objective = |rho: f64| log_m(rho) - 2.0 * k as f64 * rho.ln() - (1.0 - rho.powi(-2)).ln();
    // ln ρ on a grid up to ln 5.8 (Blinn–Phong: the cut at x = −3) or ln 10⁶ (Phong).
    let top = if blinn { 5.8f64.ln() } else { 1e6f64.ln() };
    let rho = (1..=2000)
        .map(|i| (top * f64::from(i) / 2000.0).exp())
        .min_by(|x, y| objective(*x).total_cmp(&objective(*y)))
        .unwrap_or(2.0);
    let rho_q = Rational::from_f64(rho).unwrap_or_else(|| Rational::from(2));
    let r = Interval::rational(&rho_q, 64);
    let a = r.add(&r.recip()).mul_pow2(-1);
    // (x + add)·2^shift: (1 + a)/2 and (3 + a)/4.
    let shifted = |x: &Interval, add: u32, shift: i32| {
        x.add(&Interval::point(Float::with_val(64, add)))
            .mul_pow2(shift)
    };
    let m = if blinn {
        let base = shifted(&a, 3, -2);
        let p = base.pow(&Interval::rational(&Rational::from((n as i64, 2)), 64));
        if cosine {
            p.mul(&shifted(&a, 1, -1))
        } else {
            p
        }
    } else {
        let base = shifted(&a, 1, -1);
        base.pow(&Interval::point(Float::with_val(64, power)))
    };
    Ellipse {
        rho: rho_q,
        max_abs: m.hi().clone(),
    }
}

/// The degree of the t-form integrand when it is a polynomial (Phong lobes; even n otherwise).
fn polynomial_degree(lobe: Lobe, n: i64) -> Option<usize> {
    let n = usize::try_from(n).ok()?;
    match lobe {
        Lobe::Phong => Some(n),
        Lobe::PhongBrdf => Some(n + 1),
        Lobe::BlinnPhongBrdf => (n % 2 == 0).then_some(n / 2 + 1),
        Lobe::BlinnPhong => (n % 2 == 0).then_some(n / 2),
    }
}

/// J(n) by the Gauss–Laguerre peak map with k nodes and a proven bound
/// ([`peak_laguerre_bounded`]), written as J(n) = ∫ᵤ₀¹ u^m·g(u) du with g a polynomial: the
/// lobe's peak exponent m, g's coefficients and u₀. Phong: u = t, g = 1. Blinn–Phong:
/// u = (1+t)/2, dt = 2 du, t = 2u − 1, so g = 4u − 2 (BRDF) or 2.
pub fn peak_laguerre(lobe: Lobe, n: i64, k: usize, prec: u32, target: u32) -> Quadrature {
    let (m, lower) = match lobe {
        Lobe::Phong => (Float::with_val(prec, n), Float::with_val(prec, 0)),
        Lobe::PhongBrdf => (Float::with_val(prec, n + 1), Float::with_val(prec, 0)),
        _ => (
            Float::with_val(prec, n) / 2u32,
            Float::with_val(prec, 1) / 2u32,
        ),
    };
    let g: Vec<Float> = match lobe {
        Lobe::Phong | Lobe::PhongBrdf => vec![Float::with_val(prec, 1)],
        Lobe::BlinnPhongBrdf => vec![Float::with_val(prec, -2), Float::with_val(prec, 4)],
        Lobe::BlinnPhong => vec![Float::with_val(prec, 2)],
    };
    peak_laguerre_bounded(&m, &g, &lower, k, prec, target)
}

/// The exact J(n) to `bits` bits.
fn exact_j(lobe: Lobe, n: i64, bits: u32) -> Float {
    let e = energy::<Rational>(lobe, n).expect("n ≥ 0 is in every domain");
    let v = exact_approx(ExactValue::Energy(&e), bits).mid();
    v / (Float::with_val(bits, Constant::Pi) * 2u32)
}

fn score_f64(e: &Estimate, exact: &Float) -> (f64, Option<f64>) {
    let rel = Float::with_val(128, Float::with_val(128, e.value) - exact).abs() / exact;
    let claimed = (e.error.is_finite() && e.error > 0.0)
        .then(|| (-(e.error / e.value.abs()).log10()).clamp(0.0, 17.0));
    (digits_of(&rel, 17.0), claimed)
}

fn score_mp(q: &Quadrature, exact: &Float, cap: f64) -> (f64, Option<f64>) {
    let p = exact.prec();
    let rel = Float::with_val(p, Float::with_val(p, &q.value - exact).abs() / exact);
    let claimed = (q.error.is_finite() && !q.error.is_zero()).then(|| {
        digits_of(
            &Float::with_val(p, &q.error / Float::with_val(p, q.value.abs_ref())),
            cap,
        )
    });
    (digits_of(&rel, cap), claimed)
}

/// Runs the study; `progress` is called once per measured point.
pub fn run(cfg: &Config, progress: &dyn Fn()) -> Vec<Point> {
    let mut out = Vec::new();
    let max_digits = cfg.digits.iter().copied().max().unwrap_or(50);
    for &lobe in &cfg.lobes {
        for &n in &cfg.ns {
            let exact = exact_j(lobe, n, ((max_digits + 30) as f64 * BITS_PER_DIGIT) as u32);
            for &m in &cfg.methods {
                let mut push = |digits: Option<u64>,
                                cost: String,
                                seconds: f64,
                                (correct, claimed): (f64, Option<f64>),
                                converged: bool,
                                claim: Claim| {
                    out.push(Point {
                        method: m,
                        lobe,
                        n,
                        digits,
                        cost,
                        seconds,
                        correct_digits: correct,
                        claimed_digits: claimed,
                        converged,
                        claim: claimed.map(|_| claim),
                    });
                    progress();
                };
                if m.is_f64() {
                    let f = f64_integrand(lobe, n);
                    for (cost, param) in f64_ladder(m) {
                        let (secs, e) = time(cfg.repeats, || run_f64(m, param, &f));
                        // The f64 rules' claims are all extrapolations or statistics.
                        push(
                            None,
                            cost,
                            secs,
                            score_f64(&e, &exact),
                            e.converged,
                            Claim::Estimate,
                        );
                    }
                    continue;
                }
                for &d in &cfg.digits {
                    let prec = ((d + 10) as f64 * BITS_PER_DIGIT) as u32 + 32;
                    let target = (d as f64 * BITS_PER_DIGIT) as u32;
                    let cap = d as f64;
                    let (zero, one) = (Float::with_val(prec, 0), Float::with_val(prec, 1));
                    let f = mp_integrand(lobe, n);
                    let fb = ball_integrand(lobe, n);
                    // One rung: timed from empty node caches, scored, recorded.
                    let mut rung = |cost: String, run: &dyn Fn() -> Quadrature| {
                        let (secs, q) = time(cfg.repeats, || {
                            clear_node_caches();
                            run()
                        });
                        push(
                            Some(d),
                            cost,
                            secs,
                            score_mp(&q, &exact, cap),
                            q.converged,
                            q.claim,
                        );
                    };
                    match m {
                        Method::TanhSinh => rung(format!("prec={prec}"), &|| {
                            tanh_sinh(&f, &zero, &one, prec, target)
                        }),
                        Method::GaussLegendreMp => {
                            for k in [16usize, 32, 64, 128, 256] {
                                // The integrand is analytic in a Bernstein ellipse: the claim
                                // is a proven bound (lobe_ellipse).
                                let ellipse = lobe_ellipse(lobe, n, k);
                                rung(format!("k={k}"), &|| {
                                    gauss_legendre_bounded(
                                        &fb, &zero, &one, k, prec, &ellipse, target,
                                    )
                                });
                            }
                            // A polynomial integrand of degree d is integrated exactly by
                            // ⌈(d+1)/2⌉ nodes: the rung that needs no error estimate.
                            if let Some(deg) = polynomial_degree(lobe, n).filter(|&g| g <= 4096) {
                                rung(format!("k={} exact degree={deg}", deg / 2 + 1), &|| {
                                    gauss_legendre_poly_mp(&fb, &zero, &one, deg, prec)
                                });
                            }
                        }
                        Method::GaussLaguerrePeak => {
                            for k in [16usize, 32, 64, 128, 256] {
                                rung(format!("k={k}"), &|| {
                                    peak_laguerre(lobe, n, k, prec, target)
                                });
                            }
                        }
                        Method::Romberg => {
                            for levels in [8u32, 12, 16] {
                                rung(format!("levels={levels}"), &|| {
                                    romberg_mp(&f, &zero, &one, prec, target, levels)
                                });
                            }
                        }
                        Method::Exact => {
                            let (secs, v) = time(cfg.repeats, || {
                                let e = direct::energy::<Rational>(lobe, n).expect("in domain");
                                crate::numeric::round_to_digits(d, 0, |p| {
                                    Ok(exact_approx(ExactValue::Energy(&e), p))
                                })
                            });
                            push(
                                Some(d),
                                "direct".into(),
                                secs,
                                (decimal_digits(v, &exact, cap, true), None),
                                true,
                                Claim::Bound,
                            );
                        }
                        _ => {
                            let nn = Exponent::from_integer(n);
                            let (secs, v) = time(cfg.repeats, || {
                                crate::lobe::digits(lobe, crate::lobe::Quantity::Energy, &nn, d)
                            });
                            push(
                                Some(d),
                                "ziv".into(),
                                secs,
                                (decimal_digits(v, &exact, cap, true), None),
                                true,
                                Claim::Bound,
                            );
                        }
                    }
                }
            }
        }
    }
    out
}

/// Correct digits of a decimal E (which is 2π·J) against J.
fn decimal_digits(
    v: crate::lobe::Result<crate::numeric::Decimal>,
    exact_j: &Float,
    cap: f64,
    is_energy: bool,
) -> f64 {
    let Ok(d) = v else { return 0.0 };
    let p = exact_j.prec();
    let s = d.to_scientific();
    let Ok(parsed) = Float::parse(&s) else {
        return 0.0;
    };
    let mut x = Float::with_val(p, parsed);
    if is_energy {
        x /= Float::with_val(p, Constant::Pi) * 2u32;
    }
    let rel = Float::with_val(p, Float::with_val(p, &x - exact_j).abs() / exact_j);
    // A correctly rounded D-digit value is within half a unit of its D-th digit, a relative error
    // of at most 5·10^(−D): all D digits are right.
    let half_unit = Float::with_val(p, 10).pow(-(cap as i32)) * 5u32;
    if rel <= half_unit {
        cap
    } else {
        digits_of(&rel, cap)
    }
}
