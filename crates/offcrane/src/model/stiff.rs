//! The crane's own W-solve for the Rosenbrock-W integrator
//! ([`crate::integrators::Rosenbrock`]), in time linear in the number of
//! coordinates.
//!
//! The system. With y = (q, v) and the stiff part of the Jacobian
//! J ≈ [[0, 1], [−M⁻¹K, −M⁻¹C]], (1 − γhJ) x = b is, by block elimination,
//! W x_v = M b_v − γh K b_q, x_q = b_q + γh x_v, with
//! W = M + γhC + (γh)²K. K and C are the spring-damping elements, the shock
//! absorber and the motor's speed–torque slope (diagonal, joint space) and
//! each taut rope r's cᵣ gᵣgᵣᵀ and bᵣ gᵣgᵣᵀ, gᵣ = ∂Δᵣ/∂q its stretch
//! gradient (one backward pass of unit-tension point forces; r on the drum).
//! Geometric stiffness, gravity and the velocity terms are left to the
//! method's explicit part; a W-method keeps its order for any such
//! approximation.
//!
//! The structure of W. M is block diagonal: the tree's mass matrix A (the
//! structure's coordinates) and the diagonal masses of the load and the
//! drum, which the tree does not hold. So W = A_D + Σᵣ αᵣ gᵣgᵣᵀ with
//! A_D = M + D, D = γh·C_diag + (γh)²·K_diag, and αᵣ = γh·bᵣ + (γh)²·cᵣ.
//! A_D⁻¹ costs O(n): the articulated-body sweeps with D as armature
//! ([`recursive::ArticulatedSolve`]) over the tree, a division outside it.
//! The ropes' rank ≤ 2 by Sherman–Morrison–Woodbury: with G = [gᵣ],
//! Λ = diag(αᵣ), Z = A_D⁻¹G (two solves, once per preparation),
//! W⁻¹r = y − Z (1 + ΛGᵀZ)⁻¹ΛGᵀy with y = A_D⁻¹r, which holds for any
//! αᵣ ≥ 0 (check: W(y − Zw) = r + G(ΛGᵀy − (1 + ΛGᵀZ)w) = r).
//!
//! The right-hand side M b_v − γh K b_q: M b_v by the Newton–Euler passes
//! with no velocities over the tree ([`recursive::ArticulatedSolve::mass_times`]),
//! K b_q as its diagonal plus the ropes' rank-one terms. (The identity
//! x_v = b_v − W⁻¹γh(C b_v + K(b_q + γh b_v)), which needs no M, cancels:
//! a stiff mode's x_v is b_v/(γhω)², its error ε|b_v|; at 90 elements per
//! member that stalled LC-2's steps at the hoist rope's taut event.)
//!
//! The dense formation of W and its Cholesky factor, O(n³), is kept as the
//! tests' oracle (`dense_prepare_w`, `dense_solve_w`, test builds only).

use nalgebra::{Matrix2, Vector2};

/// The dense W-solve's factor of W, M, K and γh.
type DenseW = (nalgebra::linalg::Cholesky<f64, nalgebra::Dyn>, nalgebra::DMatrix<f64>, nalgebra::DMatrix<f64>, f64);

use super::*;

/// The prepared W-solve: the stiff diagonals, the tree's articulated
/// factorisation of A_D, the ropes' gradients and Woodbury terms, and the
/// scratch of the solves (all sized once for the crane's coordinates).
#[derive(Debug, Clone)]
pub(super) struct StiffSolve {
    tree: recursive::ArticulatedSolve,
    /// γh of the preparation, s, and whether it succeeded.
    gamma_h: f64,
    ready: bool,
    /// Diagonal stiffness (N·m/rad, N/m) and damping (N·m·s/rad, N·s/m)
    /// per coordinate.
    k: Vec<f64>,
    c: Vec<f64>,
    /// D = γh·c + (γh)²·k per coordinate (the tree's armature), and
    /// 1/(m + D) of the coordinates outside the tree (load, drum).
    armature: Vec<f64>,
    outside_inv: Vec<f64>,
    /// Per rope (luffing, hoist): taut, its gradient g, Z = A_D⁻¹g, its
    /// stiffness c (N/m) and damping b = τ_d·c (N·s/m).
    taut: [bool; 2],
    g: [Vec<f64>; 2],
    z: [Vec<f64>; 2],
    rope_k: [f64; 2],
    rope_c: [f64; 2],
    /// (1 + ΛGᵀZ)⁻¹Λ.
    woodbury: Matrix2<f64>,
    /// Scratch: r and y = A_D⁻¹r.
    r: Vec<f64>,
    y: Vec<f64>,
    /// The dense factor of W, M, K and γh: the tests' oracle, and the
    /// fallback of a step whose articulated factorisation fails.
    dense: Option<DenseW>,
    /// Steps that took that fallback.
    fallbacks: usize,
}

/// The masses of the coordinates outside the tree: the drum's inertia, a
/// lumped rope node's mass, the load's.
#[derive(Debug, Clone, Copy)]
struct OutsideMasses {
    layout: Layout,
    drum: f64,
    node: f64,
    load: f64,
}

impl OutsideMasses {
    /// The mass (or inertia) of coordinate `i`.
    fn of(&self, i: usize) -> f64 {
        let lay = self.layout;
        if Some(i) == lay.drum {
            self.drum
        } else if (lay.rope..lay.rope + 3 * lay.rope_nodes).contains(&i) {
            self.node
        } else {
            self.load
        }
    }
}

impl StiffSolve {
    /// Storage for `crane`, with the tree's cache `c`.
    pub(super) fn new(crane: &Crane, c: &RecursiveCache) -> Self {
        let n = crane.layout.n;
        StiffSolve {
            tree: recursive::ArticulatedSolve::new(&crane.tree, c),
            gamma_h: 0.0,
            ready: false,
            k: vec![0.0; n],
            c: vec![0.0; n],
            armature: vec![0.0; n],
            outside_inv: vec![0.0; n],
            taut: [false; 2],
            g: [vec![0.0; n], vec![0.0; n]],
            z: [vec![0.0; n], vec![0.0; n]],
            rope_k: [0.0; 2],
            rope_c: [0.0; 2],
            woodbury: Matrix2::zeros(),
            r: vec![0.0; n],
            y: vec![0.0; n],
            dense: None,
            fallbacks: 0,
        }
    }

    /// y = A_D⁻¹ r (the tree by its articulated sweeps, the rest diagonal).
    fn solve_ad(tree: &mut recursive::ArticulatedSolve, outside_inv: &[f64], nt: usize, r: &[f64], y: &mut [f64]) {
        tree.solve(&r[..nt], &mut y[..nt]);
        for i in nt..r.len() {
            y[i] = r[i] * outside_inv[i];
        }
    }
}

impl CraneModel {
    /// Fills the diagonal stiffness and damping, and each rope's gradient,
    /// stiffness and damping (`taut` false for a slack one), at the state
    /// of the last recursive evaluation (`y` its state).
    fn stiff_terms(&mut self, y: &[f64]) {
        let lay = self.crane.layout;
        let nt = lay.tree;
        let Workspace { recursive: rc, luffing, hoist, last, w, .. } = &mut self.ws;
        w.k.fill(0.0);
        w.c.fill(0.0);
        for s in &self.crane.springs {
            w.k[s.coordinate] = s.stiffness;
            w.c[s.coordinate] = s.damping;
        }
        if let Some(u) = lay.stroke {
            let sa = &self.crane.shock_absorber;
            let over = if y[u] > sa.max_stroke { sa.stop_stiffness } else { 0.0 };
            w.k[u] = sa.characteristic.stiffness(y[u]) + over;
            w.c[u] = sa.damping;
        }
        if let Some(d) = lay.drum.filter(|_| !self.state.drum_held) {
            // −∂M/∂ω: the torque falls with speed above the rated speed.
            let (m, omega) = (&self.crane.motor, y[lay.n + d]);
            if omega > m.rated_speed {
                w.c[d] = m.stall_torque / (m.no_load_speed - m.rated_speed);
            }
        }
        // Ropes: rank-one stiffness and damping along the stretch gradient.
        let free_load = self.state.mode == LoadMode::Air;
        for (r, (rope, buf, state)) in
            [(&self.crane.luffing_rope, &*luffing, last.luffing), (&self.crane.hoist_rope, &*hoist, last.hoist)]
                .into_iter()
                .enumerate()
        {
            w.taut[r] = state.tension > 0.0;
            if !w.taut[r] {
                continue;
            }
            rc.clear_external();
            buf.apply_point_forces(rope, 1.0, rc);
            let g = &mut w.g[r];
            g.fill(0.0);
            recursive::external_generalized_forces(&self.crane.tree, rc, &mut g[..nt]);
            // The rope's lower end: the load in the air, or the lumped
            // rope's first node (always free). The chain's own springs are
            // left out of W: a W-method keeps its order for any
            // approximation of the Jacobian, and their steps follow their
            // explicit stability.
            let free_end = free_load || lay.rope_nodes > 0;
            if free_end && rope.points.last().is_some_and(|p| p.anchor == Anchor::Load) {
                let last = rope.points.len() - 1;
                let on_load = buf.point_force(rope, 1.0, last);
                let end = lay.hoist_end();
                for j in 0..3 {
                    g[end + j] = -on_load[j];
                }
            }
            // A held drum takes no part (its row of J is zero).
            if let (Some(d), true) =
                (lay.drum.filter(|_| !self.state.drum_held), std::ptr::eq(rope, &self.crane.hoist_rope))
            {
                g[d] = self.crane.drum_radius;
            }
            w.rope_k[r] = rope.stiffness(state.unstretched);
            w.rope_c[r] = rope.damping_time * w.rope_k[r];
        }
    }

    /// The masses of the coordinates outside the tree.
    fn outside_masses(&self) -> OutsideMasses {
        OutsideMasses {
            layout: self.crane.layout,
            drum: self.crane.motor.drum_inertia,
            node: self.ws.node_mass,
            load: self.given.load_mass,
        }
    }

    /// Prepares the solves of W = A_D + Σᵣ αᵣ gᵣgᵣᵀ at (t, y) and γh (s):
    /// the stiff terms, the tree's articulated factorisation with D as
    /// armature, Z = A_D⁻¹G and the Woodbury matrix (1 + ΛGᵀZ)⁻¹Λ, all in
    /// O(n). `Some(false)` when W is not positive definite.
    pub(super) fn structured_prepare_w(&mut self, t: f64, y: &[f64], gamma_h: f64) -> Option<bool> {
        let lay = self.crane.layout;
        let (n, nt) = (lay.n, lay.tree);
        self.evaluate_as(self.pass().recursive(), t, y);
        self.ws.last_valid = false;
        self.stiff_terms(y);
        let masses = self.outside_masses();
        let Workspace { recursive: rc, w, .. } = &mut self.ws;
        w.ready = false;
        w.dense = None;
        let g2 = gamma_h * gamma_h;
        for i in 0..n {
            w.armature[i] = gamma_h * w.c[i] + g2 * w.k[i];
        }
        for i in nt..n {
            let m = masses.of(i);
            let d = m + w.armature[i];
            if d.is_nan() || d <= 0.0 {
                return Some(false);
            }
            w.outside_inv[i] = 1.0 / d;
        }
        if !w.tree.prepare(rc, &w.armature[..nt]) {
            // The articulated sweep lost positive definiteness (no shipped
            // case does, up to 200 elements per member; docs/model.md): this
            // step takes the dense factorisation instead, O(n³).
            w.fallbacks += 1;
            return self.dense_prepare_w(t, y, gamma_h);
        }
        let mut alpha = Vector2::zeros();
        let mut gz = Matrix2::zeros();
        for r in 0..2 {
            if !w.taut[r] {
                continue;
            }
            alpha[r] = gamma_h * w.rope_c[r] + g2 * w.rope_k[r];
            StiffSolve::solve_ad(&mut w.tree, &w.outside_inv, nt, &w.g[r], &mut w.z[r]);
        }
        for r in 0..2 {
            for s in 0..2 {
                if w.taut[r] && w.taut[s] {
                    gz[(r, s)] = dot(&w.g[r], &w.z[s]);
                }
            }
        }
        let cap = Matrix2::identity() + Matrix2::from_diagonal(&alpha) * gz;
        let Some(cap_inv) = cap.try_inverse() else { return Some(false) };
        w.woodbury = cap_inv * Matrix2::from_diagonal(&alpha);
        if w.woodbury.iter().any(|v| !v.is_finite()) {
            return Some(false);
        }
        w.gamma_h = gamma_h;
        w.ready = true;
        Some(true)
    }

    /// Solves (1 − γhJ) x = b in place: W x_v = M b_v − γh K b_q (M b_v by
    /// the Newton–Euler passes over the tree), x_q = b_q + γh x_v, in O(n)
    /// without allocating.
    pub(super) fn structured_solve_w(&mut self, b: &mut [f64]) {
        let lay = self.crane.layout;
        let (n, nt) = (lay.n, lay.tree);
        let masses = self.outside_masses();
        if self.ws.w.dense.is_some() {
            return self.dense_solve_w(b);
        }
        let w = &mut self.ws.w;
        if !w.ready {
            b.iter_mut().for_each(|v| *v = f64::NAN);
            return;
        }
        let gh = w.gamma_h;
        let (bq, bv) = b.split_at_mut(n);
        w.tree.mass_times(&bv[..nt], &mut w.r[..nt]);
        for i in nt..n {
            let m = masses.of(i);
            w.r[i] = m * bv[i];
        }
        for i in 0..n {
            w.r[i] -= gh * w.k[i] * bq[i];
        }
        for r in 0..2 {
            if w.taut[r] {
                let s = gh * w.rope_k[r] * dot(&w.g[r], bq);
                let g = &w.g[r];
                for i in 0..n {
                    w.r[i] -= s * g[i];
                }
            }
        }
        StiffSolve::solve_ad(&mut w.tree, &w.outside_inv, nt, &w.r, &mut w.y);
        let mut gy = Vector2::zeros();
        for r in 0..2 {
            if w.taut[r] {
                gy[r] = dot(&w.g[r], &w.y);
            }
        }
        let coef = w.woodbury * gy;
        for r in 0..2 {
            if w.taut[r] && coef[r] != 0.0 {
                let (z, c) = (&w.z[r], coef[r]);
                for i in 0..n {
                    w.y[i] -= c * z[i];
                }
            }
        }
        bv.copy_from_slice(&w.y);
        for i in 0..n {
            bq[i] += gh * bv[i];
        }
    }

    /// The dense oracle of the tests (and the fallback of a failed
    /// articulated factorisation): forms M (CRBA and the diagonal
    /// masses), K and C as n × n matrices and the Cholesky factor of
    /// W = M + γhC + (γh)²K, O(n³) (`Some(false)`: not positive definite).
    pub(super) fn dense_prepare_w(&mut self, t: f64, y: &[f64], gamma_h: f64) -> Option<bool> {
        use nalgebra::{DMatrix, DVector};
        let lay = self.crane.layout;
        let (n, nt) = (lay.n, lay.tree);
        self.evaluate_as(self.pass().recursive(), t, y);
        self.ws.last_valid = false;
        self.stiff_terms(y);
        let mut a = DMatrix::zeros(nt, nt);
        recursive::mass_matrix(&self.crane.tree, &mut self.ws.recursive, &mut a);
        let mut m = DMatrix::zeros(n, n);
        m.view_mut((0, 0), (nt, nt)).copy_from(&a);
        for i in nt..n {
            m[(i, i)] = self.outside_masses().of(i);
        }
        let w = &mut self.ws.w;
        let mut k = DMatrix::from_diagonal(&DVector::from_column_slice(&w.k));
        let mut c = DMatrix::from_diagonal(&DVector::from_column_slice(&w.c));
        for r in 0..2 {
            if w.taut[r] {
                let g = DVector::from_column_slice(&w.g[r]);
                k.ger(w.rope_k[r], &g, &g, 1.0);
                c.ger(w.rope_c[r], &g, &g, 1.0);
            }
        }
        let wm = &m + &c * gamma_h + &k * (gamma_h * gamma_h);
        let factor = wm.cholesky();
        let ok = factor.is_some();
        w.dense = factor.map(|f| (f, m, k, gamma_h));
        Some(ok)
    }

    /// The dense oracle's solve of (1 − γhJ) x = b in place, by the block
    /// elimination W x_v = M b_v − γh K b_q, x_q = b_q + γh x_v.
    pub(super) fn dense_solve_w(&mut self, b: &mut [f64]) {
        use nalgebra::DVector;
        let n = self.crane.layout.n;
        let Some((factor, m, k, gh)) = &self.ws.w.dense else {
            b.iter_mut().for_each(|v| *v = f64::NAN);
            return;
        };
        let (bq, bv) = b.split_at_mut(n);
        let rhs = m * DVector::from_column_slice(bv) - k * DVector::from_column_slice(bq) * *gh;
        let xv = factor.solve(&rhs);
        for i in 0..n {
            bv[i] = xv[i];
            bq[i] += gh * xv[i];
        }
    }
}

#[cfg(test)]
thread_local! {
    /// Test builds: the runs of this thread use the dense oracle for their
    /// W-solves ([`use_dense_w_solve`]).
    static DENSE_W: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Test builds: whether this thread's runs use the dense oracle.
#[cfg(test)]
pub(super) fn dense_w_solve() -> bool {
    DENSE_W.with(|d| d.get())
}

/// Test builds: makes this thread's runs use the dense oracle (or not).
#[cfg(test)]
pub(crate) fn use_dense_w_solve(on: bool) {
    DENSE_W.with(|d| d.set(on));
}

/// Σ aᵢbᵢ.
#[inline]
fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::description::Discretization;
    use crate::test_support::{example, Lcg};

    /// The structured solve against the dense oracle on random states of
    /// the flexible crane: both ropes taut, one slack, the shock absorber
    /// working and locked, the force-driven hoist's drum free and held, and
    /// steps γh from 1e-6 s to 1e-1 s. Both are backward-stable solves of
    /// the same system (the structured one in another order of rounding),
    /// so they agree to a small multiple of ε times W's condition number,
    /// which the bound 1e-10 of the solution's size covers here.
    #[test]
    fn the_structured_w_solve_equals_the_dense_cholesky_solve() {
        let mut rng = Lcg(17);
        let mut patterns = Vec::new();
        for (file, sa, drum_held) in [
            ("lc2-flexible.toml", true, false),
            ("lc2-flexible.toml", false, false),
            ("lc3.toml", true, false),
            ("lc3.toml", true, true),
            ("lc4.toml", false, false),
        ] {
            let mut sc = example(file);
            sc.case.structure = Discretization { pedestal: 4, a_frame: 3, boom: 7 };
            sc.case.shock_absorber = sa;
            let mut model = CraneModel::new(&sc).unwrap();
            let y0 = model.initial_state().unwrap().y;
            let lay = model.layout();
            let n = lay.n;
            for air in [false, true] {
                let mut state = model.run_state().clone();
                state.drum_held = drum_held;
                if air {
                    state.mode = LoadMode::Air;
                }
                model.set_run_state(state);
                for (trial, gh) in [1e-6, 1e-4, 1e-3, 1e-2, 1e-1, 3e-3].into_iter().enumerate() {
                    let mut y = y0.clone();
                    for v in &mut y[n..] {
                        *v = 0.1 * rng.next();
                    }
                    for v in &mut y[..lay.tree] {
                        *v += 1e-4 * rng.next();
                    }
                    // The load 2 m lower (the hoist rope taut) or 5 m higher (slack).
                    y[lay.load + 2] += if trial % 2 == 0 { -2.0 } else { 5.0 };
                    let b: Vec<f64> = (0..2 * n).map(|_| rng.next()).collect();
                    let mut dense = b.clone();
                    assert_eq!(model.dense_prepare_w(0.5, &y, gh), Some(true), "{file}: dense W not positive definite");
                    model.dense_solve_w(&mut dense);
                    let taut = model.ws.w.taut;
                    let mut fast = b.clone();
                    assert_eq!(model.prepare_w(0.5, &y, gh), Some(true));
                    model.solve_w(&mut fast);
                    let size = dense.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                    let diff = dense.iter().zip(&fast).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
                    assert!(
                        diff <= 1e-10 * size,
                        "{file} sa {sa} held {drum_held} air {air} γh {gh} taut {taut:?}: {diff:e} of {size:e}"
                    );
                    patterns.push((taut, sa, lay.drum.is_some() && !drum_held, air));
                }
            }
        }
        // Each situation the brief names was met: both ropes taut, the hoist
        // slack, the shock absorber on and off, a free and a held drum, the
        // load in the air and on the deck.
        assert!(patterns.iter().any(|p| p.0 == [true, true]));
        assert!(patterns.iter().any(|p| p.0 == [true, false]));
        assert!(patterns.iter().any(|p| !p.1) && patterns.iter().any(|p| p.1));
        assert!(patterns.iter().any(|p| p.2 && p.0[1]));
        assert!(patterns.iter().any(|p| p.3 && p.0[1]));
    }

    /// LC-2 on the flexible crane (4/3/7, 12 s, rtol 1e-4) with the
    /// structured W-solve and with the dense oracle: the two solves differ
    /// by rounding only (the test above), which moves the adaptive steps
    /// by rounding too, so the summaries agree far within the run's
    /// tolerance; the bound is the case's rtol, 1e-4, relative.
    #[test]
    fn lc2_flexible_runs_the_same_with_the_dense_w_solve() {
        let sc = example("lc2-flexible.toml");
        let rtol = 1e-4;
        let fast = crate::simulate::run(&sc, &mut |_| {}).unwrap().summary;
        use_dense_w_solve(true);
        let dense = crate::simulate::run(&sc, &mut |_| {}).unwrap().summary;
        use_dense_w_solve(false);
        let pairs = [
            ("hoist", fast.hoist_tension_max_N, dense.hoist_tension_max_N),
            ("luffing", fast.luffing_tension_max_N, dense.luffing_tension_max_N),
            ("hook load", fast.hook_load_max_N, dense.hook_load_max_N),
            ("stroke", fast.sa_stroke_max_m.unwrap(), dense.sa_stroke_max_m.unwrap()),
            ("lift-off", fast.lift_off_t_s.unwrap(), dense.lift_off_t_s.unwrap()),
            ("load z at end", fast.load_z_end_m, dense.load_z_end_m),
        ];
        for (what, a, b) in pairs {
            let rel = (a - b).abs() / b.abs();
            eprintln!("{what}: {a} against {b} (dense), relative {rel:e}");
            assert!(rel <= rtol, "{what}: {a} against {b}");
        }
    }

    /// From 90 elements per member the articulated sweep once lost positive
    /// definiteness to rounding at LC-2's taut event (the rotational block
    /// a spherical group passes on, A − AMA, was formed by subtraction);
    /// in the form without cancellation no step of 96/96/96 through the
    /// snatch needs the dense fallback.
    #[test]
    fn many_elements_need_no_dense_fallback_through_the_snatch() {
        let mut sc = example("lc2-flexible.toml");
        sc.case.structure = crate::description::Discretization { pedestal: 96, a_frame: 96, boom: 96 };
        sc.case.run.t_end = 3.0;
        let mut sim = crate::simulate::Simulation::new(&sc).unwrap();
        while !sim.step(&mut crate::simulate::NoSamples).unwrap().is_done() {}
        assert!(sim.summary().first_taut_t_s.is_some(), "the rope went taut");
        assert_eq!(sim.model().ws.w.fallbacks, 0);
    }
}
