"""Baselines: fixed impedance, best_fixed, the paper's qualitative results, rate consistency."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from baselines import FixedImpedance, FuzzyScheduler, bench_fuzzy, load_best_fixed, reproduce
from baselines.best_fixed import grid_search
from hydro_env import HydroImpedanceEnv, run_scenario
from hydro_env.evaluation import episode_metrics_batch
from hydro_env.params import config_dir, read_yaml

STEP_FIGS = ("paper_fig11", "paper_fig12", "paper_fig13", "paper_fig14")


@pytest.fixture(scope="module")
def fuzzy() -> FuzzyScheduler:
    return FuzzyScheduler()


def env_episode(scenario: str, policy, seed: int = 0, **kwargs) -> tuple[dict, np.ndarray]:  # noqa: ANN001
    """Metrics and the adjusted command of one env episode driven by ``policy.predict``."""
    env = HydroImpedanceEnv(scenario=scenario, render_mode="rgb_array", **kwargs)
    obs, _ = env.reset(seed=seed)
    while True:
        a, _ = policy.predict(obs)
        obs, _, term, trunc, info = env.step(a)
        if term or trunc:
            return info["metrics"], env.traces()["velocity_adjusted"]


def test_fixed_impedance() -> None:
    pol = FixedImpedance(550.0, 2.4e6)
    a, _ = pol.predict(np.zeros(13))
    assert a == pytest.approx([0.0, 0.0])
    assert pol.predict(np.zeros((4, 13)))[0].shape == (4, 2)
    assert FixedImpedance(100.0, 4e6).predict(np.zeros(13))[0] == pytest.approx([-1.0, 1.0])
    for bad in ((50.0, 1e6), (500.0, 5e6), (float("nan"), 1e6)):
        with pytest.raises(ValueError, match="outside"):
            FixedImpedance(*bad)
    # through the env, the action reproduces run_scenario's constant schedule exactly
    m_env, _ = env_episode("paper_fig11", FixedImpedance(300.0, 1.5e6), sensor_noise=False)
    m_ref = run_scenario("paper_fig11", schedule=(300.0, 1.5e6), sensor_noise=False).metrics
    assert m_env["force_violation_rms_kN"] == pytest.approx(m_ref["force_violation_rms_kN"],
                                                           rel=1e-6)


def test_best_fixed_is_reproducible() -> None:
    a = grid_search(grid=2, seeds=2, seed0=7, progress=False)
    b = grid_search(grid=2, seeds=2, seed0=7, progress=False)
    assert a == b
    assert a["cost"] == min(p["cost"] for p in a["points"])


def test_stored_best_fixed() -> None:
    data = read_yaml(config_dir() / "best_fixed.yaml")
    assert data["command"].startswith("python -m baselines.best_fixed --grid ")
    assert data["grid"] >= 8 and len(data["points"]) == data["grid"] ** 2
    best = min(data["points"], key=lambda p: p["cost"])
    pol = load_best_fixed()
    assert (pol.m_c, pol.b_c) == (best["m_c"], best["b_c"]) == (data["m_c"], data["b_c"])
    # the stored cost is what the stored seeds give now (determinism of the whole chain)
    metrics = episode_metrics_batch(pol, data["scenario"], data["seeds"])
    assert np.mean([m["cost"] for m in metrics]) == pytest.approx(data["cost"], rel=1e-9)


def test_ficedob_narrows_the_force_band(fuzzy: FuzzyScheduler) -> None:
    """Paper §6: FICEDOB keeps the load force in a narrower range than EDOBC (noise on)."""
    ratios = {}
    for name in STEP_FIGS:
        edobc = run_scenario(name, impedance=False, sensor_noise=True, seed=0).metrics
        fic = run_scenario(name, schedule=fuzzy, sensor_noise=True, seed=0).metrics
        ratios[name] = fic["force_violation_rms_kN"] / edobc["force_violation_rms_kN"]
        print(f"{name}: force_violation_rms_kN EDOBC {edobc['force_violation_rms_kN']:.3f}, "
              f"FICEDOB {fic['force_violation_rms_kN']:.3f}, ratio {ratios[name]:.3f}")
        assert ratios[name] < 1.0
    assert ratios["paper_fig11"] <= 0.6


def test_ficedob_command_is_smooth(fuzzy: FuzzyScheduler) -> None:
    """No jump of the adjusted command above 1 mm/s between ticks, at 1 kHz and at 100 Hz."""
    for name in STEP_FIGS:
        inner = run_scenario(name, schedule=fuzzy, sensor_noise=True, seed=0)
        jump_1k = np.max(np.abs(np.diff(inner.traces["velocity_adjusted"])))
        _, adjusted = env_episode(name, fuzzy)
        jump_100 = np.max(np.abs(np.diff(adjusted)))
        print(f"{name}: largest tick-to-tick change of the adjusted command: "
              f"{1e3 * jump_1k:.3f} mm/s (1 kHz), {1e3 * jump_100:.3f} mm/s (100 Hz)")
        assert jump_1k <= 1e-3 and jump_100 <= 1e-3


@pytest.mark.parametrize("name", STEP_FIGS)
def test_rate_consistency(fuzzy: FuzzyScheduler, name: str) -> None:
    """The fuzzy scheduler at 100 Hz (env policy) and at 1 kHz (in the loop): metrics within 10 %."""
    m100, _ = env_episode(name, fuzzy)
    m1k, _ = env_episode(name, fuzzy, inner_scheduler=fuzzy)
    for key, v100 in m100.items():
        print(f"{name} {key}: 100 Hz {v100:.5g}, 1 kHz {m1k[key]:.5g}")
        assert v100 == pytest.approx(m1k[key], rel=0.10), key


def test_reproduce_command(tmp_path: Path) -> None:
    assert reproduce.main(["--out", str(tmp_path)]) == 0
    for n in (7, 11, 12, 13, 14):
        assert (tmp_path / f"fig{n}.png").stat().st_size > 10_000
    table = (tmp_path / "table6.md").read_text()
    assert "| fig11 | 2 | -0.7 |" in table and "FICEDOB F_L [kN]" in table


def test_bench_fuzzy_prints(capsys: pytest.CaptureFixture[str]) -> None:
    bench_fuzzy.main(["--repeat", "1"])
    out = capsys.readouterr().out
    assert "scikit-fuzzy" in out and "compiled loop" in out
