"""hydro-impedance: a Gymnasium environment of an electro-hydraulic actuator.

The closed loop of Li et al., "Fuzzy impedance control of an electro-hydraulic
actuator with an extended disturbance observer" (FITEE 2019): plant, sensors,
EDOBC inner loop and impedance rule. See README.md and ../shared/SPEC.md.
"""

from .metrics import METRIC_NAMES, RewardWeights, episode_metrics
from .params import (
    ActuatorParams,
    EdobcParams,
    ImpedanceParams,
    SensorParams,
    SimParams,
    config_dir,
)
from .scenario import Scenario, builtin_scenarios, load_scenario, parse_scenario
from .sim import ScenarioResult, action_of, run_scenario, simulate_open_loop

__all__ = [
    "METRIC_NAMES", "ActuatorParams", "EdobcParams", "ImpedanceParams", "RewardWeights",
    "Scenario", "ScenarioResult", "SensorParams", "SimParams", "action_of", "builtin_scenarios",
    "config_dir", "episode_metrics", "load_scenario", "parse_scenario", "run_scenario",
    "simulate_open_loop",
]
__version__ = "0.1.0"
