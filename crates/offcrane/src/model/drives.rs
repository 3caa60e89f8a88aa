//! Drives (§3.8): kinematic slew, luffing and hoist motions (3.37), and the
//! force-driven hoist winch with its motor characteristic.

use crate::description::{SpeedProfile, WinchMotor};

/// Position, speed and acceleration of a drive at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DriveState {
    /// Distance or angle covered since the start (m or rad).
    pub position: f64,
    /// Its rate (m/s or rad/s).
    pub speed: f64,
    /// Its second derivative (m/s² or rad/s²).
    pub acceleration: f64,
}

impl SpeedProfile {
    /// The drive state at time `t` (s). Right-continuous at the corners of
    /// the profile: at a corner the values of the piece that starts there.
    pub fn evaluate(&self, t: f64) -> DriveState {
        let (v, r, t0) = (self.speed, self.ramp, self.start);
        let still = DriveState::default();
        if v == 0.0 || t < t0 {
            return still;
        }
        // Distance covered by the end of the acceleration ramp.
        let ramp_up =
            |tau: f64| DriveState { position: 0.5 * v * tau * tau / r, speed: v * tau / r, acceleration: v / r };
        let t_stop = self.stop.unwrap_or(f64::INFINITY);
        if r > 0.0 && t < t0 + r && t < t_stop {
            return ramp_up(t - t0);
        }
        if t < t_stop {
            return DriveState { position: v * (t - t0 - 0.5 * r), speed: v, acceleration: 0.0 };
        }
        let at_stop = v * (t_stop - t0 - 0.5 * r);
        let tau = t - t_stop;
        if r > 0.0 && tau < r {
            return DriveState {
                position: at_stop + v * (tau - 0.5 * tau * tau / r),
                speed: v * (1.0 - tau / r),
                acceleration: -v / r,
            };
        }
        DriveState { position: v * (t_stop - t0), speed: 0.0, acceleration: 0.0 }
    }

    /// Times at which the profile's speed or acceleration changes
    /// abruptly, s, in increasing order.
    pub fn breakpoints(&self) -> Vec<f64> {
        if self.speed == 0.0 {
            return Vec::new();
        }
        let mut b = vec![self.start, self.start + self.ramp];
        if let Some(stop) = self.stop {
            b.push(stop);
            b.push(stop + self.ramp);
        }
        b.dedup();
        b
    }
}

impl WinchMotor {
    /// Motor torque at the drum, N·m, at drum speed `omega` (rad/s, positive
    /// reels in): the full torque up to the rated speed (and when the rope
    /// drags the drum backwards), falling linearly to zero at the no-load
    /// speed and on along the same line beyond.
    pub fn torque(&self, omega: f64) -> f64 {
        if omega <= self.rated_speed {
            self.stall_torque
        } else {
            self.stall_torque * (self.no_load_speed - omega) / (self.no_load_speed - self.rated_speed)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trapezoid_integrates_its_speed() {
        let p = SpeedProfile { speed: 2.0, ramp: 0.5, start: 1.0, stop: Some(4.0) };
        // Position is the integral of speed, speed the integral of acceleration.
        let n = 60_000;
        let dt = 6.0 / n as f64;
        let (mut pos, mut spd) = (0.0, 0.0);
        for i in 0..n {
            let t = (i as f64 + 0.5) * dt;
            let s = p.evaluate(t);
            pos += s.speed * dt;
            spd += s.acceleration * dt;
            let e = p.evaluate(t + 0.5 * dt);
            assert!((e.position - pos).abs() < 1e-6, "t = {t}");
            assert!((e.speed - spd).abs() < 2e-3, "t = {t}");
        }
        assert!((p.evaluate(10.0).position - 2.0 * 3.0).abs() < 1e-12);
        assert_eq!(p.breakpoints(), vec![1.0, 1.5, 4.0, 4.5]);
    }

    #[test]
    fn step_profile_for_a_slew_between_two_times() {
        let p = SpeedProfile { speed: 2f64.to_radians(), ramp: 0.0, start: 15.0, stop: Some(20.0) };
        assert_eq!(p.evaluate(14.9).position, 0.0);
        assert!((p.evaluate(17.5).position - 5f64.to_radians()).abs() < 1e-12);
        assert!((p.evaluate(25.0).position - 10f64.to_radians()).abs() < 1e-12);
        assert_eq!(p.evaluate(25.0).speed, 0.0);
    }

    #[test]
    fn motor_characteristic() {
        let m = WinchMotor { drum_inertia: 2500.0, stall_torque: 33_100.0, rated_speed: 2.9, no_load_speed: 3.7 };
        assert_eq!(m.torque(-1.0), 33_100.0);
        assert_eq!(m.torque(2.9), 33_100.0);
        assert!((m.torque(3.3) - 16_550.0).abs() < 1e-9);
        assert!(m.torque(3.7).abs() < 1e-9);
        assert!(m.torque(4.1) < 0.0);
    }
}
