//! The lumped hoist rope: the falls between the tip sheave and the hook as
//! N point masses on N + 1 springs (`hoist.rope_nodes` = N, the rope's
//! mass per metre `hoist_rope.mass_per_length_kg_m`), so that the rope's
//! weight, its buoyancy and its axial resonance on a long payout are in
//! the model (DNV-RP-H103 §5.3, deep-water lowering; docs/water.md).
//!
//! The f falls hang side by side and move together, so the chain is one
//! bundle of f falls. Its falls' unstretched length ℓ (per fall) is cut into
//! N cells of u = ℓ/N, and each node carries its cell's rope at the cell's
//! centre: node k = 1 … N hangs at (k − ½)·u below the tip, with the mass
//! m_n = f·μ·u. The springs between them are whole cells; half a cell
//! joins the hook to the last node, and half a cell the first node to the
//! tip. Every segment obeys the hoist rope's law (§3.6,
//! [`super::forces::rope`]) with c = EA/(its unstretched length), per
//! fall: S = max(0, c(d − u_s) + τc(ḋ − u̇_s)) for d > u_s, d its length.
//! The bundle pulls its two ends together with f·S. (Lumping each
//! segment's mass half on either end instead, the half at the tip is lost
//! where the rope above the falls lets the tip's end move: first order
//! only. Cell centres keep all the mass where it is, and are second order
//! at either end.)
//!
//! The rope above the first node (drum → sheaves → tip, and the first half
//! cell's falls) stays one massless spring of unstretched length
//! U_top + f·u/2, U_top the part above the falls, which is constant: what
//! the winch pays out goes into the falls, ℓ = (U − U_top)/f with U the
//! hoist rope's whole unstretched length (U = U₀ − paid in).
//!
//! A node obeys m_n p̈ = f S_above e_above − f S_below e_below − m_n g ẑ + B,
//! with e the unit vectors down the segments and B = ρ_w g m_n/ρ_steel ẑ the
//! buoyancy of its metal below the still water level (the load's
//! `[load.hydro]` water). The masses change with ℓ as the winch pays out;
//! the momentum the moving rope carries through them (ṁ·v) is left out,
//! which is exact at a constant payout and small beside the rope's weight
//! at winch speeds.
//!
//! As N grows the chain's first axial frequency converges to the continuous
//! rope's (fixed at the tip through the rope above the falls, the mass M at
//! the hook: EA_b·u′(0) = k_t·u(0), EA_b·u′(L) = M·ω²·u(L), c = √(EA/μ)) at
//! O(1/N²) (the test in `tests/integration/rope_chain.rs`).

use nalgebra::Vector3;

/// The lumped rope's constants: node count, falls, EA and damping time of
/// one fall, mass per metre of one fall, and the water it meets.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RopeChain {
    /// Nodes N.
    pub nodes: usize,
    /// Falls f.
    pub falls: f64,
    /// Mass of one fall per metre μ, kg/m.
    pub mass_per_length: f64,
}

impl RopeChain {
    /// Unstretched length u of a cell per fall and its rate, m and m/s,
    /// from the falls' unstretched length ℓ per fall and its rate.
    #[inline]
    pub fn cell(&self, falls_length: f64, falls_rate: f64) -> (f64, f64) {
        let k = self.nodes as f64;
        (falls_length / k, falls_rate / k)
    }

    /// Where node `s` (from 0, the tip's) hangs: the fraction of the
    /// falls' length below the tip, (s + ½)/N.
    #[inline]
    pub fn fraction(&self, s: usize) -> f64 {
        (s as f64 + 0.5) / self.nodes as f64
    }

    /// A node's mass at cell length `u` (m): m_n = f·μ·u, kg.
    #[inline]
    pub fn node_mass(&self, u: f64) -> f64 {
        self.falls * self.mass_per_length * u
    }

    /// The water a node of mass `m` displaces, m³ (its steel's volume).
    #[inline]
    pub fn node_volume(m: f64) -> f64 {
        m / crate::description::HoistRope::STEEL_DENSITY
    }
}

/// The unit vector from `upper` to `lower` and their distance with its
/// rate, for a segment with end velocities `v_upper`, `v_lower`.
#[inline]
pub fn segment_geometry(
    upper: &Vector3<f64>,
    lower: &Vector3<f64>,
    v_upper: &Vector3<f64>,
    v_lower: &Vector3<f64>,
) -> (Vector3<f64>, f64, f64) {
    let d = lower - upper;
    let length = d.norm();
    let e = if length > 0.0 { d / length } else { Vector3::new(0.0, 0.0, -1.0) };
    (e, length, e.dot(&(v_lower - v_upper)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cells_share_the_falls_and_the_nodes_their_mass() {
        let c = RopeChain { nodes: 4, falls: 4.0, mass_per_length: 5.0 };
        let (u, r) = c.cell(100.0, -0.5);
        assert_eq!((u, r), (25.0, -0.125));
        // Four nodes carry the four cells' rope, at their centres.
        assert_eq!(c.node_mass(u), 500.0);
        assert_eq!((c.fraction(0), c.fraction(3)), (0.125, 0.875));
        assert!((RopeChain::node_volume(7850.0) - 1.0).abs() < 1e-15);
        let (e, l, rate) = segment_geometry(
            &Vector3::new(0.0, 0.0, 10.0),
            &Vector3::new(3.0, 0.0, 6.0),
            &Vector3::zeros(),
            &Vector3::new(0.0, 0.0, -1.0),
        );
        assert!((l - 5.0).abs() < 1e-15 && (e - Vector3::new(0.6, 0.0, -0.8)).norm() < 1e-15);
        assert!((rate - 0.8).abs() < 1e-15);
    }
}
