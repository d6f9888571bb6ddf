"""Reference sensor and signal-conditioning model (docs/model.md "Parameters"), sampled at 1 kHz.

- Position: white noise, then quantization to the resolution.
- Velocity: backward difference of the measured position, then a 2nd-order
  Butterworth low-pass (the paper differentiates the position signal).
- Pressures P1, P2, PL: a per-episode constant offset (uniform within ±offset)
  plus white noise; P1, P2 then pass a 1st-order low-pass.
- Load force: A_L*(measured PL - Pt), 1st-order low-pass; its rate is the filtered
  backward difference of that force (the fuzzy input |dF_c/dt|).

Random numbers are passed in (``noise`` per tick, ``offsets`` per episode), so
that the reference and the compiled kernel consume the very same draws.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .formulas import load_force
from .params import SensorParams

#: Standard-normal draws used per control tick: position, P1, P2, PL.
N_NOISE = 4
#: Per-episode pressure offsets: P1, P2, PL (uniform within ±pressure_offset).
N_OFFSETS = 3


def lowpass_coef(cutoff_hz: float, dt: float) -> float:
    """Pole of the exact (ZOH) discretization of a 1st-order low-pass: y += (1 - a)*(x - y)."""
    return math.exp(-2.0 * math.pi * cutoff_hz * dt)


def butter2_coefs(cutoff_hz: float, dt: float) -> tuple[float, float, float, float, float]:
    """2nd-order Butterworth low-pass by the pre-warped bilinear transform: (b0, b1, b2, a1, a2)."""
    k = math.tan(math.pi * cutoff_hz * dt)
    norm = 1.0 / (1.0 + math.sqrt(2.0) * k + k * k)
    b0 = k * k * norm
    return b0, 2.0 * b0, b0, 2.0 * (k * k - 1.0) * norm, (1.0 - math.sqrt(2.0) * k + k * k) * norm


def butter2_settled(coefs: tuple[float, float, float, float, float], value: float
                    ) -> tuple[float, float]:
    """States (z1, z2) of the direct-form-II-transposed filter settled at a constant ``value``.

    With input and output both ``value``: z2 = (b2 - a2)*value, z1 = (b1 - a1)*value + z2.
    """
    _, b1, b2, a1, a2 = coefs
    z2 = (b2 - a2) * value
    return (b1 - a1) * value + z2, z2


@dataclass
class Measurement:
    """Conditioned signals handed to the controller and the scheduler."""

    x1: float  # m, measured position
    x2: float  # m/s, filtered differentiated position
    P1: float  # Pa, filtered
    P2: float  # Pa, filtered
    F_L: float  # N, filtered load force
    F_L_rate: float  # N/s, filtered derivative of the load force


class Sensors:
    """Stateful sensor chain (reference implementation)."""

    def __init__(self, params: SensorParams, A_L: float, dt: float, offsets: np.ndarray,
                 v0: float = 0.0, Pt: float = 0.0) -> None:
        """``offsets``: the per-episode offsets of the P1, P2, PL sensors, Pa (used with noise).

        ``A_L``, ``Pt``: the load force is A_L*(PL - Pt), the load piston's other side at
        tank pressure (``hydro_env.plant.load_force``).

        ``v0``: the velocity of a steady start, m/s. The velocity filter starts settled
        at it (its DC gain is 1), and the first backward difference assumes that the
        piston moved ``v0*dt`` in the tick before the first sample.
        """
        self.p = params
        self.A_L = A_L
        self.Pt = float(Pt)
        self.dt = dt
        self.offsets = np.asarray(offsets, dtype=float)
        self.butter = butter2_coefs(params.velocity_cutoff, dt)
        self.a_p = lowpass_coef(params.pressure_cutoff, dt)
        self.a_f = lowpass_coef(params.force_cutoff, dt)
        self.a_r = lowpass_coef(params.force_rate_cutoff, dt)
        self.started = False
        self.v0 = float(v0)
        self.y_prev = 0.0
        self.z1, self.z2 = butter2_settled(self.butter, self.v0)
        self.P1 = 0.0
        self.P2 = 0.0
        self.F = 0.0
        self.F_prev = 0.0
        self.F_rate = 0.0

    def measure(self, x: np.ndarray, noise: np.ndarray) -> Measurement:
        """Sample the true state ``x`` with this tick's standard-normal ``noise`` (length 4)."""
        p = self.p
        if p.noise:
            y = x[0] + p.pos_noise_std * noise[0]
            if p.pos_resolution > 0.0:
                y = p.pos_resolution * round(y / p.pos_resolution)
            P1 = x[2] + self.offsets[0] + p.pressure_noise_std * noise[1]
            P2 = x[3] + self.offsets[1] + p.pressure_noise_std * noise[2]
            PL = x[4] + self.offsets[2] + p.pressure_noise_std * noise[3]
        else:
            y, P1, P2, PL = x[0], x[2], x[3], x[4]
        F = load_force(self.A_L, PL, self.Pt)
        if not self.started:  # start every filter at rest on its first sample
            self.started = True
            self.y_prev, self.P1, self.P2, self.F, self.F_prev = y - self.v0 * self.dt, P1, P2, F, F
        # velocity: backward difference, then Butterworth (direct form II transposed)
        raw = (y - self.y_prev) / self.dt
        self.y_prev = y
        b0, b1, b2, a1, a2 = self.butter
        v = b0 * raw + self.z1
        self.z1 = b1 * raw - a1 * v + self.z2
        self.z2 = b2 * raw - a2 * v
        # pressures and force: 1st-order low-pass
        self.P1 += (1.0 - self.a_p) * (P1 - self.P1)
        self.P2 += (1.0 - self.a_p) * (P2 - self.P2)
        self.F += (1.0 - self.a_f) * (F - self.F)
        rate = (self.F - self.F_prev) / self.dt
        self.F_prev = self.F
        self.F_rate += (1.0 - self.a_r) * (rate - self.F_rate)
        return Measurement(y, v, self.P1, self.P2, self.F, self.F_rate)
