"""Teacher data: ``mpc``'s decisions, with the rollout cost of every grid candidate.

At each of its decisions ``mpc`` rolls every candidate constant of its grid ahead on the
controller's nominal model and keeps the cheapest (then refines it locally:
:mod:`hydro_env.baselines.mpc`). The arg-min alone is a discontinuous function of the
state; the costs of all ``K`` candidates are a smooth target with ``K`` numbers per state.
:func:`label` records, at every decision time of ``mpc`` (step 1, then every ``interval``
agent steps), over one episode per seed:

- the observation (any kind; the ``controller`` kinds hold every input of the teacher);
- the rollout cost of each grid candidate (``K`` = 25 with the stored search), each the
  negative sum of the rollout's rewards at the episode's preference;
- ``mpc``'s decision there (the grid's choice after its refinement);
- the episode's preference lambda, the episode and the agent step;
- the reward the environment returned over the interval that followed (the true plant's).

A ``network`` (``obs -> action``) may drive instead of ``mpc`` (DAgger: the states the
learner visits, labelled by the teacher). The labels come from the deployable ``mpc`` only.
:func:`write_labels` and :func:`read_labels` are the one writer and reader of the
``.npz`` files; :func:`generate` labels many seeds over an executor (local processes or
Ray), one vector environment per chunk of seeds.
"""

from __future__ import annotations

import dataclasses
import os
import warnings
import zipfile
from collections.abc import Callable, Sequence
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from hydro_env import ENV_ID
from hydro_env._layout import ENV, RESULT
from hydro_env.baselines.mpc import MpcScheduler, load_mpc, rollout_blocks
from hydro_env.env import HydroImpedanceVectorEnv, action_space, observation_space
from hydro_env.features import check_observation

#: format of the ``.npz`` files (a reader refuses another)
FORMAT = 1
_PREF, _REWARD = ENV.ix.preference, RESULT.ix.reward


@dataclass(frozen=True)
class Labels:
    """Decisions of ``mpc`` with the cost of every grid candidate (``n`` decisions).

    Args:
        observation: the observation kind of ``obs``.
        candidates: (K, 2) the grid's actions, in [-1, 1].
        obs: (n, d) float32, the observation at each decision.
        costs: (n, K) float32, each candidate's rollout cost there.
        action: (n, 2) float32, ``mpc``'s decision (after its refinement).
        preference: (n,) float32, the episode's lambda.
        episode: (n,) int64, the episode (its reset seed).
        step: (n,) int64, the agent step of the decision.
        reward: (n,) float32, the environment's reward summed over the steps until the
            next decision (or the episode's end), under the action that was applied.
        terminal: (n,) bool, whether the episode terminated (an end stop) in that interval.
    """

    observation: str
    candidates: np.ndarray
    obs: np.ndarray
    costs: np.ndarray
    action: np.ndarray
    preference: np.ndarray
    episode: np.ndarray
    step: np.ndarray
    reward: np.ndarray
    terminal: np.ndarray

    def __post_init__(self) -> None:
        check_observation(self.observation)
        n = len(self.obs)
        k = len(self.candidates)
        shapes = {"candidates": (k, 2), "costs": (n, k), "action": (n, 2), "preference": (n,),
                  "episode": (n,), "step": (n,), "reward": (n,), "terminal": (n,)}
        for name, shape in shapes.items():
            got = np.shape(getattr(self, name))
            if got != shape:
                raise ValueError(f"Labels.{name} must have shape {shape}, got {got}")
        for name in ("obs", "costs", "action", "preference", "reward"):
            if not np.all(np.isfinite(getattr(self, name))):
                raise ValueError(f"Labels.{name} holds a NaN or an infinite value")

    def __len__(self) -> int:
        return len(self.obs)

    @staticmethod
    def concatenate(parts: Sequence[Labels]) -> Labels:
        """One set of the decisions of ``parts`` (the same observation kind and grid)."""
        if not parts:
            raise ValueError("no labels to concatenate")
        first = parts[0]
        for p in parts[1:]:
            if p.observation != first.observation or not np.array_equal(p.candidates,
                                                                         first.candidates):
                raise ValueError("labels of another observation kind or grid cannot be joined")
        arrays = {f.name: np.concatenate([getattr(p, f.name) for p in parts])
                  for f in fields(Labels) if f.name not in ("observation", "candidates")}
        return Labels(observation=first.observation, candidates=first.candidates, **arrays)


def label(network: Callable[[np.ndarray], np.ndarray] | None, mpc: MpcScheduler,
          seeds: Sequence[int], observation: str, preference: float | str = "random",
          metrics: dict[int, dict[str, float]] | None = None) -> Labels:
    """``mpc``'s decisions and grid costs over one ``train`` episode per seed (see the
    module docstring); ``network`` drives, or ``mpc`` itself with None (then the applied
    action is ``mpc``'s, exactly as :meth:`MpcScheduler.predict` applies it).

    ``metrics``: filled with each episode's metrics by seed, when given."""
    n = len(seeds)
    venv = HydroImpedanceVectorEnv(num_envs=n, scenario="train", observation=observation,
                                   preference=preference)
    mpc.bind(venv.core)
    core = venv.core
    obs, _ = venv.reset(seed=[int(s) for s in seeds])
    lam = core.E[:, _PREF].astype(np.float32).copy()
    running = np.ones(n, dtype=bool)
    held = np.zeros((n, 2), dtype=np.float32)
    held[:] = mpc.first_action  # step 0 has no measurement: the stored best constant, as mpc
    out: dict[str, list[np.ndarray]] = {k: [] for k in ("obs", "costs", "action", "pref",
                                                        "episode", "step")}
    reward_sum = np.zeros(n)
    open_label = np.full(n, -1, dtype=np.int64)  # the index of each env's open decision
    rewards: list[float] = []
    terminal: set[int] = set()
    step, interval = 0, mpc.settings.interval
    while running.any():
        rows = np.flatnonzero(running)
        if step >= 1 and (step - 1) % interval == 0:
            start = rollout_blocks(core.S[rows], core.TRACE[rows, -1], privileged=False,
                                   nominal_substeps=mpc.substeps)
            decision, costs = mpc.search(start, core.n_ticks, grid_costs=True)
            for r in rows:  # close each env's previous decision's interval
                if open_label[r] >= 0:
                    rewards[open_label[r]] = float(reward_sum[r])
            base = len(rewards)
            rewards.extend([0.0] * len(rows))
            open_label[rows] = base + np.arange(len(rows))
            reward_sum[rows] = 0.0
            out["obs"].append(obs[rows].copy())
            out["costs"].append(costs.astype(np.float32))
            out["action"].append(decision)
            out["pref"].append(lam[rows])
            out["episode"].append(np.asarray(seeds, dtype=np.int64)[rows])
            out["step"].append(np.full(len(rows), step, dtype=np.int64))
            if network is None:
                held[rows] = decision
        action = held if network is None else np.asarray(network(obs), dtype=np.float32)
        core.step(core.check_actions(action, running), running)
        reward_sum[rows] += core.RES[rows, _REWARD]
        ended = core.terminated()
        for r in np.flatnonzero(ended & running):
            if open_label[r] >= 0:
                terminal.add(int(open_label[r]))
        finished = running & (ended | core.truncated())
        if metrics is not None:
            for j in np.flatnonzero(finished).tolist():
                metrics[int(seeds[j])] = dict(core.metrics(j))
        running &= ~finished
        obs = core.observe()
        step += 1
    for i in range(n):
        if open_label[i] >= 0:
            rewards[open_label[i]] = float(reward_sum[i])
    cat = {k: np.concatenate(v) for k, v in out.items() if v}
    return Labels(observation=observation, candidates=mpc.candidates.astype(np.float32),
                  obs=cat["obs"].astype(np.float32), costs=cat["costs"], action=cat["action"],
                  preference=cat["pref"], episode=cat["episode"], step=cat["step"],
                  reward=np.asarray(rewards, dtype=np.float32),
                  terminal=np.isin(np.arange(len(rewards)), sorted(terminal)))


def write_labels(path: str | Path, labels: Labels, meta: dict[str, Any] | None = None) -> Path:
    """``labels`` into one ``.npz`` (written beside, then renamed into place)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp.npz")
    arrays = {f.name: getattr(labels, f.name) for f in fields(Labels) if f.name != "observation"}
    np.savez_compressed(tmp, format=np.int64(FORMAT), observation=np.str_(labels.observation),
                        meta=np.str_(repr(meta or {})), **arrays)
    tmp.replace(path)
    return path


def read_labels(path: str | Path) -> Labels:
    """The labels of one ``.npz`` of :func:`write_labels` (nothing in it is unpickled); a
    file of another format, or with a missing or malformed array, is a ``ValueError``."""
    path = Path(path)
    try:
        with np.load(path, allow_pickle=False) as z:
            arrays = {name: z[name] for name in z.files}
    except (OSError, ValueError, EOFError, zipfile.BadZipFile) as exc:
        raise ValueError(f"{path}: cannot read teacher labels ({exc})") from None
    if "format" not in arrays or arrays["format"].shape != () or int(arrays["format"]) != FORMAT:
        raise ValueError(f"{path}: not a teacher-labels file of format {FORMAT}")
    names = [f.name for f in fields(Labels)]
    missing = sorted(set(names) - set(arrays))
    if missing:
        raise ValueError(f"{path}: lacks the arrays {missing}")
    kw: dict[str, Any] = {n: arrays[n] for n in names if n != "observation"}
    try:
        return Labels(observation=str(arrays["observation"]), **kw)
    except ValueError as exc:
        raise ValueError(f"{path}: {exc}") from None


def load_driver(path: str | Path) -> Any:
    """The network that drives a DAgger round (an SB3 ``.zip`` or a cost-to-go ``.pt``:
    :func:`hydro_env.agents.scheduler.load_learned`, torch's modules loaded only here)."""
    from .scheduler import load_learned

    return load_learned(path)


def driver_observation(driver: Any) -> str:
    """The observation kind a driver acts on (its environment's, default ``instant``)."""
    return str((getattr(driver, "env_kwargs", None) or {}).get("observation", "instant"))


def _label_chunk(job: tuple[list[int], str, str | None]) -> Labels:
    """One executor task: label ``seeds`` (``mpc`` driving, or the model at ``driver``: an
    SB3 scheduler's ``.zip`` or a cost-to-go network's ``.pt``)."""
    seeds, observation, driver = job
    network = None
    if driver is not None:
        sched = load_driver(driver)
        if driver_observation(sched) != observation:
            raise ValueError(f"{driver} acts on the {driver_observation(sched)!r} observation, "
                             f"the labels record {observation!r}")
        network = lambda o: sched.predict(o, deterministic=True)[0]  # noqa: E731
    return label(network, load_mpc(), seeds, observation)


def generate(seeds: Sequence[int], observation: str, executor: Any, chunk: int = 16,
             driver: str | Path | None = None,
             on_result: Callable[[Any], None] | None = None) -> Labels:
    """Label one ``train`` episode per seed, ``chunk`` seeds per task of ``executor``
    (``hydro_env.benchmark.executor``); ``driver``: a model file that drives (DAgger)."""
    check_observation(observation)
    if chunk < 1:
        raise ValueError(f"chunk must be a positive integer, got {chunk!r}")
    seeds = [int(s) for s in seeds]
    jobs = [(seeds[i:i + chunk], observation, None if driver is None else str(driver))
            for i in range(0, len(seeds), chunk)]
    parts = executor.map(_label_chunk, jobs, names=[f"seeds {j[0][0]}-{j[0][-1]}" for j in jobs],
                         on_result=on_result)
    return Labels.concatenate(parts)


#: the dataset's name on Minari's hub convention, ``namespace/env/dataset-vN``
MINARI_ID = "hydro-impedance/mpc-controller-v0"


def minari_buffers(labels: Labels) -> list[Any]:
    """Minari episode buffers of ``labels``, one per episode, at the teacher's rate: step k
    is the k-th decision (its observation, ``mpc``'s action, the reward summed until the
    next decision); the last observation repeats the last decision's (the episode's final
    one is not recorded). ``infos["candidate_costs"]`` holds each decision's K grid costs and
    ``infos["preference"]`` the episode's lambda (the last row repeated likewise)."""
    from minari.data_collector.episode_buffer import EpisodeBuffer

    out = []
    for i, ep in enumerate(np.unique(labels.episode)):
        rows = np.flatnonzero(labels.episode == ep)
        rows = rows[np.argsort(labels.step[rows], kind="stable")]
        last = np.append(rows, rows[-1])
        term = labels.terminal[rows].astype(bool)
        trunc = np.zeros(len(rows), dtype=bool)
        trunc[-1] = not term[-1]
        out.append(EpisodeBuffer(
            id=i, seed=int(ep), observations=labels.obs[last], actions=labels.action[rows],
            rewards=labels.reward[rows].astype(np.float64), terminations=term, truncations=trunc,
            infos={"candidate_costs": labels.costs[last],
                   "preference": labels.preference[last].astype(np.float64),
                   "step": labels.step[last]}))
    return out


def to_minari(labels: Labels, dataset_id: str = MINARI_ID, description: str | None = None
              ) -> Any:
    """A Minari dataset of ``labels`` (:func:`minari_buffers`) under Minari's datasets root
    (``MINARI_DATASETS_PATH``), loadable with ``minari.load_dataset(dataset_id)``."""
    import minari  # the [minari] extra

    base = gym.spec(ENV_ID)
    config = {k: v for k, v in dict(base.kwargs.get("config", {})).items()
              if k not in ("w_v", "w_F")}  # the preference sets the weights
    config.update(observation=labels.observation, preference="random")
    spec = dataclasses.replace(base, kwargs={**base.kwargs, "config": config})
    with warnings.catch_warnings():  # the project has no contact address but its tracker
        warnings.filterwarnings("ignore", message="`author_email` is set to None")
        return minari.create_dataset_from_buffers(
            dataset_id=dataset_id, buffer=minari_buffers(labels),
            env=spec, eval_env=spec,
            algorithm_name="mpc (hydro_env.baselines.mpc), labels of every grid candidate",
            author="hydro-impedance", code_permalink="hydro_env/agents/teacher.py",
            action_space=action_space(),
            observation_space=observation_space(labels.observation),
            description=description or (
                f"Decisions of the deployable receding-horizon scheduler mpc on train draws of "
                f"{ENV_ID} ({labels.observation} observation, a random preference per "
                f"episode), one step per decision (0.1 s): the action is mpc's, the reward the "
                f"environment's summed until the next decision, infos['candidate_costs'] the "
                f"rollout cost of each of the {len(labels.candidates)} grid candidates."),
            data_format="hdf5")
