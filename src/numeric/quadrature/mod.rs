//! Quadrature rules: the numeric witnesses for integrals, in f64 (as renderers compute) and at
//! arbitrary precision (rug). Every rule reports its value, an error estimate, the number of
//! integrand evaluations and whether it claims convergence, so that studies compare them on one
//! footing; `tests/quadrature_rules.rs` holds every rule to its own error estimate.

mod f64_rules;
mod gauss_legendre_mp;
mod monte_carlo;
mod romberg_mp;
mod tanh_sinh;

pub use f64_rules::{
    Estimate, gauss_kronrod, gauss_legendre, gauss_legendre_nodes, simpson, tanh_sinh_f64,
};
pub use gauss_legendre_mp::{gauss_legendre_mp, gauss_legendre_nodes_mp};
pub use monte_carlo::{Sampling, hemisphere_monte_carlo};
pub use romberg_mp::romberg_mp;
pub use tanh_sinh::{Quadrature, tanh_sinh};
