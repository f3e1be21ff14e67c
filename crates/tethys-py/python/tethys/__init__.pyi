"""Type stubs of the ``tethys`` package (the Rust extension ``tethys._tethys``)."""

from os import PathLike
from typing import Any, Callable, Dict, List, Mapping, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

ArrayLike = npt.ArrayLike
Vector = npt.NDArray[np.float64]
Matrix = npt.NDArray[np.float64]
DisturbanceArg = Union[None, str, ArrayLike, Callable[[float], ArrayLike]]

class ScenarioError(ValueError):
    """A scenario that cannot be read, validated or run; ``key`` is the offending key path."""

    key: Optional[str]

class _TwoLinkPlant:
    def __init__(self, **params: float) -> None: ...
    @staticmethod
    def paper() -> "_TwoLinkPlant": ...
    @property
    def n(self) -> int: ...
    def mass_matrix(self, q: ArrayLike) -> Matrix:
        """``M(q)``, eq. (31), shape (2, 2)."""
    def coriolis_matrix(self, q: ArrayLike, dq: ArrayLike) -> Matrix:
        """``C(q, dq)``, eq. (31), shape (2, 2)."""
    def gravity(self, q: ArrayLike) -> Vector:
        """``G(q)``, eq. (31), N m."""
    def hydrodynamics(self, q: ArrayLike, dq: ArrayLike) -> Vector:
        """``tau_w = tau_D + tau_B`` (Appendix A), N m."""
    def bias(self, q: ArrayLike, dq: ArrayLike) -> Vector: ...
    def forward_dynamics(self, q: ArrayLike, dq: ArrayLike, tau: ArrayLike) -> Vector:
        """``ddq = M^-1 (tau - h)``, eq. (1) without ``tau_edis``."""
    def inverse_dynamics(self, q: ArrayLike, dq: ArrayLike, ddq: ArrayLike) -> Vector: ...
    def step(
        self,
        t: float,
        q: ArrayLike,
        dq: ArrayLike,
        tau: ArrayLike,
        h: float,
        disturbance: DisturbanceArg = None,
    ) -> Tuple[Vector, Vector]:
        """One RK4 step of ``h``; returns ``(q, dq)`` at ``t + h``."""
    def step_period(
        self,
        t: float,
        q: ArrayLike,
        dq: ArrayLike,
        tau: ArrayLike,
        ts: float,
        substeps: int = 10,
        disturbance: DisturbanceArg = None,
    ) -> Tuple[Vector, Vector]:
        """One sample period as the simulator integrates it (NOTES 20-21); ``(q, dq)`` at ``t + ts``."""

class UnderwaterTwoLink(_TwoLinkPlant):
    @staticmethod
    def paper() -> "UnderwaterTwoLink": ...

class TwoLinkArm(_TwoLinkPlant):
    @staticmethod
    def paper() -> "TwoLinkArm": ...

Model = Union[UnderwaterTwoLink, TwoLinkArm]

class SerialChain:
    """An N-joint chain (1 to 7) from a URDF; vectors of length N, matrices (N, N)."""

    @staticmethod
    def from_urdf(
        urdf: Union[str, "PathLike[str]"],
        tip_link: str,
        root_link: Optional[str] = None,
        hydro: Optional[Union[str, "PathLike[str]"]] = None,
        locked_joints: Optional[Mapping[str, float]] = None,
        gravity: Optional[Tuple[float, float, float]] = None,
        rho_fluid: float = 1000.0,
        current: Optional[Tuple[float, float, float]] = None,
        friction: bool = False,
    ) -> "SerialChain": ...
    @property
    def n(self) -> int: ...
    @property
    def joint_names(self) -> List[str]: ...
    def mass_matrix(self, q: ArrayLike) -> Matrix: ...
    def coriolis_matrix(self, q: ArrayLike, dq: ArrayLike) -> Matrix: ...
    def gravity(self, q: ArrayLike) -> Vector: ...
    def buoyancy(self, q: ArrayLike) -> Vector: ...
    def drag(self, q: ArrayLike, dq: ArrayLike) -> Vector: ...
    def hydrodynamics(self, q: ArrayLike, dq: ArrayLike) -> Vector: ...
    def bias(self, q: ArrayLike, dq: ArrayLike) -> Vector: ...
    def forward_dynamics(self, q: ArrayLike, dq: ArrayLike, tau: ArrayLike) -> Vector: ...
    def inverse_dynamics(self, q: ArrayLike, dq: ArrayLike, ddq: ArrayLike) -> Vector: ...
    def step(
        self,
        t: float,
        q: ArrayLike,
        dq: ArrayLike,
        tau: ArrayLike,
        h: float,
        disturbance: Optional[ArrayLike] = None,
    ) -> Tuple[Vector, Vector]: ...

class Controller:
    @staticmethod
    def smc(model: Model, **gains: float) -> "Controller":
        """Controller 1, (A2)."""
    @staticmethod
    def nsm(model: Model, **gains: float) -> "Controller":
        """Controller 2, (A3)."""
    @staticmethod
    def nftsm(model: Model, **gains: float) -> "Controller":
        """Controller 3, (A4)-(A6)."""
    @staticmethod
    def cnft_asta(model: Model, **gains: float) -> "Controller":
        """The proposed controller, (6) and (8)-(9)."""
    @property
    def kind(self) -> str: ...
    def step(
        self,
        t: float,
        ts: float,
        q: ArrayLike,
        dq: ArrayLike,
        q_ref: ArrayLike,
        dq_ref: ArrayLike,
        ddq_ref: ArrayLike,
        disturbance: Optional[ArrayLike] = None,
    ) -> Vector: ...
    def reset(self) -> None: ...
    def telemetry(self) -> Dict[str, Union[Vector, Dict[str, Vector]]]: ...

class Hostdo:
    def __init__(
        self,
        model: Model,
        zeta: Optional[Tuple[float, float, float, float]] = None,
        output: str = "x3",
    ) -> None:
        """The HOSTDO, eqs. (4)-(5)."""
    def reset(self, q: ArrayLike, dq: ArrayLike) -> None: ...
    def update(self, q: ArrayLike, dq: ArrayLike, tau: ArrayLike, ts: float) -> None: ...
    def disturbance(self) -> Optional[Vector]: ...
    def estimate(self) -> Tuple[Vector, Vector]: ...

class RunResult:
    @property
    def name(self) -> str: ...
    @property
    def n(self) -> int: ...
    @property
    def kind(self) -> str: ...
    @property
    def compensate(self) -> bool: ...
    @property
    def t(self) -> Vector: ...
    @property
    def q(self) -> Matrix: ...
    @property
    def dq(self) -> Matrix: ...
    @property
    def q_ref(self) -> Matrix: ...
    @property
    def e(self) -> Matrix: ...
    @property
    def tau(self) -> Matrix: ...
    @property
    def s(self) -> Matrix: ...
    @property
    def disturbance_estimate(self) -> Matrix: ...
    @property
    def disturbance_true(self) -> Matrix: ...
    @property
    def states(self) -> Dict[str, Matrix]: ...
    @property
    def metrics(self) -> Dict[str, Any]: ...
    @property
    def stop_reason(self) -> str: ...
    @property
    def completed(self) -> bool: ...
    @property
    def final_state(self) -> Tuple[Vector, Vector]: ...
    def to_pandas(self) -> Any: ...

class Scenario:
    @staticmethod
    def from_file(path: Union[str, "PathLike[str]"]) -> "Scenario": ...
    @staticmethod
    def from_toml(text: str) -> "Scenario": ...
    @staticmethod
    def from_dict(data: Mapping[str, Any]) -> "Scenario": ...
    @staticmethod
    def paper() -> "Scenario": ...
    def with_overrides(self, overrides: Mapping[str, float]) -> "Scenario": ...
    @property
    def name(self) -> Optional[str]: ...
    @property
    def controllers(self) -> List[str]: ...
    @property
    def n(self) -> int: ...
    @property
    def joint_names(self) -> List[str]: ...
    def reference(self, t: float) -> Tuple[Vector, Vector, Vector]: ...
    def disturbance(self, t: float) -> Vector: ...
    def to_toml(self) -> str: ...
    def run(self, controller: Optional[str] = None) -> RunResult: ...
    def compare(self) -> Dict[str, RunResult]: ...

def check_gains(**options: float) -> Dict[str, Any]:
    """The report of ``tethys gains --json`` for the conditions (10)-(11)."""

def paper_reference(t: float) -> Tuple[Vector, Vector, Vector]: ...
def paper_disturbance(t: float) -> Vector: ...
