//! The modified rigid finite element method on a cantilever: tip
//! deflection, torsion and the first bending frequency against the beam's
//! closed forms, converging at second order (here, beside the kernels they
//! call, which are crate-private).

use crate::kinematics::{Axis, Motion4};
use crate::model::bodies::{JointKind, Tree, Variable};
use crate::model::mrfem::{self, Member, MemberSpec, Section};
use crate::model::recursive::{self, RecursiveCache};
use crate::model::trace::{self, TreeCache};
use crate::modes::natural_modes;
use nalgebra::{DMatrix, Matrix3, Vector3};

const L: f64 = 10.0;
const EI: f64 = 2.0e8;
const GJ: f64 = 1.5e8;
const MASS: f64 = 800.0;

fn build(n: usize, rigidity: [Option<f64>; 3]) -> (Tree, Member) {
    let mut tree = Tree::new();
    let mut next = 0;
    let member = mrfem::build(
        &mut tree,
        &MemberSpec {
            name: "beam".into(),
            parent: None,
            placement: nalgebra::Matrix4::identity(),
            root: (JointKind::Fixed, Variable::None),
            axis: Axis::X,
            length: L,
            mass: MASS,
            section: Section::Gyration(0.0),
            elements: n,
            rigidity,
            damping_time: 0.0,
        },
        &mut next,
    )
    .unwrap();
    (tree, member)
}

fn tip_jacobians(tree: &Tree, member: &Member) -> (Vec<Vector3<f64>>, Vec<Vector3<f64>>) {
    let n = tree.coordinate_count();
    let mut cache = TreeCache::new(tree);
    trace::forward_kinematics(tree, &Motion4::identity(), &vec![0.0; n], &vec![0.0; n], &[], &mut cache);
    let (b, local) = member.locate(&Vector3::new(L, 0.0, 0.0));
    let linear = (0..n).map(|k| cache.point_jacobian(b, &local, k)).collect();
    // Angular: ω̃ₖ = (∂R/∂qₖ) Rᵀ.
    let r: Matrix3<f64> = cache.frames[b].pose.fixed_view::<3, 3>(0, 0).into_owned();
    let angular = (0..n)
        .map(|k| {
            let d: Matrix3<f64> = cache.jacobian(b, k).fixed_view::<3, 3>(0, 0).into_owned();
            let w = d * r.transpose();
            Vector3::new(w[(2, 1)], w[(0, 2)], w[(1, 0)])
        })
        .collect();
    (linear, angular)
}

fn stiffness(member: &Member, n: usize) -> Vec<f64> {
    let mut c = vec![0.0; n];
    for s in &member.springs {
        c[s.coordinate] = s.stiffness;
    }
    c
}

/// log₂ of successive error ratios for n doubling.
fn rates(errors: &[f64]) -> Vec<f64> {
    errors.windows(2).map(|w| (w[0] / w[1]).log2()).collect()
}

#[test]
fn tip_deflection_converges_to_p_l3_over_3_ei_at_second_order() {
    let p = 1.0e4;
    let exact = p * L.powi(3) / (3.0 * EI);
    let mut errors = vec![];
    for n in [2, 4, 8, 16, 32] {
        let (tree, member) = build(n, [Some(GJ), Some(EI), Some(EI)]);
        let nq = tree.coordinate_count();
        let (lin, _) = tip_jacobians(&tree, &member);
        let c = stiffness(&member, nq);
        // Linear statics: qₖ = Qₖ/cₖ with Qₖ = Jₖ·F, deflection J·q.
        let f = Vector3::new(0.0, 0.0, -p);
        let delta: f64 = (0..nq).map(|k| lin[k].dot(&f) / c[k] * lin[k]).sum::<Vector3<f64>>().z;
        let error = (-delta - exact) / exact;
        // Derived for sdes at mid-segment: Σ (j − ½)² = n³/3 − n/12.
        assert!((error + 1.0 / (4.0 * (n * n) as f64)).abs() < 1e-12, "n = {n}: {error}");
        errors.push(error.abs());
    }
    for r in rates(&errors) {
        assert!((r - 2.0).abs() < 0.05, "rate {r}, errors {errors:?}");
    }
}

#[test]
fn torsion_under_a_tip_moment_is_t_l_over_gj_for_every_n() {
    // Uniform torque, springs in series along the axis: exact for any
    // n, so there is no rate to measure; the error is round-off.
    let t = 5.0e3;
    for n in [1, 2, 3, 7, 16] {
        let (tree, member) = build(n, [Some(GJ), Some(EI), Some(EI)]);
        let nq = tree.coordinate_count();
        let (_, ang) = tip_jacobians(&tree, &member);
        let c = stiffness(&member, nq);
        let m = Vector3::new(t, 0.0, 0.0);
        let twist: f64 = (0..nq).map(|k| ang[k].dot(&m) / c[k] * ang[k].x).sum();
        assert!((twist - t * L / GJ).abs() < 1e-12 * t * L / GJ, "n = {n}: {twist}");
    }
}

#[test]
fn first_bending_frequency_converges_to_euler_bernoulli_at_second_order() {
    let mu = MASS / L;
    let exact = 1.875_104_068_711_961f64.powi(2) * (EI / (mu * L.powi(4))).sqrt() / (2.0 * std::f64::consts::PI);
    let mut errors = vec![];
    for n in [4, 8, 16, 32] {
        // Bending in one plane; no rotary inertia (r_g = 0): the
        // Euler–Bernoulli beam.
        let (tree, member) = build(n, [None, Some(EI), None]);
        let nq = tree.coordinate_count();
        let mut rc = RecursiveCache::new(&tree);
        recursive::forward(&tree, &Motion4::identity(), 0.0, &vec![0.0; nq], &vec![0.0; nq], &[], &mut rc);
        let mut m = DMatrix::zeros(nq, nq);
        recursive::mass_matrix(&tree, &mut rc, &mut m);
        let k = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(stiffness(&member, nq)));
        let modes = natural_modes(&m, &DMatrix::zeros(nq, nq), &k).unwrap();
        let f1 = modes[0].frequency_hz;
        errors.push(((f1 - exact) / exact).abs());
    }
    let r = rates(&errors);
    for rate in &r[1..] {
        assert!((rate - 2.0).abs() < 0.1, "rates {r:?}, errors {errors:?}");
    }
    assert!(errors[3] < 1e-3, "{errors:?}");
}
