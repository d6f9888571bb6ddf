"""A network that acts as ``mpc`` does: behaviour cloning, then DAgger, into an SB3 PPO policy.

Round 0 drives ``train`` draws with ``mpc`` itself and records, at each of its decisions,
the observation and the decision (behaviour cloning). Each DAgger round then drives
fresh draws with the network trained so far and labels the states *it* visits with
``mpc``'s decision there (Ross et al., 2011), so the network learns to recover from its
own mistakes; the network is refit on all labels gathered. Every episode draws its
preference lambda (``preference="random"``), and ``mpc`` decides at that lambda, so one
network conditioned on lambda (a ``+preference`` observation) serves every preference.

The labels come from the deployable ``mpc`` only (the nominal plant, the state rebuilt
from the sensors), never from ``mpc_privileged``. The network is the actor of an SB3
``PPO`` ``MlpPolicy``; its deterministic action (the Gaussian's mean) is fitted to the
labels by least squares. It is saved as every scheduler of this project is (a PPO zip
whose policy normalizes its own input, and a sidecar), so every shipped-model path
(``hydro-bench``, ``hydro-export``, ``record``, ``hydro-fuzzy distill``) takes it.
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from hydro_env._startup import deferred_sigint
from hydro_env.baselines.mpc import MpcScheduler, load_mpc
from hydro_env.benchmark.protocol import TRAIN_SEED_END
from hydro_env.env import HydroImpedanceEnv
from hydro_env.features import check_observation
from hydro_env.yaml_files import config_dir, read_recipe

with deferred_sigint():  # torch's import must not be cut by a Ctrl-C (hydro_env._startup)
    import torch
    from stable_baselines3 import PPO

from .model_files import write_sidecar
from .normalizing import saved_with
from .teacher import label

#: Train draws of each seed's recipe: seed k draws from k * SEED_BLOCK on (below 1000, as
#: every trainer's draws are: hydro_env.benchmark.protocol)
SEED_BLOCK = 190


@dataclass(frozen=True)
class ImitationSpec:
    """One imitation run (the recipe; ``configs/imitation.yaml`` stores it).

    Args:
        observation: the network's observation kind (a ``+preference`` kind).
        seed: the network's initialization and minibatch order, and its train draws.
        bc_episodes: ``mpc``-driven episodes of round 0.
        dagger_rounds: DAgger rounds after it.
        dagger_episodes: network-driven episodes per DAgger round.
        epochs: passes over the labels at each fit.
        batch_size: labels per gradient step.
        learning_rate: Adam's step size.
        net_arch: hidden layers of the actor (and of PPO's critic, which is not trained here).
    """

    observation: str
    bc_episodes: int
    dagger_rounds: int
    dagger_episodes: int
    epochs: int
    batch_size: int
    learning_rate: float
    net_arch: tuple[int, ...]
    seed: int = 0

    def __post_init__(self) -> None:
        kind = check_observation(self.observation)
        if not kind.endswith("+preference"):
            raise ValueError(f"ImitationSpec.observation must be a '+preference' kind (one "
                             f"network for every lambda), got {self.observation!r}")
        for name in ("bc_episodes", "dagger_episodes", "epochs", "batch_size"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                raise ValueError(f"ImitationSpec.{name} must be a positive integer, got {v!r}")
        if isinstance(self.dagger_rounds, bool) or not isinstance(self.dagger_rounds, int) \
                or self.dagger_rounds < 0:
            raise ValueError(f"ImitationSpec.dagger_rounds must be >= 0, got {self.dagger_rounds!r}")
        total = self.bc_episodes + self.dagger_rounds * self.dagger_episodes
        if not 0 <= self.seed or (self.seed + 1) * SEED_BLOCK > TRAIN_SEED_END or total > SEED_BLOCK:
            raise ValueError(f"ImitationSpec: seed {self.seed} with {total} episodes leaves the "
                             f"train draws below 1000 ({SEED_BLOCK} per seed, seeds 0..4)")
        if not np.isfinite(self.learning_rate) or self.learning_rate <= 0:
            raise ValueError(f"ImitationSpec.learning_rate must be positive, got "
                             f"{self.learning_rate!r}")

    @classmethod
    def stored(cls, seed: int = 0, path: str | Path | None = None) -> ImitationSpec:
        """The recipe of ``configs/imitation.yaml`` (or ``path``) at ``seed``: every field
        but ``seed``, an unknown key a ``ValueError`` naming it."""
        path = Path(path) if path is not None else config_dir() / "imitation.yaml"
        data = read_recipe(path, cls)
        try:
            return cls(**data, seed=seed)
        except (TypeError, ValueError) as exc:
            raise ValueError(f"{path}: {exc}") from None

    def draws(self) -> list[list[int]]:
        """The train-draw seeds of round 0 and of each DAgger round (disjoint)."""
        first = self.seed * SEED_BLOCK
        out = [list(range(first, first + self.bc_episodes))]
        for r in range(self.dagger_rounds):
            a = first + self.bc_episodes + r * self.dagger_episodes
            out.append(list(range(a, a + self.dagger_episodes)))
        return out


def collect(network: Any, mpc: MpcScheduler, seeds: list[int], observation: str
            ) -> tuple[np.ndarray, np.ndarray]:
    """Observations and ``mpc``'s decisions at them, one per decision time of ``mpc``, over
    one episode per seed; ``network`` (``obs -> action``) drives, or ``mpc`` with None
    (the decisions of :func:`hydro_env.agents.teacher.label`, without the grid's costs)."""
    labels = label(network, mpc, seeds, observation)
    return labels.obs, labels.action


def statistics(x: np.ndarray) -> dict[str, Any]:
    """A normalization record of the labels' observations (the sidecar's ``normalization``)."""
    return {"obs_mean": x.mean(axis=0).astype(float).tolist(),
            "obs_var": x.var(axis=0).astype(float).tolist(), "clip_obs": 10.0, "epsilon": 1e-8}


def normalized(x: np.ndarray, stats: dict[str, Any]) -> np.ndarray:
    """``x`` as :class:`~hydro_env.agents.normalizing.NormalizedObs` gives it to the network."""
    z = (x.astype(np.float64) - np.asarray(stats["obs_mean"])) / np.sqrt(
        np.asarray(stats["obs_var"]) + stats["epsilon"])
    return np.clip(z, -stats["clip_obs"], stats["clip_obs"]).astype(np.float32)


def fit(model: Any, x: np.ndarray, y: np.ndarray, stats: dict[str, Any], spec: ImitationSpec,
        rng: np.random.Generator) -> float:
    """Least squares of the actor's mean on the labels; returns the last epoch's mean loss."""
    policy = model.policy
    opt = torch.optim.Adam(policy.parameters(), lr=spec.learning_rate)
    z = torch.from_numpy(normalized(x, stats))
    t = torch.from_numpy(y)
    loss_sum = 0.0
    for _ in range(spec.epochs):
        perm = rng.permutation(len(z))
        loss_sum, batches = 0.0, 0
        for k in range(0, len(z), spec.batch_size):
            idx = torch.from_numpy(perm[k:k + spec.batch_size])
            mean = policy.get_distribution(z[idx]).distribution.mean
            loss = torch.mean((mean - t[idx]) ** 2)
            opt.zero_grad()
            loss.backward()
            opt.step()
            loss_sum, batches = loss_sum + loss.item(), batches + 1
        loss_sum /= batches
    return loss_sum


def actor(model: Any, stats: dict[str, Any]) -> Any:
    """The network as ``obs -> action`` (deterministic, clipped to [-1, 1])."""
    def act(obs: np.ndarray) -> np.ndarray:
        with torch.no_grad():
            mean = model.policy.get_distribution(torch.from_numpy(normalized(obs, stats)))
            return np.clip(mean.distribution.mean.numpy(), -1.0, 1.0)
    return act


def imitate(spec: ImitationSpec, progress: bool = True, teacher: MpcScheduler | None = None
            ) -> tuple[Any, dict[str, Any], dict[str, Any]]:
    """Run the recipe: (the PPO model, its normalization record, a log of the rounds).

    ``teacher``: the ``mpc`` whose decisions are the labels (default: the stored search).
    """
    torch.manual_seed(spec.seed)
    rng = np.random.default_rng(spec.seed)
    mpc = teacher if teacher is not None else load_mpc()
    env = HydroImpedanceEnv(scenario="train", observation=spec.observation, preference="random")
    model = PPO("MlpPolicy", env, seed=spec.seed, device="cpu",
                policy_kwargs={"net_arch": list(spec.net_arch)})
    xs: list[np.ndarray] = []
    ys: list[np.ndarray] = []
    log: dict[str, Any] = {"rounds": []}
    network = None
    stats: dict[str, Any] = {}
    for r, seeds in enumerate(tqdm(spec.draws(), desc=f"imitate seed {spec.seed}",
                                   unit="round", disable=not progress)):
        t0 = time.perf_counter()
        x, y = collect(network, mpc, seeds, spec.observation)
        xs.append(x)
        ys.append(y)
        if r == 0:  # the normalization of the behaviour-cloning data, fixed from then on
            stats = statistics(x)
        loss = fit(model, np.concatenate(xs), np.concatenate(ys), stats, spec, rng)
        network = actor(model, stats)
        log["rounds"].append({"round": r, "episodes": len(seeds), "labels": int(len(x)),
                              "loss": loss, "wall_s": round(time.perf_counter() - t0, 1)})
    log["labels"] = int(sum(len(x) for x in xs))
    return model, stats, log


def save(model: Any, stats: dict[str, Any], path: Path, meta: dict[str, Any]) -> Path:
    """The model (its policy normalizing its own input) and its sidecar, beside each other."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp.zip")
    with saved_with(model, stats):
        model.save(str(tmp))
    write_sidecar(path, {**meta, "normalization": stats}, None)
    tmp.replace(path)
    return path


def sidecar_meta(spec: ImitationSpec, log: dict[str, Any], command: str) -> dict[str, Any]:
    """The sidecar of an imitation run: how it was made and its interface."""
    return {"algo": "ppo", "command": command, "recipe": "mpc_imitation",
            "imitation": {**asdict(spec), "net_arch": list(spec.net_arch)},
            "teacher": {"policy": "mpc", **{k: (list(v) if isinstance(v, tuple) else v)
                                            for k, v in asdict(load_mpc().settings).items()}},
            "scenario": "train", "seed": spec.seed,
            "env_kwargs": {"observation": spec.observation, "preference": "random"},
            "residual": False, "log": log}
