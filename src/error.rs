//! The crate's top-level error: every layer's failure, converted with `#[from]`, plus what only
//! a whole command can get wrong (reading its input files). It sits above every layer — no layer
//! below imports it — and says for each failure whether it is bad input (exit 2) or an internal
//! failure (exit 1).

use std::path::PathBuf;

/// Everything that can go wrong in a brdfnorm command.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A failure of the numeric layer.
    #[error(transparent)]
    Numeric(#[from] crate::numeric::Error),
    /// A failure of the lobe layer.
    #[error(transparent)]
    Lobe(#[from] crate::lobe::Error),
    /// A failure of the albedo layer.
    #[error(transparent)]
    Albedo(#[from] crate::albedo::Error),
    /// A failure of the studies.
    #[error(transparent)]
    Study(#[from] crate::study::Error),
    /// A failure rendering or writing outputs.
    #[error(transparent)]
    Report(#[from] crate::report::Error),
    /// A `--domain` that cannot be read.
    #[error("--domain: {0}")]
    Domain(#[from] crate::derivation::domain::DomainError),
    /// A file that cannot be read.
    #[error("cannot read {path}: {source}")]
    Read {
        /// The path.
        path: PathBuf,
        /// The operating system's report.
        #[source]
        source: std::io::Error,
    },
    /// A file that is not a certificate of `albedo --prove-max`.
    #[error("{}: not a peak-box certificate: {reason}", .path.display())]
    NotABoxCertificate {
        /// The path.
        path: PathBuf,
        /// What the JSON reader said.
        reason: String,
    },
    /// A derivation document that cannot be parsed.
    #[error("{path}:{}:{}: {}", .source.line, .source.column, .source.message)]
    Document {
        /// The path, as given.
        path: String,
        /// Where and why.
        #[source]
        source: crate::derivation::document::FileError,
    },
    /// A built-in derivation left the kernel's class (an internal failure).
    #[error("{err}: {reason}", err = .0, reason = .0.source)]
    BuiltinDerivation(#[from] crate::derivation::builtin::BuiltinError),
}

impl Error {
    /// Whether the failure lies in what was asked — an argument, an input file, an output
    /// place — (exit 2) rather than in the computation (exit 1).
    pub fn is_bad_input(&self) -> bool {
        match self {
            Error::Numeric(e) => e.is_bad_input(),
            Error::Lobe(e) => e.is_bad_input(),
            Error::Albedo(e) => e.is_bad_input(),
            Error::Study(e) => e.is_bad_input(),
            Error::Report(e) => e.is_bad_input(),
            Error::BuiltinDerivation(_) => false,
            Error::Domain(_)
            | Error::Read { .. }
            | Error::NotABoxCertificate { .. }
            | Error::Document { .. } => true,
        }
    }

    /// The process exit code for this failure: 2 for bad input, 1 for an internal failure.
    pub fn exit_code(&self) -> u8 {
        if self.is_bad_input() { 2 } else { 1 }
    }
}

/// Result with the crate's top-level [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
