//! The trace formulation's A and e against Lagrange's equations applied by
//! finite differences to the kinetic and potential energy alone.

use crate::kinematics::Motion4;
use crate::model::drives::DriveState;
use crate::model::trace::{self, TreeCache};
use crate::model::CraneModel;
use crate::test_support::example;

/// Kinetic and potential energy as functions of (q, q̇, t).
type Energies<'a> = dyn FnMut(&[f64], &[f64], f64) -> (f64, f64) + 'a;

/// The trace formulation's A and e against Lagrange's equations applied by
/// finite differences to the kinetic and potential energy alone, on a
/// moving, rolling base with a slewing king frame.
#[test]
fn trace_formulation_matches_lagrange_by_finite_differences() {
    let mut sc = example("lc3.toml");
    sc.case.shock_absorber = true;
    let model = CraneModel::new(&sc).unwrap();
    let tree = model.tree().clone();
    let n = tree.coordinate_count();
    let g = sc.crane.gravity;
    let base = sc.case.base.clone();
    let slew =
        |t: f64| DriveState { position: 0.3 + 0.2 * t + 0.5 * 0.7 * t * t, speed: 0.2 + 0.7 * t, acceleration: 0.7 };
    let mut cache = TreeCache::new(&tree);
    let mut eval = |q: &[f64], qd: &[f64], t: f64| -> (f64, f64) {
        let b: Motion4 = base.motion(t);
        trace::forward_kinematics(&tree, &b, q, qd, &[slew(t)], &mut cache);
        (trace::kinetic_energy(&tree, &cache), trace::potential_energy(&tree, &cache, g))
    };
    let q = vec![0.9, 0.1];
    let qd = vec![0.3, -0.4];
    let t = 2.3;
    // The formulation under test.
    let b = base.motion(t);
    let mut cache2 = TreeCache::new(&tree);
    trace::forward_kinematics(&tree, &b, &q, &qd, &[slew(t)], &mut cache2);
    let mut a = nalgebra::DMatrix::zeros(n, n);
    let mut e = vec![0.0; n];
    trace::mass_matrix_and_bias(&tree, &cache2, g, &mut a, &mut e);
    // ∂E/∂q̇ₖ by central differences (E is quadratic in q̇).
    let dedqd = |eval: &mut Energies<'_>, q: &[f64], qd: &[f64], t: f64, k: usize| {
        let h = 1e-3;
        let (mut p, mut m) = (qd.to_vec(), qd.to_vec());
        p[k] += h;
        m[k] -= h;
        (eval(q, &p, t).0 - eval(q, &m, t).0) / (2.0 * h)
    };
    for k in 0..n {
        // A: ∂²E/∂q̇ₖ∂q̇ₗ.
        for l in 0..n {
            let h = 1e-3;
            let (mut p, mut m) = (qd.clone(), qd.clone());
            p[l] += h;
            m[l] -= h;
            let fd = (dedqd(&mut eval, &q, &p, t, k) - dedqd(&mut eval, &q, &m, t, k)) / (2.0 * h);
            assert!(
                (fd - a[(k, l)]).abs() < 1e-6 * a[(k, k)].abs().max(a[(l, l)].abs()),
                "A[{k},{l}]: {fd} vs {}",
                a[(k, l)]
            );
        }
        // e: d/dt ∂E/∂q̇ₖ along q + q̇ s (q̈ = 0) minus ∂E/∂qₖ, plus ∂V/∂qₖ.
        let s = 1e-4;
        let qs = |s: f64| q.iter().zip(&qd).map(|(a, b)| a + b * s).collect::<Vec<_>>();
        let ddt = (dedqd(&mut eval, &qs(s), &qd, t + s, k) - dedqd(&mut eval, &qs(-s), &qd, t - s, k)) / (2.0 * s);
        let (mut qp, mut qm) = (q.clone(), q.clone());
        qp[k] += s;
        qm[k] -= s;
        let (ep, vp) = eval(&qp, &qd, t);
        let (em, vm) = eval(&qm, &qd, t);
        let fd = ddt - (ep - em) / (2.0 * s) + (vp - vm) / (2.0 * s);
        let scale = e[k].abs().max(1e3);
        assert!((fd - e[k]).abs() < 1e-5 * scale, "e[{k}]: finite differences {fd}, trace {}", e[k]);
    }
}
