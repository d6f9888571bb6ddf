"""Public API: simulate_open_loop, run_scenario, metrics, determinism (issue #2)."""

from __future__ import annotations

import numpy as np
import pytest

from hydro_env import METRIC_NAMES, RewardWeights, episode_metrics, run_scenario, simulate_open_loop
from hydro_env.sim import TRACE_KEYS


def test_open_loop_api() -> None:
    res = simulate_open_loop(np.ones(200), -1.0, dt=2e-3)
    assert set(res) >= {"t", "x", "v", "p1", "p2", "force"}
    assert all(res[k].shape == (201,) for k in res)
    assert res["t"][-1] == pytest.approx(0.4)
    assert res["v"][-1] > 0.0
    res2 = simulate_open_loop(np.ones(200), -1.0, params={"m": 350.0})
    assert res2["v"][20] < simulate_open_loop(np.ones(200), -1.0)["v"][20]  # heavier is slower


@pytest.mark.parametrize(("args", "message"), [
    ((np.array([1.0, np.nan]), -1.0), "finite"),
    ((np.array([]), -1.0), "empty"),
])
def test_open_loop_bad_input(args: tuple, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        simulate_open_loop(*args)
    with pytest.raises(ValueError, match="dt"):
        simulate_open_loop(np.ones(3), -1.0, dt=0.0)
    with pytest.raises(ValueError, match="massa"):
        simulate_open_loop(np.ones(3), -1.0, params={"massa": 1.0})


def test_run_scenario_api() -> None:
    res = run_scenario("paper_fig11")
    n = 15000
    for key in TRACE_KEYS:
        assert res.traces[key].shape == (n,), key
    assert res.traces["t"][1] == pytest.approx(1e-3)
    for key in ("load_force_measured", "velocity_measured", "load_force_rate_measured"):
        assert key in res.traces
    assert set(res.metrics) == set(METRIC_NAMES)
    assert all(np.isfinite(v) for v in res.metrics.values())
    # traces are true plant values, distinct from the measured ones
    assert not np.array_equal(res.traces["load_force"], res.traces["load_force_measured"])


def test_determinism_and_seeds() -> None:
    a = run_scenario("paper_fig12", seed=11)
    b = run_scenario("paper_fig12", seed=11)
    c = run_scenario("paper_fig12", seed=12)
    for key in a.traces:
        assert np.array_equal(a.traces[key], b.traces[key]), key
    assert not np.array_equal(a.traces["velocity"], c.traces["velocity"])
    assert not np.array_equal(a.episode.offsets, c.episode.offsets)
    ideal_a = run_scenario("paper_fig12", seed=1, sensor_noise=False)
    ideal_b = run_scenario("paper_fig12", seed=2, sensor_noise=False)
    assert np.array_equal(ideal_a.traces["velocity"], ideal_b.traces["velocity"])


def test_metrics_on_a_hand_made_trace() -> None:
    t = np.arange(4) * 1e-3
    traces = {"t": t, "velocity_command": np.full(4, 0.02),
              "velocity_adjusted": np.array([0.02, 0.019, 0.018, 0.02]),
              "velocity": np.array([0.02, 0.019, 0.021, 0.02]),
              "load_force": np.array([1000.0, 1200.0, 800.0, 1050.0]),
              "load_force_nominal": np.full(4, 1000.0), "valve": np.array([1.0, -1.0, 2.0, 0.0])}
    m = episode_metrics(traces, delta_frac=0.1, v_ref=0.002)
    assert m["velocity_rmse_mm_s"] == pytest.approx(1e3 * np.sqrt((0 + 1e-6 + 1e-6 + 0) / 4))
    assert m["velocity_rmse_adjusted_mm_s"] == pytest.approx(1e3 * np.sqrt(9e-6 / 4))
    # |F - Fd| = 0, 200, 200, 50; delta = 100 -> excess 0, 100, 100, 0
    assert m["force_violation_rms_kN"] == pytest.approx(1e-3 * np.sqrt(2e4 / 4))
    assert m["force_violation_peak_kN"] == pytest.approx(0.1)
    assert m["time_out_of_band_frac"] == 0.5
    assert m["valve_rms_V"] == pytest.approx(np.sqrt(6 / 4))
    # cost = mean(w_v (e_v/v_ref)^2 + w_F (viol/delta_n)^2), delta_n = max(delta, 770 N floor)
    expected = np.mean([0, 0.25, 0.25, 0]) + np.mean([0, 1, 1, 0]) * (100 / 770) ** 2
    assert m["cost"] == pytest.approx(expected)
    w = RewardWeights(w_v=2.0, w_F=0.0)
    assert episode_metrics(traces, 0.1, 0.002, w)["cost"] == pytest.approx(2 * 0.125)
