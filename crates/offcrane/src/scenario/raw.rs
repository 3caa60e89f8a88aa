//! The scenario files as they are written: structs that mirror the TOML
//! keys exactly (units of the keys, degrees where a key says `_deg`),
//! refuse unknown keys when read, and leave out absent optional keys when
//! written. [`super::convert`] checks them and turns them into the
//! description; [`super::write`] makes them from a description.

use serde::de::{self, MapAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// Serde for the keys that hold a fixed number of numbers (points and
/// vectors `[x, y, z]`, `sea.record_point_m = [x, y]`): exactly that many,
/// each a number (an integer is taken as its float). serde's own arrays
/// take the first N elements of a longer TOML array and drop the rest
/// unread; here a longer or shorter array is refused, naming the key (the
/// error's span is the array's), e.g. `must be 3 numbers [x, y, z], got 7
/// elements`.
mod numbers {
    use std::fmt;

    use serde::de::{self, IgnoredAny, SeqAccess, Visitor};
    use serde::Deserializer;

    /// `3 numbers [x, y, z]`: what a key of `n` numbers holds (4: a
    /// rectangle's corners, `vessel.deck_area_m`).
    fn shape(n: usize) -> String {
        let axes = ["x", "y", "z"];
        match axes.get(..n) {
            Some(a) => format!("{n} numbers [{}]", a.join(", ")),
            None if n == 4 => "4 numbers [x_min, y_min, x_max, y_max]".to_string(),
            None => format!("{n} numbers"),
        }
    }

    /// One element: a number.
    struct Number;

    impl Visitor<'_> for Number {
        type Value = f64;

        fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            f.write_str("a number")
        }

        fn visit_f64<E: de::Error>(self, v: f64) -> Result<f64, E> {
            Ok(v)
        }

        fn visit_i64<E: de::Error>(self, v: i64) -> Result<f64, E> {
            Ok(v as f64)
        }

        fn visit_u64<E: de::Error>(self, v: u64) -> Result<f64, E> {
            Ok(v as f64)
        }
    }

    impl<'de> de::Deserialize<'de> for NumberElement {
        fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
            d.deserialize_f64(Number).map(NumberElement)
        }
    }

    struct NumberElement(f64);

    /// The array of exactly `N` numbers.
    struct Exact<const N: usize>;

    impl<'de, const N: usize> Visitor<'de> for Exact<N> {
        type Value = [f64; N];

        fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            f.write_str(&shape(N))
        }

        fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<[f64; N], A::Error> {
            let mut out = [0.0; N];
            let mut count = 0;
            while count < N {
                match seq.next_element::<NumberElement>()? {
                    Some(NumberElement(v)) => out[count] = v,
                    None => break,
                }
                count += 1;
            }
            // The rest, of whatever type, only counted.
            while count >= N && seq.next_element::<IgnoredAny>()?.is_some() {
                count += 1;
            }
            if count != N {
                let s = if count == 1 { "" } else { "s" };
                return Err(de::Error::custom(format!("must be {}, got {count} element{s}", shape(N))));
            }
            Ok(out)
        }
    }

    /// A required key of `N` numbers.
    pub(super) fn exact<'de, D: Deserializer<'de>, const N: usize>(d: D) -> Result<[f64; N], D::Error> {
        d.deserialize_seq(Exact::<N>)
    }

    /// An optional key of `N` numbers (called only when the key is given).
    pub(super) fn optional<'de, D: Deserializer<'de>, const N: usize>(d: D) -> Result<Option<[f64; N]>, D::Error> {
        exact(d).map(Some)
    }
}

// ---------------------------------------------------------------------------
// Crane file
// ---------------------------------------------------------------------------

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawCrane {
    pub(super) name: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) gravity_m_s2: Option<f64>,
    pub(super) structural_damping_time_s: f64,
    pub(super) pedestal: RawPedestal,
    pub(super) king: RawKing,
    pub(super) a_frame: RawAFrame,
    pub(super) boom: RawBoom,
    pub(super) shock_absorber: RawShockAbsorber,
    pub(super) hoist_rope: RawHoistRope,
    pub(super) luffing_rope: RawLuffingRope,
    pub(super) hoist_winch: RawWinch,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) capacity: Option<RawCapacity>,
}

/// The crane of a case file: the path of its crane file (`crane =
/// "reference-crane.toml"`), or the crane file's keys in a table of the case
/// file (`[crane]`, `[crane.pedestal]`, …; what `offcrane check --resolved`
/// writes).
pub(super) enum RawCraneRef {
    File(String),
    Inline(Box<RawCrane>),
}

impl<'de> Deserialize<'de> for RawCraneRef {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct CraneVisitor;
        impl<'de> Visitor<'de> for CraneVisitor {
            type Value = RawCraneRef;

            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a string (the path of the crane file) or a table (the crane inline)")
            }

            fn visit_str<E: de::Error>(self, v: &str) -> Result<RawCraneRef, E> {
                Ok(RawCraneRef::File(v.to_string()))
            }

            fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<RawCraneRef, A::Error> {
                RawCrane::deserialize(de::value::MapAccessDeserializer::new(map))
                    .map(|c| RawCraneRef::Inline(Box::new(c)))
            }
        }
        d.deserialize_any(CraneVisitor)
    }
}

impl Serialize for RawCraneRef {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            RawCraneRef::File(path) => path.serialize(s),
            RawCraneRef::Inline(crane) => crane.serialize(s),
        }
    }
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawPedestal {
    pub(super) height_m: f64,
    pub(super) mass_kg: f64,
    pub(super) radius_m: f64,
    #[serde(rename = "bending_stiffness_N_m2")]
    pub(super) bending_stiffness: f64,
    #[serde(rename = "torsional_stiffness_N_m2")]
    pub(super) torsional_stiffness: f64,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawKing {
    pub(super) mass_kg: f64,
    #[serde(deserialize_with = "numbers::exact")]
    pub(super) centre_of_mass_m: [f64; 3],
    #[serde(deserialize_with = "numbers::exact")]
    pub(super) inertia_kg_m2: [f64; 3],
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawAFrame {
    #[serde(deserialize_with = "numbers::exact")]
    pub(super) foot_m: [f64; 3],
    pub(super) height_m: f64,
    pub(super) mass_kg: f64,
    pub(super) radius_of_gyration_m: f64,
    #[serde(rename = "bending_stiffness_N_m2")]
    pub(super) bending_stiffness: f64,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawBoom {
    #[serde(deserialize_with = "numbers::exact")]
    pub(super) foot_pin_m: [f64; 3],
    pub(super) length_m: f64,
    pub(super) mass_kg: f64,
    pub(super) radius_of_gyration_m: f64,
    #[serde(rename = "bending_stiffness_luffing_N_m2")]
    pub(super) bending_stiffness_luffing: f64,
    #[serde(rename = "bending_stiffness_slewing_N_m2")]
    pub(super) bending_stiffness_slewing: f64,
    #[serde(rename = "torsional_stiffness_N_m2")]
    pub(super) torsional_stiffness: f64,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawShockAbsorber {
    pub(super) sheave_mass_kg: f64,
    #[serde(deserialize_with = "numbers::exact")]
    pub(super) rest_position_m: [f64; 3],
    #[serde(rename = "s1_N")]
    pub(super) s1: f64,
    #[serde(rename = "s2_N")]
    pub(super) s2: f64,
    pub(super) delta1_m: f64,
    pub(super) delta2_m: f64,
    pub(super) a: f64,
    #[serde(rename = "damping_N_s_m")]
    pub(super) damping: f64,
    pub(super) max_stroke_m: f64,
    #[serde(rename = "stop_stiffness_N_m")]
    pub(super) stop_stiffness: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) safe_stroke_m: Option<f64>,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawHoistRope {
    #[serde(rename = "ea_N")]
    pub(super) ea: f64,
    pub(super) damping_time_s: f64,
    #[serde(deserialize_with = "numbers::exact")]
    pub(super) drum_m: [f64; 3],
    pub(super) drum_radius_m: f64,
    #[serde(deserialize_with = "numbers::exact")]
    pub(super) guide_sheave_m: [f64; 3],
    #[serde(deserialize_with = "numbers::exact")]
    pub(super) tip_sheave_m: [f64; 3],
    pub(super) falls: u32,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) two_block_distance_m: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) mass_per_length_kg_m: Option<f64>,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawLuffingRope {
    #[serde(rename = "ea_N")]
    pub(super) ea: f64,
    pub(super) damping_time_s: f64,
    #[serde(deserialize_with = "numbers::exact")]
    pub(super) drum_m: [f64; 3],
    #[serde(deserialize_with = "numbers::exact")]
    pub(super) bridle_m: [f64; 3],
    pub(super) falls: u32,
    pub(super) reference_angle_deg: f64,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawWinch {
    pub(super) drum_inertia_kg_m2: f64,
    #[serde(rename = "stall_torque_N_m")]
    pub(super) stall_torque: f64,
    pub(super) rated_speed_rad_s: f64,
    pub(super) no_load_speed_rad_s: f64,
}

/// `[capacity]` of a crane file: the rating.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawCapacity {
    pub(super) swl_radius_m: Vec<f64>,
    pub(super) swl_kg: Vec<f64>,
    #[serde(rename = "hoist_rope_mbl_N", skip_serializing_if = "Option::is_none")]
    pub(super) hoist_rope_mbl: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) hoist_rope_safety_factor: Option<f64>,
    #[serde(rename = "slew_bearing_tilting_moment_N_m", skip_serializing_if = "Option::is_none")]
    pub(super) slew_bearing_tilting_moment: Option<f64>,
    #[serde(rename = "foot_pin_force_N", skip_serializing_if = "Option::is_none")]
    pub(super) foot_pin_force: Option<f64>,
}

// ---------------------------------------------------------------------------
// Case file
// ---------------------------------------------------------------------------

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawCase {
    pub(super) name: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) description: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) shock_absorber: Option<bool>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) structure: Option<RawStructure>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) boom: Option<RawBoomStart>,
    pub(super) run: RawRun,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) base: Option<RawMotion>,
    pub(super) vessel: RawMotion,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) sea: Option<RawSea>,
    pub(super) load: RawLoad,
    pub(super) hoist: RawHoist,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) slew: Option<RawSlew>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) luffing: Option<RawLuffing>,
    /// Last, so that a case written with its crane inline shows the case
    /// first.
    pub(super) crane: RawCraneRef,
}

/// `[boom]` of a case file: where the boom stands at the start.
#[derive(Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(super) struct RawBoomStart {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) angle_deg: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) radius_m: Option<f64>,
}

#[derive(Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(super) struct RawStructure {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) pedestal_elements: Option<i64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) a_frame_elements: Option<i64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) boom_elements: Option<i64>,
}

#[derive(Serialize, Deserialize, Clone, Copy, PartialEq)]
#[serde(rename_all = "lowercase")]
pub(super) enum FormulationKind {
    Recursive,
    Trace,
}

#[derive(Serialize, Deserialize, Clone, Copy, PartialEq)]
#[serde(rename_all = "lowercase")]
pub(super) enum IntegratorKind {
    Adaptive,
    Stiff,
    Rk4,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawRun {
    pub(super) t_end_s: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) integrator: Option<IntegratorKind>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) rtol: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) atol: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) step_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) output_interval_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) formulation: Option<FormulationKind>,
}

#[derive(Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(super) struct RawMotion {
    #[serde(default, deserialize_with = "numbers::optional", skip_serializing_if = "Option::is_none")]
    pub(super) rest_position_m: Option<[f64; 3]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) rest_height_m: Option<f64>,
    #[serde(default, deserialize_with = "numbers::optional", skip_serializing_if = "Option::is_none")]
    pub(super) velocity_m_s: Option<[f64; 3]>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub(super) surge: Vec<RawLinearTerm>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub(super) sway: Vec<RawLinearTerm>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub(super) heave: Vec<RawLinearTerm>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub(super) roll: Vec<RawAngularTerm>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub(super) pitch: Vec<RawAngularTerm>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub(super) yaw: Vec<RawAngularTerm>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) raos: Option<RawRaos>,
    #[serde(default, deserialize_with = "numbers::optional", skip_serializing_if = "Option::is_none")]
    pub(super) deck_area_m: Option<[f64; 4]>,
}

#[derive(Serialize, Deserialize, Clone, Copy, PartialEq)]
#[serde(rename_all = "kebab-case")]
pub(super) enum SpectrumName {
    Jonswap,
    PiersonMoskowitz,
}

#[derive(Serialize, Deserialize, Clone, Copy, PartialEq)]
#[serde(rename_all = "snake_case")]
pub(super) enum DiscretisationName {
    EqualWidth,
    EqualEnergy,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawSea {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) record: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) record_start_s: Option<f64>,
    #[serde(default, deserialize_with = "numbers::optional", skip_serializing_if = "Option::is_none")]
    pub(super) record_point_m: Option<[f64; 2]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) spectrum: Option<SpectrumName>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) hs_m: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) tp_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) tz_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) gamma: Option<f64>,
    pub(super) heading_deg: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) components: Option<i64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) omega_min_rad_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) omega_max_rad_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) discretisation: Option<DiscretisationName>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) seed: Option<i64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) spreading_s: Option<f64>,
}

#[derive(Serialize, Deserialize, Clone, Copy, PartialEq)]
#[serde(rename_all = "lowercase")]
pub(super) enum RaoFormatName {
    Csv,
    Wamit,
}

#[derive(Serialize, Deserialize, Clone, Copy, PartialEq)]
#[serde(rename_all = "lowercase")]
pub(super) enum PhaseName {
    Lead,
    Lag,
}

#[derive(Serialize, Deserialize, Clone, Copy, PartialEq)]
#[serde(rename_all = "snake_case")]
pub(super) enum HeadingName {
    GoingTo,
    ComingFrom,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawRaos {
    pub(super) file: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) format: Option<RaoFormatName>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) phase: Option<PhaseName>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) heading: Option<HeadingName>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) ulen_m: Option<f64>,
    #[serde(default, deserialize_with = "numbers::optional", skip_serializing_if = "Option::is_none")]
    pub(super) origin_m: Option<[f64; 3]>,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawLinearTerm {
    pub(super) amplitude_m: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) period_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) omega_rad_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) phase_rad: Option<f64>,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawAngularTerm {
    pub(super) amplitude_deg: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) period_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) omega_rad_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) phase_rad: Option<f64>,
}

#[derive(Serialize, Deserialize, Clone, Copy, PartialEq)]
#[serde(rename_all = "snake_case")]
pub(super) enum StartKind {
    OnDeck,
    FixedToDeck,
    InAir,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawLoad {
    pub(super) mass_kg: f64,
    #[serde(default, deserialize_with = "numbers::optional", skip_serializing_if = "Option::is_none")]
    pub(super) resting_point_m: Option<[f64; 3]>,
    pub(super) start: StartKind,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) slack_m: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) below_tip_m: Option<f64>,
    #[serde(default, deserialize_with = "numbers::optional", skip_serializing_if = "Option::is_none")]
    pub(super) offset_m: Option<[f64; 3]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) hydro: Option<RawHydro>,
}

#[derive(Serialize, Deserialize, Clone, Copy, PartialEq)]
#[serde(rename_all = "lowercase")]
pub(super) enum ShapeKind {
    Box,
    Cylinder,
    Sphere,
}

/// `[load.hydro]`: the load's body in water and its coefficients.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawHydro {
    pub(super) shape: ShapeKind,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) length_m: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) width_m: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) height_m: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) diameter_m: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) displaced_volume_m3: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) added_mass_coefficient: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) horizontal_added_mass_coefficient: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) drag_coefficient: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) horizontal_drag_coefficient: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) slamming_coefficient: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) water_density_kg_m3: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) water_level_m: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) water_depth_m: Option<f64>,
}

#[derive(Serialize, Deserialize, Clone, Copy, PartialEq)]
#[serde(rename_all = "lowercase")]
pub(super) enum DriveKind {
    Kinematic,
    Force,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawHoist {
    pub(super) drive: DriveKind,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) hook_speed_m_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) ramp_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) start_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) stop_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) two_block: Option<TwoBlockKind>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) rope_nodes: Option<i64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) compensation: Option<RawCompensation>,
}

/// `[hoist.compensation]`: active heave compensation of a kinematic hoist.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawCompensation {
    pub(super) mode: CompensationKind,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) start_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) delay_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) max_speed_m_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) max_acceleration_m_s2: Option<f64>,
    #[serde(rename = "max_power_W", skip_serializing_if = "Option::is_none")]
    pub(super) max_power_w: Option<f64>,
    #[serde(rename = "bandwidth_Hz", skip_serializing_if = "Option::is_none")]
    pub(super) bandwidth_hz: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) crest_height_m: Option<f64>,
}

#[derive(Serialize, Deserialize, Clone, Copy, PartialEq)]
#[serde(rename_all = "snake_case")]
pub(super) enum CompensationKind {
    BoomTip,
    DeckFollowing,
}

#[derive(Serialize, Deserialize, Clone, Copy, PartialEq)]
#[serde(rename_all = "snake_case")]
pub(super) enum TwoBlockKind {
    StopHoist,
    EndRun,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawSlew {
    pub(super) rate_deg_s: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) ramp_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) start_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) stop_s: Option<f64>,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawLuffing {
    pub(super) rope_speed_m_s: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) ramp_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) start_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) stop_s: Option<f64>,
}
