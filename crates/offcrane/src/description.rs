//! The validated description of a crane and of a load case: plain data, SI
//! units, angles in radians.
//!
//! A [`CraneDescription`] says what the crane is (geometry, masses, ropes,
//! shock absorber, winch); a [`LoadCase`] says what happens to it (base and
//! vessel motion, drives, load, run length, numerics). Both are produced by
//! [`crate::scenario`] from TOML files and checked there; the model
//! ([`crate::model`]) is assembled from them and never reads files itself.
//!
//! Frames follow `reference-crane.md`: {0} inertial with z up; {A} the crane
//! base; {2} the slewing part (origin on the pedestal axis at the slew
//! bearing); {4} the boom (origin at the foot pin, x along the boom); {D} the
//! supply vessel. Points are given in the frame named in their doc comment.

use nalgebra::Vector3;

use crate::forces::shock_absorber::Characteristic;

/// The crane: structure, shock absorber, ropes and hoist winch.
#[derive(Debug, Clone, PartialEq)]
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
}

/// Vertical tube from the pedestal foot (origin of {A}) to the slew bearing.
#[derive(Debug, Clone, PartialEq)]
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
#[derive(Debug, Clone, PartialEq)]
pub struct KingFrame {
    /// Mass, kg.
    pub mass: f64,
    /// Centre of mass in {2}, m.
    pub centre_of_mass: Vector3<f64>,
    /// Central principal moments of inertia about axes parallel to {2}, kg·m².
    pub inertia: Vector3<f64>,
}

/// The A-frame: a vertical member on the slewing part.
#[derive(Debug, Clone, PartialEq)]
pub struct AFrame {
    /// Foot of the member in {2}, m. The apex (luffing rope sheave) is
    /// `height` above it.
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
#[derive(Debug, Clone, PartialEq)]
pub struct Boom {
    /// Foot pin in {2}, m.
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
#[derive(Debug, Clone, PartialEq)]
pub struct ShockAbsorber {
    /// Mass of the sheave with the cylinder's moving parts, kg.
    pub sheave_mass: f64,
    /// Sheave position at zero stroke in {4}, m. Stroke u moves it by −u
    /// along x of {4}.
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

/// The hoist rope: drum → guide sheave G → shock absorber sheave → G → tip
/// sheave → `falls` falls to the hook.
#[derive(Debug, Clone, PartialEq)]
pub struct HoistRope {
    /// Axial stiffness EA of one fall, N.
    pub ea: f64,
    /// Damping time, s: b = τ·c with c the current stiffness.
    pub damping_time: f64,
    /// Drum (rope leaving point) in {2}, m.
    pub drum: Vector3<f64>,
    /// Drum radius, m.
    pub drum_radius: f64,
    /// Guide sheave G in {4}, m.
    pub guide_sheave: Vector3<f64>,
    /// Boom tip sheave in {4}, m.
    pub tip_sheave: Vector3<f64>,
    /// Number of falls between the tip and the hook.
    pub falls: u32,
    /// Anti-two-block limit: the distance between the hook (the load point)
    /// and the tip sheave at which the limit switch trips, m.
    pub two_block_distance: f64,
}

/// The luffing rope: drum → A-frame apex sheave → `falls` falls to the
/// boom's bridle point.
#[derive(Debug, Clone, PartialEq)]
pub struct LuffingRope {
    /// Axial stiffness EA of one fall, N.
    pub ea: f64,
    /// Damping time, s: b = τ·c.
    pub damping_time: f64,
    /// Drum (rope leaving point) in {2}, m.
    pub drum: Vector3<f64>,
    /// Bridle point in {4}, m.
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
#[derive(Debug, Clone, PartialEq)]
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

/// One term A·sin(ω·t + φ) of a pseudo-harmonic series (3.2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Harmonic {
    /// Amplitude A, m for translations, rad for rotations.
    pub amplitude: f64,
    /// Circular frequency ω, rad/s.
    pub omega: f64,
    /// Phase φ, rad.
    pub phase: f64,
}

/// Prescribed motion of a rigid frame ({A} or {D}) in {0}:
/// ⁰T = Trans(p₀ + v·t + (x, y, z)) · Rz(yaw) · Ry(pitch) · Rx(roll), each of
/// the six coordinates a series (3.2).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RigidMotion {
    /// Position p₀ of the frame's origin at rest, in {0}, m.
    pub rest_position: Vector3<f64>,
    /// Uniform drift velocity v, m/s (a vessel under way). Zero for the
    /// paper's cases.
    pub velocity: Vector3<f64>,
    /// Series for surge, sway, heave (m) and roll, pitch, yaw (rad), in that
    /// order. An empty series is a coordinate at rest.
    pub series: [Vec<Harmonic>; 6],
}

/// A trapezoidal speed profile: the speed rises linearly from 0 at `start`
/// to `speed` at `start + ramp`, holds, and from `stop` (if any) falls
/// linearly to 0 at `stop + ramp`. The distance covered is
/// `speed·(stop − start)`.
#[derive(Debug, Clone, Copy, PartialEq)]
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

/// How the hoist winch is driven.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum HoistDrive {
    /// Kinematic: the hook speed (rope speed at the drum ÷ falls), m/s,
    /// follows the profile.
    Kinematic(SpeedProfile),
    /// Force-driven: drum inertia and the motor characteristic of
    /// [`WinchMotor`]; brake released at t = 0.
    Force,
}

/// What the anti-two-block limit does when the hook comes within
/// [`HoistRope::two_block_distance`] of the tip sheave.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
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
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LoadStart {
    /// Hanging in the air at static equilibrium. The hoist rope is paid out
    /// so that the hook hangs `below_tip` (m) under the tip sheave in the
    /// undeformed crane at the luffing rope's reference angle; `offset`
    /// (m, in {0}) is added to the load position after the equilibrium is
    /// found, to start a swing.
    InAir {
        /// Geometric hook distance below the tip sheave, m.
        below_tip: f64,
        /// Initial displacement from equilibrium, m, in {0}.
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

/// The load: a material point at the hook, hook block and rope included.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Load {
    /// Mass, kg.
    pub mass: f64,
    /// Resting point of the load (the hook) in {D}, m; its z is the height
    /// of the hook above the deck plane when the load rests on the deck.
    pub resting_point: Vector3<f64>,
    /// Initial case.
    pub start: LoadStart,
}

/// Which integrator advances the equations of motion.
#[derive(Debug, Clone, Copy, PartialEq)]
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

/// Which formulation of Lagrange's equations evaluates A and e.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Formulation {
    /// Composite-rigid-body and recursive Newton–Euler algorithms
    /// ([`crate::recursive`]): cost linear in the number of bodies.
    #[default]
    Recursive,
    /// The paper's traces of products of transformation matrices
    /// ([`crate::trace`], (3.7)–(3.26)): the reference.
    Trace,
}

/// Number of segments n of each flexible member (0: rigid), §3.2–3.4.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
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
#[derive(Debug, Clone, Copy, PartialEq)]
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

/// A load case: what the crane does and what moves it.
#[derive(Debug, Clone, PartialEq)]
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
    /// The load.
    pub load: Load,
    /// Hoist drive.
    pub hoist: HoistDrive,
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
    /// Run settings.
    pub run: RunSettings,
}

/// A crane and a load case together: everything a run needs.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// The crane.
    pub crane: CraneDescription,
    /// The load case.
    pub case: LoadCase,
}
