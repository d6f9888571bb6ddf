"""The trade-off as an input: EnvConfig.preference, the conditioned observation, the cost at
any preference from one run, and the MO-Gymnasium environment."""

from __future__ import annotations

import contextlib
import warnings
from collections.abc import Iterator
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import hydro_env
from hydro_env import EnvConfig, HydroImpedanceEnv, HydroImpedanceVectorEnv
from hydro_env.baselines import FuzzyScheduler
from hydro_env.config import PREFERENCE_DRAW, preference_of, weights_of
from hydro_env.evaluation import episode_metrics_batch
from hydro_env.metrics import METRIC_NAMES, TERM_NAMES, cost_at, metrics_from_sums


@contextlib.contextmanager
def _no_raise() -> Iterator[None]:
    yield


def _rollout(env: gym.Env, seed: int, steps: int = 300) -> tuple[list[float], list[np.ndarray]]:
    obs, _ = env.reset(seed=seed)
    fuzzy, rewards, seen = FuzzyScheduler(), [], [obs]
    for _ in range(steps):
        obs, r, term, trunc, _ = env.step(fuzzy.predict(obs)[0])
        rewards.append(float(r))
        seen.append(obs)
        if term or trunc:
            break
    return rewards, seen


def test_the_preference_sets_the_two_weights_and_half_is_the_default() -> None:
    assert weights_of(0.5) == (1.0, 1.0) and weights_of(0.2) == (1.6, 0.4)
    assert preference_of(*weights_of(0.3)) == pytest.approx(0.3) and preference_of(0, 0) == 0.5
    assert EnvConfig(preference=0.2).weights().w_F == pytest.approx(0.4)
    # the default weighting, written as a preference, is the same environment
    a, _ = _rollout(gym.make("HydroImpedance-v2", preference=0.5), 4)
    b, _ = _rollout(gym.make("HydroImpedance-v2"), 4)
    assert a == b
    # another preference: the same episode (the weights only weigh it), another reward
    c, _ = _rollout(gym.make("HydroImpedance-v2", preference=0.9), 4)
    assert len(c) == len(b) and c != b


@pytest.mark.parametrize("kwargs,match", [
    ({"preference": 1.5}, "preference must be a number in \\[0, 1\\]"),
    ({"preference": "sometimes"}, "'random'"),
    ({"preference": True}, "preference must be a number"),
    ({"preference": 0.3, "w_F": 2.0}, "give one or the other"),
])
def test_a_bad_preference_is_refused_naming_it(kwargs: dict, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        gym.make("HydroImpedance-v2", **kwargs)


def test_the_conditioned_observation_shows_the_episodes_preference() -> None:
    env = gym.make("HydroImpedance-v2", observation="instant+preference", preference="random")
    assert env.observation_space.shape == (14,)
    check_env(env.unwrapped)
    drawn = [env.reset(seed=s)[0][-1] for s in range(200)]
    assert PREFERENCE_DRAW[0] <= min(drawn) and max(drawn) <= PREFERENCE_DRAW[1]
    assert np.std(drawn) > 0.2  # uniform over [0.05, 0.95]: std 0.26
    assert env.reset(seed=0)[0][-1] == env.reset(seed=0)[0][-1]  # from np_random
    obs, _ = env.reset(seed=0, options={"preference": 0.8})
    assert obs[-1] == pytest.approx(0.8)
    # the episode's weights are the observed preference's: its reward is that env's
    fixed = gym.make("HydroImpedance-v2", observation="instant+preference", preference=0.8)
    assert fixed.reset(seed=0)[0][-1] == pytest.approx(0.8)
    for _ in range(20):
        a = np.array([0.3, -0.2], np.float32)
        o1, r1, *_ = env.step(a)
        o2, r2, *_ = fixed.step(a)
        assert r1 == r2 and np.array_equal(o1, o2)
    # without a preference the entry is the default weighting's, 0.5
    assert gym.make("HydroImpedance-v2", observation="history+preference").reset(
        seed=0)[0][-1] == 0.5
    with pytest.raises(ValueError, match="the only option is 'preference'"):
        env.reset(options={"weights": 1})
    with pytest.raises(ValueError, match="in \\[0, 1\\]"):
        env.reset(options={"preference": 2.0})


def test_the_vector_env_takes_one_preference_per_environment() -> None:
    venv = HydroImpedanceVectorEnv(3, observation="instant+preference", preference="random")
    obs, _ = venv.reset(seed=0, options={"preference": [0.1, 0.5, 0.9]})
    np.testing.assert_allclose(obs[:, -1], [0.1, 0.5, 0.9], rtol=1e-6)
    obs, _ = venv.reset(seed=0, options={"preference": 0.25})
    np.testing.assert_allclose(obs[:, -1], 0.25, rtol=1e-6)
    with pytest.raises(ValueError, match="one per environment"):
        venv.reset(seed=0, options={"preference": [0.1, 0.5]})


def test_one_run_gives_the_cost_at_every_preference() -> None:
    """The weights do not change the episode: cost_at over one run's unweighted terms is
    the total cost of a run at another preference."""
    seeds = list(range(1000, 1012))
    base = episode_metrics_batch(FuzzyScheduler(), "train", seeds)
    assert set(TERM_NAMES) <= set(METRIC_NAMES)
    for preference in (0.0, 0.1, 0.5, 0.9, 1.0):
        at = episode_metrics_batch(FuzzyScheduler(), "train", seeds, preference=preference)
        for b, m in zip(base, at, strict=True):
            assert cost_at(b, preference) == pytest.approx(m["total_cost"], rel=1e-12)
            assert b["velocity_rmse_mm_s"] == m["velocity_rmse_mm_s"]
    # the termination penalty is outside the preference: the same at every one
    sums = {"n": 10.0, "ev2": 0.0, "eadj2": 0.0, "viol2": 0.0, "viol_max": 0.0, "n_out": 0.0,
            "u2": 0.0, "steps": 4.0, "constraint": 2.0, "velocity_term": 6.0,
            "action_term": 1.0, "penalty": 100.0}
    m = metrics_from_sums(sums, 0.0)
    assert m["penalty_term"] == 25.0 and m["force_term"] == 0.5 and m["velocity_term"] == 1.5
    assert cost_at(m, 0.25) == pytest.approx(1.5 * 1.5 + 0.5 * 0.5 + 25.0)  # v2: w_a = 0
    assert cost_at(m, 0.25, w_a=0.01) == pytest.approx(1.5 * 1.5 + 0.5 * 0.5 + 0.01 * 0.25 + 25.0)


def test_the_mo_env_passes_the_checker_and_linear_reward_gives_the_scalar_reward() -> None:
    mo = pytest.importorskip("mo_gymnasium", reason="the mo extra: pip install -e '.[mo]'")
    from mo_gymnasium.wrappers import LinearReward

    env = mo.make(hydro_env.MO_ENV_ID)
    assert env.unwrapped.reward_dim == 2 and env.unwrapped.reward_space.shape == (2,)
    with warnings.catch_warnings(record=True) as seen:
        warnings.simplefilter("always")
        check_env(env.unwrapped)
    # the one warning: Gymnasium's checker expects a scalar reward, MO-Gymnasium a vector
    assert all("must be a float" in str(w.message) for w in seen), [str(w.message) for w in seen]
    for w_v, w_F in ((1.0, 1.0), (1.6, 0.4), (0.2, 1.8)):
        lin = LinearReward(mo.make(hydro_env.MO_ENV_ID, scenario="paper_fig11"),
                           weight=np.array([w_v, w_F]))
        ref = gym.make("HydroImpedance-v2", scenario="paper_fig11", w_v=w_v, w_F=w_F)
        lin.reset(seed=0)
        ref.reset(seed=0)
        rng = np.random.default_rng(0)
        for _ in range(200):
            a = rng.uniform(-1, 1, 2).astype(np.float32)
            _, r, *_, info = lin.step(a)
            _, r_ref, *_ = ref.step(a)
            space = lin.unwrapped.reward_space
            assert space.contains(info["vector_reward"])
            assert r + info["reward_outside"] == pytest.approx(r_ref, rel=1e-6, abs=1e-6)
    with pytest.raises(TypeError, match="takes no \\['w_F'\\]"):
        gym.make(hydro_env.MO_ENV_ID, w_F=2.0)


def test_the_mo_env_is_the_scalar_env_in_everything_but_the_reward() -> None:
    from hydro_env.mo_env import HydroImpedanceMOEnv

    mo_env, env = HydroImpedanceMOEnv(scenario="paper_fig12"), HydroImpedanceEnv(scenario="paper_fig12")
    o1, _ = mo_env.reset(seed=5)
    o2, _ = env.reset(seed=5)
    np.testing.assert_array_equal(o1, o2)
    for _ in range(50):
        o1, r, *_, i1 = mo_env.step(np.zeros(2, np.float32))
        o2, s, *_, i2 = env.step(np.zeros(2, np.float32))
        np.testing.assert_array_equal(o1, o2)
        assert r.shape == (2,) and r.dtype == np.float32
        assert float(r.sum()) == pytest.approx(s - i2["reward_action"], rel=1e-6, abs=1e-6)


def _stored(name: str) -> dict:
    from hydro_env.yaml_files import config_dir, read_yaml

    return read_yaml(config_dir() / f"preferences_{name}.yaml")


@pytest.mark.parametrize("preference", [0.1, 0.9, pytest.param(0.25, marks=pytest.mark.slow),
                                 pytest.param(0.5, marks=pytest.mark.slow),
                                 pytest.param(0.75, marks=pytest.mark.slow)])
def test_the_stored_best_fixed_per_preference_reproduces_on_its_draws(preference: float) -> None:
    """A preference's stored constant, run at that preference on the 200 tuning draws,
    costs what the table says; at 0.5 it is configs/best_fixed.yaml's constant."""
    from hydro_env.baselines import FixedImpedance
    from hydro_env.benchmark.protocol import PREFERENCES, TUNING_SEEDS
    from hydro_env.yaml_files import config_dir, read_yaml

    table = _stored("tuning")
    assert table["preferences"] == list(PREFERENCES)
    for row in [r for r in table["best_fixed"] if r["preference"] == preference]:
        ms = episode_metrics_batch(FixedImpedance(row["m_c"], row["b_c"]), "train",
                                   list(TUNING_SEEDS), preference=row["preference"])
        assert np.mean([m["total_cost"] for m in ms]) == pytest.approx(row["total_cost"], rel=1e-9)
        assert np.mean([m["force_violation_rms_kN"] for m in ms]) == pytest.approx(
            row["force_violation_rms_kN"], rel=1e-9)
    half = next(r for r in table["best_fixed"] if r["preference"] == 0.5)
    bf = read_yaml(config_dir() / "best_fixed.yaml")
    assert (half["m_c"], half["b_c"]) == (bf["m_c"], bf["b_c"])
    # the same episodes' cost: a sum of the weighted terms against the mean of the totals
    assert half["total_cost"] == pytest.approx(bf["total_cost"], rel=1e-12)


def test_the_preference_table_plays_each_preferences_constant() -> None:
    from hydro_env.baselines import FixedImpedance
    from hydro_env.baselines.preferences import load_preference_table

    table = load_preference_table()
    rows = _stored("tuning")["best_fixed"]
    obs = np.zeros((len(rows), 14), np.float32)
    obs[:, -1] = [r["preference"] + 0.01 for r in rows]  # the nearest is the row's own
    actions, _ = table.predict(obs)
    for a, r in zip(actions, rows, strict=True):
        np.testing.assert_array_equal(a, FixedImpedance(r["m_c"], r["b_c"]).action)


@pytest.mark.slow
def test_the_per_preference_tables_are_reproduced_by_their_command(tmp_path) -> None:  # noqa: ANN001
    """The full grid over the tuning draws (about 5 min on 2 cores): the same table."""
    from hydro_env.tools.preference_tables import main

    assert main(["--suite", "tuning", "--out", str(tmp_path / "t.yaml")]) == 0
    from hydro_env.yaml_files import read_yaml

    assert read_yaml(tmp_path / "t.yaml")["best_fixed"] == _stored("tuning")["best_fixed"]


@pytest.mark.parametrize("preference", [0.9, pytest.param(0.1, marks=pytest.mark.slow),
                                 pytest.param(0.25, marks=pytest.mark.slow),
                                 pytest.param(0.5, marks=pytest.mark.slow),
                                 pytest.param(0.75, marks=pytest.mark.slow)])
def test_the_stored_test_table_replays_episode_by_episode(preference: float) -> None:
    """configs/preferences_test.yaml at one preference: each episode's best_fixed cost and
    its oracle_const constant's cost come back when run at that preference (the figures
    and 100 train draws; all 520 episodes in the slow run's other preferences)."""
    from hydro_env.action import ActionMap
    from hydro_env.baselines import FixedImpedance
    from hydro_env.baselines.grid import TablePolicy
    from hydro_env.benchmark.protocol import OPEN_RATIO, scenario_label, suite

    table = _stored("test")
    row = next(r for r in table["per_preference"] if r["preference"] == preference)
    tuned = next(r for r in _stored("tuning")["best_fixed"] if r["preference"] == preference)
    ref = {(r["scenario"], int(r["seed"])): r for r in row["episodes"]}
    amap = ActionMap.named("wide")
    for scenario, seeds in suite("test"):
        seeds = seeds[:100] if preference == 0.9 else seeds
        mine = [ref[(scenario_label(scenario), s)] for s in seeds]
        fixed = episode_metrics_batch(FixedImpedance(tuned["m_c"], tuned["b_c"]), scenario,
                                      seeds, preference=preference)
        oracle = episode_metrics_batch(TablePolicy(np.array(
            [amap.to_action(r["m_c"], r["b_c"]) for r in mine])), scenario, seeds, preference=preference)
        for r, f, o in zip(mine, fixed, oracle, strict=True):
            assert f["total_cost"] == pytest.approx(r["best_fixed_cost"], rel=1e-9)
            assert o["total_cost"] == pytest.approx(r["total_cost"], rel=1e-9)
            assert r["total_cost"] <= r["best_fixed_cost"]  # the best in hindsight
    assert row["open"] == (row["oracle_const"] <= OPEN_RATIO * row["best_fixed"])


def test_evaluate_prints_each_preference_beside_its_baselines(
        capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch) -> None:
    """A preference's own best_fixed constant, evaluated at every preference: 1.000x of
    best_fixed at its own (the table's numbers come back), and no gap column where the
    preference is not open. On the suite's paper figures, to keep it short: each
    episode is looked up in the table by its scenario and seed."""
    import hydro_env.tools.preference_tables as tool
    from hydro_env.tools.preference_tables import main

    full = tool.suite
    monkeypatch.setattr(tool, "suite", lambda name: [e for e in full(name) if e[0] != "train"])
    stored = tool.read_yaml

    def closed_at_01(path: object) -> dict:  # every preference is open on v2: close one
        data = stored(path)
        for row in data["per_preference"]:
            row["open"] = row["open"] and row["preference"] != 0.1
        return data

    monkeypatch.setattr(tool, "read_yaml", closed_at_01)

    tuned = next(r for r in _stored("tuning")["best_fixed"] if r["preference"] == 0.9)
    policy = f"fixed:{tuned['m_c']!r},{tuned['b_c']!r}"
    assert main(["--evaluate", policy, "--suite", "test"]) == 0
    rows = {float(line.split("|")[1]): [c.strip() for c in line.split("|")[1:-1]]
            for line in capsys.readouterr().out.splitlines()
            if line.startswith("| 0.") or line.startswith("| 1 ")}
    assert sorted(rows) == [0.1, 0.25, 0.5, 0.75, 0.9]
    assert rows[0.9][4] == "1.000x" and rows[0.9][5] == "0 %"
    assert rows[0.1][-1] == "no" and rows[0.1][5] == "-"
    assert rows[0.9][-1] == "yes"


@pytest.mark.parametrize("argv,match", [
    (["--evaluate", "fuzzy", "--suite", "tuning"], "needs a reporting suite"),
    (["--evaluate", "nothing_like_it", "--suite", "test"], "unknown policy"),
])
def test_evaluate_refuses_bad_input_in_one_line(argv: list[str], match: str,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    from hydro_env.tools.preference_tables import main

    with pytest.raises(SystemExit) if argv[-1] == "tuning" else _no_raise():
        assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert match in err and "\n" not in err


@pytest.mark.parametrize("preference", [0.1, 0.9, pytest.param(0.25, marks=pytest.mark.slow),
                                 pytest.param(0.75, marks=pytest.mark.slow)])
def test_the_stored_switching_rule_of_each_preference_reproduces_its_cost(preference: float) -> None:
    """configs/switching_preference_<lambda>.yaml: the rule, run at that preference on the
    tuning draws it was tuned on, costs what the file says, and no more than that
    preference's best_fixed."""
    from hydro_env.baselines import load_switching
    from hydro_env.benchmark.protocol import TUNING_SEEDS
    from hydro_env.yaml_files import config_dir, read_yaml

    path = config_dir() / f"switching_preference_{preference:g}.yaml"
    data = read_yaml(path)
    assert data["preference"] == preference and data["seeds"] == "1000..1199"
    ms = episode_metrics_batch(load_switching(path), "train", list(TUNING_SEEDS), preference=preference)
    assert np.mean([m["total_cost"] for m in ms]) == pytest.approx(data["total_cost"], rel=1e-9)
    bf = next(r for r in _stored("tuning")["best_fixed"] if r["preference"] == preference)
    assert data["total_cost"] <= bf["total_cost"] + 1e-12


def test_the_documented_headroom_is_the_stored_tables() -> None:
    """docs/benchmark.md's headroom table: each preference's oracle_const, best_fixed and
    their ratio on test and shift, as configs/preferences_<suite>.yaml store them."""
    from hydro_env.yaml_files import config_dir, read_yaml

    doc = (Path(__file__).resolve().parents[1] / "docs" / "benchmark.md").read_text()
    start = doc.index("<!-- headroom-v2")
    rows = [line for line in doc[start:].splitlines()[2:9] if line.startswith("| 0")]
    stored = {s: read_yaml(config_dir() / f"preferences_{s}.yaml")["per_preference"]
              for s in ("test", "shift")}
    assert len(rows) == len(stored["test"]) == 5
    for line, a, b in zip(rows, stored["test"], stored["shift"], strict=True):
        cells = [c.strip() for c in line.strip("|").split("|")]
        want = [f"{a['preference']:g}", *(f"{a[k]:.3f}" for k in ("oracle_const", "best_fixed", "ratio")),
                *(f"{b[k]:.3f}" for k in ("oracle_const", "best_fixed", "ratio"))]
        assert cells == want
        assert a["open"] and b["open"]  # every preference is open on v2


def test_the_mo_reference_point_follows_the_discount() -> None:
    """-100/(1 - gamma) per objective: the discounted return of steps all at 100 (10
    references RMS); a discount outside [0, 1) is refused."""
    from hydro_env.mo_env import REFERENCE_TERM, reference_point

    assert reference_point(0.99) == pytest.approx((-10000.0, -10000.0), rel=1e-12)
    gamma = 0.9
    assert reference_point(gamma)[0] == pytest.approx(-sum(REFERENCE_TERM * gamma ** t for t in range(2000)))
    for bad in (1.0, -0.1, float("nan"), True, "0.99"):
        with pytest.raises(ValueError, match="gamma must be a discount"):
            reference_point(bad)  # type: ignore[arg-type]


def test_the_mo_env_vector_reward_takes_no_preference() -> None:
    """reset(options={"preference": 0.9}) weighted the vector reward (the velocity return went
    from -37.1 to -7.4); the options are refused, so the vector reward of an episode is its
    unweighted terms whatever else the options say, and only LinearReward weights it."""
    from hydro_env.mo_env import HydroImpedanceMOEnv

    env = HydroImpedanceMOEnv(scenario="paper_fig12")
    for value in (0.9, 0.0, [0.5]):
        with pytest.raises(ValueError, match="takes no preference"):
            env.reset(seed=0, options={"preference": value})
    returns = []
    for options in (None, {}):
        env.reset(seed=0, options=options)
        total = np.zeros(2)
        for _ in range(50):
            _, r, *_ = env.step(np.zeros(2, np.float32))
            total += r
        returns.append(total)
    assert np.array_equal(returns[0], returns[1])


@pytest.mark.parametrize("vector", [False, True])
def test_a_reset_preference_does_not_override_explicit_weights(vector: bool) -> None:
    """An env made with its own w_v and w_F, reset with options["preference"]: refused, as
    EnvConfig refuses preference with weights, instead of silently weighting 1 and 1. With
    the default weights (or preference="random") the option still sets them."""
    env: gym.Env | HydroImpedanceVectorEnv = (
        HydroImpedanceVectorEnv(num_envs=2, scenario="paper_fig11", w_v=3.0, w_F=0.1) if vector
        else HydroImpedanceEnv(scenario="paper_fig11", w_v=3.0, w_F=0.1))
    with pytest.raises(ValueError, match="w_v=3.0, w_F=0.1; give one or the other"):
        env.reset(seed=0, options={"preference": 0.5})
    plain = HydroImpedanceEnv(scenario="paper_fig11")
    plain.reset(seed=0, options={"preference": 0.25})
    _, reward, *_ = plain.step(np.zeros(2, np.float32))
    assert np.isfinite(reward)
