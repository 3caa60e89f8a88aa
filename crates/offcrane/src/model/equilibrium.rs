//! The initial state: static equilibrium by Newton's method (§3.9).

use nalgebra::Vector3;

use super::*;
use crate::model::statics::{self, NewtonOptions};

impl CraneModel {
    /// Static equilibrium at t = 0 (q̇ = q̈ = 0, base and deck frozen in their
    /// t = 0 pose) by Newton's method (§3.9), then the initial velocities
    /// that q̇ = 0 gives on a moving base.
    pub fn initial_state(&mut self) -> Result<InitialState, ModelError> {
        let lay = self.crane.layout;
        let n = lay.n;
        if lay.rope_nodes > 0 && !matches!(self.given.load_start, LoadStart::InAir { .. }) {
            return Err(ModelError::Initial(
                "a lumped hoist rope (hoist.rope_nodes > 0) needs the load to start in the air".into(),
            ));
        }
        let mut y = vec![0.0; 2 * n];
        y[lay.psi] = self.crane.psi_ref;
        let deck0 = self.given.vessel.motion(0.0);
        let base0 = self.given.base.motion(0.0);
        let mut free: Vec<usize> = (0..lay.tree).collect();
        // The statics: base, deck and drives frozen in their t = 0 pose.
        let frozen = self.pass().frozen();
        match self.given.load_start {
            LoadStart::OnDeck { .. } | LoadStart::FixedToDeck { .. } => {
                self.state.hoist_engaged = false;
                let p = deck0.point(&self.given.resting_point).0;
                y[lay.load..lay.load + 3].copy_from_slice(p.as_slice());
            }
            LoadStart::InAir { below_tip, .. } => {
                // Pay out rope so that the hook hangs `below_tip` under the
                // tip in the undeformed crane at the start angle ψ₀.
                self.state.hoist_engaged = false;
                self.evaluate_as(frozen, 0.0, &y);
                let tip = self.ws.last.tip;
                let hook = tip - Vector3::new(0.0, 0.0, below_tip);
                y[lay.load..lay.load + 3].copy_from_slice(hook.as_slice());
                // A lumped rope's nodes at its cells' centres on the falls,
                // from the tip down.
                let chain = self.crane.rope_chain;
                let fraction = |s: usize| chain.map_or(1.0, |ch| ch.fraction(s));
                for s in 0..lay.rope_nodes {
                    let p = tip + (hook - tip) * fraction(s);
                    y[lay.rope + 3 * s..lay.rope + 3 * s + 3].copy_from_slice(p.as_slice());
                }
                self.evaluate_as(frozen, 0.0, &y);
                let f = self.crane.hoist_falls;
                // The whole rope's length: the path to the first node and
                // the falls below it.
                let below_first = if lay.rope_nodes > 0 { below_tip * (1.0 - fraction(0)) } else { 0.0 };
                self.state.hoist_unstretched0 = self.ws.last.hoist.length + f * below_first;
                self.state.hoist_top0 = self.state.hoist_unstretched0 - f * below_tip;
                self.state.hoist_engaged = true;
                // Start from the stretch of the static hook load.
                let c = self.crane.hoist_rope.stiffness(self.state.hoist_unstretched0);
                let stretch = self.given.load_mass * self.crane.gravity / f / c;
                y[lay.load + 2] -= stretch / f;
                for s in 0..lay.rope_nodes {
                    y[lay.rope + 3 * s + 2] -= stretch / f * fraction(s);
                }
                free.extend(lay.load..lay.load + 3 + 3 * lay.rope_nodes);
            }
        }
        // With the hoist rope disengaged the structure's equilibrium depends
        // on the crane, the base's pose and the formulation alone (the load
        // hangs on nothing, the drives stand at their t = 0 positions): the
        // first run on this crane finds it, the others take it, the same
        // numbers whatever the order of the runs.
        let on_deck = !matches!(self.given.load_start, LoadStart::InAir { .. });
        let pose_key: [u64; 16] = std::array::from_fn(|k| base0.pose.as_slice()[k].to_bits());
        let shared = self.crane.deck_equilibria.clone();
        let cached = on_deck
            .then(|| {
                let list = shared.lock().unwrap_or_else(|p| p.into_inner());
                list.iter()
                    .find(|e| e.base_pose == pose_key && e.formulation == self.given.formulation)
                    .map(|e| (e.x.clone(), e.iterations))
            })
            .flatten();
        let x0: Vec<f64> = free.iter().map(|&i| y[i]).collect();
        let scale: Vec<f64> = free.iter().map(|&i| if i == lay.psi { 1.0 } else { 0.1 }).collect();
        let names = self.state_names_for(&free);
        let result = if let Some((x, iterations)) = cached {
            Ok(statics::NewtonReport { x, iterations, residual: 0.0 })
        } else {
            let mut work = y.clone();
            statics::newton(
                |x, r| {
                    for (slot, &i) in free.iter().enumerate() {
                        work[i] = x[slot];
                    }
                    // Residual: the generalized forces that q̈ = 0 leaves unbalanced.
                    self.residual(frozen, 0.0, &work, &free, r);
                },
                &x0,
                &scale,
                &NewtonOptions::default(),
                &names,
            )
        };
        let report = result?;
        if on_deck {
            let mut list = shared.lock().unwrap_or_else(|p| p.into_inner());
            if !list.iter().any(|e| e.base_pose == pose_key && e.formulation == self.given.formulation) {
                list.push(DeckEquilibrium {
                    base_pose: pose_key,
                    formulation: self.given.formulation,
                    x: report.x.clone(),
                    iterations: report.iterations,
                });
            }
        }
        for (slot, &i) in free.iter().enumerate() {
            y[i] = report.x[slot];
        }
        match self.given.load_start {
            LoadStart::OnDeck { slack } | LoadStart::FixedToDeck { slack } => {
                self.evaluate(0.0, &y);
                self.state.hoist_unstretched0 = self.ws.last.hoist.length + slack;
                self.state.hoist_engaged = true;
                // The load moves with the deck.
                let (_, v, _) = deck0.point(&self.given.resting_point);
                y[n + lay.load..n + lay.load + 3].copy_from_slice(v.as_slice());
            }
            LoadStart::InAir { offset, .. } => {
                self.evaluate(0.0, &y);
                if self.ws.last.hoist.tension <= 0.0 {
                    return Err(ModelError::Initial("the hoist rope is slack in the hanging equilibrium".into()));
                }
                for j in 0..3 {
                    y[lay.load + j] += offset[j];
                }
                // The velocity of {A}'s rigid motion at the load's position.
                let p = Vector3::new(y[lay.load], y[lay.load + 1], y[lay.load + 2]);
                let rigid = base0.velocity * rigid_inverse(&base0.pose);
                let mut v = apply(&rigid, &p);
                // Less a heave compensator's payout rate, if it works at once.
                let payout = self.given.compensation.as_ref().map_or(0.0, |c| c.payout(0.0).speed);
                v.z -= payout;
                y[n + lay.load..n + lay.load + 3].copy_from_slice(v.as_slice());
                // The lumped rope's nodes likewise, each paying out its
                // share of the falls.
                for s in 0..lay.rope_nodes {
                    let i = lay.rope + 3 * s;
                    let mut v = apply(&rigid, &Vector3::new(y[i], y[i + 1], y[i + 2]));
                    v.z -= payout * self.crane.rope_chain.map_or(1.0, |ch| ch.fraction(s));
                    y[n + i..n + i + 3].copy_from_slice(v.as_slice());
                }
            }
        }
        self.state.log = EventLog::default();
        self.evaluate(0.0, &y);
        if self.ws.last.hook_to_tip() <= self.crane.two_block_distance {
            return Err(ModelError::Initial(format!(
                "the hook starts {:.3} m from the tip sheave, within the anti-two-block distance of {} m \
                 (hoist_rope.two_block_distance_m)",
                self.ws.last.hook_to_tip(),
                self.crane.two_block_distance
            )));
        }
        if let Some(h) = self.seabed_clearance().filter(|h| *h <= 0.0) {
            return Err(ModelError::Initial(format!(
                "the load's bottom starts {:.3} m below the seabed (load.hydro.water_depth_m)",
                -h
            )));
        }
        Ok(InitialState {
            y,
            newton_iterations: report.iterations,
            static_hook_load: self.given.load_mass * self.crane.gravity,
        })
    }

    pub(super) fn state_names_for(&self, idx: &[usize]) -> Vec<String> {
        let names = self.state_names();
        idx.iter().map(|&i| names[i].clone()).collect()
    }
}
