"""Learned schedulers: the validation set, residual mode, and ``load_scheduler``.

A trained scheduler is an SB3 model ``<name>.zip`` plus a sidecar ``<name>.yaml``
that records how it was made (command, config, seed, steps, wall time), whether
it is residual (its action is added to the fuzzy scheduler's), and the
``VecNormalize`` observation statistics it was trained with. The model normalizes its
own input with those statistics (:mod:`hydro_env.agents.normalizing`), so a plain SB3
``PPO.load`` acts right on raw observations; ``load_scheduler`` returns a policy with the
baselines' ``predict`` shape that also applies the residual mode.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from hydro_env._startup import deferred_sigint

# torch's pybind11 code aborts on a Ctrl-C raised inside its import: deferred until it is in
with deferred_sigint():
    from stable_baselines3.common.running_mean_std import RunningMeanStd
    from stable_baselines3.common.vec_env import VecEnv, VecEnvWrapper

from hydro_env.agents.normalizing import (
    CLASS_TEXT,
    NormalizedObs,
    checked_statistics,
    policy_normalization,
    saved_with,
    set_normalizing,
    vecnormalize_statistics,
)
from hydro_env.agents.shipped import SHIPPED_MODELS, model_file
from hydro_env.baselines import FuzzyScheduler
from hydro_env.benchmark.protocol import PAPER_LOAD_FIGS, VALIDATION_SEEDS, validation_suite
from hydro_env.config import EnvConfig
from hydro_env.evaluation import suite_metrics
from hydro_env.policy import Policy
from hydro_env.yaml_files import read_yaml

ALGOS = ("ppo", "sac", "td3", "tqc")


def validation_metrics(policy: Policy | None, train_seeds: Sequence[int] = VALIDATION_SEEDS,
                       paper: Sequence[str] = PAPER_LOAD_FIGS,
                       **env_kwargs: Any) -> list[dict[str, float]]:
    """Episode metrics of ``policy`` on every episode of the ``validation`` suite
    (``hydro_env.benchmark.protocol.validation_suite``; paper figures first)."""
    return suite_metrics(policy, validation_suite(train_seeds, paper), **env_kwargs)


def dominated_figures(metrics: Sequence[dict[str, float]], paper: Sequence[str],
                      interface: dict[str, Any] | None = None) -> list[str] | None:
    """The paper figures of a validation run on which a constant dominates the scheduler.

    ``metrics`` are :func:`validation_metrics`' rows (the figures first, one episode each,
    at noise seed 0: the ``paper`` suite's episodes), ``paper`` the figures' names. A
    figure counts when a constant of the 11 x 25 grid is lower on both objectives (the
    normalized RMS velocity error and band violation) by more than
    ``hydro_env.benchmark.protocol.DOMINANCE_MARGIN`` (the
    stored front of the ``paper`` suite, ``configs/oracle_const_paper.yaml``). None when
    that front does not hold for the run's interface (another step or action range).
    """
    from hydro_env.baselines.oracle import ENV, front_objectives, load_front
    from hydro_env.benchmark.protocol import DOMINANCE_MARGIN, dominance_margins
    from hydro_env.metrics import objective_point

    interface = interface or {}
    if (float(interface.get("agent_dt", ENV["agent_dt"])) != ENV["agent_dt"]
            or interface.get("action_range", ENV["action_range"]) != ENV["action_range"]):
        return None
    front = load_front("paper")
    if front is None:
        return None
    out = []
    for fig, m in zip(paper, metrics, strict=False):
        grid = front["scenarios"].get(fig)
        if grid is None:
            return None
        others = front_objectives(grid)
        point = objective_point([m])
        if np.any(dominance_margins(point, others) > DOMINANCE_MARGIN):
            out.append(fig)
    return out


def obs_statistics(vecnorm: Any) -> RunningMeanStd:
    """The observation statistics of a ``VecNormalize`` over the env's flat ``Box``
    observation (SB3 types them as a dict too, for dict observations)."""
    rms = vecnorm.obs_rms
    if not isinstance(rms, RunningMeanStd):
        raise TypeError("expected the statistics of a flat Box observation, got a dict")
    return rms


#: The schedulers a residual policy can act on top of (its action is added to theirs):
#: the paper's fuzzy table, or for a conditioned policy (a ``"+preference"`` observation)
#: ``best_fixed`` of the preference its observation shows (the nearest of the set;
#: :class:`hydro_env.baselines.preferences.PreferenceTable`).
RESIDUAL_BASES = ("fuzzy", "best_fixed_per_preference")


def residual_name(residual: Any, where: str | Path = "residual") -> str | None:
    """The base of a residual mode: None (not residual), or one of :data:`RESIDUAL_BASES`
    (``True`` is ``"fuzzy"``, as sidecars wrote it before the choice existed)."""
    if residual is False:
        return None
    if residual is True:
        return "fuzzy"
    if isinstance(residual, str) and residual in RESIDUAL_BASES:
        return residual
    raise ValueError(f"{where}: residual must be true or false, or a base "
                     f"({', '.join(RESIDUAL_BASES)}), got {residual!r}")


def residual_base(residual: Any, table: Sequence[dict[str, Any]] | None = None,
                  action_range: str = "wide") -> Policy | None:
    """The scheduler a residual policy acts on top of, or None. ``table``: the
    ``{"preference", "m_c", "b_c"}`` rows of ``best_fixed_per_preference`` (a sidecar records
    them; default the stored tuning table)."""
    name = residual_name(residual)
    if name is None:
        return None
    if name == "fuzzy":
        return FuzzyScheduler()
    from hydro_env.baselines.preferences import PreferenceTable, best_fixed_rows

    return PreferenceTable(list(table) if table is not None else best_fixed_rows(), action_range)


class ResidualVecEnv(VecEnvWrapper):
    """The policy's action is added to a base scheduler's (the fuzzy one unless given),
    then clipped to [-1, 1].

    Wraps the raw (unnormalized) environment, so the base scheduler sees the true
    observation; ``VecNormalize`` goes outside it.
    """

    def __init__(self, venv: VecEnv, base: Policy | None = None) -> None:
        super().__init__(venv)
        self.base: Policy = base if base is not None else FuzzyScheduler()
        self._obs: np.ndarray | None = None

    def reset(self) -> np.ndarray:
        obs = np.asarray(self.venv.reset())  # a flat Box observation
        self._obs = obs
        return obs

    def step_async(self, actions: np.ndarray) -> None:
        if self._obs is None:
            raise RuntimeError("call reset() before step_async()")
        base, _ = self.base.predict(self._obs)
        self.venv.step_async(np.clip(np.asarray(actions) + base, -1.0, 1.0))

    def step_wait(self) -> Any:
        obs, rewards, dones, infos = self.venv.step_wait()
        self._obs = np.asarray(obs)
        return obs, rewards, dones, infos


#: The training-side reward scales (an agent config's ``reward_scale``): ``none``, or
#: ``best_fixed_per_preference``, which divides a conditioned episode's rewards by what
#: best_fixed of its preference costs on the tuning draws (:class:`PreferenceRewardScale`).
REWARD_SCALES = ("none", "best_fixed_per_preference")


class PreferenceRewardScale(VecEnvWrapper):
    """Divides each episode's rewards by a scale of its preference lambda: the per-episode
    cost of ``best_fixed`` at lambda (``rows``: the tuning table's ``best_fixed``, linearly
    interpolated between its preferences and held at its ends).

    A conditioned environment's cost ranges over a factor of four across the preference set
    (best_fixed's: 1.27 at lambda = 0.1, 5.43 at 0.5, on the tuning draws), so with one return
    normalization the mid preferences' advantages drown out the force-first and
    velocity-first ones. A positive factor per episode changes no episode's optimal
    policy; it only weighs the preferences equally in the gradient. Training only: the
    validation and every evaluation use the environment's own cost.

    Wraps the raw environment of a ``"+preference"`` observation (the last entry is
    lambda), inside ``VecNormalize``; each environment's lambda is read from its first
    observation, so the reward of an episode's last step is scaled by that episode's.
    """

    def __init__(self, venv: VecEnv, rows: Sequence[dict[str, Any]]) -> None:
        super().__init__(venv)
        pts = sorted((float(r["preference"]), float(r["total_cost"])) for r in rows)
        if len(pts) < 1 or any(not (c > 0 and np.isfinite(c)) for _, c in pts):
            raise ValueError(f"PreferenceRewardScale needs rows with a positive total_cost, "
                             f"got {[c for _, c in pts]}")
        self.preferences = np.array([p for p, _ in pts])
        self.costs = np.array([c for _, c in pts])
        self._scale = np.ones(self.num_envs)

    def scale_of(self, preference: np.ndarray) -> np.ndarray:
        """The reward divisor at each of ``preference``."""
        return np.interp(np.asarray(preference, dtype=float), self.preferences, self.costs)

    def reset(self) -> np.ndarray:
        obs = np.asarray(self.venv.reset())
        self._scale = self.scale_of(obs[:, -1])
        return obs

    def step_wait(self) -> Any:
        obs, rewards, dones, infos = self.venv.step_wait()
        rewards = np.asarray(rewards) / self._scale
        ended = np.flatnonzero(dones)
        if ended.size:  # a new episode, with its own preference, starts there
            self._scale[ended] = self.scale_of(np.asarray(obs)[ended, -1])
        return obs, rewards, dones, infos


@dataclass
class LearnedScheduler:
    """An SB3 model as a scheduler: normalization and residual mode applied in ``predict``.

    ``env_kwargs`` are the interface it was trained with (:data:`INTERFACE_KWARGS`: its
    observation kind, action range and step); every evaluation runs it with them.
    ``in_policy``: the model's policy normalizes its own input (:class:`NormalizedObs`,
    every model this version saves) with ``obs_mean``/``obs_var``, so ``predict`` hands it
    the raw observation; otherwise (models saved before) ``predict`` normalizes first.
    ``residual``: False, or the base scheduler whose action the model's is added to
    (:data:`RESIDUAL_BASES`; True is ``"fuzzy"``), with ``residual_table`` the rows of
    ``best_fixed_per_preference`` (the sidecar's record).
    """

    model: Any
    obs_mean: np.ndarray | None = None
    obs_var: np.ndarray | None = None
    clip_obs: float = 10.0
    epsilon: float = 1e-8
    residual: bool | str = False
    meta: dict[str, Any] | None = None
    env_kwargs: dict[str, Any] | None = None
    in_policy: bool = False
    residual_table: list[dict[str, Any]] | None = None

    def __post_init__(self) -> None:
        self._base = residual_base(self.residual, self.residual_table)

    def normalize(self, obs: np.ndarray) -> np.ndarray:
        """The observation as the network's layers saw it in training (VecNormalize's)."""
        if self.obs_mean is None or self.obs_var is None:
            return obs
        z = (obs - self.obs_mean) / np.sqrt(self.obs_var + self.epsilon)
        return np.clip(z, -self.clip_obs, self.clip_obs).astype(np.float32)

    def predict(self, observation: np.ndarray, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[np.ndarray, Any]:
        """SB3-style ``predict`` on one observation (n_obs,) or a batch (n, n_obs)."""
        obs = np.asarray(observation, dtype=np.float32)
        action, state = self.model.predict(obs if self.in_policy else self.normalize(obs),
                                           state=state,
                                           episode_start=episode_start,
                                           deterministic=deterministic)
        if self._base is not None:
            base, _ = self._base.predict(obs)
            action = np.clip(action + base, -1.0, 1.0)
        return np.asarray(action, dtype=np.float32), state


#: The module of each algorithm's policy class, as recorded in an SB3 zip's JSON.
_POLICY_MODULES = {"ppo": "stable_baselines3.common.policies", "sac": "stable_baselines3.sac.policies",
                   "td3": "stable_baselines3.td3.policies", "tqc": "sb3_contrib.tqc.policies"}


def zip_algorithm(path: Path) -> str | None:
    """The algorithm an SB3 zip was saved by, read from its JSON (nothing is unpickled)."""
    import json
    import zipfile

    check_zip_sizes(path)
    try:
        with zipfile.ZipFile(path) as z:
            module = json.loads(z.read("data")).get("policy_class", {}).get("__module__")
    except (zipfile.BadZipFile, KeyError, ValueError, OSError, AttributeError) as exc:
        raise ValueError(f"{path}: not an SB3 model file ({exc})") from None
    return next((a for a, m in _POLICY_MODULES.items() if m == module), None)


def sidecar_path(model_path: str | Path) -> Path:
    """``runs/x/model.zip`` -> ``runs/x/model.yaml``."""
    p = Path(model_path)
    return p.with_suffix(".yaml") if p.suffix == ".zip" else p.with_name(p.name + ".yaml")


def write_sidecar(model_path: str | Path, meta: dict[str, Any], vecnorm: Any | None) -> Path:
    """Write the sidecar next to a saved model (normalization statistics included)."""
    data = dict(meta)
    stats = vecnormalize_statistics(vecnorm)
    if stats is not None:
        data["normalization"] = stats
    path = sidecar_path(model_path)
    tmp = path.with_suffix(".yaml.tmp")
    tmp.write_text(yaml.safe_dump(data, sort_keys=False))
    tmp.replace(path)
    return path


#: The pickled entries an SB3 zip of this project holds, each with its safe replacement
#: (None: SB3 rebuilds it, or it is only needed while training).
_SAFE_ENTRIES = ("policy_class", "policy_kwargs", "observation_space", "action_space", "_last_obs",
                 "_last_episode_starts", "_last_original_obs", "ep_info_buffer",
                 "ep_success_buffer", "rollout_buffer_class", "replay_buffer_class",
                 "clip_range", "lr_schedule", "learning_rate", "train_freq",
                 "target_policy_noise", "target_noise_clip", "action_noise")


#: Bytes a model file may unpack to: its ``data`` JSON, each entry, and all of them (the
#: shipped scheduler's zip holds 0.5 MB; a crafted zip could hold gigabytes).
ZIP_LIMITS = {"data": 16 * 2**20, "entry": 256 * 2**20, "total": 512 * 2**20}


def check_zip_sizes(path: str | Path) -> None:
    """Refuse an SB3 zip that would unpack to more than :data:`ZIP_LIMITS` (``ValueError``),
    before anything of it is read."""
    import zipfile

    try:
        with zipfile.ZipFile(path) as z:
            infos = z.infolist()
    except (zipfile.BadZipFile, OSError) as exc:
        raise ValueError(f"{path}: not an SB3 model file ({exc})") from None
    total = sum(i.file_size for i in infos)
    for info in infos:
        cap = ZIP_LIMITS["data"] if info.filename == "data" else ZIP_LIMITS["entry"]
        if info.file_size > cap:
            raise ValueError(f"{path}: its entry {info.filename} unpacks to "
                             f"{info.file_size / 2**20:.0f} MB, more than a scheduler holds "
                             f"({cap // 2**20} MB)")
    if total > ZIP_LIMITS["total"]:
        raise ValueError(f"{path}: unpacks to {total / 2**20:.0f} MB, more than a scheduler "
                         f"holds ({ZIP_LIMITS['total'] // 2**20} MB)")


def pickled_entries(path: str | Path) -> dict[str, str]:
    """The entries of an SB3 zip's ``data`` that would be unpickled on load, and their types.

    Reads the zip's JSON only; nothing in the file is executed.
    """
    import json
    import zipfile

    check_zip_sizes(path)
    try:
        with zipfile.ZipFile(path) as z:
            data = json.loads(z.read("data"))
    except (zipfile.BadZipFile, KeyError, ValueError, OSError) as exc:
        raise ValueError(f"{path}: not an SB3 model file ({exc})") from None
    if not isinstance(data, dict):
        raise ValueError(f"{path}: not an SB3 model file")
    return {k: str(v.get(":type:", "?")) for k, v in data.items()
            if isinstance(v, dict) and ":serialized:" in v}


def _json_entry(path: str | Path, key: str) -> Any:
    """An entry of an SB3 zip's ``data`` JSON, as plain JSON (nothing is unpickled)."""
    import json
    import zipfile

    with zipfile.ZipFile(path) as z:
        return json.loads(z.read("data")).get(key)


def _recorded_shape(path: str | Path, key: str) -> tuple[int, ...] | None:
    """The shape SB3 records in plain JSON beside a pickled space (None if absent)."""
    entry = _json_entry(path, key)
    shape = entry.get("_shape") if isinstance(entry, dict) else None
    return tuple(int(v) for v in shape) if isinstance(shape, list) else None


def safe_policy_kwargs(path: str | Path, observation: str) -> dict[str, Any]:
    """A saved model's ``policy_kwargs`` rebuilt from the plain JSON SB3 writes beside the
    pickle: the config's plain values and, where the file names it, the project's
    :class:`NormalizedObs` with its statistics (checked). Anything else that is not plain
    data is refused with ``ValueError``."""
    entry = _json_entry(path, "policy_kwargs")
    if not isinstance(entry, dict):
        raise ValueError(f"{path}: its policy_kwargs are not a mapping")
    out = {k: v for k, v in entry.items() if not k.startswith(":")}
    extractor = out.pop("features_extractor_class", None)
    stats = out.pop("features_extractor_kwargs", None)
    if extractor is not None:
        if extractor != CLASS_TEXT:
            raise ValueError(f"{path}: its policy's features extractor is {extractor}, not "
                             f"the project's {CLASS_TEXT}; loading it could run code from "
                             "the file. Pass --trust-model (trust=True) only for a file you trust")
        out["features_extractor_class"] = NormalizedObs
        out["features_extractor_kwargs"] = checked_normalization(
            stats, observation, f"{path}: policy_kwargs.features_extractor_kwargs")
    # SB3 writes str(value) for what JSON cannot hold: a class or a function would show so
    odd = sorted(k for k, v in out.items() if isinstance(v, str) and v.startswith("<"))
    if odd:
        raise ValueError(f"{path}: its policy_kwargs hold objects ({odd}) the project never "
                         "writes; loading them could run code from the file. Pass "
                         "--trust-model (trust=True) only for a file you trust")
    return out


def load_model(path: str | Path, algo: str, device: str = "cpu", trust: bool = False,
               schedules: dict[str, Any] | None = None,
               observation: str = EnvConfig.observation, normalizing: bool = True,
               **load_kwargs: Any) -> Any:
    """An SB3 model from ``path`` without running code from the file (unless ``trust``).

    SB3 unpickles some entries of a saved model with cloudpickle, which can execute
    anything a file's author planted. Here every such entry is replaced through SB3's
    ``custom_objects`` by a value built from this project's own definitions (the
    algorithm's MLP policy class, the spaces of the environment with observation kind
    ``observation``, constant schedules, or the
    ``schedules`` given: the learning rate and clip range of the config a resumed
    training continues with), so
    nothing is unpickled; the weights load with ``torch.load(weights_only=True)`` (SB3's
    own). A file with any other pickled entry is refused with ``ValueError``; ``trust``
    loads it the plain SB3 way.

    ``normalizing`` False turns the policy's own normalization off
    (:func:`hydro_env.agents.normalizing.set_normalizing`): a resumed run, where
    ``VecNormalize`` normalizes.
    """
    from stable_baselines3.common.type_aliases import TrainFreq, TrainFrequencyUnit
    from stable_baselines3.common.utils import ConstantSchedule

    from hydro_env.env import action_space, observation_space

    model_cls = algorithm_class(algo)
    check_zip_sizes(path)
    if trust:
        model = model_cls.load(str(path), device=device, **load_kwargs)
        set_normalizing(model.policy, normalizing)
        return model
    entries = pickled_entries(path)
    obs_space = observation_space(observation)
    for key, want in (("observation_space", obs_space), ("action_space", action_space())):
        shape = _recorded_shape(path, key)
        if shape is not None and shape != want.shape:
            raise ValueError(f"{path}: a model for {key.split('_')[0]}s of shape {shape}; the "
                             f"{observation!r} observation of HydroImpedance has {want.shape}")
    unknown = sorted(set(entries) - set(_SAFE_ENTRIES))
    if unknown:
        raise ValueError(f"{path}: holds pickled entries this project never writes ({unknown}); "
                         "loading them could run code from the file. Pass --trust-model "
                         "(trust=True) only for a file you trust")
    safe: dict[str, Any] = dict.fromkeys(entries)
    safe.update({"policy_class": model_cls.policy_aliases["MlpPolicy"],
                 "observation_space": obs_space, "action_space": action_space(),
                 "clip_range": ConstantSchedule(0.2), "lr_schedule": ConstantSchedule(3e-4),
                 "learning_rate": 3e-4,
                 # SAC and TD3 pickle train_freq: every pickled entry must be replaced, or
                 # SB3 would unpickle it
                 "train_freq": TrainFreq(1, TrainFrequencyUnit.STEP),
                 "target_policy_noise": 0.2, "target_noise_clip": 0.5})
    if "policy_kwargs" in entries:  # a pickle where it holds the extractor NormalizedObs
        safe["policy_kwargs"] = safe_policy_kwargs(path, observation)
    safe.update(schedules or {})  # a resume's own config values
    safe = {k: v for k, v in safe.items() if k in entries}
    model = model_cls.load(str(path), device=device, custom_objects=safe, **load_kwargs)
    set_normalizing(model.policy, normalizing)
    return model


def save_vecnormalize(vecnorm: Any, path: str | Path) -> Path:
    """VecNormalize's statistics and settings as JSON (plain data, unlike SB3's pickle)."""
    import json

    def rms(r: Any) -> dict[str, Any]:
        return {"mean": np.asarray(r.mean, dtype=float).tolist(),
                "var": np.asarray(r.var, dtype=float).tolist(), "count": float(r.count)}

    state = {"norm_obs": bool(vecnorm.norm_obs), "norm_reward": bool(vecnorm.norm_reward),
             "clip_obs": float(vecnorm.clip_obs), "clip_reward": float(vecnorm.clip_reward),
             "gamma": float(vecnorm.gamma), "epsilon": float(vecnorm.epsilon),
             "obs_rms": rms(vecnorm.obs_rms), "ret_rms": rms(vecnorm.ret_rms)}
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(state))
    tmp.replace(path)
    return path


def save_model(model: Any, target: Path, meta: dict[str, Any], vecnorm: Any | None) -> None:
    """Save a model with its sidecar and its normalization, as one: the one way a model is
    written (:func:`load_scheduler` reads it back).

    ``target`` gets the zip, its policy normalizing its own input with the observation
    statistics of ``vecnorm`` (:func:`hydro_env.agents.normalizing.saved_with`: a plain
    SB3 ``load`` acts right on raw observations); beside it the sidecar
    (:func:`write_sidecar`, ``meta`` and the same statistics) and, with a ``VecNormalize``,
    its JSON state (what ``--resume`` continues from). Ctrl-C and SIGTERM are held until
    all of them are in place (:func:`hydro_env.benchmark.outdir.held_signals`), and the zip is
    moved into place last.
    """
    from hydro_env.benchmark.outdir import held_signals

    with held_signals():
        tmp = target.with_name(f".{target.name}.tmp.zip")
        with saved_with(model, vecnormalize_statistics(vecnorm)):
            model.save(str(tmp))
        if vecnorm is not None:
            save_vecnormalize(vecnorm, target.with_suffix(".vecnormalize.json"))
        write_sidecar(target, meta, vecnorm)
        tmp.replace(target)


def load_vecnormalize(path: str | Path | dict[str, Any], venv: Any) -> Any:
    """A VecNormalize around ``venv`` with the statistics of :func:`save_vecnormalize`
    (its JSON file, or the same state as a mapping)."""
    import json

    from stable_baselines3.common.vec_env import VecNormalize

    try:
        state = path if isinstance(path, dict) else json.loads(Path(path).read_text())
        vn = VecNormalize(venv, norm_obs=state["norm_obs"], norm_reward=state["norm_reward"],
                          clip_obs=state["clip_obs"], clip_reward=state["clip_reward"],
                          gamma=state["gamma"], epsilon=state["epsilon"])
        for name in ("obs_rms", "ret_rms"):
            r, saved = getattr(vn, name), state[name]
            r.mean = np.asarray(saved["mean"], dtype=np.float64).reshape(np.shape(r.mean))
            r.var = np.asarray(saved["var"], dtype=np.float64).reshape(np.shape(r.var))
            r.count = float(saved["count"])
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise ValueError(f"{path}: not a normalization file of hydro-train ({exc})") from None
    return vn


def load_scheduler(path: str | Path, device: str = "cpu", trust: bool = False
                   ) -> LearnedScheduler:
    """Load a trained scheduler (``.zip`` with its ``.yaml`` sidecar) as a policy.

    Nothing in the file is executed (:func:`load_model`) unless ``trust``.
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"no model at {path}")
    side = sidecar_path(path)
    if not side.is_file():  # without it the model would run without its normalization
        raise FileNotFoundError(f"{path}: its sidecar {side.name} is missing; hydro-train writes "
                                "one beside every model (normalization statistics, residual mode)")
    meta = read_yaml(side)
    if not isinstance(meta, dict):
        raise ValueError(f"{side}: expected a mapping")
    algo = meta.get("algo", "ppo")
    if not isinstance(algo, str) or algo.lower() not in ALGOS:
        raise ValueError(f"{side}: algo must be one of {list(ALGOS)}, got {algo!r}")
    saved_by = zip_algorithm(path)
    if saved_by is not None and saved_by != algo.lower():
        raise ValueError(f"{side}: says algo {algo}, but {path.name} was saved by {saved_by}")
    env_kwargs = trained_env_kwargs(meta, side)
    residual = meta.get("residual", False)
    kwargs: dict[str, Any] = {"residual": residual, "meta": meta, "env_kwargs": env_kwargs}
    if residual_name(residual, side) == "best_fixed_per_preference":
        kwargs["residual_table"] = checked_residual_table(meta.get("residual_table"), env_kwargs,
                                                          side)
    norm = meta.get("normalization")
    if norm:
        kwargs.update(checked_normalization(norm, env_kwargs["observation"], side))
    model = load_model(path, algo.lower(), device=device, trust=trust,
                       observation=env_kwargs["observation"])
    own = policy_normalization(model)
    if own is not None:  # the policy normalizes its input: it must be the sidecar's record
        mine = checked_normalization(own, env_kwargs["observation"], path)
        if not norm or any(not np.array_equal(mine[k], kwargs[k]) for k in mine):
            raise ValueError(f"{path}: the model normalizes its input with statistics that "
                             f"differ from those its sidecar {side.name} records")
        kwargs["in_policy"] = True
    return LearnedScheduler(model, **kwargs)


def checked_residual_table(rows: Any, env_kwargs: dict[str, Any], where: str | Path
                           ) -> list[dict[str, Any]]:
    """The sidecar's ``residual_table`` of a model residual on ``best_fixed_per_preference``:
    ``{"preference", "m_c", "b_c"}`` rows, preferences in [0, 1], constants in the model's
    action range; the observation must show the preference."""
    from hydro_env.action import ActionMap
    from hydro_env.config import is_preference

    if not str(env_kwargs.get("observation", "")).endswith("+preference"):
        raise ValueError(f"{where}: a residual on best_fixed_per_preference needs a "
                         "'+preference' observation")
    if not isinstance(rows, list) or not rows:
        raise ValueError(f"{where}: residual_table must be a non-empty list of "
                         "{preference, m_c, b_c} mappings")
    amap = ActionMap.named(str(env_kwargs.get("action_range", "wide")))
    out = []
    for r in rows:
        if not (isinstance(r, dict) and set(r) == {"preference", "m_c", "b_c"}
                and is_preference(r["preference"])
                and all(isinstance(r[k], (int, float)) and not isinstance(r[k], bool)
                        for k in ("m_c", "b_c"))
                and amap.m_c[0] <= r["m_c"] <= amap.m_c[1]
                and amap.b_c[0] <= r["b_c"] <= amap.b_c[1]):
            raise ValueError(f"{where}: bad residual_table row {r!r}: need a preference in "
                             f"[0, 1] and m_c, b_c inside the action range")
        out.append({k: float(r[k]) for k in ("preference", "m_c", "b_c")})
    return out


def checked_normalization(norm: Any, observation: str, where: str | Path) -> dict[str, Any]:
    """A sidecar's normalization block as LearnedScheduler arguments, or ``ValueError``
    (:func:`hydro_env.agents.normalizing.checked_statistics`, one mean and one variance
    per entry of the ``observation`` kind)."""
    from hydro_env.features import OBSERVATIONS

    return checked_statistics(norm, len(OBSERVATIONS[observation]), str(where),
                              f"the {observation!r} observation")


#: The environment arguments that make a scheduler's interface: what it observes, how its
#: action maps to (m_c, b_c), how often it acts. A model is always evaluated with its own
#: (from its sidecar). The reward arguments (``w_v``, ``w_F``, ``w_a``,
#: ``termination_penalty``, ``reward``) are the benchmark's: a training run may shape its
#: reward, but validation and every report use the protocol's cost (docs/benchmark.md).
INTERFACE_KWARGS = ("observation", "action_range", "agent_dt")


def interface_kwargs(env_kwargs: dict[str, Any]) -> dict[str, Any]:
    """The :data:`INTERFACE_KWARGS` among ``env_kwargs``."""
    return {k: env_kwargs[k] for k in INTERFACE_KWARGS if k in env_kwargs}


def trained_env_kwargs(meta: dict[str, Any], where: str | Path = "sidecar") -> dict[str, Any]:
    """The interface a model was trained with (:data:`INTERFACE_KWARGS`), from its sidecar.

    Sidecars written before the observation kinds existed record none: their models were
    trained on ``HydroImpedance-v2``, the ``instant`` observation.
    """
    from hydro_env.features import check_observation

    env_kwargs = meta.get("env_kwargs") or {}
    if not isinstance(env_kwargs, dict):
        raise ValueError(f"{where}: env_kwargs must be a mapping, got {env_kwargs!r}")
    out = {"observation": "instant", **interface_kwargs(env_kwargs)}
    try:
        check_observation(out["observation"])
        from hydro_env.env import HydroImpedanceEnv

        HydroImpedanceEnv(**out).close()  # the interface's own checks (types, ranges)
    except (ValueError, TypeError) as exc:
        raise ValueError(f"{where}: env_kwargs: {' '.join(str(exc).split())}") from None
    return out


#: The shipped schedulers' aliases (``hydro_env.agents.shipped.SHIPPED_MODELS``).
SHIPPED = SHIPPED_MODELS


def shipped_model_path(name: str = "ppo") -> Path:
    """The file of a shipped scheduler, by alias (:data:`SHIPPED`), installed or in a checkout."""
    if name not in SHIPPED:
        raise ValueError(f"no shipped scheduler {name!r}; the shipped ones are {sorted(SHIPPED)}")
    return model_file(name)


@dataclass
class AtPreference:
    """A scheduler conditioned on the preference, held at one preference lambda.

    ``predict`` takes the observation of the environment without the preference (the
    ``instant`` or ``history`` kind the scheduler's ``"+preference"`` kind extends, e.g.
    ``HydroImpedance-v2``'s default) and appends lambda; an observation that already ends in
    the preference must show this lambda. So a deployed scheduler runs at the operator's
    preference on the plain observation.
    """

    scheduler: LearnedScheduler
    preference: float

    def __post_init__(self) -> None:
        from hydro_env.config import is_preference
        from hydro_env.features import OBSERVATIONS

        kind = str((self.scheduler.env_kwargs or {}).get("observation", "instant"))
        if not kind.endswith("+preference"):
            raise ValueError(f"a preference needs a scheduler conditioned on it (a "
                             f"'+preference' observation); this one observes {kind!r}")
        if not is_preference(self.preference):
            raise ValueError(f"preference must be a number in [0, 1], got {self.preference!r}")
        self.preference = float(self.preference)
        self.n_obs = len(OBSERVATIONS[kind])

    @property
    def env_kwargs(self) -> dict[str, Any]:
        """The scheduler's interface at this preference (its episodes' weights too)."""
        return {**(self.scheduler.env_kwargs or {}), "preference": self.preference}

    def predict(self, observation: np.ndarray, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[np.ndarray, Any]:
        """The scheduler's action at this preference, on one observation or a batch."""
        obs = np.asarray(observation, dtype=np.float32)
        if obs.shape[-1] == self.n_obs - 1:
            preference = np.full(obs.shape[:-1] + (1,), self.preference, dtype=np.float32)
            obs = np.concatenate([obs, preference], axis=-1)
        elif obs.shape[-1] == self.n_obs:
            if not np.allclose(obs[..., -1], self.preference, atol=1e-6):
                raise ValueError(f"the observation shows the preference {obs[..., -1].ravel()[0]:g}"
                                 f", not this scheduler's {self.preference:g}")
        else:
            raise ValueError(f"expected observations of {self.n_obs - 1} entries (or "
                             f"{self.n_obs} ending in the preference), got shape {obs.shape}")
        return self.scheduler.predict(obs, state, episode_start, deterministic)


def load_shipped(name: str = "ppo", device: str = "cpu", preference: float | None = None
                 ) -> LearnedScheduler | AtPreference:
    """A shipped scheduler as a policy: ``load_scheduler(shipped_model_path(name))``; with a
    ``preference``, a conditioned one (``ppo_preference``) held at that lambda
    (:class:`AtPreference`: it takes the plain observation).

    >>> from hydro_env.agents import load_shipped
    >>> policy = load_shipped("ppo")
    >>> action, _ = policy.predict(obs, deterministic=True)
    >>> force_first = load_shipped("ppo_preference", preference=0.9)
    """
    sched = load_scheduler(shipped_model_path(name), device=device)
    return sched if preference is None else AtPreference(sched, preference)


def algorithm_class(algo: str) -> Any:
    """The SB3 (or sb3-contrib) class of ``algo``."""
    algo = algo.lower()
    if algo == "tqc":
        try:
            from sb3_contrib import TQC
        except ImportError as exc:
            raise ValueError("--algo tqc needs sb3-contrib: pip install sb3-contrib") from exc
        return TQC
    import stable_baselines3 as sb3

    classes = {"ppo": sb3.PPO, "sac": sb3.SAC, "td3": sb3.TD3}
    if algo not in classes:
        raise ValueError(f"unknown algorithm {algo!r}; choose one of {list(ALGOS)}")
    return classes[algo]
