//! Scenario files from Python: the same parser, validation, errors and runs as the `tethys`
//! command line, with results as numpy arrays shaped samples × joints.

use crate::arrays::{Pair, Triple, finite, to_py};
use numpy::IntoPyArray;
use numpy::{PyArray1, PyArray2};
use pyo3::exceptions::{PyKeyError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use tethys_core::JointState;
use tethys_core::Vector;
use tethys_scenario::{
    RunOptions, RunOutput, Scenario as RustScenario, ScenarioError as RustError,
};
use tethys_sim::{Metrics, Sample, StopReason, state_names};

pyo3::create_exception!(
    tethys,
    ScenarioError,
    PyValueError,
    "A scenario that cannot be read, validated or run. `key` is the key path of the offending \
     value (for example `controllers[1].surface.lp`), or None."
);

/// A scenario error as a Python `tethys.ScenarioError` carrying the key path in `key`.
pub(crate) fn scenario_error(py: Python<'_>, e: &RustError) -> PyErr {
    let err = ScenarioError::new_err(e.to_string());
    let key = e.path().map(str::to_owned);
    // Setting an attribute on a fresh exception instance cannot fail in practice; if it does,
    // the error still carries the message.
    let _ = err.value(py).setattr("key", key);
    err
}

/// A Python value (dict, list, number, string, bool) as a TOML value.
fn to_toml(obj: &Bound<'_, PyAny>, path: &str) -> PyResult<toml::Value> {
    if obj.is_instance_of::<PyBool>() {
        return Ok(toml::Value::Boolean(obj.extract()?));
    }
    if obj.is_instance_of::<PyInt>() {
        let v: i64 = obj
            .extract()
            .map_err(|_| PyValueError::new_err(format!("`{path}`: integer out of range")))?;
        return Ok(toml::Value::Integer(v));
    }
    if obj.is_instance_of::<PyFloat>() {
        return Ok(toml::Value::Float(obj.extract()?));
    }
    if obj.is_instance_of::<PyString>() {
        return Ok(toml::Value::String(obj.extract()?));
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        let mut table = toml::map::Map::new();
        for (k, v) in d.iter() {
            let key: String = k
                .extract()
                .map_err(|_| PyTypeError::new_err(format!("`{path}`: keys must be strings")))?;
            let child = if path.is_empty() {
                key.clone()
            } else {
                format!("{path}.{key}")
            };
            table.insert(key, to_toml(&v, &child)?);
        }
        return Ok(toml::Value::Table(table));
    }
    if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() {
        let items = obj
            .try_iter()?
            .enumerate()
            .map(|(i, v)| to_toml(&v?, &format!("{path}[{i}]")))
            .collect::<PyResult<Vec<_>>>()?;
        return Ok(toml::Value::Array(items));
    }
    // numpy scalars and arrays: through their Python equivalents.
    if obj.hasattr("tolist")? {
        return to_toml(&obj.call_method0("tolist")?, path);
    }
    Err(PyTypeError::new_err(format!(
        "`{path}`: unsupported value of type {}",
        obj.get_type().name()?
    )))
}

/// A full experiment on the paper's arm: plant, nominal model, observer, controllers, reference,
/// disturbance, sensor, timing and initial state (see `docs/scenarios.md` for every key).
#[pyclass(module = "tethys", frozen)]
#[derive(Clone)]
pub(crate) struct Scenario {
    pub(crate) inner: RustScenario,
}

#[pymethods]
impl Scenario {
    /// Reads and validates a scenario file (TOML).
    #[staticmethod]
    fn from_file(py: Python<'_>, path: std::path::PathBuf) -> PyResult<Self> {
        RustScenario::from_file(&path)
            .map(|inner| Self { inner })
            .map_err(|e| scenario_error(py, &e))
    }

    /// Reads and validates a scenario from TOML text.
    #[staticmethod]
    fn from_toml(py: Python<'_>, text: &str) -> PyResult<Self> {
        RustScenario::from_toml_str(text)
            .map(|inner| Self { inner })
            .map_err(|e| scenario_error(py, &e))
    }

    /// Reads and validates a scenario from a dict with the keys of a scenario file, e.g.
    /// `{"timing": {"t_end": 5, "ts": 0.01}, "reference": {"kind": "paper"},
    ///   "controllers": [{"kind": "cnft-asta"}]}`.
    #[staticmethod]
    fn from_dict(py: Python<'_>, data: &Bound<'_, PyDict>) -> PyResult<Self> {
        let value = to_toml(data.as_any(), "")?;
        let text = toml::to_string(&value)
            .map_err(|e| ScenarioError::new_err(format!("cannot write the dict as TOML: {e}")))?;
        Self::from_toml(py, &text)
    }

    /// The reproduction scenario of Table 2 (NOTES 22).
    #[staticmethod]
    fn paper() -> Self {
        Self {
            inner: RustScenario::paper(),
        }
    }

    /// A copy with numeric keys replaced, e.g. `{"timing.t_end": 5, "nominal.mass_factor": 0.8}`,
    /// checked as the command line's `--set` is.
    fn with_overrides(&self, py: Python<'_>, overrides: &Bound<'_, PyDict>) -> PyResult<Self> {
        let mut pairs = Vec::new();
        for (k, v) in overrides.iter() {
            let key: String = k.extract()?;
            let value: f64 = v
                .extract()
                .map_err(|_| PyValueError::new_err(format!("override `{key}` must be a number")))?;
            pairs.push((key, value));
        }
        self.inner
            .with_overrides(pairs.iter().map(|(k, v)| (k.as_str(), *v)))
            .map(|inner| Self { inner })
            .map_err(|e| scenario_error(py, &e))
    }

    /// The scenario's name, if it has one.
    #[getter]
    fn name(&self) -> Option<String> {
        self.inner.name.clone()
    }

    /// The controller names, in order.
    #[getter]
    fn controllers(&self) -> Vec<String> {
        self.inner
            .controller_names()
            .into_iter()
            .map(str::to_owned)
            .collect()
    }

    /// The scenario as TOML, with every default written out.
    fn to_toml(&self) -> String {
        self.inner.to_toml_string()
    }

    /// The number of joints of the scenario's arm.
    #[getter]
    fn n(&self, py: Python<'_>) -> PyResult<usize> {
        self.inner.joint_count().map_err(|e| scenario_error(py, &e))
    }

    /// The joint names (`joint_1`, `joint_2` for the paper's arm; the URDF's for a chain).
    #[getter]
    fn joint_names(&self, py: Python<'_>) -> PyResult<Vec<String>> {
        self.inner.joint_names().map_err(|e| scenario_error(py, &e))
    }

    /// The scenario's reference at time `t`: `(q_d, dq_d, ddq_d)`.
    fn reference<'py>(&self, py: Python<'py>, t: f64) -> PyResult<Triple<'py>> {
        let t = finite(t, "t")?;
        let n = self.n(py)?;
        tethys_scenario::with_joint_count!(n, N => {
            let r = self
                .inner
                .reference_at::<N>(t)
                .map_err(|e| scenario_error(py, &e))?;
            Ok((to_py(py, &r.q), to_py(py, &r.qd), to_py(py, &r.qdd)))
        }, else Err(PyValueError::new_err(format!("{n} joints are not supported"))))
    }

    /// The scenario's external torque `τ_edis(t)`, N·m (every signal a scenario file can describe
    /// depends on time only; the state is taken as zero).
    fn disturbance<'py>(&self, py: Python<'py>, t: f64) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let t = finite(t, "t")?;
        let n = self.n(py)?;
        tethys_scenario::with_joint_count!(n, N => {
            let d = self
                .inner
                .disturbance_at::<N>(t, &JointState::zeros())
                .map_err(|e| scenario_error(py, &e))?;
            Ok(to_py(py, &d))
        }, else Err(PyValueError::new_err(format!("{n} joints are not supported"))))
    }

    /// Runs one controller (by name; the first when None) and returns its result. The GIL is
    /// released while it runs.
    #[pyo3(signature = (controller=None))]
    fn run(&self, py: Python<'_>, controller: Option<&str>) -> PyResult<RunResult> {
        let index = match controller {
            None => 0,
            Some(name) => self.inner.controller_index(name).ok_or_else(|| {
                PyKeyError::new_err(format!(
                    "no controller `{name}`; the scenario has {}",
                    self.inner.controller_names().join(", ")
                ))
            })?,
        };
        let n = self.n(py)?;
        let scenario = self.inner.clone();
        tethys_scenario::with_joint_count!(n, N => {
            let out = py
                .detach(move || {
                    tethys_scenario::run_controller_n::<N>(&scenario, index, &RunOptions::default())
                })
                .map_err(|e| scenario_error(py, &e))?;
            Ok(RunResult::from_output(&out))
        }, else Err(PyValueError::new_err(format!("{n} joints are not supported"))))
    }

    /// Runs every controller under the same conditions; a dict from controller name to result.
    /// The GIL is released while they run.
    fn compare<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let n = self.n(py)?;
        let scenario = self.inner.clone();
        let results: Vec<RunResult> = tethys_scenario::with_joint_count!(n, N => {
            py.detach(move || tethys_scenario::run_all_n::<N>(&scenario, &RunOptions::default()))
                .map_err(|e| scenario_error(py, &e))?
                .iter()
                .map(RunResult::from_output)
                .collect()
        }, else return Err(PyValueError::new_err(format!("{n} joints are not supported"))));
        let out = PyDict::new(py);
        for r in results {
            out.set_item(r.name.clone(), r)?;
        }
        Ok(out)
    }

    fn __repr__(&self) -> String {
        format!(
            "Scenario(name={:?}, controllers={:?})",
            self.inner.name,
            self.inner.controller_names()
        )
    }
}

/// The metrics of a run, kept joint-count free.
struct MetricsData {
    samples: u64,
    ts: f64,
    transient: f64,
    rows: Vec<tethys_sim::MetricRow>,
    reversals: Vec<u64>,
}

impl MetricsData {
    fn new<const N: usize>(m: &Metrics<N>) -> Self {
        Self {
            samples: m.samples,
            ts: m.ts,
            transient: m.transient,
            rows: m.rows(),
            reversals: m.torque_sign_reversals.to_vec(),
        }
    }

    /// A dict with the keys of `metrics.json`: `samples`, `ts`, `transient`, then every metric
    /// as a list over the joints (None where absent).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("samples", self.samples)?;
        d.set_item("ts", self.ts)?;
        d.set_item("transient", self.transient)?;
        for name in tethys_sim::METRIC_NAMES {
            if name == "tau_sign_reversals" {
                d.set_item(name, self.reversals.clone())?;
                continue;
            }
            let mut values: Vec<Option<f64>> = vec![None; self.reversals.len()];
            for r in self.rows.iter().filter(|r| r.name == name) {
                if let Some(slot) = r.joint.checked_sub(1).and_then(|j| values.get_mut(j)) {
                    *slot = Some(r.value);
                }
            }
            if values.iter().all(Option::is_none) {
                d.set_item(name, py.None())?;
            } else {
                d.set_item(name, values)?;
            }
        }
        Ok(d)
    }
}

/// One time series, samples × joints, row-major.
struct Series {
    name: &'static str,
    values: Vec<f64>,
}

/// The result of one controller's run, in the manner of python-control's `TimeResponseData`:
/// arrays shaped samples × joints (`t` is 1-D), the metrics and how the run ended.
#[pyclass(module = "tethys", frozen)]
pub(crate) struct RunResult {
    name: String,
    kind: &'static str,
    compensate: bool,
    n: usize,
    t: Vec<f64>,
    series: Vec<Series>,
    states: Vec<Series>,
    metrics: MetricsData,
    stop: String,
    completed: bool,
    final_q: Vec<f64>,
    final_dq: Vec<f64>,
}

impl RunResult {
    fn new<const N: usize>(
        name: String,
        kind: &'static str,
        compensate: bool,
        samples: &[Sample<N>],
        metrics: &Metrics<N>,
        outcome: &tethys_sim::Outcome<N>,
    ) -> Self {
        let flat = |f: &dyn Fn(&Sample<N>) -> Vector<N>| -> Vec<f64> {
            let mut v = Vec::with_capacity(samples.len() * N);
            for s in samples {
                v.extend_from_slice(f(s).as_slice());
            }
            v
        };
        let series = vec![
            Series {
                name: "q",
                values: flat(&|s| s.state.q),
            },
            Series {
                name: "dq",
                values: flat(&|s| s.state.qd),
            },
            Series {
                name: "q_ref",
                values: flat(&|s| s.reference.q),
            },
            Series {
                name: "e",
                values: flat(&|s| s.state.q - s.reference.q),
            },
            Series {
                name: "tau",
                values: flat(&|s| s.tau),
            },
            Series {
                name: "s",
                values: flat(&|s| s.telemetry.s),
            },
            Series {
                name: "disturbance_estimate",
                values: flat(&|s| s.dhat.unwrap_or_else(Vector::zeros)),
            },
            Series {
                name: "disturbance_true",
                values: flat(&|s| s.dtrue),
            },
        ];
        let names = state_names(samples);
        let states = names
            .iter()
            .map(|name| Series {
                name,
                values: flat(&|s| s.telemetry.states.get(name).unwrap_or_else(Vector::zeros)),
            })
            .collect();
        Self {
            name,
            kind,
            compensate,
            n: N,
            t: samples.iter().map(|s| s.t).collect(),
            series,
            states,
            metrics: MetricsData::new(metrics),
            stop: outcome.stop.to_string(),
            completed: matches!(outcome.stop, StopReason::Completed),
            final_q: outcome.final_state.q.as_slice().to_vec(),
            final_dq: outcome.final_state.qd.as_slice().to_vec(),
        }
    }

    /// From a run of the scenario crate.
    fn from_output<const N: usize>(out: &RunOutput<N>) -> Self {
        Self::new(
            out.name.clone(),
            out.kind.as_str(),
            out.compensate,
            &out.samples,
            &out.metrics,
            &out.outcome,
        )
    }

    fn array<'py>(&self, py: Python<'py>, values: &[f64]) -> Bound<'py, PyArray2<f64>> {
        let rows = values.len().checked_div(self.n).unwrap_or(0);
        numpy::ndarray::Array2::from_shape_vec((rows, self.n), values.to_vec())
            .map(|a| a.into_pyarray(py))
            .unwrap_or_else(|_| PyArray2::zeros(py, (0, self.n), false))
    }

    fn series<'py>(&self, py: Python<'py>, name: &str) -> Bound<'py, PyArray2<f64>> {
        let values = self
            .series
            .iter()
            .find(|s| s.name == name)
            .map_or(&[][..], |s| s.values.as_slice());
        self.array(py, values)
    }
}

#[pymethods]
impl RunResult {
    /// The controller's name.
    #[getter]
    fn name(&self) -> &str {
        &self.name
    }

    /// The controller's family (`smc`, `nsm`, `nftsm`, `cnft-asta`).
    #[getter]
    fn kind(&self) -> &'static str {
        self.kind
    }

    /// Whether the controller compensated with the observer's `Δ̂`.
    #[getter]
    fn compensate(&self) -> bool {
        self.compensate
    }

    /// The number of joints.
    #[getter]
    fn n(&self) -> usize {
        self.n
    }

    /// The sample times `t_k = k·Ts`, s, shape (samples,).
    #[getter]
    fn t<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.t)
    }

    /// The true joint angles `q`, rad.
    #[getter]
    fn q<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.series(py, "q")
    }

    /// The true joint rates `q̇`, rad/s.
    #[getter]
    fn dq<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.series(py, "dq")
    }

    /// The reference `q_d`, rad.
    #[getter]
    fn q_ref<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.series(py, "q_ref")
    }

    /// The tracking error `e = q − q_d`, rad.
    #[getter]
    fn e<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.series(py, "e")
    }

    /// The torque `τ_k`, N·m, held on `[t_k, t_{k+1})`.
    #[getter]
    fn tau<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.series(py, "tau")
    }

    /// The sliding variable `s` of the controller's surface.
    #[getter]
    fn s<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.series(py, "s")
    }

    /// The observer's estimate `Δ̂` used at `t_k`, rad/s² (zeros without an observer).
    #[getter]
    fn disturbance_estimate<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.series(py, "disturbance_estimate")
    }

    /// The true lumped disturbance `Δ` at `t_k` (NOTES 7), rad/s².
    #[getter]
    fn disturbance_true<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.series(py, "disturbance_true")
    }

    /// The controller's named internal states used at `t_k`: for CNFT-ASTA
    /// `{"alpha": …, "beta": …}`, the adaptive gains of (9); empty for the other controllers.
    #[getter]
    fn states<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for s in &self.states {
            d.set_item(s.name, self.array(py, &s.values))?;
        }
        Ok(d)
    }

    /// The metrics, with the keys of the command line's `metrics.json`.
    #[getter]
    fn metrics<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.metrics.to_dict(py)
    }

    /// How the run ended, as the command line prints it (`completed`, or
    /// `diverged at t = … s: …`).
    #[getter]
    fn stop_reason(&self) -> String {
        self.stop.clone()
    }

    /// Whether the run completed every sample.
    #[getter]
    fn completed(&self) -> bool {
        self.completed
    }

    /// The final state `(q, dq)` of the true plant.
    #[getter]
    fn final_state<'py>(&self, py: Python<'py>) -> Pair<'py> {
        (
            PyArray1::from_slice(py, &self.final_q),
            PyArray1::from_slice(py, &self.final_dq),
        )
    }

    /// A pandas DataFrame with one row per sample and the columns of the command line's
    /// `trace.csv` (`t`, `q1`, `q2`, `dq1`, …, `al1`, … for CNFT-ASTA). Needs pandas; nothing
    /// imports it otherwise.
    fn to_pandas<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let pandas = py.import("pandas").map_err(|_| {
            pyo3::exceptions::PyImportError::new_err("to_pandas needs pandas: `pip install pandas`")
        })?;
        let columns = PyDict::new(py);
        columns.set_item("t", self.t(py))?;
        let short = |name: &'static str| -> &'static str {
            match name {
                "q_ref" => "qd",
                "tau" => "u",
                "disturbance_estimate" => "dhat",
                "disturbance_true" => "dtrue",
                "alpha" => "al",
                "beta" => "be",
                other => other,
            }
        };
        for s in self.series.iter().chain(self.states.iter()) {
            let array = self.array(py, &s.values);
            for j in 0..self.n {
                let col = array.call_method1("__getitem__", ((py.Ellipsis(), j),))?;
                columns.set_item(format!("{}{}", short(s.name), j + 1), col)?;
            }
        }
        pandas.getattr("DataFrame")?.call1((columns,))
    }

    fn __repr__(&self) -> String {
        format!(
            "RunResult(name={:?}, n={}, samples={}, stop_reason={:?})",
            self.name,
            self.n,
            self.t.len(),
            self.stop
        )
    }
}
