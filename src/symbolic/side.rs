//! Side conditions collected while evaluating: the exponents a step excludes.

use std::collections::BTreeSet;
use std::fmt;

use rug::Rational;

use super::affine::Affine;

/// Conditions under which a symbolic computation holds: n ≠ r for each excluded r, and
/// a·n + b > 0 for each convergence condition.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Sides {
    excluded: BTreeSet<Rational>,
    positive: BTreeSet<Affine>,
}

impl Sides {
    /// No conditions.
    pub fn new() -> Self {
        Sides::default()
    }
    /// Requires e(n) ≠ 0.
    pub fn nonzero(&mut self, e: &Affine) {
        if let Some(r) = e.root() {
            self.excluded.insert(r);
        }
    }
    /// Excludes n = r.
    pub fn exclude(&mut self, r: Rational) {
        self.excluded.insert(r);
    }
    /// Requires e(n) > 0.
    pub fn positive(&mut self, e: &Affine) {
        if e.as_constant().is_none() {
            // Normalize to n > c or n < c.
            self.positive
                .insert(e.scale(&(1 / Rational::from(e.a.abs_ref()))));
        }
    }
    /// Adds another set.
    pub fn extend(&mut self, o: &Sides) {
        self.excluded.extend(o.excluded.iter().cloned());
        self.positive.extend(o.positive.iter().cloned());
    }
    /// The excluded exponents that the convergence conditions do not already exclude.
    pub fn excluded(&self) -> Vec<Rational> {
        self.excluded
            .iter()
            .filter(|r| self.admits(r))
            .cloned()
            .collect()
    }
    /// The lower bound L of "n > L", if any (the strongest one).
    pub fn lower_bound(&self) -> Option<Rational> {
        self.positive
            .iter()
            .filter(|e| e.a.cmp0().is_gt())
            .map(|e| Rational::from(-&e.b))
            .max()
    }
    /// Whether n satisfies the convergence conditions (not the exclusions).
    pub fn admits(&self, n: &Rational) -> bool {
        self.positive.iter().all(|e| e.eval(n).cmp0().is_gt())
    }
    /// Whether n satisfies every condition.
    pub fn allows(&self, n: &Rational) -> bool {
        self.admits(n) && !self.excluded.contains(n)
    }
    /// Whether there are no conditions.
    pub fn is_empty(&self) -> bool {
        self.excluded.is_empty() && self.positive.is_empty()
    }
}

/// `n > −1`, `n ≠ −2, −4`, `n > −1, n ≠ 3`, or `none`.
impl fmt::Display for Sides {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut parts = Vec::new();
        if let Some(l) = self.lower_bound() {
            parts.push(format!("n > {}", minus(&l)));
        }
        let ex = self.excluded();
        if !ex.is_empty() {
            let list: Vec<String> = ex.iter().rev().map(minus).collect();
            parts.push(format!("n ≠ {}", list.join(", ")));
        }
        if parts.is_empty() {
            f.write_str("none")
        } else {
            f.write_str(&parts.join(", "))
        }
    }
}

/// A rational with a typographic minus.
pub fn minus(r: &Rational) -> String {
    if r.cmp0().is_lt() {
        format!("−{}", Rational::from(-r))
    } else {
        r.to_string()
    }
}
