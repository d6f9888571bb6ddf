"""Public API: simulate_open_loop, run_scenario, metrics, determinism."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import proc_work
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
    # v2's cost = mean(w_v (e_v/v_ref)^2 + w_F (viol/delta_n)^2), delta_n = max(delta, 770 N)
    qf = (100 / 770) ** 2
    assert m["total_cost"] == pytest.approx(0.125 + 0.5 * qf)
    assert m["velocity_term"] == pytest.approx(0.125) and m["force_term"] == pytest.approx(0.5 * qf)

    # v1's (bounded): rho(q) = q/(1 + q/25) of each term
    def rho(q: float) -> float:
        return q / (1 + q / 25)

    expected = np.mean([0, rho(0.25), rho(0.25), 0]) + np.mean([0, rho(qf), rho(qf), 0])
    v1 = RewardWeights(bounded=True)
    assert episode_metrics(traces, 0.1, 0.002, v1)["total_cost"] == pytest.approx(expected)
    w = RewardWeights(w_v=2.0, w_F=0.0, bounded=True)
    assert episode_metrics(traces, 0.1, 0.002, w)["total_cost"] == pytest.approx(2 * rho(0.25) / 2)


def test_steady_start_has_no_transient() -> None:
    """Ideal sensors, constant command, no load step: within 0.1 mm/s and 1 % from t = 0."""
    from hydro_env import config_dir, load_scenario, parse_scenario
    from hydro_env.yaml_files import read_yaml

    for v, u_l in ((0.02, -1.0), (0.04, -2.2), (0.03, -3.5)):
        sc = parse_scenario({"name": "steady", "duration": 2.0,
                             "velocity": {"kind": "constant", "value": v},
                             "load": {"value": u_l}})
        assert sc.start == "steady"
        res = run_scenario(sc, sensor_noise=False)
        tr = res.traces
        dv = np.max(np.abs(tr["velocity"] - v))
        dF = np.max(np.abs(tr["load_force"] / tr["load_force_nominal"] - 1.0))
        print(f"v = {v} m/s, u_l = {u_l} V: max |x2 - v| = {1e3 * dv:.2e} mm/s, "
              f"max |F_L/F_Ld - 1| = {100 * dF:.2e} %")
        assert dv < 1e-4 and dF < 0.01
        assert np.max(np.abs(tr["velocity_adjustment"])) == 0.0  # the band is never left
    # the same scenario from rest has the start-up transient the steady start removes
    rest = run_scenario(parse_scenario({"name": "rest", "duration": 2.0, "start": "rest",
                                        "velocity": {"kind": "constant", "value": 0.02},
                                        "load": {"value": -1.0}}), sensor_noise=False)
    assert np.max(np.abs(rest.traces["velocity"] - 0.02)) > 1e-3
    for name in ("paper_fig7", "paper_fig11", "train"):
        data = read_yaml(config_dir() / "scenarios" / f"{name}.yaml")
        assert data.get("start", "steady") == "steady"
    assert load_scenario("paper_fig11").start == "steady"
    with pytest.raises(ValueError, match="start must be one of"):
        parse_scenario({"name": "x", "duration": 1.0, "start": "moving",
                        "velocity": {"kind": "constant", "value": 0.02}, "load": {"value": -1.0}})


@pytest.mark.skipif(not proc_work.AVAILABLE, reason="reads the CPU time in /proc")
def test_ctrl_c_stops_a_long_run_within_a_second() -> None:
    """A half-hour episode in a subprocess: SIGINT while the compiled loop runs ends the
    process within 1 s of its own CPU time (the loop runs in chunks of about 10 ms). CPU
    time, not wall time: on a loaded machine the process may wait for a core, which is no
    delay of its own."""
    import signal
    import subprocess
    import sys
    import time

    code = ("import sys, hydro_env\n"
            "sc = hydro_env.parse_scenario({'name': 'long', 'duration': 1800.0, 'velocity':"
            " {'kind': 'constant', 'value': 0.02}, 'load': {'value': -1.0}})\n"
            "hydro_env.run_scenario('paper_fig11')\n"  # compile (or load) first
            "print('running', flush=True)\n"
            "hydro_env.run_scenario(sc)\n"
            "print('finished', flush=True)\n")
    root = Path(__file__).resolve().parents[1]
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE,
                            stderr=subprocess.DEVNULL, text=True, cwd=root)
    assert proc.stdout is not None and proc.stdout.readline().strip() == "running"
    time.sleep(0.3)  # the run takes about a second
    _, after, _ = proc_work.signal_and_reap(proc, signal.SIGINT)
    print(f"CPU time from SIGINT to exit: {after:.3f} s")
    assert after < 1.0
    assert "finished" not in proc.stdout.read()
