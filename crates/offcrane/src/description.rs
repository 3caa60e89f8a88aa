//! The validated description of a crane and of a load case: plain data, SI
//! units, angles in radians.
//!
//! A [`CraneDescription`] says what the crane is (geometry, masses, ropes,
//! shock absorber, winch); a [`LoadCase`] says what happens to it (base and
//! vessel motion, drives, load, run length, numerics). Both are produced by
//! [`crate::scenario`] from TOML files and checked there; the model
//! ([`crate::model`]) is assembled from them and never reads files itself.
//! A description built or edited in code is held to the same rules by
//! [`Scenario::validate`], and written back as TOML by
//! [`crate::scenario::to_toml`].
//!
//! Every type derives serde's `Serialize` and `Deserialize` (points and
//! vectors as arrays `[x, y, z]`, in SI units and radians as here; the TOML
//! files use the units of their keys and are read by [`crate::scenario`]).
//! Deserializing checks nothing: call [`Scenario::validate`] on the result. The defaults of the
//! scenario files live here, as associated constants (e.g.
//! [`IntegratorChoice::DEFAULT_RTOL`]) and `Default` implementations; the
//! reader and the command line use them.
//!
//! Frames follow `docs/reference-crane.md`: {0} inertial with z up; {A} the crane
//! base; {2} the slewing part (origin on the pedestal axis at the slew
//! bearing); {4} the boom (origin at the foot pin, x along the boom); {D} the
//! supply vessel. Points are given in the frame named in their doc comment.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::kinematics::vec3;

// `Default` for the crane, the load case, the sea state and the scenario.
mod defaults;
// The excitation's own data, part of a load case.
pub use crate::excitation::{Harmonic, RigidMotion};

/// The crane: structure, shock absorber, ropes and hoist winch.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CraneDescription {
    /// Free text naming the crane.
    pub name: String,
    /// Gravitational acceleration g, m/s², acting along −z of {0}.
    pub gravity: f64,
    /// The pedestal (member 1).
    pub pedestal: Pedestal,
    /// The king frame / slewing part (member 2).
    pub king: KingFrame,
    /// The A-frame (member 3).
    pub a_frame: AFrame,
    /// The boom (member 4).
    pub boom: Boom,
    /// Structural damping time τ, s: every spring-damping element of a
    /// flexible member has damping b = τ·c.
    pub structural_damping_time: f64,
    /// The shock absorber on the boom.
    pub shock_absorber: ShockAbsorber,
    /// The hoist rope and its reeving.
    pub hoist_rope: HoistRope,
    /// The luffing rope and its reeving.
    pub luffing_rope: LuffingRope,
    /// The hoist winch when it is force-driven.
    pub hoist_winch: WinchMotor,
    /// What the crane is rated for (`[capacity]` of the crane file);
    /// `None` for a crane without a rating. JSON written before the key
    /// existed reads as `None`.
    #[serde(default)]
    pub capacity: Option<Capacity>,
}

impl CraneDescription {
    /// Default gravitational acceleration, m/s² (`gravity_m_s2`).
    pub const DEFAULT_GRAVITY: f64 = 9.81;

    /// Least luffing angle ψ a load case may start at, rad (open bound: 0°).
    pub const MIN_LUFFING_ANGLE: f64 = 0.0;
    /// Greatest luffing angle ψ a load case may start at, rad (open bound:
    /// 90°, the boom upright).
    pub const MAX_LUFFING_ANGLE: f64 = std::f64::consts::FRAC_PI_2;

    /// The tip sheave in {2}, m, with the boom at luffing angle `psi` (rad)
    /// and the structure undeformed: the foot pin plus Ry(−ψ) applied to the
    /// tip sheave's point in {4}, whose x axis is then (cos ψ, 0, sin ψ).
    pub fn tip_in_slewing_frame(&self, psi: f64) -> Vector3<f64> {
        let t = self.hoist_rope.tip_sheave;
        let (s, c) = psi.sin_cos();
        self.boom.foot_pin + Vector3::new(t.x * c - t.z * s, t.y, t.x * s + t.z * c)
    }

    /// Working radius at luffing angle `psi` (rad), m: the horizontal
    /// distance from the slew axis (the z axis of {2}) to the tip sheave,
    /// structure undeformed.
    pub fn working_radius(&self, psi: f64) -> f64 {
        let p = self.tip_in_slewing_frame(psi);
        p.x.hypot(p.y)
    }

    /// The luffing angle ψ (rad) of a working radius `radius` (m), the
    /// inverse of [`CraneDescription::working_radius`] in closed form.
    ///
    /// With the tip sheave at (tₓ, t_y, t_z) in {4} and the foot pin at
    /// (fₓ, f_y, f_z) in {2}, the tip's x in {2} is
    /// X(ψ) = fₓ + tₓ·cos ψ − t_z·sin ψ = fₓ + R·cos(ψ + α) with
    /// R = √(tₓ² + t_z²) and α = atan2(t_z, tₓ), and its y is the constant
    /// Y = f_y + t_y. A radius r asks for X = √(r² − Y²) (the tip ahead of
    /// the slew axis), so ψ = acos((X − fₓ)/R) − α: the branch on which X
    /// falls as ψ rises. Radii whose ψ would leave (0°, 90°) are refused
    /// with the range the crane reaches.
    pub fn luffing_angle_for_radius(&self, radius: f64) -> Result<f64, BoomError> {
        let t = self.hoist_rope.tip_sheave;
        let f = self.boom.foot_pin;
        let (r_len, alpha) = (t.x.hypot(t.z), t.z.atan2(t.x));
        let y = f.y + t.y;
        let psi = if radius.is_finite() && radius.abs() >= y.abs() && r_len > 0.0 {
            let x = (radius * radius - y * y).sqrt();
            let cos = (x - f.x) / r_len;
            if cos.abs() <= 1.0 {
                Some(cos.acos() - alpha)
            } else {
                None
            }
        } else {
            None
        };
        match psi {
            Some(psi) if psi > Self::MIN_LUFFING_ANGLE && psi < Self::MAX_LUFFING_ANGLE => Ok(psi),
            _ => {
                // X falls on ψ + α ∈ [0, π]: the largest radius is at the
                // steepest of 0° and −α, the least at 90°.
                let flattest = Self::MIN_LUFFING_ANGLE.max(-alpha);
                Err(BoomError::Radius {
                    radius,
                    min: self.working_radius(Self::MAX_LUFFING_ANGLE),
                    max: self.working_radius(flattest),
                })
            }
        }
    }

    /// The luffing angle ψ₀ (rad) a load case starts at: the luffing rope's
    /// reference angle, the case's own angle, or the angle of its working
    /// radius. ψ₀ must lie strictly between 0° and 90°.
    pub fn start_angle(&self, start: BoomStart) -> Result<f64, BoomError> {
        let psi = match start {
            BoomStart::Reference => self.luffing_rope.reference_angle,
            BoomStart::Angle(psi) => psi,
            BoomStart::Radius(r) => return self.luffing_angle_for_radius(r),
        };
        if psi > Self::MIN_LUFFING_ANGLE && psi < Self::MAX_LUFFING_ANGLE {
            Ok(psi)
        } else {
            Err(BoomError::Angle(psi))
        }
    }
}

/// Where the boom stands at the start of a load case: the luffing angle ψ₀
/// at which the luffing rope's unstretched length equals its geometric
/// length with the structure undeformed. The loaded boom settles a little
/// below it, as the luffing rope stretches and the boom bends.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BoomStart {
    /// The crane's own `luffing_rope.reference_angle`.
    #[default]
    Reference,
    /// A luffing angle ψ₀, rad, above horizontal.
    Angle(f64),
    /// A working radius, m: the horizontal distance from the slew axis to
    /// the tip sheave, structure undeformed
    /// ([`CraneDescription::working_radius`]).
    Radius(f64),
}

/// A boom position the crane cannot start at.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BoomError {
    /// A luffing angle, rad, outside (0°, 90°).
    #[error("the luffing angle must lie strictly between 0 and 90°, got {}°", .0.to_degrees())]
    Angle(f64),
    /// A working radius, m, outside the range the crane reaches with its
    /// luffing angle in (0°, 90°).
    #[error(
        "the crane reaches working radii from {min:.3} to {max:.3} m with its luffing angle strictly between \
         0 and 90°, got {radius} m"
    )]
    Radius {
        /// The radius asked for, m.
        radius: f64,
        /// The working radius at 90°, m.
        min: f64,
        /// The working radius at the flattest angle, m.
        max: f64,
    },
}

/// Vertical tube from the pedestal foot (origin of {A}) to the slew bearing.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Pedestal {
    /// Height of the slew bearing above the pedestal foot, m.
    pub height: f64,
    /// Mass, kg, uniform along the height.
    pub mass: f64,
    /// Tube radius, m (thin-walled: all mass at this radius).
    pub radius: f64,
    /// Bending stiffness EI about both transverse axes, N·m².
    pub bending_stiffness: f64,
    /// Torsional stiffness GJ, N·m².
    pub torsional_stiffness: f64,
}

/// The slewing part, one rigid body.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct KingFrame {
    /// Mass, kg.
    pub mass: f64,
    /// Centre of mass in {2}, m.
    #[serde(with = "vec3")]
    pub centre_of_mass: Vector3<f64>,
    /// Central principal moments of inertia about axes parallel to {2}, kg·m².
    #[serde(with = "vec3")]
    pub inertia: Vector3<f64>,
}

/// The A-frame: a vertical member on the slewing part.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AFrame {
    /// Foot of the member in {2}, m. The apex (luffing rope sheave) is
    /// `height` above it.
    #[serde(with = "vec3")]
    pub foot: Vector3<f64>,
    /// Height from foot to apex, m.
    pub height: f64,
    /// Mass, kg, uniform along the height.
    pub mass: f64,
    /// Cross-section radius of gyration, m.
    pub radius_of_gyration: f64,
    /// Bending stiffness EI for fore-aft bending (about y), N·m².
    pub bending_stiffness: f64,
}

/// The boom, hinged on its foot pin; its luffing angle ψ is a coordinate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Boom {
    /// Foot pin in {2}, m.
    #[serde(with = "vec3")]
    pub foot_pin: Vector3<f64>,
    /// Length from the foot pin to the tip sheave along x of {4}, m.
    pub length: f64,
    /// Mass, kg, uniform along the length.
    pub mass: f64,
    /// Cross-section radius of gyration, m (rotary inertia of boom pieces).
    pub radius_of_gyration: f64,
    /// EI for bending in the luffing plane (about y of {4}), N·m².
    pub bending_stiffness_luffing: f64,
    /// EI for bending in the slewing plane (about z of {4}), N·m².
    pub bending_stiffness_slewing: f64,
    /// Torsional stiffness GJ, N·m².
    pub torsional_stiffness: f64,
}

/// The shock absorber: a sheave sliding along the boom axis towards the
/// foot, held by the characteristic of §3.5.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShockAbsorber {
    /// Mass of the sheave with the cylinder's moving parts, kg.
    pub sheave_mass: f64,
    /// Sheave position at zero stroke in {4}, m. Stroke u moves it by −u
    /// along x of {4}.
    #[serde(with = "vec3")]
    pub rest_position: Vector3<f64>,
    /// The force–stroke characteristic (S₁, S₂, Δ₁, Δ₂, a).
    pub characteristic: Characteristic,
    /// Viscous damping in parallel, N·s/m.
    pub damping: f64,
    /// Maximum stroke Δmax, m, where the piston meets its stop.
    pub max_stroke: f64,
    /// Stiffness of the bottoming stop, N/m.
    pub stop_stiffness: f64,
    /// Safety stroke Δsafe, m (§2: not less than about 50 mm).
    pub safe_stroke: f64,
}

impl ShockAbsorber {
    /// Default safety stroke Δsafe, m (`safe_stroke_m`).
    pub const DEFAULT_SAFE_STROKE: f64 = 0.05;
}

/// The force–stroke characteristic of the shock absorber's elastic element
/// (§3.5, (3.27)–(3.31)): its parameters S₁, S₂ (N), Δ₁, Δ₂ (m) and a, and
/// the constants derived from them, kept so that the force law costs no
/// more per call than its formula.
///
/// It is built by `Characteristic::new`, which checks the parameters' own
/// rules (0 < S₁ < S₂, 0 < Δ₁ < Δ₂, a > 1, a soft working range), or from
/// any parameters by `Characteristic::from_parameters` (checked later by
/// [`Scenario::validate`], like every other value of a description); the
/// derivation and the force law (`force`, `stiffness`, `energy`) are in
/// [`crate::model::forces::shock_absorber`]. Serde writes and reads it as its
/// five parameters ([`CharacteristicParameters`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(from = "CharacteristicParameters", into = "CharacteristicParameters")]
pub struct Characteristic {
    /// S₁, N.
    pub(crate) s1: f64,
    /// S₂, N.
    pub(crate) s2: f64,
    /// Δ₁, m.
    pub(crate) delta1: f64,
    /// Δ₂, m.
    pub(crate) delta2: f64,
    /// Rounding parameter a.
    pub(crate) a: f64,
    /// Stiff slope c = S₁/Δ₁, N/m.
    pub(crate) c: f64,
    /// Soft slope k = (S₂ − S₁)/(Δ₂ − Δ₁), N/m.
    pub(crate) k: f64,
    /// Half-width Δ of the soft piece, m.
    pub(crate) half_stroke: f64,
    /// Half-height S of the soft piece, N.
    pub(crate) half_force: f64,
    /// Centre Δ̄ of the soft piece, m.
    pub(crate) centre_stroke: f64,
    /// Centre S̄ of the soft piece, N.
    pub(crate) centre_force: f64,
    /// Shape parameter α, N/m².
    pub(crate) alpha: f64,
    /// Shape parameter β, 1/m.
    pub(crate) beta: f64,
}

/// The five parameters of a [`Characteristic`], as plain data (the keys
/// `s1_N`, `s2_N`, `delta1_m`, `delta2_m` and `a` of a crane file).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CharacteristicParameters {
    /// Force S₁ at the end of the first stiff piece, N.
    pub s1: f64,
    /// Force S₂ at the end of the working range, N.
    pub s2: f64,
    /// Stroke Δ₁ at S₁, m.
    pub delta1: f64,
    /// Stroke Δ₂ at S₂, m.
    pub delta2: f64,
    /// Rounding parameter a.
    pub a: f64,
}

impl From<Characteristic> for CharacteristicParameters {
    fn from(c: Characteristic) -> Self {
        CharacteristicParameters { s1: c.s1, s2: c.s2, delta1: c.delta1, delta2: c.delta2, a: c.a }
    }
}

/// The hoist rope: drum → guide sheave G → shock absorber sheave → G → tip
/// sheave → `falls` falls to the hook.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HoistRope {
    /// Axial stiffness EA of one fall, N.
    pub ea: f64,
    /// Damping time, s: b = τ·c with c the current stiffness.
    pub damping_time: f64,
    /// Drum (rope leaving point) in {2}, m.
    #[serde(with = "vec3")]
    pub drum: Vector3<f64>,
    /// Drum radius, m.
    pub drum_radius: f64,
    /// Guide sheave G in {4}, m.
    #[serde(with = "vec3")]
    pub guide_sheave: Vector3<f64>,
    /// Boom tip sheave in {4}, m.
    #[serde(with = "vec3")]
    pub tip_sheave: Vector3<f64>,
    /// Number of falls between the tip and the hook.
    pub falls: u32,
    /// Anti-two-block limit: the distance between the hook (the load point)
    /// and the tip sheave at which the limit switch trips, m.
    pub two_block_distance: f64,
    /// Mass of one fall per metre, kg/m (0: a massless rope, the paper's);
    /// its weight and buoyancy act through the lumped rope of a case's
    /// [`LoadCase::rope_nodes`].
    #[serde(default)]
    pub mass_per_length: f64,
}

impl HoistRope {
    /// Density of a steel wire rope's metal, kg/m³: the water a rope of
    /// mass μ per metre displaces is μ/ρ per metre.
    pub const STEEL_DENSITY: f64 = 7850.0;

    /// Default anti-two-block distance, m (`two_block_distance_m`): the
    /// switch trips with the hook 2 m below the tip sheave.
    pub const DEFAULT_TWO_BLOCK_DISTANCE: f64 = 2.0;
}

/// The luffing rope: drum → A-frame apex sheave → `falls` falls to the
/// boom's bridle point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LuffingRope {
    /// Axial stiffness EA of one fall, N.
    pub ea: f64,
    /// Damping time, s: b = τ·c.
    pub damping_time: f64,
    /// Drum (rope leaving point) in {2}, m.
    #[serde(with = "vec3")]
    pub drum: Vector3<f64>,
    /// Bridle point in {4}, m.
    #[serde(with = "vec3")]
    pub bridle: Vector3<f64>,
    /// Number of falls between the apex and the bridle.
    pub falls: u32,
    /// Luffing angle ψ, rad, at which the rope's unstretched length equals
    /// its geometric length with the structure undeformed.
    pub reference_angle: f64,
}

/// Hoist motor characteristic at the drum, for the force-driven hoist.
///
/// M(ω) = `stall_torque` for ω ≤ `rated_speed` (also ω < 0), falling
/// linearly to 0 at `no_load_speed` and on along the same line beyond.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WinchMotor {
    /// Drum inertia (with the drive train reduced to the drum), kg·m².
    pub drum_inertia: f64,
    /// Torque at and below the rated speed, N·m.
    pub stall_torque: f64,
    /// Speed up to which the full torque is available, rad/s.
    pub rated_speed: f64,
    /// Speed at which the torque has fallen to zero, rad/s.
    pub no_load_speed: f64,
}

/// The crane's rating (`[capacity]` of a crane file): the static safe
/// working load against the working radius, the hoist rope's allowed line
/// tension, and the allowed loads of the slew bearing and the boom foot
/// pin, to be set beside a run's peaks ([`crate::results::Summary`]).
///
/// Plain data: the reader and [`Scenario::validate`] check its rules (the
/// radii strictly increasing, one positive load per radius, a safety
/// factor above 1, the bounds of docs/scenario.md). The methods here only
/// interpolate and divide, and on a table that breaks those rules they
/// still do not panic.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Capacity {
    /// Working radii of the SWL table, m (horizontal distance from the
    /// slew axis to the tip sheave, as [`CraneDescription::working_radius`]
    /// measures it), strictly increasing, at least two.
    pub swl_radius: Vec<f64>,
    /// Static safe working load at each radius of `swl_radius`, kg: the
    /// mass at the hook, hook block included (as `load.mass_kg`), with no
    /// dynamic factor.
    pub swl: Vec<f64>,
    /// The hoist rope's rating; `None` when the file gives none.
    #[serde(default)]
    pub hoist_rope: Option<RopeRating>,
    /// Allowed tilting moment of the slew bearing, N·m: the limit of
    /// √(Mx² + My²) of the bearing's reaction
    /// ([`crate::results::ConnectionPeaks::tilting_moment_max_N_m`] of
    /// `slew_bearing`); `None` when the file gives none.
    #[serde(default)]
    pub slew_bearing_tilting_moment: Option<f64>,
    /// Allowed force of the boom foot pin, N: the limit of |F| of the pin's
    /// reaction ([`crate::results::ConnectionPeaks::force_max_N`] of
    /// `foot_pin`); `None` when the file gives none.
    #[serde(default)]
    pub foot_pin_force: Option<f64>,
}

/// The rating of one line of the hoist rope: its minimum breaking load and
/// the safety factor against it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RopeRating {
    /// Minimum breaking load of one line, N.
    pub minimum_breaking_load: f64,
    /// Safety factor (coefficient of utilisation) against the minimum
    /// breaking load, greater than 1.
    pub safety_factor: f64,
}

impl RopeRating {
    /// Allowed tension of one line, N: minimum breaking load over safety
    /// factor.
    pub fn allowed_tension(&self) -> f64 {
        self.minimum_breaking_load / self.safety_factor
    }
}

impl Capacity {
    /// The radii the SWL table covers, m: its first and last radius
    /// (`None` for an empty table).
    pub fn radius_range(&self) -> Option<(f64, f64)> {
        Some((*self.swl_radius.first()?, *self.swl_radius.last()?))
    }

    /// Static safe working load at `radius` (m), kg: linear between the
    /// table's neighbouring points, the table's value at one of its radii.
    /// `None` outside the table's radii (the crane has no rating there) and
    /// for a radius that is not a number.
    pub fn swl_at(&self, radius: f64) -> Option<f64> {
        let points = || self.swl_radius.iter().zip(&self.swl);
        let (&r0, &w0) = points().next()?;
        if radius == r0 {
            return Some(w0);
        }
        points().zip(points().skip(1)).find_map(|((&ra, &wa), (&rb, &wb))| {
            (ra < radius && radius <= rb).then(|| {
                if radius == rb {
                    wb
                } else {
                    wa + (wb - wa) * (radius - ra) / (rb - ra)
                }
            })
        })
    }

    /// [`Capacity::swl_at`], or the error naming the table's range.
    pub fn rated_swl(&self, radius: f64) -> Result<f64, CapacityError> {
        self.swl_at(radius).ok_or_else(|| {
            let (min, max) = self.radius_range().unwrap_or((f64::NAN, f64::NAN));
            CapacityError::NoRating { radius, min, max }
        })
    }

    /// Allowed tension of one line of the hoist rope, N: minimum breaking
    /// load over safety factor ([`RopeRating::allowed_tension`]); `None`
    /// when the crane gives no rope rating.
    pub fn allowed_line_tension(&self) -> Option<f64> {
        self.hoist_rope.as_ref().map(RopeRating::allowed_tension)
    }
}

/// A question the crane's [`Capacity`] has no answer to.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CapacityError {
    /// A working radius, m, outside the SWL table's radii.
    #[error("the crane has no rating at a working radius of {radius} m: its SWL table covers {min} … {max} m")]
    NoRating {
        /// The radius asked for, m.
        radius: f64,
        /// The table's first radius, m.
        min: f64,
        /// The table's last radius, m.
        max: f64,
    },
}

/// The wave spectrum of a sea state.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum SpectrumKind {
    /// Pierson–Moskowitz (a fully developed sea).
    PiersonMoskowitz,
    /// JONSWAP (a fetch-limited sea), with peak enhancement γ.
    Jonswap,
}

/// An irregular sea state at the crane: one realisation of a spectrum as
/// wave components ([`crate::excitation::components`]), all travelling in
/// one direction.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SeaState {
    /// The spectrum's form.
    pub spectrum: SpectrumKind,
    /// Significant wave height Hs, m.
    pub hs: f64,
    /// Peak period Tp, s.
    pub tp: f64,
    /// Peak enhancement γ (1 for Pierson–Moskowitz).
    pub gamma: f64,
    /// Direction the waves travel towards, rad, from the x axis of {0}
    /// (which the vessels' x axes, their bows, point along) counter-clockwise
    /// seen from above: π is head seas.
    pub heading: f64,
    /// Number of wave components.
    pub components: usize,
    /// Lowest frequency of the components' range, rad/s.
    pub omega_min: f64,
    /// Highest frequency of the components' range, rad/s.
    pub omega_max: f64,
    /// Whether the case file gave `omega_min_rad_s` and `omega_max_rad_s`
    /// (each `true` when given). A band not given is the default, a band
    /// about the peak (for a spectrum: [`SeaState::DEFAULT_OMEGA_MIN_FACTOR`]
    /// and [`SeaState::DEFAULT_OMEGA_MAX_FACTOR`] times ωp) within the RAO
    /// tables, found again from the case's Tp whenever the case is read, so
    /// that a case written back ([`crate::scenario::to_toml`]) and then given
    /// another Tp (a form's edit, a grid over `sea.tp_s`) keeps its band
    /// about the new peak. Left out of JSON when neither was given.
    #[serde(default, skip_serializing_if = "neither")]
    pub omega_given: [bool; 2],
    /// How the range is cut into the components' bins.
    pub discretisation: crate::excitation::Discretisation,
    /// Seed of the realisation's random frequencies and phases (and
    /// directions).
    pub seed: u64,
    /// Directional spreading: the exponent s of the cos-2s law about
    /// `heading` (`None`: all components travel towards `heading`).
    pub spreading: Option<f64>,
    /// A recorded wave elevation that gives the components instead of the
    /// spectrum (`None`: the spectrum's realisation). With a record, `hs`
    /// and `tp` are the record's (Hm0 = 4·√m₀ and the peak of its
    /// periodogram), `spectrum` is Pierson–Moskowitz and `gamma` 1 (the
    /// reference spectrum of the same Hs and Tp, for plots only),
    /// `components` is the number of the record's components inside the
    /// frequency range, `discretisation` is equal width (the transform's
    /// bins), `seed` 0 and `spreading` `None` (a record at one point is
    /// long-crested).
    pub record: Option<WaveRecord>,
}

/// A recorded wave elevation as a sea state: the record, where it was
/// measured and which part of it the run starts at. Its components are its
/// discrete Fourier transform ([`crate::excitation::ElevationRecord`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WaveRecord {
    /// The file it was read from, kept as an absolute path (as
    /// [`VesselRaos::file`]).
    pub file: String,
    /// The samples.
    pub samples: crate::excitation::ElevationRecord,
    /// The record time after its first sample at which the run's t = 0
    /// falls, s.
    pub start: f64,
    /// The horizontal position (x, y) in {0} where the elevation was
    /// recorded, m.
    pub point: [f64; 2],
}

fn neither(given: &[bool; 2]) -> bool {
    !given[0] && !given[1]
}

impl SeaState {
    /// Default number of wave components (`components`).
    pub const DEFAULT_COMPONENTS: usize = 200;
    /// Default lower end of the frequency range, as a multiple of ωp.
    pub const DEFAULT_OMEGA_MIN_FACTOR: f64 = 0.5;
    /// Default upper end of the frequency range, as a multiple of ωp.
    pub const DEFAULT_OMEGA_MAX_FACTOR: f64 = 4.0;

    /// The waves' direction in words, as a marine engineer says it: the
    /// direction they travel towards ([`SeaState::heading`], in degrees)
    /// and where they come from seen from the vessels' bows (which point
    /// along x of {0}, y to port): "waves going to 150° (from 30° off the
    /// starboard bow)"; 0° is following seas, 180° head seas, 90° beam seas
    /// from starboard.
    pub fn heading_words(&self) -> String {
        let degrees = |a: f64| {
            let text = format!("{a:.1}");
            text.strip_suffix(".0").map_or(text.clone(), str::to_owned)
        };
        let going = self.heading.to_degrees().rem_euclid(360.0);
        // Where they come from, from the bow, counter-clockwise seen from
        // above (to port), in (−180°, 180°].
        let mut from = (going + 180.0).rem_euclid(360.0);
        if from > 180.0 {
            from -= 360.0;
        }
        let side = if from > 0.0 { "port" } else { "starboard" };
        let off = from.abs();
        let close = |a: f64, b: f64| (a - b).abs() < 0.05;
        let words = if close(off, 0.0) {
            "head seas".to_owned()
        } else if close(off, 180.0) {
            "following seas".to_owned()
        } else if close(off, 90.0) {
            format!("beam seas from {side}")
        } else if off < 90.0 {
            format!("from {}° off the {side} bow", degrees(off))
        } else {
            format!("from {}° off the {side} quarter", degrees(180.0 - off))
        };
        format!("waves going to {}° ({words})", degrees(if close(going, 360.0) { 0.0 } else { going }))
    }

    /// The spectrum.
    pub fn spectrum(&self) -> crate::excitation::Spectrum {
        crate::excitation::Spectrum { hs: self.hs, tp: self.tp, gamma: self.gamma }
    }

    /// The realisation's wave components, phases referred to the origin of
    /// {0}, in ascending frequency. A record's components
    /// ([`crate::excitation::ElevationRecord::components`]) inside the
    /// frequency range are referred from the recorded point P to the origin
    /// by deep-water dispersion, k = ω²/`gravity` (m/s²): φ₀ = φ_P +
    /// k·(P·d) for the heading's direction d (the inverse of
    /// [`crate::excitation::through_raos`]'s shift).
    pub fn waves(&self, gravity: f64) -> Vec<crate::excitation::Wave> {
        match &self.record {
            None => crate::excitation::components(
                &self.spectrum(),
                self.components,
                self.omega_min,
                self.omega_max,
                self.discretisation,
                self.seed,
            ),
            Some(r) => {
                let (s, c) = self.heading.sin_cos();
                let along = r.point[0] * c + r.point[1] * s;
                r.samples
                    .components(r.start)
                    .into_iter()
                    .filter(|w| self.in_range(w.omega))
                    .map(|w| {
                        let phase = (w.phase + w.omega * w.omega / gravity * along).rem_euclid(std::f64::consts::TAU);
                        crate::excitation::Wave { phase, ..w }
                    })
                    .collect()
            }
        }
    }

    /// Whether `omega` (rad/s) is inside the components' frequency range.
    fn in_range(&self, omega: f64) -> bool {
        omega >= self.omega_min && omega <= self.omega_max
    }

    /// The number of components [`SeaState::waves`] gives.
    pub fn component_count(&self) -> usize {
        match &self.record {
            None => self.components,
            Some(r) => {
                let dw = r.samples.frequency_spacing();
                (1..r.samples.len().div_ceil(2)).filter(|&k| self.in_range(k as f64 * dw)).count()
            }
        }
    }

    /// The spectral density over the components' range, (ω rad/s, S(ω)
    /// m²·s/rad): the spectrum on `points` + 1 equally spaced frequencies,
    /// or a record's band-averaged periodogram
    /// ([`crate::excitation::ElevationRecord::periodogram`]).
    pub fn density(&self, points: usize) -> Vec<(f64, f64)> {
        let (lo, hi) = (self.omega_min, self.omega_max);
        match &self.record {
            None => {
                let spec = self.spectrum();
                (0..=points)
                    .map(|i| {
                        let w = lo + (hi - lo) * i as f64 / points as f64;
                        (w, spec.density(w))
                    })
                    .collect()
            }
            Some(r) => r.samples.periodogram(lo, hi),
        }
    }

    /// The direction each component travels towards, rad: `heading` for
    /// all, or spread by the cos-2s law
    /// ([`crate::excitation::spread_directions`]).
    pub fn directions(&self) -> Vec<f64> {
        match self.spreading {
            None => vec![self.heading; self.component_count()],
            Some(s) => crate::excitation::spread_directions(self.components, self.heading, s, self.seed),
        }
    }
}

/// The format and conventions of an RAO file.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum RaoFormat {
    /// offcrane's CSV layout (docs/sea.md) with the file's phase and
    /// heading conventions.
    Csv {
        /// Phase lead or lag.
        phase: crate::excitation::PhaseConvention,
        /// Headings as the direction the waves go to or come from.
        heading: crate::excitation::HeadingConvention,
    },
    /// WAMIT's `.4` file, rotations non-dimensionalised by `ulen`, m.
    Wamit {
        /// WAMIT's length scale ULEN, m.
        ulen: f64,
    },
}

/// A vessel's motion RAOs, as a case file names them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VesselRaos {
    /// The file: read from the case file's key (relative to the case
    /// file's folder, or absolute) and kept as an absolute path, so that a
    /// case written back elsewhere ([`crate::scenario::to_toml`]) still
    /// names it.
    pub file: String,
    /// Its format and conventions.
    pub format: RaoFormat,
    /// The RAO origin (the point whose motion the RAOs give and about
    /// which they rotate) in the vessel's frame, m.
    #[serde(with = "vec3")]
    pub origin: Vector3<f64>,
    /// The table read from the file.
    pub table: crate::excitation::RaoTable,
}

/// The sea state of a case and the RAOs through which it moves the supply
/// vessel {D} and, on a floating installation, the crane base {A}.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Sea {
    /// The sea state.
    pub state: SeaState,
    /// The supply vessel's RAOs.
    pub vessel: VesselRaos,
    /// The crane base's RAOs (`None`: a fixed platform, or a base moved by
    /// its own series).
    pub base: Option<VesselRaos>,
}

/// A trapezoidal speed profile: the speed rises linearly from 0 at `start`
/// to `speed` at `start + ramp`, holds, and from `stop` (if any) falls
/// linearly to 0 at `stop + ramp`. The distance covered is
/// `speed·(stop − start)`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SpeedProfile {
    /// Cruise speed (units of the drive: m/s or rad/s).
    pub speed: f64,
    /// Ramp time of acceleration and deceleration, s (0 for a step).
    pub ramp: f64,
    /// Start of the motion, s.
    pub start: f64,
    /// Start of the deceleration, s; `None` runs on to the end.
    pub stop: Option<f64>,
}

impl SpeedProfile {
    /// A drive held still.
    pub const STILL: SpeedProfile = SpeedProfile { speed: 0.0, ramp: 0.0, start: 0.0, stop: None };
}

impl Default for SpeedProfile {
    /// [`SpeedProfile::STILL`]: a drive not given in the case file.
    fn default() -> Self {
        SpeedProfile::STILL
    }
}

/// How the hoist winch is driven.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HoistDrive {
    /// Kinematic: the hook speed (rope speed at the drum ÷ falls), m/s,
    /// follows the profile.
    Kinematic(SpeedProfile),
    /// Force-driven: drum inertia and the motor characteristic of
    /// [`WinchMotor`]; brake released at t = 0.
    Force,
}

/// Active heave compensation of a kinematic hoist (`[hoist.compensation]`,
/// [`crate::model::compensation`]): the winch pays rope out and in on top
/// of the hoist's speed profile so that the hook does not follow the
/// measured vertical motion of a reference point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HeaveCompensation {
    /// What the compensator follows.
    pub mode: CompensationMode,
    /// Time the compensator is switched on, s.
    pub start: f64,
    /// Delay of the motion measurement, s: the compensator acts at t on
    /// the motion measured at t − delay.
    pub delay: f64,
    /// Most hook speed of the compensating motion, m/s (`None`: no limit).
    pub max_speed: Option<f64>,
    /// Most hook acceleration of the compensating motion, m/s² (`None`:
    /// no limit).
    pub max_acceleration: Option<f64>,
    /// Most power of the compensating motion, W: applied as the hook speed
    /// limit P/(m·g) at the load's weight in air (`None`: no limit).
    pub max_power: Option<f64>,
    /// Bandwidth f_c of the payout's speed feedback, Hz: a speed error to
    /// the measured motion's decays at 2π·f_c (a position error over
    /// [`crate::model::compensation::POSITION_TIME`]).
    pub bandwidth: f64,
}

impl HeaveCompensation {
    /// Default bandwidth of the payout's speed feedback, Hz (a speed error
    /// decays within 0.16 s).
    pub const DEFAULT_BANDWIDTH: f64 = 1.0;
}

/// What an active heave compensator follows.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CompensationMode {
    /// The boom tip's heave: the hook keeps its height in {0} whatever the
    /// crane base does (a subsea lift from a floating crane).
    BoomTip,
    /// Deck-following: the hook keeps its height above the deck under the
    /// load (the tip's heave less the deck point's) until the lift, which
    /// starts at the first crest of the deck's measured heave after the
    /// compensator's start that rises at least `crest_height` (m) above the
    /// deck point's rest height; the hoist's speed profile is then shifted
    /// to start there, and the compensator holds the hook's height in {0}
    /// against the tip's heave from there on.
    DeckFollowing {
        /// Least height of the triggering crest above the deck point's
        /// rest height, m.
        crest_height: f64,
    },
}

/// What the anti-two-block limit does when the hook comes within
/// [`HoistRope::two_block_distance`] of the tip sheave.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TwoBlockAction {
    /// Stop the hoist: a kinematic hoist decelerates to rest over its ramp
    /// time (at once if it has none); a force-driven hoist's brake holds the
    /// drum at once and the motor torque is cut. The run goes on.
    #[default]
    StopHoist,
    /// End the run at the trip.
    EndRun,
}

/// Where the load starts (§3.7).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LoadStart {
    /// Hanging in the air at static equilibrium. The hoist rope is paid out
    /// so that the hook hangs `below_tip` (m) under the tip sheave in the
    /// undeformed crane at the case's start angle ψ₀ ([`BoomStart`]); `offset`
    /// (m, in {0}) is added to the load position after the equilibrium is
    /// found, to start a swing.
    InAir {
        /// Geometric hook distance below the tip sheave, m.
        below_tip: f64,
        /// Initial displacement from equilibrium, m, in {0}.
        #[serde(with = "vec3")]
        offset: Vector3<f64>,
    },
    /// Resting on the vessel deck until the ropes lift it; it may land again.
    /// The hoist rope is slack by `slack` (m) at the initial equilibrium.
    OnDeck {
        /// Unstretched rope length in excess of the geometric length, m.
        slack: f64,
    },
    /// Fixed to the vessel deck for the whole run (a snagged load).
    FixedToDeck {
        /// Unstretched rope length in excess of the geometric length, m.
        slack: f64,
    },
}

impl LoadStart {
    /// Default hoist rope slack of a load on the deck, m (`slack_m`).
    pub const DEFAULT_SLACK: f64 = 1.0;
}

/// The load: a material point at the hook, hook block and rope included.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Load {
    /// Mass, kg.
    pub mass: f64,
    /// Resting point of the load (the hook) in {D}, m; its z is the height
    /// of the hook above the deck plane when the load rests on the deck.
    #[serde(with = "vec3")]
    pub resting_point: Vector3<f64>,
    /// Initial case.
    pub start: LoadStart,
    /// The load in water: its body and hydrodynamic coefficients (`None`:
    /// the load stays in the air, and no water acts on it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hydro: Option<LoadHydro>,
}

impl Load {
    /// Default resting point of the hook in {D}, m (`resting_point_m`).
    pub const DEFAULT_RESTING_POINT: Vector3<f64> = Vector3::new(0.0, 0.0, 2.0);
}

/// The shape of the load's body in water: the bounding body whose
/// immersion gives the submerged fraction, the projected areas and the
/// added mass; its centre is the load point, its axes those of {0}.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum HydroShape {
    /// A rectangular box: `length` (along x of {0}) × `width` × `height`, m.
    Box {
        /// Length, m.
        length: f64,
        /// Width, m.
        width: f64,
        /// Height, m.
        height: f64,
    },
    /// A cylinder with its axis vertical: `diameter` × `height`, m.
    Cylinder {
        /// Diameter, m.
        diameter: f64,
        /// Height, m.
        height: f64,
    },
    /// A sphere of `diameter`, m.
    Sphere {
        /// Diameter, m.
        diameter: f64,
    },
}

impl HydroShape {
    /// Its name in the case file (`shape`).
    pub fn name(&self) -> &'static str {
        match self {
            HydroShape::Box { .. } => "box",
            HydroShape::Cylinder { .. } => "cylinder",
            HydroShape::Sphere { .. } => "sphere",
        }
    }

    /// Its volume, m³.
    pub fn volume(&self) -> f64 {
        let (h, plan, _) = self.extents();
        match self {
            HydroShape::Sphere { diameter } => std::f64::consts::PI * diameter.powi(3) / 6.0,
            _ => plan * h,
        }
    }

    /// (vertical extent H, projected area on a horizontal plane A_p,
    /// projected area on a vertical plane), m and m²: a box's side is its
    /// larger vertical face (length × height).
    pub fn extents(&self) -> (f64, f64, f64) {
        let circle = |d: f64| 0.25 * std::f64::consts::PI * d * d;
        match *self {
            HydroShape::Box { length, width, height } => (height, length * width, length.max(width) * height),
            HydroShape::Cylinder { diameter, height } => (height, circle(diameter), diameter * height),
            HydroShape::Sphere { diameter } => (diameter, circle(diameter), circle(diameter)),
        }
    }
}

/// The default hydrodynamic coefficients of a shape
/// ([`HydroShape::defaults`]), each as [`LoadHydro`] defines it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HydroDefaults {
    /// Vertical added mass coefficient C_A (on the shape's volume).
    pub added_mass: f64,
    /// Horizontal added mass coefficient (on the shape's volume).
    pub horizontal_added_mass: f64,
    /// Vertical drag coefficient (on the plan area).
    pub drag: f64,
    /// Horizontal drag coefficient (on the side area).
    pub horizontal_drag: f64,
    /// Slamming coefficient (on the plan area).
    pub slamming: f64,
}

/// Linear interpolation in the table `(x, y)` (ascending x), held at its
/// ends.
fn table(rows: &[(f64, f64)], x: f64) -> f64 {
    let (first, last) = (rows[0], rows[rows.len() - 1]);
    if x <= first.0 {
        return first.1;
    }
    if x >= last.0 {
        return last.1;
    }
    let i = rows.partition_point(|r| r.0 <= x);
    let ((x0, y0), (x1, y1)) = (rows[i - 1], rows[i]);
    y0 + (y1 - y0) * (x - x0) / (x1 - x0)
}

/// DNV-RP-H103 (2011) Table A-2, flat rectangular plate of sides a ≤ b
/// moving normal to itself: C_A against b/a, A = C_A·ρ·(π/4)·a²·b (∞:
/// the strip's 1.0 at b/a = 10⁹).
pub const RECTANGULAR_PLATE_ADDED_MASS: [(f64, f64); 14] = [
    (1.0, 0.579),
    (1.25, 0.642),
    (1.5, 0.690),
    (1.59, 0.704),
    (2.0, 0.757),
    (2.5, 0.801),
    (3.0, 0.830),
    (3.17, 0.840),
    (4.0, 0.872),
    (5.0, 0.897),
    (6.25, 0.917),
    (8.0, 0.934),
    (10.0, 0.947),
    (1e9, 1.0),
];

/// DNV-RP-H103 (2011) Table A-2, right circular cylinder of length b and
/// radius a moving across its axis: C_A against b/(2a), A = C_A·ρ·π·a²·b.
pub const CYLINDER_LATERAL_ADDED_MASS: [(f64, f64); 5] =
    [(1.2, 0.62), (2.5, 0.78), (5.0, 0.90), (9.0, 0.96), (1e9, 1.0)];

/// Drag of a square rod of length L and side D in flow along its length:
/// C_D against L/D (Hoerner, "Fluid-dynamic drag", 1965, as restated from
/// DNV-RP-H103's Table B-2; the flat plate's 1.16 at L/D → 0 is the first
/// row's 1.15).
pub const SQUARE_ROD_AXIAL_DRAG: [(f64, f64); 7] =
    [(1.0, 1.15), (1.5, 0.97), (2.0, 0.87), (2.5, 0.90), (3.0, 0.93), (4.0, 0.95), (5.0, 0.95)];

/// Drag of a circular cylinder of length L and diameter D in flow along
/// its axis: C_D against L/D (Hoerner, 1965, as DNV-RP-H103's Table B-2
/// restates it; unconfirmed against the RP's text).
pub const CYLINDER_AXIAL_DRAG: [(f64, f64); 5] = [(0.5, 1.15), (1.0, 0.90), (2.0, 0.85), (4.0, 0.87), (8.0, 0.99)];

/// The RP's estimate of a three-dimensional body's added mass from the
/// flat plate of its section normal to the motion (DNV-RP-H103 (2011)
/// §4.6.2): A = [1 + √((1 − λ²)/(2(1 + λ²)))]·A_plate, λ = √A_p/(h + √A_p),
/// A_p the plate's area and h the body's extent along the motion, kg per
/// kg of `plate`.
fn with_extent(plate: f64, area: f64, extent: f64) -> f64 {
    let lambda = area.sqrt() / (extent + area.sqrt());
    let l2 = lambda * lambda;
    (1.0 + ((1.0 - l2) / (2.0 * (1.0 + l2))).sqrt()) * plate
}

/// The added mass per unit density (m³) of a rectangular plate of sides
/// `a`, `b` moving normal to itself (Table A-2, [`RECTANGULAR_PLATE_ADDED_MASS`]).
fn plate_added_volume(a: f64, b: f64) -> f64 {
    let (a, b) = (a.min(b), a.max(b));
    table(&RECTANGULAR_PLATE_ADDED_MASS, b / a) * 0.25 * std::f64::consts::PI * a * a * b
}

impl HydroShape {
    /// The shape's default coefficients, from DNV-RP-H103 (April 2011)
    /// (docs/scenario.md's `[load.hydro]` gives each with its status):
    ///
    /// - added mass, box and cylinder: §4.6.2's body from the plate of its
    ///   section normal to the motion ([`with_extent`]): the plan (a
    ///   rectangular plate, Table A-2, or a disc, (8/3)·ρ·a³) with the height
    ///   in heave; horizontally the box normal to its larger vertical face
    ///   (the side area's), the cylinder Table A-2's lateral row; sphere 0.5 (Table A-2, exact);
    ///   each as a C_A on the shape's volume;
    /// - drag: a box as the square rod along the flow (Table B-2's
    ///   restatement of Hoerner, L/D the extent along the flow over the
    ///   side normal to it); a cylinder axially Hoerner's circular rod,
    ///   across 1.0 (a finite cylinder's, below the 2-D 1.2); a sphere 0.5
    ///   (subcritical). These are steady-flow values: the RP's simplified
    ///   method takes at least 2.5 in the wave zone (§4.3.8), which a case
    ///   sets itself (`drag_coefficient`);
    /// - slamming: 5.0 (§4.3.5: not less than 5, but 3 for smooth circular
    ///   cylinders, which none of these enters along its side).
    pub fn defaults(&self) -> HydroDefaults {
        let volume = self.volume();
        match *self {
            HydroShape::Box { length, width, height } => {
                let heave = with_extent(plate_added_volume(length, width), length * width, height);
                let (long, short) = (length.max(width), length.min(width));
                let sway = with_extent(plate_added_volume(long, height), long * height, short);
                HydroDefaults {
                    added_mass: heave / volume,
                    horizontal_added_mass: sway / volume,
                    drag: table(&SQUARE_ROD_AXIAL_DRAG, height / (length * width).sqrt()),
                    horizontal_drag: table(&SQUARE_ROD_AXIAL_DRAG, short / (long * height).sqrt()),
                    slamming: 5.0,
                }
            }
            HydroShape::Cylinder { diameter, height } => {
                let a = 0.5 * diameter;
                let plan = std::f64::consts::PI * a * a;
                let heave = with_extent(8.0 / 3.0 * a * a * a, plan, height);
                HydroDefaults {
                    added_mass: heave / volume,
                    horizontal_added_mass: table(&CYLINDER_LATERAL_ADDED_MASS, height / diameter),
                    drag: table(&CYLINDER_AXIAL_DRAG, height / diameter),
                    horizontal_drag: 1.0,
                    slamming: 5.0,
                }
            }
            HydroShape::Sphere { .. } => HydroDefaults {
                added_mass: 0.5,
                horizontal_added_mass: 0.5,
                drag: 0.5,
                horizontal_drag: 0.5,
                slamming: 5.0,
            },
        }
    }
}

/// The load in water (`[load.hydro]`): its body, the water's density and
/// still level, and the coefficients of its hydrodynamic forces
/// ([`crate::model::forces::hydro`]; defaults: [`HydroShape::defaults`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LoadHydro {
    /// The body.
    pub shape: HydroShape,
    /// The volume of water the load displaces fully submerged, m³ (less
    /// than the shape's for an open frame; `None`: the shape's volume).
    pub displaced_volume: Option<f64>,
    /// Vertical added mass coefficient C_A fully submerged: A₃₃ = C_A·ρ·V,
    /// V the shape's volume.
    pub added_mass_coefficient: f64,
    /// Horizontal added mass coefficient: A₁₁ = C_A,h·ρ·(the shape's volume).
    pub horizontal_added_mass_coefficient: f64,
    /// Drag coefficient for vertical flow, on the plan area A_p.
    pub drag_coefficient: f64,
    /// Drag coefficient for horizontal flow, on the side area.
    pub horizontal_drag_coefficient: f64,
    /// Slamming coefficient C_s of water entry, on the plan area.
    pub slamming_coefficient: f64,
    /// Water density ρ, kg/m³.
    pub density: f64,
    /// Height of still water, m (z in {0}).
    pub water_level: f64,
    /// Depth of the seabed below still water, m (`None`: no seabed). The
    /// load's bottom reaching it ends the run, logged as its landing
    /// ([`crate::model::EventLog::seabed_landing`]); the water's
    /// kinematics stay deep-water ones.
    #[serde(default)]
    pub water_depth: Option<f64>,
}

impl LoadHydro {
    /// Sea water's density, kg/m³ (DNV-RP-H103 (2011) §1.5's ρ_w).
    pub const SEA_WATER_DENSITY: f64 = 1025.0;

    /// The load of `shape` with the shape's default coefficients
    /// ([`HydroShape::defaults`]), sea water, still water at z = 0.
    pub fn of_shape(shape: HydroShape) -> Self {
        let d = shape.defaults();
        LoadHydro {
            shape,
            displaced_volume: None,
            added_mass_coefficient: d.added_mass,
            horizontal_added_mass_coefficient: d.horizontal_added_mass,
            drag_coefficient: d.drag,
            horizontal_drag_coefficient: d.horizontal_drag,
            slamming_coefficient: d.slamming,
            density: Self::SEA_WATER_DENSITY,
            water_level: 0.0,
            water_depth: None,
        }
    }

    /// Height of the seabed, m (z in {0}; `None`: no seabed).
    pub fn seabed(&self) -> Option<f64> {
        self.water_depth.map(|d| self.water_level - d)
    }

    /// The displaced volume fully submerged, m³.
    pub fn volume(&self) -> f64 {
        self.displaced_volume.unwrap_or_else(|| self.shape.volume())
    }

    /// The vertical added mass fully submerged, A₃₃ = C_A·ρ·V, kg (V the
    /// shape's volume).
    pub fn added_mass(&self) -> f64 {
        self.added_mass_coefficient * self.density * self.shape.volume()
    }

    /// The horizontal added mass fully submerged, A₁₁ = C_A,h·ρ·V, kg (V
    /// the shape's volume).
    pub fn horizontal_added_mass(&self) -> f64 {
        self.horizontal_added_mass_coefficient * self.density * self.shape.volume()
    }
}

/// Which integrator advances the equations of motion.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum IntegratorChoice {
    /// The paper's classical Runge–Kutta method with fixed step `step`, s.
    Rk4 {
        /// Step size h, s.
        step: f64,
    },
    /// Dormand–Prince 5(4) with error control and dense output.
    Adaptive {
        /// Relative tolerance.
        rtol: f64,
        /// Absolute tolerance (in the units of each state component).
        atol: f64,
    },
    /// Rosenbrock-W ROS34PW2 with error control: for the flexible crane,
    /// whose heavily damped structural modes make the equations stiff.
    Stiff {
        /// Relative tolerance.
        rtol: f64,
        /// Absolute tolerance.
        atol: f64,
    },
}

impl IntegratorChoice {
    /// Default relative tolerance of the adaptive integrator (`rtol`).
    pub const DEFAULT_RTOL: f64 = 1e-7;
    /// Default relative tolerance of the stiff integrator (`rtol`): peaks
    /// within 0.01 % on the flexible LC-2.
    pub const DEFAULT_STIFF_RTOL: f64 = 1e-4;
    /// Default absolute tolerance of both (`atol`).
    pub const DEFAULT_ATOL: f64 = 1e-9;
    /// Default RK4 step, s (`step_s`).
    pub const DEFAULT_RK4_STEP: f64 = 1e-4;
    /// Dormand–Prince with the default tolerances.
    pub const ADAPTIVE: IntegratorChoice =
        IntegratorChoice::Adaptive { rtol: Self::DEFAULT_RTOL, atol: Self::DEFAULT_ATOL };
    /// Rosenbrock-W with the default tolerances.
    pub const STIFF: IntegratorChoice =
        IntegratorChoice::Stiff { rtol: Self::DEFAULT_STIFF_RTOL, atol: Self::DEFAULT_ATOL };
    /// RK4 with the default step.
    pub const RK4: IntegratorChoice = IntegratorChoice::Rk4 { step: Self::DEFAULT_RK4_STEP };

    /// The default integrator of a crane divided into `structure`:
    /// [`IntegratorChoice::ADAPTIVE`] for the rigid crane,
    /// [`IntegratorChoice::STIFF`] when some member has elements.
    pub fn default_for(structure: &Discretization) -> IntegratorChoice {
        if structure.is_rigid() {
            Self::ADAPTIVE
        } else {
            Self::STIFF
        }
    }
}

/// Which formulation of Lagrange's equations evaluates A and e.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Formulation {
    /// Composite-rigid-body and recursive Newton–Euler algorithms
    /// (`crate::model::recursive`): cost linear in the number of bodies.
    #[default]
    Recursive,
    /// The paper's traces of products of transformation matrices
    /// (`crate::model::trace`, (3.7)–(3.26)): the reference.
    Trace,
}

/// Number of segments n of each flexible member (0: rigid), §3.2–3.4.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub struct Discretization {
    /// n₁, pedestal segments (three rotations each).
    pub pedestal: usize,
    /// n₃, A-frame segments (fore-aft bending only).
    pub a_frame: usize,
    /// n₄, boom segments (three rotations each).
    pub boom: usize,
}

impl Discretization {
    /// The rigid crane.
    pub const RIGID: Discretization = Discretization { pedestal: 0, a_frame: 0, boom: 0 };

    /// Whether every member is rigid.
    pub fn is_rigid(&self) -> bool {
        *self == Self::RIGID
    }
}

/// Settings of a run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RunSettings {
    /// End time, s (the run starts at t = 0).
    pub t_end: f64,
    /// Integrator and its parameters.
    pub integrator: IntegratorChoice,
    /// Interval between rows of the time series, s.
    pub output_interval: f64,
    /// Formulation of the equations of motion.
    pub formulation: Formulation,
}

impl RunSettings {
    /// Default interval between rows of the time series, s
    /// (`output_interval_s`), for runs at least as long.
    pub const DEFAULT_OUTPUT_INTERVAL: f64 = 0.002;

    /// The default output interval of a run of `t_end` seconds:
    /// [`RunSettings::DEFAULT_OUTPUT_INTERVAL`], or the whole run if it is
    /// shorter (a `t_end` that is not a positive number gets the constant).
    pub fn default_output_interval(t_end: f64) -> f64 {
        if t_end.is_finite() && t_end > 0.0 {
            Self::DEFAULT_OUTPUT_INTERVAL.min(t_end)
        } else {
            Self::DEFAULT_OUTPUT_INTERVAL
        }
    }
}

/// A load case: what the crane does and what moves it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LoadCase {
    /// Short name, e.g. "LC-2".
    pub name: String,
    /// Free text.
    pub description: String,
    /// Motion of the crane base {A}.
    pub base: RigidMotion,
    /// Motion of the supply vessel {D} (its rest position is the landing
    /// spot's frame origin).
    pub vessel: RigidMotion,
    /// Whether the vessel's rest position was placed with the load's
    /// resting point under the tip sheave at the boom's start (the case
    /// file's `vessel.rest_height_m`): its x and y follow the radius, and
    /// the case written back gives `rest_height_m` again, so that a new
    /// radius moves the deck. `false`: the rest position is as given.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub vessel_under_tip: bool,
    /// The supply vessel's deck, `[x_min, y_min, x_max, y_max]` in {D}, m:
    /// the load lands on the deck plane only over this rectangle (`None`:
    /// the deck plane is unbounded, the paper's §3.7).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub deck_area: Option<[f64; 4]>,
    /// The sea state that moves the vessel (and a floating base) through
    /// RAOs, about the rest positions of `vessel` and `base`, whose series
    /// are then empty.
    pub sea: Option<Sea>,
    /// The load.
    pub load: Load,
    /// Hoist drive.
    pub hoist: HoistDrive,
    /// Active heave compensation of the (kinematic) hoist, if fitted.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heave_compensation: Option<HeaveCompensation>,
    /// Nodes of the lumped hoist rope between the tip sheave and the hook
    /// (0: the falls are one massless spring; [`crate::model::rope_chain`]).
    #[serde(default)]
    pub rope_nodes: usize,
    /// What the anti-two-block limit does.
    pub two_block: TwoBlockAction,
    /// Slew angle rate profile, rad/s (kinematic slew).
    pub slew: SpeedProfile,
    /// Luffing winch rope speed profile, m/s (positive hauls rope in and
    /// raises the boom).
    pub luffing: SpeedProfile,
    /// Whether the shock absorber works; `false` locks the sheave at zero
    /// stroke.
    pub shock_absorber: bool,
    /// Flexible members: segments per member (all 0: the rigid crane).
    pub structure: Discretization,
    /// Where the boom stands at the start (its luffing angle ψ₀).
    #[serde(default)]
    pub boom: BoomStart,
    /// Run settings.
    pub run: RunSettings,
}

impl LoadCase {
    /// The motions of the crane base {A} and of the supply vessel {D} that
    /// the case prescribes: their series, or, with a sea state, the waves
    /// of its realisation through their RAOs (a base without RAOs keeps its
    /// series, which a fixed platform has none of); gravity `gravity` m/s²
    /// sets the waves' dispersion.
    pub fn motions(
        &self,
        gravity: f64,
    ) -> Result<(crate::excitation::FrameMotion, crate::excitation::FrameMotion), crate::excitation::RaoError> {
        use crate::excitation::{sea_motion, FrameMotion};
        let Some(sea) = &self.sea else {
            return Ok((FrameMotion::from(&self.base), FrameMotion::from(&self.vessel)));
        };
        let waves = sea.state.waves(gravity);
        let headings = sea.state.directions();
        let vessel = sea_motion(&self.vessel, &sea.vessel.table, &sea.vessel.origin, &waves, &headings, gravity)?;
        let base = match &sea.base {
            Some(raos) => sea_motion(&self.base, &raos.table, &raos.origin, &waves, &headings, gravity)?,
            None => FrameMotion::from(&self.base),
        };
        Ok((base, vessel))
    }

    /// The case's sea state ready to be previewed without the crane
    /// (`None` without one), with gravity `gravity` m/s².
    pub fn sea_motion(
        &self,
        gravity: f64,
    ) -> Result<Option<crate::excitation::SeaMotion>, crate::excitation::RaoError> {
        let Some(sea) = &self.sea else { return Ok(None) };
        let state = &sea.state;
        let (base, vessel) = self.motions(gravity)?;
        Ok(Some(crate::excitation::SeaMotion::new(
            state.density(crate::excitation::SeaMotion::SPECTRUM_POINTS),
            state.waves(gravity),
            &state.directions(),
            base,
            vessel,
            self.vessel.rest_position + sea.vessel.origin,
            self.load.resting_point,
            gravity,
        )))
    }

    /// The preview of the case's sea state (`None` without one) from t = 0
    /// to `duration` s every `interval` s, with gravity `gravity` m/s².
    pub fn sea_preview(
        &self,
        gravity: f64,
        duration: f64,
        interval: f64,
    ) -> Result<Option<crate::excitation::SeaPreview>, crate::excitation::RaoError> {
        Ok(self.sea_motion(gravity)?.map(|m| m.preview(duration, interval)))
    }
}

/// A crane and a load case together: everything a run needs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Scenario {
    /// The crane.
    pub crane: CraneDescription,
    /// The load case.
    pub case: LoadCase,
}
