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
//! [`crate::lagrange`] (3.38) — the same kinetic energy, the same
//! coordinates — at a cost linear in the number of bodies for e and
//! proportional to bodies × depth for A, instead of bodies × coordinates².
//! The tests compare the two on random states of the flexible crane.
//!
//! Conventions: spatial vectors in body coordinates, motion m = (ω, v) with
//! v the velocity of the body point at the frame origin, force f = (n, f)
//! with the moment about the origin. A joint's transform T_pc = P·J(s) maps
//! child to parent coordinates; with its rotation R and translation r, the
//! motion transform parent → child is (ω, v) ↦ (Rᵀω, Rᵀ(v − r × ω)) and the
//! force transform child → parent is (n, f) ↦ (R n + r × R f, R f).
//! Gravity is a fictitious upward acceleration of the base.

use nalgebra::{DMatrix, Matrix3, Matrix4, Matrix6, Vector3, Vector6};

use crate::bodies::{JointKind, Tree, Variable};
use crate::drives::DriveState;
use crate::kinematics::{rotation3, rotation3_cs, sin_cos, Axis, Motion4};

/// A spatial motion vector (ω, v), body coordinates.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Motion {
    /// Angular part, rad/s (or rad/s²).
    pub w: Vector3<f64>,
    /// Linear part, m/s (or m/s²).
    pub v: Vector3<f64>,
}

/// A spatial force vector (n, f), body coordinates, moment about the origin.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Force {
    /// Moment, N·m.
    pub n: Vector3<f64>,
    /// Force, N.
    pub f: Vector3<f64>,
}

impl Motion {
    fn scale(&self, s: f64) -> Motion {
        Motion { w: self.w * s, v: self.v * s }
    }
    fn add(&self, o: &Motion) -> Motion {
        Motion { w: self.w + o.w, v: self.v + o.v }
    }
    /// Motion cross product m × m'.
    fn cross(&self, o: &Motion) -> Motion {
        Motion { w: self.w.cross(&o.w), v: self.w.cross(&o.v) + self.v.cross(&o.w) }
    }
    /// Force cross product m ×* f.
    fn cross_force(&self, f: &Force) -> Force {
        Force { n: self.w.cross(&f.n) + self.v.cross(&f.f), f: self.w.cross(&f.f) }
    }
    fn dot(&self, f: &Force) -> f64 {
        self.w.dot(&f.n) + self.v.dot(&f.f)
    }
}

impl Force {
    fn add(&self, o: &Force) -> Force {
        Force { n: self.n + o.n, f: self.f + o.f }
    }
    fn sub(&self, o: &Force) -> Force {
        Force { n: self.n - o.n, f: self.f - o.f }
    }
}

/// Motion from parent to child coordinates for a joint with rotation `r`
/// (child → parent) and child origin `p` in parent coordinates.
#[inline(always)]
fn motion_to_child(r: &Matrix3<f64>, p: &Vector3<f64>, m: &Motion) -> Motion {
    Motion { w: r.tr_mul(&m.w), v: r.tr_mul(&(m.v - p.cross(&m.w))) }
}

/// Force from child to parent coordinates.
#[inline(always)]
fn force_to_parent(r: &Matrix3<f64>, p: &Vector3<f64>, f: &Force) -> Force {
    let ff = r * f.f;
    Force { n: r * f.n + p.cross(&ff), f: ff }
}

/// A rigid body's inertia in compact form: mass m, first moment h = m·c and
/// rotational inertia about the frame origin Ī.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Inertia {
    m: f64,
    h: Vector3<f64>,
    i: Matrix3<f64>,
}

impl Inertia {
    fn from_pseudo(h4: &Matrix4<f64>) -> Self {
        let j = h4.fixed_view::<3, 3>(0, 0).into_owned();
        Inertia {
            m: h4[(3, 3)],
            h: Vector3::new(h4[(0, 3)], h4[(1, 3)], h4[(2, 3)]),
            i: Matrix3::identity() * j.trace() - j,
        }
    }
    /// I·m.
    fn apply(&self, a: &Motion) -> Force {
        Force { n: self.i * a.w + self.h.cross(&a.v), f: a.v * self.m - self.h.cross(&a.w) }
    }
}

fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

impl Inertia {
    /// The 6×6 spatial inertia [[Ī, h̃], [h̃ᵀ, m·1]].
    fn matrix(&self) -> Matrix6<f64> {
        let mut m = Matrix6::zeros();
        let h = skew(&self.h);
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.i);
        m.fixed_view_mut::<3, 3>(0, 3).copy_from(&h);
        m.fixed_view_mut::<3, 3>(3, 0).copy_from(&h.transpose());
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&(Matrix3::identity() * self.m));
        m
    }
}

fn six(m: &Motion) -> Vector6<f64> {
    Vector6::new(m.w.x, m.w.y, m.w.z, m.v.x, m.v.y, m.v.z)
}

fn force_of(v: &Vector6<f64>) -> Force {
    Force { n: Vector3::new(v[0], v[1], v[2]), f: Vector3::new(v[3], v[4], v[5]) }
}

fn six_f(f: &Force) -> Vector6<f64> {
    Vector6::new(f.n.x, f.n.y, f.n.z, f.f.x, f.f.y, f.f.z)
}

/// The motion transform parent → child as a 6×6 matrix [[Rᵀ, 0], [−Rᵀ r̃, Rᵀ]]
/// (the reference for the block-wise [`inertia_to_parent`]).
#[cfg(test)]
fn motion_matrix(r: &Matrix3<f64>, p: &Vector3<f64>) -> Matrix6<f64> {
    let e = r.transpose();
    let mut x = Matrix6::zeros();
    x.fixed_view_mut::<3, 3>(0, 0).copy_from(&e);
    x.fixed_view_mut::<3, 3>(3, 3).copy_from(&e);
    x.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-e * skew(p)));
    x
}

/// p̃ M (p̃ x = p × x), column by column.
#[inline(always)]
fn skew_mul(p: &Vector3<f64>, m: &Matrix3<f64>) -> Matrix3<f64> {
    Matrix3::from_columns(&[p.cross(&m.column(0)), p.cross(&m.column(1)), p.cross(&m.column(2))])
}

/// M p̃, row by row: a row mᵀ gives mᵀp̃ = −(p × m)ᵀ.
#[inline(always)]
fn mul_skew(m: &Matrix3<f64>, p: &Vector3<f64>) -> Matrix3<f64> {
    let row = |k: usize| -p.cross(&m.row(k).transpose());
    Matrix3::from_rows(&[row(0).transpose(), row(1).transpose(), row(2).transpose()])
}

/// A joint rotation for the inertia transforms: a [`Turn`] where it is one.
#[derive(Debug, Clone, Copy)]
enum Rotation<'a> {
    Turn(Turn),
    Matrix(&'a Matrix3<f64>),
}

impl<'a> Rotation<'a> {
    /// The rotation of body `b`'s joint in `c`.
    fn of(c: &'a RecursiveCache, b: usize) -> Self {
        c.joint_turn[b].map_or(Rotation::Matrix(&c.joint_rot[b]), Rotation::Turn)
    }
}

/// R M Rᵀ, skipped when R is the identity.
#[inline(always)]
fn rotate_block(r: Rotation, m: &Matrix3<f64>) -> Matrix3<f64> {
    match r {
        Rotation::Turn(t) => t.similar(m),
        Rotation::Matrix(r) if *r == Matrix3::identity() => *m,
        Rotation::Matrix(r) => r * m * r.transpose(),
    }
}

/// Xᵀ I X for the motion transform X parent → child of a joint with
/// rotation `r` (child → parent) and translation `p`, by 3×3 blocks: with
/// I = [[A, B], [Bᵀ, C]] rotated to A' = RARᵀ, B' = RBRᵀ, C' = RCRᵀ,
/// the shift by p gives [[A' − B'p̃ − (B'p̃)ᵀ − p̃C'p̃, B' + p̃C'], [·ᵀ, C']].
fn inertia_to_parent(r: Rotation, p: &Vector3<f64>, i: &Matrix6<f64>) -> Matrix6<f64> {
    let a = rotate_block(r, &i.fixed_view::<3, 3>(0, 0).into_owned());
    let b = rotate_block(r, &i.fixed_view::<3, 3>(0, 3).into_owned());
    let c = rotate_block(r, &i.fixed_view::<3, 3>(3, 3).into_owned());
    let (a, b) = if *p == Vector3::zeros() {
        (a, b)
    } else {
        let bp = mul_skew(&b, p);
        (a - bp - bp.transpose() - skew_mul(p, &mul_skew(&c, p)), b + skew_mul(p, &c))
    };
    let mut out = Matrix6::zeros();
    out.fixed_view_mut::<3, 3>(0, 0).copy_from(&a);
    out.fixed_view_mut::<3, 3>(0, 3).copy_from(&b);
    out.fixed_view_mut::<3, 3>(3, 0).copy_from(&b.transpose());
    out.fixed_view_mut::<3, 3>(3, 3).copy_from(&c);
    out
}

/// The component (0..6) of S = ±eⱼ and its sign, for a joint along a body axis.
fn axis_component(kind: &JointKind) -> Option<(usize, f64)> {
    match *kind {
        JointKind::Fixed => None,
        JointKind::Revolute { axis, sign } => Some((axis.index(), sign)),
        JointKind::Prismatic { axis, sign } => Some((3 + axis.index(), sign)),
    }
}

/// The joint transform P·M(s) as rotation (child → parent) and child origin
/// in parent coordinates, from the placement split into rotation `pr`
/// (`None`: identity) and translation `pp`. Equals [`crate::bodies::Joint::pose`]
/// without the 4×4 products.
fn joint_transform(
    pr: Option<&Matrix3<f64>>,
    pp: &Vector3<f64>,
    kind: &JointKind,
    s: f64,
) -> (Matrix3<f64>, Vector3<f64>) {
    let rotate = |m: Matrix3<f64>| pr.map_or(m, |p| p * m);
    match *kind {
        JointKind::Fixed => (pr.copied().unwrap_or_else(Matrix3::identity), *pp),
        JointKind::Revolute { axis, sign } => (rotate(rotation3(axis, sign * s)), *pp),
        JointKind::Prismatic { axis, sign } => {
            let mut d = Vector3::zeros();
            d[axis.index()] = sign * s;
            (pr.copied().unwrap_or_else(Matrix3::identity), pp + rotate(Matrix3::identity()) * d)
        }
    }
}

/// The motion subspace S of a joint along a body axis (zero when rigid).
fn joint_axis(kind: &JointKind) -> Motion {
    let unit = |axis: Axis, sign: f64| {
        let mut e = Vector3::zeros();
        e[axis.index()] = sign;
        e
    };
    match *kind {
        JointKind::Fixed => Motion::default(),
        JointKind::Revolute { axis, sign } => Motion { w: unit(axis, sign), v: Vector3::zeros() },
        JointKind::Prismatic { axis, sign } => Motion { w: Vector3::zeros(), v: unit(axis, sign) },
    }
}

/// A rotation about a coordinate axis, kept as the axis and the angle's
/// cosine and sine. Products with it mix two rows or columns instead of
/// all three; each axis is written out, since stores to run-time indices
/// would stall the vector loads that follow.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Turn {
    axis: Axis,
    c: f64,
    s: f64,
}

impl Turn {
    fn new(axis: Axis, angle: f64) -> Self {
        let (s, c) = sin_cos(angle);
        Turn { axis, c, s }
    }
    fn matrix(&self) -> Matrix3<f64> {
        rotation3_cs(self.axis, self.c, self.s)
    }
    /// M R: with R = [[c, −s], [s, c]] in the plane (i, j), column i
    /// becomes c·mᵢ + s·mⱼ and column j becomes c·mⱼ − s·mᵢ.
    #[inline(always)]
    fn right_of(&self, m: &Matrix3<f64>) -> Matrix3<f64> {
        let (c, s) = (self.c, self.s);
        let (m0, m1, m2) = (m.column(0).into_owned(), m.column(1).into_owned(), m.column(2).into_owned());
        let cols = match self.axis {
            Axis::X => [m0, m1 * c + m2 * s, m2 * c - m1 * s],
            Axis::Y => [m0 * c - m2 * s, m1, m2 * c + m0 * s],
            Axis::Z => [m0 * c + m1 * s, m1 * c - m0 * s, m2],
        };
        Matrix3::from_columns(&cols)
    }
    /// R M Rᵀ.
    #[inline(always)]
    fn similar(&self, m: &Matrix3<f64>) -> Matrix3<f64> {
        match self.axis {
            Axis::X => similar_in_plane::<1, 2, 0>(self.c, self.s, m),
            Axis::Y => similar_in_plane::<2, 0, 1>(self.c, self.s, m),
            Axis::Z => similar_in_plane::<0, 1, 2>(self.c, self.s, m),
        }
    }
    /// Rᵀ x.
    #[inline(always)]
    fn tr_apply(&self, x: &Vector3<f64>) -> Vector3<f64> {
        let (c, s) = (self.c, self.s);
        match self.axis {
            Axis::X => Vector3::new(x.x, c * x.y + s * x.z, c * x.z - s * x.y),
            Axis::Y => Vector3::new(c * x.x - s * x.z, x.y, c * x.z + s * x.x),
            Axis::Z => Vector3::new(c * x.x + s * x.y, c * x.y - s * x.x, x.z),
        }
    }
}

/// R M Rᵀ for the rotation R by (c, s) in the plane (I, J) about axis K:
/// row and column K keep their K entry and turn their I, J entries, the
/// (I, J) block becomes R₂ M₂ R₂ᵀ. 24 products instead of 54.
#[inline(always)]
fn similar_in_plane<const I: usize, const J: usize, const K: usize>(c: f64, s: f64, m: &Matrix3<f64>) -> Matrix3<f64> {
    let mut out = [[0.0; 3]; 3];
    out[K][K] = m[(K, K)];
    out[I][K] = c * m[(I, K)] - s * m[(J, K)];
    out[J][K] = s * m[(I, K)] + c * m[(J, K)];
    out[K][I] = c * m[(K, I)] - s * m[(K, J)];
    out[K][J] = s * m[(K, I)] + c * m[(K, J)];
    // R₂ M₂ first, then times R₂ᵀ.
    let (ii, ij) = (c * m[(I, I)] - s * m[(J, I)], c * m[(I, J)] - s * m[(J, J)]);
    let (ji, jj) = (s * m[(I, I)] + c * m[(J, I)], s * m[(I, J)] + c * m[(J, J)]);
    out[I][I] = c * ii - s * ij;
    out[I][J] = s * ii + c * ij;
    out[J][I] = c * ji - s * jj;
    out[J][J] = s * ji + c * jj;
    Matrix3::new(out[0][0], out[0][1], out[0][2], out[1][0], out[1][1], out[1][2], out[2][0], out[2][1], out[2][2])
}

/// What the articulated-body algorithm does at a body.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Step {
    /// One joint of one degree of freedom: the recursion of RBDA §7.3.
    Single,
    /// The last body of a spherical group: three revolute coordinates about
    /// one point (the Rx·Ry·Rz of a spring-damping element), joined through
    /// the massless frames `first` and `mid`, handled as one joint with
    /// three degrees of freedom.
    Spherical {
        /// The group's first joint's body (its parent is the group's parent).
        first: usize,
        /// The middle body.
        mid: usize,
        /// The coordinates of the three joints, first to last.
        coordinates: [usize; 3],
    },
    /// A massless frame inside a spherical group: no step of its own.
    Inner,
}

/// Per-group terms of the spherical step, from the backward sweep for the
/// forward sweep (all in the coordinates of the group's last body).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct SphericalTerms {
    /// The inverse of the rotational block A of the articulated inertia.
    a_inv: Matrix3<f64>,
    /// The coupling block B (moment per linear acceleration).
    b: Matrix3<f64>,
    /// μ − pᴬₙ: the joint moment less the moment part of the bias force.
    w0: Vector3<f64>,
    /// The inverse of S = [s₀ s₁ s₂], the three joint axes.
    s_inv: Matrix3<f64>,
    /// The group's rotation (last body → the group's parent).
    rot: Matrix3<f64>,
    /// The group's velocity-product acceleration Σ Xᵢ vᵢ × Sᵢṡᵢ.
    vp: Motion,
}

/// The articulated-body algorithm's step at each body. A body ends a
/// spherical group when it and its two ancestors are revolute joints on
/// coordinates with three different axes, about one point (no translation
/// in the last two placements), and the two ancestors are massless frames
/// with one child each.
fn plan_steps(tree: &Tree) -> Vec<Step> {
    let bodies = tree.bodies();
    let mut children = vec![0usize; bodies.len()];
    for b in bodies {
        if let Some(p) = b.parent {
            children[p] += 1;
        }
    }
    let revolute_axis = |b: usize| match (bodies[b].joint.kind, bodies[b].joint.variable) {
        (JointKind::Revolute { axis, .. }, Variable::Coordinate(k)) => Some((axis, k)),
        _ => None,
    };
    let at_origin = |b: usize| bodies[b].joint.placement.fixed_view::<3, 1>(0, 3) == Vector3::zeros();
    let massless = |b: usize| bodies[b].inertia.h == Matrix4::zeros();
    let mut steps = vec![Step::Single; bodies.len()];
    for b in 0..bodies.len() {
        let Some(mid) = bodies[b].parent else { continue };
        let Some(first) = bodies[mid].parent else { continue };
        let (Some((x0, k0)), Some((x1, k1)), Some((x2, k2))) =
            (revolute_axis(first), revolute_axis(mid), revolute_axis(b))
        else {
            continue;
        };
        let grouped = x0 != x1
            && x1 != x2
            && x0 != x2
            && at_origin(mid)
            && at_origin(b)
            && massless(first)
            && massless(mid)
            && children[first] == 1
            && children[mid] == 1
            && steps[first] == Step::Single
            && steps[mid] == Step::Single
            && bodies[b].inertia.mass() > 0.0;
        if grouped {
            steps[first] = Step::Inner;
            steps[mid] = Step::Inner;
            steps[b] = Step::Spherical { first, mid, coordinates: [k0, k1, k2] };
        }
    }
    steps
}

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
    /// Each joint's constant placement split into its rotation (`None`:
    /// the identity) and translation, for [`joint_transform`].
    placement_rot: Vec<Option<Matrix3<f64>>>,
    placement_pos: Vec<Vector3<f64>>,
    /// Whether a joint keeps the origin where it is: a rotation or a rigid
    /// joint whose placement does not translate (inside the groups).
    at_origin: Vec<bool>,
    base_rot: Matrix3<f64>,
    base_pos: Vector3<f64>,
    base_vel: Motion,
    /// Base acceleration with gravity as an upward acceleration.
    base_acc: Motion,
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
    pub fn point_position(&self, b: usize, r: &Vector3<f64>) -> Vector3<f64> {
        self.world_pos[b] + self.world_rot[b] * r
    }

    /// Velocity in {0} of the point at local coordinates `r` of body `b`, m/s.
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
    pub fn add_point_force(&mut self, b: usize, r: &Vector3<f64>, force: &Vector3<f64>) {
        let f = self.world_rot[b].tr_mul(force);
        let e = &mut self.external[b];
        e.n += r.cross(&f);
        e.f += f;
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

    for (b, body) in tree.bodies().iter().enumerate() {
        let (s, sd, sdd) = match body.joint.variable {
            Variable::None => (0.0, 0.0, 0.0),
            Variable::Coordinate(k) => (q[k], qd[k], 0.0),
            Variable::Input(i) => (inputs[i].position, inputs[i].speed, inputs[i].acceleration),
        };
        let (prot, ppos, pvel) = match body.parent {
            Some(pb) => (c.world_rot[pb], c.world_pos[pb], c.vel[pb]),
            None => (c.base_rot, c.base_pos, c.base_vel),
        };
        let (jr, jp, v) = match (c.placement_rot[b].is_some(), body.joint.kind) {
            // A rotation about a body axis: only two columns mix.
            (false, JointKind::Revolute { axis, sign }) => {
                let turn = Turn::new(axis, sign * s);
                let jp = c.placement_pos[b];
                c.joint_turn[b] = Some(turn);
                c.world_rot[b] = turn.right_of(&prot);
                let shifted = if c.at_origin[b] { pvel.v } else { pvel.v - jp.cross(&pvel.w) };
                let v = Motion { w: turn.tr_apply(&pvel.w), v: turn.tr_apply(&shifted) };
                (turn.matrix(), jp, v)
            }
            _ => {
                let (jr, jp) = joint_transform(c.placement_rot[b].as_ref(), &c.placement_pos[b], &body.joint.kind, s);
                c.joint_turn[b] = None;
                c.world_rot[b] = prot * jr;
                (jr, jp, motion_to_child(&jr, &jp, &pvel))
            }
        };
        c.world_pos[b] = if c.at_origin[b] { ppos } else { ppos + prot * jp };
        let axis = c.axis[b];
        let joint_vel = axis.scale(sd);
        let v = v.add(&joint_vel);
        if c.steps[b] == Step::Single {
            // Groups form theirs in the articulated-body step, and the
            // Newton–Euler pass computes its own.
            c.vp[b] = v.cross(&joint_vel);
        }
        c.vel[b] = v;
        c.joint_rot[b] = jr;
        c.joint_pos[b] = jp;
        c.rate[b] = sd;
        c.input_acc[b] = sdd;
        c.external[b] = Force::default();
    }
}

/// Recursive Newton–Euler: the generalized forces τ that produce the
/// accelerations `qdd` (or q̈ = 0 when `None`) under the base motion,
/// gravity, the velocities of [`forward`] and the external forces. With
/// q̈ = 0, τ = e − Q_ext, the bias of (3.38) less the external forces'
/// generalized forces. Writes the first `tau.len()` coordinates and keeps
/// the joint forces for [`RecursiveCache::joint_force`].
pub fn inverse_dynamics(tree: &Tree, c: &mut RecursiveCache, qdd: Option<&[f64]>, tau: &mut [f64]) {
    for (b, body) in tree.bodies().iter().enumerate() {
        let sdd = match body.joint.variable {
            Variable::Coordinate(k) => qdd.map_or(0.0, |a| a[k]),
            Variable::Input(_) => c.input_acc[b],
            Variable::None => 0.0,
        };
        let pacc = match body.parent {
            Some(pb) => c.acc[pb],
            None => c.base_acc,
        };
        let vp = c.vel[b].cross(&c.axis[b].scale(c.rate[b]));
        let a = motion_to_child(&c.joint_rot[b], &c.joint_pos[b], &pacc).add(&c.axis[b].scale(sdd)).add(&vp);
        c.acc[b] = a;
        let inertia = &c.inertia[b];
        let v = c.vel[b];
        c.force[b] = inertia.apply(&a).add(&v.cross_force(&inertia.apply(&v))).sub(&c.external[b]);
    }
    backward(tree, c, tau);
}

/// The backward pass of RNEA: accumulates each body's force into its
/// parent's and projects it on the joint axis, τₖ = S·f.
fn backward(tree: &Tree, c: &mut RecursiveCache, tau: &mut [f64]) {
    for (b, body) in tree.bodies().iter().enumerate().rev() {
        if let Variable::Coordinate(k) = body.joint.variable {
            if k < tau.len() {
                tau[k] = c.axis[b].dot(&c.force[b]);
            }
        }
        if let Some(pb) = body.parent {
            let up = force_to_parent(&c.joint_rot[b], &c.joint_pos[b], &c.force[b]);
            c.force[pb] = c.force[pb].add(&up);
        }
    }
}

/// The generalized forces of the external forces alone, with the sign of
/// τ: τₖ = −Σ (∂pᵢ/∂qₖ)·Fᵢ (one backward pass; poses from [`forward`]).
pub fn external_generalized_forces(tree: &Tree, c: &mut RecursiveCache, tau: &mut [f64]) {
    for (b, _) in tree.bodies().iter().enumerate() {
        c.force[b] = Force::default().sub(&c.external[b]);
    }
    backward(tree, c, tau);
}

/// Composite-rigid-body algorithm: the mass matrix A of the tree's
/// coordinates, written into the leading block of `a`.
pub fn mass_matrix(tree: &Tree, c: &mut RecursiveCache, a: &mut DMatrix<f64>) {
    let n = tree.coordinate_count();
    for k in 0..n {
        for l in 0..n {
            a[(k, l)] = 0.0;
        }
    }
    for (b, body) in tree.bodies().iter().enumerate() {
        c.composite[b] = body.inertia.h;
    }
    // Accumulate composite inertias from the leaves: H_p += T H_c Tᵀ.
    for (b, body) in tree.bodies().iter().enumerate().rev() {
        if let Some(pb) = body.parent {
            let mut t = Matrix4::identity();
            t.fixed_view_mut::<3, 3>(0, 0).copy_from(&c.joint_rot[b]);
            t.fixed_view_mut::<3, 1>(0, 3).copy_from(&c.joint_pos[b]);
            let moved = t * c.composite[b] * t.transpose();
            c.composite[pb] += moved;
        }
    }
    for (b, body) in tree.bodies().iter().enumerate() {
        let Variable::Coordinate(k) = body.joint.variable else { continue };
        let mut f = Inertia::from_pseudo(&c.composite[b]).apply(&c.axis[b]);
        a[(k, k)] = c.axis[b].dot(&f);
        let mut j = b;
        while let Some(pj) = tree.bodies()[j].parent {
            f = force_to_parent(&c.joint_rot[j], &c.joint_pos[j], &f);
            j = pj;
            if let Variable::Coordinate(l) = tree.bodies()[j].joint.variable {
                let v = c.axis[j].dot(&f);
                a[(k, l)] = v;
                a[(l, k)] = v;
            }
        }
    }
}

/// Articulated-body algorithm (Featherstone, RBDA §7.3): the accelerations
/// q̈ of the tree's coordinates under the joint forces `tau` (springs,
/// dampers, the shock absorber), the external forces, gravity and the base
/// motion, in time linear in the number of bodies. With zero velocities,
/// gravity and base motion this solves A x = τ.
///
/// Each spring-damping element's three rotations about one point are one
/// spherical step (RBDA §7.3 with a joint of three degrees of freedom,
/// motion subspace S = [s₀ s₁ s₂; 0]): with the articulated inertia
/// Iᴬ = [[A, B], [Bᵀ, C]] and bias pᴬ = (pₙ, p_f) at the joint point, and the
/// joint moment μ = S⁻ᵀτ (Sᵀμ = τ), the parent receives
/// Iᵃ = [[0, 0], [0, C − BᵀA⁻¹B]] and pᵃ = (μ, p_f + BᵀA⁻¹(μ − pₙ) + Iᵃc),
/// and the forward sweep gives the body's angular acceleration
/// A⁻¹(μ − pₙ − B a′ᵥ) and S q̈ = that − a′_ω, with a′ the acceleration
/// before the joint. Its massless middle frames need no step of their own.
pub fn articulated_body(tree: &Tree, c: &mut RecursiveCache, tau: &[f64], qdd: &mut [f64]) {
    let bodies = tree.bodies();
    for b in 0..bodies.len() {
        if c.steps[b] == Step::Inner {
            continue;
        }
        c.art_inertia[b] = c.spatial_inertia[b];
        let bias = match c.massless[b] {
            true => Force::default().sub(&c.external[b]),
            false => {
                let v = c.vel[b];
                v.cross_force(&c.inertia[b].apply(&v)).sub(&c.external[b])
            }
        };
        c.art_bias[b] = six_f(&bias);
    }
    for (b, body) in bodies.iter().enumerate().rev() {
        match c.steps[b] {
            Step::Inner => {}
            Step::Single => single_backward(body, b, c, tau),
            Step::Spherical { first, mid, coordinates } => {
                spherical_backward(tree, [first, mid, b], coordinates, c, tau)
            }
        }
    }
    for (b, body) in bodies.iter().enumerate() {
        match c.steps[b] {
            Step::Inner => {}
            Step::Single => {
                let pacc = body.parent.map_or(c.base_acc, |pb| c.acc[pb]);
                let mut a = to_child(c, b, &pacc).add(&c.vp[b]);
                match body.joint.variable {
                    Variable::Coordinate(k) => {
                        let acc = (c.art_tau[b] - c.art_u[b].dot(&six(&a))) / c.art_d[b];
                        qdd[k] = acc;
                        a = a.add(&c.axis[b].scale(acc));
                    }
                    Variable::Input(_) => a = a.add(&c.axis[b].scale(c.input_acc[b])),
                    Variable::None => {}
                }
                c.acc[b] = a;
            }
            Step::Spherical { first, mid, coordinates } => {
                spherical_forward(tree, [first, mid, b], coordinates, c, qdd)
            }
        }
    }
}

/// The backward step of a one-degree-of-freedom (or rigid) joint: project
/// the articulated inertia and bias across the joint and add them to the
/// parent's.
fn single_backward(body: &crate::bodies::Body, b: usize, c: &mut RecursiveCache, tau: &[f64]) {
    if body.parent.is_none() && body.joint.variable == Variable::None {
        return; // a root welded to the base passes nothing on
    }
    // Velocity-product (and prescribed) acceleration of the joint.
    let mut cb = six(&c.vp[b]);
    if let Variable::Input(_) = body.joint.variable {
        cb += six(&c.axis[b]) * c.input_acc[b];
    }
    let ia = &c.art_inertia[b];
    let pa = c.art_bias[b];
    let (i_pass, p_pass) = if let Variable::Coordinate(k) = body.joint.variable {
        // Axis-aligned S: U = Iᴬ S is a column, D = Sᵀ Iᴬ S a diagonal entry.
        let (u, d, uu) = match axis_component(&body.joint.kind).filter(|(_, sg)| sg.abs() == 1.0) {
            Some((j, sign)) => (ia.column(j) * sign, ia[(j, j)], tau[k] - sign * pa[j]),
            None => {
                let s = six(&c.axis[b]);
                let u = ia * s;
                (u, s.dot(&u), tau[k] - s.dot(&pa))
            }
        };
        let u_d = u / d;
        let i_pass = ia - u_d * u.transpose();
        c.art_u[b] = u;
        c.art_d[b] = d;
        c.art_tau[b] = uu;
        (i_pass, pa + i_pass * cb + u_d * uu)
    } else if body.joint.kind == JointKind::Fixed {
        (*ia, pa) // no joint motion: no velocity-product term
    } else {
        (*ia, pa + ia * cb)
    };
    if let Some(pb) = body.parent {
        let moved = inertia_to_parent(Rotation::of(c, b), &c.joint_pos[b], &i_pass);
        c.art_inertia[pb] += moved;
        let up = force_to_parent(&c.joint_rot[b], &c.joint_pos[b], &force_of(&p_pass));
        c.art_bias[pb] += six_f(&up);
    }
}

/// The backward step of a spherical group `[first, mid, last]` with the
/// coordinates `k` of its joints.
fn spherical_backward(tree: &Tree, group: [usize; 3], k: [usize; 3], c: &mut RecursiveCache, tau: &[f64]) {
    let [first, mid, last] = group;
    let (r1, r2) = (c.joint_rot[mid], c.joint_rot[last]);
    // The joint axes in the last body's coordinates (no translations inside
    // the group, so motions only rotate).
    let s2 = c.axis[last].w;
    let s1 = rotate_to_child(c, last, &c.axis[mid]).w;
    let s0 = rotate_to_child(c, last, &rotate_to_child(c, mid, &c.axis[first])).w;
    let s_inv = inverse3(&Matrix3::from_columns(&[s0, s1, s2]));
    let mu = s_inv.tr_mul(&Vector3::new(tau[k[0]], tau[k[1]], tau[k[2]]));
    let ia = &c.art_inertia[last];
    let a = ia.fixed_view::<3, 3>(0, 0).into_owned();
    let bm = ia.fixed_view::<3, 3>(0, 3).into_owned();
    let cm = ia.fixed_view::<3, 3>(3, 3).into_owned();
    // A⁻¹ = adj(A)/det(A), with the division kept off the chain of
    // products that leads to the parent's inertia: BᵀA⁻¹B = (Bᵀ adj(A) B)/det.
    let (adj, det) = adjugate3(&a);
    let bt_adj = bm.tr_mul(&adj);
    let inv_det = if det == 0.0 { f64::NAN } else { 1.0 / det };
    let c_pass = cm - (bt_adj * bm) * inv_det;
    let bt_ainv = bt_adj * inv_det;
    let a_inv = adj * inv_det;
    let pa = &c.art_bias[last];
    let w0 = mu - Vector3::new(pa[0], pa[1], pa[2]);
    // The group's velocity-product acceleration in the last body.
    // With σᵢ = sᵢṡᵢ and Σ = σ₀ + σ₁ + σ₂ (the three bodies share an
    // origin, so their linear velocities agree), Σᵢ vᵢ × σᵢ is
    // (ω × Σ + σ₀ × σ₁ + (σ₀ + σ₁) × σ₂, v × Σ) with (ω, v) the last body's.
    let (g0, g1, g2) = (s0 * c.rate[first], s1 * c.rate[mid], s2 * c.rate[last]);
    let sum = g0 + g1 + g2;
    let vl = &c.vel[last];
    let vp = Motion { w: vl.w.cross(&sum) + g0.cross(&g1) + (g0 + g1).cross(&g2), v: vl.v.cross(&sum) };
    let f_pass = Vector3::new(pa[3], pa[4], pa[5]) + bt_ainv * w0 + c_pass * vp.v;
    let r = match (c.joint_turn[mid], c.joint_turn[last]) {
        (Some(t1), Some(t2)) => t2.right_of(&t1.right_of(&c.joint_rot[first])),
        _ => c.joint_rot[first] * r1 * r2,
    };
    c.spherical[last] = SphericalTerms { a_inv, b: bm, w0, s_inv, rot: r, vp };
    if let Some(pb) = tree.bodies()[first].parent {
        let p = c.joint_pos[first];
        add_force_inertia_to_parent(Rotation::Matrix(&r), &p, &c_pass, &mut c.art_inertia[pb]);
        let up = force_to_parent(&r, &p, &Force { n: mu, f: f_pass });
        c.art_bias[pb] += six_f(&up);
    }
}

/// The forward step of a spherical group: its three accelerations q̈ and
/// the spatial acceleration of its last body.
fn spherical_forward(tree: &Tree, group: [usize; 3], k: [usize; 3], c: &mut RecursiveCache, qdd: &mut [f64]) {
    let [first, _, last] = group;
    let pacc = tree.bodies()[first].parent.map_or(c.base_acc, |pb| c.acc[pb]);
    // a′: the last body's acceleration before the joint accelerations,
    // across the whole group at once.
    let g = &c.spherical[last];
    let a2 = motion_to_child(&g.rot, &c.joint_pos[first], &pacc).add(&g.vp);
    let w = g.a_inv * (g.w0 - g.b * a2.v);
    let q3 = g.s_inv * (w - a2.w);
    for j in 0..3 {
        qdd[k[j]] = q3[j];
    }
    // The middle frames' accelerations are left unset: nothing reads them
    // (inverse_dynamics computes its own).
    c.acc[last] = Motion { w, v: a2.v };
}

/// The inverse of a 3×3 matrix as its adjugate over its determinant, with
/// one division (nalgebra's `try_inverse` divides each entry); NaN entries
/// when it is singular, which the integrators report as a blow-up.
#[inline(always)]
fn inverse3(m: &Matrix3<f64>) -> Matrix3<f64> {
    let (adj, det) = adjugate3(m);
    if det == 0.0 {
        return Matrix3::from_element(f64::NAN);
    }
    adj * (1.0 / det)
}

/// The adjugate and the determinant of a 3×3 matrix: adj(M)·M = det(M)·1.
#[inline(always)]
fn adjugate3(m: &Matrix3<f64>) -> (Matrix3<f64>, f64) {
    let (c0, c1, c2) = (m.column(0), m.column(1), m.column(2));
    // The rows of the adjugate are the cross products of the columns.
    let (r0, r1, r2) = (c1.cross(&c2), c2.cross(&c0), c0.cross(&c1));
    (Matrix3::from_rows(&[r0.transpose(), r1.transpose(), r2.transpose()]), c0.dot(&r0))
}

/// A motion from the parent's to body `b`'s coordinates across its joint.
#[inline(always)]
fn to_child(c: &RecursiveCache, b: usize, m: &Motion) -> Motion {
    let p = &c.joint_pos[b];
    match c.joint_turn[b] {
        Some(t) => Motion { w: t.tr_apply(&m.w), v: t.tr_apply(&(m.v - p.cross(&m.w))) },
        None => motion_to_child(&c.joint_rot[b], p, m),
    }
}

/// A motion from the parent's to body `b`'s coordinates across a joint
/// without translation (inside a spherical group).
#[inline(always)]
fn rotate_to_child(c: &RecursiveCache, b: usize, m: &Motion) -> Motion {
    match c.joint_turn[b] {
        Some(t) => Motion { w: t.tr_apply(&m.w), v: t.tr_apply(&m.v) },
        None => Motion { w: c.joint_rot[b].tr_mul(&m.w), v: c.joint_rot[b].tr_mul(&m.v) },
    }
}

/// Adds Xᵀ [[0, 0], [0, C]] X — an articulated inertia that passes forces
/// only, at the child's origin — to the parent's articulated inertia `out`
/// (the special case A = B = 0 of [`inertia_to_parent`]).
fn add_force_inertia_to_parent(r: Rotation, p: &Vector3<f64>, c_child: &Matrix3<f64>, out: &mut Matrix6<f64>) {
    let c = rotate_block(r, c_child);
    if *p != Vector3::zeros() {
        let pc = skew_mul(p, &c);
        let a = -mul_skew(&pc, p);
        let mut aa = out.fixed_view_mut::<3, 3>(0, 0);
        aa += a;
        let mut ab = out.fixed_view_mut::<3, 3>(0, 3);
        ab += pc;
        let mut ba = out.fixed_view_mut::<3, 3>(3, 0);
        ba += pc.transpose();
    }
    let mut cc = out.fixed_view_mut::<3, 3>(3, 3);
    cc += c;
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::bodies::{Body, Joint, PseudoInertia};
    use crate::kinematics::{rotation, translation};

    /// A tree with every kind of step: a prescribed slew, spherical groups
    /// in two axis orders (one whose first placement also rotates, so its
    /// joint is no [`Turn`]), a pair of rotations that is no group, a
    /// prismatic joint and a welded body. Returns the tree and the bodies
    /// that carry mass.
    fn mixed_tree() -> (Tree, Vec<usize>) {
        let mut t = Tree::new();
        let mut next = 0;
        let add = |t: &mut Tree, parent, placement, kind, variable, mass: f64| {
            let inertia = if mass > 0.0 {
                PseudoInertia::from_central(
                    mass,
                    &Vector3::new(0.3, -0.2, 0.5),
                    &Matrix3::from_diagonal(&Vector3::new(2.0, 3.0, 4.0)),
                )
            } else {
                PseudoInertia::massless()
            };
            t.add(Body {
                name: format!("b{}", t.bodies().len()),
                parent,
                joint: Joint { placement, kind, variable },
                inertia,
            })
            .unwrap()
        };
        let mut coordinate = || {
            next += 1;
            Variable::Coordinate(next - 1)
        };
        let rev = |axis| JointKind::Revolute { axis, sign: 1.0 };
        let id = Matrix4::identity();
        let slew = add(&mut t, None, id, JointKind::Revolute { axis: Axis::Z, sign: -1.0 }, Variable::Input(0), 5.0);
        // Group 1: X, Y, Z from a translated placement.
        let g1a = add(&mut t, Some(slew), translation(&Vector3::new(1.0, 0.0, 2.0)), rev(Axis::X), coordinate(), 0.0);
        let g1b = add(&mut t, Some(g1a), id, rev(Axis::Y), coordinate(), 0.0);
        let g1 = add(&mut t, Some(g1b), id, rev(Axis::Z), coordinate(), 7.0);
        // Group 2: Z, X, Y; the first placement rotates as well.
        let tilted = translation(&Vector3::new(0.0, 1.5, 0.0)) * rotation(Axis::X, 0.4);
        let g2a = add(&mut t, Some(g1), tilted, rev(Axis::Z), coordinate(), 0.0);
        let g2b = add(&mut t, Some(g2a), id, rev(Axis::X), coordinate(), 0.0);
        let g2 = add(&mut t, Some(g2b), id, rev(Axis::Y), coordinate(), 4.0);
        // Two rotations only: single steps through a massless frame.
        let p1 = add(&mut t, Some(g1), translation(&Vector3::new(0.5, 0.5, 0.0)), rev(Axis::Y), coordinate(), 0.0);
        let p2 = add(&mut t, Some(p1), id, JointKind::Revolute { axis: Axis::X, sign: -1.0 }, coordinate(), 3.0);
        let slide = add(
            &mut t,
            Some(g2),
            translation(&Vector3::new(0.2, 0.0, 0.7)),
            JointKind::Prismatic { axis: Axis::Z, sign: 1.0 },
            coordinate(),
            2.0,
        );
        let welded =
            add(&mut t, Some(slide), translation(&Vector3::new(0.0, 0.3, 0.0)), JointKind::Fixed, Variable::None, 1.5);
        (t, vec![slew, g1, g2, p2, slide, welded])
    }

    #[test]
    fn spherical_steps_agree_with_the_mass_matrix_and_newton_euler() {
        let (tree, massive) = mixed_tree();
        let steps = plan_steps(&tree);
        let groups: Vec<usize> =
            steps.iter().enumerate().filter(|(_, s)| matches!(s, Step::Spherical { .. })).map(|(b, _)| b).collect();
        assert_eq!(groups, vec![3, 6], "the two triples are groups, the pair is not");
        let n = tree.coordinate_count();
        let mut seed = 11u64;
        let mut rnd = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        let base = Motion4::translation(
            &Vector3::new(0.1, -0.2, 0.3),
            &Vector3::new(0.4, 0.1, -0.3),
            &Vector3::new(-0.5, 0.8, 1.1),
        )
        .then(&Motion4::rotation(Axis::X, 0.05, 0.2, -0.3))
        .then(&Motion4::rotation(Axis::Y, -0.03, 0.1, 0.4));
        let inputs = [DriveState { position: 0.7, speed: 0.3, acceleration: -0.2 }];
        let mut c = RecursiveCache::new(&tree);
        for _ in 0..10 {
            // Angles beyond the series range of sin_cos too.
            let q: Vec<f64> = (0..n).map(|_| 0.6 * rnd()).collect();
            let qd: Vec<f64> = (0..n).map(|_| 2.0 * rnd()).collect();
            let tau: Vec<f64> = (0..n).map(|_| 50.0 * rnd()).collect();
            forward(&tree, &base, 9.81, &q, &qd, &inputs, &mut c);
            for &b in &massive {
                let f = Vector3::new(30.0 * rnd(), 30.0 * rnd(), 30.0 * rnd());
                c.add_point_force(b, &Vector3::new(rnd(), rnd(), rnd()), &f);
            }
            let mut qdd = vec![0.0; n];
            articulated_body(&tree, &mut c, &tau, &mut qdd);
            // Independently: A q̈ = τ − (e − Q_ext), joint by joint.
            let mut bias = vec![0.0; n];
            inverse_dynamics(&tree, &mut c, None, &mut bias);
            let mut a = DMatrix::zeros(n, n);
            mass_matrix(&tree, &mut c, &mut a);
            let rhs = nalgebra::DVector::from_iterator(n, tau.iter().zip(&bias).map(|(t, e)| t - e));
            let expected = a.cholesky().expect("positive definite").solve(&rhs);
            for k in 0..n {
                let scale = 1.0 + expected[k].abs();
                assert!((qdd[k] - expected[k]).abs() < 1e-10 * scale, "q̈{k}: {} against {}", qdd[k], expected[k]);
            }
        }
    }

    #[test]
    fn joint_transform_equals_the_joint_pose() {
        let placements = [
            translation(&Vector3::new(0.3, -1.0, 2.0)),
            translation(&Vector3::new(0.3, -1.0, 2.0)) * rotation(Axis::Y, 0.7) * rotation(Axis::X, -0.2),
        ];
        for placement in placements {
            for axis in [Axis::X, Axis::Y, Axis::Z] {
                for kind in [
                    JointKind::Fixed,
                    JointKind::Revolute { axis, sign: -1.0 },
                    JointKind::Prismatic { axis, sign: 1.0 },
                ] {
                    let joint = Joint { placement, kind, variable: Variable::None };
                    let r = placement.fixed_view::<3, 3>(0, 0).into_owned();
                    let pr = (r != Matrix3::identity()).then_some(r);
                    let pp = placement.fixed_view::<3, 1>(0, 3).into_owned();
                    for s in [0.01, 1.3] {
                        let (jr, jp) = joint_transform(pr.as_ref(), &pp, &kind, s);
                        let pose = joint.pose(s);
                        assert!((jr - pose.fixed_view::<3, 3>(0, 0)).abs().max() < 1e-15);
                        assert!((jp - pose.fixed_view::<3, 1>(0, 3)).abs().max() < 1e-15);
                    }
                }
            }
        }
    }

    #[test]
    fn inverse3_inverts_and_reports_singular_matrices() {
        let m = Matrix3::new(4.0, 1.0, -2.0, 0.5, 3.0, 1.0, -1.0, 2.0, 5.0);
        assert!((inverse3(&m) * m - Matrix3::identity()).abs().max() < 1e-15);
        let singular = Matrix3::new(1.0, 2.0, 3.0, 2.0, 4.0, 6.0, 0.0, 1.0, 1.0);
        assert!(inverse3(&singular).iter().all(|v| v.is_nan()));
    }

    #[test]
    fn block_inertia_transforms_match_the_full_product() {
        let mut seed = 3u64;
        let mut rnd = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        for _ in 0..20 {
            let m = Matrix6::from_fn(|_, _| rnd());
            let i = m * m.transpose();
            let r = crate::kinematics::rotation(crate::kinematics::Axis::Z, rnd())
                * crate::kinematics::rotation(crate::kinematics::Axis::X, rnd());
            let r = r.fixed_view::<3, 3>(0, 0).into_owned();
            let turns = [Axis::X, Axis::Y, Axis::Z].map(|axis| Turn::new(axis, 3.0 * rnd()));
            for p in [Vector3::new(rnd(), rnd(), rnd()), Vector3::zeros()] {
                let x = motion_matrix(&r, &p);
                let full = x.transpose() * i * x;
                assert!((inertia_to_parent(Rotation::Matrix(&r), &p, &i) - full).abs().max() < 1e-12);
                for t in turns {
                    let x = motion_matrix(&t.matrix(), &p);
                    let full = x.transpose() * i * x;
                    assert!((inertia_to_parent(Rotation::Turn(t), &p, &i) - full).abs().max() < 1e-12);
                    // The turn's own products against the matrix it stands for.
                    let m = Matrix3::from_fn(|_, _| rnd());
                    let v = Vector3::new(rnd(), rnd(), rnd());
                    assert!((t.right_of(&m) - m * t.matrix()).abs().max() < 1e-15);
                    assert!((t.tr_apply(&v) - t.matrix().tr_mul(&v)).abs().max() < 1e-15);
                }
            }
        }
    }
}
