"""The README's quickstart runs as written."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

README = Path(__file__).resolve().parent.parent / "README.md"


def quickstart() -> str:
    text = README.read_text()
    m = re.search(r"<!-- quickstart[^>]*-->\s*```python\n(.*?)```\s*<!-- /quickstart -->", text,
                  re.S)
    assert m, "README.md has no quickstart block"
    return m.group(1)


def test_quickstart_is_short() -> None:
    lines = [ln for ln in quickstart().splitlines() if ln.strip()]
    assert len(lines) <= 15


def test_quickstart_runs(capsys: pytest.CaptureFixture[str]) -> None:
    namespace: dict[str, object] = {}
    exec(compile(quickstart(), "README.md:quickstart", "exec"), namespace)  # noqa: S102
    assert "velocity_rmse_mm_s" in capsys.readouterr().out
    assert namespace["model"].num_timesteps >= 4096
