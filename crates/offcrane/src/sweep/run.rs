//! Running a sweep: its jobs (a grid case and a realisation each), their
//! identities, shards, the cranes shared between them, and the folder a
//! sweep writes (`sweep.csv`, `sweep.json`, `statistics.csv`, and with
//! time series kept, `timeseries/`), resumed and merged.

use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, OnceLock};

use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use super::table::{self, Appender, Row, Table};
use super::{Axis, GridCase, SweepError};
use crate::description::{HoistDrive, Scenario};
use crate::lifts::{self, Attempt};
use crate::model::Crane;
use crate::simulate::{CancelToken, CsvSink};

/// The table of a sweep's folder.
pub const TABLE_FILE: &str = "sweep.csv";
/// The sweep's description (its scenario, grid, realisations and shard),
/// checked by `--resume` and by [`merge`].
pub const MANIFEST_FILE: &str = "sweep.json";
/// The per-case statistics over the realisations (with two or more).
pub const STATISTICS_FILE: &str = "statistics.csv";
/// The folder of the kept time series.
pub const TIMESERIES_DIR: &str = "timeseries";

/// One run of a sweep: realisation `realisation` of grid case `case`.
#[derive(Debug, Clone, PartialEq)]
pub struct Job {
    /// Position in the whole sweep's order (case-major), which shards split.
    pub index: usize,
    /// The grid case's index.
    pub case: usize,
    /// The realisation, from 0.
    pub realisation: usize,
    /// The sea state's seed (with a wave record: the window's index), or
    /// `None` for a case without a sea.
    pub seed: Option<u64>,
    /// The identity of the resolved case: the first 128 bits of the SHA-256
    /// of offcrane's version, the crane and the load case with the seed set,
    /// in hex. `--resume` and [`merge`] match rows by it.
    pub id: String,
}

/// The identity of `scenario`'s attempt `seed` ([`Job::id`]).
pub fn case_id(scenario: &Scenario, seed: Option<u64>) -> String {
    let case = match seed {
        Some(s) => lifts::realisation_case(scenario, s),
        None => scenario.case.clone(),
    };
    let mut h = Sha256::new();
    h.update(b"offcrane ");
    h.update(env!("CARGO_PKG_VERSION").as_bytes());
    h.update(b"\n");
    h.update(serde_json::to_vec(&scenario.crane).expect("a crane is plain data"));
    h.update(b"\n");
    h.update(serde_json::to_vec(&case).expect("a case is plain data"));
    h.finalize()[..16].iter().map(|b| format!("{b:02x}")).collect()
}

/// The jobs of `cases` with `realisations` realisations each: seeds from
/// each case's own seed upwards (as `offcrane run --realisations`), or a
/// wave record's consecutive windows. A case without a sea has one
/// realisation, and asking for more is refused, as is asking for more
/// windows than a record holds.
pub fn jobs(cases: &[GridCase], realisations: usize) -> Result<Vec<Job>, SweepError> {
    let mut out = Vec::with_capacity(cases.len() * realisations);
    for c in cases {
        let sea = c.scenario.case.sea.as_ref();
        if realisations > 1 {
            let why = match (sea, lifts::record_attempts(&c.scenario)) {
                (None, _) => Some("the case has no [sea]: its realisations would all be one run".to_string()),
                (Some(_), Some(fit)) if fit < realisations => Some(format!("its wave record holds {fit} runs")),
                _ => None,
            };
            if let Some(why) = why {
                return Err(SweepError::Realisations(format!(
                    "grid case {} ({}): {realisations} realisations asked for, but {why}",
                    c.index,
                    if c.values.is_empty() { "the case file itself".to_string() } else { c.label() }
                )));
            }
        }
        let first = sea.map(|s| if s.state.record.is_some() { 0 } else { s.state.seed });
        for r in 0..realisations {
            let seed = first.map(|f| f.wrapping_add(r as u64));
            out.push(Job { index: out.len(), case: c.index, realisation: r, seed, id: case_id(&c.scenario, seed) });
        }
    }
    Ok(out)
}

/// A deterministic part of a sweep: shard `index` of `count` (from 0, as
/// Slurm's `$SLURM_ARRAY_TASK_ID` of `--array=0-(N-1)`) holds the jobs
/// whose index leaves `index` when divided by `count`, so that every shard
/// gets cases from the whole grid.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// This shard, 0 ≤ index < count.
    pub index: usize,
    /// The number of shards, ≥ 1.
    pub count: usize,
}

impl Shard {
    /// Parses `I/N`.
    pub fn parse(s: &str) -> Result<Shard, String> {
        let (i, n) = s.split_once('/').ok_or_else(|| format!("expected I/N (e.g. 0/4), got `{s}`"))?;
        let parse = |v: &str, what: &str| {
            v.trim().parse::<usize>().map_err(|_| format!("{what} `{v}` is not a whole number (in `{s}`)"))
        };
        let (index, count) = (parse(i, "I")?, parse(n, "N")?);
        if count == 0 || index >= count {
            return Err(format!(
                "I/N needs N ≥ 1 and 0 ≤ I < N (shards count from 0, as $SLURM_ARRAY_TASK_ID of --array=0-{}), got \
                 {s}",
                count.max(1) - 1
            ));
        }
        Ok(Shard { index, count })
    }

    /// Whether the shard holds `job`.
    pub fn holds(&self, job: &Job) -> bool {
        job.index % self.count == self.index
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// The assembled cranes of a sweep, one per distinct crane description and
/// structural choice of the case (element counts, shock absorber working
/// or locked, boom start, hoist kind), built once when a job first needs it
/// and shared by every job that runs on it.
#[derive(Debug, Default)]
pub struct Cranes {
    #[allow(clippy::type_complexity)]
    map: Mutex<HashMap<String, Arc<OnceLock<Result<Arc<Crane>, String>>>>>,
    built: AtomicUsize,
}

impl Cranes {
    /// The crane of `scenario`, built on first use.
    pub fn get(&self, scenario: &Scenario) -> Result<Arc<Crane>, String> {
        let c = &scenario.case;
        let force = matches!(c.hoist, HoistDrive::Force);
        let key = serde_json::to_string(&(&scenario.crane, c.structure, c.shock_absorber, c.boom, force))
            .expect("a crane is plain data");
        let cell = self.map.lock().unwrap_or_else(|p| p.into_inner()).entry(key).or_default().clone();
        cell.get_or_init(|| {
            self.built.fetch_add(1, Ordering::Relaxed);
            Crane::new(scenario).map(Arc::new).map_err(|e| e.to_string())
        })
        .clone()
    }

    /// How many cranes have been built.
    pub fn built(&self) -> usize {
        self.built.load(Ordering::Relaxed)
    }

    /// How many static equilibria of a load on the deck the cranes' runs
    /// have found (each shared by every later run on its crane and base
    /// pose).
    pub fn equilibria(&self) -> usize {
        let map = self.map.lock().unwrap_or_else(|p| p.into_inner());
        map.values().filter_map(|c| c.get()).filter_map(|c| c.as_ref().ok()).map(|c| c.deck_equilibria()).sum()
    }
}

/// A sweep: its grid cases, their jobs, and where its folder's files come
/// from.
#[derive(Debug)]
pub struct Sweep {
    /// The case file.
    pub scenario_file: PathBuf,
    /// The grid's axes.
    pub axes: Vec<Axis>,
    /// The grid's cases, validated.
    pub cases: Vec<GridCase>,
    /// Realisations per case.
    pub realisations: usize,
    /// Every job of the whole sweep (all shards), case-major.
    pub jobs: Vec<Job>,
    /// The cranes the jobs share.
    pub cranes: Cranes,
}

/// The description of a sweep written to `sweep.json`: what `--resume`
/// and [`merge`] check before they take rows from a folder.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// The offcrane version that wrote it.
    pub offcrane: String,
    /// The case file, as given.
    pub scenario: String,
    /// The grid: each key with its values as TOML text.
    pub grid: Vec<(String, Vec<String>)>,
    /// Realisations per case.
    pub realisations: usize,
    /// Grid cases.
    pub cases: usize,
    /// Jobs of the whole sweep.
    pub jobs: usize,
    /// The shard this folder holds (`I/N`), or `None` for the whole sweep.
    pub shard: Option<String>,
    /// The table's header.
    pub header: Vec<String>,
}

impl Manifest {
    /// Whether `other` describes the same sweep, whatever the shard.
    pub fn same_sweep(&self, other: &Manifest) -> bool {
        Manifest { shard: None, ..self.clone() } == Manifest { shard: None, ..other.clone() }
    }
}

/// A job's outcome as the sweep records it.
pub type JobOutcome = Result<Attempt, String>;

impl Sweep {
    /// The sweep of `axes` over `scenario_file` with `realisations`
    /// realisations per case: the grid expanded and validated, and its jobs.
    pub fn new(scenario_file: &Path, axes: Vec<Axis>, realisations: usize) -> Result<Sweep, SweepError> {
        if realisations == 0 {
            return Err(SweepError::Realisations("at least one realisation per case".into()));
        }
        let cases = super::expand(scenario_file, &axes)?;
        let jobs = jobs(&cases, realisations)?;
        Ok(Sweep {
            scenario_file: scenario_file.to_path_buf(),
            axes,
            cases,
            realisations,
            jobs,
            cranes: Cranes::default(),
        })
    }

    /// The grid's keys, in order.
    pub fn keys(&self) -> Vec<String> {
        self.axes.iter().map(|a| a.key.clone()).collect()
    }

    /// The table's header.
    pub fn header(&self) -> Vec<String> {
        table::header(&self.keys())
    }

    /// The manifest of this sweep's folder for `shard`.
    pub fn manifest(&self, shard: Option<Shard>) -> Manifest {
        Manifest {
            offcrane: env!("CARGO_PKG_VERSION").into(),
            scenario: self.scenario_file.display().to_string(),
            grid: self.axes.iter().map(|a| (a.key.clone(), a.values.iter().map(value_text).collect())).collect(),
            realisations: self.realisations,
            cases: self.cases.len(),
            jobs: self.jobs.len(),
            shard: shard.map(|s| s.to_string()),
            header: self.header(),
        }
    }

    /// The row of `job` with `outcome`.
    pub fn row(&self, job: &Job, outcome: &JobOutcome) -> Row {
        let values: Vec<String> = self.cases[job.case].values.iter().map(|(_, v)| value_text(v)).collect();
        Row::new((job.case, job.realisation, job.seed), &self.keys(), &values, &job.id, outcome)
    }

    /// Prepares folder `dir` for the jobs of `shard` (all without one) and
    /// returns those still to run. Without `resume`, a folder that already
    /// holds a table is refused. With it, the folder's manifest must be
    /// this sweep's (same shard), its table's complete rows are kept (a
    /// torn last row is dropped and the table rewritten without it), and
    /// the jobs with a row are skipped; a row of a case not in this sweep
    /// is refused.
    pub fn prepare(&self, dir: &Path, shard: Option<Shard>, resume: bool) -> Result<Vec<&Job>, SweepError> {
        let io = |what: &str, e: std::io::Error| SweepError::Output(format!("{what}: {e}"));
        std::fs::create_dir_all(dir).map_err(|e| io(&dir.display().to_string(), e))?;
        let table_path = dir.join(TABLE_FILE);
        let manifest_path = dir.join(MANIFEST_FILE);
        let manifest = self.manifest(shard);
        let mine: Vec<&Job> = self.jobs.iter().filter(|j| shard.is_none_or(|s| s.holds(j))).collect();
        let exists = table_path.exists();
        if exists && !resume {
            return Err(SweepError::Output(format!(
                "{} exists: --resume continues that sweep, or give another --out",
                table_path.display()
            )));
        }
        let mut done: HashSet<String> = HashSet::new();
        if exists {
            let theirs = read_manifest(&manifest_path)?;
            if theirs != manifest {
                return Err(SweepError::Output(format!(
                    "{} describes another sweep (scenario, grid, realisations, shard or offcrane version differ): \
                     --resume continues only the same sweep",
                    manifest_path.display()
                )));
            }
            let t = Table::read(&table_path).map_err(|e| SweepError::Output(e.to_string()))?;
            if t.header != manifest.header {
                return Err(SweepError::Output(format!("{}: its header is not this sweep's", table_path.display())));
            }
            let ids: HashSet<&str> = mine.iter().map(|j| j.id.as_str()).collect();
            let id_col = t.column("id").expect("the header is this sweep's");
            for r in &t.rows {
                let id = &r.cells[id_col];
                if !ids.contains(id.as_str()) {
                    return Err(SweepError::Output(format!(
                        "{}: row of case {id} is not a case of this sweep",
                        table_path.display()
                    )));
                }
                done.insert(id.clone());
            }
            // Without a torn last row.
            write_atomic(&table_path, &t.to_csv()).map_err(|e| io(&table_path.display().to_string(), e))?;
        }
        let text = serde_json::to_string_pretty(&manifest).expect("a manifest is plain data");
        write_atomic(&manifest_path, &(text + "\n")).map_err(|e| io(&manifest_path.display().to_string(), e))?;
        Ok(mine.into_iter().filter(|j| !done.contains(&j.id)).collect())
    }

    /// Runs `jobs` on rayon's current pool, appending each finished job's
    /// row to `dir`'s table (prepared by [`Sweep::prepare`]) the moment it
    /// is complete; with `keep_timeseries` each run's time series goes to
    /// `dir/timeseries/case-CCCCC-rRRRR.csv`. `done` is called after each
    /// row with the job and whether it failed. A job cancelled by `cancel`
    /// gets no row. Returns the number of rows written; the error is one of
    /// writing the table.
    pub fn run(
        &self,
        dir: &Path,
        jobs: &[&Job],
        keep_timeseries: bool,
        cancel: &CancelToken,
        done: &(dyn Fn(&Job, bool) + Sync),
    ) -> Result<usize, SweepError> {
        let table_path = dir.join(TABLE_FILE);
        let io = |e: std::io::Error| SweepError::Output(format!("{}: {e}", table_path.display()));
        let appender = Mutex::new(Appender::open(&table_path, &self.header()).map_err(io)?);
        let series = dir.join(TIMESERIES_DIR);
        if keep_timeseries {
            std::fs::create_dir_all(&series).map_err(|e| SweepError::Output(format!("{}: {e}", series.display())))?;
        }
        let written = AtomicUsize::new(0);
        let failure: Mutex<Option<SweepError>> = Mutex::new(None);
        jobs.par_iter().for_each(|job| {
            if cancel.is_cancelled() {
                return;
            }
            let sink =
                keep_timeseries.then(|| series.join(format!("case-{:05}-r{:04}.csv", job.case, job.realisation)));
            let outcome = self.attempt(job, sink.as_deref(), cancel);
            if cancel.is_cancelled() {
                return;
            }
            let row = self.row(job, &outcome);
            let pushed = appender.lock().unwrap_or_else(|p| p.into_inner()).push(&row);
            match pushed {
                Ok(()) => {
                    written.fetch_add(1, Ordering::Relaxed);
                    done(job, outcome.is_err());
                }
                Err(e) => {
                    // The table cannot take rows: stop the sweep.
                    failure.lock().unwrap_or_else(|p| p.into_inner()).get_or_insert(io(e));
                    cancel.cancel();
                }
            }
        });
        match failure.into_inner().unwrap_or_else(|p| p.into_inner()) {
            Some(e) => Err(e),
            None => Ok(written.into_inner()),
        }
    }

    /// One job's attempt, on its shared crane; `series`: the file to write
    /// its time series to.
    pub fn attempt(&self, job: &Job, series: Option<&Path>, cancel: &CancelToken) -> JobOutcome {
        let scenario = &self.cases[job.case].scenario;
        let crane = self.cranes.get(scenario)?;
        let seed = job.seed.unwrap_or(0);
        match series {
            None => lifts::attempt(crane, scenario, seed, cancel).map_err(|e| e.to_string()),
            Some(path) => {
                let what = |e: std::io::Error| format!("time series {}: {e}", path.display());
                let file = std::fs::File::create(path).map_err(what)?;
                let mut sink = CsvSink::new(std::io::BufWriter::new(file)).map_err(what)?;
                let a = lifts::attempt_into(crane, scenario, seed, cancel, &mut sink).map_err(|e| e.to_string())?;
                use std::io::Write as _;
                sink.finish().and_then(|mut w| w.flush()).map_err(what)?;
                Ok(a)
            }
        }
    }

    /// Ends a sweep in `dir`: the table rewritten sorted by case and
    /// realisation, and with two or more realisations the statistics.
    /// Returns the table.
    pub fn finish(&self, dir: &Path) -> Result<Table, SweepError> {
        finish_folder(dir, &self.keys(), self.realisations)
    }
}

fn finish_folder(dir: &Path, keys: &[String], realisations: usize) -> Result<Table, SweepError> {
    let table_path = dir.join(TABLE_FILE);
    let mut t = Table::read(&table_path).map_err(|e| SweepError::Output(e.to_string()))?;
    t.sort();
    let io = |p: &Path, e: std::io::Error| SweepError::Output(format!("{}: {e}", p.display()));
    write_atomic(&table_path, &t.to_csv()).map_err(|e| io(&table_path, e))?;
    if realisations > 1 {
        let p = dir.join(STATISTICS_FILE);
        write_atomic(&p, &t.statistics(keys)).map_err(|e| io(&p, e))?;
    }
    Ok(t)
}

/// A grid value as the table writes it: a string without its quotes, any
/// other value as TOML.
pub fn value_text(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

fn read_manifest(path: &Path) -> Result<Manifest, SweepError> {
    let text = std::fs::read_to_string(path).map_err(|e| SweepError::Output(format!("{}: {e}", path.display())))?;
    serde_json::from_str(&text)
        .map_err(|e| SweepError::Output(format!("{}: not a sweep's manifest: {e}", path.display())))
}

/// A sweep's folder as written: its manifest, its table and, with two or
/// more realisations, its statistics (if written: a sweep cancelled before
/// its end has none yet).
#[derive(Debug, Clone, PartialEq)]
pub struct Folder {
    /// `sweep.json`.
    pub manifest: Manifest,
    /// `sweep.csv` (a torn last line dropped).
    pub table: Table,
    /// `statistics.csv`, if there is one.
    pub statistics: Option<Table>,
}

impl Folder {
    /// The grid's keys, in the grid's order.
    pub fn keys(&self) -> Vec<String> {
        self.manifest.grid.iter().map(|(k, _)| k.clone()).collect()
    }

    /// Rows whose run failed numerically.
    pub fn failed(&self) -> usize {
        let Some(c) = self.table.column("status") else { return 0 };
        self.table.rows.iter().filter(|r| r.cells[c] == table::FAILED).count()
    }
}

/// Reads the sweep folder `dir` (a sweep run here, a shard, or a merge's
/// output) without running anything: its manifest, and its table, whose
/// header must be the manifest's.
pub fn open(dir: &Path) -> Result<Folder, SweepError> {
    let err = SweepError::Output;
    let manifest = read_manifest(&dir.join(MANIFEST_FILE))?;
    let table_path = dir.join(TABLE_FILE);
    let table = Table::read(&table_path).map_err(|e| err(e.to_string()))?;
    if table.header != manifest.header {
        return Err(err(format!("{}: its header is not the sweep's ({MANIFEST_FILE})", table_path.display())));
    }
    let stats_path = dir.join(STATISTICS_FILE);
    let statistics = if manifest.realisations > 1 && stats_path.exists() {
        Some(Table::read(&stats_path).map_err(|e| err(e.to_string()))?)
    } else {
        None
    };
    Ok(Folder { manifest, table, statistics })
}

/// Writes `text` to `path` through a temporary file beside it and a
/// rename, so that the file is either the old one or the new one whole.
fn write_atomic(path: &Path, text: &str) -> std::io::Result<()> {
    let tmp = path.with_extension(format!("tmp-{}", std::process::id()));
    std::fs::write(&tmp, text)?;
    std::fs::rename(&tmp, path).inspect_err(|_| {
        let _ = std::fs::remove_file(&tmp);
    })
}

/// What [`merge`] made.
#[derive(Debug, Clone, PartialEq)]
pub struct MergeReport {
    /// Rows of the merged table.
    pub rows: usize,
    /// Jobs of the whole sweep.
    pub jobs: usize,
    /// Rows taken more than once (the same case in two folders, with the
    /// same cells).
    pub duplicates: usize,
}

impl MergeReport {
    /// Jobs of the sweep without a row.
    pub fn missing(&self) -> usize {
        self.jobs - self.rows
    }
}

/// Merges the sweep folders `dirs` (shards, or parts of one sweep run on
/// several machines) into `out`: the manifests must describe one sweep,
/// the rows are taken once each (a case found twice must have the same
/// cells), and the table is written sorted by case and realisation, with
/// the statistics, as one machine would have written it.
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<MergeReport, SweepError> {
    let err = SweepError::Output;
    let first = dirs.first().ok_or_else(|| err("no folders to merge".into()))?;
    let manifest = read_manifest(&first.join(MANIFEST_FILE))?;
    let mut merged = Table { header: manifest.header.clone(), rows: Vec::new() };
    let mut seen: HashMap<String, (PathBuf, Row)> = HashMap::new();
    let mut duplicates = 0;
    for d in dirs {
        let m = read_manifest(&d.join(MANIFEST_FILE))?;
        if !m.same_sweep(&manifest) {
            return Err(err(format!(
                "{} is another sweep than {} (scenario, grid, realisations or offcrane version differ)",
                d.display(),
                first.display()
            )));
        }
        let t = Table::read(&d.join(TABLE_FILE)).map_err(|e| err(e.to_string()))?;
        if t.header != manifest.header {
            return Err(err(format!("{}: its header is not the sweep's", d.join(TABLE_FILE).display())));
        }
        let id_col = t
            .column("id")
            .ok_or_else(|| err(format!("{}: the header has no id column", d.join(MANIFEST_FILE).display())))?;
        for r in t.rows {
            let id = r.cells[id_col].clone();
            match seen.get(&id) {
                Some((from, other)) if *other != r => {
                    return Err(err(format!(
                        "case {id} differs between {} and {}",
                        from.display(),
                        d.join(TABLE_FILE).display()
                    )));
                }
                Some(_) => duplicates += 1,
                None => {
                    seen.insert(id, (d.join(TABLE_FILE), r.clone()));
                    merged.rows.push(r);
                }
            }
        }
    }
    merged.sort();
    let io = |p: &Path, e: std::io::Error| err(format!("{}: {e}", p.display()));
    std::fs::create_dir_all(out).map_err(|e| io(out, e))?;
    let table_path = out.join(TABLE_FILE);
    write_atomic(&table_path, &merged.to_csv()).map_err(|e| io(&table_path, e))?;
    let m = Manifest { shard: None, ..manifest.clone() };
    let mp = out.join(MANIFEST_FILE);
    write_atomic(&mp, &(serde_json::to_string_pretty(&m).expect("plain data") + "\n")).map_err(|e| io(&mp, e))?;
    let keys: Vec<String> = manifest.grid.iter().map(|(k, _)| k.clone()).collect();
    finish_folder(out, &keys, manifest.realisations)?;
    Ok(MergeReport { rows: merged.rows.len(), jobs: manifest.jobs, duplicates })
}
