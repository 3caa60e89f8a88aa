//! The articulated-body algorithm (Featherstone, RBDA §7.3): q̈ itself, the
//! right-hand side, in time linear in the number of bodies, with each
//! spring-damping element's three rotations about one point taken as one
//! spherical step ([`articulated_body`]). Which bodies form such groups is
//! planned once per tree ([`plan_steps`]).

use nalgebra::{Matrix3, Matrix4, Matrix6, Vector3, Vector6};

use crate::model::bodies::{JointKind, Tree, Variable};

use super::spatial::{
    axis_component, force_of, force_to_parent, inertia_to_parent, is_zero3, motion_to_child, mul_skew, rotate_block,
    six, six_f, skew_mul, Force, Motion, Rotation, Turn,
};
use super::RecursiveCache;

/// What the articulated-body algorithm does at a body.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Step {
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
pub(super) struct SphericalTerms {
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
pub(super) fn plan_steps(tree: &Tree) -> Vec<Step> {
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

impl<'a> Rotation<'a> {
    /// The rotation of body `b`'s joint in `c`.
    fn of(c: &'a RecursiveCache, b: usize) -> Self {
        if c.unrotated[b] {
            return Rotation::Identity;
        }
        c.joint_turn[b].map_or(Rotation::Matrix(&c.joint_rot[b]), Rotation::Turn)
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
    let n = bodies.len();
    {
        // The per-body storage as slices of the tree's length: no bounds
        // checks on the body index in the loop.
        let (steps, prescribed, massless) = (&c.steps[..n], &c.prescribed[..n], &c.massless[..n]);
        let (spatial_inertia, inertia, vel, external) =
            (&c.spatial_inertia[..n], &c.inertia[..n], &c.vel[..n], &c.external[..n]);
        let (art_inertia, art_bias) = (&mut c.art_inertia[..n], &mut c.art_bias[..n]);
        // Bodies of prescribed motion (the base's welded pedestal, the
        // slewing part of a rigid crane) need no articulated inertia:
        // nothing reads it.
        for b in 0..n {
            if steps[b] == Step::Inner || prescribed[b] {
                continue;
            }
            art_inertia[b] = spatial_inertia[b];
            let bias = match massless[b] {
                true => Force::default().sub(&external[b]),
                false => {
                    let v = vel[b];
                    v.cross_force(&inertia[b].apply(&v)).sub(&external[b])
                }
            };
            art_bias[b] = six_f(&bias);
        }
    }
    for (b, body) in bodies.iter().enumerate().rev() {
        if c.prescribed[b] {
            continue;
        }
        match c.steps[b] {
            Step::Inner => {}
            Step::Single => single_backward(body, b, c, tau),
            Step::Spherical { first, mid, coordinates } => {
                spherical_backward(tree, [first, mid, b], coordinates, c, tau)
            }
        }
    }
    let (steps, joint_turn, joint_rot, joint_pos) =
        (&c.steps[..n], &c.joint_turn[..n], &c.joint_rot[..n], &c.joint_pos[..n]);
    let (vp, axis, input_acc) = (&c.vp[..n], &c.axis[..n], &c.input_acc[..n]);
    let (art_tau, art_u, art_d) = (&c.art_tau[..n], &c.art_u[..n], &c.art_d[..n]);
    let (spherical, acc) = (&c.spherical[..n], &mut c.acc[..n]);
    for (b, body) in bodies.iter().enumerate() {
        match steps[b] {
            Step::Inner => {}
            Step::Single => {
                let pacc = body.parent.map_or(&c.base_acc, |pb| &acc[pb]);
                let mut a = to_child(joint_turn[b], &joint_rot[b], &joint_pos[b], pacc).add(&vp[b]);
                match body.joint.variable {
                    Variable::Coordinate(k) => {
                        let qa = (art_tau[b] - art_u[b].dot(&six(&a))) / art_d[b];
                        qdd[k] = qa;
                        a = a.add(&axis[b].scale(qa));
                    }
                    Variable::Input(_) => a = a.add(&axis[b].scale(input_acc[b])),
                    Variable::None => {}
                }
                acc[b] = a;
            }
            Step::Spherical { first, coordinates, .. } => {
                let pacc = bodies[first].parent.map_or(&c.base_acc, |pb| &acc[pb]);
                acc[b] = spherical_forward(&spherical[b], &joint_pos[first], pacc, coordinates, qdd);
            }
        }
    }
}

/// The backward step of a one-degree-of-freedom (or rigid) joint: project
/// the articulated inertia and bias across the joint and add them to the
/// parent's.
fn single_backward(body: &crate::model::bodies::Body, b: usize, c: &mut RecursiveCache, tau: &[f64]) {
    // The parent that takes this body's articulated inertia and bias: none
    // for a root, nor for a parent of prescribed motion (which reads neither).
    let parent = body.parent.filter(|&pb| !c.prescribed[pb]);
    let ia = &c.art_inertia[b];
    let pa = &c.art_bias[b];
    if let Variable::Coordinate(k) = body.joint.variable {
        // Axis-aligned S: U = Iᴬ S is a column, D = Sᵀ Iᴬ S a diagonal entry.
        let (u, d, uu) = match axis_component(&body.joint.kind).filter(|(_, sg)| sg.abs() == 1.0) {
            Some((j, sign)) => (ia.column(j) * sign, ia[(j, j)], tau[k] - sign * pa[j]),
            None => {
                let s = six(&c.axis[b]);
                let u = ia * s;
                (u, s.dot(&u), tau[k] - s.dot(pa))
            }
        };
        c.art_u[b] = u;
        c.art_d[b] = d;
        c.art_tau[b] = uu;
        let Some(pb) = parent else { return };
        let ia = &c.art_inertia[b];
        let u_d = u / d;
        let i_pass = ia - u_d * u.transpose();
        // Velocity-product acceleration of the joint.
        let cb = six(&c.vp[b]);
        let p_pass = c.art_bias[b] + i_pass * cb + u_d * uu;
        pass_to_parent(c, b, pb, &i_pass, &p_pass);
    } else {
        let Some(pb) = parent else { return };
        let p_pass = if body.joint.kind == JointKind::Fixed {
            *pa // no joint motion: no velocity-product term
        } else {
            // Velocity-product (and prescribed) acceleration of the joint.
            let mut cb = six(&c.vp[b]);
            if let Variable::Input(_) = body.joint.variable {
                cb += six(&c.axis[b]) * c.input_acc[b];
            }
            pa + ia * cb
        };
        let i_pass = *ia;
        pass_to_parent(c, b, pb, &i_pass, &p_pass);
    }
}

/// Adds body `b`'s articulated inertia `i_pass` and bias `p_pass`, as its
/// joint passes them on, to those of its parent `pb`.
#[inline(always)]
fn pass_to_parent(c: &mut RecursiveCache, b: usize, pb: usize, i_pass: &Matrix6<f64>, p_pass: &Vector6<f64>) {
    let moved = inertia_to_parent(Rotation::of(c, b), &c.joint_pos[b], i_pass);
    c.art_inertia[pb] += moved;
    let up = force_to_parent(&c.joint_rot[b], &c.joint_pos[b], &force_of(p_pass));
    c.art_bias[pb] += six_f(&up);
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
    let inv_det = if det == 0.0 { f64::NAN } else { 1.0 / det };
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
    let r = match (c.joint_turn[mid], c.joint_turn[last]) {
        (Some(t1), Some(t2)) => t2.right_of(&t1.right_of(&c.joint_rot[first])),
        _ => c.joint_rot[first] * r1 * r2,
    };
    c.spherical[last] = SphericalTerms { a_inv, b: bm, w0, s_inv, rot: r, vp };
    // A parent of prescribed motion reads no articulated inertia nor bias.
    if let Some(pb) = tree.bodies()[first].parent.filter(|&pb| !c.prescribed[pb]) {
        let bt_adj = bm.tr_mul(&adj);
        let c_pass = cm - (bt_adj * bm) * inv_det;
        let bt_ainv = bt_adj * inv_det;
        let f_pass = Vector3::new(pa[3], pa[4], pa[5]) + bt_ainv * w0 + c_pass * vp.v;
        let p = c.joint_pos[first];
        add_force_inertia_to_parent(Rotation::Matrix(&r), &p, &c_pass, &mut c.art_inertia[pb]);
        let up = force_to_parent(&r, &p, &Force { n: mu, f: f_pass });
        c.art_bias[pb] += six_f(&up);
    }
}

/// The forward step of a spherical group with the terms `g` of its
/// backward step, its first joint's translation `p`, the acceleration
/// `pacc` of the group's parent and the coordinates `k` of its joints: its
/// three accelerations q̈ and the spatial acceleration of its last body.
#[inline(always)]
fn spherical_forward(g: &SphericalTerms, p: &Vector3<f64>, pacc: &Motion, k: [usize; 3], qdd: &mut [f64]) -> Motion {
    // a′: the last body's acceleration before the joint accelerations,
    // across the whole group at once.
    let a2 = motion_to_child(&g.rot, p, pacc).add(&g.vp);
    let w = g.a_inv * (g.w0 - g.b * a2.v);
    let q3 = g.s_inv * (w - a2.w);
    for j in 0..3 {
        qdd[k[j]] = q3[j];
    }
    // The middle frames' accelerations are left unset: nothing reads them
    // (inverse_dynamics computes its own).
    Motion { w, v: a2.v }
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
pub(super) fn adjugate3(m: &Matrix3<f64>) -> (Matrix3<f64>, f64) {
    let (c0, c1, c2) = (m.column(0), m.column(1), m.column(2));
    // The rows of the adjugate are the cross products of the columns.
    let (r0, r1, r2) = (c1.cross(&c2), c2.cross(&c0), c0.cross(&c1));
    (Matrix3::from_rows(&[r0.transpose(), r1.transpose(), r2.transpose()]), c0.dot(&r0))
}

/// A motion from the parent's to a body's coordinates across its joint of
/// rotation `r` (or `turn`, where it is one) and translation `p`.
#[inline(always)]
fn to_child(turn: Option<Turn>, r: &Matrix3<f64>, p: &Vector3<f64>, m: &Motion) -> Motion {
    match turn {
        Some(t) => Motion { w: t.tr_apply(&m.w), v: t.tr_apply(&(m.v - p.cross(&m.w))) },
        None => motion_to_child(r, p, m),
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
/// (the special case A = B = 0 of [`inertia_to_parent`](super::spatial::inertia_to_parent)).
fn add_force_inertia_to_parent(r: Rotation, p: &Vector3<f64>, c_child: &Matrix3<f64>, out: &mut Matrix6<f64>) {
    let c = rotate_block(r, c_child);
    if !is_zero3(p) {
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

    use nalgebra::{DMatrix, Matrix4};

    use crate::kinematics::{rotation, translation, Axis, Motion4};
    use crate::model::bodies::{Body, Joint, PseudoInertia};
    use crate::model::drives::DriveState;
    use crate::model::recursive::{forward, inverse_dynamics, mass_matrix};

    /// A tree with every kind of step: a prescribed slew, spherical groups
    /// in two axis orders (one whose first placement also rotates, so its
    /// joint is no [`Turn`]), a pair of rotations that is no group, a
    /// prismatic joint, a welded body and a body of prescribed motion
    /// (welded to the slewing part). Returns the tree and the bodies that
    /// carry mass.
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
        // A body welded to the slewing part: of prescribed motion, like it.
        let cab =
            add(&mut t, Some(slew), translation(&Vector3::new(-1.0, 0.5, 0.4)), JointKind::Fixed, Variable::None, 2.5);
        (t, vec![slew, g1, g2, p2, slide, welded, cab])
    }

    #[test]
    fn spherical_steps_agree_with_the_mass_matrix_and_newton_euler() {
        let (tree, massive) = mixed_tree();
        let steps = plan_steps(&tree);
        let groups: Vec<usize> =
            steps.iter().enumerate().filter(|(_, s)| matches!(s, Step::Spherical { .. })).map(|(b, _)| b).collect();
        assert_eq!(groups, vec![3, 6], "the two triples are groups, the pair is not");
        let prescribed = super::super::prescribed_bodies(&tree);
        let expected: Vec<bool> = (0..tree.bodies().len()).map(|b| b == 0 || b == 11).collect();
        assert_eq!(prescribed, expected, "the slewing part and the cab on it move as prescribed");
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
    fn inverse3_inverts_and_reports_singular_matrices() {
        let m = Matrix3::new(4.0, 1.0, -2.0, 0.5, 3.0, 1.0, -1.0, 2.0, 5.0);
        assert!((inverse3(&m) * m - Matrix3::identity()).abs().max() < 1e-15);
        let singular = Matrix3::new(1.0, 2.0, 3.0, 2.0, 4.0, 6.0, 0.0, 1.0, 1.0);
        assert!(inverse3(&singular).iter().all(|v| v.is_nan()));
    }
}
