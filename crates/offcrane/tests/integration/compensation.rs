//! Active heave compensation and deck-following against what they must
//! do (docs/heave-compensation.md): an ideal compensator leaves the hook
//! still on a heaving base, its limits bound its motion, and a
//! deck-following lift starts at the deck's crest.

use nalgebra::Vector3;
use offcrane::description::{
    CompensationMode, Harmonic, HeaveCompensation, HoistDrive, LoadStart, Scenario, SpeedProfile,
};
use offcrane::results::Sample;
use offcrane::simulate;

use crate::physics::example;

const PERIOD: f64 = 8.0;
const HEAVE: f64 = 1.0;

/// The reference crane on a base heaving `HEAVE` m with period `PERIOD`,
/// the load hanging 20 m under the tip, the hoist still.
fn heaving() -> Scenario {
    let mut sc = example("lc1.toml");
    sc.case.load.start = LoadStart::InAir { below_tip: 20.0, offset: Vector3::zeros() };
    sc.case.hoist = HoistDrive::Kinematic(SpeedProfile::STILL);
    let omega = 2.0 * std::f64::consts::PI / PERIOD;
    sc.case.base.series[2] = vec![Harmonic { amplitude: HEAVE, omega, phase: 0.0 }];
    sc.case.run.t_end = 24.0;
    sc.case.run.output_interval = 0.01;
    sc
}

fn ideal() -> HeaveCompensation {
    HeaveCompensation {
        mode: CompensationMode::BoomTip,
        start: 0.0,
        delay: 0.0,
        max_speed: None,
        max_acceleration: None,
        max_power: None,
        bandwidth: HeaveCompensation::DEFAULT_BANDWIDTH,
    }
}

fn run(sc: &Scenario) -> (offcrane::results::Summary, Vec<Sample>) {
    let out = simulate::run(sc, &mut |_| {}).unwrap_or_else(|e| panic!("{e}"));
    (out.summary, out.samples)
}

/// The standard deviation of `f` over the samples (equal time steps).
fn deviation(samples: &[Sample], f: impl Fn(&Sample) -> f64) -> f64 {
    let n = samples.len() as f64;
    let mean = samples.iter().map(&f).sum::<f64>() / n;
    (samples.iter().map(|s| (f(s) - mean).powi(2)).sum::<f64>() / n).sqrt()
}

/// Without a compensator the hook heaves with the tip; with an ideal one
/// (no limits, no delay) it keeps its height but for the hoist rope's
/// strain ε on the rope paid out (ε·c, a closed form on a stiff crane) and
/// the tip's own elastic motion beside the rigid reference the compensator
/// measures (the luffing rope's and shock absorber's give under the
/// heave's inertia). The summary's statistics are those of the samples.
#[test]
fn an_ideal_compensator_keeps_the_hook_still_on_a_heaving_base() {
    let plain = heaving();
    let (s0, rows0) = run(&plain);
    assert_eq!(s0.compensation_efficiency, None);
    let tip0 = deviation(&rows0, |s| s.tip_z);
    let hook0 = deviation(&rows0, |s| s.load[2]);
    // Far below the bounce's resonance the hook heaves as the tip.
    assert!((hook0 / tip0 - 1.0).abs() < 0.05, "{hook0} vs {tip0}");

    // A stiff crane: the tip moves with the base alone.
    let mut stiff = heaving();
    stiff.case.shock_absorber = false;
    stiff.crane.luffing_rope.ea *= 1e4;
    stiff.case.heave_compensation = Some(ideal());
    let (_, rows) = run(&stiff);
    let tip = deviation(&rows, |s| s.tip_z);
    let hook = deviation(&rows, |s| s.load[2] - s.hoist_travel);
    // The payout is rope at no stretch: to carry the same tension T over
    // a rope longer by falls·c, the falls stretch by falls·c·T/EA more,
    // and the hook sinks by ε·c, ε = T/EA the rope's strain: the residual
    // of an ideal compensator on a stiff crane.
    let strain = rows[0].hoist_tension / stiff.crane.hoist_rope.ea;
    assert!((hook - strain * tip).abs() < 0.02 * strain * tip, "residual {hook} m, ε·tip {} m", strain * tip);
    assert!(strain < 1e-3);

    let mut sc = heaving();
    sc.case.heave_compensation = Some(ideal());
    let (s, rows) = run(&sc);
    let tip = deviation(&rows, |s| s.tip_z);
    let hook = deviation(&rows, |s| s.load[2] - s.hoist_travel);
    // The payout is the base's heave.
    let omega = 2.0 * std::f64::consts::PI / PERIOD;
    for r in &rows {
        let want = HEAVE * (omega * r.t).sin();
        assert!((r.compensation_payout - want).abs() < 1e-8, "t = {}: {}", r.t, r.compensation_payout);
    }
    // The tip's motion beyond the base's heave (rigid: the base's own).
    let z0 = rows[0].tip_z;
    let elastic = deviation(&rows, |s| s.tip_z - z0 - HEAVE * (omega * s.t).sin());
    assert!(hook < 2.0 * elastic + strain * tip, "residual {hook} m, the tip's elastic motion {elastic} m");
    assert!(hook < 0.02 * tip, "residual {hook} m of the tip's {tip} m");
    let eff = s.compensation_efficiency.expect("a compensator's efficiency");
    assert!(eff > 0.98, "{eff}");
    // The summary's deviations are the time averages of the same heave.
    let (t_sd, r_sd) = (s.compensation_tip_heave_std_m.unwrap(), s.compensation_residual_heave_std_m.unwrap());
    assert!((t_sd - tip).abs() < 0.01 * tip, "{t_sd} vs {tip}");
    assert!((r_sd - hook).abs() < 0.01 * hook, "{r_sd} vs {hook}");
}

/// A compensator limited to 60 % of the heave's speed and acceleration
/// keeps within them, and leaves a residual heave between none and all.
#[test]
fn a_limited_compensator_keeps_within_its_limits() {
    let omega = 2.0 * std::f64::consts::PI / PERIOD;
    let (v_max, a_max) = (0.6 * HEAVE * omega, 0.6 * HEAVE * omega * omega);
    let mut sc = heaving();
    sc.case.heave_compensation =
        Some(HeaveCompensation { max_speed: Some(v_max), max_acceleration: Some(a_max), ..ideal() });
    let (s, rows) = run(&sc);
    for w in rows.windows(2) {
        let dt = w[1].t - w[0].t;
        let speed = (w[1].compensation_payout - w[0].compensation_payout) / dt;
        assert!(speed.abs() <= v_max * (1.0 + 1e-6), "t = {}: {speed}", w[0].t);
    }
    for w in rows.windows(3) {
        let dt = w[1].t - w[0].t;
        let a = (w[2].compensation_payout - 2.0 * w[1].compensation_payout + w[0].compensation_payout) / (dt * dt);
        assert!(a.abs() <= a_max * 1.03, "t = {}: {a}", w[0].t);
    }
    let eff = s.compensation_efficiency.unwrap();
    assert!(eff > 0.0 && eff < 0.9, "{eff}");
}

/// Deck-following off a heaving vessel: the hoist starts at the deck's
/// first crest after the compensator's switch-on (the crest of the
/// harmonic heave, T/4 + kT), the hook following the deck until then, and
/// the load then leaves the deck once and for all.
#[test]
fn deck_following_lifts_at_the_crest_without_a_re_hit() {
    let mut sc = example("lc1.toml");
    let (b, period) = (1.5, 9.0);
    let omega = 2.0 * std::f64::consts::PI / period;
    sc.case.vessel.series[2] = vec![Harmonic { amplitude: b, omega, phase: 0.0 }];
    sc.case.load.start = LoadStart::OnDeck { slack: 0.05 };
    sc.case.hoist = HoistDrive::Kinematic(SpeedProfile { speed: 1.0, ramp: 0.2, start: 0.0, stop: None });
    sc.case.run.t_end = 20.0;
    sc.case.heave_compensation = Some(HeaveCompensation {
        start: 3.0,
        mode: CompensationMode::DeckFollowing { crest_height: 0.5 * b },
        ..ideal()
    });
    let (s, rows) = run(&sc);
    let crest = 1.25 * period;
    let lift = s.lift_trigger_t_s.expect("a trigger");
    assert!((lift - crest).abs() < 1e-6, "{lift} vs {crest}");
    // The hoist stands still until the trigger, and the rope stays slack.
    for r in rows.iter().filter(|r| r.t < lift) {
        assert_eq!(r.hoist_travel, 0.0, "t = {}", r.t);
        assert_eq!(r.load_state, 1, "t = {}", r.t);
    }
    let off = s.lift_off_t_s.expect("a lift-off");
    // The rope takes up its slack and the shock absorber its stroke first.
    assert!(off > lift && off < lift + 2.0, "{off}");
    assert!(s.landings.is_empty(), "{:?}", s.landings);
    // Without deck-following the same hoist leaves the deck at once.
    let mut plain = sc.clone();
    plain.case.heave_compensation = None;
    let (p, _) = run(&plain);
    assert!(p.lift_off_t_s.unwrap() < lift);
}
