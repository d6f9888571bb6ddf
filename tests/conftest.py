"""Test-wide settings."""

from hypothesis import settings

# The property tests draw the same examples on every run (a failure replays exactly);
# `pytest --hypothesis-profile=explore` draws fresh ones.
settings.register_profile("default", derandomize=True)
settings.register_profile("explore", derandomize=False)
settings.load_profile("default")

import os  # noqa: E402
from pathlib import Path  # noqa: E402

import pytest  # noqa: E402


@pytest.fixture(autouse=True, scope="session")
def _private_config_home(tmp_path_factory: pytest.TempPathFactory) -> None:
    """Per-user files the tools create (hydro-fuzzy's checkpoint key) go to a temporary
    folder, never to the real ~/.config; subprocesses inherit it."""
    os.environ["XDG_CONFIG_HOME"] = str(Path(tmp_path_factory.mktemp("config")))
