//! Rope path points: positions, velocities, Jacobians and the ropes' forces
//! on the bodies, for either formulation.

use nalgebra::Vector3;

use crate::kinematics::apply;
use crate::model::bodies::Tree;
use crate::model::forces::rope::{Anchor, Rope};
use crate::model::recursive::RecursiveCache;
use crate::model::trace::TreeCache;

use super::Layout;

#[derive(Debug, Clone)]
pub(super) struct PointBuffers {
    pub(super) pos: Vec<Vector3<f64>>,
    pub(super) vel: Vec<Vector3<f64>>,
    /// ∂pᵢ/∂qₖ at i·n + k (tree coordinates; trace formulation only).
    pub(super) jac: Vec<Vector3<f64>>,
    pub(super) units: Vec<Vector3<f64>>,
}

impl PointBuffers {
    pub(super) fn new(rope: &Rope, n: usize) -> Self {
        let np = rope.points.len();
        PointBuffers {
            pos: vec![Vector3::zeros(); np],
            vel: vec![Vector3::zeros(); np],
            jac: vec![Vector3::zeros(); np * n],
            units: vec![Vector3::zeros(); np.saturating_sub(1)],
        }
    }

    /// The rope's lower end (the load, or the lumped rope's first node).
    pub(super) fn load_point(&mut self, i: usize, lay: Layout, q: &[f64], qd: &[f64]) {
        let l = lay.hoist_end();
        self.pos[i] = Vector3::new(q[l], q[l + 1], q[l + 2]);
        self.vel[i] = Vector3::new(qd[l], qd[l + 1], qd[l + 2]);
    }

    /// Positions, velocities and Jacobians from the trace formulation's cache.
    pub(super) fn update_trace(
        &mut self,
        rope: &Rope,
        tree: &Tree,
        cache: &TreeCache,
        lay: Layout,
        q: &[f64],
        qd: &[f64],
    ) {
        let n = lay.n;
        for (i, p) in rope.points.iter().enumerate() {
            match p.anchor {
                Anchor::Body(b) => {
                    let f = &cache.frames[b];
                    self.pos[i] = apply(&f.pose, &p.local);
                    self.vel[i] = apply(&f.velocity, &p.local);
                    for &k in tree.dependencies(b) {
                        self.jac[i * n + k] = cache.point_jacobian(b, &p.local, k);
                    }
                }
                Anchor::Load => self.load_point(i, lay, q, qd),
            }
        }
    }

    /// Positions and velocities from the recursive formulation's cache.
    pub(super) fn update_recursive(&mut self, rope: &Rope, cache: &RecursiveCache, lay: Layout, q: &[f64], qd: &[f64]) {
        let l = lay.hoist_end();
        for ((p, pos), vel) in rope.points.iter().zip(&mut self.pos).zip(&mut self.vel) {
            match p.anchor {
                Anchor::Body(b) => {
                    *pos = cache.point_position(b, &p.local);
                    *vel = cache.point_velocity(b, &p.local);
                }
                // As load_point.
                Anchor::Load => {
                    *pos = Vector3::new(q[l], q[l + 1], q[l + 2]);
                    *vel = Vector3::new(qd[l], qd[l + 1], qd[l + 2]);
                }
            }
        }
    }

    /// Tree part of Qₖ −= S Σᵢ nᵢ eᵢ·(∂pᵢ₊₁/∂qₖ − ∂pᵢ/∂qₖ) (trace formulation).
    pub(super) fn add_generalized_forces(&self, rope: &Rope, tension: f64, lay: Layout, q_force: &mut [f64]) {
        if tension == 0.0 {
            return;
        }
        let n = lay.n;
        for (i, (e, falls)) in self.units.iter().zip(&rope.falls).enumerate() {
            let w = tension * falls;
            for (k, qf) in q_force.iter_mut().enumerate().take(lay.tree) {
                *qf -= w * e.dot(&(self.jac[(i + 1) * n + k] - self.jac[i * n + k]));
            }
        }
    }

    /// The rope's pull on point i: S(nᵢ eᵢ − nᵢ₋₁ eᵢ₋₁), N in {0}.
    #[inline]
    pub(super) fn point_force(&self, rope: &Rope, tension: f64, i: usize) -> Vector3<f64> {
        let mut f = Vector3::zeros();
        if i < self.units.len() {
            f += self.units[i] * rope.falls[i];
        }
        if i > 0 {
            f -= self.units[i - 1] * rope.falls[i - 1];
        }
        f * tension
    }

    /// The rope's pulls as point forces on the bodies (recursive formulation).
    pub(super) fn apply_point_forces(&self, rope: &Rope, tension: f64, cache: &mut RecursiveCache) {
        if tension == 0.0 {
            return;
        }
        for (i, p) in rope.points.iter().enumerate() {
            if let Anchor::Body(b) = p.anchor {
                cache.add_point_force(b, &p.local, &self.point_force(rope, tension, i));
            }
        }
    }
}
