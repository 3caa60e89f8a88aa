//! Lift-off of a load resting on the deck, for loads from 1 kg to 100 t
//! (issue 7, item 1: light loads used to stay "resting" while the deck
//! pulled them down).
//!
//! References that do not come from the integrator:
//!
//! * the taut instant t*, from the geometry alone: while the rope is slack
//!   the crane stands still in its static equilibrium, so the rope goes taut
//!   when the hook's travel has taken in the slack,
//!   n·(|tip − h(t)| − |tip − h(0)|) = slack − n·s(t), with n falls, s(t)
//!   the hook travel of the kinematic hoist and h(t) the resting point
//!   moving with the deck;
//! * the light-load threshold m*: at t* the rope tension jumps from 0 to
//!   b·Δ̇ (Kelvin–Voigt rope, b = τ·EA/L_u), so the hook force jumps to
//!   n·b·Δ̇·cos θ; every load with m·(g + z̈_D) below that leaves the deck at
//!   t* itself, every heavier one later;
//! * the lift-off condition itself: the rope's vertical pull equals
//!   m·(g + z̈_D) at the instant the load leaves (the deck's support force
//!   reaches zero);
//! * RK4 with a fixed step, another integrator through the same events.

use std::path::Path;

use nalgebra::Vector3;
use offcrane::description::{HoistDrive, IntegratorChoice, Scenario};
use offcrane::integrators::{integrate, Direction, Dopri5, Observer, Settings};
use offcrane::model::{event, CraneModel};
use offcrane::results::Summary;
use offcrane::scenario::load_scenario;
use offcrane::simulate::{self, NoSamples, Simulation};

fn example(name: &str) -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples").join(name);
    load_scenario(&path).unwrap_or_else(|e| panic!("{e}")).scenario
}

fn with_mass(name: &str, mass: f64, t_end: f64) -> Scenario {
    let mut sc = example(name);
    sc.case.load.mass = mass;
    sc.case.run.t_end = t_end;
    sc
}

fn summary(sc: &Scenario) -> Summary {
    simulate::run(sc, &mut |_| {}).unwrap_or_else(|e| panic!("{} kg: {e}", sc.case.load.mass)).summary
}

/// The deck's heave z_D(t) and its first two derivatives (the vessels of
/// LC-1 and LC-2 heave only).
fn heave(sc: &Scenario, t: f64) -> (f64, f64, f64) {
    let mut z = (0.0, 0.0, 0.0);
    for h in &sc.case.vessel.series[2] {
        let (s, c) = (h.omega * t + h.phase).sin_cos();
        z.0 += h.amplitude * s;
        z.1 += h.amplitude * h.omega * c;
        z.2 -= h.amplitude * h.omega * h.omega * s;
    }
    z
}

/// Hook travel s(t) and speed of the trapezoidal kinematic hoist.
fn hook_travel(sc: &Scenario, t: f64) -> (f64, f64) {
    let HoistDrive::Kinematic(p) = sc.case.hoist else { panic!("kinematic hoist expected") };
    assert!(p.stop.is_none() && p.start == 0.0);
    if t < p.ramp {
        (0.5 * p.speed * t * t / p.ramp, p.speed * t / p.ramp)
    } else {
        (p.speed * (t - 0.5 * p.ramp), p.speed)
    }
}

/// The closed-form taut instant t* and light-load threshold m*.
struct ClosedForm {
    taut: f64,
    threshold_mass: f64,
}

fn closed_form(sc: &Scenario) -> ClosedForm {
    let mut model = CraneModel::new(sc).unwrap();
    let init = model.initial_state().unwrap();
    let e = *model.observe(0.0, &init.y);
    let (tip, h0) = (e.tip, e.load_position);
    let falls = f64::from(sc.crane.hoist_rope.falls);
    let slack = 1.0;
    let hook = |t: f64| h0 + Vector3::new(0.0, 0.0, heave(sc, t).0 - heave(sc, 0.0).0);
    let gap = |t: f64| falls * ((tip - hook(t)).norm() - (tip - h0).norm()) - slack + falls * hook_travel(sc, t).0;
    // Bisection on the first sign change, scanned in 1 ms.
    let mut a = 0.0;
    while gap(a + 1e-3) < 0.0 {
        a += 1e-3;
        assert!(a < 20.0, "never taut");
    }
    let mut b = a + 1e-3;
    for _ in 0..100 {
        let m = 0.5 * (a + b);
        if gap(m) < 0.0 {
            a = m;
        } else {
            b = m;
        }
    }
    let taut = 0.5 * (a + b);
    // Tension jump b·Δ̇ at t*, with Δ̇ = d/dt (L − L_u).
    let (_, zd, zdd) = heave(sc, taut);
    let axis = tip - hook(taut);
    let cos = axis.z / axis.norm();
    let stretch_rate = falls * (hook_travel(sc, taut).1 - zd * cos);
    let (unstretched0, _) = model.unstretched_lengths();
    let unstretched = unstretched0 - falls * hook_travel(sc, taut).0;
    let rope = &sc.crane.hoist_rope;
    let jump = rope.damping_time * rope.ea / unstretched * stretch_rate;
    ClosedForm { taut, threshold_mass: falls * jump * cos / (sc.crane.gravity + zdd) }
}

/// Records the state at each lift-off.
#[derive(Default)]
struct LiftOffs(Vec<(f64, Vec<f64>)>);
impl Observer<CraneModel> for LiftOffs {
    fn sample(&mut self, _sys: &mut CraneModel, _t: f64, _y: &[f64]) {}
    fn event(&mut self, sys: &mut CraneModel, index: usize, direction: Direction, t: f64, y: &[f64]) {
        if index == event::CONTACT
            && direction == Direction::Falling
            && sys.load_mode() == offcrane::model::forces::contact::LoadMode::Air
        {
            self.0.push((t, y.to_vec()));
        }
    }
}

const MASSES: [f64; 8] = [1.0, 10.0, 100.0, 1000.0, 1300.0, 3000.0, 18_000.0, 100_000.0];

fn check_case(name: &str, t_end: f64) {
    let base = with_mass(name, 18_000.0, t_end);
    let cf = closed_form(&base);
    for &m in &MASSES {
        let sc = with_mass(name, m, t_end);
        let s = summary(&sc);
        let taut = s.first_taut_t_s.expect("the rope goes taut");
        let lift = s.lift_off_t_s.unwrap_or_else(|| panic!("{name}, {m} kg: no lift-off"));
        // Event location to 1e-10 s on a dense output accurate to rtol 1e-7.
        assert!((taut - cf.taut).abs() < 1e-7, "{name}, {m} kg: taut at {taut} s, closed form {} s", cf.taut);
        if m < 0.99 * cf.threshold_mass {
            assert!(
                (lift - taut).abs() < 1e-9,
                "{name}, {m} kg (m* = {:.0} kg): lift-off {lift} s, taut {taut} s",
                cf.threshold_mass
            );
        } else if m > 1.01 * cf.threshold_mass {
            assert!(
                lift > taut + 1e-6,
                "{name}, {m} kg (m* = {:.0} kg): lift-off {lift} s, taut {taut} s",
                cf.threshold_mass
            );
        }
        // RK4 at a fixed 1e-4 s step through the same events. Its global
        // error (h⁴ on the ~30 Hz hook mode, about 1e-8 relative) moves the
        // lift-off by far less than a microsecond.
        let mut rk4 = sc.clone();
        rk4.case.run.integrator = IntegratorChoice::Rk4 { step: 1e-4 };
        let r = summary(&rk4);
        let lift_rk4 = r.lift_off_t_s.unwrap_or_else(|| panic!("{name}, {m} kg: no lift-off with RK4"));
        assert!((lift - lift_rk4).abs() < 1e-6, "{name}, {m} kg: lift-off {lift} s (adaptive), {lift_rk4} s (rk4)");
    }
}

#[test]
fn issue_7_lift_off_lc1_every_mass_against_closed_form_and_rk4() {
    check_case("lc1.toml", 4.0);
}

#[test]
fn issue_7_lift_off_lc2_every_mass_against_closed_form_and_rk4() {
    check_case("lc2.toml", 4.0);
}

#[test]
fn closed_form_threshold_lies_where_the_issue_saw_the_failures() {
    // "anything up to about 1 300 kg" failed on LC-2; LC-1's deck stands
    // still, so its stretch rate, and its threshold, are lower.
    let lc2 = closed_form(&with_mass("lc2.toml", 18_000.0, 4.0));
    assert!((1200.0..1600.0).contains(&lc2.threshold_mass), "{}", lc2.threshold_mass);
    let lc1 = closed_form(&with_mass("lc1.toml", 18_000.0, 2.5));
    assert!((lc1.taut - 0.875).abs() < 1e-6, "{}", lc1.taut);
    assert!(lc1.threshold_mass < lc2.threshold_mass);
}

#[test]
fn at_lift_off_the_rope_carries_the_load_and_the_deck_nothing() {
    for (name, t_end) in [("lc1.toml", 4.0), ("lc2.toml", 4.0)] {
        for &m in &[3000.0, 18_000.0, 100_000.0] {
            let sc = with_mass(name, m, t_end);
            let mut model = CraneModel::new(&sc).unwrap();
            let init = model.initial_state().unwrap();
            let settings = Settings::new(0.0, t_end, 0.01);
            let mut offs = LiftOffs::default();
            integrate(&mut model, &mut Dopri5::new(1e-7, 1e-9), &init.y, &settings, &mut offs).unwrap();
            let (t, y) = offs.0.first().unwrap_or_else(|| panic!("{name}, {m} kg: no lift-off"));
            let e = *model.observe(*t, y);
            let (_, _, zdd) = heave(&sc, *t);
            let carried = m * (sc.crane.gravity + zdd);
            let pull = e.rope_force_on_load.z;
            // Located to 1e-10 s; the hook force rises by ~1e6 N/s.
            assert!(
                (pull - carried).abs() < 1e-6 * carried + 1e-3,
                "{name}, {m} kg: pull {pull} N, m(g + z̈) {carried} N"
            );
        }
    }
}

#[test]
fn light_load_lifts_off_the_flexible_crane_with_the_stiff_integrator() {
    let mut sc = with_mass("lc2-flexible.toml", 1000.0, 3.0);
    let cf = closed_form(&with_mass("lc2.toml", 18_000.0, 4.0));
    assert!(1000.0 < cf.threshold_mass);
    let s = summary(&sc);
    let (taut, lift) = (s.first_taut_t_s.unwrap(), s.lift_off_t_s.expect("lift-off"));
    assert!((lift - taut).abs() < 1e-9, "lift-off {lift} s, taut {taut} s");
    // Also with the adaptive explicit integrator and the shock absorber locked.
    sc.case.shock_absorber = false;
    sc.case.run.integrator = IntegratorChoice::Adaptive { rtol: 1e-6, atol: 1e-9 };
    let s = summary(&sc);
    assert!(s.lift_off_t_s.is_some_and(|l| (l - s.first_taut_t_s.unwrap()).abs() < 1e-9), "{:?}", s.lift_off_t_s);
}

#[test]
fn lift_off_does_not_depend_on_the_integrator_or_its_tolerance() {
    for &m in &[1.0, 1000.0, 18_000.0] {
        let reference = summary(&with_mass("lc2.toml", m, 4.0)).lift_off_t_s.unwrap();
        let choices = [
            IntegratorChoice::Adaptive { rtol: 1e-3, atol: 1e-6 },
            IntegratorChoice::Adaptive { rtol: 0.05, atol: 1e-3 },
            IntegratorChoice::Stiff { rtol: 1e-4, atol: 1e-9 },
            IntegratorChoice::Stiff { rtol: 0.05, atol: 1e-3 },
            IntegratorChoice::Rk4 { step: 1e-3 },
        ];
        for integrator in choices {
            let mut sc = with_mass("lc2.toml", m, 4.0);
            sc.case.run.integrator = integrator;
            let lift = summary(&sc).lift_off_t_s.unwrap_or_else(|| panic!("{m} kg, {integrator:?}: no lift-off"));
            // Loose tolerances move the state by up to ~rtol of the rope
            // stretch (millimetres), i.e. the lift-off by a few milliseconds.
            assert!((lift - reference).abs() < 5e-3, "{m} kg, {integrator:?}: {lift} s, reference {reference} s");
        }
    }
}

/// A light load snatched off the deck has its largest hook load at the
/// instant the hoist rope goes taut (and the load lifts off), where the
/// rope's damping force jumps from zero: the summary reads it from the
/// state at that event, whatever the output interval (2 ms samples alone
/// read 56.4, and a parabola through samples across the jump 9/8 of the
/// jump), within 0.5 % of RK4 at 40 µs.
#[test]
fn a_light_loads_snatch_peak_is_read_at_the_taut_event() {
    let mut sc = lc2_for(10.0);
    let run = |sc: &Scenario| simulate::run(sc, &mut |_| {}).unwrap().summary;
    let fine = run(&sc);
    let mut coarse = sc.clone();
    coarse.case.run.output_interval = 0.05;
    let coarse = run(&coarse);
    sc.case.run.integrator = IntegratorChoice::Rk4 { step: 4e-5 };
    let rk4 = Simulation::new(&sc).unwrap().run_to_end(&mut NoSamples, &mut |_| {}).unwrap().summary;
    let taut = fine.first_taut_t_s.unwrap();
    assert_eq!(fine.hoist_tension_max_t_s, taut, "the peak is at the taut event");
    assert!(fine.dynamic_factor > 130.0, "{}", fine.dynamic_factor);
    assert_eq!(coarse.hook_load_max_N, fine.hook_load_max_N, "the output interval does not matter");
    let rel = |a: f64, b: f64| (a - b).abs() / b;
    assert!(
        rel(fine.dynamic_factor, rk4.dynamic_factor) < 5e-3,
        "{} against RK4's {}",
        fine.dynamic_factor,
        rk4.dynamic_factor
    );
    assert!(rel(fine.hoist_tension_max_N, rk4.hoist_tension_max_N) < 5e-3);
}

/// LC-2's first 6 s with the load's mass.
fn lc2_for(mass: f64) -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/lc2.toml");
    let mut sc = load_scenario(&path).unwrap().scenario;
    sc.case.load.mass = mass;
    sc.case.run.t_end = 6.0;
    sc
}

/// Light loads on LC-2 (issue 24): the dynamic factor and the hoist rope
/// peak of the adaptive default against converged references, classical
/// RK4 at fixed steps of 40, 20, 10 and 5 µs extrapolated to zero step
/// (`scripts/light_load_peaks.py`; it converges at first order here, the
/// last two differing by 5e-7, 3e-7 and 6e-8 of the value; BENCHMARKS.md).
/// The issue asks for 0.5 %; the two agree to 3e-6, and 1e-4 leaves room
/// for the adaptive's steps to move with a change of rounding.
#[test]
fn light_loads_peaks_meet_converged_rk4() {
    // (mass kg, dynamic factor, hoist rope peak N), RK4 extrapolated.
    let references = [(10.0, 139.395991, 3418.68667), (200.0, 9.6510774, 4733.85347), (1000.0, 4.5901025, 11257.22638)];
    for (mass, df, hoist) in references {
        let s = simulate::run(&lc2_for(mass), &mut |_| {}).unwrap().summary;
        let rel = |a: f64, b: f64| (a - b).abs() / b;
        assert!(rel(s.dynamic_factor, df) < 1e-4, "{mass} kg: dynamic factor {} against {df}", s.dynamic_factor);
        assert!(
            rel(s.hoist_tension_max_N, hoist) < 1e-4,
            "{mass} kg: hoist {} N against {hoist}",
            s.hoist_tension_max_N
        );
    }
}
