//! Exact hemisphere energies E(n) and normalization factors F(n) = 1/E(n).

use std::cmp::Ordering;
use std::fmt;

use crate::exact::{QSqrt2, Rat, WithLn2};

/// E(n) = π · `over_pi`, with `over_pi` ∈ Q(√2) + Q(√2)·ln 2.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Energy<R> {
    /// E/π.
    pub over_pi: WithLn2<R>,
}

/// F(n) = 1/E(n), kept in the exact form it has.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Factor<R> {
    /// F = `times_pi` / π with `times_pi` ∈ Q(√2): every non-exceptional integer n.
    Algebraic {
        /// F·π.
        times_pi: QSqrt2<R>,
    },
    /// F = 1/(π · `energy_over_pi`) when E/π has a ln 2 part (the field Q(√2)(ln 2) is not needed
    /// beyond this one reciprocal, so it is not modelled).
    Reciprocal {
        /// E/π.
        energy_over_pi: WithLn2<R>,
    },
}

impl<R: Rat> Energy<R> {
    /// The normalization factor F = 1/E. When E/π ∈ Q(√2) the result is F·π = (E/π)⁻¹ in Q(√2)
    /// ([`Factor::Algebraic`]); with a ln 2 part it stays the reciprocal
    /// ([`Factor::Reciprocal`]).
    ///
    /// # Panics
    /// If E = 0. Never for energies of this crate's lobes, which are positive; a zero energy is an
    /// invariant violation.
    ///
    /// ```
    /// use brdfnorm::lobe::{Lobe, closed};
    /// use rug::Rational;
    /// // Phong at n = 1: E = 2π/2 = π, F = 1/π; blinn-phong at n = −2: E = 4π ln 2.
    /// assert_eq!(closed::energy::<Rational>(Lobe::Phong, 1).unwrap().factor().to_string(), "1/π");
    /// let f = closed::energy::<Rational>(Lobe::BlinnPhong, -2).unwrap().factor();
    /// assert_eq!(f.to_string(), "1/(π·(4·ln 2))");
    /// ```
    pub fn factor(&self) -> Factor<R> {
        match self.over_pi.as_algebraic() {
            Some(alg) => Factor::Algebraic {
                times_pi: alg.inv().expect("hemisphere energy is positive"),
            },
            None => Factor::Reciprocal {
                energy_over_pi: self.over_pi.clone(),
            },
        }
    }
    /// Whether E > 0, decided exactly (by [`crate::exact::WithLn2::signum`]).
    ///
    /// ```
    /// use brdfnorm::exact::{QSqrt2, WithLn2};
    /// use brdfnorm::lobe::{Energy, Lobe, closed};
    /// use rug::Rational;
    /// // E(−4) = 4π(2 ln 2 − 1) > 0, but π(1 − 2 ln 2) would not be.
    /// assert!(closed::energy::<Rational>(Lobe::BlinnPhongBrdf, -4).unwrap().is_positive());
    /// let neg = Energy::<Rational> { over_pi: WithLn2::new(QSqrt2::one(), QSqrt2::from_i64(-2)) };
    /// assert!(!neg.is_positive());
    /// ```
    pub fn is_positive(&self) -> bool {
        self.over_pi.signum() == Ordering::Greater
    }
}

/// `π·(…)`, e.g. `π·(8/15 + 4/15·√2)`.
impl<R: Rat> fmt::Display for Energy<R> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_times(f, "π", &self.over_pi.to_string())
    }
}

/// `p/(qπ)`, `(…)/π` or `1/(π·(…))`; e.g. F(1) of blinn-phong-brdf, 15(2 − √2)/(8π), is written
/// `(15/4 − 15/8·√2)/π`.
impl<R: Rat> fmt::Display for Factor<R> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Factor::Algebraic { times_pi } => {
                let s = times_pi.to_string();
                match s.split_once('/') {
                    _ if s.contains(' ') || s.contains('√') => write!(f, "({s})/π"),
                    Some((p, q)) if !q.contains('(') => write!(f, "{p}/({q}π)"),
                    Some(_) => write!(f, "({s})/π"),
                    None => write!(f, "{s}/π"),
                }
            }
            Factor::Reciprocal { energy_over_pi } => {
                f.write_str("1/(")?;
                write_times(f, "π", &energy_over_pi.to_string())?;
                f.write_str(")")
            }
        }
    }
}

fn write_times(f: &mut fmt::Formatter<'_>, c: &str, s: &str) -> fmt::Result {
    match crate::exact::rational_multiple(c, s) {
        Some(t) => f.write_str(&t),
        None if !s.contains(' ') && !s.contains('/') => write!(f, "{s}{c}"),
        None => write!(f, "{c}·({s})"),
    }
}
