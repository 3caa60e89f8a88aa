//! The recursive Newton–Euler algorithm (Featherstone, RBDA §5.3): the
//! generalized forces τ that produce given accelerations, and with q̈ = 0
//! the bias e of A q̈ = Q − e (3.38) less the external forces' generalized
//! forces; and the external forces' generalized forces alone (its backward
//! pass on the external forces). Velocities and poses come from
//! [`forward`](super::forward).

use crate::model::bodies::{Tree, Variable};

use super::spatial::{force_to_parent, motion_to_child, Force};
use super::RecursiveCache;

/// Recursive Newton–Euler: the generalized forces τ that produce the
/// accelerations `qdd` (or q̈ = 0 when `None`) under the base motion,
/// gravity, the velocities of [`forward`](super::forward) and the external forces. With
/// q̈ = 0, τ = e − Q_ext, the bias of (3.38) less the external forces'
/// generalized forces. Writes the first `tau.len()` coordinates and keeps
/// the joint forces for [`RecursiveCache::joint_force`].
pub fn inverse_dynamics(tree: &Tree, c: &mut RecursiveCache, qdd: Option<&[f64]>, tau: &mut [f64]) {
    let bodies = tree.bodies();
    let n = bodies.len();
    // The per-body storage as slices of the tree's length: no bounds checks
    // on the body index in the loop.
    let (joint_rot, joint_pos, axis) = (&c.joint_rot[..n], &c.joint_pos[..n], &c.axis[..n]);
    let (rate, input_acc, vel) = (&c.rate[..n], &c.input_acc[..n], &c.vel[..n]);
    let (inertia, external) = (&c.inertia[..n], &c.external[..n]);
    let (acc, force) = (&mut c.acc[..n], &mut c.force[..n]);
    for (b, body) in bodies.iter().enumerate() {
        let sdd = match body.joint.variable {
            Variable::Coordinate(k) => qdd.map_or(0.0, |a| a[k]),
            Variable::Input(_) => input_acc[b],
            Variable::None => 0.0,
        };
        let pacc = match body.parent {
            Some(pb) => acc[pb],
            None => c.base_acc,
        };
        let vp = vel[b].cross(&axis[b].scale(rate[b]));
        let a = motion_to_child(&joint_rot[b], &joint_pos[b], &pacc).add(&axis[b].scale(sdd)).add(&vp);
        acc[b] = a;
        let inertia = &inertia[b];
        let v = vel[b];
        force[b] = inertia.apply(&a).add(&v.cross_force(&inertia.apply(&v))).sub(&external[b]);
    }
    backward(tree, c, tau);
}

/// The backward pass of RNEA: accumulates each body's force into its
/// parent's and projects it on the joint axis, τₖ = S·f.
fn backward(tree: &Tree, c: &mut RecursiveCache, tau: &mut [f64]) {
    let bodies = tree.bodies();
    let n = bodies.len();
    let (joint_rot, joint_pos, axis) = (&c.joint_rot[..n], &c.joint_pos[..n], &c.axis[..n]);
    let force = &mut c.force[..n];
    for (b, body) in bodies.iter().enumerate().rev() {
        if let Variable::Coordinate(k) = body.joint.variable {
            if let Some(t) = tau.get_mut(k) {
                *t = axis[b].dot(&force[b]);
            }
        }
        if let Some(pb) = body.parent {
            let up = force_to_parent(&joint_rot[b], &joint_pos[b], &force[b]);
            force[pb] = force[pb].add(&up);
        }
    }
}

/// The generalized forces of the external forces alone, with the sign of
/// τ: τₖ = −Σ (∂pᵢ/∂qₖ)·Fᵢ (one backward pass; poses from [`forward`](super::forward)).
pub fn external_generalized_forces(tree: &Tree, c: &mut RecursiveCache, tau: &mut [f64]) {
    for (b, _) in tree.bodies().iter().enumerate() {
        c.force[b] = Force::default().sub(&c.external[b]);
    }
    backward(tree, c, tau);
}
