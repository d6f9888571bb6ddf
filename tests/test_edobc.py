"""EDOBC inner loop: tracking, robustness, load steps, load-model variants."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from hydro_env import EdobcParams, parse_scenario, run_scenario
from hydro_env.episode import make_episode, run_fast
from hydro_env.params import ActuatorParams
from hydro_env.reference.edobc import Edobc
from hydro_env.sensors import Measurement
from hydro_env.sim import ScenarioResult
from hydro_env.tools.identify import identify_friction

TRANSIENT = 2.0  # s, excluded from the tracking figures


def after(res: ScenarioResult, key: str) -> float:
    return res.metrics_after(TRANSIENT)[key]


def test_fig7_tracking_ideal_sensors() -> None:
    res = run_scenario("paper_fig7", impedance=False, sensor_noise=False)
    rmse, valve = after(res, "velocity_rmse_mm_s"), after(res, "valve_rms_V")
    print(f"paper_fig7 ideal sensors: RMSE {rmse:.4f} mm/s, valve RMS {valve:.3f} V")
    assert rmse <= 0.2
    assert valve < 5.0


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_fig7_tracking_with_sensor_noise(seed: int) -> None:
    res = run_scenario("paper_fig7", impedance=False, sensor_noise=True, seed=seed)
    rmse, valve = after(res, "velocity_rmse_mm_s"), after(res, "valve_rms_V")
    print(f"paper_fig7 noisy seed {seed}: RMSE {rmse:.4f} mm/s, valve RMS {valve:.3f} V")
    assert rmse <= 1.5
    assert valve < 5.0


CORNERS = list(itertools.product([0.7, 1.3], repeat=4))


def corner_plant(corner: tuple[float, ...]) -> dict[str, float]:
    p = ActuatorParams.default()
    return {name: f * getattr(p, name) for name, f in zip(("m", "beta_e", "b1", "b3"), corner, strict=True)}


#: 60 s of reversing motion that stays inside the stroke: 0.03*sin(pi/5*t) m/s, u_l = -2 V.
REVERSING_60S = {"name": "reversing_60s", "duration": 60.0,
                 "velocity": {"kind": "sine", "offset": 0.0, "amplitude": 0.03,
                              "omega": math.pi / 5, "phase": 0.0},
                 "load": {"value": -2.0}}


def test_robust_tracking_parameter_corners() -> None:
    """m, beta_e, b1, b3 at 0.7x/1.3x (16 corners), noise on: <= 3 mm/s, no divergence."""
    worst = {}
    for name in ("paper_fig7", "reversing_60s"):
        sc = parse_scenario(REVERSING_60S) if name == "reversing_60s" else name
        rmses = []
        for corner in CORNERS:
            res = run_scenario(sc, impedance=False, sensor_noise=True, seed=0,
                               plant_overrides=corner_plant(corner))
            assert not res.hit_end_stop
            assert np.all(np.isfinite(res.traces["velocity"]))
            rmses.append(after(res, "velocity_rmse_mm_s"))
            # no divergence: the last 10 s track as well as the rest
            last = res.metrics_after(res.episode.scenario.duration - 10.0)["velocity_rmse_mm_s"]
            assert last <= 3.0
        worst[name] = max(rmses)
        print(f"{name}: worst corner RMSE {max(rmses):.3f} mm/s, best {min(rmses):.3f} mm/s")
    assert max(worst.values()) <= 3.0


@pytest.mark.parametrize("scenario", ["paper_fig11", "paper_fig12", "paper_fig13",
                                      "paper_fig14"])
def test_constant_speed_under_load_steps(scenario: str) -> None:
    res = run_scenario(scenario, impedance=False, sensor_noise=True, seed=0)
    rmse = after(res, "velocity_rmse_mm_s")
    print(f"{scenario} EDOBC, noisy: RMSE after {TRANSIENT} s {rmse:.3f} mm/s")
    assert rmse <= 1.0
    # the load really steps: the force changes by more than 20 %
    F = res.traces["load_force"]
    t = res.traces["t"]
    f1, f2 = F[(t > 4.0) & (t < 5.0)].mean(), F[(t > 9.0) & (t < 10.0)].mean()
    assert abs(f2 - f1) > 0.2 * f1


def fig7_rmse(gains: EdobcParams, noise: bool) -> float:
    ep = make_episode("paper_fig7", sensor_noise=noise, seed=0, gains=gains)
    trace, _ = run_fast(ep, (550.0, 2.4e6), impedance=False)
    t = trace[:, 0]
    keep = t >= TRANSIENT
    return 1e3 * float(np.sqrt(np.mean((trace[keep, 1] - trace[keep, 3]) ** 2)))


def test_load_model_variants() -> None:
    """The paper's b2 feedforward versus the measured load force (docs/model.md, "Departures
    from the paper").

    The measured force (our default) must track markedly better than the paper's
    b2_hat*s_g(x2)*x2^2 model, with or without b2 adaptation.
    """
    base = EdobcParams.default()
    results = {
        "measured F_L (default)": fig7_rmse(base, False),
        "b2 model, no b2 adaptation": fig7_rmse(base.replace(load_model="b2", k12=0.0), False),
        "b2 model, adapted (k12=1e12)": fig7_rmse(base.replace(load_model="b2", k12=1e12), False),
        "measured F_L, noisy": fig7_rmse(base, True),
        "b2 model adapted, noisy": fig7_rmse(base.replace(load_model="b2", k12=1e12), True),
    }
    for name, value in results.items():
        print(f"paper_fig7 RMSE, {name}: {value:.3f} mm/s")
    assert results["measured F_L (default)"] <= 0.2
    assert results["b2 model, adapted (k12=1e12)"] > 5 * results["measured F_L (default)"]
    assert results["b2 model adapted, noisy"] > results["measured F_L, noisy"]
    # adaptation helps the b2 model (it pulls b2_hat away from its destabilizing value)
    assert results["b2 model, adapted (k12=1e12)"] < results["b2 model, no b2 adaptation"]


def test_alpha3_dot_is_a_filtered_difference() -> None:
    """alpha3_dot follows d(alpha3)/dt through the documented 1st-order low-pass."""
    model = ActuatorParams.default()
    gains = EdobcParams.default().replace(k11=0.0, k13=0.0, k14=0.0, w1=1.0)
    dt = 1e-3
    ctrl = Edobc(gains, model, model.b2(-1.0), dt)
    f_hz, amp = 2.0, 0.01  # a slow sinusoidal velocity command: alpha3 = m*xs_ddot/A1 + ...
    w = 2 * math.pi * f_hz
    rates, exact = [], []
    for k in range(3000):
        t = k * dt
        y = Measurement(x1=0.0, x2=0.0, P1=5e6, P2=5e6, F_L=0.0, F_L_rate=0.0)
        # with x2 = 0 and integral frozen by zero error, alpha3 depends on t only through
        # xs_dot and xs_ddot: alpha3 = (-m g + b3*0 + m*(xs_ddot + lam*xs + c1*xs))/A1 + ...
        ctrl.integral = 0.0
        ctrl.step(y, amp * math.sin(w * t), amp * w * math.cos(w * t))
        rates.append(ctrl.alpha3_dot)
        g = gains
        # d/dt of m*(xs_ddot + (lam + c1)*xs)/A1
        exact.append(model.m * (-amp * w * w * math.sin(w * t)
                                + (g.lam + g.c1) * amp * w * math.cos(w * t)) / model.A1)
    t = dt * np.arange(1000, 3000)
    rates, exact = np.array(rates[1000:]), np.array(exact[1000:])

    def phasor(sig: np.ndarray) -> complex:
        return complex(np.sum(sig * np.sin(w * t)), np.sum(sig * np.cos(w * t)))

    # expected: backward difference (1 - z^-1)/dt, then the low-pass (1 - a)/(1 - a z^-1),
    # relative to the exact derivative j*w
    a = math.exp(-2 * math.pi * gains.alpha_dot_cutoff * dt)
    z_inv = np.exp(-1j * w * dt)
    expected = (1 - z_inv) / dt * (1 - a) / (1 - a * z_inv) / (1j * w)
    ratio = phasor(rates) / phasor(exact)
    assert abs(ratio) == pytest.approx(abs(expected), rel=0.01)
    assert np.angle(ratio) == pytest.approx(np.angle(expected), abs=0.01)
    assert abs(ratio) > 0.99  # at 2 Hz the estimate is nearly the true derivative


def test_identification_reproduces_initial_estimates() -> None:
    """`python -m hydro_env.tools.identify` gives the b1_hat0, b3_hat0 stored in configs/edobc.yaml."""
    out = identify_friction()
    g = EdobcParams.default()
    assert out["v_min"] < 0.02 < out["v_max"]
    assert out["b1_hat0"] == pytest.approx(g.b1_hat0, rel=0.01)
    assert out["b3_hat0"] == pytest.approx(g.b3_hat0, rel=0.01)
    # and the identification is right about the nominal plant
    assert out["b1_hat0"] == pytest.approx(ActuatorParams.default().b1, rel=0.01)


def test_tracking_with_the_optional_spool_model() -> None:
    """The 80 Hz / 0.7 spool model (off by default) does not destabilize the loop."""
    ideal = run_scenario("paper_fig7", impedance=False, sensor_noise=False,
                         plant_overrides={"valve_dynamics": True})
    noisy = run_scenario("paper_fig7", impedance=False, sensor_noise=True, seed=0,
                         plant_overrides={"valve_dynamics": True})
    r_i, r_n = after(ideal, "velocity_rmse_mm_s"), after(noisy, "velocity_rmse_mm_s")
    print(f"paper_fig7 with spool dynamics: ideal {r_i:.3f} mm/s, noisy {r_n:.3f} mm/s")
    assert r_i <= 0.2
    assert r_n <= 1.5


def test_one_step_against_the_paper_laws_by_hand() -> None:
    """One controller step at chosen signals, against Eqs. 27, 37 and 49 worked out here
    term by term (the first step: no alpha3 rate yet; the u_b >= 0 branch of f3)."""
    from hydro_env.params import ActuatorParams
    from hydro_env.reference.edobc import Edobc
    from hydro_env.sensors import Measurement

    p, g, dt = ActuatorParams.default(), EdobcParams.default(), 1e-3
    ctl = Edobc(g, p, 1.5e7, dt, v0=0.018)  # observer 2 mm/s off: its injection term acts
    b1, b3, d, x2p = ctl.b1_hat, ctl.b3_hat, ctl.d_hat, ctl.x2p_hat
    x1, x2, F_L, xs_dot, xs_ddot = 0.1, 0.02, 10.0e3, 0.021, 0.001
    alpha = p.A2 / p.A1
    x2_tilde = x2 - xs_dot                      # velocity error
    s = x2_tilde + g.lam * 0.0                  # Eq. 35, integral still 0
    th = math.tanh(p.eta * x2)
    # Eq. 37: alpha3 = (b1 x2 + F_L - m g + b3 tanh + d + m (xs'' - lam x2~ - c1 s)) / A1
    alpha3 = (b1 * x2 + F_L - p.m * p.g + b3 * th + d
              + p.m * (xs_ddot - g.lam * x2_tilde - g.c1 * s)) / p.A1
    P2 = 4.0e6
    P1 = alpha3 + alpha * P2 - 2.0e4             # x3bar 20 kPa below alpha3: z3 < 0
    u = ctl.step(Measurement(x1=x1, x2=x2, P1=P1, P2=P2, F_L=F_L, F_L_rate=0.0),
                 xs_dot, xs_ddot)
    z3 = (P1 - alpha * P2) - alpha3             # x3bar - alpha3
    h1 = p.beta_e / (p.V01 + p.A1 * x1)         # Eq. 11
    h2 = p.beta_e / (p.V02 - p.A2 * x1)         # Eq. 12
    f1 = h1 * p.A1 + alpha * h2 * p.A2          # Eq. 18
    f2 = h1 + alpha * h2                        # Eq. 19
    u_b = f1 * x2 + f2 * p.Ct * (P1 - P2) + 0.0 - g.c2 * z3 - g.k3 / g.k2 * p.A1 / p.m * s
    assert u_b >= 0.0
    f3 = h1 * math.sqrt(p.Ps - P1) + alpha * h2 * math.sqrt(P2 - p.Pt)  # Eq. 20
    u_hand = u_b / (p.kqx * f3)                  # Eq. 49
    assert 0.0 < u_hand < p.u_max               # unsaturated, so Eq. 49 itself is checked
    assert u == pytest.approx(u_hand, rel=1e-12)
    # Eq. 27: m x2p' = A1 x3bar - b1 x2 - F_L + m g - b3 tanh - d + w1 (x2 - x2p)
    x2p_dot = (p.A1 * (P1 - alpha * P2) - b1 * x2 - F_L + p.m * p.g - b3 * th - d
               + g.w1 * (x2 - x2p)) / p.m
    assert ctl.x2p_hat == pytest.approx(x2p + dt * x2p_dot, rel=1e-12)
    assert abs(g.w1 * (x2 - x2p)) > 1e-3 * abs(p.m * x2p_dot)
    e_a = (x2 - x2p) + s / g.k2                 # the adaptation error (Eqs. 29-32, 41-44)
    d_new = min(max(d - dt * g.k14 / p.m * e_a, g.d_bounds[0]), g.d_bounds[1])
    assert ctl.d_hat == pytest.approx(d_new, rel=1e-12, abs=1e-12)
    assert ctl.integral == pytest.approx(dt * x2_tilde, rel=1e-12)
