//! Prescribed motion of the crane base {A} and of the supply vessel {D}.
//!
//! Each of the six coordinates (surge, sway, heave, roll, pitch, yaw) is a
//! pseudo-harmonic series (3.2)
//!
//! yᵢ(t) = Σⱼ Aᵢⱼ sin(ωᵢⱼ t + φᵢⱼ),
//!
//! with exact derivatives ẏᵢ = Σ Aω cos(ωt + φ), ÿᵢ = −Σ Aω² sin(ωt + φ).
//! The pose is ⁰T = Trans(p₀ + v t + (x, y, z)) · Rz(yaw) · Ry(pitch) ·
//! Rx(roll) (reference-crane.md), differentiated by the product rule.

use nalgebra::Vector3;

use crate::description::{Harmonic, RigidMotion};
use crate::kinematics::{Axis, Motion4};

/// Value, rate and acceleration of one pseudo-harmonic series at time `t`.
pub fn series(terms: &[Harmonic], t: f64) -> (f64, f64, f64) {
    terms.iter().fold((0.0, 0.0, 0.0), |(y, v, a), h| {
        let (s, c) = (h.omega * t + h.phase).sin_cos();
        (y + h.amplitude * s, v + h.amplitude * h.omega * c, a - h.amplitude * h.omega * h.omega * s)
    })
}

impl RigidMotion {
    /// A frame at rest at `position`.
    pub fn at_rest(position: Vector3<f64>) -> Self {
        RigidMotion { rest_position: position, ..Default::default() }
    }

    /// Whether the frame never moves.
    pub fn is_fixed(&self) -> bool {
        self.velocity == Vector3::zeros() && self.series.iter().all(|s| s.iter().all(|h| h.amplitude == 0.0))
    }

    /// The pose of the frame in {0} at time `t` (s) with its exact first and
    /// second time derivatives.
    #[inline]
    pub fn motion(&self, t: f64) -> Motion4 {
        let mut p = Vector3::zeros();
        let mut v = Vector3::zeros();
        let mut a = Vector3::zeros();
        for i in 0..3 {
            let (y, yd, ydd) = series(&self.series[i], t);
            p[i] = self.rest_position[i] + self.velocity[i] * t + y;
            v[i] = self.velocity[i] + yd;
            a[i] = ydd;
        }
        // Rotations without terms are the identity and are skipped.
        [(5, Axis::Z), (4, Axis::Y), (3, Axis::X)].into_iter().filter(|&(i, _)| !self.series[i].is_empty()).fold(
            Motion4::translation(&p, &v, &a),
            |m, (i, axis)| {
                let (y, yd, ydd) = series(&self.series[i], t);
                m.then(&Motion4::rotation(axis, y, yd, ydd))
            },
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lc3_base() -> RigidMotion {
        let h = |amplitude: f64, period: f64, phase: f64| Harmonic {
            amplitude,
            omega: 2.0 * std::f64::consts::PI / period,
            phase,
        };
        let mut m = RigidMotion::at_rest(Vector3::zeros());
        m.series[2] = vec![h(0.4, 8.0, 0.0), h(0.1, 3.0, 0.2)];
        m.series[3] = vec![h(1.5f64.to_radians(), 10.0, 0.5)];
        m.series[4] = vec![h(0.8f64.to_radians(), 7.0, 0.0)];
        m.series[5] = vec![h(0.5f64.to_radians(), 11.0, 1.0)];
        m.velocity = Vector3::new(1.0, 0.0, 0.0);
        m
    }

    #[test]
    fn derivatives_are_exact() {
        let m = lc3_base();
        let h = 1e-4;
        for t in [0.0, 1.7, 5.2] {
            let mo = m.motion(t);
            let fd1 = (m.motion(t + h).pose - m.motion(t - h).pose) / (2.0 * h);
            let fd2 = (m.motion(t + h).pose - 2.0 * mo.pose + m.motion(t - h).pose) / (h * h);
            assert!((mo.velocity - fd1).abs().max() < 1e-8);
            assert!((mo.acceleration - fd2).abs().max() < 1e-6);
        }
    }

    #[test]
    fn composition_order_is_trans_yaw_pitch_roll() {
        let mut m = RigidMotion::at_rest(Vector3::new(1.0, 2.0, 3.0));
        let q = std::f64::consts::FRAC_PI_2;
        // A constant angle: amplitude q with sin(0·t + π/2) = 1.
        let c = |a| vec![Harmonic { amplitude: a, omega: 0.0, phase: q }];
        m.series[5] = c(q); // yaw 90°
        m.series[3] = c(q); // roll 90°
        let pose = m.motion(0.0).pose;
        // Rz(90°)·Rx(90°) maps local y to z, local z to −x... check directly.
        let y_local = pose.fixed_view::<3, 1>(0, 1).into_owned();
        assert!((y_local - Vector3::new(0.0, 0.0, 1.0)).norm() < 1e-12);
        let x_local = pose.fixed_view::<3, 1>(0, 0).into_owned();
        assert!((x_local - Vector3::new(0.0, 1.0, 0.0)).norm() < 1e-12);
        assert!((pose.fixed_view::<3, 1>(0, 3).into_owned() - Vector3::new(1.0, 2.0, 3.0)).norm() < 1e-15);
    }
}
