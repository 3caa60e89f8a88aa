//! The command-line tests, one module per command group, in one test
//! binary. `fuzz.rs` stays a binary of its own: its cases take turns
//! for the cores the budgets assume.

mod cli;
mod common;
mod design;
mod geometry;
mod sweep;
