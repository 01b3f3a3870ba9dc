//! The one cache of quadrature nodes: Gauss–Legendre and Gauss–Laguerre rules per (precision,
//! order), as floats or enclosed in balls, and tanh–sinh levels per (precision, level). Nodes
//! cost far more than the sums they serve (a 250-point Gauss–Legendre rule at 3000 bits takes
//! longer than a thousand integrals with it), and a sweep over exponents asks for the same ones
//! again. Per thread, so rayon workers never contend; [`clear`] empties the calling thread's cache
//! so a timing can include the nodes.

use std::any::Any;
use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;

use rug::Float;

use crate::numeric::Ball;

/// Nodes and weights of one rule (or one tanh–sinh level).
pub type Nodes = Rc<Vec<(Float, Float)>>;

/// Nodes and weights of one rule, each a ball that provably contains the exact node or weight.
pub type EnclosedNodes = Rc<Vec<(Ball, Ball)>>;

/// Which rule a node set belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(super) enum Rule {
    GaussLegendre,
    GaussLaguerre,
    GaussLegendreEnclosed,
    GaussLaguerreEnclosed,
    TanhSinhLevel,
}

/// (rule, precision, order) → the node set, as the one type its rule stores.
type Cache = HashMap<(Rule, u32, usize), Rc<dyn Any>>;

thread_local! {
    static CACHE: RefCell<Cache> = RefCell::new(HashMap::new());
}

/// The node set of `rule` at `prec` bits and `order` (a rule's point count, or a tanh–sinh
/// level), computed by `make` on first use. Each rule stores one type, so the downcast of a
/// cached entry cannot fail; if it did, the set would be recomputed.
pub(super) fn nodes<T: 'static>(
    rule: Rule,
    prec: u32,
    order: usize,
    make: impl FnOnce() -> T,
) -> Rc<T> {
    let key = (rule, prec, order);
    if let Some(n) = CACHE.with(|c| c.borrow().get(&key).cloned())
        && let Ok(n) = n.downcast::<T>()
    {
        return n;
    }
    let n = Rc::new(make());
    CACHE.with(|c| c.borrow_mut().insert(key, n.clone() as Rc<dyn Any>));
    n
}

/// Drops every cached node set of the calling thread (public as
/// [`super::clear_node_caches`]).
pub(super) fn clear() {
    CACHE.with(|c| c.borrow_mut().clear());
}
