//! What a built-in step used, as typed values: the integrand and its antiderivative of a power
//! rule, the four functions of an integration by parts, a substitution's bounds. The report
//! typesets them (no prose is built here) and a certificate can carry them.

use std::fmt;

use crate::symbolic::{Affine, Bound, Expr, Integrand};

/// How the lobe's angle is measured at L = N.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LobeAngle {
    /// Phong: the mirror direction R is the normal N, so R·V = cos θ.
    Mirror,
    /// Blinn–Phong: the half vector's angle is half the view angle, θₕ = θ/2.
    HalfVector,
}

/// One fact a step used.
#[derive(Clone, Debug, PartialEq)]
pub enum Fact {
    /// The lobe, as a function of the view angle θ at L = N.
    Lobe {
        /// The lobe (cosⁿθ, cosⁿ(θ/2)·cos θ, …).
        lobe: Integrand,
        /// How its angle relates to θ.
        angle: LobeAngle,
    },
    /// A name for a value: `name := value`.
    Names {
        /// The name (`Iₙ`).
        name: String,
        /// What it names.
        value: Expr,
    },
    /// ∫ f·g′ = [f·g] − ∫ f′·g.
    ByParts {
        /// The factor differentiated.
        f: Integrand,
        /// The factor integrated.
        g_prime: Integrand,
        /// f′.
        f_prime: Integrand,
        /// g, an antiderivative of g′.
        g: Integrand,
    },
    /// cosᵉ(π/2) = 0, which needs e > 0.
    CosVanishes {
        /// The exponent e.
        exponent: Affine,
    },
    /// The named integral appears on both sides of the equation, which is solved for it.
    Reappears {
        /// The integral's name.
        name: String,
    },
    /// `subject = value`, substituted.
    Substitutes {
        /// What is substituted into (`E`).
        subject: String,
        /// Its value in terms of a named integral.
        value: Expr,
    },
    /// The half-angle identity, which holds for 0 ≤ θ ≤ π.
    HalfAngleRange,
    /// t = cos θ maps each θ bound to a t bound.
    Substitution {
        /// (θ bound, its image t = cos θ).
        bounds: Vec<(Bound, Bound)>,
    },
    /// ∫ f = F by the power rule.
    PowerRule {
        /// The integrand.
        f: Integrand,
        /// Its antiderivative.
        anti: Integrand,
    },
    /// The line is written over a common denominator, as the source writes it.
    CommonDenominator,
    /// The line is the kernel's canonical form of the value.
    CanonicalForm,
}

impl fmt::Display for Fact {
    /// The fact in the plain-text notation of `derive`'s text output and JSON.
    ///
    /// ```
    /// use brdfnorm::derivation::fact::Fact;
    /// use brdfnorm::symbolic::{Affine, Bound};
    /// let f = Fact::Substitution { bounds: vec![(Bound::Zero, Bound::One)] };
    /// assert_eq!(f.to_string(), "θ = 0 ↦ t = 1");
    /// let v = Fact::CosVanishes { exponent: Affine::n().add_const(1) };
    /// assert_eq!(v.to_string(), "cos^(n+1)(π/2) = 0 for n+1 > 0");
    /// ```
    fn fmt(&self, out: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Fact::Lobe { lobe, angle } => match angle {
                LobeAngle::Mirror => write!(out, "lobe {lobe} at L = N (R = N, R·V = cos θ)"),
                LobeAngle::HalfVector => write!(out, "lobe {lobe} at L = N: θₕ = θ/2"),
            },
            Fact::Names { name, value } => write!(out, "{name} := {value}"),
            Fact::ByParts {
                f,
                g_prime,
                f_prime,
                g,
            } => write!(out, "f = {f}, g′ = {g_prime}: f′ = {f_prime}, g = {g}"),
            Fact::CosVanishes { exponent } => {
                write!(out, "cos^({exponent})(π/2) = 0 for {exponent} > 0")
            }
            Fact::Reappears { name } => write!(out, "{name} appears on both sides"),
            Fact::Substitutes { subject, value } => write!(out, "{subject} = {value}"),
            Fact::HalfAngleRange => write!(out, "valid for 0 ≤ θ ≤ π"),
            Fact::Substitution { bounds } => {
                for (k, (from, to)) in bounds.iter().enumerate() {
                    if k > 0 {
                        out.write_str(", ")?;
                    }
                    write!(out, "θ = {} ↦ t = {}", from.text(), to.text())?;
                }
                Ok(())
            }
            Fact::PowerRule { f, anti } => {
                write!(out, "∫ {f} d{} = {anti}", f.var().symbol())
            }
            Fact::CommonDenominator => write!(out, "common denominator"),
            Fact::CanonicalForm => write!(out, "canonical form"),
        }
    }
}

/// The facts as one note: joined by `; `.
pub fn note(facts: &[Fact]) -> String {
    facts
        .iter()
        .map(Fact::to_string)
        .collect::<Vec<_>>()
        .join("; ")
}
