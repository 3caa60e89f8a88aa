//! The library's error type: one enum wrapping the errors of each layer.

use std::path::PathBuf;

use crate::integrators::IntegrationError;
use crate::model::ModelError;
use crate::output::OutputError;
use crate::scenario::ScenarioError;

/// Anything that can stop a run.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A scenario file is missing, malformed or breaks a rule.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// The model cannot be built or started (no static equilibrium …).
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The integration failed (blow-up, step too small, chattering).
    #[error(transparent)]
    Integration(#[from] IntegrationError),
    /// A result file or the output folder could not be prepared or
    /// written ([`crate::output`]).
    #[error(transparent)]
    Output(#[from] OutputError),
    /// A result file could not be written.
    #[error("{}: cannot write: {source}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
}
