"""The README's quickstart runs as written; its "Use with" blocks are complete and short
(``tests/test_install.py`` runs them in an install of the wheel with exactly ``[clients]``)."""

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


def use_with_blocks() -> dict[str, tuple[str, str]]:
    """The README's "Use with" blocks: name -> (language, code)."""
    blocks = re.findall(r"<!-- use-with: (\w+) -->\s*```(\w+)\n(.*?)```\s*<!-- /use-with -->",
                        README.read_text(), re.S)
    return {name: (lang, code) for name, lang, code in blocks}


def test_use_with_section_has_every_client() -> None:
    blocks = use_with_blocks()
    assert set(blocks) == {"sb3", "zoo", "torchrl", "cleanrl", "mo", "morl"}
    for name, (_, code) in blocks.items():
        assert len([ln for ln in code.splitlines() if ln.strip()]) <= 16, name
