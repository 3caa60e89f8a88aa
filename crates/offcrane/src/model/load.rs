//! The load, its contact with the supply vessel's deck, and the hoist drum.
//!
//! The load is a material point in {0}. In the air it obeys
//! m q̈_L = F_rope − m g ẑ (3.35)–(3.36); resting on the deck (or fixed to
//! it) it moves with the deck point it stands on, and the deck carries the
//! support force of [`crate::model::forces::contact`]. The contact event is the
//! height above the deck in the air and the normal support force while
//! resting: lift-off when the support force reaches zero, landing when the
//! height does (a perfectly plastic impact). A force-driven hoist's drum
//! obeys J α̈ = M(α̇) − S·r, M the motor characteristic of
//! [`crate::model::drives`], S the tension of the rope's line on the drum, r the
//! drum radius; after an anti-two-block trip the brake holds it.

use nalgebra::Vector3;

use super::{Crane, CraneModel, EventLog, Landing};
use crate::kinematics::{apply, rigid_inverse, Motion4};
use crate::model::forces::contact::{deck_normal, height_above_deck, support_force, LoadMode};

/// The load and the deck under it at one instant.
#[derive(Debug, Clone, Copy)]
pub(super) struct Contact {
    /// Load position and velocity in {0}, m and m/s.
    pub position: Vector3<f64>,
    pub velocity: Vector3<f64>,
    /// Deck normal in {0}.
    pub normal: Vector3<f64>,
    /// Position, velocity and acceleration of the deck point under the
    /// load (its resting point while resting), {0}.
    pub deck_point: (Vector3<f64>, Vector3<f64>, Vector3<f64>),
    /// Force of the deck on the load (zero in the air), N.
    pub support: Vector3<f64>,
    /// Height of the load above its resting plane, m.
    pub height: f64,
    /// Whether the load is over the deck's area.
    pub over_deck: bool,
}

impl Crane {
    /// The hoist motor's torque at drum speed `speed` (rad/s) and the net
    /// torque on the drum with the rope's line pulling at `tension` (N):
    /// (M(α̇), M(α̇) − S·r), N·m.
    #[inline]
    pub(super) fn drum_torques(&self, speed: f64, tension: f64) -> (f64, f64) {
        let torque = self.motor.torque(speed);
        (torque, torque - tension * self.drum_radius)
    }
}

impl CraneModel {
    /// The load and the deck under it: the state's load coordinates, the
    /// deck point below (or the resting point) and the support force that
    /// keeps a resting load on the deck against the rope force `rope_on_load`.
    #[inline]
    pub(super) fn contact(&self, deck: &Motion4, q: &[f64], qd: &[f64], rope_on_load: &Vector3<f64>) -> Contact {
        let l = self.crane.layout.load;
        let position = Vector3::new(q[l], q[l + 1], q[l + 2]);
        let velocity = Vector3::new(qd[l], qd[l + 1], qd[l + 2]);
        let normal = deck_normal(deck);
        let (deck_point, over_deck) = match self.state.mode {
            LoadMode::Resting(at) | LoadMode::Fixed(at) => (deck.point(&at), true),
            LoadMode::Air => {
                let local = apply(&rigid_inverse(&deck.pose), &position);
                let over = self
                    .given
                    .deck_area
                    .is_none_or(|a| a[0] <= local.x && local.x <= a[2] && a[1] <= local.y && local.y <= a[3]);
                (deck.point(&Vector3::new(local.x, local.y, self.given.resting_point.z)), over)
            }
        };
        let support = match self.state.mode {
            LoadMode::Air => Vector3::zeros(),
            _ => support_force(self.given.load_mass, &deck_point.2, self.crane.gravity, rope_on_load),
        };
        let height = height_above_deck(deck, &position, self.given.resting_point.z);
        Contact { position, velocity, normal, deck_point, support, height, over_deck }
    }

    /// The load's accelerations (free, or the deck's) and the drum's, after
    /// [`CraneModel::evaluate`] filled the generalized forces.
    #[inline]
    pub(super) fn load_and_drum_accelerations(&self, qdd: &mut [f64]) {
        let lay = self.crane.layout;
        let l = lay.load;
        match self.state.mode {
            LoadMode::Air => {
                // In water the load carries its added mass, (3.35) with
                // [`crate::model::forces::hydro`]'s A.
                let added = self.ws.last.hydro.added_mass;
                for j in 0..3 {
                    qdd[l + j] = self.ws.q_force[l + j] / (self.given.load_mass + added[j]);
                }
            }
            LoadMode::Resting(_) | LoadMode::Fixed(_) => {
                let a = self.ws.last.deck_point.2;
                qdd[l..l + 3].copy_from_slice(a.as_slice());
            }
        }
        // The lumped rope's nodes ([`crate::model::rope_chain`]).
        let nodes = lay.rope..lay.rope + 3 * lay.rope_nodes;
        for (a, f) in qdd[nodes.clone()].iter_mut().zip(&self.ws.q_force[nodes]) {
            *a = f / self.ws.node_mass;
        }
        if let Some(d) = lay.drum {
            qdd[d] = if self.state.drum_held { 0.0 } else { self.ws.q_force[d] / self.crane.motor.drum_inertia };
        }
    }

    /// Height of the load's bottom above the seabed at the last
    /// evaluation, m (`None`: no seabed, or no body in water).
    pub(super) fn seabed_clearance(&self) -> Option<f64> {
        let (body, _) = self.given.water.as_ref()?;
        Some(self.ws.last.load_position.z - 0.5 * body.height() - self.given.seabed?)
    }

    /// Lift-off at `t` from the resting point `at` of {D}: the load leaves
    /// the deck with the deck's motion.
    pub(super) fn lift_off(&mut self, t: f64, y: &mut [f64], at: &Vector3<f64>) {
        let lay = self.crane.layout;
        let n = lay.n;
        EventLog::record(&mut self.state.log.lift_offs, &mut self.state.log.unlisted, t);
        self.state.mode = LoadMode::Air;
        self.ws.last_valid = false;
        let (p, v, _) = self.given.vessel.motion(t).point(at);
        y[lay.load..lay.load + 3].copy_from_slice(p.as_slice());
        y[n + lay.load..n + lay.load + 3].copy_from_slice(v.as_slice());
    }

    /// Landing at `t`: logged with the relative normal speed; a perfectly
    /// plastic impact, after which the load rests where it landed, unless
    /// the ropes already pull harder than the deck can hold.
    pub(super) fn land(&mut self, t: f64, y: &mut [f64]) {
        let lay = self.crane.layout;
        let n = lay.n;
        self.evaluate(t, y);
        let e = self.ws.last;
        let relative = (e.load_velocity - e.deck_point.1).dot(&e.deck_normal);
        if relative < 0.0 {
            let landing = Landing { t_s: t, relative_speed_m_s: -relative };
            EventLog::record(&mut self.state.log.landings, &mut self.state.log.unlisted, landing);
        }
        // Perfectly plastic impact: rest on the deck where it landed.
        let deck = self.given.vessel.motion(t);
        let mut local = apply(&rigid_inverse(&deck.pose), &e.load_position);
        local.z = self.given.resting_point.z;
        let (p, v, _) = deck.point(&local);
        y[lay.load..lay.load + 3].copy_from_slice(p.as_slice());
        y[n + lay.load..n + lay.load + 3].copy_from_slice(v.as_slice());
        self.state.mode = LoadMode::Resting(local);
        self.ws.last_valid = false;
        // If the ropes already pull harder than the deck can hold,
        // it leaves again at once with the deck's velocity.
        self.evaluate(t, y);
        if self.ws.last.support_force.dot(&self.ws.last.deck_normal) <= 0.0 {
            self.state.mode = LoadMode::Air;
            self.ws.last_valid = false;
        }
    }
}
