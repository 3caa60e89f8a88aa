//! The crane's own W-solve for the Rosenbrock-W integrator
//! ([`crate::integrators::Rosenbrock`]).

use nalgebra::DMatrix;

use super::*;

impl CraneModel {
    /// W = M + γhC + (γh)²K over all coordinates (structure, load, drum),
    /// with K and C the stiff parts of the Jacobian: the spring-damping
    /// elements, the shock absorber and the motor's speed–torque slope
    /// (diagonal), and each taut rope's c·g gᵀ and b·g gᵀ with g = ∂Δ/∂q
    /// (one backward pass of unit-tension forces, O(n); r on the drum). Geometric stiffness, gravity and the
    /// velocity terms are left to the method's explicit part; a W-method
    /// keeps its order for any such approximation.
    pub(super) fn structured_prepare_w(&mut self, t: f64, y: &[f64], gamma_h: f64) -> Option<bool> {
        let lay = self.crane.layout;
        let nt = lay.tree;
        let nw = lay.n;
        self.evaluate_as(self.pass().recursive(), t, y);
        self.ws.last_valid = false;
        let ws = &mut self.ws;
        ws.w_mass.fill(0.0);
        recursive::mass_matrix(&self.crane.tree, &mut ws.recursive, &mut ws.a);
        ws.w_mass.view_mut((0, 0), (nt, nt)).copy_from(&ws.a.view((0, 0), (nt, nt)));
        for j in 0..3 {
            ws.w_mass[(nt + j, nt + j)] = self.given.load_mass;
        }
        if let Some(d) = lay.drum {
            ws.w_mass[(d, d)] = self.crane.motor.drum_inertia;
        }
        ws.w_stiffness.fill(0.0);
        ws.w_damping.fill(0.0);
        for s in &self.crane.springs {
            ws.w_stiffness[(s.coordinate, s.coordinate)] = s.stiffness;
            ws.w_damping[(s.coordinate, s.coordinate)] = s.damping;
        }
        if let Some(u) = lay.stroke {
            let sa = &self.crane.shock_absorber;
            let over = if y[u] > sa.max_stroke { sa.stop_stiffness } else { 0.0 };
            ws.w_stiffness[(u, u)] = sa.characteristic.stiffness(y[u]) + over;
            ws.w_damping[(u, u)] = sa.damping;
        }
        if let Some(d) = lay.drum.filter(|_| !self.state.drum_held) {
            // −∂M/∂ω: the torque falls with speed above the rated speed.
            let (m, w) = (&self.crane.motor, y[lay.n + d]);
            if w > m.rated_speed {
                ws.w_damping[(d, d)] = m.stall_torque / (m.no_load_speed - m.rated_speed);
            }
        }
        // Ropes: rank-one stiffness and damping along the stretch gradient.
        let free_load = self.state.mode == LoadMode::Air;
        for (rope, buf, state) in [
            (&self.crane.luffing_rope, &ws.luffing, ws.last.luffing),
            (&self.crane.hoist_rope, &ws.hoist, ws.last.hoist),
        ] {
            if state.tension <= 0.0 {
                continue;
            }
            ws.recursive.clear_external();
            buf.apply_point_forces(rope, 1.0, &mut ws.recursive);
            let g = &mut ws.w_gradient;
            g.fill(0.0);
            recursive::external_generalized_forces(&self.crane.tree, &mut ws.recursive, &mut g.as_mut_slice()[..nt]);
            if free_load && rope.points.last().is_some_and(|p| p.anchor == Anchor::Load) {
                let last = rope.points.len() - 1;
                let on_load = buf.point_force(rope, 1.0, last);
                for j in 0..3 {
                    g[nt + j] = -on_load[j];
                }
            }
            // A held drum takes no part (its row of J is zero).
            if let (Some(d), true) =
                (lay.drum.filter(|_| !self.state.drum_held), std::ptr::eq(rope, &self.crane.hoist_rope))
            {
                g[d] = self.crane.drum_radius;
            }
            let c = rope.stiffness(state.unstretched);
            let b = rope.damping_time * c;
            ws.w_stiffness.ger(c, g, g, 1.0);
            ws.w_damping.ger(b, g, g, 1.0);
        }
        let mut w = match ws.w_factor.take() {
            Some(f) => f.unpack(),
            None => DMatrix::zeros(nw, nw),
        };
        let g2 = gamma_h * gamma_h;
        for ((wij, (mij, cij)), kij) in
            w.iter_mut().zip(ws.w_mass.iter().zip(ws.w_damping.iter())).zip(ws.w_stiffness.iter())
        {
            *wij = mij + gamma_h * cij + g2 * kij;
        }
        ws.w_gamma_h = gamma_h;
        ws.w_factor = w.cholesky();
        Some(ws.w_factor.is_some())
    }

    /// Solves (I − γhJ) x = b by block elimination: with y = (q, v),
    /// (M + γhC + (γh)²K) x_v = M b_v − γh K b_q, x_q = b_q + γh x_v.
    pub(super) fn structured_solve_w(&mut self, b: &mut [f64]) {
        let lay = self.crane.layout;
        let (n, nw, gh) = (lay.n, lay.n, self.ws.w_gamma_h);
        let ws = &mut self.ws;
        let Some(factor) = &ws.w_factor else {
            b.iter_mut().for_each(|v| *v = f64::NAN);
            return;
        };
        let (bq, bv) = b.split_at_mut(n);
        for i in 0..nw {
            let mut acc = 0.0;
            for j in 0..nw {
                acc += ws.w_mass[(i, j)] * bv[j] - gh * ws.w_stiffness[(i, j)] * bq[j];
            }
            ws.w_rhs[i] = acc;
        }
        factor.solve_mut(&mut ws.w_rhs);
        bv[..nw].copy_from_slice(ws.w_rhs.as_slice());
        for i in 0..n {
            bq[i] += gh * bv[i];
        }
    }
}
