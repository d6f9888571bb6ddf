"""The README's quickstart and its "Use with" blocks run as written."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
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
    assert set(blocks) == {"sb3", "zoo", "torchrl", "cleanrl"}
    for name, (_, code) in blocks.items():
        assert len([ln for ln in code.splitlines() if ln.strip()]) <= 16, name


@pytest.mark.parametrize("name", ["sb3", "torchrl", "cleanrl"])
def test_use_with_python_blocks_run(name: str, tmp_path: Path,
                                    monkeypatch: pytest.MonkeyPatch) -> None:
    if name == "torchrl":
        pytest.importorskip("torchrl", reason="the torchrl extra: pip install -e '.[torchrl]'")
    lang, code = use_with_blocks()[name]
    assert lang == "python"
    monkeypatch.chdir(tmp_path)
    namespace: dict[str, object] = {}
    exec(compile(code, f"README.md:use-with:{name}", "exec"), namespace)  # noqa: S102
    if name == "sb3":
        assert namespace["model"].num_timesteps >= 2000
        assert np.isfinite(namespace["mean"])
    if name == "torchrl":
        assert tuple(namespace["rollout"].batch_size) == (8, 1000)
    if name == "cleanrl":
        assert len(namespace["returns"]) >= 8 and np.all(np.isfinite(namespace["returns"]))


def test_use_with_zoo_block_runs(tmp_path: Path) -> None:
    pytest.importorskip("rl_zoo3", reason="the zoo extra: pip install -e '.[zoo]'")
    lang, code = use_with_blocks()["zoo"]
    assert lang == "bash"
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}",
           "MPLBACKEND": "Agg"}
    out = subprocess.run(["bash", "-euo", "pipefail", "-c", code], cwd=tmp_path, env=env,
                         capture_output=True, text=True, timeout=900)
    assert out.returncode == 0, (out.stdout[-2000:], out.stderr[-3000:])
    run = tmp_path / "logs" / "ppo" / "HydroImpedance-v1_1"  # rl-zoo3's own layout
    assert (run / "HydroImpedance-v1.zip").is_file()
    assert (run / "HydroImpedance-v1" / "vecnormalize.pkl").is_file()
    assert "Loading running average" in out.stdout and "Episode Reward" in out.stdout
