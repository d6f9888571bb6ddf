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
    """Per-user files a tool may create go to a temporary
    folder, never to the real ~/.config; subprocesses inherit it."""
    os.environ["XDG_CONFIG_HOME"] = str(Path(tmp_path_factory.mktemp("config")))


def pytest_configure(config: pytest.Config) -> None:
    """The tests send Ctrl-C to the tools and to themselves. A shell without job control
    starts a background job (``make test &`` in a script) with SIGINT ignored, and an
    ignored signal stays ignored in every child: restore Python's default so that the
    tests see the tools' behaviour, not the shell's."""
    import signal

    if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
        signal.signal(signal.SIGINT, signal.default_int_handler)
