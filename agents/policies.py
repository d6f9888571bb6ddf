"""The one registry of schedulers by name: ``hydro-bench``, ``record``, ``hydro-export`` and
``hydro-fuzzy distill`` all resolve a policy here.

A name is one of :data:`NAMED` (the baselines, plain EDOBC and the ``oracle_const``
reference), ``fixed:<m_c>,<b_c>`` (a constant, two comma fields), a shipped scheduler's
alias (``ppo``), or the path of an SB3 model ``.zip`` with its sidecar. A model file is
named by its stem, or by its path where the stem is a reserved name: a file never stands
in for a baseline or a reference (``fuzzy.zip`` is not ``fuzzy``).
"""

from __future__ import annotations

import importlib.util
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from hydro_env.agents.shipped import SHIPPED_MODELS, model_file
from hydro_env.benchmark.outdir import path_is
from hydro_env.policy import Policy

#: The named policies of the benchmark, in ladder order (besides the constants
#: ``fixed:<m_c>,<b_c>``, the shipped aliases and model files).
NAMED = ("edobc", "fuzzy", "best_fixed_paper", "best_fixed", "switching", "fuzzy_tuned",
         "fuzzy_distilled", "mpc", "mpc_privileged", "oracle_const")
#: The references no rig can run: the true plant (``mpc_privileged``) or hindsight
#: (``oracle_const``). Tables bold, and dominance checks compare with, the others only.
NOT_DEPLOYABLE = ("mpc_privileged", "oracle_const")


#: what a learned scheduler needs beyond the base install, and the extra that brings it
LEARNER_MODULES = ("torch", "stable_baselines3")
LEARNERS_INSTALL = "pip install 'hydro-impedance[agents]'"


class PolicyError(ValueError):
    """A name that is no policy, or a policy where another kind is needed."""


def missing_learners() -> list[str]:
    """The modules of :data:`LEARNER_MODULES` that are not installed (the base install)."""
    return [m for m in LEARNER_MODULES if importlib.util.find_spec(m) is None]


def require_learners(what: str) -> None:
    """A :class:`PolicyError` naming the extra to install when the learners are missing."""
    missing = missing_learners()
    if missing:
        raise PolicyError(f"{what} needs {', '.join(missing)} (the agents extra): "
                          f"{LEARNERS_INSTALL}")


@dataclass(frozen=True)
class PolicySpec:
    """A parsed policy name."""

    name: str  # as shown in the tables
    kind: str  # fuzzy | edobc | best_fixed | fixed | model | cost_to_go
    arg: Any = None


def parse_policies(text: str, trust: bool = False) -> list[PolicySpec]:
    """Parse a comma list of policies (``fixed:<m_c>,<b_c>`` spans two comma fields).

    ``trust``: model files load the plain SB3 way (unpickling), see ``--trust-model``.
    """
    tokens = [t.strip() for t in text.split(",") if t.strip()]
    specs: list[PolicySpec] = []
    i = 0
    while i < len(tokens):
        tok = tokens[i]
        if tok in NAMED:
            specs.append(PolicySpec(tok, tok))
        elif tok.startswith("fixed:"):
            if i + 1 >= len(tokens):
                raise PolicyError(f"policy {tok!r}: expected fixed:<m_c>,<b_c>")
            try:
                m_c, b_c = float(tok[6:]), float(tokens[i + 1])
            except ValueError:
                raise PolicyError(f"policy {tok},{tokens[i + 1]}: expected fixed:<m_c>,<b_c> with "
                                 "numbers") from None
            from hydro_env.baselines import FixedImpedance

            try:
                FixedImpedance(m_c, b_c)
            except ValueError as exc:
                raise PolicyError(f"policy {tok},{tokens[i + 1]}: {exc}") from None
            specs.append(PolicySpec(f"fixed:{m_c:g},{b_c:g}", "fixed", (m_c, b_c)))
            i += 1
        elif tok in SHIPPED_MODELS:  # a shipped scheduler by alias
            specs.append(PolicySpec(tok, "model", str(model_file(tok))))
        elif tok.endswith(".pt"):  # a cost-to-go network (hydro_env.agents.amortized)
            if not path_is(Path(tok), "is_file"):
                raise PolicyError(f"policy {tok!r}: no cost-to-go network at that path")
            name = Path(tok).stem
            if name in NAMED or name in SHIPPED_MODELS:
                name = tok
            specs.append(PolicySpec(name, "cost_to_go", str(Path(tok).resolve())))
        elif tok.endswith(".zip") or path_is(Path(tok), "exists"):
            if not path_is(Path(tok), "is_file"):
                raise PolicyError(f"policy {tok!r}: no model file at that path")
            # a file is named by its stem, or by its path where the stem is a built-in's
            # name: a model never stands in for a reference row (fuzzy.zip, oracle_const.zip)
            name = Path(tok).stem
            if name in NAMED or name in SHIPPED_MODELS:
                name = tok
            specs.append(PolicySpec(name, "trusted_model" if trust else "model",
                                    str(Path(tok).resolve())))
        else:
            raise PolicyError(f"unknown policy {tok!r} ({', '.join(NAMED + tuple(SHIPPED_MODELS))}, "
                             "fixed:<m_c>,<b_c>, a path to a .zip model or to a .pt cost-to-go network)")
        i += 1
    if not specs:
        raise PolicyError("no policies given")
    names = [s.name for s in specs]
    if len(set(names)) != len(names):
        raise PolicyError(f"duplicate policies in {names}")
    return specs


def build_policy(spec: PolicySpec) -> tuple[Policy | None, dict[str, Any]]:
    """The policy object and the env arguments it needs."""
    if spec.kind == "edobc":
        return None, {"impedance": False}
    if spec.kind == "fuzzy":
        from hydro_env.baselines import FuzzyScheduler

        return FuzzyScheduler(), {}
    if spec.kind in ("best_fixed", "best_fixed_paper"):
        from hydro_env.baselines import load_best_fixed

        return load_best_fixed(name=spec.kind), {}
    if spec.kind == "switching":
        from hydro_env.baselines import load_switching

        return load_switching(), {}
    if spec.kind in ("fuzzy_tuned", "fuzzy_distilled"):
        from hydro_env.baselines import load_fuzzy

        return load_fuzzy(spec.kind), {}
    if spec.kind in ("mpc", "mpc_privileged"):
        from hydro_env.baselines import load_mpc

        return load_mpc(privileged=spec.kind == "mpc_privileged"), {}
    if spec.kind == "fixed":
        from hydro_env.baselines import FixedImpedance

        return FixedImpedance(*spec.arg), {}
    require_learners(f"the learned scheduler {spec.name!r}")
    if spec.kind == "cost_to_go":
        from .amortized import load

        try:
            net = load(spec.arg)
        except (ValueError, FileNotFoundError) as exc:
            raise PolicyError(str(exc)) from None
        return net, dict(net.env_kwargs)
    from .scheduler import load_scheduler

    policy = load_scheduler(spec.arg, trust=spec.kind == "trusted_model")
    return policy, dict(policy.env_kwargs or {})  # the environment it was trained in


def parse_policy(text: str, trust: bool = False) -> PolicySpec:
    """Exactly one policy (:func:`parse_policies`)."""
    specs = parse_policies(text, trust)
    if len(specs) != 1:
        raise PolicyError(f"one policy, please: {text!r}")
    return specs[0]


def model_path(text: str) -> Path:
    """The file of a learned scheduler given by alias or path (what ``hydro-export`` and
    ``hydro-fuzzy distill`` take); another kind of policy is a :class:`PolicyError`."""
    spec = parse_policy(text)
    if spec.kind not in ("model", "trusted_model", "cost_to_go"):
        raise PolicyError(f"{text!r} is not a learned scheduler: give a shipped alias "
                          f"({', '.join(SHIPPED_MODELS)}), the path of a model .zip or of a "
                          ".pt cost-to-go network")
    require_learners(f"the learned scheduler {spec.name!r}")
    return Path(spec.arg)
