//! The library's error type: one enum wrapping the errors of each layer.

use crate::integrators::IntegrationError;
use crate::model::ModelError;
use crate::output::OutputError;
use crate::scenario::{RunBoundError, ScenarioError};

/// Anything that can stop a run.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A scenario file is missing, malformed or breaks a rule.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// The run settings of a scenario built in code break a bound of
    /// `[run]` (the reader of case files checks them already).
    #[error("run settings: {0}")]
    Settings(#[from] RunBoundError),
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
    /// The lift attempts asked for cannot be made as the case stands (e.g.
    /// a wave record too short to hold them all).
    #[error("lift attempts: {0}")]
    Attempts(String),
}
