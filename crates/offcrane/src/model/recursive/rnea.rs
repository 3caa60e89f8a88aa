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
/// τ: τₖ = −Σ (∂pᵢ/∂qₖ)·Fᵢ (one backward pass; poses from [`forward`](super::forward)).
pub fn external_generalized_forces(tree: &Tree, c: &mut RecursiveCache, tau: &mut [f64]) {
    for (b, _) in tree.bodies().iter().enumerate() {
        c.force[b] = Force::default().sub(&c.external[b]);
    }
    backward(tree, c, tau);
}
