"""Plant physics against analytic results (docs/model.md)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hydro_env import ActuatorParams, SimParams, plant, simulate_open_loop

P = ActuatorParams.default()


def spec_balance_root(u: float, u_l: float, p: ActuatorParams = P) -> float:
    """Root of the orifice balance (docs/model.md), solved here independently with numpy."""
    b2 = p.A_L**3 / (p.kqx * u_l) ** 2
    kq2 = (p.kqx * u) ** 2
    v = np.linspace(1e-5, 1.0, 2_000_001)
    f = (p.A1 * p.Ps - p.A1**3 * v**2 / kq2 - p.A2 * p.Pt - p.A2**3 * v**2 / kq2 - p.b1 * v
         - b2 * v**2 + p.m * p.g - p.b3 * np.tanh(p.eta * v))
    i = int(np.argmax(f < 0))
    return float(v[i - 1] - f[i - 1] * (v[i] - v[i - 1]) / (f[i] - f[i - 1]))


def test_spec_sanity_value() -> None:
    assert spec_balance_root(1.0, -1.0) == pytest.approx(0.0253, rel=0.005)
    assert plant.steady_velocity(1.0, -1.0, P) == pytest.approx(spec_balance_root(1.0, -1.0),
                                                               rel=1e-6)


@pytest.mark.parametrize(("u", "u_l"), [(1.0, -1.0), (2.0, -2.2), (0.5, -0.8)])
def test_open_loop_settles_to_orifice_balance(u: float, u_l: float) -> None:
    res = simulate_open_loop(np.full(8000, u), u_l)  # 8 s: the load chamber settles slowly
    v_end = res["v"][-1]
    v_star = spec_balance_root(u, u_l)
    assert abs(v_end - v_star) <= 0.005 * v_star
    # settled: the last 100 ms vary by far less than the tolerance
    assert np.ptp(res["v"][-100:]) < 1e-4 * v_star
    b2 = P.A_L**3 / (P.kqxL * u_l) ** 2
    assert res["force"][-1] == pytest.approx(b2 * v_end**2, rel=0.01)
    if u == 1.0:
        assert res["force"][-1] == pytest.approx(28.6e3, rel=0.01)  # docs/env.md's sanity value


def test_equilibrium_is_static() -> None:
    x = plant.equilibrium(P)
    assert x[0] == 0.0 and x[1] == 0.0 and x[4] == P.Pt
    net = P.A1 * x[2] - P.A2 * x[3] + P.m * P.g
    assert abs(net) < 1e-6
    assert P.Pt <= x[2] <= P.Ps and P.Pt <= x[3] <= P.Ps
    dx = plant.rhs(x, 0.0, -1.0, 0.0, P)
    assert np.allclose(dx, 0.0, atol=1e-9)
    # with the valve closed the plant stays put
    res = simulate_open_loop(np.zeros(500), -1.0)
    assert np.max(np.abs(res["v"])) < 1e-12 and np.max(np.abs(res["x"])) < 1e-12


def test_regularized_root() -> None:
    dp0 = P.dp_lin
    r = [plant.sroot(d, dp0) for d in (-4e6, -dp0, -1.0, 0.0, 1.0, dp0, 4e6)]
    assert r[0] == -2000.0 and r[-1] == 2000.0  # signed sqrt outside the band
    assert r[3] == 0.0
    assert r[1] == pytest.approx(-math.sqrt(dp0)) and r[5] == pytest.approx(math.sqrt(dp0))
    # linear inside the band: finite slope 1/sqrt(dp0) at 0, reverse flow for dp < 0
    assert r[4] == pytest.approx(1.0 / math.sqrt(dp0)) and r[2] == -r[4]
    for d in np.linspace(-dp0, dp0, 11):
        assert plant.sroot(d, dp0) == pytest.approx(d / math.sqrt(dp0))
    # continuous at the band edges
    eps = 1e-6
    assert plant.sroot(dp0 - eps, dp0) == pytest.approx(plant.sroot(dp0 + eps, dp0), abs=1e-6)


def test_valve_flow_directions() -> None:
    q1, q2 = plant.valve_flows(1.0, 5e6, 5e6, P)
    assert q1 > 0 and q2 > 0  # supply -> cap side, rod side -> tank
    q1, q2 = plant.valve_flows(-1.0, 5e6, 5e6, P)
    assert q1 < 0 and q2 < 0  # cap side -> tank, supply -> rod side
    # reverse flow when the chamber pressure exceeds the supply
    q1, _ = plant.valve_flows(1.0, P.Ps + 5e5, 5e6, P)
    assert q1 < 0


def test_load_chamber_steady_state_is_b2_v2() -> None:
    # at steady state A_L*x2 = kqxL*|u_l|*sqrt(PL): F_L = A_L^3 x2^2/(kqxL u_l)^2
    for u_l, v in ((-1.0, 0.02), (-3.5, 0.04)):
        PL = (P.A_L * v / (P.kqxL * abs(u_l))) ** 2
        x = plant.equilibrium(P)
        x[1] = v
        x[4] = PL
        assert plant.rhs(x, 0.0, u_l, 0.0, P)[4] == pytest.approx(0.0, abs=1e-3)
        assert plant.load_force(PL, P) == pytest.approx(P.b2(u_l) * v * v)


def test_relief_and_anti_cavitation() -> None:
    x = plant.equilibrium(P)
    x[4] = P.PL_max
    x[1] = 0.2  # compressing fast: the relief valve holds PL at its cap
    assert plant.rhs(x, 0.0, -0.5, 0.0, P)[4] == 0.0
    x[4] = P.Pt
    x[1] = -0.2  # retracting: the chamber refills, PL stays at tank pressure
    assert plant.rhs(x, 0.0, -0.5, 0.0, P)[4] == 0.0


def max_eigenvalue_modulus(n_samples: int = 4000, seed: int = 0) -> float:
    """Largest |eigenvalue| of the 5-state Jacobian over random states and commands."""
    rng = np.random.default_rng(seed)
    worst = 0.0
    for _ in range(n_samples):
        x = plant.equilibrium(P)
        x[0] = rng.choice([P.x_min, P.x_max, rng.uniform(P.x_min, P.x_max)])
        x[1] = rng.uniform(-0.2, 0.2)
        for i, hi in ((2, P.Ps), (3, P.Ps), (4, P.PL_max)):
            x[i] = rng.choice([rng.uniform(0, 2 * P.dp_lin), hi - rng.uniform(0, 2 * P.dp_lin),
                               rng.uniform(0, hi)])
        u, u_l = rng.choice([-10.0, 10.0]), rng.uniform(-4.0, -0.5)
        f0 = plant.rhs(x, u, u_l, 0.0, P)
        J = np.zeros((5, 5))
        for j in range(5):
            step = max(abs(x[j]) * 1e-7, 1e-9)
            xx = x.copy()
            xx[j] += step
            J[:, j] = (plant.rhs(xx, u, u_l, 0.0, P) - f0)[:5] / step
        worst = max(worst, float(np.max(np.abs(np.linalg.eigvals(J)))))
    return worst


def test_rk4_substep_has_stability_margin() -> None:
    """RK4 is stable for h*|lambda| < 2.785 on the negative real axis; demand a margin of 2."""
    rate = max_eigenvalue_modulus()
    bound = plant.stiffest_rate(P)
    sim = SimParams.default()
    h = sim.dt_control / sim.substeps_for(P)
    print(f"sampled max |lambda| = {rate:.4g} 1/s, analytic bound {bound:.4g} 1/s, h = {h:.3g} s, "
          f"h*|lambda| = {h * rate:.3f}")
    assert rate <= bound  # the analytic bound that picks the step is an upper bound
    assert bound < 1.02 * rate  # ... and a tight one
    assert h * rate < 2.785 / 2


@pytest.mark.parametrize("overrides", [{"beta_e": 2.0e9}, {"V_d": 2.0e-5}, {"dp_lin": 1.0e4}])
def test_auto_substeps_follow_the_stiffness(overrides: dict[str, float]) -> None:
    """A stiffer plant gets more substeps, and stays stable under bang-bang commands."""
    p = P.replace(**overrides)
    sim = SimParams.default()
    n = sim.substeps_for(p)
    assert n > sim.substeps_for(P)
    assert sim.dt_control / n * plant.stiffest_rate(p) <= 2.785 / sim.stability_margin + 1e-12
    u = np.random.default_rng(3).choice([-10.0, 10.0], size=5000)
    res = simulate_open_loop(u, -2.0, params=p)
    assert np.all(np.isfinite(res["p1"])) and np.all(res["p1"] <= p.Ps)
    # the pressures do not chatter between the limits (a symptom of an unstable step)
    assert np.mean(np.abs(np.diff(res["p1"])) > 0.5 * p.Ps) < 0.01


@pytest.mark.parametrize(("v", "u_l", "d"), [(0.02, -1.0, 0.0), (0.04, -3.5, 500.0),
                                              (0.05, -0.5, 0.0), (-0.02, -1.0, 0.0),
                                              (0.01, -4.0, -800.0)])
def test_steady_state_is_a_fixed_point(v: float, u_l: float, d: float) -> None:
    """Every derivative of the model is zero in the steady motion (all five states)."""
    x, u = plant.steady_state(P, v, u_l, d)
    dx = plant.rhs(x, u, u_l, d, P)
    assert x[1] == v and dx[0] == v
    assert abs(dx[1]) < 1e-9  # m/s^2
    assert np.all(np.abs(dx[2:5]) < 1e-3)  # Pa/s, against pressures of 1e5 .. 2e7 Pa
    assert P.Pt <= x[2] <= P.Ps and P.Pt <= x[3] <= P.Ps and P.Pt <= x[4] <= P.PL_max
    assert np.sign(u) == np.sign(v)
    if v > 0 and x[4] < P.PL_max:  # the load valve passes exactly the displaced flow
        assert plant.load_flow(u_l, x[4], P) == pytest.approx(P.A_L * v, rel=1e-12)
        if x[4] - P.Pt >= P.dp_lin:  # turbulent: F_L = b2*v^2 (outside the laminar band)
            assert P.A_L * x[4] == pytest.approx(P.b2(u_l) * v * v, rel=1e-9)
    if v < 0:
        assert x[4] == P.Pt  # the chamber refills from tank while retracting


def test_steady_state_against_the_orifice_balance() -> None:
    """With u from steady_state, the steady velocity of the orifice balance is v again."""
    for v, u_l in ((0.02, -1.0), (0.03, -2.0)):
        _, u = plant.steady_state(P, v, u_l)
        assert plant.steady_velocity(u, u_l, P) == pytest.approx(v, rel=1e-6)


@pytest.mark.parametrize("v", [-0.01, -0.03])
def test_retracting_steady_state_against_the_orifice_balance(v: float) -> None:
    """u < 0: supply -> rod side, cap side -> tank, chamber at tank pressure (no load force).
    The valve command solving the turbulent orifice balance, found here on a fine grid
    independently of plant.steady_state, is the one steady_state returns."""
    x, u = plant.steady_state(P, v, -1.0)
    us = np.linspace(-P.u_max, -1e-3, 2_000_001)
    P1 = P.Pt + (P.A1 * v / (P.kqx * us)) ** 2  # A1*|v| = kqx*|u|*sqrt(P1 - Pt)
    P2 = P.Ps - (P.A2 * v / (P.kqx * us)) ** 2  # A2*|v| = kqx*|u|*sqrt(Ps - P2)
    f = P.A1 * P1 - P.A2 * P2 - P.b1 * v + P.m * P.g - P.b3 * np.tanh(P.eta * v)
    i = int(np.argmax(np.sign(f) != np.sign(f[0])))
    u_star = float(us[i - 1] - f[i - 1] * (us[i] - us[i - 1]) / (f[i] - f[i - 1]))
    assert u < 0 and u == pytest.approx(u_star, rel=1e-5)
    assert x[2] == pytest.approx(P.Pt + (P.A1 * v / (P.kqx * u)) ** 2, rel=1e-9)
    assert x[3] == pytest.approx(P.Ps - (P.A2 * v / (P.kqx * u)) ** 2, rel=1e-9)
    assert x[2] - P.Pt >= P.dp_lin and P.Ps - x[3] >= P.dp_lin  # turbulent, as assumed here


def test_steady_state_relief_and_refusal() -> None:
    x, _ = plant.steady_state(P, 0.05, -0.5)  # b2*v^2 far above what the relief valve holds
    assert x[4] == P.PL_max
    with pytest.raises(ValueError, match="no steady state"):
        plant.steady_state(P.replace(Ps=2e6), 0.05, -0.5)  # 2 MPa supply cannot push 77 kN
    assert np.array_equal(plant.steady_state(P, 0.0, -1.0)[0], plant.equilibrium(P))


def test_tank_pressure_loads_nothing_at_rest_and_keeps_every_start_steady() -> None:
    """Pt != 0: the load force is A_L*(PL - Pt), so the static start (PL = Pt) has no load
    force and every derivative is zero there; steady-motion starts stay put as well."""
    p = ActuatorParams.default().replace(Pt=1e5)
    x = plant.equilibrium(p)
    assert plant.load_force(x[4], p) == 0.0
    dx = plant.rhs(x, 0.0, -1.0, 0.0, p)
    assert abs(dx[1]) <= 1e-9, dx  # was -2.2 m/s^2 with F_L = A_L*PL
    for v, u_l in ((0.02, -1.0), (0.04, -2.2), (-0.02, -1.0)):
        xs, u = plant.steady_state(p, v, u_l)
        dx = plant.rhs(xs, u, u_l, 0.0, p)
        assert abs(dx[1]) <= 1e-6 and abs(dx[2]) + abs(dx[3]) + abs(dx[4]) <= 1.0, (v, dx)
    assert plant.relief_force(p) == pytest.approx(p.A_L * (p.PL_max - 1e5))
