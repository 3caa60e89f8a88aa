//! The figures of a run: rope tensions and load height against time
//! (shared with the desktop application in [`offcrane_plot::paper`]).

pub use offcrane_plot::paper::{run_figure, short_name};
