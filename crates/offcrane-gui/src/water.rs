//! The water a case's load meets (`[load.hydro]`, docs/water.md) as the
//! window draws it: the still level, the wave surface of the case's sea
//! state ([`WaterKinematics`], the same components the run's load meets),
//! the splash zone and the load's body with its submerged part.
//!
//! **The splash zone** is drawn as the band of still level ± Hs/2, Hs the
//! significant wave height of the components themselves, 4σ with σ² =
//! Σ a_k²/2 (the realised Hs, as the sea tab's preview gives it): the
//! significant amplitude about still water. In a narrow-banded sea the
//! crests are Rayleigh-distributed, and one in e⁻² ≈ 13.5 % rises above
//! Hs/2 (and as many troughs fall below it), so the band is where the
//! surface is most of the time, not its extremes: the sum of the
//! amplitudes ([`WaterKinematics::amplitude_bound`], tens of metres for
//! 200 components) bounds what no sea reaches. Still water has no splash
//! zone.

use offcrane::description::{HydroShape, LoadHydro};
use offcrane::excitation::WaterKinematics;
use offcrane::model::Point;
use offcrane::Scenario;

/// The water of a case with `[load.hydro]`.
#[derive(Debug, Clone)]
pub struct Water {
    /// The load's body and coefficients.
    pub hydro: LoadHydro,
    /// The water's motion: the case's sea state's components about the
    /// still level (still water without `[sea]`), as the run builds it.
    pub kinematics: WaterKinematics,
    /// The components' significant wave height 4σ, m (0 in still water).
    pub hs: f64,
}

/// The significant wave height 4σ of components of amplitudes `a` (m):
/// σ² = Σ a²/2.
pub fn significant_height(amplitudes: impl IntoIterator<Item = f64>) -> f64 {
    4.0 * (0.5 * amplitudes.into_iter().map(|a| a * a).sum::<f64>()).sqrt()
}

impl Water {
    /// The water of `scenario`, if its load has a body in water: the
    /// case's sea state's components (`SeaState::waves` and `directions`
    /// at the crane's gravity) about `water_level`, as the library's run
    /// builds them.
    pub fn of(scenario: &Scenario) -> Option<Water> {
        let hydro = *scenario.case.load.hydro.as_ref()?;
        let g = scenario.crane.gravity;
        let (kinematics, hs) = match &scenario.case.sea {
            Some(sea) => {
                let waves = sea.state.waves(g);
                let hs = significant_height(waves.iter().map(|w| w.amplitude));
                (WaterKinematics::new(hydro.water_level, &waves, &sea.state.directions(), g), hs)
            }
            None => (WaterKinematics::still(hydro.water_level), 0.0),
        };
        Some(Water { hydro, kinematics, hs })
    }

    /// The still water level, m (z in {0}).
    pub fn level(&self) -> f64 {
        self.hydro.water_level
    }

    /// The splash zone's lower and upper heights, m (z in {0}): still
    /// level ± Hs/2 ([the module](self)); `None` in still water.
    pub fn splash_zone(&self) -> Option<(f64, f64)> {
        (self.hs > 0.0).then(|| (self.level() - 0.5 * self.hs, self.level() + 0.5 * self.hs))
    }

    /// The body's vertical extent H, m.
    pub fn body_height(&self) -> f64 {
        self.hydro.shape.extents().0
    }

    /// The immersion of the body centred on the load point `p`: its
    /// bottom's depth below the surface above p at time `t`, clamped to
    /// [0, H] (the library's `immersion`), and that surface's height, m.
    pub fn immersion(&self, t: f64, p: &Point) -> (f64, f64) {
        let h = self.body_height();
        let (surface, _) = self.kinematics.surface(t, p[0], p[1]);
        ((surface - (p[2] - 0.5 * h)).clamp(0.0, h), surface)
    }
}

/// The body in words, with its dimensions: "box 3 × 3 × 2.5 m".
pub fn shape_words(shape: &HydroShape) -> String {
    match *shape {
        HydroShape::Box { length, width, height } => format!("box {length} × {width} × {height} m"),
        HydroShape::Cylinder { diameter, height } => format!("cylinder Ø {diameter} × {height} m"),
        HydroShape::Sphere { diameter } => format!("sphere Ø {diameter} m"),
    }
}

/// Points on a circle of `radius` about `centre` (2-D), counter-clockwise.
fn circle(centre: [f64; 2], radius: f64) -> Vec<[f64; 2]> {
    (0..48)
        .map(|k| {
            let a = std::f64::consts::TAU * f64::from(k) / 48.0;
            [centre[0] + radius * a.cos(), centre[1] + radius * a.sin()]
        })
        .collect()
}

/// A rectangle of half sides `hx`, `hy` about `c`, counter-clockwise.
fn rectangle(c: [f64; 2], hx: f64, hy: f64) -> Vec<[f64; 2]> {
    vec![[c[0] - hx, c[1] - hy], [c[0] + hx, c[1] - hy], [c[0] + hx, c[1] + hy], [c[0] - hx, c[1] + hy]]
}

/// The outline of the body `shape` centred on `centre` (the projection's
/// two coordinates), in a side elevation (`side`: the horizontal axis x
/// of {0}, the vertical z) or in plan (x and y). The box's length lies
/// along x of {0}, its width along y; the cylinder's axis is vertical. A
/// convex polygon, counter-clockwise.
pub fn body_outline(shape: &HydroShape, centre: [f64; 2], side: bool) -> Vec<[f64; 2]> {
    match (*shape, side) {
        (HydroShape::Box { length, height, .. }, true) => rectangle(centre, 0.5 * length, 0.5 * height),
        (HydroShape::Box { length, width, .. }, false) => rectangle(centre, 0.5 * length, 0.5 * width),
        (HydroShape::Cylinder { diameter, height }, true) => rectangle(centre, 0.5 * diameter, 0.5 * height),
        (HydroShape::Cylinder { diameter, .. } | HydroShape::Sphere { diameter }, false)
        | (HydroShape::Sphere { diameter }, true) => circle(centre, 0.5 * diameter),
    }
}

/// The part of the convex polygon `poly` at or below the height `level`
/// (its second coordinate): a convex polygon, empty when all of it is
/// above (Sutherland–Hodgman against one edge).
pub fn below(poly: &[[f64; 2]], level: f64) -> Vec<[f64; 2]> {
    let mut out = Vec::new();
    for (k, a) in poly.iter().enumerate() {
        let b = &poly[(k + 1) % poly.len()];
        let (ina, inb) = (a[1] <= level, b[1] <= level);
        if ina {
            out.push(*a);
        }
        if ina != inb {
            let s = (level - a[1]) / (b[1] - a[1]);
            out.push([a[0] + s * (b[0] - a[0]), level]);
        }
    }
    out
}

/// The vertical extent of a polygon (its second coordinates), m: top
/// less bottom, 0 when empty.
pub fn height_of(poly: &[[f64; 2]]) -> f64 {
    let lo = poly.iter().map(|p| p[1]).fold(f64::INFINITY, f64::min);
    let hi = poly.iter().map(|p| p[1]).fold(f64::NEG_INFINITY, f64::max);
    if poly.is_empty() {
        0.0
    } else {
        hi - lo
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_submerged_part_of_an_outline() {
        let box_ = HydroShape::Box { length: 3.0, width: 2.0, height: 2.5 };
        let side = body_outline(&box_, [10.0, -1.0], true);
        assert_eq!(height_of(&side), 2.5);
        // The bottom at −2.25, the surface at −1.5: 0.75 m under.
        let wet = below(&side, -1.5);
        assert!((height_of(&wet) - 0.75).abs() < 1e-12, "{wet:?}");
        assert!(wet.iter().all(|p| p[1] <= -1.5 + 1e-12 && (p[0] - 10.0).abs() <= 1.5 + 1e-12));
        assert!(below(&side, -3.0).is_empty(), "all above the surface");
        assert_eq!(height_of(&below(&side, 5.0)), 2.5, "all submerged");
        assert_eq!(height_of(&body_outline(&box_, [0.0, 0.0], false)), 2.0, "plan: the width along y");
        let sphere = body_outline(&HydroShape::Sphere { diameter: 2.0 }, [0.0, 0.0], true);
        assert!((height_of(&sphere) - 2.0).abs() < 1e-12);
        assert!((height_of(&below(&sphere, 0.0)) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn the_significant_height_of_one_component() {
        // A sine of amplitude a: σ = a/√2, Hs = 2√2·a.
        assert!((significant_height([1.0]) - 2.0 * 2f64.sqrt()).abs() < 1e-12);
        assert_eq!(significant_height([]), 0.0);
    }
}
