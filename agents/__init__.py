"""Learned impedance schedulers (stable-baselines3) for hydro-impedance.

- ``hydro-train`` / ``python -m agents.train``: training, resume, sweeps (:mod:`agents.train`).
- :func:`load_scheduler`: a trained model as a policy with the baselines' ``predict`` shape.
- :func:`validation_metrics`: the fixed validation set (Figs. 11-14 + 500 ``train`` draws).
"""

from .scheduler import LearnedScheduler, ResidualVecEnv, load_scheduler, validation_metrics

__all__ = ["LearnedScheduler", "ResidualVecEnv", "load_scheduler", "validation_metrics"]
