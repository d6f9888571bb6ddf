"""Learned impedance schedulers (stable-baselines3) for hydro-impedance.

Installed as ``hydro_env.agents`` (the repository's ``agents/`` folder).

- ``hydro-train``: training, resume, sweeps
  (:mod:`hydro_env.agents.train`).
- :func:`load_scheduler`: a trained model as a policy with the baselines' ``predict`` shape.
- :func:`load_shipped`: a shipped scheduler by alias (``"ppo"``); :func:`shipped_model_path`
  gives its file.
- :func:`validation_metrics`: the fixed validation set (Figs. 11-14 + 500 ``train`` draws).
"""

from typing import Any

#: the package's names, loaded from :mod:`hydro_env.agents.scheduler` (``ResidualVecEnv`` from
#: :mod:`hydro_env.agents.wrappers`) when first asked for,
#: so that ``hydro_env.agents.policies`` (the policy registry) comes without torch
__all__ = ["SHIPPED", "LearnedScheduler", "ResidualVecEnv", "load_scheduler", "load_shipped",
           "shipped_model_path", "validation_metrics"]


def __getattr__(name: str) -> Any:
    if name in __all__:
        try:
            import importlib

            home = importlib.import_module(
                f"{__name__}.{'wrappers' if name == 'ResidualVecEnv' else 'scheduler'}")
        except ModuleNotFoundError as exc:  # the base install: no torch or stable-baselines3
            raise ImportError(f"hydro_env.agents.{name} needs {exc.name} (the agents extra): "
                              "pip install 'hydro-impedance[agents]'") from exc
        return getattr(home, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
