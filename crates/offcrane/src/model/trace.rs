//! Lagrange's equations by traces of pseudo-inertia products: the paper's
//! formulation (3.7)–(3.26), kept as the reference for `crate::model::recursive`.
//!
//! For a body with pose T = ⁰T_A(t)·T̄(q, t) and pseudo-inertia H, the kinetic
//! energy is E = ½ tr(Ṫ H Ṫᵀ) (3.7). With Tₖ = ∂T/∂qₖ, Ṫ = Σₖ Tₖ q̇ₖ + ∂T/∂t
//! and ∂Ṫ/∂qₖ = d(Tₖ)/dt, the Lagrange operator (3.8) of the body is
//!
//! εₖ(E) = d/dt ∂E/∂q̇ₖ − ∂E/∂qₖ = tr(Tₖ H T̈ᵀ) = Σₗ tr(Tₖ H Tₗᵀ) q̈ₗ + tr(Tₖ H T̈₀ᵀ),
//!
//! where T̈₀ is T̈ with q̈ = 0. This is (3.9) and (3.20): the paper spells T̈₀
//! out as Σⱼₗ Tⱼₗ q̇ⱼ q̇ₗ + 2 ⁰Ṫ_A Σⱼ T̄ⱼ q̇ⱼ + ⁰T̈_A T̄ (its printed e-vector of
//! (3.9) drops the T̄ factors and the sum over coordinates in the base
//! terms; (3.20) has them). Here T̈₀ is propagated down the tree by the
//! product rule instead of summing second derivatives, which gives the same
//! matrix with one 4×4 product per body.
//!
//! Gravity enters as a constant matrix G with G₂₃ = g: since the last row of
//! every H-weighted pose is a point, tr(Tₖ H Gᵀ) = m g θ₃ Tₖ r̃_C, which is
//! the gravity term gₖ of (3.11) and (3.22). Adding G to the base
//! acceleration therefore adds the generalized gravity forces to the bias.
//!
//! Summed over bodies: A q̈ = Q − e, with Aₖₗ = Σ tr(Tₖ H Tₗᵀ) (3.38) and
//! eₖ = Σ tr(Tₖ H (T̈₀ + G)ᵀ).

use nalgebra::{DMatrix, Matrix4, Vector3};

use crate::kinematics::{apply, Motion4};
use crate::model::bodies::{Tree, Variable};
use crate::model::drives::DriveState;

/// Per-body kinematic quantities of one evaluation, reused between calls.
#[derive(Debug, Clone)]
pub struct TreeCache {
    n: usize,
    /// Pose T, velocity Ṫ and bias acceleration T̈₀ (q̈ = 0, no gravity) of
    /// each body in {0}.
    pub frames: Vec<Motion4>,
    /// ∂T_b/∂qₖ, body-major (index b·n + k); zero where b does not depend
    /// on qₖ.
    jacobians: Vec<Matrix4<f64>>,
}

impl TreeCache {
    /// Storage for `tree`.
    pub fn new(tree: &Tree) -> Self {
        let n = tree.coordinate_count();
        let nb = tree.bodies().len();
        TreeCache { n, frames: vec![Motion4::identity(); nb], jacobians: vec![Matrix4::zeros(); nb * n] }
    }

    /// ∂T_b/∂qₖ.
    pub fn jacobian(&self, body: usize, k: usize) -> &Matrix4<f64> {
        &self.jacobians[body * self.n + k]
    }

    /// ∂p/∂qₖ of the point at local coordinates `r` of body `b`, m per unit
    /// of qₖ.
    pub fn point_jacobian(&self, body: usize, r: &Vector3<f64>, k: usize) -> Vector3<f64> {
        apply(self.jacobian(body, k), r)
    }
}

/// Forward kinematics: poses, velocities, bias accelerations and Jacobians
/// of all bodies, from the base motion, the coordinates `q`, their rates
/// `qd` and the prescribed `inputs`.
pub fn forward_kinematics(
    tree: &Tree,
    base: &Motion4,
    q: &[f64],
    qd: &[f64],
    inputs: &[DriveState],
    cache: &mut TreeCache,
) {
    let n = cache.n;
    for (b, body) in tree.bodies().iter().enumerate() {
        let parent = match body.parent {
            Some(p) => cache.frames[p],
            None => *base,
        };
        let (s, sd, sdd, own) = match body.joint.variable {
            Variable::None => (0.0, 0.0, 0.0, None),
            Variable::Coordinate(k) => (q[k], qd[k], 0.0, Some(k)),
            Variable::Input(i) => (inputs[i].position, inputs[i].speed, inputs[i].acceleration, None),
        };
        let [j, j1, j2] = body.joint.transform(s);
        let frame = if body.joint.variable == Variable::None {
            // A rigid connection: the derivatives of J vanish.
            Motion4 { pose: parent.pose * j, velocity: parent.velocity * j, acceleration: parent.acceleration * j }
        } else {
            Motion4 {
                pose: parent.pose * j,
                velocity: parent.velocity * j + parent.pose * j1 * sd,
                acceleration: parent.acceleration * j
                    + parent.velocity * j1 * (2.0 * sd)
                    + parent.pose * (j2 * (sd * sd) + j1 * sdd),
            }
        };
        cache.frames[b] = frame;
        if let Some(p) = body.parent {
            for &k in tree.dependencies(p) {
                cache.jacobians[b * n + k] = cache.jacobians[p * n + k] * j;
            }
        }
        if let Some(k) = own {
            cache.jacobians[b * n + k] = parent.pose * j1;
        }
    }
}

/// The gravity matrix G (G₂₃ = g): adding it to a body's acceleration adds
/// the generalized gravity force to the bias (3.11).
pub fn gravity_matrix(g: f64) -> Matrix4<f64> {
    let mut m = Matrix4::zeros();
    m[(2, 3)] = g;
    m
}

/// Mass matrix A (3.38) and bias e (velocity terms and gravity) of the tree,
/// written into the leading n×n block of `a` and the first n entries of `e`.
pub fn mass_matrix_and_bias(tree: &Tree, cache: &TreeCache, gravity: f64, a: &mut DMatrix<f64>, e: &mut [f64]) {
    let n = cache.n;
    let g = gravity_matrix(gravity);
    for k in 0..n {
        e[k] = 0.0;
        for l in 0..n {
            a[(k, l)] = 0.0;
        }
    }
    for (b, body) in tree.bodies().iter().enumerate() {
        let deps = tree.dependencies(b);
        if deps.is_empty() || body.inertia.h == Matrix4::zeros() {
            continue;
        }
        let h = &body.inertia.h;
        let acc = cache.frames[b].acceleration + g;
        for (ik, &k) in deps.iter().enumerate() {
            let th = cache.jacobian(b, k) * h;
            e[k] += th.dot(&acc);
            for &l in &deps[..=ik] {
                let v = th.dot(cache.jacobian(b, l));
                a[(k, l)] += v;
                if l != k {
                    a[(l, k)] += v;
                }
            }
        }
    }
}

/// Kinetic energy Σ ½ tr(Ṫ H Ṫᵀ) of the tree (3.7), J.
pub fn kinetic_energy(tree: &Tree, cache: &TreeCache) -> f64 {
    tree.bodies().iter().zip(&cache.frames).map(|(body, f)| 0.5 * (f.velocity * body.inertia.h).dot(&f.velocity)).sum()
}

/// Gravitational potential energy Σ m g z_C of the tree (3.10), J.
pub fn potential_energy(tree: &Tree, cache: &TreeCache, gravity: f64) -> f64 {
    tree.bodies()
        .iter()
        .zip(&cache.frames)
        .map(|(body, f)| {
            let m = body.inertia.mass();
            if m == 0.0 {
                0.0
            } else {
                m * gravity * apply(&f.pose, &body.inertia.centre_of_mass()).z
            }
        })
        .sum()
}

#[cfg(test)]
mod lagrange_tests;
