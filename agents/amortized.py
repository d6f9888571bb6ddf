"""Amortized ``mpc``: a network that predicts every grid candidate's rollout cost, and acts
by ``mpc``'s own rule on its predictions.

``mpc`` rolls each of its K grid candidates one second ahead and keeps the cheapest; its
decision is an arg-min, a discontinuous function of the state, which behaviour cloning
fits poorly (docs/tools.md, "Why the network falls short of its teacher"). The costs
themselves are smooth in the state. The cost-to-go network maps the observation (a
``controller`` kind, which holds every input of the teacher; ``hydro_env.features``) to K
numbers, each candidate's excess over the cheapest candidate's cost at that state, as
``y_k = log(1 + (c_k / c_min - 1) / tie)``: 0 for the cheapest, ``log 2`` at ``mpc``'s tie
threshold. It is fitted by least squares to the teacher data of
:mod:`hydro_env.agents.teacher`. To act it takes the arg-min of its predicted costs, and
among the candidates predicted within ``tie`` of the cheapest the one nearest the stored
best constant, as ``mpc`` breaks ties (:meth:`hydro_env.baselines.mpc.MpcScheduler.choose`).
It decides at every agent step (``mpc`` every 10, for its compute), from the observation
alone: one forward pass of a small MLP.

The file is a ``.pt`` of the network's weights (``torch.load(weights_only=True)``: nothing
unpickled but tensors) and a YAML sidecar beside it with the recipe, the normalization of
the observation, the candidates and the tie-break constant (:func:`save`, :func:`load`).
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from hydro_env._startup import deferred_sigint
from hydro_env.action import ActionMap
from hydro_env.baselines.best_fixed import load_best_fixed
from hydro_env.benchmark.protocol import TRAIN_SEED_END
from hydro_env.features import check_observation, obs_names
from hydro_env.params import is_finite_number
from hydro_env.yaml_files import config_dir, dump_yaml, read_recipe, read_yaml

with deferred_sigint():  # torch's import must not be cut by a Ctrl-C (hydro_env._startup)
    import torch
    from torch import nn

from .teacher import Labels

#: the sidecar's format (a reader refuses another)
FORMAT = 1


@dataclass(frozen=True)
class CostToGoSpec:
    """The recipe of a cost-to-go network (``configs/amortized.yaml`` stores it).

    Args:
        observation: its observation kind (a ``controller`` kind).
        net_arch: hidden layers (tanh).
        epochs: passes over the labels.
        batch_size: labels per gradient step.
        learning_rate: Adam's step size.
        tie: the relative cost within which two candidates tie (``mpc``'s), also the scale
            of the targets.
        bc_episodes: ``mpc``-driven ``train`` episodes of the first fit (seeds 0 on).
        dagger_rounds: DAgger rounds after it: the network drives, ``mpc`` labels, the
            network is fitted again on every label so far.
        dagger_episodes: episodes per round (seeds ``bc_episodes`` on, one block per round;
            the same draws for every seed of the recipe, driven by its own network).
        seed: the network's initialization and minibatch order.
    """

    observation: str = "controller+preference"
    net_arch: tuple[int, ...] = (256, 256)
    epochs: int = 60
    batch_size: int = 512
    learning_rate: float = 1e-3
    tie: float = 0.01
    bc_episodes: int = 480
    dagger_rounds: int = 2
    dagger_episodes: int = 200
    seed: int = 0

    def draws(self) -> list[list[int]]:
        """The train seeds of the first fit and of each DAgger round (disjoint, below 1000)."""
        out = [list(range(self.bc_episodes))]
        for r in range(self.dagger_rounds):
            a = self.bc_episodes + r * self.dagger_episodes
            out.append(list(range(a, a + self.dagger_episodes)))
        return out

    def __post_init__(self) -> None:
        if not check_observation(self.observation).startswith("controller"):
            raise ValueError(f"CostToGoSpec.observation must be a controller kind, got "
                             f"{self.observation!r}")
        for name in ("epochs", "batch_size", "bc_episodes", "dagger_episodes"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                raise ValueError(f"CostToGoSpec.{name} must be a positive integer, got {v!r}")
        r = self.dagger_rounds
        if isinstance(r, bool) or not isinstance(r, int) or r < 0:
            raise ValueError(f"CostToGoSpec.dagger_rounds must be >= 0, got {r!r}")
        if self.bc_episodes + r * self.dagger_episodes > TRAIN_SEED_END:
            raise ValueError("CostToGoSpec: the recipe's episodes leave the train draws (seeds "
                             "0..999, as every trainer's)")
        if (not isinstance(self.net_arch, tuple) or not self.net_arch
                or any(isinstance(w, bool) or not isinstance(w, int) or not 1 <= w <= 4096
                       for w in self.net_arch)):
            raise ValueError(f"CostToGoSpec.net_arch must be widths in 1..4096, got "
                             f"{self.net_arch!r}")
        for name in ("learning_rate", "tie"):
            v = getattr(self, name)
            if not is_finite_number(v) or not 0 < v < 1:
                raise ValueError(f"CostToGoSpec.{name} must be a number in (0, 1), got {v!r}")
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or self.seed < 0:
            raise ValueError(f"CostToGoSpec.seed must be a non-negative integer, got {self.seed!r}")

    @classmethod
    def stored(cls, seed: int = 0, path: str | Path | None = None) -> CostToGoSpec:
        """The recipe of ``configs/amortized.yaml`` (or ``path``) at ``seed``; an unknown or
        missing key is a ``ValueError`` naming it."""
        path = Path(path) if path is not None else config_dir() / "amortized.yaml"
        data = read_recipe(path, cls)
        try:
            return cls(**data, seed=seed)
        except (TypeError, ValueError) as exc:
            raise ValueError(f"{path}: {exc}") from None


def targets(costs: np.ndarray, tie: float) -> np.ndarray:
    """Each candidate's excess cost over the cheapest at its state, log-scaled by ``tie``:
    ``log(1 + (c_k / c_min - 1) / tie)`` (0 for the cheapest), from (n, K) costs > 0."""
    c = np.asarray(costs, dtype=np.float64)
    cmin = c.min(axis=1, keepdims=True)
    if not np.all(cmin > 0):
        raise ValueError("rollout costs must be positive")
    return np.log1p((c / cmin - 1.0) / tie)


def _mlp(n_in: int, arch: tuple[int, ...], n_out: int) -> nn.Sequential:
    layers: list[nn.Module] = []
    for w in arch:
        layers += [nn.Linear(n_in, w), nn.Tanh()]
        n_in = w
    layers.append(nn.Linear(n_in, n_out))
    return nn.Sequential(*layers)


class Decide(nn.Module):
    """The whole decision as one torch module, from raw observations (n, d) to actions
    (n, 2): the normalization, the network, and ``mpc``'s rule on its predictions (the
    arg-min, ties within ``tie`` going to the candidate nearest ``anchor``). ``predict``
    and the ONNX graph of ``hydro-export`` are both this module, in float32."""

    def __init__(self, net: nn.Module, candidates: np.ndarray, obs_mean: np.ndarray,
                 obs_std: np.ndarray, tie: float, anchor: np.ndarray) -> None:
        super().__init__()
        self.net = net
        self.tie = float(tie)
        self.mean: torch.Tensor
        self.std: torch.Tensor
        self.candidates: torch.Tensor
        self.distance: torch.Tensor
        dist = np.linalg.norm(np.asarray(candidates, dtype=np.float64)
                              - np.asarray(anchor, dtype=np.float64), axis=1)
        for name, value in (("mean", obs_mean), ("std", obs_std), ("candidates", candidates),
                            ("distance", dist)):
            self.register_buffer(name, torch.as_tensor(np.asarray(value), dtype=torch.float32))

    def excess(self, obs: torch.Tensor) -> torch.Tensor:
        """Each candidate's predicted relative excess cost (0 for the cheapest)."""
        y = self.net((obs - self.mean) / self.std)
        return (torch.exp(y) - 1.0) * self.tie

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        r = self.excess(obs)
        near = (r <= self.tie) | (r <= torch.min(r, dim=1, keepdim=True).values)
        far = torch.full_like(r, float("inf"))
        pick = torch.argmin(torch.where(near, self.distance[None, :].expand_as(r), far), dim=1)
        return self.candidates[pick]


class CostToGoScheduler:
    """The fitted network as a policy with SB3's ``predict`` shape (see the module docstring).

    Args:
        net: the network (observation, normalized, to K log-scaled excess costs).
        candidates: (K, 2) the candidates' actions.
        obs_mean, obs_std: the observation's normalization.
        tie: the tie threshold; ``anchor``: the action ties go towards (the best constant).
        spec: the recipe; ``meta``: the sidecar's record.
    """

    def __init__(self, net: nn.Module, candidates: np.ndarray, obs_mean: np.ndarray,
                 obs_std: np.ndarray, tie: float, anchor: np.ndarray, spec: CostToGoSpec,
                 meta: dict[str, Any] | None = None) -> None:
        self.net = net.eval()
        self.candidates = np.asarray(candidates, dtype=np.float32)
        self.obs_mean = np.asarray(obs_mean, dtype=np.float64)
        self.obs_std = np.asarray(obs_std, dtype=np.float64)
        self.tie = float(tie)
        self.anchor = np.asarray(anchor, dtype=np.float64)
        self.decide = Decide(self.net, self.candidates, self.obs_mean, self.obs_std, self.tie,
                             self.anchor).eval()
        self.spec = spec
        self.meta = meta or {}
        #: the environment arguments it acts in (as a learned scheduler's)
        self.env_kwargs = {"observation": spec.observation, "preference": "random"}

    def predicted(self, obs: np.ndarray) -> np.ndarray:
        """Each candidate's predicted relative excess cost, (n, K) (0 for the cheapest)."""
        with torch.no_grad():
            return self.decide.excess(torch.as_tensor(np.asarray(obs, dtype=np.float32))).numpy()

    def act(self, obs: np.ndarray) -> np.ndarray:
        """The actions of a batch of observations (n, d): ``mpc``'s rule on the predictions."""
        with torch.no_grad():
            return self.decide(torch.as_tensor(np.asarray(obs, dtype=np.float32))).numpy()

    def predict(self, observation: np.ndarray, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[np.ndarray, Any]:
        """SB3's shape: one observation (d,) or a batch (n, d); the policy is deterministic."""
        obs = np.asarray(observation, dtype=np.float32)
        n_obs = len(obs_names(self.spec.observation))
        if obs.shape[-1:] != (n_obs,) or obs.ndim not in (1, 2):
            raise ValueError(f"expected observations of shape ({n_obs},) or (n, {n_obs}) "
                             f"({self.spec.observation}), got {obs.shape}")
        if not np.all(np.isfinite(obs)):
            raise ValueError("observation holds a NaN or an infinite value")
        if obs.ndim == 1:
            return self.act(obs[None])[0], state
        return self.act(obs), state


def fit(labels: Labels, spec: CostToGoSpec, progress: Any = None
        ) -> tuple[CostToGoScheduler, dict[str, Any]]:
    """Fit the cost-to-go network of ``spec`` to ``labels``; returns the scheduler and a log
    (the last epoch's training loss and the loss on a tenth of the labels held out)."""
    if labels.observation != spec.observation:
        raise ValueError(f"labels of the {labels.observation!r} observation cannot fit a "
                         f"{spec.observation!r} network")
    torch.manual_seed(spec.seed)
    rng = np.random.default_rng(spec.seed)
    x = labels.obs.astype(np.float64)
    mean, std = x.mean(axis=0), x.std(axis=0) + 1e-6
    z = torch.as_tensor((x - mean) / std, dtype=torch.float32)
    y = torch.as_tensor(targets(labels.costs, spec.tie), dtype=torch.float32)
    net = _mlp(z.shape[1], spec.net_arch, y.shape[1])
    opt = torch.optim.Adam(net.parameters(), lr=spec.learning_rate)
    order = rng.permutation(len(z))
    held, train = order[: len(z) // 10], order[len(z) // 10:]
    t0 = time.perf_counter()
    loss_sum = 0.0
    for _ in range(spec.epochs):
        perm = rng.permutation(train)
        loss_sum, batches = 0.0, 0
        for k in range(0, len(perm), spec.batch_size):
            idx = torch.from_numpy(perm[k:k + spec.batch_size])
            loss = torch.mean((net(z[idx]) - y[idx]) ** 2)
            opt.zero_grad()
            loss.backward()
            opt.step()
            loss_sum, batches = loss_sum + loss.item(), batches + 1
        loss_sum /= batches
        if progress is not None:
            progress(loss_sum)
    with torch.no_grad():
        held_loss = float(torch.mean((net(z[held]) - y[held]) ** 2)) if len(held) else float("nan")
    anchor = load_best_fixed(action_range=ActionMap.named("wide")).action
    sched = CostToGoScheduler(net, labels.candidates, mean, std, spec.tie, anchor, spec)
    log = {"labels": len(labels), "loss": loss_sum, "held_out_loss": held_loss,
           "fit_s": round(time.perf_counter() - t0, 1)}
    return sched, log


def sidecar_path(path: Path) -> Path:
    """The YAML beside a ``.pt``."""
    return path.with_suffix(".yaml")


def save(sched: CostToGoScheduler, path: str | Path, meta: dict[str, Any]) -> Path:
    """The weights (``path``, a ``.pt``) and the sidecar beside them."""
    path = Path(path)
    if path.suffix != ".pt":
        raise ValueError(f"a cost-to-go network is saved as a .pt file, got {path}")
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    torch.save(sched.net.state_dict(), tmp)
    body = {"format": FORMAT, "kind": "cost_to_go",
            "spec": {**asdict(sched.spec), "net_arch": list(sched.spec.net_arch)},
            "obs_mean": sched.obs_mean.tolist(), "obs_std": sched.obs_std.tolist(),
            "candidates": sched.candidates.astype(float).tolist(),
            "anchor": sched.anchor.astype(float).tolist(), **meta}
    side = sidecar_path(path)
    side_tmp = side.with_name(f".{side.name}.tmp")
    side_tmp.write_text("# A cost-to-go network (hydro_env.agents.amortized).\n"
                        + dump_yaml(body, sort_keys=False))
    side_tmp.replace(side)
    tmp.replace(path)
    return path


def load(path: str | Path) -> CostToGoScheduler:
    """A network of :func:`save` (its weights read without unpickling); a file that does not
    fit its sidecar is a ``ValueError`` naming it."""
    path = Path(path)
    side = sidecar_path(path)
    if not path.is_file() or not side.is_file():
        raise FileNotFoundError(f"no cost-to-go network at {path} with its sidecar {side.name}")
    meta = read_yaml(side)
    if not isinstance(meta, dict) or meta.get("format") != FORMAT or meta.get("kind") != "cost_to_go":
        raise ValueError(f"{side}: not a cost-to-go sidecar of format {FORMAT}")
    try:
        raw = dict(meta["spec"])
        spec = CostToGoSpec(**{**raw, "net_arch": tuple(raw["net_arch"])})
        cand = np.asarray(meta["candidates"], dtype=np.float32)
        mean = np.asarray(meta["obs_mean"], dtype=np.float64)
        std = np.asarray(meta["obs_std"], dtype=np.float64)
        anchor = np.asarray(meta["anchor"], dtype=np.float64)
        n_obs = len(obs_names(spec.observation))
        if cand.ndim != 2 or cand.shape[1] != 2 or mean.shape != (n_obs,) or std.shape != (n_obs,) \
                or anchor.shape != (2,) or not np.all(std > 0) \
                or not all(np.all(np.isfinite(a)) for a in (cand, mean, std, anchor)):
            raise ValueError("the candidates, normalization or anchor have the wrong shape")
        net = _mlp(n_obs, spec.net_arch, len(cand))
        net.load_state_dict(torch.load(path, weights_only=True, map_location="cpu"))
    except (KeyError, TypeError, ValueError, RuntimeError) as exc:
        raise ValueError(f"{path}: cannot load the cost-to-go network ({exc})") from None
    return CostToGoScheduler(net, cand, mean, std, spec.tie, anchor, spec, meta)
