//! What can go wrong rendering and writing outputs.

use std::path::PathBuf;

/// The report layer's failures.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// An output path that is a file where a directory is wanted (bad input).
    #[error("cannot write into {0}: it is a file, not a directory")]
    NotADirectory(PathBuf),
    /// An output page whose path has no file name (an internal failure).
    #[error("{0}: not a file name")]
    NotAFileName(PathBuf),
    /// An output file in a directory that does not exist (bad input, found before any work).
    #[error("cannot write into {0}: no such directory")]
    MissingDirectory(PathBuf),
    /// An output file's path that names a directory (bad input).
    #[error("cannot write {0}: it is a directory, not a file")]
    NotAFile(PathBuf),
    /// Standard output could not be written (a full disk behind a redirection): an internal
    /// failure. A closed pipe is not one.
    #[error("cannot write to standard output: {0}")]
    Stdout(#[source] std::io::Error),
    /// A directory that cannot be created or a file that cannot be written.
    #[error("cannot write {path}: {source}")]
    Write {
        /// The path.
        path: PathBuf,
        /// The operating system's report.
        #[source]
        source: std::io::Error,
    },
    /// The bench data for the speed pages does not parse.
    #[error("bench data: {0}")]
    BenchData(#[source] serde_json::Error),
    /// A chart could not be drawn (an internal failure).
    #[cfg(feature = "charts")]
    #[error(transparent)]
    Chart(#[from] super::chart::ChartError),
    /// An image could not be encoded (an internal failure).
    #[error("encoding an image failed: {0}")]
    Image(String),
    /// A `--name` no shader language accepts (bad input).
    #[error(
        "'{0}' is not a name a shader accepts: letters, digits and _, not starting with a digit"
    )]
    NotAName(String),
    /// A generated page refers to something its generator did not make: a formula whose box was
    /// not recorded (the HTML writes MathML from boxes only), a chart that was not drawn.
    #[error("a generated page is inconsistent: {0}")]
    Inconsistent(String),
    /// WGSL has no 64-bit float (bad input).
    #[error("WGSL has no f64 type; its constants are f32")]
    WgslHasNoF64,
    /// A built-in derivation left the kernel's class (an internal failure).
    #[error("{err}: {reason}", err = .0, reason = .0.source)]
    BuiltinDerivation(#[from] crate::derivation::builtin::BuiltinError),
    /// A failure of the lobe layer.
    #[error(transparent)]
    Lobe(#[from] crate::lobe::Error),
    /// A failure of the albedo layer.
    #[error(transparent)]
    Albedo(#[from] crate::albedo::Error),
    /// A failure of the studies.
    #[error(transparent)]
    Study(#[from] crate::study::Error),
}

impl Error {
    /// Whether the failure lies in what was asked (exit 2) rather than in the computation
    /// (exit 1). An output place the user cannot write to (no permission, a read-only
    /// filesystem, a missing directory) is the user's to fix, so it counts as input; a failure
    /// while writing (ENOSPC, EIO) does not.
    pub fn is_bad_input(&self) -> bool {
        use std::io::ErrorKind as K;
        match self {
            Error::Write { source, .. } => matches!(
                source.kind(),
                K::PermissionDenied
                    | K::ReadOnlyFilesystem
                    | K::NotFound
                    | K::NotADirectory
                    | K::IsADirectory
                    | K::InvalidFilename
            ),
            Error::Stdout(_) => false,
            Error::NotADirectory(_)
            | Error::MissingDirectory(_)
            | Error::NotAFile(_)
            | Error::NotAName(_)
            | Error::WgslHasNoF64 => true,
            Error::BenchData(_) => true,
            #[cfg(feature = "charts")]
            Error::Chart(_) => false,
            Error::NotAFileName(_)
            | Error::Image(_)
            | Error::BuiltinDerivation(_)
            | Error::Inconsistent(_) => false,
            Error::Lobe(e) => e.is_bad_input(),
            Error::Albedo(e) => e.is_bad_input(),
            Error::Study(e) => e.is_bad_input(),
        }
    }
}

/// Result with the report layer's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
