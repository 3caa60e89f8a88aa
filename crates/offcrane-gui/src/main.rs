//! `offcrane-gui [SCENARIO] [--run] [--screenshot FILE] [--size WxH]`: the
//! window, with the load case loaded if one is named; `--run` starts it,
//! `--screenshot` writes the window as PNG once the run is over and exits.

use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::{Arc, Mutex};

use clap::Parser;
use offcrane_gui::screenshot::{Outcome, ScreenshotMode};
use offcrane_gui::OffcraneApp;

/// offcrane's desktop application.
#[derive(Parser)]
#[command(name = "offcrane-gui", version)]
struct Args {
    /// Load case to open.
    scenario: Option<PathBuf>,
    /// Start the run of the load case once the window is up.
    #[arg(long)]
    run: bool,
    /// Write the window as PNG to FILE (after the run, with --run) and
    /// exit: status 0 if the run completed and the file was written.
    #[arg(long, value_name = "FILE")]
    screenshot: Option<PathBuf>,
    /// Inner size of the window, logical points.
    #[arg(long, value_name = "WxH", default_value = "1400x900", value_parser = parse_size)]
    size: [f32; 2],
}

fn parse_size(s: &str) -> Result<[f32; 2], String> {
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(|| format!("{s:?} is not WIDTHxHEIGHT"))?;
    let num = |t: &str| match t.trim().parse::<f32>() {
        Ok(v) if v >= 100.0 && v.is_finite() => Ok(v),
        _ => Err(format!("{t:?} in {s:?} is not a size of at least 100")),
    };
    Ok([num(w)?, num(h)?])
}

fn main() -> ExitCode {
    let args = Args::parse();
    let mut app = OffcraneApp::new();
    if let Some(path) = &args.scenario {
        if let Err(e) = app.open(path) {
            eprintln!("offcrane-gui: {e}");
            if args.run || args.screenshot.is_some() {
                return ExitCode::FAILURE;
            }
        }
    }
    if args.run && args.scenario.is_none() {
        eprintln!("offcrane-gui: --run needs a load case");
        return ExitCode::FAILURE;
    }
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default().with_inner_size(args.size).with_title("offcrane"),
        ..Default::default()
    };
    let outcome: Outcome = Arc::new(Mutex::new(None));
    let driven = args.run || args.screenshot.is_some();
    let result = if driven {
        let mode = ScreenshotMode::new(app, args.run, args.screenshot.clone(), Arc::clone(&outcome));
        eframe::run_native("offcrane", options, Box::new(|_cc| Ok(Box::new(mode))))
    } else {
        eframe::run_native("offcrane", options, Box::new(|_cc| Ok(Box::new(app))))
    };
    if let Err(e) = result {
        eprintln!("offcrane-gui: the window failed: {e}");
        return ExitCode::FAILURE;
    }
    if args.screenshot.is_none() {
        return ExitCode::SUCCESS;
    }
    let taken = outcome.lock().unwrap_or_else(|e| e.into_inner()).take();
    match taken {
        Some(Ok(m)) => {
            println!("offcrane-gui: {m}");
            ExitCode::SUCCESS
        }
        Some(Err(e)) => {
            eprintln!("offcrane-gui: {e}");
            ExitCode::FAILURE
        }
        None => {
            eprintln!("offcrane-gui: the window was closed before the screenshot");
            ExitCode::FAILURE
        }
    }
}
