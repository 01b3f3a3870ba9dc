//! Phong lobes at oblique light: the lobe (R·V)₊ⁿ, times w = N·V for the BRDF form.
//!
//! **Closed form for integer n ≥ 0.** The lobe is non-zero on the lune A = {N·V ≥ 0, R·V ≥ 0}
//! (dihedral angle π − α, area 2(π − α)). With z = R·V, the spherical Laplacian gives
//! Δz^k = k(k−1)z^(k−2) − k(k+1)z^k, so by the divergence theorem
//! τ_k := ∫_A z^k dω = (k−1)/(k+1)·τ_(k−2) − 1/(k+1)·∮_∂A z^(k−1)(R·ν) ds,
//! ν the outward conormal. On the arc R·V = 0 the integrand vanishes for k ≥ 2; on the horizon
//! half-circle ν = −N, R·ν = −cos α and z = sin α·cos s, s ∈ [−π/2, π/2], so
//! τ_k = (k−1)/(k+1)·τ_(k−2) + cos α·sin^(k−1)α·H_(k−1)/(k+1), H_m = ∫_(−π/2)^(π/2) cos^m s ds,
//! from τ₀ = 2(π − α) and τ₁ = π(1 + cos α)/2. Phong: E = τₙ. Phong-BRDF: N = cos α·R + sin α·T,
//! and the field z^m·T_tan has divergence −(m+2)z^m(T·V), so ∫_A z^m (T·V) = sin^(m+1)α·H_m/(m+2)
//! and E = cos α·τ_(n+1) + sin^(n+2)α·H_n/(n+2). Every term is positive: no cancellation.
//!
//! **Any n, in R's frame.** V = cos ψ·R + sin ψ(cos χ·T + sin χ·B) has N·V = cos α·t +
//! sin α·√(1−t²)·cos χ with t = cos ψ, so the horizon clips χ to |χ| ≤ χ₀ = arccos(−cot α·t/√(1−t²))
//! for t < sin α and not at all above: E = ∫₀¹ tⁿ Φ(t) dt with Φ = 2χ₀ (Phong) or
//! 2χ₀ cos α·t + 2 sin α√(1−t²) sin χ₀ (BRDF), the full part t ∈ [sin α, 1] in closed form and the
//! clipped part by tanh–sinh.

use rug::Float;
use rug::float::Constant;
use rug::ops::Pow;

use super::Result;
use super::integrals::power_tail;
use crate::lobe::Lobe;
use crate::numeric::quadrature::tanh_sinh;
use crate::numeric::{Ball, Interval};

/// H_m = ∫_(−π/2)^(π/2) cos^m s ds for m = 0…k, enclosed: H₀ = π, H₁ = 2,
/// H_m = (m−1)/m·H_(m−2).
fn wallis(k: u32, prec: u32) -> Vec<Interval> {
    let int = |v: u32| Interval::point(Float::with_val(prec, v));
    let mut h = vec![Interval::pi(prec), int(2)];
    for m in 2..=k.max(1) {
        let v = h[m as usize - 2].mul(&int(m - 1)).div(&int(m));
        h.push(v);
    }
    h
}

/// An enclosure of E(α) in closed form for integer n ≥ 0, at `prec` bits, for every α in the ball
/// `alpha`, by the recurrence of the module docs in interval arithmetic on the ball's interval (α
/// may carry more bits than `prec`, so that sin α and cos α are tight). Every term is positive:
/// the enclosure stays a few ulps per step wide.
///
/// ```
/// use brdfnorm::albedo::{phong::closed, radians_ball};
/// use brdfnorm::lobe::Lobe;
/// use rug::Float;
/// use rug::float::Constant;
/// // Phong n = 0 is the lune's area 2(π − α); at α = 30°, 5π/3.
/// let e = closed(Lobe::Phong, 0, &radians_ball(30.0, 128), 128);
/// assert!(e.contains(&(Float::with_val(300, Constant::Pi) * 5u32 / 3u32)));
/// ```
pub fn closed(lobe: Lobe, n: u32, alpha: &Ball, prec: u32) -> Interval {
    let p = prec;
    let a = alpha.to_interval();
    let (s, c) = a.sin_cos_quarter();
    let (s, c, a) = (s.with_prec(p), c.with_prec(p), a.with_prec(p));
    let top = if lobe == Lobe::PhongBrdf { n + 1 } else { n };
    let h = wallis(top, p);
    let pi = Interval::pi(p);
    let int = |v: u32| Interval::point(Float::with_val(p, v));
    let mut tau = vec![pi.sub(&a).mul_pow2(1), c.add(&int(1)).mul(&pi).mul_pow2(-1)];
    let mut s_pow = int(1); // sin^(k−1) α
    for k in 2..=top {
        s_pow = s_pow.mul(&s);
        let boundary = c.mul(&s_pow).mul(&h[k as usize - 1]).div(&int(k + 1));
        let v = tau[k as usize - 2]
            .mul(&int(k - 1))
            .div(&int(k + 1))
            .add(&boundary);
        tau.push(v);
    }
    match lobe {
        Lobe::PhongBrdf => {
            let sn2 = s.powu(n + 2);
            c.mul(&tau[top as usize])
                .add(&sn2.mul(&h[n as usize]).div(&int(n + 2)))
        }
        _ => tau[n as usize].clone(),
    }
}

/// E(α) in the frame of R for any n in the domain (computation (b) for integer n), with the
/// quadrature's error claim.
///
/// # Errors
/// n outside the domain, or a quadrature that does not converge.
pub fn r_frame(lobe: Lobe, n: &Float, alpha: &Float) -> Result<(Float, Float)> {
    let p = n.prec();
    let brdf = lobe == Lobe::PhongBrdf;
    let (s, c) = (
        Float::with_val(p, alpha.sin_ref()),
        Float::with_val(p, alpha.cos_ref()),
    );
    let two_pi = Float::with_val(p, Constant::Pi) * 2u32;
    // Full part: 2π∫ₛ¹ tⁿ (Phong) or 2π cos α ∫ₛ¹ tⁿ⁺¹ (BRDF).
    let full = if brdf {
        let n1 = Float::with_val(p, n + 1u32);
        Float::with_val(p, &two_pi * &c) * power_tail(&s, &n1)
    } else {
        Float::with_val(p, &two_pi * power_tail(&s, n))
    };
    if s.is_zero() {
        return Ok((full, Float::with_val(p, 0)));
    }
    let cot = Float::with_val(p, &c / &s);
    let f = |t: &Float| -> Float {
        let root = Float::with_val(p, 1u32 - Float::with_val(p, t * t)).sqrt();
        let mu = Float::with_val(p, -Float::with_val(p, &cot * t) / &root).clamp(&-1i32, &1i32);
        let chi = Float::with_val(p, mu.acos_ref());
        let tn = Float::with_val(p, t.pow(n));
        let phi = if brdf {
            let sin_chi = Float::with_val(p, 1u32 - Float::with_val(p, &mu * &mu)).sqrt();
            Float::with_val(p, &chi * &c) * t * 2u32
                + Float::with_val(p, &s * &root) * sin_chi * 2u32
        } else {
            chi * 2u32
        };
        tn * phi
    };
    let q = tanh_sinh(&f, &Float::with_val(p, 0), &s, p, p.saturating_sub(16));
    let total = Float::with_val(p, &full + &q.value);
    let q = super::integrals::accept(q, &total, "Phong R-frame")?;
    Ok((total, q.error))
}

/// E(α) for any real n of the lobe's domain by Mallett and Yuksel's closed forms
/// ("Constant-Time Energy-Normalization for the Phong Specular BRDFs", The Visual Computer 2020;
/// docs/math.md, § Directional energy), with h = n/2, s = sin α, c = cos α and the incomplete
/// beta function (summed by the series of `albedo/incomplete_beta.rs`):
///
/// - `phong`: E = [2π − √π·Γ(h+1)/Γ(h+½)·B(s²; h+½, ½)]/(n+1);
/// - `phong-brdf`: E = [2πc + √π·Γ(h+½)/Γ(h+1)·(sⁿ − c·h·B(s²; h, ½))]/(n+2).
///
/// Above s² = ½ the reflection B(x; a, ½) = B(a, ½) − B(1−x; ½, a) turns both into sums of
/// positive terms — E = [π + √π·Γ(h+1)/Γ(h+½)·B(c²; ½, h+½)]/(n+1) and
/// E = [πc + √π·Γ(h+½)/Γ(h+1)·(sⁿ + c·h·B(c²; ½, h))]/(n+2) — because √π·Γ(a)/Γ(a+½)·B(a, ½)
/// is exactly π. Works at `n`'s precision (α may carry more). Returns the value and a bound on
/// its error: the series' tail and rounding bounds carried through, plus 4|n| + 16 ulps of every
/// term that joins a sum (sⁿ and x^a with s and x = s² each within an ulp move by |n| ulps).
///
/// # Errors
/// [`super::Error::ObliqueDiverges`] for `phong-brdf` at α > 0 and n ≤ −1, where E(α) = ∞.
///
/// ```
/// use brdfnorm::albedo::phong::{closed, mallett_yuksel};
/// use brdfnorm::lobe::Lobe;
/// use brdfnorm::numeric::Ball;
/// use rug::Float;
/// // At integer n it agrees with the recurrence of `closed`, an independent route.
/// let (p, a) = (128, Float::with_val(128, 0.7));
/// for lobe in [Lobe::Phong, Lobe::PhongBrdf] {
///     let (e, err) = mallett_yuksel(lobe, &Float::with_val(p, 7), &a).unwrap();
///     let r = closed(lobe, 7, &Ball::exact(a.clone()), p);
///     assert!(err < 1e-34 && Float::with_val(p, &e - r.mid()).abs() <= err + r.radius());
/// }
/// ```
pub fn mallett_yuksel(lobe: Lobe, n: &Float, alpha: &Float) -> Result<(Float, Float)> {
    use super::incomplete_beta::{a_times_beta, beta_half_first};
    let p = n.prec();
    let brdf = lobe == Lobe::PhongBrdf;
    let pi = Float::with_val(p, Constant::Pi);
    let denom = Float::with_val(p, n + if brdf { 2u32 } else { 1u32 });
    let weight = Float::with_val(p, n.abs_ref()) * 4u32 + 16u32;
    let ulps = |v: &Float| (Float::with_val(p, v.abs_ref()) * &weight) >> p;
    if alpha.is_zero() {
        let e = Float::with_val(p, &pi * 2u32) / &denom;
        let err = ulps(&e);
        return Ok((e, err));
    }
    if brdf && *n <= -1 {
        return Err(super::Error::ObliqueDiverges {
            lobe,
            n: n.to_f64().to_string(),
        });
    }
    let (s, c) = (
        Float::with_val(p, alpha.sin_ref()),
        Float::with_val(p, alpha.cos_ref()),
    );
    let x = Float::with_val(p, &s * &s);
    let y = Float::with_val(p, &c * &c);
    let h = Float::with_val(p, n / 2u32);
    let half = Float::with_val(p, &h + 0.5);
    let h1 = Float::with_val(p, &h + 1u32);
    // √π·Γ(h+1)/Γ(h+½) (phong) or its inverse times √π (BRDF), each Γ within an ulp.
    let sqrt_pi = Float::with_val(p, pi.sqrt_ref());
    let ratio = Float::with_val(p, h1.gamma_ref()) / Float::with_val(p, half.gamma_ref());
    let (value, err) = if !brdf {
        let g = Float::with_val(p, &sqrt_pi * &ratio);
        if x <= 0.5 {
            let b = a_times_beta(&x, &half);
            let term = Float::with_val(p, &g * &b.value) / &half;
            let err = Float::with_val(p, &g * &b.error) / &half + ulps(&term) + ulps(&pi);
            (Float::with_val(p, &pi * 2u32) - term, err)
        } else {
            let b = beta_half_first(&y, &half);
            let term = Float::with_val(p, &g * &b.value);
            let err = Float::with_val(p, &g * &b.error) + ulps(&term) + ulps(&pi);
            (Float::with_val(p, &pi + &term), err)
        }
    } else {
        let g = Float::with_val(p, &sqrt_pi / &ratio);
        let sn = Float::with_val(p, s.pow(n));
        let (inner, inner_err) = if x <= 0.5 {
            let b = a_times_beta(&x, &h);
            let cb = Float::with_val(p, &c * &b.value);
            let err = Float::with_val(p, &c * &b.error) + ulps(&cb) + ulps(&sn);
            (Float::with_val(p, &sn - &cb), err)
        } else {
            let b = beta_half_first(&y, &h);
            let chb = Float::with_val(p, &c * &h) * &b.value;
            let err = Float::with_val(p, &c * &h).abs() * &b.error + ulps(&chb) + ulps(&sn);
            (Float::with_val(p, &sn + &chb), err)
        };
        let head = if x <= 0.5 {
            Float::with_val(p, &pi * &c) * 2u32
        } else {
            Float::with_val(p, &pi * &c)
        };
        let term = Float::with_val(p, &g * &inner);
        let err = Float::with_val(p, &g * &inner_err) + ulps(&term) + ulps(&head);
        (head + term, err)
    };
    let e = Float::with_val(p, &value / &denom);
    let err = Float::with_val(p, &err / denom.abs()) + ulps(&e);
    Ok((e, err))
}
