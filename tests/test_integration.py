"""The integration step, justified: convergence to Radau, bang-bang stability (docs/model.md "Numerics")."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from hydro_env import ActuatorParams, SimParams, plant, simulate_open_loop

P = ActuatorParams.default()
DT = 1e-3


def default_h() -> float:
    """The RK4 step the closed loop uses for the default plant."""
    sim = SimParams.default()
    return sim.dt_control / sim.substeps_for(P)


def step_inputs() -> tuple[np.ndarray, np.ndarray]:
    """2 s of valve and load steps (sample i held for 1 ms)."""
    t = DT * np.arange(2000)
    u = np.select([t < 0.1, t < 1.0, t < 1.5], [0.0, 1.0, 2.0], 0.5)
    u_l = np.select([t < 0.6, t < 1.2], [-1.0, -2.0], -1.5)
    return u, u_l


def radau_reference(u: np.ndarray, u_l: np.ndarray) -> np.ndarray:
    """scipy Radau at rtol 1e-9, restarted at every input change; states at each 1 ms sample."""
    x = plant.equilibrium(P)[:5]
    out = [x.copy()]
    change = np.flatnonzero((np.diff(u) != 0) | (np.diff(u_l) != 0)) + 1
    edges = np.concatenate([[0], change, [u.size]])
    for a, b in zip(edges[:-1], edges[1:], strict=True):
        def f(_t: float, y: np.ndarray, ua: float = u[a], la: float = u_l[a]) -> np.ndarray:
            return plant.rhs(np.concatenate([y, [0.0, 0.0]]), ua, la, 0.0, P)[:5]

        t_eval = DT * np.arange(a + 1, b + 1)
        sol = solve_ivp(f, (DT * a, DT * b), x, method="Radau", t_eval=t_eval, rtol=1e-9,
                        atol=[1e-12, 1e-12, 1e-3, 1e-3, 1e-3])
        assert sol.success, sol.message
        out.extend(sol.y.T)
        x = sol.y[:, -1]
    return np.array(out)


@pytest.fixture(scope="module")
def convergence_runs() -> dict[str, np.ndarray]:
    u, u_l = step_inputs()
    ref = radau_reference(u, u_l)
    runs = {"radau": ref}
    for h in sorted({4e-4, 2e-4, 1e-4, 5e-5, default_h()}, reverse=True):
        res = simulate_open_loop(u, u_l, dt=DT, max_substep=h)
        runs[f"{h:g}"] = np.column_stack([res["x"], res["v"], res["p1"], res["p2"],
                                          res["p_load"]])
    return runs


def test_default_step_matches_radau(convergence_runs: dict[str, np.ndarray]) -> None:
    ref = convergence_runs["radau"]
    # the run must stay clear of the clamps and end stops, which Radau does not model
    assert np.all(ref[:, 2:4] > P.Pt) and np.all(ref[:, 2:4] < P.Ps)
    run = convergence_runs[f"{default_h():g}"]
    err_x = np.max(np.abs(run[:, 0] - ref[:, 0]))
    err_p = np.max(np.abs(run[:, 2:5] - ref[:, 2:5]))
    print(f"h = {default_h():g} s: max |x - x_radau| = {err_x:.3g} m, "
          f"max |p - p_radau| = {err_p:.3g} Pa")
    assert err_x < 1e-6
    assert err_p < 10e3


def test_error_shrinks_with_the_step(convergence_runs: dict[str, np.ndarray]) -> None:
    """The RK4 error falls as h shrinks (convergence, not a lucky match)."""
    ref = convergence_runs["radau"]
    steps = (4e-4, 2e-4, 1e-4, 5e-5)
    errs = [np.max(np.abs(convergence_runs[f"{h:g}"][:, 2:5] - ref[:, 2:5])) for h in steps]
    print("pressure errors for h = 4e-4, 2e-4, 1e-4, 5e-5:", [f"{e:.3g}" for e in errs])
    assert errs[0] > errs[1] > errs[2] > errs[3]


def test_bang_bang_robustness() -> None:
    """60 s of random ±10 V at every tick, load commands in [-4, -0.5] V changing every 50 ms.

    The probability of +10 V is 0.85, 0.15, 0.5 and 0.9 in the four 15 s quarters,
    so that the piston is driven into both end stops as well as dithered in between.
    The projection keeps every state in range by construction; what the step has to
    show is that it resolves the motion: a quarter of the step gives the same
    trajectory, and the pressures do not chatter between their limits.
    """
    rng = np.random.default_rng(1234)
    n = 60_000
    p_plus = np.repeat([0.85, 0.15, 0.5, 0.9], n // 4)
    u = np.where(rng.random(n) < p_plus, 10.0, -10.0)
    u_l = np.repeat(rng.uniform(-4.0, -0.5, size=n // 50), 50)
    res = simulate_open_loop(u, u_l)
    fine = simulate_open_loop(u, u_l, max_substep=2.5e-4 / 4)
    for key in ("x", "v", "p1", "p2", "force"):
        assert np.all(np.isfinite(res[key])), key
    rms = float(np.sqrt(np.mean((res["x"] - fine["x"]) ** 2)))
    print(f"bang-bang 60 s: position RMS difference to h/4 {rms * 1e3:.3f} mm")
    assert rms < 1e-3  # m, over a 0.9 m stroke travelled end to end
    for key, limit in (("p1", P.Ps), ("p2", P.Ps), ("p_load", P.PL_max)):
        assert np.mean(np.abs(np.diff(res[key])) > 0.5 * limit) < 0.01, key
    # the piston really reaches both end stops and stops there (plastic stop)
    at_min = res["x"] == P.x_min
    at_max = res["x"] == P.x_max
    assert at_min.any() and at_max.any()
    # sitting at a stop, the velocity never points into it
    assert np.all(res["v"][at_min] >= 0.0) and np.all(res["v"][at_max] <= 0.0)


def test_bang_bang_every_tick_with_valve_dynamics() -> None:
    """With the spool's 2nd-order dynamics, ±10 V at every tick: a quarter step agrees."""
    rng = np.random.default_rng(7)
    u = rng.choice([-10.0, 10.0], size=20_000)
    res = simulate_open_loop(u, -2.0, params={"valve_dynamics": True})
    fine = simulate_open_loop(u, -2.0, params={"valve_dynamics": True}, max_substep=2.5e-4 / 4)
    assert all(np.all(np.isfinite(res[k])) for k in res)
    assert np.max(np.abs(res["x"] - fine["x"])) < 1e-4  # m
    for key in ("p1", "p2", "p_load"):
        assert np.max(np.abs(res[key] - fine[key])) < 5e-3 * P.Ps, key
