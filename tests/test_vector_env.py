"""Native vector env and SB3 VecEnv on the batched core: equivalence, autoreset, pickling."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.vector import AutoresetMode
from stable_baselines3.common.vec_env import SubprocVecEnv

import hydro_env
from hydro_env import HydroImpedanceEnv, HydroImpedanceVectorEnv, make_sb3_vec_env

N = 4


def actions(steps: int, n: int = N, seed: int = 0) -> np.ndarray:
    return np.random.default_rng(seed).uniform(-1.2, 1.2, (steps, n, 2)).astype(np.float32)


def single_env_runs(seed: int, acts: np.ndarray, next_step_reset: bool, **kwargs: object) -> list:
    """Per env: (obs, reward, terminated, truncated) per step, with the given autoreset style."""
    runs = []
    for i in range(acts.shape[1]):
        env = gym.make("HydroImpedance-v2", **kwargs)
        obs, _ = env.reset(seed=seed + i)
        rows = [(obs, 0.0, False, False)]
        pending = False
        for a in acts[:, i]:
            if pending and next_step_reset:
                obs, _ = env.reset()
                rows.append((obs, 0.0, False, False))
                pending = False
                continue
            obs, r, term, trunc, _ = env.step(a)
            if (term or trunc) and not next_step_reset:
                obs, _ = env.reset()
            rows.append((obs, r, term, trunc))
            pending = term or trunc
        runs.append(rows)
    return runs


def test_make_vec_uses_the_native_vector_env() -> None:
    venv = gym.make_vec("HydroImpedance-v2", num_envs=N, vectorization_mode="vector_entry_point")
    assert isinstance(venv.unwrapped, HydroImpedanceVectorEnv)
    assert venv.metadata["autoreset_mode"] is AutoresetMode.NEXT_STEP
    assert venv.observation_space.shape == (N, 13) and venv.action_space.shape == (N, 2)


@pytest.mark.parametrize("kwargs", [{}, {"scenario": "paper_fig7", "agent_dt": 0.02}])
def test_vector_env_equals_single_envs(kwargs: dict) -> None:
    """N envs seeded s give what N single envs seeded s + i give, across autoresets."""
    acts = actions(1200)  # the train episodes end at step 1000: includes an autoreset
    venv = gym.make_vec("HydroImpedance-v2", num_envs=N, vectorization_mode="vector_entry_point",
                        **kwargs)
    obs, _ = venv.reset(seed=21)
    vec = [(obs, np.zeros(N), np.zeros(N, bool), np.zeros(N, bool))]
    ended = 0
    for a in acts:
        obs, r, term, trunc, info = venv.step(a)
        vec.append((obs, r, term, trunc))
        ended += int(np.sum(term | trunc))
        if np.any(term | trunc):
            assert np.all(info["_metrics"] == (term | trunc))
    assert ended >= N or kwargs  # the default scenario's episodes ended inside the window
    single = single_env_runs(21, acts, next_step_reset=True, **kwargs)
    for i in range(N):
        for k, (o, r, te, tr) in enumerate(single[i]):
            assert np.array_equal(vec[k][0][i], o), (i, k)
            assert vec[k][1][i] == r and vec[k][2][i] == te and vec[k][3][i] == tr, (i, k)


def test_same_step_autoreset_equals_gymnasiums_sync_vector_env() -> None:
    """SAME_STEP: bit for bit what SyncVectorEnv(autoreset_mode=SAME_STEP) of single envs gives."""
    acts = actions(1100)  # the train episodes end at step 1000
    native = gym.make_vec("HydroImpedance-v2", num_envs=N, vectorization_mode="vector_entry_point",
                          autoreset_mode=AutoresetMode.SAME_STEP)
    assert native.metadata["autoreset_mode"] is AutoresetMode.SAME_STEP
    assert native.unwrapped.autoreset_mode is AutoresetMode.SAME_STEP
    sync = gym.make_vec("HydroImpedance-v2", num_envs=N, vectorization_mode="sync",
                        vector_kwargs={"autoreset_mode": AutoresetMode.SAME_STEP})
    o1, _ = native.reset(seed=3)
    o2, _ = sync.reset(seed=3)
    assert np.array_equal(o1, o2)
    ended = 0
    for a in acts:
        o1, r1, te1, tr1, i1 = native.step(a)
        o2, r2, te2, tr2, i2 = sync.step(a)
        assert np.array_equal(o1, o2) and np.array_equal(r1, r2)
        assert np.array_equal(te1, te2) and np.array_equal(tr1, tr2)
        done = te1 | tr1
        if done.any():
            ended += int(done.sum())
            assert np.array_equal(i1["_final_obs"], i2["_final_obs"])
            # (SyncVectorEnv holds them in an object array; the native env in one float32 array)
            assert np.array_equal(i1["final_obs"][done], np.stack(i2["final_obs"][done]))
            f1, f2 = i1["final_info"], i2["final_info"]
            for name in ("total_cost", "velocity_rmse_mm_s", "force_violation_rms_kN"):
                assert np.array_equal(f1["metrics"][name][done], f2["metrics"][name][done])
            assert np.array_equal(f1["reward_force"][done], f2["reward_force"][done])
            # the reset environments report no step info of their own, as in SyncVectorEnv
            assert not np.any(i1["_reward_force"][done])
    assert ended >= N
    native.close()
    sync.close()


def test_autoreset_mode_is_checked() -> None:
    with pytest.raises(ValueError, match="autoreset_mode must be one of NEXT_STEP"):
        HydroImpedanceVectorEnv(num_envs=2, autoreset_mode=AutoresetMode.DISABLED)
    with pytest.raises(ValueError, match="got 'sometimes'"):
        HydroImpedanceVectorEnv(num_envs=2, autoreset_mode="sometimes")
    assert HydroImpedanceVectorEnv(num_envs=2, autoreset_mode="SameStep").autoreset_mode \
        is AutoresetMode.SAME_STEP


def test_vector_env_list_of_seeds_and_bad_actions() -> None:
    venv = HydroImpedanceVectorEnv(num_envs=2, scenario="paper_fig11")
    obs, _ = venv.reset(seed=[5, 9])
    single = HydroImpedanceEnv(scenario="paper_fig11").reset(seed=9)[0]
    assert np.array_equal(obs[1], single)
    with pytest.raises(ValueError, match="NaN or inf"):
        venv.step(np.array([[0.0, 0.0], [np.nan, 0.0]]))
    with pytest.raises(ValueError, match="shape"):
        venv.step(np.zeros((3, 2)))


def test_sb3_vec_env_equals_single_envs() -> None:
    acts = actions(1100, n=3, seed=2)
    venv = make_sb3_vec_env(3, seed=40)
    obs = venv.reset()
    vec = [obs]
    infos_done = []
    for a in acts:
        obs, r, done, infos = venv.step(a)
        vec.append((obs, r, done))
        for i in np.flatnonzero(done):
            infos_done.append(infos[i])
    single = single_env_runs(40, acts, next_step_reset=False)
    for i in range(3):
        assert np.array_equal(vec[0][i], single[i][0][0])
        for k in range(1, len(acts) + 1):
            o, r, te, tr = single[i][k]
            assert np.array_equal(vec[k][0][i], o), (i, k)
            assert vec[k][1][i] == np.float32(r) and vec[k][2][i] == (te or tr)
    assert len(infos_done) == 3
    for info in infos_done:
        assert info["TimeLimit.truncated"] is True
        assert info["terminal_observation"].shape == (13,)
        assert set(info["metrics"]) == set(hydro_env.METRIC_NAMES)


def test_sb3_vec_env_rejects_unknown_kwargs() -> None:
    with pytest.raises(TypeError, match="agent_period"):
        make_sb3_vec_env(2, agent_period=0.01)


def _make_env() -> gym.Env:
    return gym.make("HydroImpedance-v2", scenario="paper_fig13")


def test_subproc_vec_env() -> None:
    """The env pickles into SB3's worker processes and runs as in the main process."""
    venv = SubprocVecEnv([_make_env, _make_env], start_method="spawn")
    try:
        venv.seed(3)
        obs = venv.reset()
        acts = actions(30, n=2, seed=4)
        for a in acts:
            obs, r, done, infos = venv.step(a)
    finally:
        venv.close()
    local = [HydroImpedanceEnv(scenario="paper_fig13") for _ in range(2)]
    for i, env in enumerate(local):
        env.reset(seed=3 + i)
        for a in acts[:, i]:
            o, *_ = env.step(a)
        assert np.array_equal(obs[i], o)


def test_async_vector_env() -> None:
    venv = gym.make_vec("HydroImpedance-v2", num_envs=2, vectorization_mode="async",
                        scenario="paper_fig13", vector_kwargs={"context": "spawn"})
    try:
        venv.reset(seed=8)
        acts = actions(30, n=2, seed=5)
        for a in acts:
            obs, *_ = venv.step(a)
    finally:
        venv.close()
    ref = gym.make_vec("HydroImpedance-v2", num_envs=2, vectorization_mode="vector_entry_point",
                       scenario="paper_fig13")
    ref.reset(seed=8)
    for a in acts:
        ref_obs, *_ = ref.step(a)
    assert np.array_equal(obs, ref_obs)


def test_only_an_n_by_2_batch_of_real_actions_is_taken() -> None:
    """A transposed (2, n) batch, a flat one and complex actions are refused: they were
    reshaped (or cast) silently into other environments' actions."""
    venv = HydroImpedanceVectorEnv(num_envs=3)
    venv.reset(seed=0)
    for bad in (np.zeros((2, 3)), np.zeros(6), np.zeros((3, 2), dtype=complex),
                np.array([["a", "b"]] * 3)):
        with pytest.raises(ValueError, match=r"shape \(3, 2\)"):
            venv.step(bad)
    venv.step(np.zeros((3, 2), dtype=np.float32))


def test_sb3_vec_env_records_monitor_episode_statistics() -> None:
    """SB3 reads each ended episode's return and length (``infos[i]["episode"]``, Monitor's
    shape): ``learn`` fills ``ep_info_buffer``, the return is the sum of the episode's
    rewards, and ``evaluate_policy`` takes the env as Monitor-wrapped (no warning)."""
    import warnings

    from stable_baselines3 import PPO
    from stable_baselines3.common.evaluation import evaluate_policy
    from stable_baselines3.common.monitor import Monitor

    model = PPO("MlpPolicy", make_sb3_vec_env(8, seed=0), n_steps=256, batch_size=512,
                policy_kwargs={"net_arch": [8]}, seed=0, device="cpu").learn(20_000)
    assert len(model.ep_info_buffer) >= 8
    assert all(0 < ep["l"] <= 1000 and np.isfinite(ep["r"]) for ep in model.ep_info_buffer)
    venv = make_sb3_vec_env(2, seed=3, scenario="paper_fig11", agent_dt=0.05)
    assert venv.env_is_wrapped(Monitor) == [True, True]
    venv.reset()
    total, steps = np.zeros(2), 0
    while True:
        _, rewards, dones, infos = venv.step(np.full((2, 2), 0.3, dtype=np.float32))
        total += rewards
        steps += 1
        if dones.all():
            break
    assert [info["episode"]["l"] for info in infos] == [steps, steps]
    assert [info["episode"]["r"] for info in infos] == pytest.approx(total.tolist(), rel=1e-12)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the Monitor warning would raise here
        evaluate_policy(model, make_sb3_vec_env(2, seed=1, scenario="paper_fig11"),
                        n_eval_episodes=2)


def test_environments_of_one_seed_share_noise_and_still_equal_single_envs() -> None:
    """Several environments reset with the same seed (as a grid study does): the remembered
    noise chunks give each exactly what a single env with that seed gives, through
    several chunk refills, and leave every generator where drawing would have."""
    from hydro_env.batch import NOISE_CHUNK

    seeds = [7, 7, 8, 7]
    venv = HydroImpedanceVectorEnv(num_envs=len(seeds), scenario="paper_fig11")
    obs, _ = venv.reset(seed=seeds)
    singles = [HydroImpedanceEnv(scenario="paper_fig11") for _ in seeds]
    for k, (env, seed) in enumerate(zip(singles, seeds, strict=True)):
        assert np.array_equal(env.reset(seed=seed)[0], obs[k])
    actions = np.random.default_rng(0).uniform(-1, 1, (2 * NOISE_CHUNK // 10 + 30, 2))
    actions = actions.astype(np.float32)
    for a in actions:
        obs, rew, *_ = venv.step(np.tile(a, (len(seeds), 1)))
        for k, env in enumerate(singles):
            o, r, *_ = env.step(a)
            assert np.array_equal(obs[k], o) and rew[k] == r
    assert len(venv.core._noise_memo) >= 2  # the chunks of seed 7 were shared
    for k, env in enumerate(singles):
        assert (venv.core.rng(k).bit_generator.state
                == env.unwrapped.core.rng(0).bit_generator.state)


@pytest.mark.parametrize("dtype", [np.uint64, np.int8, np.longdouble, np.float16, np.bool_])
def test_the_single_and_the_vector_env_take_the_same_action_dtypes(dtype: type) -> None:
    """Any real dtype is converted to float64 the same way by both (the single env raised
    OverflowError on the largest uint64 and numba's TypingError on longdouble), and the same
    action gives the same step."""
    env = HydroImpedanceEnv(scenario="paper_fig11")
    venv = HydroImpedanceVectorEnv(num_envs=1, scenario="paper_fig11")
    env.reset(seed=3)
    venv.reset(seed=3)
    value = np.iinfo(dtype).max if np.issubdtype(dtype, np.integer) else 0.25
    action = np.array([value, 0], dtype=dtype)
    obs, reward, *_ = env.step(action)
    vobs, vreward, *_ = venv.step(action[None])
    assert np.array_equal(obs, vobs[0]) and reward == vreward[0]


def test_a_vector_reset_checks_every_option_and_seed_first() -> None:
    """A bad preference for env 1 of 3 left env 0 reset and the others not; a float seed
    gave "object of type 'float' has no len()". Now both are refused before any environment
    is reset, with the form they should take."""
    venv = HydroImpedanceVectorEnv(num_envs=3, scenario="train", preference="random")
    obs0, _ = venv.reset(seed=5)
    before = venv.core.S.copy()
    for options in ({"preference": [0.1, 7, 0.3]}, {"preference": [0.1, 10**400, 0.3]},
                    {"preference": [0.1, "x", 0.3]}, {"preference": 2.0}):
        with pytest.raises(ValueError, match=r"options\['preference'\]"):
            venv.reset(seed=6, options=options)
        assert np.array_equal(venv.core.S, before, equal_nan=True)
    for seed in (1.5, [1, 2], True, [1, 2, -3], "0"):
        with pytest.raises(TypeError, match="seed must be None, a whole number"):
            venv.reset(seed=seed)  # type: ignore[arg-type]
        assert np.array_equal(venv.core.S, before, equal_nan=True)
    obs, _ = venv.reset(seed=[5, 6, None])
    assert np.array_equal(obs[:2], obs0[:2])
