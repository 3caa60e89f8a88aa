//! Natural frequencies and mode shapes of a linearised system
//! M δq̈ + C δq̇ + K δq = 0 ([`natural_modes`]), and of a scenario's crane
//! about its static equilibrium with the load hanging ([`ModalAnalysis`]).
//!
//! The undamped problem K φ = ω² M φ is solved as a symmetric one: with the
//! Cholesky factor M = L Lᵀ, S = L⁻¹ K L⁻ᵀ has eigenvalues ω² and
//! eigenvectors v = Lᵀ φ (nalgebra's symmetric eigensolver). Each mode's
//! damping ratio is the modal one, ζ = φᵀ C φ / (2 ω φᵀ M φ): exact for
//! damping proportional to M and K (the structural damping b = τ c is
//! proportional to the springs), an approximation otherwise.

use nalgebra::{DMatrix, DVector, Vector3};

use crate::description::{LoadStart, RigidMotion, Scenario};
use crate::model::{CraneModel, ModelError};

/// One natural mode.
#[derive(Debug, Clone, PartialEq)]
pub struct Mode {
    /// Circular frequency ω, rad/s.
    pub omega: f64,
    /// Frequency ω/2π, Hz.
    pub frequency_hz: f64,
    /// Modal damping ratio ζ.
    pub damping_ratio: f64,
    /// Mode shape φ, mass-normalised (φᵀ M φ = 1).
    pub shape: DVector<f64>,
}

/// Why the modes cannot be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModesError {
    /// The mass matrix is not positive definite.
    #[error("the mass matrix is not positive definite")]
    MassNotPositive,
    /// The stiffness has a negative eigenvalue: the state is not a stable equilibrium.
    #[error(
        "mode {index} has negative stiffness (ω² = {omega_squared:.3e} 1/s²): the state is not a stable equilibrium"
    )]
    Unstable {
        /// Index of the mode, from 0, by ascending ω².
        index: usize,
        /// Its eigenvalue ω², 1/s².
        omega_squared: f64,
    },
}

/// The modes of (M, C, K), by ascending frequency. K is symmetrised
/// (½(K + Kᵀ)) first: at an equilibrium of a conservative system it is
/// symmetric, and a finite-difference K is so only to rounding.
pub fn natural_modes(m: &DMatrix<f64>, c: &DMatrix<f64>, k: &DMatrix<f64>) -> Result<Vec<Mode>, ModesError> {
    let n = m.nrows();
    let chol = m.clone().cholesky().ok_or(ModesError::MassNotPositive)?;
    let l = chol.l();
    let ks = (k + k.transpose()) * 0.5;
    // S = L⁻¹ K L⁻ᵀ.
    let linv_k = l.solve_lower_triangular(&ks).ok_or(ModesError::MassNotPositive)?;
    let s = l.solve_lower_triangular(&linv_k.transpose()).ok_or(ModesError::MassNotPositive)?;
    let s = (&s + s.transpose()) * 0.5;
    let eig = s.symmetric_eigen();
    let scale = eig.eigenvalues.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
    let mut modes = Vec::with_capacity(n);
    for (index, &i) in order.iter().enumerate() {
        let w2 = eig.eigenvalues[i];
        if w2 < -1e-9 * scale {
            return Err(ModesError::Unstable { index, omega_squared: w2 });
        }
        let omega = w2.max(0.0).sqrt();
        let v = eig.eigenvectors.column(i).into_owned();
        let phi = l.transpose().solve_upper_triangular(&v).ok_or(ModesError::MassNotPositive)?;
        let mass = (phi.transpose() * m * &phi)[(0, 0)];
        let damp = (phi.transpose() * c * &phi)[(0, 0)];
        let damping_ratio = if omega > 0.0 { damp / (2.0 * omega * mass) } else { f64::INFINITY };
        modes.push(Mode { omega, frequency_hz: omega / (2.0 * std::f64::consts::PI), damping_ratio, shape: phi });
    }
    Ok(modes)
}

/// Why the modes of a scenario cannot be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModalError {
    /// The model cannot be built or has no static equilibrium.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The eigenvalue problem fails.
    #[error(transparent)]
    Modes(#[from] ModesError),
    /// The hook distance below the boom tip is not a positive length.
    #[error("the hook distance below the boom tip must be a positive number of metres, got {0}")]
    BelowTip(f64),
}

/// The natural modes of a scenario's crane, linearised about its static
/// equilibrium with the load hanging still below the boom tip, base and
/// vessel at rest (what `offcrane modes` computes and the GUI animates).
#[derive(Debug, Clone)]
pub struct ModalAnalysis {
    /// The hanging case analysed: the scenario with the load in the air
    /// `below_tip` below the boom tip and the base at rest.
    pub scenario: Scenario,
    /// Hook distance below the boom tip, m.
    pub below_tip: f64,
    /// The model of the hanging case.
    pub model: CraneModel,
    /// The static equilibrium y = [q, q̇] (q̇ = 0).
    pub y: Vec<f64>,
    /// Indices in q of the linearisation's coordinates (the rows of each
    /// mode shape).
    pub coordinates: Vec<usize>,
    /// The modes, by ascending frequency.
    pub modes: Vec<Mode>,
}

impl ModalAnalysis {
    /// The modes of `scenario` with the hook `below_tip` m below the boom
    /// tip, or, if `None`, at the height where the load just lifts off the
    /// deck (the hook distance below the tip of the case's load resting on
    /// the deck with its rope just taut).
    pub fn at_equilibrium(scenario: &Scenario, below_tip: Option<f64>) -> Result<Self, ModalError> {
        if let Some(b) = below_tip.filter(|b| !(b.is_finite() && *b > 0.0)) {
            return Err(ModalError::BelowTip(b));
        }
        let below_tip = match below_tip {
            Some(b) => b,
            None => {
                let mut probe = scenario.clone();
                probe.case.load.start = LoadStart::OnDeck { slack: 0.0 };
                // The geometry alone: a lumped rope needs a hanging load.
                probe.case.rope_nodes = 0;
                let mut m = CraneModel::new(&probe)?;
                let y = m.initial_state()?.y;
                let e = *m.observe(0.0, &y);
                e.tip.z - e.load_position.z
            }
        };
        let mut sc = scenario.clone();
        sc.case.load.start = LoadStart::InAir { below_tip, offset: Vector3::zeros() };
        sc.case.base = RigidMotion::at_rest(sc.case.base.rest_position);
        let mut model = CraneModel::new(&sc)?;
        let y = model.initial_state()?.y;
        let lin = model.linearize(&y);
        let modes = natural_modes(&lin.m, &lin.c, &lin.k)?;
        Ok(ModalAnalysis { scenario: sc, below_tip, model, y, coordinates: lin.coordinates, modes })
    }

    /// The equilibrium state displaced by `amplitude` times the shape of
    /// mode `mode` (from 0): y + amplitude·φ in the coordinates of φ
    /// (rates zero). The shapes are mass-normalised, so `amplitude` is in
    /// √kg·m; see [`ModalAnalysis::amplitude_for`].
    pub fn displaced(&self, mode: usize, amplitude: f64) -> Vec<f64> {
        let mut y = self.y.clone();
        for (slot, &c) in self.coordinates.iter().enumerate() {
            y[c] += amplitude * self.modes[mode].shape[slot];
        }
        y
    }

    /// The amplitude of mode `mode` at which the crane's drawing moves by
    /// at most `fraction` of the crane's size (the largest distance of a
    /// drawn point from {0}'s origin) — a visible mode shape (0 for a mode
    /// that moves no drawn point). Found from a small trial displacement,
    /// the drawing being linear in it.
    pub fn amplitude_for(&mut self, mode: usize, fraction: f64) -> f64 {
        let rest = self.model.skeleton(0.0, &self.y);
        let size = rest.iter().map(|p| p.norm()).fold(0.0, f64::max);
        let trial = 1e-6;
        let y = self.displaced(mode, trial);
        let moved = self.model.skeleton(0.0, &y);
        let d = moved.iter().zip(&rest).map(|(p, q)| (p - q).norm()).fold(0.0, f64::max);
        if d > 0.0 {
            fraction * size * trial / d
        } else {
            0.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_masses_three_springs() {
        // m = 1, k = 1 each: ω² = 1 and 3; C = 0.1 K gives ζ = 0.05 ω.
        let m = DMatrix::identity(2, 2);
        let k = DMatrix::from_row_slice(2, 2, &[2.0, -1.0, -1.0, 2.0]);
        let c = &k * 0.1;
        let modes = natural_modes(&m, &c, &k).unwrap();
        assert!((modes[0].omega - 1.0).abs() < 1e-12 && (modes[1].omega - 3f64.sqrt()).abs() < 1e-12);
        for md in &modes {
            assert!((md.damping_ratio - 0.05 * md.omega).abs() < 1e-12);
            // K φ = ω² M φ.
            let r = &k * &md.shape - &m * &md.shape * md.omega.powi(2);
            assert!(r.norm() < 1e-12);
        }
    }

    #[test]
    fn negative_stiffness_is_reported() {
        let m = DMatrix::identity(1, 1);
        let k = DMatrix::from_element(1, 1, -1.0);
        assert!(matches!(natural_modes(&m, &k, &k), Err(ModesError::Unstable { .. })));
    }
}
