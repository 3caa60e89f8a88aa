//! Regression tests of issue 7 in the library: two-blocking, non-finite
//! results, and runs that crawl. Each input here is built as data, past the
//! file rules, to show that the engine itself stops with a message.

use std::path::Path;

use offcrane::description::{HoistDrive, IntegratorChoice, LoadStart, Scenario, TwoBlockAction};
use offcrane::integrators::{integrate, IntegrationError, Observer, Rk4, Settings};
use offcrane::model::CraneModel;
use offcrane::scenario::load_scenario;
use offcrane::simulate;
use offcrane::Error;

fn example(name: &str) -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples").join(name);
    load_scenario(&path).unwrap_or_else(|e| panic!("{e}")).scenario
}

/// Closest approach of the hook to the tip sheave and the last drum speed.
#[derive(Default)]
struct Approach {
    closest: f64,
    after_trip: Vec<(f64, f64, f64)>,
}
impl Observer<CraneModel> for Approach {
    fn sample(&mut self, sys: &mut CraneModel, t: f64, y: &[f64]) {
        let e = *sys.observe(t, y);
        if self.closest == 0.0 || e.hook_to_tip() < self.closest {
            self.closest = e.hook_to_tip();
        }
        if let Some(trip) = sys.log().two_block {
            if t > trip.t_s {
                self.after_trip.push((t, e.drum_speed, e.hoist.unstretched));
            }
        }
    }
}

fn run_approach(sc: &Scenario) -> (Approach, CraneModel) {
    let mut model = CraneModel::new(sc).unwrap();
    let init = model.initial_state().unwrap();
    let settings = Settings::new(0.0, sc.case.run.t_end, 0.05);
    let mut obs = Approach::default();
    let mut stepper = offcrane::integrators::Dopri5::new(1e-7, 1e-9);
    integrate(&mut model, &mut stepper, &init.y, &settings, &mut obs).unwrap_or_else(|e| panic!("{e}"));
    (obs, model)
}

#[test]
fn issue_7_two_block_stops_the_kinematic_hoist_at_the_limit() {
    // LC-2 hoists at 0.4 m/s for ever: the hook reaches the tip after ~170 s.
    let mut sc = example("lc2.toml");
    sc.case.run.t_end = 220.0;
    let limit = sc.crane.hoist_rope.two_block_distance;
    let (obs, model) = run_approach(&sc);
    let trip = model.log().two_block.expect("the anti-two-block limit trips");
    assert!((trip.distance_m - limit).abs() < 1e-6, "{trip:?}");
    assert_eq!(trip.action, TwoBlockAction::StopHoist);
    // Hook travel while the drive decelerates over its 0.5 s ramp: v·ramp/2 =
    // 0.1 m; the load then hangs still (LC-2's crane base is fixed).
    let HoistDrive::Kinematic(p) = sc.case.hoist else { unreachable!() };
    let braking = 0.5 * p.speed * p.ramp;
    assert!(obs.closest > limit - braking - 0.05, "closest {} m", obs.closest);
    let (_, _, lu_end) = *obs.after_trip.last().unwrap();
    for &(t, speed, lu) in &obs.after_trip {
        if t > trip.t_s + p.ramp {
            assert_eq!(speed, 0.0, "drum turning at t = {t} s");
            assert_eq!(lu, lu_end, "rope still paid in at t = {t} s");
        }
    }
}

#[test]
fn issue_7_two_block_can_end_the_run() {
    let mut sc = example("lc2.toml");
    sc.case.run.t_end = 600.0;
    sc.case.two_block = TwoBlockAction::EndRun;
    let out = simulate::run(&sc, &mut |_| {}).unwrap();
    let trip = out.summary.two_block.expect("trip");
    assert_eq!(trip.action, TwoBlockAction::EndRun);
    assert_eq!(out.summary.t_end_s, trip.t_s);
    assert_eq!(out.samples.last().unwrap().t, trip.t_s);
    // Before the trip the hoist rope carried the hanging load, no more.
    assert!(out.summary.dynamic_factor < 2.0, "{}", out.summary.dynamic_factor);
}

#[test]
fn issue_7_two_block_holds_the_force_driven_drum() {
    let mut sc = example("lc1.toml");
    sc.case.hoist = HoistDrive::Force;
    sc.case.run.t_end = 260.0;
    let (obs, model) = run_approach(&sc);
    let trip = model.log().two_block.expect("the anti-two-block limit trips");
    assert!(obs.closest > trip.distance_m - 0.05, "closest {} m", obs.closest);
    assert!(!obs.after_trip.is_empty());
    for &(t, speed, _) in &obs.after_trip {
        assert_eq!(speed, 0.0, "drum turning at t = {t} s");
    }
}

#[test]
fn issue_7_a_hook_that_starts_inside_the_two_block_distance_is_refused() {
    let mut sc = example("lc1.toml");
    sc.case.load.start = LoadStart::InAir { below_tip: 1.0, offset: Default::default() };
    let err = simulate::run(&sc, &mut |_| {}).unwrap_err().to_string();
    assert!(err.contains("two_block_distance_m"), "{err}");
}

#[test]
fn issue_7_overflowing_values_stop_the_run_instead_of_writing_nan() {
    type Change = fn(&mut Scenario);
    let cases: [(&str, Change); 4] = [
        ("king mass 1e308", |sc| sc.crane.king.mass = 1e308),
        ("hook speed 1e308", |sc| {
            if let HoistDrive::Kinematic(p) = &mut sc.case.hoist {
                p.speed = 1e308;
            }
        }),
        ("drum radius 5e-324", |sc| sc.crane.hoist_rope.drum_radius = 5e-324),
        ("load mass 1e308", |sc| sc.case.load.mass = 1e308),
    ];
    for (what, change) in cases {
        let mut sc = example("lc2.toml");
        change(&mut sc);
        match simulate::run(&sc, &mut |_| {}) {
            Ok(out) => {
                let bad = out.samples.iter().find_map(|s| s.first_non_finite());
                panic!("{what}: finished, first non-finite column {bad:?}");
            }
            Err(e) => {
                let text = e.to_string();
                assert!(!text.contains('\n'), "{what}: {text}");
            }
        }
    }
}

fn integration_error(sc: &Scenario) -> IntegrationError {
    match simulate::run(sc, &mut |_| {}) {
        Err(Error::Integration(e)) => e,
        Err(e) => panic!("not an integration error: {e}"),
        Ok(out) => panic!("finished with {} steps", out.summary.steps),
    }
}

#[test]
fn issue_7_a_run_that_crawls_stops_with_the_likely_cause() {
    // A luffing rope with a damping time of 1e9 s (the issue's value): stiff beyond any
    // explicit method (the file rules refuse it; the engine must still stop).
    let mut sc = example("lc2.toml");
    sc.crane.luffing_rope.damping_time = 1e9;
    let e = integration_error(&sc);
    assert!(
        matches!(
            e,
            IntegrationError::TooManySteps { .. }
                | IntegrationError::StepTooSmall { .. }
                | IntegrationError::Chattering { .. }
        ),
        "{e}"
    );
    let text = e.to_string();
    assert!(text.contains("integrator = \"stiff\""), "{text}");
}

#[test]
fn issue_7_a_step_too_small_to_move_the_time_is_refused_at_once() {
    let sc = example("lc1.toml");
    let mut model = CraneModel::new(&sc).unwrap();
    let init = model.initial_state().unwrap();
    struct Nothing;
    impl Observer<CraneModel> for Nothing {
        fn sample(&mut self, _: &mut CraneModel, _: f64, _: &[f64]) {}
    }
    let settings = Settings::new(0.0, 1.0, 0.1);
    let e = integrate(&mut model, &mut Rk4::new(1e-300), &init.y, &settings, &mut Nothing).unwrap_err();
    assert!(matches!(e, IntegrationError::StepTooSmall { .. }), "{e}");
    assert!(e.to_string().contains("step_s"), "{e}");
    // Far from t = 0 the floor is relative: 1e-12 s no longer moves t = 1e5 s.
    assert!(settings.step_floor(1e5) > 1e-12);
}

#[test]
fn issue_7_rk4_with_a_legal_small_step_is_not_cut_short() {
    // The step bound follows the fixed step: 1e-6 s for 0.2 s is 2e5 steps.
    let mut sc = example("lc1.toml");
    sc.case.run.t_end = 0.2;
    sc.case.run.integrator = IntegratorChoice::Rk4 { step: 1e-6 };
    let out = simulate::run(&sc, &mut |_| {}).unwrap_or_else(|e| panic!("{e}"));
    assert!(out.summary.steps >= 200_000);
}

#[test]
fn issue_7_the_documented_maximum_of_elements_runs() {
    use offcrane::description::{Discretization, Formulation};
    use offcrane::scenario::{MAX_ELEMENTS, MAX_ELEMENTS_TRACE};
    for (formulation, max, t_end) in
        [(Formulation::Recursive, MAX_ELEMENTS, 0.05), (Formulation::Trace, MAX_ELEMENTS_TRACE, 0.01)]
    {
        let mut sc = example("lc2-flexible.toml");
        let n = max as usize;
        sc.case.structure = Discretization { pedestal: n, a_frame: n, boom: n };
        sc.case.run.formulation = formulation;
        sc.case.run.t_end = t_end;
        sc.case.run.output_interval = 0.01;
        let out = simulate::run(&sc, &mut |_| {}).unwrap_or_else(|e| panic!("{formulation:?}, {n} elements: {e}"));
        assert_eq!(out.summary.elements, [n, n, n]);
    }
}

#[test]
fn issue_7_more_elements_than_the_maximum_are_refused() {
    let dir = std::env::temp_dir().join(format!("offcrane-elements-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let examples = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    std::fs::copy(examples.join("reference-crane.toml"), dir.join("reference-crane.toml")).unwrap();
    let text = std::fs::read_to_string(examples.join("lc2-flexible.toml")).unwrap();
    let trace = |t: &str| t.replace("[run]", "[run]\nformulation = \"trace\"");
    let boom = |t: &str, n: usize| t.replace("boom_elements = 7", &format!("boom_elements = {n}"));
    for (what, case, ok) in [
        ("200, recursive", boom(&text, 200), true),
        ("201, recursive", boom(&text, 201), false),
        ("20, trace", trace(&boom(&text, 20)), true),
        ("21, trace", trace(&boom(&text, 21)), false),
    ] {
        std::fs::write(dir.join("case.toml"), &case).unwrap();
        let result = load_scenario(&dir.join("case.toml"));
        assert_eq!(result.is_ok(), ok, "{what}: {:?}", result.err().map(|e| e.to_string()));
        if let Err(e) = result {
            assert!(e.to_string().contains("structure.boom_elements"), "{e}");
        }
    }
    std::fs::remove_dir_all(&dir).ok();
}
