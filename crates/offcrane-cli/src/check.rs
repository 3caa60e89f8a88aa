//! `offcrane check`: validates a scenario without running it, and prints
//! it with every default filled in.

use std::io::Write as _;
use std::path::PathBuf;

use clap::Args;
use offcrane::description::{IntegratorChoice, Scenario};
use offcrane::message::one_line;
use offcrane::scenario::{check_time_series, crane_to_toml, file_kind, load_crane, load_scenario, to_toml, FileKind};

use crate::figures::short_name;
use crate::Failure;

/// Arguments of `offcrane check`.
#[derive(Debug, Args)]
pub struct CheckArgs {
    /// Load case file (TOML) to check with its crane, or a crane file alone.
    pub scenario: PathBuf,
    /// Print the scenario as TOML on stdout, every default filled in: for a
    /// case file, one self-contained case file with its crane inline
    /// ([crane]), which `offcrane run` reads to the same scenario and
    /// results; for a crane file, the crane file.
    #[arg(long)]
    pub resolved: bool,
}

/// The integrator in words, for the "ok" line.
fn integrator(i: &IntegratorChoice) -> String {
    match i {
        IntegratorChoice::Adaptive { rtol, .. } => format!("adaptive, rtol {rtol:e}"),
        IntegratorChoice::Stiff { rtol, .. } => format!("stiff, rtol {rtol:e}"),
        IntegratorChoice::Rk4 { step } => format!("rk4, step {step:e} s"),
    }
}

/// One line saying what was checked.
fn summary(sc: &Scenario) -> String {
    let s = &sc.case.structure;
    let crane = if s.is_rigid() {
        "rigid".to_string()
    } else {
        format!("flexible {}/{}/{} elements", s.pedestal, s.a_frame, s.boom)
    };
    // The boom's start: angle and working radius (the reader has checked it).
    let boom = sc
        .crane
        .start_angle(sc.case.boom)
        .map(|psi| format!(", boom at {:.2}°, radius {:.2} m", psi.to_degrees(), sc.crane.working_radius(psi)))
        .unwrap_or_default();
    format!(
        "case {} on {} ({crane}, shock absorber {}{boom}, t_end {} s, {})",
        short_name(&sc.case.name),
        short_name(&sc.crane.name),
        if sc.case.shock_absorber { "working" } else { "locked" },
        sc.case.run.t_end,
        integrator(&sc.case.run.integrator)
    )
}

/// `offcrane check`: `ok: <file>: <what>` (on stderr with `--resolved`,
/// whose stdout is the TOML alone) and a `warning: ` line for each warning;
/// an invalid file is an error naming the file, the key and the rule.
pub fn execute(a: CheckArgs) -> Result<(), Failure> {
    let (what, warnings, resolved) = match file_kind(&a.scenario).map_err(offcrane::Error::from)? {
        FileKind::Case => {
            let mut loaded = load_scenario(&a.scenario).map_err(offcrane::Error::from)?;
            let run = &loaded.scenario.case.run;
            // Valid, but `offcrane run` keeps the series only up to its limit.
            if let Err(e) = check_time_series(run.t_end, run.output_interval) {
                loaded.warnings.push(format!("{e}; `offcrane run` needs --no-timeseries for this case"));
            }
            let resolved = a.resolved.then(|| to_toml(&loaded.scenario));
            (summary(&loaded.scenario), loaded.warnings, resolved)
        }
        FileKind::Crane => {
            let crane = load_crane(&a.scenario).map_err(offcrane::Error::from)?;
            let warnings = crane.validate().map_err(|e| Failure::input(format!("{}: {e}", a.scenario.display())))?;
            let resolved = a.resolved.then(|| crane_to_toml(&crane));
            (format!("crane {}", short_name(&crane.name)), warnings, resolved)
        }
    };
    let ok = format!("ok: {}: {what}", a.scenario.display());
    for w in &warnings {
        eprintln!("warning: {}", one_line(w));
    }
    match resolved {
        Some(text) => {
            eprintln!("{}", one_line(&ok));
            let text = format!(
                "# Written by offcrane check --resolved: every default filled in; SI units, each key names its unit.\n\n{text}"
            );
            let mut out = std::io::stdout().lock();
            match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
                // A reader that stopped early (`| head`) is not an error.
                Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
                    return Err(Failure { message: format!("stdout: {e}"), code: 1 });
                }
                _ => {}
            }
        }
        None => println!("{}", one_line(&ok)),
    }
    Ok(())
}
