//! The lumped hoist rope (`hoist.rope_nodes`, `model::rope_chain`) against
//! closed forms: its weight on a hanging load, its first axial frequency
//! against the continuous rope's at O(1/N²), and energy with damping off.

use nalgebra::Vector3;
use offcrane::description::{HoistDrive, LoadStart, Scenario, SpeedProfile};
use offcrane::integrators::{integrate, Dopri5, Settings};
use offcrane::model::CraneModel;
use offcrane::modes::ModalAnalysis;

use crate::physics::{example, undamped, Energies};

/// The reference crane, stiffened (shock absorber locked, luffing rope
/// ×10⁴), the load `mass` hanging `below` m under the tip on a rope of
/// `mu` kg/m per fall in `nodes` nodes, drives still.
fn hanging(mass: f64, below: f64, mu: f64, nodes: usize) -> Scenario {
    let mut sc = example("lc1.toml");
    sc.case.load.mass = mass;
    sc.case.load.start = LoadStart::InAir { below_tip: below, offset: Vector3::zeros() };
    sc.case.hoist = HoistDrive::Kinematic(SpeedProfile::STILL);
    sc.case.shock_absorber = false;
    sc.crane.luffing_rope.ea *= 1e4;
    sc.crane.hoist_rope.mass_per_length = mu;
    sc.case.rope_nodes = nodes;
    sc
}

/// At rest, the falls above the first node carry the load and the nodes'
/// rope: f·S = (M + N·m_n)·g, m_n = f·μ·ℓ/N (all of the falls' rope); the
/// hook load is M·g; nothing accelerates.
#[test]
fn the_lumped_rope_hangs_by_its_weight() {
    let (mass, below, mu, nodes) = (18_000.0, 60.0, 5.0, 4);
    let sc = hanging(mass, below, mu, nodes);
    let mut model = CraneModel::new(&sc).unwrap();
    let init = model.initial_state().unwrap();
    let e = *model.observe(0.0, &init.y);
    let g = sc.crane.gravity;
    let f = f64::from(sc.crane.hoist_rope.falls);
    let state = model.run_state();
    let falls = (state.hoist_unstretched0 - state.hoist_top0) / f;
    assert!((falls - below).abs() < 1e-9, "{falls}");
    let m_n = f * mu * falls / nodes as f64;
    let top = (mass + nodes as f64 * m_n) * g;
    assert!((f * e.hoist.tension - top).abs() < 1e-6 * top, "{} vs {top}", f * e.hoist.tension);
    let hook = mass * g;
    assert!((e.rope_force_on_load.norm() - hook).abs() < 1e-6 * hook, "{}", e.rope_force_on_load.norm());
    let mut dy = vec![0.0; init.y.len()];
    offcrane::integrators::OdeSystem::rhs(&mut model, 0.0, &init.y, &mut dy);
    assert!(dy.iter().all(|v| v.abs() < 1e-6), "{:?}", dy.iter().map(|v| v.abs()).fold(0.0, f64::max));
}

/// The continuous rope's first axial frequency: a bundle of f falls (EA_b
/// = f·EA, μ_b = f·μ, c = √(EA/μ)) of length L, held at the tip by the
/// rope above the falls (stiffness k_t = f²EA/U_top) and carrying the mass
/// M at the hook. With u(x) = cos κx + B sin κx, κ = ω/c: EA_b·u′(0) =
/// k_t·u(0) gives B = k_t/(EA_b·κ), and EA_b·u′(L) = M·ω²·u(L) at the
/// hook; the lowest root by bisection.
fn continuous_frequency(ea: f64, mu: f64, falls: f64, length: f64, top: f64, mass: f64) -> f64 {
    let (ea_b, c) = (falls * ea, (ea / mu).sqrt());
    let k_t = falls * falls * ea / top;
    let residual = |omega: f64| {
        let kappa = omega / c;
        let b = k_t / (ea_b * kappa);
        let (s, co) = (kappa * length).sin_cos();
        ea_b * kappa * (-s + b * co) - mass * omega * omega * (co + b * s)
    };
    // Below the first root the residual is positive (the quasi-static
    // spring beats the inertia); step up to its first sign change.
    let (mut lo, mut hi) = (1e-3, 1e-3);
    while residual(hi) > 0.0 {
        lo = hi;
        hi *= 1.01;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if residual(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The lowest frequency of the chain alone, rad/s: N nodes of m_n = f·μ·u
/// at the centres of cells u = L/N and the hook's M, on springs of
/// f·EA/u between nodes, f·EA/(u/2) to the hook and f²·EA/(U_top + f·u/2)
/// above the first node (the rope above the falls and half a cell in
/// series): the discrete problem the model's bounce mode should solve, by
/// a symmetric eigensolver.
fn chain_frequency(ea: f64, mu: f64, falls: f64, length: f64, top: f64, mass: f64, nodes: usize) -> f64 {
    let u = length / nodes as f64;
    let m_n = falls * mu * u;
    let n = nodes + 1;
    // Springs (between coordinate i and i + 1; coordinate n − 1 the hook):
    // half a cell above the first node (with the rope above the falls),
    // whole cells between nodes, half a cell down to the hook.
    let mut stiffness = nalgebra::DMatrix::<f64>::zeros(n, n);
    stiffness[(0, 0)] += falls * falls * ea / (top + falls * 0.5 * u);
    for i in 0..nodes {
        let k = falls * ea / if i + 1 == nodes { 0.5 * u } else { u };
        stiffness[(i, i)] += k;
        stiffness[(i + 1, i + 1)] += k;
        stiffness[(i, i + 1)] -= k;
        stiffness[(i + 1, i)] -= k;
    }
    let masses: Vec<f64> = (0..n).map(|i| if i < nodes { m_n } else { mass }).collect();
    let scaled = nalgebra::DMatrix::from_fn(n, n, |i, j| stiffness[(i, j)] / (masses[i] * masses[j]).sqrt());
    scaled.symmetric_eigen().eigenvalues.iter().copied().fold(f64::INFINITY, f64::min).sqrt()
}

/// The lumped rope's bounce: the model's mode nearest the chain's own
/// lowest frequency is that frequency (to the stiffened crane's give), and
/// the chain's converges to the continuous rope's at second order in the
/// segment length: halving it quarters the error. A heavy rope (20 t of it
/// under a 2 t load, β·tan β = 10) makes the rope's share large.
#[test]
fn the_lumped_ropes_axial_frequency_converges_to_the_continuous_ropes() {
    let (mass, below, mu) = (2_000.0, 100.0, 50.0);
    let mut errors = Vec::new();
    for nodes in [4, 8, 16] {
        let mut sc = hanging(mass, below, mu, nodes);
        undamped(&mut sc);
        let modal = ModalAnalysis::at_equilibrium(&sc, Some(below)).unwrap();
        let top = modal.model.run_state().hoist_top0;
        let (ea, f) = (sc.crane.hoist_rope.ea, f64::from(sc.crane.hoist_rope.falls));
        let exact = continuous_frequency(ea, mu, f, below, top, mass);
        let chain = chain_frequency(ea, mu, f, below, top, mass, nodes);
        let nearest =
            modal.modes.iter().map(|m| m.omega).min_by(|a, b| (a - chain).abs().total_cmp(&(b - chain).abs())).unwrap();
        assert!((nearest - chain).abs() < 1e-3 * chain, "N = {nodes}: the model's {nearest} vs the chain's {chain}");
        errors.push((chain - exact).abs() / exact);
    }
    // Cells of 1/4, 1/8, 1/16 of the falls.
    assert!(errors[0] > 1e-4, "{errors:?}");
    for w in errors.windows(2) {
        let ratio = w[0] / w[1];
        assert!((3.5..4.5).contains(&ratio), "{errors:?}: ratio {ratio}");
    }
}

/// With damping off, a fixed base and no water, the load and the lumped
/// rope swinging and bouncing keep their energy: the drift is the
/// integrator's (it shrinks with the tolerance) and below 1e-6 of the
/// energy the offset put in at rtol 1e-10.
#[test]
fn the_lumped_rope_keeps_its_energy() {
    let offset = Vector3::new(0.5, 0.3, -0.02);
    let drift = |rtol: f64| {
        let mut sc = hanging(18_000.0, 40.0, 5.0, 4);
        undamped(&mut sc);
        sc.case.load.start = LoadStart::InAir { below_tip: 40.0, offset };
        let mut model = CraneModel::new(&sc).unwrap();
        let init = model.initial_state().unwrap();
        let mut eq = init.y.clone();
        let l = model.layout().load;
        for j in 0..3 {
            eq[l + j] -= offset[j];
        }
        let e_eq = model.clone().energy(0.0, &eq).total();
        let e0 = model.energy(0.0, &init.y).total();
        let mut obs = Energies(vec![]);
        integrate(&mut model, &mut Dopri5::new(rtol, rtol * 1e-2), &init.y, &Settings::new(0.0, 4.0, 0.01), &mut obs)
            .unwrap();
        (obs.0.iter().map(|e| (e - e0).abs()).fold(0.0, f64::max), e0 - e_eq)
    };
    let (loose, injected) = drift(1e-7);
    let (tight, _) = drift(1e-10);
    assert!(injected > 1e3, "{injected}");
    assert!(tight < 1e-6 * injected, "drift {tight:.3e} J of {injected:.3e} J");
    assert!(tight < 0.05 * loose, "drift {tight:.3e} J at 1e-10, {loose:.3e} J at 1e-7");
}
