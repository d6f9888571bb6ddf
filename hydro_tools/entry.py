"""The console scripts of the learners, ``hydro-train`` and ``hydro-export``: each checks
that the ``agents`` extra (torch, stable-baselines3) is installed before importing them, so
that the base install answers in one line which extra to take instead of a traceback."""

from __future__ import annotations

import importlib
import sys

from hydro_env.agents.policies import LEARNERS_INSTALL, missing_learners


def _run(prog: str, module: str) -> None:
    missing = missing_learners()
    if missing:
        print(f"{prog}: error: needs {', '.join(missing)} (the agents extra): {LEARNERS_INSTALL}",
              file=sys.stderr)
        sys.exit(2)
    importlib.import_module(module).cli()


def hydro_train() -> None:
    """``hydro-train`` (:mod:`hydro_env.agents.train`)."""
    _run("hydro-train", "hydro_env.agents.train")


def hydro_export() -> None:
    """``hydro-export`` (:mod:`hydro_env.agents.export`)."""
    _run("hydro-export", "hydro_env.agents.export")
