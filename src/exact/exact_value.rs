//! Exact values Σ c·π^p·(ln 2)^k with c ∈ Q(√2): the ring every step of a derivation lives in
//! at an integer n (docs/math.md, § Exact values and the exceptional exponents). π and ln 2 are
//! algebraically independent over Q(√2) (Lindemann; ln 2 is transcendental and π, ln 2 are not
//! known to be dependent — the kernel never needs a relation between them), so two values are
//! equal exactly when their coefficients are.

use std::collections::BTreeMap;
use std::fmt;

use rug::Rational;

use super::{QSqrt2, WithLn2};

/// Exact values Σ c·π^p·(ln 2)^k with c ∈ Q(√2): a ring, enough for every step at integer n.
///
/// ```
/// use brdfnorm::exact::{ExactVal, QSqrt2, WithLn2};
/// use rug::Rational;
/// // E = 4π(1 − ln 2), blinn-phong-brdf at n = −2.
/// let four = QSqrt2::<Rational>::from_i64(4);
/// let e = ExactVal::from_parts(1, &WithLn2::new(four.clone(), four.neg()));
/// assert_eq!(e.to_string(), "π·(4 − 4·ln 2)");
/// // Powers of π beyond the first, and below −1.
/// let q = ExactVal::pi_power(2, QSqrt2::from_i64(1)).add(&ExactVal::pi_power(-2, QSqrt2::from_i64(3)));
/// assert_eq!(q.to_string(), "π^2 + 3/π^2");
/// let half = ExactVal::pi_power(2, QSqrt2::<Rational>::new(Rational::from((1, 4)), Rational::from(0)));
/// assert_eq!(half.to_string(), "π^2/4");
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct ExactVal {
    terms: BTreeMap<(i32, u32), QSqrt2<Rational>>,
}

/// A quotient the ring cannot form.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ExactDivError {
    /// The divisor is 0.
    #[error("division by zero")]
    DivisionByZero,
    /// The divisor is a sum of several π^p·(ln 2)^k terms: its inverse is not in the ring.
    #[error("the divisor {0} is a sum with a ln 2 term")]
    SumDivisor(String),
    /// The divisor carries a factor ln 2: its inverse is not in the ring.
    #[error("the divisor {0} has a ln 2 factor")]
    Ln2Divisor(String),
}

impl ExactVal {
    /// π^p·(a + b·ln 2) for v = a + b·ln 2.
    ///
    /// ```
    /// use brdfnorm::exact::{ExactVal, QSqrt2, WithLn2};
    /// use rug::Rational;
    /// let ln2 = WithLn2::new(QSqrt2::<Rational>::zero(), QSqrt2::from_i64(1));
    /// assert_eq!(ExactVal::from_parts(0, &ln2).to_string(), "ln 2");
    /// ```
    pub fn from_parts(pi: i32, v: &WithLn2<Rational>) -> Self {
        let mut e = ExactVal::default();
        e.push((pi, 0), v.alg().clone());
        e.push((pi, 1), v.ln2_part().clone());
        e
    }

    /// π^p·c for c ∈ Q(√2).
    ///
    /// ```
    /// use brdfnorm::exact::{ExactVal, QSqrt2};
    /// use rug::Rational;
    /// // 2π: the azimuth integral.
    /// assert_eq!(ExactVal::pi_power(1, QSqrt2::<Rational>::from_i64(2)).to_string(), "2π");
    /// ```
    pub fn pi_power(pi: i32, c: QSqrt2<Rational>) -> Self {
        let mut e = ExactVal::default();
        e.push((pi, 0), c);
        e
    }

    fn push(&mut self, k: (i32, u32), v: QSqrt2<Rational>) {
        let s = match self.terms.remove(&k) {
            Some(o) => o.add(&v),
            None => v,
        };
        if !s.is_zero() {
            self.terms.insert(k, s);
        }
    }

    /// The sum.
    ///
    /// ```
    /// use brdfnorm::exact::{ExactVal, QSqrt2};
    /// use rug::Rational;
    /// let pi = ExactVal::pi_power(1, QSqrt2::<Rational>::from_i64(1));
    /// assert!(pi.add(&pi.neg()).is_zero());
    /// ```
    pub fn add(&self, o: &ExactVal) -> ExactVal {
        let mut e = self.clone();
        for (k, v) in &o.terms {
            e.push(*k, v.clone());
        }
        e
    }

    /// The negation.
    ///
    /// ```
    /// use brdfnorm::exact::{ExactVal, QSqrt2};
    /// use rug::Rational;
    /// let one = ExactVal::pi_power(0, QSqrt2::<Rational>::from_i64(1));
    /// assert_eq!(one.neg().to_string(), "−1");
    /// ```
    pub fn neg(&self) -> ExactVal {
        ExactVal {
            terms: self.terms.iter().map(|(k, v)| (*k, v.neg())).collect(),
        }
    }

    /// The product: π^p·(ln 2)^k·π^q·(ln 2)^l = π^(p+q)·(ln 2)^(k+l).
    ///
    /// ```
    /// use brdfnorm::exact::{ExactVal, QSqrt2};
    /// use rug::Rational;
    /// let r2 = ExactVal::pi_power(1, QSqrt2::<Rational>::sqrt2());
    /// // (√2·π)² = 2π²
    /// assert_eq!(r2.mul(&r2), ExactVal::pi_power(2, QSqrt2::from_i64(2)));
    /// ```
    pub fn mul(&self, o: &ExactVal) -> ExactVal {
        let mut e = ExactVal::default();
        for ((p1, l1), v1) in &self.terms {
            for ((p2, l2), v2) in &o.terms {
                e.push((p1 + p2, l1 + l2), v1.mul(v2));
            }
        }
        e
    }

    /// The quotient by a single term c·π^p (c ∈ Q(√2), c ≠ 0): the only divisors whose inverse
    /// lies in the ring.
    ///
    /// # Errors
    /// [`ExactDivError`] for 0, a sum, or a divisor with a ln 2 factor.
    ///
    /// ```
    /// use brdfnorm::exact::{ExactVal, QSqrt2};
    /// use rug::Rational;
    /// // 1/(2π) = (1/2)/π: the phong factor at n = 0.
    /// let one = ExactVal::pi_power(0, QSqrt2::<Rational>::from_i64(1));
    /// let f = one.div(&ExactVal::pi_power(1, QSqrt2::from_i64(2))).unwrap();
    /// assert_eq!(f.to_string(), "(1/2)/π");
    /// assert!(one.div(&ExactVal::default()).is_err());
    /// ```
    pub fn div(&self, o: &ExactVal) -> Result<ExactVal, ExactDivError> {
        if o.terms.is_empty() {
            return Err(ExactDivError::DivisionByZero);
        }
        if o.terms.len() != 1 {
            return Err(ExactDivError::SumDivisor(o.to_string()));
        }
        let ((p, l), v) = o.terms.iter().next().expect("one term");
        if *l != 0 {
            return Err(ExactDivError::Ln2Divisor(o.to_string()));
        }
        let inv = v.inv().map_err(|_| ExactDivError::DivisionByZero)?;
        Ok(ExactVal {
            terms: self
                .terms
                .iter()
                .map(|((p2, l2), w)| ((p2 - p, *l2), w.mul(&inv)))
                .collect(),
        })
    }

    /// Whether this is 0.
    ///
    /// ```
    /// assert!(brdfnorm::exact::ExactVal::default().is_zero());
    /// ```
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }
}

/// `π·(8/15 + 4/15·√2)`, `π·(4 − 4·ln 2)` — grouped by π power.
impl fmt::Display for ExactVal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.terms.is_empty() {
            return f.write_str("0");
        }
        let mut by_pi: BTreeMap<i32, (QSqrt2<Rational>, QSqrt2<Rational>)> = BTreeMap::new();
        // Per power of π: the algebraic and the ln 2 coefficient; higher powers of ln 2 apart.
        let mut other = Vec::new();
        for ((p, l), v) in &self.terms {
            match l {
                0 | 1 => {
                    let e = by_pi.entry(*p).or_insert((QSqrt2::zero(), QSqrt2::zero()));
                    if *l == 0 {
                        e.0 = v.clone();
                    } else {
                        e.1 = v.clone();
                    }
                }
                _ => other.push(format!("({v})·{}ln^{l} 2", pi_text(*p, "·"))),
            }
        }
        let parts: Vec<String> = by_pi
            .iter()
            .rev()
            .map(|(p, (a, b))| {
                let inner = WithLn2::new(a.clone(), b.clone()).to_string();
                match *p {
                    0 => inner,
                    -1 if !inner.contains([' ', '/']) => format!("{inner}/π"),
                    -1 => format!("({inner})/π"),
                    k if k < 0 && !inner.contains([' ', '/']) => format!("{inner}/π^{}", -k),
                    k if k < 0 => format!("({inner})/π^{}", -k),
                    _ if inner == "1" => pi_text(*p, ""),
                    _ => rational_multiple(&pi_text(*p, ""), &inner)
                        .unwrap_or_else(|| format!("{}·({inner})", pi_text(*p, ""))),
                }
            })
            .chain(other)
            .collect();
        f.write_str(&parts.join(" + "))
    }
}

/// The symbol `c` (π, π^2) times the plain rational `s` as printed (`2`, `4/3`, `−1/2`),
/// written as one term: `2π`, `4π/3`, `−π/2` — or `None` when `s` is not a plain rational.
pub(crate) fn rational_multiple(c: &str, s: &str) -> Option<String> {
    let (sign, rest) = match s.strip_prefix('−').or_else(|| s.strip_prefix('-')) {
        Some(r) => ("−", r),
        None => ("", s),
    };
    let (num, den) = match rest.split_once('/') {
        Some((a, b)) => (a, Some(b)),
        None => (rest, None),
    };
    let digits = |t: &str| !t.is_empty() && t.chars().all(|c| c.is_ascii_digit());
    if !digits(num) || !den.is_none_or(digits) {
        return None;
    }
    let num = if num == "1" { "" } else { num };
    let den = den.map_or(String::new(), |d| format!("/{d}"));
    Some(format!("{sign}{num}{c}{den}"))
}

/// π^p for p ≥ 1 as `π`, `π^2`, …, followed by `sep`; nothing for p = 0; `π^-k` for p < 0.
fn pi_text(p: i32, sep: &str) -> String {
    match p {
        0 => String::new(),
        1 => format!("π{sep}"),
        k => format!("π^{k}{sep}"),
    }
}
