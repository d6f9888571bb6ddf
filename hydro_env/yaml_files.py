"""The project's YAML files: a strict safe loader, and the folder of the shipped configs.

Every config, scenario, fuzzy table, stored table and sidecar is read with
:func:`read_yaml`, and every one the project writes is written with :func:`dump_yaml`.
The loader is PyYAML's safe loader that also parses ``21.0e6`` as a float (YAML 1.2) and
refuses, before anything is expanded: aliases and anchors (no file of the project needs
them, and nested aliases expand a few hundred bytes into gigabytes), a key given twice,
a key that is not a name, and a whole number beyond 64 bits; a file larger than
:data:`MAX_YAML_BYTES`, or that may hold more than :data:`MAX_YAML_NODES` values (counted
on its bytes, before any parse), is not read. Every error is one ``ValueError`` naming the
file.
"""

from __future__ import annotations

import dataclasses
import hashlib
import pickle
import re
from collections import OrderedDict
from pathlib import Path
from typing import Any

import yaml

__all__ = ["MAX_INT", "MAX_YAML_BYTES", "MAX_YAML_NODES", "NoAliasDumper", "config_dir",
           "dump_yaml", "node_bound", "read_yaml"]


#: The largest whole number a file may hold (a signed 64-bit integer's range): a larger one
#: overflows every float conversion downstream.
MAX_INT = 2**63 - 1


class _Loader(yaml.SafeLoader):
    """Safe YAML loader that also reads ``1e6``-style floats (YAML 1.2), which
    PyYAML's YAML 1.1 resolver would otherwise return as strings, and refuses aliases
    and anchors, a key given twice in one mapping (PyYAML would keep the last silently),
    a key that is not a string, and a whole number beyond :data:`MAX_INT`."""

    def compose_node(self, parent: yaml.Node | None, index: Any) -> yaml.Node | None:
        event = self.peek_event()
        if isinstance(event, yaml.AliasEvent) or getattr(event, "anchor", None) is not None:
            what = "an alias (*name)" if isinstance(event, yaml.AliasEvent) else "an anchor (&name)"
            raise yaml.composer.ComposerError(
                None, None, f"{what}: this project's files use neither aliases nor anchors",
                event.start_mark)
        return super().compose_node(parent, index)

    def construct_yaml_int(self, node: yaml.ScalarNode) -> int:
        digits = len(str(node.value))
        value = super().construct_yaml_int(node) if digits <= 64 else MAX_INT + 1
        if abs(value) > MAX_INT:
            raise yaml.constructor.ConstructorError(
                None, None, f"a whole number beyond 64 bits ({digits} characters)",
                node.start_mark)
        return value

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:
        seen: set[Any] = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)
            if not isinstance(key, str):
                shown = key_node.value if isinstance(key_node, yaml.ScalarNode) else key_node.tag
                raise yaml.constructor.ConstructorError(
                    None, None, f"a key must be a name, got {str(shown)[:40]!r}",
                    key_node.start_mark)
            if key in seen:
                raise yaml.constructor.ConstructorError(
                    None, None, f"duplicate key {key[:40]!r}", key_node.start_mark)
            seen.add(key)
        return super().construct_mapping(node, deep=deep)


_Loader.add_constructor("tag:yaml.org,2002:int", _Loader.construct_yaml_int)


class NoAliasDumper(yaml.SafeDumper):
    """The safe dumper, writing no aliases: an object that appears twice is written twice,
    so that every file the project writes can be read back by :func:`read_yaml`."""

    def ignore_aliases(self, data: Any) -> bool:
        return True


def dump_yaml(data: Any, **kwargs: Any) -> str:
    """``yaml.dump`` of ``data`` with :class:`NoAliasDumper` (no aliases); ``kwargs`` as
    ``yaml.dump``'s (``sort_keys``, ``width``, ...)."""
    return yaml.dump(data, Dumper=kwargs.pop("Dumper", NoAliasDumper), **kwargs)


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
    |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
    |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
    |[-+]?\.(?:inf|Inf|INF)
    |\.(?:nan|NaN|NAN))$""", re.X),
    list("-+0123456789."),
)


#: Bytes of a YAML file read at most (the largest shipped one is under 400 kB).
MAX_YAML_BYTES = 4 * 1024 * 1024
#: The most values (scalars, sequences, mappings) a YAML file may hold, bounded before it
#: is parsed by counting the characters that can start or separate one (:func:`node_bound`).
#: PyYAML's pure-Python parser takes about 40 us per value, so this bounds a read to a few
#: seconds and its memory to tens of MB; the largest shipped file's bound is under 34,000.
MAX_YAML_NODES = 100_000


#: Texts parsed in this process, by digest of their bytes: the parsed data, pickled, at most
#: :data:`_PARSED_MAX` of them. PyYAML's pure-Python scanner takes 0.75 s for a 235 kB
#: stored table and unpickling its result 0.7 ms; the stored tables are read many times
#: over (the MPC report reads 6 files 30 times).
_PARSED: OrderedDict[bytes, bytes] = OrderedDict()
_PARSED_MAX = 64


def node_bound(raw: bytes) -> int:
    """An upper bound on the number of values a YAML text holds, without parsing it: every
    value but the first follows a separator or opener (``,`` ``:`` ``-`` ``[`` ``{`` or a
    line break)."""
    return 1 + sum(raw.count(c) for c in (b",", b"\n", b":", b"[", b"{", b"-"))


def _parse(path: Path, raw: bytes) -> Any:
    """The data of ``raw`` (the bytes of ``path``), parsed once per process."""
    key = hashlib.blake2b(raw, digest_size=20).digest()
    if key in _PARSED:
        _PARSED.move_to_end(key)
        return pickle.loads(_PARSED[key])  # noqa: S301 - our own pickle of parsed YAML data
    if node_bound(raw) > MAX_YAML_NODES:
        raise ValueError(f"{path}: may hold {node_bound(raw)} values, more than a config "
                         f"({MAX_YAML_NODES}); not read")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ValueError(f"{path}: not UTF-8 text (byte {exc.start})") from None
    try:
        data = yaml.load(text, Loader=_Loader)  # noqa: S506 - _Loader is a SafeLoader
    except yaml.YAMLError as exc:
        raise ValueError(f"{path}: not valid YAML: {' '.join(str(exc).split())}") from None
    except RecursionError:
        raise ValueError(f"{path}: nested too deeply to be a config") from None
    _PARSED[key] = pickle.dumps(data, protocol=pickle.HIGHEST_PROTOCOL)
    while len(_PARSED) > _PARSED_MAX:
        _PARSED.popitem(last=False)
    return data


def read_yaml(path: str | Path) -> Any:
    """Read a YAML file with :class:`_Loader` (floats such as ``21.0e6`` parse as floats).

    A file that is not UTF-8, not valid YAML, nested too deeply, larger than
    :data:`MAX_YAML_BYTES`, or that holds what :class:`_Loader` refuses (aliases, anchors,
    duplicate or non-string keys, whole numbers beyond 64 bits) is a ``ValueError`` naming
    the file. A text read before in this process is not parsed again: the data come back
    as a fresh copy of the first parse (the same bytes give the same data; changing what
    is returned changes nothing of a later read).
    """
    path = Path(path)
    if path.is_file() and path.stat().st_size > MAX_YAML_BYTES:
        raise ValueError(f"{path}: larger than {MAX_YAML_BYTES // 2**20} MB; not a config")
    return _parse(path, path.read_bytes())


def read_recipe(path: str | Path, cls: type, but: tuple[str, ...] = ("seed",)
                ) -> dict[str, Any]:
    """The mapping of a recipe file: exactly the fields of the dataclass ``cls`` but those
    of ``but`` (which the caller gives), a list of ``net_arch`` widths as a tuple; another
    shape, an unknown or a missing key is a ``ValueError`` naming the file and the keys."""
    data = read_yaml(path)
    if not isinstance(data, dict):
        raise ValueError(f"{path}: expected a mapping of {cls.__name__} fields")
    known = {f.name for f in dataclasses.fields(cls)} - set(but)
    unknown, missing = sorted(set(map(str, data)) - known), sorted(known - set(data))
    if unknown or missing:
        raise ValueError(f"{path}: unknown fields {unknown}, missing {missing}")
    if "net_arch" in data:
        if not isinstance(data["net_arch"], list):
            raise ValueError(f"{path}: net_arch must be a list of widths")
        data["net_arch"] = tuple(data["net_arch"])
    return data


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
