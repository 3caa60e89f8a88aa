//! The composite-rigid-body algorithm (Featherstone, RBDA §6.2): the mass
//! matrix A of (3.38), from composite pseudo-inertias accumulated from the
//! leaves, in time proportional to bodies × depth. Joint transforms come
//! from [`forward`](super::forward).

use nalgebra::{DMatrix, Matrix4};

use crate::model::bodies::{Tree, Variable};

use super::spatial::{force_to_parent, Inertia};
use super::RecursiveCache;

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
