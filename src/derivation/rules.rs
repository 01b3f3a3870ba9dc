//! The rules as operations of the kernel: each takes the pieces of the previous expression and
//! computes the next (f′, g, boundary terms, remaining integrals, solutions).

use crate::symbolic::{Bound, Canon, Closed, Expr, Integrand, OutOfClass, Sides};

/// Integration by parts on ∫ₐᵇ f·g′: the kernel computes f′ (differentiation) and g (power rule)
/// and returns the boundary term [f·g]ₐᵇ and the remaining integrand f′·g, with the side
/// conditions of the antiderivative.
///
/// # Errors
/// [`OutOfClass`] if f′ or g leaves the class.
pub fn integrate_by_parts(
    f: &Integrand,
    g_prime: &Integrand,
    sides: &mut Sides,
) -> Result<(Integrand, Integrand), OutOfClass> {
    let f_prime = f.derivative()?;
    let g = g_prime.antiderivative(sides)?;
    Ok((f.mul(&g), f_prime.mul(&g)))
}

/// Splits a one-term integrand into its constant coefficient and the coefficient-free rest.
pub fn split_constant(f: &Integrand) -> (Closed, Integrand) {
    let mut it = f.terms();
    match (it.next(), it.next()) {
        (Some((_, c)), None) => {
            let inv = c.inv_monomial();
            match inv {
                Some(inv) => (c.clone(), f.scale(&inv)),
                None => (Closed::int(1), f.clone()),
            }
        }
        _ => (Closed::int(1), f.clone()),
    }
}

/// c·∫ₐᵇ g with the constant of a one-term integrand pulled out front.
pub fn integral_factored(f: &Integrand, lo: Bound, hi: Bound) -> Expr {
    let (c, g) = split_constant(f);
    let int = Expr::Integral { f: g, lo, hi };
    if c.is_one() {
        int
    } else {
        Expr::prod(vec![Expr::c(c), int])
    }
}

/// c·\[g\]ₐᵇ likewise.
pub fn bracket_factored(f: &Integrand, lo: Bound, hi: Bound) -> (Closed, Expr) {
    let (c, g) = split_constant(f);
    (c, Expr::Bracket { f: g, lo, hi })
}

/// Solves I = A + c·I where `expr` is linear in the named value `name`: A and c are found by
/// evaluating the expression with I = 0 and I = 1, and I = A/(1 − c) needs c ≠ 1.
///
/// # Errors
/// [`OutOfClass`] if the expression is not evaluable, or c = 1 identically.
pub fn solve_linear(expr: &Expr, name: &str, sides: &mut Sides) -> Result<Canon, OutOfClass> {
    let a = replace_named(expr, name, &Expr::c(Closed::int(0))).eval_symbolic(sides)?;
    let a_plus_c = replace_named(expr, name, &Expr::c(Closed::int(1))).eval_symbolic(sides)?;
    let c = a_plus_c.add(&a.neg());
    let one_minus_c = Canon::closed(Closed::int(1)).add(&c.neg());
    a.div(&one_minus_c)
        .map_err(|_| OutOfClass("the integral cancels from the equation".into()))
}

fn replace_named(e: &Expr, name: &str, with: &Expr) -> Expr {
    let r = |x: &Expr| replace_named(x, name, with);
    match e {
        Expr::Named(n, _) if n == name => with.clone(),
        Expr::Named(n, inner) => Expr::Named(n.clone(), Box::new(r(inner))),
        Expr::Sum(v) => Expr::Sum(v.iter().map(r).collect()),
        Expr::Prod(v) => Expr::Prod(v.iter().map(r).collect()),
        Expr::Quot(a, b) => Expr::Quot(Box::new(r(a)), Box::new(r(b))),
        Expr::Neg(a) => Expr::Neg(Box::new(r(a))),
        other => other.clone(),
    }
}

/// A canonical constant as an expression: N, or N/D when the denominator is a sum.
pub fn canon_expr(c: &Canon) -> Expr {
    match c.as_closed() {
        Some(n) => Expr::c(n.clone()),
        None => {
            let (n, d) = c.display_pair();
            Expr::Quot(Box::new(Expr::c(n)), Box::new(Expr::c(d)))
        }
    }
}
