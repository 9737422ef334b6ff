//! The library's error type. Bad input exits 2, failures while running exit 1.

use std::path::PathBuf;

#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A study file (or command-line value) that is not valid: names the place and the key.
    #[error("{}: {key}: {message}", place(file, *line, *column))]
    Spec { file: PathBuf, line: Option<u64>, column: Option<u64>, key: String, message: String },
    /// A bad command-line value.
    #[error("{0}")]
    Usage(String),
    /// An analysis that cannot be fitted as asked (too few rows, unknown terms).
    #[error("analysis `{model}`: {message}")]
    Fit { model: String, message: String },
    /// A file that could not be read or written; the OS error is the source.
    #[error("{}", path.display())]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// An output or input file whose content is not what latdyn wrote.
    #[error("{}: {message}", path.display())]
    Data { path: PathBuf, message: String },
    /// Some runs or shards failed and `--strict` asked for a non-zero exit.
    #[error("{0}")]
    Failed(String),
    /// A signal stopped the work between two parts; what was complete is kept.
    #[error("{message}")]
    Interrupted { signal: i32, message: String },
}

fn place(file: &std::path::Path, line: Option<u64>, column: Option<u64>) -> String {
    match (line, column) {
        (Some(l), Some(c)) => format!("{}:{l}:{c}", file.display()),
        (Some(l), None) => format!("{}:{l}", file.display()),
        _ => file.display().to_string(),
    }
}

impl Error {
    /// 2 for bad input, 1 for a failure while running, 128 + N after signal N (130 for SIGINT).
    pub fn exit_code(&self) -> u8 {
        match self {
            Error::Spec { .. } | Error::Usage(_) | Error::Fit { .. } => 2,
            Error::Io { .. } | Error::Data { .. } | Error::Failed(_) => 1,
            Error::Interrupted { signal, .. } => (128 + (*signal).clamp(0, 127)) as u8,
        }
    }

    pub fn io(path: impl Into<PathBuf>, err: std::io::Error) -> Self {
        Error::Io { path: path.into(), source: err }
    }

    pub fn data(path: impl Into<PathBuf>, message: impl std::fmt::Display) -> Self {
        Error::Data { path: path.into(), message: message.to_string() }
    }
}

pub type Result<T, E = Error> = std::result::Result<T, E>;
