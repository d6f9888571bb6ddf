"""HydroImpedance-v2: registration, checkers, determinism, observation, reward, episode end."""

from __future__ import annotations

import dataclasses
import math
import pickle
import subprocess
import sys
import warnings
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import proc_work
import pytest
from gymnasium.utils.env_checker import check_env
from stable_baselines3.common.env_checker import check_env as sb3_check_env

import hydro_env
from hydro_env import (
    EnvConfig,
    HydroImpedanceEnv,
    HydroImpedanceVectorEnv,
    builtin_scenarios,
    parse_scenario,
    run_scenario,
)
from hydro_env._kernel import score_ticks
from hydro_env._layout import ACCUM, ENV, N_TR, TR, E
from hydro_env.metrics import RewardWeights, cost_terms
from hydro_env.sb3_vec import make_sb3_vec_env

SCENARIOS = builtin_scenarios()


def rollout(env: gym.Env, seed: int, n: int, actions: np.ndarray | None = None) -> list:
    obs, _ = env.reset(seed=seed)
    out = [obs]
    rng = np.random.default_rng(123)
    for k in range(n):
        a = actions[k] if actions is not None else rng.uniform(-1, 1, 2).astype(np.float32)
        obs, r, term, trunc, info = env.step(a)
        out.append((obs, r, term, trunc, info))
        if term or trunc:
            break
    return out


def test_registered() -> None:
    spec = gym.spec("HydroImpedance-v2")
    assert spec.entry_point == "hydro_env.env:HydroImpedanceEnv"
    assert spec.vector_entry_point == "hydro_env.env:HydroImpedanceVectorEnv"
    env = gym.make("HydroImpedance-v2")
    assert isinstance(env.unwrapped, HydroImpedanceEnv)


def test_make_with_module_prefix_without_import() -> None:
    code = ("import gymnasium as gym; env = gym.make('hydro_env:HydroImpedance-v2'); "
            "o, _ = env.reset(seed=0); print(o.shape)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=300, check=True)
    assert out.stdout.strip() == "(13,)"


@pytest.mark.parametrize("scenario", ["default", *SCENARIOS])
def test_checkers_record_no_warnings(scenario: str) -> None:
    kwargs = {} if scenario == "default" else {"scenario": scenario}
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        env = gym.make("HydroImpedance-v2", **kwargs)  # with the PassiveEnvChecker
        env.reset(seed=0)
        env.step(env.action_space.sample())
        check_env(env.unwrapped)
        sb3_check_env(HydroImpedanceEnv(**kwargs), warn=True)
        check_env(gym.make("HydroImpedance-v2", render_mode="rgb_array", **kwargs).unwrapped)
    assert [str(w.message) for w in caught] == []


def test_spaces() -> None:
    env = HydroImpedanceEnv()
    assert env.action_space == gym.spaces.Box(-1, 1, (2,), np.float32)
    assert env.observation_space.shape == (13,) and env.observation_space.dtype == np.float32
    assert len(hydro_env.OBS_NAMES) == 13
    assert env.metadata["render_modes"] == ["human", "rgb_array"] and env.metadata["render_fps"] > 0


def test_determinism() -> None:
    a = rollout(gym.make("HydroImpedance-v2"), 7, 300)
    b = rollout(gym.make("HydroImpedance-v2"), 7, 300)
    c = rollout(gym.make("HydroImpedance-v2"), 8, 300)
    assert np.array_equal(a[0], b[0])
    for x, y in zip(a[1:], b[1:], strict=True):
        assert np.array_equal(x[0], y[0]) and x[1] == y[1] and x[4] == y[4]
    assert not np.array_equal(np.array([s[0] for s in a[1:]]), np.array([s[0] for s in c[1:]]))


def test_randomness_only_from_np_random() -> None:
    """The episode is a function of the seed alone: the global numpy and Python RNGs do not
    reach it, and an equally seeded np_random reproduces its whole course."""
    import random

    env = HydroImpedanceEnv()
    np.random.seed(1)  # noqa: NPY002 - the legacy global RNG must not matter
    random.seed(1)
    first = rollout(env, 3, 60)
    np.random.seed(2)  # noqa: NPY002
    random.seed(2)
    again = rollout(HydroImpedanceEnv(), 3, 60)
    assert np.array_equal(first[0], again[0])
    for (o1, r1, *_), (o2, r2, *_) in zip(first[1:], again[1:], strict=True):
        assert np.array_equal(o1, o2) and r1 == r2
    # the scenario draw and the noise come from env.np_random: the same stream, the same start
    env2 = HydroImpedanceEnv()
    env2.reset(seed=99)
    env2.np_random = np.random.Generator(np.random.PCG64(3))  # same stream as seed=3
    obs = env2.core.reset_env(0, env2.np_random)
    assert np.array_equal(obs.astype(np.float32), first[0])
    other = rollout(HydroImpedanceEnv(), 4, 60)
    assert not all(np.array_equal(a[0], b[0]) for a, b in zip(first[1:], other[1:], strict=False))


def test_observation_holds_the_fuzzy_inputs() -> None:
    """obs[0:3] are the fuzzy inputs V_c, dF_c, |dF_c/dt| (Eqs. 22-24), from the step's traces."""
    env = HydroImpedanceEnv(scenario="paper_fig11")
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    seen_dfc = []
    for _ in range(900):
        obs, *_ = env.step(rng.uniform(-1, 1, 2))
        tr = env.last_step_traces()
        v_c = np.clip((tr["velocity_command"][-1] - 0.0) / (0.05 - 0.0), 0, 1)
        dF = tr["load_force_measured"][-1] - tr["load_force_nominal"][-1]
        dfc = np.clip(dF / 76970.0, -1, 1)
        rate = np.clip(abs(tr["load_force_rate_measured"][-1]) / 1e5, 0, 1)
        assert obs[0] == pytest.approx(v_c, abs=1e-6)
        assert obs[1] == pytest.approx(dfc, abs=1e-6)
        assert obs[2] == pytest.approx(rate, abs=1e-6)
        seen_dfc.append(obs[1])
    assert max(seen_dfc) > 0.05  # the load step of Fig. 11 really shows up


def test_reward_on_a_hand_made_trace() -> None:
    """score_ticks (inside the compiled step) against the formula, written out by hand."""
    trace = np.zeros((3, N_TR))
    trace[:, TR.velocity_command] = 0.02
    trace[:, TR.velocity] = [0.02, 0.018, 0.023]
    trace[:, TR.velocity_adjusted] = [0.02, 0.019, 0.02]
    trace[:, TR.load_force_nominal] = 10_000.0
    trace[:, TR.load_force] = [10_500.0, 12_000.0, 8_000.0]
    trace[:, TR.valve] = [1.0, 2.0, -1.0]
    e = np.zeros(ENV.size)
    e[E.v_ref], e[E.delta_frac], e[E.delta_floor] = 0.002, 0.1, 100.0
    acc = np.zeros(ACCUM.size)
    s_v, s_f = score_ticks(trace, 3, e, acc)  # saturation = 0: the unbounded quadratic
    # e_v = 0, 0.002, -0.003 -> (e_v/v_ref)^2 = 0, 1, 2.25
    assert s_v == pytest.approx(3.25)
    # |F - Fd| = 500, 2000, 2000; delta = 1000 -> viol = 0, 1000, 1000 -> (viol/delta)^2 = 0, 1, 1
    assert s_f == pytest.approx(2.0)
    signals = {"velocity_command": trace[:, TR.velocity_command], "velocity": trace[:, TR.velocity],
               "load_force": trace[:, TR.load_force], "load_force_nominal": trace[:, TR.load_force_nominal]}
    terms = cost_terms(signals, 0.1, 0.002, RewardWeights(bounded=False, delta_floor=100.0))
    assert terms["velocity"].sum() == pytest.approx(s_v)
    assert terms["force"].sum() == pytest.approx(s_f)
    # bounded: rho(q) = q/(1 + q/K) of each term, K = 25
    e[E.saturation] = 25.0
    b_v, b_f = score_ticks(trace, 3, e, np.zeros(ACCUM.size))
    assert b_v == pytest.approx(1 / (1 + 1 / 25) + 2.25 / (1 + 2.25 / 25))
    assert b_f == pytest.approx(2 / (1 + 1 / 25))
    terms = cost_terms(signals, 0.1, 0.002, RewardWeights(bounded=True, delta_floor=100.0))
    assert terms["velocity"].sum() == pytest.approx(b_v)
    assert terms["force"].sum() == pytest.approx(b_f)


def rho(q: np.ndarray) -> np.ndarray:
    """The bounded cost's saturation, rho(q) = q/(1 + q/25) (hydro_env.metrics)."""
    return q / (1.0 + q / 25.0)


@pytest.mark.parametrize("reward", ["quadratic", "bounded"])
def test_reward_and_info_match_the_formula(reward: str) -> None:
    """Each step's reward terms and info["cost"] against the formula of the reward form:
    the squared normalized errors (v2's default) or their saturation rho (v1's)."""
    env = HydroImpedanceEnv(scenario="paper_fig12", w_v=0.7, w_F=1.3, w_a=0.05, reward=reward)
    shape = rho if reward == "bounded" else (lambda q: q)
    env.reset(seed=1)
    v_ref = max(0.1 * 0.02, 1e-3)
    prev = np.zeros(2)
    rng = np.random.default_rng(1)
    for _ in range(700):
        a = rng.uniform(-1.5, 1.5, 2)
        _, r, _, _, info = env.step(a)
        tr = env.last_step_traces()
        e_v = tr["velocity_command"] - tr["velocity"]
        fd = tr["load_force_nominal"]
        viol = np.maximum(0, np.abs(tr["load_force"] - fd) - 0.1 * fd)
        ratio = viol / np.maximum(0.1 * fd, 770.0)  # delta floored at the sensor accuracy
        clipped = np.clip(a, -1, 1)
        r_v = -0.7 * np.mean(shape((e_v / v_ref) ** 2))
        r_f = -1.3 * np.mean(shape(ratio**2))
        r_a = -0.05 * np.sum((clipped - prev) ** 2)
        prev = clipped
        assert info["reward_velocity"] == pytest.approx(r_v, rel=1e-9, abs=1e-12)
        assert info["reward_force"] == pytest.approx(r_f, rel=1e-9, abs=1e-12)
        assert info["reward_action"] == pytest.approx(r_a, rel=1e-9, abs=1e-15)
        assert r == pytest.approx(r_v + r_f + r_a, rel=1e-9)
        assert info["cost"] == pytest.approx(np.mean(shape(ratio**2)), rel=1e-9, abs=1e-12)
        for key in ("velocity_command", "velocity_adjusted", "velocity", "load_force",
                    "load_force_nominal", "valve"):
            assert info[key] == tr[key if key != "valve" else "valve"][-1]


def test_episode_metrics_equal_run_scenario() -> None:
    """Action 0 in the paper's range = the default schedule (550, 2.4e6): the same run."""
    env = gym.make("HydroImpedance-v2", scenario="paper_fig11", sensor_noise=False,
                   action_range="paper")
    env.reset(seed=0)
    steps, constraint = 0, 0.0
    while True:
        *_, term, trunc, info = env.step(np.zeros(2, dtype=np.float32))
        steps += 1
        constraint += info["cost"]
        if term or trunc:
            break
    assert trunc and not term and steps == 1500
    ref = run_scenario("paper_fig11", schedule=(550.0, 2.4e6), sensor_noise=False).metrics
    # run_scenario's scheduler acts at every tick: its episode has 10x the env's steps, each
    # with a tenth of the ticks, so the sum of the steps' constraint costs is 10x the env's
    ref = {**ref, "constraint_cost": ref["constraint_cost"] / 10}
    for name, value in ref.items():
        assert info["metrics"][name] == pytest.approx(value, rel=1e-9, abs=1e-12), name
    # the episode's constraint cost is the sum of its steps' info["cost"] (Safety-Gym's)
    assert info["metrics"]["constraint_cost"] == pytest.approx(constraint, rel=1e-12)
    assert info["metrics"]["constraint_rate"] == pytest.approx(1000 * constraint / steps, rel=1e-12)


def test_out_of_box_actions_are_clipped() -> None:
    a = rollout(HydroImpedanceEnv(scenario="paper_fig11"), 0, 40, np.tile([5.0, -3.0], (40, 1)))
    b = rollout(HydroImpedanceEnv(scenario="paper_fig11"), 0, 40, np.tile([1.0, -1.0], (40, 1)))
    for x, y in zip(a[1:], b[1:], strict=True):
        assert np.array_equal(x[0], y[0]) and x[1] == y[1]


@pytest.mark.parametrize("bad", [[np.nan, 0.0], [0.0, np.inf], [-np.inf, 1.0]])
def test_non_finite_action_raises(bad: list[float]) -> None:
    env = gym.make("HydroImpedance-v2")
    env.reset(seed=0)
    with pytest.raises(ValueError, match="NaN or inf"):
        env.step(np.array(bad, dtype=np.float32))


def test_bad_arguments_name_themselves(tmp_path) -> None:  # noqa: ANN001
    with pytest.raises(TypeError, match="agent_period"):
        gym.make("HydroImpedance-v2", agent_period=0.01)
    with pytest.raises(ValueError, match="multiple"):
        gym.make("HydroImpedance-v2", agent_dt=0.0015)
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nduration: 2.0\nvelocity: {kind: constant, value: 0.02}\n"
                   "load: {value: -1.0}\nloadd: 3\n")
    with pytest.raises(ValueError, match="loadd"):
        gym.make("HydroImpedance-v2", scenario=str(bad))
    with pytest.raises(ValueError, match="render_mode"):
        HydroImpedanceEnv(render_mode="ascii")
    with pytest.raises(ValueError, match="shape"):
        env = HydroImpedanceEnv()
        env.reset(seed=0)
        env.step(np.zeros(3))


def test_step_before_reset_raises() -> None:
    with pytest.raises(RuntimeError, match="reset"):
        HydroImpedanceEnv().step(np.zeros(2))


def test_truncation_at_the_scenario_end() -> None:
    env = gym.make("HydroImpedance-v2", agent_dt=0.05)
    env.reset(seed=0)
    assert env.unwrapped.max_episode_steps == 200  # 10 s / 50 ms
    for k in range(200):
        _, _, term, trunc, info = env.step(env.action_space.sample())
        assert not term
        assert trunc == (k == 199)
        assert ("metrics" in info) == (k == 199)
    assert set(info["metrics"]) == set(hydro_env.METRIC_NAMES)


def test_termination_at_the_stroke_end() -> None:
    """A fast command drives the piston into its end stop: terminated, with the penalty."""
    cfg = {"name": "runaway", "duration": 6.0, "velocity": {"kind": "constant", "value": 0.3},
           "load": {"value": -4.0}}
    with pytest.raises(ValueError, match="no steady state at v = 0.3 m/s.*start: rest"):
        HydroImpedanceEnv(scenario=parse_scenario(cfg)).reset(seed=0)  # the valve cannot
    sc = parse_scenario({**cfg, "start": "rest"})
    env = HydroImpedanceEnv(scenario=sc, termination_penalty=50.0)
    env.reset(seed=0)
    for step in range(600):  # noqa: B007 - inspected after the loop
        _, r, term, trunc, info = env.step(np.zeros(2))
        if term:
            break
    assert term and not trunc
    assert step < 599  # before the time limit
    assert r <= -50.0
    assert info["reward_velocity"] + info["reward_force"] + info["reward_action"] - 50.0 == \
        pytest.approx(r)
    assert env.last_step_traces()["position"][-1] > 0.89
    assert "metrics" in info
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros(2))


def test_impedance_off_ignores_the_action() -> None:
    a = rollout(HydroImpedanceEnv(scenario="paper_fig11", impedance=False), 0, 50,
                np.tile([1.0, 1.0], (50, 1)))
    b = rollout(HydroImpedanceEnv(scenario="paper_fig11", impedance=False), 0, 50,
                np.tile([-1.0, -1.0], (50, 1)))
    for x, y in zip(a[1:], b[1:], strict=True):
        assert x[4]["velocity"] == y[4]["velocity"]


def test_render_rgb_array_shows_the_band_and_the_errors() -> None:
    """The frame: one column per step, the force deviation (red) over its band (green), the
    velocity error (blue), the progress bar; the 1 kHz traces stay available."""
    from hydro_env import frame

    env = gym.make("HydroImpedance-v2", scenario="paper_fig11", render_mode="rgb_array")
    assert env.metadata["render_fps"] == 100  # the agent rate: videos play in real time
    env.reset(seed=0)
    for _ in range(150):
        env.step(np.array([0.0, 0.5], np.float32))
    img = env.render()
    assert img.shape == (frame.FRAME_HEIGHT, frame.FRAME_WIDTH, 3) and img.dtype == np.uint8
    assert img.shape[0] % 16 == 0 and img.shape[1] % 16 == 0  # what video encoders want
    chart = img[frame.TOP:frame.TOP + frame.HEIGHT, frame.LEFT:frame.LEFT + frame.WIDTH]
    red = np.all(chart == (200, 30, 30), axis=2)
    assert red[:, -150:].any(axis=0).all() and not red[:, :-151].any()  # newest right
    strip = np.asarray(env.unwrapped._strip)
    rows = frame._row(strip[:, 0])
    for col, r in zip(range(frame.WIDTH - 150, frame.WIDTH), rows, strict=True):
        assert red[r, col]  # the red line passes through each step's value
    band = np.all(chart[:, 0] == (214, 240, 214), axis=1)
    top, bottom = frame._row(np.array([1.0, -1.0]))
    zero = frame._row(np.array([0.0]))[0]
    assert band[top:zero].all() and band[zero + 1:bottom + 1].all() and not band[:top].any()
    bar = np.all(img[frame.FRAME_HEIGHT - 2, frame.LEFT:] == (120, 120, 120), axis=1)
    assert bar.sum() == round(150 / env.unwrapped.max_episode_steps * frame.WIDTH)
    # the time axis: a tick at 1.0 s, the end of step 100 (column 99 of the 150 drawn)
    below = frame.TOP + frame.HEIGHT + 1
    tick = frame.LEFT + frame.WIDTH - 150 + 99
    assert np.all(img[below:below + 4, tick] == (90, 90, 90))
    assert not np.all(img[below:below + 4, tick + 1] == (90, 90, 90))
    # the legend's samples above the chart, and text (dark pixels) in its rows
    legend = img[:frame.TOP - 2]
    for color in ((200, 30, 30), (30, 70, 200), (214, 240, 214)):
        assert np.all(legend == color, axis=2).sum() >= 50, color
    dark = img.sum(axis=2) < 300
    assert dark[:frame.TOP - 2].sum() > 300 and dark[:, :frame.LEFT - 2].sum() > 30  # ticks
    # the time at the top right (to 0.1 s) changes; the rest of the frame's top does not
    for _ in range(10):
        env.step(np.array([0.0, 0.5], np.float32))
    later = env.render()
    changed = np.any(later[:16] != img[:16], axis=(0, 2))
    assert changed.any() and changed[:frame.LEFT + frame.WIDTH // 2].sum() == 0
    tr = env.unwrapped.traces()
    assert tr["t"].size == 1600 and math.isclose(tr["t"][-1], 1.599)


def test_a_frame_is_drawn_the_same_from_the_last_steps_or_all_of_them() -> None:
    from hydro_env.frame import WIDTH, draw_frame

    rng = np.random.default_rng(0)
    f, v = rng.normal(0, 2, 900), rng.normal(0, 2, 900)
    whole = draw_frame(f, v, 0.6, time_s=9.0, duration_s=15.0, agent_dt=0.01, title="x")
    last = draw_frame(f[-WIDTH:], v[-WIDTH:], 0.6, time_s=9.0, duration_s=15.0, agent_dt=0.01,
                      title="x", steps=900)
    np.testing.assert_array_equal(whole, last)


def test_importing_the_package_leaves_the_matplotlib_backend_alone() -> None:
    code = ("import matplotlib; matplotlib.use('svg')\n"
            "import hydro_env, hydro_env.benchmark.plotting, hydro_env.env, hydro_env.frame\n"
            "import hydro_env.baselines, hydro_env.agents.export, hydro_env.tools.record\n"
            "print(matplotlib.get_backend())\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "svg"


HUMAN = """
import matplotlib, numpy as np, gymnasium as gym
import hydro_env
import matplotlib.pyplot as plt
env = gym.make("HydroImpedance-v2", scenario="paper_fig11", render_mode="human")
env.reset(seed=0)
for _ in range(50):
    env.step(np.zeros(2, np.float32))
manager = plt.get_current_fig_manager()
print(matplotlib.get_backend(), plt.get_fignums(), type(manager.window).__name__)
env.close()
print(plt.get_fignums())
"""


def test_human_render_opens_a_window_on_a_display(tmp_path: Path) -> None:
    """On an X display (a virtual one, Xvfb, when no DISPLAY is set), render_mode='human'
    opens a window with matplotlib's own choice of interactive backend, and close() shuts it."""
    import os
    import shutil
    import time

    env = dict(os.environ)
    env.pop("MPLBACKEND", None)
    xvfb = None
    if not env.get("DISPLAY"):
        if shutil.which("Xvfb") is None:
            pytest.skip("no display and no Xvfb (apt install xvfb) to make one")
        xvfb = subprocess.Popen(["Xvfb", ":97", "-screen", "0", "800x600x24"],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(1.0)
        env["DISPLAY"] = ":97"
    try:
        probe = subprocess.run([sys.executable, "-c", "import tkinter; tkinter.Tk().destroy()"],
                               env=env, capture_output=True, timeout=60)
        if probe.returncode != 0:
            pytest.skip("this Python has no working tkinter on the display")
        out = subprocess.run([sys.executable, "-c", HUMAN], env=env, capture_output=True,
                             text=True, timeout=300, cwd=tmp_path)
    finally:
        if xvfb is not None:
            xvfb.terminate()
    assert out.returncode == 0, out.stderr[-2000:]
    first, second = out.stdout.strip().splitlines()
    assert first.lower().startswith("tkagg [1] tk"), first
    assert second == "[]"


def test_the_config_alone_makes_the_registered_env_and_length_is_known_before_reset() -> None:
    """The defaults live in EnvConfig only: the env built from ``EnvConfig()`` alone (each
    adapter) gives the episodes ``gym.make`` gives with no argument, and keywords replace
    a config's fields, under ``gym.make`` too."""
    spec = gym.spec("HydroImpedance-v2")
    assert spec.kwargs == {"config": EnvConfig().plain()}
    assert EnvConfig.from_mapping(spec.kwargs["config"]) == EnvConfig()
    assert set(EnvConfig.names()) >= {"scenario", "agent_dt", "w_v", "observation"}

    def episode(env: Any) -> list[float]:
        obs, _ = env.reset(seed=11)
        out = list(obs)
        for k in range(60):
            obs, reward, *_ = env.step(np.array([np.sin(k / 7), -0.3], dtype=np.float32))
            out += [*obs, reward]
        return out

    made = episode(gym.make("HydroImpedance-v2"))
    assert episode(HydroImpedanceEnv(config=EnvConfig())) == made
    assert episode(HydroImpedanceEnv()) == made
    vec = HydroImpedanceVectorEnv(1, config=EnvConfig())
    obs, _ = vec.reset(seed=11)
    out = list(obs[0])
    for k in range(60):
        obs, reward, *_ = vec.step(np.array([[np.sin(k / 7), -0.3]], dtype=np.float32))
        out += [*obs[0], reward[0]]
    assert out == made
    sb3 = make_sb3_vec_env(1, seed=11, config=EnvConfig())
    out = list(sb3.reset()[0])
    for k in range(60):
        obs, reward, *_ = sb3.step(np.array([[np.sin(k / 7), -0.3]], dtype=np.float32))
        out += [*obs[0], reward[0]]
    assert out == made
    cfg = EnvConfig(scenario="paper_fig11", agent_dt=0.02)
    for env in (gym.make("HydroImpedance-v2", config=cfg),
                gym.make("HydroImpedance-v2", scenario="paper_fig11", agent_dt=0.02),
                gym.make("HydroImpedance-v2", config=EnvConfig(agent_dt=0.02),
                         scenario="paper_fig11")):
        assert env.unwrapped.config == cfg
        assert env.unwrapped.max_episode_steps == 750  # 15 s at 20 ms, before any reset
    assert gym.make("HydroImpedance-v2").unwrapped.max_episode_steps == 1000  # train: 10 s
    with pytest.raises(TypeError, match="agent_dtt"):
        gym.make("HydroImpedance-v2", agent_dtt=0.01)
    with pytest.raises(TypeError, match="config must be an EnvConfig, a mapping"):
        HydroImpedanceEnv(config=[("agent_dt", 0.01)])  # type: ignore[arg-type]


def _seeded_episode(env: Any, steps: int = 120) -> list[float]:
    """Observations and rewards of ``steps`` steps of fixed actions, from reset(seed=11)."""
    obs, _ = env.reset(seed=11)
    out = list(obs)
    for k in range(steps):
        obs, reward, terminated, truncated, _ = env.step(
            np.array([np.sin(k / 7), -0.3], dtype=np.float32))
        out += [*obs, *np.ravel(reward), terminated, truncated]  # the MO env's is a vector
    return out


@pytest.mark.parametrize("env_id", ["HydroImpedance-v2", "mo-hydro-impedance-v2"])
def test_the_registered_spec_round_trips_through_json(env_id: str) -> None:
    """Registration holds plain values: ``EnvSpec.from_json(spec.to_json())`` makes an env
    equal step for step to ``gym.make(env_id)`` (the vector reward of the MO env too)."""
    from gymnasium.envs.registration import EnvSpec

    spec = gym.spec(env_id)
    again = EnvSpec.from_json(spec.to_json())
    if env_id.startswith("mo-"):  # MO-Gymnasium's mo.make leaves the passive checker out
        spec, again = (dataclasses.replace(s, disable_env_checker=True) for s in (spec, again))
    assert again.kwargs == spec.kwargs
    made = _seeded_episode(gym.make(spec))
    assert _seeded_episode(gym.make(again)) == made
    # the spec of a made env (gym.make's own kwargs merged in) round-trips too
    env = gym.make(spec, scenario="paper_fig11", agent_dt=0.02)
    assert env.spec is not None
    assert (_seeded_episode(gym.make(EnvSpec.from_json(env.spec.to_json())), 30)
            == _seeded_episode(env, 30))


def test_config_takes_a_mapping_of_its_fields() -> None:
    """``config=`` takes a mapping of some fields (the rest default), as JSON or YAML give it:
    the same env as the EnvConfig; ``impedance_params`` as a mapping over its defaults; an
    unknown key is a TypeError naming it; ``plain`` and ``from_mapping`` invert each other."""
    from hydro_env import ImpedanceParams

    cfg = EnvConfig(scenario="paper_fig11", agent_dt=0.02, preference=0.75)
    as_map = {"scenario": "paper_fig11", "agent_dt": 0.02, "preference": 0.75}
    assert gym.make("HydroImpedance-v2", config=as_map).unwrapped.config == cfg
    assert (_seeded_episode(gym.make("HydroImpedance-v2", config=as_map), 40)
            == _seeded_episode(gym.make("HydroImpedance-v2", config=cfg), 40))
    vec = HydroImpedanceVectorEnv(2, config=as_map)
    assert vec.core.config == cfg
    # keywords still replace the mapping's fields
    assert gym.make("HydroImpedance-v2", config=as_map, agent_dt=0.01).unwrapped.config.agent_dt == 0.01
    wide = ImpedanceParams.default().replace(delta_frac=0.2)
    custom = EnvConfig(impedance_params=wide, reward="quadratic")
    assert EnvConfig.from_mapping(custom.plain()) == custom
    assert custom.plain()["impedance_params"]["delta_frac"] == 0.2
    assert EnvConfig.from_mapping({"impedance_params": {"delta_frac": 0.2},
                                   "reward": "quadratic"}) == custom
    with pytest.raises(TypeError, match=r"config key\(s\) \['agent_dtt'\]"):
        gym.make("HydroImpedance-v2", config={"agent_dtt": 0.01})
    with pytest.raises(ValueError, match="agent_dt must be"):
        gym.make("HydroImpedance-v2", config={"agent_dt": -1.0})
    with pytest.raises(ValueError, match="delta_fracc"):
        EnvConfig.from_mapping({"impedance_params": {"delta_fracc": 0.2}})
    with pytest.raises(TypeError, match="scenario holds a Scenario"):
        EnvConfig(scenario=hydro_env.load_scenario("paper_fig11")).plain()


def test_pickle_roundtrip_continues_identically() -> None:
    env = HydroImpedanceEnv(scenario="train")
    env.reset(seed=4)
    for _ in range(30):
        env.step(np.array([0.3, -0.2]))
    clone = pickle.loads(pickle.dumps(env))
    for _ in range(120):  # past a noise-chunk refill
        a = np.array([-0.1, 0.5])
        o1, r1, *_ = env.step(a)
        o2, r2, *_ = clone.step(a)
        assert np.array_equal(o1, o2) and r1 == r2


@pytest.mark.parametrize(("kwargs", "match"), [
    ({"impedance": "no"}, "impedance"), ({"impedance": 0}, "impedance"),
    ({"sensor_noise": "no"}, "sensor_noise"), ({"sensor_noise": 1}, "sensor_noise"),
])
def test_booleans_are_booleans(kwargs: dict, match: str) -> None:
    """A string or a number where a bool belongs is refused, not read as truthy."""
    with pytest.raises(TypeError, match=match):
        gym.make("HydroImpedance-v2", **kwargs)
    with pytest.raises(TypeError, match=match):
        hydro_env.run_scenario("paper_fig11", **kwargs)


def test_an_agent_step_longer_than_the_episode_is_refused() -> None:
    from hydro_env import parse_scenario

    sc = parse_scenario({"name": "short", "duration": 0.5,
                         "velocity": {"kind": "constant", "value": 0.02}, "load": {"value": -1.0}})
    env = HydroImpedanceEnv(scenario=sc, agent_dt=1.0)
    with pytest.raises(ValueError, match=r"agent_dt = 1.0 s is longer than scenario short"):
        env.reset(seed=0)


@pytest.mark.skipif(not proc_work.AVAILABLE, reason="reads the CPU time in /proc")
def test_ctrl_c_stops_a_stepping_env_within_a_second_of_work() -> None:
    """A subprocess stepping the env without end: SIGINT ends it within 1 s of its own CPU
    time (proc_work: a loaded machine stretches wall time, not work)."""
    import signal
    import time

    code = ("import gymnasium as gym, hydro_env\n"
            "env = gym.make('HydroImpedance-v2'); env.reset(seed=0)\n"
            "print('running', flush=True)\n"
            "while True:\n"
            "    _, _, te, tr, _ = env.step(env.action_space.sample())\n"
            "    if te or tr: env.reset()\n")
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE,
                            stderr=subprocess.DEVNULL, text=True)
    assert proc.stdout is not None and proc.stdout.readline().strip() == "running"
    time.sleep(0.5)
    code_, after, _ = proc_work.signal_and_reap(proc, signal.SIGINT)
    print(f"CPU time from SIGINT to exit: {after:.3f} s")
    assert code_ in (1, -signal.SIGINT)  # KeyboardInterrupt
    assert after < 1.0


def test_numpy_integer_seeds_and_non_real_actions() -> None:
    """reset takes numpy's integers as seeds; an action of strings or complex numbers is a
    ValueError (it was a TypeError), like any other malformed action."""
    env = HydroImpedanceEnv()
    a, _ = env.reset(seed=np.int64(3))
    b, _ = HydroImpedanceEnv().reset(seed=3)
    assert np.array_equal(a, b)
    for bad in ("ab", np.array(["a", "b"]), np.array([1 + 2j, 0.0]), [1j, 0.0], None):
        with pytest.raises(ValueError, match="real-valued action"):
            env.step(bad)


@pytest.mark.parametrize(("kwargs", "match"), [
    ({"agent_dt": True}, "agent_dt"), ({"agent_dt": 300.0}, r"agent_dt.*\(0, 1\]"),
    ({"w_v": 1e308}, "RewardWeights.w_v"), ({"w_F": float("inf")}, "RewardWeights.w_F"),
    ({"termination_penalty": "x"}, "termination_penalty"),
    ({"termination_penalty": 1e9}, "termination_penalty")])
def test_unbounded_or_mistyped_arguments_are_refused(kwargs: dict, match: str) -> None:
    """An agent step beyond 1 s (one uninterruptible compiled call) and weights or a
    penalty that make the reward infinite are refused by name."""
    with pytest.raises(ValueError, match=match):
        HydroImpedanceEnv(**kwargs)


@pytest.mark.parametrize(("scenario", "seed"), [("paper_fig11", 3), ("paper_fig7", 5)])
def test_the_first_observation_comes_from_the_episodes_first_row(scenario: str, seed: int) -> None:
    """``make_episode`` and the env draw the same sensor errors from a seed, and the env's
    reset observation is the kernel's observation of the episode's first trace row."""
    from hydro_env import _kernel
    from hydro_env._layout import FEAT, OBS
    from hydro_env.episode import make_episode
    from hydro_env.features import obs_index

    env = HydroImpedanceEnv(scenario=scenario, observation="history")
    obs, _ = env.reset(seed=seed)
    ep = make_episode(scenario, sensor_noise=True, seed=seed)
    core = env.core
    assert np.array_equal(core.OFF[0], ep.offsets)
    buffer = core.NOISE.shape[1]  # the env draws its noise a buffer at a time
    assert np.array_equal(core.NOISE[0], ep.noise[:buffer])
    e = core.E[0]
    feat, out = np.zeros(FEAT.size), np.zeros(OBS.size)
    row = ep.first_row()
    _kernel.reset_features(row, e, feat)
    _kernel.fill_obs(row, np.zeros(2), 0.0, e, feat, ep.gains.d_hat0, out)
    assert np.array_equal(obs, out[obs_index("history")].astype(np.float32))
    assert np.array_equal(core.FEAT[0], feat)


def test_the_episode_metrics_are_a_plain_mapping_without_the_old_cost_key() -> None:
    """``info["metrics"]`` is a plain ``dict`` (it writes as YAML with the safe dumper and
    pickles as itself); the episode's weighted total is ``total_cost``, and the old name
    ``cost`` (renamed in 0.1.0, docs/changes.md) is no key: ``info["cost"]`` is the step's
    constraint signal only."""
    import pickle

    import yaml

    env = gym.make("HydroImpedance-v2", scenario="paper_fig11")
    env.reset(seed=0)
    while True:
        *_, term, trunc, info = env.step(np.zeros(2, dtype=np.float32))
        if term or trunc:
            break
    m = info["metrics"]
    assert type(m) is dict and "total_cost" in m and "cost" not in m
    with pytest.raises(KeyError):
        m["cost"]
    assert yaml.safe_load(yaml.safe_dump(m)) == m
    assert pickle.loads(pickle.dumps(m)) == m


def test_v1_stays_registered_with_its_own_cost() -> None:
    """HydroImpedance-v1 (and its MO version) keep v1's defaults, the saturated cost with
    w_a = 0.01, beside v2's; the same seed and actions give the same episode and metrics
    other than the cost."""
    import warnings

    from hydro_env import ENV_ID_V1, MO_ENV_ID_V1, V1_DEFAULTS, EnvConfig

    for env_id in (ENV_ID_V1, MO_ENV_ID_V1):
        assert gym.spec(env_id).kwargs == {"config": EnvConfig.make(V1_DEFAULTS).plain()}
    assert (EnvConfig().reward, EnvConfig().w_a) == ("quadratic", 0.0)
    metrics = {}
    for env_id in (hydro_env.ENV_ID, ENV_ID_V1):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", DeprecationWarning)
            env = gym.make(env_id, scenario="paper_fig11")
        env.reset(seed=3)
        a = np.array([0.3, -0.2], np.float32)
        while True:
            *_, term, trunc, info = env.step(a)
            if term or trunc:
                break
        metrics[env_id] = info["metrics"]
    v2, v1 = metrics[hydro_env.ENV_ID], metrics[ENV_ID_V1]
    assert v1["velocity_rmse_mm_s"] == v2["velocity_rmse_mm_s"]
    assert v1["force_violation_rms_kN"] == v2["force_violation_rms_kN"]
    assert v2["total_cost"] == pytest.approx(v2["velocity_term"] + v2["force_term"], rel=1e-12)
    assert v1["velocity_term"] < v2["velocity_term"]  # rho(q) < q for q > 0
