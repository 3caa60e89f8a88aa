//! Analyses of a state: reactions, linearisation, energy, the crane's outline.

use nalgebra::{DMatrix, Vector3};

use super::*;

/// The equations of motion linearised about a state:
/// M δq̈ + C δq̇ + K δq = 0.
#[derive(Debug, Clone, PartialEq)]
pub struct Linearization {
    /// Mass matrix.
    pub m: DMatrix<f64>,
    /// Damping matrix.
    pub c: DMatrix<f64>,
    /// Stiffness matrix (elastic and geometric).
    pub k: DMatrix<f64>,
    /// Which coordinates of q, in order.
    pub coordinates: Vec<usize>,
    /// Their names.
    pub names: Vec<String>,
}

/// Forces and moments at the slew bearing and the boom foot pin.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Reactions {
    /// Force of the pedestal on the slewing part at the slew bearing, N, in {2}.
    pub slew_force: Vector3<f64>,
    /// Its moment about the bearing centre (origin of {2}), N·m, in {2}.
    pub slew_moment: Vector3<f64>,
    /// Force of the slewing part on the boom at the foot pin, N, in {2}.
    pub pin_force: Vector3<f64>,
    /// Its moment about the pin centre, N·m, in {2} axes.
    pub pin_moment: Vector3<f64>,
}

impl CraneModel {
    /// Reactions at the slew bearing and the boom foot pin at (t, y), with
    /// the accelerations of the equations of motion: from the
    /// articulated-body algorithm's own terms where it computed them (the
    /// recursive formulation), else from a Newton–Euler pass with them.
    pub fn reactions(&mut self, t: f64, y: &[f64]) -> Reactions {
        self.reactions_from_accelerations(t, y, true)
    }

    /// As [`CraneModel::reactions`], by the full computation: the
    /// accelerations, then a Newton–Euler pass with them (the oracle of
    /// the articulated-body route the run takes).
    pub fn reactions_by_inverse_dynamics(&mut self, t: f64, y: &[f64]) -> Reactions {
        self.reactions_from_accelerations(t, y, false)
    }

    /// The accelerations at (t, y), then the reactions from the
    /// articulated-body terms (if `articulated` and the algorithm ran) or
    /// from a Newton–Euler pass.
    fn reactions_from_accelerations(&mut self, t: f64, y: &[f64], articulated: bool) -> Reactions {
        let mut qdd = std::mem::take(&mut self.ws.qdd);
        self.accelerations(t, y, &mut qdd);
        self.ws.articulated &= articulated;
        let r = self.reactions_after(t, y, &qdd);
        self.ws.qdd = qdd;
        r
    }

    /// Reactions at (t, y) where the accelerations q̈ there are known (the
    /// right-hand side f(t, y) = [q̇, q̈] the integrator evaluated at an
    /// accepted step's end): no second acceleration pass, only the
    /// evaluation at (t, y) (none if the model's last one was there) and
    /// the Newton–Euler pass with q̈. The same as [`CraneModel::reactions`]
    /// (it is this with q̈ from the equations of motion).
    pub fn reactions_with(&mut self, t: f64, y: &[f64], qdd: &[f64]) -> Reactions {
        self.ensure_evaluated(t, y);
        self.reactions_after(t, y, qdd)
    }

    /// The reactions after an evaluation at (t, y) with q̈ there: from the
    /// articulated-body algorithm's terms where it ran on this evaluation
    /// (f = Iᴬa + pᴬ at the two joints, no further pass), else by a
    /// Newton–Euler pass with q̈.
    fn reactions_after(&mut self, t: f64, y: &[f64], qdd: &[f64]) -> Reactions {
        if self.ws.articulated {
            let c = &self.ws.recursive;
            if let (Some((slew_moment, slew_force)), Some((m, f))) =
                (c.articulated_joint_force(self.crane.king), c.articulated_joint_force(self.crane.boom_root))
            {
                let r = c.joint_rotation(self.crane.boom_root);
                return Reactions { slew_force, slew_moment, pin_force: r * f, pin_moment: r * m };
            }
        }
        let n = self.crane.layout.n;
        if self.given.formulation == Formulation::Trace {
            let (q, qd) = y.split_at(n);
            let base = Self::frame_motion(&self.given.base, t, false);
            let (hoist, luffing) = (self.ws.last.hoist.tension, self.ws.last.luffing.tension);
            // The tree's kinematics only: the rope forces act along the
            // directions of the run's own evaluation.
            let ws = &mut self.ws;
            recursive::forward(&self.crane.tree, &base, self.crane.gravity, q, qd, &ws.inputs, &mut ws.recursive);
            self.ws.add_rope_forces(Formulation::Recursive, &self.crane, hoist, luffing);
        }
        recursive::inverse_dynamics(&self.crane.tree, &mut self.ws.recursive, Some(qdd), &mut self.ws.e);
        self.ws.last_valid = false;
        self.ws.articulated = false;
        let (slew_moment, slew_force) = self.ws.recursive.joint_force(self.crane.king);
        let (m, f) = self.ws.recursive.joint_force(self.crane.boom_root);
        let r = self.ws.recursive.joint_rotation(self.crane.boom_root);
        Reactions { slew_force, slew_moment, pin_force: r * f, pin_moment: r * m }
    }

    /// The generalized-force residual r = Q − e that q̈ = 0 leaves at (t, y),
    /// for the coordinates `free` (tree: Q − e; load and drum: Q).
    pub(super) fn residual(&mut self, pass: Pass, t: f64, y: &[f64], free: &[usize], r: &mut [f64]) {
        self.evaluate_as(pass, t, y);
        self.ws.bias(pass.formulation, &self.crane);
        self.ws.last_valid = false;
        let tree = self.crane.layout.tree;
        for (slot, &i) in free.iter().enumerate() {
            r[slot] = if i < tree { self.ws.q_force[i] - self.ws.e[i] } else { self.ws.q_force[i] };
        }
    }

    /// Linearises the equations of motion about the state `y` (normally a
    /// static equilibrium) with the base and the deck frozen at t = 0:
    /// M δq̈ + C δq̇ + K δq = 0 in the structure's coordinates and, with the
    /// load in the air, the load's. M is the mass matrix; K = −∂r/∂q and
    /// C = −∂r/∂q̇ by central differences of the residual.
    pub fn linearize(&mut self, y: &[f64]) -> Linearization {
        let lay = self.crane.layout;
        let n = lay.n;
        let mut free: Vec<usize> = (0..lay.tree).collect();
        if self.state.mode == LoadMode::Air {
            free.extend(lay.load..lay.load + 3);
        }
        // The lumped rope's nodes hang free.
        free.extend(lay.rope..lay.rope + 3 * lay.rope_nodes);
        let nf = free.len();
        let names = self.state_names_for(&free);
        let pass = self.pass().frozen();
        self.evaluate_as(pass, 0.0, y);
        self.ws.mass_matrix(pass.formulation, &self.crane);
        let mut m = DMatrix::zeros(nf, nf);
        for i in 0..lay.tree {
            for j in 0..lay.tree {
                m[(i, j)] = self.ws.a[(i, j)];
            }
        }
        for (slot, &i) in free.iter().enumerate().skip(lay.tree) {
            let node = (lay.rope..lay.rope + 3 * lay.rope_nodes).contains(&i);
            m[(slot, slot)] = if node { self.ws.node_mass } else { self.given.load_mass };
        }
        let mut k = DMatrix::zeros(nf, nf);
        let mut c = DMatrix::zeros(nf, nf);
        let (mut rp, mut rm) = (vec![0.0; nf], vec![0.0; nf]);
        let mut work = y.to_vec();
        for (col, &i) in free.iter().enumerate() {
            for (target, offset, step) in [(&mut k, 0, 1e-7), (&mut c, n, 1e-6)] {
                let h = step * if i == lay.psi || i < lay.tree { 1.0 } else { 10.0 };
                work[offset + i] = y[offset + i] + h;
                self.residual(pass, 0.0, &work, &free, &mut rp);
                work[offset + i] = y[offset + i] - h;
                self.residual(pass, 0.0, &work, &free, &mut rm);
                work[offset + i] = y[offset + i];
                for row in 0..nf {
                    target[(row, col)] = -(rp[row] - rm[row]) / (2.0 * h);
                }
            }
        }
        self.ws.last_valid = false;
        Linearization { m, c, k, coordinates: free, names }
    }

    /// Points of the crane's outline in {0} at state y, as one polyline:
    /// pedestal, A-frame, luffing rope falls, boom, hook.
    pub fn skeleton(&mut self, t: f64, y: &[f64]) -> Vec<Vector3<f64>> {
        self.evaluate_as(self.pass().recursive(), t, y);
        self.ws.last_valid = false;
        let origin = |b: usize| self.ws.recursive.pose(b).1;
        let mut pts: Vec<Vector3<f64>> = self.crane.members[0].elements.iter().map(|&b| origin(b)).collect();
        pts.push(self.ws.recursive.point_position(self.crane.king, &Vector3::zeros()));
        pts.extend(self.crane.members[1].elements.iter().map(|&b| origin(b)));
        let lu = &self.ws.luffing.pos;
        pts.push(lu[1]); // apex
        pts.push(lu[2]); // bridle
        pts.push(self.ws.last.tip);
        pts.push(self.ws.last.load_position);
        pts.push(self.ws.last.tip);
        pts.extend(self.crane.members[2].elements.iter().rev().map(|&b| origin(b)));
        pts.push(self.ws.recursive.point_position(self.crane.king, &Vector3::zeros()));
        pts
    }

    /// The water's vertical force on the load at the last evaluation, N:
    /// [`crate::model::forces::hydro::HydroForce::force`]'s z with the
    /// reaction of the added mass, −A₃₃·p̈_z (0 out of the water).
    pub fn water_force(&self) -> f64 {
        let e = &self.ws.last;
        let h = &e.hydro;
        if h.added_mass.z == 0.0 && h.force.z == 0.0 {
            return 0.0;
        }
        // The load's vertical acceleration from its equation (3.35) with
        // the added mass on the left.
        let m = self.given.load_mass;
        let a = (e.rope_force_on_load.z - m * self.crane.gravity + h.force.z) / (m + h.added_mass.z);
        h.force.z - h.added_mass.z * a
    }

    /// Energy at (t, y) (meaningful on a fixed base).
    pub fn energy(&mut self, t: f64, y: &[f64]) -> Energy {
        // The energy functions (3.7), (3.10) live with the trace formulation.
        self.evaluate_as(Pass { formulation: Formulation::Trace, ..self.pass() }, t, y);
        self.ws.last_valid = false;
        let lay = self.crane.layout;
        let v = self.ws.last.load_velocity;
        let mut kinetic =
            trace::kinetic_energy(&self.crane.tree, &self.ws.trace) + 0.5 * self.given.load_mass * v.norm_squared();
        if let Some(d) = lay.drum {
            kinetic += 0.5 * self.crane.motor.drum_inertia * y[lay.n + d].powi(2);
        }
        let mut gravity = trace::potential_energy(&self.crane.tree, &self.ws.trace, self.crane.gravity)
            + self.given.load_mass * self.crane.gravity * self.ws.last.load_position.z;
        // In water: the added mass's kinetic energy and the buoyancy's
        // potential, both conservative in still water off the surface.
        if let Some((body, water)) = &self.given.water {
            let hydro = &self.ws.last.hydro;
            kinetic += 0.5 * hydro.added_mass.component_mul(&v).dot(&v);
            let bottom = self.ws.last.load_position.z - 0.5 * body.height();
            gravity += body.buoyancy_potential(water.level() - bottom);
        }
        // The lumped rope: its nodes' motion and weight (and their steel's
        // buoyancy below still water), the chain's springs (f falls each).
        let mut elastic =
            self.crane.hoist_rope.energy(&self.ws.last.hoist) + self.crane.luffing_rope.energy(&self.ws.last.luffing);
        if let Some(ch) = &self.crane.rope_chain {
            let (m_n, g) = (self.ws.node_mass, self.crane.gravity);
            let water = self.given.water.as_ref().map(|(body, w)| (body.density(), w.level()));
            for s in 0..ch.nodes {
                let i = lay.rope + 3 * s;
                let speed2 = (0..3).map(|j| y[lay.n + i + j].powi(2)).sum::<f64>();
                kinetic += 0.5 * m_n * speed2;
                gravity += m_n * g * y[i + 2];
                if let Some((rho, level)) = water {
                    gravity -= rho * g * RopeChain::node_volume(m_n) * (y[i + 2] - level).min(0.0);
                }
            }
            elastic += ch.falls * self.ws.chain.iter().map(|s| self.crane.hoist_rope.energy(s)).sum::<f64>();
        }
        if let Some(u) = lay.stroke {
            elastic += self.crane.shock_absorber.energy(y[u]);
        }
        elastic += self.crane.springs.iter().map(|s| 0.5 * s.stiffness * y[s.coordinate].powi(2)).sum::<f64>();
        Energy { kinetic, gravity, elastic }
    }
}
