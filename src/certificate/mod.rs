//! Certificates of symbolic verdicts, and the small checker that re-verifies them without the
//! kernel.
//!
//! "Proved for all n > −1" is the word of the symbolic kernel. A certificate carries what the
//! kernel's proof of a step used, in a format that names no internal type (docs/certificate.md):
//! both sides as expression trees whose integrals come with an antiderivative (or the substitution
//! t = cos θ and then an antiderivative), and the domain claimed. This module checks it by the
//! simplest means and imports nothing of the kernel, the derivations or the exact layer — only
//! num-bigint, num-rational and serde — so that a bug in the big engine cannot become a false ✓
//! unless this small one has the same bug (the de Bruijn criterion):
//!
//! - an antiderivative F of f is accepted when F′ = f, by differentiation (never integration),
//!   compared in a normal form (cos(θ/2)ᵉ = ((1+cos θ)/2)^(e/2), sin²θ = 1 − cos²θ,
//!   t = 2·(1+t)/2 − 1); the integral is F(hi) − F(lo), with F continuous at the bounds (an atom
//!   vanishing there needs a positive exponent) and f integrable (such an atom's exponent in f
//!   above −1) — the fundamental theorem of calculus for improper integrals of sums of monomials,
//!   each of one sign on the open interval;
//! - t = cos θ is accepted when f(θ) = g(cos θ)·(−sin θ) in the same normal form, the bounds
//!   mapped by cos;
//! - the two sides are values Σ pᵢ(n)·π^kᵢ·2^(aᵢn+bᵢ) over a product of such factors, equal when
//!   the cross products agree term by term;
//! - the claimed domain n > L, n ∉ X is accepted when every convergence condition a·n + b > 0
//!   follows from n > L, and every zero of every denominator factor is ≤ L or in X: a polynomial
//!   factor is divided by (n − x) for each x ∈ X and what remains must be constant or have its
//!   root ≤ L; a factor with powers of two has at most Σ(deg pᵢ + 1) − 1 real zeros (Rolle), and
//!   as many exact zeros must be found in X.
//!
//! ```
//! use brdfnorm::certificate::{check, format::Certificate};
//! // ∫₀¹ tⁿ dt = 1/(n + 1) for n > −1, with the antiderivative t^(n+1)/(n+1).
//! let json = r#"{"format": "brdfnorm-certificate", "version": 1, "derivation": "example",
//!   "steps": [{"step": 1, "subject": "I", "domain": {"lower_bound": "-1", "excluded": []},
//!     "lhs": {"node": "integral", "var": "t", "lo": "0", "hi": "1",
//!             "f": [{"c": [{"num": ["1"]}], "pow": {"t": ["1", "0"]}}],
//!             "proof": {"by": "antiderivative", "antiderivative":
//!               [{"c": [{"num": ["1"], "den": ["1", "1"]}], "pow": {"t": ["1", "1"]}}]}},
//!     "rhs": {"node": "constant", "value": [{"num": ["1"], "den": ["1", "1"]}]}}]}"#;
//! let cert: Certificate = serde_json::from_str(json).unwrap();
//! assert_eq!(check(&cert).unwrap().steps, 1);
//! // The same antiderivative off by a factor 2 is rejected at the integral.
//! let wrong: Certificate = serde_json::from_str(&json.replacen(r#"["1"], "den": ["1", "1"]}], "pow": {"t": ["1", "1"]"#,
//!     r#"["2"], "den": ["1", "1"]}], "pow": {"t": ["1", "1"]"#, 1)).unwrap();
//! let e = check(&wrong).unwrap_err().to_string();
//! assert!(e.contains("step 1") && e.contains("derivative"), "{e}");
//! ```

mod algebra;
pub mod format;
mod integrand;
mod verify;

/// Why a certificate is not accepted.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum CertificateError {
    /// Not a certificate this checker reads.
    #[error("not a brdfnorm certificate of version {version}: {0}", version = format::VERSION)]
    Format(String),
    /// A fact of a step does not hold.
    #[error("step {step}: {fact}: {reason}")]
    Rejected {
        /// The step's number.
        step: usize,
        /// The fact that failed.
        fact: String,
        /// Why.
        reason: String,
    },
}

/// What an accepted certificate proved.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Accepted {
    /// Steps re-verified.
    pub steps: usize,
    /// Facts (integrals, brackets) re-derived.
    pub facts: usize,
    /// Steps the certificate says it does not carry.
    pub uncertified: usize,
}

/// Checks every step of the certificate, stopping at the first fact that fails.
///
/// # Errors
/// [`CertificateError`] naming the step and the fact.
pub fn check(c: &format::Certificate) -> Result<Accepted, CertificateError> {
    if c.format != format::FORMAT || c.version != format::VERSION {
        return Err(CertificateError::Format(format!(
            "format {:?}, version {}",
            c.format, c.version
        )));
    }
    let mut facts = 0;
    for s in &c.steps {
        facts += verify::step(s)?;
    }
    Ok(Accepted {
        steps: c.steps.len(),
        facts,
        uncertified: c.uncertified.len(),
    })
}
