//! The description's defaults, so that a scenario can be built in code
//! without TOML: the reference crane of `docs/reference-crane.md`
//! ([`CraneDescription::default`], `examples/reference-crane.toml`), its
//! load case LC-2 ([`LoadCase::default`], `examples/lc2.toml`) and LC-5's
//! sea state ([`SeaState::default`], `examples/lc5-sea.toml`): change the
//! fields a study needs and keep the rest. The values a case file may leave
//! out (gravity, the safe stroke, the two-block distance, the slack, the
//! resting point, the tolerances, the output interval, the sea state's
//! component count and frequency band) are the associated constants the
//! reader fills in too, so that a file and `Default` agree; tests read
//! each shipped file and compare it with its `Default`, field by field.

use std::f64::consts::PI;

use nalgebra::Vector3;

use super::*;

impl Default for CraneDescription {
    /// The reference crane: a 40 m lattice boom on a 14 m pedestal, luffed
    /// by an A-frame, with the shock absorber's sheave on the boom
    /// (`examples/reference-crane.toml`; every number and its source in
    /// `docs/reference-crane.md`). SI units throughout.
    fn default() -> Self {
        CraneDescription {
            name: "Reference 40 m lattice-boom pedestal crane".into(),
            gravity: CraneDescription::DEFAULT_GRAVITY,
            pedestal: Pedestal {
                height: 14.0,
                mass: 42_000.0,
                radius: 1.5,
                bending_stiffness: 8.9e10,
                torsional_stiffness: 6.9e10,
            },
            king: KingFrame {
                mass: 60_000.0,
                centre_of_mass: Vector3::new(-2.5, 0.0, 3.0),
                inertia: Vector3::new(4.0e5, 6.0e5, 6.0e5),
            },
            a_frame: AFrame {
                foot: Vector3::new(-1.0, 0.0, 0.0),
                height: 16.0,
                mass: 10_000.0,
                radius_of_gyration: 0.5,
                bending_stiffness: 5.0e10,
            },
            boom: Boom {
                foot_pin: Vector3::new(2.0, 0.0, 2.5),
                length: 40.0,
                mass: 22_000.0,
                radius_of_gyration: 0.8,
                bending_stiffness_luffing: 3.0e10,
                bending_stiffness_slewing: 2.0e10,
                torsional_stiffness: 4.0e9,
            },
            structural_damping_time: 0.002,
            shock_absorber: ShockAbsorber {
                sheave_mass: 800.0,
                rest_position: Vector3::new(6.0, 0.0, 1.2),
                characteristic: Characteristic::from(CharacteristicParameters {
                    s1: 97_500.0,
                    s2: 136_500.0,
                    delta1: 0.02,
                    delta2: 0.52,
                    a: 1.1,
                }),
                damping: 2.0e4,
                max_stroke: 0.65,
                stop_stiffness: 1.0e9,
                safe_stroke: ShockAbsorber::DEFAULT_SAFE_STROKE,
            },
            hoist_rope: HoistRope {
                ea: 6.0e7,
                damping_time: 0.005,
                drum: Vector3::new(-3.5, 0.0, 1.5),
                drum_radius: 0.5,
                guide_sheave: Vector3::new(0.0, 0.0, 1.2),
                tip_sheave: Vector3::new(40.0, 0.0, 0.0),
                falls: 4,
                two_block_distance: HoistRope::DEFAULT_TWO_BLOCK_DISTANCE,
                mass_per_length: 4.7,
            },
            luffing_rope: LuffingRope {
                ea: 6.0e7,
                damping_time: 0.005,
                drum: Vector3::new(-3.5, 0.0, 3.0),
                bridle: Vector3::new(39.0, 0.0, 1.0),
                falls: 8,
                reference_angle: 60f64.to_radians(),
            },
            hoist_winch: WinchMotor {
                drum_inertia: 2500.0,
                stall_torque: 33_100.0,
                rated_speed: 2.9,
                no_load_speed: 3.7,
            },
            capacity: Some(Capacity {
                swl_radius: vec![
                    8.0, 9.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 22.0, 24.0, 26.0, 28.0, 30.0, 32.0, 34.0, 36.0, 38.0,
                    40.0,
                ],
                swl: vec![
                    73_300.0, 73_300.0, 66_000.0, 55_000.0, 47_100.0, 41_200.0, 36_600.0, 33_000.0, 30_000.0, 27_500.0,
                    25_300.0, 23_500.0, 22_000.0, 20_600.0, 19_400.0, 18_300.0, 17_300.0, 16_500.0,
                ],
                hoist_rope: Some(RopeRating { minimum_breaking_load: 9.0e5, safety_factor: 5.0 }),
                slew_bearing_tilting_moment: Some(1.2e7),
                foot_pin_force: Some(2.3e6),
            }),
        }
    }
}

impl Default for LoadCase {
    /// LC-2, the paper's second case: a fixed base, the supply vessel
    /// resting at (22, 0, −20) m and heaving 0.75 m over 6 s, the kinematic
    /// hoist lifting 18 t off its deck at 0.4 m/s (0.5 s ramp) from 1 m of
    /// slack, the shock absorber working, the rigid crane, 12 s by
    /// Dormand–Prince at the default tolerances (`examples/lc2.toml`).
    fn default() -> Self {
        let mut vessel = RigidMotion::at_rest(Vector3::new(22.0, 0.0, -20.0));
        vessel.series[2] = vec![Harmonic { amplitude: 0.75, omega: 2.0 * PI / 6.0, phase: 0.0 }];
        LoadCase {
            name: "LC-2".into(),
            description: "Fixed base, vessel heave 0.75 m / 6 s, kinematic hoist 0.4 m/s, load on deck".into(),
            base: RigidMotion::at_rest(Vector3::zeros()),
            vessel,
            vessel_under_tip: false,
            deck_area: None,
            sea: None,
            load: Load {
                mass: 18_000.0,
                resting_point: Load::DEFAULT_RESTING_POINT,
                start: LoadStart::OnDeck { slack: LoadStart::DEFAULT_SLACK },
                hydro: None,
            },
            hoist: HoistDrive::Kinematic(SpeedProfile { speed: 0.4, ramp: 0.5, start: 0.0, stop: None }),
            heave_compensation: None,
            rope_nodes: 0,
            two_block: TwoBlockAction::default(),
            slew: SpeedProfile::STILL,
            luffing: SpeedProfile::STILL,
            shock_absorber: true,
            structure: Discretization::RIGID,
            boom: BoomStart::Reference,
            run: RunSettings {
                t_end: 12.0,
                integrator: IntegratorChoice::ADAPTIVE,
                output_interval: RunSettings::DEFAULT_OUTPUT_INTERVAL,
                formulation: Formulation::default(),
            },
        }
    }
}

impl Default for SeaState {
    /// LC-5's sea: JONSWAP with Hs = 2.5 m, Tp = 8 s and γ = 3.3, waves
    /// travelling towards 150° (from 30° off the starboard bow), long-crested,
    /// [`SeaState::DEFAULT_COMPONENTS`] components of equal energy between
    /// [`SeaState::DEFAULT_OMEGA_MIN_FACTOR`]·ωp and
    /// [`SeaState::DEFAULT_OMEGA_MAX_FACTOR`]·ωp (ωp = 2π/Tp), seed 1
    /// (`examples/lc5-sea.toml`; the reader narrows the band to a vessel's
    /// RAO table where the table is narrower).
    fn default() -> Self {
        let tp = 8.0;
        let wp = std::f64::consts::TAU / tp;
        SeaState {
            spectrum: SpectrumKind::Jonswap,
            hs: 2.5,
            tp,
            gamma: 3.3,
            heading: 150f64.to_radians(),
            components: SeaState::DEFAULT_COMPONENTS,
            omega_min: SeaState::DEFAULT_OMEGA_MIN_FACTOR * wp,
            omega_max: SeaState::DEFAULT_OMEGA_MAX_FACTOR * wp,
            omega_given: [false, false],
            discretisation: crate::excitation::Discretisation::EqualEnergy,
            seed: 1,
            spreading: None,
            record: None,
        }
    }
}

impl Default for Scenario {
    /// LC-2 on the reference crane ([`LoadCase::default`],
    /// [`CraneDescription::default`]): `examples/lc2.toml` as read.
    fn default() -> Self {
        Scenario { crane: CraneDescription::default(), case: LoadCase::default() }
    }
}
