"""Reference closed loop: plain Python, one readable tick at a time.

This is the specification the compiled kernel is tested against
(``tests/test_kernel.py``). Per control tick, in order:

1. the sensors sample the true plant state (:class:`hydro_env.sensors.Sensors`);
2. the impedance rule bends the velocity command (:mod:`hydro_env.impedance`);
3. EDOBC computes the valve command (:class:`hydro_env.reference.edobc.Edobc`);
4. the tick is recorded (true plant values at its start);
5. the plant advances by ``ep.n_substeps`` RK4 steps with the inputs held
   (:func:`hydro_env.plant.rk4_step`).
"""

from __future__ import annotations

import math

import numpy as np

from .._fuzzy import SCRATCH_LEN
from .._fuzzy import decide as fuzzy_decide
from .._layout import FLAG_NONPHYSICAL, FLAG_OK, FLAG_STOP, N_TR, TR
from ..episode import (
    Episode,
    Schedule,
    check_schedule_value,
    constant_schedule,
    pack_in_loop_table,
    signals_of,
)
from ..impedance import nominal_load_force, soft_deadband, zoh_step
from ..plant import load_force, relief_force, rk4_step
from ..sensors import Sensors
from .edobc import Edobc


def run_reference(ep: Episode, schedule: Schedule, impedance: bool = True,
                  n_ticks: int | None = None, controller_out: list | None = None
                  ) -> tuple[np.ndarray, int]:
    """Run ``ep`` (or its first ``n_ticks``) with the reference code; return (trace, flag).

    ``controller_out``: a list that receives the :class:`Edobc` object, whose estimator
    states the tests compare with the kernel's controller block.
    """
    n = ep.n_ticks if n_ticks is None else n_ticks
    dt = ep.sim.dt_control
    h = dt / ep.n_substeps
    sc = ep.scenario
    x = ep.x0.copy()
    sensors = Sensors(ep.sensors, ep.model.A_L, dt, ep.offsets, v0=ep.v0, Pt=ep.model.Pt)
    controller = Edobc(ep.gains, ep.model, ep.b2_nominal, dt, v0=ep.v0)
    if controller_out is not None:
        controller_out.append(controller)
    ebar = 0.0
    trace = np.zeros((n, N_TR))
    flag = FLAG_OK
    prev = np.zeros(N_TR)
    fz = pack_in_loop_table(schedule)
    scratch = np.zeros(SCRATCH_LEN)
    for k in range(n):
        t = k * dt
        if fz is not None:
            m_c, b_c = 1.0, 1.0  # decided below, from this tick's measurements
        elif callable(schedule):
            m_c, b_c = check_schedule_value(*schedule(t, signals_of(prev)))
        else:
            m_c, b_c = constant_schedule(schedule)
        y = sensors.measure(x, ep.noise[k])
        v_cmd, a_cmd, _ = sc.velocity.evaluate(t)
        u_load = sc.load.evaluate(t)[0]
        d = sc.disturbance.profile().evaluate(t)[0]
        F_Ld = nominal_load_force(v_cmd, ep.b2_nominal, relief_force(ep.model))
        ebar_dot = 0.0
        if fz is not None:
            m_c, b_c = fuzzy_decide(fz, v_cmd, y.F_L - F_Ld, y.F_L_rate, scratch)
        if impedance:
            e_F = soft_deadband(y.F_L - F_Ld, ep.impedance.delta_frac * F_Ld)
            ebar_new = zoh_step(ebar, e_F, m_c, b_c, dt)
            ebar_dot = (ebar_new - ebar) / dt
            ebar = ebar_new
        v_adj = v_cmd - ebar
        u = controller.step(y, v_adj, a_cmd - ebar_dot)

        row = trace[k]
        row[TR.t] = t
        row[TR.velocity_command] = v_cmd
        row[TR.velocity_adjusted] = v_adj
        row[TR.velocity] = x[1]
        row[TR.load_force] = load_force(x[4], ep.plant)
        row[TR.load_force_nominal] = F_Ld
        row[TR.valve] = u
        row[TR.position] = x[0]
        row[TR.p1] = x[2]
        row[TR.p2] = x[3]
        row[TR.p_load] = x[4]
        row[TR.load_force_measured] = y.F_L
        row[TR.load_force_rate_measured] = y.F_L_rate
        row[TR.velocity_measured] = y.x2
        row[TR.velocity_adjustment] = ebar
        row[TR.load_command] = u_load
        row[TR.acceleration_command] = a_cmd
        prev = row
        for _ in range(ep.n_substeps):
            x, stop = rk4_step(x, u, u_load, d, h, ep.plant)
            if stop:
                flag = FLAG_STOP
        if not all(math.isfinite(v) for v in x):
            return trace[: k + 1], FLAG_NONPHYSICAL
    return trace, flag
