//! Quadrature rules: the numeric witnesses for integrals, in f64 (as renderers compute) and at
//! arbitrary precision (rug). Every rule reports its value, an error estimate, the number of
//! integrand evaluations and whether it claims convergence, so that studies compare them on one
//! footing; `tests/quadrature_rules.rs` holds every rule to its own error estimate.

mod f64_rules;
mod gauss_laguerre_mp;
mod gauss_legendre_mp;
mod monte_carlo;
mod node_cache;
mod orthopoly;
mod romberg_mp;
mod tanh_sinh;

pub use f64_rules::{
    Estimate, gauss_kronrod, gauss_legendre, gauss_legendre_nodes, simpson, tanh_sinh_f64,
};
pub use gauss_laguerre_mp::{
    gauss_laguerre_bounded, gauss_laguerre_nodes_enclosed, gauss_laguerre_nodes_mp,
    peak_laguerre_bounded,
};
pub use gauss_legendre_mp::{
    Ellipse, enclose_legendre_root, gauss_legendre_adaptive, gauss_legendre_bounded,
    gauss_legendre_certified, gauss_legendre_mp, gauss_legendre_nodes_enclosed,
    gauss_legendre_nodes_mp, gauss_legendre_poly_mp, legendre_p_ball,
};
pub use monte_carlo::{Sampling, hemisphere_monte_carlo};
pub use node_cache::EnclosedNodes;
pub use orthopoly::extrapolated_error;
pub use romberg_mp::romberg_mp;
pub use tanh_sinh::{Claim, NotConverged, Quadrature, agrees, integrate, tanh_sinh};

/// Drops every cached node set (Gauss–Legendre, Gauss–Laguerre, tanh–sinh) of this thread, so
/// that a timing includes computing the nodes; the nodes computed afterwards are the same.
///
/// ```
/// use brdfnorm::numeric::quadrature::{clear_node_caches, gauss_legendre_nodes_mp};
/// let before = gauss_legendre_nodes_mp(8, 200);
/// clear_node_caches();
/// assert_eq!(*gauss_legendre_nodes_mp(8, 200), *before);
/// // Cached: the same allocation until the cache is cleared.
/// let a = gauss_legendre_nodes_mp(8, 128);
/// assert!(std::rc::Rc::ptr_eq(&a, &gauss_legendre_nodes_mp(8, 128)));
/// clear_node_caches();
/// assert!(!std::rc::Rc::ptr_eq(&a, &gauss_legendre_nodes_mp(8, 128)));
/// ```
pub fn clear_node_caches() {
    node_cache::clear();
}
