//! Blinn–Phong lobes at oblique light: (N·H)ⁿ with H = normalize(L + V), times w = N·V for the
//! BRDF form.
//!
//! **Over the half vector** (computation (a)). V = 2(L·H)H − L maps {L·H > 0} onto the sphere
//! with dω_V = 4(L·H) dω_H. With u = N·H, a = sin α·√(1−u²), b = cos α·u, L·H = a cos φ + b and
//! N·V = 2u(L·H) − cos α, so V is above the horizon iff cos φ ≥ κ(u) = cos α(1 − 2u²)/(2u·a).
//! κ = ±1 at u² = (1 ∓ sin α)/2: below u_lo = √((1 − sin α)/2) no azimuth survives, above
//! u_hi = √((1 + sin α)/2) all do, and between them |φ| ≤ φ₀ = arccos κ. The azimuth integral is
//! elementary —
//! ∫(a cos φ + b) dφ = 2a sin φ₀ + 2bφ₀ and ∫(a cos φ + b)² dφ = a²(φ₀ + sin φ₀ cos φ₀) +
//! 4ab sin φ₀ + 2b²φ₀ — so E = ∫ uⁿ G(u) du: on [u_hi, 1] G is a polynomial in u (closed form),
//! on [u_lo, u_hi] G has square-root behaviour at both ends, which the substitution
//! 2u² − 1 = −sin α·cos θ removes (see [`h_frame`]), leaving an analytic integrand on [0, π] for
//! adaptive Gauss–Legendre panels.
//! At α = 0 this is Derivation 2 of docs/math.md: G = 8π(2u³ − u) on [1/√2, 1].
//!
//! **Over V** (computation (b)): the double integral in θ_V, φ_V with nested tanh–sinh, θ split
//! at the peak θ_V = α and φ over [0, π] (the lobe is even in φ and peaks at φ = 0).

use rug::Float;
use rug::float::Constant;
use rug::ops::Pow;

use super::integrals::{accept, power_tail_ball};
use super::{Error, Result};
use crate::lobe::Lobe;
use crate::numeric::quadrature::{NotConverged, agrees, gauss_legendre_certified, tanh_sinh};
use crate::numeric::{Ball, CBall, Enclosure, Mag};

/// E(α) over the half vector at `n`'s precision (α may carry more), with an error bound: the
/// value and radius of [`h_frame_ball`] at the exact floats n and α.
///
/// # Errors
/// As [`h_frame_ball`].
pub fn h_frame(lobe: Lobe, n: &Float, alpha: &Float) -> Result<(Float, Float)> {
    let e = h_frame_ball(
        lobe,
        &Ball::exact(n.clone()),
        &Ball::exact(alpha.clone()),
        24,
    )?;
    Ok((e.mid(), e.rad().to_float()))
}

/// A ball containing E(α) over the half vector for every n and α in their balls, at `n`'s
/// precision: the closed part (the power tails on [u_hi, 1]) in ball arithmetic, and the clipped
/// band by [`gauss_legendre_certified`] — its integrand written once over [`Enclosure`] and
/// evaluated on real balls at enclosed nodes and on disks for the ellipse bounds. So the claim is
/// a bound, n's own rounding included when the caller passes `Ball::rational(n, p)`. The band
/// is asked for 2^(`slack_bits` − p) of E — 24 for a value used as it is, more when a Ziv loop's
/// guard digits leave room (each bit of slack saves about 1/p of the nodes); short of that (more
/// than 2¹² panels, none known) the ball is just wider and the caller's Ziv loop raises the
/// precision.
///
/// ```
/// use brdfnorm::albedo::blinn::h_frame_ball;
/// use brdfnorm::lobe::Lobe;
/// use brdfnorm::numeric::Ball;
/// use rug::{Float, Rational};
/// // blinn-phong-brdf at n = 37, α = 30° = π/6: E = 0.4440444368189870949489462… (to 25
/// // digits, as the double integral over V gives it).
/// let p = 160;
/// let alpha = Ball::pi(p + 64).mul(&Ball::rational(&Rational::from((1, 6)), p + 64));
/// let e = h_frame_ball(Lobe::BlinnPhongBrdf, &Ball::rational(&Rational::from(37), p), &alpha, 24).unwrap();
/// let want = Float::with_val(p, Float::parse("0.4440444368189870949489462").unwrap());
/// assert!(Float::with_val(p, e.mid_ref() - &want).abs() < 1e-25 && e.rad().to_float() < 1e-30);
/// ```
///
/// # Errors
/// A value that is not finite (none is known).
pub fn h_frame_ball(lobe: Lobe, n: &Ball, alpha: &Ball, slack_bits: u32) -> Result<Ball> {
    let p = n.prec();
    let brdf = lobe == Lobe::BlinnPhongBrdf;
    // At n's precision: α may carry more bits, which the rest need not pay for.
    let (s, c) = (alpha.sin().with_prec(p), alpha.cos().with_prec(p));
    let one = Ball::exact(Float::with_val(p, 1));
    let pi = Ball::pi(p);
    let u_hi = s.add(&one).mul_pow2(-1).sqrt();
    // Full azimuth: ∫(a cos φ + b) = 2πb, ∫(·)² = πa² + 2πb².
    //   w = 1:    4·2πcu                    → 8πc ∫ u^(n+1)
    //   w = N·V:  4(2u(πa² + 2πb²) − 2πcb)  → 8π[(s² − c²)∫u^(n+1) + (2c² − s²)∫u^(n+3)]
    let tail = |k: u32| power_tail_ball(&u_hi, &n.add(&Ball::exact(Float::with_val(p, k))));
    let eight_pi = pi.mul_pow2(3);
    let full = if brdf {
        let (s2, c2) = (s.mul(&s), c.mul(&c));
        let lin = s2.sub(&c2).mul(&tail(1));
        let cub = c2.mul_pow2(1).sub(&s2).mul(&tail(3));
        eight_pi.mul(&lin.add(&cub))
    } else {
        eight_pi.mul(&c).mul(&tail(1))
    };
    if s.mid_ref().is_zero() && s.rad().is_zero() {
        return finite(full);
    }
    // The band is asked for 2^(slack_bits − p) of E: its nodes need only 16 bits beyond that.
    // Each node's sixty-odd rounded operations put some 2⁶·2^(−q) of its value in its radius,
    // and the rule's weights sum these to about 2⁶·2^(−q)·∫|g| — some 2⁻¹⁰ of the tolerance
    // (measured: 2⁻¹⁰⁹ to 2⁻¹¹⁵ of E on the grazing cases, against 2⁻¹⁰³ asked). At 25 digits
    // inside the Ziv loop that is 119 bits for a p of 147: two limbs, where MPFR's products and
    // sums take their fast paths, as do the series of `Ball`'s ln, exp and atan at 8 bits more.
    // (At least 64 bits, never more than p: a caller's p below 64 is kept as it is.)
    let q = (p.saturating_sub(slack_bits) + 16).max(64).min(p);
    let band = Band::new(brdf, &s.with_prec(q), &c.with_prec(q), &n.with_prec(q), q);
    let disk_band = band.map(|b| CBall::from_ball(&b.with_prec(64)));
    // Folded at π/2 and θ = (π/2)·τ over τ ∈ [0, 1]: the rule's ends are exact, π is a ball
    // inside the integrand.
    let half_pi = Ball::pi(q).mul_pow2(-1);
    let half_pi_z = CBall::from_ball(&half_pi.with_prec(64));
    let f = |tau: &Ball| band.folded(&tau.mul(&half_pi)).mul(&half_pi);
    let fz = |tau: &CBall| disk_band.folded(&tau.mul(&half_pi_z)).mul(&half_pi_z);
    // The tolerance is relative to E, whose size the f64 route gives well enough to steer.
    let scale = Float::with_val(
        p,
        h_frame_f64(lobe, n.mid_ref().to_f64(), alpha.mid_ref().to_f64()).abs(),
    )
    .max(&Float::with_val(p, full.mid_ref().abs_ref()));
    let tol = scale >> p.saturating_sub(slack_bits).max(24);
    let (zero, one) = (Float::with_val(q, 0), Float::with_val(q, 1));
    let rule = gauss_legendre_certified(&f, &fz, &zero, &one, q, &tol, 1 << 12);
    let band_ball = Ball::new(rule.value, Mag::from_float(&rule.error));
    finite(full.add(&band_ball))
}

fn finite(e: Ball) -> Result<Ball> {
    if e.is_finite() {
        Ok(e)
    } else {
        Err(Error::Quadrature {
            part: "half-vector",
            source: NotConverged { evaluations: 0 },
        })
    }
}

/// The clipped band's integrand in θ ∈ [0, π], with its constants in one arithmetic (real balls
/// at the nodes, disks for the ellipse bounds).
///
/// With v = −s·cos θ: 1 + v = (1 − s) + 2s·sin²(θ/2) and 1 − v = (1 − s) + 2s·cos²(θ/2) (no
/// cancellation near grazing light, where 1 − s = c²/(1 + s) is tiny), u = √((1 + v)/2),
/// sin φ₀ = sin θ/√(1 − v²), cos φ₀ = c·cos θ/√(1 − v²), and the integrand
/// u^(n−1)·inner·s·sin θ/4, analytic on [0, π] with its nearest singularities (the zeros of
/// 1 ± v) about cos α off the ends. φ₀ = atan2(sin θ, c·cos θ) is taken in one of three forms
/// that agree on the real line, chosen by the real parts θ's ball or disk covers:
/// π/2 − atan(c·cot θ) where they stay inside (0, π) — analytic on that whole strip, since
/// c·cot θ is imaginary only on Re θ ∈ {0, π/2, π} and there of modulus below 1 at π/2 — and,
/// on a piece that reaches an end, the half-angle forms (c²cos²θ + sin²θ = 1 − v²)
/// 2·atan(sin θ/(√(1 − v²) + c cos θ)) near 0 and π − 2·atan(sin θ/(√(1 − v²) − c cos θ)) near
/// π. (The middle form matters at grazing light, where the half-angle quotient of two nearly
/// equal disks would lose all its bits.)
struct Band<T> {
    brdf: bool,
    s: T,
    c: T,
    one_minus_s: T,
    two_s: T,
    n_minus_one: T,
    one: T,
    /// |n − 1| and whether n − 1 < 0, when n is an exact integer (|n − 1| < 2³²): u^(n−1) by
    /// squarings (and one division for n ≤ 0), a few products where exp((n − 1)·ln u) costs two
    /// transcendental functions.
    power: Option<(u32, bool)>,
    pi: T,
    half_pi: T,
}

impl Band<Ball> {
    fn new(brdf: bool, s: &Ball, c: &Ball, n: &Ball, p: u32) -> Band<Ball> {
        let one = Ball::exact(Float::with_val(p, 1));
        let pi = Ball::pi(p);
        Band {
            brdf,
            s: s.clone(),
            c: c.clone(),
            one_minus_s: c.mul(c).div(&s.add(&one)),
            two_s: s.mul_pow2(1),
            n_minus_one: n.sub(&one),
            one: one.clone(),
            power: (n.rad().is_zero() && n.mid_ref().is_integer())
                .then(|| n.mid_ref().to_integer())
                .flatten()
                .and_then(|k| (k - 1u32).to_i64())
                .and_then(|m| Some((u32::try_from(m.unsigned_abs()).ok()?, m < 0))),
            half_pi: pi.mul_pow2(-1),
            pi,
        }
    }

    fn map<T>(&self, f: impl Fn(&Ball) -> T) -> Band<T> {
        Band {
            brdf: self.brdf,
            s: f(&self.s),
            c: f(&self.c),
            one_minus_s: f(&self.one_minus_s),
            two_s: f(&self.two_s),
            n_minus_one: f(&self.n_minus_one),
            one: f(&self.one),
            power: self.power,
            pi: f(&self.pi),
            half_pi: f(&self.half_pi),
        }
    }
}

impl<T: Enclosure> Band<T> {
    /// g(θ) + g(π − θ) for θ ∈ [0, π/2]: the band folded at π/2, so that both ends' near
    /// singularities sit at θ = 0, where floats resolve them (near π an ulp is 2^(−p+2), and at
    /// grazing light the singularity is closer than that).
    ///
    /// The two halves share their work, since θ → π − θ swaps sin(θ/2) and cos(θ/2) exactly
    /// (π − θ is never formed): sin θ, √(1 − v²) and sin φ₀ stay, 1 + v and 1 − v (so u and
    /// the root) trade places, cos θ and cos φ₀ change sign, and φ₀ becomes π − φ₀ (atan2 of
    /// sin θ against −c·cos θ). One sin–cos, two square roots and one arctangent serve both.
    fn folded(&self, th: &T) -> T {
        let (sh, ch) = th.mul_pow2(-1).sin_cos();
        let st = sh.mul(&ch).mul_pow2(1);
        let (sh2, ch2) = (sh.mul(&sh), ch.mul(&ch));
        let ct = ch2.sub(&sh2);
        let one_plus_v = sh2.mul(&self.two_s).add(&self.one_minus_s);
        let one_minus_v = ch2.mul(&self.two_s).add(&self.one_minus_s);
        let u = one_plus_v.mul_pow2(-1).sqrt();
        let root = one_minus_v.mul_pow2(-1).sqrt();
        // √((1 + v)(1 − v)) = 2·u·root: one product instead of a square root of one.
        let d = u.mul(&root).mul_pow2(1);
        let cct = self.c.mul(&ct);
        let sin0 = st.div(&d);
        let (lo, hi) = th.re_range();
        let phi0 = if lo > 0.0 && hi < std::f64::consts::PI {
            self.half_pi.sub(&cct.div(&st).atan())
        } else if (lo + hi) / 2.0 <= std::f64::consts::FRAC_PI_2 {
            // √(cct² + st²) = √(1 − v²) = d: atan2 by the half-angle forms.
            st.div(&d.add(&cct)).atan().mul_pow2(1)
        } else {
            self.pi.sub(&st.div(&d.sub(&cct)).atan().mul_pow2(1))
        };
        let sin_cos0 = self.brdf.then(|| sin0.mul(&cct.div(&d)));
        let side = |u: &T, root: &T, phi0: &T, reflected: bool| -> T {
            let a = self.s.mul(root);
            let b = self.c.mul(u);
            let q1 = a.mul(&sin0).add(&b.mul(phi0)).mul_pow2(1);
            let inner = match &sin_cos0 {
                Some(sc) => {
                    // sin φ₀·cos φ₀ + φ₀, with cos φ₀ negated on the reflected half.
                    let lune = if reflected {
                        phi0.sub(sc)
                    } else {
                        sc.add(phi0)
                    };
                    let q2 = a
                        .mul(&a)
                        .mul(&lune)
                        .add(&a.mul(&b).mul(&sin0).mul_pow2(2))
                        .add(&b.mul(&b).mul(phi0).mul_pow2(1));
                    u.mul(&q2).mul_pow2(1).sub(&self.c.mul(&q1)).mul_pow2(2)
                }
                None => q1.mul_pow2(2),
            };
            let un1 = match self.power {
                Some((k, false)) => u.pow_u(k),
                Some((k, true)) => self.one.div(&u.pow_u(k)),
                None => u.ln().mul(&self.n_minus_one).exp(),
            };
            un1.mul(&inner)
        };
        let near = side(&u, &root, &phi0, false);
        let far = side(&root, &u, &self.pi.sub(&phi0), true);
        near.add(&far).mul(&self.s).mul(&st).mul_pow2(-2)
    }
}

/// E(α) over the half vector in f64 — the same closed part and θ-integrand as [`h_frame`], by
/// adaptive Gauss–Kronrod — for the scans that only need 10⁻¹² (the maximum check's 0.5° scan
/// and the charts: 10⁵ values, where the big-float route would take minutes). Never used for a
/// printed digit: a scan's suspect value is recomputed by [`h_frame`] in a Ziv loop.
pub fn h_frame_f64(lobe: Lobe, n: f64, alpha: f64) -> f64 {
    let brdf = lobe == Lobe::BlinnPhongBrdf;
    let (s, c) = alpha.sin_cos();
    let pi = std::f64::consts::PI;
    let u_hi = ((1.0 + s) / 2.0).sqrt();
    // ∫ from u_hi to 1 of u^m = −expm1((m+1)·ln u_hi)/(m+1), and −ln u_hi at m = −1.
    let tail = |k: f64| {
        let m1 = n + k + 1.0;
        if m1 == 0.0 {
            -u_hi.ln()
        } else {
            -(m1 * u_hi.ln()).exp_m1() / m1
        }
    };
    let full = if brdf {
        8.0 * pi * ((s * s - c * c) * tail(1.0) + (2.0 * c * c - s * s) * tail(3.0))
    } else {
        8.0 * pi * c * tail(1.0)
    };
    if s == 0.0 {
        return full;
    }
    // As in `h_frame`: 1 ± v without the cancellation of 1 ∓ s·cos θ near grazing light.
    let one_minus_s = c * c / (1.0 + s);
    let g = |th: f64| -> f64 {
        let (sh, ch) = (th / 2.0).sin_cos();
        let (st, ct) = (2.0 * sh * ch, ch * ch - sh * sh);
        let one_plus_v = one_minus_s + 2.0 * s * sh * sh;
        let one_minus_v = one_minus_s + 2.0 * s * ch * ch;
        let u = (one_plus_v / 2.0).sqrt();
        let root = (one_minus_v / 2.0).sqrt();
        let d = (one_plus_v * one_minus_v).sqrt();
        let cct = c * ct;
        let sin0 = st / d;
        let phi0 = st.atan2(cct);
        let (a, b) = (s * root, c * u);
        let q1 = 2.0 * a * sin0 + 2.0 * b * phi0;
        let inner = if brdf {
            let cos0 = cct / d;
            let q2 = a * a * (sin0 * cos0 + phi0) + 4.0 * a * b * sin0 + 2.0 * b * b * phi0;
            4.0 * (2.0 * u * q2 - c * q1)
        } else {
            4.0 * q1
        };
        u.powf(n - 1.0) * inner * s * st / 4.0
    };
    let q = crate::numeric::quadrature::gauss_kronrod(&g, 0.0, pi, 1e-14, 100_000);
    full + q.value
}

/// E(α) as the double integral over V, with the quadratures' error claim. Also serves the
/// Phong lobes at non-integer n (lobe (R·V)₊ⁿ).
///
/// # Errors
/// A quadrature that does not converge.
pub fn v_frame(lobe: Lobe, n: &Float, alpha: &Float) -> Result<(Float, Float)> {
    let p = n.prec();
    let (s, c) = (
        Float::with_val(p, alpha.sin_ref()),
        Float::with_val(p, alpha.cos_ref()),
    );
    let pi = Float::with_val(p, Constant::Pi);
    let target = p.saturating_sub(16);
    let worst = std::cell::RefCell::new(Float::with_val(p, 0));
    let failed: std::cell::Cell<Option<u64>> = std::cell::Cell::new(None);
    let outer = |th: &Float| -> Float {
        let (st, ct) = (
            Float::with_val(p, th.sin_ref()),
            Float::with_val(p, th.cos_ref()),
        );
        let inner = |ph: &Float| -> Float {
            let cp = Float::with_val(p, ph.cos_ref());
            // V = (sin θ cos φ, sin θ sin φ, cos θ); L = (−sin α, 0, cos α); R = (sin α, 0, cos α).
            let sc = Float::with_val(p, &s * &st) * &cp;
            let cc = Float::with_val(p, &c * &ct);
            let lobe_v = match lobe {
                Lobe::Phong | Lobe::PhongBrdf => {
                    let rv = Float::with_val(p, &sc + &cc);
                    if rv.cmp0().is_none_or(|o| o.is_le()) {
                        return Float::with_val(p, 0);
                    }
                    rv.pow(n)
                }
                _ => {
                    // N·H = (cos α + cos θ)/√(2(1 + L·V)).
                    let lv = Float::with_val(p, &cc - &sc);
                    let den = (Float::with_val(p, lv + 1u32) * 2u32).sqrt();
                    let nh = Float::with_val(p, &c + &ct) / den;
                    nh.pow(n)
                }
            };
            let w = matches!(lobe, Lobe::PhongBrdf | Lobe::BlinnPhongBrdf);
            if w { lobe_v * &ct } else { lobe_v }
        };
        // Phong's (R·V)₊ⁿ is zero beyond the great circle R·V = 0: stop the azimuth there,
        // cos φ = −cos α cos θ/(sin α sin θ), so that the integrand stays smooth.
        let phi_max = match lobe {
            Lobe::Phong | Lobe::PhongBrdf if !s.is_zero() && !st.is_zero() => {
                let k = -Float::with_val(p, &c * &ct) / Float::with_val(p, &s * &st);
                if k <= -1 {
                    pi.clone()
                } else {
                    Float::with_val(p, k.clamp(&-1i32, &1i32).acos_ref())
                }
            }
            _ => pi.clone(),
        };
        let q = tanh_sinh(&inner, &Float::with_val(p, 0), &phi_max, p, target);
        if !q.converged && !q.value.is_zero() {
            // Judged against E at the end, through `worst`.
            if !q.value.is_finite() && failed.get().is_none() {
                failed.set(Some(q.evaluations));
            }
        }
        // The inner error as it enters the outer integrand, times 2·sin θ: near the pole the
        // inner integral is large but its weight vanishes.
        let weighted = Float::with_val(p, &q.error * &st) * 2u32;
        let mut wst = worst.borrow_mut();
        if weighted > *wst {
            *wst = weighted;
        }
        // ×2 for φ ∈ [π, 2π]; × sin θ for dω.
        q.value * st * 2u32
    };
    let half_pi = Float::with_val(p, &pi / 2u32);
    let zero = Float::with_val(p, 0);
    let mut total = Float::with_val(p, 0);
    let mut err = Float::with_val(p, 0);
    // Split θ at the peak θ = α and, for Phong, where the clipping circle meets the horizon
    // azimuth (θ = π/2 − α): the outer integrand is smooth between.
    let mut cuts = vec![zero.clone(), half_pi.clone()];
    if !alpha.is_zero() {
        cuts.push(alpha.clone());
        if matches!(lobe, Lobe::Phong | Lobe::PhongBrdf) {
            cuts.push(Float::with_val(p, &half_pi - alpha));
        }
    }
    cuts.sort_by(|a, b| a.partial_cmp(b).expect("finite"));
    cuts.dedup();
    let pieces: Vec<(Float, Float)> = cuts
        .windows(2)
        .filter(|w| w[0] < w[1])
        .map(|w| (w[0].clone(), w[1].clone()))
        .collect();
    let mut qs = Vec::new();
    for (a, b) in pieces {
        let q = tanh_sinh(&outer, &a, &b, p, target);
        total += &q.value;
        qs.push(q);
    }
    for q in qs {
        err += &accept(q, &total, "over-V")?.error;
    }
    if let Some(evaluations) = failed.get() {
        return Err(Error::Quadrature {
            part: "over-V inner",
            source: NotConverged { evaluations },
        });
    }
    // Each inner error, weighted as it enters the outer integrand, over θ ∈ [0, π/2]: at most
    // (π/2)·worst. (The unweighted error times π counted the inner integrals next to the pole,
    // large but of vanishing weight, in full, and refused values near normal light that the two
    // routes do agree on.)
    err += Float::with_val(p, &*worst.borrow()) * &pi / 2u32;
    if !agrees(&err, &total, None, p.saturating_sub(20)) {
        return Err(Error::ErrorBoundTooLarge { part: "over-V" });
    }
    Ok((total, err))
}
