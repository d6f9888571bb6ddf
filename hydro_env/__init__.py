"""hydro-impedance: a Gymnasium environment of an electro-hydraulic actuator.

The closed loop of Li et al., "Fuzzy impedance control of an electro-hydraulic
actuator with an extended disturbance observer" (FITEE 2019): plant, sensors,
EDOBC inner loop and impedance rule. See README.md and docs/ (docs/env.md for the environment).
"""

from ._startup import announce_compilation as _announce_compilation
from ._startup import deferred_sigint as _deferred_sigint
from ._startup import deliver_swallowed_interrupts as _deliver_swallowed_interrupts
from ._startup import early_interrupts as _early_interrupts

# a Ctrl-C while the compiled dependencies load is acted on after them (hydro_env._startup)
with _deferred_sigint():
    from gymnasium.envs.registration import register as _register  # noqa: E402

    from .action import ACTION_RANGES, ActionMap
    from .config import V1_DEFAULTS, EnvConfig
    from .env import OBS_NAMES, HydroImpedanceEnv, HydroImpedanceVectorEnv  # noqa: E402
    from .metrics import CONSTRAINT_BUDGETS, METRIC_NAMES, RewardWeights, episode_metrics
    from .params import (
        ActuatorParams,
        EdobcParams,
        ImpedanceParams,
        SensorParams,
        SimParams,
    )
    from .policy import InLoopTable, Policy
    from .randomize import ScenarioDistribution, load_scenario_source  # noqa: E402
    from .scenario import Scenario, builtin_scenarios, load_scenario, parse_scenario
    from .sim import ScenarioResult, run_scenario, simulate_open_loop
    from .yaml_files import config_dir

_announce_compilation()  # a cold first use says that it compiles, once (hydro_env._startup)
_deliver_swallowed_interrupts()  # a Ctrl-C while numba compiles is not lost (the same)
_early_interrupts()  # a command's process: Ctrl-C while it starts is one line (the same)

#: The environment's id (its Version History: HydroImpedanceEnv's docstring).
ENV_ID = "HydroImpedance-v2"
#: The previous version, still registered so that its results reproduce (Gymnasium's rule:
#: old versions stay): the saturated cost (``EnvConfig.make(V1_DEFAULTS)``).
ENV_ID_V1 = "HydroImpedance-v1"
for _id, _config in ((ENV_ID, EnvConfig()), (ENV_ID_V1, EnvConfig.make(V1_DEFAULTS))):
    _register(
        id=_id,
        entry_point="hydro_env.env:HydroImpedanceEnv",
        vector_entry_point="hydro_env.env:HydroImpedanceVectorEnv",
        # None on purpose: episodes end with their scenario (floor(duration/agent_dt) steps),
        # so the environment truncates itself; a fixed TimeLimit would cut other scenarios.
        max_episode_steps=None,
        # the defaults, written in EnvConfig only, as plain values (EnvConfig.plain), so that
        # the spec round-trips through EnvSpec.to_json / from_json; spec.kwargs shows them,
        # and gym.make's keywords replace its fields (config=EnvConfig(...) or a mapping)
        kwargs={"config": _config.plain()},
    )

#: The multi-objective version (MO-Gymnasium's convention: vector reward, reward_space).
MO_ENV_ID = "mo-hydro-impedance-v2"
MO_ENV_ID_V1 = "mo-hydro-impedance-v1"
for _id, _config in ((MO_ENV_ID, EnvConfig()), (MO_ENV_ID_V1, EnvConfig.make(V1_DEFAULTS))):
    _register(id=_id, entry_point="hydro_env.mo_env:HydroImpedanceMOEnv",
              max_episode_steps=None, kwargs={"config": _config.plain()})
del _id, _config

__all__ = [
    "ACTION_RANGES", "CONSTRAINT_BUDGETS", "ActionMap", "ENV_ID", "ENV_ID_V1", "EnvConfig",
    "MO_ENV_ID", "MO_ENV_ID_V1", "V1_DEFAULTS",
    "OBS_NAMES",
    "HydroImpedanceEnv",
    "HydroImpedanceVectorEnv",
    "InLoopTable", "Policy",
    "ScenarioDistribution",
    "load_scenario_source",
    "METRIC_NAMES", "ActuatorParams", "EdobcParams", "ImpedanceParams", "RewardWeights",
    "Scenario", "ScenarioResult", "SensorParams", "SimParams", "builtin_scenarios",
    "config_dir", "episode_metrics", "load_scenario", "parse_scenario", "run_scenario",
    "simulate_open_loop",
]
__version__ = "0.1.0"


def __getattr__(name: str):  # noqa: ANN202 - lazy, so that `import hydro_env` does not load torch
    if name in ("make_sb3_vec_env", "HydroImpedanceSB3VecEnv"):
        try:
            from . import sb3_vec
        except ModuleNotFoundError as exc:  # the base install: no stable-baselines3
            raise ImportError(f"hydro_env.{name} needs {exc.name} (the agents extra): "
                              "pip install 'hydro-impedance[agents]'") from exc
        return getattr(sb3_vec, name)
    raise AttributeError(f"module 'hydro_env' has no attribute {name!r}")
