//! From parsed syntax to the kernel's class ([`Expr`]), and a direct numeric evaluation for what
//! falls outside it.

use std::collections::HashMap;

use rug::float::Constant;
use rug::ops::Pow;
use rug::{Float, Rational};

use super::syntax::{Ast, Func};
use crate::numeric::quadrature::tanh_sinh;
use crate::symbolic::{Affine, Atom, Bound, Closed, Expr, Integrand, OutOfClass, Var};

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
        Ast::Int { body, var, lo, hi } => {
            // ∫_0^{2π} ∫_0^{π/2} f dθ dφ
            if var == "φ"
                && let Ast::Int {
                    body: inner,
                    var: v2,
                    lo: l2,
                    hi: h2,
                } = body.as_ref()
                && v2 == "θ"
                && bound(l2)? == Bound::Zero
                && bound(h2)? == Bound::HalfPi
                && bound(lo)? == Bound::Zero
                && bound(hi)? == Bound::TwoPi
            {
                return Ok(Expr::Double(integrand(inner, Var::Theta)?));
            }
            let v = var_of(var)?;
            Expr::Integral {
                f: integrand(body, v)?,
                lo: bound(lo)?,
                hi: bound(hi)?,
            }
        }
        Ast::Hemisphere(body) => Expr::Hemisphere(integrand(body, Var::Theta)?),
        Ast::Bracket { body, var, lo, hi } => {
            let v = match var {
                Some(v) => var_of(v)?,
                None => infer_var(body).ok_or_else(|| {
                    out("a bracket whose variable cannot be inferred: write [F]_{t=0}^{1}")
                })?,
            };
            Expr::Bracket {
                f: integrand(body, v)?,
                lo: bound(lo)?,
                hi: bound(hi)?,
            }
        }
    })
}

fn var_of(v: &str) -> Result<Var, OutOfClass> {
    match v {
        "θ" => Ok(Var::Theta),
        "t" => Ok(Var::T),
        "φ" => Ok(Var::Phi),
        other => Err(out(format!("integration variable '{other}'"))),
    }
}

fn infer_var(a: &Ast) -> Option<Var> {
    fn walk(a: &Ast, found: &mut Vec<String>) {
        match a {
            Ast::Var(v) if v == "t" || v == "θ" => found.push(v.clone()),
            Ast::Neg(x) | Ast::Call(_, x) | Ast::Hemisphere(x) => walk(x, found),
            Ast::Add(x, y) | Ast::Sub(x, y) | Ast::Mul(x, y) | Ast::Div(x, y) | Ast::Pow(x, y) => {
                walk(x, found);
                walk(y, found);
            }
            _ => {}
        }
    }
    let mut f = Vec::new();
    walk(a, &mut f);
    f.dedup();
    match f.as_slice() {
        [v] => var_of(v).ok(),
        _ => None,
    }
}

fn bound(a: &Ast) -> Result<Bound, OutOfClass> {
    let c = lower_closed(a).map_err(|_| out("a bound other than 0, 1, π/2, 2π"))?;
    let pi = Closed::pi_pow(1);
    if c.is_zero() {
        Ok(Bound::Zero)
    } else if c == Closed::int(1) {
        Ok(Bound::One)
    } else if c == pi.mul(&Closed::rational(Rational::from((1, 2)))) {
        Ok(Bound::HalfPi)
    } else if c == pi.mul(&Closed::int(2)) {
        Ok(Bound::TwoPi)
    } else {
        Err(out(format!("the bound {c}")))
    }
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
            let two = Closed::int(2);
            let half = Closed::rational(Rational::from((1, 2)));
            if base == two || base == half {
                let ex = affine(e)?;
                check_exponent(&ex)?;
                let ex = if base == two {
                    ex
                } else {
                    ex.scale(&Rational::from(-1))
                };
                Closed::two_pow(&ex)
            } else {
                let k =
                    const_int(e).ok_or_else(|| out("a constant raised to a non-integer power"))?;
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
        }
        Ast::Call(Func::Sqrt, x) if lower_closed(x)? == Closed::int(2) => {
            Closed::two_pow(&Affine::frac(0, 1, 2))
        }
        _ => return Err(out("a constant outside the class")),
    })
}

fn check_exponent(e: &Affine) -> Result<(), OutOfClass> {
    let big = |r: &Rational| r.clone().abs() > MAX_EXPONENT || *r.denom() > 2;
    if big(&e.a) || big(&e.b) {
        return Err(out(format!(
            "the exponent {e} (the class has a·n + b with half-integers up to {MAX_EXPONENT})"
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

/// `(1 + x)/2` with x = t or cos θ.
fn half_one_plus(a: &Ast, v: Var) -> Option<Atom> {
    let Ast::Div(num, two) = a else { return None };
    if **two != Ast::Num(Rational::from(2)) {
        return None;
    }
    let Ast::Add(x, y) = num.as_ref() else {
        return None;
    };
    let one = Ast::Num(Rational::from(1));
    let other = if **x == one {
        y
    } else if **y == one {
        x
    } else {
        return None;
    };
    match (v, other.as_ref()) {
        (Var::T, Ast::Var(s)) if s == "t" => Some(Atom::HalfOnePlusT),
        (Var::Theta, Ast::Call(Func::Cos, arg)) if matches!(arg.as_ref(), Ast::Var(s) if s == "θ") => {
            Some(Atom::HalfOnePlusCos)
        }
        _ => None,
    }
}

fn atom_of(a: &Ast, v: Var) -> Option<Atom> {
    if let Some(x) = half_one_plus(a, v) {
        return Some(x);
    }
    let theta = |x: &Ast| matches!(x, Ast::Var(s) if s == "θ");
    match (v, a) {
        (Var::T, Ast::Var(s)) if s == "t" => Some(Atom::T),
        (Var::Theta, Ast::Call(Func::Cos, x)) if theta(x) => Some(Atom::Cos),
        (Var::Theta, Ast::Call(Func::Sin, x)) if theta(x) => Some(Atom::Sin),
        (Var::Theta, Ast::Call(Func::Cos, x)) => match x.as_ref() {
            Ast::Div(y, two) if theta(y) && **two == Ast::Num(Rational::from(2)) => {
                Some(Atom::CosHalf)
            }
            Ast::Mul(half, y) if theta(y) && **half == Ast::Num(Rational::from((1, 2))) => {
                Some(Atom::CosHalf)
            }
            _ => None,
        },
        _ => None,
    }
}

/// An integrand in the variable `v`.
fn integrand(a: &Ast, v: Var) -> Result<Integrand, OutOfClass> {
    if let Ok(c) = lower_closed(a) {
        return Ok(Integrand::constant(v, c));
    }
    if let Some(atom) = atom_of(a, v) {
        return Ok(Integrand::monomial(
            v,
            Closed::int(1),
            &[(atom, Affine::constant(1))],
        ));
    }
    Ok(match a {
        Ast::Neg(x) => integrand(x, v)?.neg(),
        Ast::Add(x, y) => integrand(x, v)?.add(&integrand(y, v)?),
        Ast::Sub(x, y) => integrand(x, v)?.add(&integrand(y, v)?.neg()),
        Ast::Mul(x, y) => integrand(x, v)?.mul(&integrand(y, v)?),
        Ast::Div(x, y) => {
            let d = lower_closed(y)
                .map_err(|_| out("division by a function of the integration variable"))?;
            let inv = d.inv_monomial().ok_or_else(|| out("division by a sum"))?;
            integrand(x, v)?.scale(&inv)
        }
        Ast::Call(Func::Sqrt, x) => power(&integrand(x, v)?, &Affine::frac(0, 1, 2))?,
        Ast::Pow(b, e) => {
            let ex = affine(e)?;
            check_exponent(&ex)?;
            power(&integrand(b, v)?, &ex)?
        }
        _ => return Err(out(format!("the integrand factor {a}"))),
    })
}

/// (Π aᵢ^eᵢ)^e for a single monomial with coefficient 1 (or a constant integer power).
fn power(base: &Integrand, e: &Affine) -> Result<Integrand, OutOfClass> {
    let mut terms = base.terms();
    let (Some((pows, c)), None) = (terms.next(), terms.next()) else {
        if let Some(k) = e
            .as_constant()
            .filter(|k| *k.denom() == 1 && k.cmp0().is_ge() && **k <= MAX_INT_POWER)
        {
            let k = k.numer().to_i64().unwrap_or(0);
            return Ok(
                (0..k).fold(Integrand::constant(base.var(), Closed::int(1)), |acc, _| {
                    acc.mul(base)
                }),
            );
        }
        return Err(out("a power of a sum"));
    };
    if !c.is_one() {
        return Err(out("a power of a coefficient"));
    }
    let p: Vec<(Atom, Affine)> = pows
        .iter()
        .map(|(a, x)| Ok((*a, scale_affine(x, e)?)))
        .collect::<Result<_, OutOfClass>>()?;
    Ok(Integrand::monomial(base.var(), Closed::int(1), &p))
}

fn scale_affine(x: &Affine, e: &Affine) -> Result<Affine, OutOfClass> {
    match (x.as_constant(), e.as_constant()) {
        (_, Some(k)) => Ok(x.scale(k)),
        (Some(k), None) => Ok(e.scale(k)),
        _ => Err(out("an exponent quadratic in n")),
    }
}

/// The numeric value of any expression at real n (names resolved to their definitions), for lines
/// outside the class.
///
/// # Errors
/// A message naming what cannot be evaluated (an unknown name, a non-converging integral).
pub fn eval_numeric(
    a: &Ast,
    n: &Rational,
    prec: u32,
    defs: &HashMap<String, Ast>,
) -> Result<Float, String> {
    let mut env: Vec<(String, Float)> = vec![("n".into(), Float::with_val(prec, n))];
    BUDGET.with(|b| b.set(MAX_EVALUATIONS));
    eval(a, &mut env, prec, defs, 0)
}

/// Integrand evaluations one numeric value may cost: nested integrals multiply, and a bound keeps
/// any input from running for hours.
const MAX_EVALUATIONS: u64 = 200_000;

thread_local! {
    static BUDGET: std::cell::Cell<u64> = const { std::cell::Cell::new(MAX_EVALUATIONS) };
}

fn eval(
    a: &Ast,
    env: &mut Vec<(String, Float)>,
    prec: u32,
    defs: &HashMap<String, Ast>,
    depth: usize,
) -> Result<Float, String> {
    if depth > 50 {
        return Err("names refer to each other in a cycle".into());
    }
    let go = |x: &Ast, env: &mut Vec<(String, Float)>| eval(x, env, prec, defs, depth);
    Ok(match a {
        Ast::Num(v) => Float::with_val(prec, v),
        Ast::Pi => Float::with_val(prec, Constant::Pi),
        Ast::Var(v) => match env.iter().rev().find(|(k, _)| k == v) {
            Some((_, x)) => x.clone(),
            None => match defs.get(v) {
                Some(d) => {
                    let mut base = vec![env[0].clone()];
                    eval(d, &mut base, prec, defs, depth + 1)?
                }
                None => return Err(format!("unknown name '{v}'")),
            },
        },
        Ast::Neg(x) => -go(x, env)?,
        Ast::Add(x, y) => go(x, env)? + go(y, env)?,
        Ast::Sub(x, y) => go(x, env)? - go(y, env)?,
        Ast::Mul(x, y) => go(x, env)? * go(y, env)?,
        Ast::Div(x, y) => go(x, env)? / go(y, env)?,
        Ast::Pow(x, y) => {
            let (b, e) = (go(x, env)?, go(y, env)?);
            b.pow(&e)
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
                None => match infer_var(body) {
                    Some(Var::T) => "t".into(),
                    _ => "θ".into(),
                },
            };
            let (l, h) = (go(lo, env)?, go(hi, env)?);
            env.push((v.clone(), h));
            let top = go(body, env)?;
            env.pop();
            env.push((v, l));
            let bottom = go(body, env)?;
            env.pop();
            top - bottom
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
) -> Result<Float, String> {
    if !lo.is_finite() || !hi.is_finite() {
        return Err("an integral with infinite bounds".into());
    }
    if BUDGET.with(|b| b.get()) == 0 {
        return Err(format!(
            "numeric evaluation needs more than {MAX_EVALUATIONS} integrand evaluations"
        ));
    }
    let (a, b, sign) = if lo <= hi {
        (lo.clone(), hi.clone(), 1)
    } else {
        (hi.clone(), lo.clone(), -1)
    };
    let err = std::cell::RefCell::new(None);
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
            err.borrow_mut().get_or_insert_with(|| {
                format!(
                    "numeric evaluation needs more than {MAX_EVALUATIONS} integrand evaluations"
                )
            });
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
    let q = tanh_sinh(&f, &a, &b, prec, prec.saturating_sub(24));
    if let Some(m) = err.into_inner() {
        return Err(m);
    }
    if !q.converged || !q.value.is_finite() {
        return Err(format!("the integral over {var} did not converge"));
    }
    Ok(if sign < 0 { -q.value } else { q.value })
}
