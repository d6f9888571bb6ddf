"""Baseline impedance schedulers for hydro-impedance.

- :class:`FuzzyScheduler`: the paper's Mamdani fuzzy table (SPEC §6), exact and fast.
  As a policy (``predict``) it decides every agent step; passed as
  ``inner_scheduler=`` to the env (or as ``schedule=`` to ``run_scenario``) it runs
  at every 1 ms tick inside the compiled loop, as in the paper (FICEDOB).
- :class:`FixedImpedance`: a constant (m_c, b_c).
- :func:`load_best_fixed`: the grid-searched best constant (``configs/best_fixed.yaml``).
- Plain EDOBC is the environment with ``impedance=False`` (the action is ignored).

Every policy has SB3's ``predict(observation, state, episode_start, deterministic)``
shape, so ``hydro_env.evaluation.episode_metrics_batch`` serves them all.
"""

from .best_fixed import load_best_fixed
from .fixed import FixedImpedance
from .fuzzy import FuzzyScheduler, load_fuzzy_config

__all__ = ["FixedImpedance", "FuzzyScheduler", "load_best_fixed", "load_fuzzy_config"]
