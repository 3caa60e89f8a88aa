//! Lift attempts over realisations of a sea state: the same numbers
//! whatever the thread count, one attempt equal to the plain run of its
//! seed, and a calm sea without re-hits or slack.

use std::path::Path;

use offcrane::scenario::load_scenario;
use offcrane::simulate::{self, CancelToken};
use offcrane::studies::lifts::{attempts, LiftStatistics, PERCENTILES};

fn lc5() -> offcrane::description::Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/lc5-sea.toml");
    let mut sc = load_scenario(&path).unwrap().scenario;
    sc.case.run.t_end = 12.0;
    sc
}

#[test]
fn attempts_are_the_same_whatever_the_thread_count() {
    let sc = lc5();
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| attempts(&sc, 6, &CancelToken::new(), &|_| {}).unwrap())
    };
    // The solver's wall time is the one figure that may differ.
    let no_wall = |mut o: Vec<offcrane::studies::lifts::Outcome>| {
        for a in o.iter_mut().flatten() {
            a.summary.solver_wall_s = 0.0;
        }
        o
    };
    let (one, two) = (no_wall(run(1)), no_wall(run(2)));
    assert_eq!(one.len(), 6);
    let json = |o: &Vec<offcrane::studies::lifts::Outcome>| {
        serde_json::to_string(&LiftStatistics::of(o, &PERCENTILES, Some(2.5e5))).unwrap()
            + &o.iter().map(|a| serde_json::to_string(a.as_ref().unwrap()).unwrap()).collect::<String>()
    };
    assert_eq!(json(&one), json(&two));
    // In seed order, from the case's seed.
    let seeds: Vec<u64> = one.iter().map(|o| o.as_ref().unwrap().seed).collect();
    assert_eq!(seeds, vec![1, 2, 3, 4, 5, 6]);
    // Each attempt is the plain run of its seed.
    let mut third = sc.clone();
    third.case.sea.as_mut().unwrap().state.seed = 3;
    let mut plain = simulate::run(&third, &mut |_| {}).unwrap().summary;
    plain.solver_wall_s = 0.0;
    assert_eq!(one[2].as_ref().unwrap().summary, plain);
    // Different seeds, different lifts.
    let peaks: Vec<f64> = one.iter().map(|o| o.as_ref().unwrap().summary.hook_load_max_N).collect();
    assert!(peaks.windows(2).all(|w| w[0] != w[1]), "{peaks:?}");
}

#[test]
fn a_calm_sea_lifts_without_re_hit_or_slack() {
    let mut sc = lc5();
    sc.case.sea.as_mut().unwrap().state.hs = 0.01;
    let out = attempts(&sc, 3, &CancelToken::new(), &|_| {}).unwrap();
    let stats = LiftStatistics::of(&out, &PERCENTILES, None);
    assert_eq!((stats.re_hit_probability, stats.slack_after_lift_off_probability), (0.0, 0.0));
    assert_eq!(stats.no_lift_off_probability, 0.0);
    for o in &out {
        let a = o.as_ref().unwrap();
        // Hardly any deck motion: the snatch of a lift off a still deck,
        // 1 + v·√(k/m)/g with the hook speed 0.4 m/s and k ≈ 7.9e5 N/m
        // (docs/standards.md), about 1.27; the minimum in the air is near
        // the static load less that swing.
        let f = a.summary.dynamic_factor;
        assert!(f > 1.1 && f < 1.4, "dynamic factor {f}");
        let min = a.min_hook_load_after_lift_off_N.unwrap();
        assert!(min > 0.5 * a.summary.static_hook_load_N, "{min}");
    }
}
