"""Crafted input files for the tests that hold the tools' guards (a helper module, not a test)."""

from __future__ import annotations

from pathlib import Path


def with_policy_kwargs(tmp_path: Path, name: str, **changes: object) -> Path:
    """A copy of the shipped model (with its sidecar) whose data JSON's policy_kwargs
    carry ``changes``."""
    import json
    import shutil
    import zipfile

    src = Path(__file__).resolve().parents[1] / "models" / "ppo_scheduler.zip"
    dst = tmp_path / f"{name}.zip"
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w", zipfile.ZIP_DEFLATED) as zout:
        for info in zin.infolist():
            body = zin.read(info.filename)
            if info.filename == "data":
                data = json.loads(body)
                data["policy_kwargs"].update(changes)
                body = json.dumps(data).encode()
            zout.writestr(info, body)
    shutil.copy(src.with_suffix(".yaml"), dst.with_suffix(".yaml"))
    return dst
