//! Writing a description back as scenario files: the description mapped
//! onto the raw file structs of [`super::raw`], every default written out,
//! in the files' units.
//!
//! Reading what is written gives the same description, bit for bit: TOML
//! floats are written as the shortest decimal that reads back to the same
//! f64, and where the file's unit differs from the description's (degrees,
//! a period for a circular frequency) the value written is one whose
//! conversion by the reader ([`super::convert`]) gives the description's
//! value exactly — for a description read from a file there always is one.
//! A value set in code that no file value converts to exactly (an angle in
//! radians that is not the image of any f64 in degrees) is written as the
//! nearest, and reads back within a rounding error.

use nalgebra::Vector3;

use super::convert::{amplitude_deg_to_rad, deg_to_rad, period_to_omega};
use super::diagnostics::PERIOD;
use super::raw::*;
use crate::description::{
    BoomStart, CompensationMode, CraneDescription, Formulation, Harmonic, HeaveCompensation, HoistDrive, HydroShape,
    IntegratorChoice, LoadCase, LoadHydro, LoadStart, RaoFormat, RigidMotion, Scenario, SeaState, SpectrumKind,
    SpeedProfile, TwoBlockAction, VesselRaos,
};
use crate::excitation::{Discretisation, HeadingConvention, PhaseConvention};

/// The number written for `target`, a value the reader computes as
/// `to_description(written)`: the shortest in decimal of the f64s near
/// `guess` that `to_description` maps onto `target` bit for bit, or `guess`
/// if none does.
fn preimage(target: f64, guess: f64, to_description: impl Fn(f64) -> f64) -> f64 {
    if !guess.is_finite() {
        return guess;
    }
    let mut candidates = vec![guess];
    let (mut below, mut above) = (guess, guess);
    for _ in 0..8 {
        below = below.next_down();
        above = above.next_up();
        candidates.extend([below, above]);
    }
    let mut best: Option<(usize, f64)> = None;
    for v in candidates {
        if to_description(v).to_bits() == target.to_bits() {
            let len = v.to_string().len();
            if best.is_none_or(|(l, _)| len < l) {
                best = Some((len, v));
            }
        }
    }
    best.map_or(guess, |(_, v)| v)
}

/// Degrees for an angle or rate of `reference_angle_deg` or `rate_deg_s`.
fn degrees(rad: f64) -> f64 {
    preimage(rad, rad.to_degrees(), deg_to_rad)
}

fn arr(v: &Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}

pub(super) fn raw_crane(c: &CraneDescription) -> RawCrane {
    let (p, k, a, b) = (&c.pedestal, &c.king, &c.a_frame, &c.boom);
    let (sa, h, l, w) = (&c.shock_absorber, &c.hoist_rope, &c.luffing_rope, &c.hoist_winch);
    let ch = sa.characteristic.parameters();
    RawCrane {
        name: c.name.clone(),
        gravity_m_s2: Some(c.gravity),
        structural_damping_time_s: c.structural_damping_time,
        pedestal: RawPedestal {
            height_m: p.height,
            mass_kg: p.mass,
            radius_m: p.radius,
            bending_stiffness: p.bending_stiffness,
            torsional_stiffness: p.torsional_stiffness,
        },
        king: RawKing { mass_kg: k.mass, centre_of_mass_m: arr(&k.centre_of_mass), inertia_kg_m2: arr(&k.inertia) },
        a_frame: RawAFrame {
            foot_m: arr(&a.foot),
            height_m: a.height,
            mass_kg: a.mass,
            radius_of_gyration_m: a.radius_of_gyration,
            bending_stiffness: a.bending_stiffness,
        },
        boom: RawBoom {
            foot_pin_m: arr(&b.foot_pin),
            length_m: b.length,
            mass_kg: b.mass,
            radius_of_gyration_m: b.radius_of_gyration,
            bending_stiffness_luffing: b.bending_stiffness_luffing,
            bending_stiffness_slewing: b.bending_stiffness_slewing,
            torsional_stiffness: b.torsional_stiffness,
        },
        shock_absorber: RawShockAbsorber {
            sheave_mass_kg: sa.sheave_mass,
            rest_position_m: arr(&sa.rest_position),
            s1: ch.s1,
            s2: ch.s2,
            delta1_m: ch.delta1,
            delta2_m: ch.delta2,
            a: ch.a,
            damping: sa.damping,
            max_stroke_m: sa.max_stroke,
            stop_stiffness: sa.stop_stiffness,
            safe_stroke_m: Some(sa.safe_stroke),
        },
        hoist_rope: RawHoistRope {
            ea: h.ea,
            damping_time_s: h.damping_time,
            drum_m: arr(&h.drum),
            drum_radius_m: h.drum_radius,
            guide_sheave_m: arr(&h.guide_sheave),
            tip_sheave_m: arr(&h.tip_sheave),
            falls: h.falls,
            two_block_distance_m: Some(h.two_block_distance),
            mass_per_length_kg_m: (h.mass_per_length != 0.0).then_some(h.mass_per_length),
        },
        luffing_rope: RawLuffingRope {
            ea: l.ea,
            damping_time_s: l.damping_time,
            drum_m: arr(&l.drum),
            bridle_m: arr(&l.bridle),
            falls: l.falls,
            reference_angle_deg: degrees(l.reference_angle),
        },
        hoist_winch: RawWinch {
            drum_inertia_kg_m2: w.drum_inertia,
            stall_torque: w.stall_torque,
            rated_speed_rad_s: w.rated_speed,
            no_load_speed_rad_s: w.no_load_speed,
        },
        capacity: c.capacity.as_ref().map(|cap| RawCapacity {
            swl_radius_m: cap.swl_radius.clone(),
            swl_kg: cap.swl.clone(),
            hoist_rope_mbl: cap.hoist_rope.map(|r| r.minimum_breaking_load),
            hoist_rope_safety_factor: cap.hoist_rope.map(|r| r.safety_factor),
            slew_bearing_tilting_moment: cap.slew_bearing_tilting_moment,
            foot_pin_force: cap.foot_pin_force,
        }),
    }
}

/// `(period_s, omega_rad_s)` of a term: the period if one within its bound
/// converts to ω exactly and is written shorter than ω, else ω itself.
fn frequency(omega: f64) -> (Option<f64>, Option<f64>) {
    let period = preimage(omega, period_to_omega(omega), period_to_omega);
    let exact = period_to_omega(period).to_bits() == omega.to_bits();
    if exact && PERIOD.contains(period) && period.to_string().len() <= omega.to_string().len() {
        (Some(period), None)
    } else {
        (None, Some(omega))
    }
}

fn linear_term(h: &Harmonic) -> RawLinearTerm {
    let (period_s, omega_rad_s) = frequency(h.omega);
    RawLinearTerm { amplitude_m: h.amplitude, period_s, omega_rad_s, phase_rad: Some(h.phase) }
}

fn angular_term(h: &Harmonic) -> RawAngularTerm {
    let (period_s, omega_rad_s) = frequency(h.omega);
    let amplitude_deg = preimage(h.amplitude, h.amplitude.to_degrees(), amplitude_deg_to_rad);
    RawAngularTerm { amplitude_deg, period_s, omega_rad_s, phase_rad: Some(h.phase) }
}

fn raw_raos(r: &VesselRaos) -> RawRaos {
    let (format, phase, heading, ulen_m) = match r.format {
        RaoFormat::Csv { phase, heading } => (
            RaoFormatName::Csv,
            Some(match phase {
                PhaseConvention::Lead => PhaseName::Lead,
                PhaseConvention::Lag => PhaseName::Lag,
            }),
            Some(match heading {
                HeadingConvention::GoingTo => HeadingName::GoingTo,
                HeadingConvention::ComingFrom => HeadingName::ComingFrom,
            }),
            None,
        ),
        RaoFormat::Wamit { ulen } => (RaoFormatName::Wamit, None, None, Some(ulen)),
    };
    RawRaos { file: r.file.clone(), format: Some(format), phase, heading, ulen_m, origin_m: Some(arr(&r.origin)) }
}

fn raw_sea(s: &SeaState) -> RawSea {
    // A band the file gave is written back; a default band is left for the
    // reader to find again from the case's Tp (SeaState::omega_given).
    let range = (s.omega_given[0].then_some(s.omega_min), s.omega_given[1].then_some(s.omega_max));
    if let Some(r) = &s.record {
        // The record gives the sea; its Hs, Tp and components follow from it.
        return RawSea {
            record: Some(r.file.clone()),
            record_start_s: Some(r.start),
            record_point_m: Some(r.point),
            spectrum: None,
            hs_m: None,
            tp_s: None,
            tz_s: None,
            gamma: None,
            heading_deg: degrees(s.heading),
            components: None,
            omega_min_rad_s: range.0,
            omega_max_rad_s: range.1,
            discretisation: None,
            seed: None,
            spreading_s: None,
        };
    }
    let (spectrum, gamma) = match s.spectrum {
        SpectrumKind::Jonswap => (SpectrumName::Jonswap, Some(s.gamma)),
        SpectrumKind::PiersonMoskowitz => (SpectrumName::PiersonMoskowitz, None),
    };
    RawSea {
        record: None,
        record_start_s: None,
        record_point_m: None,
        spectrum: Some(spectrum),
        hs_m: Some(s.hs),
        tp_s: Some(s.tp),
        tz_s: None,
        gamma,
        heading_deg: degrees(s.heading),
        components: Some(i64::try_from(s.components).unwrap_or(i64::MAX)),
        omega_min_rad_s: range.0,
        omega_max_rad_s: range.1,
        discretisation: Some(match s.discretisation {
            Discretisation::EqualEnergy => DiscretisationName::EqualEnergy,
            Discretisation::EqualWidth => DiscretisationName::EqualWidth,
        }),
        seed: Some(i64::try_from(s.seed).unwrap_or(i64::MAX)),
        spreading_s: s.spreading,
    }
}

fn raw_motion(m: &RigidMotion, raos: Option<&VesselRaos>) -> RawMotion {
    let linear = |i: usize| m.series[i].iter().map(linear_term).collect();
    let angular = |i: usize| m.series[i].iter().map(angular_term).collect();
    RawMotion {
        rest_position_m: Some(arr(&m.rest_position)),
        rest_height_m: None,
        velocity_m_s: Some(arr(&m.velocity)),
        surge: linear(0),
        sway: linear(1),
        heave: linear(2),
        roll: angular(3),
        pitch: angular(4),
        yaw: angular(5),
        raos: raos.map(raw_raos),
        deck_area_m: None,
    }
}

/// `(speed as written, ramp, start, stop)` of a drive profile.
type Profile = (f64, Option<f64>, Option<f64>, Option<f64>);

fn profile(p: &SpeedProfile, speed: f64) -> Profile {
    (speed, Some(p.ramp), Some(p.start), p.stop)
}

/// The case as a case file whose crane is `crane`.
pub(super) fn raw_case(c: &LoadCase, crane: RawCraneRef) -> RawCase {
    let run = &c.run;
    let (integrator, rtol, atol, step_s) = match run.integrator {
        IntegratorChoice::Adaptive { rtol, atol } => (IntegratorKind::Adaptive, Some(rtol), Some(atol), None),
        IntegratorChoice::Stiff { rtol, atol } => (IntegratorKind::Stiff, Some(rtol), Some(atol), None),
        IntegratorChoice::Rk4 { step } => (IntegratorKind::Rk4, None, None, Some(step)),
    };
    let formulation = match run.formulation {
        Formulation::Recursive => FormulationKind::Recursive,
        Formulation::Trace => FormulationKind::Trace,
    };
    let count = |n: usize| Some(i64::try_from(n).unwrap_or(i64::MAX));
    let load = &c.load;
    let (start, slack_m, below_tip_m, offset_m) = match load.start {
        LoadStart::InAir { below_tip, offset } => (StartKind::InAir, None, Some(below_tip), Some(arr(&offset))),
        LoadStart::OnDeck { slack } => (StartKind::OnDeck, Some(slack), None, None),
        LoadStart::FixedToDeck { slack } => (StartKind::FixedToDeck, Some(slack), None, None),
    };
    let two_block = Some(match c.two_block {
        TwoBlockAction::StopHoist => TwoBlockKind::StopHoist,
        TwoBlockAction::EndRun => TwoBlockKind::EndRun,
    });
    let hoist = match &c.hoist {
        HoistDrive::Kinematic(p) => {
            let (speed, ramp_s, start_s, stop_s) = profile(p, p.speed);
            RawHoist {
                drive: DriveKind::Kinematic,
                hook_speed_m_s: Some(speed),
                ramp_s,
                start_s,
                stop_s,
                two_block,
                rope_nodes: (c.rope_nodes != 0).then(|| count(c.rope_nodes)).flatten(),
                compensation: c.heave_compensation.as_ref().map(raw_compensation),
            }
        }
        HoistDrive::Force => RawHoist {
            drive: DriveKind::Force,
            hook_speed_m_s: None,
            ramp_s: None,
            start_s: None,
            stop_s: None,
            two_block,
            rope_nodes: (c.rope_nodes != 0).then(|| count(c.rope_nodes)).flatten(),
            compensation: c.heave_compensation.as_ref().map(raw_compensation),
        },
    };
    let (rate_deg_s, ramp_s, start_s, stop_s) = profile(&c.slew, degrees(c.slew.speed));
    let slew = RawSlew { rate_deg_s, ramp_s, start_s, stop_s };
    let (rope_speed_m_s, ramp_s, start_s, stop_s) = profile(&c.luffing, c.luffing.speed);
    let luffing = RawLuffing { rope_speed_m_s, ramp_s, start_s, stop_s };
    RawCase {
        name: c.name.clone(),
        description: Some(c.description.clone()),
        shock_absorber: Some(c.shock_absorber),
        structure: Some(RawStructure {
            pedestal_elements: count(c.structure.pedestal),
            a_frame_elements: count(c.structure.a_frame),
            boom_elements: count(c.structure.boom),
        }),
        boom: match c.boom {
            BoomStart::Reference => None,
            BoomStart::Angle(psi) => Some(RawBoomStart { angle_deg: Some(degrees(psi)), radius_m: None }),
            BoomStart::Radius(r) => Some(RawBoomStart { angle_deg: None, radius_m: Some(r) }),
        },
        run: RawRun {
            t_end_s: run.t_end,
            integrator: Some(integrator),
            rtol,
            atol,
            step_s,
            output_interval_s: Some(run.output_interval),
            formulation: Some(formulation),
        },
        base: Some(raw_motion(&c.base, c.sea.as_ref().and_then(|s| s.base.as_ref()))),
        vessel: {
            let mut v = raw_motion(&c.vessel, c.sea.as_ref().map(|s| &s.vessel));
            // A deck placed under the tip sheave: its height alone, so that
            // the reader places it again at the boom's (new) radius.
            if c.vessel_under_tip {
                v.rest_height_m = Some(c.vessel.rest_position.z);
                v.rest_position_m = None;
            }
            v.deck_area_m = c.deck_area;
            v
        },
        sea: c.sea.as_ref().map(|s| raw_sea(&s.state)),
        load: RawLoad {
            mass_kg: load.mass,
            resting_point_m: Some(arr(&load.resting_point)),
            start,
            slack_m,
            below_tip_m,
            offset_m,
            hydro: load.hydro.as_ref().map(raw_hydro),
        },
        hoist,
        slew: Some(slew),
        luffing: Some(luffing),
        crane,
    }
}

/// TOML text of a raw file struct.
fn to_text<T: serde::Serialize>(raw: &T) -> String {
    // The raw structs hold only strings, numbers, booleans, arrays and
    // tables, with every table after the plain keys of its parent: toml
    // writes them all.
    toml::to_string(raw).expect("a scenario file struct is always representable in TOML")
}

/// The scenario as one case file with its crane inline: the case's keys,
/// then the crane file's keys under `[crane]` (`[crane.pedestal]`, …).
/// Every default is written out. [`super::parse_scenario`] (or
/// [`super::load_scenario`], or `offcrane run`) reads it back to `scenario`
/// exactly, wherever the text is saved.
pub fn to_toml(scenario: &Scenario) -> String {
    to_text(&raw_case(&scenario.case, RawCraneRef::Inline(Box::new(raw_crane(&scenario.crane)))))
}

/// The crane as a crane file, every default written out; [`super::parse_crane`]
/// reads it back to `crane` exactly.
pub fn crane_to_toml(crane: &CraneDescription) -> String {
    to_text(&raw_crane(crane))
}

/// The load case as a case file naming its crane file `crane_path` (written
/// as given: relative to the folder the case file will be in, or
/// absolute), every default written out.
pub fn case_to_toml(case: &LoadCase, crane_path: &str) -> String {
    to_text(&raw_case(case, RawCraneRef::File(crane_path.to_string())))
}

/// The `[sea]` table the writer writes for `state` (a band of
/// frequencies the reader derives from Tp is left out, as in
/// [`to_toml`]).
pub fn sea_table(state: &SeaState) -> toml::Table {
    toml::Table::try_from(raw_sea(state)).expect("a sea table is always representable in TOML")
}

/// `[load.hydro]` with every default filled in.
fn raw_compensation(c: &HeaveCompensation) -> RawCompensation {
    let (mode, crest_height_m) = match c.mode {
        CompensationMode::BoomTip => (CompensationKind::BoomTip, None),
        CompensationMode::DeckFollowing { crest_height } => (CompensationKind::DeckFollowing, Some(crest_height)),
    };
    RawCompensation {
        mode,
        start_s: Some(c.start),
        delay_s: Some(c.delay),
        max_speed_m_s: c.max_speed,
        max_acceleration_m_s2: c.max_acceleration,
        max_power_w: c.max_power,
        bandwidth_hz: Some(c.bandwidth),
        crest_height_m,
    }
}

fn raw_hydro(h: &LoadHydro) -> RawHydro {
    let (shape, length_m, width_m, height_m, diameter_m) = match h.shape {
        HydroShape::Box { length, width, height } => (ShapeKind::Box, Some(length), Some(width), Some(height), None),
        HydroShape::Cylinder { diameter, height } => (ShapeKind::Cylinder, None, None, Some(height), Some(diameter)),
        HydroShape::Sphere { diameter } => (ShapeKind::Sphere, None, None, None, Some(diameter)),
    };
    RawHydro {
        shape,
        length_m,
        width_m,
        height_m,
        diameter_m,
        displaced_volume_m3: h.displaced_volume,
        added_mass_coefficient: Some(h.added_mass_coefficient),
        horizontal_added_mass_coefficient: Some(h.horizontal_added_mass_coefficient),
        drag_coefficient: Some(h.drag_coefficient),
        horizontal_drag_coefficient: Some(h.horizontal_drag_coefficient),
        slamming_coefficient: Some(h.slamming_coefficient),
        water_density_kg_m3: Some(h.density),
        water_level_m: Some(h.water_level),
        water_depth_m: h.water_depth,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn degrees_come_back_exactly() {
        for deg in [60.0, 1.5, 0.8, 2.0, -90.0, 45.0, 1e-3, 33.3, 0.1] {
            let rad = deg_to_rad(deg);
            let back = degrees(rad);
            assert_eq!(deg_to_rad(back).to_bits(), rad.to_bits(), "{deg}");
            assert_eq!(back, deg, "the shortest preimage of {deg}° is {deg} itself");
        }
        for deg in [1.5, 0.8, -45.0, 12.345] {
            let rad = amplitude_deg_to_rad(deg);
            assert_eq!(preimage(rad, rad.to_degrees(), amplitude_deg_to_rad), deg);
        }
    }

    #[test]
    fn periods_come_back_exactly_or_omega_is_written() {
        for period in [6.0, 7.0, 8.0, 9.0, 10.0, 0.1, 1e4, 6.5] {
            let omega = period_to_omega(period);
            assert_eq!(frequency(omega), (Some(period), None), "{period}");
        }
        assert_eq!(frequency(0.9), (None, Some(0.9)));
        // Out of the period bound: ω as it is.
        assert_eq!(frequency(1e3), (None, Some(1e3)));
    }
}
