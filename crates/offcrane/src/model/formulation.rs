//! The one place where the formulation matters: each operation of the
//! structure's dynamics, by the paper's trace formulation (`crate::model::trace`)
//! or by Featherstone's recursive algorithms (`crate::model::recursive`), on the
//! workspace that holds both caches. A run's formulation is chosen once,
//! in its [`RunInputs`](super::RunInputs); an analysis that needs the other
//! one (the drawing and the W-solve need the recursive cache's poses, the
//! energy the trace formulation's) says so in the [`Pass`] it evaluates
//! with, and the run's inputs stay as they were.

use nalgebra::{DMatrix, Vector3};

use super::{recursive, trace};
use super::{Crane, Workspace};
use crate::description::Formulation;
use crate::kinematics::{apply, Motion4};

/// How one evaluation of the model is made: by which formulation, and
/// whether the base, the deck and the drives are frozen in their pose at
/// that instant (their velocities and accelerations taken as zero: the
/// static equilibrium and the linearisation).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct Pass {
    /// The formulation of the structure's equations.
    pub formulation: Formulation,
    /// Base, deck and drives frozen.
    pub frozen: bool,
}

impl Pass {
    /// An evaluation of the run itself: its formulation, nothing frozen.
    pub fn run(formulation: Formulation) -> Self {
        Pass { formulation, frozen: false }
    }

    /// The same pass, frozen.
    pub fn frozen(self) -> Self {
        Pass { frozen: true, ..self }
    }

    /// The same pass, by the recursive formulation.
    pub fn recursive(self) -> Self {
        Pass { formulation: Formulation::Recursive, ..self }
    }
}

impl Workspace {
    /// Forward kinematics of the tree at (q, q̇) on the base `base` and the
    /// positions and velocities of both ropes' path points (and, in the
    /// trace formulation, their Jacobians).
    #[inline]
    pub(super) fn kinematics(&mut self, f: Formulation, crane: &Crane, base: &Motion4, q: &[f64], qd: &[f64]) {
        let lay = crane.layout;
        match f {
            Formulation::Trace => {
                trace::forward_kinematics(&crane.tree, base, q, qd, &self.inputs, &mut self.trace);
                self.hoist.update_trace(&crane.hoist_rope, &crane.tree, &self.trace, lay, q, qd);
                self.luffing.update_trace(&crane.luffing_rope, &crane.tree, &self.trace, lay, q, qd);
            }
            Formulation::Recursive => {
                recursive::forward(&crane.tree, base, crane.gravity, q, qd, &self.inputs, &mut self.recursive);
                self.hoist.update_recursive(&crane.hoist_rope, &self.recursive, lay, q, qd);
                self.luffing.update_recursive(&crane.luffing_rope, &self.recursive, lay, q, qd);
            }
        }
    }

    /// The ropes' pulls on the structure at tensions `hoist` and `luffing`
    /// (N): generalized forces added to `q_force` (trace), or point forces
    /// on the bodies for the recursive passes (recursive).
    #[inline]
    pub(super) fn add_rope_forces(&mut self, f: Formulation, crane: &Crane, hoist: f64, luffing: f64) {
        match f {
            Formulation::Trace => {
                self.hoist.add_generalized_forces(&crane.hoist_rope, hoist, crane.layout, &mut self.q_force);
                self.luffing.add_generalized_forces(&crane.luffing_rope, luffing, crane.layout, &mut self.q_force);
            }
            Formulation::Recursive => {
                self.hoist.apply_point_forces(&crane.hoist_rope, hoist, &mut self.recursive);
                self.luffing.apply_point_forces(&crane.luffing_rope, luffing, &mut self.recursive);
            }
        }
    }

    /// The boom tip sheave's position in {0}, m, after [`Workspace::kinematics`].
    #[inline]
    pub(super) fn tip(&self, f: Formulation, crane: &Crane) -> Vector3<f64> {
        match f {
            Formulation::Trace => apply(&self.trace.frames[crane.tip.0].pose, &crane.tip.1),
            Formulation::Recursive => self.recursive.point_position(crane.tip.0, &crane.tip.1),
        }
    }

    /// The tree's accelerations (A q̈ = F (3.38) for the structure's
    /// coordinates) into `qdd[..tree]`, after the kinematics and the
    /// generalized forces: Cholesky of the trace formulation's mass matrix
    /// (NaN if it is not positive definite), or the articulated-body
    /// algorithm in O(n).
    #[inline]
    pub(super) fn tree_accelerations(&mut self, f: Formulation, crane: &Crane, qdd: &mut [f64]) {
        let nt = crane.layout.tree;
        match f {
            Formulation::Trace => {
                self.size_mass_matrix(nt);
                trace::mass_matrix_and_bias(&crane.tree, &self.trace, crane.gravity, &mut self.a, &mut self.e);
                for k in 0..nt {
                    self.b[k] = self.q_force[k] - self.e[k];
                }
                let a = std::mem::replace(&mut self.a, DMatrix::zeros(0, 0));
                match a.cholesky() {
                    Some(chol) => {
                        chol.solve_mut(&mut self.b);
                        self.a = chol.unpack();
                        qdd[..nt].copy_from_slice(self.b.as_slice());
                    }
                    None => {
                        self.a = DMatrix::zeros(nt, nt);
                        qdd[..nt].iter_mut().for_each(|v| *v = f64::NAN);
                    }
                }
            }
            Formulation::Recursive => {
                // O(n): the articulated-body algorithm under the joint forces
                // (springs, shock absorber) and the ropes' point forces.
                recursive::articulated_body(&crane.tree, &mut self.recursive, &self.q_force[..nt], &mut qdd[..nt]);
                self.articulated = true;
            }
        }
    }

    /// The bias e at q̈ = 0 into `e` (trace: the velocity and gravity terms;
    /// recursive: the same less the ropes' generalized forces, from an
    /// inverse-dynamics pass), so that Q − e is the residual of statics.
    pub(super) fn bias(&mut self, f: Formulation, crane: &Crane) {
        match f {
            Formulation::Trace => {
                self.size_mass_matrix(crane.layout.tree);
                trace::mass_matrix_and_bias(&crane.tree, &self.trace, crane.gravity, &mut self.a, &mut self.e)
            }
            Formulation::Recursive => recursive::inverse_dynamics(&crane.tree, &mut self.recursive, None, &mut self.e),
        }
    }

    /// The tree's mass matrix into `a`, after the kinematics.
    pub(super) fn mass_matrix(&mut self, f: Formulation, crane: &Crane) {
        self.size_mass_matrix(crane.layout.tree);
        match f {
            Formulation::Recursive => recursive::mass_matrix(&crane.tree, &mut self.recursive, &mut self.a),
            Formulation::Trace => {
                trace::mass_matrix_and_bias(&crane.tree, &self.trace, crane.gravity, &mut self.a, &mut self.e)
            }
        }
    }

    /// Gives `a` its n × n storage (tree coordinates) when it has none: a
    /// recursive run never needs it, and at 200 elements per member it
    /// would be 1 400² numbers per run.
    fn size_mass_matrix(&mut self, nt: usize) {
        if self.a.nrows() != nt {
            self.a = DMatrix::zeros(nt, nt);
        }
    }
}
