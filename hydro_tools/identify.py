"""Identification of the EDOBC initial estimates around 0.02 m/s (paper §6).

The paper's initial estimates "were defined based on parameter identification
when x_dot = 0.02 m/s". We reproduce that as a quasi-static friction test on the
nominal plant: the drive valve ramps slowly so that the velocity sweeps
0.01 ... 0.03 m/s against the nominal load valve, and a least-squares fit of the
measured force balance

    A1*P1 - A2*P2 + m*g - F_L - m*x2_dot = b1*x2 + b3*tanh(eta*x2)

gives b1_hat0 and b3_hat0 (ideal sensors; d_hat0 = 0). b2_hat0 is the nominal
load b2(u_l,nominal) (paper §4). The result is stored in ``configs/edobc.yaml``;
``tests/test_edobc.py`` checks that this command reproduces it.

Run ``python -m hydro_env.tools.identify``.
"""

from __future__ import annotations

import numpy as np

from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.outdir import OneLineParser
from hydro_env.params import ActuatorParams
from hydro_env.sim import simulate_open_loop


def identify_friction(params: ActuatorParams | None = None, u_load: float = -1.0,
                      v_low: float = 0.01, v_high: float = 0.03,
                      duration: float = 20.0) -> dict[str, float]:
    """Quasi-static friction identification; returns ``b1_hat0``, ``b3_hat0`` and the fit RMS."""
    p = params or ActuatorParams.default()
    # valve commands that give v_low and v_high at steady state (orifice balance)
    from hydro_env.plant import steady_velocity

    def u_for(v: float) -> float:
        lo, hi = 1e-3, p.u_max
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            if steady_velocity(mid, u_load, p) < v:
                lo = mid
            else:
                hi = mid
        return 0.5 * (lo + hi)

    dt = 1e-3
    n = int(round(duration / dt))
    u0, u1 = u_for(v_low), u_for(v_high)
    settle = int(round(2.0 / dt))
    u = np.concatenate([np.full(settle, u0), np.linspace(u0, u1, n)])
    res = simulate_open_loop(u, u_load, dt=dt, params=p)
    v = res["v"][settle:-1]
    acc = np.gradient(res["v"], dt)[settle:-1]
    F_f = (p.A1 * res["p1"][settle:-1] - p.A2 * res["p2"][settle:-1] + p.m * p.g
           - res["force"][settle:-1] - p.m * acc)
    A = np.column_stack([v, np.tanh(p.eta * v)])
    coef, *_ = np.linalg.lstsq(A, F_f, rcond=None)
    fit_rms = float(np.sqrt(np.mean((A @ coef - F_f) ** 2)))
    return {"b1_hat0": float(coef[0]), "b3_hat0": float(coef[1]), "fit_rms_N": fit_rms,
            "v_min": float(v.min()), "v_max": float(v.max())}


def main() -> None:
    """Print the identified initial estimates."""
    parser = OneLineParser(prog="python -m hydro_env.tools.identify", description=__doc__.splitlines()[0])
    parser.add_argument("--u-load", type=float, default=-1.0, help="load-valve command, V")
    args = parser.parse_args()
    out = identify_friction(u_load=args.u_load)
    for key, value in out.items():
        print(f"{key}: {value:.6g}")


if __name__ == "__main__":
    run_command(main, "identify")
