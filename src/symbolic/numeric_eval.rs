//! The numeric evaluation of an expression at a real n: constants in MPFR, integrals by tanh–sinh
//! quadrature in their own variable (θ-integrals are not converted to t, so this route shares
//! nothing with the symbolic and exact ones), measured from exact endpoints.

use rug::float::Constant;
use rug::ops::Pow;
use rug::{Float, Rational};

use super::affine::Affine;
use super::constant::Closed;
use super::expr::{Expr, NotApplicable, sin_theta};
use super::substitution::Surd;
use super::substitution::{At, Reduced};
use super::term::{Atom, Bound, Integrand, Var};
use crate::numeric::quadrature::integrate;

impl Expr {
    /// The value at real n as a float of `prec` bits (integrals by tanh–sinh in their own
    /// variable: θ-integrals are not converted to t, so this shares nothing with the other two).
    ///
    /// # Errors
    /// [`NotApplicable`] at a pole, or where quadrature does not converge.
    ///
    /// ```
    /// use brdfnorm::symbolic::{Affine, Atom, Bound, Closed, Expr, Integrand, Var};
    /// // I = ∫₀^{π/2} cosⁿθ·sin θ dθ, the integral of Derivation 1: 1/(n+1) for n > −1.
    /// let pows = [(Atom::Cos, Affine::n()), (Atom::Sin, Affine::constant(1))];
    /// let f = Integrand::monomial(Var::Theta, Closed::int(1), &pows);
    /// let i = Expr::Integral { f, lo: Bound::Zero, hi: Bound::HalfPi };
    /// use rug::Rational;
    /// // 1/(n+1) at n = 1/2: 2/3, by tanh–sinh in θ.
    /// let v = i.eval_numeric(&Rational::from((1, 2)), 128).unwrap();
    /// assert!((v - rug::Float::with_val(128, 2) / 3u32).abs() < 1e-30);
    /// ```
    pub fn eval_numeric(&self, n: &Rational, prec: u32) -> Result<Float, NotApplicable> {
        let here = || n.to_string();
        Ok(match self {
            Expr::Const(c) => c
                .eval_float(n, prec)
                .ok_or_else(|| NotApplicable::DivisionByZero(here()))?,
            Expr::Sum(v) => {
                let mut acc = Float::with_val(prec, 0);
                for e in v {
                    acc += e.eval_numeric(n, prec)?;
                }
                acc
            }
            Expr::Prod(v) => {
                let mut acc = Float::with_val(prec, 1);
                for e in v {
                    acc *= e.eval_numeric(n, prec)?;
                }
                acc
            }
            Expr::Quot(a, b) => {
                let d = b.eval_numeric(n, prec)?;
                if d.is_zero() {
                    return Err(NotApplicable::DivisionByZero(here()));
                }
                a.eval_numeric(n, prec)? / d
            }
            Expr::Neg(a) => -a.eval_numeric(n, prec)?,
            Expr::Integral { f, lo, hi } => integral_numeric(f, *lo, *hi, n, prec)?,
            Expr::Double(f) => {
                Float::with_val(prec, Constant::Pi)
                    * 2u32
                    * integral_numeric(f, Bound::Zero, Bound::HalfPi, n, prec)?
            }
            Expr::Hemisphere(f) => {
                let with_sin = f.mul(&sin_theta());
                Float::with_val(prec, Constant::Pi)
                    * 2u32
                    * integral_numeric(&with_sin, Bound::Zero, Bound::HalfPi, n, prec)?
            }
            Expr::Bracket { f, lo, hi } => {
                let at = |b: Bound| eval_integrand(f, &bound_float(b, prec), n, prec);
                at(*hi) - at(*lo)
            }
            Expr::Named(_, e) => e.eval_numeric(n, prec)?,
            Expr::Reduced(r) => reduced_numeric(r, n, prec)?,
            Expr::Evaluated(b) => {
                let at = |p: &At| form_float_at(&b.form, p, n, prec);
                at(&b.hi)? - at(&b.lo)?
            }
        })
    }
}

fn bound_float(b: Bound, prec: u32) -> Float {
    match b {
        Bound::Zero => Float::with_val(prec, 0),
        Bound::One => Float::with_val(prec, 1),
        Bound::HalfPi => Float::with_val(prec, Constant::Pi) / 2u32,
        Bound::TwoPi => Float::with_val(prec, Constant::Pi) * 2u32,
    }
}

/// f(x) at real n, directly from the atoms (cos, sin and powers in MPFR).
fn eval_integrand(f: &Integrand, x: &Float, n: &Rational, prec: u32) -> Float {
    at_or_nan(AtN::new(f, n, prec).as_ref(), x, prec)
}

/// f(x) from the integrand at n, NaN where a coefficient has a pole at n.
fn at_or_nan(g: Option<&AtN>, x: &Float, prec: u32) -> Float {
    g.map_or_else(|| Float::with_val(prec, f64::NAN), |g| g.at(x))
}

/// An integrand with n fixed: each term's coefficient and exponents evaluated once, so that a
/// quadrature's hundreds of nodes pay only for the powers of cos, sin and t (the coefficients
/// are rational functions of n times π and 2^(an+b): most of the work, and the same at every
/// node).
struct AtN {
    prec: u32,
    terms: Vec<(Float, Vec<(Atom, Float)>)>,
}

impl AtN {
    /// `None` where a coefficient has a pole at n.
    fn new(f: &Integrand, n: &Rational, prec: u32) -> Option<AtN> {
        let mut terms = Vec::new();
        for (p, c) in f.terms() {
            let v = c.eval_float(n, prec)?;
            let pows = p
                .iter()
                .map(|(a, e)| (*a, Float::with_val(prec, e.eval(n))))
                .collect();
            terms.push((v, pows));
        }
        Some(AtN { prec, terms })
    }

    fn at(&self, x: &Float) -> Float {
        let prec = self.prec;
        let cos = std::cell::OnceCell::new();
        let cos = || {
            cos.get_or_init(|| Float::with_val(prec, x.cos_ref()))
                .clone()
        };
        let mut acc = Float::with_val(prec, 0);
        for (c, pows) in &self.terms {
            let mut v = c.clone();
            for (a, ev) in pows {
                let base = match a {
                    Atom::Cos => cos(),
                    Atom::Sin => Float::with_val(prec, x.sin_ref()),
                    Atom::CosHalf => {
                        Float::with_val(prec, Float::with_val(prec, x / 2u32).cos_ref())
                    }
                    Atom::HalfOnePlusCos => (cos() + 1u32) / 2u32,
                    Atom::T => x.clone(),
                    Atom::HalfOnePlusT => Float::with_val(prec, x + 1u32) / 2u32,
                };
                let base = base.max(&Float::with_val(prec, 0));
                v *= if base.is_zero() {
                    if ev.is_zero() {
                        Float::with_val(prec, 1)
                    } else {
                        base
                    }
                } else {
                    base.pow(ev)
                };
            }
            acc += v;
        }
        acc
    }
}

fn integral_numeric(
    f: &Integrand,
    lo: Bound,
    hi: Bound,
    n: &Rational,
    prec: u32,
) -> Result<Float, NotApplicable> {
    if f.var() == Var::Phi {
        // φ-integrands are constants in φ.
        let width = bound_float(hi, prec) - bound_float(lo, prec);
        return Ok(eval_integrand(f, &Float::with_val(prec, 0), n, prec) * width);
    }
    let (a, b) = (bound_float(lo, prec), bound_float(hi, prec));
    let at_n = AtN::new(f, n, prec);
    let g = |x: &Float| at_or_nan(at_n.as_ref(), x, prec);
    integrate(&g, &a, &b, prec, prec.saturating_sub(24), None).map_err(|source| {
        NotApplicable::NotConverged {
            n: n.to_string(),
            source,
        }
    })
}

/// b^e, with a base that the class guarantees to be ≥ 0 on the interval clamped at 0 when the
/// exponent is not an integer (rounding can push cos(π/2) below 0), and 0^e = 0 for e > 0.
fn float_pow(base: Float, e: &Rational, prec: u32) -> Float {
    if *e.denom() == 1
        && let Some(k) = e.numer().to_i32()
    {
        return base.pow(k);
    }
    let base = base.max(&Float::with_val(prec, 0));
    if base.is_zero() {
        return if e.cmp0().is_gt() {
            base
        } else if e.is_zero() {
            Float::with_val(prec, 1)
        } else {
            Float::with_val(prec, f64::INFINITY)
        };
    }
    base.pow(&Float::with_val(prec, e))
}

/// F at a point of the class, from the exact value of each base (so cos(π/2) is 0, not a tiny
/// number of either sign).
fn form_float_at(
    f: &super::substitution::Form,
    p: &At,
    n: &Rational,
    prec: u32,
) -> Result<Float, NotApplicable> {
    let mut acc = Float::with_val(prec, 0);
    for (pw, c) in f.terms() {
        let mut v = c
            .eval_float(n, prec)
            .ok_or_else(|| NotApplicable::DivisionByZero(n.to_string()))?;
        for (b, e) in pw {
            let z = super::substitution::base_at(b, p).map_err(NotApplicable::OutOfClass)?;
            let (a, r2) = z.float_parts(prec);
            let base = a + r2;
            let ev = e.eval(n);
            if base.is_zero() && ev.cmp0().is_le() && !ev.is_zero() {
                return Err(NotApplicable::DivisionByZero(n.to_string()));
            }
            v *= float_pow(base, &ev, prec);
        }
        acc += v;
    }
    Ok(acc)
}

/// A base of the integrand measured from an exact endpoint e: its value there and how it
/// changes over a distance s, precomputed once per quadrature.
enum FromEnd {
    /// a + b·(w + ds): `at` = a + b·w exactly.
    Lin { at: Float, b: Rational },
    /// a + b·trig(k(x + ds)) with c₀ = cos kx, s₀ = sin kx exactly; `sine` for sin.
    Trig {
        a: Rational,
        b: Rational,
        k: Rational,
        c0: Float,
        s0: Float,
        sine: bool,
    },
}

fn from_end(b: &super::substitution::Base, e: &At, prec: u32) -> FromEnd {
    use super::substitution::{Base, cos_pi, sin_pi};
    let exact = |z: Surd| {
        let (a, b) = z.float_parts(prec);
        a + b
    };
    match (b, e) {
        (Base::Lin(a, bb), At::Plain(w)) => FromEnd::Lin {
            at: exact(w.scale(bb).add(&Surd::rational(a.clone()))),
            b: bb.clone(),
        },
        (Base::Lin(a, bb), At::Angle(r)) => FromEnd::Lin {
            at: Float::with_val(prec, Constant::Pi) * Float::with_val(prec, r) * bb + a,
            b: bb.clone(),
        },
        (Base::Cos(a, bb, k) | Base::Sin(a, bb, k), e) => {
            let r = match e {
                At::Angle(r) => r.clone(),
                At::Plain(_) => Rational::new(),
            };
            let x = Rational::from(k * &r);
            let (c0, s0) = match (cos_pi(&x), sin_pi(&x)) {
                (Some(c0), Some(s0)) => (exact(c0), exact(s0)),
                _ => {
                    let t = Float::with_val(prec, Constant::Pi) * Float::with_val(prec, &x);
                    (
                        Float::with_val(prec, t.cos_ref()),
                        Float::with_val(prec, t.sin_ref()),
                    )
                }
            };
            FromEnd::Trig {
                a: a.clone(),
                b: bb.clone(),
                k: k.clone(),
                c0,
                s0,
                sine: matches!(b, Base::Sin(..)),
            }
        }
    }
}

/// The integrand at distance s from an exact endpoint, in direction dir: every base is its exact
/// value at the endpoint plus the change over s (cos(k(e ± s)) by the addition formula), so that
/// nodes a few ulps from the endpoint keep their relative accuracy — what tanh–sinh needs for an
/// integrable endpoint singularity such as cos^(−1/2)θ at π/2.
fn form_float_from(
    terms: &[(Closed, Vec<(FromEnd, Affine)>)],
    dir: i32,
    s: &Float,
    n: &Rational,
    prec: u32,
) -> Float {
    let ds = Float::with_val(prec, s * dir);
    let mut acc = Float::with_val(prec, 0);
    for (c, bases) in terms {
        let Some(mut v) = c.eval_float(n, prec) else {
            return Float::with_val(prec, f64::NAN);
        };
        for (b, ex) in bases {
            let base = match b {
                FromEnd::Lin { at, b } => Float::with_val(prec, &ds * b) + at,
                FromEnd::Trig {
                    a,
                    b,
                    k,
                    c0,
                    s0,
                    sine,
                } => {
                    let kd = Float::with_val(prec, &ds * k);
                    let (sd, cd) = kd.sin_cos(Float::new(prec));
                    let t = if *sine {
                        Float::with_val(prec, s0 * &cd) + Float::with_val(prec, c0 * &sd)
                    } else {
                        Float::with_val(prec, c0 * &cd) - Float::with_val(prec, s0 * &sd)
                    };
                    t * b + a
                }
            };
            v *= float_pow(base, &ex.eval(n), prec);
        }
        acc += v;
    }
    acc
}

fn reduced_numeric(r: &Reduced, n: &Rational, prec: u32) -> Result<Float, NotApplicable> {
    let a = r.lo.eval_float(n, prec).ok_or(NotApplicable::Bound)?;
    let b = r.hi.eval_float(n, prec).ok_or(NotApplicable::Bound)?;
    let dir = if a <= b { 1 } else { -1 };
    let half = Float::with_val(prec, &b - &a).abs() / 2u32;
    if half.is_zero() {
        return Ok(Float::with_val(prec, 0));
    }
    // The check compares D = prec/3.32 − 20 digits: 15 guard digits suffice for the value.
    let target = prec.saturating_sub(50);
    let zero = Float::with_val(prec, 0);
    let vanishes = |e: &At| {
        r.form.terms().any(|(p, _)| {
            p.keys()
                .any(|b| super::substitution::base_at(b, e).is_ok_and(|z| z.is_zero()))
        })
    };
    let halves: Vec<(&At, i32, Float)> = if vanishes(&r.ends.1) {
        // A base vanishing at the upper end: each half measured from its own endpoint.
        vec![(&r.ends.0, dir, half.clone()), (&r.ends.1, -dir, half)]
    } else {
        vec![(&r.ends.0, dir, half * 2u32)]
    };
    let mut total = Float::with_val(prec, 0);
    for (end, d, len) in halves {
        let terms: Vec<(Closed, Vec<(FromEnd, Affine)>)> = r
            .form
            .terms()
            .map(|(p, c)| {
                (
                    c.clone(),
                    p.iter()
                        .map(|(b, e)| (from_end(b, end, prec), e.clone()))
                        .collect(),
                )
            })
            .collect();
        let g = |s: &Float| form_float_from(&terms, d, s, n, prec);
        total += integrate(&g, &zero, &len, prec, target, None).map_err(|source| {
            NotApplicable::NotConverged {
                n: n.to_string(),
                source,
            }
        })?;
    }
    Ok(if dir < 0 { -total } else { total })
}
