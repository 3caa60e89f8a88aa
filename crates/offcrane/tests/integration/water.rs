//! The load in water against closed forms: the static hook load of a
//! submerged load, its heave period on the rope with its added mass, its
//! terminal velocity, and energy with drag and damping off
//! (docs/water.md).

use nalgebra::Vector3;
use offcrane::description::{HoistDrive, HydroShape, IntegratorChoice, LoadHydro, LoadStart, Scenario, SpeedProfile};
use offcrane::integrators::{integrate, Dopri5, Settings};
use offcrane::model::CraneModel;
use offcrane::simulate;

use crate::physics::{example, undamped, Energies};

/// The reference crane with the load hanging `below` m under the tip,
/// displaced by `offset`, drives still, fixed base and vessel, and the
/// load's body `shape` with its still water `depth` m above the load
/// point.
fn submerged(shape: HydroShape, below: f64, offset: Vector3<f64>, depth: f64) -> Scenario {
    let mut sc = example("lc1.toml");
    sc.case.load.start = LoadStart::InAir { below_tip: below, offset };
    sc.case.hoist = HoistDrive::Kinematic(SpeedProfile::STILL);
    // The load point at the start, without water.
    let mut model = CraneModel::new(&sc).unwrap();
    let init = model.initial_state().unwrap();
    let z = model.observe(0.0, &init.y).load_position.z;
    sc.case.load.hydro = Some(LoadHydro { water_level: z + depth, ..LoadHydro::of_shape(shape) });
    sc
}

/// Stiff crane, no damping: the load's vertical motion is that of a mass
/// on the hoist rope's falls alone (as in physics.rs's snatch load).
fn rope_alone(sc: &mut Scenario) {
    sc.case.shock_absorber = false;
    undamped(sc);
    sc.crane.luffing_rope.ea *= 1e4;
}

const SPHERE: HydroShape = HydroShape::Sphere { diameter: 2.0 };

/// Submerged and at rest: the four falls carry the weight in water,
/// S = (m − ρV)·g/4, and nothing accelerates.
#[test]
fn a_submerged_load_hangs_by_its_weight_in_water() {
    let sc = submerged(SPHERE, 20.0, Vector3::zeros(), 10.0);
    let hydro = sc.case.load.hydro.unwrap();
    let mut model = CraneModel::new(&sc).unwrap();
    let init = model.initial_state().unwrap();
    let e = *model.observe(0.0, &init.y);
    let (m, g) = (sc.case.load.mass, sc.crane.gravity);
    let wet = (m - hydro.density * hydro.volume()) * g;
    assert!((4.0 * e.hoist.tension - wet).abs() < 1e-6 * wet, "{} vs {wet}", 4.0 * e.hoist.tension);
    assert!((e.hydro.buoyancy - hydro.density * hydro.volume() * g).abs() < 1e-9 * wet);
    assert_eq!(e.hydro.immersion, 2.0);
    let mut dy = vec![0.0; init.y.len()];
    offcrane::integrators::OdeSystem::rhs(&mut model, 0.0, &init.y, &mut dy);
    assert!(dy.iter().all(|v| v.abs() < 1e-8), "{dy:?}");
    // The time series' columns: submerged, the water's force its buoyancy.
    let row = simulate::sample(&mut model, 0.0, &init.y);
    assert_eq!(row.immersion, 2.0);
    assert!((row.water_force - hydro.density * hydro.volume() * g).abs() < 1e-6 * wet, "{}", row.water_force);
}

/// The period of the load's bounce on the rope: the water adds A₃₃ to
/// the mass on the spring k = falls²·EA/L_u, T = 2π√((m + A₃₃)/k);
/// buoyancy shifts the equilibrium, not the period. Drag off.
#[test]
fn a_submerged_load_bounces_with_its_added_mass() {
    let mut periods = Vec::new();
    for in_water in [false, true] {
        // Down 5 mm: each fall stretches 2 cm more, 12 kN of the 34 kN it
        // carries in water, so the rope stays taut and the bounce linear.
        let mut sc = submerged(SPHERE, 20.0, Vector3::new(0.0, 0.0, -0.005), 10.0);
        rope_alone(&mut sc);
        if let Some(h) = sc.case.load.hydro.as_mut() {
            h.drag_coefficient = 0.0;
            h.horizontal_drag_coefficient = 0.0;
        }
        if !in_water {
            sc.case.load.hydro = None;
        }
        sc.case.run.t_end = 6.0;
        sc.case.run.output_interval = 0.0005;
        sc.case.run.integrator = IntegratorChoice::Adaptive { rtol: 1e-10, atol: 1e-12 };
        let mut model = CraneModel::new(&sc).unwrap();
        let _ = model.initial_state().unwrap();
        let (lu, _) = model.unstretched_lengths();
        let k = 16.0 * sc.crane.hoist_rope.ea / lu;
        let added = sc.case.load.hydro.map_or(0.0, |h| h.added_mass());
        let expected = 2.0 * std::f64::consts::PI * ((sc.case.load.mass + added) / k).sqrt();
        let out = simulate::run(&sc, &mut |_| {}).unwrap();
        // Upward crossings of the mean height, by linear interpolation.
        let z: Vec<(f64, f64)> = out.samples.iter().map(|s| (s.t, s.load[2])).collect();
        let mean = z.iter().map(|p| p.1).sum::<f64>() / z.len() as f64;
        let ups: Vec<f64> = z
            .windows(2)
            .filter(|w| w[0].1 < mean && w[1].1 >= mean)
            .map(|w| w[0].0 + (w[1].0 - w[0].0) * (mean - w[0].1) / (w[1].1 - w[0].1))
            .collect();
        assert!(ups.len() >= 5, "{ups:?}");
        let period = (ups[ups.len() - 1] - ups[0]) / (ups.len() - 1) as f64;
        // The crane's compliance beside the rope's (boom, luffing rope 10⁴
        // times stiffer) and the mean's sampling: 0.3 % bounds them.
        assert!((period - expected).abs() < 3e-3 * expected, "in water {in_water}: {period} s vs {expected} s");
        periods.push(period);
    }
    let sphere = LoadHydro::of_shape(SPHERE);
    let ratio = ((18_000.0 + sphere.added_mass()) / 18_000.0f64).sqrt();
    assert!((periods[1] / periods[0] - ratio).abs() < 1e-3 * ratio, "{periods:?}, √((m + A)/m) = {ratio}");
}

/// Paid out faster than it can sink, the rope goes slack and the load
/// falls free in the water to its terminal velocity, where drag carries
/// its weight in water: v_t = √(2(m − ρV)g/(ρ C_D A_p)).
#[test]
fn a_free_falling_load_reaches_its_terminal_velocity() {
    let shape = HydroShape::Box { length: 3.0, width: 3.0, height: 2.0 };
    let mut sc = submerged(shape, 20.0, Vector3::zeros(), 5.0);
    let hydro = sc.case.load.hydro.as_mut().unwrap();
    hydro.displaced_volume = Some(4.0);
    hydro.drag_coefficient = 2.5;
    let hydro = *hydro;
    // From 0.1 s, at once: the equilibrium at t = 0 sees the drive's speed
    // there, and the rope's damping force drops by 400 kN at the start.
    sc.case.hoist = HoistDrive::Kinematic(SpeedProfile { speed: -8.0, ramp: 0.0, start: 0.1, stop: None });
    sc.case.run.t_end = 8.0;
    sc.case.run.integrator = IntegratorChoice::Adaptive { rtol: 1e-9, atol: 1e-11 };
    let out = simulate::run(&sc, &mut |_| {}).unwrap();
    let last = out.samples.last().unwrap();
    assert_eq!(last.hoist_tension, 0.0, "the rope is slack");
    let g = sc.crane.gravity;
    let wet = (sc.case.load.mass - hydro.density * 4.0) * g;
    let v_t = (2.0 * wet / (hydro.density * hydro.drag_coefficient * 9.0)).sqrt();
    let v = last.load_vz;
    // Approach to v_t goes as tanh: after 8 s (about 20 of its time
    // constants v_t/g') it is within 10⁻⁹.
    assert!((v + v_t).abs() < 1e-6 * v_t, "{v} m/s vs −{v_t} m/s");
}

/// Submerged, with drag and every damping off, the swinging and bouncing
/// load keeps its energy: the added mass's kinetic energy and the
/// buoyancy's potential included.
#[test]
fn energy_is_conserved_in_still_water_without_drag() {
    let offset = Vector3::new(0.6, 0.4, 0.05);
    let mut sc = submerged(SPHERE, 20.0, offset, 10.0);
    undamped(&mut sc);
    let h = sc.case.load.hydro.as_mut().unwrap();
    h.drag_coefficient = 0.0;
    h.horizontal_drag_coefficient = 0.0;
    let mut model = CraneModel::new(&sc).unwrap();
    let init = model.initial_state().unwrap();
    let e0 = model.energy(0.0, &init.y).total();
    let mut obs = Energies(vec![]);
    integrate(&mut model, &mut Dopri5::new(1e-10, 1e-12), &init.y, &Settings::new(0.0, 6.0, 0.01), &mut obs).unwrap();
    let drift = obs.0.iter().map(|e| (e - e0).abs()).fold(0.0, f64::max);
    // What the offset put in: the swing's potential, about m g ℓ θ²/2.
    let put_in = 18_000.0 * 9.81 * (0.6f64.powi(2) + 0.4f64.powi(2)) / (2.0 * 20.0);
    assert!(drift < 1e-6 * put_in, "drift {drift:.3e} J of {put_in:.3e} J");
}

/// The crane tip's motion for the simplified method on a floating base: a
/// base that only pitches, 1 rad per m of wave, moves the tip vertically
/// by its lever x from the RAO origin, so the tip's significant amplitude
/// is x times the waves' 2σ; one that only heaves, the waves' own; a fixed
/// base, none.
#[test]
fn the_crane_tips_motion_comes_from_the_bases_raos() {
    use offcrane::excitation::{Rao, RaoTable};
    use offcrane::studies::wave_zone::crane_tip;
    let mut sc = example("lc5-sea.toml");
    assert_eq!(crane_tip(&sc).unwrap(), Default::default(), "a fixed platform");
    let sea = sc.case.sea.as_ref().unwrap();
    let waves = sea.state.waves(sc.crane.gravity);
    let sigma = waves.iter().map(|w| 0.5 * w.amplitude * w.amplitude).sum::<f64>().sqrt();
    let sigma_a = waves.iter().map(|w| 0.5 * w.amplitude * w.amplitude * w.omega.powi(4)).sum::<f64>().sqrt();
    let omegas = vec![0.05, 5.0];
    let headings: Vec<f64> = (0..12).map(|k| k as f64 * std::f64::consts::TAU / 12.0).collect();
    let table = |k: usize| {
        let mut one = [Rao::ZERO; 6];
        one[k] = Rao::UNIT;
        RaoTable::new(omegas.clone(), headings.clone(), vec![one; 2 * 12]).unwrap()
    };
    let origin = Vector3::new(-5.0, 0.0, -10.0);
    let vessel = sea.vessel.clone();
    let psi = sc.crane.start_angle(sc.case.boom).unwrap();
    let x = sc.crane.tip_in_slewing_frame(psi).x - origin.x;
    for (k, lever) in [(2usize, 1.0), (4, x)] {
        sc.case.sea.as_mut().unwrap().base =
            Some(offcrane::description::VesselRaos { table: table(k), origin, ..vessel.clone() });
        let tip = crane_tip(&sc).unwrap();
        assert!((tip.motion_m - 2.0 * lever * sigma).abs() < 1e-9 * tip.motion_m, "{k}: {tip:?}");
        assert!((tip.acceleration_m_s2 - 2.0 * lever * sigma_a).abs() < 1e-9 * tip.acceleration_m_s2);
    }
}

/// Lowered at 0.5 m/s from about 4 m above the water, the box's bottom
/// enters it when the hook has paid out that gap, and is submerged 2 m
/// (its height) later: at 0.25 + gap/0.5 s and 0.25 + (gap + 2)/0.5 s (the
/// ramp of 0.5 s costs a quarter second); the rope's stretch, which the
/// buoyancy eases by millimetres (40 kN on the falls' 10⁷ N/m), shifts
/// them by less than 0.02 s.
#[test]
fn a_lowered_load_enters_the_water_when_the_hook_gets_there() {
    let shape = HydroShape::Box { length: 3.0, width: 3.0, height: 2.0 };
    let mut sc = submerged(shape, 20.0, Vector3::zeros(), -5.0);
    sc.case.load.hydro.as_mut().unwrap().displaced_volume = Some(4.0);
    sc.case.hoist = HoistDrive::Kinematic(SpeedProfile { speed: -0.5, ramp: 0.5, start: 0.0, stop: None });
    sc.case.run.t_end = 14.0;
    // The rope alone: the shock absorber's soft spring and the luffing
    // rope's would let the buoyancy lift the hook by centimetres.
    rope_alone(&mut sc);
    // The bottom's height above the water at the start, locked.
    let mut model = CraneModel::new(&sc).unwrap();
    let init = model.initial_state().unwrap();
    let gap = model.observe(0.0, &init.y).load_position.z - 1.0 - sc.case.load.hydro.unwrap().water_level;
    assert!((gap - 4.0).abs() < 0.1, "{gap}");
    let out = simulate::run(&sc, &mut |_| {}).unwrap();
    let s = &out.summary;
    let entry = s.water_entry_t_s.expect("it enters the water");
    let under = s.submerged_t_s.expect("it is submerged");
    assert!((entry - (0.25 + gap / 0.5)).abs() < 0.02, "{entry}");
    assert!((under - (0.25 + (gap + 2.0) / 0.5)).abs() < 0.02, "{under}");
    // Newton along z for every row in the water: m·a_z = F_falls,z − m g +
    // F_water, a_z from the rows' vertical velocity (central differences
    // of 2 ms, the bounce's 0.3 s period resolved), the falls vertical
    // within 0.2 %.
    let m = sc.case.load.mass;
    let g = sc.crane.gravity;
    let rows = &out.samples;
    // Not across the corners of A₃₃(h) (0, δ, H), where the entry force
    // steps and a difference would average the step.
    let body = offcrane::model::forces::hydro::HydroBody::new(&sc.case.load.hydro.unwrap(), g);
    let corners = [0.0, body.slam_depth(), body.height()];
    let across = |a: f64, b: f64| corners.iter().any(|&c| (a - c) * (b - c) <= 0.0);
    let mut checked = 0;
    for w in rows.windows(3).filter(|w| w[1].immersion > 0.0 && !across(w[0].immersion, w[2].immersion)) {
        let a = (w[2].load_vz - w[0].load_vz) / (w[2].t - w[0].t);
        let residual = m * a - (w[1].hook_load - m * g + w[1].water_force);
        assert!(residual.abs() < 5e-3 * m * g, "t = {}: {residual} N", w[1].t);
        checked += 1;
    }
    assert!(checked > 1000, "{checked}");
    // The water carries part of its weight once in: the hook load falls
    // towards (m − ρV)·g.
    let last = out.samples.last().unwrap();
    let wet = (sc.case.load.mass - 1025.0 * 4.0) * sc.crane.gravity;
    assert!((last.hook_load - wet).abs() < 0.05 * wet, "{} vs {wet}", last.hook_load);
}

/// The same lowering onto a seabed 3 m below still water: the bottom
/// lands when the hook has paid out the gap and 3 m more, at
/// 0.25 + (gap + 3)/0.5 s (within the 0.02 s of the rope's stretch, as
/// above), at about the hoist's 0.5 m/s (the bounce that the water's entry
/// starts, its speed a few cm/s, rides on it), and the run ends there;
/// without the payout reaching it the seabed changes nothing. A seabed
/// above the load's bottom at the start is refused.
#[test]
fn a_lowered_load_lands_on_the_seabed_and_the_run_ends() {
    let shape = HydroShape::Box { length: 3.0, width: 3.0, height: 2.0 };
    let mut sc = submerged(shape, 20.0, Vector3::zeros(), -5.0);
    sc.case.load.hydro.as_mut().unwrap().displaced_volume = Some(4.0);
    sc.case.hoist = HoistDrive::Kinematic(SpeedProfile { speed: -0.5, ramp: 0.5, start: 0.0, stop: None });
    sc.case.run.t_end = 30.0;
    rope_alone(&mut sc);
    let mut model = CraneModel::new(&sc).unwrap();
    let init = model.initial_state().unwrap();
    let level = sc.case.load.hydro.unwrap().water_level;
    let gap = model.observe(0.0, &init.y).load_position.z - 1.0 - level;
    sc.case.load.hydro.as_mut().unwrap().water_depth = Some(3.0);
    let out = simulate::run(&sc, &mut |_| {}).unwrap();
    let s = &out.summary;
    let landing = s.seabed_landing.expect("it reaches the seabed");
    let expected = 0.25 + (gap + 3.0) / 0.5;
    assert!((landing.t_s - expected).abs() < 0.02, "{} vs {expected}", landing.t_s);
    assert!((landing.relative_speed_m_s - 0.5).abs() < 0.05, "{}", landing.relative_speed_m_s);
    assert!((s.t_end_s - landing.t_s).abs() < 1e-9, "the run ends at the landing: {}", s.t_end_s);
    let bottom = out.samples.last().unwrap().load[2] - 1.0;
    assert!((bottom - (level - 3.0)).abs() < 1e-3, "{bottom}");
    // A seabed deeper than the payout: no landing, the whole run.
    sc.case.load.hydro.as_mut().unwrap().water_depth = Some(50.0);
    let s = simulate::run(&sc, &mut |_| {}).unwrap().summary;
    assert_eq!((s.seabed_landing, s.t_end_s), (None, 30.0));
    // Still water 6 m above the bottom and the seabed a millimetre below
    // it: the load starts in the ground, refused naming the key.
    let h = sc.case.load.hydro.unwrap();
    sc.case.load.hydro = Some(LoadHydro { water_level: h.water_level + 10.0, water_depth: Some(1e-3), ..h });
    let e = CraneModel::new(&sc).unwrap().initial_state().unwrap_err().to_string();
    assert!(e.contains("below the seabed (load.hydro.water_depth_m)"), "{e}");
}

/// A bad `[load.hydro]` is refused with one line naming the file, the key
/// and the rule.
#[test]
fn a_bad_body_in_water_is_refused_by_key_and_rule() {
    use offcrane::scenario::{load_crane, parse_case};
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    let crane = load_crane(&root.join("reference-crane.toml")).unwrap();
    let lc2 = std::fs::read_to_string(root.join("lc2.toml")).unwrap();
    for (table, expect) in [
        ("shape = \"box\"\nlength_m = 2.0\nwidth_m = 2.0\nheight_m = 2.0", "load.hydro.water_level_m: is needed without a [sea]"),
        (
            "shape = \"box\"\nlength_m = 2.0\nwidth_m = 2.0\nheight_m = 2.0\nwater_level_m = -21\ndisplaced_volume_m3 = 9.0",
            "load.hydro.displaced_volume_m3: must be positive and at most the box's volume, 8 m³",
        ),
        ("shape = \"sphere\"\ndiameter_m = 2.0\nheight_m = 1.0\nwater_level_m = -21", "load.hydro.height_m: not allowed"),
        ("shape = \"box\"\nlength_m = 2.0\nwidth_m = 2.0\nwater_level_m = -21", "load.hydro.height_m: missing required key"),
        ("shape = \"sphere\"\ndiameter_m = 2.0\nwater_level_m = -21\ndrag_coefficient = 60", "load.hydro.drag_coefficient"),
        ("shape = \"sphere\"\ndiameter_m = 2.0\nwater_level_m = -21\nwater_density_kg_m3 = 1.2", "load.hydro.water_density_kg_m3"),
    ] {
        let text = format!("{lc2}\n[load.hydro]\n{table}\n");
        let e = parse_case(&text, std::path::Path::new("examples/lc2.toml"), crane.clone()).unwrap_err().to_string();
        assert!(e.starts_with("examples/lc2.toml: line ") && e.contains(expect) && e.lines().count() == 1, "{e}");
    }
}

/// The deck's area (`vessel.deck_area_m`): lowered through the deck's
/// height beside the deck, the load does not land; over it, it lands as
/// on the unbounded deck, once.
#[test]
fn a_load_lands_on_the_deck_only_over_its_area() {
    let mut sc = example("lc1.toml");
    sc.case.load.start = LoadStart::InAir { below_tip: 20.0, offset: Vector3::zeros() };
    sc.case.hoist = HoistDrive::Kinematic(SpeedProfile { speed: -2.0, ramp: 0.5, start: 0.0, stop: None });
    sc.case.run.t_end = 30.0;
    let mut model = CraneModel::new(&sc).unwrap();
    let init = model.initial_state().unwrap();
    let e = *model.observe(0.0, &init.y);
    assert!(e.height_above_deck > 5.0 && e.height_above_deck < 50.0, "{}", e.height_above_deck);
    // The load's place over the deck, in {D} (the vessel fixed, unrotated).
    let local = e.load_position - sc.case.vessel.rest_position;
    let around = |dx: f64| Some([local.x + dx - 2.0, local.y - 2.0, local.x + dx + 2.0, local.y + 2.0]);
    for (area, landings) in [(None, 1), (around(0.0), 1), (around(10.0), 0)] {
        sc.case.deck_area = area;
        let s = simulate::run(&sc, &mut |_| {}).unwrap().summary;
        assert_eq!(s.landings.len(), landings, "{area:?}: {:?}", s.landings);
    }
}
