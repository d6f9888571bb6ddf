"""The environment's configuration: the one place where its defaults are written.

Every environment adapter (:class:`~hydro_env.env.HydroImpedanceEnv`,
:class:`~hydro_env.env.HydroImpedanceVectorEnv`, the SB3 ``VecEnv`` of
:mod:`hydro_env.sb3_vec`), the batched core under them and the registration in
``hydro_env/__init__.py`` take an :class:`EnvConfig`; their keyword arguments are its
fields. ``EnvConfig()`` is the registered ``HydroImpedance-v2``; ``EnvConfig.make(V1_DEFAULTS)``
the still registered ``HydroImpedance-v1``.

Example:
    >>> import gymnasium as gym
    >>> import hydro_env
    >>> cfg = hydro_env.EnvConfig(scenario="paper_fig11", agent_dt=0.001)
    >>> env = gym.make("HydroImpedance-v2", config=cfg)          # the same as
    >>> env = gym.make("HydroImpedance-v2", scenario="paper_fig11", agent_dt=0.001)
    >>> env = gym.make("HydroImpedance-v2", config={"scenario": "paper_fig11", "agent_dt": 0.001})

The registration holds :meth:`EnvConfig.plain` of the defaults, plain values only, so that
``EnvSpec.from_json(gym.spec("HydroImpedance-v2").to_json())`` makes the same environment.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import TYPE_CHECKING, Any, TypeAlias, Union

import numpy as np

from .metrics import REWARD_FORMS, RewardWeights, preference_of, weights_of
from .params import ImpedanceParams, is_finite_number, quoted

__all__ = ["ConfigLike", "EnvConfig", "PREFERENCE_DRAW", "V1_DEFAULTS", "is_preference",
           "preference_of", "weights_of"]

if TYPE_CHECKING:
    from .action import ActionMap
    from .policy import InLoopTable
    from .randomize import ScenarioDistribution
    from .scenario import Scenario

#: s, the longest agent step: one step is one compiled call, which Ctrl-C cannot break, so
#: it is kept to a second of plant time (a second of wall time at most on the stiffest
#: plant the substep cap admits; ours, docs/model.md)
MAX_AGENT_DT = 1.0
#: the largest termination penalty (ours: a step's reward stays finite)
MAX_PENALTY = 1e6
#: the range ``preference="random"`` draws each episode's preference from, uniformly (ours:
#: it covers the benchmark's preference set, hydro_env.benchmark.protocol.PREFERENCES, and
#: leaves out the ends, where one of the two objectives is not weighed at all)
PREFERENCE_DRAW = (0.05, 0.95)
#: The fields in which ``HydroImpedance-v1`` differs from the defaults (v2): the saturated
#: per-tick cost and its action-change weight. ``EnvConfig.make(V1_DEFAULTS)`` is v1's
#: config, and its registration holds it (the Version History: HydroImpedanceEnv's docstring).
V1_DEFAULTS: Mapping[str, Any] = MappingProxyType({"reward": "bounded", "w_a": 0.01})


def is_preference(value: Any) -> bool:
    """Whether ``value`` is a preference: a real number in [0, 1] (not a bool)."""
    return _real(value) and 0.0 <= value <= 1.0


def _slot(default: float) -> Any:
    """A numeric field that the compiled kernel reads: it has a slot of the same name in the
    environment settings (``hydro_env._layout.ENV``), generated from these fields."""
    return field(default=default, metadata={"slot": True})


def _real(value: Any) -> bool:  # a finite real number (params.is_finite_number)
    return is_finite_number(value)


@dataclass(frozen=True)
class EnvConfig:
    """Arguments of the environment, checked when made (a ``ValueError`` or ``TypeError``
    naming the field). The scenario is loaded, and the action range and observation kind
    resolved, by the batched core that takes the config."""

    # a built-in name ("train", "paper_fig11" ...), a YAML file, a Scenario or a
    # ScenarioDistribution (docs/scenarios.md)
    scenario: str | Path | Scenario | ScenarioDistribution = "train"
    # False: plain EDOBC, the impedance rule held off (the paper's Figs. 12-13 "without")
    impedance: bool = True
    # False: ideal sensors; None: the scenario's own choice
    sensor_noise: bool | None = True
    # s, the scheduler period: a whole multiple of the 1 ms control period, in (0, 1] (ours)
    agent_dt: float = 0.01
    # -, reward weights of the velocity error, band violation and action change
    # (hydro_env.metrics.RewardWeights holds their defaults and bounds)
    w_v: float = _slot(RewardWeights.w_v)
    w_F: float = _slot(RewardWeights.w_F)
    w_a: float = _slot(RewardWeights.w_a)
    # -, subtracted once when an episode terminates early (an end stop); in [0, 1e6] (ours)
    termination_penalty: float = _slot(100.0)
    # "wide" (log-scaled), "paper" (Table 5, linear) or a hydro_env.ActionMap
    action_range: str | ActionMap = "wide"
    # "quadratic" (v2: the cost is the weighted sum of the two objectives) or "bounded"
    # (v1: saturated cost terms)
    reward: str = "quadratic"
    # "instant" (13 entries), "history" (18) or "controller" (29; hydro_env.features), each
    # also "+preference" (one more)
    observation: str = "instant"
    # other Table 5 ranges and band; None: ImpedanceParams.default()
    impedance_params: ImpedanceParams | None = None
    # a scheduler that sets (m_c, b_c) inside the 1 kHz loop (the paper's fuzzy table);
    # the action is then ignored
    in_loop_table: InLoopTable | None = None
    # -, the trade-off lambda in [0, 1] between the velocity term and the force term of the
    # cost: w_v = 2(1 - lambda), w_F = 2 lambda (weights_of; 0.5 is the default weighting).
    # None: w_v and w_F as given. "random": each episode draws its own from PREFERENCE_DRAW
    # (or takes reset's options["preference"]); the "+preference" observation kinds show it
    preference: float | str | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.impedance, (bool, np.bool_)):
            raise TypeError(f"impedance must be True or False, got {self.impedance!r}")
        if self.sensor_noise is not None and not isinstance(self.sensor_noise, (bool, np.bool_)):
            raise TypeError(f"sensor_noise must be True, False or None, got {self.sensor_noise!r}")
        dt = self.agent_dt
        if not _real(dt) or not 0 < dt <= MAX_AGENT_DT:
            raise ValueError(f"agent_dt must be a number of seconds in (0, {MAX_AGENT_DT:g}], "
                             f"got {quoted(dt)}")
        pen = self.termination_penalty
        if not _real(pen) or not 0.0 <= pen <= MAX_PENALTY:
            raise ValueError(f"termination_penalty must be a number in [0, {MAX_PENALTY:g}], got "
                             f"{quoted(pen)}")
        for name in ("w_v", "w_F", "w_a"):
            if not _real(getattr(self, name)):
                raise ValueError(f"RewardWeights.{name} ({name}) must be a finite number, got "
                                 f"{quoted(getattr(self, name))}")
        imp = self.impedance_params
        if imp is not None and not isinstance(imp, ImpedanceParams):
            raise TypeError(f"impedance_params must be a hydro_env.params.ImpedanceParams, a "
                            f"mapping of its fields or None, got {str(imp)[:80]!r}")
        if self.reward not in REWARD_FORMS:
            raise ValueError(f"reward must be one of {list(REWARD_FORMS)}, got {self.reward!r}")
        pref = self.preference
        if pref is not None:
            if (self.w_v, self.w_F) != (RewardWeights.w_v, RewardWeights.w_F):
                raise ValueError(f"preference sets w_v and w_F (w_v = 2(1 - preference), w_F = "
                                 f"2 preference); give one or the other, got preference={quoted(pref)} "
                                 f"with w_v={self.w_v!r}, w_F={self.w_F!r}")
            if isinstance(pref, str):
                if pref != "random":
                    raise ValueError(f"preference must be a number in [0, 1], 'random' or None, "
                                     f"got {quoted(pref)}")
            elif not is_preference(pref):
                raise ValueError(f"preference must be a number in [0, 1], 'random' or None, got "
                                 f"{quoted(pref)}")
        self.weights()  # the weights' own checks (types, bounds)

    @classmethod
    def make(cls, config: EnvConfig | Mapping[str, Any] | None = None, **overrides: Any
             ) -> EnvConfig:
        """``config`` (default ``EnvConfig()``; a mapping of fields is read by
        :meth:`from_mapping`) with ``overrides`` of its fields; an unknown name is a
        ``TypeError`` naming it, as a misspelled keyword argument is."""
        if config is None:
            base = cls()
        elif isinstance(config, cls):
            base = config
        elif isinstance(config, Mapping):
            base = cls.from_mapping(config)
        else:
            raise TypeError(f"config must be an EnvConfig, a mapping of its fields or None, got "
                            f"{type(config).__name__}")
        cls._check_names(overrides, "keyword argument(s)")
        cls._check_weighting(overrides, "keyword arguments")
        return dataclasses.replace(base, **overrides) if overrides else base

    @classmethod
    def _check_names(cls, names: Mapping[str, Any], what: str) -> None:
        unknown = sorted(set(names) - set(cls.names()))
        if unknown:
            raise TypeError(f"unexpected {what} {unknown}; the environment takes "
                            f"{', '.join(cls.names())}")

    @classmethod
    def from_mapping(cls, values: Mapping[str, Any]) -> EnvConfig:
        """The config of ``values``, a mapping of some of its fields (the others keep their
        defaults), as :meth:`plain` writes it or as JSON and YAML read it. An unknown key is a
        ``TypeError`` naming it; ``impedance_params`` may be a mapping of
        :class:`~hydro_env.params.ImpedanceParams` fields over their defaults."""
        cls._check_names(values, "config key(s)")
        fields = dict(values)
        imp = fields.get("impedance_params")
        if isinstance(imp, Mapping):
            fields["impedance_params"] = ImpedanceParams.default().replace(**imp)
        cls._check_weighting(values, "config")
        return cls(**fields)

    @staticmethod
    def _check_weighting(given: Mapping[str, Any], what: str) -> None:
        """A preference and the weights it sets given together (even at their defaults) is
        a ``ValueError``: one of them would be ignored."""
        weights = sorted({"w_v", "w_F"} & set(given))
        if given.get("preference") is not None and weights:
            raise ValueError(f"preference sets w_v and w_F (w_v = 2(1 - preference), w_F = 2 "
                             f"preference); give one or the other, got preference="
                             f"{given['preference']!r} with {', '.join(weights)} in the {what}")

    def plain(self) -> dict[str, Any]:
        """The fields as plain values (strings, numbers, booleans, None, and a mapping for
        ``impedance_params``), which JSON and YAML write and :meth:`from_mapping` reads back
        to an equal config. A field that holds an object without a plain form (a
        ``Scenario``, an ``ActionMap``, an in-loop table) is a ``TypeError`` naming it."""
        out: dict[str, Any] = {}
        for name in self.names():
            value = getattr(self, name)
            if isinstance(value, Path):
                value = str(value)
            elif name == "impedance_params" and value is not None:
                value = {f.name: float(getattr(value, f.name)) for f in dataclasses.fields(value)}
            elif isinstance(value, (np.bool_, np.integer, np.floating)):
                value = value.item()
            if not (value is None or isinstance(value, (str, bool, int, float, dict))):
                raise TypeError(f"config field {name} holds a {type(value).__name__}, which has "
                                f"no plain form; give it by name or as a file")
            out[name] = value
        return out

    @classmethod
    def slots(cls) -> tuple[str, ...]:
        """The numeric fields the compiled kernel reads, in order (``hydro_env._layout.ENV``
        begins with them)."""
        return tuple(f.name for f in dataclasses.fields(cls) if f.metadata.get("slot"))

    def slot_values(self) -> dict[str, float]:
        """The :meth:`slots` of this config, as floats (the weights of a fixed preference)."""
        out = {name: float(getattr(self, name)) for name in self.slots()}
        out["w_v"], out["w_F"] = self.velocity_force_weights()
        return out

    def velocity_force_weights(self) -> tuple[float, float]:
        """(w_v, w_F): of the config's numeric preference, else its w_v and w_F
        (``preference="random"``: the default weighting, which each episode replaces with
        its own draw)."""
        if self.preference is not None and not isinstance(self.preference, str):
            return weights_of(float(self.preference))
        return float(self.w_v), float(self.w_F)

    @classmethod
    def names(cls) -> tuple[str, ...]:
        """The fields, in order: the environment's keyword arguments."""
        return tuple(f.name for f in dataclasses.fields(cls))

    def weights(self) -> RewardWeights:
        """The per-tick cost's :class:`~hydro_env.metrics.RewardWeights`."""
        w_v, w_F = self.velocity_force_weights()
        return RewardWeights(w_v=w_v, w_F=w_F, w_a=self.w_a, bounded=self.reward == "bounded")


#: What the environments' ``config=`` takes: an EnvConfig, a mapping of some of its fields
#: (:meth:`EnvConfig.from_mapping`), or None for the defaults.
ConfigLike: TypeAlias = Union[EnvConfig, Mapping[str, Any], None]  # noqa: UP007 - a runtime alias
