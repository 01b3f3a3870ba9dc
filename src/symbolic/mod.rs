//! The narrow term algebra the derivations of docs/math.md live in: exact coefficients that are
//! rational functions of n, constants π and 2^(a·n+b), integrands c(n)·cos^(an+b)θ·sinᵏθ,
//! cos^(an+b)(θ/2), tᵏ·((1+t)/2)^(an+b), and the operations of the derivations on them. It decides
//! equality in that class; it is not a general computer algebra system.
//!
//! ```
//! use brdfnorm::symbolic::{Affine, Atom, Bound, Closed, Integrand, Sides, Var};
//! // Phong: ∫₀^{π/2} cosⁿθ·sin θ dθ = ∫₀¹ tⁿ dt (t = cos θ) = 1/(n+1), for n > −1.
//! let pows = [(Atom::Cos, Affine::n()), (Atom::Sin, Affine::constant(1))];
//! let h = Integrand::monomial(Var::Theta, Closed::int(1), &pows).substitute_cos().unwrap();
//! let mut s = Sides::new();
//! let a = h.antiderivative(&mut s).unwrap();
//! let v = a.at(Bound::One, &mut s).unwrap().sub(&a.at(Bound::Zero, &mut s).unwrap());
//! assert_eq!((v.to_string(), s.to_string()), ("1/(n+1)".into(), "n > −1".into()));
//! ```

pub mod affine;
pub mod certificate;
pub mod constant;
mod exact_eval;
pub mod expr;
mod numeric_eval;
pub mod poly;
pub mod ratfunc;
pub mod side;
pub mod substitution;
pub mod term;

pub use affine::Affine;
pub use constant::{Basis, Canon, Closed, Pole};
pub use expr::{Expr, NotApplicable};
pub use poly::Poly;
pub use ratfunc::RatFunc;
pub use side::Sides;
pub use term::{Atom, Bound, Integrand, OutOfClass, Var};
