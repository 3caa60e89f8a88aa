//! The screenshot mode of the binary (`--run`, `--screenshot FILE`): the
//! real window, driven frame by frame: start the run, wait for its end,
//! let the window settle, take a screenshot through
//! [`egui::ViewportCommand::Screenshot`], write it as PNG and close.

use std::path::{Path, PathBuf};
use std::sync::mpsc::{channel, Receiver};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use egui::{ColorImage, Ui};
use offcrane::RunStatus;

use crate::OffcraneApp;

/// Frames drawn after the run (or the opening) before the screenshot:
/// grids and plots take their sizes from the frame before.
pub const SETTLE_FRAMES: u32 = 10;

/// Longest the mode waits for the run, then for the screenshot.
pub const TIMEOUT: Duration = Duration::from_secs(600);

/// The outcome of the mode, filled in when the window closes itself:
/// `Ok(message)` or `Err(why)`.
pub type Outcome = Arc<Mutex<Option<Result<String, String>>>>;

enum Stage {
    /// First frame: the app has no context yet to wake the window.
    Start,
    /// The run is going on.
    Running,
    /// Frames drawn since the run ended.
    Settling(u32),
    /// The screenshot is asked for.
    Shooting(Receiver<Arc<ColorImage>>),
    /// Closing.
    Done,
}

/// [`OffcraneApp`] in the screenshot mode.
pub struct ScreenshotMode {
    /// The window.
    pub app: OffcraneApp,
    run: bool,
    out: Option<PathBuf>,
    stage: Stage,
    since: Instant,
    outcome: Outcome,
}

impl ScreenshotMode {
    /// Drives `app`: starts its scenario if `run`, and writes the window
    /// to `out` as PNG once the run is over (or at once without `run`),
    /// then closes it. Without `out` only the run is started. The result
    /// lands in `outcome`.
    pub fn new(app: OffcraneApp, run: bool, out: Option<PathBuf>, outcome: Outcome) -> Self {
        ScreenshotMode { app, run, out, stage: Stage::Start, since: Instant::now(), outcome }
    }

    /// One frame: the window, then the mode's next step.
    pub fn ui(&mut self, ui: &mut Ui) {
        self.app.ui(ui);
        let ctx = ui.ctx().clone();
        let stage = std::mem::replace(&mut self.stage, Stage::Done);
        let next = match self.step(stage, &ctx) {
            Ok(next) => next,
            Err(result) => {
                *self.outcome.lock().unwrap_or_else(|e| e.into_inner()) = Some(result);
                ctx.send_viewport_cmd(egui::ViewportCommand::Close);
                Stage::Done
            }
        };
        if !matches!(next, Stage::Done) {
            // Keep the frames coming: nothing else wakes the window while
            // it waits for the settling frames or the screenshot.
            ctx.request_repaint_after(Duration::from_millis(20));
        }
        self.stage = next;
    }

    /// The stage after `stage`, or the outcome when the mode is over.
    fn step(&mut self, stage: Stage, ctx: &egui::Context) -> Result<Stage, Result<String, String>> {
        let timed_out = self.since.elapsed() > TIMEOUT;
        match stage {
            Stage::Start if self.run => {
                if self.app.start_run() {
                    return Ok(Stage::Running);
                }
                let why = match self.app.editor.as_ref() {
                    None => "no scenario is open".to_owned(),
                    Some(e) => e.problem().unwrap_or_else(|| "the run did not start".to_owned()),
                };
                Err(Err(format!("cannot run: {why}")))
            }
            Stage::Start => Ok(Stage::Settling(0)),
            Stage::Running => match self.app.runs.last() {
                Some(r) if r.is_running() && timed_out => {
                    Err(Err(format!("the run did not end within {} s", TIMEOUT.as_secs())))
                }
                Some(r) if r.is_running() => Ok(Stage::Running),
                Some(r) if r.status == Some(RunStatus::Completed) => Ok(Stage::Settling(0)),
                Some(r) => Err(Err(format!("the run did not complete: {}: {}", r.name, r.status_text()))),
                None => Err(Err("the run is gone".to_owned())),
            },
            Stage::Settling(n) if n < SETTLE_FRAMES => Ok(Stage::Settling(n + 1)),
            Stage::Settling(_) if self.out.is_none() => Ok(Stage::Done),
            Stage::Settling(_) => {
                let (tx, rx) = channel();
                let wake = ctx.clone();
                let callback = egui::ScreenshotCallback::new(move |image| {
                    let _ = tx.send(image);
                    wake.request_repaint();
                });
                ctx.send_viewport_cmd(egui::ViewportCommand::Screenshot(callback));
                self.since = Instant::now();
                Ok(Stage::Shooting(rx))
            }
            Stage::Shooting(rx) => match rx.try_recv() {
                Ok(image) => {
                    let path = self.out.clone().unwrap_or_default();
                    Err(write_png(&image, &path)
                        .map(|()| format!("wrote {} ({}x{} px)", path.display(), image.width(), image.height())))
                }
                Err(_) if timed_out => Err(Err("no screenshot came from the window".to_owned())),
                Err(_) => Ok(Stage::Shooting(rx)),
            },
            Stage::Done => Ok(Stage::Done),
        }
    }
}

/// Writes an image of the window as PNG, making the folder if needed.
pub fn write_png(image: &ColorImage, path: &Path) -> Result<(), String> {
    let [w, h] = image.size;
    let rgba = image::RgbaImage::from_raw(w as u32, h as u32, image.as_raw().to_vec())
        .ok_or_else(|| format!("the screenshot is not {w}x{h} RGBA"))?;
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    rgba.save_with_format(path, image::ImageFormat::Png).map_err(|e| format!("{}: {e}", path.display()))
}

impl eframe::App for ScreenshotMode {
    fn ui(&mut self, ui: &mut Ui, _frame: &mut eframe::Frame) {
        ScreenshotMode::ui(self, ui);
    }
}
