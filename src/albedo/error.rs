//! What can go wrong computing directional energy.

/// The albedo layer's failures.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Error {
    /// A digit count beyond what the two computations certify (bad input).
    #[error("digits = {0} is out of range for albedo: ask for 1 to 60")]
    DigitsOutOfRange(u64),
    /// A light angle that is not a number of degrees (bad input).
    #[error("'{0}' is not an angle in degrees")]
    NotAnAngle(String),
    /// A light angle outside [0°, 90°) (bad input).
    #[error("light angle {0}° is outside [0°, 90°)")]
    AngleOutOfRange(f64),
    /// An exponent range the maximum check does not take (bad input).
    #[error(
        "the maximum check takes exponents from 0 to 4096, a positive step and at most 100000 of them, not {start}..={end} step {step}"
    )]
    CheckMaxRange {
        /// The first exponent, as given.
        start: String,
        /// The last exponent, as given.
        end: String,
        /// The step, as given.
        step: String,
    },
    /// An exponent at which E(α) is infinite off the normal although E(0) is finite (bad input):
    /// the BRDF Phong lobe (R·V)₊ⁿ(N·V) for −2 < n ≤ −1, whose zⁿ is not integrable across the
    /// arc R·V = 0 once that arc rises above the horizon.
    #[error(
        "E(α) of {lobe} is infinite for α > 0 at n = {n}: (R·V)^n is not integrable across R·V = 0 for n ≤ −1"
    )]
    ObliqueDiverges {
        /// The lobe.
        lobe: crate::lobe::Lobe,
        /// The exponent, as given.
        n: String,
    },
    /// A compensation table of a size it does not take (bad input).
    #[error(
        "a compensation table takes 1 to {max} exponents and 1 to {max} angles, not {rows} and {samples}"
    )]
    TableSize {
        /// Exponents asked for.
        rows: usize,
        /// Samples per row asked for.
        samples: usize,
        /// The limit of each.
        max: usize,
    },
    /// One of the quadratures did not converge (an internal failure).
    #[error("the {part} quadrature did not converge")]
    Quadrature {
        /// Which part of which computation.
        part: &'static str,
        /// The quadrature's report.
        #[source]
        source: crate::numeric::quadrature::NotConverged,
    },
    /// The quadratures' error claims, summed, are too large for the precision asked (an internal
    /// failure).
    #[error("the {part} quadrature did not converge (its error bound is too large)")]
    ErrorBoundTooLarge {
        /// Which part of which computation.
        part: &'static str,
    },
    /// A failure of the lobe layer (the exponent's domain).
    #[error(transparent)]
    Lobe(#[from] crate::lobe::Error),
    /// A failure of the numeric layer (rounding).
    #[error(transparent)]
    Numeric(#[from] crate::numeric::Error),
}

impl Error {
    /// Whether the failure lies in what was asked (exit 2) rather than in the computation
    /// (exit 1).
    pub fn is_bad_input(&self) -> bool {
        match self {
            Error::Quadrature { .. } | Error::ErrorBoundTooLarge { .. } => false,
            Error::Lobe(e) => e.is_bad_input(),
            Error::Numeric(e) => e.is_bad_input(),
            Error::DigitsOutOfRange(_)
            | Error::NotAnAngle(_)
            | Error::AngleOutOfRange(_)
            | Error::CheckMaxRange { .. }
            | Error::ObliqueDiverges { .. }
            | Error::TableSize { .. } => true,
        }
    }
}

/// Result with the albedo layer's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
