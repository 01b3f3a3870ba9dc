//! The certificate's file format (JSON, docs/certificate.md): what a symbolic verdict used, named
//! by mathematics only — numbers, polynomials, integrands, antiderivatives, substitutions.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

/// The `format` field of every certificate.
pub const FORMAT: &str = "brdfnorm-certificate";

/// The schema version this checker reads.
pub const VERSION: u32 = 1;

/// The certificate of one derivation: a proof for each step proved for all n.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Certificate {
    /// Always [`FORMAT`].
    pub format: String,
    /// Always [`VERSION`].
    pub version: u32,
    /// What was derived (a lobe's name, or a file).
    pub derivation: String,
    /// The steps proved for all n.
    pub steps: Vec<Step>,
    /// Steps proved by the kernel that the certificate does not carry, with the reason.
    #[serde(default)]
    pub uncertified: Vec<Uncertified>,
}

/// A step the certificate does not carry.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Uncertified {
    /// The step's number.
    pub step: usize,
    /// Why.
    pub reason: String,
}

/// `lhs = rhs` for every n of `domain`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Step {
    /// The step's number in the derivation (1-based).
    pub step: usize,
    /// What the step is about (`E`, `Iₙ`, `F`).
    pub subject: String,
    /// Where the equality is claimed.
    pub domain: Domain,
    /// The left side.
    pub lhs: Node,
    /// The right side.
    pub rhs: Node,
}

/// n > lower_bound (if given) and n ∉ excluded.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Domain {
    /// L of n > L, a rational (`"-1"`, `"3/2"`).
    pub lower_bound: Option<String>,
    /// Excluded exponents, rationals.
    pub excluded: Vec<String>,
}

/// c(n)·π^pi·2^(a·n + b) with c(n) = num(n)/den(n) and `two` = `[a, b]`, polynomials lowest
/// degree first.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Term {
    /// The numerator's coefficients (rationals), lowest degree first.
    pub num: Vec<String>,
    /// The denominator's coefficients; empty for 1.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub den: Vec<String>,
    /// The power of π.
    #[serde(default)]
    pub pi: i64,
    /// The power of two, [a, b] for 2^(a·n + b).
    #[serde(default = "zero_affine")]
    pub two: [String; 2],
}

fn zero_affine() -> [String; 2] {
    ["0".into(), "0".into()]
}

/// A constant in n: a sum of terms.
pub type Constant = Vec<Term>;

/// c·Π atomᵉ, e = [a, b] for a·n + b; atoms `t`, `(1+t)/2`, `cos θ`, `sin θ`, `(1+cos θ)/2`,
/// `cos(θ/2)`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Monomial {
    /// The coefficient.
    pub c: Constant,
    /// Each atom's exponent.
    #[serde(default)]
    pub pow: BTreeMap<String, [String; 2]>,
}

/// A sum of monomials in one variable.
pub type Integrand = Vec<Monomial>;

/// An expression of a step's side.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "node", rename_all = "kebab-case")]
pub enum Node {
    /// A constant.
    Constant {
        /// Its value.
        value: Constant,
    },
    /// A sum.
    Sum {
        /// The terms.
        terms: Vec<Node>,
    },
    /// A product.
    Product {
        /// The factors.
        factors: Vec<Node>,
    },
    /// num / den.
    Quotient {
        /// The numerator.
        num: Box<Node>,
        /// The denominator.
        den: Box<Node>,
    },
    /// −of.
    Negation {
        /// The negated expression.
        of: Box<Node>,
    },
    /// A value shown by name (`Iₙ`).
    Named {
        /// The name.
        name: String,
        /// The value.
        value: Box<Node>,
    },
    /// ∫_lo^hi f d(var), var `t` or `θ`, bounds `0`, `1`, `π/2`.
    Integral {
        /// The variable.
        var: String,
        /// The integrand.
        f: Integrand,
        /// The lower bound.
        lo: String,
        /// The upper bound.
        hi: String,
        /// How its value is found.
        proof: Proof,
    },
    /// \[f\]_lo^hi = f(hi) − f(lo).
    Bracket {
        /// The variable.
        var: String,
        /// The function.
        f: Integrand,
        /// The lower bound.
        lo: String,
        /// The upper bound.
        hi: String,
    },
    /// ∫_Ω lobe dω over the upper hemisphere = 2π·∫₀^{π/2} lobe·sin θ dθ (dω = sin θ dθ dφ, the
    /// lobe independent of φ); `proof` is the θ integral's.
    Hemisphere {
        /// The lobe, in θ.
        lobe: Integrand,
        /// The proof of ∫₀^{π/2} lobe·sin θ dθ.
        proof: Proof,
    },
    /// ∫₀^{2π} ∫₀^{π/2} f dθ dφ = 2π·∫₀^{π/2} f dθ (f independent of φ).
    Double {
        /// The integrand, in θ.
        f: Integrand,
        /// The proof of ∫₀^{π/2} f dθ.
        proof: Proof,
    },
}

/// How the value of ∫_lo^hi f is established.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "by", rename_all = "kebab-case")]
pub enum Proof {
    /// An antiderivative F with F′ = f: the value is F(hi) − F(lo).
    Antiderivative {
        /// F.
        antiderivative: Integrand,
    },
    /// t = cos θ (dt = −sin θ dθ): f(θ) = g(cos θ)·(−sin θ), so ∫_a^b f dθ = ∫_{cos a}^{cos b}
    /// g dt, proved by `then`.
    CosSubstitution {
        /// g, in t.
        g: Integrand,
        /// cos a, the image of the lower bound.
        t_lo: String,
        /// cos b, the image of the upper bound.
        t_hi: String,
        /// The proof of the integral in t.
        then: Box<Proof>,
    },
}
