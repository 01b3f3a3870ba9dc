//! Certificates of symbolic verdicts, and the small checker that re-verifies them without the
//! kernel.
//!
//! "Proved for all n > −1" is the word of the symbolic kernel. A certificate carries what the
//! kernel's proof of a step used, in a format that names no internal type (docs/certificate.md):
//! both sides as expression trees whose integrals come with an antiderivative, or a substitution
//! and then an antiderivative, and the domain claimed. This module checks it by the simplest
//! means and imports nothing of the kernel, the derivations or the exact layer — only num-bigint,
//! num-rational and serde — so that a bug in the big engine cannot become a false ✓ unless this
//! small one has the same bug (the de Bruijn criterion).
//!
//! An integrand is a sum of c(n)·Π Bᵢ^eᵢ(n) in one variable v, each base Bᵢ = a + b·v,
//! a + b·cos(kv) or a + b·sin(kv), each exponent affine in n, each coefficient in
//! Q(n)·π^k·2^(a·n+b); a bound is a + b√2, or rπ for an angle.
//!
//! - An antiderivative F of f is accepted when F′ = f, by differentiation (never integration),
//!   compared in a normal form: bases scaled to |b| = 1, each base's powers written over the
//!   least power of their class (Bⁿ⁺¹ = Bⁿ·B), (±cos x)ᵉ = ((1 + cos 2x)/2)^(e/2), natural powers
//!   expanded in v, cos ψ, sin ψ for a common angle ψ (de Moivre, sin²ψ = 1 − cos²ψ). Every
//!   rewrite holds where the bases are positive, so every base raised to a power that is not a
//!   natural number, in f and in F, must be shown > 0 strictly between the bounds (from its
//!   values there and at the turning points of its cosine). The integral is then F(hi) − F(lo),
//!   with F continuous at the bounds (a base vanishing there needs a positive exponent, a
//!   condition on n): the fundamental theorem of calculus for an improper integral.
//! - A substitution z = u(v), u a base monotone between the bounds, is accepted when
//!   f = g(u)·u′ in the same normal form and u maps the bounds to the ones given.
//! - The two sides are values Σ pᵢ(n)·π^kᵢ·2^(aᵢn+bᵢ) over a list of denominator factors, equal
//!   when the cross products agree term by term.
//! - A step claims lhs = rhs for every n of its domain (n > L, n ∉ X) at which both sides, as
//!   written, are defined: where a denominator written in a side vanishes, that side is
//!   undefined and nothing is claimed. The claim is accepted when every convergence condition
//!   a·n + b > 0 follows from n > L, and every zero of a denominator that an integral's value
//!   brought (the s + 1 of a power rule) is ≤ L or in X — there the integral may be defined while
//!   its formula is not.
//!
//! ```
//! use brdfnorm::certificate::{check, format::Certificate};
//! // ∫₀¹ tⁿ dt = 1/(n + 1) for n > −1, with the antiderivative t^(n+1)/(n+1).
//! let json = r#"{"format": "brdfnorm-certificate", "version": 2, "derivation": "example",
//!   "steps": [{"step": 1, "subject": "I", "domain": {"lower_bound": "-1", "excluded": []},
//!     "lhs": {"node": "integral", "var": "t", "lo": "0", "hi": "1",
//!             "f": [{"c": [{"num": ["1"]}], "factors": [{"of": "v", "a": "0", "b": "1", "e": ["1", "0"]}]}],
//!             "proof": {"by": "antiderivative", "antiderivative":
//!               [{"c": [{"num": ["1"], "den": ["1", "1"]}], "factors": [{"of": "v", "a": "0", "b": "1", "e": ["1", "1"]}]}]}},
//!     "rhs": {"node": "constant", "value": [{"num": ["1"], "den": ["1", "1"]}]}}]}"#;
//! let cert: Certificate = serde_json::from_str(json).unwrap();
//! assert_eq!(check(&cert).unwrap().steps, 1);
//! // The same antiderivative off by a factor 2 is rejected at the integral.
//! let wrong: Certificate =
//!     serde_json::from_str(&json.replacen(r#"[{"num": ["1"], "den""#, r#"[{"num": ["2"], "den""#, 1)).unwrap();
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
