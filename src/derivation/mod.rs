//! Derivations as chains of checked steps: the built-in ones, performed by the symbolic kernel, and
//! the checker that verifies any chain at the three strengths of docs/math.md, § What "checked"
//! means.

pub mod annotation;
pub mod builtin;
pub mod check;
pub mod deadline;
pub mod document;
pub mod domain;
pub mod fact;
pub mod file;
pub mod latex_commands;
pub mod lower;
pub mod parser;
pub mod random;
pub mod reappearing_integral;
pub mod rules;
pub mod tokens;
pub mod user;

use serde::Serialize;

use crate::lobe::Lobe;
use crate::symbolic::Expr;

/// The rule a step applies.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Rule {
    /// The quantity being derived, as an integral at L = N.
    Definition,
    /// ∫_Ω f dω = ∫₀^{2π}∫₀^{π/2} f sin θ dθ dφ.
    SphericalCoordinates,
    /// ∫₀^{2π} dφ = 2π for an integrand of θ only.
    AzimuthIntegral,
    /// cos(θ/2) = √((1 + cos θ)/2) on [0, π].
    HalfAngle,
    /// t = cos θ, dt = −sin θ dθ, θ: 0 → π/2 ⇒ t: 1 → 0.
    Substitution,
    /// ∫_b^a = −∫_a^b.
    SwapBounds,
    /// ∫ f g′ = [f g] − ∫ f′ g.
    IntegrationByParts,
    /// A constant factor taken out of brackets and integrals.
    FactorConstant,
    /// An integral replaced by a bracket of its power-rule antiderivative.
    PowerRule,
    /// \[F\]ₐᵇ = F(b) − F(a).
    EvaluateBrackets,
    /// Algebra on constants: a common denominator, collecting terms.
    Simplify,
    /// I = A + c·I ⇒ I = A/(1 − c).
    SolveLinear,
    /// A value substituted for a named integral.
    SubstituteValue,
    /// F = 1/E.
    Reciprocal,
}

impl Rule {
    /// A short description for reports.
    pub fn describe(self) -> &'static str {
        match self {
            Rule::Definition => "definition (energy at L = N)",
            Rule::SphericalCoordinates => "spherical coordinates, dω = sin θ dθ dφ",
            Rule::AzimuthIntegral => "integrand of θ only: ∫₀^{2π} dφ = 2π",
            Rule::HalfAngle => "half-angle formula cos(θ/2) = √((1+cos θ)/2)",
            Rule::Substitution => "substitution t = cos θ, dt = −sin θ dθ",
            Rule::SwapBounds => "swap the bounds, changing the sign",
            Rule::IntegrationByParts => "integration by parts",
            Rule::FactorConstant => "factor out a constant",
            Rule::PowerRule => "power rule",
            Rule::EvaluateBrackets => "evaluate the brackets",
            Rule::Simplify => "simplify",
            Rule::SolveLinear => "solve the linear equation for the integral",
            Rule::SubstituteValue => "substitute the value of the integral",
            Rule::Reciprocal => "normalization factor F = 1/E",
        }
    }
}

/// One step: `subject = expr` by `rule`.
#[derive(Clone, Debug)]
pub struct Step {
    /// What the step is about: `E`, `Iₙ`, `F`.
    pub subject: String,
    /// For the first step of a subject, the expression it is defined as (`Iₙ` is the integral it
    /// names, `F` is 1/E); the step is checked against it.
    pub defines: Option<Expr>,
    /// The right-hand side.
    pub expr: Expr,
    /// The rule applied.
    pub rule: Rule,
    /// What the rule used, as the kernel used it (f and g′ of a by-parts step, …).
    pub facts: Vec<fact::Fact>,
}

/// A derivation: the chain of steps for one lobe.
#[derive(Clone, Debug)]
pub struct Derivation {
    /// The lobe.
    pub lobe: Lobe,
    /// The steps, in order.
    pub steps: Vec<Step>,
}

impl Derivation {
    /// The last step's expression for `subject`.
    pub fn last(&self, subject: &str) -> Option<&Expr> {
        self.steps
            .iter()
            .rev()
            .find(|s| s.subject == subject)
            .map(|s| &s.expr)
    }
}
