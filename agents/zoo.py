"""rl-zoo3 hyperparameter files, derived from the project's agent configs.

``configs/agents/<algo>.yaml`` is the one source of the hyperparameters; the files
``configs/zoo/<algo>.yml`` are rl-zoo3's format of the same values (the env id as the
top key, rl-zoo3's keys), written by this module and held equal to it by a test::

    python -m hydro_env.tools.zoo_files --write      # regenerate configs/zoo/*.yml
    python -m hydro_env.tools.zoo_files --check      # exit 1 if a file differs

    python -m rl_zoo3.train --algo ppo --env HydroImpedance-v2 --gym-packages hydro_env \\
        -conf "$(python -m hydro_env.tools.zoo_files --path ppo)"

A shipped scheduler can be laid out the way rl-zoo3 saves its runs, so that
``rl_zoo3.enjoy`` replays it::

    python -m hydro_env.tools.zoo_files --layout logs            # logs/ppo/HydroImpedance-v2_1/
    python -m rl_zoo3.enjoy --algo ppo --env HydroImpedance-v2 --gym-packages hydro_env \\
        -f logs --exp-id 1 --no-render -n 1000

(the run's ``config.yml`` carries the model's interface, its observation kind among them,
as ``env_kwargs``, which ``rl_zoo3.enjoy`` passes to the env).

What changes on the way: ``eval_freq`` is rl-zoo3's ``--eval-freq`` flag, not a
hyperparameter, so it is left out (rl-zoo3 evaluates on its own schedule with its own
evaluation env, not on this project's validation suite); ``action_noise: {sigma: s}``
becomes ``noise_type: normal`` with ``noise_std: s``. ``lin_<x>`` rates, ``normalize``,
``policy_kwargs`` and ``env_kwargs`` are rl-zoo3's own notation already.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from hydro_env import ENV_ID
from hydro_env.yaml_files import config_dir, dump_yaml

#: The algorithms with a zoo file.
ZOO_ALGOS = ("ppo", "sac", "td3")


def zoo_path(algo: str) -> Path:
    """The rl-zoo3 hyperparameter file of ``algo`` (installed as package data)."""
    if algo not in ZOO_ALGOS:
        raise ValueError(f"no rl-zoo3 file for {algo!r}; there are {list(ZOO_ALGOS)}")
    return config_dir() / "zoo" / f"{algo}.yml"


def zoo_hyperparams(algo: str) -> dict[str, Any]:
    """``{ENV_ID: hyperparameters}`` in rl-zoo3's keys, from ``configs/agents/<algo>.yaml``."""
    from .train import check_config, load_agent_config

    cfg, where = load_agent_config(algo)
    check_config(algo, cfg, where)
    out: dict[str, Any] = {}
    for key, value in cfg.items():
        if key == "eval_freq":
            continue  # rl-zoo3's --eval-freq
        if key == "action_noise":
            out["noise_type"] = "normal"
            out["noise_std"] = float(value["sigma"])
            continue
        out[key] = value
    return {ENV_ID: out}


def zoo_text(algo: str) -> str:
    """The file :func:`zoo_path` should hold."""
    head = (f"# rl-zoo3 hyperparameters of {ENV_ID} for {algo.upper()}, generated from\n"
            f"# configs/agents/{algo}.yaml (the source; edit that file, then run\n"
            "# `python -m hydro_env.tools.zoo_files --write`). eval_freq is rl-zoo3's --eval-freq flag.\n")
    return head + dump_yaml(zoo_hyperparams(algo), sort_keys=False)


def zoo_layout(folder: str | Path, name: str = "ppo", exp_id: int = 1) -> Path:
    """Lay a shipped scheduler out as an rl-zoo3 run: ``<folder>/<algo>/<ENV_ID>_<exp_id>/``.

    The run holds the model as ``<ENV_ID>.zip`` and, in ``<ENV_ID>/``, a ``config.yml``
    with the sidecar's config. The model normalizes its own input
    (:mod:`hydro_env.agents.normalizing`), so the config says ``normalize: false`` and
    there is no ``vecnormalize.pkl``: rl-zoo3 hands it the raw observations. Returns the
    run folder; an existing one is refused.
    """
    import shutil

    from hydro_env.yaml_files import read_yaml

    from .model_files import sidecar_path, trained_env_kwargs
    from .scheduler import shipped_model_path

    model = shipped_model_path(name)
    meta = read_yaml(sidecar_path(model))
    algo = str(meta["algo"])
    run = Path(folder) / algo / f"{ENV_ID}_{exp_id}"
    if run.exists():
        raise FileExistsError(f"{run} exists already")
    stats = run / ENV_ID
    stats.mkdir(parents=True)
    shutil.copyfile(model, run / f"{ENV_ID}.zip")
    # a trained model's sidecar holds its agent config; an imitated one (mpc_imitation) has
    # none: its run folder then holds the interface alone
    config = dict(meta.get("config") or {})
    config.pop("eval_freq", None)
    config["normalize"] = False  # the policy does it (a VecNormalize would do it twice)
    # the interface the model was trained with (rl_zoo3.enjoy passes it to the env)
    config["env_kwargs"] = trained_env_kwargs(meta)
    (stats / "config.yml").write_text(dump_yaml(config, sort_keys=True))
    return run


if __name__ == "__main__":  # the command moved (docs/changes.md)
    from hydro_env._startup import moved_command

    moved_command("hydro_env.agents.zoo", "hydro_env.tools.zoo_files")
