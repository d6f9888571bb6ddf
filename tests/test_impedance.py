"""Impedance rule (paper Eq. 21): exact ZOH integration, soft deadband, closed-loop behaviour."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hydro_env import run_scenario
from hydro_env.impedance import nominal_load_force, soft_deadband, zoh_step


def test_zoh_matches_the_analytic_solution() -> None:
    m_c, b_c, e_F, dt = 550.0, 2.4e6, 3000.0, 1e-3
    tau = m_c / b_c
    ebar = 0.002
    for k in range(1, 6):
        ebar = zoh_step(ebar, e_F, m_c, b_c, dt)
        exact = e_F / b_c + (0.002 - e_F / b_c) * math.exp(-k * dt / tau)
        assert ebar == pytest.approx(exact, rel=1e-12)


def test_zoh_is_exact_below_the_tick() -> None:
    """tau = m_c/b_c = 1.25e-4 s < 1 ms: no overshoot, unlike forward Euler."""
    m_c, b_c, e_F, dt = 100.0, 8e5, 5000.0, 1e-3
    ebar = zoh_step(0.0, e_F, m_c, b_c, dt)
    assert 0.0 < ebar <= e_F / b_c
    assert ebar == pytest.approx(e_F / b_c * (1 - math.exp(-8.0)), rel=1e-12)
    euler = 0.0 + dt * (e_F - b_c * 0.0) / m_c
    assert euler > 7 * e_F / b_c  # what forward Euler would have done


def test_zoh_rejects_non_positive_parameters() -> None:
    with pytest.raises(ValueError, match="positive"):
        zoh_step(0.0, 1.0, 0.0, 1e6, 1e-3)


def test_soft_deadband() -> None:
    delta = 100.0
    assert soft_deadband(50.0, delta) == 0.0
    assert soft_deadband(-100.0, delta) == 0.0
    assert soft_deadband(150.0, delta) == 50.0
    assert soft_deadband(-150.0, delta) == -50.0
    xs = np.linspace(-300, 300, 601)
    ys = np.array([soft_deadband(x, delta) for x in xs])
    assert np.max(np.abs(np.diff(ys))) <= 1.0 + 1e-12  # continuous, slope <= 1


def test_nominal_load_force() -> None:
    assert nominal_load_force(0.02, 4.49e7) == pytest.approx(4.49e7 * 4e-4)
    assert nominal_load_force(-0.02, 4.49e7) == 0.0


def test_impedance_bends_the_command_in_overload() -> None:
    """Fig. 11 (-1 -> -0.7 V): the load rises, the rule slows the command down."""
    off = run_scenario("paper_fig11", impedance=False, seed=0)
    on = run_scenario("paper_fig11", impedance=True, seed=0)
    t = on.traces["t"]
    mid = (t > 7.0) & (t < 10.0)
    # the adjusted command is below the original one during the overload ...
    assert np.all(on.traces["velocity_adjusted"][mid] < on.traces["velocity_command"][mid])
    # ... which lowers the load force towards its band
    assert on.traces["load_force"][mid].mean() < off.traces["load_force"][mid].mean()
    assert on.metrics["force_violation_rms_kN"] < off.metrics["force_violation_rms_kN"]
    # without impedance the adjusted command is the original one
    assert np.array_equal(off.traces["velocity_adjusted"], off.traces["velocity_command"])
    # at the quasi-steady overload, ebar = e_F/b_c (rule in equilibrium)
    F, F_d = on.traces["load_force_measured"][mid], on.traces["load_force_nominal"][mid]
    e_F = np.array([soft_deadband(f - fd, 0.1 * fd) for f, fd in zip(F, F_d, strict=True)])
    ebar = on.traces["velocity_adjustment"][mid]
    assert np.median(np.abs(ebar - e_F / 2.4e6)) < 0.05 * np.median(ebar)


def test_schedule_can_change_at_every_tick() -> None:
    calls: list[float] = []

    def schedule(t: float, signals: dict[str, float]) -> tuple[float, float]:
        calls.append(t)
        return (100.0, 8e5) if int(t * 1000) % 2 else (1000.0, 4e6)

    res = run_scenario("paper_fig11", schedule=schedule, seed=0)
    assert len(calls) == res.traces["t"].size
    assert np.all(np.isfinite(res.traces["velocity_adjusted"]))
    # alternating extremes every tick give a visible action-change cost
    steady = run_scenario("paper_fig11", schedule=(100.0, 8e5)).metrics["total_cost"]
    assert res.metrics["total_cost"] > steady


@pytest.mark.parametrize("bad", [(0.0, 1e6), (100.0, -1.0), (math.nan, 1e6), (100.0, math.inf)])
def test_bad_schedule_values_raise(bad: tuple[float, float]) -> None:
    with pytest.raises(ValueError, match="m_c|b_c"):
        run_scenario("paper_fig11", schedule=bad)
    with pytest.raises(ValueError, match="m_c|b_c"):
        run_scenario("paper_fig11", schedule=lambda t, s: bad)


def test_bad_schedule_shape_raises() -> None:
    with pytest.raises(ValueError, match="schedule"):
        run_scenario("paper_fig11", schedule=(1.0, 2.0, 3.0))  # type: ignore[arg-type]


def test_nominal_force_is_capped_at_the_relief() -> None:
    """F_Ld cannot exceed what the load chamber holds, A_L*PL_max = 76970 N."""
    from hydro_env import ActuatorParams

    p = ActuatorParams.default()
    f_max = p.A_L * p.PL_max
    b2 = p.b2(-0.5)  # 1.8e8: b2*v^2 at 0.05 m/s would be 449 kN
    assert nominal_load_force(0.05, b2, f_max) == f_max
    assert nominal_load_force(0.01, b2, f_max) == pytest.approx(b2 * 1e-4)
