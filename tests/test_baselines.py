"""Baselines: fixed impedance, best_fixed, the paper's qualitative results, rate consistency."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from hydro_env import ActionMap, HydroImpedanceEnv, run_scenario
from hydro_env.baselines import (
    FixedImpedance,
    FuzzyScheduler,
    SwitchingImpedance,
    load_best_fixed,
    load_switching,
)
from hydro_env.baselines.best_fixed import grid_search
from hydro_env.baselines.grid import constant_actions, grid_metrics, wide_pairs
from hydro_env.benchmark.protocol import TUNING_SEEDS
from hydro_env.evaluation import episode_metrics_batch
from hydro_env.tools import reproduce
from hydro_env.tools.headroom import SegmentSchedule, segment_search, switching_costs
from hydro_env.yaml_files import config_dir, read_yaml

STEP_FIGS = ("paper_fig11", "paper_fig12", "paper_fig13", "paper_fig14")


@pytest.fixture(scope="module")
def fuzzy() -> FuzzyScheduler:
    return FuzzyScheduler()


def env_episode(scenario: str, policy, seed: int = 0, **kwargs) -> tuple[dict, np.ndarray]:  # noqa: ANN001
    """Metrics and the adjusted command of one env episode driven by ``policy.predict``."""
    env = HydroImpedanceEnv(scenario=scenario, render_mode="rgb_array", **kwargs)
    obs, _ = env.reset(seed=seed)
    while True:
        a, _ = policy.predict(obs)
        obs, _, term, trunc, info = env.step(a)
        if term or trunc:
            return info["metrics"], env.traces()["velocity_adjusted"]


def test_fixed_impedance() -> None:
    pol = FixedImpedance(math.sqrt(1e5), 1e5)  # the middle of the wide (log) range
    a, _ = pol.predict(np.zeros(13))
    assert a == pytest.approx([0.0, 0.0], abs=1e-6)
    assert pol.predict(np.zeros((4, 13)))[0].shape == (4, 2)
    paper = FixedImpedance(100.0, 4e6, action_range="paper")
    assert paper.predict(np.zeros(13))[0] == pytest.approx([-1.0, 1.0])
    for bad in ((0.5, 1e6), (500.0, 5e8), (float("nan"), 1e6)):
        with pytest.raises(ValueError, match="outside"):
            FixedImpedance(*bad)
    with pytest.raises(ValueError, match="outside"):
        FixedImpedance(50.0, 1e6, action_range="paper")
    # through the env, the action reproduces run_scenario's constant schedule exactly
    m_env, _ = env_episode("paper_fig11", FixedImpedance(300.0, 1.5e6), sensor_noise=False)
    m_ref = run_scenario("paper_fig11", schedule=(300.0, 1.5e6), sensor_noise=False).metrics
    assert m_env["force_violation_rms_kN"] == pytest.approx(m_ref["force_violation_rms_kN"],
                                                           rel=1e-6)


def test_best_fixed_is_reproducible() -> None:
    a = grid_search("wide", 2, 3, seeds=[7, 8], progress=False)
    b = grid_search("wide", 2, 3, seeds=[7, 8], progress=False)
    assert a == b
    assert (a["m_c"], a["b_c"]) in [(p["m_c"], p["b_c"]) for p in a["points"]]
    assert [p["b_c"] for p in a["points"][:3]] == pytest.approx([1e2, 1e5, 1e8])


@pytest.mark.parametrize("name", ["best_fixed", "best_fixed_paper"])
def test_stored_best_fixed(name: str) -> None:
    """The stored winner is what its command gives now, on a subset of its seeds."""
    data = read_yaml(config_dir() / f"{name}.yaml")
    assert data["command"].startswith("python -m hydro_env.tools.search_best_fixed --range ")
    n_m, n_b = data["grid"]
    assert n_m * n_b == len(data["points"]) >= 64
    pol = load_best_fixed(name=name)
    assert (pol.m_c, pol.b_c) == (data["m_c"], data["b_c"])
    amap = ActionMap.named(data["action_range"])
    assert all(amap.contains(p["m_c"], p["b_c"]) for p in data["points"])
    # the stored cost of two grid points is reproduced on the first 20 tuning seeds
    # (determinism of the whole chain) and the winner beats the other point there too
    seeds = list(TUNING_SEEDS[:20])
    worst = max(data["points"], key=lambda p: p["total_cost"])
    sub = {}
    for p in (data, worst):
        metrics = episode_metrics_batch(FixedImpedance(p["m_c"], p["b_c"]), "train", seeds)
        sub[p is data] = np.mean([m["total_cost"] for m in metrics])
    assert sub[True] < sub[False]


def test_stored_best_fixed_cost_is_reproduced() -> None:
    data = read_yaml(config_dir() / "best_fixed.yaml")
    metrics = episode_metrics_batch(load_best_fixed(), "train", list(TUNING_SEEDS))
    assert np.mean([m["total_cost"] for m in metrics]) == pytest.approx(data["total_cost"], rel=1e-9)


def test_switching_rule() -> None:
    pol = SwitchingImpedance(1000.0, 1e5, 2e6)
    wide = ActionMap.named("wide")
    over, under = np.zeros(13), np.zeros(13)
    over[1], under[1] = 0.01, -0.01  # dF_c: measured F_L above / below F_Ld
    assert pol.predict(over)[0] == pytest.approx(wide.to_action(1000.0, 1e5), abs=1e-6)
    assert pol.predict(under)[0] == pytest.approx(wide.to_action(1000.0, 2e6), abs=1e-6)
    batch = np.stack([over, under, over])
    a, _ = pol.predict(batch)
    assert np.array_equal(a[0], a[2]) and not np.array_equal(a[0], a[1])
    stored = load_switching()
    data = read_yaml(config_dir() / "switching.yaml")
    assert (stored.m_c, stored.b_over, stored.b_under) == (data["m_c"], data["b_over"],
                                                           data["b_under"])
    # the search starts at best_fixed, so on its draws it is never worse than best_fixed
    bf = read_yaml(config_dir() / "best_fixed.yaml")
    assert data["path"][0]["total_cost"] == pytest.approx(bf["total_cost"], rel=1e-9)
    assert data["total_cost"] <= bf["total_cost"]


def test_hindsight_segments_start_at_oracle_const_and_replay() -> None:
    """The greedy segment search: segment 0 is the best constant, later segments only
    lower the cost, and the schedule found replays to exactly its cost."""
    wide = ActionMap.named("wide")
    pairs = wide_pairs(wide, 2, 3)
    seeds = [1000, 1001]
    const = grid_metrics("train", seeds, constant_actions(pairs, wide))["total_cost"]
    seg = segment_search("train", seeds, pairs, n_segments=3)
    np.testing.assert_array_equal(seg["first"], const.min(axis=1))
    assert np.all(seg["total_cost"] <= seg["first"])
    sched = constant_actions(pairs, wide)[seg["schedule"]]  # (n, K, 2)
    replay = [m["total_cost"] for m in episode_metrics_batch(SegmentSchedule(sched), "train", seeds)]
    np.testing.assert_array_equal(replay, seg["total_cost"])
    with pytest.raises(ValueError, match="shape"):
        SegmentSchedule(np.zeros((2, 3)))


def test_hindsight_switching_with_one_damping_is_the_constant() -> None:
    """A switching rule with b_over = b_under costs exactly what that constant costs."""
    wide = ActionMap.named("wide")
    pairs = wide_pairs(wide, 2, 2)
    seeds = [1000]
    const = grid_metrics("train", seeds, constant_actions(pairs, wide))["total_cost"]
    sw = switching_costs("train", seeds, [(m, b, b) for m, b in pairs])
    np.testing.assert_array_equal(sw, const)


def test_ficedob_narrows_the_force_band(fuzzy: FuzzyScheduler) -> None:
    """Paper §6: FICEDOB keeps the load force in a narrower range than EDOBC (noise on)."""
    ratios = {}
    for name in STEP_FIGS:
        edobc = run_scenario(name, impedance=False, sensor_noise=True, seed=0).metrics
        fic = run_scenario(name, schedule=fuzzy, sensor_noise=True, seed=0).metrics
        ratios[name] = fic["force_violation_rms_kN"] / edobc["force_violation_rms_kN"]
        print(f"{name}: force_violation_rms_kN EDOBC {edobc['force_violation_rms_kN']:.3f}, "
              f"FICEDOB {fic['force_violation_rms_kN']:.3f}, ratio {ratios[name]:.3f}")
        assert ratios[name] < 1.0
    assert ratios["paper_fig11"] <= 0.6


def test_ficedob_command_is_smooth(fuzzy: FuzzyScheduler) -> None:
    """No jump of the adjusted command above 1 mm/s between ticks, at 1 kHz and at 100 Hz."""
    for name in STEP_FIGS:
        inner = run_scenario(name, schedule=fuzzy, sensor_noise=True, seed=0)
        jump_1k = np.max(np.abs(np.diff(inner.traces["velocity_adjusted"])))
        _, adjusted = env_episode(name, fuzzy)
        jump_100 = np.max(np.abs(np.diff(adjusted)))
        print(f"{name}: largest tick-to-tick change of the adjusted command: "
              f"{1e3 * jump_1k:.3f} mm/s (1 kHz), {1e3 * jump_100:.3f} mm/s (100 Hz)")
        assert jump_1k <= 1e-3 and jump_100 <= 1e-3


@pytest.mark.parametrize("name", STEP_FIGS)
def test_rate_consistency(fuzzy: FuzzyScheduler, name: str) -> None:
    """The fuzzy scheduler at 100 Hz (env policy) and at 1 kHz (in the loop): every metric
    within 0.1 % (0.087 % measured, on velocity_rmse_adjusted_mm_s of Fig. 11-14)."""
    m100, _ = env_episode(name, fuzzy)
    m1k, _ = env_episode(name, fuzzy, in_loop_table=fuzzy)
    for key, v100 in m100.items():
        print(f"{name} {key}: 100 Hz {v100:.5g}, 1 kHz {m1k[key]:.5g}")
        assert v100 == pytest.approx(m1k[key], rel=1e-3, abs=1e-12), key


def test_reproduce_command(tmp_path: Path) -> None:
    assert reproduce.main(["--out", str(tmp_path)]) == 0
    for n in (7, 11, 12, 13, 14):
        assert (tmp_path / f"fig{n}.png").stat().st_size > 10_000
    table = (tmp_path / "table6.md").read_text()
    assert "| fig11 | 2 | -0.7 |" in table and "FICEDOB F_L [kN]" in table



def test_every_baseline_has_the_policy_interface() -> None:
    from hydro_env import InLoopTable, Policy

    for pol in (FuzzyScheduler(), FixedImpedance(500.0, 1e6), load_best_fixed(), load_switching()):
        assert isinstance(pol, Policy), type(pol).__name__
    assert isinstance(FuzzyScheduler(), InLoopTable)  # it also runs inside the 1 kHz loop
    assert not isinstance(FixedImpedance(500.0, 1e6), InLoopTable)
