//! Load charts, operability and shock absorber sizing: the bisection's
//! bracket, the chart's monotonicity in Hs, the static SWL where nothing
//! moves, and the optimiser against a fine scan.

use offcrane::scenario::CaseTable;
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicUsize;

use offcrane::description::{BoomStart, HoistDrive, LoadStart, Scenario, SpeedProfile};
use offcrane::scenario::load_scenario;
use offcrane::simulate::CancelToken;
use offcrane::studies::design::sizing::{evaluate, parse_ranges, size_absorber, Parameter};
use offcrane::studies::design::{assess, chart_point, load_chart, mass_tolerance, operability, Standard, Statistic};
use offcrane::studies::sweep::Cranes;

fn example(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples").join(name)
}

fn scenario(name: &str) -> Scenario {
    load_scenario(&example(name)).unwrap_or_else(|e| panic!("{e}")).scenario
}

/// examples/loadchart.toml cut to `t_end` s, written beside the examples'
/// files (absolute paths) in a temporary folder.
fn short_chart_case(tag: &str, t_end: f64) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("offcrane-design-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut text = std::fs::read_to_string(example("loadchart.toml")).unwrap();
    for f in ["reference-crane.toml", "supply-vessel-80m.rao.csv", "supply-vessel-80m-boxhull.rao.csv"] {
        text = text.replace(&format!("\"{f}\""), &format!("{:?}", example(f)));
    }
    text = text.replace("t_end_s = 20.0", &format!("t_end_s = {t_end}"));
    let path = dir.join("chart.toml");
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn statistics_parse_and_reduce() {
    assert_eq!(Statistic::parse("max").unwrap(), Statistic::Max);
    assert_eq!(Statistic::parse("p90").unwrap(), Statistic::Percentile(90.0));
    assert_eq!(Statistic::parse("gumbel").unwrap(), Statistic::Gumbel);
    assert_eq!(Statistic::parse("p99.5").unwrap(), Statistic::Percentile(99.5));
    assert_eq!(Statistic::parse("p09").unwrap(), Statistic::Percentile(9.0));
    // Only decimal digits: `p1e1` once read as p10 (issue 20), and Rust's
    // float syntax takes `+90`, `90.`, `.5` and `inf` too.
    for bad in ["p0", "p100", "mean", "p", "p1e1", "p+90", "p90.", "p.5", "pinf", "p 90", "p-5", "p0x10"] {
        let e = Statistic::parse(bad).unwrap_err();
        assert!(e.ends_with(&format!("got `{bad}`")), "{bad}: {e}");
    }
    let x = [1.0, 4.0, 2.0, 3.0];
    assert_eq!(Statistic::Max.of(&x), Some(4.0));
    assert_eq!(Statistic::Percentile(50.0).of(&x), Some(2.5));
    assert_eq!(Statistic::Percentile(90.0).event_allowance(), 0.09999999999999998);
    assert_eq!(Statistic::Max.event_allowance(), 0.0);
}

#[test]
fn where_nothing_moves_the_chart_is_the_static_swl() {
    // Hs = 0, a fixed deck, the load hanging still: the hook load is m·g
    // to the equilibrium's precision, so the static SWL passes as it is,
    // at the chart's long and short radii, with the absorber working (its
    // static stroke within Δmax − Δsafe: 0.04 m at 40 m, 0.50 m at 22 m)
    // and locked.
    let mut sc = scenario("lc1.toml");
    sc.case.load.start = LoadStart::InAir { below_tip: 20.0, offset: Default::default() };
    sc.case.hoist = HoistDrive::Kinematic(SpeedProfile::STILL);
    sc.case.run.t_end = 2.0;
    sc.case.run.output_interval = 0.01;
    let cranes = Cranes::default();
    let counter = AtomicUsize::new(0);
    let cancel = CancelToken::new();
    for (radius, sa, static_swl) in
        [(40.0, true, 16_500.0), (40.0, false, 16_500.0), (22.0, true, 30_000.0), (22.0, false, 30_000.0)]
    {
        let mut s = sc.clone();
        s.case.boom = BoomStart::Radius(radius);
        s.case.shock_absorber = sa;
        let p = chart_point(&s, 1, Statistic::Max, &cranes, &cancel, &counter).unwrap();
        assert_eq!(p.swl_kg, static_swl, "{radius} m, absorber {sa}: {p:?}");
        assert_eq!(p.fails_at_kg, None);
        let hook = p.at_swl.as_ref().unwrap().criteria.iter().find(|c| c.name == "hook_load").unwrap();
        assert!((hook.value / hook.limit - 1.0).abs() < 1e-6, "{radius} m: DF {}", hook.value / hook.limit);
    }
}

#[test]
fn the_bisection_brackets_the_largest_passing_load() {
    let file = short_chart_case("bracket", 12.0);
    let rows = load_chart(
        &CaseTable::read(&file).unwrap(),
        &[22.0],
        &[2.5],
        None,
        4,
        Statistic::Max,
        &CancelToken::new(),
        &AtomicUsize::new(0),
    )
    .unwrap();
    assert_eq!(rows.len(), 2, "both absorber states");
    let cranes = Cranes::default();
    for r in rows {
        let r = r.unwrap();
        let (pass_at, fail_at) = (r.point.swl_kg, r.point.fails_at_kg.expect("Hs 2.5 m does not pass the static SWL"));
        assert!(fail_at - pass_at <= mass_tolerance(fail_at), "{pass_at} … {fail_at}");
        // Judged again from the case: the load at the result passes, the one
        // just above fails.
        let sc = load_scenario(&file).unwrap().scenario;
        let mut at = sc.clone();
        at.case.shock_absorber = r.shock_absorber;
        for (mass, pass) in [(pass_at, true), (fail_at, false)] {
            at.case.load.mass = mass;
            let a = assess(&at, 4, Statistic::Max, &cranes, &CancelToken::new()).unwrap();
            assert_eq!(a.pass(), pass, "absorber {}: {mass} kg: {a:?}", r.shock_absorber);
        }
        // Each standard's chart: m·ψ(m) ≤ static SWL, and just above it not.
        let mut s = sc.clone();
        s.case.shock_absorber = r.shock_absorber;
        for st in Standard::ALL {
            let m = r.standard_swl_of(st).unwrap_or_else(|| panic!("{}'s chart", st.name()));
            assert_eq!(Some(m), r.standard_swl_kg[st.index()]);
            let psi = |mass: f64| offcrane::studies::design::standard_psi(&s, 2.5, mass, st).unwrap();
            assert!(m * psi(m) <= r.static_swl_kg, "{}: {m} kg × ψ {}", st.name(), psi(m));
            let up = m + mass_tolerance(m);
            assert!(up * psi(up) > r.static_swl_kg, "{}: {up} kg × ψ {}", st.name(), psi(up));
        }
    }
}

/// Each standard's SWL/ψ on the reference crane at 22 m in Hs 2 m, with the
/// shock absorber working and locked: m·ψ(m) ≤ SWL at the result and not a
/// bisection tolerance above it. Where two standards' ψ differ, so do their
/// charts; where ψ is the same, so is the chart. At the case's hoisting
/// speed, 0.7 m/s, DNV-ST-0378's V_R = max(0.5·V_L, V_H) is EN 13852-1's
/// 0.5·V_L (V_H = 0.3 m/s at Hs 2 m) and their ψ agree, API 2C's
/// V_r = V_h + … is larger; at 0.4 m/s DNV's V_H governs and all three
/// differ.
#[test]
fn each_standard_has_its_own_swl_over_psi() {
    use offcrane::studies::design::{standard_psi, standard_swl};
    let sc = load_scenario(&short_chart_case("standards", 6.0)).unwrap().scenario;
    assert_eq!(sc.case.boom, BoomStart::Radius(22.0), "the chart's case at 22 m");
    let swl = sc.crane.capacity.as_ref().and_then(|c| c.swl_at(22.0)).expect("a static SWL at 22 m");
    for (speed, en_is_dnv) in [(0.7, true), (0.4, false)] {
        for absorber in [true, false] {
            let mut s = sc.clone();
            s.case.shock_absorber = absorber;
            let HoistDrive::Kinematic(p) = &mut s.case.hoist else { panic!("the chart's hoist is kinematic") };
            p.speed = speed;
            let charts: Vec<(Standard, f64, f64)> = Standard::ALL
                .iter()
                .map(|&st| {
                    let m = standard_swl(&s, 2.0, swl, st).unwrap_or_else(|| panic!("{}'s chart", st.name()));
                    let psi = |mass: f64| standard_psi(&s, 2.0, mass, st).unwrap();
                    assert!(m > 0.0 && m < swl, "{}: {m} kg", st.name());
                    assert!(m * psi(m) <= swl, "{}: {m} kg × ψ {} > {swl}", st.name(), psi(m));
                    let up = m + mass_tolerance(m);
                    assert!(up * psi(up) > swl, "{}: {up} kg × ψ {} ≤ {swl}", st.name(), psi(up));
                    (st, m, psi(m))
                })
                .collect();
            let case = format!("{speed} m/s, absorber {absorber}");
            for (i, a) in charts.iter().enumerate() {
                for b in &charts[i + 1..] {
                    let same = (a.0, b.0) == (Standard::En13852_1, Standard::DnvSt0378) && en_is_dnv;
                    if same {
                        assert!((a.2 / b.2 - 1.0).abs() < 1e-12, "{case}: ψ {a:?} and {b:?}");
                        assert_eq!(a.1, b.1, "{case}: one ψ, one chart: {a:?} and {b:?}");
                    } else {
                        // ψ differs by over 1 %, so m·ψ(m) = SWL at masses
                        // more than the bisection's tolerance apart.
                        assert!((a.2 / b.2 - 1.0).abs() > 0.01, "{case}: ψ {a:?} and {b:?} alike");
                        assert!((a.1 - b.1).abs() > mass_tolerance(swl), "{case}: {a:?} and {b:?}");
                    }
                }
            }
        }
    }
}

#[test]
fn the_chart_falls_with_hs_on_the_reference_crane_with_its_absorber() {
    let file = short_chart_case("monotone", 12.0);
    let hs = [0.5, 1.5, 2.5, 3.5];
    let rows = load_chart(
        &CaseTable::read(&file).unwrap(),
        &[26.0],
        &hs,
        None,
        4,
        Statistic::Max,
        &CancelToken::new(),
        &AtomicUsize::new(0),
    )
    .unwrap();
    let working: Vec<_> = rows.iter().map(|r| r.as_ref().unwrap()).filter(|r| r.shock_absorber).collect();
    assert_eq!(working.len(), hs.len());
    for w in working.windows(2) {
        // Non-increasing to within the bisection's resolution.
        let (a, b) = (w[0].point.swl_kg, w[1].point.swl_kg);
        assert!(b <= a + mass_tolerance(a), "Hs {} m: {a} kg, Hs {} m: {b} kg", w[0].hs_m, w[1].hs_m);
    }
    assert!(working[3].point.swl_kg < working[0].point.swl_kg, "the waves cost capacity");
    // The absorber is worth capacity in waves.
    let locked = rows.iter().map(|r| r.as_ref().unwrap()).find(|r| !r.shock_absorber && r.hs_m == 2.5).unwrap();
    let with = working.iter().find(|r| r.hs_m == 2.5).unwrap();
    assert!(with.point.swl_kg > locked.point.swl_kg, "{} vs {}", with.point.swl_kg, locked.point.swl_kg);
}

#[test]
fn operability_cells_pass_when_every_criterion_does() {
    let file = short_chart_case("operability", 12.0);
    let cells = operability(
        &CaseTable::read(&file).unwrap(),
        &[1.0, 3.5],
        &[6.0, 9.0],
        2,
        Statistic::Max,
        &CancelToken::new(),
        &AtomicUsize::new(0),
    )
    .unwrap();
    assert_eq!(cells.len(), 4);
    for c in &cells {
        let a = &c.as_ref().unwrap().assessment;
        assert_eq!(a.pass(), a.criteria.iter().all(|k| k.pass) && a.failure.is_none());
        for k in &a.criteria {
            assert_eq!(k.pass, k.margin >= -offcrane::studies::design::LIMIT_TOLERANCE, "{k:?}");
        }
        let g = a.governing().unwrap();
        assert!(a.criteria.iter().all(|k| k.margin >= g.margin));
    }
    // Each peak's margin is 1 − value/limit, and the hook load's value is
    // at least the load's weight (the lift's dynamic factor is ≥ 1).
    let weight = 18_000.0 * 9.81;
    for c in &cells {
        let a = &c.as_ref().unwrap().assessment;
        for k in a
            .criteria
            .iter()
            .filter(|k| ["hook_load", "hoist_line", "slew_bearing", "foot_pin", "stroke"].contains(&k.name))
        {
            assert!((k.margin - (1.0 - k.value / k.limit)).abs() < 1e-12, "{k:?}");
        }
        let hook = a.criteria.iter().find(|k| k.name == "hook_load").unwrap();
        assert!(hook.value >= weight && hook.limit == 30_000.0 * 9.81, "{hook:?}");
        // Every criterion is one of CRITERIA, in its order (the reference
        // crane has every limit, the shock absorber works, and the load
        // starts on the deck: all but the load in water's).
        let table: Vec<&str> =
            offcrane::studies::design::CRITERIA.iter().map(|c| c.0).filter(|c| *c != "slack_in_water").collect();
        let names: Vec<&str> = a.criteria.iter().map(|k| k.name).collect();
        assert_eq!(names, table, "the criteria are CRITERIA's, in order");
    }
}

#[test]
fn the_optimiser_finds_the_optimum_of_a_fine_scan() {
    // LC-1 (no sea: one run per parameter set) over S₁: too soft, the
    // stroke passes its limit and the penalty rises; too stiff, the peak
    // rises. The optimum lies between, where a scan of 41 points finds it.
    let sc = scenario("lc1.toml");
    let ranges = parse_ranges("s1_N=4e4..1.6e5").unwrap();
    assert_eq!(ranges[0].parameter, Parameter::S1);
    let cancel = CancelToken::new();
    let cranes = Cranes::default();
    let step = (1.6e5 - 4e4) / 40.0;
    let scan: Vec<_> = (0..=40)
        .map(|i| evaluate(&sc, &ranges, &[4e4 + step * i as f64], 1, Statistic::Max, &cranes, &cancel))
        .collect();
    let best = scan.iter().min_by(|a, b| a.objective.total_cmp(&b.objective)).unwrap();
    assert!(best.x[0] > 4e4 + step && best.x[0] < 1.6e5 - step, "an inner optimum: {:?}", best.x);
    let runs = AtomicUsize::new(0);
    let found = size_absorber(&sc, &ranges, 1, Statistic::Max, 60, &cancel, &runs).unwrap();
    assert_eq!(runs.into_inner(), found.evaluations.len(), "one run counted per parameter set judged");
    let opt = &found.optimum;
    assert!((opt.x[0] - best.x[0]).abs() <= 2.0 * step, "Brent {} vs scan {}", opt.x[0], best.x[0]);
    assert!(opt.objective <= best.objective * (1.0 + 1e-3), "{} vs {}", opt.objective, best.objective);
    assert!(opt.stroke_m.unwrap() <= opt.stroke_limit_m * 1.001, "the stroke fits: {:?}", opt.stroke_m);
    assert!(opt.objective < found.original.objective, "better than the shipped absorber on LC-1");

    // Two parameters: Nelder–Mead stays in its bounds and improves on the start.
    let ranges = parse_ranges("s1_N=6e4..1.4e5,damping=0..1e5").unwrap();
    let two = size_absorber(&sc, &ranges, 1, Statistic::Max, 30, &cancel, &AtomicUsize::new(0)).unwrap();
    assert!(two.optimum.objective <= two.original.objective);
    for (r, v) in ranges.iter().zip(&two.optimum.x) {
        assert!(*v >= r.lo && *v <= r.hi, "{v} outside {r:?}");
    }
    for bad in ["s1_N=1..0", "x=1..2", "s1_N=1e5", "s1_N=1..2,s1_N=3..4", "d2_m=-1..1"] {
        assert!(parse_ranges(bad).is_err(), "{bad}");
    }
}

#[test]
fn the_tables_have_one_cell_per_column_in_every_row() {
    // A judged row, a failed point and a refused one: every line of
    // loadchart.csv and operability.csv has the header's column count
    // (commas inside a quoted message not counted).
    use offcrane::studies::design::tables::{chart_csv, evaluations_csv, operability_csv, CHART_HEADER};
    use offcrane::studies::design::DesignError;
    let file = short_chart_case("tables", 6.0);
    let mut rows = load_chart(
        &CaseTable::read(&file).unwrap(),
        &[22.0],
        &[1.0],
        None,
        1,
        Statistic::Max,
        &CancelToken::new(),
        &AtomicUsize::new(0),
    )
    .unwrap();
    rows.push(Err(DesignError::Radius("boom.radius_m: 50, out of reach".into())));
    let columns = |line: &str| {
        let mut n = 1;
        let mut quoted = false;
        for c in line.chars() {
            match c {
                '"' => quoted = !quoted,
                ',' if !quoted => n += 1,
                _ => {}
            }
        }
        n
    };
    let text = chart_csv(&rows, Statistic::Max);
    let header = CHART_HEADER.split(',').count();
    assert_eq!(text.lines().next(), Some(CHART_HEADER));
    // One column per standard, named by its key, in the standards' order.
    let keys: Vec<String> = Standard::ALL.iter().map(|s| format!("{}_swl_kg", s.key())).collect();
    let at = CHART_HEADER.split(',').position(|c| c == keys[0]).expect("the first standard's column");
    assert_eq!(CHART_HEADER.split(',').skip(at).take(3).collect::<Vec<_>>(), keys);
    assert_eq!(text.lines().count(), rows.len() + 1);
    for line in text.lines() {
        assert_eq!(columns(line), header, "{line}");
    }
    let mut cells = operability(
        &CaseTable::read(&file).unwrap(),
        &[1.0],
        &[6.0],
        1,
        Statistic::Max,
        &CancelToken::new(),
        &AtomicUsize::new(0),
    )
    .unwrap();
    cells.push(Err(DesignError::Crane("no crane".into())));
    let text = operability_csv(&cells, Statistic::Max);
    let n = columns(text.lines().next().unwrap());
    assert!(n > 7, "the criteria's columns: {text}");
    for line in text.lines() {
        assert_eq!(columns(line), n, "{line}");
    }
    let sc = scenario("lc1.toml");
    let ranges = parse_ranges("s1_N=6e4..1.4e5,damping=0..1e5").unwrap();
    let e = evaluate(&sc, &ranges, &[8e4, 2e4], 1, Statistic::Max, &Cranes::default(), &CancelToken::new());
    let bad = evaluate(&sc, &ranges, &[-1.0, 2e4], 1, Statistic::Max, &Cranes::default(), &CancelToken::new());
    assert!(bad.error.is_some() && e.error.is_none(), "{bad:?}");
    let text = evaluations_csv(&ranges, &[e, bad]);
    assert_eq!(text.lines().next(), Some("s1_N,damping,hoist_peak_N,stroke_m,stroke_limit_m,objective_N,error"));
    for line in text.lines() {
        assert_eq!(columns(line), 7, "{line}");
    }
}

/// A lift's label names its radius to the centimetre, whatever rounding
/// the radius from the boom's angle carries (LC-6's 60° boom gives
/// 22.000000000000004 m).
#[test]
fn the_lifts_label_rounds_its_radius() {
    let sc = load_scenario(&example("lc6-splash-zone.toml")).unwrap().scenario;
    let label = offcrane::studies::design::lift_label(&sc);
    assert_eq!(label, "LC-6 (20.0 t at 22 m, shock absorber working)");
}
