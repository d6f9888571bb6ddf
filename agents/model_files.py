"""A learned scheduler's files: the SB3 zip (size-bounded, and read without unpickling
unless trusted: :func:`load_model`), its sidecar YAML (:func:`write_sidecar`,
:func:`trained_env_kwargs`) and the ``VecNormalize`` statistics."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from hydro_env.agents.normalizing import (
    CLASS_TEXT,
    NormalizedObs,
    checked_statistics,
    saved_with,
    set_normalizing,
    vecnormalize_statistics,
)
from hydro_env.config import EnvConfig
from hydro_env.yaml_files import dump_yaml

ALGOS = ("ppo", "sac", "td3", "tqc", "recurrent_ppo", "ppo_lagrangian")

#: The on-policy algorithms (PPO's rollout-buffer rules apply to them): ``recurrent_ppo`` is
#: sb3-contrib's RecurrentPPO (an LSTM policy), ``ppo_lagrangian`` SB3's PPO trained on the
#: reward minus a multiplier times ``info["cost"]`` (:mod:`hydro_env.agents.lagrangian`).
ON_POLICY = ("ppo", "recurrent_ppo", "ppo_lagrangian")

#: The policy alias of each algorithm's agent configs (a flat vector observation)
POLICY_ALIASES = {"recurrent_ppo": "MlpLstmPolicy"}


#: The module of each algorithm's policy class, as recorded in an SB3 zip's JSON.
_POLICY_MODULES = {"ppo": "stable_baselines3.common.policies", "sac": "stable_baselines3.sac.policies",
                   "td3": "stable_baselines3.td3.policies", "tqc": "sb3_contrib.tqc.policies",
                   "recurrent_ppo": "sb3_contrib.common.recurrent.policies",
                   "ppo_lagrangian": "stable_baselines3.common.policies"}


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
    tmp.write_text(dump_yaml(data, sort_keys=False))
    tmp.replace(path)
    return path


#: The pickled entries an SB3 zip of this project holds, each with its safe replacement
#: (None: SB3 rebuilds it, or it is only needed while training).
_SAFE_ENTRIES = ("policy_class", "policy_kwargs", "observation_space", "action_space", "_last_obs",
                 "_last_episode_starts", "_last_original_obs", "ep_info_buffer",
                 "ep_success_buffer", "rollout_buffer_class", "replay_buffer_class",
                 "clip_range", "lr_schedule", "learning_rate", "train_freq",
                 "target_policy_noise", "target_noise_clip", "action_noise",
                 # TQC pickles its entropy target (a numpy float): only its training uses it
                 "target_entropy")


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
        data = json.loads(z.read("data"))
    if not isinstance(data, dict):
        raise ValueError(f"{path}: its data entry is not a JSON object; not an SB3 model file")
    return data.get(key)


def _recorded_shape(path: str | Path, key: str) -> tuple[int, ...] | None:
    """The shape SB3 records in plain JSON beside a pickled space (None if absent)."""
    entry = _json_entry(path, key)
    shape = entry.get("_shape") if isinstance(entry, dict) else None
    return tuple(int(v) for v in shape) if isinstance(shape, list) else None


#: What a network's ``policy_kwargs`` may set, in an agent config and in a model file alike
#: (one table): each key's kind and, for numbers, its closed range. ``net_arch`` is a list
#: of layer widths (or a mapping ``pi``/``vf``/``qf`` of such lists) within
#: :data:`NET_LIMITS`.
POLICY_KWARGS: dict[str, tuple[str, float | None, float | None]] = {
    "net_arch": ("net_arch", None, None), "ortho_init": ("bool", None, None),
    "log_std_init": ("float", -20.0, 5.0), "full_std": ("bool", None, None),
    "use_expln": ("bool", None, None), "squash_output": ("bool", None, None),
    "share_features_extractor": ("bool", None, None), "n_critics": ("int", 1, 10),
    "clip_mean": ("float", 0.0, 100.0), "use_sde": ("bool", None, None),
    # RecurrentPPO's LSTM
    "lstm_hidden_size": ("int", 1, 1024), "n_lstm_layers": ("int", 1, 4),
    "enable_critic_lstm": ("bool", None, None), "shared_lstm": ("bool", None, None),
}
#: The widest network a config or a model file may ask for: layer widths, hidden layers
#: per network, and weights of one network's hidden layers (the sum of width products):
#: 2**24 weights are 64 MB of float32, so that a crafted file cannot make a load take
#: gigabytes (a [20000, 20000] network did, 8 GB).
NET_LIMITS = {"width": 4096, "layers": 8, "weights": 2**24}


def _layers_error(v: Any) -> str | None:
    """Why ``v`` is not a list of hidden-layer widths within :data:`NET_LIMITS` (None: it is)."""
    if not isinstance(v, list) or not all(isinstance(n, int) and not isinstance(n, bool)
                                          for n in v):
        return "a list of whole layer widths"
    if not all(1 <= n <= NET_LIMITS["width"] for n in v):
        return f"layer widths in 1..{NET_LIMITS['width']}"
    if len(v) > NET_LIMITS["layers"]:
        return f"at most {NET_LIMITS['layers']} hidden layers"
    if sum(a * b for a, b in zip(v, v[1:], strict=False)) > NET_LIMITS["weights"]:
        return f"at most {NET_LIMITS['weights']:,} weights between its hidden layers"
    return None


def check_policy_kwargs(where: str, kwargs: Any, heads: frozenset[str] | None = None) -> None:
    """``policy_kwargs`` against :data:`POLICY_KWARGS`, in an agent config or a model file:
    a ``ValueError`` naming the first key that is unknown, of the wrong kind or out of range.
    ``heads``: the keys a ``net_arch`` mapping may have (default any of pi, vf, qf)."""
    if not isinstance(kwargs, dict):
        raise ValueError(f"{where}: policy_kwargs must be a mapping, got {str(kwargs)[:80]}")
    heads = heads or frozenset({"pi", "vf", "qf"})
    for key, value in kwargs.items():
        if key not in POLICY_KWARGS:
            raise ValueError(f"{where}: policy_kwargs.{str(key)[:40]} cannot be set; the keys "
                             f"are {sorted(POLICY_KWARGS)}")
        kind, lo, hi = POLICY_KWARGS[key]
        shown = str(value)[:80]
        if kind == "net_arch":
            lists = list(value.values()) if isinstance(value, dict) and value \
                and set(value) <= heads else [value]
            why = next((w for w in map(_layers_error, lists) if w), None)
            if why:
                raise ValueError(f"{where}: policy_kwargs.net_arch must be {why} (or a mapping "
                                 f"{sorted(heads)} of such lists), got {shown}")
        elif kind == "bool":
            if not isinstance(value, bool):
                raise ValueError(f"{where}: policy_kwargs.{key} must be true or false, got {shown}")
        else:
            whole = kind == "int"
            ok = not isinstance(value, bool) and isinstance(value, int if whole else (int, float))
            if not ok or not (lo is None or value >= lo) or not (hi is None or value <= hi):
                raise ValueError(f"{where}: policy_kwargs.{key} must be a "
                                 f"{'whole number' if whole else 'number'} in [{lo:g}, {hi:g}], "
                                 f"got {shown}")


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
    # the bounds an agent config has, before anything is built (the extractor is checked above)
    check_policy_kwargs(str(path), {k: v for k, v in out.items()
                                    if k not in ("features_extractor_class", "features_extractor_kwargs")})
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
    safe.update({"policy_class": model_cls.policy_aliases[POLICY_ALIASES.get(algo, "MlpPolicy")],
                 "observation_space": obs_space, "action_space": action_space(),
                 "clip_range": ConstantSchedule(0.2), "lr_schedule": ConstantSchedule(3e-4),
                 "learning_rate": 3e-4,
                 # SAC and TD3 pickle train_freq: every pickled entry must be replaced, or
                 # SB3 would unpickle it
                 "train_freq": TrainFreq(1, TrainFrequencyUnit.STEP),
                 "target_policy_noise": 0.2, "target_noise_clip": 0.5,
                 # "auto": minus the action's dimension
                 "target_entropy": -float(action_space().shape[0])})
    safe.update(schedules or {})  # a resume's own config values
    safe = {k: v for k, v in safe.items() if k in entries}
    if _json_entry(path, "policy_kwargs") is not None:
        # pickled (it holds the extractor NormalizedObs) or plain JSON, the file's network is
        # built from the checked copy only: the bounds an agent config has
        safe["policy_kwargs"] = safe_policy_kwargs(path, observation)
    try:
        model = model_cls.load(str(path), device=device, custom_objects=safe, **load_kwargs)
    except (RuntimeError, TypeError, KeyError, AttributeError, IndexError) as exc:
        # a network its policy_kwargs cannot build, or weights of another shape
        first = str(exc).splitlines()[0][:200] if str(exc) else type(exc).__name__
        raise ValueError(f"{path}: cannot build its network from its policy_kwargs and "
                         f"weights: {first}") from None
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


def checked_residual_table(rows: Any, env_kwargs: dict[str, Any], where: str | Path,
                           base: str = "best_fixed_per_preference") -> list[dict[str, Any]]:
    """The sidecar's ``residual_table`` of a model residual on ``best_fixed_per_preference``:
    ``{"preference", "m_c", "b_c"}`` rows, preferences in [0, 1], constants in the model's
    action range, and an observation that shows the preference; of one residual on
    ``best_fixed`` (``base``): a single ``{"m_c", "b_c"}`` row."""
    from hydro_env.action import ActionMap
    from hydro_env.config import is_preference

    if base == "best_fixed":
        amap = ActionMap.named(str(env_kwargs.get("action_range", "wide")))
        if not (isinstance(rows, list) and len(rows) == 1 and isinstance(rows[0], dict)
                and set(rows[0]) == {"m_c", "b_c"}
                and all(isinstance(rows[0][k], (int, float)) and not isinstance(rows[0][k], bool)
                        for k in ("m_c", "b_c"))
                and amap.m_c[0] <= rows[0]["m_c"] <= amap.m_c[1]
                and amap.b_c[0] <= rows[0]["b_c"] <= amap.b_c[1]):
            raise ValueError(f"{where}: a residual on best_fixed needs residual_table: one "
                             "{m_c, b_c} mapping inside the action range")
        return [{k: float(rows[0][k]) for k in ("m_c", "b_c")}]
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


def algorithm_class(algo: str) -> Any:
    """The SB3 (or sb3-contrib) class of ``algo``."""
    algo = algo.lower()
    if algo in ("tqc", "recurrent_ppo"):
        try:
            from sb3_contrib import TQC, RecurrentPPO
        except ImportError as exc:
            raise ValueError(f"--algo {algo} needs sb3-contrib: pip install sb3-contrib") from exc
        return TQC if algo == "tqc" else RecurrentPPO
    import stable_baselines3 as sb3

    classes = {"ppo": sb3.PPO, "sac": sb3.SAC, "td3": sb3.TD3, "ppo_lagrangian": sb3.PPO}
    if algo not in classes:
        raise ValueError(f"unknown algorithm {algo!r}; choose one of {list(ALGOS)}")
    return classes[algo]
