//! # brdfnorm
//!
//! Derives and verifies the energy-normalization factors of specular lobes — Phong (n+1)/(2π),
//! modified Phong (n+2)/(2π), Blinn-Phong (n+2)(n+4)/(8π(2^(−n/2)+n)) — exactly for integer
//! exponents and to any number of correctly rounded digits for real ones.
//!
//! The energy of a lobe at L = N is a hemisphere integral E(n) = 2π ∫₀¹ f(t) dt (t = cos θ), and
//! the normalization factor is F(n) = 1/E(n). For integer n, E(n)/π lies in Q(√2) — or, at the
//! exceptional exponents where the closed form is 0/0, in Q(√2) + Q(√2)·ln 2:
//!
//! ```
//! use brdfnorm::lobe::{Lobe, closed, direct};
//! use rug::Rational;
//!
//! // Route (a), the closed form, and route (b), direct integration: equal as exact numbers.
//! let a = closed::energy::<Rational>(Lobe::BlinnPhongBrdf, 37).unwrap();
//! let b = direct::energy::<Rational>(Lobe::BlinnPhongBrdf, 37).unwrap();
//! assert_eq!(a, b);
//!
//! // At n = 0 the Blinn-Phong BRDF lobe is Lambert's cosine: F = 1/π.
//! let f = closed::energy::<Rational>(Lobe::BlinnPhongBrdf, 0).unwrap().factor();
//! assert_eq!(f.to_string(), "1/π");
//! ```
//!
//! Correctly rounded digits, at any real n typed exactly — even next to the 0/0 point n = −2:
//!
//! ```
//! use brdfnorm::lobe::{Exponent, Lobe};
//! let n: Exponent = "-1.999999999999".parse().unwrap();
//! let f = brdfnorm::lobe::factor_digits(Lobe::BlinnPhongBrdf, &n, 25).unwrap();
//! assert_eq!(f.to_string(), "0.2593343339362804323847803");
//! ```
//!
//! A derivation, performed by the symbolic kernel and checked step by step — symbolically for
//! all n, exactly at each integer n of a range, numerically at real n:
//!
//! ```
//! use brdfnorm::derivation::{builtin, check};
//! use brdfnorm::lobe::Lobe;
//! let d = builtin::derivation(Lobe::Phong).unwrap();
//! let r = check::check(&d, &check::CheckConfig::default(), None);
//! assert!(r.holds);
//! // Its last step is the closed form: F = (n+1)/(2π).
//! assert!(r.steps.last().unwrap().expr.contains("(n+1)/(2π)"));
//! ```
//!
//! A derivation as a person writes it, checked; the false step is found with a witness n:
//!
//! ```
//! use brdfnorm::derivation::{document::Kind, file::parse_document, user};
//! let text = "n: integer >= 0\nE = int_0^1 2 pi t^n dt\n  = 2 pi/(n+2)\n";
//! let doc = parse_document(text.as_bytes(), Kind::Deriv, None).unwrap();
//! let r = user::check_file_with("mine.deriv", &doc, &user::Options::new((0, 64), 30));
//! assert!(!r.holds); // ∫₀¹ tⁿ dt = 1/(n+1), not 1/(n+2)
//! ```
//!
//! The constant a shader should carry, correctly rounded to f32, and its GLSL source:
//!
//! ```
//! use brdfnorm::lobe::{Exponent, Lobe, constants};
//! use brdfnorm::numeric::binary::Binary;
//! use brdfnorm::report::shader::{self, Format, Target};
//! let n = Exponent::from_integer(37);
//! let c = constants::constant_for(Lobe::BlinnPhongBrdf, "37", &n).unwrap();
//! assert_eq!(c.f32, 1.7195185_f32);
//! let glsl = shader::constant(Target::new(Format::Glsl, Binary::F32).unwrap(), &c);
//! assert!(glsl.contains("const float BLINN_PHONG_BRDF_NORM_37 = 1.7195185;"));
//! ```
//!
//! [`verify`] runs both exact routes against each other over a range, and holds the printed
//! digits to the direct integral's, correctly rounded from its enclosure. The layers, bottom to top — [`exact`], [`numeric`], [`symbolic`], [`lobe`],
//! [`albedo`], [`derivation`], [`verify`], [`study`], [`report`], [`error`] — each use only
//! those below; docs/architecture.md draws them and docs/math.md states the mathematics.
#![warn(missing_docs)]

pub mod albedo;
pub mod certificate;
pub mod derivation;
pub mod error;
pub mod exact;
pub mod lobe;
pub mod numeric;
pub mod report;
pub mod study;
pub mod symbolic;
pub mod verify;

pub use error::{Error, Result};
pub use lobe::{Quantity, binary, digits, factor_digits};

/// The README's Rust examples, compiled and run as doctests so that they stay true.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
