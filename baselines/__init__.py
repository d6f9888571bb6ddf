"""Baseline impedance schedulers for hydro-impedance.

- :class:`FuzzyScheduler`: the paper's Mamdani fuzzy table, exact and fast.
  As a policy (``predict``) it decides every agent step; passed as
  ``in_loop_table=`` to the env (or as ``schedule=`` to ``run_scenario``) it runs
  at every 1 ms tick inside the compiled loop, as in the paper (FICEDOB).
- :func:`load_fuzzy`: that class with a shipped table, the paper's or a learned one
  (``fuzzy_tuned``: CMA-ES on the closed-loop cost; ``fuzzy_distilled``: the
  shipped agent fitted as a table), made by ``hydro-fuzzy`` (:mod:`hydro_env.baselines.fuzzy_learn`).
- :class:`FixedImpedance`: a constant (m_c, b_c).
- :func:`load_best_fixed`: the grid-searched best constant over the wide range
  (``configs/best_fixed.yaml``) or the paper's box (``name="best_fixed_paper"``).
- :class:`SwitchingImpedance` and :func:`load_switching`: one damping under
  overload, another otherwise (``configs/switching.yaml``).
- :func:`oracle_costs`: the best constant per episode in hindsight
  (``oracle_const``), the ceiling of every constant policy (not deployable).
- :class:`MpcScheduler` and :func:`load_mpc`: receding-horizon scheduling on the batched
  simulator (``mpc``, deployable; ``mpc_privileged``, the true plant: not deployable).
- Plain EDOBC is the environment with ``impedance=False`` (the action is ignored).

Every policy has SB3's ``predict(observation, state, episode_start, deterministic)``
shape, so ``hydro_env.evaluation.episode_metrics_batch`` serves them all.
"""

from .best_fixed import load_best_fixed
from .fixed import FixedImpedance
from .fuzzy import FuzzyScheduler, load_fuzzy, load_fuzzy_config
from .mpc import MpcScheduler, MpcSettings, load_mpc
from .oracle import load_oracle, oracle_costs
from .switching import SwitchingImpedance, load_switching

__all__ = ["FixedImpedance", "FuzzyScheduler", "MpcScheduler", "MpcSettings",
           "SwitchingImpedance", "load_best_fixed", "load_fuzzy", "load_fuzzy_config",
           "load_mpc", "load_oracle", "load_switching", "oracle_costs"]
