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

use super::integrals::{accept, power_tail};
use super::{Error, Result};
use crate::lobe::Lobe;
use crate::numeric::quadrature::{
    NotConverged, agrees, gauss_legendre_adaptive, gauss_legendre_mp, tanh_sinh,
};

/// E(α) over the half vector at `n`'s precision (α may carry more), with an error claim: the
/// adaptive Gauss–Legendre estimate of the clipped band (an estimate, see
/// [`gauss_legendre_adaptive`]) plus the rounding. The band never fails to converge on a valid
/// input: a band limited by rounding, or one that would need more than 2¹² bisections, returns
/// its (large) claim, and the caller's Ziv loop raises the precision.
///
/// # Errors
/// A value that is not finite (none is known).
pub fn h_frame(lobe: Lobe, n: &Float, alpha: &Float) -> Result<(Float, Float)> {
    let p = n.prec();
    let brdf = lobe == Lobe::BlinnPhongBrdf;
    let (s, c) = (
        Float::with_val(p, alpha.sin_ref()),
        Float::with_val(p, alpha.cos_ref()),
    );
    let pi = Float::with_val(p, Constant::Pi);
    let u_hi = (Float::with_val(p, &s + 1u32) / 2u32).sqrt();
    // Full azimuth: ∫(a cos φ + b) = 2πb, ∫(·)² = πa² + 2πb².
    //   w = 1:    4·2πcu                    → 8πc ∫ u^(n+1)
    //   w = N·V:  4(2u(πa² + 2πb²) − 2πcb)  → 8π[(s² − c²)∫u^(n+1) + (2c² − s²)∫u^(n+3)]
    let tail = |k: u32| power_tail(&u_hi, &Float::with_val(p, n + k));
    // With the size of its terms, for the rounding claim: near grazing light the two BRDF terms
    // cancel to a small fraction of either.
    let (full, full_size) = if brdf {
        let (s2, c2) = (Float::with_val(p, &s * &s), Float::with_val(p, &c * &c));
        let (t1, t3) = (tail(1), tail(3));
        let lin = Float::with_val(p, &s2 - &c2) * &t1;
        let cub = (Float::with_val(p, &c2 * 2u32) - &s2) * &t3;
        let size =
            Float::with_val(p, &s2 + &c2) * &t1 + (Float::with_val(p, &c2 * 2u32) + &s2) * &t3;
        let eight_pi = Float::with_val(p, &pi * 8u32);
        (Float::with_val(p, &eight_pi * (lin + cub)), eight_pi * size)
    } else {
        let v = Float::with_val(p, &pi * 8u32) * &c * tail(1);
        (v.clone(), v)
    };
    // u^(n−1) (or the tails' u^(n+k)) with u within an ulp moves by |n| ulps; the rest by a few.
    let weight = Float::with_val(p, n.abs_ref()) * 4u32 + 32u32;
    if s.is_zero() {
        let rounding = Float::with_val(p, &full_size * &weight) >> p;
        return Ok((full, rounding));
    }
    // The clipped band u ∈ [u_lo, u_hi], i.e. v = 2u² − 1 ∈ [−s, s], in θ with v = −s·cos θ:
    // 1 − κ² = sin²θ/(1 − v²), so sin φ₀ = sin θ/√(1 − v²), cos φ₀ = c·cos θ/√(1 − v²) and
    // φ₀ = atan2(sin θ, c·cos θ); with du = s·sin θ dθ/(4u) the integrand is analytic on
    // [0, π] (the square roots at u_lo and u_hi are gone), its nearest singularities the zeros
    // of 1 − v² and of 1 + v at distance about cos α off the ends.
    // 1 ± v = (1 − s) + 2s·sin²(θ/2) or cos²(θ/2), with 1 − s = c²/(1 + s): near grazing light
    // 1 − s is tiny, and 1 − s·cos θ computed as written would lose log₂(1/(1 − s)) bits just
    // where u^(n−1) is largest for n < 1.
    let one_minus_s = Float::with_val(p, &c * &c) / Float::with_val(p, &s + 1u32);
    let two_s = Float::with_val(p, &s * 2u32);
    let g = |th: &Float| -> Float {
        let half_th = Float::with_val(p, th / 2u32);
        let (sh, ch) = (
            Float::with_val(p, half_th.sin_ref()),
            Float::with_val(p, half_th.cos_ref()),
        );
        let st = Float::with_val(p, &sh * &ch) * 2u32;
        let ct = Float::with_val(p, &ch * &ch) - Float::with_val(p, &sh * &sh);
        let one_plus_v = Float::with_val(p, &sh * &sh) * &two_s + &one_minus_s;
        let one_minus_v = Float::with_val(p, &ch * &ch) * &two_s + &one_minus_s;
        let u = (Float::with_val(p, &one_plus_v / 2u32)).sqrt();
        let root = (Float::with_val(p, &one_minus_v / 2u32)).sqrt();
        let d = Float::with_val(p, &one_plus_v * &one_minus_v).sqrt();
        let cct = Float::with_val(p, &c * &ct);
        let sin0 = Float::with_val(p, &st / &d);
        let phi0 = Float::with_val(p, st.atan2_ref(&cct));
        let a = Float::with_val(p, &s * &root);
        let b = Float::with_val(p, &c * &u);
        let q1 = Float::with_val(p, &a * &sin0) * 2u32 + Float::with_val(p, &b * &phi0) * 2u32;
        let inner = if brdf {
            let cos0 = Float::with_val(p, &cct / &d);
            let q2 = Float::with_val(p, &a * &a) * (Float::with_val(p, &sin0 * &cos0) + &phi0)
                + Float::with_val(p, &a * &b) * &sin0 * 4u32
                + Float::with_val(p, &b * &b) * &phi0 * 2u32;
            (Float::with_val(p, q2 * &u) * 2u32 - Float::with_val(p, &c * &q1)) * 4u32
        } else {
            q1 * 4u32
        };
        let un1 = Float::with_val(p, (&u).pow(Float::with_val(p, n - 1u32)));
        un1 * inner * &s * st / 4u32
    };
    let zero = Float::with_val(p, 0);
    // The band is a fraction of E that vanishes as α → 0; the tolerance is relative to E, of
    // which the closed part and a first pass give the size.
    let scale = {
        let rough = gauss_legendre_mp(&g, &zero, &pi, 8, p, 8).value;
        Float::with_val(p, &full + rough.abs())
    };
    let tol = scale >> p.saturating_sub(12);
    // u^(n−1) at a node whose u is within an ulp is within |n − 1| ulps (and a few more for the
    // rest): the rounding floor of every panel.
    let noise = n.to_f64().abs().min(f64::from(u32::MAX / 8)) as u32 * 4 + 32;
    let q = gauss_legendre_adaptive(&g, &zero, &pi, panel_order(p), p, &tol, noise, 1 << 12);
    let total = Float::with_val(p, &full + &q.value);
    if !total.is_finite() {
        return Err(Error::Quadrature {
            part: "half-vector",
            source: NotConverged {
                evaluations: q.evaluations,
            },
        });
    }
    let rounding = ((Float::with_val(p, total.abs_ref()) + full_size) * weight) >> p;
    Ok((total, q.error + rounding))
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

/// The Gauss–Legendre panel order at `prec` bits. Bisection towards a singularity at distance d
/// off an end leaves panels [h, 2h] that see it at about 1.5 half-widths, where the k-point
/// rule's error is about 5.8^(−2k): k = prec/3 settles such a panel at prec bits, so the graded
/// mesh ends after log₂(π/d) levels (with prec/6 it never quite did, at n < 0 near grazing).
fn panel_order(prec: u32) -> usize {
    (prec as usize / 3).clamp(12, 160)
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
        let mut wst = worst.borrow_mut();
        if q.error > *wst {
            *wst = q.error.clone();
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
    // Each inner error, integrated over θ ∈ [0, π/2] with weight ≤ 2: at most π·worst.
    err += Float::with_val(p, &*worst.borrow()) * &pi;
    if !agrees(&err, &total, None, p.saturating_sub(20)) {
        return Err(Error::ErrorBoundTooLarge { part: "over-V" });
    }
    Ok((total, err))
}
