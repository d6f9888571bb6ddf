"""The observation kinds: the instant observation (the default) and the optional history
features (kernel vs reference)."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import hydro_env
from hydro_env import HydroImpedanceEnv
from hydro_env.features import (
    HISTORY_ENTRIES,
    OBSERVATIONS,
    TAU_FAST,
    TAU_SLOW,
    history_features,
    obs_names,
)
from hydro_env.metrics import RewardWeights, reference_velocity
from hydro_env.params import ImpedanceParams, SimParams


def _rollout(observation: str, seed: int, scenario: str = "train", n: int = 300
             ) -> tuple[HydroImpedanceEnv, list[np.ndarray], list[float], np.ndarray]:
    """A seeded random rollout; ``env.start_features`` holds the filters after the reset."""
    env = HydroImpedanceEnv(scenario=scenario, observation=observation, render_mode="rgb_array")
    obs, _ = env.reset(seed=seed)
    env.start_features = env.core.FEAT[0].copy()  # type: ignore[attr-defined]
    rng = np.random.default_rng(seed)
    observations, rewards = [obs], []
    for _ in range(n):
        obs, r, term, trunc, _ = env.step(rng.uniform(-1, 1, 2).astype(np.float32))
        observations.append(obs)
        rewards.append(float(r))
        if term or trunc:
            break
    return env, observations, rewards, obs


def test_the_observation_kinds_share_the_dynamics() -> None:
    """Either observation kind gives identical rewards, metrics and common entries for the
    same seed and actions: the option changes what is observed, never an episode."""
    runs = {k: _rollout(k, seed=7) for k in ("instant", "history")}
    assert runs["instant"][2] == runs["history"][2]
    common = [n for n in obs_names("instant") if n in obs_names("history")]
    for name in common:
        i, h = obs_names("instant").index(name), obs_names("history").index(name)
        assert np.array_equal(np.array(runs["instant"][1])[:, i],
                              np.array(runs["history"][1])[:, h]), name
    assert "time" not in obs_names("history") and len(obs_names("history")) == 18
    assert obs_names("instant") == hydro_env.OBS_NAMES and len(hydro_env.OBS_NAMES) == 13
    env = gym.make("HydroImpedance-v2")  # the registered default is the instant kind
    assert env.spec is not None and env.spec.kwargs["config"]["observation"] == "instant"
    assert env.observation_space.shape == (len(OBSERVATIONS["instant"]),)
    env = gym.make("HydroImpedance-v2", observation="history")
    assert env.observation_space.shape == (18,)
    assert hydro_env.ENV_ID == "HydroImpedance-v2"


def test_the_instant_kind_skips_the_history_filters() -> None:
    """The kernel runs the four filters only for the history kind (no work for the default)."""
    env, *_ = _rollout("instant", seed=2, n=50)
    assert np.array_equal(env.core.FEAT[0], env.start_features)
    env, *_ = _rollout("history", seed=2, n=50)
    assert not np.array_equal(env.core.FEAT[0], env.start_features)


@pytest.mark.parametrize("scenario", ["train", "paper_fig11"])
def test_history_features_match_the_reference(scenario: str) -> None:
    """The kernel's 1 kHz low-passes equal the plain reference on the episode's own traces,
    to 1e-9 (the same measured signals, filtered again in Python)."""
    env, observations, _, _ = _rollout("history", seed=3, scenario=scenario, n=400)
    traces = env.traces()
    weights = RewardWeights()
    imp = ImpedanceParams.default()
    names = obs_names("history")
    v_ref = reference_velocity(env.scenario.velocity_nominal, weights)
    filters = HISTORY_ENTRIES[:4]  # the four low-passes, named as their observation entries
    start = dict(zip(filters, env.start_features, strict=True))
    # the filters start settled on the reset's inputs: the first observation shows them
    for entry, value in start.items():
        assert observations[0][names.index(entry)] == np.float32(value)
    ref = history_features(start, traces, v_ref, imp.delta_frac, weights.delta_floor,
                           SimParams.default().dt_control)
    ticks = env.core.n_ticks
    for entry in filters:
        got = np.array([o[names.index(entry)] for o in observations[1:]], dtype=float)
        want = ref[entry][ticks - 1::ticks][: got.size]
        scale = max(float(np.max(np.abs(want))), 1.0)
        # the observation is float32: compare at its resolution, the float64 kernel state
        # is compared exactly below
        assert np.max(np.abs(got - want)) <= 2e-6 * scale, entry
    # the float64 filter state after the last step against the reference's last value
    state = dict(zip(filters, env.core.FEAT[0], strict=True))
    for entry, value in state.items():
        assert value == pytest.approx(ref[entry][-1], rel=1e-9, abs=1e-12), entry


def test_history_filters_have_their_time_constants() -> None:
    """A band ratio held constant: the fast filter reaches 1 - 1/e of it after TAU_FAST."""
    from hydro_env.features import pole

    a = pole(TAU_FAST, 1e-3)
    y = 0.0
    for _ in range(int(round(TAU_FAST / 1e-3))):
        y += (1 - a) * (1.0 - y)
    assert y == pytest.approx(1 - np.exp(-1), rel=1e-9)
    assert pole(TAU_SLOW, 1e-3) > a


def test_unknown_observation_kind_is_refused() -> None:
    with pytest.raises(ValueError, match="observation must be one of"):
        HydroImpedanceEnv(observation="full")


def _controller_reference(env: HydroImpedanceEnv) -> dict[str, float]:
    """The controller entries of the last full step, recomputed by the plain reference from
    the core's controller state and the step's last trace row."""
    from hydro_env._layout import CONTROLLER, TRACE
    from hydro_env.features import controller_entries
    from hydro_env.params import ActuatorParams, EdobcParams

    c = CONTROLLER.unpack(env.core.C[0])
    last = env.core.TRACE[0, -1]
    measured = {"x1": c["y_prev"], "x2": last[TRACE.ix.velocity_measured], "P1": c["P1f"],
                "P2": c["P2f"], "F_L": c["F_f"], "u_l": last[TRACE.ix.load_command]}
    imp, model = ImpedanceParams.default(), ActuatorParams.default()
    return controller_entries(measured, c, model, EdobcParams.default(), imp.v_max,
                              imp.dF_Lmax, model.u_max)


@pytest.mark.parametrize("scenario", ["train", "paper_fig13"])
def test_controller_entries_match_the_reference(scenario: str) -> None:
    """Every controller entry the kernel fills equals the plain reference computed from the
    controller's state after the step, at float32 resolution, at every step."""
    from hydro_env.features import CONTROLLER_ENTRIES

    env = HydroImpedanceEnv(scenario=scenario, observation="controller")
    names = obs_names("controller")
    obs, _ = env.reset(seed=5)
    rng = np.random.default_rng(5)
    moved = set()
    for _ in range(150):
        obs, _, term, trunc, _ = env.step(rng.uniform(-1, 1, 2).astype(np.float32))
        ref = _controller_reference(env)
        for entry in CONTROLLER_ENTRIES:
            got = float(obs[names.index(entry)])
            assert got == pytest.approx(np.float32(ref[entry]), rel=1e-6, abs=1e-7), entry
            if abs(got) > 1e-6:
                moved.add(entry)
        if term or trunc:
            break
    # every entry carries a signal on these episodes (none is a constant zero)
    assert moved == set(CONTROLLER_ENTRIES)


def test_the_controller_kind_shares_the_dynamics_and_holds_what_mpc_reads() -> None:
    """The controller kind changes no episode (the same rewards and common entries as the
    instant kind), and the deployable ``mpc``'s rollout start is rebuilt from its entries:
    the measured position and velocity, the filtered pressures, the load pressure from the
    load force, the spool at the last command and EDOBC's d_hat."""
    from hydro_env._layout import BLOCK, STATE
    from hydro_env.baselines.mpc import rollout_blocks
    from hydro_env.params import ActuatorParams

    runs = {k: _rollout(k, seed=11, n=120) for k in ("instant", "controller")}
    assert runs["instant"][2] == runs["controller"][2]
    names = obs_names("controller")
    assert len(names) == 29 and "time" not in names
    for name in obs_names("instant"):
        if name in names:
            assert np.array_equal(np.array(runs["instant"][1])[:, obs_names("instant").index(name)],
                                  np.array(runs["controller"][1])[:, names.index(name)]), name
    env, _, _, obs = runs["controller"]
    core = env.core
    start = rollout_blocks(core.S[:1], core.TRACE[:1, -1], privileged=False, nominal_substeps=4)[0]
    x = start[BLOCK.start.x:BLOCK.stop.x]
    model, imp = ActuatorParams.default(), ImpedanceParams.default()
    o = dict(zip(names, obs.astype(float), strict=True))
    rebuilt = {
        "x1": model.x_min + (o["position"] + 1.0) / 2.0 * (model.x_max - model.x_min),
        "x2": o["velocity_measured"] * imp.v_max,
        "P1": o["pressure_1"] * model.Ps, "P2": o["pressure_2"] * model.Ps,
        "PL": o["load_force"] * imp.dF_Lmax / model.A_L + model.Pt,
        "xv": o["valve"] * model.u_max,
    }
    for key, value in rebuilt.items():
        want = x[STATE.names.index(key)]
        assert value == pytest.approx(want, rel=1e-6, abs=1e-9 * max(1.0, abs(want)) + 1e-7), key
    from hydro_env.scenario import PH

    d_hat = start[BLOCK.start.dist + PH.offset]  # the held disturbance: EDOBC's d_hat
    assert o["disturbance_estimate"] * imp.dF_Lmax == pytest.approx(d_hat, rel=1e-6, abs=1e-3)
    assert gym.make("HydroImpedance-v2", observation="controller+preference"
                    ).observation_space.shape == (30,)
