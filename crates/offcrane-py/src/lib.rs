//! `offcrane._offcrane`: the Python bindings of the offcrane library, the
//! extension module that the package `offcrane` (python/offcrane) wraps.
//!
//! The module is thin. Scenarios are read and checked by the library's
//! reader, with its messages, and edited by the dotted keys of `offcrane
//! sweep` (`studies::sweep::expand_study`). Runs are the library's
//! `Simulation`, stepped with the interpreter released (`Python::detach`),
//! so that runs on several Python threads run in parallel. Between slices
//! of at most [`SLICE`] of wall time the interpreter is taken back to
//! check for signals, so Ctrl-C (`KeyboardInterrupt`) stops a run within
//! one slice and leaves a `Simulation` usable. Time series come back as
//! numpy arrays filled in Rust, one per column of `offcrane::COLUMNS`,
//! without a Python object per sample.

use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use numpy::{IntoPyArray, PyArray1};
use pyo3::exceptions::{PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString};

use offcrane::scenario::{parse_scenario, read_text, to_toml, CaseTable};
use offcrane::simulate::{Progress, SampleSink, Thinned};
use offcrane::studies::sweep::{self, SweepError};
use offcrane::{CancelToken, NoSamples, RunOutput, RunStatus, Sample, Scenario, Simulation, COLUMNS};

pyo3::create_exception!(
    _offcrane,
    ScenarioError,
    PyValueError,
    "A scenario the library refuses: its message is the CLI's one line; `file`, `key` (a dotted key, or None), \
     `line` (1-based, or None) and `rule` (what is wrong) name the place and the rule."
);
pyo3::create_exception!(
    _offcrane,
    SimulationError,
    PyRuntimeError,
    "A run that could not be made or went on: no static equilibrium, a blow-up (with the time and the state), \
     a step too small. `t` is the simulated time reached, s (None before the start)."
);

/// The longest wall time a run computes without looking at the
/// interpreter's signals: Ctrl-C stops a run within it.
const SLICE: Duration = Duration::from_millis(50);

/// A `ScenarioError` from the library's.
fn scenario_error(py: Python<'_>, e: &offcrane::scenario::ScenarioError) -> PyErr {
    let err = ScenarioError::new_err(e.to_string());
    let value = err.value(py);
    let _ = value.setattr("file", e.file.display().to_string());
    let _ = value.setattr("key", e.field.clone());
    let _ = value.setattr("line", e.line);
    let _ = value.setattr("rule", e.message.clone());
    err
}

/// A `ScenarioError` of a message without a place in a file (a dotted key
/// of `with_values` the grid refuses, for instance), with `key` if known.
fn scenario_message(py: Python<'_>, file: &Path, key: Option<&str>, message: String) -> PyErr {
    let err = ScenarioError::new_err(message.clone());
    let value = err.value(py);
    let _ = value.setattr("file", file.display().to_string());
    let _ = value.setattr("key", key.map(str::to_owned));
    let _ = value.setattr("line", None::<usize>);
    let _ = value.setattr("rule", message);
    err
}

/// The library's error as the Python exception of its kind.
fn library_error(py: Python<'_>, e: &offcrane::Error, t: Option<f64>) -> PyErr {
    match e {
        offcrane::Error::Scenario(s) => scenario_error(py, s),
        other => {
            let err = SimulationError::new_err(other.to_string());
            let _ = err.value(py).setattr("t", t);
            err
        }
    }
}

/// A TOML value as the Python object a user expects: a dict, a list, a
/// float, an int, a bool or a str (a date as its text).
fn toml_to_py<'py>(py: Python<'py>, v: &toml::Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        toml::Value::String(s) => PyString::new(py, s).into_any(),
        toml::Value::Integer(i) => i.into_pyobject(py)?.into_any(),
        toml::Value::Float(f) => PyFloat::new(py, *f).into_any(),
        toml::Value::Boolean(b) => PyBool::new(py, *b).to_owned().into_any(),
        toml::Value::Datetime(d) => PyString::new(py, &d.to_string()).into_any(),
        toml::Value::Array(a) => {
            let list = PyList::empty(py);
            for x in a {
                list.append(toml_to_py(py, x)?)?;
            }
            list.into_any()
        }
        toml::Value::Table(t) => table_to_py(py, t)?.into_any(),
    })
}

fn table_to_py<'py>(py: Python<'py>, t: &toml::Table) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (k, v) in t {
        d.set_item(k, toml_to_py(py, v)?)?;
    }
    Ok(d)
}

/// A Python value as TOML: a dict (str keys), a list or tuple, a bool, an
/// int, a float (numpy's too, by `float()`), a str; what `path` names, in
/// the error.
fn py_to_toml(v: &Bound<'_, PyAny>, path: &str) -> Result<toml::Value, String> {
    if v.is_instance_of::<PyBool>() {
        return Ok(toml::Value::Boolean(v.extract::<bool>().map_err(|e| e.to_string())?));
    }
    if v.is_instance_of::<PyInt>() {
        return v.extract::<i64>().map(toml::Value::Integer).map_err(|_| format!("{path}: the integer is too large"));
    }
    if let Ok(s) = v.cast::<PyString>() {
        return Ok(toml::Value::String(s.to_string()));
    }
    if let Ok(d) = v.cast::<PyDict>() {
        let mut t = toml::Table::new();
        for (k, x) in d.iter() {
            let key: String = k.extract().map_err(|_| format!("{path}: a key that is not a str"))?;
            let inner = if path.is_empty() { key.clone() } else { format!("{path}.{key}") };
            t.insert(key, py_to_toml(&x, &inner)?);
        }
        return Ok(toml::Value::Table(t));
    }
    if v.is_instance_of::<PyList>() || v.is_instance_of::<pyo3::types::PyTuple>() {
        return v
            .try_iter()
            .map_err(|e| format!("{path}: {e}"))?
            .enumerate()
            .map(|(i, x)| py_to_toml(&x.map_err(|e| format!("{path}[{i}]: {e}"))?, &format!("{path}[{i}]")))
            .collect::<Result<_, _>>()
            .map(toml::Value::Array);
    }
    match v.extract::<f64>() {
        Ok(f) => Ok(toml::Value::Float(f)),
        Err(_) => Err(format!(
            "{path}: {} is not a TOML value (dict, list, bool, int, float or str)",
            v.get_type().name().map(|n| n.to_string()).unwrap_or_default()
        )),
    }
}

/// A JSON value (a summary) as Python objects.
fn json_to_py<'py>(py: Python<'py>, v: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        serde_json::Value::Null => py.None().into_bound(py),
        serde_json::Value::Bool(b) => PyBool::new(py, *b).to_owned().into_any(),
        serde_json::Value::Number(n) => match (n.as_i64(), n.as_u64()) {
            (Some(i), _) => i.into_pyobject(py)?.into_any(),
            (None, Some(u)) => u.into_pyobject(py)?.into_any(),
            _ => PyFloat::new(py, n.as_f64().unwrap_or(f64::NAN)).into_any(),
        },
        serde_json::Value::String(s) => PyString::new(py, s).into_any(),
        serde_json::Value::Array(a) => {
            let list = PyList::empty(py);
            for x in a {
                list.append(json_to_py(py, x)?)?;
            }
            list.into_any()
        }
        serde_json::Value::Object(m) => {
            let d = PyDict::new(py);
            for (k, x) in m {
                d.set_item(k, json_to_py(py, x)?)?;
            }
            d.into_any()
        }
    })
}

/// A scenario: a load case and its crane, checked by the library's reader
/// (SI units; docs/scenario.md gives every key), with the case file's keys
/// as given, on which `with_values` sets dotted keys.
#[pyclass(module = "offcrane", name = "Scenario", frozen)]
struct PyScenario {
    /// The case file's keys as given, at the file's path.
    case: CaseTable,
    /// The validated case and crane.
    scenario: Scenario,
    /// The reader's warnings.
    warnings: Vec<String>,
}

impl PyScenario {
    /// The scenario of `case`, read and checked by the library.
    fn of(py: Python<'_>, case: CaseTable) -> PyResult<PyScenario> {
        let loaded = case.scenario().map_err(|e| scenario_error(py, &e))?;
        Ok(PyScenario { case, scenario: loaded.scenario, warnings: loaded.warnings })
    }

    /// The scenario of the case file's text `text` standing at `path`,
    /// read by the library from that text (so that a message's line is
    /// the text's line, as the CLI gives it).
    fn of_text(py: Python<'_>, text: &str, path: &Path) -> PyResult<PyScenario> {
        let case = CaseTable::parse(text, path).map_err(|e| scenario_error(py, &e))?;
        let loaded = parse_scenario(text, path).map_err(|e| scenario_error(py, &e))?;
        Ok(PyScenario { case, scenario: loaded.scenario, warnings: loaded.warnings })
    }
}

/// The path a case given as text stands at: `<string>` in `base_dir`
/// (the current folder by default), whose files it names are found from.
fn text_path(base_dir: Option<PathBuf>) -> PathBuf {
    base_dir.unwrap_or_else(|| PathBuf::from(".")).join("<string>")
}

#[pymethods]
impl PyScenario {
    /// The case in TOML text `text`, the files it names (a crane file, RAO
    /// tables, a wave record) found from `base_dir` (default: the current
    /// folder). Raises ScenarioError with the reader's message.
    #[staticmethod]
    #[pyo3(signature = (text, base_dir = None))]
    fn from_toml(py: Python<'_>, text: &str, base_dir: Option<PathBuf>) -> PyResult<PyScenario> {
        PyScenario::of_text(py, text, &text_path(base_dir))
    }

    /// The case as a dict of its keys (every key written out, the crane
    /// under "crane"; `to_toml`'s text as Python objects).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let table: toml::Table = toml::from_str(&to_toml(&self.scenario))
            .map_err(|e| PyRuntimeError::new_err(format!("to_toml wrote TOML that does not read back: {e}")))?;
        table_to_py(py, &table)
    }

    /// The case of the dict `d` (as `to_dict` gives it, or a case file's
    /// keys), its files found from `base_dir`.
    #[staticmethod]
    #[pyo3(signature = (d, base_dir = None))]
    fn from_dict(py: Python<'_>, d: &Bound<'_, PyDict>, base_dir: Option<PathBuf>) -> PyResult<PyScenario> {
        let path = text_path(base_dir);
        let table = match py_to_toml(d.as_any(), "") {
            Ok(toml::Value::Table(t)) => t,
            Ok(_) => return Err(PyTypeError::new_err("from_dict: a dict is needed")),
            Err(m) => return Err(scenario_message(py, &path, None, m)),
        };
        PyScenario::of(py, CaseTable { table, path })
    }

    /// The case as a TOML file with every key written out, the crane
    /// inline (`offcrane check --resolved` prints the same); the files it
    /// names by absolute path.
    fn to_toml(&self) -> String {
        to_toml(&self.scenario)
    }

    /// A new scenario with the dotted keys of `values` set, as `offcrane
    /// sweep --grid KEY=V` sets them (`{"sea.hs_m": 2.0,
    /// "crane.shock_absorber.s1_N": 8e4}`), read and checked again; a value
    /// the reader refuses raises ScenarioError naming its key.
    fn with_values(&self, py: Python<'_>, values: &Bound<'_, PyDict>) -> PyResult<PyScenario> {
        let mut set = Vec::new();
        for (k, v) in values.iter() {
            let key: String = k.extract().map_err(|_| PyTypeError::new_err("with_values: keys are dotted str keys"))?;
            let value = py_to_toml(&v, &key).map_err(|m| scenario_message(py, &self.case.path, Some(&key), m))?;
            set.push((key, value));
        }
        let (case, one) = sweep::with_values(&self.case, &set).map_err(|e| {
            let key = match &e {
                SweepError::Value { key, .. } | SweepError::Key { key, .. } => Some(key.clone()),
                _ => None,
            };
            scenario_message(py, &self.case.path, key.as_deref(), e.to_string())
        })?;
        Ok(PyScenario { case, scenario: one.scenario, warnings: one.warnings })
    }

    /// The case's name.
    #[getter]
    fn name(&self) -> String {
        self.scenario.case.name.clone()
    }

    /// The case's description.
    #[getter]
    fn description(&self) -> String {
        self.scenario.case.description.clone()
    }

    /// The case file's path (or `<string>` in the base folder for a case
    /// given as text).
    #[getter]
    fn file(&self) -> String {
        self.case.path.display().to_string()
    }

    /// The reader's warnings: admissible but doubtful settings, one line each.
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.warnings.clone()
    }

    /// The run's end time, s.
    #[getter]
    fn t_end(&self) -> f64 {
        self.scenario.case.run.t_end
    }

    fn __repr__(&self) -> String {
        format!("Scenario({:?}, file={:?})", self.scenario.case.name, self.case.path.display().to_string())
    }
}

/// Reads the case file `path` (and the crane file and data files it names)
/// and checks it; raises ScenarioError with the reader's message.
#[pyfunction]
fn load(py: Python<'_>, path: PathBuf) -> PyResult<PyScenario> {
    let text = read_text(&path, "case file").map_err(|e| scenario_error(py, &e))?;
    PyScenario::of_text(py, &text, &path)
}

/// What a run keeps of its time series.
enum Keep {
    /// Every output sample (the case's `output_interval_s`).
    All(Vec<Sample>),
    /// One sample per interval, s.
    Thinned(Thinned<Vec<Sample>>),
    /// None.
    Nothing(NoSamples),
}

impl Keep {
    /// The time series asked by `timeseries`: True (every output sample),
    /// False (none) or an interval in s.
    fn of(timeseries: &Bound<'_, PyAny>) -> PyResult<Keep> {
        if let Ok(b) = timeseries.cast::<PyBool>() {
            return Ok(if b.is_true() { Keep::All(Vec::new()) } else { Keep::Nothing(NoSamples) });
        }
        match timeseries.extract::<f64>() {
            Ok(dt) if dt.is_finite() && dt > 0.0 => Ok(Keep::Thinned(Thinned::new(dt, Vec::new()))),
            _ => Err(PyValueError::new_err(format!(
                "timeseries: True, False or an interval in s (a positive number), got {timeseries}"
            ))),
        }
    }

    fn sink(&mut self) -> &mut (dyn SampleSink + Send) {
        match self {
            Keep::All(v) => v,
            Keep::Thinned(t) => t,
            Keep::Nothing(n) => n,
        }
    }

    fn samples(self) -> Vec<Sample> {
        match self {
            Keep::All(v) => v,
            Keep::Thinned(t) => t.inner,
            Keep::Nothing(_) => Vec::new(),
        }
    }
}

/// Steps `sim` with the interpreter released for at most [`SLICE`] at a
/// time, checking for signals between the slices, until it is done or
/// `until` (s) is reached: a `KeyboardInterrupt` comes back as the error,
/// the simulation left at the end of its last step.
fn drive(py: Python<'_>, sim: &mut Simulation, sink: &mut (dyn SampleSink + Send), until: f64) -> PyResult<Progress> {
    loop {
        let slice = py.detach(|| -> Result<(Progress, bool), offcrane::Error> {
            let start = Instant::now();
            let mut p = sim.progress();
            while !p.is_done() && sim.t() < until {
                p = sim.step(sink)?;
                if start.elapsed() >= SLICE {
                    return Ok((p, false));
                }
            }
            Ok((p, true))
        });
        match slice {
            Ok((p, true)) => return Ok(p),
            Ok((_, false)) => py.check_signals()?,
            Err(e) => return Err(library_error(py, &e, Some(sim.t()))),
        }
    }
}

/// A finished run for Python: the summary as a dict (summary.json's keys
/// and values), the time series as numpy arrays by column, the events,
/// the status.
fn run_output<'py>(py: Python<'py>, out: &RunOutput, samples: &[Sample]) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let summary = serde_json::to_value(&out.summary).map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    d.set_item("summary", json_to_py(py, &summary)?)?;
    d.set_item("timeseries", series(py, samples)?)?;
    d.set_item("events", events(py, &out.log)?)?;
    d.set_item(
        "status",
        match out.status {
            RunStatus::Completed => "completed".to_owned(),
            RunStatus::Cancelled { t_s } => format!("cancelled at {t_s} s"),
            RunStatus::Failed { t_s } => format!("failed at {t_s} s"),
        },
    )?;
    Ok(d)
}

/// The samples as a numpy array per column of `COLUMNS`, filled in Rust.
fn series<'py>(py: Python<'py>, samples: &[Sample]) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for c in COLUMNS.iter() {
        let column: Vec<f64> = samples.iter().map(c.value).collect();
        d.set_item(c.name, column.into_pyarray(py))?;
    }
    Ok(d)
}

/// The run's events as (time s, what) tuples in time order.
fn events<'py>(py: Python<'py>, log: &offcrane::model::EventLog) -> PyResult<Bound<'py, PyList>> {
    let mut e: Vec<(f64, String)> = Vec::new();
    if let Some(t) = log.first_taut {
        e.push((t, "hoist rope taut".into()));
    }
    e.extend(log.slack.iter().map(|&t| (t, "hoist rope slack".to_owned())));
    e.extend(log.lift_offs.iter().map(|&t| (t, "lift-off".to_owned())));
    e.extend(log.landings.iter().map(|l| (l.t_s, format!("landing at {} m/s", l.relative_speed_m_s))));
    e.extend(log.bottoming.iter().map(|&t| (t, "shock absorber bottomed out".to_owned())));
    if let Some(tb) = &log.two_block {
        e.push((tb.t_s, "anti-two-block trip".to_owned()));
    }
    e.sort_by(|a, b| a.0.total_cmp(&b.0));
    PyList::new(py, e)
}

/// Runs `scenario` to its end and returns a dict: `summary` (summary.json's
/// keys and values), `timeseries` (a numpy array per column of COLUMNS:
/// every output sample with True, none with False, or one per interval in
/// s), `events` and `status`. The package's `offcrane.run` wraps it.
#[pyfunction]
#[pyo3(signature = (scenario, timeseries))]
fn run<'py>(py: Python<'py>, scenario: &PyScenario, timeseries: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyDict>> {
    let mut keep = Keep::of(timeseries)?;
    let mut sim = Simulation::new(&scenario.scenario).map_err(|e| library_error(py, &e, None))?;
    drive(py, &mut sim, keep.sink(), f64::INFINITY)?;
    let out = sim.finish();
    let samples = keep.samples();
    run_output(py, &out, &samples)
}

/// One run that Python steps: `step()`, `advance_to(t)`, `run_to_end()`;
/// `t`, `state`, `summary` between them; `cancel()` from any thread.
#[pyclass(module = "offcrane", name = "Simulation", frozen)]
struct PySimulation {
    sim: Mutex<Option<Simulation>>,
    samples: Mutex<Vec<Sample>>,
    cancel: CancelToken,
}

/// Locks `m`, waiting with the interpreter released: another thread may
/// hold the lock while it steps the run, and it needs the interpreter back
/// between its slices (to check for signals) before it lets go.
fn lock<'a, T>(py: Python<'_>, m: &'a Mutex<T>) -> PyResult<std::sync::MutexGuard<'a, T>> {
    loop {
        match m.try_lock() {
            Ok(guard) => return Ok(guard),
            Err(std::sync::TryLockError::WouldBlock) => py.detach(|| std::thread::sleep(Duration::from_millis(1))),
            Err(std::sync::TryLockError::Poisoned(_)) => {
                return Err(PyRuntimeError::new_err("the simulation's lock is poisoned (a panic in a step)"))
            }
        }
    }
}

impl PySimulation {
    /// Calls `f` on the run (locked; [`lock`]), or says that it is over.
    fn with<T>(&self, py: Python<'_>, f: impl FnOnce(&mut Simulation) -> PyResult<T>) -> PyResult<T> {
        let mut guard = lock(py, &self.sim)?;
        match guard.as_mut() {
            Some(sim) => f(sim),
            None => Err(PyRuntimeError::new_err("the run is over: run_to_end() returned its results")),
        }
    }
}

#[pymethods]
impl PySimulation {
    /// A run of `scenario` from its static equilibrium (raises
    /// SimulationError when there is none).
    #[new]
    fn new(py: Python<'_>, scenario: &PyScenario) -> PyResult<PySimulation> {
        let sim = Simulation::new(&scenario.scenario).map_err(|e| library_error(py, &e, None))?;
        let cancel = sim.cancel_token();
        Ok(PySimulation { sim: Mutex::new(Some(sim)), samples: Mutex::new(Vec::new()), cancel })
    }

    /// One integration step (accepted or rejected); its output samples are
    /// kept. Returns whether the run is over.
    fn step(&self, py: Python<'_>) -> PyResult<bool> {
        let mut guard = lock(py, &self.samples)?;
        let samples: &mut Vec<Sample> = &mut guard;
        self.with(py, |sim| {
            let p = py.detach(|| sim.step(samples)).map_err(|e| library_error(py, &e, Some(sim.t())))?;
            Ok(p.is_done())
        })
    }

    /// Steps until the simulated time reaches `t` s (the last step may pass
    /// it) or the run ends; Ctrl-C stops it within 50 ms, the simulation
    /// usable. Returns whether the run is over.
    fn advance_to(&self, py: Python<'_>, t: f64) -> PyResult<bool> {
        let mut samples = lock(py, &self.samples)?;
        self.with(py, |sim| drive(py, sim, &mut *samples, t).map(|p| p.is_done()))
    }

    /// Steps to the end and returns the run as `offcrane.run` does (the
    /// samples kept since the start); the simulation is then over.
    fn run_to_end<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let mut samples = lock(py, &self.samples)?;
        self.with(py, |sim| drive(py, sim, &mut *samples, f64::INFINITY).map(|_| ()))?;
        let mut guard = lock(py, &self.sim)?;
        let sim = guard.take().ok_or_else(|| PyRuntimeError::new_err("the run is over"))?;
        let out = sim.finish();
        run_output(py, &out, &std::mem::take(&mut *samples))
    }

    /// Asks the run to stop at the end of the step in progress (from any
    /// thread); the run is then over, cancelled.
    fn cancel(&self) {
        self.cancel.cancel();
    }

    /// The simulated time, s.
    #[getter]
    fn t(&self, py: Python<'_>) -> PyResult<f64> {
        self.with(py, |sim| Ok(sim.t()))
    }

    /// The end time, s.
    #[getter]
    fn t_end(&self, py: Python<'_>) -> PyResult<f64> {
        self.with(py, |sim| Ok(sim.t_end()))
    }

    /// The state y = [q, q̇] (generalised coordinates, SI, then their rates).
    #[getter]
    fn state<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        self.with(py, |sim| Ok(sim.state().to_vec().into_pyarray(py)))
    }

    /// The summary so far (summary.json's keys).
    #[getter]
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.with(py, |sim| {
            let v = serde_json::to_value(sim.summary()).map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
            json_to_py(py, &v)
        })
    }

    /// The samples kept so far, a numpy array per column.
    fn timeseries<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        series(py, &lock(py, &self.samples)?)
    }
}

/// Runs `work` on a thread of its own while this thread waits with the
/// interpreter released, waking every [`SLICE`] to check for signals: on
/// Ctrl-C, `cancel` is cancelled, the work is waited for (it stops within
/// one integration step) and the `KeyboardInterrupt` comes back.
fn blocking<T: Send>(py: Python<'_>, cancel: &CancelToken, work: impl FnOnce() -> T + Send) -> PyResult<T> {
    std::thread::scope(|scope| {
        let (tx, rx) = std::sync::mpsc::channel();
        let handle = scope.spawn(move || {
            let _ = tx.send(work());
        });
        let mut rx = rx;
        loop {
            // The receiver is moved through the released section and back
            // (a `&Receiver` is not `Send`).
            let (back, got) = py.detach(move || {
                let got = rx.recv_timeout(SLICE);
                (rx, got)
            });
            rx = back;
            match got {
                Ok(v) => {
                    let _ = handle.join();
                    return Ok(v);
                }
                Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {
                    if let Err(e) = py.check_signals() {
                        cancel.cancel();
                        py.detach(|| {
                            let _ = handle.join();
                        });
                        return Err(e);
                    }
                }
                Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => {
                    let _ = handle.join();
                    return Err(PyRuntimeError::new_err("the work stopped without a result (a panic)"));
                }
            }
        }
    })
}

/// Calls the Python callable `progress(done, total)` (from any thread;
/// an exception it raises is printed and otherwise ignored).
fn report(progress: Option<&Py<PyAny>>, done: usize, total: usize) {
    if let Some(f) = progress {
        Python::attach(|py| {
            if let Err(e) = f.call1(py, (done, total)) {
                e.print(py);
            }
        });
    }
}

/// `n` lift attempts of a case in a sea state (seeds from its `sea.seed`
/// on; a wave record's consecutive windows), in parallel on `threads`
/// threads (default: all cores), as `offcrane run --realisations N`:
/// returns a dict with `realisations` (a numpy array per column of
/// `realisations.csv`, NaN for an empty cell), `seeds`, `errors` ((seed,
/// message) of the failed attempts) and `statistics` (statistics.json's
/// keys). `progress(done, n)` is called as attempts finish.
#[pyfunction]
#[pyo3(signature = (scenario, n, percentiles = None, capacity_N = None, threads = None, progress = None))]
#[allow(non_snake_case)] // the unit suffix, as the CLI's --capacity-N
fn attempts<'py>(
    py: Python<'py>,
    scenario: &PyScenario,
    n: usize,
    percentiles: Option<Vec<f64>>,
    capacity_N: Option<f64>,
    threads: Option<usize>,
    progress: Option<Py<PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    use offcrane::studies::lifts;
    if scenario.scenario.case.sea.is_none() {
        return Err(PyValueError::new_err(format!(
            "{}: attempts need a [sea] table in the case (each attempt is one seed of its sea state)",
            scenario.case.path.display()
        )));
    }
    if !(1..=1_000_000).contains(&n) {
        return Err(PyValueError::new_err(format!("n: from 1 to 1000000 attempts, got {n}")));
    }
    let at = percentiles.unwrap_or_else(|| lifts::PERCENTILES.to_vec());
    if let Some(p) = at.iter().find(|p| !(p.is_finite() && **p > 0.0 && **p < 100.0)) {
        return Err(PyValueError::new_err(format!("percentiles: each must lie strictly between 0 and 100, got {p}")));
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
        .map_err(|e| PyRuntimeError::new_err(format!("threads: {e}")))?;
    let cancel = CancelToken::new();
    let sc = &scenario.scenario;
    let progress = progress.as_ref();
    let outcomes =
        blocking(py, &cancel, || pool.install(|| lifts::attempts(sc, n, &cancel, &|done| report(progress, done, n))))?
            .map_err(|e| library_error(py, &e, None))?;
    let stats = lifts::LiftStatistics::of(&outcomes, &at, capacity_N);
    let d = PyDict::new(py);
    let table = PyDict::new(py);
    let ok: Vec<&lifts::LiftAttempt> = outcomes.iter().filter_map(|o| o.as_ref().ok()).collect();
    for c in lifts::REALISATION_COLUMNS.iter() {
        let column: Vec<f64> = ok.iter().map(|a| (c.value)(a).parse::<f64>().unwrap_or(f64::NAN)).collect();
        table.set_item(c.quantity.name, column.into_pyarray(py))?;
    }
    d.set_item("realisations", table)?;
    d.set_item("seeds", ok.iter().map(|a| a.seed).collect::<Vec<u64>>().into_pyarray(py))?;
    let errors: Vec<(u64, String)> = outcomes.iter().filter_map(|o| o.as_ref().err().cloned()).collect();
    d.set_item("errors", errors)?;
    let v = serde_json::to_value(&stats).map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    d.set_item("statistics", json_to_py(py, &v)?)?;
    Ok(d)
}

/// The design standards' figures for the case's crane and load at the
/// significant wave height `hs` (m; default: the case's sea state's), as
/// `offcrane standards SCENARIO --json` prints them: EN 13852-1's and API
/// 2C's deck velocity, minimum hoisting speed, relative velocity and
/// dynamic coefficient, with the hook stiffness from the model, each
/// coefficient with its source (docs/standards.md). With `simulate`, the
/// run's own dynamic factor beside them.
#[pyfunction]
#[pyo3(signature = (scenario, hs = None, simulate = false))]
fn standards<'py>(
    py: Python<'py>,
    scenario: &PyScenario,
    hs: Option<f64>,
    simulate: bool,
) -> PyResult<Bound<'py, PyAny>> {
    use offcrane::studies::standards as std_;
    let sc = &scenario.scenario;
    let file = scenario.case.path.display();
    let hs = match hs.or_else(|| sc.case.sea.as_ref().map(|s| s.state.hs)) {
        Some(h) => h,
        None => {
            return Err(PyValueError::new_err(
                "hs: the significant wave height in m is required (the scenario has no sea state)",
            ))
        }
    };
    let mut rep = py.detach(|| std_::report(sc, hs)).map_err(|e| PyValueError::new_err(format!("{file}: {e}")))?;
    if simulate {
        let out = py
            .detach(|| Simulation::new(sc).and_then(|s| s.run_to_end(&mut NoSamples, &mut |_| {})))
            .map_err(|e| library_error(py, &e, None))?;
        rep.simulated_dynamic_factor =
            Some(std_::simulated_dynamic_factor(&out.summary, sc.case.load.mass, sc.crane.gravity));
    }
    let v = serde_json::to_value(&rep).map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    json_to_py(py, &v)
}

/// The natural modes at the static equilibrium with the load hanging, as
/// `offcrane modes` computes them (`below_tip`: the hook's distance below
/// the boom tip, m; default: hanging at the deck's resting height):
/// a dict of `frequency_Hz`, `damping_ratio` and `omega_rad_s` (numpy
/// arrays, in ascending frequency), `shapes` (a 2-D array, one mode's
/// shape per row, over the model's coordinates), `below_tip_m` and
/// `coordinates` (their count).
#[pyfunction]
#[pyo3(signature = (scenario, below_tip = None))]
fn modes<'py>(py: Python<'py>, scenario: &PyScenario, below_tip: Option<f64>) -> PyResult<Bound<'py, PyDict>> {
    if let Some(b) = below_tip.filter(|b| !(b.is_finite() && *b > 0.0)) {
        return Err(PyValueError::new_err(format!("below_tip: must be a positive number of metres, got {b}")));
    }
    let sc = &scenario.scenario;
    let analysis = py
        .detach(|| offcrane::modes::ModalAnalysis::at_equilibrium(sc, below_tip))
        .map_err(|e| SimulationError::new_err(format!("{}: {e}", scenario.case.path.display())))?;
    let d = PyDict::new(py);
    let m = &analysis.modes;
    d.set_item("frequency_Hz", m.iter().map(|x| x.frequency_hz).collect::<Vec<_>>().into_pyarray(py))?;
    d.set_item("damping_ratio", m.iter().map(|x| x.damping_ratio).collect::<Vec<_>>().into_pyarray(py))?;
    d.set_item("omega_rad_s", m.iter().map(|x| x.omega).collect::<Vec<_>>().into_pyarray(py))?;
    let n = m.first().map_or(0, |x| x.shape.len());
    let flat: Vec<f64> = m.iter().flat_map(|x| x.shape.iter().copied()).collect();
    let shapes = numpy::ndarray::Array2::from_shape_vec((m.len(), n), flat)
        .map_err(|e| PyRuntimeError::new_err(format!("mode shapes: {e}")))?;
    d.set_item("shapes", shapes.into_pyarray(py))?;
    d.set_item("below_tip_m", analysis.below_tip)?;
    d.set_item("coordinates", analysis.coordinates.len())?;
    Ok(d)
}

/// The columns of the time series: name → (unit, description), in order.
fn columns<'py>(py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for c in COLUMNS.iter() {
        d.set_item(c.name, (c.unit, c.description))?;
    }
    Ok(d)
}

/// The shipped examples, built into the module: (file name, bytes).
const EXAMPLES: [(&str, &[u8]); 10] = [
    ("reference-crane.toml", include_bytes!("../../../examples/reference-crane.toml")),
    ("lc1.toml", include_bytes!("../../../examples/lc1.toml")),
    ("lc2.toml", include_bytes!("../../../examples/lc2.toml")),
    ("lc2-flexible.toml", include_bytes!("../../../examples/lc2-flexible.toml")),
    ("lc2-hanging.toml", include_bytes!("../../../examples/lc2-hanging.toml")),
    ("lc3.toml", include_bytes!("../../../examples/lc3.toml")),
    ("lc4.toml", include_bytes!("../../../examples/lc4.toml")),
    ("lc5-sea.toml", include_bytes!("../../../examples/lc5-sea.toml")),
    ("loadchart.toml", include_bytes!("../../../examples/loadchart.toml")),
    ("supply-vessel-80m.rao.csv", include_bytes!("../../../examples/supply-vessel-80m.rao.csv")),
];

/// Writes the shipped examples into the folder `dir` (created if missing;
/// a file already there with the same bytes is left alone) and returns
/// the file names. The package puts them in a cache folder of the user's
/// and loads them from there (`offcrane.example`).
#[pyfunction]
fn write_examples(dir: PathBuf) -> PyResult<Vec<&'static str>> {
    std::fs::create_dir_all(&dir)
        .map_err(|e| PyRuntimeError::new_err(format!("{}: cannot create the folder: {e}", dir.display())))?;
    for (name, bytes) in EXAMPLES {
        let path = dir.join(name);
        if std::fs::read(&path).is_ok_and(|b| b == bytes) {
            continue;
        }
        offcrane::output::write_file(&path, bytes).map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    }
    Ok(EXAMPLES.iter().map(|(n, _)| *n).collect())
}

/// The extension module.
#[pymodule]
fn _offcrane(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("ScenarioError", py.get_type::<ScenarioError>())?;
    m.add("SimulationError", py.get_type::<SimulationError>())?;
    m.add_class::<PyScenario>()?;
    m.add_class::<PySimulation>()?;
    m.add_function(wrap_pyfunction!(load, m)?)?;
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(write_examples, m)?)?;
    m.add_function(wrap_pyfunction!(attempts, m)?)?;
    m.add_function(wrap_pyfunction!(standards, m)?)?;
    m.add_function(wrap_pyfunction!(modes, m)?)?;
    m.add("COLUMNS", columns(py)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
