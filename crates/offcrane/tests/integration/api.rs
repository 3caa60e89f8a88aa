//! The library API of a run (issue 8): a simulation the caller steps and
//! cancels, results streamed to sinks with the summary built as the run
//! goes, and one assembled crane shared by many runs.

use std::ops::ControlFlow;
use std::path::Path;
use std::sync::mpsc;
use std::sync::Arc;

use offcrane::description::{HoistDrive, Scenario};
use offcrane::model::Crane;
use offcrane::results::{self, Sample};
use offcrane::scenario::load_scenario;
use offcrane::simulate::{self, CsvSink, NoSamples, RunStatus, SampleSink, Simulation, Thinned};

fn example(name: &str) -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples").join(name);
    load_scenario(&path).unwrap_or_else(|e| panic!("{name}: {e}")).scenario
}

fn short(name: &str, t_end: f64) -> Scenario {
    let mut sc = example(name);
    sc.case.run.t_end = t_end;
    sc.case.run.output_interval = sc.case.run.output_interval.min(t_end);
    sc
}

/// The summary with its wall-clock time zeroed: everything else must be
/// identical between runs of the same case.
fn comparable(mut s: results::Summary) -> results::Summary {
    s.solver_wall_s = 0.0;
    s
}

/// A quantity of a sample.
type Quantity = fn(&Sample) -> f64;

/// The largest value of a quantity over stored samples, and its time.
fn largest_sample(samples: &[Sample], value: Quantity) -> (f64, f64) {
    samples.iter().fold((f64::NEG_INFINITY, f64::NAN), |(v, t), s| if value(s) > v { (value(s), s.t) } else { (v, t) })
}

#[test]
fn the_streamed_summary_equals_the_kept_one_and_bounds_its_samples() {
    for (name, t_end) in [("lc1.toml", 6.0), ("lc2.toml", 8.0), ("lc3.toml", 4.0), ("lc4.toml", 4.0)] {
        let sc = short(name, t_end);
        // Kept: every sample; streamed: none kept.
        let kept = simulate::run(&sc, &mut |_| {}).unwrap_or_else(|e| panic!("{name}: {e}"));
        let streamed = Simulation::new(&sc).unwrap().run_to_end(&mut NoSamples, &mut |_| {}).unwrap();
        assert!(streamed.samples.is_empty());
        assert_eq!(streamed.status, RunStatus::Completed);
        let (k, s) = (comparable(kept.summary.clone()), comparable(streamed.summary));
        assert_eq!(k, s, "{name}");
        // The peaks are of the continuous solution, of which the samples
        // are values: no sample exceeds a peak but by the peak search's
        // error (½|v̈|δt², far below 1e-9 of the value) or by what it leaves
        // as rounding (a rise of less than 1e-9 of the largest value of
        // the kind within a step); and the largest sample, within half an
        // output interval of the peak, is below it by at most ½|v̈|(Δt/2)²
        // (1e-3 of the value here, where the snatch rings at ω ≈ 20 rad/s:
        // ½(ω·1 ms)² = 2e-4).
        let samples = &kept.samples;
        let largest_force = samples
            .iter()
            .flat_map(|s| {
                [s.hook_load, s.hoist_tension, s.luffing_tension].into_iter().chain(s.slew_bearing).chain(s.foot_pin)
            })
            .fold(0.0f64, |a, v| a.max(v.abs()));
        let checks: [(&str, Quantity, f64, f64); 6] = [
            ("hoist", |s| s.hoist_tension, k.hoist_tension_max_N, k.hoist_tension_max_t_s),
            ("luffing", |s| s.luffing_tension, k.luffing_tension_max_N, k.luffing_tension_max_t_s),
            ("hook", |s| s.hook_load, k.hook_load_max_N, f64::NAN),
            ("slew Fz", |s| s.slew_bearing[2], k.slew_bearing.Fz_N.max, k.slew_bearing.Fz_N.max_t_s),
            // (A minimum on a plateau: its time is anywhere on it.)
            ("pin -Fx", |s| -s.foot_pin[0], -k.foot_pin.Fx_N.min, f64::NAN),
            (
                "tilting",
                |s| s.slew_bearing[3].hypot(s.slew_bearing[4]),
                k.slew_bearing.tilting_moment_max_N_m,
                f64::NAN,
            ),
        ];
        for (what, f, peak, t) in checks {
            let (v, tv) = largest_sample(samples, f);
            let scale = peak.abs().max(1.0);
            // (The moments are below the largest force times the crane's size.)
            let rounding = 1e-9 * (scale + 100.0 * largest_force);
            assert!(v <= peak + rounding, "{name} {what}: a sample {v} above the peak {peak}");
            assert!(peak - v <= 1e-3 * scale, "{name} {what}: the peak {peak} far above the samples' {v}");
            if !t.is_nan() {
                assert!((tv - t).abs() <= sc.case.run.output_interval, "{name} {what}: at {t} s, samples' at {tv} s");
            }
        }
        assert_eq!(k.load_z_end_m, samples.last().unwrap().load[2]);
    }
}

#[test]
fn the_summary_does_not_depend_on_the_output() {
    // Adaptive (Dormand–Prince) on the rigid crane, Rosenbrock-W on the
    // flexible one, RK4: the peaks are read from the steps and their dense
    // output only, so 2 ms samples, 50 ms samples and none give the same
    // summary, to the last bit.
    let mut rk4 = short("lc2.toml", 3.0);
    rk4.case.run.integrator = offcrane::description::IntegratorChoice::Rk4 { step: 1e-3 };
    for (what, sc) in [("lc2", short("lc2.toml", 8.0)), ("lc2-flexible", short("lc2-flexible.toml", 4.0)), ("rk4", rk4)]
    {
        let summary = |interval: Option<f64>| {
            let mut sc = sc.clone();
            let sim = match interval {
                Some(dt) => {
                    sc.case.run.output_interval = dt;
                    Simulation::new(&sc).unwrap().run_to_end(&mut Vec::new(), &mut |_| {})
                }
                None => Simulation::new(&sc).unwrap().run_to_end(&mut NoSamples, &mut |_| {}),
            };
            comparable(sim.unwrap_or_else(|e| panic!("{what}: {e}")).summary)
        };
        let fine = summary(Some(0.002));
        assert_eq!(fine, summary(Some(0.05)), "{what}: 50 ms");
        assert_eq!(fine, summary(None), "{what}: no samples");
    }
}

#[test]
fn sinks_see_the_samples_a_kept_run_stores() {
    let sc = short("lc2.toml", 3.0);
    let kept = simulate::run(&sc, &mut |_| {}).unwrap();
    // Straight to CSV while running = the CSV of the stored samples.
    let mut direct = CsvSink::new(Vec::new()).unwrap();
    let mut thinned = Thinned::new(0.1, Vec::new());
    let mut both = (&mut direct, &mut thinned);
    Simulation::new(&sc).unwrap().run_to_end(&mut both, &mut |_| {}).unwrap();
    let mut stored = Vec::new();
    results::csv_to(&mut stored, &kept.samples).unwrap();
    assert_eq!(direct.finish().unwrap(), stored);
    // Thinned to 0.1 s from 2 ms samples: the samples at 0, 0.1, 0.2, …
    // (the output grid holds every multiple of 0.1 s to rounding).
    let t: Vec<f64> = thinned.inner.iter().map(|s| s.t).collect();
    assert_eq!(t.len(), 31, "{t:?}");
    for (k, t) in t.iter().enumerate() {
        assert!((t - 0.1 * k as f64).abs() < 1e-12, "sample {k} at {t} s");
    }
}

/// A sink that, at the first sample at or after `at` s, tells the main
/// thread and waits until it has cancelled the run.
struct Rendezvous {
    at: f64,
    told: Option<f64>,
    ask: mpsc::Sender<f64>,
    done: mpsc::Receiver<()>,
    after: usize,
}

impl SampleSink for Rendezvous {
    fn sample(&mut self, s: &Sample) -> ControlFlow<()> {
        if self.told.is_some() {
            self.after += 1;
        } else if s.t >= self.at {
            self.told = Some(s.t);
            self.ask.send(s.t).unwrap();
            self.done.recv().unwrap();
        }
        ControlFlow::Continue(())
    }
}

#[test]
fn a_cancel_from_another_thread_stops_within_one_step_with_the_results_so_far() {
    let sc = short("lc2.toml", 12.0);
    let sim = Simulation::new(&sc).unwrap();
    let token = sim.cancel_token();
    let (ask, asked) = mpsc::channel();
    let (done, wait) = mpsc::channel();
    let worker = std::thread::spawn(move || {
        let mut sink = Rendezvous { at: 5.0, told: None, ask, done: wait, after: 0 };
        let mut sim = sim;
        let mut steps_after = 0;
        loop {
            let p = sim.step(&mut sink).unwrap();
            if sink.told.is_some() {
                steps_after += 1;
            }
            if p.is_done() {
                break;
            }
        }
        (sim.finish(), sink.told.unwrap(), sink.after, steps_after)
    });
    let t_told = asked.recv().unwrap();
    token.cancel();
    done.send(()).unwrap();
    let (out, told, after, steps_after) = worker.join().unwrap();
    assert_eq!(told, t_told);
    // The step in which the sample was taken is the last.
    assert_eq!(steps_after, 1, "steps after the cancel");
    let RunStatus::Cancelled { t_s } = out.status else { panic!("not cancelled: {:?}", out.status) };
    // Within the step: the adaptive step of LC-2 is at most 0.1 s.
    assert!(t_s >= told && t_s - told <= 0.1, "stopped at {t_s} s, cancelled at {told} s");
    assert!(after as f64 <= 0.1 / sc.case.run.output_interval + 1.0);
    // The partial summary covers the run up to there: the snatch of LC-2
    // happened before 5 s.
    assert!(out.summary.t_end_s <= t_s && out.summary.t_end_s >= told);
    let full = simulate::run(&sc, &mut |_| {}).unwrap();
    assert!(full.summary.hoist_tension_max_t_s < told);
    assert_eq!(out.summary.hoist_tension_max_N, full.summary.hoist_tension_max_N);
    assert!(out.summary.steps < full.summary.steps);
}

#[test]
fn a_sink_can_stop_the_run() {
    struct Until(f64);
    impl SampleSink for Until {
        fn sample(&mut self, s: &Sample) -> ControlFlow<()> {
            if s.t >= self.0 {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        }
    }
    let sc = short("lc2.toml", 6.0);
    let out = Simulation::new(&sc).unwrap().run_to_end(&mut Until(1.0), &mut |_| {}).unwrap();
    let RunStatus::Cancelled { t_s } = out.status else { panic!("{:?}", out.status) };
    assert!((1.0..1.2).contains(&t_s), "{t_s}");
}

#[test]
fn stepping_by_hand_and_advancing_give_the_run_to_the_end() {
    let sc = short("lc2.toml", 4.0);
    let whole = simulate::run(&sc, &mut |_| {}).unwrap();
    let mut sim = Simulation::new(&sc).unwrap();
    let mut samples = Vec::new();
    for t in [0.5, 1.0, 2.5, 4.0, 10.0] {
        let p = sim.advance_to(t, &mut samples).unwrap();
        assert!(p.t >= t.min(4.0) || p.is_done(), "{p:?}");
    }
    assert_eq!(sim.progress().status, Some(RunStatus::Completed));
    // A step after the end does nothing.
    let n = samples.len();
    sim.step(&mut samples).unwrap();
    assert_eq!(samples.len(), n);
    assert_eq!(samples, whole.samples);
    assert_eq!(comparable(sim.finish().summary), comparable(whole.summary));
}

/// LC-2 with another hoist speed, load mass and vessel heave: the drives
/// and the load are the run's, the crane is shared.
fn variant(k: usize) -> Scenario {
    let mut sc = short("lc2.toml", 5.0);
    if let HoistDrive::Kinematic(p) = &mut sc.case.hoist {
        p.speed *= 1.0 + 0.25 * k as f64;
    }
    sc.case.load.mass *= 1.0 - 0.2 * k as f64;
    sc.case.vessel.series[2][0].amplitude *= 1.0 + 0.1 * k as f64;
    sc
}

#[test]
fn one_shared_crane_on_many_threads_equals_fresh_models() {
    let base = variant(0);
    let crane = Arc::new(Crane::new(&base).unwrap());
    let fresh: Vec<_> = (0..4).map(|k| simulate::run(&variant(k), &mut |_| {}).unwrap()).collect();
    let shared: Vec<_> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..4)
            .map(|k| {
                let crane = Arc::clone(&crane);
                scope.spawn(move || {
                    let mut samples = Vec::new();
                    let out = Simulation::on_crane(crane, &variant(k).case)
                        .unwrap()
                        .run_to_end(&mut samples, &mut |_| {})
                        .unwrap();
                    (samples, out)
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for (k, ((samples, out), fresh)) in shared.into_iter().zip(&fresh).enumerate() {
        assert_eq!(samples, fresh.samples, "variant {k}");
        assert_eq!(comparable(out.summary), comparable(fresh.summary.clone()), "variant {k}");
        assert_eq!(out.log, fresh.log, "variant {k}");
    }
    // The variants differ (the test would not see a shared state otherwise).
    assert_ne!(fresh[0].summary.hoist_tension_max_N, fresh[1].summary.hoist_tension_max_N);
}

#[test]
fn a_shared_crane_runs_from_another_initial_state() {
    // From the state a first run reached at 2 s, a second run on the same
    // crane goes on as the first did (to the accuracy of a restart).
    let sc = short("lc1.toml", 2.0);
    let crane = Arc::new(Crane::new(&sc).unwrap());
    let mut first = Simulation::on_crane(Arc::clone(&crane), &sc.case).unwrap();
    let mut a = Vec::new();
    first.advance_to(1.0, &mut a).unwrap();
    let y = first.state().to_vec();
    let t1 = first.t();
    // Equilibrium state again: a fresh run from the static equilibrium's y0
    // given explicitly equals the run that found it.
    let mut again = Simulation::on_crane(Arc::clone(&crane), &sc.case).unwrap();
    let y0 = again.initial_state().y.clone();
    again.set_initial_state(&y0).unwrap();
    let mut b = Vec::new();
    again.advance_to(1.0, &mut b).unwrap();
    assert_eq!(a, b);
    assert_eq!(again.state(), &y[..]);
    assert_eq!(again.t(), t1);
    // A state of the wrong size is refused with a message.
    let mut bad = Simulation::on_crane(crane, &sc.case).unwrap();
    let e = bad.set_initial_state(&[0.0; 3]).unwrap_err().to_string();
    assert!(e.contains("3 state components"), "{e}");
}

#[test]
fn a_case_that_does_not_fit_the_crane_is_refused() {
    let sc = example("lc2.toml");
    let crane = Arc::new(Crane::new(&sc).unwrap());
    let mut other = sc.case.clone();
    other.shock_absorber = false;
    let e = Simulation::on_crane(Arc::clone(&crane), &other).err().expect("refused").to_string();
    assert!(e.contains("shock absorber"), "{e}");
    let mut other = sc.case.clone();
    other.structure.boom = 3;
    let e = Simulation::on_crane(crane, &other).err().expect("refused").to_string();
    assert!(e.contains("elements"), "{e}");
}

/// A crane's build is the case's choices that shape it, equal (and hashed
/// alike) for cases that differ only in what a run is given, and the one
/// thing `Simulation::on_crane` compares.
#[test]
fn a_crane_build_is_the_cases_structural_choices() {
    use offcrane::description::BoomStart;
    use offcrane::{CraneBuild, HoistKind};
    use std::collections::HashSet;
    let sc = example("lc2.toml");
    let build = CraneBuild::of(&sc.case);
    assert_eq!(Crane::new(&sc).unwrap().build(), build);
    assert_eq!(build.hoist, HoistKind::Kinematic);
    // What a run is given does not change the build.
    let mut given = sc.case.clone();
    given.load.mass *= 0.5;
    given.run.t_end = 1.0;
    given.vessel.series[2][0].amplitude *= 2.0;
    // Each structural choice does.
    let mut locked = sc.case.clone();
    locked.shock_absorber = false;
    let mut flexible = sc.case.clone();
    flexible.structure.boom = 3;
    let mut angle = sc.case.clone();
    angle.boom = BoomStart::Angle(0.9);
    let mut other_angle = sc.case.clone();
    other_angle.boom = BoomStart::Angle(0.9_f64.next_up());
    let mut radius = sc.case.clone();
    radius.boom = BoomStart::Radius(0.9);
    let mut force = sc.case.clone();
    force.hoist = HoistDrive::Force;
    let builds: HashSet<CraneBuild> = [&sc.case, &given, &locked, &flexible, &angle, &other_angle, &radius, &force]
        .iter()
        .map(|c| CraneBuild::of(c))
        .collect();
    assert_eq!(builds.len(), 7, "{builds:?}");
    assert_eq!(CraneBuild::of(&given), build);
    assert_eq!(CraneBuild::of(&force).hoist, HoistKind::Force);
    // A case of another build is refused, naming the first difference.
    let crane = Arc::new(Crane::new(&sc).unwrap());
    assert!(Simulation::on_crane(Arc::clone(&crane), &given).is_ok());
    let e = Simulation::on_crane(Arc::clone(&crane), &angle).err().expect("refused").to_string();
    assert!(e.contains("the boom start"), "{e}");
    let e = Simulation::on_crane(crane, &force).err().expect("refused").to_string();
    assert!(e.contains("the crane was built for a kinematic hoist, the case asks for a force-driven hoist"), "{e}");
}

#[test]
fn a_failed_run_returns_its_error_and_stays_failed() {
    // RK4 with a step far beyond its stability limit on the stiff ropes.
    let mut sc = example("lc1.toml");
    sc.case.run.integrator = offcrane::description::IntegratorChoice::Rk4 { step: 0.1 };
    let mut sim = Simulation::new(&sc).unwrap();
    let mut samples = Vec::new();
    let e = loop {
        match sim.step(&mut samples) {
            Ok(p) => assert!(!p.is_done(), "the run should fail, not end: {p:?}"),
            Err(e) => break e.to_string(),
        }
    };
    assert!(e.contains(" at t = ") && e.contains("psi_rad = "), "{e}");
    let RunStatus::Failed { t_s } = sim.progress().status.expect("over") else { panic!("{:?}", sim.progress()) };
    assert!(t_s > 0.0 && t_s < sc.case.run.t_end);
    // No non-finite sample reached the sink.
    assert!(samples.iter().all(|s| s.first_non_finite().is_none()));
    // Stepping on does nothing.
    let n = samples.len();
    assert!(sim.step(&mut samples).unwrap().is_done());
    assert_eq!(samples.len(), n);
}

/// Steps `sim` to its end, its samples as CSV bytes; with the summary's
/// JSON text (wall-clock time zeroed).
fn continue_to_end(sim: &mut Simulation) -> (Vec<u8>, String) {
    let mut csv = CsvSink::new(Vec::new()).unwrap();
    while !sim.step(&mut csv).unwrap().is_done() {}
    let summary = serde_json::to_string(&comparable(sim.summary())).unwrap();
    (csv.finish().unwrap(), summary)
}

#[test]
fn a_snapshot_restored_continues_the_run_bit_for_bit() {
    // LC-2 on the deck (1 s) and after lift-off (5 s); LC-3's force-driven
    // hoist on a moving base; the flexible crane under the Rosenbrock-W
    // method; the irregular sea of LC-5.
    for (file, t_snap, t_end) in [
        ("lc2.toml", 1.0, 8.0),
        ("lc2.toml", 5.0, 8.0),
        ("lc3.toml", 5.0, 8.0),
        ("lc2-flexible.toml", 5.0, 7.0),
        ("lc5-sea.toml", 5.0, 8.0),
    ] {
        let sc = short(file, t_end);
        let crane = Arc::new(Crane::new(&sc).unwrap());
        let mut sim = Simulation::on_crane(crane.clone(), &sc.case).unwrap();
        sim.advance_to(t_snap, &mut NoSamples).unwrap();
        let snapshot = sim.snapshot();
        assert_eq!(snapshot.t(), sim.t());
        let (csv, summary) = continue_to_end(&mut sim);
        assert!(csv.len() > 1000 && summary.len() > 100, "{file}: the continuation has samples and a summary");

        // Rewound: the same run put back to the snapshot.
        sim.restore(&snapshot).unwrap();
        assert_eq!(sim.t(), snapshot.t());
        let (csv_again, summary_again) = continue_to_end(&mut sim);
        assert!(csv_again == csv, "{file} at {t_snap} s: the rewound run's samples differ");
        assert_eq!(summary_again, summary, "{file} at {t_snap} s: rewound");

        // A fresh run of the same case on the same crane, and on a crane
        // built anew, restored from the snapshot.
        for crane in [crane.clone(), Arc::new(Crane::new(&sc).unwrap())] {
            let mut fresh = Simulation::on_crane(crane, &sc.case).unwrap();
            fresh.restore(&snapshot).unwrap();
            let (csv_fresh, summary_fresh) = continue_to_end(&mut fresh);
            assert!(csv_fresh == csv, "{file} at {t_snap} s: the restored run's samples differ");
            assert_eq!(summary_fresh, summary, "{file} at {t_snap} s: restored");
        }
    }
}

#[test]
fn a_snapshot_restores_only_a_run_of_its_case_and_crane_build() {
    let lc2 = short("lc2.toml", 2.0);
    let mut sim = Simulation::new(&lc2).unwrap();
    sim.advance_to(0.5, &mut NoSamples).unwrap();
    let snapshot = sim.snapshot();
    let mut other = Simulation::new(&short("lc3.toml", 2.0)).unwrap();
    let e = other.restore(&snapshot).unwrap_err().to_string();
    assert!(e.contains("snapshot of case \"LC-2\"") && e.contains("cannot restore a run of case \"LC-3\""), "{e}");
    let mut locked = lc2.clone();
    locked.case.shock_absorber = false;
    let mut other = Simulation::new(&locked).unwrap();
    let e = other.restore(&snapshot).unwrap_err().to_string();
    assert!(e.contains("another build"), "{e}");
    // Refused, the run stands where it stood.
    assert_eq!(other.t(), 0.0);
}
