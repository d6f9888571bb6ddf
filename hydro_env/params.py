"""Parameter sets of the simulator: frozen dataclasses built from YAML.

Each dataclass field carries its unit and provenance in a comment, and its
physical range in ``metadata`` (``gt``/``ge``/``le``/``choices``). The default
values live in the YAML files of ``configs/`` (one file per dataclass, read with
:func:`hydro_env.yaml_files.read_yaml`), so that there is one source of truth.
:func:`build` rejects unknown keys and out-of-range values with a ``ValueError`` that
names the field.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TypeVar

import numpy as np

from .yaml_files import config_dir, read_yaml

T = TypeVar("T")


def _pos(**kw: Any) -> Any:
    return field(metadata={"gt": 0.0, **kw})


def _nonneg(**kw: Any) -> Any:
    return field(metadata={"ge": 0.0, **kw})


def _range(lo: float, hi: float) -> Any:
    """A field whose plausible range is [lo, hi] (both included); out of it is a ValueError."""
    return field(metadata={"ge": lo, "le": hi})


def _meta(**kw: Any) -> Any:
    """A field with only ``metadata`` (every field's value comes from the YAML)."""
    return field(metadata=kw)


@dataclass(frozen=True)
class ActuatorParams:
    """Plant parameters (docs/model.md). Defaults: ``configs/actuator.yaml``."""

    m: float = _range(0.1, 1e5)  # kg, lumped moving mass; Table 3
    A1: float = _range(1e-6, 1.0)  # m^2, drive cap-side area (80 mm bore); Table 3
    A2: float = _range(1e-6, 1.0)  # m^2, drive annulus area (80/50 mm); Table 3
    eta: float = _range(1e-3, 1e4)  # s/m, tanh sharpness of the Coulomb friction; Table 3
    g: float = _range(0.0, 20.0)  # m/s^2, gravity (acts along +x1); Table 3
    Ps: float = _range(1e5, 1e8)  # Pa, supply pressure; Table 3
    Pt: float = _range(0.0, 1e7)  # Pa, tank pressure; Table 3
    Ct: float = _range(0.0, 1e-9)  # m^3/(s*Pa), internal leakage; Table 3
    kqx: float = _range(1e-12, 1e-5)  # m^3/(s*V*sqrt(Pa)), drive valve gain; Table 3 corrected
    kqxL: float = _range(1e-12, 1e-5)  # m^3/(s*V*sqrt(Pa)), load valve gain; same valve type (paper §6)
    A_L: float = _range(1e-6, 1.0)  # m^2, load-cylinder working area (70 mm bore); paper §6
    PL_max: float = _range(1e5, 1e8)  # Pa, load-chamber relief pressure; Table 5 (dF_Lmax / A_L)
    beta_e: float = _range(1e7, 1e10)  # Pa, effective bulk modulus; assumed
    stroke: float = _range(1e-3, 10.0)  # m, stroke L; assumed
    s0: float = _range(0.0, 10.0)  # m, start position from the retracted end (x1 = 0 there); assumed
    V_d: float = _range(1e-8, 1.0)  # m^3, dead volume per chamber; assumed
    b1: float = _range(0.0, 1e6)  # N*s/m, viscous damping; assumed
    b3: float = _range(0.0, 1e6)  # N, Coulomb friction amplitude; assumed
    dp_lin: float = _range(1e2, 1e7)  # Pa, half-width of the linear band of the orifice root; docs/model.md
    u_max: float = _range(1e-3, 100.0)  # V, servo-valve saturation; docs/model.md
    valve_dynamics: bool = _meta(type=bool)  # -, 2nd-order spool on/off; docs/model.md
    valve_freq: float = _range(1.0, 1e4)  # Hz, spool natural frequency (option); docs/model.md
    valve_damping: float = _range(1e-3, 10.0)  # -, spool damping ratio (option); docs/model.md

    def __post_init__(self) -> None:
        validate_fields(self)
        if self.s0 >= self.stroke:
            raise ValueError(f"ActuatorParams.s0 = {self.s0} must be below stroke = {self.stroke}")
        if self.A2 >= self.A1:
            raise ValueError(f"ActuatorParams.A2 = {self.A2} must be below A1 = {self.A1}")
        if self.Pt >= self.Ps:
            raise ValueError(f"ActuatorParams.Pt = {self.Pt} must be below Ps = {self.Ps}")

    # Derived quantities (assumed values, docs/model.md "Parameters").
    @property
    def V01(self) -> float:
        """Cap-side volume at x1 = 0, m^3: A1*s0 + V_d."""
        return self.A1 * self.s0 + self.V_d

    @property
    def V02(self) -> float:
        """Rod-side volume at x1 = 0, m^3: A2*(L - s0) + V_d."""
        return self.A2 * (self.stroke - self.s0) + self.V_d

    @property
    def VL0(self) -> float:
        """Load-chamber volume at x1 = 0, m^3: A_L*(L - s0) + V_d."""
        return self.A_L * (self.stroke - self.s0) + self.V_d

    @property
    def x_min(self) -> float:
        """Retracted end stop, m."""
        return -self.s0

    @property
    def x_max(self) -> float:
        """Extended end stop, m."""
        return self.stroke - self.s0

    def b2(self, u_load: float) -> float:
        """Steady-state load coefficient b2 = A_L^3/(kqxL*u_l)^2, N*s^2/m^2 (docs/model.md)."""
        if u_load == 0.0:
            raise ValueError("b2 is unbounded for a closed load valve (u_load = 0)")
        return self.A_L**3 / (self.kqxL * u_load) ** 2

    def replace(self, **overrides: Any) -> ActuatorParams:
        """Return a copy with ``overrides`` applied (validated, unknown keys rejected)."""
        return _replace(self, overrides)

    @staticmethod
    @functools.cache
    def default() -> ActuatorParams:
        """The documented defaults, read from ``configs/actuator.yaml``."""
        return load(ActuatorParams, config_dir() / "actuator.yaml")


@dataclass(frozen=True)
class SensorParams:
    """Sensor and signal-conditioning parameters (docs/model.md "Parameters").

    Defaults: ``configs/sensors.yaml``.
    """

    noise: bool = _meta(type=bool)  # -, False gives ideal sensors
    pos_resolution: float = _range(0.0, 1e-2)  # m, position quantization step; assumed
    pos_noise_std: float = _range(0.0, 1e-2)  # m, position white noise; assumed
    pressure_offset: float = _range(0.0, 1e7)  # Pa, per-episode uniform offset bound; paper §6 "accuracy"
    pressure_noise_std: float = _range(0.0, 1e7)  # Pa, pressure white noise; assumed
    velocity_cutoff: float = _range(0.01, 450.0)  # Hz, Butterworth cut-off after the differentiator; ours
    pressure_cutoff: float = _range(0.01, 450.0)  # Hz, low-pass of P1, P2 used by EDOBC; ours
    force_cutoff: float = _range(0.01, 450.0)  # Hz, low-pass of the measured load force; ours
    force_rate_cutoff: float = _range(0.01, 450.0)  # Hz, low-pass of the load-force derivative; ours

    def __post_init__(self) -> None:
        validate_fields(self)
        if 0.0 < self.pos_resolution < 1e-9:  # a quantum of 1e-300 m would overflow y/res
            raise ValueError(f"SensorParams.pos_resolution = {self.pos_resolution} must be 0 (none) "
                             "or at least 1e-9 m")

    def replace(self, **overrides: Any) -> SensorParams:
        """Return a validated copy with ``overrides`` applied."""
        return _replace(self, overrides)

    @staticmethod
    @functools.cache
    def default() -> SensorParams:
        """Defaults from ``configs/sensors.yaml``."""
        return load(SensorParams, config_dir() / "sensors.yaml")


@dataclass(frozen=True)
class SimParams:
    """Numerical settings. Defaults: ``configs/simulation.yaml``."""

    dt_control: float = _range(1e-5, 0.1)  # s, control period (1 kHz, paper §6)
    n_substeps: int | str = _meta(type="substeps")  # -, RK4 substeps per tick, or "auto"
    stability_margin: float = _range(1.0, 100.0)  # -, RK4 stability limit / (h*|lambda_max|)
    # -, the most RK4 substeps per tick a plant may need; a stiffer one is refused (ours:
    # 1000 substeps of 1 us keep a 1 s episode under about 0.15 s of wall time)
    max_substeps: int = _meta(type=int, ge=1, le=100_000)

    def __post_init__(self) -> None:
        validate_fields(self)
        if self.n_substeps != "auto" and int(self.n_substeps) > self.max_substeps:
            raise ValueError(f"SimParams.n_substeps = {self.n_substeps} exceeds max_substeps = "
                             f"{self.max_substeps}")

    #: RK4's stability limit on the negative real axis, h*|lambda| < 2.785.
    RK4_LIMIT = 2.785

    def substeps_for(self, plant: ActuatorParams) -> int:
        """Substeps per control tick for ``plant``: the configured integer, or the fewest that
        keep h*|lambda_max| <= 2.785/stability_margin ("auto").

        Raises:
            ValueError: when the plant needs more than ``max_substeps``.
        """
        if self.n_substeps != "auto":
            return int(self.n_substeps)
        from .plant import stiffest_rate

        rate = stiffest_rate(plant)
        need = self.dt_control * rate * self.stability_margin / self.RK4_LIMIT
        if not need <= self.max_substeps:  # also catches inf and nan
            raise ValueError(f"this plant needs {need:.3g} RK4 substeps per control tick (stiffest "
                             f"rate {rate:.3g} 1/s); the limit is SimParams.max_substeps = "
                             f"{self.max_substeps}. A stiff plant comes from a large beta_e, "
                             "kqx or u_max, or a small V_d, dp_lin or m")
        return max(1, math.ceil(need - 1e-12))

    def replace(self, **overrides: Any) -> SimParams:
        """Return a validated copy with ``overrides`` applied."""
        return _replace(self, overrides)

    @staticmethod
    @functools.cache
    def default() -> SimParams:
        """Defaults from ``configs/simulation.yaml``."""
        return load(SimParams, config_dir() / "simulation.yaml")


@dataclass(frozen=True)
class EdobcParams:
    """EDOBC gains and initial estimates (paper §4). Defaults: ``configs/edobc.yaml``.

    The paper's Table 4 (the gains) is missing; these are ours, tuned as
    documented in ``configs/edobc.yaml``.
    """

    load_model: str = _meta(choices=("measured", "b2"))  # -, load term in feedforward
    lam: float = _pos()  # 1/s, integral weight of the sliding variable s (Eq. 35)
    c1: float = _pos()  # 1/s, velocity-loop gain (Eq. 37)
    c2: float = _pos()  # 1/s, pressure-loop gain (Eq. 49)
    k2: float = _pos()  # -, Lyapunov weight of s (Eq. 39)
    k3: float = _pos()  # Pa^2*s^2/m^2... weight of z3 (Eq. 53); enters Eq. 49 as k3/k2*A1/m*s
    w1: float = _pos()  # N*s/m, observer injection gain (Eq. 27)
    k11: float = _nonneg()  # adaptation gain of b1_hat (Eq. 29)
    k12: float = _nonneg()  # adaptation gain of b2_hat (Eq. 30)
    k13: float = _nonneg()  # adaptation gain of b3_hat (Eq. 31)
    k14: float = _nonneg()  # adaptation gain of d_hat (Eq. 32)
    alpha_dot_cutoff: float = _pos()  # Hz, low-pass of the filtered difference giving alpha3_dot
    b1_hat0: float = _nonneg()  # N*s/m, initial b1 estimate (identification at 0.02 m/s)
    b3_hat0: float = _nonneg()  # N, initial b3 estimate (identification at 0.02 m/s)
    d_hat0: float = _meta()  # N, initial disturbance estimate
    b1_bounds: tuple[float, float] = _meta(interval=True)  # N*s/m, projection set
    b2_bounds: tuple[float, float] = _meta(interval=True)  # N*s^2/m^2, projection set
    b3_bounds: tuple[float, float] = _meta(interval=True)  # N, projection set
    d_bounds: tuple[float, float] = _meta(interval=True)  # N, projection set
    integral_limit: float = _pos()  # m, anti-windup bound of the integral of the velocity error
    dp_min: float = _pos()  # Pa, floor of the valve pressure drops inside f3 (avoids 1/0)

    def __post_init__(self) -> None:
        validate_fields(self)

    def replace(self, **overrides: Any) -> EdobcParams:
        """Return a validated copy with ``overrides`` applied."""
        return _replace(self, overrides)

    @staticmethod
    @functools.cache
    def default() -> EdobcParams:
        """Defaults from ``configs/edobc.yaml``."""
        return load(EdobcParams, config_dir() / "edobc.yaml")


@dataclass(frozen=True)
class ImpedanceParams:
    """Impedance rule and scheduler scaling (Eqs. 21-26, Table 5). Defaults: ``configs/impedance.yaml``."""

    delta_frac: float = _pos()  # -, band half-width as a fraction of F_Ld (paper: 10%)
    m_c_min: float = _pos()  # N*s^2/m, Table 5
    m_c_max: float = _pos()  # N*s^2/m, Table 5
    b_c_min: float = _pos()  # N*s/m, Table 5
    b_c_max: float = _pos()  # N*s/m, Table 5
    m_c_default: float = _pos()  # N*s^2/m, constant schedule used when none is given
    b_c_default: float = _pos()  # N*s/m, constant schedule used when none is given
    v_min: float = _nonneg()  # m/s, V_c scaling, Table 5
    v_max: float = _pos()  # m/s, V_c scaling, Table 5
    dFdt_min: float = _nonneg()  # N/s, |dF_c/dt| scaling, Table 5
    dFdt_max: float = _pos()  # N/s, |dF_c/dt| scaling, Table 5
    dF_Lmax: float = _pos()  # N, dF_c scaling, Table 5
    # the environment's default ("wide") action range, log-scaled in both: ours, chosen so
    # that it holds every per-scenario constant optimum and the oscillation boundary
    # (docs/benchmark.md, "The action range")
    wide_m_c_min: float = _pos()  # N*s^2/m
    wide_m_c_max: float = _pos()  # N*s^2/m
    wide_b_c_min: float = _pos()  # N*s/m
    wide_b_c_max: float = _pos()  # N*s/m

    def __post_init__(self) -> None:
        validate_fields(self)
        for lo, hi in (("m_c_min", "m_c_max"), ("b_c_min", "b_c_max"), ("v_min", "v_max"),
                       ("dFdt_min", "dFdt_max"), ("wide_m_c_min", "wide_m_c_max"),
                       ("wide_b_c_min", "wide_b_c_max")):
            if getattr(self, lo) >= getattr(self, hi):
                raise ValueError(f"ImpedanceParams.{lo} must be below ImpedanceParams.{hi}")

    def replace(self, **overrides: Any) -> ImpedanceParams:
        """Return a validated copy with ``overrides`` applied."""
        return _replace(self, overrides)

    @staticmethod
    @functools.cache
    def default() -> ImpedanceParams:
        """Defaults from ``configs/impedance.yaml``."""
        return load(ImpedanceParams, config_dir() / "impedance.yaml")


# --------------------------------------------------------------------------- validation


def validate_fields(obj: Any) -> None:
    """Check every field of a parameter dataclass against its metadata (``type``,
    ``choices``, ``interval``, ``gt``, ``ge``, ``le`` ...): a ``TypeError`` or ``ValueError`` naming
    ``<Class>.<field>``. The parameter classes (and ``RewardWeights``) call it when made."""
    name = type(obj).__name__
    for f in dataclasses.fields(obj):
        value = getattr(obj, f.name)
        meta = f.metadata
        where = f"{name}.{f.name}"
        if meta.get("type") is bool:
            if not isinstance(value, bool):
                raise ValueError(f"{where} must be true or false, got {quoted(value)}")
            continue
        if meta.get("type") == "substeps":
            if value != "auto" and (isinstance(value, bool) or not isinstance(value, int) or value < 1):
                raise ValueError(f"{where} must be 'auto' or an integer >= 1, got {quoted(value)}")
            continue
        if "choices" in meta:
            if value not in meta["choices"]:
                raise ValueError(f"{where} must be one of {meta['choices']}, got {quoted(value)}")
            continue
        if meta.get("interval"):
            if (not isinstance(value, (tuple, list)) or len(value) != 2
                    or not all(_is_real(v) for v in value) or not value[0] < value[1]):
                raise ValueError(f"{where} must be an interval [low, high] with low < high, "
                                 f"got {quoted(value)}")
            object.__setattr__(obj, f.name, (float(value[0]), float(value[1])))
            continue
        if not _is_real(value):
            raise ValueError(f"{where} must be a finite number, got {quoted(value)}")
        if meta.get("type") is int and not isinstance(value, int):
            raise ValueError(f"{where} must be an integer, got {quoted(value)}")
        if "gt" in meta and not value > meta["gt"]:
            raise ValueError(f"{where} must be > {meta['gt']}, got {quoted(value)}")
        if "ge" in meta and "le" in meta and not meta["ge"] <= value <= meta["le"]:
            raise ValueError(f"{where} = {value!r} is outside its plausible range "
                             f"[{meta['ge']:g}, {meta['le']:g}]")
        if "ge" in meta and not value >= meta["ge"]:
            raise ValueError(f"{where} must be >= {meta['ge']}, got {quoted(value)}")
        if meta.get("type") is not int:
            object.__setattr__(obj, f.name, float(value))


def is_finite_number(value: Any) -> bool:
    """Whether ``value`` is a real number (not a bool) that is finite as a float.

    The one test of a number the project reads, from a file, a keyword or the command line:
    an integer too large for a float (``10**400``) is not one, where ``math.isfinite`` would
    raise ``OverflowError``.
    """
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        return False
    try:
        return math.isfinite(float(value))
    except OverflowError:
        return False


def quoted(value: Any, limit: int = 60) -> str:
    """``repr(value)`` cut to ``limit`` characters, for an error message: a message quotes
    a bounded part of what it refuses (a 400-digit number, a mapping of megabytes)."""
    text = repr(value)
    return text if len(text) <= limit else f"{text[:limit]}... ({len(text)} characters)"


def _is_real(value: Any) -> bool:
    return is_finite_number(value)


def _replace(obj: T, overrides: Mapping[str, Any]) -> T:
    """``dataclasses.replace`` that names unknown fields in a ``ValueError`` (validated)."""
    names = {f.name for f in dataclasses.fields(obj)}  # type: ignore[arg-type]
    unknown = sorted(set(overrides) - names)
    if unknown:
        raise ValueError(f"override: unknown {type(obj).__name__} field(s) {unknown}; "
                         f"valid fields are {sorted(names)}")
    return dataclasses.replace(obj, **overrides)  # type: ignore[type-var]


def build(cls: type[T], values: Mapping[str, Any], source: str = "config") -> T:
    """Build dataclass ``cls`` from ``values``.

    Raises:
        ValueError: on an unknown key, a missing key, or an out-of-range value;
            the message names the field and the ``source``.
    """
    if not isinstance(values, Mapping):
        raise ValueError(f"{source}: expected a mapping for {cls.__name__}, got {type(values).__name__}")
    names = {f.name for f in dataclasses.fields(cls)}  # type: ignore[arg-type]
    unknown = sorted(set(values) - names)
    if unknown:
        raise ValueError(f"{source}: unknown {cls.__name__} field(s) {unknown}; "
                         f"valid fields are {sorted(names)}")
    missing = sorted(names - set(values))
    if missing:
        raise ValueError(f"{source}: missing {cls.__name__} field(s) {missing}")
    return cls(**values)


def load(cls: type[T], path: str | Path) -> T:
    """Read ``cls`` from a YAML file (validated; ``replace`` applies overrides)."""
    path = Path(path)
    values = read_yaml(path) or {}
    if not isinstance(values, Mapping):
        raise ValueError(f"{path}: expected a mapping at the top level")
    return build(cls, values, str(path))
