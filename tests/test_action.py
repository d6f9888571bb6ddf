"""The action map (wide and paper ranges), the oscillation boundary, and the bounded reward."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest

from hydro_env import ActionMap, HydroImpedanceEnv, ImpedanceParams, run_scenario
from hydro_env._layout import E
from hydro_env.baselines import FixedImpedance, FuzzyScheduler
from hydro_env.evaluation import episode_metrics_batch
from hydro_env.metrics import RewardWeights


def test_wide_range_is_log_scaled_and_holds_the_paper_box() -> None:
    imp = ImpedanceParams.default()
    wide = ActionMap.named("wide")
    assert wide.log and wide.m_c == (1.0, 1e5) and wide.b_c == (1e2, 1e8)
    assert wide.to_impedance([-1.0, -1.0]) == pytest.approx((1.0, 1e2))
    assert wide.to_impedance([1.0, 1.0]) == pytest.approx((1e5, 1e8))
    # the middle of a log range is the geometric mean
    assert wide.to_impedance([0.0, 0.0]) == pytest.approx((math.sqrt(1e5), 1e5))
    assert wide.contains(imp.m_c_min, imp.b_c_min) and wide.contains(imp.m_c_max, imp.b_c_max)


def test_the_default_action_map_is_the_wide_range() -> None:
    assert ActionMap() == ActionMap.named("wide") == HydroImpedanceEnv().core.action_map
    assert ActionMap("linear", [10, 20], (1, 2)).m_c == (10.0, 20.0)  # a YAML list is a pair
    with pytest.raises(TypeError, match=r"ActionMap.m_c must be a \(low, high\) pair"):
        ActionMap("log", 1.0, (1.0, 2.0))  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="ActionMap.b_c"):
        ActionMap("log", (1.0, 2.0), ("1", "2"))  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="0 < low < high"):
        ActionMap("log", (2.0, 1.0))


@pytest.mark.parametrize("name", ["wide", "paper"])
def test_inverse_round_trips(name: str) -> None:
    amap = ActionMap.named(name)
    rng = np.random.default_rng(0)
    for a in rng.uniform(-1, 1, (50, 2)):
        m_c, b_c = amap.to_impedance(a)
        assert amap.to_action(m_c, b_c) == pytest.approx(a, abs=1e-12)
        assert amap.actions_of(np.array([m_c]), np.array([b_c]))[0] == pytest.approx(a, abs=1e-6)
    with pytest.raises(ValueError, match="outside the action range"):
        amap.to_action(amap.m_c[1] * 2.0, amap.b_c[0])


def test_paper_range_is_eqs_25_26() -> None:
    imp = ImpedanceParams.default()
    paper = ActionMap.named("paper")
    M, B = 0.3, 0.8
    m_c, b_c = paper.to_impedance([2 * M - 1, 2 * B - 1])
    assert m_c == pytest.approx(imp.m_c_min + M * (imp.m_c_max - imp.m_c_min), rel=1e-12)
    assert b_c == pytest.approx(imp.b_c_min + B * (imp.b_c_max - imp.b_c_min), rel=1e-12)


def test_bad_action_range_is_named() -> None:
    with pytest.raises(ValueError, match="action_range"):
        HydroImpedanceEnv(action_range="huge")
    with pytest.raises(ValueError, match="reward"):
        HydroImpedanceEnv(reward="cubic")


@pytest.mark.parametrize("name", ["wide", "paper"])
def test_env_action_gives_that_impedance(name: str) -> None:
    """The compiled map equals ActionMap: a constant action reproduces run_scenario."""
    m_c, b_c = (300.0, 1.5e6)
    pol = FixedImpedance(m_c, b_c, action_range=name)
    env = HydroImpedanceEnv(scenario="paper_fig11", sensor_noise=False, action_range=name)
    obs, _ = env.reset(seed=0)
    while True:
        obs, _, term, trunc, info = env.step(pol.predict(obs)[0])
        if term or trunc:
            break
    ref = run_scenario("paper_fig11", schedule=(m_c, b_c), sensor_noise=False).metrics
    assert info["metrics"]["force_violation_rms_kN"] == pytest.approx(
        ref["force_violation_rms_kN"], rel=1e-6)


def test_fuzzy_keeps_its_impedance_in_every_range() -> None:
    """As a policy, the paper's table gives the same (m_c, b_c), hence the same episode."""
    res = {name: episode_metrics_batch(FuzzyScheduler(action_range=name), "paper_fig13", [0, 1],
                                       action_range=name)
           for name in ("wide", "paper")}
    for a, b in zip(res["wide"], res["paper"], strict=True):
        for key in ("force_violation_rms_kN", "velocity_rmse_mm_s"):
            assert a[key] == pytest.approx(b[key], rel=1e-6), key


def test_low_damping_oscillates_and_stays_finite() -> None:
    """At m_c = 1000, b_c = 1e4 the impedance loop oscillates on Fig. 12 (the paper's
    "acute oscillation"), while b_c = 1e5 tracks; the traces stay finite and physical."""
    osc = run_scenario("paper_fig12", schedule=(1000.0, 1e4), seed=0)
    calm = run_scenario("paper_fig12", schedule=(1000.0, 1e5), seed=0)
    print(f"velocity RMSE: b_c = 1e4 {osc.metrics['velocity_rmse_mm_s']:.1f} mm/s, "
          f"b_c = 1e5 {calm.metrics['velocity_rmse_mm_s']:.1f} mm/s")
    assert osc.metrics["velocity_rmse_mm_s"] > 50.0 > 5 * calm.metrics["velocity_rmse_mm_s"]
    adj = osc.traces["velocity_adjusted"]
    assert np.sum(np.diff(np.sign(adj - adj.mean())) != 0) > 20  # it rings
    for key, values in osc.traces.items():
        assert np.all(np.isfinite(values)), key
    p = osc.episode.plant
    assert np.all((osc.traces["p1"] >= p.Pt) & (osc.traces["p1"] <= p.Ps))


def test_reward_is_bounded_under_extreme_actions() -> None:
    """v1's bounded reward: bang-bang actions over the whole wide range, every reward in
    [-(bound + penalty), 0] (v2's quadratic reward has no lower bound)."""
    w = RewardWeights(bounded=True, w_a=0.01)
    bound = w.tick_cost_bound()
    assert bound == pytest.approx(50.08)
    assert RewardWeights().tick_cost_bound() == float("inf")
    env = gym.make("HydroImpedance-v2", scenario="train", reward="bounded", w_a=0.01)
    rng = np.random.default_rng(1)
    rewards = []
    for seed in range(3):
        env.reset(seed=seed)
        for _ in range(400):
            _, r, term, trunc, _ = env.step(rng.choice([-1.0, 1.0], 2).astype(np.float32))
            rewards.append(r)
            if term or trunc:
                break
    rewards = np.array(rewards)
    assert np.all(rewards <= 0.0) and np.all(rewards >= -(bound + 100.0))
    assert rewards.min() < -1.0  # the extremes do cost something


def test_quadratic_reward_is_the_unbounded_form() -> None:
    """reward="quadratic": the cost terms are the plain squares of their ratios."""
    env = HydroImpedanceEnv(scenario="paper_fig12", reward="quadratic", render_mode="rgb_array")
    env.reset(seed=0)
    a = FixedImpedance(1000.0, 1e4).action
    worst = 0.0
    v_ref = env.core.E[0, E.v_ref]
    while True:
        _, r, term, trunc, info = env.step(a)
        tr = env.last_step_traces()
        e_v = (tr["velocity_command"] - tr["velocity"]) / v_ref
        assert info["reward_velocity"] == pytest.approx(-np.mean(e_v**2), rel=1e-9)
        worst = min(worst, r)
        if term or trunc:
            break
    assert worst < -50.08  # beyond what the bounded form can give


def test_reward_tails_over_1000_train_draws() -> None:
    """Constant action over 1000 train draws: every step's reward within the documented
    bound, and the costliest 1 % of episodes under 20 % of the total cost."""
    from hydro_env import HydroImpedanceVectorEnv

    n = 1000
    venv = HydroImpedanceVectorEnv(num_envs=n, scenario="train")
    venv.reset(seed=20_000)
    action = np.tile(FixedImpedance(1000.0, 8e5).action, (n, 1))
    lowest, highest = np.inf, -np.inf
    cost = np.zeros(n)
    done = np.zeros(n, dtype=bool)
    while not done.all():
        _, r, term, trunc, infos = venv.step(action)
        live = ~done
        lowest, highest = min(lowest, r[live].min()), max(highest, r[live].max())
        ended = live & (term | trunc)
        if ended.any():
            cost[ended] = infos["metrics"]["total_cost"][ended]
            done |= ended
    bound = RewardWeights().tick_cost_bound()
    worst = np.sort(cost)[::-1]
    share = worst[: n // 100].sum() / worst.sum()
    print(f"per-step rewards in [{lowest:.4g}, {highest:.4g}] (bound -{bound:g}, plus -100 on "
          f"termination); costliest 1 % of episodes: {100 * share:.1f} % of the total cost; "
          f"mean {cost.mean():.3f}, max {cost.max():.3f}")
    assert -bound - 100.0 <= lowest and highest <= 0.0
    assert share < 0.20


def test_callable_schedule_outside_the_range_is_scored_as_the_env_clips() -> None:
    """run_scenario scores a callable's decisions in the action range, clipped as the env does."""
    inside = run_scenario("paper_fig11", schedule=lambda t, s: (300.0, 1e5), sensor_noise=False)
    const = run_scenario("paper_fig11", schedule=(300.0, 1e5), sensor_noise=False)
    assert inside.metrics["total_cost"] == pytest.approx(const.metrics["total_cost"], rel=1e-12)
    res = run_scenario("paper_fig11", schedule=lambda t, s: (0.5 if t < 1.0 else 300.0, 1e5),
                       sensor_noise=False)  # m_c = 0.5 lies below the wide range's 1
    assert math.isfinite(res.metrics["total_cost"])
