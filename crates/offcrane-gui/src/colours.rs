//! The colours of the window's data: one palette for the runs (each run
//! one colour in every plot, the crane view and the runs list), the
//! sweep's lines and the design studies' curves, the same as the CLI's
//! figures ([`offcrane_plot::PALETTE_RGB`], Okabe–Ito).

use egui::Color32;

/// The palette, in order.
pub const PALETTE: [Color32; 7] = {
    let p = offcrane_plot::PALETTE_RGB;
    let mut out = [Color32::BLACK; 7];
    let mut i = 0;
    while i < out.len() {
        out[i] = Color32::from_rgb(p[i][0], p[i][1], p[i][2]);
        i += 1;
    }
    out
};

/// The `k`-th colour (from 0), the palette repeating.
pub fn nth(k: usize) -> Color32 {
    PALETTE[k % PALETTE.len()]
}
