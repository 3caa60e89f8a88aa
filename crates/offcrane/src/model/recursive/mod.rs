//! Lagrange's equations by recursive algorithms over the tree (Featherstone,
//! *Rigid Body Dynamics Algorithms*, 2008): the composite-rigid-body
//! algorithm for the mass matrix A and the recursive Newton–Euler algorithm
//! for the bias e (velocity terms, base motion, gravity) and for the
//! generalized forces of external point forces (the ropes), and the
//! articulated-body algorithm for q̈ itself, the right-hand side, in time
//! linear in the number of bodies. The articulated-body algorithm takes
//! each spring-damping element's three rotations as one spherical step
//! ([`articulated_body`]).
//!
//! All give the same A q̈ = Q − e as the trace formulation of
//! `crate::model::trace` (3.38) — the same kinetic energy, the same
//! coordinates — at a cost linear in the number of bodies for e and
//! proportional to bodies × depth for A, instead of bodies × coordinates².
//! The tests compare the two on random states of the flexible crane.
//!
//! The parts:
//!
//! - this module: the per-body storage [`RecursiveCache`] and the
//!   [`forward`] pass (joint transforms, poses, velocities) that all three
//!   algorithms start from;
//! - `spatial`: spatial algebra, motion and force vectors, inertias and
//!   their transforms across a joint (RBDA ch. 2);
//! - `crba`: the composite-rigid-body algorithm, [`mass_matrix`] (RBDA §6.2);
//! - `rnea`: the recursive Newton–Euler algorithm, [`inverse_dynamics`] and
//!   [`external_generalized_forces`] (RBDA §5.3);
//! - `aba`: the articulated-body algorithm, [`articulated_body`] (RBDA §7.3);
//! - `wsolve`: the same algorithm as a linear solve of A + D (D diagonal)
//!   for the stiff integrator, [`ArticulatedSolve`].
//!
//! Conventions: spatial vectors in body coordinates, motion m = (ω, v) with
//! v the velocity of the body point at the frame origin, force f = (n, f)
//! with the moment about the origin. A joint's transform T_pc = P·J(s) maps
//! child to parent coordinates; with its rotation R and translation r, the
//! motion transform parent → child is (ω, v) ↦ (Rᵀω, Rᵀ(v − r × ω)) and the
//! force transform child → parent is (n, f) ↦ (R n + r × R f, R f).
//! Gravity is a fictitious upward acceleration of the base.

mod aba;
mod crba;
mod rnea;
mod spatial;
mod wsolve;

pub use aba::articulated_body;
pub use crba::mass_matrix;
pub use rnea::{external_generalized_forces, inverse_dynamics};
pub use spatial::{Force, Motion};
pub use wsolve::ArticulatedSolve;

use nalgebra::{Matrix3, Matrix4, Matrix6, Vector3, Vector6};

use crate::kinematics::Motion4;
use crate::model::bodies::{JointKind, Tree, Variable};
use crate::model::drives::DriveState;

use aba::{plan_steps, SphericalTerms, Step};
use spatial::{joint_axis, joint_transform, motion_to_child, Inertia, Turn};

/// Per-body quantities of the recursive algorithms, reused between calls.
#[derive(Debug, Clone)]
pub struct RecursiveCache {
    inertia: Vec<Inertia>,
    /// The same as 6×6 spatial inertias, and whether each body has no mass.
    spatial_inertia: Vec<Matrix6<f64>>,
    massless: Vec<bool>,
    /// Joint rotation (child → parent) and child origin in parent coordinates.
    joint_rot: Vec<Matrix3<f64>>,
    joint_pos: Vec<Vector3<f64>>,
    /// Joint motion subspace S (body coordinates); zero for rigid joints.
    axis: Vec<Motion>,
    /// The joint rotation as a [`Turn`] where it is one (a revolute joint
    /// whose placement does not rotate).
    joint_turn: Vec<Option<Turn>>,
    /// Joint rate ṡ, and the prescribed joint acceleration s̈ of inputs.
    rate: Vec<f64>,
    input_acc: Vec<f64>,
    /// Body rotation (body → {0}) and origin in {0}.
    world_rot: Vec<Matrix3<f64>>,
    world_pos: Vec<Vector3<f64>>,
    /// Spatial velocity, and the velocity-product acceleration v × Sṡ of the
    /// single steps (groups and the Newton–Euler pass form their own).
    vel: Vec<Motion>,
    vp: Vec<Motion>,
    acc: Vec<Motion>,
    /// Force transmitted from the parent across the joint (body coordinates).
    force: Vec<Force>,
    /// External forces on each body (body coordinates).
    external: Vec<Force>,
    /// Composite pseudo-inertias (CRBA).
    composite: Vec<Matrix4<f64>>,
    /// Articulated-body inertias and bias forces, and the per-joint terms
    /// U = IᴬS, D = SᵀU, u = τ − Sᵀpᴬ (ABA).
    art_inertia: Vec<Matrix6<f64>>,
    art_bias: Vec<Vector6<f64>>,
    art_u: Vec<Vector6<f64>>,
    art_d: Vec<f64>,
    art_tau: Vec<f64>,
    /// What the articulated-body algorithm does at each body, and the terms
    /// of the spherical groups (kept at the group's last body).
    steps: Vec<Step>,
    spherical: Vec<SphericalTerms>,
    /// Whether a body's motion is prescribed: no coordinate on its joint or
    /// on any joint between it and the base. Such a body's articulated
    /// inertia and bias are never read (its acceleration follows from its
    /// parent's and its joint's alone), so the articulated-body algorithm
    /// forms and passes none there.
    prescribed: Vec<bool>,
    /// Each body's children.
    children: Vec<Vec<usize>>,
    /// Each joint's constant placement split into its rotation (`None`:
    /// the identity) and translation, for [`joint_transform`](spatial::joint_transform).
    placement_rot: Vec<Option<Matrix3<f64>>>,
    placement_pos: Vec<Vector3<f64>>,
    /// Whether a joint keeps the origin where it is: a rotation or a rigid
    /// joint whose placement does not translate (inside the groups).
    at_origin: Vec<bool>,
    /// Whether a joint's rotation is the identity whatever its variable: a
    /// prismatic or rigid joint whose placement does not rotate.
    unrotated: Vec<bool>,
    base_rot: Matrix3<f64>,
    base_pos: Vector3<f64>,
    base_vel: Motion,
    /// Base acceleration with gravity as an upward acceleration.
    base_acc: Motion,
}

/// Whether each body's motion is prescribed (see [`RecursiveCache`]):
/// parents come before their children, so one pass suffices.
fn prescribed_bodies(tree: &Tree) -> Vec<bool> {
    let mut prescribed: Vec<bool> = Vec::with_capacity(tree.bodies().len());
    for body in tree.bodies() {
        let own = !matches!(body.joint.variable, Variable::Coordinate(_));
        let above = body.parent.is_none_or(|pb| prescribed[pb]);
        prescribed.push(own && above);
    }
    prescribed
}

fn vee(m: &Matrix3<f64>) -> Vector3<f64> {
    0.5 * Vector3::new(m[(2, 1)] - m[(1, 2)], m[(0, 2)] - m[(2, 0)], m[(1, 0)] - m[(0, 1)])
}

impl RecursiveCache {
    /// Storage for `tree`.
    pub fn new(tree: &Tree) -> Self {
        let nb = tree.bodies().len();
        RecursiveCache {
            inertia: tree.bodies().iter().map(|b| Inertia::from_pseudo(&b.inertia.h)).collect(),
            spatial_inertia: tree.bodies().iter().map(|b| Inertia::from_pseudo(&b.inertia.h).matrix()).collect(),
            massless: tree.bodies().iter().map(|b| b.inertia.h == Matrix4::zeros()).collect(),
            joint_rot: vec![Matrix3::identity(); nb],
            joint_pos: vec![Vector3::zeros(); nb],
            axis: tree.bodies().iter().map(|b| joint_axis(&b.joint.kind)).collect(),
            joint_turn: vec![None; nb],
            rate: vec![0.0; nb],
            input_acc: vec![0.0; nb],
            world_rot: vec![Matrix3::identity(); nb],
            world_pos: vec![Vector3::zeros(); nb],
            vel: vec![Motion::default(); nb],
            vp: vec![Motion::default(); nb],
            acc: vec![Motion::default(); nb],
            force: vec![Force::default(); nb],
            external: vec![Force::default(); nb],
            composite: vec![Matrix4::zeros(); nb],
            art_inertia: vec![Matrix6::zeros(); nb],
            art_bias: vec![Vector6::zeros(); nb],
            art_u: vec![Vector6::zeros(); nb],
            art_d: vec![0.0; nb],
            art_tau: vec![0.0; nb],
            steps: plan_steps(tree),
            prescribed: prescribed_bodies(tree),
            children: {
                let mut children = vec![Vec::new(); tree.bodies().len()];
                for (b, body) in tree.bodies().iter().enumerate() {
                    if let Some(p) = body.parent {
                        children[p].push(b);
                    }
                }
                children
            },
            spherical: vec![SphericalTerms::default(); nb],
            placement_rot: tree
                .bodies()
                .iter()
                .map(|b| {
                    let r = b.joint.placement.fixed_view::<3, 3>(0, 0).into_owned();
                    (r != Matrix3::identity()).then_some(r)
                })
                .collect(),
            at_origin: tree
                .bodies()
                .iter()
                .map(|b| {
                    !matches!(b.joint.kind, JointKind::Prismatic { .. })
                        && b.joint.placement.fixed_view::<3, 1>(0, 3) == Vector3::zeros()
                })
                .collect(),
            unrotated: tree
                .bodies()
                .iter()
                .map(|b| {
                    !matches!(b.joint.kind, JointKind::Revolute { .. })
                        && b.joint.placement.fixed_view::<3, 3>(0, 0) == Matrix3::identity()
                })
                .collect(),
            placement_pos: tree
                .bodies()
                .iter()
                .map(|b| b.joint.placement.fixed_view::<3, 1>(0, 3).into_owned())
                .collect(),
            base_rot: Matrix3::identity(),
            base_pos: Vector3::zeros(),
            base_vel: Motion::default(),
            base_acc: Motion::default(),
        }
    }

    /// Position in {0} of the point at local coordinates `r` of body `b`, m.
    #[inline]
    pub fn point_position(&self, b: usize, r: &Vector3<f64>) -> Vector3<f64> {
        self.world_pos[b] + self.world_rot[b] * r
    }

    /// Velocity in {0} of the point at local coordinates `r` of body `b`, m/s.
    #[inline]
    pub fn point_velocity(&self, b: usize, r: &Vector3<f64>) -> Vector3<f64> {
        let v = &self.vel[b];
        self.world_rot[b] * (v.v + v.w.cross(r))
    }

    /// Rotation (body → {0}) and origin in {0} of body `b`.
    pub fn pose(&self, b: usize) -> (Matrix3<f64>, Vector3<f64>) {
        (self.world_rot[b], self.world_pos[b])
    }

    /// Removes all external forces.
    pub fn clear_external(&mut self) {
        self.external.iter_mut().for_each(|f| *f = Force::default());
    }

    /// Rotation of body `b`'s joint (body → parent coordinates).
    pub fn joint_rotation(&self, b: usize) -> Matrix3<f64> {
        self.joint_rot[b]
    }

    /// Applies a force `force` (N, in {0}) at the point with local
    /// coordinates `r` of body `b`.
    #[inline]
    pub fn add_point_force(&mut self, b: usize, r: &Vector3<f64>, force: &Vector3<f64>) {
        let f = self.world_rot[b].tr_mul(force);
        let e = &mut self.external[b];
        e.n += r.cross(&f);
        e.f += f;
    }

    /// The force the parent exerts on body `b` across its joint, as
    /// (moment about the body origin, force), in body coordinates, from the
    /// last [`articulated_body`]: f = Iᴬa + pᴬ, the articulated inertia of
    /// the subtree rooted at `b` times its acceleration plus its bias force
    /// (RBDA §7.2), the same force as [`inverse_dynamics`] gives with the
    /// accelerations the articulated-body algorithm found (to rounding).
    /// `None` for a massless frame inside a spherical group, which has no
    /// terms of its own.
    ///
    /// A body whose motion is prescribed has no articulated terms (the
    /// articulated-body algorithm skips them); its force is
    /// the Newton–Euler balance of the body itself, Iᵇaᵇ + vᵇ ×* Iᵇvᵇ − f_ext,
    /// plus what it passes on to its children, each found the same way.
    pub fn articulated_joint_force(&self, b: usize) -> Option<(Vector3<f64>, Vector3<f64>)> {
        let f = self.transmitted(b)?;
        Some((f.n, f.f))
    }

    /// The force across body `b`'s joint after [`articulated_body`] (see
    /// [`RecursiveCache::articulated_joint_force`]).
    fn transmitted(&self, b: usize) -> Option<Force> {
        if self.steps[b] == Step::Inner {
            return None;
        }
        if !self.prescribed[b] {
            let f = self.art_inertia[b] * spatial::six(&self.acc[b]) + self.art_bias[b];
            return Some(spatial::force_of(&f));
        }
        let (inertia, v) = (&self.inertia[b], &self.vel[b]);
        let mut f = inertia.apply(&self.acc[b]).add(&v.cross_force(&inertia.apply(v))).sub(&self.external[b]);
        for &child in &self.children[b] {
            let fc = self.transmitted(child)?;
            f = f.add(&spatial::force_to_parent(&self.joint_rot[child], &self.joint_pos[child], &fc));
        }
        Some(f)
    }

    /// The force the parent exerts on body `b` across its joint, as
    /// (moment about the body origin, force), in body coordinates, from the
    /// last [`inverse_dynamics`].
    pub fn joint_force(&self, b: usize) -> (Vector3<f64>, Vector3<f64>) {
        (self.force[b].n, self.force[b].f)
    }
}

/// Forward pass: joint transforms, poses, velocities and velocity-product
/// terms of all bodies; clears the external forces.
pub fn forward(
    tree: &Tree,
    base: &Motion4,
    gravity: f64,
    q: &[f64],
    qd: &[f64],
    inputs: &[DriveState],
    c: &mut RecursiveCache,
) {
    // Base: rotation, angular velocity and acceleration from (T, Ṫ, T̈).
    let r = base.pose.fixed_view::<3, 3>(0, 0).into_owned();
    let rd = base.velocity.fixed_view::<3, 3>(0, 0).into_owned();
    let rdd = base.acceleration.fixed_view::<3, 3>(0, 0).into_owned();
    let p = base.pose.fixed_view::<3, 1>(0, 3).into_owned();
    let pd = base.velocity.fixed_view::<3, 1>(0, 3).into_owned();
    let pdd = base.acceleration.fixed_view::<3, 1>(0, 3).into_owned();
    let w = vee(&(rd * r.transpose()));
    let alpha = vee(&(rdd * r.transpose() + rd * rd.transpose()));
    c.base_rot = r;
    c.base_pos = p;
    c.base_vel = Motion { w: r.tr_mul(&w), v: r.tr_mul(&pd) };
    let g = Vector3::new(0.0, 0.0, gravity);
    c.base_acc = Motion { w: r.tr_mul(&alpha), v: r.tr_mul(&(pdd - w.cross(&pd) + g)) };

    let bodies = tree.bodies();
    let nb = bodies.len();
    // The per-body storage as slices of the tree's length: no bounds checks
    // on the body index in the loop.
    let (placement_rot, placement_pos, at_origin) =
        (&c.placement_rot[..nb], &c.placement_pos[..nb], &c.at_origin[..nb]);
    let (axis, steps) = (&c.axis[..nb], &c.steps[..nb]);
    let (world_rot, world_pos, vel, vp) =
        (&mut c.world_rot[..nb], &mut c.world_pos[..nb], &mut c.vel[..nb], &mut c.vp[..nb]);
    let (joint_rot, joint_pos, joint_turn) = (&mut c.joint_rot[..nb], &mut c.joint_pos[..nb], &mut c.joint_turn[..nb]);
    let (rate, input_acc, external) = (&mut c.rate[..nb], &mut c.input_acc[..nb], &mut c.external[..nb]);
    for (b, body) in bodies.iter().enumerate() {
        let (s, sd, sdd) = match body.joint.variable {
            Variable::None => (0.0, 0.0, 0.0),
            Variable::Coordinate(k) => (q[k], qd[k], 0.0),
            Variable::Input(i) => (inputs[i].position, inputs[i].speed, inputs[i].acceleration),
        };
        let (prot, ppos, pvel) = match body.parent {
            Some(pb) => (&world_rot[pb], &world_pos[pb], &vel[pb]),
            None => (&c.base_rot, &c.base_pos, &c.base_vel),
        };
        let (jr, jp, v, wr) = match (placement_rot[b].is_some(), body.joint.kind) {
            // A rotation about a body axis: only two columns mix.
            (false, JointKind::Revolute { axis, sign }) => {
                let turn = Turn::new(axis, sign * s);
                let jp = placement_pos[b];
                joint_turn[b] = Some(turn);
                let wr = turn.right_of(prot);
                let shifted = if at_origin[b] { pvel.v } else { pvel.v - jp.cross(&pvel.w) };
                let v = Motion { w: turn.tr_apply(&pvel.w), v: turn.tr_apply(&shifted) };
                (turn.matrix(), jp, v, wr)
            }
            _ => {
                let (jr, jp) = joint_transform(placement_rot[b].as_ref(), &placement_pos[b], &body.joint.kind, s);
                joint_turn[b] = None;
                let wr = prot * jr;
                let v = motion_to_child(&jr, &jp, pvel);
                (jr, jp, v, wr)
            }
        };
        let wp = if at_origin[b] { *ppos } else { ppos + prot * jp };
        let joint_vel = axis[b].scale(sd);
        let v = v.add(&joint_vel);
        if steps[b] == Step::Single {
            // Groups form theirs in the articulated-body step, and the
            // Newton–Euler pass computes its own.
            vp[b] = v.cross(&joint_vel);
        }
        world_rot[b] = wr;
        world_pos[b] = wp;
        vel[b] = v;
        joint_rot[b] = jr;
        joint_pos[b] = jp;
        rate[b] = sd;
        input_acc[b] = sdd;
        external[b] = Force::default();
    }
}

#[cfg(test)]
mod against_trace_tests;
