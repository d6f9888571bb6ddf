"""Learned impedance schedulers (stable-baselines3) for hydro-impedance.

Installed as ``hydro_env.agents`` (the repository's ``agents/`` folder).

- ``hydro-train`` / ``python -m hydro_env.agents.train``: training, resume, sweeps
  (:mod:`hydro_env.agents.train`).
- :func:`load_scheduler`: a trained model as a policy with the baselines' ``predict`` shape.
- :func:`load_shipped`: a shipped scheduler by alias (``"ppo"``); :func:`shipped_model_path`
  gives its file.
- :func:`validation_metrics`: the fixed validation set (Figs. 11-14 + 500 ``train`` draws).
"""

from hydro_env._startup import deferred_sigint

# torch's pybind11 code aborts on a Ctrl-C raised inside its import: deferred until it is in
with deferred_sigint():
    from .scheduler import (
        SHIPPED,
        LearnedScheduler,
        ResidualVecEnv,
        load_scheduler,
        load_shipped,
        shipped_model_path,
        validation_metrics,
    )

__all__ = ["SHIPPED", "LearnedScheduler", "ResidualVecEnv", "load_scheduler", "load_shipped",
           "shipped_model_path", "validation_metrics"]
