"""The episode cost agrees with the two objectives it is reported beside (v2), and did not
in v1: a schedule lower on both objectives is always cheaper."""

from __future__ import annotations

import warnings

import gymnasium as gym
import numpy as np
import pytest

import hydro_env
from hydro_env.metrics import RewardWeights, cost_terms, episode_metrics

#: train draws (tuning seeds: the protocol's reporting seeds stay unused) and schedules per draw
SEEDS = (1000, 1001, 1002, 1003)
SCHEDULES = 20
STEPS = 1000  # a train draw's 10 s at the default agent_dt


def random_schedules(n: int, rng: np.random.Generator) -> np.ndarray:
    """(STEPS, n, 2) actions: piecewise-constant schedules whose segments last 5 to 200
    steps, each segment's action uniform in the box (bursts of ringing impedances among
    calm ones, the kind of schedule a cost optimizer finds)."""
    acts = np.zeros((STEPS, n, 2), np.float32)
    for k in range(n):
        t = 0
        while t < STEPS:
            length = int(rng.integers(5, 200))
            acts[t:t + length, k] = rng.uniform(-1.0, 1.0, 2)
            t += length
    return acts


def episode_results(env_id: str, acts: np.ndarray) -> list[list[dict[str, float]]]:
    """Each schedule of ``acts`` on each draw of :data:`SEEDS` (one vector run; environment
    k replays the draw of its seed), the episode metrics grouped by draw."""
    n = acts.shape[1]
    n_env = len(SEEDS) * n
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)  # v1 is out of date, on purpose
        venv = gym.make_vec(env_id, num_envs=n_env, vectorization_mode="vector_entry_point")
    venv.reset(seed=[s for s in SEEDS for _ in range(n)])
    table = np.concatenate([acts] * len(SEEDS), axis=1)
    mets: list[dict[str, float] | None] = [None] * n_env
    for t in range(STEPS + 1):
        _, _, term, trunc, info = venv.step(table[min(t, STEPS - 1)])
        for k in np.flatnonzero(term | trunc):
            if mets[k] is None:
                mets[k] = {m: float(info["metrics"][m][k]) for m in info["metrics"]}
        if all(m is not None for m in mets):
            break
    venv.close()
    assert all(m is not None for m in mets), "an episode did not end within its steps"
    done = [m for m in mets if m is not None]
    return [done[i * n:(i + 1) * n] for i in range(len(SEEDS))]


def inversions(results: list[list[dict[str, float]]], objectives: tuple[str, str]
               ) -> tuple[int, int]:
    """(pairs of schedules on the same draw where one is lower on both objectives, those of
    them where it is not cheaper)."""
    pairs = bad = 0
    for draw in results:
        for a in draw:
            for b in draw:
                if all(a[o] < b[o] for o in objectives):
                    pairs += 1
                    bad += a["total_cost"] >= b["total_cost"]
    return pairs, bad


@pytest.fixture(scope="module")
def schedules() -> np.ndarray:
    return random_schedules(SCHEDULES, np.random.default_rng(38))


def test_v2_cost_never_prefers_a_schedule_worse_on_both_objectives(schedules: np.ndarray) -> None:
    """Random pairs of schedules on random draws: lower on both of v2's objectives (the
    suite's velocity_term and force_term) implies a lower episode cost, in every pair."""
    results = episode_results(hydro_env.ENV_ID, schedules)
    pairs, bad = inversions(results, ("velocity_term", "force_term"))
    assert pairs >= 300, f"only {pairs} ordered pairs: the draw tests too little"
    assert bad == 0, f"{bad} of {pairs} pairs: lower on both objectives but not cheaper"
    # the objectives are the cost: total = w_v*velocity_term + w_F*force_term (+ penalty)
    for m in (m for draw in results for m in draw):
        assert m["total_cost"] == pytest.approx(
            m["velocity_term"] + m["force_term"] + m["penalty_term"], rel=1e-9)


def test_v1_cost_prefers_schedules_worse_on_both_rms(schedules: np.ndarray) -> None:
    """The same draws and schedules on v1: its saturated cost ranks some schedule that is
    worse on both RMS errors (velocity RMSE, force-violation RMS) below the better one;
    the property test above fails there, which is why v2 exists."""
    results = episode_results(hydro_env.ENV_ID_V1, schedules)
    pairs, bad = inversions(results, ("velocity_rmse_mm_s", "force_violation_rms_kN"))
    assert pairs >= 300
    assert bad > 0


def traces_of(e_v: np.ndarray, v_cmd: float = 0.02) -> dict[str, np.ndarray]:
    """1 kHz traces with the velocity error ``e_v`` (m/s) and the load force in its band."""
    n = e_v.size
    return {"t": np.arange(n) * 1e-3, "velocity_command": np.full(n, v_cmd),
            "velocity": v_cmd - e_v, "velocity_adjusted": v_cmd - e_v,
            "load_force": np.full(n, 5e4), "load_force_nominal": np.full(n, 5e4),
            "valve": np.zeros(n)}


def test_a_short_huge_error_is_cheap_in_v1_and_dear_in_v2() -> None:
    """The analytic case of the inversion: an error of 10 v_ref for 2 % of the time against
    0.9 v_ref throughout. The second has the lower RMS (0.9 against 10*sqrt(0.02) = 1.41
    v_ref); v1's saturated cost prefers the first, v2's quadratic one the second, by the
    ratio of the squared RMS."""
    v_ref = 2e-3
    burst = np.zeros(10_000)
    burst[:200] = 10 * v_ref
    steady = np.full(10_000, 0.9 * v_ref)
    cost = {}
    for name, w in (("v1", RewardWeights(bounded=True, w_a=0.01)), ("v2", RewardWeights())):
        cost[name] = [episode_metrics(traces_of(e), 0.1, v_ref, w)["total_cost"]
                      for e in (burst, steady)]
    rms = [float(np.sqrt(np.mean(e**2))) / v_ref for e in (burst, steady)]
    assert rms[0] > rms[1]
    assert cost["v1"][0] < cost["v1"][1]  # 0.02*100/(1 + 4) = 0.4 < 0.81/(1 + 0.81/25)
    assert cost["v2"][0] == pytest.approx(rms[0] ** 2) and cost["v2"][1] == pytest.approx(0.81)
    assert cost["v2"][0] > cost["v2"][1]
    # the per-tick terms are the squared normalized errors themselves
    terms = cost_terms(traces_of(steady), 0.1, v_ref, RewardWeights())
    assert np.allclose(terms["velocity"], 0.81) and not np.any(terms["force"])


def test_info_cost_under_the_bounded_reward_is_the_saturated_term_as_documented() -> None:
    """reward="bounded" (v1): each step's info["cost"] is the mean over its ticks of
    rho((viol/delta)^2), so at most 25, at most the quadratic's on the same trajectory (the
    reward form does not change the dynamics) and, rho being concave, at most rho of it
    (Jensen); the env's docstring and docs/env.md say so."""
    from pathlib import Path

    from hydro_env import HydroImpedanceEnv
    from hydro_env.metrics import saturate

    quad = HydroImpedanceEnv(scenario="paper_fig11")
    bounded = HydroImpedanceEnv(scenario="paper_fig11", reward="bounded")
    quad.reset(seed=0)
    bounded.reset(seed=0)
    action = np.ones(2, np.float32)  # the stiffest impedance: large violations
    cq, cb, done = [], [], False
    while not done:
        *_, term, trunc, info_q = quad.step(action)
        *_, info_b = bounded.step(action)
        cq.append(info_q["cost"])
        cb.append(info_b["cost"])
        done = term or trunc
    cq, cb = np.array(cq), np.array(cb)
    assert cq.max() > 25.0  # the quadratic term leaves the saturation's range here
    assert cb.max() < 25.0 and np.all(cb <= cq + 1e-12)
    assert np.all(cb <= saturate(cq, 25.0) + 1e-9)
    assert cb.sum() < 0.5 * cq.sum()
    for text in (HydroImpedanceEnv.__doc__ or "",
                 (Path(__file__).resolve().parents[1] / "docs" / "env.md").read_text()):
        flat = " ".join(text.replace("``", "`").split())
        assert 'under `reward="bounded"` the mean of the saturated' in flat
