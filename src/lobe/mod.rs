//! The four specular lobes of docs/math.md: integrands, domains, exceptional exponents, and their
//! hemisphere integrals E(n) = ∫_Ω lobe dω at L = N, exactly and to guaranteed digits.
//!
//! | lobe | reduced form (t = cos θ) | converges for | 0/0 at |
//! |---|---|---|---|
//! | `phong` | 2π ∫₀¹ tⁿ dt | n > −1 | — |
//! | `phong-brdf` | 2π ∫₀¹ tⁿ⁺¹ dt | n > −2 | — |
//! | `blinn-phong-brdf` | 2π ∫₀¹ ((1+t)/2)^(n/2) t dt | all n | −2, −4 |
//! | `blinn-phong` | 2π ∫₀¹ ((1+t)/2)^(n/2) dt | all n | −2 |
//!
//! At n = 0 every lobe is 1 or Lambert's cos θ, whose energies are the hemisphere's solid angle
//! 2π and ∫ cos θ dω = π:
//!
//! ```
//! use brdfnorm::lobe::{Lobe, closed};
//! let e = |l| closed::energy::<rug::Rational>(l, 0).unwrap().to_string();
//! assert_eq!([e(Lobe::Phong), e(Lobe::BlinnPhong)], ["2π", "2π"]);
//! assert_eq!([e(Lobe::PhongBrdf), e(Lobe::BlinnPhongBrdf)], ["π", "π"]);
//! ```

pub mod closed;
pub mod constants;
pub mod direct;
mod error;
mod exponent;
pub mod float;
pub mod forms;
mod rounded;
pub mod stable;
mod value;

use std::fmt;
use std::str::FromStr;

use rug::Rational;
use serde::{Deserialize, Serialize};

pub use error::{Error, Result};
pub use exponent::{Exponent, MAX_EXACT_N, MAX_REAL_N, checked_range, parse_range};
pub use rounded::{EXACT_BINARY_LIMIT, Quantity, binary, digits, factor_digits};
pub use value::{Energy, Factor};

/// A specular lobe, normalized at L = N (docs/math.md, § The four lobes).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Lobe {
    /// Original Phong, cosⁿθ: F = (n+1)/(2π).
    Phong,
    /// Modified Phong as a BRDF, cosⁿ⁺¹θ: F = (n+2)/(2π).
    PhongBrdf,
    /// Blinn-Phong as a BRDF, cosⁿ(θ/2)·cos θ: F = (n+2)(n+4)/(8π(2^(−n/2)+n)).
    BlinnPhongBrdf,
    /// Original Blinn-Phong, cosⁿ(θ/2): F = (n+2)/(8π(1 − 2^(−(n+2)/2))).
    BlinnPhong,
}

impl Lobe {
    /// All four, in the order of docs/math.md.
    pub const ALL: [Lobe; 4] = [
        Lobe::Phong,
        Lobe::PhongBrdf,
        Lobe::BlinnPhongBrdf,
        Lobe::BlinnPhong,
    ];

    /// The name used on the command line and in reports; [`Lobe`]'s `FromStr` reads it back.
    ///
    /// ```
    /// use brdfnorm::lobe::Lobe;
    /// assert_eq!(Lobe::BlinnPhongBrdf.name(), "blinn-phong-brdf");
    /// assert_eq!("phong-brdf".parse::<Lobe>().unwrap(), Lobe::PhongBrdf);
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Lobe::Phong => "phong",
            Lobe::PhongBrdf => "phong-brdf",
            Lobe::BlinnPhongBrdf => "blinn-phong-brdf",
            Lobe::BlinnPhong => "blinn-phong",
        }
    }

    /// The lobe at L = N as a function of the polar angle θ of V (θ/2 is then the half-vector's
    /// angle), as text for reports.
    ///
    /// ```
    /// use brdfnorm::lobe::Lobe;
    /// assert_eq!(Lobe::BlinnPhong.integrand_theta(), "cos^n(θ/2)");
    /// ```
    pub fn integrand_theta(self) -> &'static str {
        match self {
            Lobe::Phong => "cos^n θ",
            Lobe::PhongBrdf => "cos^(n+1) θ",
            Lobe::BlinnPhongBrdf => "cos^n(θ/2) · cos θ",
            Lobe::BlinnPhong => "cos^n(θ/2)",
        }
    }

    /// The reduced one-dimensional integrand in t = cos θ, with E = 2π ∫₀¹ (this) dt (the azimuth
    /// gives 2π, and dω = sin θ dθ dφ = −dt dφ), as text; cos²(θ/2) = (1+t)/2 gives the Blinn-Phong
    /// forms.
    ///
    /// ```
    /// use brdfnorm::lobe::Lobe;
    /// assert_eq!(Lobe::BlinnPhongBrdf.integrand_t(), "((1+t)/2)^(n/2) · t");
    /// ```
    pub fn integrand_t(self) -> &'static str {
        match self {
            Lobe::Phong => "t^n",
            Lobe::PhongBrdf => "t^(n+1)",
            Lobe::BlinnPhongBrdf => "((1+t)/2)^(n/2) · t",
            Lobe::BlinnPhong => "((1+t)/2)^(n/2)",
        }
    }

    /// The bound b such that the hemisphere integral converges exactly for n > b: ∫₀¹ tⁿ dt needs
    /// n > −1, ∫₀¹ tⁿ⁺¹ dt needs n > −2, and the Blinn-Phong integrands are bounded on [0, 1] for
    /// every real n ((1+t)/2 ≥ 1/2), so `None`.
    ///
    /// ```
    /// use brdfnorm::lobe::Lobe;
    /// assert_eq!(Lobe::Phong.convergence_bound(), Some(-1));
    /// assert_eq!(Lobe::PhongBrdf.convergence_bound(), Some(-2));
    /// assert_eq!(Lobe::BlinnPhong.convergence_bound(), None);
    /// ```
    pub fn convergence_bound(self) -> Option<i64> {
        match self {
            Lobe::Phong => Some(-1),
            Lobe::PhongBrdf => Some(-2),
            Lobe::BlinnPhongBrdf | Lobe::BlinnPhong => None,
        }
    }

    /// The integer exponents at which the closed form is 0/0 and E involves ln 2 (docs/math.md,
    /// "Exact values and the exceptional exponents"): the common zeros of numerator and
    /// denominator, n + 2^(−n/2) = 0 = (n+2)(n+4) at n = −2, −4, and 1 − 2^(−(n+2)/2) = 0 = n + 2
    /// at n = −2.
    ///
    /// ```
    /// use brdfnorm::lobe::Lobe;
    /// assert_eq!(Lobe::BlinnPhongBrdf.exceptional(), &[-2, -4]);
    /// assert_eq!(Lobe::BlinnPhong.exceptional(), &[-2]);
    /// assert!(Lobe::Phong.exceptional().is_empty());
    /// ```
    pub fn exceptional(self) -> &'static [i64] {
        match self {
            Lobe::Phong | Lobe::PhongBrdf => &[],
            Lobe::BlinnPhongBrdf => &[-2, -4],
            Lobe::BlinnPhong => &[-2],
        }
    }

    /// [`Lobe::check_domain`] for an integer n, and |n| ≤ [`MAX_EXACT_N`]: what the exact routes
    /// take (their arithmetic on n is i64, and 2^(−n/2) has |n|/2 bits).
    ///
    /// # Errors
    /// [`Error::Diverges`] or [`Error::ExponentOutOfRange`].
    ///
    /// ```
    /// use brdfnorm::lobe::{Lobe, MAX_EXACT_N};
    /// assert!(Lobe::BlinnPhong.check_exact(-2).is_ok());
    /// assert!(Lobe::Phong.check_exact(-1).is_err());
    /// assert!(Lobe::BlinnPhong.check_exact(MAX_EXACT_N as i64 + 1).is_err());
    /// ```
    pub fn check_exact(self, n: i64) -> Result<()> {
        if n.unsigned_abs() > MAX_EXACT_N {
            return Err(Error::ExponentOutOfRange {
                n: n.to_string(),
                what: "exact evaluation",
                max: MAX_EXACT_N,
            });
        }
        self.check_domain(&Rational::from(n))
    }

    /// Checks that the hemisphere integral converges at the exact rational `n`, i.e. n > the
    /// [`Lobe::convergence_bound`].
    ///
    /// # Errors
    /// [`Error::Diverges`], e.g. "phong diverges for n ≤ −1 (got n = −1)".
    ///
    /// ```
    /// use brdfnorm::lobe::Lobe;
    /// use rug::Rational;
    /// // ∫₀¹ t^(−1/2) dt = 2 converges; ∫₀¹ t⁻¹ dt does not.
    /// assert!(Lobe::Phong.check_domain(&Rational::from((-1, 2))).is_ok());
    /// assert!(Lobe::Phong.check_domain(&Rational::from(-1)).is_err());
    /// assert!(Lobe::BlinnPhong.check_domain(&Rational::from(-1000)).is_ok());
    /// ```
    pub fn check_domain(self, n: &Rational) -> Result<()> {
        match self.convergence_bound() {
            Some(b) if *n <= b => Err(Error::Diverges {
                lobe: self,
                bound: b,
                n: n.to_string(),
            }),
            _ => Ok(()),
        }
    }
}

impl fmt::Display for Lobe {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Lobe {
    type Err = Error;
    /// Parses a lobe name as printed by [`Lobe::name`].
    fn from_str(s: &str) -> Result<Self> {
        Lobe::ALL
            .into_iter()
            .find(|l| l.name() == s)
            .ok_or_else(|| Error::UnknownLobe(s.to_string()))
    }
}
