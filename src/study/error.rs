//! What can go wrong in a study.

/// The studies' failures.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum Error {
    /// A method name that is not one of the study's (bad input).
    #[error("unknown method '{name}'; expected one of: {expected}")]
    UnknownMethod {
        /// The name given.
        name: String,
        /// The study's method names, comma-separated.
        expected: String,
    },
    /// Exponents where none of a lobe's approximations applies (bad input: the result would be
    /// empty).
    #[error("no approximation of {lobe} applies at n = {n}: {why}")]
    NoApproximation {
        /// The lobe.
        lobe: crate::lobe::Lobe,
        /// The exponents asked for, as typed.
        n: String,
        /// Where the approximations start.
        why: String,
    },
    /// A failure of the lobe layer.
    #[error(transparent)]
    Lobe(#[from] crate::lobe::Error),
    /// A failure of the numeric layer.
    #[error(transparent)]
    Numeric(#[from] crate::numeric::Error),
}

impl Error {
    /// Whether the failure lies in what was asked (exit 2) rather than in the computation
    /// (exit 1).
    pub fn is_bad_input(&self) -> bool {
        match self {
            Error::UnknownMethod { .. } | Error::NoApproximation { .. } => true,
            Error::Lobe(e) => e.is_bad_input(),
            Error::Numeric(e) => e.is_bad_input(),
        }
    }
}

/// Result with the studies' [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
