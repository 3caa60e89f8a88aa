//! The tree's part of the stiff integrator's linear systems: (A + D) x = τ
//! with A the tree's mass matrix (3.38) and D a diagonal of joint-space
//! "armature" (γh·c + (γh)²·k of the springs, the shock absorber), solved
//! in time linear in the number of bodies by the articulated-body
//! algorithm run without velocities, gravity, base motion or external
//! forces ([`ArticulatedSolve`]).
//!
//! Derivation. With q̇ = 0, no gravity, a base at rest and no external
//! forces, the articulated-body algorithm's bias forces come from τ alone
//! and it solves A x = τ (RBDA §7.3, the doc of
//! [`articulated_body`](super::articulated_body)). A diagonal term dₖ·ẍₖ in
//! joint k's equation τₖ = Sₖᵀ fₖ + dₖ ẍₖ (fₖ the spatial force across the
//! joint) is a rotor's armature: it adds to the joint's Dₖ = SₖᵀIᴬSₖ + dₖ
//! and nothing else changes. A spring-damping element's three rotations
//! about one point form one joint of three degrees of freedom, motion
//! subspace S₆ = [S; 0] (S = [s₀ s₁ s₂], the axes in the last body's
//! coordinates): its 3×3 joint-space inertia is D₃ = S₆ᵀIᴬS₆ + diag(d) =
//! SᵀAS + diag(d) with A the rotational block of Iᴬ, U₃ = IᴬS₆ (the first
//! three columns of Iᴬ times S), the parent receives Iᴬ − U₃D₃⁻¹U₃ᵀ and
//! pᴬ + U₃D₃⁻¹u₃ with u₃ = τ₃ − Sᵀpᴬₙ, and the forward sweep gives
//! ẍ₃ = D₃⁻¹(u₃ − U₃ᵀa′). Multiplied by S⁻ᵀ from the left and S⁻¹ from the
//! right this is the moment-space form A + S⁻ᵀdiag(d)S⁻¹ of
//! [`articulated_body`](super::articulated_body)'s spherical step; with
//! d = 0 the parent's inertia is its [[0, 0], [0, C − BᵀA⁻¹B]].
//!
//! The articulated inertias depend on q and D only, not on τ:
//! [`ArticulatedSolve::prepare`] does the inertia sweep once and keeps the
//! joint transforms (the run's evaluations move the cache on between the
//! preparation and the solves), and each [`ArticulatedSolve::solve`] does
//! the two sweeps of the right-hand side, without allocating.

use nalgebra::{Matrix3, Matrix6, Matrix6x3, Vector3, Vector6};

use crate::model::bodies::{Tree, Variable};

use super::aba::{adjugate3, Step};
use super::spatial::{inertia_to_parent, six, Rotation};
use super::RecursiveCache;

/// The factorisation of A + D over the tree by articulated inertias, and
/// the scratch of its solves (per body, body coordinates).
#[derive(Debug, Clone)]
pub struct ArticulatedSolve {
    steps: Vec<Step>,
    /// The parent of each step: the body's own, or the group's first body's.
    parent: Vec<Option<usize>>,
    /// The coordinate of a single step's joint.
    coordinate: Vec<Option<usize>>,
    /// The joint's motion subspace S as a six-vector (single steps).
    axis: Vec<Vector6<f64>>,
    /// Rotation (step → parent) and origin in the parent of each step, at
    /// the prepared configuration.
    rot: Vec<Matrix3<f64>>,
    pos: Vec<Vector3<f64>>,
    /// The bodies' spatial inertias, and the articulated inertias (the
    /// backward sweep's scratch).
    body_inertia: Vec<Matrix6<f64>>,
    inertia: Vec<Matrix6<f64>>,
    /// Single steps: U = IᴬS and 1/D, D = SᵀU + d.
    u: Vec<Vector6<f64>>,
    d_inv: Vec<f64>,
    /// Spherical groups (at the group's last body): U₃, D₃⁻¹ and S.
    u3: Vec<Matrix6x3<f64>>,
    d3_inv: Vec<Matrix3<f64>>,
    s3: Vec<Matrix3<f64>>,
    /// The solves' bias forces and accelerations, and the joint terms u.
    bias: Vec<Vector6<f64>>,
    acc: Vec<Vector6<f64>>,
    tau_u: Vec<f64>,
    tau3: Vec<Vector3<f64>>,
}

/// A motion from the parent's coordinates to the child's: (Rᵀω, Rᵀ(v − p × ω)).
#[inline(always)]
fn motion_to_child6(r: &Matrix3<f64>, p: &Vector3<f64>, m: &Vector6<f64>) -> Vector6<f64> {
    let w = Vector3::new(m[0], m[1], m[2]);
    let v = Vector3::new(m[3], m[4], m[5]);
    let wc = r.tr_mul(&w);
    let vc = r.tr_mul(&(v - p.cross(&w)));
    Vector6::new(wc.x, wc.y, wc.z, vc.x, vc.y, vc.z)
}

/// A force from the child's coordinates to the parent's: (R n + p × R f, R f).
#[inline(always)]
fn force_to_parent6(r: &Matrix3<f64>, p: &Vector3<f64>, f: &Vector6<f64>) -> Vector6<f64> {
    let ff = r * Vector3::new(f[3], f[4], f[5]);
    let n = r * Vector3::new(f[0], f[1], f[2]) + p.cross(&ff);
    Vector6::new(n.x, n.y, n.z, ff.x, ff.y, ff.z)
}

impl ArticulatedSolve {
    /// Storage for `tree`, whose cache is `c` (for its plan of steps).
    pub fn new(tree: &Tree, c: &RecursiveCache) -> Self {
        let bodies = tree.bodies();
        let nb = bodies.len();
        let parent = (0..nb)
            .map(|b| match c.steps[b] {
                Step::Spherical { first, .. } => bodies[first].parent,
                _ => bodies[b].parent,
            })
            .collect();
        let coordinate = bodies
            .iter()
            .map(|b| match b.joint.variable {
                Variable::Coordinate(k) => Some(k),
                _ => None,
            })
            .collect();
        ArticulatedSolve {
            steps: c.steps.clone(),
            parent,
            coordinate,
            axis: c.axis.iter().map(six).collect(),
            rot: vec![Matrix3::identity(); nb],
            pos: vec![Vector3::zeros(); nb],
            body_inertia: c.spatial_inertia.clone(),
            inertia: vec![Matrix6::zeros(); nb],
            u: vec![Vector6::zeros(); nb],
            d_inv: vec![0.0; nb],
            u3: vec![Matrix6x3::zeros(); nb],
            d3_inv: vec![Matrix3::zeros(); nb],
            s3: vec![Matrix3::zeros(); nb],
            bias: vec![Vector6::zeros(); nb],
            acc: vec![Vector6::zeros(); nb],
            tau_u: vec![0.0; nb],
            tau3: vec![Vector3::zeros(); nb],
        }
    }

    /// The inertia sweep of A + diag(`armature`) (N·m·s²/rad or kg per
    /// coordinate of the tree) at the configuration of the cache `c`'s last
    /// [`forward`](super::forward) pass. False if A + D is not positive
    /// definite (a joint's D ≤ 0, or a group's D₃ not positive definite, or
    /// NaN): then [`ArticulatedSolve::solve`] must not be used.
    pub fn prepare(&mut self, c: &RecursiveCache, armature: &[f64]) -> bool {
        let nb = self.steps.len();
        for b in 0..nb {
            if self.steps[b] != Step::Inner {
                self.inertia[b] = self.body_inertia[b];
            }
        }
        for b in (0..nb).rev() {
            let pass = match self.steps[b] {
                Step::Inner => continue,
                Step::Single => {
                    self.rot[b] = c.joint_rot[b];
                    self.pos[b] = c.joint_pos[b];
                    let ia = self.inertia[b];
                    match self.coordinate[b] {
                        Some(k) => {
                            let s = self.axis[b];
                            let u = ia * s;
                            let d = s.dot(&u) + armature[k];
                            // D ≤ 0 or NaN: not positive definite.
                            if d.is_nan() || d <= 0.0 {
                                return false;
                            }
                            self.u[b] = u;
                            self.d_inv[b] = 1.0 / d;
                            ia - u * (u.transpose() / d)
                        }
                        None => ia,
                    }
                }
                Step::Spherical { first, mid, coordinates: k } => {
                    let (r1, r2) = (c.joint_rot[mid], c.joint_rot[b]);
                    // The axes in the last body (no translation inside the group).
                    let s2 = c.axis[b].w;
                    let s1 = r2.tr_mul(&c.axis[mid].w);
                    let s0 = r2.tr_mul(&r1.tr_mul(&c.axis[first].w));
                    let s = Matrix3::from_columns(&[s0, s1, s2]);
                    let ia = self.inertia[b];
                    let u3: Matrix6x3<f64> = ia.fixed_columns::<3>(0) * s;
                    let mut d3 = s.tr_mul(&u3.fixed_rows::<3>(0));
                    for j in 0..3 {
                        d3[(j, j)] += armature[k[j]];
                    }
                    // Positive definite: the leading minors (Sylvester).
                    let minor2 = d3[(0, 0)] * d3[(1, 1)] - d3[(0, 1)] * d3[(1, 0)];
                    let (adj, det) = adjugate3(&d3);
                    if !(d3[(0, 0)] > 0.0 && minor2 > 0.0 && det > 0.0) {
                        return false;
                    }
                    let d3_inv = adj * (1.0 / det);
                    self.u3[b] = u3;
                    self.d3_inv[b] = d3_inv;
                    self.s3[b] = s;
                    self.rot[b] = c.joint_rot[first] * r1 * r2;
                    self.pos[b] = c.joint_pos[first];
                    let (s_adj, s_det) = adjugate3(&s);
                    passed_by_group(&ia, &u3, &d3_inv, &armature_of(armature, k), &(s_adj * (1.0 / s_det)))
                }
            };
            if let Some(pb) = self.parent[b] {
                let moved = inertia_to_parent(Rotation::Matrix(&self.rot[b]), &self.pos[b], &pass);
                self.inertia[pb] += moved;
            }
        }
        true
    }

    /// τ = A v over the tree's coordinates at the prepared configuration
    /// (v in the coordinates' units, τ in N·m or N): the Newton–Euler
    /// passes with no velocity, gravity or base motion, a = X a_parent + S v
    /// and f = I a from the root, τ = Sᵀf and f_parent += X*ᵀf from the
    /// leaves (a spherical group's massless frames carry no force and no
    /// translation, so the group's last body stands for them). Allocates
    /// nothing.
    pub fn mass_times(&mut self, v: &[f64], tau: &mut [f64]) {
        let nb = self.steps.len();
        for b in 0..nb {
            let step = self.steps[b];
            if step == Step::Inner {
                continue;
            }
            let pacc = self.parent[b].map_or(Vector6::zeros(), |pb| self.acc[pb]);
            let mut a = motion_to_child6(&self.rot[b], &self.pos[b], &pacc);
            match step {
                Step::Single => {
                    if let Some(k) = self.coordinate[b] {
                        a += self.axis[b] * v[k];
                    }
                }
                Step::Spherical { coordinates: k, .. } => {
                    let w = self.s3[b] * Vector3::new(v[k[0]], v[k[1]], v[k[2]]);
                    a[0] += w.x;
                    a[1] += w.y;
                    a[2] += w.z;
                }
                Step::Inner => {}
            }
            self.acc[b] = a;
            self.bias[b] = self.body_inertia[b] * a;
        }
        for b in (0..nb).rev() {
            let f = self.bias[b];
            match self.steps[b] {
                Step::Inner => continue,
                Step::Single => {
                    if let Some(k) = self.coordinate[b] {
                        tau[k] = self.axis[b].dot(&f);
                    }
                }
                Step::Spherical { coordinates: k, .. } => {
                    let t3 = self.s3[b].tr_mul(&Vector3::new(f[0], f[1], f[2]));
                    for j in 0..3 {
                        tau[k[j]] = t3[j];
                    }
                }
            }
            if let Some(pb) = self.parent[b] {
                let up = force_to_parent6(&self.rot[b], &self.pos[b], &f);
                self.bias[pb] += up;
            }
        }
    }

    /// x = (A + D)⁻¹ τ over the tree's coordinates, after a successful
    /// [`ArticulatedSolve::prepare`] (τ in N·m or N per coordinate, x in
    /// the coordinates' units per s², as A q̈ = τ). Allocates nothing.
    pub fn solve(&mut self, tau: &[f64], x: &mut [f64]) {
        let nb = self.steps.len();
        self.bias.iter_mut().for_each(|p| *p = Vector6::zeros());
        for b in (0..nb).rev() {
            let p = self.bias[b];
            let pass = match self.steps[b] {
                Step::Inner => continue,
                Step::Single => match self.coordinate[b] {
                    Some(k) => {
                        let uu = tau[k] - self.axis[b].dot(&p);
                        self.tau_u[b] = uu;
                        p + self.u[b] * (uu * self.d_inv[b])
                    }
                    None => p,
                },
                Step::Spherical { coordinates: k, .. } => {
                    let pn = Vector3::new(p[0], p[1], p[2]);
                    let u3 = Vector3::new(tau[k[0]], tau[k[1]], tau[k[2]]) - self.s3[b].tr_mul(&pn);
                    self.tau3[b] = u3;
                    p + self.u3[b] * (self.d3_inv[b] * u3)
                }
            };
            if let Some(pb) = self.parent[b] {
                let up = force_to_parent6(&self.rot[b], &self.pos[b], &pass);
                self.bias[pb] += up;
            }
        }
        for b in 0..nb {
            let step = self.steps[b];
            if step == Step::Inner {
                continue;
            }
            let pacc = self.parent[b].map_or(Vector6::zeros(), |pb| self.acc[pb]);
            let mut a = motion_to_child6(&self.rot[b], &self.pos[b], &pacc);
            match step {
                Step::Single => {
                    if let Some(k) = self.coordinate[b] {
                        let xk = (self.tau_u[b] - self.u[b].dot(&a)) * self.d_inv[b];
                        x[k] = xk;
                        a += self.axis[b] * xk;
                    }
                }
                Step::Spherical { coordinates: k, .. } => {
                    let x3 = self.d3_inv[b] * (self.tau3[b] - self.u3[b].tr_mul(&a));
                    for j in 0..3 {
                        x[k[j]] = x3[j];
                    }
                    let w = self.s3[b] * x3;
                    a[0] += w.x;
                    a[1] += w.y;
                    a[2] += w.z;
                }
                Step::Inner => {}
            }
            self.acc[b] = a;
        }
    }
}

/// The armature of a spherical group's three coordinates.
fn armature_of(armature: &[f64], k: [usize; 3]) -> Vector3<f64> {
    Vector3::new(armature[k[0]], armature[k[1]], armature[k[2]])
}

/// The articulated inertia a spherical group passes to its parent,
/// Iᴬ − U₃D₃⁻¹U₃ᵀ, in the form without cancellation. With Iᴬ = [[A, B],
/// [Bᵀ, C]], U₃ = [U_a; U_b] = [AS; BᵀS] and M = S D₃⁻¹ Sᵀ = (A + E)⁻¹,
/// E = S⁻ᵀ diag(d) S⁻¹, the blocks are A − AMA = AME = U_a D₃⁻¹ diag(d) S⁻¹,
/// B − AMB = EMB = (U_b D₃⁻¹ diag(d) S⁻¹)ᵀ and C − BᵀMB = C − U_b D₃⁻¹ U_bᵀ.
/// The first two vanish with d, as they must (a free spherical joint
/// passes no rotational inertia); subtracting A − AMA directly left
/// rounding there that grew along a chain of many elements until a group's
/// D₃ lost positive definiteness (seen from 90 elements per member).
fn passed_by_group(
    ia: &Matrix6<f64>,
    u3: &Matrix6x3<f64>,
    d3_inv: &Matrix3<f64>,
    d: &Vector3<f64>,
    s_inv: &Matrix3<f64>,
) -> Matrix6<f64> {
    let ua = u3.fixed_rows::<3>(0).into_owned();
    let ub = u3.fixed_rows::<3>(3).into_owned();
    let scaled = Matrix3::from_diagonal(d) * s_inv;
    let rot = ua * d3_inv * scaled;
    let lower = ub * d3_inv * scaled;
    let c = ia.fixed_view::<3, 3>(3, 3) - ub * d3_inv * ub.transpose();
    let mut pass = Matrix6::zeros();
    pass.fixed_view_mut::<3, 3>(0, 0).copy_from(&(0.5 * (rot + rot.transpose())));
    pass.fixed_view_mut::<3, 3>(3, 0).copy_from(&lower);
    pass.fixed_view_mut::<3, 3>(0, 3).copy_from(&lower.transpose());
    pass.fixed_view_mut::<3, 3>(3, 3).copy_from(&(0.5 * (c + c.transpose())));
    pass
}

#[cfg(test)]
mod tests {
    use nalgebra::{DMatrix, DVector};

    use super::*;
    use crate::description::Discretization;
    use crate::model::recursive::{forward, mass_matrix};
    use crate::model::CraneModel;
    use crate::test_support::{example, Lcg};

    /// (A + D) x = τ by the articulated sweeps against the Cholesky solve
    /// of CRBA's A + D, on the flexible crane at random configurations (and
    /// velocities, gravity and base motion, which the solve must ignore).
    /// Both are backward-stable solves of a matrix whose condition number is
    /// below 1e6 here, so they agree to 1e-10 of the solution's size.
    #[test]
    fn articulated_solve_equals_the_dense_solve_of_a_plus_d() {
        let mut sc = example("lc3.toml");
        sc.case.structure = Discretization { pedestal: 4, a_frame: 3, boom: 7 };
        let model = CraneModel::new(&sc).unwrap();
        let tree = model.tree().clone();
        let n = tree.coordinate_count();
        let mut c = RecursiveCache::new(&tree);
        let mut solve = ArticulatedSolve::new(&tree, &c);
        let mut rng = Lcg(5);
        for trial in 0..8 {
            let q: Vec<f64> = (0..n).map(|_| 0.05 * rng.next()).collect();
            let qd: Vec<f64> = (0..n).map(|_| rng.next()).collect();
            let base = sc.case.base.motion(2.0 + rng.next());
            let slew = [crate::model::drives::DriveState { position: rng.next(), speed: 0.3, acceleration: 0.2 }];
            forward(&tree, &base, 9.81, &q, &qd, &slew, &mut c);
            let mut a = DMatrix::zeros(n, n);
            mass_matrix(&tree, &mut c, &mut a);
            // Armature from none to far above A's diagonal.
            let scale = [0.0, 1e2, 1e6, 1e10][trial % 4];
            let d: Vec<f64> = (0..n).map(|_| scale * (1.0 + rng.next())).collect();
            for k in 0..n {
                a[(k, k)] += d[k];
            }
            assert!(solve.prepare(&c, &d));
            let tau: Vec<f64> = (0..n).map(|_| 1e4 * rng.next()).collect();
            let mut x = vec![0.0; n];
            solve.solve(&tau, &mut x);
            // A v by the Newton–Euler passes against CRBA's A (D taken off).
            let mut av = vec![0.0; n];
            solve.mass_times(&tau, &mut av);
            let mut a0 = a.clone();
            for k in 0..n {
                a0[(k, k)] -= d[k];
            }
            let av_dense = &a0 * DVector::from_column_slice(&tau);
            let av_size = av_dense.amax();
            for k in 0..n {
                assert!((av[k] - av_dense[k]).abs() <= 1e-12 * av_size, "(Av){k}: {} against {}", av[k], av_dense[k]);
            }
            let expected = a.cholesky().expect("positive definite").solve(&DVector::from_column_slice(&tau));
            let size = expected.amax();
            for k in 0..n {
                assert!((x[k] - expected[k]).abs() <= 1e-10 * size, "x{k}: {} against {}", x[k], expected[k]);
            }
        }
        // A negative armature beyond the inertia: not positive definite.
        let d = vec![-1e12; n];
        assert!(!solve.prepare(&c, &d));
    }
}
