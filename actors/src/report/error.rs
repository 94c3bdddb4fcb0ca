//! Why a figure could not be written.

use std::path::PathBuf;

/// A figure (or the report folder) that could not be written, and the path it was for.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// Creating the folder or writing a file failed.
    #[error("cannot write {}: {source}", path.display())]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// plotters refused to draw the figure. Kept as text: plotters' error type borrows its
    /// backend's, which would tie this enum to one backend.
    #[error("cannot draw {}: {message}", path.display())]
    Draw { path: PathBuf, message: String },
}
