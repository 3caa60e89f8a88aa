//! `offcrane-gui [SCENARIO]`: the window, with the load case loaded if one is named.

use offcrane_gui::OffcraneApp;

fn main() -> eframe::Result {
    let mut app = OffcraneApp::new();
    if let Some(path) = std::env::args_os().nth(1) {
        if let Err(e) = app.open(std::path::Path::new(&path)) {
            eprintln!("offcrane-gui: {e}");
        }
    }
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default().with_inner_size([1400.0, 900.0]).with_title("offcrane"),
        ..Default::default()
    };
    eframe::run_native("offcrane", options, Box::new(|_cc| Ok(Box::new(app))))
}
