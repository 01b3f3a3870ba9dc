//! From parsed syntax to the kernel's class ([`Expr`]), and a direct numeric evaluation for what
//! falls outside it.

use std::collections::HashMap;

use rug::float::Constant;
use rug::ops::Pow;
use rug::{Float, Rational};

use super::parser::{Ast, Func, subst_var};
use crate::numeric::quadrature;
use crate::symbolic::substitution::{
    At, Base, Bounds, Evaluated, Form, Reduced, as_pi_multiple, as_surd, cos_pi, pow2_exponent,
    reduce, sin_pi, surd_closed,
};
use crate::symbolic::{Affine, Closed, Expr, OutOfClass};

/// The largest integer power expanded by repeated multiplication, and the largest constant in an
/// exponent: bounds that keep every input's cost small.
const MAX_INT_POWER: i64 = 64;
const MAX_EXPONENT: i64 = 100_000;

fn out(msg: impl Into<String>) -> OutOfClass {
    OutOfClass(msg.into())
}

/// Claims by name, as lowered expressions (for `Expr::Named`).
pub type Names = HashMap<String, Expr>;

/// Lowers a value (no free integration variable) into the class.
///
/// # Errors
/// [`OutOfClass`] when the expression leaves the class (the caller checks it numerically).
pub fn lower(a: &Ast, names: &Names) -> Result<Expr, OutOfClass> {
    Ok(match a {
        Ast::Num(_) | Ast::Pi => Expr::c(lower_closed(a)?),
        Ast::Var(v) if v == "n" => Expr::c(lower_closed(a)?),
        Ast::Var(v) => match names.get(v) {
            Some(e) => Expr::Named(v.clone(), Box::new(e.clone())),
            None => return Err(out(format!("'{v}' is free outside an integral"))),
        },
        Ast::Neg(x) => Expr::Neg(Box::new(lower(x, names)?)),
        Ast::Add(x, y) => Expr::Sum(vec![lower(x, names)?, lower(y, names)?]),
        Ast::Sub(x, y) => Expr::minus(lower(x, names)?, lower(y, names)?),
        Ast::Mul(x, y) => Expr::prod(vec![lower(x, names)?, lower(y, names)?]),
        Ast::Div(x, y) => Expr::Quot(Box::new(lower(x, names)?), Box::new(lower(y, names)?)),
        Ast::Pow(b, e) => {
            if let Ok(c) = lower_closed(a) {
                return Ok(Expr::c(c));
            }
            let k = const_int(e)
                .ok_or_else(|| out("a power with a non-integer exponent of a non-constant"))?;
            if k.abs() > MAX_INT_POWER {
                return Err(out(format!("power {k} is larger than {MAX_INT_POWER}")));
            }
            let base = lower(b, names)?;
            let p = Expr::prod(vec![base; k.unsigned_abs() as usize]);
            if k >= 0 {
                p
            } else {
                Expr::Quot(Box::new(Expr::c(Closed::int(1))), Box::new(p))
            }
        }
        Ast::Call(..) => Expr::c(lower_closed(a)?),
        Ast::Int { body, var, lo, hi } => lower_integral(body, var, lo, hi, names)?,
        Ast::Hemisphere(body) => {
            // ∫_Ω f dω = ∫_0^{2π} ∫_0^{π/2} f sin θ dθ dφ
            let theta = || Box::new(Ast::Var("θ".into()));
            let inner = Ast::Int {
                body: Box::new(Ast::Mul(
                    body.clone(),
                    Box::new(Ast::Call(Func::Sin, theta())),
                )),
                var: "θ".into(),
                lo: Box::new(Ast::Num(Rational::new())),
                hi: Box::new(Ast::Div(
                    Box::new(Ast::Pi),
                    Box::new(Ast::Num(Rational::from(2))),
                )),
            };
            lower_integral(
                &inner,
                "φ",
                &Ast::Num(Rational::new()),
                &Ast::Mul(Box::new(Ast::Num(Rational::from(2))), Box::new(Ast::Pi)),
                names,
            )?
        }
        Ast::Bracket { body, var, lo, hi } => {
            let v = match var {
                Some(v) => v.clone(),
                None => {
                    let mut free = Vec::new();
                    free_vars(body, names, &mut free);
                    match free.as_slice() {
                        [] => return Ok(Expr::c(Closed::zero())),
                        [v] => v.clone(),
                        _ => {
                            return Err(out(format!(
                                "a bracket in several variables ({}): write [F]_{{x=a}}^{{b}}",
                                free.join(", ")
                            )));
                        }
                    }
                }
            };
            let form = form_of(body, &v)?;
            if form.as_constant().is_some() {
                return Ok(Expr::c(Closed::zero()));
            }
            let at = |x: &Ast| -> Result<At, OutOfClass> {
                let c = lower_closed(x).map_err(|_| out("a bound outside the class"))?;
                point(&form, &c)
            };
            let (lo, hi) = (at(lo)?, at(hi)?);
            let e = Evaluated::new(form, v, lo, hi);
            if let Err(why) = &e.value {
                return Err(why.clone());
            }
            Expr::Evaluated(Box::new(e))
        }
    })
}

/// Whether the expression mentions the variable `v` (iteratively: lines can be long).
fn mentions(a: &Ast, v: &str) -> bool {
    let mut stack = vec![a];
    while let Some(x) = stack.pop() {
        match x {
            Ast::Var(s) if s == v => return true,
            Ast::Num(_) | Ast::Var(_) | Ast::Pi => {}
            Ast::Neg(y) | Ast::Call(_, y) | Ast::Hemisphere(y) => stack.push(y),
            Ast::Add(y, z) | Ast::Sub(y, z) | Ast::Mul(y, z) | Ast::Div(y, z) | Ast::Pow(y, z) => {
                stack.push(y);
                stack.push(z);
            }
            Ast::Int { body, var, lo, hi }
            | Ast::Bracket {
                body,
                var: Some(var),
                lo,
                hi,
            } if var == v => {
                // Bound inside: only the bounds can mention an outer v.
                let _ = body;
                stack.push(lo);
                stack.push(hi);
            }
            Ast::Int { body, lo, hi, .. } | Ast::Bracket { body, lo, hi, .. } => {
                stack.push(body);
                stack.push(lo);
                stack.push(hi);
            }
        }
    }
    false
}

/// The free names of an expression other than n and the claims, in order of appearance.
fn free_vars(a: &Ast, names: &Names, out: &mut Vec<String>) {
    let mut stack = vec![a];
    while let Some(x) = stack.pop() {
        match x {
            Ast::Var(s) => {
                if s != "n" && !names.contains_key(s) && !out.contains(s) {
                    out.push(s.clone());
                }
            }
            Ast::Num(_) | Ast::Pi => {}
            Ast::Neg(y) | Ast::Call(_, y) | Ast::Hemisphere(y) => stack.push(y),
            Ast::Add(y, z) | Ast::Sub(y, z) | Ast::Mul(y, z) | Ast::Div(y, z) | Ast::Pow(y, z) => {
                stack.push(z);
                stack.push(y);
            }
            Ast::Int { .. } | Ast::Bracket { .. } => {}
        }
    }
}

/// ∫_lo^hi body d(var) in the class: constant factors that are values of their own (a claim,
/// another integral) are taken outside; the rest is reduced by substitution.
fn lower_integral(
    body: &Ast,
    var: &str,
    lo: &Ast,
    hi: &Ast,
    names: &Names,
) -> Result<Expr, OutOfClass> {
    let width = || -> Result<Closed, OutOfClass> {
        Ok(lower_closed(hi)
            .map_err(|_| out("a bound outside the class"))?
            .sub(&lower_closed(lo).map_err(|_| out("a bound outside the class"))?))
    };
    if !mentions(body, var) {
        return Ok(Expr::prod(vec![Expr::c(width()?), lower(body, names)?]));
    }
    let value_factor = |x: &Ast| !mentions(x, var) && lower_closed(x).is_err();
    match body {
        Ast::Add(x, y) => {
            return Ok(Expr::Sum(vec![
                lower_integral(x, var, lo, hi, names)?,
                lower_integral(y, var, lo, hi, names)?,
            ]));
        }
        Ast::Sub(x, y) => {
            return Ok(Expr::minus(
                lower_integral(x, var, lo, hi, names)?,
                lower_integral(y, var, lo, hi, names)?,
            ));
        }
        Ast::Neg(x) => return Ok(Expr::Neg(Box::new(lower_integral(x, var, lo, hi, names)?))),
        Ast::Mul(x, y) if value_factor(x) => {
            return Ok(Expr::prod(vec![
                lower(x, names)?,
                lower_integral(y, var, lo, hi, names)?,
            ]));
        }
        Ast::Mul(x, y) if value_factor(y) => {
            return Ok(Expr::prod(vec![
                lower_integral(x, var, lo, hi, names)?,
                lower(y, names)?,
            ]));
        }
        Ast::Div(x, y) if value_factor(y) => {
            return Ok(Expr::Quot(
                Box::new(lower_integral(x, var, lo, hi, names)?),
                Box::new(lower(y, names)?),
            ));
        }
        _ => {}
    }
    let form = form_of(body, var)?;
    let lo_c = lower_closed(lo).map_err(|_| out("a bound outside the class"))?;
    let hi_c = lower_closed(hi).map_err(|_| out("a bound outside the class"))?;
    let bounds = if form.is_angular() {
        if form.is_polynomial_var() {
            return Err(out(format!(
                "an integrand mixing {var} and a cosine of {var}"
            )));
        }
        let r = |c: &Closed| {
            as_pi_multiple(c).ok_or_else(|| {
                out(format!(
                    "the bound {c} of an integral over an angle (the class has rational multiples of π)"
                ))
            })
        };
        Bounds::Angle(r(&lo_c)?, r(&hi_c)?)
    } else {
        let z = |c: &Closed| {
            as_surd(c).ok_or_else(|| out(format!("the bound {c} (the class has a + b√2)")))
        };
        Bounds::Plain(z(&lo_c)?, z(&hi_c)?)
    };
    let parts = reduce(&form, &bounds)?;
    let ends = match &bounds {
        Bounds::Angle(a, b) => (At::Angle(a.clone()), At::Angle(b.clone())),
        Bounds::Plain(a, b) => (At::Plain(a.clone()), At::Plain(b.clone())),
    };
    Ok(Expr::Reduced(Box::new(Reduced {
        ends,
        parts,
        form,
        var: var.to_string(),
        lo: lo_c,
        hi: hi_c,
    })))
}

/// A point of the variable of `form`: a multiple of π for an angle, a + b√2 otherwise.
fn point(form: &Form, c: &Closed) -> Result<At, OutOfClass> {
    if form.is_angular() {
        as_pi_multiple(c).map(At::Angle).ok_or_else(|| {
            out(format!(
                "the point {c} (an angle needs a rational multiple of π)"
            ))
        })
    } else {
        as_surd(c)
            .map(At::Plain)
            .ok_or_else(|| out(format!("the point {c} (the class has a + b√2)")))
    }
}

/// An integrand (or bracketed function) of the variable `v` in the class.
fn form_of(a: &Ast, v: &str) -> Result<Form, OutOfClass> {
    if !mentions(a, v) {
        return lower_closed(a).map(Form::constant);
    }
    Ok(match a {
        Ast::Var(s) if s == v => Form::power(Base::var(), Affine::constant(1)),
        Ast::Neg(x) => form_of(x, v)?.neg(),
        Ast::Add(x, y) => form_of(x, v)?.add(&form_of(y, v)?),
        Ast::Sub(x, y) => form_of(x, v)?.add(&form_of(y, v)?.neg()),
        Ast::Mul(x, y) => form_of(x, v)?.mul(&form_of(y, v)?),
        Ast::Div(x, y) => form_of(x, v)?.mul(&form_of(y, v)?.recip()?),
        Ast::Pow(b, e) => {
            if mentions(e, v) {
                return Err(out(format!("an exponent depending on {v}")));
            }
            let ex = affine(e)?;
            check_exponent(&ex)?;
            let base = form_of(b, v)?;
            match base.pow(&ex) {
                Ok(f) => f,
                Err(e) => {
                    // A natural power of a sum: expanded.
                    let k = ex
                        .as_constant()
                        .filter(|k| *k.denom() == 1 && k.cmp0().is_ge() && **k <= MAX_INT_POWER)
                        .and_then(|k| k.numer().to_i64())
                        .ok_or(e)?;
                    (0..k).fold(Form::constant(Closed::int(1)), |acc, _| acc.mul(&base))
                }
            }
        }
        Ast::Call(Func::Sqrt, x) => form_of(x, v)?.pow(&Affine::frac(0, 1, 2))?,
        Ast::Call(f @ (Func::Cos | Func::Sin), x) => {
            // cos(k·v) with rational k.
            let g = form_of(x, v)?;
            let mut it = g.terms();
            let (Some((p, c)), None) = (it.next(), it.next()) else {
                return Err(out(format!("{}({x}) with a shifted argument", f.name())));
            };
            let k = c
                .as_ratfunc()
                .and_then(|r| r.as_constant())
                .filter(|_| p.len() == 1 && p.get(&Base::var()) == Some(&Affine::constant(1)))
                .ok_or_else(|| out(format!("{}({x}): the argument must be k·{v}", f.name())))?;
            let (k, sign) = if k.cmp0().is_lt() {
                ((-k), if *f == Func::Sin { -1 } else { 1 })
            } else {
                (k, 1)
            };
            let one = Rational::from(1);
            let b = if *f == Func::Cos {
                Base::Cos(Rational::new(), one, k)
            } else {
                Base::Sin(Rational::new(), one, k)
            };
            Form::power(b, Affine::constant(1)).scale(&Closed::int(sign))
        }
        _ => return Err(out(format!("the integrand factor {a}"))),
    })
}

/// An exponent beyond the documented limits of the checker.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("the exponent {exponent} exceeds the limit: coefficients up to {MAX_EXPONENT}")]
pub struct LimitExceeded {
    /// The exponent as the kernel prints it.
    pub exponent: String,
}

/// Why a line has no numeric value at a sample point.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum EvalError {
    /// Names whose definitions refer to each other.
    #[error("names refer to each other in a cycle")]
    Cycle,
    /// A name with no definition and no binding.
    #[error("unknown name '{0}'")]
    UnknownName(String),
    /// A negative number to a non-integer power.
    #[error("a negative base to the power {0}: not real")]
    NegativeBase(String),
    /// A bracket whose body has more than one free variable.
    #[error("a bracket in several variables")]
    BracketInSeveralVariables,
    /// An integral to or from infinity.
    #[error("an integral with infinite bounds")]
    InfiniteBounds,
    /// The step's time budget ran out (`check --time-limit`).
    #[error("the time limit ran out")]
    TimeLimit,
    /// More integrand evaluations than one value may cost.
    #[error("numeric evaluation needs more than {MAX_EVALUATIONS} integrand evaluations")]
    Budget,
    /// The tanh–sinh quadrature over the named variable did not converge.
    #[error("the integral over {var} did not converge")]
    NotConverged {
        /// The integration variable.
        var: String,
        /// The quadrature's report.
        #[source]
        source: quadrature::NotConverged,
    },
}

/// The first exponent beyond the documented limits, checked on the line as written — before any
/// n is substituted, so that 2^(100001·n) cannot pass as 2^0 at n = 0.
///
/// # Errors
/// [`LimitExceeded`] naming the exponent.
pub fn check_limits(a: &Ast) -> Result<(), LimitExceeded> {
    let mut stack = vec![a];
    while let Some(x) = stack.pop() {
        match x {
            Ast::Num(_) | Ast::Var(_) | Ast::Pi => {}
            Ast::Neg(y) | Ast::Call(_, y) | Ast::Hemisphere(y) => stack.push(y),
            Ast::Pow(y, z) => {
                if let Ok(e) = affine(z) {
                    let big = |r: &Rational| r.clone().abs() > MAX_EXPONENT;
                    if big(&e.a) || big(&e.b) {
                        return Err(LimitExceeded {
                            exponent: e.to_string(),
                        });
                    }
                }
                stack.push(y);
                stack.push(z);
            }
            Ast::Add(y, z) | Ast::Sub(y, z) | Ast::Mul(y, z) | Ast::Div(y, z) => {
                stack.push(y);
                stack.push(z);
            }
            Ast::Int { body, lo, hi, .. } | Ast::Bracket { body, lo, hi, .. } => {
                stack.push(body);
                stack.push(lo);
                stack.push(hi);
            }
        }
    }
    Ok(())
}

fn const_int(a: &Ast) -> Option<i64> {
    let c = lower_closed(a).ok()?.as_ratfunc()?.as_constant()?;
    (*c.denom() == 1).then(|| c.numer().to_i64()).flatten()
}

/// A constant in n: rationals, n, π, 2^(affine), sums, products, quotients by units, integer powers.
fn lower_closed(a: &Ast) -> Result<Closed, OutOfClass> {
    Ok(match a {
        Ast::Num(v) => Closed::rational(v.clone()),
        Ast::Pi => Closed::pi_pow(1),
        Ast::Var(v) if v == "n" => Closed::affine(&Affine::n()),
        Ast::Var(v) => return Err(out(format!("'{v}' is not a constant"))),
        Ast::Neg(x) => lower_closed(x)?.neg(),
        Ast::Add(x, y) => lower_closed(x)?.add(&lower_closed(y)?),
        Ast::Sub(x, y) => lower_closed(x)?.sub(&lower_closed(y)?),
        Ast::Mul(x, y) => lower_closed(x)?.mul(&lower_closed(y)?),
        Ast::Div(x, y) => {
            let d = lower_closed(y)?;
            let inv = d
                .inv_monomial()
                .ok_or_else(|| out("division by a sum inside a constant"))?;
            lower_closed(x)?.mul(&inv)
        }
        Ast::Pow(b, e) => {
            let base = lower_closed(b)?;
            // A positive power of two (4, 1/2, √2, 2^(1/3)) to an affine exponent.
            if let Some(log2) = log2_of(&base)
                && let Ok(ex) = affine(e)
            {
                check_exponent(&ex)?;
                return Ok(Closed::two_pow(&ex.scale(&log2)));
            }
            let k = const_int(e).ok_or_else(|| out("a constant raised to a non-integer power"))?;
            if k.abs() > MAX_INT_POWER {
                return Err(out(format!("power {k} is larger than {MAX_INT_POWER}")));
            }
            let base = if k < 0 {
                base.inv_monomial()
                    .ok_or_else(|| out("a negative power of a sum"))?
            } else {
                base
            };
            (0..k.abs()).fold(Closed::int(1), |acc, _| acc.mul(&base))
        }
        Ast::Call(Func::Sqrt, x) => {
            let c = lower_closed(x)?;
            if let Some(log2) = log2_of(&c) {
                return Ok(Closed::two_pow(&Affine::new(Rational::new(), log2 / 2u32)));
            }
            let q = c
                .as_ratfunc()
                .and_then(|r| r.as_constant())
                .filter(|q| q.cmp0().is_ge())
                .ok_or_else(|| out("the square root of a constant outside the class"))?;
            // √(s²·q′) with q′ ∈ {1, 2}.
            for (f, extra) in [(1u32, false), (2u32, true)] {
                let scaled = Rational::from(&q * f);
                if scaled.numer().is_perfect_square() && scaled.denom().is_perfect_square() {
                    let r = Rational::from((
                        scaled.numer().clone().sqrt(),
                        scaled.denom().clone().sqrt(),
                    ));
                    return Ok(if extra {
                        // √q = √(2q)/√2 = r·2^(−1/2)
                        Closed::rational(r).mul(&Closed::two_pow(&Affine::frac(0, -1, 2)))
                    } else {
                        Closed::rational(r)
                    });
                }
            }
            return Err(out(format!("√({q}) is not in Q(√2)")));
        }
        Ast::Call(f @ (Func::Cos | Func::Sin), x) => {
            let c = lower_closed(x)?;
            let r = as_pi_multiple(&c)
                .ok_or_else(|| out("cos or sin of a constant that is not a multiple of π"))?;
            let v = if *f == Func::Cos {
                cos_pi(&r)
            } else {
                sin_pi(&r)
            }
            .ok_or_else(|| out(format!("cos or sin of {r}π is not in Q(√2)")))?;
            surd_closed(&v)
        }
        _ => return Err(out("a constant outside the class")),
    })
}

/// log₂ c when c > 0 is a power of two with a rational exponent (a single basis element).
fn log2_of(c: &Closed) -> Option<Rational> {
    let mut it = c.terms();
    let (b, r) = it.next()?;
    if it.next().is_some() || b.pi != 0 || !b.two_a.is_zero() {
        return None;
    }
    let k = pow2_exponent(&r.as_constant()?)?;
    Some(Rational::from(k) + b.two_b.clone())
}

fn check_exponent(e: &Affine) -> Result<(), OutOfClass> {
    let big = |r: &Rational| r.clone().abs() > MAX_EXPONENT || *r.denom() > 12;
    if big(&e.a) || big(&e.b) {
        return Err(out(format!(
            "the exponent {e} (the class has a·n + b with denominators up to 12 and coefficients up to {MAX_EXPONENT})"
        )));
    }
    Ok(())
}

fn affine(a: &Ast) -> Result<Affine, OutOfClass> {
    let r = lower_closed(a)?
        .as_ratfunc()
        .ok_or_else(|| out("an exponent that is not a polynomial in n"))?;
    let c = r.num().coeffs();
    if r.den().degree() != Some(0) || c.len() > 2 {
        return Err(out("an exponent that is not affine in n"));
    }
    let get = |i: usize| c.get(i).cloned().unwrap_or_default();
    Ok(Affine::new(get(1), get(0)))
}

/// The numeric value of any expression at real n (names resolved to their definitions), for lines
/// outside the class.
///
/// # Errors
/// [`EvalError`] naming what cannot be evaluated (an unknown name, a non-converging integral).
pub fn eval_numeric(
    a: &Ast,
    n: &Rational,
    prec: u32,
    defs: &HashMap<String, Ast>,
    free: &[(String, Float)],
) -> Result<Float, EvalError> {
    let mut env: Vec<(String, Float)> = vec![("n".into(), Float::with_val(prec, n))];
    env.extend(free.iter().cloned());
    BUDGET.with(|b| b.set(MAX_EVALUATIONS));
    OUTER.with(|o| o.set(env.len()));
    eval(a, &mut env, prec, defs, 0)
}

/// The magnitude of the terms that make up `a`'s value at n: sums and differences add their
/// terms' magnitudes, products multiply them, a quotient divides by the denominator's value,
/// and anything else (a power, a function, an integral) counts its own value. Terms of size M
/// that cancel leave noise of size about 10^(−working digits)·M, which a comparison must not
/// read as a difference.
///
/// An evaluation error counts as magnitude 0 (the comparison is then relative, as without it).
pub fn magnitude(
    a: &Ast,
    n: &Rational,
    prec: u32,
    defs: &HashMap<String, Ast>,
    free: &[(String, Float)],
) -> Float {
    let value = |x: &Ast| {
        eval_numeric(x, n, prec, defs, free)
            .map(|v| v.abs())
            .unwrap_or_else(|_| Float::new(prec))
    };
    match a {
        Ast::Add(x, y) | Ast::Sub(x, y) => {
            magnitude(x, n, prec, defs, free) + magnitude(y, n, prec, defs, free)
        }
        Ast::Neg(x) => magnitude(x, n, prec, defs, free),
        Ast::Mul(x, y) => magnitude(x, n, prec, defs, free) * magnitude(y, n, prec, defs, free),
        Ast::Div(x, y) => {
            let d = value(y);
            if d.is_zero() {
                Float::new(prec)
            } else {
                magnitude(x, n, prec, defs, free) / d
            }
        }
        _ => value(a),
    }
}

/// Integrand evaluations one numeric value may cost: nested integrals multiply, and a bound keeps
/// any input from running for hours.
const MAX_EVALUATIONS: u64 = 200_000;

thread_local! {
    static BUDGET: std::cell::Cell<u64> = const { std::cell::Cell::new(MAX_EVALUATIONS) };
    /// How many entries of the environment are n and the sampled free variables (the rest are
    /// integration variables bound on the way): a name's definition sees the former only.
    static OUTER: std::cell::Cell<usize> = const { std::cell::Cell::new(1) };
}

fn eval(
    a: &Ast,
    env: &mut Vec<(String, Float)>,
    prec: u32,
    defs: &HashMap<String, Ast>,
    depth: usize,
) -> Result<Float, EvalError> {
    if depth > 50 {
        return Err(EvalError::Cycle);
    }
    let go = |x: &Ast, env: &mut Vec<(String, Float)>| eval(x, env, prec, defs, depth);
    Ok(match a {
        Ast::Num(v) => Float::with_val(prec, v),
        Ast::Pi => Float::with_val(prec, Constant::Pi),
        Ast::Var(v) => match env.iter().rev().find(|(k, _)| k == v) {
            Some((_, x)) => x.clone(),
            None => match defs.get(v) {
                Some(d) => {
                    // The definition sees n and the free variables sampled with it (L₀ = √π(1 −
                    // cos α) is evaluated at the same α), never an integration variable bound here.
                    let outer = OUTER.with(|o| o.get()).min(env.len()).max(1);
                    let mut base = env[..outer].to_vec();
                    eval(d, &mut base, prec, defs, depth + 1)?
                }
                None => return Err(EvalError::UnknownName(v.clone())),
            },
        },
        Ast::Neg(x) => -go(x, env)?,
        Ast::Add(x, y) => go(x, env)? + go(y, env)?,
        Ast::Sub(x, y) => go(x, env)? - go(y, env)?,
        Ast::Mul(x, y) => go(x, env)? * go(y, env)?,
        Ast::Div(x, y) => go(x, env)? / go(y, env)?,
        Ast::Pow(x, y) => {
            let (b, e) = (go(x, env)?, go(y, env)?);
            if b.is_sign_negative() && !b.is_zero() && !e.is_integer() {
                return Err(EvalError::NegativeBase(e.to_f64().to_string()));
            }
            b.pow(&e)
        }
        Ast::Call(f @ (Func::Cos | Func::Sin), x) if lower_closed(x).is_ok() => {
            // At a rational multiple of π the value is exact: cos(π/2) is 0, not a tiny number of
            // either sign whose fractional power would be NaN.
            let c = lower_closed(x).expect("checked");
            let exact = as_pi_multiple(&c).and_then(|r| {
                if *f == Func::Cos {
                    cos_pi(&r)
                } else {
                    sin_pi(&r)
                }
            });
            match exact {
                Some(z) => {
                    let (a, b) = z.float_parts(prec);
                    a + b
                }
                None => {
                    let v = go(x, env)?;
                    if *f == Func::Cos { v.cos() } else { v.sin() }
                }
            }
        }
        Ast::Call(f, x) => {
            let v = go(x, env)?;
            match f {
                Func::Cos => v.cos(),
                Func::Sin => v.sin(),
                Func::Sqrt => v.sqrt(),
                Func::Exp => v.exp(),
                Func::Ln => v.ln(),
            }
        }
        Ast::Hemisphere(body) => {
            let sin = Ast::Mul(
                body.clone(),
                Box::new(Ast::Call(Func::Sin, Box::new(Ast::Var("θ".into())))),
            );
            let half_pi = Float::with_val(prec, Constant::Pi) / 2u32;
            Float::with_val(prec, Constant::Pi)
                * 2u32
                * integrate(
                    &sin,
                    "θ",
                    &Float::with_val(prec, 0),
                    &half_pi,
                    env,
                    prec,
                    defs,
                    depth,
                )?
        }
        Ast::Int { body, var, lo, hi } => {
            let (l, h) = (go(lo, env)?, go(hi, env)?);
            integrate(body, var, &l, &h, env, prec, defs, depth)?
        }
        Ast::Bracket { body, var, lo, hi } => {
            let v = match var {
                Some(v) => v.clone(),
                None => {
                    let mut free = Vec::new();
                    free_vars(body, &Names::new(), &mut free);
                    free.retain(|v| !defs.contains_key(v));
                    // A variable the line also uses outside (the θ of `[−cos θ]_0^θ`, an outer
                    // variable here) is the bracket's only when it is the body's only one.
                    if free.len() > 1 {
                        free.retain(|v| !env.iter().any(|(k, _)| k == v));
                    }
                    match free.as_slice() {
                        [v] => v.clone(),
                        [] => return Ok(Float::with_val(prec, 0)),
                        _ => return Err(EvalError::BracketInSeveralVariables),
                    }
                }
            };
            // A bound that is a constant of the class is substituted as written, so that
            // cos(π/2) evaluates to 0 exactly; any other bound is bound as a number.
            let at = |b: &Ast, env: &mut Vec<(String, Float)>| -> Result<Float, EvalError> {
                if lower_closed(b).is_ok() {
                    go(&subst_var(body, &v, b), env)
                } else {
                    let x = go(b, env)?;
                    env.push((v.clone(), x));
                    let r = go(body, env);
                    env.pop();
                    r
                }
            };
            at(hi, env)? - at(lo, env)?
        }
    })
}

#[allow(clippy::too_many_arguments)]
fn integrate(
    body: &Ast,
    var: &str,
    lo: &Float,
    hi: &Float,
    env: &[(String, Float)],
    prec: u32,
    defs: &HashMap<String, Ast>,
    depth: usize,
) -> Result<Float, EvalError> {
    if !lo.is_finite() || !hi.is_finite() {
        return Err(EvalError::InfiniteBounds);
    }
    if BUDGET.with(|b| b.get()) == 0 {
        return Err(EvalError::Budget);
    }
    if super::deadline::expired() {
        return Err(EvalError::TimeLimit);
    }
    let err: std::cell::RefCell<Option<EvalError>> = std::cell::RefCell::new(None);
    let scope = std::cell::RefCell::new(env.to_vec());
    let f = |x: &Float| -> Float {
        let left = BUDGET.with(|b| {
            let v = b.get().saturating_sub(1);
            b.set(v);
            v
        });
        if err.borrow().is_some() {
            // The integral has already failed: finish the sweep cheaply.
            return Float::with_val(prec, 0);
        }
        if left == 0 {
            err.borrow_mut().get_or_insert(EvalError::Budget);
            return Float::with_val(prec, 0);
        }
        if left.is_multiple_of(256) && super::deadline::expired() {
            err.borrow_mut().get_or_insert(EvalError::TimeLimit);
            return Float::with_val(prec, 0);
        }
        // One environment per integral, extended and restored per node (no copies per node).
        let mut e = scope.borrow_mut();
        e.push((var.to_string(), x.clone()));
        let r = eval(body, &mut e, prec, defs, depth + 1);
        e.pop();
        match r {
            Ok(v) => v,
            Err(m) => {
                err.borrow_mut().get_or_insert(m);
                Float::with_val(prec, 0)
            }
        }
    };
    // The check compares D = prec/3.32 − 20 digits: 15 guard digits suffice for the value.
    let q = quadrature::integrate(&f, lo, hi, prec, prec.saturating_sub(50), None);
    if let Some(m) = err.into_inner() {
        return Err(m);
    }
    q.map_err(|source| EvalError::NotConverged {
        var: var.to_string(),
        source,
    })
}
