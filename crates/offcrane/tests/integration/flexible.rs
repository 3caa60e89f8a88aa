//! The flexible crane (rigid finite elements): two formulations of the
//! same equations, reactions against statics, and beam theory.

use std::path::Path;

use nalgebra::Vector3;
use offcrane::description::{Discretization, Formulation, HoistDrive, LoadStart, Scenario, SpeedProfile};
use offcrane::integrators::OdeSystem;
use offcrane::model::CraneModel;
use offcrane::scenario::load_scenario;

fn example(name: &str) -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples").join(name);
    load_scenario(&path).unwrap_or_else(|e| panic!("{e}")).scenario
}

struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }
}

#[test]
fn recursive_and_trace_formulations_agree_on_random_states() {
    // LC-3: heaving, rolling, pitching base, slewing crane, force-driven
    // hoist; flexible pedestal, A-frame and boom; shock absorber working.
    let mut sc = example("lc3.toml");
    sc.case.structure = Discretization { pedestal: 4, a_frame: 3, boom: 7 };
    sc.case.slew = SpeedProfile { speed: 0.05, ramp: 1.0, start: 0.0, stop: None };
    sc.case.load.start = LoadStart::InAir { below_tip: 20.0, offset: Vector3::zeros() };
    let mut recursive = CraneModel::new(&sc).unwrap();
    // The same crane in a run of the trace formulation (chosen by the case).
    let mut trace_case = sc.case.clone();
    trace_case.run.formulation = Formulation::Trace;
    let mut trace = CraneModel::for_case(recursive.crane().clone(), &trace_case).unwrap();
    let lay = recursive.layout();
    assert_eq!(lay.tree, 12 + 3 + 1 + 21 + 1);
    let (lu, _) = recursive.unstretched_lengths();
    assert!(lu.is_infinite(), "hoist rope not yet paid out");
    recursive.set_hoist_unstretched(70.0);
    trace.set_hoist_unstretched(70.0);
    let mut rng = Lcg(42);
    let n = lay.n;
    for trial in 0..20 {
        let mut y = vec![0.0; 2 * n];
        for k in 0..lay.tree {
            y[k] = 0.02 * rng.next();
            y[n + k] = 0.5 * rng.next();
        }
        y[lay.psi] = 1.0 + 0.2 * rng.next();
        if let Some(u) = lay.stroke {
            y[u] = 0.3 + 0.2 * rng.next();
        }
        // The hook near the tip, so that the rope is taut in most trials.
        let tip = recursive.observe(0.0, &y).tip;
        for j in 0..3 {
            y[lay.load + j] = tip[j] - if j == 2 { 16.0 } else { 0.0 } + 0.5 * rng.next();
            y[n + lay.load + j] = rng.next();
        }
        if let Some(d) = lay.drum {
            y[d] = rng.next();
            y[n + d] = 2.0 * rng.next();
        }
        let t = 5.0 + 10.0 * rng.next();
        let mut a = vec![0.0; 2 * n];
        let mut b = vec![0.0; 2 * n];
        recursive.rhs(t, &y, &mut a);
        trace.rhs(t, &y, &mut b);
        let scale = b.iter().fold(1.0f64, |m, v| m.max(v.abs()));
        for i in 0..2 * n {
            assert!(
                (a[i] - b[i]).abs() < 1e-9 * scale,
                "trial {trial}, component {i}: recursive {} vs trace {}",
                a[i],
                b[i]
            );
        }
    }
}

fn at_rest(structure: Discretization) -> (Scenario, CraneModel, Vec<f64>) {
    let mut sc = example("lc1.toml");
    sc.case.structure = structure;
    sc.case.load.start = LoadStart::InAir { below_tip: 25.0, offset: Vector3::zeros() };
    sc.case.hoist = HoistDrive::Kinematic(SpeedProfile::STILL);
    let mut model = CraneModel::new(&sc).unwrap();
    let y = model.initial_state().unwrap().y;
    (sc, model, y)
}

#[test]
fn slew_bearing_carries_the_weight_above_it_and_its_moment() {
    for structure in [Discretization::RIGID, Discretization { pedestal: 4, a_frame: 3, boom: 7 }] {
        let (sc, mut model, y) = at_rest(structure);
        let lay = model.layout();
        let c = &sc.crane;
        let g = c.gravity;
        let r = model.reactions(0.0, &y);
        let e = *model.observe(0.0, &y);
        // Masses above the bearing and where they are, in {2} (base fixed,
        // slew 0, so {2} is {0} shifted up by the pedestal height).
        let bearing = Vector3::new(0.0, 0.0, c.pedestal.height);
        let total = c.king.mass + c.a_frame.mass + c.boom.mass + c.shock_absorber.sheave_mass + sc.case.load.mass;
        // The reaction is given in {2}, which tilts with the pedestal top of
        // the flexible crane by θ = M·L/EI ≈ 8e-4 rad: compare the magnitude,
        // and bound the horizontal part by W·2e-3 (exactly 0 when rigid).
        let w = total * g;
        assert!((r.slew_force.norm() - w).abs() < 1e-6 * w, "{structure:?}: {} vs {w}", r.slew_force.norm());
        let tilt = if structure.is_rigid() { 1e-9 } else { 2e-3 };
        assert!(r.slew_force.x.hypot(r.slew_force.y) < tilt * w, "{structure:?}: {:?}", r.slew_force);
        // Moment about the bearing: Σ r × (m g ẑ), with each part's centre of mass
        // from its geometry. Flexible members sag by millimetres, far below the
        // tolerance's metre-scale lever arms × 1e-3.
        let psi = y[lay.psi];
        let x4 = Vector3::new(psi.cos(), 0.0, psi.sin());
        let z4 = Vector3::new(-psi.sin(), 0.0, psi.cos());
        let pin = c.boom.foot_pin;
        let boom_c = pin + x4 * (0.5 * c.boom.length);
        let stroke = lay.stroke.map_or(0.0, |u| y[u]);
        let sa = c.shock_absorber.rest_position;
        let sheave = pin + x4 * (sa.x - stroke) + z4 * sa.z;
        let parts = [
            (c.king.mass, c.king.centre_of_mass),
            (c.a_frame.mass, c.a_frame.foot + Vector3::new(0.0, 0.0, 0.5 * c.a_frame.height)),
            (c.boom.mass, boom_c),
            (c.shock_absorber.sheave_mass, sheave),
            (sc.case.load.mass, e.load_position - bearing),
        ];
        let mut moment = Vector3::zeros();
        for (m, at) in parts {
            moment += at.cross(&Vector3::new(0.0, 0.0, m * g));
        }
        let tol = 2e-3 * moment.norm();
        assert!((r.slew_moment - moment).norm() < tol, "{structure:?}: {:?} vs {:?}", r.slew_moment, moment);
    }
}

fn peaks(sc: &Scenario) -> (f64, f64) {
    let s = offcrane::simulate::run(sc, &mut |_| {}).unwrap_or_else(|e| panic!("{e}")).summary;
    (s.hoist_tension_max_N, s.luffing_tension_max_N)
}

#[test]
fn very_stiff_sections_reproduce_the_rigid_crane() {
    // EI and GJ × 10⁴: the elements' deflections fall 10⁴-fold (the
    // flexible LC-2 differs from the rigid one by ~4 % in the hoist peak),
    // so the peaks should agree to ~4e-6 plus the integrators' 1e-5.
    let rigid = example("lc2.toml");
    let mut stiff = example("lc2-flexible.toml");
    for ei in [
        &mut stiff.crane.pedestal.bending_stiffness,
        &mut stiff.crane.pedestal.torsional_stiffness,
        &mut stiff.crane.a_frame.bending_stiffness,
        &mut stiff.crane.boom.bending_stiffness_luffing,
        &mut stiff.crane.boom.bending_stiffness_slewing,
        &mut stiff.crane.boom.torsional_stiffness,
    ] {
        *ei *= 1e4;
    }
    stiff.case.run.t_end = 5.0;
    let mut rigid_short = rigid.clone();
    rigid_short.case.run.t_end = 5.0;
    rigid_short.case.run.integrator = offcrane::description::IntegratorChoice::Adaptive { rtol: 1e-10, atol: 1e-12 };
    stiff.case.run.integrator = offcrane::description::IntegratorChoice::Stiff { rtol: 1e-6, atol: 1e-10 };
    let (hr, lr) = peaks(&rigid_short);
    let (hs, ls) = peaks(&stiff);
    assert!((hs - hr).abs() < 2e-4 * hr, "hoist: stiff sections {hs}, rigid {hr}");
    assert!((ls - lr).abs() < 2e-4 * lr, "luffing: stiff sections {ls}, rigid {lr}");
}

#[test]
fn stiff_and_explicit_integrators_agree_on_the_flexible_crane() {
    let mut sc = example("lc2-flexible.toml");
    sc.case.run.t_end = 4.0; // the peaks come at 2.6–2.7 s
    let (hs, ls) = peaks(&sc);
    sc.case.run.integrator = offcrane::description::IntegratorChoice::Adaptive { rtol: 1e-8, atol: 1e-10 };
    let (he, le) = peaks(&sc);
    // The shipped tolerance (1e-4) within 0.1 % of a tight explicit run.
    assert!((hs - he).abs() < 1e-3 * he, "hoist: stiff {hs}, explicit {he}");
    assert!((ls - le).abs() < 1e-3 * le, "luffing: stiff {ls}, explicit {le}");
}

#[test]
fn lowest_mode_is_the_sideways_pendulum() {
    // The hook swinging across the boom plane hangs from a tip that cannot
    // move sideways in the rigid crane: a pendulum of length ℓ = |tip − hook|.
    let (sc, mut model, y) = at_rest(Discretization::RIGID);
    let e = *model.observe(0.0, &y);
    let length = (e.tip - e.load_position).norm();
    let expected = (sc.crane.gravity / length).sqrt() / (2.0 * std::f64::consts::PI);
    let lin = model.linearize(&y);
    let modes = offcrane::modes::natural_modes(&lin.m, &lin.c, &lin.k).unwrap();
    let ly = lin.names.iter().position(|n| n == "load_y_m").unwrap();
    let sideways = modes.iter().max_by(|a, b| a.shape[ly].abs().total_cmp(&b.shape[ly].abs())).unwrap();
    assert!((sideways.frequency_hz - expected).abs() < 1e-5 * expected, "{} vs {expected}", sideways.frequency_hz);
    assert!(sideways.damping_ratio.abs() < 1e-6, "a sideways swing does not stretch the damped rope");
}

#[test]
fn structure_formulation_and_stiff_keys_are_read_and_checked() {
    use offcrane::description::{Formulation, IntegratorChoice};
    use offcrane::scenario::{load_crane, parse_case};
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    let crane = load_crane(&dir.join("reference-crane.toml")).unwrap();
    let text = std::fs::read_to_string(dir.join("lc2-flexible.toml")).unwrap();
    let file = dir.join("lc2-flexible.toml");
    let sc = parse_case(&text, &file, crane.clone()).unwrap().scenario;
    assert_eq!(sc.case.structure, Discretization { pedestal: 4, a_frame: 3, boom: 7 });
    assert!(matches!(sc.case.run.integrator, IntegratorChoice::Stiff { rtol, .. } if rtol == 1e-4));
    assert_eq!(sc.case.run.formulation, Formulation::Recursive);
    // Without an integrator key a flexible crane gets the stiff one at its default tolerance.
    let plain = text.replace("integrator = \"stiff\"\n", "").replace("rtol = 1e-4\n", "");
    assert!(!plain.lines().any(|l| l.starts_with("integrator")));
    let run = parse_case(&plain, &file, crane.clone()).unwrap().scenario.case.run;
    assert!(matches!(run.integrator, IntegratorChoice::Stiff { rtol, .. } if rtol == 1e-4), "{run:?}");
    let trace = text.replace("integrator = \"stiff\"", "integrator = \"stiff\"\nformulation = \"trace\"");
    assert_eq!(parse_case(&trace, &file, crane.clone()).unwrap().scenario.case.run.formulation, Formulation::Trace);
    for (from, to, key) in [
        ("boom_elements = 7", "boom_elements = -1", "structure.boom_elements"),
        ("boom_elements = 7", "boom_elements = 1000", "structure.boom_elements"),
        ("boom_elements = 7", "boom_segments = 7", "boom_segments"),
        ("integrator = \"stiff\"", "integrator = \"stiff\"\nstep_s = 0.001", "run.step_s"),
        ("integrator = \"stiff\"", "integrator = \"stiff\"\nformulation = \"fast\"", "formulation"),
    ] {
        let bad = text.replace(from, to);
        let err = parse_case(&bad, &file, crane.clone()).unwrap_err().to_string();
        assert!(err.contains(key) && err.contains("lc2-flexible.toml"), "{err}");
    }
}

/// Issue 24, point 2: the reactions at a step's end from the integrator's
/// own q̈ there (`reactions_with`: the articulated-body algorithm's terms
/// f = Iᴬa + pᴬ of its last right-hand side, no further pass) and at a
/// sample (`reactions`, the same route) are those of the full computation
/// (the accelerations and a Newton–Euler pass with them, the oracle), to
/// rounding, on moving states of the rigid and the flexible crane, by both
/// formulations, with the load in the air and swinging.
#[test]
fn reactions_from_the_integrators_accelerations_equal_the_full_computation() {
    // A rigid pedestal makes the slewing part's motion prescribed (its
    // reaction from its own balance and its children's), a flexible one not.
    for structure in [
        Discretization::RIGID,
        Discretization { pedestal: 0, a_frame: 3, boom: 7 },
        Discretization { pedestal: 4, a_frame: 3, boom: 7 },
    ] {
        for formulation in [Formulation::Recursive, Formulation::Trace] {
            let (mut sc, _, _) = at_rest(structure);
            sc.case.run.formulation = formulation;
            let mut model = CraneModel::new(&sc).unwrap();
            let mut y = model.initial_state().unwrap().y;
            let n = y.len() / 2;
            // A moving state: every rate nonzero, the coordinates moved.
            let mut seed = 0x2545_f491_4f6c_dd1du64;
            for (i, v) in y.iter_mut().enumerate() {
                seed ^= seed << 13;
                seed ^= seed >> 7;
                seed ^= seed << 17;
                let u = (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
                *v += if i < n { 1e-3 } else { 1e-2 } * u;
            }
            let mut f = vec![0.0; 2 * n];
            for t in [0.0, 0.37] {
                model.rhs(t, &y, &mut f);
                let fast = model.reactions_with(t, &y, &f[n..]);
                let sampled = model.reactions(t, &y);
                let oracle = model.reactions_by_inverse_dynamics(t, &y);
                let scale = oracle.slew_force.norm() + oracle.slew_moment.norm() / 10.0;
                assert_eq!(fast, sampled, "{structure:?} {formulation:?} t = {t}");
                for (a, b) in [
                    (fast.slew_force, oracle.slew_force),
                    (fast.slew_moment / 10.0, oracle.slew_moment / 10.0),
                    (fast.pin_force, oracle.pin_force),
                    (fast.pin_moment / 10.0, oracle.pin_moment / 10.0),
                ] {
                    assert!((a - b).norm() <= 1e-9 * scale, "{structure:?} {formulation:?} t = {t}: {a:?} vs {b:?}");
                }
            }
        }
    }
}
