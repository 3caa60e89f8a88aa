//! `offcrane geometry`: a side elevation of a case's crane with its frames,
//! at the static equilibrium of t = 0 ([`offcrane_plot::geometry`]).

use std::path::{Path, PathBuf};

use clap::Args;
use offcrane::model::CraneModel;
use offcrane::output;
use offcrane::scenario::{file_kind, load_scenario, FileKind};
use offcrane_plot::geometry::{write_geometry, GEOMETRY_OUTPUTS};

use crate::figures::short_name;
use crate::Failure;

/// Arguments of `offcrane geometry`.
#[derive(Debug, Args)]
pub struct GeometryArgs {
    /// Load case file (TOML): its crane, load and deck at t = 0.
    pub scenario: PathBuf,
    /// Output directory for geometry.png and geometry.svg.
    #[arg(long, default_value = "out/geometry")]
    pub out: PathBuf,
    /// Print nothing.
    #[arg(long)]
    pub quiet: bool,
}

/// A failure of the model for the case file `case`, named by it.
fn model_error(case: &Path, e: impl std::fmt::Display) -> Failure {
    Failure { message: format!("{}: {e}", case.display()), code: 1 }
}

/// `offcrane geometry`.
pub fn execute(a: GeometryArgs) -> Result<(), Failure> {
    if file_kind(&a.scenario).map_err(offcrane::Error::from)? == FileKind::Crane {
        return Err(Failure::input(format!(
            "{}: is a crane file; geometry draws a load case (the crane with its load and the deck under it): \
             give a case file whose key `crane` names this file",
            a.scenario.display()
        )));
    }
    let sc = load_scenario(&a.scenario).map_err(offcrane::Error::from)?.scenario;
    // Before the computation, so that a failure leaves no earlier figure.
    output::prepare_folder(&a.out, &GEOMETRY_OUTPUTS).map_err(Failure::output_folder)?;
    let mut model = CraneModel::new(&sc).map_err(|e| model_error(&a.scenario, e))?;
    let init = model.initial_state().map_err(|e| model_error(&a.scenario, e))?;
    let psi = init.y[model.layout().psi];
    let d = model.drawing(0.0, &init.y);
    let title = format!(
        "{} ({}): geometry and frames at t = 0, the static equilibrium",
        short_name(&sc.crane.name),
        short_name(&sc.case.name)
    );
    let (png, svg) = write_geometry(&d, &title, &a.out.join("geometry"))?;
    if !a.quiet {
        let s = &d.structure;
        let foot = s.pedestal[0];
        let radius = ((s.tip[0] - foot[0]).powi(2) + (s.tip[1] - foot[1]).powi(2)).sqrt();
        println!(
            "static equilibrium at t = 0: luffing angle {:.2}°, tip sheave {radius:.2} m from the pedestal axis and \
             {:.2} m above the pedestal foot",
            psi.to_degrees(),
            s.tip[2] - foot[2]
        );
        println!(
            "hook at ({:.2}, {:.2}, {:.2}) m in {{0}}, shock absorber stroke {:.3} m, hoist rope {}",
            d.hook[0],
            d.hook[1],
            d.hook[2],
            d.stroke,
            if d.hoist.is_taut() {
                format!("taut, {:.1} kN per line", d.hoist.tension / 1e3)
            } else {
                format!("slack by {:.3} m", d.hoist.slack)
            }
        );
        println!("written {}, {}", png.display(), svg.display());
    }
    Ok(())
}
