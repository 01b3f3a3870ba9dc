//! The certificate's file format (JSON, docs/certificate.md): what a symbolic verdict used, named
//! by mathematics only — numbers, polynomials, integrands, antiderivatives, substitutions.

use serde::{Deserialize, Serialize};

/// The `format` field of every certificate.
pub const FORMAT: &str = "brdfnorm-certificate";

/// The schema version this checker reads.
pub const VERSION: u32 = 2;

/// The certificate of one derivation: a proof for each step proved for all n.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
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
#[serde(deny_unknown_fields)]
pub struct Uncertified {
    /// The step's number.
    pub step: usize,
    /// Why.
    pub reason: String,
}

/// `lhs = rhs` for every n of `domain`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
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
#[serde(deny_unknown_fields)]
pub struct Domain {
    /// L of n > L, a rational (`"-1"`, `"3/2"`).
    pub lower_bound: Option<String>,
    /// Excluded exponents, rationals.
    pub excluded: Vec<String>,
}

/// c(n)·π^pi·2^(a·n + b) with c(n) = num(n)/den(n) and `two` = `[a, b]`, polynomials lowest
/// degree first.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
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

/// The base of a factor in the integral's variable v: a + b·v (`of` = `"v"`), a + b·cos(k·v)
/// (`"cos"`) or a + b·sin(k·v) (`"sin"`); a, b, k rationals.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Base {
    /// `v`, `cos` or `sin`.
    pub of: String,
    /// a.
    pub a: String,
    /// b.
    pub b: String,
    /// k (1 for `v`).
    #[serde(default = "one")]
    pub k: String,
}

fn one() -> String {
    "1".into()
}

/// (a + b·w)^e, w = v, cos(k·v) or sin(k·v), e = [a, b] for a·n + b.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Factor {
    /// `v`, `cos` or `sin`.
    pub of: String,
    /// a.
    pub a: String,
    /// b.
    pub b: String,
    /// k (1 for `v`).
    #[serde(default = "one")]
    pub k: String,
    /// The exponent.
    pub e: [String; 2],
}

/// c·Π factor.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Monomial {
    /// The coefficient.
    pub c: Constant,
    /// The factors.
    #[serde(default)]
    pub factors: Vec<Factor>,
}

/// A sum of monomials in one variable.
pub type Integrand = Vec<Monomial>;

/// An expression of a step's side.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "node", rename_all = "kebab-case", deny_unknown_fields)]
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
    /// ∫_lo^hi f d(var). A bound is `a`, `a+b·√2` (a, b rationals) or `r·π` (an angle).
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
#[serde(tag = "by", rename_all = "kebab-case", deny_unknown_fields)]
pub enum Proof {
    /// An antiderivative F with F′ = f: the value is F(hi) − F(lo).
    Antiderivative {
        /// F.
        antiderivative: Integrand,
    },
    /// z = u(v) with u = `map` (its factors' bases, exponent 1) monotone on the interval:
    /// f(v) = g(u(v))·u′(v), so ∫_lo^hi f dv = ∫_{u(lo)}^{u(hi)} g dz, proved by `then`.
    Substitution {
        /// u, a base in v.
        map: Base,
        /// The new variable's name.
        var: String,
        /// g, in the new variable (bases of kind `v`).
        g: Integrand,
        /// u(lo), the image of the lower bound.
        z_lo: String,
        /// u(hi), the image of the upper bound.
        z_hi: String,
        /// The proof of the integral in z.
        then: Box<Proof>,
    },
}
