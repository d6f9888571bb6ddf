"""Sensor models (docs/model.md): noise levels, offsets, quantization, differentiation, ideal switch."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hydro_env import SensorParams
from hydro_env.episode import make_episode
from hydro_env.params import ActuatorParams
from hydro_env.plant import equilibrium
from hydro_env.sensors import Sensors, butter2_coefs, lowpass_coef

P = ActuatorParams.default()
DT = 1e-3


def run_sensors(params: SensorParams, n: int, seed: int = 0, ramp: float = 0.0):  # noqa: ANN201
    rng = np.random.default_rng(seed)
    offsets = params.pressure_offset * rng.uniform(-1, 1, 3)
    sens = Sensors(params, P.A_L, DT, offsets)
    x = equilibrium(P)
    x[4] = 5e6
    out = []
    for k in range(n):
        x[0] = ramp * k * DT
        out.append(sens.measure(x, rng.standard_normal(4)))
    return out, offsets, x


def test_pressure_noise_and_offset_levels() -> None:
    s = SensorParams.default()
    meas, offsets, x = run_sensors(s, 20000)
    assert np.all(np.abs(offsets) <= 2e5)
    p1 = np.array([m.P1 for m in meas[2000:]])
    # the static error is the offset; the white part is filtered by a 1st-order low-pass
    assert p1.mean() - x[2] == pytest.approx(offsets[0], abs=3e3)
    a = lowpass_coef(s.pressure_cutoff, DT)
    expected_std = s.pressure_noise_std * math.sqrt((1 - a) / (1 + a))
    assert p1.std() == pytest.approx(expected_std, rel=0.05)
    force = np.array([m.F_L for m in meas[2000:]])
    assert force.mean() == pytest.approx(P.A_L * (x[4] + offsets[2]), rel=1e-3)


def test_offsets_are_uniform_within_the_accuracy() -> None:
    offs = np.array([make_episode("paper_fig11", seed=s).offsets for s in range(400)]).ravel()
    assert np.all(np.abs(offs) <= 2e5)
    assert offs.std() == pytest.approx(2e5 / math.sqrt(3), rel=0.06)  # uniform(-2e5, 2e5)


def test_position_is_quantized() -> None:
    meas, _, _ = run_sensors(SensorParams.default(), 500, ramp=0.0137)
    y = np.array([m.x1 for m in meas])
    assert np.allclose(np.round(y / 1e-6) * 1e-6, y, atol=1e-15, rtol=0)


def test_differentiated_velocity_of_a_ramp() -> None:
    ideal = SensorParams.default().replace(noise=False)
    meas, _, _ = run_sensors(ideal, 1000, ramp=0.025)
    v = np.array([m.x2 for m in meas])
    assert v[-1] == pytest.approx(0.025, rel=1e-9)
    noisy, _, _ = run_sensors(SensorParams.default(), 5000, ramp=0.025)
    vn = np.array([m.x2 for m in noisy[1000:]])
    assert vn.mean() == pytest.approx(0.025, rel=1e-3)
    # quantization of a noisy position is white with variance sigma^2 + res^2/12; the
    # velocity noise is that through the difference (1 - z^-1)/dt and the Butterworth
    s = SensorParams.default()
    sigma_e = math.sqrt(s.pos_noise_std**2 + s.pos_resolution**2 / 12)
    b0, b1, b2, a1, a2 = butter2_coefs(s.velocity_cutoff, DT)
    impulse = np.zeros(400)
    impulse[0] = 1.0
    h = np.zeros_like(impulse)
    for k in range(impulse.size):
        h[k] = (b0 * impulse[k] + (b1 * impulse[k - 1] if k >= 1 else 0.0)
                + (b2 * impulse[k - 2] if k >= 2 else 0.0)
                - (a1 * h[k - 1] if k >= 1 else 0.0) - (a2 * h[k - 2] if k >= 2 else 0.0))
    h_diff = np.convolve(h, [1.0, -1.0])[: h.size] / DT
    expected = sigma_e * math.sqrt(np.sum(h_diff**2))
    assert vn.std() == pytest.approx(expected, rel=0.05)


def test_ideal_sensors_are_exact() -> None:
    ideal = SensorParams.default().replace(noise=False)
    meas, _, x = run_sensors(ideal, 100)
    assert meas[-1].P1 == x[2] and meas[-1].P2 == x[3]
    assert meas[-1].F_L == pytest.approx(P.A_L * x[4], rel=1e-15)
    ep = make_episode("paper_fig11", sensor_noise=False)
    assert np.all(ep.noise == 0.0) and np.all(ep.offsets == 0.0)
