//! Contact of the load with the supply vessel's deck (§3.7).
//!
//! While the load rests on the deck it moves with the deck point it stands
//! on; the deck then carries the force R = m(a_D + g·ẑ) − F_rope that keeps
//! it there, and the load lifts off when the normal part R·n_D, n_D the
//! deck's z axis, falls to zero. In the air the load lands when its height
//! above the deck plane, h = n_D·(p − o_D) − z_rest, falls to zero; the
//! impact is taken as perfectly plastic (the load takes the deck's velocity
//! and rests again) and is reported with its relative normal speed.

use nalgebra::Vector3;

use crate::kinematics::Motion4;

/// How the load is held.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LoadMode {
    /// Free in the air (or water).
    Air,
    /// Resting on the deck at this point of {D} until the ropes lift it.
    Resting(Vector3<f64>),
    /// Fixed to the deck at this point of {D} for good.
    Fixed(Vector3<f64>),
}

/// Deck normal n_D (z axis of {D} in {0}).
pub fn deck_normal(deck: &Motion4) -> Vector3<f64> {
    deck.pose.fixed_view::<3, 1>(0, 2).into_owned()
}

/// Height of a point above the deck plane z_D = `rest_height`, m.
pub fn height_above_deck(deck: &Motion4, p: &Vector3<f64>, rest_height: f64) -> f64 {
    let o = deck.pose.fixed_view::<3, 1>(0, 3).into_owned();
    deck_normal(deck).dot(&(p - o)) - rest_height
}

/// Force the deck exerts on a load of mass m that moves with acceleration
/// `a` under gravity g and the rope force `f_rope`, N.
pub fn support_force(mass: f64, a: &Vector3<f64>, gravity: f64, f_rope: &Vector3<f64>) -> Vector3<f64> {
    mass * (a + Vector3::new(0.0, 0.0, gravity)) - f_rope
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_load_at_rest_is_held_by_its_weight_less_the_rope() {
        let r = support_force(1000.0, &Vector3::zeros(), 10.0, &Vector3::new(0.0, 0.0, 4000.0));
        assert_eq!(r, Vector3::new(0.0, 0.0, 6000.0));
    }

    #[test]
    fn height_is_measured_along_the_deck_normal() {
        let deck = Motion4::fixed(crate::kinematics::translation(&Vector3::new(22.0, 0.0, -20.0)));
        assert!((height_above_deck(&deck, &Vector3::new(22.0, 5.0, -17.0), 2.0) - 1.0).abs() < 1e-12);
    }
}
