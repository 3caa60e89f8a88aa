//! Active heave compensation of a kinematic hoist ([`HeaveCompensation`],
//! docs/heave-compensation.md).
//!
//! The compensator pays rope out and in on top of the hoist's speed profile.
//! Its payout c (m at the hook, positive lowers the hook) follows the
//! measured motion m(s) of its reference, s = t − τ the measurement's time
//! (τ the sensor delay; the motion before t = 0 is the sea's, which the
//! motion reference unit measured before the run began):
//!
//! - `boom_tip`: m = z_T, the height of the tip sheave's point of the
//!   undeformed crane at its start angle, carried by the base's motion (what
//!   a motion reference unit on the base and the crane's geometry give);
//! - `deck_following`: m = z_T − z_D, z_D the height of the deck point under
//!   the load, until the lift; from the lift on, m continues with z_T alone
//!   (continuous in value and, at the crest, in rate).
//!
//! From its switch-on at t₀, c_ref(t) = m(t − τ) − m(t₀ − τ), and the
//! payout obeys the feedback law: feed-forward of the measured motion's
//! acceleration, feedback of the payout's speed error at k_v = 2π·f_c (the
//! bandwidth) and of its position error at k_p = k_v/T_p, T_p =
//! [`POSITION_TIME`]:
//!
//! a* = c̈_ref + k_v(ċ_ref − ċ) + k_p(c_ref − c),
//! c̈ = min(max(clamp(a*, ±a_max), k_s(−v_max − ċ)), k_s(v_max − ċ)),
//!
//! with v_max the lesser of the speed limit and the power limit P/(m·g)
//! (the load's weight in air), and k_s = [`SPEED_LIMIT_RATE`]: the speed
//! nears its limit without passing it, and the acceleration stays within
//! its own. The error e = c_ref − c obeys ë + k_vė + k_pe = 0 within the
//! limits: its roots, near −k_v and −1/T_p, make a speed error vanish within
//! 1/k_v while a position error drifts back over T_p, slower than the sea,
//! so that a limit holding the payout back does not make the feedback
//! fight the feed-forward. The compensator starts with c = 0 and ċ =
//! ċ_ref(t₀) (clamped to the speed limit): switched on in step with the
//! motion. With neither limits nor delay, c = c_ref exactly (e = ė = 0 from
//! the start).
//!
//! The measured motion is a function of time alone (the base and the deck
//! move as the case prescribes), so the payout is integrated once when the
//! run is set up, by the classical Runge–Kutta method on nodes
//! [`NODE_INTERVAL`] apart, and read between them by the quintic Hermite
//! polynomial of c, ċ and c̈ at both nodes (continuous to the second
//! derivative, so the rope's unstretched length is smooth for the
//! integrator).
//!
//! The deck-following lift's trigger: the first crest (a maximum, where the
//! deck point's measured vertical velocity turns from up to down) of the
//! measured deck height z_D(s) at s ≥ t₀ − τ whose height is at least
//! `crest_height` above the deck point's rest height. The crest is detected
//! when it is measured, at t_L = s_c + τ; the hoist's speed profile is
//! shifted to start there.

use nalgebra::Vector3;

use super::drives::DriveState;
use crate::description::{CompensationMode, HeaveCompensation};
use crate::excitation::FrameMotion;

/// Interval of the payout's nodes, s.
pub const NODE_INTERVAL: f64 = 0.005;
/// Time over which the payout's position error drifts back, s (T_p of the
/// [module](self)'s law): longer than a sea's wave periods.
pub const POSITION_TIME: f64 = 20.0;
/// Rate at which the compensating speed may approach its limit, 1/s
/// (k_s of the [module](self)'s law): within 1/k_v = 50 ms.
pub const SPEED_LIMIT_RATE: f64 = 20.0;
/// Step of the search for the deck's crest, s (a crest of a sea's heave
/// is seconds apart from the next).
const CREST_SCAN: f64 = 0.05;

/// Where the measured motion comes from: the tip sheave's point in the
/// base frame {A}, the base's and the vessel's motions, the load's resting
/// point in {D}.
#[derive(Debug, Clone, Copy)]
pub struct Reference<'a> {
    /// The tip sheave's point in {A}, m.
    pub tip_in_base: Vector3<f64>,
    /// Motion of the crane base {A}.
    pub base: &'a FrameMotion,
    /// Motion of the supply vessel {D}.
    pub vessel: &'a FrameMotion,
    /// The load's resting point in {D}, m.
    pub deck_point: Vector3<f64>,
    /// Height of that point at the vessel's rest, m.
    pub deck_rest_height: f64,
}

impl Reference<'_> {
    /// The tip's height, vertical velocity and acceleration at time `s`, in
    /// {0}.
    fn tip(&self, s: f64) -> [f64; 3] {
        let (p, v, a) = self.base.motion(s).point(&self.tip_in_base);
        [p.z, v.z, a.z]
    }

    /// The deck point's height, vertical velocity and acceleration at `s`.
    fn deck(&self, s: f64) -> [f64; 3] {
        let (p, v, a) = self.vessel.motion(s).point(&self.deck_point);
        [p.z, v.z, a.z]
    }
}

/// The compensator's payout over a run, integrated before it.
#[derive(Debug, Clone, PartialEq)]
pub struct Compensator {
    /// Switch-on time t₀, s.
    start: f64,
    /// c, ċ, c̈ at t₀ + i·[`NODE_INTERVAL`] (m, m/s, m/s²).
    nodes: Vec<[f64; 3]>,
    /// The deck-following lift's trigger time, s.
    lift: Option<f64>,
}

/// The measured motion m(s) and its rates, as the [module](self) defines
/// them, with the lift's measurement time s_L (deck-following).
struct Measured<'a> {
    reference: Reference<'a>,
    deck_following: bool,
    /// s_L and m_D(s_L) − z_T(s_L): the offset that keeps m continuous.
    lift: Option<(f64, f64)>,
}

impl Measured<'_> {
    /// m, ṁ, m̈ at measurement time `s`: the limit from the left of `s` if
    /// `left`, else from the right (the two differ at the lift).
    fn at(&self, s: f64, left: bool) -> [f64; 3] {
        let tip = self.reference.tip(s);
        let lifted = |s_lift: f64| if left { s > s_lift } else { s >= s_lift };
        match (self.deck_following, self.lift) {
            (true, Some((s_lift, offset))) if lifted(s_lift) => [tip[0] + offset, tip[1], tip[2]],
            (true, _) => {
                let d = self.reference.deck(s);
                [tip[0] - d[0], tip[1] - d[1], tip[2] - d[2]]
            }
            (false, _) => tip,
        }
    }
}

impl Compensator {
    /// The payout of `spec` from its switch-on to `t_end` (s), for the
    /// reference `reference` and a load of weight `weight` (N, in air).
    pub fn new(spec: &HeaveCompensation, reference: Reference<'_>, weight: f64, t_end: f64) -> Self {
        let t0 = spec.start;
        let tau = spec.delay;
        let (deck_following, lift) = match spec.mode {
            CompensationMode::BoomTip => (false, None),
            CompensationMode::DeckFollowing { crest_height } => {
                let s_c = crest(&reference, t0 - tau, t_end, reference.deck_rest_height + crest_height);
                (true, s_c.map(|s| (s, s + tau)))
            }
        };
        let offset = lift.map(|(s, _)| (s, -reference.deck(s)[0]));
        let measured = Measured { reference, deck_following, lift: offset };
        let m0 = measured.at(t0 - tau, false)[0];
        let target = |t: f64, left: bool| {
            let m = measured.at(t - tau, left);
            [m[0] - m0, m[1], m[2]]
        };
        let k_v = 2.0 * std::f64::consts::PI * spec.bandwidth;
        let k_p = k_v / POSITION_TIME;
        let power_speed = spec.max_power.map_or(f64::INFINITY, |p| p / weight);
        let v_max = spec.max_speed.unwrap_or(f64::INFINITY).min(power_speed);
        let a_max = spec.max_acceleration.unwrap_or(f64::INFINITY);
        let law = |t: f64, c: f64, v: f64, left: bool| -> f64 {
            let r = target(t, left);
            let a = (r[2] + k_v * (r[1] - v) + k_p * (r[0] - c)).clamp(-a_max, a_max);
            if v_max.is_finite() {
                a.max(SPEED_LIMIT_RATE * (-v_max - v)).min(SPEED_LIMIT_RATE * (v_max - v))
            } else {
                a
            }
        };
        // One classical Runge–Kutta step of (c, v)' = (v, law) from t over
        // h: the law's limit from the right at its start, from the left at
        // its end (a corner on either is outside the step).
        let rk4 = |t: f64, h: f64, (c, v): (f64, f64)| -> (f64, f64) {
            let k1 = (v, law(t, c, v, false));
            let k2 = (v + 0.5 * h * k1.1, law(t + 0.5 * h, c + 0.5 * h * k1.0, v + 0.5 * h * k1.1, false));
            let k3 = (v + 0.5 * h * k2.1, law(t + 0.5 * h, c + 0.5 * h * k2.0, v + 0.5 * h * k2.1, false));
            let k4 = (v + h * k3.1, law(t + h, c + h * k3.0, v + h * k3.1, true));
            (
                c + h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0),
                v + h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1),
            )
        };
        // The corner of the measured motion: the lift.
        let corners = [lift.map(|(_, t)| t)];
        let count = ((t_end - t0) / NODE_INTERVAL).ceil().max(0.0) as usize + 2;
        let mut nodes = Vec::with_capacity(count);
        let mut state = (0.0, target(t0, false)[1].clamp(-v_max, v_max));
        let h = NODE_INTERVAL;
        for i in 0..count {
            let t = t0 + i as f64 * h;
            nodes.push([state.0, state.1, law(t, state.0, state.1, false)]);
            // A step over a corner is two, each smooth.
            match corners.iter().flatten().find(|&&b| b > t && b < t + h) {
                Some(&b) => {
                    state = rk4(t, b - t, state);
                    state = rk4(b, t + h - b, state);
                }
                None => state = rk4(t, h, state),
            }
        }
        Compensator { start: t0, nodes, lift: lift.map(|(_, t)| t) }
    }

    /// The switch-on time, s.
    pub fn start(&self) -> f64 {
        self.start
    }

    /// The deck-following lift's trigger time t_L, s (`None`: not
    /// deck-following, or no crest high enough before the run's end).
    pub fn lift(&self) -> Option<f64> {
        self.lift
    }

    /// The payout at `t`: c (m at the hook, positive lowers it), ċ and c̈;
    /// zero before the switch-on.
    pub fn payout(&self, t: f64) -> DriveState {
        if t < self.start || self.nodes.is_empty() {
            return DriveState::default();
        }
        let x = (t - self.start) / NODE_INTERVAL;
        let last = self.nodes.len() - 1;
        let i = (x.floor() as usize).min(last.saturating_sub(1));
        let Some((&p0, &p1)) = self.nodes.get(i).zip(self.nodes.get(i + 1)) else {
            let [c, v, a] = self.nodes[last];
            return DriveState { position: c, speed: v, acceleration: a };
        };
        quintic(p0, p1, (x - i as f64).clamp(0.0, 1.0), NODE_INTERVAL)
    }
}

/// The quintic Hermite polynomial of value, rate and second rate at both
/// ends of an interval of length `h`, at θ ∈ [0, 1]: its value, rate and
/// second rate.
fn quintic(p0: [f64; 3], p1: [f64; 3], theta: f64, h: f64) -> DriveState {
    let (t, t2) = (theta, theta * theta);
    let (t3, t4, t5) = (t2 * t, t2 * t2, t2 * t2 * t);
    // Basis on [0, 1]: values, first and second derivatives at 0 and 1.
    let h0 = 1.0 - 10.0 * t3 + 15.0 * t4 - 6.0 * t5;
    let h1 = t - 6.0 * t3 + 8.0 * t4 - 3.0 * t5;
    let h2 = 0.5 * (t2 - 3.0 * t3 + 3.0 * t4 - t5);
    let h3 = 10.0 * t3 - 15.0 * t4 + 6.0 * t5;
    let h4 = -4.0 * t3 + 7.0 * t4 - 3.0 * t5;
    let h5 = 0.5 * (t3 - 2.0 * t4 + t5);
    let d0 = -30.0 * t2 + 60.0 * t3 - 30.0 * t4;
    let d1 = 1.0 - 18.0 * t2 + 32.0 * t3 - 15.0 * t4;
    let d2 = 0.5 * (2.0 * t - 9.0 * t2 + 12.0 * t3 - 5.0 * t4);
    let d3 = -d0;
    let d4 = -12.0 * t2 + 28.0 * t3 - 15.0 * t4;
    let d5 = 0.5 * (3.0 * t2 - 8.0 * t3 + 5.0 * t4);
    let e0 = -60.0 * t + 180.0 * t2 - 120.0 * t3;
    let e1 = -36.0 * t + 96.0 * t2 - 60.0 * t3;
    let e2 = 0.5 * (2.0 - 18.0 * t + 36.0 * t2 - 20.0 * t3);
    let e3 = -e0;
    let e4 = -24.0 * t + 84.0 * t2 - 60.0 * t3;
    let e5 = 0.5 * (6.0 * t - 24.0 * t2 + 20.0 * t3);
    let (a0, b0, c0) = (p0[0], p0[1] * h, p0[2] * h * h);
    let (a1, b1, c1) = (p1[0], p1[1] * h, p1[2] * h * h);
    DriveState {
        position: h0 * a0 + h1 * b0 + h2 * c0 + h3 * a1 + h4 * b1 + h5 * c1,
        speed: (d0 * a0 + d1 * b0 + d2 * c0 + d3 * a1 + d4 * b1 + d5 * c1) / h,
        acceleration: (e0 * a0 + e1 * b0 + e2 * c0 + e3 * a1 + e4 * b1 + e5 * c1) / (h * h),
    }
}

/// The measurement time s_c of the first crest of the deck point's height
/// at or after `from` and before `until` whose height is at least `least`
/// (m): a sign change of its vertical velocity from up to down, found on a
/// scan [`CREST_SCAN`] apart and refined by bisection.
fn crest(reference: &Reference<'_>, from: f64, until: f64, least: f64) -> Option<f64> {
    let mut s = from;
    let mut v = reference.deck(s)[1];
    while s < until {
        let next = (s + CREST_SCAN).min(until);
        let w = reference.deck(next)[1];
        if v > 0.0 && w <= 0.0 {
            let (mut lo, mut hi) = (s, next);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if reference.deck(mid)[1] > 0.0 {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            if reference.deck(hi)[0] >= least {
                return Some(hi);
            }
        }
        if next >= until {
            break;
        }
        s = next;
        v = w;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::description::Harmonic;
    use crate::excitation::RigidMotion;

    /// A base heaving A sin(ωt), a vessel heaving B sin(ωt + φ).
    fn motions(a: f64, b: f64, omega: f64, phase: f64) -> (FrameMotion, FrameMotion) {
        let mut base = RigidMotion::at_rest(Vector3::zeros());
        base.series[2] = vec![Harmonic { amplitude: a, omega, phase: 0.0 }];
        let mut vessel = RigidMotion::at_rest(Vector3::new(0.0, 30.0, 2.0));
        vessel.series[2] = vec![Harmonic { amplitude: b, omega, phase }];
        (FrameMotion::from(&base), FrameMotion::from(&vessel))
    }

    fn spec(mode: CompensationMode) -> HeaveCompensation {
        HeaveCompensation {
            mode,
            start: 0.0,
            delay: 0.0,
            max_speed: None,
            max_acceleration: None,
            max_power: None,
            bandwidth: HeaveCompensation::DEFAULT_BANDWIDTH,
        }
    }

    fn reference<'a>(base: &'a FrameMotion, vessel: &'a FrameMotion) -> Reference<'a> {
        Reference {
            tip_in_base: Vector3::new(0.0, 30.0, 40.0),
            base,
            vessel,
            deck_point: Vector3::new(0.0, 0.0, 1.0),
            deck_rest_height: 3.0,
        }
    }

    #[test]
    fn the_quintic_reproduces_a_quintic() {
        let f = |t: f64| {
            [
                1.0 + t - 2.0 * t.powi(3) + 0.5 * t.powi(5),
                1.0 - 6.0 * t * t + 2.5 * t.powi(4),
                -12.0 * t + 10.0 * t.powi(3),
            ]
        };
        let (t0, h) = (0.3, 0.2);
        for k in 0..=10 {
            let theta = k as f64 / 10.0;
            let d = quintic(f(t0), f(t0 + h), theta, h);
            let e = f(t0 + theta * h);
            assert!((d.position - e[0]).abs() < 1e-14, "{theta}");
            assert!((d.speed - e[1]).abs() < 1e-12, "{theta}");
            assert!((d.acceleration - e[2]).abs() < 1e-10, "{theta}");
        }
    }

    /// Without limits or delay the payout is the tip's heave (RK4's and the
    /// quintic's errors, O(h⁴ω⁴A), are below 1e-9 m here).
    #[test]
    fn an_ideal_compensator_pays_out_the_tips_heave() {
        let (a, omega) = (1.5, 2.0 * std::f64::consts::PI / 8.0);
        let (base, vessel) = motions(a, 0.0, omega, 0.0);
        let c = Compensator::new(&spec(CompensationMode::BoomTip), reference(&base, &vessel), 2e5, 40.0);
        for k in 0..4000 {
            let t = k as f64 * 0.01 + 0.0013;
            let p = c.payout(t);
            assert!((p.position - a * (omega * t).sin()).abs() < 1e-9, "t = {t}: {}", p.position);
            assert!((p.speed - a * omega * (omega * t).cos()).abs() < 1e-8, "t = {t}");
        }
        assert_eq!(c.lift(), None);
    }

    /// With a delay τ and no limits, the payout is the heave τ late, from
    /// the switch-on in step with the motion measured τ before it.
    #[test]
    fn a_delayed_compensator_pays_out_the_heave_late() {
        let (a, omega, tau) = (1.0, 0.7, 0.3);
        let (base, vessel) = motions(a, 0.0, omega, 0.0);
        let s = HeaveCompensation { delay: tau, ..spec(CompensationMode::BoomTip) };
        let c = Compensator::new(&s, reference(&base, &vessel), 2e5, 60.0);
        for k in 0..3000 {
            let t = k as f64 * 0.02;
            let want = a * ((omega * (t - tau)).sin() + (omega * tau).sin());
            assert!((c.payout(t).position - want).abs() < 1e-8, "t = {t}");
        }
    }

    /// The limits bound the payout's speed and acceleration, and the
    /// residual heave m − c then grows with the motion beyond them.
    #[test]
    fn the_limits_bound_the_payout() {
        let (a, omega) = (2.0, 2.0 * std::f64::consts::PI / 7.0);
        let (base, vessel) = motions(a, 0.0, omega, 0.0);
        let (v_max, a_max) = (0.8 * a * omega, 0.6 * a * omega * omega);
        let s = HeaveCompensation {
            max_speed: Some(v_max),
            max_acceleration: Some(a_max),
            ..spec(CompensationMode::BoomTip)
        };
        let c = Compensator::new(&s, reference(&base, &vessel), 2e5, 80.0);
        let mut worst: f64 = 0.0;
        for k in 0..8000 {
            let t = k as f64 * 0.01;
            let p = c.payout(t);
            assert!(p.speed.abs() <= v_max * (1.0 + 1e-9), "t = {t}: {}", p.speed);
            // The quintic between nodes may overshoot a node's clamped
            // acceleration by the change of c̈ over a node interval.
            assert!(p.acceleration.abs() <= a_max * 1.02, "t = {t}: {}", p.acceleration);
            if t > 30.0 {
                worst = worst.max((a * (omega * t).sin() - p.position).abs());
            }
        }
        // It cannot follow: in half a period the payout moves at most
        // a_max·(T/2)²/4 = 0.6·π²/4·a ≈ 1.48a of the heave's 2a, so the
        // residual's range is at least 0.52a, its largest magnitude 0.26a.
        assert!(worst > 0.26 * a, "{worst}");
        // The power limit is a speed limit at the load's weight.
        let weight = 2e5;
        let p = HeaveCompensation { max_power: Some(weight * 0.5 * a * omega), ..spec(CompensationMode::BoomTip) };
        let c = Compensator::new(&p, reference(&base, &vessel), weight, 80.0);
        let fastest = (0..8000).map(|k| c.payout(k as f64 * 0.01).speed.abs()).fold(0.0, f64::max);
        assert!(fastest <= 0.5 * a * omega * (1.0 + 1e-9) && fastest > 0.45 * a * omega, "{fastest}");
    }

    /// Deck-following: the payout is the tip's heave less the deck's until
    /// the crest that triggers the lift, then holds (a fixed base).
    #[test]
    fn deck_following_lifts_at_the_first_high_enough_crest() {
        let (b, omega) = (1.2, 2.0 * std::f64::consts::PI / 9.0);
        let (base, vessel) = motions(0.0, b, omega, 0.0);
        // The deck point rests 3 m high; crests reach 3 + b at t = T/4 + kT.
        let s = HeaveCompensation { start: 5.0, ..spec(CompensationMode::DeckFollowing { crest_height: 0.5 * b }) };
        let c = Compensator::new(&s, reference(&base, &vessel), 2e5, 60.0);
        let period = 2.0 * std::f64::consts::PI / omega;
        let lift = c.lift().expect("a crest");
        assert!((lift - 1.25 * period).abs() < 1e-9, "{lift} vs {}", 1.25 * period);
        // Following the deck: the payout is −(z_D(t) − z_D(t₀)) once the
        // switch-on transient has gone (it starts in step).
        for k in 0..200 {
            let t = 5.0 + k as f64 * (lift - 5.0) / 200.0;
            let want = -b * ((omega * t).sin() - (omega * 5.0).sin());
            assert!((c.payout(t).position - want).abs() < 1e-8, "t = {t}");
        }
        // After the lift it holds (the base does not heave), with no jump.
        let held = -b * (1.0 - (omega * 5.0).sin());
        for k in 0..100 {
            let t = lift + k as f64 * 0.3;
            assert!(
                (c.payout(t).position - held).abs() < 1e-8,
                "t = {t}: {} vs {held}, lift {lift}",
                c.payout(t).position
            );
        }
        // No crest high enough: no lift.
        let s = HeaveCompensation { ..spec(CompensationMode::DeckFollowing { crest_height: 1.1 * b }) };
        assert_eq!(Compensator::new(&s, reference(&base, &vessel), 2e5, 60.0).lift(), None);
    }
}
