//! The controllers (SMC, NSM, NFTSM and the proposed CNFT-ASTA) and the HOSTDO, for your own loop.

use crate::arrays::{finite, positive, to_py, vector};
use crate::plant::{Model, model_of};
use numpy::PyArray1;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use tethys_controllers::{
    AdaptiveSuperTwisting, CnftAstaParams, ControlContext, Controller as ControllerTrait,
    ExponentialReaching, ReachingParams, SlidingModeController,
};
use tethys_core::{JointState, Reference};
use tethys_observers::{DisturbanceOutput, Hostdo as RustHostdo, HostdoGains, Observer};
use tethys_surfaces::{Exponent, Linear, Nftsm as NftsmSurface, Nsm as NsmSurface};

fn controller_error(e: &tethys_controllers::Error) -> PyErr {
    PyValueError::new_err(e.to_string())
}

fn surface_error(e: &tethys_surfaces::Error) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// Reads the keyword arguments, refusing unknown names.
struct Kwargs<'a, 'py> {
    dict: Option<&'a Bound<'py, PyDict>>,
    known: &'static [&'static str],
}

impl<'py> Kwargs<'_, 'py> {
    fn check(&self) -> PyResult<()> {
        if let Some(d) = self.dict {
            for key in d.keys() {
                let key: String = key.extract()?;
                if !self.known.contains(&key.as_str()) {
                    return Err(PyValueError::new_err(format!(
                        "unknown gain `{key}`; this controller takes {}",
                        self.known.join(", ")
                    )));
                }
            }
        }
        Ok(())
    }

    fn get(&self, key: &str, default: f64) -> PyResult<f64> {
        match self.dict.map(|d| d.get_item(key)).transpose()?.flatten() {
            Some(v) => {
                let x: f64 = v
                    .extract()
                    .map_err(|_| PyValueError::new_err(format!("`{key}` must be a number")))?;
                finite(x, key)
            }
            None => Ok(default),
        }
    }

    fn exponent(&self, default: Exponent) -> PyResult<Exponent> {
        match self.dict.map(|d| d.get_item("lp")).transpose()?.flatten() {
            Some(v) => {
                let r: f64 = v
                    .extract()
                    .map_err(|_| PyValueError::new_err("`lp` must be a number"))?;
                Exponent::from_ratio(r).map_err(|e| surface_error(&e))
            }
            None => Ok(default),
        }
    }
}

fn reaching(k: &Kwargs<'_, '_>) -> PyResult<ExponentialReaching> {
    let p = ReachingParams::paper();
    ExponentialReaching::new(ReachingParams {
        k: k.get("k", p.k)?,
        gamma: k.get("gamma", p.gamma)?,
        eta: k.get("eta", p.eta)?,
    })
    .map_err(|e| controller_error(&e))
}

fn nftsm_surface(k: &Kwargs<'_, '_>) -> PyResult<NftsmSurface> {
    let p = NftsmSurface::paper();
    NftsmSurface::new(
        k.get("sigma1", p.sigma1())?,
        k.get("sigma2", p.sigma2())?,
        k.get("phi", p.phi())?,
        k.exponent(p.exponent())?,
    )
    .map_err(|e| surface_error(&e))
}

type Boxed = Box<dyn ControllerTrait<2> + Send + Sync>;

/// A controller on the concrete model type (not on the `Model` enum), so that every evaluation
/// takes the model's own paths, as the simulator's loops do.
fn boxed<S, L>(model: Model, surface: S, law: L) -> Boxed
where
    S: tethys_surfaces::SlidingSurface<2> + Send + Sync + 'static,
    L: tethys_controllers::ReachingLaw<2> + Send + Sync + 'static,
{
    match model {
        Model::Underwater(m) => Box::new(SlidingModeController::new(m, surface, law)),
        Model::Rigid(m) => Box::new(SlidingModeController::new(m, surface, law)),
    }
}

/// A sliding-mode controller of the paper on a nominal model (Assumption 1): Controller 1 (SMC,
/// (A2)), 2 (NSM, (A3)), 3 (NFTSM, (A4)–(A6)) or the proposed CNFT-ASTA ((6), (8)–(9)).
///
/// Build one with `Controller.smc(model, **gains)`, `.nsm`, `.nftsm` or `.cnft_asta`; gains not
/// given are Table 1's.
#[pyclass(module = "tethys")]
pub(crate) struct Controller {
    inner: Boxed,
    kind: &'static str,
}

#[pymethods]
impl Controller {
    /// Controller 1, the conventional SMC of (A2): gains `sigma0` (the linear surface) and `k`,
    /// `gamma`, `eta` (the exponential reaching law).
    #[staticmethod]
    #[pyo3(signature = (model, **gains))]
    fn smc(model: &Bound<'_, PyAny>, gains: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let k = Kwargs {
            dict: gains,
            known: &["sigma0", "k", "gamma", "eta"],
        };
        k.check()?;
        let surface = Linear::new(k.get("sigma0", Linear::paper().sigma0())?)
            .map_err(|e| surface_error(&e))?;
        Ok(Self {
            inner: boxed(model_of(model)?, surface, reaching(&k)?),
            kind: "smc",
        })
    }

    /// Controller 2, the NSM controller of (A3): `sigma`, `lp` (l/p) and `k`, `gamma`, `eta`.
    #[staticmethod]
    #[pyo3(signature = (model, **gains))]
    fn nsm(model: &Bound<'_, PyAny>, gains: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let k = Kwargs {
            dict: gains,
            known: &["sigma", "lp", "k", "gamma", "eta"],
        };
        k.check()?;
        let p = NsmSurface::paper();
        let surface = NsmSurface::new(k.get("sigma", p.sigma())?, k.exponent(p.exponent())?)
            .map_err(|e| surface_error(&e))?;
        Ok(Self {
            inner: boxed(model_of(model)?, surface, reaching(&k)?),
            kind: "nsm",
        })
    }

    /// Controller 3, the NFTSM controller of (A4)–(A6): `sigma1`, `sigma2`, `phi`, `lp` and `k`,
    /// `gamma`, `eta`.
    #[staticmethod]
    #[pyo3(signature = (model, **gains))]
    fn nftsm(model: &Bound<'_, PyAny>, gains: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let k = Kwargs {
            dict: gains,
            known: &["sigma1", "sigma2", "phi", "lp", "k", "gamma", "eta"],
        };
        k.check()?;
        Ok(Self {
            inner: boxed(model_of(model)?, nftsm_surface(&k)?, reaching(&k)?),
            kind: "nftsm",
        })
    }

    /// The proposed controller: the surface (6) and the adaptive super-twisting law (8)–(9),
    /// compensating the observer's `Δ̂` when it is given to `step`. Gains: `sigma1`, `sigma2`,
    /// `phi`, `lp` (surface) and `k1`, `k2`, `omega1`, `phi1`, `alpha_m`, `r0`, `rho0`, `kappa`,
    /// `alpha0`, `beta0` (law).
    #[staticmethod]
    #[pyo3(signature = (model, **gains))]
    fn cnft_asta(model: &Bound<'_, PyAny>, gains: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let k = Kwargs {
            dict: gains,
            known: &[
                "sigma1", "sigma2", "phi", "lp", "k1", "k2", "omega1", "phi1", "alpha_m", "r0",
                "rho0", "kappa", "alpha0", "beta0",
            ],
        };
        k.check()?;
        let p = CnftAstaParams::paper();
        let params = CnftAstaParams {
            k1: k.get("k1", p.k1)?,
            k2: k.get("k2", p.k2)?,
            omega1: k.get("omega1", p.omega1)?,
            phi1: k.get("phi1", p.phi1)?,
            alpha_m: k.get("alpha_m", p.alpha_m)?,
            r0: k.get("r0", p.r0)?,
            rho0: k.get("rho0", p.rho0)?,
            kappa: k.get("kappa", p.kappa)?,
            alpha0: k.get("alpha0", p.alpha0)?,
            beta0: k.get("beta0", p.beta0)?,
            adaptation: p.adaptation,
            beta_placement: p.beta_placement,
        };
        let law = AdaptiveSuperTwisting::<2>::new(params).map_err(|e| controller_error(&e))?;
        Ok(Self {
            inner: boxed(model_of(model)?, nftsm_surface(&k)?, law),
            kind: "cnft-asta",
        })
    }

    /// The controller's family: `smc`, `nsm`, `nftsm` or `cnft-asta`.
    #[getter]
    fn kind(&self) -> &'static str {
        self.kind
    }

    /// The torque `τ_k`, N·m, for the measured state `(q, dq)` at `t_k` and the reference
    /// `(q_ref, dq_ref, ddq_ref)`; `disturbance` is the observer's `Δ̂` (rad/s²) or None. The
    /// controller then advances its own states (integrals, adaptive gains) by one Euler step of
    /// `ts` (NOTES 21).
    #[pyo3(signature = (t, ts, q, dq, q_ref, dq_ref, ddq_ref, disturbance=None))]
    #[allow(clippy::too_many_arguments)]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        t: f64,
        ts: f64,
        q: &Bound<'py, PyAny>,
        dq: &Bound<'py, PyAny>,
        q_ref: &Bound<'py, PyAny>,
        dq_ref: &Bound<'py, PyAny>,
        ddq_ref: &Bound<'py, PyAny>,
        disturbance: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let ctx = ControlContext {
            t: finite(t, "t")?,
            ts: positive(ts, "ts")?,
            state: JointState::new(vector::<2>(py, q, "q")?, vector::<2>(py, dq, "dq")?),
            reference: Reference::new(
                vector::<2>(py, q_ref, "q_ref")?,
                vector::<2>(py, dq_ref, "dq_ref")?,
                vector::<2>(py, ddq_ref, "ddq_ref")?,
            ),
            disturbance: match disturbance {
                Some(d) if !d.is_none() => Some(vector::<2>(py, d, "disturbance")?),
                _ => None,
            },
        };
        let tau = self.inner.step(&ctx).map_err(|e| controller_error(&e))?;
        Ok(to_py(py, &tau))
    }

    /// Restarts the controller's states (integrals, adaptive gains) from their initial values.
    fn reset(&mut self) {
        self.inner.reset();
    }

    /// What the controller computed at its last step: a dict with `s` (the sliding variable),
    /// `tau_eq`, `tau_re` and `states`, the controller's named internal states (for CNFT-ASTA
    /// `{"alpha": …, "beta": …}`, its adaptive gains; empty for the baselines).
    fn telemetry<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let t = self.inner.telemetry();
        let d = PyDict::new(py);
        d.set_item("s", to_py(py, &t.s))?;
        d.set_item("tau_eq", to_py(py, &t.tau_eq))?;
        d.set_item("tau_re", to_py(py, &t.tau_re))?;
        let states = PyDict::new(py);
        for (name, value) in t.states.iter() {
            states.set_item(name, to_py(py, &value))?;
        }
        d.set_item("states", states)?;
        Ok(d)
    }
}

/// The higher-order super-twisting disturbance observer (HOSTDO), eqs. (4)–(5), on a nominal
/// model: gains `zeta` = (ζ1, ζ2, ζ3, ζ4) (Table 1: 8, 22, 8, 2).
#[pyclass(module = "tethys")]
pub(crate) struct Hostdo {
    inner: AnyHostdo,
}

/// The HOSTDO on the concrete model type (see [`boxed`]).
enum AnyHostdo {
    Underwater(RustHostdo<tethys_plant::UnderwaterTwoLink, 2>),
    Rigid(RustHostdo<tethys_plant::TwoLinkArm, 2>),
}

/// Calls the same method on either variant.
macro_rules! each {
    ($self:expr, $h:ident => $e:expr) => {
        match $self {
            AnyHostdo::Underwater($h) => $e,
            AnyHostdo::Rigid($h) => $e,
        }
    };
}

#[pymethods]
impl Hostdo {
    /// `output` is `"x3"` (`Δ̂ = x̂3`, the default) or `"x3+z2"` (NOTES 14).
    #[new]
    #[pyo3(signature = (model, zeta=None, output="x3"))]
    fn new(
        model: &Bound<'_, PyAny>,
        zeta: Option<(f64, f64, f64, f64)>,
        output: &str,
    ) -> PyResult<Self> {
        let gains = match zeta {
            Some((a, b, c, d)) => {
                HostdoGains::new(a, b, c, d).map_err(|e| PyValueError::new_err(e.to_string()))?
            }
            None => HostdoGains::paper(),
        };
        let output = match output {
            "x3" => DisturbanceOutput::ThirdState,
            "x3+z2" => DisturbanceOutput::ThirdStatePlusCorrection,
            other => {
                return Err(PyValueError::new_err(format!(
                    "unknown output `{other}`; give \"x3\" or \"x3+z2\""
                )));
            }
        };
        let inner = match model_of(model)? {
            Model::Underwater(m) => {
                AnyHostdo::Underwater(RustHostdo::new(m, gains).with_output(output))
            }
            Model::Rigid(m) => AnyHostdo::Rigid(RustHostdo::new(m, gains).with_output(output)),
        };
        Ok(Self { inner })
    }

    /// Restarts the observer at the measured state `(q, dq)` (NOTES 15).
    fn reset(
        &mut self,
        py: Python<'_>,
        q: &Bound<'_, PyAny>,
        dq: &Bound<'_, PyAny>,
    ) -> PyResult<()> {
        let x = JointState::new(vector::<2>(py, q, "q")?, vector::<2>(py, dq, "dq")?);
        each!(&mut self.inner, h => h.reset(&x));
        Ok(())
    }

    /// Advances the observer by one sample period `ts` with the measured state and the torque
    /// `τ_k` applied over the period (a forward-Euler step of (4), NOTES 21).
    fn update(
        &mut self,
        py: Python<'_>,
        q: &Bound<'_, PyAny>,
        dq: &Bound<'_, PyAny>,
        tau: &Bound<'_, PyAny>,
        ts: f64,
    ) -> PyResult<()> {
        let x = JointState::new(vector::<2>(py, q, "q")?, vector::<2>(py, dq, "dq")?);
        let tau = vector::<2>(py, tau, "tau")?;
        let ts = positive(ts, "ts")?;
        each!(&mut self.inner, h => h.update(&x, &tau, ts))
            .map_err(|e| PyValueError::new_err(e.to_string()))
    }

    /// The lumped-disturbance estimate `Δ̂`, rad/s² (eq. (5)).
    fn disturbance<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        each!(&self.inner, h => h.disturbance()).map(|d| to_py(py, &d))
    }

    /// The state estimate `(q̂, dq̂)`.
    fn estimate<'py>(
        &self,
        py: Python<'py>,
    ) -> (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>) {
        let x = each!(&self.inner, h => h.estimate());
        (to_py(py, &x.q), to_py(py, &x.qd))
    }
}
