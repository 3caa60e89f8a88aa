//! Benchmarks: one right-hand-side evaluation, and whole runs of LC-2.
//! Run with `cargo bench -p offcrane --bench dynamics`; figures in
//! BENCHMARKS.md.

use std::hint::black_box;
use std::path::Path;

use criterion::{criterion_group, criterion_main, Criterion};
use offcrane::description::{Discretization, Formulation, IntegratorChoice, Scenario};
use offcrane::drives::DriveState;
use offcrane::integrators::OdeSystem;
use offcrane::kinematics::Motion4;
use offcrane::model::CraneModel;
use offcrane::recursive::{self, RecursiveCache};
use offcrane::scenario::load_scenario;
use offcrane::simulate;

fn lc2(shock_absorber: bool) -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/lc2.toml");
    let mut sc = load_scenario(&path).expect("examples/lc2.toml").scenario;
    sc.case.shock_absorber = shock_absorber;
    sc
}

fn rhs(c: &mut Criterion) {
    for sa in [true, false] {
        let sc = lc2(sa);
        let mut model = CraneModel::new(&sc).unwrap();
        let y = model.initial_state().unwrap().y;
        let mut dy = vec![0.0; y.len()];
        let name = if sa { "rhs/lc2-rigid-sa" } else { "rhs/lc2-rigid-no-sa" };
        c.bench_function(name, |b| b.iter(|| model.rhs(black_box(1.0), black_box(&y), &mut dy)));
    }
}

/// One evaluation of the flexible crane (n₁ = 4, n₃ = 3, n₄ as given) by
/// both formulations, at the initial equilibrium of LC-2.
fn rhs_flexible(c: &mut Criterion) {
    let mut g = c.benchmark_group("rhs-flexible");
    for n4 in [7, 14, 28, 56] {
        let mut sc = lc2(true);
        sc.case.structure = Discretization { pedestal: 4, a_frame: 3, boom: n4 };
        let mut model = CraneModel::new(&sc).unwrap();
        let y = model.initial_state().unwrap().y;
        let mut dy = vec![0.0; y.len()];
        for f in [Formulation::Recursive, Formulation::Trace] {
            if f == Formulation::Trace && n4 > 28 {
                continue; // minutes per sample set; the trend is clear by 28
            }
            model.set_formulation(f);
            let name = format!("{}/n4={n4}", if f == Formulation::Recursive { "recursive" } else { "trace" });
            g.bench_function(name, |b| b.iter(|| model.rhs(black_box(1.0), black_box(&y), &mut dy)));
        }
    }
    g.finish();
}

/// The recursive right-hand side's two parts on the flexible crane
/// (n₁ = 4, n₃ = 3, n₄ = 7) at random-ish joint rates: the forward
/// kinematics pass and the articulated-body algorithm.
fn recursive_parts(c: &mut Criterion) {
    let mut sc = lc2(true);
    sc.case.structure = Discretization { pedestal: 4, a_frame: 3, boom: 7 };
    let model = CraneModel::new(&sc).unwrap();
    let tree = model.tree();
    let n = tree.coordinate_count();
    let q: Vec<f64> = (0..n).map(|k| 1e-3 * ((k * 7 % 11) as f64 - 5.0)).collect();
    let qd: Vec<f64> = (0..n).map(|k| 1e-2 * ((k * 5 % 13) as f64 - 6.0)).collect();
    let tau: Vec<f64> = (0..n).map(|k| 1e3 * ((k * 3 % 7) as f64 - 3.0)).collect();
    let inputs = [DriveState { position: 0.3, speed: 0.05, acceleration: 0.01 }];
    let base = Motion4::identity();
    let mut cache = RecursiveCache::new(tree);
    let mut qdd = vec![0.0; n];
    let mut whole = CraneModel::new(&sc).unwrap();
    let y = whole.initial_state().unwrap().y;
    let mut g = c.benchmark_group("rhs-parts/n4=7");
    // The model's evaluation without the accelerations: forward pass,
    // ropes, springs, shock absorber, load and deck.
    g.bench_function("evaluate", |b| {
        b.iter(|| {
            whole.observe(black_box(1.0), black_box(&y));
        })
    });
    g.bench_function("forward", |b| {
        b.iter(|| recursive::forward(tree, &base, 9.81, black_box(&q), black_box(&qd), &inputs, &mut cache))
    });
    recursive::forward(tree, &base, 9.81, &q, &qd, &inputs, &mut cache);
    g.bench_function("articulated-body", |b| {
        b.iter(|| recursive::articulated_body(tree, &mut cache, black_box(&tau), &mut qdd))
    });
    g.finish();
}

fn runs(c: &mut Criterion) {
    let mut g = c.benchmark_group("lc2-12s");
    g.sample_size(20);
    for sa in [true, false] {
        let sc = lc2(sa);
        let tag = if sa { "sa" } else { "no-sa" };
        g.bench_function(format!("adaptive-default/{tag}"), |b| {
            b.iter(|| simulate::run(black_box(&sc), &mut |_| {}).unwrap())
        });
    }
    let mut sc = lc2(true);
    sc.case.run.integrator = IntegratorChoice::Rk4 { step: 1e-4 };
    g.sample_size(10);
    g.bench_function("rk4-1e-4/sa", |b| b.iter(|| simulate::run(black_box(&sc), &mut |_| {}).unwrap()));
    // The flexible crane (n₁ = 4, n₃ = 3, n₄ = 7) as shipped: Rosenbrock-W at rtol 1e-4.
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/lc2-flexible.toml");
    let flexible = load_scenario(&path).expect("examples/lc2-flexible.toml").scenario;
    g.bench_function("flexible-stiff-1e-4/sa", |b| {
        b.iter(|| simulate::run(black_box(&flexible), &mut |_| {}).unwrap())
    });
    g.finish();
}

criterion_group!(benches, rhs, rhs_flexible, recursive_parts, runs);
criterion_main!(benches);
