"""The project's YAML files: a strict safe loader, and the folder of the shipped configs.

Every config, scenario, fuzzy table and sidecar is read with :func:`read_yaml`: PyYAML's
safe loader that also parses ``21.0e6`` as a float (YAML 1.2), refuses a key given twice
and names the file in every error.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml

__all__ = ["MAX_YAML_BYTES", "config_dir", "read_yaml"]


class _Loader(yaml.SafeLoader):
    """Safe YAML loader that also reads ``1e6``-style floats (YAML 1.2), which
    PyYAML's YAML 1.1 resolver would otherwise return as strings, and refuses a key
    given twice in one mapping (PyYAML would keep the last silently)."""

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:
        seen: set[Any] = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)
            try:
                if key in seen:
                    raise yaml.constructor.ConstructorError(
                        None, None, f"duplicate key {key!r}", key_node.start_mark)
                seen.add(key)
            except TypeError:  # a list or mapping as a key
                raise yaml.constructor.ConstructorError(
                    None, None, f"a key must be a name or a number, got {key!r}",
                    key_node.start_mark) from None
        return super().construct_mapping(node, deep=deep)


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
    |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
    |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
    |[-+]?\.(?:inf|Inf|INF)
    |\.(?:nan|NaN|NAN))$""", re.X),
    list("-+0123456789."),
)


#: Bytes of a YAML file read at most (the largest shipped one is under 300 kB).
MAX_YAML_BYTES = 16 * 1024 * 1024


def read_yaml(path: str | Path) -> Any:
    """Read a YAML file with :class:`_Loader` (floats such as ``21.0e6`` parse as floats).

    A file that is not UTF-8, not valid YAML, nested too deeply, keyed by lists or larger
    than :data:`MAX_YAML_BYTES` is a ``ValueError`` naming the file.
    """
    path = Path(path)
    if path.is_file() and path.stat().st_size > MAX_YAML_BYTES:
        raise ValueError(f"{path}: larger than {MAX_YAML_BYTES // 2**20} MB; not a config")
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise ValueError(f"{path}: not UTF-8 text (byte {exc.start})") from None
    try:
        return yaml.load(text, Loader=_Loader)  # noqa: S506 - _Loader is a SafeLoader
    except yaml.YAMLError as exc:
        raise ValueError(f"{path}: not valid YAML: {' '.join(str(exc).split())}") from None
    except RecursionError:
        raise ValueError(f"{path}: nested too deeply to be a config") from None


def config_dir() -> Path:
    """Return the folder holding the shipped YAML configs.

    In a source checkout this is the top-level ``configs/``; in an installed
    (non-editable) package it is ``hydro_env/configs`` (see ``pyproject.toml``).
    """
    here = Path(__file__).resolve().parent
    for candidate in (here / "configs", here.parent / "configs"):
        if (candidate / "actuator.yaml").is_file():
            return candidate
    raise FileNotFoundError(f"cannot find the hydro_env configs next to {here}")
