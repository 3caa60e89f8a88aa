//! Elastic ropes that go slack (§3.6): massless, led over point sheaves.
//!
//! A rope's geometric length is the sum of its segments, each counted as
//! often as it has falls: L = Σᵢ nᵢ |pᵢ₊₁ − pᵢ|. With unstretched length
//! L_u its elongation is Δ = L − L_u. The paper's energy and dissipation
//! functions (3.32), V = ½δcΔ², D = ½δbΔ̇², give the generalized force
//! δ(cΔ + bΔ̇)·∂Δ/∂q, i.e. a line tension δ(cΔ + bΔ̇). That tension turns
//! negative — a rope that pushes — when a stretched rope shortens fast, so
//! here, as docs/reference-crane.md states, the tension is
//!
//! S = max(0, cΔ + bΔ̇) for Δ > 0, else 0.
//!
//! Stiffness (3.33): c = EA / L_u, with L_u = L₀ − r·α the current
//! unstretched length between drum and hook (α the drum angle reeled in);
//! the luffing rope's L_u is constant. The damping is b = τ·c. The force of
//! the rope on the system follows from the virtual work of the tension on
//! the path, Qₖ = −S ∂L/∂qₖ, with ∂L/∂qₖ = Σᵢ nᵢ eᵢ·(∂pᵢ₊₁/∂qₖ − ∂pᵢ/∂qₖ)
//! and eᵢ the unit vector along segment i. On the drum angle, ∂Δ/∂α = r
//! gives the torque −S·r. (Differentiating V with c depending on α would add
//! a term ½(∂c/∂α)Δ² that stands for no force on the real drum: the strain
//! energy of rope wound onto the drum leaves the rope; it is not used.)

use nalgebra::Vector3;

/// Which body a path point rides on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Anchor {
    /// A body of the crane's tree, by index.
    Body(usize),
    /// The load (hook).
    Load,
}

/// A point of a rope's path: a sheave, a drum or the hook.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathPoint {
    /// The body carrying the point.
    pub anchor: Anchor,
    /// Coordinates in the body's frame, m (ignored for the load).
    pub local: Vector3<f64>,
}

/// A rope: its path, falls per segment, axial stiffness and damping.
#[derive(Debug, Clone, PartialEq)]
pub struct Rope {
    /// Points from the drum to the far end.
    pub points: Vec<PathPoint>,
    /// Number of falls of each segment (points.len() − 1 entries).
    pub falls: Vec<f64>,
    /// EA of one fall, N.
    pub ea: f64,
    /// Damping time τ, s (b = τ·c).
    pub damping_time: f64,
}

/// The state of a rope at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RopeState {
    /// Geometric length L, m.
    pub length: f64,
    /// dL/dt, m/s.
    pub length_rate: f64,
    /// Unstretched length L_u, m.
    pub unstretched: f64,
    /// dL_u/dt, m/s.
    pub unstretched_rate: f64,
    /// Line tension S, N.
    pub tension: f64,
    /// Taut indicator min(cΔ, cΔ + bΔ̇), N: the tension is positive exactly
    /// when this is; its zeros are the taut and slack events.
    pub taut_indicator: f64,
}

impl RopeState {
    /// Elongation Δ = L − L_u, m.
    pub fn stretch(&self) -> f64 {
        self.length - self.unstretched
    }
}

impl Rope {
    /// Stiffness c = EA/L_u of the whole rope between its ends, N/m (3.33).
    pub fn stiffness(&self, unstretched: f64) -> f64 {
        self.ea / unstretched
    }

    /// Length and its rate from point positions and velocities; fills
    /// `units` with the unit vector of each segment.
    pub fn geometry(&self, pos: &[Vector3<f64>], vel: &[Vector3<f64>], units: &mut [Vector3<f64>]) -> (f64, f64) {
        let mut length = 0.0;
        let mut rate = 0.0;
        let n = self.falls.len();
        // Segment by segment, without bounds checks (one point more than falls).
        let segments = pos[..=n].windows(2).zip(vel[..=n].windows(2)).zip(&self.falls).zip(&mut units[..n]);
        for (((p, v), falls), unit) in segments {
            let d = p[1] - p[0];
            let l = d.norm();
            let e = if l > 0.0 { d / l } else { Vector3::zeros() };
            *unit = e;
            length += falls * l;
            rate += falls * e.dot(&(v[1] - v[0]));
        }
        (length, rate)
    }

    /// The rope's state for a geometric length and rate and an unstretched
    /// length and rate.
    pub fn state(&self, length: f64, length_rate: f64, unstretched: f64, unstretched_rate: f64) -> RopeState {
        let c = self.stiffness(unstretched);
        let b = self.damping_time * c;
        let stretch = length - unstretched;
        let rate = length_rate - unstretched_rate;
        let elastic = c * stretch;
        let pull = elastic + b * rate;
        RopeState {
            length,
            length_rate,
            unstretched,
            unstretched_rate,
            tension: if stretch > 0.0 { pull.max(0.0) } else { 0.0 },
            taut_indicator: elastic.min(pull),
        }
    }

    /// Elastic energy ½cΔ² stored at a state, J (zero when slack).
    pub fn energy(&self, s: &RopeState) -> f64 {
        let d = s.stretch().max(0.0);
        0.5 * self.stiffness(s.unstretched) * d * d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rope(tau: f64) -> Rope {
        let p = PathPoint { anchor: Anchor::Load, local: Vector3::zeros() };
        Rope { points: vec![p; 3], falls: vec![1.0, 4.0], ea: 6.0e7, damping_time: tau }
    }

    #[test]
    fn length_counts_falls_and_rate_is_its_derivative() {
        let r = rope(0.0);
        let pos = [Vector3::zeros(), Vector3::new(3.0, 0.0, 4.0), Vector3::new(3.0, 0.0, -6.0)];
        let vel = [Vector3::zeros(), Vector3::new(0.1, 0.0, 0.2), Vector3::new(-0.3, 0.1, 0.5)];
        let mut u = [Vector3::zeros(); 2];
        let (l, ld) = r.geometry(&pos, &vel, &mut u);
        assert!((l - (5.0 + 4.0 * 10.0)).abs() < 1e-12);
        let h = 1e-6;
        let moved: Vec<_> = pos.iter().zip(&vel).map(|(p, v)| p + v * h).collect();
        let (l2, _) = r.geometry(&moved, &vel, &mut u);
        assert!(((l2 - l) / h - ld).abs() < 1e-5);
    }

    #[test]
    fn tension_is_never_negative_and_zero_when_slack() {
        let r = rope(0.005);
        let s = r.state(100.0, 0.0, 100.1, 0.0);
        assert_eq!(s.tension, 0.0);
        assert!(s.taut_indicator < 0.0);
        // Stretched but shortening fast: the damper would push; the rope does not.
        let s = r.state(100.01, -50.0, 100.0, 0.0);
        assert_eq!(s.tension, 0.0);
        let s = r.state(100.01, 0.0, 100.0, 0.0);
        assert!((s.tension - 6.0e7 / 100.0 * 0.01).abs() < 1e-9 * s.tension);
        // Damping acts both ways while the rope is taut.
        let c = 6.0e7 / 100.0;
        for rate in [-0.5, 0.5] {
            let s = r.state(100.01, rate, 100.0, 0.0);
            assert!((s.tension - c * (0.01 + 0.005 * rate)).abs() < 1e-9 * s.tension, "{rate}");
        }
    }
}
