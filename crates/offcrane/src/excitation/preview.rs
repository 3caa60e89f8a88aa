//! A sea state previewed without the crane: its spectrum, its wave
//! components, and the motion they give the supply vessel, a floating crane
//! base and the deck point under the hook (what `offcrane sea` writes).

use nalgebra::Vector3;

use super::{case_motions, FrameMotion, RaoError, Wave};
use crate::description::LoadCase;

/// One instant of a previewed sea state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotionRow {
    /// Time, s.
    pub t: f64,
    /// Wave elevation at the vessel's RAO origin, m (the sea's own
    /// elevation there, the vessel's response left out).
    pub elevation: f64,
    /// The vessel's surge, sway, heave (m) and roll, pitch, yaw (rad).
    pub vessel: [f64; 6],
    /// The crane base's six coordinates (zero on a fixed platform).
    pub base: [f64; 6],
    /// The deck point under the hook (the load's resting point on the
    /// vessel) in {0}, m.
    pub deck_point: Vector3<f64>,
}

/// The preview of a case's sea state.
#[derive(Debug, Clone, PartialEq)]
pub struct SeaPreview {
    /// (ω rad/s, S(ω) m²·s/rad) on a fine grid over the components' range
    /// ([`crate::description::SeaState::density`]: a record's periodogram).
    pub spectrum: Vec<(f64, f64)>,
    /// The realisation's components, phases at the origin of {0}.
    pub waves: Vec<Wave>,
    /// The realisation's significant height 4·√(Σ aₖ²/2), m.
    pub realised_hs: f64,
    /// The motion at every output time.
    pub rows: Vec<MotionRow>,
}

/// Points of the spectrum in a preview.
const SPECTRUM_POINTS: usize = 400;

/// The preview of the sea state of `case` (`None` without one) from t = 0
/// to `duration` s every `interval` s, with gravity `gravity` m/s².
pub fn preview(case: &LoadCase, gravity: f64, duration: f64, interval: f64) -> Result<Option<SeaPreview>, RaoError> {
    let Some(sea) = &case.sea else { return Ok(None) };
    let state = &sea.state;
    let spectrum = state.density(SPECTRUM_POINTS);
    let waves = state.waves(gravity);
    let realised_hs = 4.0 * (waves.iter().map(|w| w.amplitude * w.amplitude / 2.0).sum::<f64>()).sqrt();
    let (base, vessel) = case_motions(case, gravity)?;
    let origin = case.vessel.rest_position + sea.vessel.origin;
    // Each component's phase lag per unit of ω²/g at the RAO origin.
    let along: Vec<f64> = state
        .directions()
        .iter()
        .map(|h| {
            let (s, c) = h.sin_cos();
            origin.x * c + origin.y * s
        })
        .collect();
    let value = |m: &FrameMotion, t: f64| -> [f64; 6] { m.coordinates(t).map(|(y, _, _)| y) };
    let n = (duration / interval).floor() as usize;
    let rows = (0..=n)
        .map(|i| {
            let t = i as f64 * interval;
            let elevation = waves
                .iter()
                .zip(&along)
                .map(|(w, d)| w.amplitude * (w.omega * t + w.phase - w.omega * w.omega / gravity * d).cos())
                .sum();
            MotionRow {
                t,
                elevation,
                vessel: value(&vessel, t),
                base: value(&base, t),
                deck_point: vessel.motion(t).point(&case.load.resting_point).0,
            }
        })
        .collect();
    Ok(Some(SeaPreview { spectrum, waves, realised_hs, rows }))
}
