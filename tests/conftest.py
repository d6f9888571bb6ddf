"""Test-wide settings."""

from hypothesis import settings

# The property tests draw the same examples on every run (a failure replays exactly);
# `pytest --hypothesis-profile=explore` draws fresh ones.
settings.register_profile("default", derandomize=True)
settings.register_profile("explore", derandomize=False)
settings.load_profile("default")
