//! The recursive formulation's mass matrix (CRBA) and bias (RNEA) against
//! the paper's trace formulation, on the flexible crane at random states.

use crate::description::Discretization;
use crate::model::CraneModel;
use crate::test_support::{example, Lcg};

#[test]
fn composite_rigid_body_and_newton_euler_match_the_trace_formulation() {
    // A from CRBA against Σ tr(Tₖ H Tₗᵀ), and e from RNEA (q̈ = 0) against
    // Σ tr(Tₖ H (T̈₀ + G)ᵀ), on the flexible crane with a moving base and a
    // slew input, at random states.
    use crate::model::drives::DriveState;
    use crate::model::recursive::{self, RecursiveCache};
    use crate::model::trace::{self, TreeCache};
    let mut sc = example("lc3.toml");
    sc.case.structure = Discretization { pedestal: 4, a_frame: 3, boom: 7 };
    let model = CraneModel::new(&sc).unwrap();
    let tree = model.tree().clone();
    let n = tree.coordinate_count();
    let g = sc.crane.gravity;
    let mut tc = TreeCache::new(&tree);
    let mut rc = RecursiveCache::new(&tree);
    let mut rng = Lcg(7);
    for _ in 0..10 {
        let q: Vec<f64> = (0..n).map(|_| 0.05 * rng.next()).collect();
        let qd: Vec<f64> = (0..n).map(|_| rng.next()).collect();
        let t = 3.0 + rng.next();
        let base = sc.case.base.motion(t);
        let slew = [DriveState { position: rng.next(), speed: 0.3 * rng.next(), acceleration: rng.next() }];
        trace::forward_kinematics(&tree, &base, &q, &qd, &slew, &mut tc);
        let mut a_trace = nalgebra::DMatrix::zeros(n, n);
        let mut e_trace = vec![0.0; n];
        trace::mass_matrix_and_bias(&tree, &tc, g, &mut a_trace, &mut e_trace);
        recursive::forward(&tree, &base, g, &q, &qd, &slew, &mut rc);
        let mut a_rec = nalgebra::DMatrix::zeros(n, n);
        let mut e_rec = vec![0.0; n];
        recursive::mass_matrix(&tree, &mut rc, &mut a_rec);
        recursive::inverse_dynamics(&tree, &mut rc, None, &mut e_rec);
        let a_scale = a_trace.abs().max();
        assert!((&a_rec - &a_trace).abs().max() < 1e-10 * a_scale, "A differs by {}", (&a_rec - &a_trace).abs().max());
        let e_scale = e_trace.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for k in 0..n {
            assert!((e_rec[k] - e_trace[k]).abs() < 1e-10 * e_scale, "e[{k}]: {} vs {}", e_rec[k], e_trace[k]);
        }
    }
}
