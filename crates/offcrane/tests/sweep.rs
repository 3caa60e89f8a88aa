//! Parameter grids over case files: the expansion, the keys and values
//! the reader refuses before anything runs, and grid cases equal to the
//! files a user would edit by hand.

use std::path::{Path, PathBuf};

use offcrane::scenario::load_scenario;
use offcrane::sweep::{expand, parse_axis, SweepError};

fn example(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples").join(name)
}

fn axes(specs: &[&str]) -> Vec<offcrane::sweep::Axis> {
    specs.iter().map(|s| parse_axis(s).unwrap()).collect()
}

#[test]
fn specs_parse_into_keys_and_toml_values() {
    let a = parse_axis("sea.hs_m=1, 1.5,2").unwrap();
    assert_eq!(a.key, "sea.hs_m");
    assert_eq!(a.values, vec![toml::Value::Integer(1), toml::Value::Float(1.5), toml::Value::Integer(2)]);
    let b = parse_axis("shock_absorber=true,false").unwrap();
    assert_eq!(b.values, vec![toml::Value::Boolean(true), toml::Value::Boolean(false)]);
    let c = parse_axis("sea.spectrum=jonswap,\"pierson-moskowitz\"").unwrap();
    assert_eq!(c.values, vec![toml::Value::String("jonswap".into()), toml::Value::String("pierson-moskowitz".into())]);
    for bad in ["sea.hs_m", "=1,2", "sea..hs_m=1", "sea.hs_m=1,,2", "sea.hs_m=1 2"] {
        let e = parse_axis(bad).unwrap_err();
        assert!(matches!(e, SweepError::Spec { .. }) && e.to_string().starts_with(&format!("--grid {bad}:")), "{e}");
    }
}

#[test]
fn the_grid_is_the_cartesian_product_last_axis_fastest() {
    let lc5 = example("lc5-sea.toml");
    let cases = expand(&lc5, &axes(&["sea.hs_m=1.5,2.5", "load.mass_kg=10000,18000,25000"])).unwrap();
    assert_eq!(cases.len(), 6);
    let got: Vec<(f64, f64)> =
        cases.iter().map(|c| (c.scenario.case.sea.as_ref().unwrap().state.hs, c.scenario.case.load.mass)).collect();
    assert_eq!(got, vec![(1.5, 1e4), (1.5, 1.8e4), (1.5, 2.5e4), (2.5, 1e4), (2.5, 1.8e4), (2.5, 2.5e4)]);
    assert!(cases.iter().enumerate().all(|(i, c)| c.index == i));
    assert_eq!(cases[4].label(), "sea.hs_m = 2.5, load.mass_kg = 18000");
    // The case the file itself gives (Hs 2.5 m, 18 t) is the file's scenario.
    assert_eq!(cases[4].scenario, load_scenario(&lc5).unwrap().scenario);
    // No axes: the file's one case.
    let one = expand(&lc5, &[]).unwrap();
    assert_eq!(one.len(), 1);
    assert_eq!(one[0].scenario, cases[4].scenario);
}

#[test]
fn crane_keys_edit_the_crane_file_and_match_a_hand_edited_copy() {
    let lc2 = example("lc2.toml");
    let cases = expand(&lc2, &axes(&["crane.shock_absorber.s1_N=90000,110000", "shock_absorber=true,false"])).unwrap();
    assert_eq!(cases.len(), 4);
    assert_ne!(cases[0].scenario.crane, cases[2].scenario.crane);
    assert!(!cases[3].scenario.case.shock_absorber);
    // By hand: a copy of the crane file with the value edited.
    let dir = std::env::temp_dir().join(format!("offcrane-sweep-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let crane = std::fs::read_to_string(example("reference-crane.toml")).unwrap();
    let mut doc: toml_edit::DocumentMut = crane.parse().unwrap();
    doc["shock_absorber"]["s1_N"] = toml_edit::value(110_000.0);
    std::fs::write(dir.join("reference-crane.toml"), doc.to_string()).unwrap();
    std::fs::copy(&lc2, dir.join("lc2.toml")).unwrap();
    let by_hand = load_scenario(&dir.join("lc2.toml")).unwrap().scenario;
    assert_eq!(cases[2].scenario, by_hand);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_keys_and_values_stop_the_grid_with_the_readers_message() {
    let lc2 = example("lc2.toml");
    let err = |specs: &[&str]| expand(&lc2, &axes(specs)).unwrap_err().to_string();
    // An unknown key: the reader names it.
    let e = err(&["load.mass_kq=1000,2000"]);
    assert!(e.contains("grid case load.mass_kq = 1000") && e.contains("mass_kq"), "{e}");
    // A bad value in the second case: the case and the key.
    let e = err(&["load.mass_kg=1000,-5"]);
    assert!(!e.contains("line "), "no line of the generated text: {e}");
    assert!(e.contains("grid case load.mass_kg = -5") && e.contains("load.mass_kg") && e.contains("-5"), "{e}");
    // A key under a value that is not a table.
    let e = err(&["name.x=1"]);
    assert!(e.contains("grid key `name.x`: `name` is string, not a table"), "{e}");
    // The same key twice.
    let e = err(&["load.mass_kg=1000", "load.mass_kg=2000"]);
    assert!(e.contains("is given twice"), "{e}");
    // A missing case file names it.
    let e = expand(Path::new("no/such/case.toml"), &[]).unwrap_err().to_string();
    assert!(e.contains("no/such/case.toml") && e.contains("cannot read case file"), "{e}");
}

// ---- Running a sweep -------------------------------------------------

use offcrane::simulate::CancelToken;
use offcrane::sweep::table::{self, Table, LEFT_OUT, RESULT_COLUMNS};
use offcrane::sweep::{merge, Shard, Sweep, STATISTICS_FILE, TABLE_FILE};

fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("offcrane-sweep-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// LC-5 cut to 8 s (its lift-off happens at about 2 s), written beside
/// the examples so that its crane and RAO files are found.
fn short_lc5(dir: &Path) -> PathBuf {
    std::fs::create_dir_all(dir).unwrap();
    let text = std::fs::read_to_string(example("lc5-sea.toml")).unwrap();
    let ex = example("");
    let text = text
        .replace("crane = \"reference-crane.toml\"", &format!("crane = {:?}", ex.join("reference-crane.toml")))
        .replace("file = \"supply-vessel-80m.rao.csv\"", &format!("file = {:?}", ex.join("supply-vessel-80m.rao.csv")));
    let mut table: toml::Table = text.parse().unwrap();
    table["run"].as_table_mut().unwrap().insert("t_end_s".into(), toml::Value::Float(8.0));
    let path = dir.join("lc5-short.toml");
    std::fs::write(&path, toml::to_string(&table).unwrap()).unwrap();
    path
}

fn run_all(sweep: &Sweep, dir: &Path, shard: Option<Shard>, threads: usize) -> Table {
    let jobs = sweep.prepare(dir, shard, false).unwrap();
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
    pool.install(|| sweep.run(dir, &jobs, false, &CancelToken::new(), &|_, _| {})).unwrap();
    sweep.finish(dir).unwrap()
}

fn grid(file: &Path, specs: &[&str], realisations: usize) -> Sweep {
    Sweep::new(file, axes(specs), realisations).unwrap()
}

#[test]
fn the_table_has_a_column_for_every_summary_key() {
    // A two-block trip (the hook hoisted into the tip) and a lift with
    // landings give every optional part of the summary a value.
    let dir = temp("columns");
    let file = short_lc5(&dir);
    let mut sc = load_scenario(&file).unwrap().scenario;
    let mut trip = load_scenario(&example("lc1.toml")).unwrap().scenario;
    trip.case.load.start = offcrane::description::LoadStart::InAir { below_tip: 3.0, offset: Default::default() };
    trip.case.run.t_end = 3.0;
    trip.case.run.output_interval = 0.01;
    sc.case.run.t_end = 8.0;
    let covered = |path: &str| {
        table::LEAD_COLUMNS.contains(&path)
            // A value, or an object left null in this run (two_block).
            || RESULT_COLUMNS.iter().any(|(_, p)| *p == path || p.starts_with(&format!("{path}.")))
            || LEFT_OUT.iter().any(|l| path == *l || path.starts_with(&format!("{l}.")))
            // A fixed-size list as its items: elements.0, .1, .2.
            || path.strip_suffix(".count").is_some_and(|list| RESULT_COLUMNS.iter().any(|(_, p)| p.starts_with(&format!("{list}."))))
    };
    let mut saw_two_block = false;
    for s in [&sc, &trip] {
        let crane = std::sync::Arc::new(offcrane::model::Crane::new(s).unwrap());
        let a = offcrane::lifts::attempt(crane, s, 1, &CancelToken::new()).unwrap();
        saw_two_block |= a.summary.two_block.is_some();
        for p in table::attempt_paths(&a) {
            assert!(covered(&p), "summary key {p} has no column in sweep.csv");
        }
        // Every column's path resolves in the attempt (a value or empty).
        let cells = table::result_cells(&a, &[]);
        assert_eq!(cells.len(), RESULT_COLUMNS.len());
        let hook = RESULT_COLUMNS.iter().position(|(n, _)| *n == "hook_load_max_N").unwrap();
        assert_eq!(cells[hook].parse::<f64>().unwrap(), a.summary.hook_load_max_N);
    }
    assert!(saw_two_block, "the hoisted case trips the anti-two-block limit");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn threads_shards_and_merging_give_one_table() {
    let dir = temp("shards");
    let file = short_lc5(&dir);
    let specs = ["sea.hs_m=1,2.5", "shock_absorber=true,false"];
    let sweep = grid(&file, &specs, 3);
    assert_eq!(sweep.jobs.len(), 12);
    let one = run_all(&sweep, &dir.join("one"), None, 1);
    run_all(&grid(&file, &specs, 3), &dir.join("two"), None, 2);
    assert_eq!(one.rows.len(), 12);
    let text = |d: &str, f: &str| std::fs::read_to_string(dir.join(d).join(f)).unwrap();
    assert_eq!(text("one", TABLE_FILE), text("two", TABLE_FILE), "one thread or two: the same table");
    assert_eq!(text("one", STATISTICS_FILE), text("two", STATISTICS_FILE));
    // Sorted by case, then realisation; seeds from the case's seed up.
    let seed = one.column("seed").unwrap();
    let first_seed = sweep.cases[0].scenario.case.sea.as_ref().unwrap().state.seed;
    for (k, r) in one.rows.iter().enumerate() {
        assert_eq!(r.cells[0], (k / 3).to_string());
        assert_eq!(r.cells[1], (k % 3).to_string());
        assert_eq!(r.cells[seed], (first_seed + (k % 3) as u64).to_string());
        assert_eq!(r.cells[one.column("status").unwrap()], "ok");
    }
    // Three shards, each in its own folder, merged.
    let mut dirs = Vec::new();
    for i in 0..3 {
        let d = dir.join(format!("shard{i}"));
        let shard = Shard::parse(&format!("{i}/3")).unwrap();
        let t = run_all(&grid(&file, &specs, 3), &d, Some(shard), 2);
        assert_eq!(t.rows.len(), 4);
        dirs.push(d);
    }
    let partial = merge(&dirs[..2], &dir.join("partial")).unwrap();
    assert_eq!((partial.rows, partial.missing()), (8, 4));
    let report = merge(&dirs, &dir.join("merged")).unwrap();
    assert_eq!((report.rows, report.missing(), report.duplicates), (12, 0, 0));
    assert_eq!(text("merged", TABLE_FILE), text("one", TABLE_FILE), "the shards merged are the one-machine table");
    assert_eq!(text("merged", STATISTICS_FILE), text("one", STATISTICS_FILE));
    // A folder read back without running: its manifest, table and
    // statistics, as written.
    let opened = offcrane::sweep::open(&dir.join("merged")).unwrap();
    assert_eq!(opened.table, one);
    assert_eq!(opened.keys(), ["sea.hs_m", "shock_absorber"]);
    assert_eq!((opened.manifest.jobs, opened.manifest.shard.as_deref(), opened.failed()), (12, None, 0));
    assert_eq!(opened.statistics.unwrap().to_csv(), text("one", STATISTICS_FILE));
    let shard = offcrane::sweep::open(&dirs[1]).unwrap();
    assert_eq!((shard.table.rows.len(), shard.manifest.shard.as_deref()), (4, Some("1/3")));
    let e = offcrane::sweep::open(&dir).unwrap_err().to_string();
    assert!(e.contains("sweep.json"), "not a sweep's folder: {e}");
    // A folder merged twice counts its rows once; another sweep is refused.
    let again = merge(&[dirs[0].clone(), dirs[0].clone(), dirs[1].clone(), dirs[2].clone()], &dir.join("m2")).unwrap();
    assert_eq!((again.rows, again.duplicates), (12, 4));
    let other = dir.join("other");
    run_all(&grid(&file, &["sea.hs_m=1,2.5"], 1), &other, None, 2);
    let e = merge(&[dirs[0].clone(), other], &dir.join("m3")).unwrap_err().to_string();
    assert!(e.contains("another sweep"), "{e}");
    for bad in ["3/3", "1/0", "a/2", "2"] {
        assert!(Shard::parse(bad).is_err(), "{bad}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_resumed_sweep_gives_the_same_table_and_a_failed_case_gets_its_row() {
    let dir = temp("resume");
    let lc2 = example("lc2.toml");
    // EA = 1e3 N drops the boom: a numerical failure, not a refusal.
    let specs = ["crane.luffing_rope.ea_N=1e3,6e7", "load.mass_kg=12000,18000,24000"];
    let full = run_all(&grid(&lc2, &specs, 1), &dir.join("full"), None, 2);
    let status = full.column("status").unwrap();
    let error = full.column("error").unwrap();
    let failed: Vec<_> = full.rows.iter().filter(|r| r.cells[status] == "failed").collect();
    assert_eq!(failed.len(), 3, "every EA = 1e3 case fails, the others run");
    assert!(failed.iter().all(|r| r.cells[error].contains("numerical blow-up")), "{:?}", failed[0].cells[error]);
    let hook = full.column("hook_load_max_N").unwrap();
    assert!(failed.iter().all(|r| r.cells[hook].is_empty()));

    // Cancel after two rows, then resume; then tear the last line and resume.
    let part = dir.join("part");
    let sweep = grid(&lc2, &specs, 1);
    let jobs = sweep.prepare(&part, None, false).unwrap();
    let cancel = CancelToken::new();
    let count = std::sync::atomic::AtomicUsize::new(0);
    let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
    pool.install(|| {
        sweep.run(&part, &jobs, false, &cancel, &|_, _| {
            if count.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1 == 2 {
                cancel.cancel();
            }
        })
    })
    .unwrap();
    assert_eq!(Table::read(&part.join(TABLE_FILE)).unwrap().rows.len(), 2);
    let e = sweep.prepare(&part, None, false).unwrap_err().to_string();
    assert!(e.contains("--resume"), "{e}");
    let sweep = grid(&lc2, &specs, 1);
    let rest = sweep.prepare(&part, None, true).unwrap();
    assert_eq!(rest.len(), 4);
    // Run one more, then tear a line onto the end as a killed process would.
    sweep.run(&part, &rest[..1], false, &CancelToken::new(), &|_, _| {}).unwrap();
    let mut text = std::fs::read_to_string(part.join(TABLE_FILE)).unwrap();
    text.push_str("4,0,,6e7,deadbeef,ok,,LC-2,Refer");
    std::fs::write(part.join(TABLE_FILE), text).unwrap();
    let sweep = grid(&lc2, &specs, 1);
    let rest = sweep.prepare(&part, None, true).unwrap();
    assert_eq!(rest.len(), 3, "the torn row is not a row");
    sweep.run(&part, &rest, false, &CancelToken::new(), &|_, _| {}).unwrap();
    sweep.finish(&part).unwrap();
    let a = std::fs::read_to_string(part.join(TABLE_FILE)).unwrap();
    assert_eq!(a, std::fs::read_to_string(dir.join("full").join(TABLE_FILE)).unwrap());
    // Resuming with another grid is refused.
    let e = grid(&lc2, &["load.mass_kg=12000"], 1).prepare(&part, None, true).unwrap_err().to_string();
    assert!(e.contains("another sweep"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn cranes_are_built_once_per_structure_and_start_and_realisations_need_a_sea() {
    let dir = temp("cranes");
    let file = short_lc5(&dir);
    let sweep = grid(&file, &["sea.hs_m=1,2", "boom.radius_m=20,24", "shock_absorber=true,false"], 1);
    let t = run_all(&sweep, &dir.join("out"), None, 2);
    assert_eq!(t.rows.len(), 8);
    assert_eq!(sweep.cranes.built(), 4, "two radii × two shock absorber states; Hs changes no crane");
    assert_eq!(sweep.cranes.equilibria(), 4, "one static equilibrium per crane, whatever the sea");
    // The shared equilibrium gives the numbers a crane of its own gives.
    let lone = sweep.cases[3].scenario.clone();
    let a = offcrane::lifts::attempt(
        std::sync::Arc::new(offcrane::model::Crane::new(&lone).unwrap()),
        &lone,
        lone.case.sea.as_ref().unwrap().state.seed,
        &CancelToken::new(),
    )
    .unwrap();
    let row = t.rows.iter().find(|r| r.cells[0] == "3").unwrap();
    let cells = table::result_cells(&a, &sweep.keys());
    let first = t.column("case").unwrap();
    assert_eq!(&row.cells[first..], &cells[..], "grid case 3 run alone");
    let e = Sweep::new(&example("lc2.toml"), axes(&["load.mass_kg=1,2"]), 3).unwrap_err().to_string();
    assert!(e.contains("--realisations") && e.contains("no [sea]"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}
