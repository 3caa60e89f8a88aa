//! The crane model assembled from a [`Scenario`]: the kinematic tree of the
//! structure, the ropes, the shock absorber, the load and the drives, with
//! the equations of motion A q̈ = F (3.38) as an [`OdeSystem`].
//!
//! Generalized coordinates, in this order:
//!
//! | coordinate | unit | present |
//! |---|---|---|
//! | pedestal sde rotations φx, φy, φz per segment (3.5) | rad | n₁ > 0 |
//! | A-frame sde rotations φy per segment (3.23) | rad | n₃ > 0 |
//! | ψ, luffing angle of the boom (3.25) | rad | always |
//! | boom sde rotations φx, φy, φz per segment (3.25) | rad | n₄ > 0 |
//! | u, shock absorber stroke | m | shock absorber working |
//! | x, y, z of the load in {0} (3.34) | m | always (slaved to the deck while the load rests on it) |
//! | x, y, z of each node of the lumped hoist rope, in {0}, from the tip down | m | `rope_nodes` > 0 ([`rope_chain`]) |
//! | α, hoist drum angle reeled in | rad | force-driven hoist |
//!
//! The state is y = [q, q̇]. The tree's coordinates (the structure's) get
//! their equations from `crate::model::recursive` (default) or
//! `crate::model::trace` (the paper's trace formulation); the load is a material point,
//! m q̈_L = F_rope − m g ẑ (3.35)–(3.36), or follows the deck while it rests
//! on it; the drum obeys J α̈ = M(α̇) − S·r.

use std::sync::Arc;

use nalgebra::{DMatrix, DVector, Vector3};

use crate::description::{
    Discretization, Formulation, HoistDrive, LoadCase, LoadStart, Scenario, ShockAbsorber, SpeedProfile,
    TwoBlockAction, WinchMotor,
};
use crate::excitation::{FrameMotion, WaterKinematics};
use crate::integrators::{Direction, OdeSystem};
use crate::kinematics::{apply, rigid_inverse, translation, Axis, Motion4};
use compensation::Compensator;
use forces::contact::LoadMode;
use forces::hydro::{HydroBody, HydroForce};
use forces::rope::{Anchor, PathPoint, Rope, RopeState};
use mrfem::{Member, MemberSpec, Section};
use recursive::RecursiveCache;
use rope_chain::RopeChain;
use trace::TreeCache;

// The structure as a tree of bodies, its flexible members, drives and
// force laws, the two formulations' kernels and Newton's method: the
// model's parts, not part of the API but for the force laws (and the few
// types the crane's accessors return, re-exported below).
pub(crate) mod bodies;
pub mod compensation;
pub(crate) mod drives;
pub mod forces;
pub(crate) mod mrfem;
pub(crate) mod recursive;
pub mod rope_chain;
pub(crate) mod statics;
pub(crate) mod trace;

mod analysis;
mod drawing;
mod equilibrium;
mod formulation;
mod load;
mod points;
mod stiff;

pub use analysis::{Linearization, Reactions};
pub use bodies::{Body, Joint, JointKind, PseudoInertia, Tree, TreeError, Variable};
pub use drawing::{Drawing, Point, RopeDrawing, Structure};
pub use drives::DriveState;
use formulation::Pass;
pub use mrfem::Spring;
use points::PointBuffers;
pub use statics::StaticsError;

/// Where each coordinate sits in q.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layout {
    /// Number of coordinates n (the state has 2n components).
    pub n: usize,
    /// Coordinates of the tree (the structure's sde rotations, ψ and, if
    /// working, u): 0..tree.
    pub tree: usize,
    /// Index of ψ.
    pub psi: usize,
    /// Index of u, if the shock absorber works.
    pub stroke: Option<usize>,
    /// Index of the load's x (y and z follow).
    pub load: usize,
    /// Index of the lumped hoist rope's first node's x (its y, z and the
    /// other nodes' x, y, z follow, from the tip down).
    pub rope: usize,
    /// Nodes of the lumped hoist rope (0: none).
    pub rope_nodes: usize,
    /// Index of the drum angle, if the hoist is force-driven.
    pub drum: Option<usize>,
}

impl Layout {
    /// Index of the x of the hoist rope's lower end from the tip: the
    /// lumped rope's first node, or the load.
    pub fn hoist_end(&self) -> usize {
        if self.rope_nodes > 0 {
            self.rope
        } else {
            self.load
        }
    }
}

/// Indices of the event functions of [`CraneModel`].
pub mod event {
    /// Hoist rope taut indicator (taut ↔ slack).
    pub const HOIST_ROPE: usize = 0;
    /// Luffing rope taut indicator.
    pub const LUFFING_ROPE: usize = 1;
    /// Δmax − u: the shock absorber bottoms out.
    pub const BOTTOMING: usize = 2;
    /// Load contact: height above the deck in the air, normal support force
    /// while resting.
    pub const CONTACT: usize = 3;
    /// Rated speed − drum speed: the motor characteristic's corner.
    pub const MOTOR: usize = 4;
    /// Hook-to-tip-sheave distance − the anti-two-block distance.
    pub const TWO_BLOCK: usize = 5;
    /// End of the kinematic hoist's deceleration after a two-block trip.
    pub const HOIST_STOPPED: usize = 6;
    /// Depth of the load's bottom below the water surface: it enters or
    /// leaves the water.
    pub const WATER_LINE: usize = 7;
    /// That depth − the slamming depth: the corner of the added mass
    /// ([`crate::model::forces::hydro`]).
    pub const SLAM_DEPTH: usize = 8;
    /// That depth − the body's height: fully submerged, or breaking the
    /// surface.
    pub const SUBMERGED: usize = 9;
    /// Height of the load's bottom above the seabed: it lands there (the
    /// run ends).
    pub const SEABED: usize = 10;
    /// Number of event functions.
    pub const COUNT: usize = 11;
}

/// Everything the model computes at one instant besides q̈.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Evaluation {
    /// Time, s.
    pub t: f64,
    /// Hoist rope.
    pub hoist: RopeState,
    /// Luffing rope.
    pub luffing: RopeState,
    /// Luffing angle ψ, rad.
    pub psi: f64,
    /// Shock absorber stroke u, m (0 when locked).
    pub stroke: f64,
    /// Stroke rate, m/s.
    pub stroke_rate: f64,
    /// Force of the shock absorber element (characteristic, damper, stop), N.
    pub shock_absorber_force: f64,
    /// Load position in {0}, m.
    pub load_position: Vector3<f64>,
    /// Load velocity in {0}, m/s.
    pub load_velocity: Vector3<f64>,
    /// Force of the hoist rope's falls on the load, N.
    pub rope_force_on_load: Vector3<f64>,
    /// Force the deck exerts on the load (zero in the air), N.
    pub support_force: Vector3<f64>,
    /// Deck normal in {0}.
    pub deck_normal: Vector3<f64>,
    /// Position, velocity and acceleration of the deck point under the
    /// load (its resting point while resting), {0}.
    pub deck_point: (Vector3<f64>, Vector3<f64>, Vector3<f64>),
    /// Height of the load above its resting plane on the deck, m.
    pub height_above_deck: f64,
    /// Whether the load is over the deck's area (always, on an unbounded
    /// deck, and while it rests there).
    pub over_deck: bool,
    /// Boom tip sheave position in {0}, m.
    pub tip: Vector3<f64>,
    /// Drum speed, rad/s (force-driven hoist), else the kinematic drum speed.
    pub drum_speed: f64,
    /// Motor torque at the drum, N·m (force-driven hoist).
    pub motor_torque: f64,
    /// The water's forces on the load (all zero out of the water).
    pub hydro: HydroForce,
    /// The hook's travel the hoist drive commands, up positive, m: the
    /// kinematic profile's, or the drum's rope reeled in over the falls.
    pub hoist_travel: f64,
    /// The active heave compensator's payout at the hook, m (positive
    /// lowers the hook; 0 without one).
    pub compensation_payout: f64,
}

/// A landing of the load on the deck.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Landing {
    /// Time, s.
    pub t_s: f64,
    /// Speed of the load towards the deck relative to the deck, m/s.
    pub relative_speed_m_s: f64,
}

impl Evaluation {
    /// Distance from the hook (the load point) to the tip sheave, m: the
    /// anti-two-block limit's measure (not needed by the right-hand side).
    pub fn hook_to_tip(&self) -> f64 {
        (self.tip - self.load_position).norm()
    }
}

/// A trip of the anti-two-block limit.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TwoBlockTrip {
    /// Time, s.
    pub t_s: f64,
    /// Hook-to-tip-sheave distance at the trip, m.
    pub distance_m: f64,
    /// What the limit did (`"stop_hoist"` or `"end_run"` in JSON).
    pub action: TwoBlockAction,
}

/// The kinematic hoist braking to rest after a two-block trip: its speed
/// falls linearly from `speed` at `t` to 0 over `duration`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Braking {
    t: f64,
    position: f64,
    speed: f64,
    duration: f64,
}

impl Braking {
    fn state(&self, t: f64) -> DriveState {
        let s = (t - self.t).clamp(0.0, self.duration);
        if self.duration <= 0.0 {
            return DriveState { position: self.position, speed: 0.0, acceleration: 0.0 };
        }
        let decelerating = t - self.t < self.duration;
        DriveState {
            position: self.position + self.speed * (s - 0.5 * s * s / self.duration),
            speed: self.speed * (1.0 - s / self.duration),
            acceleration: if decelerating { -self.speed / self.duration } else { 0.0 },
        }
    }
}

/// What happened during a run, as the model saw it.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct EventLog {
    /// First time the hoist rope went taut, s.
    pub first_taut: Option<f64>,
    /// Times at which the hoist rope went slack, s (with a lumped rope:
    /// its top spring or any segment below it).
    pub slack: Vec<f64>,
    /// Times of lift-off from the deck, s.
    pub lift_offs: Vec<f64>,
    /// Landings (re-hits) on the deck.
    pub landings: Vec<Landing>,
    /// Times at which the shock absorber bottomed out, s.
    pub bottoming: Vec<f64>,
    /// The anti-two-block trip, if the hook came that close to the tip.
    pub two_block: Option<TwoBlockTrip>,
    /// Times at which the load's bottom entered the water, s.
    pub water_entries: Vec<f64>,
    /// Times at which the load's bottom left the water, s.
    pub water_exits: Vec<f64>,
    /// Times at which the load became fully submerged, s.
    pub submersions: Vec<f64>,
    /// The load's landing on the seabed ([`crate::description::LoadHydro::water_depth`]),
    /// which ends the run: its time and downward speed.
    pub seabed_landing: Option<Landing>,
    /// Events beyond [`EventLog::MAX_LISTED`] of their kind, counted but not
    /// listed (so that a run's memory does not grow with its length).
    pub unlisted: usize,
}

impl EventLog {
    /// Most events of one kind (slack, lift-off, landing, bottoming) listed.
    pub const MAX_LISTED: usize = 10_000;

    /// Appends `entry` to `list` unless it holds [`EventLog::MAX_LISTED`]
    /// already; then counts it in `unlisted`.
    pub(crate) fn record<T>(list: &mut Vec<T>, unlisted: &mut usize, entry: T) {
        if list.len() < Self::MAX_LISTED {
            list.push(entry);
        } else {
            *unlisted += 1;
        }
    }
}

/// Energy of the system, J.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Energy {
    /// Kinetic energy of the bodies, the load (with its added mass in
    /// water) and the drum.
    pub kinetic: f64,
    /// Potential energy of gravity (and of a load's buoyancy in still
    /// water).
    pub gravity: f64,
    /// Elastic energy of the ropes and the shock absorber.
    pub elastic: f64,
}

impl Energy {
    /// The total.
    pub fn total(&self) -> f64 {
        self.kinetic + self.gravity + self.elastic
    }
}

/// Why a model cannot be built or started.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// The description does not make a valid tree.
    #[error("invalid kinematic tree: {0}")]
    Tree(#[from] TreeError),
    /// The static equilibrium was not found.
    #[error("initial static equilibrium: {0}")]
    Statics(#[from] StaticsError),
    /// The initial state is not physical.
    #[error("initial state: {0}")]
    Initial(String),
    /// A case run on a crane built for other structural choices.
    #[error("case does not fit the crane: {0}")]
    Mismatch(String),
    /// The sea state cannot move a vessel through its RAOs (a frequency or
    /// heading outside its table).
    #[error("sea state: {0}")]
    Sea(#[from] crate::excitation::RaoError),
    /// The case's boom angle or working radius is out of the crane's reach.
    #[error("boom: {0}")]
    Boom(#[from] crate::description::BoomError),
}

fn working(on: bool) -> String {
    if on { "working" } else { "locked" }.to_string()
}

/// The scratch of a run's evaluations: the two formulations' caches, the
/// buffers of the generalized forces, the rope points and the W-solve, and
/// the last evaluation with its state (reused when the events are asked
/// for at the point of the last right-hand side, every step end).
#[derive(Debug, Clone)]
struct Workspace {
    trace: TreeCache,
    recursive: RecursiveCache,
    last: Evaluation,
    last_y: Vec<f64>,
    last_valid: bool,
    /// Whether the articulated-body algorithm ran on the last evaluation
    /// (its articulated inertias, bias forces and accelerations give the
    /// joint forces).
    articulated: bool,
    a: DMatrix<f64>,
    b: DVector<f64>,
    e: Vec<f64>,
    q_force: Vec<f64>,
    qdd: Vec<f64>,
    inputs: [DriveState; 1],
    hoist: PointBuffers,
    luffing: PointBuffers,
    /// The W-method's prepared solve (`stiff.rs`).
    w: stiff::StiffSolve,
    /// The lumped rope's segments at the last evaluation, from the tip
    /// down (empty without one), and its nodes' mass, kg.
    chain: Vec<RopeState>,
    node_mass: f64,
}

/// How the hoist is driven, as far as the crane's build is concerned: a
/// force-driven hoist has the drum angle as a coordinate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum HoistKind {
    /// The hook speed follows a profile ([`HoistDrive::Kinematic`]).
    Kinematic,
    /// Drum inertia and the winch motor ([`HoistDrive::Force`]).
    Force,
}

/// The choices of a load case that a [`Crane`] is built for, beyond its
/// crane description: the element counts of the flexible members, the
/// shock absorber working or locked, where the boom starts (its luffing
/// rope is unstretched there) and the hoist's kind. Two cases with the same
/// build (and crane description) run on one crane; a case runs on a crane
/// only if its build is the crane's ([`CraneModel::for_case`]), and a
/// sweep's crane cache is keyed by it.
///
/// Equality and hashing compare the boom start's number by its bits, so
/// that `Eq` and `Hash` agree (a validated boom start is a positive finite
/// angle or radius).
#[derive(Debug, Clone, Copy)]
pub struct CraneBuild {
    /// Segments of the pedestal, A-frame and boom (0: rigid).
    pub structure: Discretization,
    /// The shock absorber works (its stroke is a coordinate) or is locked.
    pub shock_absorber: bool,
    /// Where the boom starts: the crane's reference angle, an angle (rad)
    /// or a working radius (m).
    pub boom: crate::description::BoomStart,
    /// How the hoist is driven.
    pub hoist: HoistKind,
    /// Nodes of the lumped hoist rope (0: none).
    pub rope_nodes: usize,
}

impl CraneBuild {
    /// The build that `case` asks for.
    pub fn of(case: &LoadCase) -> Self {
        let hoist = match case.hoist {
            HoistDrive::Force => HoistKind::Force,
            HoistDrive::Kinematic(_) => HoistKind::Kinematic,
        };
        CraneBuild {
            structure: case.structure,
            shock_absorber: case.shock_absorber,
            boom: case.boom,
            hoist,
            rope_nodes: case.rope_nodes,
        }
    }

    /// The fields compared by `==` and hashed.
    fn key(&self) -> (Discretization, bool, (u8, u64), HoistKind, usize) {
        (self.structure, self.shock_absorber, self.boom_key(), self.hoist, self.rope_nodes)
    }

    /// The boom start's kind and its number's bits.
    fn boom_key(&self) -> (u8, u64) {
        use crate::description::BoomStart;
        match self.boom {
            BoomStart::Reference => (0, 0),
            BoomStart::Angle(a) => (1, a.to_bits()),
            BoomStart::Radius(r) => (2, r.to_bits()),
        }
    }

    /// What differs between this build (the crane's) and `asked` (a
    /// case's), in words: the first difference found.
    fn difference(&self, asked: &CraneBuild) -> String {
        let say = |what: &str, built: String, asked: String| {
            format!("the crane was built with {what} {built}, the case asks for {asked}")
        };
        let kind = |k: HoistKind| match k {
            HoistKind::Force => "a force-driven hoist".to_string(),
            HoistKind::Kinematic => "a kinematic hoist".to_string(),
        };
        if self.structure != asked.structure {
            say("elements", format!("{:?}", self.structure), format!("{:?}", asked.structure))
        } else if self.shock_absorber != asked.shock_absorber {
            say("the shock absorber", working(self.shock_absorber), working(asked.shock_absorber))
        } else if self.boom_key() != asked.boom_key() {
            say("the boom start", format!("{:?}", self.boom), format!("{:?}", asked.boom))
        } else if self.rope_nodes != asked.rope_nodes {
            say("hoist rope nodes", self.rope_nodes.to_string(), asked.rope_nodes.to_string())
        } else {
            format!("the crane was built for {}, the case asks for {}", kind(self.hoist), kind(asked.hoist))
        }
    }
}

impl PartialEq for CraneBuild {
    fn eq(&self, other: &Self) -> bool {
        self.key() == other.key()
    }
}

impl Eq for CraneBuild {}

impl std::hash::Hash for CraneBuild {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        self.key().hash(state);
    }
}

/// The assembled crane: the kinematic tree of its structure with its
/// spring-damping elements, the reeving of the hoist and luffing ropes, the
/// shock absorber and the winch, built once from a crane description and
/// the [`CraneBuild`] of a load case. It is `Send + Sync`: many runs
/// ([`CraneModel`]) on many threads share one through an [`Arc`].
///
/// Its description of the crane is read-only. It also holds one cache,
/// behind a mutex: the static equilibria of the structure with a load
/// resting on the deck, by the base's pose at t = 0 and the formulation,
/// which every run that starts so would otherwise find anew by Newton's
/// method. A run takes an equilibrium from it bit for bit as it would have
/// found it, so runs on a shared crane equal runs on fresh ones
/// (`one_shared_crane_on_many_threads_equals_fresh_models` in
/// `tests/integration/api.rs` compares their samples, summaries and event
/// logs).
#[derive(Debug, Clone)]
pub struct Crane {
    name: String,
    gravity: f64,
    tree: Tree,
    layout: Layout,
    king: usize,
    boom_root: usize,
    tip: (usize, Vector3<f64>),
    springs: Vec<Spring>,
    /// The pedestal, A-frame and boom as built.
    members: [Member; 3],
    /// The far end of each member: its element and the point in it.
    member_ends: [(usize, Vector3<f64>); 3],
    /// The luffing angle ψ₀ the crane starts at, rad: its luffing rope is
    /// unstretched there with the structure undeformed.
    psi_ref: f64,
    motor: WinchMotor,
    two_block_distance: f64,
    drum_radius: f64,
    hoist_falls: f64,
    hoist_rope: Rope,
    /// The lumped hoist rope, if the case asks for nodes.
    rope_chain: Option<RopeChain>,
    luffing_rope: Rope,
    /// Unstretched length of the luffing rope: its length at the start
    /// angle ψ₀ with the structure undeformed, m.
    luffing_unstretched0: f64,
    shock_absorber: ShockAbsorber,
    /// The case's choices it was built for.
    build: CraneBuild,
    /// The static equilibria of the structure with the hoist rope
    /// disengaged (a load starting on the deck), by the base's pose at
    /// t = 0 and the formulation: found once and shared by every run on
    /// this crane, since they depend on nothing else
    /// ([`CraneModel::initial_state`]).
    deck_equilibria: Arc<std::sync::Mutex<Vec<DeckEquilibrium>>>,
}

/// A static equilibrium of the structure with the hoist rope disengaged:
/// the base's pose at t = 0 (its matrix's bits) and the formulation it
/// holds for, the free coordinates and the Newton iterations that found
/// them.
#[derive(Debug, Clone)]
struct DeckEquilibrium {
    base_pose: [u64; 16],
    formulation: Formulation,
    x: Vec<f64>,
    iterations: usize,
}

/// A crane in one run: the shared, constant [`Crane`], what the run is
/// given ([`RunInputs`]: motions, drives, load, formulation), the run's
/// discrete state ([`RunState`]: the load's mode, braking, the drum held,
/// the event log so far) and the scratch of its evaluations (the two
/// formulations' caches, the workspaces, the last evaluation). It is the
/// [`OdeSystem`] in the state y = [q, q̇] that the integrators step: the
/// continuous state is the integrator's, the discrete state the model's,
/// and the two together are a run's state ([`crate::Simulation::snapshot`]).
/// The scratch never carries anything from one step to the next that the
/// results depend on.
#[derive(Debug, Clone)]
pub struct CraneModel {
    crane: Arc<Crane>,
    given: RunInputs,
    state: RunState,
    ws: Workspace,
}

/// What a run is given by its load case, constant for the run: the motion
/// of the base {A} and of the supply vessel {D} (the sea's realisation
/// included), the slew, luffing and hoist drives, the anti-two-block
/// action, the load and the formulation of the equations.
#[derive(Debug, Clone)]
pub struct RunInputs {
    /// The formulation of the structure's equations, chosen once for the run.
    pub formulation: Formulation,
    /// Motion of the crane base {A}.
    pub base: FrameMotion,
    /// Motion of the supply vessel {D}.
    pub vessel: FrameMotion,
    /// Slew angle rate profile, rad/s.
    pub slew: SpeedProfile,
    /// Luffing winch rope speed profile, m/s.
    pub luffing: SpeedProfile,
    /// The hoist drive.
    pub hoist: HoistDrive,
    /// What the anti-two-block limit does.
    pub two_block: TwoBlockAction,
    /// The load's mass, kg.
    pub load_mass: f64,
    /// The load's resting point in {D}, m.
    pub resting_point: Vector3<f64>,
    /// The deck's area `[x_min, y_min, x_max, y_max]` in {D}, m (`None`:
    /// unbounded, [`LoadCase::deck_area`]).
    pub deck_area: Option<[f64; 4]>,
    /// How the load starts.
    pub load_start: LoadStart,
    /// The load's body in water and the water it meets (`None`: no water
    /// acts on the load, [`crate::description::Load::hydro`]).
    pub water: Option<(HydroBody, WaterKinematics)>,
    /// Height of the seabed in {0}, m (`None`: no seabed,
    /// [`crate::description::LoadHydro::seabed`]).
    pub seabed: Option<f64>,
    /// The active heave compensator's payout over the run (`None`: none
    /// fitted, [`LoadCase::heave_compensation`]).
    pub compensation: Option<Arc<Compensator>>,
}

/// The discrete state of a run: what changes at the events (and once at
/// the start), beside the continuous state y = [q, q̇] that the integrator
/// holds. Plain data; a copy restores the run's discrete state exactly.
#[derive(Debug, Clone, PartialEq)]
pub struct RunState {
    /// The load in the air, resting on the deck or fixed to it.
    pub mode: LoadMode,
    /// After a two-block trip: the kinematic hoist's deceleration.
    braking: Option<Braking>,
    /// After a two-block trip: the force-driven hoist's drum is held.
    pub drum_held: bool,
    /// The run is over (a two-block trip that ends it).
    pub finished: bool,
    /// The hoist rope's unstretched length at t = 0, m (set by the initial
    /// equilibrium).
    pub hoist_unstretched0: f64,
    /// With a lumped rope: the unstretched length of the rope above the
    /// falls, U_top of [`rope_chain`], m (set by the initial equilibrium).
    pub hoist_top0: f64,
    /// Whether the hoist rope carries load (not while the initial
    /// equilibrium of a load on the deck is found).
    pub hoist_engaged: bool,
    /// What happened so far.
    pub log: EventLog,
}

/// The initial state of a run and how it was found.
#[derive(Debug, Clone, PartialEq)]
pub struct InitialState {
    /// y = [q, q̇] at t = 0.
    pub y: Vec<f64>,
    /// Newton iterations of the static equilibrium.
    pub newton_iterations: usize,
    /// Static hook load of the hanging load m·g, N (the reference of the
    /// dynamic factor).
    pub static_hook_load: f64,
}

impl Crane {
    /// Assembles the crane of `scenario`: its crane description with the
    /// case's element counts, shock absorber (working or locked), boom start
    /// angle ψ₀ (the luffing rope is unstretched there) and hoist kind
    /// (kinematic or force-driven); the case's drives, motions and load
    /// are for [`CraneModel::for_case`].
    pub fn new(scenario: &Scenario) -> Result<Self, ModelError> {
        let crane = &scenario.crane;
        let case = &scenario.case;
        let psi0 = crane.start_angle(case.boom)?;
        let nd = case.structure;
        let tau = crane.structural_damping_time;
        let sa = &crane.shock_absorber;
        let mut tree = Tree::new();
        let mut next = 0;

        let p = &crane.pedestal;
        let pedestal = mrfem::build(
            &mut tree,
            &MemberSpec {
                name: "pedestal".into(),
                parent: None,
                placement: nalgebra::Matrix4::identity(),
                root: (JointKind::Fixed, Variable::None),
                axis: Axis::Z,
                length: p.height,
                mass: p.mass,
                section: Section::Tube(p.radius),
                elements: nd.pedestal,
                rigidity: [Some(p.bending_stiffness), Some(p.bending_stiffness), Some(p.torsional_stiffness)],
                damping_time: tau,
            },
            &mut next,
        )?;
        let top = p.height - pedestal.starts.last().copied().unwrap_or(0.0);
        let k = &crane.king;
        let king = tree.add(Body {
            name: "king".into(),
            parent: Some(pedestal.last()),
            joint: Joint {
                placement: translation(&Vector3::new(0.0, 0.0, top)),
                kind: JointKind::Revolute { axis: Axis::Z, sign: 1.0 },
                variable: Variable::Input(0),
            },
            inertia: PseudoInertia::from_central(
                k.mass,
                &k.centre_of_mass,
                &nalgebra::Matrix3::from_diagonal(&k.inertia),
            ),
        })?;
        let af = &crane.a_frame;
        let a_frame = mrfem::build(
            &mut tree,
            &MemberSpec {
                name: "a_frame".into(),
                parent: Some(king),
                placement: translation(&af.foot),
                root: (JointKind::Fixed, Variable::None),
                axis: Axis::Z,
                length: af.height,
                mass: af.mass,
                section: Section::Gyration(af.radius_of_gyration),
                elements: nd.a_frame,
                rigidity: [None, Some(af.bending_stiffness), None],
                damping_time: tau,
            },
            &mut next,
        )?;
        let psi = next;
        next += 1;
        let bm = &crane.boom;
        let boom = mrfem::build(
            &mut tree,
            &MemberSpec {
                name: "boom".into(),
                parent: Some(king),
                placement: translation(&bm.foot_pin),
                root: (JointKind::Revolute { axis: Axis::Y, sign: -1.0 }, Variable::Coordinate(psi)),
                axis: Axis::X,
                length: bm.length,
                mass: bm.mass,
                section: Section::Gyration(bm.radius_of_gyration),
                elements: nd.boom,
                rigidity: [
                    Some(bm.torsional_stiffness),
                    Some(bm.bending_stiffness_luffing),
                    Some(bm.bending_stiffness_slewing),
                ],
                damping_time: tau,
            },
            &mut next,
        )?;
        // The shock absorber slides on the boom element that holds its rest position.
        let (sa_body, sa_local) = boom.locate(&sa.rest_position);
        let stroke = case.shock_absorber.then(|| {
            next += 1;
            next - 1
        });
        let sheave_point = if let Some(u) = stroke {
            let sheave = tree.add(Body {
                name: "sheave".into(),
                parent: Some(sa_body),
                joint: Joint {
                    placement: translation(&sa_local),
                    kind: JointKind::Prismatic { axis: Axis::X, sign: -1.0 },
                    variable: Variable::Coordinate(u),
                },
                inertia: PseudoInertia::point_mass(sa.sheave_mass, &Vector3::zeros()),
            })?;
            PathPoint { anchor: Anchor::Body(sheave), local: Vector3::zeros() }
        } else {
            // Locked: the sheave's mass rides on its element at zero stroke.
            tree.add_inertia(sa_body, &PseudoInertia::point_mass(sa.sheave_mass, &sa_local));
            PathPoint { anchor: Anchor::Body(sa_body), local: sa_local }
        };
        let tree_n = next;
        let force_hoist = matches!(case.hoist, HoistDrive::Force);
        let nodes = case.rope_nodes;
        let layout = Layout {
            n: tree_n + 3 + 3 * nodes + usize::from(force_hoist),
            tree: tree_n,
            psi,
            stroke,
            load: tree_n,
            rope: tree_n + 3,
            rope_nodes: nodes,
            drum: force_hoist.then_some(tree_n + 3 + 3 * nodes),
        };

        let hr = &crane.hoist_rope;
        let on_boom = |p: &Vector3<f64>| {
            let (b, local) = boom.locate(p);
            PathPoint { anchor: Anchor::Body(b), local }
        };
        let hoist_rope = Rope {
            points: vec![
                PathPoint { anchor: Anchor::Body(king), local: hr.drum },
                on_boom(&hr.guide_sheave),
                sheave_point,
                on_boom(&hr.guide_sheave),
                on_boom(&hr.tip_sheave),
                PathPoint { anchor: Anchor::Load, local: Vector3::zeros() },
            ],
            falls: vec![1.0, 1.0, 1.0, 1.0, f64::from(hr.falls)],
            ea: hr.ea,
            damping_time: hr.damping_time,
        };
        let lr = &crane.luffing_rope;
        let apex = a_frame.locate(&Vector3::new(0.0, 0.0, af.height));
        let luffing_rope = Rope {
            points: vec![
                PathPoint { anchor: Anchor::Body(king), local: lr.drum },
                PathPoint { anchor: Anchor::Body(apex.0), local: apex.1 },
                on_boom(&lr.bridle),
            ],
            falls: vec![1.0, f64::from(lr.falls)],
            ea: lr.ea,
            damping_time: lr.damping_time,
        };
        let tip = boom.locate(&hr.tip_sheave);
        let springs: Vec<Spring> =
            pedestal.springs.iter().chain(&a_frame.springs).chain(&boom.springs).copied().collect();
        let boom_root = boom.elements[0];

        let mut crane = Crane {
            name: crane.name.clone(),
            gravity: crane.gravity,
            tree,
            layout,
            king,
            boom_root,
            tip,
            springs,
            member_ends: [
                pedestal.locate(&Vector3::new(0.0, 0.0, p.height)),
                apex,
                boom.locate(&Vector3::new(bm.length, 0.0, 0.0)),
            ],
            members: [pedestal, a_frame, boom],
            psi_ref: psi0,
            motor: crane.hoist_winch.clone(),
            two_block_distance: hr.two_block_distance,
            drum_radius: hr.drum_radius,
            hoist_falls: f64::from(hr.falls),
            rope_chain: (nodes > 0).then_some(RopeChain {
                nodes,
                falls: f64::from(hr.falls),
                mass_per_length: hr.mass_per_length,
            }),
            hoist_rope,
            luffing_rope,
            luffing_unstretched0: f64::INFINITY,
            shock_absorber: sa.clone(),
            build: CraneBuild::of(case),
            deck_equilibria: Arc::default(),
        };
        // Luffing rope: unstretched at the start angle ψ₀, structure undeformed.
        // The rope runs within the crane: where only the vessel floats on a
        // sea, the probe leaves the sea out (the base moves as it does with
        // it) and so does not synthesise the sea's waves.
        let without_sea;
        let probe_case = match &case.sea {
            Some(sea) if sea.base.is_none() => {
                without_sea = LoadCase { sea: None, ..case.clone() };
                &without_sea
            }
            _ => case,
        };
        let mut probe = CraneModel::for_case(Arc::new(crane.clone()), probe_case)?;
        let mut y = vec![0.0; 2 * layout.n];
        y[layout.psi] = psi0;
        probe.evaluate_as(probe.pass().frozen(), 0.0, &y);
        crane.luffing_unstretched0 = probe.ws.last.luffing.length;
        Ok(crane)
    }

    /// Where the coordinates sit in q.
    pub fn layout(&self) -> Layout {
        self.layout
    }

    /// The kinematic tree of the structure.
    pub fn tree(&self) -> &Tree {
        &self.tree
    }

    /// The springs of the structure's spring-damping elements.
    pub fn springs(&self) -> &[Spring] {
        &self.springs
    }

    /// The element counts of the pedestal, A-frame and boom it was built with.
    pub fn structure(&self) -> Discretization {
        self.build.structure
    }

    /// The case's choices it was built for.
    pub fn build(&self) -> CraneBuild {
        self.build
    }

    /// Whether the shock absorber works (it has its stroke coordinate).
    pub fn has_shock_absorber(&self) -> bool {
        self.layout.stroke.is_some()
    }

    /// Whether the hoist is force-driven (the drum angle is a coordinate).
    pub fn has_force_hoist(&self) -> bool {
        self.layout.drum.is_some()
    }

    /// The crane's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Gravitational acceleration, m/s².
    pub fn gravity(&self) -> f64 {
        self.gravity
    }

    /// The shock absorber's parameters.
    pub fn shock_absorber(&self) -> &ShockAbsorber {
        &self.shock_absorber
    }

    /// Unstretched length of the luffing rope, m.
    pub fn luffing_unstretched(&self) -> f64 {
        self.luffing_unstretched0
    }

    /// How many static equilibria with the hoist rope disengaged (a load
    /// starting on the deck) runs on this crane have found and shared: one
    /// per base pose at t = 0 and formulation.
    pub fn deck_equilibria(&self) -> usize {
        self.deck_equilibria.lock().map_or(0, |l| l.len())
    }

    /// The luffing angle ψ₀ it was built to start at, rad
    /// ([`crate::description::BoomStart`]).
    pub fn start_angle(&self) -> f64 {
        self.psi_ref
    }
}

impl CraneModel {
    /// Assembles the model of `scenario` (no equilibrium yet: see
    /// [`CraneModel::initial_state`]): a new [`Crane`] in a run of the
    /// scenario's case.
    pub fn new(scenario: &Scenario) -> Result<Self, ModelError> {
        Self::for_case(Arc::new(Crane::new(scenario)?), &scenario.case)
    }

    /// A run of `case` on the shared `crane`: the case's motions, drives,
    /// load and formulation; its element counts, shock absorber setting,
    /// boom start and hoist kind must be those the crane was built with.
    pub fn for_case(crane: Arc<Crane>, case: &LoadCase) -> Result<Self, ModelError> {
        let asked = CraneBuild::of(case);
        if asked != crane.build {
            return Err(ModelError::Mismatch(crane.build.difference(&asked)));
        }
        let layout = crane.layout;
        let tree_n = layout.tree;
        let recursive = RecursiveCache::new(&crane.tree);
        let ws = Workspace {
            trace: TreeCache::new(&crane.tree),
            w: stiff::StiffSolve::new(&crane, &recursive),
            recursive,
            last: Evaluation::default(),
            last_y: vec![0.0; 2 * layout.n],
            last_valid: false,
            articulated: false,
            // Sized when first used (the trace formulation, the linearisation).
            a: DMatrix::zeros(0, 0),
            b: DVector::zeros(tree_n),
            e: vec![0.0; tree_n],
            q_force: vec![0.0; layout.n],
            qdd: vec![0.0; layout.n],
            inputs: [DriveState::default()],
            hoist: PointBuffers::new(&crane.hoist_rope, layout.n),
            luffing: PointBuffers::new(&crane.luffing_rope, layout.n),
            chain: vec![RopeState::default(); layout.rope_nodes],
            node_mass: 0.0,
        };
        let (base, vessel) = case.motions(crane.gravity())?;
        let mode = match case.load.start {
            LoadStart::InAir { .. } => LoadMode::Air,
            LoadStart::OnDeck { .. } => LoadMode::Resting(case.load.resting_point),
            LoadStart::FixedToDeck { .. } => LoadMode::Fixed(case.load.resting_point),
        };
        let given = RunInputs {
            formulation: case.run.formulation,
            base,
            vessel,
            slew: case.slew,
            luffing: case.luffing,
            hoist: case.hoist,
            two_block: case.two_block,
            load_mass: case.load.mass,
            resting_point: case.load.resting_point,
            deck_area: case.deck_area,
            load_start: case.load.start,
            water: case.load.hydro.as_ref().map(|h| {
                let g = crane.gravity();
                let water = match &case.sea {
                    Some(sea) => WaterKinematics::new(h.water_level, &sea.state.waves(g), &sea.state.directions(), g),
                    None => WaterKinematics::still(h.water_level),
                };
                (HydroBody::new(h, g), water)
            }),
            seabed: case.load.hydro.as_ref().and_then(|h| h.seabed()),
            compensation: None,
        };
        let state = RunState {
            mode,
            braking: None,
            drum_held: false,
            finished: false,
            hoist_unstretched0: f64::INFINITY,
            hoist_top0: 0.0,
            hoist_engaged: false,
            log: EventLog::default(),
        };
        let mut model = CraneModel { crane, given, state, ws };
        if let Some(spec) = &case.heave_compensation {
            model.fit_compensator(spec, case);
        }
        Ok(model)
    }

    /// Fits the active heave compensator of `spec` ([`compensation`]): its
    /// reference is the tip sheave of the undeformed crane at its start
    /// angle, in the base's frame at t = 0; a deck-following lift shifts
    /// the hoist's speed profile to its trigger (the hoist never starts
    /// if no crest triggers it).
    fn fit_compensator(&mut self, spec: &crate::description::HeaveCompensation, case: &LoadCase) {
        let lay = self.crane.layout;
        let mut y = vec![0.0; 2 * lay.n];
        y[lay.psi] = self.crane.psi_ref;
        let engaged = self.state.hoist_engaged;
        self.state.hoist_engaged = false;
        self.evaluate_as(self.pass().frozen(), 0.0, &y);
        self.state.hoist_engaged = engaged;
        self.ws.last_valid = false;
        let base0 = self.given.base.motion(0.0);
        let tip_in_base = apply(&rigid_inverse(&base0.pose), &self.ws.last.tip);
        let rest = case.vessel.rest_position.z + case.load.resting_point.z;
        let reference = compensation::Reference {
            tip_in_base,
            base: &self.given.base,
            vessel: &self.given.vessel,
            deck_point: case.load.resting_point,
            deck_rest_height: rest,
        };
        let weight = self.given.load_mass * self.crane.gravity;
        let c = Compensator::new(spec, reference, weight, case.run.t_end);
        if let (crate::description::CompensationMode::DeckFollowing { .. }, HoistDrive::Kinematic(p)) =
            (spec.mode, &mut self.given.hoist)
        {
            match c.lift() {
                Some(t) => {
                    p.start += t;
                    p.stop = p.stop.map(|s| s + t);
                }
                None => *p = SpeedProfile::STILL,
            }
        }
        self.given.compensation = Some(Arc::new(c));
    }

    /// The shared crane of this run.
    pub fn crane(&self) -> &Arc<Crane> {
        &self.crane
    }

    /// The formulation in use.
    pub fn formulation(&self) -> Formulation {
        self.given.formulation
    }

    /// What the run is given by its case.
    pub fn inputs(&self) -> &RunInputs {
        &self.given
    }

    /// The run's discrete state (the continuous state is the integrator's).
    pub fn run_state(&self) -> &RunState {
        &self.state
    }

    /// Puts the run's discrete state back to `state` (taken from a run of
    /// the same case on the same crane), e.g. with the integrator's state
    /// to continue a run from a snapshot; the next evaluation starts afresh.
    pub fn set_run_state(&mut self, state: RunState) {
        self.state = state;
        self.ws.last_valid = false;
    }

    /// An evaluation of the run itself (its formulation, nothing frozen).
    #[inline(always)]
    fn pass(&self) -> Pass {
        Pass::run(self.given.formulation)
    }

    /// The springs of the structure's spring-damping elements.
    pub fn springs(&self) -> &[Spring] {
        self.crane.springs()
    }

    /// Where the coordinates sit in q.
    pub fn layout(&self) -> Layout {
        self.crane.layout
    }

    /// The kinematic tree of the structure.
    pub fn tree(&self) -> &Tree {
        self.crane.tree()
    }

    /// The current load mode.
    pub fn load_mode(&self) -> LoadMode {
        self.state.mode
    }

    /// What happened so far.
    pub fn log(&self) -> &EventLog {
        &self.state.log
    }

    /// Unstretched lengths of the hoist and luffing ropes at t = 0, m.
    pub fn unstretched_lengths(&self) -> (f64, f64) {
        (self.state.hoist_unstretched0, self.crane.luffing_unstretched0)
    }

    /// Sets the hoist rope's unstretched length at t = 0, m.
    pub fn set_hoist_unstretched(&mut self, length: f64) {
        self.state.hoist_unstretched0 = length;
        self.state.hoist_engaged = true;
    }

    /// The quantities of the last evaluation.
    pub fn last(&self) -> &Evaluation {
        &self.ws.last
    }

    /// Evaluates everything but the accelerations at (t, y) and returns it.
    pub fn observe(&mut self, t: f64, y: &[f64]) -> &Evaluation {
        self.evaluate(t, y);
        &self.ws.last
    }

    fn drive_state(profile: &SpeedProfile, t: f64, frozen: bool) -> DriveState {
        let mut d = profile.evaluate(t);
        if frozen {
            d.speed = 0.0;
            d.acceleration = 0.0;
        }
        d
    }

    #[inline(always)]
    fn frame_motion(m: &FrameMotion, t: f64, frozen: bool) -> Motion4 {
        if let Some(f) = m.as_fixed() {
            return *f;
        }
        let mo = m.motion(t);
        if frozen {
            mo.frozen()
        } else {
            mo
        }
    }

    /// Kinematics and forces at (t, y) for the run: fills the workspace's
    /// generalized forces and `self.ws.last`.
    #[inline(always)]
    fn evaluate(&mut self, t: f64, y: &[f64]) {
        self.evaluate_as(self.pass(), t, y)
    }

    /// Kinematics and forces at (t, y) as `pass` says.
    #[inline(always)]
    fn evaluate_as(&mut self, pass: Pass, t: f64, y: &[f64]) {
        let lay = self.crane.layout;
        let n = lay.n;
        let (q, qd) = y.split_at(n);
        let frozen = pass.frozen;
        // Fixed frames by reference: a Motion4 is 384 bytes to copy.
        let (base_now, deck_now);
        let base = match self.given.base.as_fixed() {
            Some(f) => f,
            None => {
                base_now = Self::frame_motion(&self.given.base, t, frozen);
                &base_now
            }
        };
        let deck = match self.given.vessel.as_fixed() {
            Some(f) => f,
            None => {
                deck_now = Self::frame_motion(&self.given.vessel, t, frozen);
                &deck_now
            }
        };
        self.ws.inputs[0] = Self::drive_state(&self.given.slew, t, frozen);
        self.ws.kinematics(pass.formulation, &self.crane, base, q, qd);

        // Hoist rope (3.32)–(3.33).
        let (hl, hld) =
            self.crane.hoist_rope.geometry(&self.ws.hoist.pos, &self.ws.hoist.vel, &mut self.ws.hoist.units);
        let f = self.crane.hoist_falls;
        let (paid_in, paid_in_rate, drum_speed, hoist_travel, compensation_payout) = match (self.given.hoist, lay.drum)
        {
            (HoistDrive::Force, Some(d)) => {
                let paid_in = self.crane.drum_radius * q[d];
                (paid_in, self.crane.drum_radius * qd[d], qd[d], paid_in / f, 0.0)
            }
            (HoistDrive::Kinematic(p), _) => {
                let s = match &self.state.braking {
                    Some(b) => b.state(t),
                    None => Self::drive_state(&p, t, frozen),
                };
                // The compensator pays out on top of the profile.
                let c = match &self.given.compensation {
                    Some(c) => {
                        let mut d = c.payout(t);
                        if frozen {
                            d.speed = 0.0;
                        }
                        d
                    }
                    None => DriveState::default(),
                };
                let rate = s.speed - c.speed;
                (f * (s.position - c.position), f * rate, f * rate / self.crane.drum_radius, s.position, c.position)
            }
            _ => (0.0, 0.0, 0.0, 0.0, 0.0),
        };
        let slack = |length: f64, length_rate: f64| RopeState {
            length,
            length_rate,
            unstretched: f64::INFINITY,
            unstretched_rate: 0.0,
            tension: 0.0,
            taut_indicator: -1.0,
        };
        // With a lumped rope the falls' share of the unstretched length is
        // the chain's, and the spring above it holds U_top and half a cell.
        let (total, total_rate) = (self.state.hoist_unstretched0 - paid_in, -paid_in_rate);
        let (top, top_rate, segment) = match &self.crane.rope_chain {
            Some(ch) => {
                let (u, u_rate) = ch.cell((total - self.state.hoist_top0) / f, total_rate / f);
                (self.state.hoist_top0 + 0.5 * f * u, 0.5 * f * u_rate, Some((*ch, u, u_rate)))
            }
            None => (total, total_rate, None),
        };
        let hoist =
            if self.state.hoist_engaged { self.crane.hoist_rope.state(hl, hld, top, top_rate) } else { slack(hl, hld) };
        let (ll, lld) =
            self.crane.luffing_rope.geometry(&self.ws.luffing.pos, &self.ws.luffing.vel, &mut self.ws.luffing.units);
        let lu = Self::drive_state(&self.given.luffing, t, frozen);
        let luffing = self.crane.luffing_rope.state(ll, lld, self.crane.luffing_unstretched0 - lu.position, -lu.speed);

        // Generalized forces Q (the non-inertial side of Lagrange's equations).
        self.ws.q_force.iter_mut().for_each(|v| *v = 0.0);
        self.ws.add_rope_forces(pass.formulation, &self.crane, hoist.tension, luffing.tension);
        let qf = &mut self.ws.q_force;
        // The falls' pull on the hook, or on the lumped rope's first node
        // (the last path point).
        let last = self.crane.hoist_rope.points.len() - 1;
        let rope_on_end = self.ws.hoist.point_force(&self.crane.hoist_rope, hoist.tension, last);
        let end = lay.hoist_end();
        for j in 0..3 {
            qf[end + j] = rope_on_end[j];
        }
        let g = self.crane.gravity;
        let rope_on_load = match segment {
            None => rope_on_end,
            Some((ch, u, u_rate)) => {
                // The chain from the first node down to the hook
                // ([`rope_chain`]).
                let m_n = ch.node_mass(u);
                self.ws.node_mass = m_n;
                let point =
                    |i: usize| (Vector3::new(q[i], q[i + 1], q[i + 2]), Vector3::new(qd[i], qd[i + 1], qd[i + 2]));
                let mut pull = Vector3::zeros();
                for s in 0..ch.nodes {
                    let upper = lay.rope + 3 * s;
                    // Whole cells between nodes, half a cell to the hook.
                    let (lower, share) = if s + 1 < ch.nodes { (upper + 3, 1.0) } else { (lay.load, 0.5) };
                    let ((pu, vu), (pl, vl)) = (point(upper), point(lower));
                    let (e, d, d_rate) = rope_chain::segment_geometry(&pu, &pl, &vu, &vl);
                    let st = if self.state.hoist_engaged {
                        self.crane.hoist_rope.state(d, d_rate, share * u, share * u_rate)
                    } else {
                        slack(d, d_rate)
                    };
                    self.ws.chain[s] = st;
                    pull = e * (ch.falls * st.tension);
                    for j in 0..3 {
                        qf[upper + j] += pull[j];
                        qf[lower + j] -= pull[j];
                    }
                }
                // Weight and buoyancy of the nodes' steel.
                let level = self.given.water.as_ref().map(|(_, w)| w.level());
                let buoyancy =
                    self.given.water.as_ref().map_or(0.0, |(body, _)| body.density()) * g * RopeChain::node_volume(m_n);
                for s in 0..ch.nodes {
                    let z = lay.rope + 3 * s + 2;
                    qf[z] -= m_n * g;
                    if level.is_some_and(|level| q[z] < level) {
                        qf[z] += buoyancy;
                    }
                }
                -pull
            }
        };
        qf[lay.load + 2] -= self.given.load_mass * g;
        // The water on a load in it (free: a load on the deck is dry).
        let hydro = match (&self.given.water, self.state.mode) {
            (Some((body, water)), LoadMode::Air) => {
                let l = lay.load;
                let p = Vector3::new(q[l], q[l + 1], q[l + 2]);
                let v = Vector3::new(qd[l], qd[l + 1], qd[l + 2]);
                body.force(water, t, &p, &v, frozen)
            }
            _ => HydroForce::default(),
        };
        for j in 0..3 {
            qf[lay.load + j] += hydro.force[j];
        }
        // The spring-damping elements (3.14), (3.17).
        for s in &self.crane.springs {
            qf[s.coordinate] -= s.stiffness * q[s.coordinate] + s.damping * qd[s.coordinate];
        }
        let (stroke, stroke_rate, sa_force) = match lay.stroke {
            Some(u) => {
                let f = self.crane.shock_absorber.force(q[u], qd[u]);
                qf[u] -= f;
                (q[u], qd[u], f)
            }
            None => (0.0, 0.0, 0.0),
        };
        let mut motor_torque = 0.0;
        if let Some(d) = lay.drum {
            // A held drum: the brake takes the rope's pull, the motor is cut.
            if !self.state.drum_held {
                let (torque, net) = self.crane.drum_torques(qd[d], hoist.tension);
                motor_torque = torque;
                qf[d] += net;
            }
        }
        let contact = self.contact(deck, q, qd, &rope_on_load);
        let tip = self.ws.tip(pass.formulation, &self.crane);
        self.ws.last = Evaluation {
            t,
            hoist,
            luffing,
            psi: q[lay.psi],
            stroke,
            stroke_rate,
            shock_absorber_force: sa_force,
            load_position: contact.position,
            load_velocity: contact.velocity,
            rope_force_on_load: rope_on_load,
            support_force: contact.support,
            deck_normal: contact.normal,
            deck_point: contact.deck_point,
            height_above_deck: contact.height,
            over_deck: contact.over_deck,
            tip,
            drum_speed,
            motor_torque,
            hydro,
            hoist_travel,
            compensation_payout,
        };
        self.ws.last_y.copy_from_slice(y);
        self.ws.last_valid = !frozen;
        self.ws.articulated = false;
    }

    /// Evaluates at (t, y) unless the last evaluation was there already.
    fn ensure_evaluated(&mut self, t: f64, y: &[f64]) {
        if !(self.ws.last_valid && self.ws.last.t == t && self.ws.last_y == y) {
            self.evaluate(t, y);
        }
    }

    /// The accelerations q̈ at (t, y), written into `qdd`.
    fn accelerations(&mut self, t: f64, y: &[f64], qdd: &mut [f64]) {
        self.evaluate(t, y);
        self.ws.tree_accelerations(self.given.formulation, &self.crane, qdd);
        self.load_and_drum_accelerations(qdd);
    }
}

impl OdeSystem for CraneModel {
    fn dim(&self) -> usize {
        2 * self.crane.layout.n
    }

    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        let n = self.crane.layout.n;
        let (dq, dqd) = dy.split_at_mut(n);
        dq.copy_from_slice(&y[n..]);
        self.accelerations(t, y, dqd);
    }

    /// [`event::COUNT`], and one per segment of the lumped rope below its
    /// first node (its taut indicator: the kink of its tension).
    fn event_count(&self) -> usize {
        event::COUNT + self.crane.layout.rope_nodes
    }

    fn event_name(&self, index: usize) -> String {
        if index >= event::COUNT {
            return format!("hoist rope segment {} taut/slack", index - event::COUNT + 2);
        }
        match index {
            event::HOIST_ROPE => "hoist rope taut/slack",
            event::LUFFING_ROPE => "luffing rope taut/slack",
            event::BOTTOMING => "shock absorber bottoming",
            event::CONTACT => "load lift-off/landing",
            event::MOTOR => "hoist motor rated speed",
            event::TWO_BLOCK => "anti-two-block",
            event::HOIST_STOPPED => "hoist stopped",
            event::WATER_LINE => "load water entry/exit",
            event::SLAM_DEPTH => "load slamming depth",
            event::SUBMERGED => "load submerged/surfacing",
            event::SEABED => "load landing on the seabed",
            _ => "unknown event",
        }
        .to_string()
    }

    fn events(&mut self, t: f64, y: &[f64], g: &mut [f64]) {
        self.ensure_evaluated(t, y);
        let e = &self.ws.last;
        g[event::HOIST_ROPE] = e.hoist.taut_indicator;
        g[event::LUFFING_ROPE] = e.luffing.taut_indicator;
        g[event::BOTTOMING] = match self.crane.layout.stroke {
            Some(_) => self.crane.shock_absorber.max_stroke - e.stroke,
            None => 1.0,
        };
        g[event::CONTACT] = match self.state.mode {
            // Off the deck's area the deck plane is not there: no landing.
            LoadMode::Air if !e.over_deck => 1.0,
            LoadMode::Air => e.height_above_deck,
            LoadMode::Resting(_) => e.support_force.dot(&e.deck_normal),
            LoadMode::Fixed(_) => 1.0,
        };
        g[event::MOTOR] = match self.crane.layout.drum {
            Some(d) if !self.state.drum_held => self.crane.motor.rated_speed - y[self.crane.layout.n + d],
            _ => 1.0,
        };
        g[event::TWO_BLOCK] = match self.state.log.two_block {
            None => e.hook_to_tip() - self.crane.two_block_distance,
            Some(_) => 1.0,
        };
        g[event::HOIST_STOPPED] = match &self.state.braking {
            Some(b) if b.duration > 0.0 => b.t + b.duration - t,
            _ => 1.0,
        };
        let (water, slam, submerged) = match (&self.given.water, self.state.mode) {
            (Some((body, _)), LoadMode::Air) => {
                let d = e.hydro.depth;
                (d, d - body.slam_depth(), d - body.height())
            }
            _ => (-1.0, -1.0, -1.0),
        };
        g[event::WATER_LINE] = water;
        g[event::SLAM_DEPTH] = slam;
        g[event::SUBMERGED] = submerged;
        g[event::SEABED] = match (self.seabed_clearance(), self.state.mode) {
            (Some(h), LoadMode::Air) => h,
            _ => 1.0,
        };
        for (slot, s) in g[event::COUNT..].iter_mut().zip(&self.ws.chain) {
            *slot = s.taut_indicator;
        }
    }

    fn on_event(&mut self, index: usize, direction: Direction, t: f64, y: &mut [f64]) {
        self.ws.last_valid = false;
        let lay = self.crane.layout;
        let n = lay.n;
        match (index, direction) {
            (event::HOIST_ROPE, Direction::Rising) => {
                self.state.log.first_taut.get_or_insert(t);
            }
            // The falls' top spring, or a segment of the lumped rope below
            // it: the hoist rope goes slack somewhere.
            (event::HOIST_ROPE, Direction::Falling) => {
                EventLog::record(&mut self.state.log.slack, &mut self.state.log.unlisted, t)
            }
            (i, Direction::Falling) if i >= event::COUNT => {
                EventLog::record(&mut self.state.log.slack, &mut self.state.log.unlisted, t)
            }
            (event::BOTTOMING, Direction::Falling) => {
                EventLog::record(&mut self.state.log.bottoming, &mut self.state.log.unlisted, t)
            }
            (event::TWO_BLOCK, Direction::Falling) if self.state.log.two_block.is_none() => {
                self.evaluate(t, y);
                self.state.log.two_block =
                    Some(TwoBlockTrip { t_s: t, distance_m: self.ws.last.hook_to_tip(), action: self.given.two_block });
                match (self.given.two_block, self.given.hoist, lay.drum) {
                    (TwoBlockAction::EndRun, _, _) => self.state.finished = true,
                    (TwoBlockAction::StopHoist, HoistDrive::Kinematic(p), _) => {
                        let now = Self::drive_state(&p, t, false);
                        // Decelerate as the profile's ramp does from its cruise speed.
                        let duration = if p.speed != 0.0 { p.ramp * (now.speed / p.speed).abs() } else { 0.0 };
                        self.state.braking = Some(Braking { t, position: now.position, speed: now.speed, duration });
                    }
                    (TwoBlockAction::StopHoist, HoistDrive::Force, Some(d)) => {
                        self.state.drum_held = true;
                        y[n + d] = 0.0;
                    }
                    (TwoBlockAction::StopHoist, HoistDrive::Force, None) => {}
                }
                self.ws.last_valid = false;
            }
            (event::WATER_LINE, Direction::Rising) => {
                EventLog::record(&mut self.state.log.water_entries, &mut self.state.log.unlisted, t)
            }
            (event::WATER_LINE, Direction::Falling) => {
                EventLog::record(&mut self.state.log.water_exits, &mut self.state.log.unlisted, t)
            }
            (event::SEABED, Direction::Falling) if self.state.log.seabed_landing.is_none() => {
                self.evaluate(t, y);
                let speed = -self.ws.last.load_velocity.z;
                self.state.log.seabed_landing = Some(Landing { t_s: t, relative_speed_m_s: speed });
                self.state.finished = true;
            }
            (event::SUBMERGED, Direction::Rising) => {
                EventLog::record(&mut self.state.log.submersions, &mut self.state.log.unlisted, t)
            }
            (event::CONTACT, Direction::Falling) => match self.state.mode {
                LoadMode::Resting(at) => self.lift_off(t, y, &at),
                LoadMode::Air => self.land(t, y),
                LoadMode::Fixed(_) => {}
            },
            _ => {}
        }
    }

    fn finished(&self) -> bool {
        self.state.finished
    }

    /// While the load rests on the deck: its lift-off must not be missed.
    fn watch_inside_steps(&self) -> bool {
        matches!(self.state.mode, LoadMode::Resting(_))
    }

    /// The structured W-solve (`model/stiff.rs`).
    fn prepare_w(&mut self, t: f64, y: &[f64], gamma_h: f64) -> Option<bool> {
        #[cfg(test)]
        if stiff::dense_w_solve() {
            return self.dense_prepare_w(t, y, gamma_h);
        }
        self.structured_prepare_w(t, y, gamma_h)
    }

    fn solve_w(&mut self, b: &mut [f64]) {
        #[cfg(test)]
        if stiff::dense_w_solve() {
            return self.dense_solve_w(b);
        }
        self.structured_solve_w(b)
    }

    fn breakpoints(&self) -> Vec<f64> {
        let mut b = self.given.slew.breakpoints();
        b.extend(self.given.luffing.breakpoints());
        if let HoistDrive::Kinematic(p) = self.given.hoist {
            b.extend(p.breakpoints());
        }
        // The compensator's switch-on (its payout starts in step with the
        // motion: a corner of the rope's unstretched length).
        if let Some(c) = &self.given.compensation {
            b.push(c.start());
        }
        b
    }

    fn state_names(&self) -> Vec<String> {
        let lay = self.crane.layout;
        let mut q = vec![String::new(); lay.n];
        for body in self.crane.tree.bodies() {
            if let Variable::Coordinate(k) = body.joint.variable {
                // "boom[3].Y" → "boom3_ry_rad"
                let name: String =
                    body.name.chars().filter(|c| c.is_alphanumeric() || *c == '_' || *c == '.').collect();
                q[k] = match name.split_once('.') {
                    Some((member, axis)) => format!("{member}_r{}_rad", axis.to_lowercase()),
                    None => name,
                };
            }
        }
        q[lay.psi] = "psi_rad".into();
        if let Some(u) = lay.stroke {
            q[u] = "stroke_m".into();
        }
        for (j, c) in ["x", "y", "z"].iter().enumerate() {
            q[lay.load + j] = format!("load_{c}_m");
            for s in 0..lay.rope_nodes {
                q[lay.rope + 3 * s + j] = format!("rope_node{}_{c}_m", s + 1);
            }
        }
        if let Some(d) = lay.drum {
            q[d] = "drum_angle_rad".into();
        }
        let rates: Vec<String> = q
            .iter()
            .map(|s| {
                let (name, unit) = s.rsplit_once('_').unwrap_or((s, ""));
                format!("{name}_dot_{unit}_s")
            })
            .collect();
        q.into_iter().chain(rates).collect()
    }

    /// The whole state when it is short; for a flexible crane the rigid-body
    /// coordinates and rates in full, and of the sde rotations (and of their
    /// rates) only the largest in magnitude.
    fn describe_state(&self, y: &[f64]) -> Vec<(String, f64)> {
        let names = self.state_names();
        if y.len() <= 24 {
            return names.into_iter().zip(y.iter().copied()).collect();
        }
        let n = self.crane.layout.n;
        let mut structural = vec![false; n];
        for s in &self.crane.springs {
            structural[s.coordinate] = true;
        }
        let mut out: Vec<(String, f64)> =
            (0..2 * n).filter(|&i| !structural[i % n]).map(|i| (names[i].clone(), y[i])).collect();
        // Of the sde rotations and of their rates, the largest in magnitude.
        for offset in [0, n] {
            let largest = self
                .crane
                .springs
                .iter()
                .map(|s| s.coordinate + offset)
                .max_by(|&a, &b| y[a].abs().total_cmp(&y[b].abs()));
            if let Some(i) = largest {
                out.push((format!("{} (largest sde)", names[i]), y[i]));
            }
        }
        out
    }

    fn check(&self, _t: f64, y: &[f64]) -> Result<(), String> {
        let psi = y[self.crane.layout.psi];
        if !(-std::f64::consts::FRAC_PI_2..=std::f64::consts::PI).contains(&psi) {
            return Err(format!("the boom angle left the range −90°…180° (ψ = {:.4e}°)", psi.to_degrees()));
        }
        if let Some(u) = self.crane.layout.stroke {
            let max = self.crane.shock_absorber.max_stroke;
            if !(-max..=2.0 * max).contains(&y[u]) {
                return Err(format!("the shock absorber stroke left the range −Δmax…2Δmax (u = {:.4e} m)", y[u]));
            }
        }
        let l = self.crane.layout.load;
        let d = Vector3::new(y[l], y[l + 1], y[l + 2]).norm();
        if d > 1.0e4 {
            return Err(format!("the load is {d:.3e} m from the origin"));
        }
        Ok(())
    }
}

#[cfg(test)]
mod sharing {
    use super::*;

    #[test]
    fn the_crane_is_shared_across_threads_and_a_run_can_move_to_one() {
        fn send_sync<T: Send + Sync>() {}
        fn send<T: Send>() {}
        send_sync::<Crane>();
        send::<CraneModel>();
    }

    #[test]
    fn event_lists_stop_growing_and_count_the_rest() {
        let (mut list, mut unlisted) = (Vec::new(), 0);
        for i in 0..EventLog::MAX_LISTED + 5 {
            EventLog::record(&mut list, &mut unlisted, i);
        }
        assert_eq!(list.len(), EventLog::MAX_LISTED);
        assert_eq!(list.last(), Some(&(EventLog::MAX_LISTED - 1)));
        assert_eq!(unlisted, 5);
    }
}
