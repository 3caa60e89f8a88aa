//! Benchmarks: one right-hand-side evaluation, and whole runs of LC-2.
//! Run with `cargo bench -p offcrane --bench dynamics`; figures in
//! BENCHMARKS.md.

use std::hint::black_box;
use std::path::Path;

use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::Vector3;
use offcrane::description::{Discretization, Formulation, IntegratorChoice, Scenario};
use offcrane::description::{Harmonic, RigidMotion};
use offcrane::excitation::{FrameMotion, Rao, Wave, WaveMotion};
use offcrane::integrators::OdeSystem;
use offcrane::model::CraneModel;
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
        let mut first = CraneModel::new(&sc).unwrap();
        let y = first.initial_state().unwrap().y;
        let mut dy = vec![0.0; y.len()];
        for f in [Formulation::Recursive, Formulation::Trace] {
            if f == Formulation::Trace && n4 > 28 {
                continue; // minutes per sample set; the trend is clear by 28
            }
            // The same crane in a run of formulation f (the case's choice).
            let mut case = sc.case.clone();
            case.run.formulation = f;
            let mut model = CraneModel::for_case(first.crane().clone(), &case).unwrap();
            model.set_run_state(first.run_state().clone()); // the hoist rope paid out
            let name = format!("{}/n4={n4}", if f == Formulation::Recursive { "recursive" } else { "trace" });
            g.bench_function(name, |b| b.iter(|| model.rhs(black_box(1.0), black_box(&y), &mut dy)));
        }
    }
    g.finish();
}

/// The stiff integrator's W-solve on the flexible crane with n elements in
/// every member (3n + n + 3n + 5 coordinates), at LC-2's initial
/// equilibrium with both ropes taut (the hoist rope paid out): one
/// preparation (`w-prepare/n=…`: the stiff terms, the articulated inertia
/// sweep, Z = A_D⁻¹G) and one solve (`w-solve/n=…`: the two sweeps and the
/// Woodbury correction). Both should grow about linearly with n.
fn w_solve(c: &mut Criterion) {
    let mut g = c.benchmark_group("w-solve");
    for n in [4, 16, 50, 200] {
        let mut sc = lc2(true);
        sc.case.structure = Discretization { pedestal: n, a_frame: n, boom: n };
        let mut model = CraneModel::new(&sc).unwrap();
        let mut y = model.initial_state().unwrap().y;
        // The load 1 m lower: the hoist rope taut as well.
        let load_z = model.layout().load + 2;
        y[load_z] -= 1.0;
        let gh = 0.4 * 1e-3;
        assert_eq!(model.prepare_w(0.0, &y, gh), Some(true));
        let b0: Vec<f64> = (0..y.len()).map(|i| ((i * 7919) % 101) as f64 / 101.0 - 0.5).collect();
        let mut b = b0.clone();
        g.bench_function(format!("w-prepare/n={n}"), |bch| {
            bch.iter(|| model.prepare_w(black_box(0.0), black_box(&y), black_box(gh)))
        });
        g.bench_function(format!("w-solve/n={n}"), |bch| {
            bch.iter(|| {
                b.copy_from_slice(&b0);
                model.solve_w(black_box(&mut b));
            })
        });
    }
    g.finish();
}

/// The model's evaluation without the accelerations on the flexible crane
/// (n₁ = 4, n₃ = 3, n₄ = 7): forward pass, ropes, springs, shock absorber,
/// load and deck. (The kernels themselves, the forward pass and the
/// articulated-body algorithm, are crate-private since issue 8; profile
/// them inside a run with callgrind or perf.)
fn recursive_parts(c: &mut Criterion) {
    let mut sc = lc2(true);
    sc.case.structure = Discretization { pedestal: 4, a_frame: 3, boom: 7 };
    let mut whole = CraneModel::new(&sc).unwrap();
    let y = whole.initial_state().unwrap().y;
    let mut g = c.benchmark_group("rhs-parts/n4=7");
    g.bench_function("evaluate", |b| {
        b.iter(|| {
            whole.observe(black_box(1.0), black_box(&y));
        })
    });
    g.finish();
}

/// LC-2 with its vessel moved by a JONSWAP sea (Hs = 1.5 m, Tp = 6 s, the
/// RP's default γ, waves 30° off the bow, seed 1) of 200 components
/// through the shipped supply vessel's six RAOs (those of
/// examples/lc5-sea.toml): the same 12 s lift, the deck's heave of the
/// size of LC-2's 0.75 m sine.
fn lc2_sea_200() -> Scenario {
    use offcrane::excitation::default_gamma;
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/lc5-sea.toml");
    let lc5 = load_scenario(&path).expect("examples/lc5-sea.toml").scenario;
    let mut sea = lc5.case.sea.expect("LC-5 has a sea state");
    let (hs, tp) = (1.5, 6.0);
    let wp = std::f64::consts::TAU / tp;
    let (lo, hi) = sea.vessel.table.omega_range();
    let st = &mut sea.state;
    (st.hs, st.tp, st.gamma) = (hs, tp, default_gamma(hs, tp));
    (st.omega_min, st.omega_max) = ((0.5 * wp).max(lo), (4.0 * wp).min(hi));
    assert_eq!(st.components, 200);
    let mut sc = lc2(true);
    sc.case.vessel.series = Default::default();
    sc.case.sea = Some(sea);
    sc.validate().expect("a valid case");
    sc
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
    // The same run with the vessel in a 200-component sea.
    let sea = lc2_sea_200();
    g.bench_function("adaptive-default/sea-200", |b| b.iter(|| simulate::run(black_box(&sea), &mut |_| {}).unwrap()));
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

/// 200 wave components between 0.3 and 2.1 rad/s with pseudo-random
/// phases and six pseudo-random RAOs each.
fn sea_200() -> Vec<(Wave, [Rao; 6])> {
    let mut seed = 17u64;
    let mut rnd = move || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    (0..200)
        .map(|k| {
            let omega = 0.3 + 1.8 * (k as f64 + 0.5) / 200.0;
            let wave = Wave { amplitude: 0.05 * (1.0 + rnd()), omega, phase: 3.0 * rnd() };
            let raos = std::array::from_fn(|i| Rao {
                amplitude: if i < 3 { 1.0 + 0.5 * rnd() } else { 0.02 * (1.0 + rnd()) },
                phase: 3.0 * rnd(),
            });
            (wave, raos)
        })
        .collect()
}

/// One evaluation of a frame's motion: 200 wave components through six
/// RAOs each (one sin_cos per component), the same motion as six sums of
/// 200 sines (6·200 sin_cos), and LC-2's vessel heave (one sine).
fn frame_motion(c: &mut Criterion) {
    let mut g = c.benchmark_group("frame_motion");
    let rest = Vector3::new(22.0, 0.0, -20.0);
    let sea = sea_200();
    let waves = FrameMotion::from(WaveMotion::new(rest, Vector3::zeros(), sea.iter().copied()));
    // a|H| cos(ωt + φ + ψ) = a|H| sin(ωt + φ + ψ + π/2), per coordinate.
    let mut naive = RigidMotion::at_rest(rest);
    for (i, s) in naive.series.iter_mut().enumerate() {
        *s = sea
            .iter()
            .map(|(w, r)| Harmonic {
                amplitude: w.amplitude * r[i].amplitude,
                omega: w.omega,
                phase: w.phase + r[i].phase + std::f64::consts::FRAC_PI_2,
            })
            .collect();
    }
    let naive = FrameMotion::from(&naive);
    let lc2 = FrameMotion::from(&lc2(true).case.vessel);
    g.bench_function("waves_200", |b| b.iter(|| waves.motion(black_box(1.3))));
    // Exact at every call; and interpolated along a run's forward march
    // (a new interval every 0.05 s, here every tenth call).
    let FrameMotion::Waves(w) = &waves else { unreachable!() };
    g.bench_function("waves_200_exact", |b| b.iter(|| w.exact_motion(black_box(1.3))));
    let mut t = 0.0;
    g.bench_function("waves_200_marching", |b| {
        b.iter(|| {
            t += 0.005;
            w.motion(black_box(t))
        })
    });
    g.bench_function("naive_200", |b| b.iter(|| naive.motion(black_box(1.3))));
    g.bench_function("lc2_single_sine", |b| b.iter(|| lc2.motion(black_box(1.3))));
    g.finish();
}

criterion_group!(benches, rhs, rhs_flexible, w_solve, recursive_parts, runs, frame_motion);
criterion_main!(benches);
