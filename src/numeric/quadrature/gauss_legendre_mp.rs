//! Gauss–Legendre at arbitrary precision: nodes and weights by Newton's method on Pₖ at the working
//! precision, cached per (precision, order), so a sweep over exponents computes them once.

use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;

use rug::Float;

use super::tanh_sinh::Quadrature;

type Nodes = Rc<Vec<(Float, Float)>>;

thread_local! {
    static CACHE: RefCell<HashMap<(u32, usize), Nodes>> = RefCell::new(HashMap::new());
}

/// Pₖ(x) and Pₖ′(x) by the three-term recurrence, at x's precision.
fn legendre(k: usize, x: &Float) -> (Float, Float) {
    let prec = x.prec();
    let mut p0 = Float::with_val(prec, 1);
    let mut p1 = x.clone();
    for j in 2..=k {
        let p2 = (Float::with_val(prec, x * &p1) * (2 * j - 1) as u32
            - Float::with_val(prec, &p0 * (j - 1) as u32))
            / j as u32;
        p0 = p1;
        p1 = p2;
    }
    // P′ₖ = k(x Pₖ − Pₖ₋₁)/(x² − 1)
    let xx = Float::with_val(prec, x * x) - 1u32;
    let dp = (Float::with_val(prec, x * &p1) - &p0) * k as u32 / xx;
    (p1, dp)
}

/// The k nodes and weights on [−1, 1] at `prec` bits: Newton from the f64 nodes until the step is
/// below 2^(−prec+4) (quadratic convergence: about log₂(prec/50) steps).
pub fn gauss_legendre_nodes_mp(k: usize, prec: u32) -> Nodes {
    if let Some(n) = CACHE.with(|c| c.borrow().get(&(prec, k)).cloned()) {
        return n;
    }
    let tiny = Float::with_val(prec, 1) >> (prec.saturating_sub(4));
    let nodes: Vec<(Float, Float)> = super::gauss_legendre_nodes(k)
        .into_iter()
        .map(|(x0, _)| {
            let mut x = Float::with_val(prec, x0);
            let mut dp = Float::with_val(prec, 1);
            for _ in 0..64 {
                let (p, d) = legendre(k, &x);
                let dx = Float::with_val(prec, &p / &d);
                x -= &dx;
                dp = d;
                if dx.abs() < tiny {
                    break;
                }
            }
            let (_, d) = legendre(k, &x);
            dp = if d.is_finite() { d } else { dp };
            let one_minus = Float::with_val(prec, 1) - Float::with_val(prec, &x * &x);
            let w = Float::with_val(prec, 2) / (one_minus * Float::with_val(prec, &dp * &dp));
            (x, w)
        })
        .collect();
    let nodes = Rc::new(nodes);
    CACHE.with(|c| c.borrow_mut().insert((prec, k), nodes.clone()));
    nodes
}

/// ∫ₐᵇ f with the k-point rule at `prec` bits; error estimate |G(k) − G(⌈k/2⌉)|; converged when that
/// is below 2^(−target_bits)·|G|.
pub fn gauss_legendre_mp(
    f: &dyn Fn(&Float) -> Float,
    a: &Float,
    b: &Float,
    k: usize,
    prec: u32,
    target_bits: u32,
) -> Quadrature {
    let c = Float::with_val(prec, a + b) / 2u32;
    let r = Float::with_val(prec, b - a) / 2u32;
    let apply = |nodes: &[(Float, Float)]| -> Float {
        let mut s = Float::with_val(prec, 0);
        for (x, w) in nodes {
            let t = Float::with_val(prec, &r * x) + &c;
            s += f(&t) * w;
        }
        s * &r
    };
    let k = k.max(2);
    let g = apply(&gauss_legendre_nodes_mp(k, prec));
    let low = apply(&gauss_legendre_nodes_mp(k.div_ceil(2), prec));
    let error = Float::with_val(prec, &g - &low).abs();
    let converged = g.is_finite() && error <= Float::with_val(prec, g.abs_ref()) >> target_bits;
    Quadrature {
        value: g,
        error,
        evaluations: (k + k.div_ceil(2)) as u64,
        converged,
    }
}
